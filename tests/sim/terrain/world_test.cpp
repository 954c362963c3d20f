// World loading and the Embree segment queries.
#include "gdl/convert.hpp"
#include "gdl/diagnostics.hpp"
#include "gdl/sim/world.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

using namespace gdl::sim;

namespace {

const std::string kData = "tests/sim/data/";

WorldFiles terrain_file(const std::string& path) {
    WorldFiles f;
    f.terrain = {path};
    return f;
}

std::string scratch_dir() {
    const std::string dir = std::string(GDL_BINARY_DIR) + "/tests/sim/terrain_scratch";
    std::filesystem::create_directories(dir);
    return dir;
}

// The bundled world converted by the gdl2gltf library, as a user would.
std::string converted_world(const std::string& extension) {
    const std::string out = scratch_dir() + "/world." + extension;
    gdl::Settings s;
    const WorldFiles b = World::bundled();
    s.inputs = b.terrain;
    s.libraries = b.libraries;
    s.output = out;
    s.quiet = true;
    REQUIRE(gdl::convert(s) == gdl::ExitCode::Ok);
    return out;
}

}  // namespace

TEST_CASE("the bundled world has the floor's terrain and the pond's water", "[sim][world]") {
    const World world = World::load(World::bundled());
    REQUIRE(world.triangle_count(kTerrainMask) > 1000);
    REQUIRE(world.triangle_count(kWaterMask) > 10);
    // Water only where pond_water is: inside the pond, not on the floor at the origin.
    const gdl::Box b = world.bounds();
    REQUIRE(b.max.x() - b.min.x() > 1000);
    REQUIRE(world.ground_below(0, 0).has_value());
    REQUIRE_FALSE(world.ground_below(0, 0, kWaterMask).has_value());
    REQUIRE(world.ground_below(740, 700, kWaterMask).has_value());
    // Beyond the floor's edge there is no ground: the world ends.
    REQUIRE_FALSE(world.ground_below(b.max.x() + 50, 0).has_value());
}

TEST_CASE("a terrain segment passes the water surface to the pond's bottom", "[sim][world]") {
    const World world = World::load(World::bundled());
    const auto water = world.ground_below(740, 700, kWaterMask);
    const auto bottom = world.ground_below(740, 700, kTerrainMask);
    REQUIRE(water);
    REQUIRE(bottom);
    CHECK(water->mask == kWaterMask);
    CHECK(bottom->mask == kTerrainMask);
    CHECK(bottom->point.y() < water->point.y() - 1.0);
    // Both masks at once: the first surface met from above is the water.
    const auto first = world.ground_below(740, 700, kTerrainMask | kWaterMask);
    REQUIRE(first);
    CHECK(first->mask == kWaterMask);
}

TEST_CASE("a segment's hit is its fraction, point and upward normal on a known plane",
          "[sim][world]") {
    const World world = World::load(terrain_file(kData + "slope_20.gdl"));
    const Segment down{{30, 100, -40}, {30, -100, -40}};
    const SegmentHit h = world.query().intersect(down, kTerrainMask);
    REQUIRE(h.hit);
    const double expect_y = 30 * std::tan(20 * 3.14159265358979 / 180);
    CHECK(h.point.y() == Approx(expect_y).margin(1e-4));
    CHECK(h.t == Approx((100 - expect_y) / 200).margin(1e-6));
    CHECK(h.normal.y() == Approx(std::cos(20 * 3.14159265358979 / 180)).margin(1e-6));
    CHECK(h.normal.x() < 0);
    // Wrong mask: nothing; too short: nothing.
    CHECK_FALSE(world.query().intersect(down, kWaterMask).hit);
    CHECK_FALSE(world.query().intersect(Segment{{30, 100, -40}, {30, 50, -40}}, kTerrainMask).hit);
}

