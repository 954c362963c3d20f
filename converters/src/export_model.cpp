// Flattening a Scene for the writers: materials, triangulation, grouping,
// decal lifts. See export_model.hpp.
#include "gdl/export_model.hpp"

#include "gdl/scene_geometry.hpp"
#include "texture_images.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <system_error>
#include <thread>
#include <unordered_map>

namespace gdl {

// Phong exponent n to glTF roughness r. A Phong lobe cos^n matches a
// Beckmann/GGX lobe of width alpha = sqrt(2 / (n + 2)) (Walter et al. 2007),
// and glTF's roughness is sqrt(alpha) (alpha = r^2), so
//     r = (2 / (n + 2))^(1/4):  n = 0 -> 1 (matte), 27.9 -> 0.51, 128 -> 0.35.
float roughness_from_shininess(float shininess) {
    const double n = std::clamp(double(shininess), 0.0, 128.0);
    return float(std::pow(2.0 / (n + 2.0), 0.25));
}

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct MaterialKey {
    int material, image;
    TexEnvMode texenv;
    bool vertex_colors, translucent_colors;
    bool operator<(const MaterialKey& o) const {
        return std::tie(material, image, texenv, vertex_colors, translucent_colors) <
               std::tie(o.material, o.image, o.texenv, o.vertex_colors, o.translucent_colors);
    }
};

// Everything but the name: GDL libraries define the same brass under
// several names, and each `setcolor` makes a new anonymous material.
std::string content_key(const ExportMaterial& m) {
    std::string k;
    auto put = [&k](const void* p, std::size_t n) { k.append(static_cast<const char*>(p), n); };
    put(m.base_color.data(), sizeof(float) * 4);
    put(m.emissive.data(), sizeof(float) * 3);
    put(m.specular.data(), sizeof(float) * 3);
    put(m.ambient.data(), sizeof(float) * 3);
    put(&m.shininess, sizeof(float));
    const int ints[] = {m.image,           int(m.texenv),  m.vertex_colors,
                        m.blend,           int(m.shading), int(m.min_filter),
                        int(m.mag_filter), int(m.wrap_s),  int(m.wrap_t)};
    put(ints, sizeof ints);
    return k;
}

std::string colour_name(const Vec3f& c) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "color_%.3g_%.3g_%.3g", c.x(), c.y(), c.z());
    return buf;
}

class Flattener {
public:
    Flattener(const Scene& scene, const ExportOptions& options, Diagnostics& diagnostics)
        : scene_(scene), options_(options), diagnostics_(diagnostics) {
        model_.scene = &scene;
        model_.scale = float(options.scale);
        model_.source_unit = options.source_unit;
    }

    // Decal layers are pushed along their normals by a step that a 24-bit
    // depth buffer resolves when the whole model is in view, yet far below
    // what the eye sees: 1/2000 of the model's diagonal per layer. Measured
    // at the first decal (a model without decals never needs its box).
    float decal_step() {
        if (!decal_step_) {
            const Box box =
                options_.decal_extent.empty() ? scene_.bounding_box() : options_.decal_extent;
            decal_step_ = box.empty() ? 0.f : float((box.max - box.min).norm() * 5e-4);
        }
        return *decal_step_;
    }

    ExportModel run() {
        for (std::uint32_t root : scene_.roots) {
            const int n = flatten_node(root, -1);
            if (n >= 0) model_.roots.push_back(std::uint32_t(n));
        }
        return std::move(model_);
    }

private:
    void warn(const SourceLoc& loc, const std::string& message) {
        Diagnostic d;
        d.severity = Severity::Warning;
        d.file = loc.file < scene_.files.size() ? scene_.files[loc.file] : std::string();
        d.line = loc.line;
        d.column = loc.column;
        d.message = message;
        // Warnings are rare: reading the line back gives them the same caret
        // display as the parser's own.
        if (!d.file.empty() && d.line > 0) {
            std::ifstream in(d.file);
            std::string text;
            for (std::uint32_t i = 0; i < d.line && std::getline(in, text); ++i) {}
            if (in && text.size() <= 200) {
                d.source_line = text;
                d.caret = d.column;
            }
        }
        diagnostics_.report(std::move(d));
    }

