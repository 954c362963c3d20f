#include "gdl/viewer/drawn_frames.hpp"

#include <osg/CopyOp>

namespace gdl::viewer {

unsigned DrawnFrames::frame() {
    osg::ref_ptr<const osg::FrameStamp> stamp;
    if (stamp_.lock(stamp)) return stamp->getFrameNumber();
    return ++calls_;
}

void DrawnFrames::retire(osg::ref_ptr<osg::Referenced> object) {
    const unsigned now = frame();
    // Retired in frame r, an object was last culled in r-1, whose draw is
    // over once the main thread is in r-1 + kInFlight + 1.
    while (!retired_.empty() && now - retired_.front().first >= kInFlight) retired_.pop_front();
    if (object) retired_.emplace_back(now, std::move(object));
}

void edit_state_set(osg::Node& node, DrawnFrames& frames,
                    const std::function<void(osg::StateSet&)>& edit) {
    osg::ref_ptr<osg::StateSet> old = node.getStateSet();
    osg::ref_ptr<osg::StateSet> copy =
        old ? new osg::StateSet(*old, osg::CopyOp::SHALLOW_COPY) : new osg::StateSet;
    edit(*copy);
    node.setStateSet(copy.get());
    frames.retire(std::move(old));
}

}  // namespace gdl::viewer
