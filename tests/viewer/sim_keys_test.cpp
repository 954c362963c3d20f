// aquasim's window keys: real osgGA key events through the window's own
// handler (setup_sim_view: the view aquasim opens, here on a pbuffer of the
// test's Xvfb), and what the window then shows: the HUD's status line, the
// picture, the robot and the camera.
#include "support.hpp"

#include "sim_keys.hpp"
#include "sim_scene.hpp"

#include "gdl/viewer/render.hpp"

#include <catch2/catch.hpp>
#include <osg/ComputeBoundsVisitor>
#include <osg/MatrixTransform>
#include <osgUtil/SceneView>
#include <osgViewer/Renderer>
#include <osgViewer/Viewer>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>

namespace gv = gdl::viewer;
using namespace gdl::viewer::test;
using Key = osgGA::GUIEventAdapter::KeySymbol;

namespace {

constexpr int kWidth = 320, kHeight = 180;

// aquasim's window, as run_sim_window sets it up, on a pbuffer. Pictures
// need the single thread: with a draw thread, frame() returns before the
// frame is read back.
class SimWindow {
public:
    explicit SimWindow(
        osgViewer::ViewerBase::ThreadingModel threading = osgViewer::ViewerBase::SingleThreaded,
        const std::string& terrain = "") {
        ensure_display();
        gv::SimWindowSettings settings;
        if (!terrain.empty()) settings.sim.world = gdl::sim::WorldFiles{{terrain}, {}, {}, {}};
        settings.width = kWidth;
        settings.height = kHeight;
        settings.quiet = true;
        scene_ = std::make_unique<gv::SimScene>(settings);
        scene_->set_fog(false);
        viewer_.setThreadingModel(threading);
        gc_ = gv::make_context(kWidth, kHeight, true, "aquasim");
        gv::setup_sim_view(viewer_, *scene_, gc_.get(), kWidth, kHeight);
        REQUIRE(realize_for_grabs(viewer_));
    }
    ~SimWindow() {
        viewer_.stopThreading();
        viewer_.setSceneData(nullptr);
    }

    void press(int key) { press_key(viewer_, key); }
    // The HUD's status line, as on screen.
    std::string status() const { return drawn_text(scene_->hud(), gv::Hud::Block::BottomLeft); }
    bool status_says(const std::string& text) const {
        return status().find(text) != std::string::npos;
    }
    // Draws frames (the walk keeps to real time) until the body has moved
    // `cm` from where it was, or 30 s have passed.
    void walk(double cm) {
        const osg::Vec3d from = scene_->body_position();
        const osg::Timer_t start = osg::Timer::instance()->tick();
        while ((scene_->body_position() - from).length() < cm &&
               osg::Timer::instance()->delta_s(start, osg::Timer::instance()->tick()) < 30)
            viewer_.frame();
    }
    gdl::Image picture() { return grab_frame(viewer_); }
    // The world matrix of the robot's frame `name`, as drawn.
    osg::Matrixd world_matrix(const std::string& name) const {
        struct Find : osg::NodeVisitor {
            explicit Find(const std::string& n)
                : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), name(n) {}
            void apply(osg::MatrixTransform& t) override {
                if (!found && t.getName() == name) found = &t;
                traverse(t);
            }
            std::string name;
            osg::MatrixTransform* found = nullptr;
        } find(name);
        scene_->root()->accept(find);
        REQUIRE(find.found);
        return osg::computeLocalToWorld(find.found->getParentalNodePaths().at(0));
    }
    gv::SimScene& scene() { return *scene_; }
    osgViewer::Viewer& viewer() { return viewer_; }
    osgGA::TrackballManipulator& ball() {
        return *dynamic_cast<osgGA::TrackballManipulator*>(viewer_.getCameraManipulator());
    }

private:
    std::unique_ptr<gv::SimScene> scene_;
    osg::ref_ptr<osg::GraphicsContext> gc_;
    osgViewer::Viewer viewer_;
};

const std::uint8_t* pixel(const gdl::Image& im, int x, int y) {
    return &im.pixels[(std::size_t(y) * std::size_t(im.width) + std::size_t(x)) * 3];
}

