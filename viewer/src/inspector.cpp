#include "inspector.hpp"

#include "gdl/viewer/picking.hpp"

#include <osg/KdTree>
#include <osgGA/StateSetManipulator>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>
#include <osgViewer/ViewerEventHandlers>

#include <cstdio>
#include <iostream>

namespace gdl::viewer {

Inspector::Inspector(osg::Group* scene, osg::Group* models, ModelStats stats,
                     const osg::Vec4& fog_color, int width, int height)
    : scene_(scene),
      models_(models),
      hud_(width, height),
      stats_(stats),
      lods_(models),
      overlays_(new osg::Group),
      highlight_(new osg::Group),
      grab_(new FrameGrab) {
    overlays_->setNodeMask(kOverlayMask);
    highlight_->setNodeMask(kOverlayMask);
    scene_->addChild(overlays_.get());
    scene_->addChild(highlight_.get());
    scene_->addChild(hud_.camera());
    const osg::BoundingSphere b = models->getBound();
    const ViewPoint home = home_view(b);
    fog_ = make_fog(b, (home.eye - home.center).length(), fog_color);
    radius_ = b.radius();
    hud_.set_text(Hud::Block::Center, std::string("gdlview keys\n") + gdlview_keys());
    hud_.show(Hud::Block::Center, false);
    show_stats(false);
}

bool Inspector::handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) {
    auto* view = dynamic_cast<osgViewer::View*>(&aa);
    switch (ea.getEventType()) {
    case osgGA::GUIEventAdapter::FRAME: frame(ea, *view); return false;
    case osgGA::GUIEventAdapter::RESIZE:
        hud_.resize(ea.getWindowWidth(), ea.getWindowHeight());
        return false;
    case osgGA::GUIEventAdapter::PUSH:
        push_x_ = ea.getX();
        push_y_ = ea.getY();
        return false;
    case osgGA::GUIEventAdapter::RELEASE:
        if (ea.getButton() == osgGA::GUIEventAdapter::LEFT_MOUSE_BUTTON &&
            std::abs(ea.getX() - push_x_) < 3 && std::abs(ea.getY() - push_y_) < 3)
            click(*view, ea.getX(), ea.getY());
        return false;
    case osgGA::GUIEventAdapter::KEYDOWN: return key(ea.getKey(), *view);
    default: return false;
    }
}

bool Inspector::key(int k, osgViewer::View& view) {
    switch (k) {
    case 'h':
        hud_.show(Hud::Block::Center, !hud_.shown(Hud::Block::Center));
        std::cout << gdlview_keys() << std::flush;
        return true;
    case 's': show_stats(!stats_on_); return true;
    case 'n':
        toggle_overlay(normals_, [&] { return make_normals(models_, float(radius_ * 0.02)); });
        return true;
    case 'x': toggle_overlay(boxes_, [&] { return make_bounding_boxes(models_); }); return true;
    case 'f':
        set_fog(!fog_on_);
        say(fog_on_ ? "fog on" : "fog off");
        return true;
    case 'd': say(lods_.next()); return true;
    case 'p': view.getCamera()->setFinalDrawCallback(grab_.get()); return true;
    default: return false;
    }
}

template <class Make>
void Inspector::toggle_overlay(osg::ref_ptr<osg::Node>& node, Make make) {
    if (!node) {
        node = make();  // built in the pose of this moment
        overlays_->addChild(node.get());
    } else {
        overlays_->removeChild(node.get());
        node = nullptr;
    }
}

void Inspector::click(osgViewer::View& view, float x, float y) {
    highlight_->removeChildren(0, highlight_->getNumChildren());
    if (!kdtrees_) {  // picking a 2M-triangle terrain without a KdTree takes seconds
        osg::ref_ptr<osg::KdTreeBuilder> kd = new osg::KdTreeBuilder;
        models_->accept(*kd);
        kdtrees_ = true;
    }
    std::optional<Pick> p = pick(view, x, y);
    if (!p) {
        say("nothing picked (or not an NPSGDL2 face)");
        return;
    }
    highlight_->addChild(p->highlight.get());
    std::cout << p->description << std::endl;
    say(p->description);
}

