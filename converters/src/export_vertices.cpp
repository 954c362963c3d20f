// The vertex values every writer writes, computed in one place so that glTF,
// OBJ and assimp output agree to the bit: the per-vertex accessors and the
// packed ones below share these helpers.
#include "gdl/export_model.hpp"

#include "gdl/scene_geometry.hpp"

#include <algorithm>
#include <cstring>

namespace gdl {
namespace {

// The validator requires unit normals; a zero one (degenerate input) gets
// an arbitrary but valid direction rather than NaNs.
inline Vec3f unit_normal(const Vec3f& v) {
    const float len = v.norm();
    return len > 1e-20f ? Vec3f(v / len) : Vec3f(0, 0, 1);
}

// What one vertex of a primitive reads from its scene node.
struct VertexSource {
    const Node& node;
    const ExportPrimitive& p;
    float scale;
    bool has_normals, has_texcoords, has_colors;

    VertexSource(const Scene& scene, const ExportNode& n, const ExportPrimitive& prim, float s)
        : node(scene.nodes[n.node]),
          p(prim),
          scale(s),
          has_normals(node.normals.size() == node.positions.size()),
          has_texcoords(node.texcoords.size() == node.positions.size()),
          has_colors(node.colors.size() == node.positions.size()) {}

    Vec3f normal(std::size_t i) const {
        return has_normals ? unit_normal(node.normals[p.vertices[i]]) : Vec3f(0, 0, 1);
    }
    Vec3f position(std::size_t i) const {
        Vec3f v = node.positions[p.vertices[i]];
        if (!p.lift.empty() && p.lift[i] != 0.f) v += normal(i) * p.lift[i];
        return v * scale;
    }
    Vec2f st(std::size_t i) const {
        return has_texcoords ? node.texcoords[p.vertices[i]] : Vec2f(0, 0);
    }
    // IRIS GL's t = 0 is the image's bottom row; glTF's v = 0 is its top row.
    Vec2f uv(std::size_t i) const {
        const Vec2f t = st(i);
        return Vec2f(t.x(), 1.f - t.y());
    }
    Vec4f color(std::size_t i) const {
        return has_colors ? Vec4f(node.colors[p.vertices[i]].cwiseMax(0.f).cwiseMin(1.f))
                          : Vec4f(1, 1, 1, 1);
    }
};

template <int N, typename Get>
void pack(std::size_t first, std::size_t count, float* out, Get get) {
    for (std::size_t i = first; i < first + count; ++i, out += N) {
        const auto v = get(i);
        for (int k = 0; k < N; ++k) out[k] = v[k];
    }
}

}  // namespace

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
    return compose_to_root(
        n.transform, n.parent, [&](int i) { return nodes[std::size_t(i)].parent; },
        [&](int i) -> const Mat4d& { return nodes[std::size_t(i)].transform; });
}

Vec3f ExportModel::normal(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const {
    return VertexSource(*scene, n, p, scale).normal(i);
}

Vec3f ExportModel::position(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const {
    return VertexSource(*scene, n, p, scale).position(i);
}

Vec2f ExportModel::st(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const {
    return VertexSource(*scene, n, p, scale).st(i);
}

Vec2f ExportModel::uv(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const {
    return VertexSource(*scene, n, p, scale).uv(i);
}

Vec4f ExportModel::color(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const {
    return VertexSource(*scene, n, p, scale).color(i);
}

void ExportModel::positions(const ExportNode& n, const ExportPrimitive& p, std::size_t first,
                            std::size_t count, float* out) const {
    const VertexSource src(*scene, n, p, scale);
    if (count > 0 && p.vertices.is_range() && p.lift.empty()) {
        static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Vec3f arrays are float triples");
        // The parser's nodes: a primitive's vertices are one stretch of the
        // node's. x * 1.f is x to the bit, so an unscaled stretch is copied.
        const float* from = src.node.positions[p.vertices[first]].data();
        if (scale == 1.f)
            std::memcpy(out, from, 3 * count * sizeof(float));
        else
            for (std::size_t k = 0; k < 3 * count; ++k) out[k] = from[k] * scale;
        return;
    }
    pack<3>(first, count, out, [&](std::size_t i) { return src.position(i); });
}

const float* ExportModel::stored_positions(const ExportNode& n, const ExportPrimitive& p,
                                           std::size_t first) const {
    if (scale != 1.f || !p.vertices.is_range() || !p.lift.empty() || first >= p.vertices.size())
        return nullptr;
    return scene->nodes[n.node].positions[p.vertices[first]].data();
}

void ExportModel::normals(const ExportNode& n, const ExportPrimitive& p, std::size_t first,
                          std::size_t count, float* out) const {
    const VertexSource src(*scene, n, p, scale);
    pack<3>(first, count, out, [&](std::size_t i) { return src.normal(i); });
}

void ExportModel::uvs(const ExportNode& n, const ExportPrimitive& p, std::size_t first,
                      std::size_t count, float* out) const {
    const VertexSource src(*scene, n, p, scale);
    pack<2>(first, count, out, [&](std::size_t i) { return src.uv(i); });
}

void ExportModel::colors(const ExportNode& n, const ExportPrimitive& p, std::size_t first,
                         std::size_t count, float* out) const {
    const VertexSource src(*scene, n, p, scale);
    pack<4>(first, count, out, [&](std::size_t i) { return src.color(i); });
}

}  // namespace gdl
