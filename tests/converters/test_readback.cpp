// Converted files read back (by decoding the glTF by hand, and through
// assimp) and checked against what the source files define.
#include "support.hpp"

#include "gdl/imageio.hpp"

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

using namespace gdl::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json material_named(const GltfFile& g, const std::string& name) {
    for (const auto& m : g.json()["materials"])
        if (m["name"] == name) return m;
    FAIL("no material named " << name);
    return {};
}

// The primitive whose material is `name`.
json primitive_with(const GltfFile& g, const std::string& name) {
    for (const auto& p : g.primitives())
        if (g.json()["materials"][std::size_t(p["material"])]["name"] == name) return p;
    FAIL("no primitive with material " << name);
    return {};
}

std::vector<std::array<float, 2>> pairs(const std::vector<float>& f) {
    std::vector<std::array<float, 2>> out;
    for (std::size_t i = 0; i + 1 < f.size(); i += 2) out.push_back({f[i], f[i + 1]});
    return out;
}

}  // namespace

TEST_CASE("a quad converts to two triangles with its positions, normals and byte indices") {
    const std::string out = scratch_dir("converters/readback-quad") + "/m.glb";
    convert_to(data("materials.gdl"), out);
    GltfFile g(out);
    const json p = primitive_with(g, "brass");
    const auto pos = g.floats(p["attributes"]["POSITION"]);
    const auto nrm = g.floats(p["attributes"]["NORMAL"]);
    // brass and brass_again share a material: two quads, 8 vertices, 4 triangles.
    REQUIRE(pos.size() == 8 * 3);
    std::set<std::array<float, 3>> got;
    for (std::size_t i = 0; i < pos.size(); i += 3) got.insert({pos[i], pos[i + 1], pos[i + 2]});
    const std::set<std::array<float, 3>> want{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                              {2, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}};
    CHECK(got == want);
    for (std::size_t i = 0; i < nrm.size(); i += 3) {
        CHECK(nrm[i] == 0.f);
        CHECK(nrm[i + 1] == 0.f);
        CHECK(nrm[i + 2] == 1.f);
    }
    CHECK(g.json()["accessors"][std::size_t(p["indices"])]["componentType"] == 5121);
    CHECK(g.json()["accessors"][std::size_t(p["indices"])]["count"] == 12);
    CHECK(g.triangle_count() == 9);
}

TEST_CASE("materials map to metallic-roughness with specular, emission, blending and ambient") {
    const std::string out = scratch_dir("converters/readback-materials") + "/m.gltf";
    convert_to(data("materials.gdl"), out);
    GltfFile g(out);
    // brass, brass_again (shared with brass), lamp, glass, and two setcolors.
    CHECK(g.json()["materials"].size() == 5);
    const json brass = material_named(g, "brass");
    const auto& pbr = brass["pbrMetallicRoughness"];
    CHECK(pbr["baseColorFactor"] == json({0.78, 0.57, 0.11, 1.0}));
    CHECK(pbr["metallicFactor"] == 0.0);
    CHECK(pbr["roughnessFactor"].get<double>() ==
          Approx(std::pow(2.0 / (27.9 + 2.0), 0.25)).epsilon(1e-6));
    CHECK(brass["extensions"]["KHR_materials_specular"]["specularColorFactor"] ==
          json({0.99, 0.94, 0.81}));
    CHECK(brass["extras"]["gdl"]["ambient"] == json({0.33, 0.22, 0.03}));
    CHECK_FALSE(brass.contains("alphaMode"));

    CHECK(material_named(g, "lamp")["emissiveFactor"] == json({1.0, 0.9, 0.5}));
    CHECK(material_named(g, "lamp")["pbrMetallicRoughness"]["roughnessFactor"].get<double>() ==
          Approx(std::pow(2.0 / 130.0, 0.25)).epsilon(1e-6));
    const json glass = material_named(g, "glass");
    CHECK(glass["alphaMode"] == "BLEND");
    CHECK(glass["pbrMetallicRoughness"]["baseColorFactor"][3] == 0.25);

    // setcolor: a lit material of that colour, with its alpha.
    bool red = false, blue = false;
    for (const auto& m : g.json()["materials"]) {
        const auto& c = m["pbrMetallicRoughness"]["baseColorFactor"];
        if (c == json({1.0, 0.0, 0.0, 1.0})) red = !m.contains("alphaMode");
        if (c == json({0.0, 0.0, 1.0, 0.5})) blue = m["alphaMode"] == "BLEND";
    }
    CHECK(red);
    CHECK(blue);
    const auto used = g.json()["extensionsUsed"];
    CHECK(std::find(used.begin(), used.end(), "KHR_materials_specular") != used.end());
}