void Inspector::set_fog(bool on) {
    fog_on_ = on;
    edit_state_set(*scene_, drawn_, [&](osg::StateSet& ss) {
        ss.setAttributeAndModes(fog_.get(),
                                fog_on_ ? osg::StateAttribute::ON : osg::StateAttribute::OFF);
    });
}

void Inspector::say(const std::string& text) {
    message_ = text;
    hud_.set_text(Hud::Block::BottomLeft, message_);
}

void Inspector::show_stats(bool on) {
    stats_on_ = on;
    hud_.show(Hud::Block::TopLeft, on);
}

void Inspector::frame(const osgGA::GUIEventAdapter& ea, osgViewer::View& view) {
    frame_rate_.tick(ea.getTime());
    if (stats_on_)
        hud_.set_text(Hud::Block::TopLeft, statistics_text(frame_rate_.per_second(), stats_));
    if (grab_->ready()) {
        view.getCamera()->setFinalDrawCallback(nullptr);
        const std::string name = "gdlview-" + std::to_string(++shots_) + ".png";
        try {
            write_png(grab_->take(), name);
            say("screenshot " + name);
            std::cout << "gdlview: wrote " << name << std::endl;
        } catch (const Error& e) {
            say(e.what());
            std::cerr << "gdlview: error: " << e.what() << std::endl;
        }
    }
}

osg::ref_ptr<Inspector> setup_gdlview_view(osgViewer::Viewer& viewer, osg::GraphicsContext* gc,
                                           osg::Group* models_root,
                                           const std::vector<LoadedModel>& models,
                                           const GdlviewSettings& settings) {
    ModelStats stats;
    bool lights = false;
    for (const auto& m : models) {
        stats += m.stats;
        lights |= m.has_lights;
    }
    osg::Camera* cam = viewer.getCamera();
    cam->setGraphicsContext(gc);
    cam->setViewport(0, 0, settings.width, settings.height);
    const Snapshot look;  // the screenshots' clear colour and field of view
    cam->setClearColor(look.clear);
    cam->setProjectionMatrixAsPerspective(look.fovy_deg, double(settings.width) / settings.height,
                                          1.0, 10000.0);
    viewer.setLightingMode(osg::View::NO_LIGHT);

    osg::ref_ptr<osg::Group> scene = new osg::Group;
    if (lights) {
        scene->addChild(models_root);
    } else {
        osg::ref_ptr<osg::Node> light = default_light();
        light->asGroup()->addChild(models_root);
        scene->addChild(light.get());
    }
    viewer.setSceneData(scene.get());

    osg::ref_ptr<osgGA::TrackballManipulator> ball = new osgGA::TrackballManipulator;
    const ViewPoint home = home_view(models_root->getBound(), look.fovy_deg);
    ball->setAutoComputeHomePosition(false);
    ball->setHomePosition(home.eye, home.center, home.up);
    viewer.setCameraManipulator(ball.get());
    // w (polygon mode), t (texturing), l (lighting), b (back faces): OSG's own.
    viewer.addEventHandler(new osgGA::StateSetManipulator(cam->getOrCreateStateSet()));
    osg::ref_ptr<osgViewer::StatsHandler> osg_stats = new osgViewer::StatsHandler;
    osg_stats->setKeyEventTogglesOnScreenStats('S');
    osg_stats->setKeyEventPrintsOutStats(0);
    viewer.addEventHandler(osg_stats.get());
    osg::ref_ptr<Inspector> inspector =
        new Inspector(scene.get(), models_root, stats, look.clear, settings.width, settings.height);
    inspector->set_frame_stamp(viewer.getFrameStamp());
    inspector->set_fog(settings.fog);
    viewer.addEventHandler(inspector.get());
    return inspector;
}

}  // namespace gdl::viewer
