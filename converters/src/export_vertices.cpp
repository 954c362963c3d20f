// The vertex values every writer writes, computed in one place so that glTF,
// OBJ and assimp output agree to the bit: the per-vertex accessors and the
// packed ones below share these helpers.
#include "gdl/export_model.hpp"

#include "gdl/scene_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace gdl {
namespace {

// The validator requires unit normals; a zero one (degenerate input) gets
// an arbitrary but valid direction rather than NaNs. The length as Eigen's
// norm() sums it, x^2 + (y^2 + z^2), written out so that unit_normals below
// gives the same bits four at a time.
constexpr float kShortest = 1e-20f;
inline Vec3f unit_normal(const Vec3f& v) {
    const float len = std::sqrt(v.x() * v.x() + (v.y() * v.y() + v.z() * v.z()));
    return len > kShortest ? Vec3f(v / len) : Vec3f(0, 0, 1);
}

// unit_normal of `count` normals, `in` to `out` (float triples): four at a
// time in SSE registers, the same operations lane by lane (IEEE sqrt and
// division are exact to the bit in either), the rest one by one.
void unit_normals(const float* in, std::size_t count, float* out) {
    std::size_t i = 0;
#ifdef __SSE2__
    const __m128 shortest = _mm_set1_ps(kShortest), one = _mm_set1_ps(1.f);
    for (; i + 4 <= count; i += 4, in += 12, out += 12) {
        // x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3 -> x0..x3, y0..y3, z0..z3
        const __m128 a = _mm_loadu_ps(in), b = _mm_loadu_ps(in + 4), c = _mm_loadu_ps(in + 8);
        const __m128 x0x1y1z1 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 3, 0));  // x0 x1 y1 z1
        const __m128 x2y2x3y3 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 1, 3, 2));  // x2 y2 x3 y3
        const __m128 x = _mm_shuffle_ps(x0x1y1z1, x2y2x3y3, _MM_SHUFFLE(2, 0, 1, 0));
        const __m128 y0z0y1z1 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 2, 1));  // y0 z0 y1 z1
        const __m128 z2z3 = _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 0, 3, 0));      // z2 z3 z2 z3
        const __m128 y = _mm_shuffle_ps(y0z0y1z1, x2y2x3y3, _MM_SHUFFLE(3, 1, 2, 0));
        const __m128 z = _mm_shuffle_ps(y0z0y1z1, z2z3, _MM_SHUFFLE(1, 0, 3, 1));
        const __m128 len = _mm_sqrt_ps(
            _mm_add_ps(_mm_mul_ps(x, x), _mm_add_ps(_mm_mul_ps(y, y), _mm_mul_ps(z, z))));
        const __m128 keep = _mm_cmpgt_ps(len, shortest);
        const __m128 ux = _mm_and_ps(keep, _mm_div_ps(x, len));
        const __m128 uy = _mm_and_ps(keep, _mm_div_ps(y, len));
        const __m128 uz = _mm_or_ps(_mm_and_ps(keep, _mm_div_ps(z, len)), _mm_andnot_ps(keep, one));
        // back: x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
        const __m128 xy01 = _mm_unpacklo_ps(ux, uy);                            // x0 y0 x1 y1
        const __m128 xy23 = _mm_unpackhi_ps(ux, uy);                            // x2 y2 x3 y3
        const __m128 z0x1 = _mm_shuffle_ps(uz, xy01, _MM_SHUFFLE(2, 2, 0, 0));  // z0 z0 x1 x1
        const __m128 y1z1 = _mm_shuffle_ps(xy01, uz, _MM_SHUFFLE(1, 1, 3, 3));  // y1 y1 z1 z1
        const __m128 z2x3 = _mm_shuffle_ps(uz, xy23, _MM_SHUFFLE(2, 2, 2, 2));  // z2 z2 x3 x3
        const __m128 y3z3 = _mm_shuffle_ps(xy23, uz, _MM_SHUFFLE(3, 3, 3, 1));  // y2 y3 z3 z3
        _mm_storeu_ps(out, _mm_shuffle_ps(xy01, z0x1, _MM_SHUFFLE(2, 0, 1, 0)));
        _mm_storeu_ps(out + 4, _mm_shuffle_ps(y1z1, xy23, _MM_SHUFFLE(1, 0, 2, 0)));
        _mm_storeu_ps(out + 8, _mm_shuffle_ps(z2x3, y3z3, _MM_SHUFFLE(2, 1, 2, 0)));
    }
#endif
    for (; i < count; ++i, in += 3, out += 3) {
        const Vec3f u = unit_normal(Vec3f(in[0], in[1], in[2]));
        out[0] = u.x();
        out[1] = u.y();
        out[2] = u.z();
    }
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
    if (count > 0 && src.has_normals && p.vertices.is_range()) {
        // A stretch of the node's normals (the parser's terrains).
        unit_normals(src.node.normals[p.vertices[first]].data(), count, out);
        return;
    }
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
