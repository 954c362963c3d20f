// World files: NPSGDL2 through the parser's Session, converted assets
// through assimp, both into canonical triangle surfaces.
#include "world/world_files.hpp"

#include "gdl/diagnostics.hpp"
#include "gdl/length_unit.hpp"
#include "gdl/session.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <tuple>

namespace gdl::sim::detail {
namespace {

bool vec_less(const Vec3d& a, const Vec3d& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
}

Vec3d place(const Mat4d& m, const Vec3f& p) {
    return (m * Vec4d(p.x(), p.y(), p.z(), 1.0)).head<3>();
}

// The node's transform composed with its ancestors' (identity for parsed
// files, whose vertices are baked; set on an assembly's joints).
Mat4d node_world(const Scene& scene, std::uint32_t index) {
    Mat4d m = Mat4d::Identity();
    for (int i = int(index); i >= 0; i = scene.nodes[std::size_t(i)].parent)
        m = scene.nodes[std::size_t(i)].transform * m;
    return m;
}

void add_node_triangles(const Scene& scene, std::uint32_t index, FileTriangles& out) {
    const Node& node = scene.nodes[index];
    const Mat4d world = node_world(scene, index);
    for (const Primitive& p : node.primitives) {
        const State& state = scene.states.at(p.state);
        const bool water = state.material >= 0 &&
                           is_water_material(scene.materials.at(std::size_t(state.material)).name);
        std::vector<Triangle>& dst = water ? out.water : out.terrain;
        const std::uint32_t* idx = node.indices.data() + p.first_index;
        const std::uint32_t n = p.index_count;
        // Triangles whose corners repeat an index are left out, as the
        // glTF writer leaves them out, so a converted world matches.
        auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            if (a == b || b == c || a == c) return;
            dst.push_back({place(world, node.positions[a]), place(world, node.positions[b]),
                           place(world, node.positions[c])});
        };
        switch (p.topology) {
        case Topology::TriangleStrip:
            for (std::uint32_t i = 0; i + 2 < n; ++i) {
                if (i % 2 == 0)
                    tri(idx[i], idx[i + 1], idx[i + 2]);
                else
                    tri(idx[i + 1], idx[i], idx[i + 2]);  // GL's odd triangles wind back
            }
            break;
        case Topology::Triangles:
            for (std::uint32_t i = 0; i + 2 < n; i += 3) tri(idx[i], idx[i + 1], idx[i + 2]);
            break;
        case Topology::LineStrip:
        case Topology::LineLoop: break;  // lines are not ground
        }
    }
    for (std::uint32_t child : node.children) add_node_triangles(scene, child, out);
}

void add_ai_node(const aiScene& scene, const aiNode& node, const Mat4d& parent,
                 FileTriangles& out) {
    Mat4d local;
    const aiMatrix4x4& t = node.mTransformation;  // row-major, column vectors
    local << t.a1, t.a2, t.a3, t.a4, t.b1, t.b2, t.b3, t.b4, t.c1, t.c2, t.c3, t.c4, t.d1, t.d2,
        t.d3, t.d4;
    const Mat4d world = parent * local;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        const aiMaterial* mat = mesh.mMaterialIndex < scene.mNumMaterials
                                    ? scene.mMaterials[mesh.mMaterialIndex]
                                    : nullptr;
        const bool water = mat && is_water_material(mat->GetName().C_Str());
        std::vector<Triangle>& dst = water ? out.water : out.terrain;
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines are not ground
            Triangle tri;
            for (int k = 0; k < 3; ++k) {
                const aiVector3D& v = mesh.mVertices[face.mIndices[k]];
                tri[std::size_t(k)] = place(world, Vec3f(v.x, v.y, v.z));
            }
            dst.push_back(tri);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        add_ai_node(scene, *node.mChildren[c], world, out);
}

}  // namespace

bool is_water_material(const std::string& name) {
    std::string base = name.substr(0, name.find('+'));
    // gdl2gltf's OBJ writer numbers the MTL names: "m3_water".
    if (base.size() > 2 && base[0] == 'm' && std::isdigit(static_cast<unsigned char>(base[1]))) {
        const std::size_t underscore = base.find('_');
        if (underscore != std::string::npos &&
            std::all_of(base.begin() + 1, base.begin() + std::ptrdiff_t(underscore),
                        [](unsigned char c) { return std::isdigit(c); }))
            base = base.substr(underscore + 1);
    }
    return base == "water";
}

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

void scale_all(FileTriangles& t, double k) {
    if (k == 1) return;  // centimetres: the numbers exactly as read
    for (auto* list : {&t.terrain, &t.water})
        for (Triangle& tri : *list)
            for (Vec3d& v : tri) v *= k;
}

}  // namespace

bool is_asset_path(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".glb" || ext == ".gltf" || ext == ".obj" || ext == ".stl" || ext == ".ply" ||
           ext == ".off";
}

void check_up_axis(const std::string& up) {
    if (up != "y" && up != "z") throw gdl::Error("unknown up axis '" + up + "' (known: y, z)");
}

