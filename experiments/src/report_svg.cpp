// The report's plots as plain SVG 1.1 (no scripts, no external fonts), so a
// browser, rsvg-convert and a Markdown viewer all draw them the same.
#include "report.hpp"

#include "gdl/xml_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gdl::experiments::report {

namespace {

constexpr double kWidth = 760, kHeight = 330;
constexpr double kLeft = 70, kRight = 20, kTop = 44, kBottom = 56;

// Colour-blind-safe (ColorBrewer Dark2); the 1994 mode is always orange and
// the improved one always green, whatever order they come in.
std::string colour(const std::string& series, std::size_t index) {
    if (series == "1994") return "#d95f02";
    if (series == "improved") return "#1b9e77";
    static const char* more[] = {"#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d"};
    return more[index % 5];
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

std::string tick_label(double v, double step) {
    char buf[32];
    int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// A step of 1, 2 or 5 times a power of ten giving about five ticks.
double nice_step(double span) {
    if (!(span > 0)) return 1;
    double raw = span / 5, mag = std::pow(10, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * mag) return m * mag;
    return 10 * mag;
}

struct Axis {
    double lo = 0, hi = 1, step = 1;
    double to_y(double v) const {
        return kTop + (kHeight - kTop - kBottom) * (1 - (v - lo) / (hi - lo));
    }
    double to_x(double v) const { return kLeft + (kWidth - kLeft - kRight) * (v - lo) / (hi - lo); }
};

Axis axis_for(double lo, double hi) {
    Axis a;
    if (hi <= lo) hi = lo + 1;
    a.step = nice_step(hi - lo);
    a.lo = std::floor(lo / a.step) * a.step;
    a.hi = std::ceil(hi / a.step) * a.step;
    if (a.hi <= a.lo) a.hi = a.lo + a.step;
    return a;
}

std::string header(const std::string& title) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" +
           num(kHeight) + "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) +
           "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n"
           "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
           "<text x=\"" +
           num(kLeft) + "\" y=\"20\" font-size=\"15\" font-weight=\"bold\">" + xml_escape(title) +
           "</text>\n";
}

std::string y_axis(const Axis& a, const std::string& label) {
    std::string s;
    for (double v = a.lo; v <= a.hi + a.step * 1e-6; v += a.step) {
        double y = a.to_y(v);
        s += "<line x1=\"" + num(kLeft) + "\" x2=\"" + num(kWidth - kRight) + "\" y1=\"" + num(y) +
             "\" y2=\"" + num(y) + "\" stroke=\"#e4e4e4\"/>\n";
        s += "<text x=\"" + num(kLeft - 6) + "\" y=\"" + num(y + 4) + "\" text-anchor=\"end\">" +
             tick_label(v, a.step) + "</text>\n";
    }
    double mid = (kTop + kHeight - kBottom) / 2;
    s += "<text transform=\"translate(16," + num(mid) + ") rotate(-90)\" text-anchor=\"middle\">" +
         xml_escape(label) + "</text>\n";
    s += "<line x1=\"" + num(kLeft) + "\" x2=\"" + num(kLeft) + "\" y1=\"" + num(kTop) +
         "\" y2=\"" + num(kHeight - kBottom) + "\" stroke=\"#444\"/>\n";
    return s;
}

std::string legend(const std::vector<std::string>& series) {
    std::string s;
    double x = kWidth - kRight - 110.0 * static_cast<double>(series.size());
    for (std::size_t i = 0; i < series.size(); ++i) {
        double xi = x + 110.0 * static_cast<double>(i);
        s += "<rect x=\"" + num(xi) + "\" y=\"10\" width=\"12\" height=\"12\" fill=\"" +
             colour(series[i], i) + "\"/><text x=\"" + num(xi + 17) + "\" y=\"20\">" +
             xml_escape(series[i]) + "</text>\n";
    }
    return s;
}

// A fixed spread of dots across a box (golden-ratio steps), so the same
// results always draw the same picture.
double jitter(std::size_t i) {
    double f = std::fmod(static_cast<double>(i) * 0.6180339887, 1.0);
    return f - 0.5;
}

}  // namespace

std::string xml_escape(const std::string& s) { return xml_escaped(s); }

Quartiles quartiles(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    auto at = [&](double q) {
        double pos = q * static_cast<double>(v.size() - 1);
        std::size_t i = static_cast<std::size_t>(pos);
        double f = pos - static_cast<double>(i);
        return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
    };
    return {v.front(), at(0.25), at(0.5), at(0.75), v.back()};
}

std::string box_plot(const std::string& title, const std::string& y_label, const Grouped& g) {
    double lo = 0, hi = 0;
    for (const auto& [key, vals] : g.values)
        for (double v : vals) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    Axis a = axis_for(lo, hi);
    std::string s = header(title) + legend(g.series) + y_axis(a, y_label);
    double plot_w = kWidth - kLeft - kRight;
    double group_w = plot_w / static_cast<double>(std::max<std::size_t>(1, g.groups.size()));
    double box_w = std::min(
        60.0, group_w * 0.7 / static_cast<double>(std::max<std::size_t>(1, g.series.size())));
    for (std::size_t gi = 0; gi < g.groups.size(); ++gi) {
        double centre = kLeft + group_w * (static_cast<double>(gi) + 0.5);
        s += "<text x=\"" + num(centre) + "\" y=\"" + num(kHeight - kBottom + 18) +
             "\" text-anchor=\"middle\">" + xml_escape(g.groups[gi]) + "</text>\n";
        for (std::size_t si = 0; si < g.series.size(); ++si) {
            auto it = g.values.find({g.groups[gi], g.series[si]});
            if (it == g.values.end() || it->second.empty()) continue;
            double x =
                centre +
                box_w * (static_cast<double>(si) - 0.5 * static_cast<double>(g.series.size() - 1)) *
                    1.15;
            std::string c = colour(g.series[si], si);
            Quartiles q = quartiles(it->second);
            s += "<line x1=\"" + num(x) + "\" x2=\"" + num(x) + "\" y1=\"" + num(a.to_y(q.min)) +
                 "\" y2=\"" + num(a.to_y(q.max)) + "\" stroke=\"" + c + "\"/>\n";
            s += "<rect x=\"" + num(x - box_w / 2) + "\" y=\"" + num(a.to_y(q.q3)) + "\" width=\"" +
                 num(box_w) + "\" height=\"" + num(std::max(1.0, a.to_y(q.q1) - a.to_y(q.q3))) +
                 "\" fill=\"" + c + "\" fill-opacity=\"0.18\" stroke=\"" + c + "\"/>\n";
            s += "<line x1=\"" + num(x - box_w / 2) + "\" x2=\"" + num(x + box_w / 2) + "\" y1=\"" +
                 num(a.to_y(q.median)) + "\" y2=\"" + num(a.to_y(q.median)) + "\" stroke=\"" + c +
                 "\" stroke-width=\"2.5\"/>\n";
            for (std::size_t i = 0; i < it->second.size(); ++i)
                s += "<circle cx=\"" + num(x + jitter(i) * box_w * 0.7) + "\" cy=\"" +
                     num(a.to_y(it->second[i])) + "\" r=\"3\" fill=\"" + c +
                     "\" fill-opacity=\"0.85\"/>\n";
        }
    }
    return s + "</svg>\n";
}

std::string scatter_plot(const std::string& title, const std::string& x_label,
                         const std::string& y_label, const std::vector<Point>& points,
                         const std::vector<std::string>& series) {
    double hi = 0;
    for (const Point& p : points) hi = std::max({hi, p.x, p.y});
    Axis a = axis_for(0, hi);
    std::string s = header(title) + legend(series) + y_axis(a, y_label);
    for (double v = a.lo; v <= a.hi + a.step * 1e-6; v += a.step)
        s += "<text x=\"" + num(a.to_x(v)) + "\" y=\"" + num(kHeight - kBottom + 18) +
             "\" text-anchor=\"middle\">" + tick_label(v, a.step) + "</text>\n";
    s += "<text x=\"" + num((kLeft + kWidth - kRight) / 2) + "\" y=\"" + num(kHeight - 14) +
         "\" text-anchor=\"middle\">" + xml_escape(x_label) + "</text>\n";
    s += "<line x1=\"" + num(a.to_x(a.lo)) + "\" y1=\"" + num(a.to_y(a.lo)) + "\" x2=\"" +
         num(a.to_x(a.hi)) + "\" y2=\"" + num(a.to_y(a.hi)) +
         "\" stroke=\"#888\" stroke-dasharray=\"5,4\"/>\n";
    s += "<text x=\"" + num(a.to_x(a.hi) - 4) + "\" y=\"" + num(a.to_y(a.hi) + 16) +
         "\" text-anchor=\"end\" fill=\"#666\">achieved = commanded</text>\n";
    // X and Y share one range, so the dashed diagonal is where they are equal.
    // Runs of one commanded distance share an x: each mode is moved a few
    // pixels to its own side, and each run within it a little more, so the
    // modes do not hide each other.
    std::vector<std::size_t> count(series.size() + 1, 0);
    for (const Point& p : points) {
        std::size_t si = static_cast<std::size_t>(
            std::find(series.begin(), series.end(), p.series) - series.begin());
        double dodge =
            6.0 * (static_cast<double>(si) - 0.5 * static_cast<double>(series.size() - 1)) +
            4.0 * jitter(count[si]++);
        s += "<circle cx=\"" + num(a.to_x(p.x) + dodge) + "\" cy=\"" + num(a.to_y(p.y)) +
             "\" r=\"3.5\" fill=\"" + colour(p.series, si) + "\" fill-opacity=\"0.75\"/>\n";
    }
    return s + "</svg>\n";
}

}  // namespace gdl::experiments::report
