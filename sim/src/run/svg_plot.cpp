// aquasim --plot: one SVG of a run: the gait diagram, the feet's heights
// against the terrain under them, and the static stability margin, on one
// time axis.
#include "gdl/sim/headless.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gdl::sim {
namespace {

constexpr double kWidth = 1200, kLeft = 90, kRight = 30;
constexpr double kPlotW = kWidth - kLeft - kRight;
const char* const kColours[6] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
}

std::string text(double x, double y, const std::string& s, const char* anchor = "start",
                 int size = 13, const char* extra = "") {
    return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + std::to_string(size) +
           "\" text-anchor=\"" + anchor + "\" " + extra + ">" + s + "</text>\n";
}

// A "nice" tick step for a range: 1, 2 or 5 times a power of ten.
double tick_step(double range, int ticks) {
    double raw = range / std::max(1, ticks);
    double p = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-12))));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10 * p;
}

struct Panel {
    double top, height, lo, hi;
    double y(double v) const { return top + height - (v - lo) / (hi - lo) * height; }
};

std::string axes(const Panel& p, double t_end, const std::string& label, const std::string& unit) {
    std::string s;
    s += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(p.top) + "\" width=\"" + num(kPlotW) +
         "\" height=\"" + num(p.height) + "\" fill=\"none\" stroke=\"#444\"/>\n";
    double step = tick_step(p.hi - p.lo, 5);
    for (double v = std::ceil(p.lo / step) * step; v <= p.hi + 1e-9; v += step) {
        s += "<line x1=\"" + num(kLeft) + "\" x2=\"" + num(kLeft + kPlotW) + "\" y1=\"" +
             num(p.y(v)) + "\" y2=\"" + num(p.y(v)) + "\" stroke=\"#ddd\"/>\n";
        s += text(kLeft - 6, p.y(v) + 4, num(v), "end", 11);
    }
    double ts = tick_step(t_end, 12);
    for (double t = 0; t <= t_end + 1e-9; t += ts) {
        double x = kLeft + t / t_end * kPlotW;
        s += "<line x1=\"" + num(x) + "\" x2=\"" + num(x) + "\" y1=\"" + num(p.top + p.height) +
             "\" y2=\"" + num(p.top + p.height + 4) + "\" stroke=\"#444\"/>\n";
        s += text(x, p.top + p.height + 16, num(t), "middle", 11);
    }
    s += text(kLeft, p.top - 8, label, "start", 14, "font-weight=\"bold\"");
    s += text(kLeft + kPlotW, p.top - 8, unit, "end", 11);
    return s;
}

}  // namespace