TEST_CASE("a world converted by gdl2gltf gives the same triangles and the same hits",
          "[sim][world]") {
    const World source = World::load(World::bundled());
    // glTF keeps the floats exactly; OBJ writes decimals, so its hits agree
    // to the decimals' precision only.
    for (const std::string ext : {"glb", "gltf", "obj"}) {
        INFO(ext);
        const bool exact = ext != "obj";
        const World converted = World::load(terrain_file(converted_world(ext)));
        REQUIRE(converted.surfaces().size() == source.surfaces().size());
        for (std::size_t i = 0; i < source.surfaces().size(); ++i) {
            const Surface& a = source.surfaces()[i];
            const Surface& b = converted.surfaces()[i];
            CHECK(a.mask == b.mask);
            CHECK(a.triangles.size() == b.triangles.size());
            if (exact) {
                CHECK(a.triangles == b.triangles);
                CHECK(a.vertices == b.vertices);
            }
        }
        // A grid of foot-like segments over the whole world, both masks.
        const gdl::Box box = source.bounds();
        std::size_t hits = 0, same = 0;
        for (double x = box.min.x() - 10; x <= box.max.x() + 10; x += 7.3) {
            for (double z = box.min.z() - 10; z <= box.max.z() + 10; z += 7.3) {
                for (std::uint32_t mask : {kTerrainMask, kWaterMask}) {
                    const Segment s{{x, box.max.y() + 5, z}, {x, box.min.y() - 5, z}};
                    const SegmentHit p = source.query().intersect(s, mask);
                    const SegmentHit q = converted.query().intersect(s, mask);
                    hits += p.hit;
                    same += exact ? p.hit == q.hit && p.t == q.t && p.point == q.point &&
                                        p.normal == q.normal && p.mask == q.mask
                                  : p.hit == q.hit && (p.point - q.point).norm() < 1e-3 &&
                                        p.mask == q.mask;
                }
            }
        }
        CHECK(hits > 10000);
        CHECK(same == std::size_t(std::ceil((box.max.x() - box.min.x() + 20) / 7.3)) *
                          std::size_t(std::ceil((box.max.z() - box.min.z() + 20) / 7.3)) * 2);
    }
}

TEST_CASE("the ground below a height: under the overhang the floor, above it the slab's top",
          "[sim][world]") {
    // tests/sim/data/overhang.gdl: a slab from 150 to 170 cm up over x = 400..700.
    const World world = World::load(terrain_file(kData + "overhang.gdl"));
    CHECK(world.ground_below(500, 0)->point.y() == Approx(170));
    CHECK(world.ground_below(500, 0, kTerrainMask, 200)->point.y() == Approx(170));
    CHECK(world.ground_below(500, 0, kTerrainMask, 102)->point.y() == Approx(0).margin(1e-9));
    CHECK(world.ground_below(100, 0, kTerrainMask, 102)->point.y() == Approx(0).margin(1e-9));
    // Below the floor there is no ground.
    CHECK_FALSE(world.ground_below(500, 0, kTerrainMask, -5).has_value());
}

TEST_CASE("every triangle of a --water file is water", "[sim][world]") {
    WorldFiles f;
    f.terrain = {kData + "flat.gdl"};
    f.water = {kData + "step.gdl"};
    const World world = World::load(f);
    CHECK(world.triangle_count(kWaterMask) == 6);
    const auto w = world.ground_below(100, 0, kWaterMask);
    REQUIRE(w);
    CHECK(w->point.y() == Approx(10));
    CHECK(world.ground_below(100, 0, kTerrainMask)->point.y() == Approx(0).margin(1e-9));
}

TEST_CASE("the same segments give the same hits on every load", "[sim][world]") {
    const World a = World::load(World::bundled());
    const World b = World::load(World::bundled());
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-600, 1200);
    for (int i = 0; i < 2000; ++i) {
        const double x = u(rng), z = u(rng);
        const Segment s{{x, 60, z}, {x, 40 - 60, z}};
        const SegmentHit p = a.query().intersect(s, kTerrainMask);
        const SegmentHit q = b.query().intersect(s, kTerrainMask);
        REQUIRE(p.hit == q.hit);
        REQUIRE(p.t == q.t);
        REQUIRE(p.surface == q.surface);
    }
}

TEST_CASE("a bad NPSGDL2 world file is reported at its file, line and column", "[sim][world]") {
    try {
        World::load(terrain_file(kData + "bad_world.gdl"));
        FAIL("no error");
    } catch (const gdl::ParseError& e) {
        CHECK(e.file() == kData + "bad_world.gdl");
        CHECK(e.line() == 4);
        CHECK(e.column() == 8);
        CHECK_THAT(e.what(), Catch::Contains("bad_world.gdl:4:8: error"));
    }
}

TEST_CASE("a broken or missing asset, or an empty world, is an error naming the file",
          "[sim][world]") {
    CHECK_THROWS_WITH(World::load(terrain_file(kData + "broken.glb")),
                      Catch::Contains("broken.glb: error: cannot read the world file"));
    CHECK_THROWS_WITH(World::load(terrain_file(kData + "no_such_world.obj")),
                      Catch::Contains("no_such_world.obj: error: cannot open"));
    CHECK_THROWS_AS(World::load(terrain_file(kData + "no_such_world.gdl")), gdl::ParseError);
    CHECK_THROWS_WITH(World::load(terrain_file(kData + "empty_world.gdl")),
                      Catch::Contains("empty_world.gdl: error: the world has no triangles"));
    CHECK_THROWS_WITH(World::load(WorldFiles{}), Catch::Contains("no terrain or water files"));
}

