// What the benchmark programs measure with: process CPU time, wall time,
// medians of rounds, the peak resident set, and the one rule for a ratio of
// measured figures (header-only, bench/ only).
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

namespace gdl::bench {

inline double cpu_now() {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

inline double wall_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// The median of the rounds: robust to a round that another job slowed.
inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;
}

// The step of a clock: a time below it reads as nothing, not as zero.
inline double clock_resolution(clockid_t clock) {
    timespec ts{};
    clock_getres(clock, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
inline double cpu_resolution() { return clock_resolution(CLOCK_PROCESS_CPUTIME_ID); }
// std::chrono::steady_clock is CLOCK_MONOTONIC in libstdc++.
inline double wall_resolution() { return clock_resolution(CLOCK_MONOTONIC); }

// num / den, or nothing ("not measurable") when den is below `resolution`,
// the step of the clock that measured it; a numerator read by the same clock
// (num_resolution < 0, the default; 0 for a count) is not measurable below it
// either, since it only bounds the ratio. bench/benchkit/measure.py's ratio()
// is the same rule for bench/run: every division by a measured figure in
// bench/ goes through one of the two.
inline std::optional<double> ratio(double num, double den, double resolution,
                                   double num_resolution = -1) {
    if (num_resolution < 0) num_resolution = resolution;
    if (!std::isfinite(num) || !std::isfinite(den) || den == 0 || std::abs(den) < resolution ||
        std::abs(num) < num_resolution)
        return std::nullopt;
    return num / den;
}

inline const char* const kNotMeasurable = "not measurable";

// A BENCH_JSON target {"name", "value", "target", "pass"}: a value that was
// not measurable is null, with "status": "not measurable", and does not pass.
template <typename Json>
Json target(const std::string& name, std::optional<double> value, const std::string& op,
            double bound) {
    char shown[64];
    std::snprintf(shown, sizeof shown, "%s %g", op.c_str(), bound);
    Json t = {{"name", name}, {"value", nullptr}, {"target", shown}, {"pass", false}};
    if (!value) {
        t["status"] = kNotMeasurable;
        return t;
    }
    t["value"] = *value;
    t["pass"] = op == ">=" ? *value >= bound : *value <= bound;
    return t;
}

// A measured value for the JSON: the number, or null when not measurable.
template <typename Json>
Json measured(std::optional<double> value) {
    return value ? Json(*value) : Json(nullptr);
}

}  // namespace gdl::bench
