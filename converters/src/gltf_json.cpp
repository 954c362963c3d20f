#include "gltf_json.hpp"

#include "writers.hpp"

#include "gdl/length_unit.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace gdl {
namespace {

using json = GltfDocument::json;

constexpr int kNearest = 9728, kLinear = 9729, kLinearMipmapLinear = 9987;
constexpr int kRepeat = 10497, kClampToEdge = 33071;
constexpr double kPi = 3.14159265358979323846;

json vec(const float* v, int n) {
    json a = json::array();
    for (int i = 0; i < n; ++i) a.push_back(short_float(v[i]));
    return a;
}

json vec(const Vec3d& v) { return json::array({v.x(), v.y(), v.z()}); }

const char* texenv_name(TexEnvMode m) {
    switch (m) {
    case TexEnvMode::Modulate: return "modulate";
    case TexEnvMode::Decal: return "decal";
    case TexEnvMode::Blend: return "blend";
    }
    return "modulate";
}

// Percent-encodes what a URI may not hold as is (file names with spaces).
std::string uri_escape(const std::string& s) {
    static const char* hex = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : s) {
        if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
            out += char(c);
        } else {
            out += '%';
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return out;
}

}  // namespace

double short_float(float f) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, f);
    *r.ptr = '\0';
    return std::strtod(buf, nullptr);
}

GltfDocument::GltfDocument(const ExportModel& model, const std::string& path, bool binary)
    : model_(model), path_(path), binary_(binary), mesh_of_node_(model.nodes.size(), -1) {
    root_["asset"] = {{"version", "2.0"}, {"generator", "gdl2gltf (NPSGDL2 toolchain)"}};
    // glTF's lengths are metres: a root node scales the input's numbers to
    // them (finish). An input of unknown unit keeps its numbers unscaled,
    // and says so, so that a reader can take them as written.
    if (metres_per_unit(model.source_unit))
        root_["asset"]["extras"] = {{"gdl", {{"unit", "m"}, {"source_unit", model.source_unit}}}};
    else
        root_["asset"]["extras"] = {{"gdl", {{"unit", "unknown"}}}};
}

std::size_t GltfDocument::add_buffer_view(std::size_t offset, std::size_t length, int target) {
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
    if (target) v["target"] = target;
    buffer_views_.push_back(std::move(v));
    return buffer_views_.size() - 1;
}

