// gdlview: model inspection. The program's main only fills GdlviewSettings
// and calls run_gdlview.
#pragma once

#include "gdl/viewer/model_loader.hpp"

#include <string>
#include <vector>

namespace gdl::viewer {

struct GdlviewSettings {
    std::vector<std::string> files;
    ModelSources sources;
    bool side_by_side = false;  // files spaced along X instead of overlaid
    std::string screenshot;     // non-empty: render one frame off-screen, write it, exit
    int width = 1280, height = 720;
    bool quiet = false;  // no warnings
    int frames =
        0;  // > 0: draw this many frames after the first in the window, print the rate, exit
    bool fog = false;   // start with fog on
    bool pick = false;  // pick at (pick_x, pick_y) before the first frame (window pixels, y up)
    float pick_x = 0, pick_y = 0;
};

// The keys, as `h` shows them and --help prints them.
const char* gdlview_keys();

// Returns 0, or the window's own status. Throws what gdl::run_tool maps to
// gdlview's exit codes: ParseError or gdl::Error for a bad input (2),
// OutputError when the screenshot cannot be written (3), DisplayError when
// no OpenGL display opens (6); anything else is an internal error.
int run_gdlview(const GdlviewSettings&);

}  // namespace gdl::viewer