TEST_CASE("texture coordinates reach glTF with v = 1 - t, for every image format") {
    const std::string out = scratch_dir("converters/readback-uv") + "/t.glb";
    convert_to(data("textures.gdl"), out);
    GltfFile g(out);
    // Each quad at x = 2k..2k+1 has (s, t) = (x - 2k, y): v must be 1 - y.
    int checked = 0;
    for (const auto& p : g.primitives()) {
        if (!p["attributes"].contains("TEXCOORD_0")) continue;
        const auto pos = g.floats(p["attributes"]["POSITION"]);
        const auto uv = pairs(g.floats(p["attributes"]["TEXCOORD_0"]));
        for (std::size_t i = 0; i < uv.size(); ++i) {
            const float x = pos[3 * i], y = pos[3 * i + 1];
            if (y < 0) continue;  // the texgen floor, checked below
            INFO("vertex at " << x << ", " << y);
            CHECK(uv[i][0] == Approx(x - 2 * std::floor(x / 2)));
            CHECK(uv[i][1] == Approx(1 - y));
            ++checked;
        }
    }
    CHECK(checked == 9 * 4);
}

TEST_CASE("linear texgen is baked into TEXCOORD_0 from the untransformed positions") {
    const std::string out = scratch_dir("converters/readback-texgen") + "/t.glb";
    convert_to(data("textures.gdl"), out);
    GltfFile g(out);
    int checked = 0;
    for (const auto& p : g.primitives()) {
        if (!p["attributes"].contains("TEXCOORD_0")) continue;
        const auto pos = g.floats(p["attributes"]["POSITION"]);
        const auto uv = pairs(g.floats(p["attributes"]["TEXCOORD_0"]));
        for (std::size_t i = 0; i < uv.size(); ++i) {
            if (pos[3 * i + 1] >= 0) continue;
            // texgen linear 0.5 0 0 0  0 0.5 0 0: s = x / 2, t = y / 2.
            CHECK(uv[i][0] == Approx(pos[3 * i] / 2));
            CHECK(uv[i][1] == Approx(1 - pos[3 * i + 1] / 2));
            ++checked;
        }
    }
    CHECK(checked == 4);
}

TEST_CASE("samplers follow the filters and wraps; alpha textures blend; RGB decal is unlit") {
    const std::string out = scratch_dir("converters/readback-samplers") + "/t.gltf";
    convert_to(data("textures.gdl"), out);
    GltfFile g(out);
    auto sampler_of = [&](const std::string& material) {
        const json m = material_named(g, material);
        const auto& tex =
            g.json()["textures"]
                    [std::size_t(m["pbrMetallicRoughness"]["baseColorTexture"]["index"])];
        return g.json()["samplers"][std::size_t(tex["sampler"])];
    };
    CHECK(sampler_of("color_1_1_1+stripes_sgi") ==
          json({{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 10497}, {"wrapT", 10497}}));
    CHECK(sampler_of("color_1_1_1+glass") ==
          json({{"magFilter", 9729}, {"minFilter", 9729}, {"wrapS", 33071}, {"wrapT", 33071}}));
    CHECK(sampler_of("color_1_1_1+gray") ==
          json({{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 33071}, {"wrapT", 10497}}));
    CHECK(material_named(g, "color_1_1_1+glass")["alphaMode"] == "BLEND");
    CHECK_FALSE(material_named(g, "color_1_1_1+stripes").contains("alphaMode"));
    // The same texture under DECAL: the unlit material, a second one.
    int unlit = 0;
    for (const auto& m : g.json()["materials"])
        if (m.contains("extensions") && m["extensions"].contains("KHR_materials_unlit")) ++unlit;
    CHECK(unlit == 1);
    // Images are PNG files beside the .gltf, named after output and texture.
    for (const auto& img : g.json()["images"])
        CHECK(fs::exists(fs::path(out).parent_path() / img["uri"].get<std::string>()));
    CHECK(fs::exists(fs::path(out).parent_path() / "t.bin"));
}