bool is_other_mesh_path(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext.empty() || ext == ".gdl" || is_asset_path(path)) return false;
    // Extensions too general to say a file is not NPSGDL2 (".xml", ".raw").
    if (ext == ".xml" || ext == ".raw" || ext == ".mesh" || ext == ".txt") return false;
    return Assimp::Importer().IsExtensionSupported(ext);
}

FileTriangles read_gdl_file(const std::string& path, const WorldFiles& files) {
    LoadOptions options;
    options.include_dirs = files.include_dirs;
    Session session(options);  // one per file: a file's definitions stay its own
    for (const std::string& library : files.libraries) session.load(library);
    const std::uint32_t root = session.load(path);
    FileTriangles out;
    add_node_triangles(session.scene(), root, out);
    scale_all(out, world_unit_cm(files.unit));
    return out;
}

FileTriangles read_asset_file(const std::string& path, const std::string& world_unit,
                              const std::string& up) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw gdl::Error(path + ": error: cannot open the world file (no such file)");
    Assimp::Importer importer;
    // Triangulate only: anything that moves or merges vertices would make a
    // converted world differ from its source.
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
    if (!scene || !scene->mRootNode)
        throw gdl::Error(path +
                         ": error: cannot read the world file: " + importer.GetErrorString());
    FileTriangles out;
    // The world is in centimetres, a glTF in metres (gdl/length_unit.hpp).
    // gdl2gltf keeps a model's own numbers under a root node that makes them
    // metres: without that node, centimetres come back exactly.
    const aiNode& root = *scene->mRootNode;
    const std::string unit = unit_of_unit_node(root.mName.C_Str());
    Mat4d to_world = Mat4d::Identity();
    const double stated = model_file_scale(path, 0.01);  // a glTF's metres, else 1
    if (stated != 1 && !unit.empty()) {
        to_world.topLeftCorner<3, 3>() *= *metres_per_unit(unit) / 0.01;
        for (unsigned c = 0; c < root.mNumChildren; ++c)
            add_ai_node(*scene, *root.mChildren[c], to_world, out);
        return out;
    }
    // A glTF's metres, or the world unit for numbers that state none.
    const double k = stated != 1 ? stated : world_unit_cm(world_unit);
    if (k != 1) to_world.topLeftCorner<3, 3>() *= k;
    if (world_file_z_up(path, up)) {     // by extension: any glTF stays Y-up
        Mat4d turn = Mat4d::Identity();  // (x, y, z) -> (x, z, -y)
        turn.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
        to_world = turn * to_world;
    }
    add_ai_node(*scene, root, to_world, out);
    return out;
}

Surface make_surface(std::vector<Triangle> triangles, std::uint32_t mask, const std::string& file,
                     const std::string& name) {
    Surface s;
    s.file = file;
    s.name = name;
    s.mask = mask;
    // Each corner with where it came from, sorted once: the distinct
    // vertices in order, and each corner's index, in one pass (no search a
    // corner). The comparison is inlined: through a function pointer the
    // sort of a 2M-triangle terrain's 6M corners took most of its loading.
    struct Corner {
        Vec3d v;
        std::uint32_t at;  // 3 x triangle + corner
    };
    std::vector<Corner> corners;
    corners.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles)
        for (const Vec3d& v : t) corners.push_back({v, std::uint32_t(corners.size())});
    std::sort(corners.begin(), corners.end(),
              [](const Corner& a, const Corner& b) { return vec_less(a.v, b.v); });
    std::vector<std::uint32_t> index(corners.size());
    for (std::size_t k = 0; k < corners.size(); ++k) {
        if (s.vertices.empty() || !(corners[k].v == s.vertices.back()))
            s.vertices.push_back(corners[k].v);
        index[corners[k].at] = std::uint32_t(s.vertices.size() - 1);
    }
    std::vector<Corner>().swap(corners);
    s.triangles.reserve(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        std::array<std::uint32_t, 3> i{index[3 * t], index[3 * t + 1], index[3 * t + 2]};
        if (i[0] == i[1] || i[1] == i[2] || i[0] == i[2]) continue;  // a corner repeats
        std::rotate(i.begin(), std::min_element(i.begin(), i.end()), i.end());
        s.triangles.push_back(i);
    }
    std::sort(s.triangles.begin(), s.triangles.end());
    return s;
}

}  // namespace gdl::sim::detail

namespace gdl::sim {

double world_unit_cm(const std::string& unit) {
    if (unit == "cm") return 1.0;
    const std::optional<double> m = metres_per_unit(unit);
    if (!m)
        throw gdl::Error("unknown length unit '" + unit + "' (known: " + known_length_units() +
                         ")");
    return *m / 0.01;
}

bool world_file_z_up(const std::string& path, const std::string& up) {
    detail::check_up_axis(up);
    if (up == "y" || !detail::is_asset_path(path)) return false;
    const std::string ext = detail::lower_extension(path);
    return ext != ".glb" && ext != ".gltf";  // glTF is Y-up by its spec
}

double world_file_scale(const std::string& path, const std::string& unit) {
    const double stated = model_file_scale(path, 0.01);  // a glTF's metres, else 1
    return stated != 1 ? 1.0 : world_unit_cm(unit);
}

}  // namespace gdl::sim