double difference(const osg::Matrixd& a, const osg::Matrixd& b) {
    double d = 0;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(a(r, c) - b(r, c)));
    return d;
}

// Sum of |a pixel - its right neighbour| over the floor right of the robot,
// above the HUD (rows count from the bottom; the HUD's three lines take the
// lowest third): high with the sand texture, low without it.
double floor_detail(const gdl::Image& im) {
    double sum = 0;
    for (int y = im.height * 3 / 8; y < im.height / 2; ++y)
        for (int x = im.width * 5 / 8; x + 1 < im.width; ++x)
            for (int c = 0; c < 3; ++c)
                sum += std::abs(int(pixel(im, x, y)[c]) - int(pixel(im, x + 1, y)[c]));
    return sum;
}

// Pixels in the feet overlay's colours: yellow probes, red contact points.
std::size_t overlay_pixels(const gdl::Image& im) {
    std::size_t n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            const std::uint8_t* p = pixel(im, x, y);
            const bool yellow = p[0] > 235 && p[1] > 195 && p[1] < 235 && p[2] < 50;
            const bool red = p[0] > 235 && p[1] < 60 && p[2] < 60;
            n += yellow || red;
        }
    return n;
}

// Pixels in the collision warning's red (a lit part: red high, green and
// blue low).
std::size_t warning_pixels(const gdl::Image& im) {
    std::size_t n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            const std::uint8_t* p = pixel(im, x, y);
            n += p[0] > 150 && p[1] < 70 && p[2] < 60;
        }
    return n;
}

}  // namespace

TEST_CASE("Up and Down step the commanded speed by 20% and stop at 0 and 100%") {
    SimWindow w;
    CHECK(w.status_says("speed 60%"));
    w.press(Key::KEY_Up);
    CHECK(w.status_says("speed 80%"));
    w.press(Key::KEY_Up);
    CHECK(w.status_says("speed 100%"));
    w.press(Key::KEY_Up);
    CHECK(w.status_says("speed 100%"));
    for (int k = 0; k < 5; ++k) w.press(Key::KEY_Down);
    CHECK(w.status_says("speed 0%"));
    w.press(Key::KEY_Down);
    CHECK(w.status_says("speed 0%"));
    w.press(Key::KEY_Up);
    CHECK(w.status_says("speed 20%"));
}

TEST_CASE("Left and Right turn by 10 degrees per second") {
    SimWindow w;
    CHECK(w.status_says("turn 0 deg/s"));
    w.press(Key::KEY_Left);
    CHECK(w.status_says("turn 10 deg/s"));
    w.press(Key::KEY_Right);
    w.press(Key::KEY_Right);
    CHECK(w.status_says("turn -10 deg/s"));
}

TEST_CASE("g cycles the gait tripod, wave, ripple, tripod; m toggles the placement") {
    SimWindow w;
    CHECK(w.status_says("gait tripod"));
    w.press('g');
    CHECK(w.status_says("gait wave"));
    w.press('g');
    CHECK(w.status_says("gait ripple"));
    w.press('g');
    CHECK(w.status_says("gait tripod"));
    CHECK(w.status_says("placement improved"));
    w.press('m');
    CHECK(w.status_says("placement 1994"));
    w.press('m');
    CHECK(w.status_says("placement improved"));
}

TEST_CASE("r puts the walking robot back at rest at the start, time 0") {
    SimWindow w;
    const osg::Vec3d start = w.scene().body_position();
    w.walk(10);
    REQUIRE((w.scene().body_position() - start).length() >= 10);
    CHECK_FALSE(w.status_says("t 0.0 s"));
    w.press('r');
    CHECK(w.status_says("t 0.0 s"));
    CHECK((w.scene().body_position() - start).length() < 1e-6);
}