std::size_t GltfDocument::add_accessor(std::size_t view, int component_type, std::size_t count,
                                       const char* type, const Vec3f* min, const Vec3f* max) {
    json a = {
        {"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}};
    if (min && max) {
        // Exact float values (not short_float): the validator compares them
        // with the buffer's floats bit for bit.
        a["min"] = {double(min->x()), double(min->y()), double(min->z())};
        a["max"] = {double(max->x()), double(max->y()), double(max->z())};
    }
    accessors_.push_back(std::move(a));
    return accessors_.size() - 1;
}

std::size_t GltfDocument::add_scalar_accessor(std::size_t view, std::size_t count, float min,
                                              float max) {
    accessors_.push_back({{"bufferView", view},
                          {"componentType", 5126},
                          {"count", count},
                          {"type", "SCALAR"},
                          {"min", {double(min)}},
                          {"max", {double(max)}}});
    return accessors_.size() - 1;
}

std::size_t GltfDocument::sampler_for(const ExportMaterial& m) {
    const int mag = m.mag_filter == MagFilter::Point ? kNearest : kLinear;
    const int min = m.min_filter == MinFilter::Point      ? kNearest
                    : m.min_filter == MinFilter::Bilinear ? kLinear
                                                          : kLinearMipmapLinear;
    const int ws = m.wrap_s == Wrap::Repeat ? kRepeat : kClampToEdge;
    const int wt = m.wrap_t == Wrap::Repeat ? kRepeat : kClampToEdge;
    const std::vector<int> key{mag, min, ws, wt};
    auto it = sampler_index_.find(key);
    if (it != sampler_index_.end()) return it->second;
    samplers_.push_back({{"magFilter", mag}, {"minFilter", min}, {"wrapS", ws}, {"wrapT", wt}});
    return sampler_index_[key] = samplers_.size() - 1;
}

std::size_t GltfDocument::texture_for(const ExportMaterial& m) {
    const auto image = std::size_t(m.image);
    auto it = texture_of_image_.find(image);
    if (it != texture_of_image_.end()) return it->second;
    const ExportImage& img = model_.images[image];
    used_images_.push_back(image);
    json i = {{"name", img.name}};
    if (binary_)
        i["mimeType"] = "image/png";  // bufferView set in set_image_view
    else
        i["uri"] = uri_escape(base_name(image_path(used_images_.size() - 1)));
    images_.push_back(std::move(i));
    textures_.push_back({{"sampler", sampler_for(m)}, {"source", images_.size() - 1}});
    return texture_of_image_[image] = textures_.size() - 1;
}

void GltfDocument::set_image_view(std::size_t image, std::size_t view) {
    images_[image]["bufferView"] = view;
}

std::string GltfDocument::image_path(std::size_t image) const {
    return texture_path_beside(path_, model_.images[used_images_[image]]);
}

std::string GltfDocument::bin_path() const {
    const auto dot = path_.find_last_of('.');
    const auto slash = path_.find_last_of('/');
    const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    return (has_ext ? path_.substr(0, dot) : path_) + ".bin";
}

std::size_t GltfDocument::material(std::uint32_t index) {
    auto it = material_index_.find(index);
    if (it != material_index_.end()) return it->second;
    const ExportMaterial& m = model_.materials[index];
    json pbr = {{"baseColorFactor", vec(m.base_color.data(), 4)},
                {"metallicFactor", 0.0},
                {"roughnessFactor", short_float(m.roughness)}};
    if (m.image >= 0) pbr["baseColorTexture"] = {{"index", texture_for(m)}};
    json mat = {{"name", m.name}, {"pbrMetallicRoughness", std::move(pbr)}};
    if (!m.emissive.isZero()) mat["emissiveFactor"] = vec(m.emissive.data(), 3);
    if (m.blend) mat["alphaMode"] = "BLEND";
    json ext = json::object();
    if (m.shading == ShadingModel::Unlit) {
        ext["KHR_materials_unlit"] = json::object();
    } else {
        // Phong's specular colour as the F0 tint: Ks = 1 is a plain dielectric
        // (4% reflectance), Ks = 0 no highlight at all, as in IRIS GL.
        ext["KHR_materials_specular"] = {{"specularColorFactor", vec(m.specular.data(), 3)}};
    }
    for (auto& [name, value] : ext.items()) {
        (void)value;
        if (std::find(extensions_.begin(), extensions_.end(), name) == extensions_.end())
            extensions_.push_back(name);
    }
    mat["extensions"] = std::move(ext);
    json gdl = {{"ambient", vec(m.ambient.data(), 3)},
                {"shininess", short_float(m.shininess)},
                {"specular", vec(m.specular.data(), 3)}};
    if (m.image >= 0) gdl["texenv"] = texenv_name(m.texenv);
    if (m.vertex_colors) gdl["vertex_colors"] = true;
    mat["extras"] = {{"gdl", std::move(gdl)}};
    materials_.push_back(std::move(mat));
    return material_index_[index] = materials_.size() - 1;
}

void GltfDocument::set_mesh(std::uint32_t node, json primitives) {
    if (primitives.empty()) return;
    meshes_.push_back({{"name", model_.nodes[node].name}, {"primitives", std::move(primitives)}});
    mesh_of_node_[node] = int(meshes_.size() - 1);
}

// Lights become child nodes: glTF places a light by its node, shining down
// the node's -Z axis.
void GltfDocument::add_light_nodes(std::uint32_t n, json& node) {
    const Scene& scene = *model_.scene;
    for (int li : model_.nodes[n].lights) {
        const Light& l = scene.lights.at(std::size_t(li));
        auto found = light_index_.find(li);
        if (found == light_index_.end()) {
            json light = {{"name", l.name},
                          {"color", vec(l.color.cwiseMin(1.f).cwiseMax(0.f).eval().data(), 3)},
                          {"intensity", 1.0}};
            const bool directional = l.position.w() == 0;
            // Without spotdirection a cone points down -Z, GL's default.
            const bool spot = !directional && l.spot_spread < 180.f;
            light["type"] = directional ? "directional" : spot ? "spot" : "point";
            if (spot) {
                // GL's spread is the cone's half angle, as glTF's outer angle;
                // glTF caps it at 90 degrees.
                const double outer = std::clamp(double(l.spot_spread), 0.5, 90.0) * kPi / 180;
                light["spot"] = {{"innerConeAngle", 0.0}, {"outerConeAngle", outer}};
            }
            // What KHR_lights_punctual cannot say: GL's spot exponent.
            if (!directional && (l.spot_exponent != 0.f || l.spot_spread < 180.f))
                light["extras"] = {{"gdl",
                                    {{"spot_exponent", short_float(l.spot_exponent)},
                                     {"spot_spread", short_float(l.spot_spread)}}}};
            lights_.push_back(std::move(light));
            found = light_index_.emplace(li, lights_.size() - 1).first;
        }
        json ln = {{"name", l.name}};
        Eigen::Vector3d dir(0, 0, -1);
        if (l.position.w() == 0) {
            // A GL light at (x, y, z, 0) shines from that direction toward the origin.
            dir = -l.position.head<3>();
        } else {
            const Vec3d p = l.position.head<3>() / l.position.w() * model_.scale;
            ln["translation"] = vec(p);
            if (l.spot_direction) dir = *l.spot_direction;
        }
        if (dir.norm() > 1e-12 && (dir.normalized() - Eigen::Vector3d(0, 0, -1)).norm() > 1e-9) {
            const Eigen::Quaterniond q =
                Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(0, 0, -1), dir.normalized());
            ln["rotation"] = {q.x(), q.y(), q.z(), q.w()};
        }
        ln["extensions"] = {{"KHR_lights_punctual", {{"light", found->second}}}};
        nodes_.push_back(std::move(ln));
        node["children"].push_back(nodes_.size() - 1);
    }
}

json GltfDocument::node_json(std::uint32_t n) {
    const ExportNode& e = model_.nodes[n];
    const Node& src = model_.scene->nodes[e.node];
    json node = {{"name", e.name}};
    if (mesh_of_node_[n] >= 0) node["mesh"] = mesh_of_node_[n];
    const auto pose = poses_.find(n);
    if (pose != poses_.end()) {
        const GltfPose& p = pose->second;
        if (!p.translation.isZero(0)) node["translation"] = vec(p.translation);
        if (p.rotation != Vec4d(0, 0, 0, 1))
            node["rotation"] = {p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w()};
    } else if (!e.transform.isIdentity(1e-12)) {
        json m = json::array();  // glTF and Eigen are both column-major
        for (int i = 0; i < 16; ++i) m.push_back(e.transform.data()[i]);
        node["matrix"] = std::move(m);
    }
    json gdl = json::object();
    if (src.file < model_.scene->files.size()) gdl["file"] = model_.scene->files[src.file];
    if (src.bounds)
        gdl["bounds"] = {{"min", vec(src.bounds->first * model_.scale)},
                         {"max", vec(src.bounds->second * model_.scale)}};
    if (src.origin) gdl["origin"] = vec(*src.origin * model_.scale);
    if (src.light_model >= 0) {
        const LightModel& lm = model_.scene->light_models.at(std::size_t(src.light_model));
        gdl["light_model"] = {
            {"name", lm.name},
            {"ambient", vec(lm.ambient.data(), 3)},
            {"local_viewer", lm.local_viewer},
            {"two_side", lm.two_side},
            {"attenuation",
             {short_float(lm.attenuation_constant), short_float(lm.attenuation_linear)}}};
    }
    node["extras"] = {{"gdl", std::move(gdl)}};
    return node;
}

void GltfDocument::finish(std::size_t bin_length) {
    // Model nodes keep their ExportModel indices; light nodes follow them.
    for (std::uint32_t n = 0; n < model_.nodes.size(); ++n) nodes_.push_back(node_json(n));
    for (std::uint32_t n = 0; n < model_.nodes.size(); ++n) {
        json& node = nodes_[n];
        for (std::uint32_t c : model_.nodes[n].children) node["children"].push_back(c);
        json lights_holder = json::object();
        add_light_nodes(n, lights_holder);
        if (lights_holder.contains("children"))
            for (auto& c : lights_holder["children"]) nodes_[n]["children"].push_back(c);
    }
    if (!lights_.empty()) extensions_.push_back("KHR_lights_punctual");
    if (!extensions_.empty()) root_["extensionsUsed"] = extensions_;
    if (!lights_.empty()) root_["extensions"] = {{"KHR_lights_punctual", {{"lights", lights_}}}};
    std::string name = base_name(path_);
    name = name.substr(0, name.find_last_of('.'));
    json scene = {{"name", name}};
    const double metres = metres_per_unit(model_.source_unit).value_or(1.0);
    if (!model_.roots.empty() && metres != 1.0) {
        // The numbers stay the input's (a reader that knows the unit gets
        // them back exactly); this node makes the scene metres.
        nodes_.push_back(
            {{"name", unit_node_name(model_.source_unit)},
             {"matrix", {metres, 0, 0, 0, 0, metres, 0, 0, 0, 0, metres, 0, 0, 0, 0, 1}},
             {"children", model_.roots}});
        scene["nodes"] = {nodes_.size() - 1};
    } else if (!model_.roots.empty()) {
        scene["nodes"] = model_.roots;
    }
    root_["scene"] = 0;
    root_["scenes"] = json::array({std::move(scene)});
    auto put = [this](const char* key, json& array) {
        if (!array.empty()) root_[key] = std::move(array);
    };
    put("nodes", nodes_);
    put("animations", animations_);
    put("meshes", meshes_);
    put("materials", materials_);
    put("textures", textures_);
    put("samplers", samplers_);
    put("images", images_);
    put("accessors", accessors_);
    put("bufferViews", buffer_views_);
    if (bin_length > 0) {
        json buffer = {{"byteLength", bin_length}};
        if (!binary_) buffer["uri"] = uri_escape(base_name(bin_path()));
        root_["buffers"] = json::array({std::move(buffer)});
    }
}

}  // namespace gdl
