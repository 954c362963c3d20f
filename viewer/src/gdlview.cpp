#include "gdl/viewer/gdlview.hpp"

#include "gdlview_window.hpp"
#include "gdl/viewer/local_origin.hpp"
#include "gdl/viewer/overlays.hpp"
#include "gdl/viewer/picking.hpp"
#include "gdl/viewer/render.hpp"

#include <osg/ComputeBoundsVisitor>
#include <osg/MatrixTransform>
#include <osgViewer/Viewer>

#include "gdl/exit_code.hpp"
#include "gdl/scene_geometry.hpp"

#include <iostream>

namespace gdl::viewer {

const char* gdlview_keys() {
    return "  h        this help\n"
           "  s        statistics: frame rate; vertices, triangles, groups, state changes\n"
           "  S        OpenSceneGraph's own statistics (cycles)\n"
           "  w        wireframe (cycles fill, lines, points)\n"
           "  n        normals\n"
           "  x        bounding boxes\n"
           "  t        texturing on/off\n"
           "  l        lighting on/off\n"
           "  b        back-face culling on/off\n"
           "  f        fog on/off\n"
           "  d        next level of detail (automatic, then each level)\n"
           "  p        screenshot (gdlview-N.png in the working directory)\n"
           "  click    pick a face: highlight its primitive, print file:line:col, material, "
           "texture\n"
           "  space    home view;  drag: rotate (left), pan (middle), zoom (right)\n"
           "  Esc      quit\n";
}

namespace {

// Side by side: each model moved along +X so its box starts a gap after the
// previous one's (the gap: a tenth of the widest model).
osg::ref_ptr<osg::Group> arrange(std::vector<LoadedModel>& models, bool side_by_side) {
    osg::ref_ptr<osg::Group> root = new osg::Group;
    if (!side_by_side) {
        for (auto& m : models) root->addChild(m.node.get());
        return root;
    }
    std::vector<osg::BoundingBox> boxes;
    double widest = 0;
    for (auto& m : models) {
        osg::ComputeBoundsVisitor cb;
        m.node->accept(cb);
        boxes.push_back(cb.getBoundingBox());
        if (boxes.back().valid())
            widest = std::max<double>(widest, boxes.back().xMax() - boxes.back().xMin());
    }
    double x = 0;
    for (std::size_t i = 0; i < models.size(); ++i) {
        const osg::BoundingBox& b = boxes[i];
        const double shift = b.valid() ? x - b.xMin() : x;
        osg::ref_ptr<osg::MatrixTransform> t =
            new osg::MatrixTransform(osg::Matrixd::translate(shift, 0, 0));
        t->addChild(models[i].node.get());
        root->addChild(t.get());
        x += (b.valid() ? b.xMax() - b.xMin() : 0) + 0.1 * widest;
    }
    return root;
}

}  // namespace

int run_gdlview(const GdlviewSettings& settings) {
    std::vector<LoadedModel> models;
    Diagnostics diagnostics;
    if (!settings.quiet)
        diagnostics.on_report = [](const Diagnostic& d) { std::cerr << format(d) << '\n'; };
    for (const std::string& f : settings.files)
        models.push_back(load_model(f, settings.sources, &diagnostics));
    osg::ref_ptr<osg::Group> root = arrange(models, settings.side_by_side);
    // A survey in its own coordinates, kilometres out, is drawn from small
    // numbers (local_origin.hpp): a grid of 10,000 of the model's units,
    // 100 m for a model in centimetres.
    recentre_far_geometry(*root, kLocalGridCm);
    bool lights = false;
    for (const auto& m : models) lights |= m.has_lights;
    if (!settings.screenshot.empty()) {
        Snapshot shot;
        shot.width = settings.width;
        shot.height = settings.height;
        shot.default_light = !lights;
        const ViewPoint home = home_view(root->getBound(), shot.fovy_deg);
        if (settings.fog)
            root->getOrCreateStateSet()->setAttributeAndModes(
                make_fog(root->getBound(), (home.eye - home.center).length(), shot.clear).get());
        int picked = 0;
        if (settings.pick)
            shot.prepare = [&](osgViewer::Viewer& viewer, osg::Group& extra) {
                std::optional<Pick> p = pick(viewer, settings.pick_x, settings.pick_y);
                if (!p) return;
                picked = 1;
                extra.addChild(p->highlight.get());
                std::cout << p->description << std::endl;
            };
        write_png(render_offscreen(root.get(), shot), settings.screenshot);
        if (settings.pick && !picked) std::cerr << "gdlview: warning: --pick hit no NPSGDL2 face\n";
        return 0;
    }
    return run_window(root.get(), models, settings);
}

}  // namespace gdl::viewer
