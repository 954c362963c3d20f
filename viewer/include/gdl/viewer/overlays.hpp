// What gdlview draws over a model: normals, bounding boxes, a HUD.
#pragma once

#include "gdl/viewer/drawn_frames.hpp"
#include "gdl/viewer/scene_graph.hpp"

#include <osg/Camera>
#include <osg/Fog>
#include <osg/Geode>
#include <osg/Node>
#include <osgText/Text>

#include <array>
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
//
// Each block is three osgText::Text in turn: a new text is laid out in one
// that no frame in flight draws (drawn_frames.hpp), so the texts need no
// DYNAMIC data variance (nor update callbacks, which osgViewer's
// setSceneData makes DYNAMIC) and the next frame's traversals need not
// wait for the HUD to be drawn.
class Hud {
public:
    enum class Block { TopLeft, Center, BottomLeft };

    Hud(int width, int height);
    osg::Camera* camera() const { return camera_.get(); }
    void resize(int width, int height);
    // The viewer's frame stamp (DrawnFrames::set_frame_stamp).
    void set_frame_stamp(const osg::FrameStamp* stamp) { frames_.set_frame_stamp(stamp); }

    void set_text(Block block, const std::string& text);
    std::string text(Block block) const;
    void show(Block block, bool on);
    bool shown(Block block) const;
    // The copy of the block the next cull draws.
    const osgText::Text* drawn(Block block) const;

private:
    struct Slot {
        std::array<osg::ref_ptr<osgText::Text>, DrawnFrames::kInFlight + 1> copies;
        std::size_t current = 0;
        unsigned written = 0;  // the frame `current` was chosen in
        bool chosen = false;   // whether any frame has chosen one
        bool shown = true;
        std::string text;
    };
    Slot& slot(Block b) { return slots_[std::size_t(b)]; }
    const Slot& slot(Block b) const { return slots_[std::size_t(b)]; }
    void apply_masks(Slot& s);
    void place(Block b, osgText::Text& t) const;

    osg::ref_ptr<osg::Camera> camera_;
    std::array<Slot, 3> slots_;
    DrawnFrames frames_;
    int width_ = 0, height_ = 0;
};

}  // namespace gdl::viewer
