// The exit status of every program of the project, and the one wrapper each
// program's main runs its work through, so that one kind of failure gives
// one number and one shape of message whichever program meets it. The
// README's exit-status table lists the same codes.
//
// A program's main reads its options into a settings struct and hands the
// rest to run_tool (gdl/command_line.hpp does both for a CLI11 program):
//
//     return gdl::run_tool("gdlview", app, argc, argv, [&] { return gdl::view(settings); });
#pragma once

#include "gdl/diagnostics.hpp"

#include <functional>
#include <iosfwd>
#include <string_view>

namespace gdl {

enum class ExitCode : int {
    Ok = 0,            // success (--help too); warnings do not change it unless --werror
    Usage = 1,         // bad options or arguments
    BadInput = 2,      // an input could not be read or has an error (--werror: a warning)
    OutputFailed = 3,  // an output could not be written; nothing is left half-written
    Internal = 4,      // a bug: an exception the program did not expect
    NotCanonical = 5,  // gdlfmt --check: a file is not canonically formatted
    NoDisplay = 6,     // gdlview, aquasim's window: no OpenGL display could be opened
};

// A command line the option parser took but the program cannot run as asked
// (an input that must stand alone given with others). run_tool prints
// "TOOL: error: WHAT" and returns ExitCode::Usage.
class UsageError : public Error {
public:
    using Error::Error;
};

// OpenGL could not be started: no X display, or no GLX on it (gdlview,
// aquasim's window and screenshots). run_tool prints "TOOL: error: WHAT" and
// returns ExitCode::NoDisplay.
class DisplayError : public Error {
public:
    using Error::Error;
};

// Runs `work` and returns its ExitCode as the number main returns. What
// `work` throws is printed to `err` (one line, or a diagnostic with its
// source line and caret) and mapped as every program maps it:
//   ParseError            its diagnostic as is              -> BadInput
//   OutputError           "TOOL: error: WHAT"               -> OutputFailed
//   UsageError            "TOOL: error: WHAT"               -> Usage
//   DisplayError          "TOOL: error: WHAT"               -> NoDisplay
//   any other gdl::Error  "TOOL: error: WHAT"               -> BadInput
//   anything else         "TOOL: internal error: WHAT"      -> Internal
// (OutputError is declared in gdl/output_file.hpp.) A program that goes on
// past a failed file (a batch) catches per file itself and returns the code.
// Never throws.
int run_tool(std::string_view tool, const std::function<ExitCode()>& work,
             std::ostream& err) noexcept;
// The same, printing to standard error.
int run_tool(std::string_view tool, const std::function<ExitCode()>& work) noexcept;

}  // namespace gdl
