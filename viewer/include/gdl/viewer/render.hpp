// Windows, off-screen frames and pictures: what gdlview's --screenshot, its
// `p` key, the screenshot tests and aquasim's --screenshot share.
#pragma once

#include "gdl/diagnostics.hpp"
#include "gdl/exit_code.hpp"
#include "gdl/image.hpp"
#include "gdl/output_file.hpp"

#include <osg/BoundingSphere>
#include <osg/Camera>
#include <osg/GraphicsContext>
#include <osg/Node>

#include <functional>
#include <optional>
#include <string>

namespace osgViewer {
class Viewer;
}

namespace gdl::viewer {

// OpenGL could not be started (gdl/exit_code.hpp); a picture could not be
// written (gdl/output_file.hpp). gdl::run_tool maps both to their exit codes.
using gdl::DisplayError;
using gdl::OutputError;

// A camera placement: where gdlview's trackball starts and screenshots look from.
struct ViewPoint {
    osg::Vec3d eye, center, up;
};
// Y-up models (GDL's axes) seen from the front, right and above, far enough
// that the bounding sphere fills the height of a `fovy_deg` view.
ViewPoint home_view(const osg::BoundingSphere&, double fovy_deg = 30.0);

// The light a model without `setlight` is shown under: GL light 0,
// directional from above, in front and to the right, in world coordinates
// (a headlight leaves a floor seen at a grazing angle nearly black), and a
// light model ambient of 0.3. The builder numbers the file's own lights
// from 1, so a scene holding both stays within OpenGL's eight.
osg::ref_ptr<osg::Node> default_light();

// A graphics context on $DISPLAY: a pbuffer (no window manager needed, for
// screenshots) or a window. Throws DisplayError naming the display.
osg::ref_ptr<osg::GraphicsContext> make_context(int width, int height, bool pbuffer,
                                                const std::string& title = "gdlview");

struct Snapshot {
    int width = 1280, height = 720;
    double fovy_deg = 30.0;
    std::optional<ViewPoint> view;  // default: home_view of the scene's bound
    bool default_light = true;      // false when the scene brings its own lights
    osg::Vec4 clear{0.18f, 0.2f, 0.24f, 1.f};
    int frames = 1;  // frames drawn before the one read back
    // Called once the view is set up, before any frame (to pick, to add an
    // overlay under `extra`, which is drawn with the scene).
    std::function<void(osgViewer::Viewer&, osg::Group& extra)> prepare;
};

// Renders `scene` off-screen and reads the frame back (row 0 at the bottom,
// RGB). Throws DisplayError when no context can be made.
Image render_offscreen(osg::Node* scene, const Snapshot&);

// Asks Mesa's llvmpipe for its "brilinear" filter (GALLIVM_PERF=brilinear)
// unless the environment already sets GALLIVM_PERF. Where trilinear always
// blends the two nearest mipmap levels, brilinear blends them only near the
// middle between them and takes the nearer level's bilinear sample
// elsewhere (at most 4/255 apart on the walk). aquasim's window and
// --screenshot use it: the walk's sand is trilinear from the bottom edge to
// the top, and llvmpipe's second level is most of its cost. A GPU driver
// ignores it.
// `GALLIVM_PERF= aquasim` (set, empty) keeps the exact filter. Mesa reads
// the variable when its first context opens: call before make_context.
void prefer_brilinear_filtering();

// Draws the opaque drawables of `viewer`'s main camera smallest first (by
// bounding radius, drawables of one size in the scene's order), so that the
// ground, the largest, comes after what stands on it. llvmpipe tests depth
// before it shades a fragment and skips hidden ones; drawn first, a
// trilinear-textured floor is shaded under the robot, the rocks and the
// slabs too. Translucent bins keep their own order (back to front), and
// cameras below the main one (the HUD) theirs. Call after the viewer's
// camera has its renderer (any time after construction).
void draw_ground_last(osgViewer::Viewer& viewer);

// Reads a --size value "WxH" (each 16..16384) into width and height; throws
// gdl::UsageError naming the value otherwise. gdlview and aquasim take it.
void parse_size(const std::string& text, int& width, int& height);

// The --frames measurement of a realized viewer: one frame first (compiling
// VBOs and textures), then `frames` more as fast as they come, timed in wall
// and CPU time (all threads: llvmpipe rasterizes on several). Prints
// "TOOL: N frames at WxH in S s (cpu C s, M ms a frame): F frames/s".
void print_frame_rate(osgViewer::Viewer& viewer, int frames, int width, int height,
                      const char* tool);

// Reads the current frame of `camera` back after its next draw: attach, call
// viewer.frame(), then take().
class FrameGrab : public osg::Camera::DrawCallback {
public:
    void operator()(osg::RenderInfo&) const override;
    bool ready() const { return ready_; }
    Image take();

private:
    mutable Image image_;
    mutable bool ready_ = false;
};

// Writes `image` as a PNG through a temporary beside `path`, renamed over it
// once complete. Throws OutputError naming the path and the reason.
void write_png(const Image& image, const std::string& path);

}  // namespace gdl::viewer
