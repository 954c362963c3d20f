// The vertex values every writer writes, computed in one place so that glTF,
// OBJ and assimp output agree to the bit.
#include "gdl/export_model.hpp"

#include <algorithm>

namespace gdl {

std::size_t ExportModel::triangle_count() const {
    std::size_t n = 0;
    for (const ExportNode& node : nodes)
        for (const ExportPrimitive& p : node.primitives)
            if (!p.lines) n += p.indices.size() / 3;
    return n;
}

std::size_t ExportModel::vertex_count() const {
    std::size_t n = 0;
    for (const ExportNode& node : nodes)
        for (const ExportPrimitive& p : node.primitives) n += p.vertices.size();
    return n;
}

Mat4d ExportModel::world_transform(const ExportNode& n) const {
    Mat4d m = n.transform;
    for (int p = n.parent; p >= 0; p = nodes[std::size_t(p)].parent)
        m = nodes[std::size_t(p)].transform * m;
    return m;
}

Vec3f ExportModel::normal(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const {
    const Node& node = scene->nodes[n.node];
    if (node.normals.size() != node.positions.size()) return Vec3f(0, 0, 1);
    const Vec3f v = node.normals[p.vertices[i]];
    const float len = v.norm();
    // The validator requires unit normals; a zero one (degenerate input) gets
    // an arbitrary but valid direction rather than NaNs.
    return len > 1e-20f ? Vec3f(v / len) : Vec3f(0, 0, 1);
}

Vec3f ExportModel::position(const ExportNode& n, const ExportPrimitive& p,
                            std::size_t i) const {
    const Node& node = scene->nodes[n.node];
    Vec3f v = node.positions[p.vertices[i]];
    if (!p.lift.empty() && p.lift[i] != 0.f) v += normal(n, p, i) * p.lift[i];
    return v * scale;
}

Vec2f ExportModel::st(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const {
    const Node& node = scene->nodes[n.node];
    if (node.texcoords.size() != node.positions.size()) return Vec2f(0, 0);
    return node.texcoords[p.vertices[i]];
}

Vec2f ExportModel::uv(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const {
    // IRIS GL's t = 0 is the image's bottom row; glTF's v = 0 is its top row.
    const Vec2f t = st(n, p, i);
    return Vec2f(t.x(), 1.f - t.y());
}

Vec4f ExportModel::color(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const {
    const Node& node = scene->nodes[n.node];
    if (node.colors.size() != node.positions.size()) return Vec4f(1, 1, 1, 1);
    return node.colors[p.vertices[i]].cwiseMax(0.f).cwiseMin(1.f);
}

}  // namespace gdl
