#include "frame_columns.hpp"

#include "gdl/sim/headless.hpp"

#include <pybind11/numpy.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace aquasim {

namespace py = pybind11;
using gdl::sim::FrameRecord;

namespace {

std::vector<std::string> header_names(bool collisions, const std::string& extra) {
    std::string h = gdl::sim::csv_header(collisions);
    h.insert(h.size() - 1, extra);
    std::vector<std::string> names;
    std::size_t from = 0;
    for (std::size_t i = 0; i <= h.size(); ++i)
        if (i == h.size() || h[i] == ',' || h[i] == '\n') {
            if (i > from) names.push_back(h.substr(from, i - from));
            from = i + 1;
        }
    return names;
}

bool integral(const char* a, const char* b) {
    if (a < b && *a == '-') ++a;
    if (a == b) return false;
    for (; a < b; ++a)
        if (*a < '0' || *a > '9') return false;
    return true;
}

struct Columns {
    std::vector<std::vector<double>> values;
    std::vector<bool> integer;
};

// One CSV row (as append_csv_row writes it) into the columns.
void read_row(const std::string& row, Columns& c) {
    const char* p = row.c_str();
    for (std::size_t k = 0; k < c.values.size(); ++k) {
        char* end = nullptr;
        const double v = std::strtod(p, &end);
        if (end == p || (*end != ',' && *end != '\n'))
            throw std::logic_error("frames(): column " + std::to_string(k + 1) +
                                   " of a CSV row is not a number: " + row);
        if (c.integer[k] && !integral(p, end)) c.integer[k] = false;
        c.values[k].push_back(v);
        p = end + 1;
    }
    if (*p != '\0') throw std::logic_error("frames(): a CSV row has more columns than the header");
}

}  // namespace

py::dict frame_columns(const std::vector<FrameRecord>& frames, const FrameRecord& sample,
                       bool collisions, const std::string& extra_header,
                       const std::vector<std::string>& extra, const std::string& extra_sample) {
    const std::vector<std::string> names = header_names(collisions, extra_header);
    Columns c;
    c.values.resize(names.size());
    c.integer.assign(names.size(), true);
    {
        py::gil_scoped_release nogil;
        std::string row;
        if (frames.empty()) {  // the columns' types still, from a row never logged
            gdl::sim::append_csv_row(row, sample);
            row.insert(row.size() - 1, extra_sample);
            read_row(row, c);
            for (auto& v : c.values) v.clear();
        }
        for (auto& v : c.values) v.reserve(frames.size());
        for (std::size_t i = 0; i < frames.size(); ++i) {
            row.clear();
            gdl::sim::append_csv_row(row, frames[i]);
            if (i < extra.size()) row.insert(row.size() - 1, extra[i]);
            read_row(row, c);
        }
    }
    py::dict out;
    for (std::size_t k = 0; k < names.size(); ++k) {
        const auto& v = c.values[k];
        if (c.integer[k]) {
            py::array_t<std::int64_t> a(py::ssize_t(v.size()));
            auto w = a.mutable_unchecked<1>();
            for (std::size_t i = 0; i < v.size(); ++i) w(py::ssize_t(i)) = std::int64_t(v[i]);
            out[py::str(names[k])] = a;
        } else {
            out[py::str(names[k])] = py::array_t<double>(py::ssize_t(v.size()), v.data());
        }
    }
    return out;
}

}  // namespace aquasim