TEST_CASE(
    "a glTF world is read in its unit: gdl2gltf's kept numbers as written, metres as "
    "metres",
    "[sim][world][unit]") {
    // tests/sim/data declares no unit (no gdl-unit file above it): the .glb
    // keeps the numbers and says its unit is unknown, so they read back as
    // written; stated as metres (--unit m), the same numbers are metres,
    // and the world, in centimetres, is a hundred times larger.
    const World source = World::load(terrain_file(kData + "slope_20.gdl"));
    auto convert = [](const std::string& unit, const std::string& name) {
        gdl::Settings s;
        s.inputs = {kData + "slope_20.gdl"};
        s.output = scratch_dir() + "/" + name;
        s.unit = unit;
        s.quiet = true;
        REQUIRE(gdl::convert(s) == gdl::ExitCode::Ok);
        return s.output;
    };
    const World kept = World::load(terrain_file(convert("", "slope_kept.glb")));
    const World metres = World::load(terrain_file(convert("m", "slope_m.glb")));
    const World cm = World::load(terrain_file(convert("cm", "slope_cm.glb")));
    REQUIRE(kept.surfaces().size() == source.surfaces().size());
    CHECK(kept.surfaces()[0].vertices == source.surfaces()[0].vertices);
    CHECK(cm.surfaces()[0].vertices == source.surfaces()[0].vertices);  // exactly, not * 100 / 100
    const gdl::Box a = source.bounds(), b = metres.bounds();
    CHECK(b.max.x() - b.min.x() == Approx(100 * (a.max.x() - a.min.x())));
    CHECK(b.max.y() - b.min.y() == Approx(100 * (a.max.y() - a.min.y())));
}

