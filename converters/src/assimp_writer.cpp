// Other formats through assimp's exporter. The files are made here (the
// textures beside the output, the temporary, all or nothing); the aiScene
// and the export are the module libgdl_assimp_writer.so's (assimp_module.cpp),
// loaded the first time an assimp format is written, so that gdl2gltf does not
// start assimp's libraries for the formats it writes itself.
#include "assimp_module.hpp"
#include "gdl/output_file.hpp"
#include "gdl/runtime_module.hpp"
#include "writers.hpp"

namespace gdl {
namespace {

// The module's view of the written vertices: ExportModel's own functions.
class ModelVertices : public AssimpVertices {
public:
    explicit ModelVertices(const ExportModel& model) : model_(model) {}
    Vec3f position(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const override {
        return model_.position(n, p, i);
    }
    Vec3f normal(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const override {
        return model_.normal(n, p, i);
    }
    Vec2f st(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const override {
        return model_.st(n, p, i);
    }
    Vec4f color(const ExportNode& n, const ExportPrimitive& p, std::size_t i) const override {
        return model_.color(n, p, i);
    }
    Mat4d world_transform(const ExportNode& n) const override { return model_.world_transform(n); }

private:
    const ExportModel& model_;
};

}  // namespace

void write_with_assimp(const ExportModel& model, const std::string& path, OutputFormat format) {
    // write_model sends only assimp's formats here; the module names any other
    // (assimp_format_id), and nothing is written.
    const auto export_scene = runtime_module_function<AssimpExportFn, OutputError>(
        kAssimpWriterModule, kAssimpExportSymbol, "cannot write '" + path + "'");

    OutputSet outputs;
    const std::map<int, std::string> image_files = add_images_beside(outputs, model, path);
    // assimp writes the file itself, so it writes our temporary.
    OutputFile& out = outputs.add(path);
    // assimp opens the file itself and ignores failed writes: a device
    // (/dev/full) would look written. Only regular files, then.
    if (out.direct())
        throw OutputError("cannot write '" + path +
                          "': not a regular file (assimp writes only to files)");
    out.close();
    const ModelVertices vertices(model);
    AssimpExport job;
    job.model = &model;
    job.vertices = &vertices;
    job.image_files = &image_files;
    job.format = format;
    const std::string temporary = out.temporary();
    job.file = temporary.c_str();
    std::string why;
    if (!export_scene(&job, &why)) throw OutputError("cannot write '" + path + "': assimp: " + why);
    outputs.commit();
}

}  // namespace gdl
