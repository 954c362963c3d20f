// The JSON half of a glTF file: materials, textures, nodes, lights, accessors.
// Only what a primitive uses is written, so the validator never finds an
// unused object.
#pragma once

#include "gdl/export_model.hpp"
#include "gltf_animation.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace gdl {

class GltfDocument {
public:
    using json = nlohmann::ordered_json;

    GltfDocument(const ExportModel& model, const std::string& path, bool binary);

    std::size_t add_buffer_view(std::size_t offset, std::size_t length, int target);
    std::size_t add_accessor(std::size_t view, int component_type, std::size_t count,
                             const char* type, const Vec3f* min = nullptr,
                             const Vec3f* max = nullptr);
    // A float SCALAR accessor with its min and max (animation key times).
    std::size_t add_scalar_accessor(std::size_t view, std::size_t count, float min, float max);
    // Node n is written with this translation and rotation, not a matrix.
    void set_pose(std::uint32_t n, const GltfPose& pose) { poses_[n] = pose; }
    void add_animation(json animation) { animations_.push_back(std::move(animation)); }
    // The glTF material for ExportModel::materials[m], made on first use.
    std::size_t material(std::uint32_t m);
    // The mesh of ExportModel::nodes[node]; a node without primitives gets none.
    void set_mesh(std::uint32_t node, json primitives);

    // ExportModel::images indices of the images the materials use, in glTF order.
    const std::vector<std::size_t>& used_images() const { return used_images_; }
    void set_image_view(std::size_t image, std::size_t view);  // .glb
    std::string image_path(std::size_t image) const;           // .gltf: beside it
    std::string bin_path() const;

    // Adds nodes, lights, scene and buffer; call once, after everything else.
    void finish(std::size_t bin_length);
    const json& root() const { return root_; }

private:
    std::size_t texture_for(const ExportMaterial& m);
    std::size_t sampler_for(const ExportMaterial& m);
    json node_json(std::uint32_t n);
    void add_light_nodes(std::uint32_t n, json& node);

    const ExportModel& model_;
    std::string path_;
    bool binary_;
    json root_;
    json buffer_views_ = json::array(), accessors_ = json::array();
    json materials_ = json::array(), textures_ = json::array();
    json samplers_ = json::array(), images_ = json::array(), meshes_ = json::array();
    json nodes_ = json::array(), lights_ = json::array(), animations_ = json::array();
    std::map<std::uint32_t, GltfPose> poses_;
    std::vector<int> mesh_of_node_;
    std::map<std::uint32_t, std::size_t> material_index_;
    std::map<std::size_t, std::size_t> texture_of_image_;
    std::map<std::vector<int>, std::size_t> sampler_index_;
    std::vector<std::size_t> used_images_;
    std::map<int, std::size_t> light_index_;
    std::vector<std::string> extensions_;
};

// A float as the shortest decimal that reads back as the same float: keeps
// the JSON readable (0.8, not 0.800000011920929).
double short_float(float f);

}  // namespace gdl
