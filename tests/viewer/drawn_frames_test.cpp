// What the main thread changes while OSG's draw thread may still draw the
// last two frames: a HUD text goes into a copy neither of them draws, a
// replaced StateSet lives until both are drawn (drawn_frames.hpp).
#include "gdl/viewer/drawn_frames.hpp"
#include "gdl/viewer/overlays.hpp"

#include <catch2/catch.hpp>

#include <osg/FrameStamp>
#include <osg/Group>
#include <osg/observer_ptr>

#include <set>

namespace gv = gdl::viewer;
using Block = gv::Hud::Block;

TEST_CASE("a HUD text is written into a copy that the two frames in flight do not draw") {
    osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
    gv::Hud hud(640, 360);
    hud.set_frame_stamp(stamp.get());
    // What each frame's cull took: the copy drawn(...) returned then.
    std::vector<const osgText::Text*> culled;
    std::string last;
    for (unsigned f = 1; f <= 12; ++f) {
        stamp->setFrameNumber(f);
        // Some frames write once, some twice, some not at all.
        const bool written = f % 4 != 0 || f % 3 == 0;
        if (f % 4 != 0) hud.set_text(Block::BottomLeft, last = "frame " + std::to_string(f));
        if (f % 3 == 0) hud.set_text(Block::BottomLeft, last = "again " + std::to_string(f));
        const osgText::Text* now = hud.drawn(Block::BottomLeft);
        REQUIRE(now != nullptr);
        CHECK(now->getText().createUTF8EncodedString() == last);
        CHECK(hud.text(Block::BottomLeft) == last);
        // A copy written in this frame is none of those the draw thread
        // may still be drawing (frames f-1 and f-2); without a write it is
        // the one already drawn, unchanged.
        for (std::size_t back = 1; back <= gv::DrawnFrames::kInFlight && back < f; ++back)
            if (written) CHECK(culled[f - 1 - back] != now);
        if (!written) CHECK(culled.back() == now);
        culled.push_back(now);
    }
    // Three copies in turn, no more.
    CHECK(std::set<const osgText::Text*>(culled.begin(), culled.end()).size() == 3);
}

TEST_CASE("a hidden HUD block draws nothing and shows its latest text again") {
    osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
    gv::Hud hud(640, 360);
    hud.set_frame_stamp(stamp.get());
    hud.set_text(Block::TopLeft, "one");
    hud.show(Block::TopLeft, false);
    CHECK(hud.drawn(Block::TopLeft) == nullptr);
    CHECK_FALSE(hud.shown(Block::TopLeft));
    stamp->setFrameNumber(1);
    hud.set_text(Block::TopLeft, "two");
    CHECK(hud.drawn(Block::TopLeft) == nullptr);
    hud.show(Block::TopLeft, true);
    REQUIRE(hud.drawn(Block::TopLeft) != nullptr);
    CHECK(hud.drawn(Block::TopLeft)->getText().createUTF8EncodedString() == "two");
    // Of the nine texts (three copies of three blocks), only the drawn one
    // is in the cull (node mask) once the other blocks are hidden.
    hud.show(Block::Center, false);
    hud.show(Block::BottomLeft, false);
    const osg::Group* texts = hud.camera()->getChild(0)->asGroup();
    int culled = 0;
    for (unsigned i = 0; i < texts->getNumChildren(); ++i)
        culled += texts->getChild(i)->getNodeMask() != 0;
    CHECK(culled == 1);
}

TEST_CASE("a replaced StateSet stays alive until the frames that culled it are drawn") {
    osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
    gv::DrawnFrames frames;
    frames.set_frame_stamp(stamp.get());
    osg::ref_ptr<osg::Group> node = new osg::Group;
    node->getOrCreateStateSet()->setMode(GL_FOG, osg::StateAttribute::OFF);
    osg::observer_ptr<osg::StateSet> first = node->getStateSet();

    stamp->setFrameNumber(10);
    gv::edit_state_set(*node, frames,
                       [](osg::StateSet& ss) { ss.setMode(GL_FOG, osg::StateAttribute::ON); });
    // The node has the edited copy; the old one keeps its own modes.
    CHECK(node->getStateSet() != first.get());
    CHECK(node->getStateSet()->getMode(GL_FOG) == osg::StateAttribute::ON);
    REQUIRE(first.valid());
    CHECK(first->getMode(GL_FOG) == osg::StateAttribute::OFF);

    // Culled last in frame 9, it may be drawn until the main thread is in
    // frame 12; an edit in frame 11 keeps it, one in frame 12 lets it go.
    osg::observer_ptr<osg::StateSet> second = node->getStateSet();
    stamp->setFrameNumber(11);
    gv::edit_state_set(*node, frames, [](osg::StateSet&) {});
    CHECK(first.valid());
    stamp->setFrameNumber(12);
    gv::edit_state_set(*node, frames, [](osg::StateSet&) {});
    CHECK_FALSE(first.valid());
    CHECK(second.valid());  // retired in frame 11
}