TEST_CASE("q/a, w/s, e/d move the camera boom's three joints, each key back undoing its pair") {
    SimWindow w;
    for (int k = 0; k < 3; ++k) w.press(Key::KEY_Down);  // stand still: only the boom moves
    REQUIRE(w.status_says("speed 0%"));
    w.press('r');
    // The camera at the end of the boom: link 2's pose in the world.
    const osg::Matrixd rest = w.world_matrix("link2");
    for (auto [more, less] : {std::pair{'q', 'a'}, std::pair{'w', 's'}, std::pair{'e', 'd'}}) {
        INFO("keys " << more << " / " << less);
        w.press(more);
        CHECK(difference(w.world_matrix("link2"), rest) > 0.05);
        w.press(less);
        CHECK(difference(w.world_matrix("link2"), rest) < 1e-4);
    }
}

TEST_CASE("F3 turns the underwater look on and off") {
    SimWindow w;
    const gdl::Image clear = w.picture();
    CHECK_FALSE(w.scene().fog());
    w.press(Key::KEY_F3);
    CHECK(w.scene().fog());
    const gdl::Image fog = w.picture();
    // The sky corner takes the water's colour, and most of the picture changes.
    const std::uint8_t* sky = pixel(fog, kWidth - 2, kHeight - 2);
    const osg::Vec4 water = w.scene().clear_color();
    CHECK(std::abs(sky[0] - water.r() * 255) < 3);
    CHECK(std::abs(sky[2] - water.b() * 255) < 3);
    CHECK(differing_pixels(clear, fog) > std::size_t(kWidth * kHeight / 3));
    w.press(Key::KEY_F3);
    CHECK_FALSE(w.scene().fog());
    CHECK(differing_pixels(clear, w.picture()) < std::size_t(kWidth * kHeight / 10));
}

TEST_CASE("back faces are culled, as the 1994 simulation did, until b turns it off") {
    // A floor wound clockwise seen from above: its back is what the camera
    // sees, and is not drawn; the floor wound as NPSGDL2 says looks the same
    // either way.
    const std::string dir = scratch_dir("viewer/culling");
    const std::string down = dir + "/floor_down.gdl", up = dir + "/floor_up.gdl";
    std::ofstream(down) << "polygon 4 normal 0 -1 0\n  -2000 0 -2000  2000 0 -2000"
                           "  2000 0 2000  -2000 0 2000\n";
    std::ofstream(up) << "polygon 4 normal 0 1 0\n  -2000 0 2000  2000 0 2000"
                         "  2000 0 -2000  -2000 0 -2000\n";
    const std::size_t all = std::size_t(kWidth) * kHeight;
    {
        SimWindow w(osgViewer::ViewerBase::SingleThreaded, down);
        CHECK(w.scene().back_face_culling());
        const gdl::Image culled = w.picture();
        w.press('b');
        CHECK_FALSE(w.scene().back_face_culling());
        const gdl::Image drawn = w.picture();
        CHECK(differing_pixels(culled, drawn) > all / 3);  // the floor fills the lower part
        w.press('b');
        CHECK(w.scene().back_face_culling());
        CHECK(differing_pixels(culled, w.picture()) < all / 100);
    }
    SimWindow w(osgViewer::ViewerBase::SingleThreaded, up);
    const gdl::Image culled = w.picture();
    w.press('b');
    CHECK(differing_pixels(culled, w.picture()) < all / 100);
}

TEST_CASE("F2 takes the floor's texture off and puts it back") {
    SimWindow w;
    const double textured = floor_detail(w.picture());
    w.press(Key::KEY_F2);
    const double plain = floor_detail(w.picture());
    CHECK(plain < 0.5 * textured);
    w.press(Key::KEY_F2);
    CHECK(floor_detail(w.picture()) > 0.8 * textured);
}

TEST_CASE("f shows each foot's probes and contact points, and hides them") {
    SimWindow w;
    w.walk(40);  // past the first touchdowns
    CHECK(overlay_pixels(w.picture()) == 0);
    w.press('f');
    CHECK(overlay_pixels(w.picture()) > 20);
    w.press('f');
    CHECK(overlay_pixels(w.picture()) == 0);
}

