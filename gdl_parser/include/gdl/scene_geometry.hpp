// Geometry over the scene model, written once for every consumer (the
// converters, the viewer, the simulation, the tests and the fuzzers):
// triangles of a primitive or node, world transforms, the walk over what a
// fixed picture shows, the model's invariants, and the rotation matrices of
// both the matrix stack and the assemblies.
//
// Matrices use gdl::Mat4d's column-vector convention (p' = M * p).
#pragma once

#include "gdl/scene.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace gdl {

// A rotation by `degrees` about axis 0 (x), 1 (y) or 2 (z), right-handed
// (counter-clockwise looking down the axis toward the origin). Quarter turns
// are exact: the thesis' 90 and 180 degree offsets and axis-aligned models
// come out free of 1e-17 noise.
Mat4d rotation(int axis, double degrees);

// Far from the origin a float holds centimetres coarsely (32 cm at a UTM
// northing of 4,100 km): geometry and keys stored as floats are stored from
// a local origin instead, the nearest point of a grid this fine (100 m).
// The viewer's drawing and a recording's keys and surfaces use it; nothing
// within 50 m of the origin moves.
inline constexpr double kLocalGridCm = 10000.0;
// The nearest point to `p` of a grid of side `grid`: each coordinate rounded
// to a multiple of it, a coordinate that is not finite to 0.
Vec3d grid_point(const Vec3d& p, double grid);

// Calls f(a, b, c) with node vertex indices for every triangle of `p`, in
// the winding GL draws it: a strip's odd triangles are swapped back. Lines
// have none. Triangles with a repeated index (zero area) are included.
template <typename F>
void for_each_triangle_index(const Node& n, const Primitive& p, F&& f) {
    if (p.indices_implied) {  // a compact run of triangles (LoadOptions::compact_triangles)
        if (p.topology == Topology::Triangles)
            for (std::uint32_t i = p.first_index; i + 2 < p.first_index + p.index_count; i += 3)
                f(i, i + 1, i + 2);
        return;
    }
    const std::uint32_t* idx = n.indices.data() + p.first_index;
    const std::uint32_t count = p.index_count;
    if (p.topology == Topology::TriangleStrip) {
        for (std::uint32_t i = 0; i + 2 < count; ++i) {
            if (i % 2 == 0)
                f(idx[i], idx[i + 1], idx[i + 2]);
            else
                f(idx[i + 1], idx[i], idx[i + 2]);
        }
    } else if (p.topology == Topology::Triangles) {
        for (std::uint32_t i = 0; i + 2 < count; i += 3) f(idx[i], idx[i + 1], idx[i + 2]);
    }
}

// Calls f(a, b, c) with the positions of every triangle of `p`, placed by
// `m` (the node's own coordinates when m is the identity).
template <typename F>
void for_each_triangle(const Node& n, const Primitive& p, const Mat4d& m, F&& f) {
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
    const Vec3d t = m.topRightCorner<3, 1>();
    auto place = [&](std::uint32_t i) -> Vec3d { return r * n.positions[i].cast<double>() + t; };
    for_each_triangle_index(n, p, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        f(place(a), place(b), place(c));
    });
}

// The product of the transforms from the top of a chain of placed nodes
// down to a node whose own transform is `local` and whose parent is
// `parent` (parent(i) < 0 ends the chain): one composition for every tree
// of them (the Scene's, the converters' ExportModel).
template <typename Parent, typename Local>
Mat4d compose_to_root(const Mat4d& local, int parent, Parent&& parent_of, Local&& local_of) {
    Mat4d m = local;  // not Identity * local: that would turn -0 into +0
    for (int i = parent; i >= 0; i = parent_of(i)) m = local_of(i) * m;
    return m;
}

// outer * inner, an identity factor left out: it would round nothing, but
// turn a -0 into +0 (which OBJ and COLLADA print).
inline Mat4d compose(const Mat4d& outer, const Mat4d& inner) {
    return outer.isIdentity() ? inner : inner.isIdentity() ? outer : Mat4d(outer * inner);
}

// Where node `node` places its own vertices: its transform composed with its
// ancestors', and with its content's for an instance. Below a prototype the
// chain ends at the prototype (which many instances place); for_each_shown
// gives each showing its own.
Mat4d world_transform(const Scene&, std::uint32_t node);

// One node as a fixed picture shows it (see for_each_shown).
struct ShownNode {
    std::uint32_t node = 0;           // in the tree: the instance, or a plain node
    std::uint32_t content = 0;        // whose geometry is shown: Scene::content_of(node)
    int parent = -1;                  // the ShownNode::node shown above it, or -1 at a root
    Mat4d world = Mat4d::Identity();  // places the content's vertices
};

namespace detail {
struct ShownTodo {
    std::uint32_t node;
    int parent;
    Mat4d outer;
};

template <typename F>
void walk_shown(const Scene& scene, std::vector<ShownTodo>& todo, F& f) {
    while (!todo.empty()) {
        ShownTodo t = std::move(todo.back());
        todo.pop_back();
        const Node& n = scene.nodes[t.node];
        if (const int level = scene.fixed_level_child(t.node); level >= 0) {
            todo.push_back({std::uint32_t(level), t.parent, compose(t.outer, n.transform)});
            continue;
        }
        ShownNode s;
        s.node = t.node;
        s.content = scene.content_of(t.node);
        s.parent = t.parent;
        s.world = compose(t.outer, n.transform);
        const Node& c = scene.nodes[s.content];
        if (s.content != t.node) s.world = compose(s.world, c.transform);
        f(static_cast<const ShownNode&>(s));
        for (auto k = c.children.rbegin(); k != c.children.rend(); ++k)
            todo.push_back({*k, int(t.node), s.world});
    }
}
}  // namespace detail

// Calls f(const ShownNode&) for every node a fixed picture shows, parents
// before children, depth first from each root in order: an instance's
// content and the content's subtree, a switch's fixed level in its place.
template <typename F>
void for_each_shown(const Scene& scene, F&& f) {
    std::vector<detail::ShownTodo> todo;
    for (auto r = scene.roots.rbegin(); r != scene.roots.rend(); ++r)
        todo.push_back({*r, -1, Mat4d::Identity()});
    detail::walk_shown(scene, todo, f);
}

// The same for node `from` (first) and what is shown below it, placed as
// its parents place it; ShownNode::parent of `from` is its own parent.
template <typename F>
void for_each_shown(const Scene& scene, std::uint32_t from, F&& f) {
    const int parent = scene.nodes[from].parent;
    std::vector<detail::ShownTodo> todo;
    todo.push_back(
        {from, parent,
         parent < 0 ? Mat4d::Identity() : world_transform(scene, std::uint32_t(parent))});
    detail::walk_shown(scene, todo, f);
}

// Space of the positions for_each_triangle gives for a whole node.
enum class Space { Local, World };

// Calls f(a, b, c) with the positions of every triangle of node `node`'s
// content (its own primitives, not its children's), in the node's own
// coordinates or placed by world_transform.
template <typename F>
void for_each_triangle(const Scene& scene, std::uint32_t node, Space space, F&& f) {
    const Node& c = scene.nodes[scene.content_of(node)];
    const Mat4d m = space == Space::World ? world_transform(scene, node) : Mat4d::Identity();
    for (const Primitive& p : c.primitives) for_each_triangle(c, p, m, f);
}

// The scene model's invariants, each broken one as a sentence (empty: the
// scene is sound): node arrays as long as promised, every index and
// reference in range, every primitive inside its node's indices, children
// and parents agreeing, instances and switches as Node describes them.
std::vector<std::string> validate(const Scene&);

}  // namespace gdl
