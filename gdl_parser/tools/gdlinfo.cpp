// gdlinfo: what a user asks first about an NPSGDL2 model. Reads the options
// into gdl::InfoSettings and calls gdl::print_info.
#include "gdl/command_line.hpp"
#include "gdl/huge_pages.hpp"
#include "gdl/commands.hpp"
#include "gdl/imageio.hpp"

int main(int argc, char** argv) {
    gdl::use_huge_pages(argv);
    gdl::InfoSettings s;
    s.images = &gdl::osg_image_reader();
    CLI::App app{
        "gdlinfo: summarize NPSGDL2 model files (primitives, vertices, triangles,\n"
        "groups, materials, textures, bounds, warnings).\n\n"
        "Exit status: 0 success, 1 usage error, 2 the input has an error\n"
        "(or warnings, with --werror), 4 internal error. Diagnostics go to\n"
        "standard error as path:line:column: error: message."};
    app.add_option("files", s.inputs,
                   "NPSGDL2 files, loaded in one session; or one .assembly file (its rest posture)")
        ->required();
    gdl::add_include_option(app, s.include_dirs);
    app.add_option("-l,--library", s.libraries,
                   "definitions file (materials, textures) loaded first (repeatable)")
        ->allow_extra_args(false);
    app.add_flag("--json", s.json, "print the report as JSON");
    app.add_flag("--werror", s.werror, "treat warnings as errors (exit 2)");
    app.add_option("--max-warnings", s.max_warnings,
                   "print at most this many warnings (0: all; the count is always given)")
        ->capture_default_str();
    return gdl::run_tool("gdlinfo", app, argc, argv, [&] { return gdl::print_info(s); });
}