std::string svg_plot(const std::vector<PlotSample>& samples, const std::string& title) {
    const double t_end = samples.empty() ? 1.0 : std::max(samples.back().t, 1e-3);
    auto X = [&](double t) { return kLeft + t / t_end * kPlotW; };
    // Thin the polylines to about two points per pixel column.
    const std::size_t stride = std::max<std::size_t>(1, samples.size() / std::size_t(2 * kPlotW));

    double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo, mlo = 0, mhi = 10;
    for (const PlotSample& s : samples) {
        for (int l = 0; l < 6; ++l) {
            for (double v : {s.foot_y[std::size_t(l)], s.ground_y[std::size_t(l)]})
                if (std::isfinite(v)) ylo = std::min(ylo, v), yhi = std::max(yhi, v);
        }
        if (std::isfinite(s.margin_cm))
            mlo = std::min(mlo, s.margin_cm), mhi = std::max(mhi, s.margin_cm);
    }
    if (!std::isfinite(ylo)) ylo = 0, yhi = 1;
    double pad = std::max(2.0, 0.05 * (yhi - ylo));
    ylo -= pad, yhi += pad;
    mhi += 0.05 * (mhi - mlo);

    const Panel gait{70, 6 * 22, 0, 6}, heights{270, 360, ylo, yhi}, margin{700, 200, mlo, mhi};
    const double height = margin.top + margin.height + 50;
    std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) +
                      "\" height=\"" + num(height) + "\" viewBox=\"0 0 " + num(kWidth) + " " +
                      num(height) + "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg += text(kWidth / 2, 28, title, "middle", 17, "font-weight=\"bold\"");

    // Gait diagram: a bar where the foot is on the ground.
    svg += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(gait.top) + "\" width=\"" + num(kPlotW) +
           "\" height=\"" + num(gait.height) + "\" fill=\"none\" stroke=\"#444\"/>\n";
    svg += text(kLeft, gait.top - 8, "Gait diagram (bar: foot on the ground)", "start", 14,
                "font-weight=\"bold\"");
    for (int l = 0; l < 6; ++l) {
        double row = gait.top + l * 22;
        svg += text(kLeft - 8, row + 15, "foot " + std::to_string(l + 1), "end", 12,
                    ("fill=\"" + std::string(kColours[l]) + "\"").c_str());
        std::size_t i = 0;
        while (i < samples.size()) {
            if (!samples[i].contact[std::size_t(l)]) {
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j + 1 < samples.size() && samples[j + 1].contact[std::size_t(l)]) ++j;
            double x0 = X(i == 0 ? 0 : samples[i].t - (samples[i].t - samples[i - 1].t)),
                   x1 = X(samples[j].t);
            svg += "<rect x=\"" + num(x0) + "\" y=\"" + num(row + 4) + "\" width=\"" +
                   num(std::max(0.5, x1 - x0)) + "\" height=\"14\" fill=\"" + kColours[l] +
                   "\"/>\n";
            i = j + 1;
        }
    }
    double ts = tick_step(t_end, 12);
    for (double t = 0; t <= t_end + 1e-9; t += ts)
        svg += text(X(t), gait.top + gait.height + 16, num(t), "middle", 11);

    // Foot heights (solid) over the terrain under each foot (dotted).
    svg += axes(heights, t_end, "Foot heights (solid) and the terrain under each foot (dotted)",
                "y, cm");
    for (int l = 0; l < 6; ++l) {
        for (int kind = 0; kind < 2; ++kind) {
            std::string pts;
            auto flush = [&] {
                if (pts.empty()) return;
                svg += "<polyline fill=\"none\" stroke=\"" + std::string(kColours[l]) +
                       "\" stroke-width=\"" + (kind == 0 ? "1.6" : "1.2") + "\"" +
                       (kind == 1 ? " stroke-dasharray=\"2,3\"" : "") + " points=\"" + pts +
                       "\"/>\n";
                pts.clear();
            };
            for (std::size_t i = 0; i < samples.size(); i += stride) {
                double v = kind == 0 ? samples[i].foot_y[std::size_t(l)]
                                     : samples[i].ground_y[std::size_t(l)];
                if (!std::isfinite(v)) {
                    flush();
                    continue;
                }
                pts += num(X(samples[i].t)) + "," + num(heights.y(v)) + " ";
            }
            flush();
        }
        svg += text(kLeft + 10 + l * 80, heights.top + 18, "foot " + std::to_string(l + 1), "start",
                    12, ("fill=\"" + std::string(kColours[l]) + "\"").c_str());
    }
    svg += text(
        20, heights.top + heights.height / 2, "height (cm)", "middle", 12,
        ("transform=\"rotate(-90 20 " + num(heights.top + heights.height / 2) + ")\"").c_str());

    // Stability margin, with its zero line (below it the centre of mass is
    // outside the support polygon).
    svg += axes(margin, t_end,
                "Static stability margin (centre of mass to the support polygon's edge)", "cm");
    svg += "<line x1=\"" + num(kLeft) + "\" x2=\"" + num(kLeft + kPlotW) + "\" y1=\"" +
           num(margin.y(0)) + "\" y2=\"" + num(margin.y(0)) +
           "\" stroke=\"#000\" stroke-dasharray=\"5,3\"/>\n";
    std::string pts;
    for (std::size_t i = 0; i < samples.size(); i += stride)
        if (std::isfinite(samples[i].margin_cm))
            pts += num(X(samples[i].t)) + "," + num(margin.y(samples[i].margin_cm)) + " ";
    svg +=
        "<polyline fill=\"none\" stroke=\"#222\" stroke-width=\"1.5\" points=\"" + pts + "\"/>\n";
    svg += text(kLeft + kPlotW / 2, margin.top + margin.height + 36, "time (s)", "middle", 13);
    svg += "</svg>\n";
    return svg;
}

}  // namespace gdl::sim
