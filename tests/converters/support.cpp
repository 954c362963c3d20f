#include "support.hpp"

#include "gdl/imageio.hpp"
#include "gdl/scene_geometry.hpp"
#include "gdl/session.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace gdl::test {

namespace fs = std::filesystem;

std::string data(const std::string& name) { return "tests/converters/data/" + name; }

ExportModel load_and_flatten(const std::string& input, const std::vector<std::string>& libraries,
                             const ExportOptions& options, Scene& scene, Diagnostics* diagnostics) {
    LoadOptions load;
    load.images = &osg_image_reader();
    Diagnostics local;
    Diagnostics& d = diagnostics ? *diagnostics : local;
    scene = load_scene(input, libraries, load, &d);
    ExportOptions o = options;
    o.images = &osg_image_reader();
    return build_export_model(scene, o, d);
}

void convert_to(const std::string& input, const std::string& output,
                const std::vector<std::string>& libraries, bool keep_order, double scale) {
    ExportOptions o;
    o.keep_order = keep_order;
    o.scale = scale;
    Scene scene;
    const ExportModel model = load_and_flatten(input, libraries, o, scene);
    write_model(model, output, format_from_path(output));
}

std::vector<ValidatorReport> validate(const std::vector<std::string>& files) {
    const std::string script = std::string(GDL_SOURCE_DIR) + "/tools/validator/validate.mjs";
    const fs::path modules =
        fs::path(GDL_SOURCE_DIR) / "tools/validator/node_modules/gltf-validator";
    INFO(
        "the Khronos validator is missing: run tools/setup-deps.sh (npm install in "
        "tools/validator)");
    REQUIRE(fs::exists(modules));
    // Tests run in parallel: each validator run gets its own directory.
    static int runs = 0;
    const std::string json_path =
        scratch_dir("converters/validator-run-" + std::to_string(::getpid()) + "-" +
                    std::to_string(++runs)) +
        "/reports.json";
    std::string cmd = "node " + quote(script) + " --json";
    for (const std::string& f : files) cmd += " " + quote(f);
    const RunResult r = run(cmd + " > " + quote(json_path));
    INFO("validator output: " << r.output);
    REQUIRE((r.exit_code == 0 || r.exit_code == 1));  // 2: it could not run at all
    std::ifstream in(json_path);
    const nlohmann::json reports = nlohmann::json::parse(in);
    REQUIRE(reports.size() == files.size());
    std::vector<ValidatorReport> out;
    for (std::size_t i = 0; i < files.size(); ++i) {
        const auto& issues = reports[i]["issues"];
        ValidatorReport v;
        v.file = files[i];
        v.errors = issues["numErrors"];
        v.warnings = issues["numWarnings"];
        v.infos = issues["numInfos"];
        v.hints = issues["numHints"];
        for (const auto& m : issues["messages"])
            v.messages += m["code"].get<std::string>() + " at " + m.value("pointer", "-") + ": " +
                          m["message"].get<std::string>() + "\n";
        out.push_back(v);
    }
    return out;
}

nlohmann::json read_gltf_json(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.compare(0, 4, "glTF") == 0) {
        std::uint32_t length = 0;
        std::memcpy(&length, bytes.data() + 12, 4);
        return nlohmann::json::parse(bytes.substr(20, length));
    }
    return nlohmann::json::parse(bytes);
}

std::vector<std::string> model_libraries(const std::string& dir) {
    std::vector<std::string> libs;
    for (const char* name : {"materials.gdl", "textures.gdl"}) {
        // A model directory uses its own libraries, else the Aquarobot's.
        for (const fs::path& d : {fs::path(dir), fs::path("models/aquarobot")})
            if (fs::exists(d / name)) {
                libs.push_back((d / name).string());
                break;
            }
    }
    return libs;
}

std::vector<std::string> all_models() {
    std::vector<std::string> models;
    if (!fs::exists("models")) return models;
    for (const auto& e : fs::recursive_directory_iterator("models")) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && e.path().extension() == ".gdl" && name != "materials.gdl" &&
            name != "textures.gdl")
            models.push_back(e.path().string());
    }
    std::sort(models.begin(), models.end());
    return models;
}

