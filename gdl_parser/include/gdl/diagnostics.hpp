// Diagnostics in a compiler's shape, and the parser's exception hierarchy.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gdl {

enum class Severity { Note, Warning, Error };

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string file;          // as opened; empty when there is no file (e.g. an option)
    std::uint32_t line = 0;    // 1-based; 0 when the message is about the file as a whole
    std::uint32_t column = 0;  // 1-based, in bytes
    std::string message;
    std::string source_line;  // the text of `line` (a window of it when long)
    std::uint32_t caret = 0;  // 1-based position of the column within source_line
};

// `path:line:col: error: message`, then the source line and a caret under the
// column (both omitted when unknown). No trailing newline.
std::string format(const Diagnostic&);

// Base of everything the gdl libraries throw on bad input or failed I/O.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A diagnosed error in an input file. what() is the formatted diagnostic.
class ParseError : public Error {
public:
    explicit ParseError(Diagnostic d) : Error(format(d)), diag_(std::move(d)) {}
    const Diagnostic& diagnostic() const { return diag_; }
    const std::string& file() const { return diag_.file; }
    std::uint32_t line() const { return diag_.line; }
    std::uint32_t column() const { return diag_.column; }
    const std::string& message() const { return diag_.message; }

private:
    Diagnostic diag_;
};

// Collects the warnings (and notes) of a loading session; errors are thrown as
// ParseError. When `on_report` is set, each diagnostic is also passed to it as
// it is made (the command-line tools print them as they come). A file can
// make millions of warnings (a terrain of non-planar polygons): the first
// `kKept` are kept in all(), the rest only counted.
class Diagnostics {
public:
    static constexpr std::size_t kKept = 10000;
    std::function<void(const Diagnostic&)> on_report;
    // Set beside on_report by a consumer that uses only some diagnostics in
    // full (a DiagnosticPrinter past its limit): whether it would use one of
    // this severity now. A diagnostic it would not use, with no room left in
    // all(), need not be built (wanted()); it then reaches `on_skipped`, with
    // only its severity, instead of on_report. Set both or neither.
    std::function<bool(Severity)> wants;
    std::function<void(Severity)> on_skipped;
    void report(Diagnostic d);
    // Whether a diagnostic of this severity made now would be kept in all()
    // or used by on_report. One that makes millions of them (a terrain of
    // non-planar polygons) asks first, and skip()s one that would not: it is
    // counted as report() would count it, without its text and source line.
    bool wanted(Severity s) const;
    void skip(Severity s);
    // Sets on_report, wants and on_skipped to pass every diagnostic on to
    // `to` as it is made (`to` must outlive this).
    void pass_to(Diagnostics& to);
    const std::vector<Diagnostic>& all() const { return list_; }
    std::size_t warning_count() const { return warnings_; }  // every one, kept or not
    std::size_t dropped() const { return dropped_; }         // reported but not in all()

private:
    std::vector<Diagnostic> list_;
    std::size_t warnings_ = 0, dropped_ = 0;
};

// Prints diagnostics as they come, up to a limit, then counts the rest; the
// command-line tools use it so that a flood of warnings stays readable.
class DiagnosticPrinter {
public:
    DiagnosticPrinter(std::function<void(const std::string&)> print, std::size_t limit)
        : print_(std::move(print)), limit_(limit) {}
    void operator()(const Diagnostic& d);
    // Whether it would still print one of this severity; one it would not
    // can be counted with skip() instead (Diagnostics::wants, on_skipped).
    bool shows(Severity s) const { return limit_ == 0 || shown_ < limit_ || s == Severity::Error; }
    void skip(Severity) { ++held_back_; }
    // Makes `d`'s reports go to this printer (it must outlive `d`).
    void attach(Diagnostics& d);
    // "N more warnings not shown", or empty when none were held back.
    std::string summary(const std::string& tool) const;
    std::size_t held_back() const { return held_back_; }

private:
    std::function<void(const std::string&)> print_;
    std::size_t limit_, shown_ = 0, held_back_ = 0;
};

}  // namespace gdl
