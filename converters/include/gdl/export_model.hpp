// The scene model flattened for writing: per node, one primitive per output
// material (or per 1994 state run with keep_order), triangles and lines as
// plain index lists over a compact vertex set, materials mapped to glTF's
// metallic-roughness model, texture images decoded and encoded as PNG.
// The glTF, OBJ and assimp writers all consume this; only export_model.cpp
// looks at Scene's strips, groups and states.
#pragma once

#include "gdl/diagnostics.hpp"
#include "gdl/image.hpp"
#include "gdl/scene.hpp"

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace gdl {

struct ExportOptions {
    bool keep_order = false;  // one primitive per state run, as the 1994 loader grouped
    double scale = 1.0;       // applied to positions, translations, bounds, lights
    // The unit of the input's numbers (gdl/length_unit.hpp), stated by the
    // user or declared by the input; empty when unknown. glTF is in metres:
    // its numbers stay the input's, under one root node that scales them to
    // metres (and asset.extras.gdl says which unit they are).
    // Decodes the textures' images. Null: textures are dropped, with a warning.
    const ImageReader* images = nullptr;
    std::string source_unit;
    // The box whose diagonal sets the decal layers' lift (1/2000 of it per
    // layer). Empty: the scene's own bounding box. A recording passes the
    // robot's, so a world added beside it does not lift the robot's decals.
    Box decal_extent;
};

// A texture image as written: PNG bytes of the decoded image (resampled to a
// power of two if it was not one, as IRIS GL's texdef2d did).
struct ExportImage {
    int texture = -1;  // Scene::textures index
    std::string name;  // the texture's name, made safe for a file name
    int width = 0, height = 0, components = 0;
    bool translucent = false;  // has an alpha channel with a value below 255
    std::vector<std::uint8_t> png;
};

// A list of indices, held as the range first, first + 1, ... for as long as
// it is one and as the values themselves once it is not. A model of
// millions of polygons, each with vertices of its own, maps its output
// vertices to node vertices and its triangles to output vertices one to
// one: stored, those two lists are a sixth of a conversion's memory, every
// page of it zeroed by the kernel before it is written.
class IndexList {
public:
    IndexList() = default;
    IndexList(std::initializer_list<std::uint32_t> values) {
        for (std::uint32_t v : values) push_back(v);
    }
    std::size_t size() const { return stored_ ? values_.size() : count_; }
    bool empty() const { return size() == 0; }
    std::uint32_t operator[](std::size_t i) const {
        return stored_ ? values_[i] : first_ + std::uint32_t(i);
    }
    void push_back(std::uint32_t v) {
        if (!stored_) {
            if (count_ == 0) first_ = v;
            if (v == first_ + count_) {  // size_t: never wraps past 2^32 - 1
                ++count_;
                return;
            }
            store();
        }
        values_.push_back(v);
    }
    // first, first + 1, ..., first + count - 1, as push_back of each: a
    // range that they continue only grows.
    void push_range(std::uint32_t first, std::uint32_t count) {
        if (!stored_ && count > 0 && (count_ == 0 || first == first_ + count_)) {
            if (count_ == 0) first_ = first;
            count_ += count;
            return;
        }
        for (std::uint32_t k = 0; k < count; ++k) push_back(first + k);
    }
    // As std::vector's; a range only notes the capacity to take once stored.
    std::size_t capacity() const {
        return stored_ ? values_.capacity() : std::max(reserved_, count_);
    }
    void reserve(std::size_t n) {
        if (stored_)
            values_.reserve(n);
        else
            reserved_ = std::max(reserved_, n);
    }
    // The values one after another, or null while the list is a range.
    const std::uint32_t* data() const { return stored_ ? values_.data() : nullptr; }
    bool is_range() const { return !stored_; }
    std::vector<std::uint32_t> to_vector() const {
        if (stored_) return values_;
        std::vector<std::uint32_t> out(count_);
        for (std::size_t i = 0; i < count_; ++i) out[i] = first_ + std::uint32_t(i);
        return out;
    }
    bool operator==(const std::vector<std::uint32_t>& v) const {
        if (v.size() != size()) return false;
        for (std::size_t i = 0; i < v.size(); ++i)
            if (v[i] != (*this)[i]) return false;
        return true;
    }

private:
    void store() {
        values_.reserve(std::max(reserved_, count_ + 1));
        for (std::size_t i = 0; i < count_; ++i) values_.push_back(first_ + std::uint32_t(i));
        stored_ = true;
    }
    std::vector<std::uint32_t> values_;  // when stored_
    std::uint32_t first_ = 0;            // else the range first_ .. first_ + count_ - 1
    std::size_t count_ = 0;
    std::size_t reserved_ = 0;
    bool stored_ = false;
};

enum class ShadingModel { Lit, Unlit };

struct ExportMaterial {
    std::string name;
    int material = -1;  // Scene::materials index; -1: the GDL default material
    int image = -1;     // ExportModel::images index when textured
    TexEnvMode texenv = TexEnvMode::Modulate;
    bool vertex_colors = false;  // per-vertex colours replace the diffuse colour
    // glTF values, derived in export_model.cpp (see the roughness formula there).
    Vec4f base_color{1, 1, 1, 1};
    Vec3f emissive{0, 0, 0};
    Vec3f specular{0, 0, 0};
    Vec3f ambient{0.2f, 0.2f, 0.2f};
    float shininess = 0;
    float roughness = 1;
    bool blend = false;
    ShadingModel shading = ShadingModel::Lit;
    // Sampler, from the texture's filters and wraps.
    MinFilter min_filter = MinFilter::Bilinear;
    MagFilter mag_filter = MagFilter::Bilinear;
    Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
};

struct ExportPrimitive {
    std::uint32_t material = 0;  // ExportModel::materials index
    bool lines = false;          // index pairs; otherwise triangles
    bool texcoords = false;      // writes TEXCOORD_0
    bool colors = false;         // writes COLOR_0
    bool normals = false;        // has normals (triangles whose node has normals)
    // Every triangle's normals are its own facet normal (Primitive::flat):
    // glTF leaves NORMAL out, and a viewer computes exactly these.
    bool flat_normals = false;
    IndexList vertices;  // Node vertex indices, in output order
    // Per output vertex: distance to push it along its normal so decal layers
    // draw over their base. Empty when the primitive holds no decal layer.
    std::vector<float> lift;
    IndexList indices;                 // into `vertices`
    Vec3f min{0, 0, 0}, max{0, 0, 0};  // of the written (scaled, lifted) positions
};

struct ExportLight {
    int light = -1;  // Scene::lights index
};

struct ExportNode {
    std::uint32_t node = 0;  // Scene::nodes index of its content (an instance's prototype)
    std::string name;        // of the scene node it writes (the instance's own)
    Mat4d transform = Mat4d::Identity();  // Node::transform with its translation scaled
    std::vector<ExportPrimitive> primitives;
    std::vector<int> lights;              // Scene::lights indices bound in this node
    std::vector<std::uint32_t> children;  // ExportModel::nodes indices
    int parent = -1;                      // ExportModel::nodes index
};

struct ExportModel {
    const Scene* scene = nullptr;
    float scale = 1.f;
    std::string source_unit;  // ExportOptions::source_unit
    std::vector<ExportMaterial> materials;
    std::vector<ExportImage> images;
    std::vector<ExportNode> nodes;
    std::vector<std::uint32_t> roots;  // ExportModel::nodes indices

    std::size_t triangle_count() const;
    // The node's transform composed with its ancestors' (for formats without
    // a node hierarchy, such as OBJ).
    Mat4d world_transform(const ExportNode& n) const;
    std::size_t vertex_count() const;
    // Written vertex data of output vertex i of `p` in node `n`.
    Vec3f position(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const;
    Vec3f normal(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const;
    Vec2f uv(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const;  // v = 1 - t
    Vec2f st(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const;  // as in GDL
    Vec4f color(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const;
    // The same values for output vertices [first, first + count), packed
    // into `out` (3, 3, 2 and 4 floats a vertex): what binary writers stream.
    void positions(const ExportNode& n, const ExportPrimitive& p, std::size_t first,
                   std::size_t count, float* out) const;
    void normals(const ExportNode& n, const ExportPrimitive& p, std::size_t first,
                 std::size_t count, float* out) const;
    // Where positions() would copy output vertices first, first + 1, ...
    // from unchanged (one stretch of the node's vertices, unscaled, not
    // lifted): a writer may write them from there. Null otherwise.
    const float* stored_positions(const ExportNode& n, const ExportPrimitive& p,
                                  std::size_t first) const;
    void uvs(const ExportNode& n, const ExportPrimitive& p, std::size_t first, std::size_t count,
             float* out) const;
    void colors(const ExportNode& n, const ExportPrimitive& p, std::size_t first, std::size_t count,
                float* out) const;
};

// Flattens `scene`. Nodes with nothing to show (a library file's root, say)
// are left out. Warns through `diagnostics` where glTF cannot say what GDL
// said (spheremap texgen, DECAL over RGBA, BLEND). Throws gdl::Error if a
// texture image cannot be decoded.
ExportModel build_export_model(const Scene& scene, const ExportOptions& options,
                               Diagnostics& diagnostics);

// Phong shininess (0..128) to glTF roughness, see export_model.cpp.
float roughness_from_shininess(float shininess);

}  // namespace gdl
