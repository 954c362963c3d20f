// gdlview's window: the Inspector (its own keys of gdlview_keys(), picking,
// the HUD) and the view it is attached to.
#pragma once

#include "gdl/viewer/gdlview.hpp"
#include "gdl/viewer/lod_forcing.hpp"
#include "gdl/viewer/overlays.hpp"
#include "gdl/viewer/render.hpp"

#include <osg/Fog>
#include <osg/GraphicsContext>
#include <osg/Group>
#include <osgGA/GUIEventHandler>
#include <osgViewer/View>

#include <string>
#include <vector>

namespace osgViewer {
class Viewer;
}

namespace gdl::viewer {

// The keys h, s, n, x, f, d, p, clicks (picking) and the frame-rate line of
// the statistics; the HUD drawn over `scene`. The trackball, OSG's state keys
// (w, t, l, b) and its statistics (S) are setup_gdlview_view's.
class Inspector : public osgGA::GUIEventHandler {
public:
    Inspector(osg::Group* scene, osg::Group* models, ModelStats stats, const osg::Vec4& fog_color,
              int width, int height);

    bool handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) override;

    // Picks the face at window pixel (x, y), y up: highlighted, printed, shown.
    void click(osgViewer::View& view, float x, float y);
    bool fog() const { return fog_on_; }
    void set_fog(bool on);
    Hud& hud() { return hud_; }
    // The viewer's frame stamp (drawn_frames.hpp): the HUD and the fog key
    // change what the draw thread reads without DYNAMIC data variance.
    void set_frame_stamp(const osg::FrameStamp* stamp) {
        drawn_.set_frame_stamp(stamp);
        hud_.set_frame_stamp(stamp);
    }

private:
    bool key(int k, osgViewer::View& view);
    template <class Make>
    void toggle_overlay(osg::ref_ptr<osg::Node>& node, Make make);
    void say(const std::string& text);
    void show_stats(bool on);
    void frame(const osgGA::GUIEventAdapter& ea, osgViewer::View& view);

    osg::ref_ptr<osg::Group> scene_, models_;
    Hud hud_;
    DrawnFrames drawn_;  // the scene's StateSet (fog)
    ModelStats stats_;
    LodForcing lods_;
    osg::ref_ptr<osg::Group> overlays_, highlight_;
    osg::ref_ptr<osg::Node> normals_, boxes_;
    osg::ref_ptr<osg::Fog> fog_;
    osg::ref_ptr<FrameGrab> grab_;
    FrameRate frame_rate_;
    double radius_ = 1;
    float push_x_ = 0, push_y_ = 0;
    bool stats_on_ = false, fog_on_ = false, kdtrees_ = false;
    int shots_ = 0;
    std::string message_;
};

// Sets `viewer` up as gdlview's window on `gc` (settings.width x height):
// camera and its clear colour, gdlview's light unless a model brings its
// own, HUD, trackball at the home view, OSG's StateSetManipulator (w, t, l,
// b) and StatsHandler (S), and the Inspector, which it returns. Realizing
// and running are the caller's.
osg::ref_ptr<Inspector> setup_gdlview_view(osgViewer::Viewer& viewer, osg::GraphicsContext* gc,
                                           osg::Group* models_root,
                                           const std::vector<LoadedModel>& models,
                                           const GdlviewSettings& settings);

}  // namespace gdl::viewer
