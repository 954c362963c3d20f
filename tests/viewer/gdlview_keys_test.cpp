// gdlview's window keys: real osgGA key events through the handlers gdlview
// installs (setup_gdlview_view: OSG's StateSetManipulator for w, t, l and
// the Inspector for the rest), on a pbuffer of the test's Xvfb, and what the
// window then shows.
#include "support.hpp"

#include "inspector.hpp"

#include "gdl/viewer/model_loader.hpp"
#include "gdl/viewer/render.hpp"

#include <catch2/catch.hpp>
#include <osgViewer/Viewer>

#include <string>
#include <vector>

namespace gv = gdl::viewer;
using namespace gdl::viewer::test;

namespace {

constexpr int kWidth = 320, kHeight = 240;

// gdlview's window, as run_window sets it up, on a pbuffer.
class GdlviewWindow {
public:
    explicit GdlviewWindow(const std::vector<std::string>& files) {
        ensure_display();
        settings_.width = kWidth;
        settings_.height = kHeight;
        settings_.sources.libraries = {"models/aquarobot/materials.gdl",
                                       "models/aquarobot/textures.gdl"};
        for (const std::string& f : files) {
            models_.push_back(gv::load_model(f, settings_.sources));
            root_->addChild(models_.back().node.get());
        }
        viewer_.setThreadingModel(osgViewer::Viewer::SingleThreaded);
        gc_ = gv::make_context(kWidth, kHeight, true);
        inspector_ = gv::setup_gdlview_view(viewer_, gc_.get(), root_.get(), models_, settings_);
        REQUIRE(realize_for_grabs(viewer_));
    }
    ~GdlviewWindow() { viewer_.setSceneData(nullptr); }

    void press(int key) { press_key(viewer_, key); }
    gdl::Image picture() { return grab_frame(viewer_); }
    std::string message() { return drawn_text(inspector_->hud(), gv::Hud::Block::BottomLeft); }
    gv::Inspector& inspector() { return *inspector_; }

private:
    gv::GdlviewSettings settings_;
    std::vector<gv::LoadedModel> models_;
    osg::ref_ptr<osg::Group> root_ = new osg::Group;
    osg::ref_ptr<osg::GraphicsContext> gc_;
    osgViewer::Viewer viewer_;
    osg::ref_ptr<gv::Inspector> inspector_;
};

const std::uint8_t* pixel(const gdl::Image& im, int x, int y) {
    return &im.pixels[(std::size_t(y) * std::size_t(im.width) + std::size_t(x)) * 3];
}

// Pixels of the model: not the background (the screenshots' clear colour).
std::size_t model_pixels(const gdl::Image& im) {
    const osg::Vec4 clear = gv::Snapshot{}.clear;
    std::size_t n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            const std::uint8_t* p = pixel(im, x, y);
            bool background = true;
            for (int c = 0; c < 3; ++c)
                background = background && std::abs(p[c] - clear[c] * 255.f) <= 2.f;
            n += !background;
        }
    return n;
}

// Pixels in a colour of `r, g, b` (within 30 each).
std::size_t pixels_like(const gdl::Image& im, int r, int g, int b) {
    std::size_t n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            const std::uint8_t* p = pixel(im, x, y);
            n += std::abs(p[0] - r) <= 30 && std::abs(p[1] - g) <= 30 && std::abs(p[2] - b) <= 30;
        }
    return n;
}

// The floor's mean red minus blue on a patch of sand in front of the steps:
// the sand texture's tan, or the plain material's grey.
double sand_tint(const gdl::Image& im) {
    double sum = 0;
    int n = 0;
    for (int y = 90; y < 115; ++y)
        for (int x = 150; x < 230; ++x, ++n) sum += pixel(im, x, y)[0] - pixel(im, x, y)[2];
    return sum / n;
}

// The picture above the HUD's message line (its bottom quarter cut off).
gdl::Image above_message(const gdl::Image& im) {
    gdl::Image out = im;
    const std::size_t row = std::size_t(im.width) * 3, cut = std::size_t(im.height / 4);
    out.height = im.height - int(cut);
    out.pixels.assign(im.pixels.begin() + std::ptrdiff_t(cut * row), im.pixels.end());
    return out;
}

}  // namespace

