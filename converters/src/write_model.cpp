// Output formats by name and extension, and the dispatch to the writers.
#include "writers.hpp"

#include <algorithm>
#include <cctype>

namespace gdl {
namespace {

struct FormatName {
    const char* name;
    OutputFormat format;
};
const FormatName kFormats[] = {
    {"glb", OutputFormat::Glb},   {"gltf", OutputFormat::Gltf},   {"obj", OutputFormat::Obj},
    {"fbx", OutputFormat::Fbx},   {"dae", OutputFormat::Collada}, {"stl", OutputFormat::Stl},
    {"ply", OutputFormat::Ply},   {"3mf", OutputFormat::ThreeMf}, {"x3d", OutputFormat::X3d},
    {"urdf", OutputFormat::Urdf}, {"xml", OutputFormat::Mjcf},    {"mjcf", OutputFormat::Mjcf},
};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

}  // namespace

OutputFormat format_from_name(const std::string& name) {
    const std::string n = lower(name);
    for (const FormatName& f : kFormats)
        if (n == f.name) return f.format;
    throw Error("unknown output format '" + name +
                "' (expected glb, gltf, obj, fbx, dae, stl, ply, 3mf, x3d, urdf or xml)");
}

OutputFormat format_from_path(const std::string& path) {
    const std::string base = base_name(path);
    const auto dot = base.find_last_of('.');
    if (dot == std::string::npos || dot + 1 == base.size())
        throw Error("output '" + path + "' has no extension to tell its format (use --format)");
    return format_from_name(base.substr(dot + 1));
}

bool is_robot_format(OutputFormat format) {
    return format == OutputFormat::Urdf || format == OutputFormat::Mjcf;
}

const char* extension_of(OutputFormat format) {
    for (const FormatName& f : kFormats)
        if (f.format == format) return f.name;
    return "glb";
}

std::string base_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string texture_path_beside(const std::string& path, const ExportImage& image) {
    const auto slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    std::string stem = base_name(path);
    const auto dot = stem.find_last_of('.');
    if (dot != std::string::npos && dot > 0) stem.resize(dot);
    return dir + stem + "_" + image.name + ".png";
}

std::map<int, std::string> add_images_beside(OutputSet& outputs, const ExportModel& model,
                                             const std::string& path) {
    std::map<int, std::string> image_file;
    for (const ExportMaterial& m : model.materials)
        if (m.image >= 0 && !image_file.count(m.image)) {
            const ExportImage& img = model.images[std::size_t(m.image)];
            const std::string p = texture_path_beside(path, img);
            outputs.add(p).write(img.png.data(), img.png.size());
            image_file[m.image] = base_name(p);
        }
    return image_file;
}

void write_model(const ExportModel& model, const std::string& path, OutputFormat format) {
    switch (format) {
    case OutputFormat::Glb: write_gltf(model, path, true); break;
    case OutputFormat::Gltf: write_gltf(model, path, false); break;
    case OutputFormat::Obj: write_obj(model, path); break;
    case OutputFormat::Urdf:
    case OutputFormat::Mjcf:
        throw OutputError("cannot write '" + path +
                          "': URDF and MJCF describe an assembly (gdl::write_urdf, write_mjcf)");
    default: write_with_assimp(model, path, format); break;
    }
}

}  // namespace gdl