TEST_CASE("F1 shows the statistics, h the keys") {
    SimWindow w;
    gv::Hud& hud = w.scene().hud();
    using Block = gv::Hud::Block;
    CHECK(hud.drawn(Block::TopLeft) == nullptr);
    w.press(Key::KEY_F1);
    w.viewer().frame();
    REQUIRE(hud.drawn(Block::TopLeft) != nullptr);
    CHECK(drawn_text(hud, Block::TopLeft).find("frames/s") != std::string::npos);
    CHECK(drawn_text(hud, Block::TopLeft).find("triangles") != std::string::npos);
    w.press(Key::KEY_F1);
    CHECK(hud.drawn(Block::TopLeft) == nullptr);
    CHECK(hud.drawn(Block::Center) == nullptr);
    w.press('h');
    REQUIRE(hud.drawn(Block::Center) != nullptr);
    CHECK(drawn_text(hud, Block::Center).find("F3") != std::string::npos);
    w.press('h');
    CHECK(hud.drawn(Block::Center) == nullptr);
}

TEST_CASE("c stops and restarts the camera following the robot") {
    SimWindow w;
    w.walk(5);
    CHECK((w.ball().getCenter() - w.scene().body_position()).length() < 1e-6);
    w.press('c');
    const osg::Vec3d held = w.ball().getCenter();
    w.walk(5);
    CHECK((w.ball().getCenter() - held).length() < 1e-6);
    CHECK((w.scene().body_position() - held).length() >= 5);
    w.press('c');
    CHECK((w.ball().getCenter() - w.scene().body_position()).length() < 1e-6);
}

TEST_CASE("every key works while a draw thread draws, as in aquasim's window") {
    SimWindow w(osgViewer::ViewerBase::DrawThreadPerContext);
    const int keys[] = {Key::KEY_F1,
                        Key::KEY_F2,
                        Key::KEY_F3,
                        Key::KEY_Up,
                        Key::KEY_Down,
                        Key::KEY_Left,
                        Key::KEY_Right,
                        'g',
                        'm',
                        'q',
                        'a',
                        'w',
                        's',
                        'e',
                        'd',
                        'c',
                        'f',
                        'h'};
    for (int round = 0; round < 3; ++round)
        for (int k : keys) {
            w.press(k);
            w.viewer().frame();
        }
    // Three times each: the toggles are on, the cycles one step on.
    CHECK(w.scene().fog());
    CHECK(w.scene().show_feet());
    CHECK(w.status_says("speed 60%"));
    CHECK(w.status_says("gait tripod"));
    CHECK(w.status_says("placement 1994"));
    w.press('r');
    CHECK(w.status_says("t 0.0 s"));
}

TEST_CASE("with a draw thread, a frame leaves nothing DYNAMIC for the next one to wait on") {
    // osgViewer holds the next frame's event, update and cull traversals
    // until the draw thread has drawn every DYNAMIC object of the frame it
    // culled; the keys' changes and the HUD's texts do without that
    // (drawn_frames.hpp), so the next step and cull run while the draw
    // thread sets up this frame's triangles.
    SimWindow w(osgViewer::ViewerBase::DrawThreadPerContext);
    auto* renderer = dynamic_cast<osgViewer::Renderer*>(w.viewer().getCamera()->getRenderer());
    REQUIRE(renderer);
    auto dynamic_objects = [&] {
        unsigned n = 0;
        for (unsigned i = 0; i < 2; ++i)
            if (osgUtil::SceneView* v = renderer->getSceneView(i)) n += v->getDynamicObjectCount();
        return n;
    };
    for (int k : {int(Key::KEY_F1), int(Key::KEY_F2), int(Key::KEY_F3), int('b'), int('h')}) {
        w.press(k);
        w.viewer().frame();
        INFO("key " << k);
        CHECK(dynamic_objects() == 0u);
    }
    w.walk(5);
    CHECK(w.status_says("speed 60%"));
    CHECK(dynamic_objects() == 0u);
    // The feet's probes and contacts, new every frame, are DYNAMIC while shown.
    w.press('f');
    w.viewer().frame();
    w.viewer().frame();
    CHECK(dynamic_objects() > 0u);
}