TEST_CASE(
    "measured terrain in metres as OBJ, STL, PLY or OFF (WorldFiles::unit m) is the world of its "
    "NPSGDL2 in centimetres",
    "[sim][world][unit]") {
    // One 12 x 9 grid of rolling ground, 30 cm cells, written in centimetres
    // as NPSGDL2 and in metres as the four unit-less mesh formats.
    const std::string dir = scratch_dir();
    const int nx = 12, nz = 9;
    std::vector<gdl::Vec3d> v;
    for (int i = 0; i <= nx; ++i)
        for (int k = 0; k <= nz; ++k)
            v.emplace_back(-180 + 30 * i, 7 * std::sin(0.8 * i) + 5 * std::cos(1.1 * k),
                           -135 + 30 * k);
    std::vector<std::array<int, 3>> tris;
    for (int i = 0; i < nx; ++i)
        for (int k = 0; k < nz; ++k) {
            const int a = i * (nz + 1) + k, b = a + 1, c = a + nz + 1, d = c + 1;
            tris.push_back({a, b, d});
            tris.push_back({a, d, c});
        }
    auto write = [&](const std::string& name, auto body) {
        std::ofstream out(dir + "/" + name, std::ios::binary);
        out.precision(17);
        body(out);
        return dir + "/" + name;
    };
    const std::string gdl = write("grid_cm.gdl", [&](std::ostream& o) {
        for (const auto& t : tris) {
            o << "polygon 3\n";
            for (int c : t) o << ' ' << v[c].x() << ' ' << v[c].y() << ' ' << v[c].z() << '\n';
        }
    });
    bool z_up = false;  // written as GIS tools write: x east, y north, z up
    auto metres = [&](std::ostream& o, int c) {
        if (z_up)
            o << v[c].x() / 100 << ' ' << -v[c].z() / 100 << ' ' << v[c].y() / 100;
        else
            o << v[c].x() / 100 << ' ' << v[c].y() / 100 << ' ' << v[c].z() / 100;
    };
    auto write_meshes = [&](const std::string& tag) -> std::vector<std::string> {
        return {
            write("grid_m" + tag + ".obj",
                  [&](std::ostream& o) {
                      for (std::size_t c = 0; c < v.size(); ++c)
                          o << "v ", metres(o, int(c)), o << '\n';
                      for (const auto& t : tris)
                          o << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
                  }),
            write("grid_m" + tag + ".stl",
                  [&](std::ostream& o) {
                      o << "solid grid\n";  // facet normals left 0 0 0, as many writers do
                      for (const auto& t : tris) {
                          o << "facet normal 0 0 0\nouter loop\n";
                          for (int c : t) o << "vertex ", metres(o, c), o << '\n';
                          o << "endloop\nendfacet\n";
                      }
                      o << "endsolid grid\n";
                  }),
            write(
                "grid_m" + tag + ".ply",
                [&](std::ostream& o) {
                    o << "ply\nformat ascii 1.0\nelement vertex " << v.size()
                      << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
                      << tris.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
                    for (std::size_t c = 0; c < v.size(); ++c) metres(o, int(c)), o << '\n';
                    for (const auto& t : tris)
                        o << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
                }),
            write("grid_m" + tag + ".off", [&](std::ostream& o) {
                o << "OFF\n" << v.size() << ' ' << tris.size() << " 0\n";
                for (std::size_t c = 0; c < v.size(); ++c) metres(o, int(c)), o << '\n';
                for (const auto& t : tris) o << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
            })};
    };
    const std::vector<std::string> meshes = write_meshes("");
    z_up = true;
    const std::vector<std::string> turned = write_meshes("_zup");
    const World source = World::load(terrain_file(gdl));
    for (const std::string& mesh : meshes) {
        INFO(mesh);
        WorldFiles f = terrain_file(mesh);
        f.unit = "m";
        const World w = World::load(f);
        REQUIRE(w.triangle_count() == source.triangle_count());
        const gdl::Box a = source.bounds(), b = w.bounds();
        CHECK((a.min - b.min).norm() < 1e-4);  // STL's floats: 1e-7 of a metre
        CHECK((a.max - b.max).norm() < 1e-4);
        for (double x = -170; x < 180; x += 23.7)
            for (double z = -125; z < 135; z += 19.3) {
                auto g0 = source.ground_below(x, z), g1 = w.ground_below(x, z);
                REQUIRE(g0);
                REQUIRE(g1);
                CHECK(std::abs(g0->point.y() - g1->point.y()) < 1e-4);
            }
        // Read in the default unit the same numbers make a world a hundredth
        // the size: the unit is the only difference.
        const gdl::Box as_cm = World::load(terrain_file(mesh)).bounds();
        CHECK(as_cm.max.x() - as_cm.min.x() == Approx((b.max.x() - b.min.x()) / 100));
    }
    // Written Z-up and read with up = "z" (--world-up z): the Y-up file's
    // triangles exactly, every face's winding kept.
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        INFO(turned[i]);
        WorldFiles y = terrain_file(meshes[i]), z = terrain_file(turned[i]);
        y.unit = z.unit = "m";
        z.up = "z";
        const World a = World::load(y), b = World::load(z);
        REQUIRE(b.surfaces().size() == a.surfaces().size());
        for (std::size_t k = 0; k < a.surfaces().size(); ++k) {
            CHECK(b.surfaces()[k].vertices == a.surfaces()[k].vertices);
            CHECK(b.surfaces()[k].triangles == a.surfaces()[k].triangles);
        }
        CHECK(world_file_z_up(turned[i], "z"));
    }
    // NPSGDL2 and glTF are Y-up by their specs: up = "z" leaves them as they are.
    WorldFiles gdl_z = terrain_file(gdl);
    gdl_z.up = "z";
    CHECK(World::load(gdl_z).surfaces()[0].vertices == source.surfaces()[0].vertices);
    CHECK_FALSE(world_file_z_up(gdl, "z"));
    CHECK_FALSE(world_file_z_up(dir + "/world.glb", "z"));
    gdl_z.up = "x";
    CHECK_THROWS_WITH(World::load(gdl_z), Catch::Contains("unknown up axis 'x' (known: y, z)"));
    CHECK(world_unit_cm("cm") == 1);
    CHECK(world_unit_cm("m") == 100);
    CHECK(world_unit_cm("in") == Approx(2.54));
    CHECK(world_unit_cm("ft") == Approx(30.48));
    WorldFiles bad = terrain_file(gdl);
    bad.unit = "furlong";
    CHECK_THROWS_WITH(World::load(bad),
                      Catch::Contains("unknown length unit 'furlong' (known: m, cm, mm"));
    // A mesh format whose units are its reader's is refused by name, not
    // read as NPSGDL2 ("unknown command").
    std::filesystem::copy_file(meshes[0], dir + "/grid_m.dae",
                               std::filesystem::copy_options::overwrite_existing);
    CHECK_THROWS_WITH(
        World::load(terrain_file(dir + "/grid_m.dae")),
        Catch::Contains("grid_m.dae: error: not a world file format: a world file "
                        "is NPSGDL2 (.gdl), glTF (.glb, .gltf), OBJ, STL, PLY or OFF"));
}
