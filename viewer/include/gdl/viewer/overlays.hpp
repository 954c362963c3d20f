// What gdlview draws over a model: normals, bounding boxes, a HUD.
#pragma once

#include "gdl/viewer/scene_graph.hpp"

#include <osg/Camera>
#include <osg/Fog>
#include <osg/Geode>
#include <osg/Node>
#include <osgText/Text>

#include <string>

namespace gdl::viewer {

// Node mask bit of everything that is not the model (overlays, highlights):
// picking and framing leave such nodes out.
constexpr unsigned kOverlayMask = 0x80000000u;

// One line per vertex from the vertex along its normal, `length` long, in
// world coordinates (the model's transforms applied). Unlit cyan.
osg::ref_ptr<osg::Node> make_normals(osg::Node* model, float length);
// The box of each Geode, in world coordinates. Unlit yellow.
osg::ref_ptr<osg::Node> make_bounding_boxes(osg::Node* model);

// Linear fog over the depth of `bound` seen from `distance` away: the near
// side clear, the far side in `color` (the background, or the water).
osg::ref_ptr<osg::Fog> make_fog(const osg::BoundingSphere& bound, double distance,
                                const osg::Vec4& color);

// The frame rate a statistics overlay shows (gdlview's s, aquasim's F1): an
// exponential average over the frames' times, a tenth for each new frame.
class FrameRate {
public:
    void tick(double seconds);  // a frame at this time (the event's, in s)
    double per_second() const { return fps_; }

private:
    double fps_ = 0, last_ = -1;
};

// The statistics overlay's text: the frame rate, then the model's counts.
std::string statistics_text(double frames_per_second, const ModelStats& stats);

// A screen-space HUD of text blocks, drawn last, over everything.
class Hud {
public:
    Hud(int width, int height);
    osg::Camera* camera() const { return camera_.get(); }
    void resize(int width, int height);
    osgText::Text* top_left() const { return top_left_.get(); }
    osgText::Text* center() const { return center_.get(); }
    osgText::Text* bottom_left() const { return bottom_left_.get(); }

private:
    osg::ref_ptr<osg::Camera> camera_;
    osg::ref_ptr<osgText::Text> top_left_, center_, bottom_left_;
};

}  // namespace gdl::viewer