TEST_CASE("embedded PNGs hold the source images with the top row first") {
    const std::string dir = scratch_dir("converters/readback-png");
    convert_to(data("textures.gdl"), dir + "/t.glb");
    GltfFile g(dir + "/t.glb");
    auto decode = [&](const std::string& name) {
        for (const auto& img : g.json()["images"])
            if (img["name"] == name) {
                CHECK(img["mimeType"] == "image/png");
                const auto bytes = g.view_bytes(img["bufferView"]);
                const std::string path = dir + "/" + name + ".png";
                std::ofstream(path, std::ios::binary)
                    .write(reinterpret_cast<const char*>(bytes.data()),
                           std::streamsize(bytes.size()));
                return gdl::osg_image_reader().read(path);
            }
        FAIL("no image " << name);
        return gdl::Image{};
    };
    for (const char* name : {"stripes", "stripes_sgi", "stripes_png", "misnamed"}) {
        const gdl::Image png = decode(name);
        const gdl::Image src = gdl::osg_image_reader().read(data("textures/stripes.rgb"));
        INFO(name);
        CHECK(png.width == src.width);
        CHECK(png.height == src.height);
        CHECK(png.pixels == src.pixels);  // both bottom row first once decoded
    }
    // 3 x 5 is resampled to 4 x 8, as IRIS GL scaled images to powers of two.
    const gdl::Image npot = decode("npot");
    CHECK(npot.width == 4);
    CHECK(npot.height == 8);
    const gdl::Image glass = decode("glass");
    CHECK(glass.components == 4);
    CHECK(int(glass.pixels[3]) == 255);   // left half opaque
    CHECK(int(glass.pixels[15]) == 128);  // right half translucent
}

TEST_CASE("every primitive kind gives the triangles and lines its source defines") {
    const std::string out = scratch_dir("converters/readback-primitives") + "/p.glb";
    convert_to(data("primitives.gdl"), out);
    GltfFile g(out);
    // hexagon 4 + concave L 4 + tmesh 3 + qstrip 4 + coloured triangle 1.
    CHECK(g.triangle_count() == 16);
    double l_area = 0;
    int segments = 0;
    bool coloured = false;
    for (const auto& p : g.primitives()) {
        const auto pos = g.floats(p["attributes"]["POSITION"]);
        const auto idx = g.indices(p["indices"]);
        if (p["mode"] == 1) {
            segments += int(idx.size() / 2);
            CHECK_FALSE(p["attributes"].contains("NORMAL"));
            continue;
        }
        if (p["attributes"].contains("COLOR_0")) {
            coloured = true;
            const auto& m = g.json()["materials"][std::size_t(p["material"])];
            CHECK(m["pbrMetallicRoughness"]["baseColorFactor"] == json({1.0, 1.0, 1.0, 1.0}));
            CHECK(g.floats(p["attributes"]["COLOR_0"]).size() == 3 * 4);
        }
        for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
            const float* a = &pos[3 * idx[t]];
            const float* b = &pos[3 * idx[t + 1]];
            const float* c = &pos[3 * idx[t + 2]];
            // Signed area in the XY plane: counter-clockwise triangles are positive.
            const double area =
                0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
            if (a[0] >= 4 && a[0] <= 7 && a[1] <= 2) {
                l_area += area;
                CHECK(area > 0);
            }
        }
    }
    CHECK(l_area == Approx(4.0));
    CHECK(segments == 2 + 4);  // line of 3 vertices, closed line of 4
    CHECK(coloured);
}

