// The individual writers behind gdl::write_model. Each writes through
// OutputSet: all of its files appear, or none. Each throws OutputError.
#pragma once

#include "gdl/convert.hpp"

#include <map>
#include <string>

namespace gdl {

struct GltfAnimation;
// `animation` (may be null) adds one animation; its nodes get translation and
// rotation instead of a matrix.
void write_gltf(const ExportModel& model, const std::string& path, bool binary,
                const GltfAnimation* animation = nullptr);
void write_obj(const ExportModel& model, const std::string& path);
void write_with_assimp(const ExportModel& model, const std::string& path, OutputFormat format);

// `<dir>/<stem>_<texture>.png` for an output at `path`: the name textures get
// beside a .gltf, .obj or assimp output.
std::string texture_path_beside(const std::string& path, const ExportImage& image);
// The file-name part of a path.
std::string base_name(const std::string& path);
// Adds to `outputs` the PNG of each image a material uses, once, at
// texture_path_beside(path): the textures of an .obj or assimp output.
// Returns each one's file name by ExportModel::images index.
std::map<int, std::string> add_images_beside(OutputSet& outputs, const ExportModel& model,
                                             const std::string& path);

}  // namespace gdl
