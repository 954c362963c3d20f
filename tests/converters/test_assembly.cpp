// gdl2gltf on an assembly (docs/assembly.md): the Aquarobot in its rest
// posture becomes one glTF whose node tree is the assembly's frame tree, each
// node placed relative to its parent, so that a user can pose the joints in
// Blender or three.js.
#include "support.hpp"

#include "gdl/assembly.hpp"
#include "gdl/scene_geometry.hpp"

#include <catch2/catch.hpp>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <map>

using namespace gdl::test;

namespace {

const char* const kAssembly = "models/aquarobot/aquarobot.assembly";

}  // namespace

TEST_CASE("an assembly converts to one validator-clean glTF whose nodes are its frames",
          "[assembly][validator][cli]") {
    const gdl::Assembly assembly = gdl::read_assembly(kAssembly);
    const std::vector<gdl::Mat4d> world =
        gdl::world_transforms(assembly, gdl::rest_posture(assembly));

    const std::string dir = scratch_dir("converters/assembly");
    const std::string out = dir + "/aquarobot.glb";
    const RunResult r = run(quote(GDL2GLTF_EXE) + " " + kAssembly + " -o " + quote(out));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    for (const ValidatorReport& v : validate({out})) {
        INFO(v.messages);
        CHECK(v.total() == 0);
    }

    const nlohmann::json j = read_gltf_json(out);
    const auto& nodes = j["nodes"];
    std::map<std::string, int> by_name;
    std::vector<int> parent(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        by_name[nodes[i].value("name", "")] = int(i);
        for (const auto& c : nodes[i].value("children", nlohmann::json::array()))
            parent[c.get<std::size_t>()] = int(i);
    }

    SECTION("every frame is a node, under its parent frame's node") {
        for (const gdl::AssemblyFrame& f : assembly.frames) {
            INFO("frame " << f.name);
            REQUIRE(by_name.count(f.name) == 1);
            const int n = by_name[f.name];
            if (f.parent < 0) {
                // The root frame hangs under the one node that makes the
                // assembly's centimetres metres.
                REQUIRE(parent[std::size_t(n)] >= 0);
                const auto& unit = nodes[std::size_t(parent[std::size_t(n)])];
                CHECK(unit["name"] == "gdl2gltf unit: cm");
                CHECK(unit["matrix"][0] == 0.01);
                CHECK(j["scenes"][0]["nodes"] == nlohmann::json::array({parent[std::size_t(n)]}));
            } else {
                REQUIRE(parent[std::size_t(n)] >= 0);
                CHECK(nodes[std::size_t(parent[std::size_t(n)])]["name"] ==
                      assembly.frames[std::size_t(f.parent)].name);
            }
        }
    }

    SECTION("each frame's node sits where forward kinematics puts it (within 0.01 mm)") {
        auto local_of = [&](int n) { return gltf_local_matrix(nodes[std::size_t(n)]); };
        auto parent_of = [&](int n) { return parent[std::size_t(n)]; };
        for (std::size_t f = 0; f < assembly.frames.size(); ++f) {
            INFO("frame " << assembly.frames[f].name);
            const int n = by_name.at(assembly.frames[f].name);
            // In the scene's metres: the assembly's centimetres / 100.
            gdl::Mat4d got = gdl::compose_to_root(local_of(n), parent_of(n), parent_of, local_of);
            got.topLeftCorner<3, 4>() *= 100;
            CHECK((got - world[f]).cwiseAbs().maxCoeff() < 1e-3);  // cm
        }
    }

    SECTION("six legs, six foot pads, the torso and the camera boom carry geometry") {
        int pads = 0, torso = 0, boom = 0;
        for (const auto& n : nodes) {
            if (!n.contains("mesh")) continue;
            const std::string name = n.value("name", "");
            pads += name.find(":foot_pad") != std::string::npos;
            torso += name.find(":torso") != std::string::npos;
            boom += name.find("camera") != std::string::npos;
        }
        CHECK(pads == 6);
        CHECK(torso == 1);
        CHECK(boom >= 1);
    }
}

