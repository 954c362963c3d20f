// The entry point of the module libgdl_assimp_writer.so (assimp_module.cpp),
// as write_with_assimp calls it: the export model as an aiScene, written by
// Assimp::Exporter to `file`. The module reads the model's fields itself and
// its written vertex data through AssimpVertices, whose functions live in
// gdl_converters: the module links nothing of the project. It reports failure
// as a reason, not an exception: nothing is thrown across the module's edge.
#pragma once

#include "gdl/convert.hpp"
#include "gdl/export_model.hpp"

#include <map>
#include <string>

namespace gdl {

class AssimpVertices {
public:
    virtual ~AssimpVertices() = default;
    virtual Vec3f position(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const = 0;
    virtual Vec3f normal(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const = 0;
    virtual Vec2f st(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const = 0;
    virtual Vec4f color(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const = 0;
    virtual Mat4d world_transform(const ExportNode& n) const = 0;
};

struct AssimpExport {
    const ExportModel* model = nullptr;
    const AssimpVertices* vertices = nullptr;
    const std::map<int, std::string>* image_files = nullptr;  // by ExportModel::images index
    OutputFormat format = OutputFormat::Fbx;
    const char* file = nullptr;  // the output's temporary
};

constexpr const char* kAssimpWriterModule = "libgdl_assimp_writer.so";
constexpr const char* kAssimpExportSymbol = "gdl_assimp_export";
// Returns false with `why` set (assimp's own message) when the export fails.
using AssimpExportFn = bool (*)(const AssimpExport* job, std::string* why);

}  // namespace gdl