TEST_CASE(
    "a part in contact is drawn in the warning colour and the HUD counts collisions and names the "
    "last pair") {
    SimWindow w(osgViewer::ViewerBase::SingleThreaded,
                std::string(GDL_SOURCE_DIR) + "/tests/sim/data/overhang.gdl");
    w.viewer().frame();
    CHECK(w.status_says("collisions 0"));
    const std::size_t before = warning_pixels(w.picture());
    // Walking on under the overhang (its underside 150 cm up, the torso's
    // lid 190 cm), the torso meets the slab's edge; the legs step under it.
    w.scene().run_for(19.0);
    w.viewer().frame();
    INFO(w.status());
    CHECK(w.status_says("collisions 1  last: body + terrain"));
    CHECK(w.scene().drawn_as_colliding("body"));
    CHECK_FALSE(w.scene().drawn_as_colliding("leg1.knee"));
    CHECK(warning_pixels(w.picture()) > before + 30);
    // Back at the start nothing is in contact, and the count starts again.
    w.press('r');
    w.viewer().frame();
    CHECK(w.status_says("collisions 0"));
    CHECK_FALSE(w.scene().drawn_as_colliding("leg1.knee"));
}

TEST_CASE(
    "a world in metres (--world-unit m) is drawn where it is simulated, and a --start's heading "
    "turns the follow camera with it") {
    ensure_display();
    const std::string dir = scratch_dir("sim_world_unit");
    const std::string ply = dir + "/ground_m.ply";  // 12 m square at y = 0.3 m, no unit stated
    std::ofstream(ply) << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 2\n"
                          "property list uchar int vertex_indices\nend_header\n"
                          "-2 0.3 -4\n-2 0.3 8\n10 0.3 8\n10 0.3 -4\n3 0 1 2\n3 0 2 3\n";
    gv::SimWindowSettings settings;
    settings.sim.world = gdl::sim::WorldFiles{{ply}, {}, {}, {}};
    settings.sim.world.unit = "m";
    settings.sim.start = {400, 200, 30};
    settings.width = kWidth;
    settings.height = kHeight;
    gv::SimScene scene(settings);
    // The simulation's world: 1200 cm square; the drawing's, the same.
    osg::ComputeBoundsVisitor bounds;
    scene.root()->accept(bounds);
    const osg::BoundingBox& b = bounds.getBoundingBox();
    CHECK(b.xMin() == Approx(-200).margin(0.01));
    CHECK(b.xMax() == Approx(1000).margin(0.01));
    CHECK(b.zMin() == Approx(-400).margin(0.01));
    CHECK(b.zMax() == Approx(800).margin(0.01));
    const osg::Vec3d body = scene.body_position();
    CHECK(body.x() == Approx(400));
    CHECK(body.z() == Approx(200));
    CHECK(body.y() == Approx(30 + gdl::sim::kRobotHeight).margin(10));
    // The same square written Z-up (x east, y north, z up) and read with
    // --world-up z is drawn where the simulation turns it: the same box.
    const std::string zup = dir + "/ground_m_zup.ply";
    std::ofstream(zup) << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 2\n"
                          "property list uchar int vertex_indices\nend_header\n"
                          "-2 4 0.3\n-2 -8 0.3\n10 -8 0.3\n10 4 0.3\n3 0 1 2\n3 0 2 3\n";
    gv::SimWindowSettings turned = settings;
    turned.sim.world.terrain = {zup};
    turned.sim.world.up = "z";
    gv::SimScene z_scene(turned);
    osg::ComputeBoundsVisitor z_bounds;
    z_scene.root()->accept(z_bounds);
    for (int k = 0; k < 3; ++k) {
        CHECK(z_bounds.getBoundingBox()._min[k] == Approx(b._min[k]).margin(0.01));
        CHECK(z_bounds.getBoundingBox()._max[k] == Approx(b._max[k]).margin(0.01));
    }
    CHECK(z_scene.body_position().y() == Approx(body.y()).margin(1e-9));
    // The camera stands where it stands for a start heading +X, turned by 30.
    const gv::ViewPoint v = scene.follow_view();
    const osg::Vec3d away = v.eye - v.center;
    CHECK(std::atan2(away.z(), away.x()) * 180 / osg::PI ==
          Approx(gv::FollowCamera{}.azimuth_deg + 30).margin(1e-9));
}
