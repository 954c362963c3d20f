// gdlview: look at NPSGDL2 models, assemblies and their conversions.
#include "gdl/viewer/gdlview.hpp"
#include "gdl/viewer/render.hpp"

#include "gdl/command_line.hpp"
#include "gdl/huge_pages.hpp"

#include <cstdio>

int main(int argc, char** argv) {
    gdl::use_huge_pages(argv);
    gdl::viewer::GdlviewSettings s;
    std::string size;
    bool faithful = false;
    CLI::App app{
        "gdlview: look at NPSGDL2 models (.gdl), assemblies (.assembly) and their conversions\n"
        "(.glb/.gltf through assimp; .obj, .osgb and the rest through OpenSceneGraph)."};
    app.add_option("files", s.files,
                   "Models to show (overlaid, or side by side with --side-by-side)")
        ->required();
    app.add_option("--library", s.sources.libraries,
                   "Definition file loaded before each .gdl (repeatable)")
        ->allow_extra_args(false);
    app.add_option("-I,--include", s.sources.include_dirs,
                   "Directory searched for units and textures (repeatable)")
        ->allow_extra_args(false);
    app.add_flag("--side-by-side", s.side_by_side,
                 "Space the files along X instead of overlaying them");
    app.add_option("--screenshot", s.screenshot,
                   "Render one frame off-screen to this PNG and exit");
    app.add_option("--size", size, "Window or screenshot size WxH (default 1280x720)");
    app.add_flag("--keep-order", faithful, "The 1994 grouping: a new group at every state change");
    app.add_flag("-q,--quiet", s.quiet, "No warnings");
    std::string pick;
    app.add_flag("--fog", s.fog, "Start with fog on");
    app.add_option("--pick", pick,
                   "X,Y: pick the face at this window pixel (y up) before the first frame; "
                   "prints it and highlights it (with --screenshot too)");
    app.add_option("--frames", s.frames,
                   "Draw N frames after the first in the window, print the frame rate, exit")
        ->check(CLI::PositiveNumber);
    app.footer(
        std::string("Keys:\n") + gdl::viewer::gdlview_keys() +
        "\nExit status: 0 ok, 1 usage, 2 bad input, 3 screenshot not written, 4 internal error,\n"
        "6 no OpenGL display (headless: xvfb-run -a -s \"-screen 0 1280x720x24\" gdlview ...).");
    return gdl::run_tool("gdlview", app, argc, argv, [&] {
        if (!size.empty()) gdl::viewer::parse_size(size, s.width, s.height);
        if (!pick.empty()) {
            if (std::sscanf(pick.c_str(), "%f,%f", &s.pick_x, &s.pick_y) != 2)
                throw gdl::UsageError("--pick wants X,Y, e.g. 640,360, got '" + pick + "'");
            s.pick = true;
        }
        s.sources.build.merge_groups = !faithful;
        return gdl::ExitCode(gdl::viewer::run_gdlview(s));
    });
}
