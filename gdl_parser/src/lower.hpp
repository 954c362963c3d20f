// Lowering: executes the commands of one file (or one `loadunit`) against
// the session's definitions and a fresh matrix stack, appending geometry to
// one scene node. This is the only code that reads the AST.
#pragma once

#include "ast.hpp"
#include "matrix_stack.hpp"
#include "source.hpp"

#include "gdl/scene.hpp"
#include "gdl/session.hpp"

#include <optional>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace gdl {

// The current rendering state while reading: what a primitive takes.
struct CurrentState {
    int material = -1;
    int texture = -1;
    int texenv = -1;
    TexGen texgen;
};

// What a loading session shares between all its files.
struct Session::Impl {
    LoadOptions options;
    Scene scene;
    Diagnostics diagnostics;
    std::unordered_map<std::string, int> materials, textures, texenvs, lights, light_models;
    std::map<std::tuple<float, float, float, float>, int> setcolor_materials;
    std::map<std::vector<double>, std::uint32_t> state_ids;
    // The state interned last and its id: consecutive primitives mostly share
    // one, and the lookup above allocates its key.
    std::optional<std::pair<CurrentState, std::uint32_t>> last_state;
    std::vector<std::string> include_stack;  // canonical paths of the files being read
    std::size_t total_bytes = 0;
    std::uint32_t decal_sets = 0;

    // Reads `path` into a new node (a root when `parent` < 0). `from` and
    // `at` locate the `loadunit` that asked for it, for errors.
    std::uint32_t load_file(const std::string& path, int parent, const detail::RowMat4& outer,
                            const CurrentState& state, const detail::SourceText* from,
                            std::size_t at);
    std::uint32_t load_source(detail::SourceText& src, const std::string& base_dir, int parent,
                              const detail::RowMat4& outer, const CurrentState& state);
    std::uint32_t intern(const CurrentState& s);
    std::uint32_t intern_new(const CurrentState& s);
    // Finds a relative name beside `base_dir`, then in the include directories.
    std::string resolve(const std::string& name, const std::string& base_dir,
                        std::vector<std::string>* tried) const;
};

namespace detail {

// Where compact_triangle and compact_quad put a polygon's vertices, as the
// general path makes them, as floats: the positions always, the others
// where not null.
struct CompactVertices {
    Vec3f* pos = nullptr;
    Vec3f* normal = nullptr;  // its given normals (the polygon's `normal` or each vertex's)
    // Its texture coordinates: those texgen `gen` makes when `gen` is not
    // null (linear or contour: texgen_coords; a sphere map: sphere_map_coords
    // of each vertex's normal, given or the face's), else those given
    // (`texcoords`).
    Vec2f* tc = nullptr;
    const TexGen* gen = nullptr;
    Vec4f* color = nullptr;  // its given colours (`colors`)
    // A quad without normals: its face normal (the general path gives each
    // of its vertices that normal; the export writes it once a quad of the
    // node is not planar).
    Vec3f* face = nullptr;
};

// The compact form's triangle `p`: its vertices placed by m (normals by nm)
// into `out`; false where lowering it reports an error (a value beyond
// float, zero area). `identity`: m and nm are exactly the identity
// (is_identity), which are then skipped where that gives the same bits.
bool compact_triangle(const ast::Primitive& p, const RowMat4& m, const Eigen::Matrix3d& nm,
                      bool identity, const CompactVertices& out);
// A `polygon 4` of a terrain as the general path lowers it: its vertices
// into `out`, in the order written; `off_plane` how far a vertex lies off
// its plane when lowering warns that it is not planar (not_planar_warning),
// else negative. False where lowering reports an error (a value beyond
// float, zero area), where it makes other than the strip 0 1 3 2 of a
// convex quad, or where a quad with neither normals nor room for its face
// normal (out.normal, out.face null) is not planar (its facets then not
// flat).
bool compact_quad(const ast::Primitive& p, const RowMat4& m, const Eigen::Matrix3d& nm,
                  bool identity, const CompactVertices& out, double& off_plane);
// The state a `texgen` command makes current.
TexGen lowered_texgen(const ast::TexGen& c);
// Texgen `g` (linear or contour) at a vertex written at `raw` and placed at
// `pos`: linear reads the first, contour the second (NPSGDL2.md §3). Inline:
// a terrain's every vertex takes it. Each inlined copy gives the same bits:
// gdl_parser is built without -ffast-math and with -ffp-contract=off.
inline Eigen::Vector2d texgen_coords(const TexGen& g, const Eigen::Vector3d& raw,
                                     const Eigen::Vector3d& pos) {
    const Eigen::Vector3d& q = g.mode == TexGenMode::Linear ? raw : pos;
    const Eigen::Vector4d h(q.x(), q.y(), q.z(), 1.0);
    return {g.s_plane.dot(h), g.t_plane.dot(h)};
}
// IRIS GL's sphere map for a viewer at infinity looking down -Z, the
// model's own axes taken as the eye's: the reflection of the view ray about
// unit normal n gives s = nx / 2 + 1/2, t = ny / 2 + 1/2. A viewer that
// draws the state's texgen (OpenGL's GL_SPHERE_MAP) does it exactly. A
// vertex's coordinates from its final normal, in double as the lowering
// holds it.
inline Vec2f sphere_map_coords(const Eigen::Vector3d& n) {
    return Vec2f(float(0.5 + 0.5 * n.x()), float(0.5 + 0.5 * n.y()));
}
// The lowering's warning for a polygon whose vertex lies `off` its plane.
std::string not_planar_warning(double off);
// m and its normal matrix nm are the identity, exactly (a -0 off the
// diagonal of nm counts as 0: it moves no nonzero component).
bool is_identity(const RowMat4& m, const Eigen::Matrix3d& nm);

class Lowerer {
public:
    Lowerer(Session::Impl& session, SourceText& src, std::string base_dir, std::uint32_t node,
            const RowMat4& outer, const CurrentState& state);
    void operator()(ast::Command& cmd);
    void finish();  // end-of-file checks

private:
    Session::Impl& s_;
    SourceText& src_;
    std::string base_dir_;
    std::uint32_t node_;
    MatrixStack stack_;
    CurrentState state_;
    std::vector<std::size_t> pushes_;  // offsets of the open pushmatrix commands
    bool in_decal_ = false;
    std::size_t decal_at_ = 0;
    std::uint32_t decal_set_ = 0, decal_layer_ = 0;
    std::size_t bounds_at_ = 0;