    int image_for(int texture, const SourceLoc& loc) {
        auto it = image_of_texture_.find(texture);
        if (it != image_of_texture_.end()) return it->second;
        int index = -1;
        if (options_.images) {
            ExportImage image = make_export_image(scene_, texture, *options_.images);
            // Image files are named after textures; names that differ only in
            // characters a file name cannot hold must not collide.
            for (const ExportImage& other : model_.images)
                if (other.name == image.name) image.name += "_" + std::to_string(texture);
            model_.images.push_back(std::move(image));
            index = int(model_.images.size() - 1);
        } else {
            warn(loc, "texture '" + scene_.textures[std::size_t(texture)].name +
                          "' dropped: no image reader");
        }
        image_of_texture_[texture] = index;
        return index;
    }

    std::uint32_t material_for(const Primitive& p, const Node& node) {
        // Without vertex colours the material depends on the state alone: a
        // model of millions of polygons asks for one state again and again.
        const bool by_state = !p.has_colors;
        if (by_state && p.state < material_of_state_.size() && material_of_state_[p.state] != kNone)
            return material_of_state_[p.state];
        const std::uint32_t m = material_for_key(p, node);
        if (by_state) {
            if (material_of_state_.size() <= p.state) material_of_state_.resize(p.state + 1, kNone);
            material_of_state_[p.state] = m;
        }
        return m;
    }

    std::uint32_t material_for_key(const Primitive& p, const Node& node) {
        const State& state = scene_.states.at(p.state);
        MaterialKey key{state.material, -1, TexEnvMode::Modulate, false, false};
        if (state.textured()) {
            key.image = image_for(state.texture, p.loc);
            key.texenv = scene_.texenvs.at(std::size_t(state.texenv)).mode;
        }
        key.vertex_colors = p.has_colors && node.colors.size() == node.positions.size();
        if (key.vertex_colors) {
            for (std::uint32_t k = 0; k < p.index_count; ++k)
                if (node.colors[p.indices_implied ? p.first_index + k
                                                  : node.indices[p.first_index + k]]
                        .w() < 1.f) {
                    key.translucent_colors = true;
                    break;
                }
        }
        if (state.textured() && state.texgen.mode == TexGenMode::SphereMap &&
            warned_spheremap_.insert(p.state).second)
            warn(p.loc,
                 "texgen spheremap depends on the view; exported for a viewer "
                 "looking down -Z (an approximation)");
        auto it = material_of_key_.find(key);
        if (it != material_of_key_.end()) return it->second;
        const std::uint32_t index = add_material(key, p.loc);
        material_of_key_[key] = index;
        return index;
    }

    std::uint32_t add_material(const MaterialKey& key, const SourceLoc& loc) {
        static const Material kDefault{};
        const Material& m =
            key.material >= 0 ? scene_.materials.at(std::size_t(key.material)) : kDefault;
        ExportMaterial e;
        e.material = key.material;
        e.name = key.material < 0 ? "default" : !m.name.empty() ? m.name : colour_name(m.diffuse);
        e.image = key.image;
        e.texenv = key.texenv;
        e.vertex_colors = key.vertex_colors;
        e.base_color << m.diffuse, m.alpha;
        e.emissive = m.emission;
        e.specular = m.specular;
        e.ambient = m.ambient;
        e.shininess = m.shininess;
        e.roughness = roughness_from_shininess(m.shininess);
        // IRIS GL's lmcolor: per-vertex colours stand in for the diffuse colour,
        // and glTF multiplies COLOR_0 into the base colour, so the base is white.
        if (key.vertex_colors) e.base_color = Vec4f(1, 1, 1, 1);
        bool translucent_texture = false;
        if (key.image >= 0) {
            const ExportImage& img = model_.images[std::size_t(key.image)];
            const Texture& t = scene_.textures.at(std::size_t(img.texture));
            e.name += "+" + t.name;
            e.min_filter = t.min_filter;
            e.mag_filter = t.mag_filter;
            e.wrap_s = t.wrap_s;
            e.wrap_t = t.wrap_t;
            const bool has_alpha = img.components == 2 || img.components == 4;
            switch (key.texenv) {
            case TexEnvMode::Modulate:  // glTF's own rule: texture times factor
                translucent_texture = img.translucent;
                break;
            case TexEnvMode::Decal:
                if (!has_alpha) {
                    // DECAL of an RGB texture shows the texture, unlit.
                    e.shading = ShadingModel::Unlit;
                    e.base_color.head<3>().setOnes();
                } else {
                    e.base_color.head<3>().setOnes();
                    warn(loc,
                         "texture environment DECAL over a texture with alpha has "
                         "no glTF equivalent; exported as the texture, lit");
                }
                break;
            case TexEnvMode::Blend:
                translucent_texture = img.translucent;
                warn(loc,
                     "texture environment BLEND has no glTF equivalent; exported "
                     "as MODULATE");
                break;
            }
        }
        e.blend = e.base_color.w() < 1.f || key.translucent_colors || translucent_texture;

        const std::string content = content_key(e);
        auto same = material_of_content_.find(content);
        if (same != material_of_content_.end()) return same->second;
        model_.materials.push_back(std::move(e));
        const auto index = std::uint32_t(model_.materials.size() - 1);
        material_of_content_[content] = index;
        return index;
    }

