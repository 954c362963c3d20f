// Terrain segment queries, side by side in one run (bench/README.md,
// coord BENCH_JSON convention): gdl::sim's TerrainQuery (Embree 3) against
// OpenSceneGraph's LineSegmentIntersector over a KdTree and against raw
// rtcIntersect1 on the very same Embree scene, on generated terrains from
// 20 thousand to 8 million triangles, read as NPSGDL2 through
// gdl::sim::World: the time per query against the triangle count, which
// bench/run fits and plots. The segments are a foot's: the thesis'
// 30-segment pattern around random, seeded pad centres, 20 cm down from 8 cm
// above the ground. Beside the queries, each size's cost to load the world
// and to build each acceleration structure (Embree's BVH, OSG's KdTree).
#include "gdl/sim/embree_terrain.hpp"
#include "gdl/sim/world.hpp"
#include "bench_clock.hpp"
#include "terrain_writer.hpp"

#include <CLI/CLI.hpp>
#include <embree3/rtcore.h>
#include <nlohmann/json.hpp>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/KdTree>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <random>

namespace fs = std::filesystem;
using gdl::sim::Segment;
using gdl::sim::SegmentHit;
using gdl::sim::Vec3d;

namespace {

using gdl::bench::cpu_now;
using gdl::bench::median;
using gdl::bench::peak_rss_mb;

struct Timing {
    std::vector<double> wall, cpu;
};

// Wall and CPU seconds of one call (a load, a build).
struct Cost {
    double wall = 0, cpu = 0;
};
template <class Work>
Cost measure_once(Work&& work) {
    const double w0 = gdl::bench::wall_now(), c0 = cpu_now();
    work();
    return {gdl::bench::wall_now() - w0, cpu_now() - c0};
}

// The thesis' pattern (placement_1994.cpp) around each of `feet` pad centres.
std::vector<Segment> foot_segments(const gdl::sim::World& world, std::size_t feet,
                                   std::uint64_t seed) {
    const gdl::Box b = world.bounds();
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(b.min.x() + 30, b.max.x() - 30),
        uz(b.min.z() + 30, b.max.z() - 30), turn(0, 360);
    std::vector<Segment> out;
    out.reserve(feet * 30);
    const double kDeg = 3.14159265358979323846 / 180;
    while (out.size() < feet * 30) {
        const double x = ux(rng), z = uz(rng), heading = turn(rng);
        const auto ground = world.ground_below(x, z);
        if (!ground) continue;
        const double top = ground->point.y() + 8.0;  // 5 cm above a ball joint 3 cm up
        for (int s = 0; s < 3; ++s) {
            for (int k = 0; k < 10; ++k) {
                const double step = 120.0 / 9;
                const double a =
                    (heading + (k == 0 ? 120.0 * s + 60 : step * (k - 1) + step / 2 + 120.0 * s)) *
                    kDeg;
                const double r = k == 0 ? 3.0 : 22.5;
                const Vec3d from(x + r * std::cos(a), top, z - r * std::sin(a));
                out.push_back(Segment{from, from - Vec3d(0, 20, 0)});
            }
        }
    }
    return out;
}

// The same triangles (the same floats, relative to the same origin) as an
// OSG scene: one Geometry per surface, node mask = the surface's mask,
// KdTrees built by osg::KdTreeBuilder (timed into `kdtree_build`).
osg::ref_ptr<osg::Node> osg_scene(const gdl::sim::World& world, const Vec3d& origin,
                                  Cost& kdtree_build) {
    osg::ref_ptr<osg::Group> root = new osg::Group;
    for (const gdl::sim::Surface& s : world.surfaces()) {
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
        v->reserve(s.vertices.size());
        for (const Vec3d& p : s.vertices)
            v->push_back(osg::Vec3(float(p.x() - origin.x()), float(p.y() - origin.y()),
                                   float(p.z() - origin.z())));
        osg::ref_ptr<osg::DrawElementsUInt> tris = new osg::DrawElementsUInt(GL_TRIANGLES);
        tris->reserve(s.triangles.size() * 3);
        for (const auto& t : s.triangles)
            for (std::uint32_t i : t) tris->push_back(i);
        osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
        g->setVertexArray(v);
        g->addPrimitiveSet(tris);
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(g);
        geode->setNodeMask(s.mask);
        root->addChild(geode);
    }
    osg::ref_ptr<osg::KdTreeBuilder> kd = new osg::KdTreeBuilder;
    kdtree_build = measure_once([&] { root->accept(*kd); });
    return root;
}

struct Method {
    std::string name;
    std::function<std::size_t()> run;  // returns the number of hits
    Timing timing;
    std::size_t hits = 0;
    Cost build;  // its acceleration structure's
};

struct SizeResult {
    std::string label;
    std::size_t triangles = 0, segments = 0;
    Cost load;  // World::load: parse, canonical surfaces and the world's own BVH
    std::vector<Method> methods;
};

SizeResult bench_size(const std::string& label, std::uint32_t cells, std::size_t feet, int rounds,
                      const fs::path& dir) {
    gdl::TerrainSettings ts;
    ts.cells = cells;
    ts.gdl_path = (dir / ("terrain_" + label + ".gdl")).string();
    gdl::write_terrain(ts);
    gdl::sim::WorldFiles wf;
    wf.terrain = {ts.gdl_path};
    SizeResult r;
    std::optional<gdl::sim::World> loaded;
    r.load = measure_once([&] { loaded.emplace(gdl::sim::World::load(wf)); });
    const gdl::sim::World& world = *loaded;
    fs::remove(ts.gdl_path);
    const auto& terrain = dynamic_cast<const gdl::sim::EmbreeTerrain&>(world.query());
    // The world built its BVH inside load(): the same build once more, alone,
    // for its cost (deterministic, one thread: the same tree), then dropped.
    const Cost embree_build =
        measure_once([&] { gdl::sim::EmbreeTerrain again(world.surfaces()); });
    const std::vector<Segment> segs = foot_segments(world, feet, 1994 + cells);
    const Vec3d origin = terrain.origin();
    Cost kdtree_build;
    osg::ref_ptr<osg::Node> osg_root = osg_scene(world, origin, kdtree_build);

    r.label = label;
    r.triangles = world.triangle_count();
    r.segments = segs.size();
    // One foot's answers at a time, as a placement keeps them (on its stack).
    std::vector<SegmentHit> out(30);
    const std::uint32_t mask = gdl::sim::kTerrainMask;

    r.methods.push_back({"gdl::sim TerrainQuery (Embree)",
                         [&] {
                             std::size_t hits = 0;
                             for (std::size_t i = 0; i < segs.size();
                                  i += 30) {  // one foot's batch at a time
                                 terrain.intersect(&segs[i], 30, mask, out.data());
                                 for (std::size_t k = 0; k < 30; ++k) hits += out[k].hit;
                             }
                             return hits;
                         },
                         {},
                         0,
                         embree_build});
    r.methods.push_back({"raw rtcIntersect1",
                         [&] {
                             std::size_t hits = 0;
                             RTCIntersectContext ctx;
                             rtcInitIntersectContext(&ctx);
                             for (const Segment& s : segs) {
                                 const Vec3d d = s.to - s.from;
                                 const double len = d.norm();
                                 const Vec3d o = s.from - origin, u = d / len;
                                 RTCRayHit rh;
                                 rh.ray.org_x = float(o.x());
                                 rh.ray.org_y = float(o.y());
                                 rh.ray.org_z = float(o.z());
                                 rh.ray.dir_x = float(u.x());
                                 rh.ray.dir_y = float(u.y());
                                 rh.ray.dir_z = float(u.z());
                                 rh.ray.tnear = 0.f;
                                 rh.ray.tfar = float(len);
                                 rh.ray.time = 0.f;
                                 rh.ray.mask = mask;
                                 rh.ray.id = 0;
                                 rh.ray.flags = 0;
                                 rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                                 rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                                 rtcIntersect1(terrain.scene(), &ctx, &rh);
                                 hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                             }
                             return hits;
                         },
                         {},
                         0,
                         embree_build});
    r.methods.push_back({"OSG LineSegmentIntersector + KdTree",
                         [&] {
                             std::size_t hits = 0;
                             osgUtil::IntersectionVisitor iv;
                             iv.setTraversalMask(mask);
                             for (const Segment& s : segs) {
                                 const Vec3d a = s.from - origin, b = s.to - origin;
                                 osg::ref_ptr<osgUtil::LineSegmentIntersector> li =
                                     new osgUtil::LineSegmentIntersector(
                                         osg::Vec3d(a.x(), a.y(), a.z()),
                                         osg::Vec3d(b.x(), b.y(), b.z()));
                                 li->setIntersectionLimit(osgUtil::Intersector::LIMIT_NEAREST);
                                 iv.reset();
                                 iv.setIntersector(li.get());
                                 osg_root->accept(iv);
                                 hits += li->containsIntersections();
                             }
                             return hits;
                         },
                         {},
                         0,
                         kdtree_build});

    // Interleaved rounds, the order turned each round, one warm-up round.
    for (int round = -1; round < rounds; ++round) {
        for (std::size_t j = 0; j < r.methods.size(); ++j) {
            Method& m = r.methods[(j + std::size_t(round + 1)) % r.methods.size()];
            const auto w0 = std::chrono::steady_clock::now();
            const double c0 = cpu_now();
            m.hits = m.run();
            const double c1 = cpu_now();
            const auto w1 = std::chrono::steady_clock::now();
            if (round < 0) continue;
            m.timing.wall.push_back(std::chrono::duration<double>(w1 - w0).count());
            m.timing.cpu.push_back(c1 - c0);
        }
    }
    return r;
}

// "20k", "180k", "2M": the label of an asked-for triangle count.
std::string size_label(std::uint64_t n) {
    char buf[32];
    if (n >= 1000000)
        std::snprintf(buf, sizeof buf, "%gM", double(n) / 1e6);
    else if (n >= 1000)
        std::snprintf(buf, sizeof buf, "%gk", double(n) / 1e3);
    else
        std::snprintf(buf, sizeof buf, "%llu", static_cast<unsigned long long>(n));
    return buf;
}

// Prints one size's rows and adds its results and targets to the JSON.
void report_size(const SizeResult& r, nlohmann::json& results, nlohmann::json& targets,
                 nlohmann::json& sizes) {
    using gdl::bench::ratio;
    const double cpu_res = gdl::bench::cpu_resolution();
    std::vector<double> cpus;
    for (const Method& m : r.methods) {
        // CPU time of this single-threaded process: on a machine shared
        // with other jobs the wall clock measures them too.
        const double cpu = median(m.timing.cpu), wall = median(m.timing.wall);
        cpus.push_back(cpu);
        const std::optional<double> rate = ratio(double(r.segments), cpu, cpu_res, 0);
        std::printf("%-6s %-38s %14.4g %10.4f %10.4f %9.4f %8zu %8.3f\n", r.label.c_str(),
                    m.name.c_str(), rate.value_or(NAN), cpu, wall, 1e6 * cpu / double(r.segments),
                    m.hits, m.build.cpu);
        results.push_back({{"label", m.name + ", " + r.label + " tris"},
                           {"value", gdl::bench::measured<nlohmann::json>(rate)},
                           {"unit", "segments/s"},
                           {"method", m.name},
                           {"triangles", r.triangles},
                           {"segments", r.segments},
                           {"hits", m.hits},
                           {"wall_s", m.timing.wall},
                           {"cpu_s", m.timing.cpu},
                           {"per_query_cpu_us", 1e6 * cpu / double(r.segments)},
                           {"per_query_wall_us", 1e6 * wall / double(r.segments)},
                           {"build_wall_s", m.build.wall},
                           {"build_cpu_s", m.build.cpu},
                           {"peak_rss_mb", peak_rss_mb()}});
    }
    sizes.push_back({{"label", r.label},
                     {"triangles", r.triangles},
                     {"segments", r.segments},
                     {"world_load_wall_s", r.load.wall},
                     {"world_load_cpu_s", r.load.cpu}});
    // Rates of the same segments: their ratio is the inverse ratio of the CPU times.
    const std::optional<double> vs_osg = ratio(cpus[2], cpus[0], cpu_res),
                                vs_raw = ratio(cpus[0], cpus[1], cpu_res);
    std::printf(
        "%-6s ours/OSG %.2fx (target >= 4), raw/ours %.3fx (target <= 1.25), hits %s; "
        "World::load %.2f s cpu\n",
        r.label.c_str(), vs_osg.value_or(NAN), vs_raw.value_or(NAN),
        r.methods[0].hits == r.methods[1].hits ? "equal to raw" : "DIFFER from raw", r.load.cpu);
    targets.push_back(gdl::bench::target<nlohmann::json>(
        "terrain queries vs OSG LineSegmentIntersector+KdTree (" + r.label + ")", vs_osg, ">=", 4));
    targets.push_back(gdl::bench::target<nlohmann::json>(
        "terrain queries slowdown vs raw rtcIntersect1 (" + r.label + ")", vs_raw, "<=", 1.25));
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "Terrain segment queries: gdl::sim TerrainQuery vs OSG KdTree vs raw Embree, "
        "at each terrain size (time per query against triangles)"};
    bool quick = false;
    std::string json_path;
    int rounds = 5;
    std::size_t feet = 0;
    std::vector<std::uint64_t> asked;
    app.add_flag("--quick", quick,
                 "smaller: 20k to 500k triangles, 2,000 pad centres, at most 3 rounds");
    app.add_option("--json", json_path, "write the results as JSON (BENCH_JSON.md)");
    app.add_option("--rounds", rounds, "timed rounds per method")->check(CLI::Range(1, 100));
    app.add_option("--triangles", asked,
                   "terrain sizes, comma-separated (each made the nearest square grid, "
                   "2 cells^2 triangles); default 20k,60k,180k,500k,2M,8M (--quick: to 500k)")
        ->delimiter(',')
        ->check(CLI::Range(std::uint64_t(2), std::uint64_t(50000000)));
    app.add_option("--feet", feet,
                   "pad centres per terrain, 30 segments each (default 20,000; "
                   "--quick 2,000)")
        ->check(CLI::Range(std::size_t(1), std::size_t(1000000)));
    CLI11_PARSE(app, argc, argv);
    try {
        const char* tmp = std::getenv("BENCH_TMPDIR");
        const fs::path dir = fs::path(tmp ? tmp : fs::temp_directory_path().string()) /
                             ("terrain_query_bench." + std::to_string(::getpid()));
        fs::create_directories(dir);
        if (asked.empty()) {
            asked = {20000, 60000, 180000, 500000, 2000000, 8000000};
            if (quick) asked.resize(4);
        }
        if (feet == 0) feet = quick ? 2000 : 20000;
        if (quick) rounds = std::min(rounds, 3);

        nlohmann::json results = nlohmann::json::array(), targets = nlohmann::json::array(),
                       sizes = nlohmann::json::array();
        std::printf("%-6s %-38s %14s %10s %10s %9s %8s %8s\n", "tris", "method", "segments/s",
                    "cpu s", "wall s", "us/query", "hits", "build s");
        for (const std::uint64_t n : asked) {
            const auto cells =
                std::max<std::uint32_t>(1, std::uint32_t(std::lround(std::sqrt(double(n) / 2))));
            report_size(bench_size(size_label(n), cells, feet, rounds, dir), results, targets,
                        sizes);
            std::fflush(stdout);
        }
        fs::remove_all(dir);
        if (!json_path.empty()) {
            const nlohmann::json doc{
                {"benchmark", "terrain_queries"},
                {"machine_note",
                 "one thread; value = segments / median CPU seconds (the machine is shared); "
                 "per_query_*_us = median seconds / segments; build_*_s = the method's "
                 "acceleration structure (Embree BVH, OSG KdTree); peak_rss_mb is the "
                 "process's so far"},
                {"results", results},
                {"sizes", sizes},
                {"targets", targets}};
            const std::string part = json_path + ".part";
            {
                std::ofstream f(part);
                f << doc.dump(2) << "\n";
                if (!f) throw std::runtime_error("cannot write " + part);
            }
            fs::rename(part, json_path);
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "terrain_query_bench: error: %s\n", e.what());
        return 2;
    }
}
