// The one builder from the scene model to an OpenSceneGraph scene graph.
// gdlview, the osgdb_gdl plugin and aquasim's window all draw what this makes.
//
// Shape of the graph: a Group per scene node (a MatrixTransform where the
// node's transform is not the identity, as on assembly frames), holding a
// Geode with one Geometry per (group, decal layer, vertex colours, lines or
// triangles). The node's vertex arrays are shared by all its Geometries, so a
// node is copied into OSG arrays once. Each StateSet is made once per
// distinct rendering state and shared.
#pragma once

#include "gdl/scene.hpp"

#include <osg/Drawable>
#include <osg/Group>
#include <osg/ref_ptr>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace gdl::viewer {

struct BuildOptions {
    // true: primitives of one state merged (Node::merged_groups); false: the
    // 1994 loader's geosets, a new one at every state change.
    bool merge_groups = true;
    // texgen contour and spheremap as OSG TexGen state (spheremap then follows
    // the view, as in IRIS GL); false: the texcoords the parser baked.
    // texgen linear is always baked: it reads positions before the matrix,
    // which the baked vertices no longer have.
    bool texgen_as_state = true;
    // Attach a PrimitiveMap to every Geometry (picking). Off in the plugin:
    // osgconv would try to serialize it.
    bool pick_maps = true;
    // GL light numbers used for the file's lights start here; 0 stays the
    // viewer's headlight.
    unsigned first_light = 1;
    // Nodes for which this returns true become MatrixTransforms even at the
    // identity, so their matrix can be set later (assembly frames).
    std::function<bool(const Scene&, std::uint32_t node)> movable;
};

// What a Geometry's triangles (or line segments) came from: triangle k of
// the drawable belongs to the primitive whose run starts at the greatest
// `first` <= k.
class PrimitiveMap : public osg::Referenced {
public:
    struct Run {
        std::uint32_t first;      // first triangle (or segment) of the primitive
        std::uint32_t primitive;  // index into Node::primitives
    };
    PrimitiveMap(std::shared_ptr<const Scene> scene, std::uint32_t node, bool lines)
        : scene_(std::move(scene)), node_(node), lines_(lines) {}
    const Scene& scene() const { return *scene_; }
    std::uint32_t node() const { return node_; }
    bool lines() const { return lines_; }
    // The primitive that made triangle `k`, or -1 when k is out of range.
    int primitive_of(std::uint32_t k) const;
    std::vector<Run>& runs() { return runs_; }
    const std::vector<Run>& runs() const { return runs_; }
    std::uint32_t count = 0;  // triangles (or segments) in the drawable

private:
    std::shared_ptr<const Scene> scene_;
    std::uint32_t node_;
    bool lines_;
    std::vector<Run> runs_;
};

// The PrimitiveMap of a drawable made by the builder, or null.
const PrimitiveMap* primitive_map(const osg::Drawable*);

// Counts of what was built, for the statistics overlay.
struct ModelStats {
    std::uint64_t vertices = 0;  // in the nodes' arrays
    std::uint64_t triangles = 0;
    std::uint64_t line_segments = 0;
    std::uint64_t groups = 0;         // Geometries (draw calls)
    std::uint64_t state_sets = 0;     // distinct StateSets
    std::uint64_t state_changes = 0;  // consecutive Geometries whose StateSet differs
    ModelStats& operator+=(const ModelStats&);
};

struct SceneGraph {
    osg::ref_ptr<osg::Group> root;
    // nodes[i] is the OSG node made for scene node i (a Group or MatrixTransform).
    std::vector<osg::ref_ptr<osg::Group>> nodes;
    ModelStats stats;
    bool has_lights = false;  // the file sets lights: a viewer may turn its headlight off
};

// Builds the graph of every root of `scene`. Textures are decoded through
// gdl_imageio's reader (OSG's plugins); a texture whose image cannot be read
// any more is left off with a warning on stderr. Never throws for a Scene
// the parser made.
SceneGraph build_scene_graph(std::shared_ptr<const Scene> scene, const BuildOptions& = {});

// Eigen's column-major p' = M p storage is OSG's row-vector p' = p M.
osg::Matrixd to_osg(const Mat4d&);

}  // namespace gdl::viewer