    // One output primitive under construction, with its vertex remapping.
    struct Bucket {
        ExportPrimitive prim;
        std::uint32_t id = 0;
        bool all_flat = true;  // every primitive added is Primitive::flat
    };

    static std::uint32_t append_vertex(Bucket& b, std::uint32_t v, float lift) {
        const auto out = std::uint32_t(b.prim.vertices.size());
        b.prim.vertices.push_back(v);
        if (lift != 0.f || !b.prim.lift.empty()) {
            b.prim.lift.resize(out, 0.f);  // the unlifted vertices before the first lifted one
            b.prim.lift.push_back(lift);
        }
        return out;
    }

    std::uint32_t output_vertex(Bucket& b, std::uint32_t v, float lift) {
        if (private_vertices_) {
            // Only this primitive uses v, so it is in this bucket, with this lift.
            std::uint32_t& slot = local_[v - local_base_];
            if (slot == kNone) slot = append_vertex(b, v, lift);
            return slot;
        }
        if (owner_[v] == b.id && remap_[v] != kNone) {
            const std::uint32_t out = remap_[v];
            const float have = b.prim.lift.empty() ? 0.f : b.prim.lift[out];
            if (have == lift) return out;
            // Shared by base and layer: the layer gets its own lifted copy.
        }
        const std::uint32_t out = append_vertex(b, v, lift);
        if (owner_[v] != b.id || remap_[v] == kNone) {
            owner_[v] = b.id;
            remap_[v] = out;
        }
        return out;
    }

