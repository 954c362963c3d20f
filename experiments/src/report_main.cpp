// `aquasim report DIR -o REPORT.html|REPORT.md`: the sweep's comparisons —
// foot placement modes side by side per world, distance achieved against
// commanded, IK failures, frames per second — as plots and small tables.
#include "report.hpp"
#include "sweep_engine.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <set>

namespace gdl::experiments {

namespace {

using namespace report;
namespace fs = std::filesystem;

constexpr double kMaxSpeed = 33.33;  // cm/s, MAX_SPEED of robot_globals.h

struct Figure {
    std::string name, title, caption, svg;  // svg empty: `caption` says why
};

struct Document {
    std::string title;
    std::vector<std::string> blocks;  // Markdown-ish: "## h", "P text", "F index", "T table"
};

// Fewer decimals as values grow: 0.014 cm, 1.55 cm, 15.8 degrees, 6132 frames/s.
std::string fmt(double v) {
    double a = std::fabs(v);
    int decimals = a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : 3;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// The placement modes in the order a reader expects them: 1994 first.
std::vector<std::string> series_of(const Table& t) {
    std::vector<std::string> s;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        std::string p = t.at(r, "placement");
        if (p.empty()) p = "improved";  // aquasim's default
        if (std::find(s.begin(), s.end(), p) == s.end()) s.push_back(p);
    }
    std::stable_sort(s.begin(), s.end(), [](const std::string& a, const std::string& b) {
        return (a == "1994") > (b == "1994");
    });
    return s;
}

// The values of `column` (worlds, gaits) in the order the sweep ran them.
// `physics_world` is empty for the runs MuJoCo did not follow: not a group.
std::vector<std::string> values_of(const Table& t, const std::string& column = "world") {
    std::vector<std::string> w;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const std::string& v = t.at(r, column);
        if (v.empty() && column == "physics_world") continue;
        if (std::find(w.begin(), w.end(), v) == w.end()) w.push_back(v);
    }
    return w;
}

std::string placement(const Table& t, std::size_t r) {
    const std::string& p = t.at(r, "placement");
    return p.empty() ? "improved" : p;
}

Grouped group(const Table& t, const std::string& column, const std::string& by = "world") {
    Grouped g;
    g.groups = values_of(t, by);
    g.series = series_of(t);
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        if (t.at(r, "status") != "ok") continue;
        if (auto v = t.number(r, column)) g.values[{t.at(r, by), placement(t, r)}].push_back(*v);
    }
    return g;
}

Figure box(const Table& t, const std::string& name, const std::string& column,
           const std::string& title, const std::string& unit, const std::string& by = "world") {
    Figure f{name, title, "", ""};
    if (t.column(column) < 0) {
        f.caption = "results.csv has no column `" + column + "`.";
        return f;
    }
    f.svg = box_plot(title, unit, group(t, column, by));
    f.caption = "Each dot is one run (`" + column +
                "`); boxes span the quartiles, the thick line is "
                "the median, whiskers reach the extremes.";
    return f;
}

// Median of each column per world (or gait) and placement, modes side by side.
std::string side_by_side(const Table& t,
                         const std::vector<std::pair<std::string, std::string>>& cols,
                         const std::string& by = "world") {
    std::vector<std::string> series = series_of(t);
    std::string md = "| " + by + " |";
    std::string rule = "|---|";
    for (const auto& [col, label] : cols)
        for (const std::string& s : series) {
            md += " " + label + " " + s + " |";
            rule += "---:|";
        }
    md += "\n" + rule + "\n";
    for (const std::string& w : values_of(t, by)) {
        md += "| " + (w.empty() ? std::string("(default)") : w) + " |";
        for (const auto& [col, label] : cols) {
            Grouped g = group(t, col, by);
            for (const std::string& s : series) {
                auto it = g.values.find({w, s});
                md += " " +
                      (it == g.values.end() || it->second.empty()
                           ? std::string("–")
                           : fmt(quartiles(it->second).median)) +
                      " |";
            }
        }
        md += "\n";
    }
    return md;
}

