// aquasim's window: its keys (sim_window_keys(): the thesis, chapter VI, and
// its menu) acting on a SimScene, and the view they are attached to.
#pragma once

#include "sim_scene.hpp"

#include <osg/GraphicsContext>
#include <osgGA/GUIEventHandler>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

namespace gdl::viewer {

// Every FRAME steps the scene to the event's time and, while following,
// keeps the trackball's centre on the robot's body; KEYDOWN runs a key.
class SimKeys : public osgGA::GUIEventHandler {
public:
    SimKeys(SimScene& scene, osgGA::TrackballManipulator& ball) : scene_(scene), ball_(ball) {}

    bool handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter&) override;
    bool following() const { return follow_; }

private:
    bool key(int symbol);

    SimScene& scene_;
    osgGA::TrackballManipulator& ball_;
    bool follow_ = true;
};

// Sets `viewer` up as aquasim's window on `gc` (width x height pixels): the
// scene, a trackball starting at the follow view, the keys. Realizing,
// running and the threading model are the caller's.
void setup_sim_view(osgViewer::Viewer& viewer, SimScene& scene, osg::GraphicsContext* gc, int width,
                    int height);

}  // namespace gdl::viewer