    void add_primitive(Bucket& b, const Node& node, const Primitive& p) {
        b.all_flat = b.all_flat && p.flat;
        const float lift = p.decal_set > 0 ? decal_step() * float(p.decal_layer) : 0.f;
        const std::uint32_t n = p.index_count;
        if (p.indices_implied && private_vertices_ && lift == 0.f && b.prim.lift.empty() &&
            p.topology == Topology::Triangles && n % 3 == 0) {
            // A compact run of triangles (LoadOptions::compact_triangles): what
            // the lone triangles below give for each of its triangles.
            const auto first = std::uint32_t(b.prim.vertices.size());
            b.prim.vertices.push_range(p.first_index, n);
            b.prim.indices.push_range(first, n);
            return;
        }
        thread_local std::vector<std::uint32_t> implied;
        if (p.indices_implied) {
            implied.resize(n);
            for (std::uint32_t k = 0; k < n; ++k) implied[k] = p.first_index + k;
        }
        const std::uint32_t* idx =
            p.indices_implied ? implied.data() : node.indices.data() + p.first_index;
        const bool lines = p.topology == Topology::LineStrip || p.topology == Topology::LineLoop;
        if (private_vertices_ && n == 3 && !lines) {
            // A lone triangle (most polygons): its three vertices, in order.
            if (idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2]) return;
            if (lift == 0.f && b.prim.lift.empty() && idx[1] == idx[0] + 1 &&
                idx[2] == idx[0] + 2) {
                // Three consecutive node vertices (the parser's triangles): the
                // same lists as append_vertex and push_back each would make.
                const auto first = std::uint32_t(b.prim.vertices.size());
                b.prim.vertices.push_range(idx[0], 3);
                b.prim.indices.push_range(first, 3);
                return;
            }
            const std::uint32_t first = append_vertex(b, idx[0], lift);
            append_vertex(b, idx[1], lift);
            append_vertex(b, idx[2], lift);
            b.prim.indices.push_back(first);
            b.prim.indices.push_back(first + 1);
            b.prim.indices.push_back(first + 2);
            return;
        }
        if (private_vertices_ && n == 4 && p.topology == Topology::TriangleStrip &&
            idx[0] != idx[1] && idx[0] != idx[2] && idx[0] != idx[3] && idx[1] != idx[2] &&
            idx[1] != idx[3] && idx[2] != idx[3]) {
            // A quad's strip (0 1 2, then 2 1 3): the general path below
            // gives its four vertices in this order and these six indices.
            const std::uint32_t first = append_vertex(b, idx[0], lift);
            for (int k = 1; k < 4; ++k) append_vertex(b, idx[k], lift);
            for (std::uint32_t k : {0u, 1u, 2u, 2u, 1u, 3u}) b.prim.indices.push_back(first + k);
            return;
        }
        if (private_vertices_ && n > 0) {
            const auto [lo, hi] = std::minmax_element(idx, idx + n);
            local_base_ = *lo;
            local_.assign(std::size_t(*hi - *lo) + 1, kNone);
        }
        auto& out = b.prim.indices;
        auto tri = [&](std::uint32_t a, std::uint32_t c, std::uint32_t d) {
            // Repeated indices make zero-area triangles; viewers skip them and
            // the validator counts them, so they are not written.
            if (a == c || c == d || a == d) return;
            out.push_back(output_vertex(b, a, lift));
            out.push_back(output_vertex(b, c, lift));
            out.push_back(output_vertex(b, d, lift));
        };
        auto seg = [&](std::uint32_t a, std::uint32_t c) {
            if (a == c) return;
            out.push_back(output_vertex(b, a, lift));
            out.push_back(output_vertex(b, c, lift));
        };
        if (lines) {
            for (std::uint32_t i = 0; i + 1 < n; ++i) seg(idx[i], idx[i + 1]);
            if (p.topology == Topology::LineLoop && n > 2) seg(idx[n - 1], idx[0]);
        } else {
            for_each_triangle_index(node, p, tri);
        }
    }

    // A run of consecutive primitives of one state, with what it adds to
    // its bucket at most.
    struct Run {
        std::uint32_t state = 0, first = 0, count = 0;
        std::size_t vertices = 0, indices = 0;
    };

    static std::size_t output_indices(const Primitive& p) {
        const std::size_t n = p.index_count;
        switch (p.topology) {
        case Topology::TriangleStrip: return n >= 3 ? 3 * (n - 2) : 0;
        case Topology::Triangles: return n / 3 * 3;
        case Topology::LineStrip: return n >= 2 ? 2 * (n - 1) : 0;
        case Topology::LineLoop: return 2 * n;
        }
        return 0;
    }

    // The node's state runs, in node order, in one pass that also tells
    // whether each primitive's vertices are its own: whether the ranges of
    // vertices the primitives use are disjoint and ascending. The parser's
    // lowering always makes such nodes; a vertex can then only recur within
    // its primitive, and the remapping needs no node-sized tables.
    static std::vector<Run> state_runs(const Node& node, bool& private_vertices) {
        std::vector<Run> runs;
        std::uint64_t next = 0;  // the lowest vertex the next primitive may use
        private_vertices = true;
        for (std::uint32_t i = 0; i < node.primitives.size(); ++i) {
            const Primitive& p = node.primitives[i];
            if (runs.empty() || runs.back().state != p.state) runs.push_back({p.state, i, 0, 0, 0});
            Run& r = runs.back();
            ++r.count;
            r.vertices += p.index_count;
            r.indices += output_indices(p);
            if (private_vertices && p.index_count > 0 && p.indices_implied) {
                if (p.first_index < next) private_vertices = false;
                next = std::uint64_t(p.first_index) + p.index_count;
            } else if (private_vertices && p.index_count > 0) {
                const std::uint32_t* idx = node.indices.data() + p.first_index;
                const auto [lo, hi] = std::minmax_element(idx, idx + p.index_count);
                if (*lo < next) private_vertices = false;
                next = std::uint64_t(*hi) + 1;
            }
        }
        return runs;
    }

    // Room for `more`, growing geometrically (an exact reserve per run would
    // copy a bucket of many runs again and again).
    template <typename List>
    static void grow(List& v, std::size_t more) {
        const std::size_t need = v.size() + more;
        if (need > v.capacity()) v.reserve(std::max(need, 2 * v.capacity()));
    }

    std::vector<ExportPrimitive> flatten_primitives(const Node& node) {
        const std::vector<Run> runs = state_runs(node, private_vertices_);
        if (!private_vertices_) {
            owner_.assign(node.positions.size(), kNone);
            remap_.assign(node.positions.size(), kNone);
        }
        // Default: the runs of each state together, states in order of first
        // appearance (Node::merged_groups), one bucket per (material, lines)
        // in the node. keep_order: each run alone and a new bucket for each,
        // as the 1994 loader's geosets (Node::faithful_groups).
        std::vector<std::vector<std::size_t>> groups;
        if (options_.keep_order) {
            for (std::size_t r = 0; r < runs.size(); ++r) groups.push_back({r});
        } else {
            std::unordered_map<std::uint32_t, std::size_t> slot;
            for (std::size_t r = 0; r < runs.size(); ++r) {
                auto [it, fresh] = slot.emplace(runs[r].state, groups.size());
                if (fresh) groups.emplace_back();
                groups[it->second].push_back(r);
            }
        }
        std::vector<Bucket> buckets;
        std::map<std::pair<std::uint32_t, bool>, std::size_t> open;
        std::pair<std::uint32_t, bool> last_key{0, false};
        std::size_t last_bucket = 0;  // == buckets.size(): none yet
        for (const auto& group : groups) {
            if (options_.keep_order) {
                open.clear();
                last_bucket = buckets.size();
            }
            for (std::size_t r : group) {
                const Run& run = runs[r];
                for (std::uint32_t pi = run.first; pi < run.first + run.count; ++pi) {
                    const Primitive& p = node.primitives[pi];
                    const bool lines =
                        p.topology == Topology::LineStrip || p.topology == Topology::LineLoop;
                    const std::uint32_t material = material_for(p, node);
                    const std::pair<std::uint32_t, bool> key{material, lines};
                    if (last_bucket == buckets.size() || key != last_key) {
                        auto [it, fresh] = open.try_emplace(key, buckets.size());
                        if (fresh) {
                            Bucket b;
                            b.id = next_bucket_id_++;
                            b.prim.material = material;
                            b.prim.lines = lines;
                            const ExportMaterial& m = model_.materials[material];
                            b.prim.texcoords = m.image >= 0;
                            b.prim.colors = m.vertex_colors;
                            b.prim.normals = !lines && node.normals.size() == node.positions.size();
                            buckets.push_back(std::move(b));
                        }
                        last_key = key;
                        last_bucket = it->second;
                    }
                    Bucket& b = buckets[last_bucket];
                    if (pi == run.first) {  // the run most likely goes here whole
                        grow(b.prim.vertices, run.vertices);
                        grow(b.prim.indices, run.indices);
                    }
                    add_primitive(b, node, p);
                }
            }
        }
        std::vector<ExportPrimitive> out;
        for (Bucket& b : buckets) {
            b.prim.flat_normals = b.prim.normals && b.all_flat;
            if (!b.prim.indices.empty()) out.push_back(std::move(b.prim));
        }
        return out;
    }

    // `outer`: the transform of a lod switch the node stands in for.
    int flatten_node(std::uint32_t index, int parent, const Mat4d& outer = Mat4d::Identity()) {
        const Node& tree_node = scene_.nodes.at(index);
        // glTF has no lods: a switch is written as the level it fixes.
        if (const int level = scene_.fixed_level_child(index); level >= 0)
            return flatten_node(std::uint32_t(level), parent, compose(outer, tree_node.transform));
        // An instance is written as a copy of what it shows, under its own name.
        const std::uint32_t content = scene_.content_of(index);
        const Node& node = scene_.nodes.at(content);
        ExportNode e;
        e.node = content;
        e.name = tree_node.name;
        e.parent = parent;
        e.transform = compose(outer, tree_node.transform);
        if (content != index) e.transform = compose(e.transform, node.transform);
        e.transform.block<3, 1>(0, 3) *= options_.scale;  // S T S^-1 for a uniform S
        e.primitives = flatten_primitives(node);
        for (ExportPrimitive& p : e.primitives) compute_bounds(e, p);
        e.lights = node.lights;
        const auto self = std::uint32_t(model_.nodes.size());
        model_.nodes.push_back(std::move(e));
        for (std::uint32_t child : node.children) {
            const int c = flatten_node(child, int(self));
            if (c >= 0) model_.nodes[self].children.push_back(std::uint32_t(c));
        }
        ExportNode& done = model_.nodes[self];
        if (done.primitives.empty() && done.lights.empty() && done.children.empty() &&
            done.transform.isIdentity()) {
            // Nothing to show (a file of definitions only): glTF calls it an
            // empty node. It is the last node added, so it can simply go. A
            // placed node stays: it is an assembly's frame (a robot's ankle)
            // that a user poses or attaches things to.
            model_.nodes.pop_back();
            return -1;
        }
        return int(self);
    }

    // The bounds of the positions written: a large primitive's in two halves
    // on two threads (a terrain's millions of vertices). The halves' bounds
    // combine to exactly what one pass gives: the pass and the combination
    // are the same cwiseMin and cwiseMax, which pick the same one of two
    // equal values (-0 and +0) either way, and positions are never NaN (the
    // lowering refuses a value beyond float).
    void compute_bounds(const ExportNode& n, ExportPrimitive& p) const {
        const std::size_t count = p.vertices.size();
        Bounds whole;
        if (count >= (std::size_t(1) << 20) && std::thread::hardware_concurrency() > 1) {
            Bounds second;
            std::thread helper;
            try {
                helper = std::thread([&] { second = bounds_of(n, p, count / 2, count); });
            } catch (const std::system_error&) {
                // No thread to be had: this one does all.
            }
            whole = bounds_of(n, p, 0, helper.joinable() ? count / 2 : count);
            if (helper.joinable()) {
                helper.join();
                whole.lo = whole.lo.cwiseMin(second.lo);
                whole.hi = whole.hi.cwiseMax(second.hi);
            }
        } else {
            whole = bounds_of(n, p, 0, count);
        }
        p.min = whole.lo;
        p.max = whole.hi;
    }
    struct Bounds {
        Vec3f lo = Vec3f::Constant(std::numeric_limits<float>::max());
        Vec3f hi = Vec3f::Constant(-std::numeric_limits<float>::max());
    };
    // Vertices [first, last) of p, read where the parser stored them when
    // they are written as stored, else through positions().
    Bounds bounds_of(const ExportNode& n, const ExportPrimitive& p, std::size_t first,
                     std::size_t last) const noexcept {
        Bounds b;
        constexpr std::size_t kChunk = 4096;
        float xyz[3 * kChunk];
        for (std::size_t start = first; start < last; start += kChunk) {
            const std::size_t m = std::min(last - start, kChunk);
            const float* v = model_.stored_positions(n, p, start);
            if (!v) {
                model_.positions(n, p, start, m, xyz);
                v = xyz;
            }
            for (std::size_t i = 0; i < m; ++i, v += 3) {
                const Vec3f q(v[0], v[1], v[2]);
                b.lo = b.lo.cwiseMin(q);
                b.hi = b.hi.cwiseMax(q);
            }
        }
        return b;
    }

    const Scene& scene_;
    const ExportOptions& options_;
    Diagnostics& diagnostics_;
    ExportModel model_;
    std::optional<float> decal_step_;
    std::map<int, int> image_of_texture_;
    std::map<MaterialKey, std::uint32_t> material_of_key_;
    std::map<std::string, std::uint32_t> material_of_content_;
    std::set<std::uint32_t> warned_spheremap_;
    std::vector<std::uint32_t> material_of_state_;  // kNone: not asked yet
    bool private_vertices_ = false;
    std::vector<std::uint32_t> owner_, remap_;  // without private vertices
    std::vector<std::uint32_t> local_;          // with: the primitive's own
    std::uint32_t local_base_ = 0;
    std::uint32_t next_bucket_id_ = 0;
};

}  // namespace

ExportModel build_export_model(const Scene& scene, const ExportOptions& options,
                               Diagnostics& diagnostics) {
    return Flattener(scene, options, diagnostics).run();
}

}  // namespace gdl