TEST_CASE("batch mode converts an assembly beside the part models", "[assembly][cli]") {
    const std::string dir = scratch_dir("converters/assembly-batch");
    const RunResult r = run(quote(GDL2GLTF_EXE) + " models/aquarobot -o " + quote(dir + "/") +
                            " --no-progress --library models/aquarobot/materials.gdl" +
                            " --library models/aquarobot/textures.gdl");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = read_gltf_json(dir + "/aquarobot.glb");
    CHECK(j["nodes"].size() > 50);
}

namespace {
// The bounding box of a file's triangles as assimp reads it, node transforms
// applied (lines are left out: the triangle-only formats drop the tether).
std::pair<aiVector3D, aiVector3D> assimp_bounds(const std::string& path) {
    Assimp::Importer importer;
    const aiScene* s = importer.ReadFile(path, aiProcess_PreTransformVertices);
    REQUIRE(s != nullptr);
    aiVector3D lo(1e30f, 1e30f, 1e30f), hi(-1e30f, -1e30f, -1e30f);
    for (unsigned m = 0; m < s->mNumMeshes; ++m)
        for (unsigned v = 0; !(s->mMeshes[m]->mPrimitiveTypes & aiPrimitiveType_LINE) &&
                             v < s->mMeshes[m]->mNumVertices;
             ++v) {
            const aiVector3D& p = s->mMeshes[m]->mVertices[v];
            lo = aiVector3D(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
            hi = aiVector3D(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
        }
    return {lo, hi};
}
}  // namespace

TEST_CASE("formats without node transforms get the assembly assembled (STL, PLY, 3MF)",
          "[assembly][assimp]") {
    const std::string dir = scratch_dir("converters/assembly-flat");
    const std::string glb = dir + "/robot.glb";
    REQUIRE(run(quote(GDL2GLTF_EXE) + " " + kAssembly + " -o " + quote(glb)).exit_code == 0);
    // The glb is metres (a root node scales the centimetres); the formats
    // without a unit keep the assembly's numbers: centimetres.
    auto want = assimp_bounds(glb);
    CHECK(want.second.y - want.first.y > 1.5f);  // a standing robot, in metres
    want = {want.first * 100.f, want.second * 100.f};
    for (const char* ext : {".stl", ".ply", ".3mf"}) {
        INFO(ext);
        const std::string out = dir + "/robot" + ext;
        const RunResult r = run(quote(GDL2GLTF_EXE) + " " + kAssembly + " -o " + quote(out));
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        const auto got = assimp_bounds(out);
        CHECK((got.first - want.first).Length() < 0.02f);
        CHECK((got.second - want.second).Length() < 0.02f);
    }
}

TEST_CASE("gdlinfo summarizes an assembly as gdl2gltf converts it", "[assembly][cli]") {
    const std::string dir = scratch_dir("converters/assembly-info");
    const std::string glb = dir + "/robot.glb";
    REQUIRE(run(quote(GDL2GLTF_EXE) + " " + kAssembly + " -o " + quote(glb)).exit_code == 0);
    const RunResult r = run(quote(GDLINFO_EXE) + " --json " + kAssembly);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
    CHECK(j["triangles"].get<int>() == GltfFile(glb).triangle_count());
    CHECK(j["warning_count"].get<int>() == 0);
    // The box of the assembled robot (placed by its joints), pads on the ground.
    CHECK(j["bounds"]["min"][1].get<double>() == Approx(0).margin(1e-3));
    CHECK(j["bounds"]["max"][1].get<double>() > 150);
    // An assembly names its own libraries: it stands alone.
    CHECK(run(quote(GDLINFO_EXE) + " " + kAssembly + " models/terrain/pond.gdl").exit_code == 1);
}