TEST_CASE("flat facets leave NORMAL out; their triangles face as the source's normals") {
    const std::string dir = scratch_dir("converters/readback-normals");
    convert_to(data("normals.gdl"), dir + "/n.glb");
    convert_to(data("normals.gdl"), dir + "/n.obj");
    GltfFile g(dir + "/n.glb");
    struct Case {
        bool normal_kept;
        Eigen::Vector3d facing;  // the source's unit facet normal; zero: one per triangle
    };
    // By base colour, as normals.gdl numbers its cases.
    const std::map<std::array<double, 3>, Case> cases{
        {{1, 0, 0}, {false, Eigen::Vector3d(-0.5, -0.25, 1).normalized()}},
        {{0, 1, 0}, {false, Eigen::Vector3d(-1, 0, 1).normalized()}},
        {{0, 0, 1}, {true, Eigen::Vector3d::Zero()}},
        {{1, 1, 0}, {true, Eigen::Vector3d::Zero()}},
        {{1, 0, 1}, {true, Eigen::Vector3d::Zero()}},  // not planar
        {{0, 1, 1}, {true, Eigen::Vector3d::Zero()}},  // qstrip
        {{0.5, 0.5, 0.5}, {false, Eigen::Vector3d::Zero()}},
        {{0.25, 0.25, 0.25}, {true, Eigen::Vector3d::Zero()}},  // flat and given, one material
    };
    std::size_t seen = 0;
    for (const auto& p : g.primitives()) {
        const json& c = g.json()["materials"][std::size_t(p["material"])]["pbrMetallicRoughness"]
                                ["baseColorFactor"];
        const std::array<double, 3> rgb{double(c[0]), double(c[1]), double(c[2])};
        INFO("case of colour " << rgb[0] << " " << rgb[1] << " " << rgb[2]);
        REQUIRE(cases.count(rgb) == 1);
        ++seen;
        const Case& want = cases.at(rgb);
        CHECK(p["attributes"].contains("NORMAL") == want.normal_kept);
        if (want.normal_kept) continue;
        // What a glTF reader computes: each triangle's own normal, from its
        // counter-clockwise winding.
        const auto pos = g.floats(p["attributes"]["POSITION"]);
        const auto idx = g.indices(p["indices"]);
        REQUIRE_FALSE(idx.empty());
        for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
            auto at = [&](std::size_t k) {
                return Eigen::Vector3d(pos[3 * idx[k]], pos[3 * idx[k] + 1], pos[3 * idx[k] + 2]);
            };
            const Eigen::Vector3d n = (at(t + 1) - at(t)).cross(at(t + 2) - at(t)).normalized();
            if (want.facing.isZero())
                CHECK(n.z() > 0);  // the tmesh keeps its first winding
            else
                CHECK((n - want.facing).norm() < 1e-6);
        }
    }
    CHECK(seen == cases.size());
    // OBJ has no such rule: every vertex keeps its normal there.
    std::ifstream obj(dir + "/n.obj");
    std::size_t v = 0, vn = 0;
    for (std::string line; std::getline(obj, line);) {
        v += line.rfind("v ", 0) == 0;
        vn += line.rfind("vn ", 0) == 0;
    }
    CHECK(v > 0);
    CHECK(vn == v);
}

