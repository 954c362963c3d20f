// Helpers of the viewer tests: an X server of their own, pictures compared
// with a tolerance, and the programs they run.
#pragma once

#include "gdl/image.hpp"
#include "gdl/viewer/overlays.hpp"

#include <string>

namespace osgViewer {
class Viewer;
}

namespace gdl::viewer::test {

// Starts Xvfb once per test process (DISPLAY set to it) and checks that an
// OpenGL context opens. If either fails, prints why and exits with 77,
// which CTest reports as skipped (SKIP_RETURN_CODE): only a machine where
// GL truly cannot start skips.
void ensure_display();

// Pixels of `a` with no pixel of `b` within one pixel (its 3x3
// neighbourhood) whose channels all lie within `tolerance`, and the same
// the other way round: a picture moved by one pixel differs nowhere, a
// missing part differs over its whole area.
std::size_t differing_pixels(const Image& a, const Image& b, int tolerance = 40);

// The picture moved right by dx and up by dy (edges repeat).
Image shifted(const Image& image, int dx, int dy);

// Reads tests/viewer/reference/NAME.png; with GDL_UPDATE_REFERENCES=1 set,
// first writes `rendered` there (to make or renew a reference).
Image reference(const std::string& name, const Image& rendered);

// Realizes a key test's view (its camera on a pbuffer context) drawing and
// reading the buffer grab_frame reads, and draws the first frame. False if
// it could not be realized.
bool realize_for_grabs(osgViewer::Viewer& viewer);
// A realized window of the key tests: a key pressed and released, then a
// frame drawn; the next frame as drawn (read back from its colour buffer).
void press_key(osgViewer::Viewer& viewer, int key);
Image grab_frame(osgViewer::Viewer& viewer);

// A HUD block's text as the next frame draws it ("" while it is hidden).
std::string drawn_text(const Hud& hud, Hud::Block block);

// Runs a shell command; returns its exit status (-1 if it did not exit).
int run(const std::string& command);
std::string quote(const std::string& s);
// A fresh scratch directory under the build tree.
std::string scratch_dir(const std::string& name);

}  // namespace gdl::viewer::test