GltfFile::GltfFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    REQUIRE(in);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
    if (bytes.size() >= 20 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
        std::uint32_t json_length = 0, bin_length = 0;
        std::memcpy(&json_length, bytes.data() + 12, 4);
        json_ = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
        const std::size_t bin_at = 20 + json_length;
        if (bytes.size() >= bin_at + 8) {
            std::memcpy(&bin_length, bytes.data() + bin_at, 4);
            bin_.assign(bytes.begin() + std::ptrdiff_t(bin_at + 8),
                        bytes.begin() + std::ptrdiff_t(bin_at + 8 + bin_length));
        }
    } else {
        json_ = nlohmann::json::parse(bytes.begin(), bytes.end());
        if (json_.contains("buffers")) {
            const fs::path bin =
                fs::path(path).parent_path() / json_["buffers"][0]["uri"].get<std::string>();
            std::ifstream b(bin, std::ios::binary);
            REQUIRE(b);
            bin_.assign(std::istreambuf_iterator<char>(b), std::istreambuf_iterator<char>());
        }
    }
}

std::vector<std::uint8_t> GltfFile::view_bytes(int buffer_view) const {
    const auto& v = json_["bufferViews"][std::size_t(buffer_view)];
    const std::size_t offset = v.value("byteOffset", 0), length = v["byteLength"];
    REQUIRE(offset + length <= bin_.size());
    return {bin_.begin() + std::ptrdiff_t(offset), bin_.begin() + std::ptrdiff_t(offset + length)};
}

namespace {
int components(const std::string& type) {
    return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
}
}  // namespace

std::vector<float> GltfFile::floats(int accessor) const {
    const auto& a = json_["accessors"][std::size_t(accessor)];
    REQUIRE(a["componentType"] == 5126);
    const auto bytes = view_bytes(a["bufferView"]);
    const std::size_t n = std::size_t(a["count"]) * components(a["type"]);
    REQUIRE(bytes.size() >= n * 4);
    std::vector<float> out(n);
    std::memcpy(out.data(), bytes.data() + std::size_t(a.value("byteOffset", 0)), n * 4);
    return out;
}

std::vector<std::uint32_t> GltfFile::indices(int accessor) const {
    const auto& a = json_["accessors"][std::size_t(accessor)];
    const int type = a["componentType"];
    const std::size_t size = type == 5121 ? 1 : type == 5123 ? 2 : 4;
    const auto bytes = view_bytes(a["bufferView"]);
    const std::size_t n = a["count"];
    REQUIRE(bytes.size() >= n * size);
    std::vector<std::uint32_t> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t v = 0;
        std::memcpy(&v, bytes.data() + i * size, size);  // little-endian host
        out[i] = v;
    }
    return out;
}

std::vector<nlohmann::json> GltfFile::primitives() const {
    std::vector<nlohmann::json> out;
    if (!json_.contains("meshes")) return out;
    for (const auto& m : json_["meshes"])
        for (const auto& p : m["primitives"]) out.push_back(p);
    return out;
}

int GltfFile::triangle_count() const {
    int n = 0;
    for (const auto& p : primitives())
        if (p.value("mode", 4) == 4)
            n += int(json_["accessors"][std::size_t(p["indices"])]["count"]) / 3;
    return n;
}

Mat4d gltf_local_matrix(const nlohmann::json& node) {
    Mat4d m = Mat4d::Identity();
    if (node.contains("matrix")) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m(r, c) = node["matrix"][c * 4 + r].get<double>();
        return m;
    }
    Eigen::Affine3d a = Eigen::Affine3d::Identity();
    if (node.contains("translation")) {
        const auto& t = node["translation"];
        a.translate(Eigen::Vector3d(t[0].get<double>(), t[1].get<double>(), t[2].get<double>()));
    }
    if (node.contains("rotation")) {
        const auto& q = node["rotation"];  // x, y, z, w
        a.rotate(Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(),
                                    q[2].get<double>()));
    }
    if (node.contains("scale")) {
        const auto& s = node["scale"];
        a.scale(Eigen::Vector3d(s[0].get<double>(), s[1].get<double>(), s[2].get<double>()));
    }
    return a.matrix();
}

std::map<std::string, Mat4d> gltf_world_matrices(const nlohmann::json& gltf) {
    const auto& nodes = gltf["nodes"];
    std::vector<int> parent(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i)
        for (const auto& c : nodes[i].value("children", nlohmann::json::array()))
            parent[c.get<std::size_t>()] = int(i);
    auto local_of = [&](int n) { return gltf_local_matrix(nodes[std::size_t(n)]); };
    auto parent_of = [&](int n) { return parent[std::size_t(n)]; };
    std::map<std::string, Mat4d> world;
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].contains("name"))
            world[nodes[i]["name"].get<std::string>()] =
                compose_to_root(local_of(int(i)), parent_of(int(i)), parent_of, local_of);
    return world;
}

}  // namespace gdl::test