TEST_CASE("state runs merge by material by default and stay apart with keep_order") {
    const std::string dir = scratch_dir("converters/readback-runs");
    convert_to(data("state_runs.gdl"), dir + "/merged.glb");
    convert_to(data("state_runs.gdl"), dir + "/faithful.glb", {}, true);
    CHECK(GltfFile(dir + "/merged.glb").primitives().size() == 2);
    CHECK(GltfFile(dir + "/faithful.glb").primitives().size() == 4);
    CHECK(GltfFile(dir + "/faithful.glb").json()["materials"].size() == 2);
}

TEST_CASE("decal layers are lifted over their base, each above the one before") {
    const std::string out = scratch_dir("converters/readback-decals") + "/d.glb";
    convert_to(data("decals.gdl"), out);
    GltfFile g(out);
    std::map<std::string, std::set<float>> z_of;  // by material
    for (const auto& p : g.primitives()) {
        const std::string name = g.json()["materials"][std::size_t(p["material"])]["name"];
        const auto pos = g.floats(p["attributes"]["POSITION"]);
        for (std::size_t i = 2; i < pos.size(); i += 3) z_of[name].insert(pos[i]);
    }
    REQUIRE(z_of.size() == 3);
    const std::set<float> base = z_of["color_1_1_1"], red = z_of["color_1_0_0"],
                          blue = z_of["color_0_0_1"];
    REQUIRE(base.size() == 1);
    REQUIRE(red.size() == 1);  // every vertex of a layer, the first one too
    REQUIRE(blue.size() == 1);
    CHECK(*base.begin() == 0.f);
    CHECK(*red.begin() > 0.f);
    CHECK(*blue.begin() > *red.begin());
    CHECK(*blue.begin() < 0.01f);  // far below what the eye sees on a 4-unit base
}

TEST_CASE("files and units become named nodes with bounds, origin and lights") {
    const std::string out = scratch_dir("converters/readback-structure") + "/s.gltf";
    convert_to(data("structure.gdl"), out, {}, false, 0.5);
    GltfFile g(out);
    const auto& nodes = g.json()["nodes"];
    const auto& root = nodes[std::size_t(g.json()["scenes"][0]["nodes"][0])];
    CHECK(root["name"] == "structure");
    CHECK(root["extras"]["gdl"]["bounds"]["min"] == json({-1.0, -0.75, -0.5}));  // scaled by 0.5
    CHECK(root["extras"]["gdl"]["origin"] == json({0.0, -0.5, 0.0}));
    int wheels = 0, light_nodes = 0;
    for (const auto& c : root["children"]) {
        const auto& child = nodes[std::size_t(c)];
        if (child["name"] == "wheel") ++wheels;
        if (child.contains("extensions")) ++light_nodes;
    }
    CHECK(wheels == 2);
    CHECK(light_nodes == 3);
    const auto& lights = g.json()["extensions"]["KHR_lights_punctual"]["lights"];
    REQUIRE(lights.size() == 3);
    CHECK(lights[0]["type"] == "directional");
    CHECK(lights[1]["type"] == "point");
    CHECK(lights[2]["type"] == "spot");
    CHECK(lights[2]["spot"]["outerConeAngle"].get<double>() == Approx(30 * M_PI / 180));
    // Wheels: positions baked and scaled; the second is turned 90 degrees.
    CHECK(g.triangle_count() == 6);
}

TEST_CASE("assimp reads the glb and the obj back with the same triangles and bounds") {
    const std::string dir = scratch_dir("converters/readback-assimp");
    convert_to(data("primitives.gdl"), dir + "/p.glb");
    convert_to(data("primitives.gdl"), dir + "/p.obj");
    for (const char* file : {"p.glb", "p.obj"}) {
        Assimp::Importer importer;
        const aiScene* s = importer.ReadFile(dir + "/" + file, aiProcess_SortByPType);
        INFO(file << ": " << importer.GetErrorString());
        REQUIRE(s);
        std::size_t triangles = 0;
        aiVector3D lo(1e30f, 1e30f, 1e30f), hi(-1e30f, -1e30f, -1e30f);
        for (unsigned m = 0; m < s->mNumMeshes; ++m) {
            const aiMesh* mesh = s->mMeshes[m];
            if (mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) triangles += mesh->mNumFaces;
            for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
                lo.x = std::min(lo.x, mesh->mVertices[v].x);
                lo.y = std::min(lo.y, mesh->mVertices[v].y);
                hi.x = std::max(hi.x, mesh->mVertices[v].x);
                hi.y = std::max(hi.y, mesh->mVertices[v].y);
            }
        }
        CHECK(triangles == 16);
        CHECK(lo.x == -1.f);
        CHECK(lo.y == 0.f);
        CHECK(hi.x == 7.f);
        CHECK(hi.y == 11.f);
    }
}

