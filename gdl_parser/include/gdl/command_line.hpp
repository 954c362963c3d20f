// The main of a CLI11 program in one call: parse the command line, then run
// the work through gdl::run_tool (gdl/exit_code.hpp). Header-only, so that
// gdl_parser itself does not depend on CLI11: a program including this links
// CLI11::CLI11.
#pragma once

#include "gdl/exit_code.hpp"
#include "gdl/version.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace gdl {

// Parses `argv` with `app` (whose options write into the program's settings)
// and runs `work`. --help prints the help and returns ExitCode::Ok, and so
// does --version, which prints "TOOL VERSION" (gdl/version.hpp); an option
// CLI11 rejects (unknown, missing, failing its check, or a CLI::ParseError
// from an app callback) prints CLI11's message and returns ExitCode::Usage.
// `work` runs only after a successful parse; what it throws is mapped as
// run_tool documents.
inline int run_tool(std::string_view tool, CLI::App& app, int argc, char** argv,
                    const std::function<ExitCode()>& work) noexcept {
    return run_tool(tool, [&]() {
        if (!app.get_option_no_throw("--version"))
            app.set_version_flag("--version", std::string(tool) + " " + version());
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
            return app.exit(e) == 0 ? ExitCode::Ok : ExitCode::Usage;  // prints help or the error
        }
        return work();
    });
}

// `-I,--include DIR`, repeatable: the directories searched for loadunit files
// and texture images (gdl::LoadOptions::include_dirs), as every program that
// loads models takes them.
inline CLI::Option* add_include_option(CLI::App& app, std::vector<std::string>& dirs) {
    return app
        .add_option("-I,--include", dirs,
                    "directory searched for loadunit files and texture images (repeatable)")
        ->allow_extra_args(false);
}

}  // namespace gdl
