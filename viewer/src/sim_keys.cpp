#include "sim_keys.hpp"

#include "gdl/viewer/render.hpp"

#include <iostream>

namespace gdl::viewer {

bool SimKeys::handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter&) {
    switch (ea.getEventType()) {
    case osgGA::GUIEventAdapter::FRAME:
        scene_.advance_to(ea.getTime());
        if (follow_) ball_.setCenter(scene_.body_position());
        return false;
    case osgGA::GUIEventAdapter::RESIZE:
        scene_.hud().resize(ea.getWindowWidth(), ea.getWindowHeight());
        return false;
    case osgGA::GUIEventAdapter::KEYDOWN: return key(ea.getKey());
    default: return false;
    }
}

bool SimKeys::key(int symbol) {
    using K = osgGA::GUIEventAdapter::KeySymbol;
    switch (symbol) {
    case K::KEY_F1: scene_.toggle_stats(); return true;
    case K::KEY_F2: scene_.toggle_texturing(); return true;
    case K::KEY_F3: scene_.set_fog(!scene_.fog()); return true;
    case 'b': scene_.set_back_face_culling(!scene_.back_face_culling()); return true;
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

void setup_sim_view(osgViewer::Viewer& viewer, SimScene& scene, osg::GraphicsContext* gc, int width,
                    int height) {
    osg::Camera* cam = viewer.getCamera();
    cam->setGraphicsContext(gc);
    cam->setViewport(0, 0, width, height);
    cam->setProjectionMatrixAsPerspective(40, double(width) / height, 1, 100000);
    scene.set_camera(cam);
    viewer.setLightingMode(osg::View::NO_LIGHT);
    viewer.setSceneData(scene.root());
    draw_ground_last(viewer);
    osg::ref_ptr<osgGA::TrackballManipulator> ball = new osgGA::TrackballManipulator;
    const ViewPoint v = scene.follow_view();
    ball->setAutoComputeHomePosition(false);
    ball->setHomePosition(v.eye, v.center, v.up);
    viewer.setCameraManipulator(ball.get());
    viewer.addEventHandler(new SimKeys(scene, *ball));
}

}  // namespace gdl::viewer