TEST_CASE("OBJ materials carry Kd, Ks, Ns, d and map_Kd with the PNG beside the file") {
    const std::string dir = scratch_dir("converters/readback-obj");
    convert_to(data("materials.gdl"), dir + "/m.obj");
    convert_to(data("textures.gdl"), dir + "/t.obj");
    Assimp::Importer importer;
    const aiScene* s = importer.ReadFile(dir + "/m.obj", 0);
    REQUIRE(s);
    bool brass = false;
    for (unsigned i = 0; i < s->mNumMaterials; ++i) {
        aiString name;
        s->mMaterials[i]->Get(AI_MATKEY_NAME, name);
        if (std::string(name.C_Str()).find("brass") == std::string::npos) continue;
        brass = true;
        aiColor3D kd, ks;
        float ns = 0;
        s->mMaterials[i]->Get(AI_MATKEY_COLOR_DIFFUSE, kd);
        s->mMaterials[i]->Get(AI_MATKEY_COLOR_SPECULAR, ks);
        s->mMaterials[i]->Get(AI_MATKEY_SHININESS, ns);
        CHECK(kd.r == Approx(0.78f));
        CHECK(ks.g == Approx(0.94f));
        CHECK(ns == Approx(27.9f));
    }
    CHECK(brass);
    std::ifstream mtl(dir + "/t.mtl");
    const std::string text((std::istreambuf_iterator<char>(mtl)), std::istreambuf_iterator<char>());
    CHECK(text.find("map_Kd t_stripes.png") != std::string::npos);
    CHECK(fs::exists(dir + "/t_stripes.png"));
    std::ifstream glass_d(dir + "/m.mtl");
    const std::string m((std::istreambuf_iterator<char>(glass_d)),
                        std::istreambuf_iterator<char>());
    CHECK(m.find("d 0.25") != std::string::npos);
}

TEST_CASE("assimp formats (fbx, dae, stl, ply, 3mf, x3d) are written and read back") {
    const std::string dir = scratch_dir("converters/readback-formats");
    for (const char* ext : {"fbx", "dae", "stl", "ply", "3mf", "x3d"}) {
        const std::string out = dir + "/p." + ext;
        INFO(ext);
        REQUIRE_NOTHROW(convert_to(data("materials.gdl"), out));
        CHECK(fs::file_size(out) > 0);
        if (std::string(ext) == "x3d") continue;  // assimp exports X3D but cannot read it back here
        if (std::string(ext) == "fbx") {
            // Binary FBX 7.5, which Blender and Autodesk tools read; assimp
            // 5.2.5's own importer fails on what its exporter writes (it does
            // the same to `assimp export x.obj x.fbx`), so check the header.
            std::ifstream in(out, std::ios::binary);
            char magic[18] = {};
            in.read(magic, 18);
            CHECK(std::string(magic, 18) == "Kaydara FBX Binary");
            continue;
        }
        Assimp::Importer importer;
        const aiScene* s = importer.ReadFile(out, aiProcess_Triangulate);
        INFO(importer.GetErrorString());
        REQUIRE(s);
        std::size_t triangles = 0;
        for (unsigned m = 0; m < s->mNumMeshes; ++m) triangles += s->mMeshes[m]->mNumFaces;
        CHECK(triangles == 9);
    }
}
