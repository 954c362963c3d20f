// Reading results.csv back (RFC 4180 quoting, as sweep_results.cpp writes it).
#include "gdl/diagnostics.hpp"
#include "report.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace gdl::experiments::report {

int Table::column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name) return static_cast<int>(i);
    return -1;
}

const std::string& Table::at(std::size_t row, const std::string& name) const {
    static const std::string empty;
    int c = column(name);
    if (c < 0 || static_cast<std::size_t>(c) >= rows[row].size()) return empty;
    return rows[row][static_cast<std::size_t>(c)];
}

std::optional<double> Table::number(std::size_t row, const std::string& name) const {
    const std::string& s = at(row, name);
    if (s.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(s.c_str(), &end);
    if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

Table read_csv(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": error: cannot read it (is this a sweep directory?)");
    std::ostringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();

    Table t;
    std::vector<std::string> record;
    std::string field;
    bool quoted = false, any = false;
    std::size_t line = 1, record_line = 1;
    auto end_record = [&] {
        record.push_back(field);
        field.clear();
        if (t.columns.empty()) {
            t.columns = record;
        } else if (record.size() != t.columns.size()) {
            throw Error(path + ":" + std::to_string(record_line) +
                        ": error: " + std::to_string(record.size()) + " fields, the header has " +
                        std::to_string(t.columns.size()));
        } else {
            t.rows.push_back(record);
        }
        record.clear();
        any = false;
        record_line = line;
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                if (c == '\n') ++line;
                field += c;
            }
            continue;
        }
        if (c == '"') {
            quoted = true;
            any = true;
        } else if (c == ',') {
            record.push_back(field);
            field.clear();
            any = true;
        } else if (c == '\n') {
            ++line;
            end_record();
        } else if (c != '\r') {
            field += c;
            any = true;
        }
    }
    if (quoted)
        throw Error(path + ":" + std::to_string(record_line) + ": error: an unclosed quote");
    if (any) end_record();
    if (t.columns.empty()) throw Error(path + ": error: empty (no header row)");
    return t;
}

}  // namespace gdl::experiments::report
