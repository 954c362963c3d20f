// Lowering of polygon, tmesh, qstrip, line and closedline
// (../shared/NPSGDL2.md §5).
#include "lower.hpp"
#include "polygon.hpp"
#include "terrain_reader.hpp"

#include "gdl/huge_pages.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <tuple>
#include <type_traits>

namespace gdl::detail {

namespace {

struct VertexIn {
    Eigen::Vector3d raw;  // as written (texgen linear reads this)
    Eigen::Vector3d pos;  // transformed
    Eigen::Vector3d normal{0, 0, 0};
    Eigen::Vector2d tc{0, 0};
    Eigen::Vector4d color{1, 1, 1, 1};
};

Eigen::Vector3d unit_or_zero(const Eigen::Vector3d& v) {
    double n = v.norm();
    return n > 0 && std::isfinite(n) ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

// A normal as written, through the normal matrix, made unit (zero stays zero).
Eigen::Vector3d placed_normal(const Eigen::Matrix3d& nm, const double* d) {
    return unit_or_zero((Eigen::RowVector3d(d[0], d[1], d[2]) * nm).transpose());
}

// placed_normal where nm is the identity: each component x * 1 + y * 0 + z * 0
// is x to the bit unless x is zero (then the zeros' signs decide its sign).
Eigen::Vector3d placed_normal_identity(const Eigen::Matrix3d& nm, const double* d) {
    if (d[0] == 0 || d[1] == 0 || d[2] == 0) return placed_normal(nm, d);
    return unit_or_zero(Eigen::Vector3d(d[0], d[1], d[2]));
}

// The one `normal` a primitive gives all its vertices, placed; zero when it
// gives none, or one for each vertex.
Eigen::Vector3d shared_normal(const ast::Primitive& p, const Eigen::Matrix3d& nm) {
    if (!p.normal || p.vertex_normals) return Eigen::Vector3d::Zero();
    const double d[3] = {p.normal->x, p.normal->y, p.normal->z};
    return placed_normal(nm, d);
}

// The scene model stores single precision. A value beyond it (as written, or
// after the matrix stack or texgen) would reach the writers as infinity, and
// glTF bounds as null: an error at its primitive instead.
template <typename V>
bool fits_float(const V& v) {
    return (v.array().abs() <= double(FLT_MAX)).all();  // false for NaN too
}

double diameter(const Eigen::Vector3d* pos, std::size_t n) {
    Box b;
    for (std::size_t i = 0; i < n; ++i) b.extend(pos[i]);
    return (b.max - b.min).norm();
}

// Room in a node's array for `more` elements. It grows geometrically:
// reserving the exact size per primitive would copy the whole node on every
// primitive (quadratic). `expect` > 0 (Lowerer::expected_growth) is how many
// times the text read so far the whole text is: the array then grows at once
// to what that text will need, extrapolated. Each doubling instead copies the
// array into fresh pages, which on a virtual machine cost about 2 ns a byte
// to have zeroed (bench/README.md, "Where the time goes"), and the copies
// together touch as much again as the array. A guess too large costs address
// space only: pages never written are never touched.
template <typename Vec>
void grow(Vec& a, std::size_t more, double expect = 0) {
    const std::size_t need = a.size() + more;
    if (need <= a.capacity()) return;
    // A guess that fell short grows by half: copies stay linear in all.
    const std::size_t cap = expect > 0
                                ? std::max({need, a.capacity() + a.capacity() / 2,
                                            std::size_t(double(a.size()) * expect * 1.05) + more})
                                : std::max(need, 2 * a.capacity());
    a.reserve(cap);
    advise_huge_pages(a.data(), a.capacity() * sizeof(a[0]));
}

// Scratch reused across primitives: a terrain of millions of small polygons
// would otherwise allocate and free a vector for each.
std::vector<std::uint32_t>& local_indices() {
    thread_local std::vector<std::uint32_t> local;
    local.clear();
    return local;
}

// Appends vertices and indices to a node, keeping its optional arrays
// (texcoords, colors) either empty or as long as its positions.
class NodeWriter {
public:
    // `sphere`: texgen spheremap, whose coordinates come from each vertex's
    // final normal (known only when the vertex is added).
    NodeWriter(Node& n, bool tc, bool col, bool sphere = false)
        : n_(n), tc_(tc || sphere), col_(col), sphere_(sphere) {
        if (tc && n.texcoords.size() != n.positions.size())
            n.texcoords.resize(n.positions.size(), Vec2f::Zero());
        if (col && n.colors.size() != n.positions.size())
            n.colors.resize(n.positions.size(), Vec4f::Ones());
    }
    // The node's first primitive starts the arrays itself: "empty" there
    // does not mean "this node has none".
    std::uint32_t add(const VertexIn& v, const Eigen::Vector3d& normal) {
        auto i = std::uint32_t(n_.positions.size());
        n_.positions.push_back(v.pos.cast<float>());
        n_.normals.push_back(normal.cast<float>());
        if (tc_ || !n_.texcoords.empty())
            n_.texcoords.push_back(sphere_ ? sphere_map_coords(normal)
                                   : tc_   ? Vec2f(v.tc.cast<float>())
                                           : Vec2f::Zero());
        if (col_ || !n_.colors.empty())
            n_.colors.push_back(col_ ? Vec4f(v.color.cast<float>()) : Vec4f::Ones());
        return i;
    }
    // A vertex of a primitive without texcoords or colors, into a node that
    // has none either (plain() says so): no VertexIn to fill.
    bool plain() const { return !tc_ && !col_ && n_.texcoords.empty() && n_.colors.empty(); }
    void add_plain(const Eigen::Vector3d& pos, const Eigen::Vector3d& normal) {
        n_.positions.push_back(pos.cast<float>());
        n_.normals.push_back(normal.cast<float>());
    }
    // Room for `verts` more (see grow()).
    void reserve(std::size_t verts, double expect = 0) {
        grow(n_.positions, verts, expect);
        grow(n_.normals, verts, expect);
    }

private:
    Node& n_;
    bool tc_, col_, sphere_;
};

}  // namespace

void Lowerer::lower(ast::Primitive& p) {
    using K = ast::PrimitiveKind;
    const std::uint32_t n = p.count.value;
    const char* word = ast::kind_word(p.kind);
    auto too_few = [&](const char* need) {
        error(p.count.offset(),
              std::string("a ") + word + " needs " + need + ", found " + std::to_string(n));
    };
    switch (p.kind) {
    case K::Polygon:
        if (n < 3) too_few("at least 3 vertices");
        break;
    case K::TMesh:
        if (n < 3) too_few("at least 3 vertices");
        break;
    case K::QStrip:
        if (n < 4 || n % 2) too_few("an even vertex count of at least 4");
        break;
    case K::Line:
        if (n < 2) too_few("at least 2 vertices");
        break;
    case K::ClosedLine:
        if (n < 3) too_few("at least 3 vertices");
        break;
    }

    if (s_.options.compact_triangles) return lower_compact_triangle(p);
    if (p.kind == K::Polygon && n <= kPlainPolygon && !p.texcoords && !p.colors &&
        state_.texgen.mode == TexGenMode::Off && node().texcoords.empty() && node().colors.empty())
        return lower_plain_polygon(p);

    // Read and transform the vertices.
    const RowMat4& m = stack_.current();
    const Eigen::Matrix3d& nm = stack_.normal_matrix();
    const TexGen& g = state_.texgen;
    const bool gen = g.mode == TexGenMode::Linear || g.mode == TexGenMode::Contour;
    // Scratch reused across primitives: a terrain of millions of small
    // polygons would otherwise allocate and free two vectors for each.
    thread_local std::vector<VertexIn> v;
    thread_local std::vector<Eigen::Vector3d> pos;
    v.assign(n, VertexIn{});
    const std::uint32_t stride = p.stride();
    const bool given_normals = p.vertex_normals || p.normal;
    const Eigen::Vector3d shared = shared_normal(p, nm);
    for (std::uint32_t i = 0; i < n; ++i) {
        const double* d = p.data.data() + std::size_t(i) * stride;
        VertexIn& o = v[i];
        o.raw = {d[0], d[1], d[2]};
        o.pos = transform_point(m, o.raw);
        d += 3;
        if (p.vertex_normals) {
            o.normal = placed_normal(nm, d);
            d += 3;
        } else {
            o.normal = shared;
        }
        if (p.texcoords) {
            o.tc = {d[0], d[1]};
            d += 2;
        }
        if (p.colors) o.color = {d[0], d[1], d[2], d[3]};
        if (gen) o.tc = texgen_coords(g, o.raw, o.pos);
        if (!fits_float(o.pos) || !fits_float(o.tc) || !fits_float(o.color))
            beyond_float(p, i, o.pos, gen);
    }

    Primitive out = start_primitive(p);
    const bool sphere = g.mode == TexGenMode::SphereMap;
    out.has_texcoords = p.texcoords || gen || sphere;
    out.has_colors = p.colors;
    Node& nd = node();
    NodeWriter w(nd, out.has_texcoords, out.has_colors, sphere);
    out.first_index = std::uint32_t(nd.indices.size());
    auto& idx = nd.indices;

    switch (p.kind) {
    case K::Polygon: {
        pos.resize(n);
        for (std::uint32_t i = 0; i < n; ++i) pos[i] = v[i].pos;
        std::vector<std::uint32_t>& local = local_indices();
        const PolygonFaces f = polygon_faces(p, pos.data(), local);
        out.flat = !given_normals && f.planar;
        out.topology = f.topology;
        w.reserve(n);
        const std::uint32_t base = std::uint32_t(nd.positions.size());
        for (std::uint32_t i = 0; i < n; ++i) w.add(v[i], given_normals ? v[i].normal : f.face);
        for (auto i : local) idx.push_back(base + i);
        break;
    }
    case K::Line:
    case K::ClosedLine: {
        out.topology = p.kind == K::Line ? Topology::LineStrip : Topology::LineLoop;
        w.reserve(n);
        for (std::uint32_t i = 0; i < n; ++i) idx.push_back(w.add(v[i], v[i].normal));
        break;
    }
    case K::QStrip:
    case K::TMesh: {
        // Triangles as IRIS GL draws them, each keeping the first one's
        // winding: a new vertex makes a triangle with both registers, ordered
        // so it crosses their shared edge opposite to the previous triangle.
        std::vector<std::array<std::uint32_t, 3>> tris;
        if (p.kind == K::QStrip) {
            for (std::uint32_t i = 0; i + 3 < n; i += 2) {
                tris.push_back({i, i + 1, i + 2});
                tris.push_back({i + 2, i + 1, i + 3});
            }
        } else {
            std::uint32_t older = 0, newer = 1;
            std::array<std::uint32_t, 3> prev{};
            std::size_t s = 0;
            auto apply_swaps = [&](std::uint32_t before) {
                while (s < p.swaps.size() && p.swaps[s] == before) {
                    std::swap(older, newer);
                    ++s;
                }
            };
            // A swap before the first vertex exchanges two empty registers
            // (and one after the last precedes no vertex): IRIS GL draws the
            // same mesh without it.
            const auto leading =
                std::size_t(std::upper_bound(p.swaps.begin(), p.swaps.end(), 0u) - p.swaps.begin());
            const auto trailing =
                std::size_t(p.swaps.end() - std::lower_bound(p.swaps.begin(), p.swaps.end(), n));
            if (leading > 0)
                warning(p.offset(),
                        "'swap' before the first vertex of a tmesh has no effect "
                        "(it exchanges two empty registers)");
            if (trailing > 0)
                warning(p.offset(), "'swap' after the last vertex of a tmesh has no effect");
            s = leading;
            apply_swaps(1);
            for (std::uint32_t i = 2; i < n; ++i) {
                apply_swaps(i);
                std::array<std::uint32_t, 3> t;
                if (i == 2) {
                    t = {0, 1, 2};
                } else {
                    bool forward = false;  // does prev hold the edge older -> newer?
                    for (int k = 0; k < 3; ++k)
                        if (prev[std::size_t(k)] == older &&
                            prev[std::size_t((k + 1) % 3)] == newer)
                            forward = true;
                    t = forward ? std::array<std::uint32_t, 3>{newer, older, i}
                                : std::array<std::uint32_t, 3>{older, newer, i};
                }
                tris.push_back(t);
                prev = t;
                older = newer;  // the new vertex replaces the older register
                newer = i;
            }
        }
        const bool plain_strip = p.swaps.empty() || p.kind == K::QStrip;
        if (given_normals) {
            w.reserve(n);
            const std::uint32_t base = std::uint32_t(nd.positions.size());
            for (std::uint32_t i = 0; i < n; ++i) w.add(v[i], v[i].normal);
            if (plain_strip) {
                out.topology = Topology::TriangleStrip;
                for (std::uint32_t i = 0; i < n; ++i) idx.push_back(base + i);
            } else {
                out.topology = Topology::Triangles;
                for (auto& t : tris)
                    for (auto i : t) idx.push_back(base + i);
            }
        } else {
            // No normals given: flat facets by Newell's method, so vertices
            // are not shared between facets (a quad's two triangles share one).
            out.topology = Topology::Triangles;
            out.flat = p.kind == K::TMesh;  // a qstrip's quad need not be planar
            w.reserve(p.kind == K::QStrip ? 2 * tris.size() : 3 * tris.size());
            Eigen::Vector3d last = Eigen::Vector3d::UnitZ();
            const std::size_t facet = p.kind == K::QStrip ? 2 : 1;
            for (std::size_t f = 0; f < tris.size(); f += facet) {
                Eigen::Vector3d nrm;
                if (facet == 2) {
                    const std::uint32_t q = std::uint32_t(f);  // quad (q, q+1, q+3, q+2)
                    Eigen::Vector3d quad[4] = {v[q].pos, v[q + 1].pos, v[q + 3].pos, v[q + 2].pos};
                    nrm = newell_normal(quad, 4);
                } else {
                    const auto& t = tris[f];
                    nrm = (v[t[1]].pos - v[t[0]].pos).cross(v[t[2]].pos - v[t[0]].pos);
                }
                if (nrm.norm() > 0) last = nrm.normalized();
                if (facet == 2) {
                    const std::uint32_t q = std::uint32_t(f);
                    std::uint32_t a = w.add(v[q], last), b = w.add(v[q + 1], last),
                                  c = w.add(v[q + 2], last), d = w.add(v[q + 3], last);
                    idx.insert(idx.end(), {a, b, c, c, b, d});
                } else {
                    for (auto i : tris[f]) idx.push_back(w.add(v[i], last));
                }
            }
        }
        break;
    }
    }
    out.index_count = std::uint32_t(idx.size() - out.first_index);
    nd.primitives.push_back(out);
}

Primitive Lowerer::start_primitive(ast::Primitive& p) {
    Primitive out;
    out.kind = static_cast<PrimitiveKind>(p.kind);
    out.state = s_.intern(state_);
    out.source_vertices = p.count.value;
    if (p.line > 0)
        src_.seek_line(p.offset(), p.line, p.column);
    else
        std::tie(p.line, p.column) = src_.line_column(p.offset());
    out.loc = {src_.file_index, p.line, p.column};
    if (in_decal_) {
        out.decal_set = decal_set_;
        out.decal_layer = decal_layer_++;
    }
    return out;
}

void Lowerer::beyond_float(const ast::Primitive& p, std::uint32_t i, const Eigen::Vector3d& pos,
                           bool texgen) const {
    char where[96];
    std::snprintf(where, sizeof where, "%g %g %g", pos.x(), pos.y(), pos.z());
    error(p.offset(), "vertex " + std::to_string(i + 1) + " of the " + ast::kind_word(p.kind) +
                          " (at " + where + " after the matrix stack" + (texgen ? ", texgen" : "") +
                          ") has a value beyond single precision (about 3.4e38)");
}

Lowerer::PolygonFaces Lowerer::polygon_faces(const ast::Primitive& p, const Eigen::Vector3d* pos,
                                             std::vector<std::uint32_t>& local) const {
    const std::uint32_t n = p.count.value;
    PolygonFaces f;
    f.face = facet_normal(p, pos);
    if (n > 3) {
        const double size = diameter(pos, n);
        double off = planarity_error(pos, n, f.face);
        f.planar = off <= 1e-4 * size;
        if (!f.planar) warning_made(p.offset(), [off] { return not_planar_warning(off); });
    }
    // A non-degenerate triangle is convex.
    if (n > 3 && !is_convex(pos, n, f.face)) {
        if (ear_clip(pos, n, f.face, local))
            f.topology = Topology::Triangles;
        else
            warning(p.offset(), "polygon is self-intersecting; kept as the 1994 loader's strip");
    }
    if (f.topology == Topology::TriangleStrip) strip_order(n, local);
    return f;
}

Eigen::Vector3d Lowerer::facet_normal(const ast::Primitive& p, const Eigen::Vector3d* pos) const {
    const std::uint32_t n = p.count.value;
    const Eigen::Vector3d newell = newell_normal(pos, n);
    const double size = diameter(pos, n);
    if (!(newell.norm() > 1e-12 * size * size) || size == 0)
        error(p.offset(), "degenerate polygon: its area is zero");
    return newell.normalized();
}

// The polygons of a terrain: a few vertices with at most normals, in a node
// without texcoords or colors. The general path's result, without filling a
// VertexIn (texcoords, colors, the untransformed copy) for each vertex.
void Lowerer::lower_plain_polygon(ast::Primitive& p) {
    const std::uint32_t n = p.count.value;
    const RowMat4& m = stack_.current();
    const Eigen::Matrix3d& nm = stack_.normal_matrix();
    const std::uint32_t stride = p.stride();
    const bool given_normals = p.vertex_normals || p.normal;
    Eigen::Vector3d pos[kPlainPolygon], normal[kPlainPolygon];
    const Eigen::Vector3d shared = shared_normal(p, nm);
    for (std::uint32_t i = 0; i < n; ++i) {
        const double* d = p.data.data() + std::size_t(i) * stride;
        pos[i] = transform_point(m, Eigen::Vector3d(d[0], d[1], d[2]));
        normal[i] = p.vertex_normals ? placed_normal(nm, d + 3) : shared;
        if (!fits_float(pos[i])) beyond_float(p, i, pos[i], false);
    }
    Primitive out = start_primitive(p);
    Node& nd = node();
    NodeWriter w(nd, false, false);
    out.first_index = std::uint32_t(nd.indices.size());
    std::vector<std::uint32_t>& local = local_indices();
    const PolygonFaces f = polygon_faces(p, pos, local);
    out.flat = !given_normals && f.planar;
    out.topology = f.topology;
    const double expect = expected_growth(p);
    w.reserve(n, expect);
    const std::uint32_t base = std::uint32_t(nd.positions.size());
    for (std::uint32_t i = 0; i < n; ++i) w.add_plain(pos[i], given_normals ? normal[i] : f.face);
    grow(nd.indices, local.size(), expect);
    for (auto i : local) nd.indices.push_back(base + i);
    out.index_count = std::uint32_t(nd.indices.size() - out.first_index);
    grow(nd.primitives, 1, expect);
    nd.primitives.push_back(out);
}

bool is_identity(const RowMat4& m, const Eigen::Matrix3d& nm) {
    static const RowMat4 identity = RowMat4::Identity();
    return std::memcmp(m.data(), identity.data(), sizeof(double) * 16) == 0 &&
           nm == Eigen::Matrix3d::Identity();
}

namespace {

// The first `n` vertices of `p` placed as the general path places them, into
// `v` (double) and `out`. False for a value beyond float.
bool place_vertices(const ast::Primitive& p, std::uint32_t n, const RowMat4& m,
                    const Eigen::Matrix3d& nm, bool identity, Eigen::Vector3d* v,
                    const CompactVertices& out) {
    const std::uint32_t stride = p.stride();
    Vec3f* const pos = out.pos;
    Vec3f* const normal = out.normal;
    const Eigen::Vector3d shared = normal ? shared_normal(p, nm) : Eigen::Vector3d::Zero();
    // A vertex's fields: X Y Z [NX NY NZ] [S T] [R G B A].
    const std::uint32_t given_tc = p.vertex_normals ? 6 : 3;
    const std::uint32_t given_color = given_tc + (p.texcoords ? 2 : 0);
    // A sphere map's coordinates: from the normals, below, or from the face
    // (sphere_map_faces).
    const bool sphere = out.gen && out.gen->mode == TexGenMode::SphereMap;
    for (std::uint32_t i = 0; i < n; ++i) {
        const double* d = p.data.data() + std::size_t(i) * stride;
        // Through the identity, transform_point's x * 1 + y * 0 + z * 0 + 0
        // is x to the bit, but -0 comes out +0 (the last + 0 makes it so,
        // whatever the signs before): x + 0, exactly.
        v[i] = identity ? Eigen::Vector3d(d[0] + 0.0, d[1] + 0.0, d[2] + 0.0)
                        : transform_point(m, Eigen::Vector3d(d[0], d[1], d[2]));
        if (!fits_float(v[i])) return false;
        pos[i] = v[i].cast<float>();
        if (out.tc) {
            // Generated coordinates replace given ones, which the general
            // path still reads (a value beyond float is its error).
            const Eigen::Vector2d t =
                out.gen && !sphere
                    ? texgen_coords(*out.gen, Eigen::Vector3d(d[0], d[1], d[2]), v[i])
                : p.texcoords ? Eigen::Vector2d(d[given_tc], d[given_tc + 1])
                              : Eigen::Vector2d::Zero();
            if (!fits_float(t)) return false;
            out.tc[i] = t.cast<float>();
        }
        if (out.color) {
            const double* c = d + given_color;
            const Eigen::Vector4d rgba(c[0], c[1], c[2], c[3]);
            if (!fits_float(rgba)) return false;
            out.color[i] = rgba.cast<float>();
        }
        if (normal) {
            const Eigen::Vector3d placed = !p.vertex_normals ? shared
                                           : identity        ? placed_normal_identity(nm, d + 3)
                                                             : placed_normal(nm, d + 3);
            normal[i] = placed.cast<float>();
            if (sphere) out.tc[i] = sphere_map_coords(placed);
        }
    }
    return true;
}

// A sphere map over a polygon without normals: each vertex's coordinates
// from the face normal (facet_normal's: its Newell vector made unit), as the
// general path gives it that normal. Nothing else is done: the unit normal
// is not made for the polygons of other terrains.
void sphere_map_faces(std::uint32_t n, const Eigen::Vector3d& newell, const CompactVertices& out) {
    if (out.normal || !out.gen || out.gen->mode != TexGenMode::SphereMap) return;
    const Vec2f tc = sphere_map_coords(newell.normalized());
    for (std::uint32_t i = 0; i < n; ++i) out.tc[i] = tc;
}

}  // namespace

bool compact_triangle(const ast::Primitive& p, const RowMat4& m, const Eigen::Matrix3d& nm,
                      bool identity, const CompactVertices& out) {
    Eigen::Vector3d v[3];
    if (!place_vertices(p, 3, m, nm, identity, v, out)) return false;
    // facet_normal's test, without the unit normal a flat facet does not keep.
    const Eigen::Vector3d newell = newell_normal(v, std::integral_constant<std::size_t, 3>());
    const double size = diameter(v, 3);
    if (!(newell.norm() > 1e-12 * size * size) || size == 0) return false;
    sphere_map_faces(3, newell, out);
    return true;
}

std::string not_planar_warning(double off) {
    return "polygon is not planar: a vertex lies " + std::to_string(off) + " off its plane";
}

bool compact_quad(const ast::Primitive& p, const RowMat4& m, const Eigen::Matrix3d& nm,
                  bool identity, const CompactVertices& out, double& off_plane) {
    Eigen::Vector3d v[4];
    if (!place_vertices(p, 4, m, nm, identity, v, out)) return false;
    // polygon_faces' tests: facet_normal's area, the planarity warning's
    // bound, and convexity (else ear clipping or the self-intersection
    // warning).
    const Eigen::Vector3d newell = newell_normal(v, std::integral_constant<std::size_t, 4>());
    const double size = diameter(v, 4);
    if (!(newell.norm() > 1e-12 * size * size) || size == 0) return false;
    const Eigen::Vector3d face = newell.normalized();
    const double off = planarity_error(v, 4, face);
    off_plane = -1;
    if (!(off <= 1e-4 * size)) {
        // Warned about; without normals, its facets are not flat: its
        // vertices take the face normal.
        if (!out.normal && !out.face) return false;
        off_plane = off;
    }
    if (out.face) *out.face = face.cast<float>();
    sphere_map_faces(4, newell, out);
    return is_convex(v, 4, face);
}

// The general path's triangle (lower_plain_polygon: the same checks, the
// same positions and given normals), appended to the node's last primitive
// when that is a compact run it continues.
void Lowerer::lower_compact_triangle(ast::Primitive& p) {
    const TexGenMode texgen = state_.texgen.mode;
    if (p.kind != ast::PrimitiveKind::Polygon || p.count.value != 3 || p.texcoords || p.colors ||
        texgen != TexGenMode::Off || in_decal_)
        throw CompactFormUnsupported();
    Node& nd = node();
    const bool given_normals = p.vertex_normals || p.normal;
    // A node holds normals for all its vertices or for none.
    if (!nd.positions.empty() && (nd.normals.size() == nd.positions.size()) != given_normals)
        throw CompactFormUnsupported();
    const RowMat4& m = stack_.current();
    const Eigen::Matrix3d& nm = stack_.normal_matrix();
    Vec3f pos[3], normal[3];
    if (!compact_triangle(p, m, nm, false, {pos, given_normals ? normal : nullptr})) {
        // The general path's error, in its order.
        Eigen::Vector3d v[3];
        for (std::uint32_t i = 0; i < 3; ++i) {
            const double* d = p.data.data() + std::size_t(i) * p.stride();
            v[i] = transform_point(m, Eigen::Vector3d(d[0], d[1], d[2]));
            if (!fits_float(v[i])) beyond_float(p, i, v[i], false);
        }
        facet_normal(p, v);
    }
    const auto base = std::uint32_t(nd.positions.size());
    const std::uint32_t state = s_.intern(state_);
    const bool flat = !given_normals;
    const double expect = expected_growth(p);
    grow(nd.positions, 3, expect);
    nd.positions.insert(nd.positions.end(), pos, pos + 3);
    if (given_normals) {
        grow(nd.normals, 3, expect);
        nd.normals.insert(nd.normals.end(), normal, normal + 3);
    }
    if (!nd.primitives.empty()) {
        Primitive& last = nd.primitives.back();
        if (last.indices_implied && last.state == state && last.flat == flat &&
            last.first_index + last.index_count == base) {
            last.index_count += 3;
            last.source_vertices += 3;
            return;
        }
    }
    Primitive out = start_primitive(p);
    out.topology = Topology::Triangles;
    out.flat = flat;
    out.indices_implied = true;
    out.first_index = base;
    out.index_count = 3;
    nd.primitives.push_back(out);
}

bool Lowerer::lower_terrain() {
    Node& nd = node();
    if (!s_.options.compact_triangles || in_decal_ || !nd.positions.empty() ||
        !nd.primitives.empty())
        return false;
    // The state commands before the polygons are lowered once they are read:
    // none of them moves a vertex.
    std::vector<ast::Command> header;
    const char* from = nullptr;
    if (!read_terrain_header(src_, header, from)) return false;
    // The texgen the polygons are read under: the current one, or the
    // header's last.
    TexGen gen = state_.texgen;
    for (const ast::Command& c : header)
        if (const auto* t = std::get_if<ast::TexGen>(&c)) gen = lowered_texgen(*t);
    const bool generates = gen.mode != TexGenMode::Off;
    std::size_t first = 0;
    TerrainLayout layout;
    std::vector<OffPlane> off_plane;
    const std::uint32_t& count = layout.vertices;
    bool unholdable = false;
    const bool read =
        read_terrain(src_, from, stack_.current(), stack_.normal_matrix(),
                     generates ? &gen : nullptr, nd, first, layout, off_plane, unholdable);
    if (!read || nd.positions.size() / count * (count == 4 ? 6 : 3) >
                     std::numeric_limits<std::uint32_t>::max()) {
        nd.positions.clear();
        nd.normals.clear();
        nd.texcoords.clear();
        nd.colors.clear();
        // Lowering the commands one by one (lower_compact_triangle) holds
        // plain triangles outside a texgen only: where the reader found
        // anything else, the general reading now, not after that one.
        if (!read && (generates || unholdable)) throw CompactFormUnsupported();
        return false;
    }
    for (ast::Command& c : header) (*this)(c);
    const std::size_t verts = nd.positions.size();
    if (count == 4) {
        // A convex quad's strip 0 1 3 2 (0 1 3, then 3 1 2): what the general
        // path's four vertices and strip give the export, as one list of
        // triangles over the quads' own vertices.
        nd.indices.reserve(verts / 4 * 6);
        advise_huge_pages(nd.indices.data(), nd.indices.capacity() * sizeof(std::uint32_t));
        for (auto q = std::uint32_t(0); q < verts; q += 4)
            nd.indices.insert(nd.indices.end(), {q, q + 1, q + 3, q + 3, q + 1, q + 2});
    }
    // What lower_compact_triangle makes of the same file: one run.
    Primitive out;
    out.kind = PrimitiveKind::Polygon;
    out.topology = Topology::Triangles;
    out.state = s_.intern(state_);
    out.source_vertices = std::uint32_t(verts);
    const auto [line, column] = src_.line_column(first);
    out.loc = {src_.file_index, line, column};
    // Without normals: given none, and every quad planar.
    out.flat = nd.normals.empty();
    out.has_texcoords = layout.texcoords;
    out.has_colors = layout.colors;
    out.indices_implied = count == 3;
    out.first_index = 0;
    out.index_count = std::uint32_t(count == 3 ? verts : nd.indices.size());
    nd.primitives.push_back(out);
    if (nd.parent < 0 && s_.options.on_terrain_read) s_.options.on_terrain_read(src_.name());
    // The general path's warnings, in file order.
    for (const OffPlane& w : off_plane)
        warning_made(w.offset, [&w] { return not_planar_warning(w.off); });
    return true;
}

double Lowerer::expected_growth(const ast::Primitive& p) const {
    // Extrapolated from a sixty-fourth of the text at least, so that the
    // guess is at most what a text of that size made of this part would
    // need: a large file's head alone says little about its tail.
    const std::size_t read = p.offset(), total = src_.size();
    if (read < (std::size_t(1) << 20) || read < total / 64) return 0;
    return double(total) / double(read);
}

}  // namespace gdl::detail
