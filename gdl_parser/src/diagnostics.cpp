#include "gdl/diagnostics.hpp"

#include <algorithm>

namespace gdl {

std::string format(const Diagnostic& d) {
    std::string out;
    if (!d.file.empty()) {
        out += d.file;
        if (d.line) {
            out += ':' + std::to_string(d.line);
            if (d.column) out += ':' + std::to_string(d.column);
        }
        out += ": ";
    }
    switch (d.severity) {
    case Severity::Error: out += "error: "; break;
    case Severity::Warning: out += "warning: "; break;
    case Severity::Note: out += "note: "; break;
    }
    out += d.message;
    if (d.line && !d.source_line.empty()) {
        out += "\n  ";
        // Tabs stay tabs under the caret so it lines up in any tab width.
        std::string caret;
        std::uint32_t upto = std::min<std::uint32_t>(d.caret ? d.caret - 1 : 0,
                                                     std::uint32_t(d.source_line.size()));
        for (std::uint32_t i = 0; i < upto; ++i) {
            char c = d.source_line[i];
            out += (static_cast<unsigned char>(c) < 0x20 && c != '\t') ? ' ' : c;
            caret += c == '\t' ? '\t' : ' ';
        }
        for (std::size_t i = upto; i < d.source_line.size(); ++i) {
            char c = d.source_line[i];
            out += (static_cast<unsigned char>(c) < 0x20 && c != '\t') ? ' ' : c;
        }
        out += "\n  " + caret + '^';
    }
    return out;
}

void Diagnostics::report(Diagnostic d) {
    if (on_report) on_report(d);
    list_.push_back(std::move(d));
}

std::size_t Diagnostics::warning_count() const {
    return std::size_t(std::count_if(list_.begin(), list_.end(), [](const Diagnostic& d) {
        return d.severity == Severity::Warning;
    }));
}

}  // namespace gdl