TEST_CASE("w draws the faces as lines, then points, then filled again") {
    GdlviewWindow w({"models/aquarobot/upper_leg_lodh.gdl"});
    const std::size_t filled = model_pixels(w.picture());
    REQUIRE(filled > std::size_t(kWidth * kHeight / 20));
    w.press('w');
    const std::size_t lines = model_pixels(w.picture());
    CHECK(lines < filled * 3 / 4);
    w.press('w');
    const std::size_t points = model_pixels(w.picture());
    CHECK(points < lines);
    w.press('w');
    CHECK(model_pixels(w.picture()) == filled);
}

TEST_CASE("l turns the lighting off and on") {
    GdlviewWindow w({"models/aquarobot/upper_leg_lodh.gdl"});
    const gdl::Image lit = w.picture();
    const std::size_t model = model_pixels(lit);
    w.press('l');
    const gdl::Image unlit = w.picture();
    CHECK(differing_pixels(lit, unlit) > model / 4);
    w.press('l');
    CHECK(differing_pixels(lit, w.picture()) == 0);
}

TEST_CASE("t turns the terrain's textures off and on") {
    GdlviewWindow w({"models/terrain/world.gdl"});
    const double textured = sand_tint(w.picture());
    w.press('t');
    CHECK(sand_tint(w.picture()) < 0.7 * textured);
    w.press('t');
    CHECK(sand_tint(w.picture()) == Approx(textured));
}

TEST_CASE("f fades the far side into fog and back, and says so") {
    GdlviewWindow w({"models/terrain/world.gdl"});
    const gdl::Image clear = w.picture();
    CHECK_FALSE(w.inspector().fog());
    w.press('f');
    CHECK(w.inspector().fog());
    CHECK(w.message() == "fog on");
    CHECK(differing_pixels(above_message(clear), above_message(w.picture())) >
          std::size_t(kWidth * kHeight / 10));
    w.press('f');
    CHECK(w.message() == "fog off");
    CHECK(differing_pixels(above_message(clear), above_message(w.picture())) == 0);
}

TEST_CASE("n draws the normals in cyan, x the bounding boxes in yellow") {
    GdlviewWindow w({"models/aquarobot/upper_leg_lodh.gdl"});
    CHECK(pixels_like(w.picture(), 51, 230, 255) == 0);
    w.press('n');
    CHECK(pixels_like(w.picture(), 51, 230, 255) > 50);
    w.press('n');
    CHECK(pixels_like(w.picture(), 51, 230, 255) == 0);
    CHECK(pixels_like(w.picture(), 255, 217, 25) == 0);
    w.press('x');
    CHECK(pixels_like(w.picture(), 255, 217, 25) > 50);
}

TEST_CASE("d forces each level of detail in turn, then the file's ranges again") {
    GdlviewWindow w({"models/aquarobot/aquarobot.assembly"});
    w.press('d');
    CHECK(w.message() == "level of detail: 0 (most detailed)");
    w.press('d');
    CHECK(w.message() == "level of detail: 1");
    w.press('d');
    CHECK(w.message() == "level of detail: automatic (the file's ranges)");
}

TEST_CASE("s shows the model's statistics, h the keys") {
    GdlviewWindow w({"models/aquarobot/upper_leg_lodh.gdl"});
    gv::Hud& hud = w.inspector().hud();
    using Block = gv::Hud::Block;
    CHECK(hud.drawn(Block::TopLeft) == nullptr);
    w.press('s');
    REQUIRE(hud.drawn(Block::TopLeft) != nullptr);
    CHECK(drawn_text(hud, Block::TopLeft).find("triangles") != std::string::npos);
    w.press('s');
    CHECK(hud.drawn(Block::TopLeft) == nullptr);
    w.press('h');
    REQUIRE(hud.drawn(Block::Center) != nullptr);
    CHECK(drawn_text(hud, Block::Center).find("wireframe") != std::string::npos);
}
