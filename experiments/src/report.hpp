// `aquasim report`: the comparisons a person looks at after a sweep, drawn
// from DIR/results.csv as SVG plots (inline in HTML, or files beside a
// Markdown report).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gdl::experiments::report {

// results.csv as read: a header and rows of fields, by column name.
struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    int column(const std::string& name) const;                              // -1 when absent
    const std::string& at(std::size_t row, const std::string& name) const;  // "" when absent
    std::optional<double> number(std::size_t row, const std::string& name) const;
};

// Throws gdl::Error naming the file and line for a malformed CSV.
Table read_csv(const std::string& path);

// Values grouped for a plot: groups along the x axis (worlds), a series per
// colour (placement modes), each a list of values (one per run).
struct Grouped {
    std::vector<std::string> groups, series;
    std::map<std::pair<std::string, std::string>, std::vector<double>> values;
};

struct Point {
    double x, y;
    std::string series;
};

struct Quartiles {
    double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
};
Quartiles quartiles(std::vector<double> v);  // v non-empty; linear interpolation

// A box-and-dot plot: per group, one box per series (quartiles, whiskers to
// min and max) with every run's value as a dot over it.
std::string box_plot(const std::string& title, const std::string& y_label, const Grouped& g);
// Distance achieved against commanded, a dot per run, and the line where
// they are equal.
std::string scatter_plot(const std::string& title, const std::string& x_label,
                         const std::string& y_label, const std::vector<Point>& points,
                         const std::vector<std::string>& series);

std::string xml_escape(const std::string& s);

}  // namespace gdl::experiments::report
