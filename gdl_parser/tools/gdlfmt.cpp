// gdlfmt: formats NPSGDL2 files canonically (see gdl/printer.hpp). Reads the
// options into gdl::FormatSettings and calls gdl::format_files.
#include "gdl/command_line.hpp"
#include "gdl/huge_pages.hpp"
#include "gdl/commands.hpp"

int main(int argc, char** argv) {
    gdl::use_huge_pages(argv);
    gdl::FormatSettings s;
    CLI::App app{
        "gdlfmt: format NPSGDL2 files canonically (lower-case keywords, one command\n"
        "and one vertex per line, indentation by matrix stack depth, exact numbers;\n"
        "comments kept). Prints to standard output unless -i or --check.\n\n"
        "Exit status: 0 success, 1 usage error, 2 an input cannot be read or has a\n"
        "syntax error, 3 a file could not be written, 4 internal error,\n"
        "5 --check found a file not formatted."};
    app.add_option("files", s.inputs, "NPSGDL2 files")->required();
    app.add_flag("-i,--in-place", s.in_place, "rewrite the files in place (atomically)");
    app.add_flag("--check", s.check, "only report files that are not canonically formatted");
    return gdl::run_tool("gdlfmt", app, argc, argv, [&] { return gdl::format_files(s); });
}