// What the run was asked to walk: its speed (aquasim's default 0.6) of
// MAX_SPEED for its duration, unless the summary says itself.
std::optional<double> commanded_cm(const Table& t, std::size_t r) {
    if (auto c = t.number(r, "commanded_distance_cm")) return c;
    auto dur = t.number(r, "duration") ? t.number(r, "duration") : t.number(r, "duration_s");
    if (!dur) return std::nullopt;
    return t.number(r, "speed").value_or(0.6) * kMaxSpeed * *dur;
}

// A column `achieved_over_commanded` for the distance table.
void add_distance_ratio(Table& t) {
    t.columns.push_back("achieved_over_commanded");
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        auto got = t.number(r, "distance_cm");
        auto want = commanded_cm(t, r);
        t.rows[r].push_back(got && want && *want > 0 ? fmt(*got / *want) : "");
    }
}

Figure distance(const Table& t) {
    Figure f{"distance", "Distance achieved against commanded", "", ""};
    if (t.column("distance_cm") < 0) {
        f.caption = "results.csv has no column `distance_cm`.";
        return f;
    }
    std::vector<Point> pts;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        if (t.at(r, "status") != "ok") continue;
        auto got = t.number(r, "distance_cm");
        auto commanded = commanded_cm(t, r);
        if (got && commanded) pts.push_back({*commanded, *got, placement(t, r)});
    }
    f.svg =
        scatter_plot(f.title + " (cm)", "commanded: speed x MAX_SPEED (33.33 cm/s) x duration, cm",
                     "achieved distance_cm", pts, series_of(t));
    f.caption =
        "A dot per run, the modes moved a few pixels apart where they share a commanded "
        "distance; the robot starts at rest and accelerates, so short runs fall below the "
        "diagonal.";
    return f;
}

std::string failures(const Table& t) {
    std::string md;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        if (t.at(r, "status") == "ok") continue;
        std::string err = t.at(r, "error");
        std::replace(err.begin(), err.end(), '\n', ' ');
        std::replace(err.begin(), err.end(), '|', '/');
        md += "| " + t.at(r, "index") + " | " + t.at(r, "id") + " | " + t.at(r, "status") + " | " +
              err + " |\n";
    }
    return md.empty() ? "" : "| run | id | status | error |\n|---:|---|---|---|\n" + md;
}

std::string html_table(const std::string& md) {
    std::string out = "<table>\n";
    std::size_t row = 0, pos = 0;
    while (pos < md.size()) {
        std::size_t end = md.find('\n', pos);
        std::string line = md.substr(pos, end - pos);
        pos = end == std::string::npos ? md.size() : end + 1;
        if (row++ == 1) continue;  // the |---| rule
        const char* cell = row == 1 ? "th" : "td";
        out += "<tr>";
        std::size_t a = 1;
        while (a < line.size()) {
            std::size_t b = line.find('|', a);
            if (b == std::string::npos) break;
            std::string c = line.substr(a, b - a);
            c.erase(0, c.find_first_not_of(' '));
            c.erase(c.find_last_not_of(' ') + 1);
            out += std::string("<") + cell + ">" + xml_escape(c) + "</" + cell + ">";
            a = b + 1;
        }
        out += "</tr>\n";
    }
    return out + "</table>\n";
}

// Columns for the physics section: `physics_world`, each world with its
// medium ("slope, water"), and `physics_load_ratio`, the mean normal force
// over the robot's weight less buoyancy (1: the pads bear the robot).
void add_physics_columns(Table& t) {
    t.columns.push_back("physics_world");
    t.columns.push_back("physics_load_ratio");
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const std::string medium = t.at(r, "physics_medium");
        auto force = t.number(r, "physics_mean_normal_force_n");
        auto mass = t.number(r, "physics_mass_kg");
        auto buoyancy = t.number(r, "physics_buoyancy_n");
        const double weight = mass ? *mass * 9.81 - buoyancy.value_or(0) : 0;
        t.rows[r].push_back(medium.empty() ? "" : t.at(r, "world") + ", " + medium);
        t.rows[r].push_back(force && weight > 0 ? fmt(*force / weight) : "");
    }
}

bool has_physics(const Table& t) {
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        if (!t.at(r, "physics_medium").empty()) return true;
    return false;
}

struct ReportOptions {
    std::string dir, output;
};

