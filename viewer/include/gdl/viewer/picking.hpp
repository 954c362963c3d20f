// From the picture back to the line of NPSGDL2 that made it: the face under
// a window position, its primitive, and where that primitive was written.
#pragma once

#include "gdl/viewer/scene_graph.hpp"

#include <osg/Node>
#include <osgViewer/View>

#include <optional>
#include <string>

namespace gdl::viewer {

struct Pick {
    const PrimitiveMap* map = nullptr;
    int primitive = -1;
    osg::Vec3d point;                   // world coordinates
    std::string description;            // file:line:col and the primitive's state
    osg::ref_ptr<osg::Node> highlight;  // the primitive's faces, drawn over the model
};

// The nearest face at window position (x, y) of `view` that the builder made
// (foreign models have no source positions: nullopt for them too). Nodes
// with kOverlayMask are not hit.
std::optional<Pick> pick(osgViewer::View& view, float x, float y);

// "models/foo.gdl:12:3: polygon, 2 triangles, node foo; material brass;
// texture sand (../textures/sand.rgb), texenv modulate_env (modulate)".
std::string describe(const PrimitiveMap& map, int primitive);

}  // namespace gdl::viewer
