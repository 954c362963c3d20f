#include "gdl/printer.hpp"
#include "gdl/scene.hpp"

#include <sstream>

namespace gdl {

namespace {

template <typename T>
bool same_vectors(const std::vector<T>& a, const std::vector<T>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!(a[i] == b[i])) return false;
    return true;
}

bool same(const Material& a, const Material& b) {
    return a.name == b.name && a.from_setcolor == b.from_setcolor && a.emission == b.emission &&
           a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
           a.shininess == b.shininess && a.alpha == b.alpha;
}
bool same(const Texture& a, const Texture& b) {
    return a.name == b.name && a.path == b.path && a.min_filter == b.min_filter &&
           a.mag_filter == b.mag_filter && a.wrap_s == b.wrap_s && a.wrap_t == b.wrap_t;
}
bool same(const TexEnv& a, const TexEnv& b) {
    return a.name == b.name && a.mode == b.mode && a.color == b.color;
}
bool same(const Light& a, const Light& b) {
    return a.name == b.name && a.color == b.color && a.position == b.position &&
           a.spot_direction == b.spot_direction && a.spot_exponent == b.spot_exponent &&
           a.spot_spread == b.spot_spread;
}
bool same(const LightModel& a, const LightModel& b) {
    return a.name == b.name && a.ambient == b.ambient && a.local_viewer == b.local_viewer &&
           a.two_side == b.two_side && a.attenuation_constant == b.attenuation_constant &&
           a.attenuation_linear == b.attenuation_linear;
}
bool same(const Primitive& a, const Primitive& b) {
    return a.kind == b.kind && a.topology == b.topology && a.state == b.state &&
           a.first_index == b.first_index && a.index_count == b.index_count &&
           a.source_vertices == b.source_vertices && a.has_texcoords == b.has_texcoords &&
           a.has_colors == b.has_colors && a.flat == b.flat && a.decal_set == b.decal_set &&
           a.decal_layer == b.decal_layer;
}

template <typename T>
std::string compare_list(const char* what, const std::vector<T>& a, const std::vector<T>& b) {
    if (a.size() != b.size())
        return std::string(what) + ": " + std::to_string(a.size()) + " vs " +
               std::to_string(b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!same(a[i], b[i])) return std::string(what) + " " + std::to_string(i) + " differs";
    return {};
}

}  // namespace

std::string compare_scenes(const Scene& a, const Scene& b) {
    std::string d;
    if (!(d = compare_list("materials", a.materials, b.materials)).empty()) return d;
    if (!(d = compare_list("textures", a.textures, b.textures)).empty()) return d;
    if (!(d = compare_list("texture environments", a.texenvs, b.texenvs)).empty()) return d;
    if (!(d = compare_list("lights", a.lights, b.lights)).empty()) return d;
    if (!(d = compare_list("light models", a.light_models, b.light_models)).empty()) return d;
    if (!same_vectors(a.states, b.states)) return "states differ";
    if (a.roots != b.roots) return "root nodes differ";
    if (a.nodes.size() != b.nodes.size()) return "node counts differ";
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        const Node& x = a.nodes[i];
        const Node& y = b.nodes[i];
        std::string n = "node " + std::to_string(i) + " (" + x.name + "): ";
        if (x.name != y.name || x.children != y.children || x.parent != y.parent ||
            x.instance_of != y.instance_of || x.lod_ranges != y.lod_ranges ||
            x.fixed_level != y.fixed_level)
            return n + "structure differs";
        if (!same_vectors(x.positions, y.positions)) return n + "positions differ";
        if (!same_vectors(x.normals, y.normals)) return n + "normals differ";
        if (!same_vectors(x.texcoords, y.texcoords)) return n + "texture coordinates differ";
        if (!same_vectors(x.colors, y.colors)) return n + "colours differ";
        if (x.indices != y.indices) return n + "indices differ";
        if (!(d = compare_list("primitives", x.primitives, y.primitives)).empty()) return n + d;
        if (x.lights != y.lights || x.light_model != y.light_model) return n + "lights differ";
        if (x.bounds != y.bounds || x.origin != y.origin) return n + "bounds or origin differ";
        if (!(x.placement == y.placement) || !(x.transform == y.transform))
            return n + "transforms differ";
    }
    return {};
}

}  // namespace gdl
