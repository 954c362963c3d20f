// Changing what OSG's draw thread reads, from the main thread, without
// DYNAMIC data variance.
//
// With a draw thread (osgViewer's default on two cores or more), the main
// thread's event, update and cull traversals of frame f run while the draw
// thread may still be drawing frames f-1 and f-2: the Renderer's two
// SceneViews take turns, and culling f-1 waited only for the draw of f-3.
// OSG's own guard is DYNAMIC data variance: viewer.frame() then returns
// only once every DYNAMIC drawable and StateSet of the frame it culled has
// been drawn, and a DYNAMIC StateSet at the root makes that every leaf. On
// two cores, the next frame's simulation step and cull then wait out the
// draw thread's triangle setup (the phase in which llvmpipe's rasterizers
// idle and a core is free) and compete with the rasterizers for both cores
// instead: in aquasim's window the rasterizers waited 527 ms for a core over
// 240 frames with the guard, 18 ms without (bench/README.md).
//
// DrawnFrames lets the main thread change things without that guard: a
// changed StateSet is a new one (the old one kept alive until no frame in
// flight can refer to it) and a changed text is written into a copy that
// no frame in flight draws (Hud, overlays.hpp).
#pragma once

#include <osg/FrameStamp>
#include <osg/Node>
#include <osg/StateSet>
#include <osg/observer_ptr>
#include <osg/ref_ptr>

#include <deque>
#include <functional>
#include <utility>

namespace gdl::viewer {

class DrawnFrames {
public:
    // The stamp of the viewer that draws: its frame number tells which
    // frames may be in flight. Without one (an off-screen, single-threaded
    // render), every call of frame() is a frame of its own.
    void set_frame_stamp(const osg::FrameStamp* stamp) { stamp_ = stamp; }
    // The frame the main thread is in now.
    unsigned frame();
    // Keeps `object` alive until the frames that may still be drawing it
    // (those culled before this one) have been drawn.
    void retire(osg::ref_ptr<osg::Referenced> object);
    // How many frames the draw thread may still be drawing while the main
    // thread is in the next one; copies written in turn need one more.
    static constexpr unsigned kInFlight = 2;

private:
    osg::observer_ptr<const osg::FrameStamp> stamp_;
    unsigned calls_ = 0;
    std::deque<std::pair<unsigned, osg::ref_ptr<osg::Referenced>>> retired_;
};

// Gives `node` an edited copy of its StateSet (a new one if it has none)
// and retires the old one, so that a frame in flight keeps drawing with
// the state it was culled with.
void edit_state_set(osg::Node& node, DrawnFrames& frames,
                    const std::function<void(osg::StateSet&)>& edit);

}  // namespace gdl::viewer
