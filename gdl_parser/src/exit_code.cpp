#include "gdl/exit_code.hpp"

#include "gdl/output_file.hpp"

#include <exception>
#include <iostream>
#include <string>

namespace gdl {
namespace {

// One line each: a failed write of the message itself must not throw out of
// a noexcept function, so the stream's state is all that changes.
void say(std::ostream& err, std::string_view tool, const char* kind, const char* what) {
    try {
        err << tool << ": " << kind << ": " << what << std::endl;
    } catch (...) {}
}

}  // namespace

int run_tool(std::string_view tool, const std::function<ExitCode()>& work,
             std::ostream& err) noexcept {
    try {
        return int(work());
    } catch (const ParseError& e) {
        try {
            err << e.what() << std::endl;  // `path:line:col: error: ...`, the line and a caret
        } catch (...) {}
        return int(ExitCode::BadInput);
    } catch (const OutputError& e) {
        say(err, tool, "error", e.what());
        return int(ExitCode::OutputFailed);
    } catch (const UsageError& e) {
        say(err, tool, "error", e.what());
        return int(ExitCode::Usage);
    } catch (const DisplayError& e) {
        say(err, tool, "error", e.what());
        return int(ExitCode::NoDisplay);
    } catch (const Error& e) {
        say(err, tool, "error", e.what());
        return int(ExitCode::BadInput);
    } catch (const std::exception& e) {
        say(err, tool, "internal error", e.what());
        return int(ExitCode::Internal);
    } catch (...) {
        say(err, tool, "internal error", "an exception that is not a std::exception");
        return int(ExitCode::Internal);
    }
}

int run_tool(std::string_view tool, const std::function<ExitCode()>& work) noexcept {
    return run_tool(tool, work, std::cerr);
}

}  // namespace gdl
