// The model files themselves: they load cleanly, and what they model holds.
#include "model_support.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace models_test;

namespace {

std::uint64_t triangles(const gdl::Scene& s) {
    std::uint64_t t = 0;
    for (const gdl::Node& n : s.nodes)
        for (const gdl::Primitive& p : n.primitives) t += p.triangle_count();
    return t;
}

struct Loaded {
    gdl::Scene scene;
    std::uint32_t root = 0;
    std::size_t warnings = 0;
};

Loaded load(const std::string& path) {
    gdl::Session s(load_options());
    s.load(kMaterials);
    s.load(kTextures);
    Loaded l;
    l.root = s.load(path);
    l.warnings = s.diagnostics().warning_count();
    for (const auto& d : s.diagnostics().all()) UNSCOPED_INFO(gdl::format(d));
    l.scene = s.scene();
    return l;
}

}  // namespace

TEST_CASE("every model parses without warnings after the two libraries") {
    auto files = all_model_files();
    REQUIRE(files.size() >= 27);
    for (const std::string& f : files) {
        if (is_library(f)) continue;
        INFO(f);
        Loaded l = load(f);
        CHECK(l.warnings == 0);
        CHECK(triangles(l.scene) > 0);
    }
}

TEST_CASE("the libraries load alone without warnings and define what the models name") {
    gdl::Session s(load_options());
    s.load(kMaterials);
    s.load(kTextures);
    CHECK(s.diagnostics().warning_count() == 0);
    CHECK(s.scene().materials.size() >= 13);
    std::map<std::string, const gdl::Texture*> tex;
    for (const auto& t : s.scene().textures) tex[t.name] = &t;
    REQUIRE(tex.count("sand") == 1);
    REQUIRE(tex.count("water") == 1);
    // Decoded from the committed SGI images: small, RGB, power-of-two sides.
    CHECK(tex["sand"]->width == 128);
    CHECK(tex["sand"]->height == 128);
    CHECK(tex["sand"]->components == 3);
    CHECK(tex["water"]->width == 64);
}

TEST_CASE("high and medium levels of detail differ visibly in triangle count") {
    for (const char* part : {"torso", "shoulder_link", "upper_leg", "lower_leg"}) {
        INFO(part);
        std::string base = std::string("models/aquarobot/") + part;
        std::uint64_t h = triangles(load(base + "_lodh.gdl").scene);
        std::uint64_t m = triangles(load(base + "_lodm.gdl").scene);
        CHECK(h >= 2 * m);
    }
}

TEST_CASE("the foot pad's sole, one tmesh fan with swaps, covers the 22.5 cm disc facing down") {
    Loaded l = load("models/aquarobot/foot_pad.gdl");
    const gdl::Node& n = l.scene.nodes[l.root];
    const gdl::Primitive* sole = nullptr;
    for (const gdl::Primitive& p : n.primitives) {
        if (p.kind != gdl::PrimitiveKind::TMesh) continue;
        bool at_sole = true;
        for (std::uint32_t i = 0; i < p.index_count; ++i)
            at_sole =
                at_sole && std::abs(n.positions[n.indices[p.first_index + i]].z() - 3.0f) < 1e-4f;
        if (at_sole) sole = &p;
    }
    REQUIRE(sole != nullptr);
    CHECK(sole->triangle_count() == 48);
    const double polygon48 = 0.5 * 48 * 22.5 * 22.5 * std::sin(2 * M_PI / 48);
    CHECK(primitive_area(n, *sole) == Approx(polygon48).epsilon(1e-4));
    // Every triangle keeps the first one's winding: all face +Z (the
    // robotics frame's down), which a wrong swap would break.
    gdl::for_each_triangle_index(n, *sole, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        gdl::Vec3f nrm = (n.positions[b] - n.positions[a]).cross(n.positions[c] - n.positions[a]);
        if (nrm.norm() > 0) CHECK(nrm.z() > 0);
    });
}

TEST_CASE(
    "the test floor stays within the foot's 0-20 cm reach and has rocks on both sides of 20 cm") {
    Loaded l = load("models/terrain/test_floor.gdl");
    int small = 0, large = 0;
    float top = -1e9f;
    for (std::size_t i = 0; i < l.scene.nodes.size(); ++i) {
        const gdl::Node& n = l.scene.nodes[i];
        gdl::Box b;
        for (const gdl::Vec3f& p : n.positions) {
            b.extend(p.cast<double>());
            top = std::max(top, p.y());
        }
        if (n.name != "rock" || b.empty()) continue;
        double dx = b.max.x() - b.min.x(), dz = b.max.z() - b.min.z();
        if (std::max(dx, dz) < 20) ++small;
        if (std::min(dx, dz) > 20) ++large;
    }
    CHECK(top <= 20.0f);
    CHECK(top >= 15.0f);
    CHECK(small >= 10);
    CHECK(large >= 5);
}

TEST_CASE("water is the pond_water node, and only it uses the material water") {
    Loaded l = load("models/terrain/world.gdl");
    int water_node = find_node(l.scene, "pond_water");
    REQUIRE(water_node >= 0);
    for (std::size_t i = 0; i < l.scene.nodes.size(); ++i) {
        for (const gdl::Primitive& p : l.scene.nodes[i].primitives) {
            int m = l.scene.states[p.state].material;
            bool water = m >= 0 && l.scene.materials[std::size_t(m)].name == "water";
            INFO(l.scene.nodes[i].name);
            CHECK(water == (int(i) == water_node));
        }
    }
    // The surface lies below the floor level and above the pond's bottom.
    for (const gdl::Vec3f& p : l.scene.nodes[std::size_t(water_node)].positions)
        CHECK(p.y() == Approx(-3.0f));
    CHECK(l.scene.bounding_box().min.y() >= -15.0);
}