int write_report(const ReportOptions& o) {
    Table t = read_csv(o.dir + "/results.csv");
    add_distance_ratio(t);
    add_physics_columns(t);
    for (const char* c : {"world", "status", "id", "index"})
        if (t.column(c) < 0)
            throw Error(o.dir + "/results.csv: error: no column '" + c +
                        "' (not a sweep's results)");
    std::size_t ok = 0;
    for (std::size_t r = 0; r < t.rows.size(); ++r) ok += t.at(r, "status") == "ok";
    std::string name;
    try {
        name = sweep::read_plan(o.dir).name;
    } catch (const Error&) {  // results.csv alone is enough for a report
        name = fs::absolute(o.dir).lexically_normal().filename().string();
    }

    std::vector<Figure> figs = {
        box(t, "penetration", "penetration_cm_p95", "p95 penetration by placement mode", "cm"),
        box(t, "gap", "gap_cm_p95", "p95 gap by placement mode", "cm"),
        box(t, "orientation", "orientation_error_deg_p95",
            "p95 orientation error by placement mode", "degrees"),
        distance(t),
        box(t, "ik", "ik_failures", "IK failures per run", "count"),
        box(t, "fps", "frames_per_second", "Simulated frames per second of wall time", "frames/s"),
        box(t, "collisions", "collisions_robot_terrain", "Terrain collisions per run", "count"),
        box(t, "self_collisions", "collisions_self", "Self collisions per run", "count"),
        box(t, "slip", "physics_foot_slip_cm_p95", "p95 pad slip in stance under MuJoCo", "cm",
            "physics_world"),
        box(t, "load", "physics_load_ratio", "Normal force over net weight under MuJoCo", "ratio",
            "physics_world")};
    const std::vector<std::pair<std::string, std::string>> p95 = {
        {"penetration_cm_p95", "pen."},
        {"gap_cm_p95", "gap"},
        {"orientation_error_deg_p95", "orient."}};
    std::string placement_table = side_by_side(t, p95);
    std::string fail = failures(t);
    std::string intro = std::to_string(t.rows.size()) + " runs over " +
                        std::to_string(values_of(t).size()) + " worlds, " + std::to_string(ok) +
                        " ok, " + std::to_string(t.rows.size() - ok) +
                        " failed or missing. Figures from `" + o.dir + "/results.csv`.";

    bool html = o.output.size() > 5 && o.output.compare(o.output.size() - 5, 5, ".html") == 0;
    fs::path out = o.output;
    std::string doc;
    auto section = [&](const std::string& h) {
        doc += html ? "<h2>" + xml_escape(h) + "</h2>\n" : "\n## " + h + "\n\n";
    };
    // Captions mark names as `code`: Markdown keeps them, HTML gets <code>.
    auto inline_html = [](const std::string& p) {
        std::string html_text, e = xml_escape(p);
        bool open = false;
        for (char c : e) {
            if (c != '`') {
                html_text += c;
                continue;
            }
            html_text += open ? "</code>" : "<code>";
            open = !open;
        }
        return html_text;
    };
    auto para = [&](const std::string& p) {
        doc += html ? "<p>" + inline_html(p) + "</p>\n" : p + "\n\n";
    };
    auto table = [&](const std::string& md) { doc += html ? html_table(md) : md + "\n"; };
    auto figure = [&](const Figure& f) {
        if (f.svg.empty()) return para(f.title + ": " + f.caption);
        if (html) {
            doc += "<figure>\n" + f.svg + "<figcaption>" + inline_html(f.caption) +
                   "</figcaption></figure>\n";
        } else {
            std::string file = out.stem().string() + "-" + f.name + ".svg";
            sweep::write_atomic((out.parent_path() / file).string(), f.svg);
            doc += "![" + f.title + "](" + file + ")\n\n" + f.caption + "\n\n";
        }
    };
    std::string title = "Sweep report: " + name;
    if (html)
        doc =
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
            xml_escape(title) +
            "</title>\n<style>body{font-family:DejaVu "
            "Sans,Arial,sans-serif;max-width:800px;margin:2em auto;"
            "color:#222}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;"
            "padding:3px 8px;text-align:right}td:first-child,th:first-child{text-align:left}"
            "figure{margin:1em 0}figcaption{color:#555;font-size:90%}</style></head><body>\n<h1>" +
            xml_escape(title) + "</h1>\n";
    else
        doc = "# " + title + "\n\n";
    para(intro);
    section("Foot placement: 1994 against improved");
    para(
        "Medians over each world's runs of the per-run p95 figures (cm, cm, degrees); "
        "lower is better.");
    table(placement_table);
    for (std::size_t i = 0; i < 3; ++i) figure(figs[i]);
    if (t.column("gait") >= 0) {
        para("The same medians by gait, over all worlds:");
        table(side_by_side(t, p95, "gait"));
    }
    section("Distance");
    para("Medians of distance_cm over the commanded distance, per world and placement mode.");
    table(side_by_side(t, {{"achieved_over_commanded", "achieved/commanded"}}));
    figure(figs[3]);
    section("IK failures");
    figure(figs[4]);
    section("Collisions");
    if (t.column("collisions_robot_terrain") >= 0) {
        para(
            "Medians per world and placement mode of the collisions each run counted (a pair "
            "of parts, or a part and the terrain, coming into contact) and of the least "
            "clearance to the terrain (cm) of a part that is not a stance pad.");
        table(side_by_side(t, {{"collisions_robot_terrain", "terrain"},
                               {"collisions_self", "self"},
                               {"clearance_cm_terrain_min", "clearance"}}));
        figure(figs[6]);
        figure(figs[7]);
    } else {
        para("The runs checked no collisions (`--collisions off`).");
    }
    section("Physics");
    if (has_physics(t)) {
        para(
            "Medians per world, medium and placement mode of the runs followed by MuJoCo "
            "(`physics = \"mujoco\"`): the p95 of each pad's slip in stance (cm), the mean "
            "total normal force (N) and that force over the robot's weight less buoyancy, the "
            "p95 body path error against the kinematic body (cm), and the frames where the "
            "static-stability margin was positive while the robot tipped or a pad slid "
            "(physics/README.md). Lower slip is better.");
        table(side_by_side(
            t, {{"physics_foot_slip_cm_p95", "slip"}, {"physics_mean_normal_force_n", "force"}},
            "physics_world"));
        table(side_by_side(t,
                           {{"physics_load_ratio", "load"},
                            {"physics_body_path_error_cm_p95", "path"},
                            {"physics_margin_disagreement_frames", "disagree"}},
                           "physics_world"));
        figure(figs[8]);
        figure(figs[9]);
    } else {
        para("No run was followed by MuJoCo (`physics` not set, or `off`).");
    }
    section("Speed of the simulation");
    figure(figs[5]);
    if (!fail.empty()) {
        section("Failed runs");
        table(fail);
    }
    if (html) doc += "</body></html>\n";
    sweep::write_atomic(o.output, doc);
    return sweep::kOk;
}

}  // namespace