    Node& node() { return s_.scene.nodes[node_]; }
    [[noreturn]] void error(std::size_t offset, std::string message) const;
    void warning(std::size_t offset, std::string message) const;
    // A warning whose text `message()` makes only when it is wanted
    // (Diagnostics::wanted), else counted: for one a file can make millions of.
    template <typename Message>
    void warning_made(std::size_t offset, Message&& message) const {
        if (s_.diagnostics.wanted(Severity::Warning))
            warning(offset, message());
        else
            s_.diagnostics.skip(Severity::Warning);
    }
    // The offset of the k-th token after the one at `offset` (k = 0: itself).
    std::size_t token_offset(std::size_t offset, int k) const;
    void check_range(const std::vector<double>& v, std::size_t offset, int first_token, double lo,
                     double hi, const char* what) const;
    int lookup(const std::unordered_map<std::string, int>& table, const ast::Name& name,
               const char* kind) const;
    template <typename Table>
    void define(Table& table, std::unordered_map<std::string, int>& names, const ast::Name& name,
                const char* kind, typename Table::value_type item);

    void lower(ast::Primitive&);
    // A polygon of at most kPlainPolygon vertices, without texcoords, colors
    // or texgen: the terrains' polygons (lower_primitive.cpp).
    static constexpr std::uint32_t kPlainPolygon = 8;
    void lower_plain_polygon(ast::Primitive&);
    // A triangle into a node of LoadOptions::compact_triangles; throws
    // CompactFormUnsupported for what the compact form does not hold.
    void lower_compact_triangle(ast::Primitive&);

public:
    // With LoadOptions::compact_triangles, at the start of the node: the
    // whole text, when it is a terrain of triangles (terrain_reader.hpp),
    // read into the node as lower_compact_triangle would lower it; false,
    // the node untouched, when it is not one.
    bool lower_terrain();

private:
    // A polygon's unit facet normal (Newell's); the error for a degenerate one.
    Eigen::Vector3d facet_normal(const ast::Primitive&, const Eigen::Vector3d* pos) const;
    // How many times the text read so far (up to `p`) the node's whole text
    // is, for growing its arrays once (lower_primitive.cpp, grow()); 0 while
    // too little of it is read to tell.
    double expected_growth(const ast::Primitive& p) const;
    // What every primitive's record starts with: kind, state, count, source
    // position (counted here if the reader did not), decal layer.
    Primitive start_primitive(ast::Primitive&);
    // The error for vertex i whose position (or texcoords, colors) leaves float.
    [[noreturn]] void beyond_float(const ast::Primitive&, std::uint32_t i,
                                   const Eigen::Vector3d& pos, bool texgen) const;
    struct PolygonFaces {
        Eigen::Vector3d face;  // the unit facet normal (Newell's)
        bool planar = true;
        Topology topology = Topology::TriangleStrip;
    };
    // A polygon's facet normal, planarity and triangles (into `local`, its
    // own vertex indices); errors for a degenerate one, warnings for one
    // that is not planar or not simple.
    PolygonFaces polygon_faces(const ast::Primitive&, const Eigen::Vector3d* pos,
                               std::vector<std::uint32_t>& local) const;
    void lower(const ast::PushMatrix&);
    void lower(const ast::PopMatrix&);
    void lower(const ast::LocalMatrix&) { stack_.reset_level(); }
    void lower(const ast::Translate& t) { stack_.set_translate(t.x, t.y, t.z); }
    void lower(const ast::Scale& t) { stack_.set_scale(t.x, t.y, t.z); }
    void lower(const ast::Rotate& r) { stack_.set_rotate(r.angle, char(r.axis)); }
    void lower(const ast::LoadMatrix&);
    void lower(const ast::SetColor&);
    void lower(const ast::DefMaterial&);
    void lower(const ast::SetMaterial&);
    void lower(const ast::DefTexture&);
    void lower(const ast::SetTexture&);
    void lower(const ast::DefTexEnv&);
    void lower(const ast::SetTexEnv&);
    void lower(const ast::TexGen&);
    void lower(const ast::LoadUnit&);
    void lower(const ast::Bounds&);
    void lower(const ast::Origin&);
    void lower(const ast::DefLight&);
    void lower(const ast::SetLight&);
    void lower(const ast::DefLModel&);
    void lower(const ast::SetLModel&);
    void lower(const ast::BeginDecal&);
    void lower(const ast::EndDecal&);
};

}  // namespace detail
}  // namespace gdl
