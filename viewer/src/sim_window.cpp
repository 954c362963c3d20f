#include "gdl/viewer/sim_window.hpp"

#include "gdl/viewer/assembly_graph.hpp"
#include "gdl/viewer/model_loader.hpp"
#include "gdl/viewer/overlays.hpp"
#include "gdl/viewer/render.hpp"
#include "sim_scene.hpp"

#include "gdl/exit_code.hpp"

#include <osg/Point>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include <iostream>

namespace gdl::viewer {

const char* sim_window_keys() {
    return "  Esc          quit\n"
           "  F1           statistics\n"
           "  F2           texturing on/off\n"
           "  F3           fog: the underwater look\n"
           "  Up / Down    commanded speed +/- 20% (0..100%)\n"
           "  Left / Right turn: +/- 10 degrees per second\n"
           "  g            next gait (tripod, wave, ripple)\n"
           "  m            next foot placement (1994, improved)\n"
           "  r            reset: back to rest at the origin\n"
           "  q / a        camera boom: base joint +/- 10 degrees\n"
           "  w / s        camera boom: link 1 +/- 5 degrees\n"
           "  e / d        camera boom: link 2 +/- 5 degrees\n"
           "  c            follow the robot on/off\n"
           "  f            show each foot's segments and contact points\n"
           "  l            robot's level of detail: by distance, then each level\n"
           "  h            this help\n";
}

namespace {

class SimKeys : public osgGA::GUIEventHandler {
public:
    SimKeys(SimScene& scene, osgGA::TrackballManipulator& ball) : scene_(scene), ball_(ball) {}

    bool handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter&) override {
        if (ea.getEventType() == osgGA::GUIEventAdapter::FRAME) {
            scene_.advance_to(ea.getTime());
            if (follow_) ball_.setCenter(scene_.body_position());
            return false;
        }
        if (ea.getEventType() == osgGA::GUIEventAdapter::RESIZE) {
            scene_.hud().resize(ea.getWindowWidth(), ea.getWindowHeight());
            return false;
        }
        if (ea.getEventType() != osgGA::GUIEventAdapter::KEYDOWN) return false;
        using K = osgGA::GUIEventAdapter::KeySymbol;
        switch (ea.getKey()) {
        case K::KEY_F1: scene_.toggle_stats(); return true;
        case K::KEY_F2: scene_.toggle_texturing(); return true;
        case K::KEY_F3: scene_.set_fog(!scene_.fog()); return true;
        case K::KEY_Up: scene_.change_speed(+0.2); return true;
        case K::KEY_Down: scene_.change_speed(-0.2); return true;
        case K::KEY_Left: scene_.change_turn(+10); return true;
        case K::KEY_Right: scene_.change_turn(-10); return true;
        case 'g': scene_.next_gait(); return true;
        case 'm': scene_.next_placement(); return true;
        case 'r': scene_.reset(); return true;
        case 'q': scene_.move_boom(0, +10); return true;
        case 'a': scene_.move_boom(0, -10); return true;
        case 'w': scene_.move_boom(1, +5); return true;
        case 's': scene_.move_boom(1, -5); return true;
        case 'e': scene_.move_boom(2, +5); return true;
        case 'd': scene_.move_boom(2, -5); return true;
        case 'c': follow_ = !follow_; return true;
        case 'f': scene_.set_show_feet(!scene_.show_feet()); return true;
        case 'l': std::cout << scene_.next_lod() << '\n' << std::flush; return true;
        case 'h':
            scene_.toggle_help();
            std::cout << sim_window_keys() << std::flush;
            return true;
        default: return false;
        }
    }

private:
    SimScene& scene_;
    osgGA::TrackballManipulator& ball_;
    bool follow_ = true;
};

}  // namespace

int run_sim_window(const SimWindowSettings& settings) {
    const auto scene = std::make_unique<SimScene>(settings);
    scene->set_fog(settings.fog);
    scene->set_show_feet(settings.show_feet);
    if (!settings.screenshot.empty()) {
        scene->run_for(settings.duration_s);
        Snapshot shot;
        shot.width = settings.width;
        shot.height = settings.height;
        shot.clear = scene->clear_color();
        shot.view = scene->follow_view();
        shot.default_light = false;  // SimScene brings gdlview's light
        write_png(render_offscreen(scene->root(), shot), settings.screenshot);
        if (!settings.quiet) std::cerr << "aquasim: " << scene->status_line() << '\n';
        return 0;
    }
    osgViewer::Viewer viewer;
    viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
    osg::ref_ptr<osg::GraphicsContext> gc =
        make_context(settings.width, settings.height, false, "aquasim");
    osg::Camera* cam = viewer.getCamera();
    cam->setGraphicsContext(gc.get());
    cam->setViewport(0, 0, settings.width, settings.height);
    cam->setProjectionMatrixAsPerspective(40, double(settings.width) / settings.height, 1, 100000);
    scene->set_camera(cam);
    viewer.setLightingMode(osg::View::NO_LIGHT);
    viewer.setSceneData(scene->root());
    osg::ref_ptr<osgGA::TrackballManipulator> ball = new osgGA::TrackballManipulator;
    const ViewPoint v = scene->follow_view();
    ball->setAutoComputeHomePosition(false);
    ball->setHomePosition(v.eye, v.center, v.up);
    viewer.setCameraManipulator(ball.get());
    viewer.addEventHandler(new SimKeys(*scene, *ball));
    viewer.realize();
    if (!viewer.isRealized()) throw DisplayError("the aquasim window could not be opened");
    if (settings.frames <= 0) return viewer.run();
    // A frame-rate measurement of the walk: every frame steps the
    // simulation to real time and poses the robot, as when watched.
    print_frame_rate(viewer, settings.frames, settings.width, settings.height, "aquasim");
    return 0;
}

}  // namespace gdl::viewer
