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
        std::uint32_t upto =
            std::min<std::uint32_t>(d.caret ? d.caret - 1 : 0, std::uint32_t(d.source_line.size()));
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
    if (d.severity == Severity::Warning) ++warnings_;
    if (on_report) on_report(d);
    if (list_.size() < kKept)
        list_.push_back(std::move(d));
    else
        ++dropped_;
}

bool Diagnostics::wanted(Severity s) const {
    return s == Severity::Error || list_.size() < kKept || (on_report && (!wants || wants(s)));
}

void Diagnostics::skip(Severity s) {
    if (s == Severity::Warning) ++warnings_;
    ++dropped_;
    if (on_skipped) on_skipped(s);
}

void Diagnostics::pass_to(Diagnostics& to) {
    on_report = [&to](const Diagnostic& d) { to.report(d); };
    wants = [&to](Severity s) { return to.wanted(s); };
    on_skipped = [&to](Severity s) { to.skip(s); };
}

void DiagnosticPrinter::operator()(const Diagnostic& d) {
    if (shows(d.severity)) {
        ++shown_;
        print_(format(d));
    } else {
        ++held_back_;
    }
}

void DiagnosticPrinter::attach(Diagnostics& d) {
    d.on_report = std::ref(*this);
    d.wants = [this](Severity s) { return shows(s); };
    d.on_skipped = [this](Severity s) { skip(s); };
}

std::string DiagnosticPrinter::summary(const std::string& tool) const {
    if (held_back_ == 0) return {};
    return tool + ": " + std::to_string(held_back_) + " more warning" +
           (held_back_ == 1 ? "" : "s") + " not shown (--max-warnings 0 shows all)";
}

}  // namespace gdl