int report_main(int argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "report") == 0) {
        argv[1] = argv[0];
        --argc;
        ++argv;
    }
    ReportOptions o;
    CLI::App app{
        "aquasim report: plots and tables of a sweep's results (DIR/results.csv): p95\n"
        "penetration, gap and orientation error by placement mode per world, distance\n"
        "achieved against commanded, IK failures, frames per second.\n\n"
        "  aquasim report DIR -o REPORT.html     one file, plots inline (SVG)\n"
        "  aquasim report DIR -o REPORT.md       SVG files beside it (REPORT-*.svg)\n",
        "aquasim report"};
    app.add_option("DIR", o.dir, "a sweep directory (aquasim sweep -o DIR)")->required();
    app.add_option("-o,--output", o.output, "the report, .html or .md")->required();
    app.footer("Exit codes: 0 written, 1 usage, 2 no or broken results.csv, 3 cannot write");
    try {
        app.parse(argc, argv);
        auto ext = fs::path(o.output).extension().string();
        if (ext != ".html" && ext != ".md")
            throw CLI::ValidationError("-o", "the report is .html or .md, not '" + o.output + "'");
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? sweep::kOk : sweep::kUsage;
    }
    try {
        return write_report(o);
    } catch (const sweep::OutputError& e) {
        std::cerr << "aquasim report: " << e.what() << "\n";
        return sweep::kOutput;
    } catch (const Error& e) {
        std::cerr << "aquasim report: " << e.what() << "\n";
        return sweep::kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "aquasim report: internal error: " << e.what() << "\n";
        return sweep::kInternal;
    }
}

}  // namespace gdl::experiments
