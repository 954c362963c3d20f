// The flattening of a Scene for the writers: grouping, triangulation,
// material sharing, index sizes, scale, node transforms, warnings.
#include "support.hpp"

#include "gdl/imageio.hpp"
#include "gdl/load_model.hpp"
#include "gdl/scene_geometry.hpp"
#include "gdl/session.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

using namespace gdl::test;
using nlohmann::json;

namespace {

// A scene of one node `n` (named "built") holding `p`, as a loader makes it.
// An ExportModel of it points into it: keep it while the model is used.
gdl::Scene one_node_scene(gdl::Node n, const gdl::Primitive& p) {
    gdl::Scene s;
    s.files = {"built.gdl"};
    s.states.push_back({});
    n.name = "built";
    n.primitives.push_back(p);
    s.nodes.push_back(std::move(n));
    s.roots.push_back(0);
    return s;
}

// Independent triangles over a node's first `count` vertices, indices implied.
gdl::Primitive implied_triangles(std::size_t count) {
    gdl::Primitive p;
    p.kind = gdl::PrimitiveKind::Polygon;
    p.topology = gdl::Topology::Triangles;
    p.index_count = std::uint32_t(count);
    p.indices_implied = true;
    return p;
}

struct Loaded {
    gdl::Scene scene;
    gdl::Diagnostics diagnostics;
    gdl::ExportModel model;
};

// Loads GDL text through a real session and flattens it.
std::unique_ptr<Loaded> flatten_text(const std::string& text, bool keep_order = false,
                                     double scale = 1.0) {
    auto out = std::make_unique<Loaded>();
    gdl::LoadOptions load;
    load.images = &gdl::osg_image_reader();
    gdl::Session session(load);
    session.load_text(text, "test.gdl", "tests/converters/data");
    out->scene = session.scene();
    gdl::ExportOptions o;
    o.keep_order = keep_order;
    o.scale = scale;
    o.images = &gdl::osg_image_reader();
    out->model = gdl::build_export_model(out->scene, o, out->diagnostics);
    return out;
}

// A strip of `vertices` vertices with per-vertex normals, so that the
// parser shares them between its triangles (face normals would split them).
std::string tmesh_text(int vertices) {
    std::ostringstream s;
    s << "setcolor 1 1 1\ntmesh " << vertices << " vertexnormals\n";
    for (int i = 0; i < vertices; ++i) s << (i / 2) << " " << (i % 2) << " 0  0 0 1\n";
    return s.str();
}

int index_component_type(const gdl::ExportModel& model, const std::string& name) {
    const std::string path = scratch_dir("converters/export-index") + "/" + name + ".glb";
    gdl::write_model(model, path, gdl::OutputFormat::Glb);
    GltfFile g(path);
    return g.json()["accessors"][std::size_t(g.primitives().at(0)["indices"])]["componentType"];
}

}  // namespace

TEST_CASE("roughness from shininess is (2 / (n + 2))^(1/4)") {
    CHECK(gdl::roughness_from_shininess(0) == Approx(1.0));
    CHECK(gdl::roughness_from_shininess(128) == Approx(std::pow(2.0 / 130, 0.25)));
    CHECK(gdl::roughness_from_shininess(30) == Approx(0.5));
    // Shinier is smoother, all the way.
    for (float n = 1; n <= 128; n += 1)
        CHECK(gdl::roughness_from_shininess(n) < gdl::roughness_from_shininess(n - 1));
}

TEST_CASE("indices use the smallest type: byte to 255 vertices, short to 65535, int beyond") {
    CHECK(index_component_type(flatten_text(tmesh_text(255))->model, "u8") == 5121);
    CHECK(index_component_type(flatten_text(tmesh_text(256))->model, "u16a") == 5123);
    CHECK(index_component_type(flatten_text(tmesh_text(65535))->model, "u16b") == 5123);
    CHECK(index_component_type(flatten_text(tmesh_text(65536))->model, "u32") == 5125);
}

TEST_CASE("a tmesh of n vertices is n - 2 triangles over n vertices") {
    const auto l = flatten_text(tmesh_text(1000));
    CHECK(l->model.triangle_count() == 998);
    CHECK(l->model.vertex_count() == 1000);
}

TEST_CASE("an index list is a range while its values run on by one, and stores them after") {
    gdl::IndexList l;
    for (std::uint32_t v : {7u, 8u, 9u}) l.push_back(v);
    CHECK(l.is_range());
    CHECK(l == std::vector<std::uint32_t>{7, 8, 9});
    l.push_back(3);  // breaks the run
    CHECK_FALSE(l.is_range());
    CHECK(l == std::vector<std::uint32_t>{7, 8, 9, 3});
    CHECK(l.data()[3] == 3);
    l.push_back(4);
    CHECK(l.size() == 5);
    CHECK(l[4] == 4);
}

TEST_CASE("lone triangles map their vertices one to one, held as ranges, and write the same") {
    // Three triangles with vertices of their own (as a terrain's polygons),
    // then a quad.
    const std::string tris =
        "setcolor 1 1 1\npolygon 3 0 0 0 1 0 0 0 1 0\n"
        "polygon 3 1 0 0 2 0 0 1 1 0\npolygon 3 2 0 0 3 0 0 2 1 0\n";
    const auto l = flatten_text(tris);
    const gdl::ExportPrimitive& p = l->model.nodes.at(0).primitives.at(0);
    CHECK(p.vertices.is_range());
    CHECK(p.indices.is_range());
    CHECK(p.indices == std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8});
    const std::string path = scratch_dir("converters/export-range") + "/tris.glb";
    gdl::write_model(l->model, path, gdl::OutputFormat::Glb);
    GltfFile g(path);
    CHECK(g.indices(g.primitives().at(0)["indices"]) ==
          std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8});

    const auto q = flatten_text(tris + "polygon 4 0 2 0 1 2 0 1 3 0 0 3 0\n");
    const gdl::ExportPrimitive& pq = q->model.nodes.at(0).primitives.at(0);
    // The quad's strip takes its vertices 9..12 out of order, and its second
    // triangle goes back to one of them.
    CHECK_FALSE(pq.vertices.is_range());
    CHECK(pq.vertices.size() == 13);
    CHECK_FALSE(pq.indices.is_range());
    CHECK(pq.indices.size() == 15);
    CHECK(q->model.triangle_count() == 5);
}

TEST_CASE("triangles with a repeated index are not written") {
    gdl::Node n;
    n.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
    n.normals.assign(5, gdl::Vec3f(0, 0, 1));
    n.indices = {0, 1, 2, 2, 3, 4};  // a strip joined by a repeated vertex
    gdl::Primitive p;
    p.kind = gdl::PrimitiveKind::TMesh;
    p.topology = gdl::Topology::TriangleStrip;
    p.index_count = 6;
    gdl::Diagnostics d;
    const gdl::Scene s = one_node_scene(n, p);  // the model points into it
    const gdl::ExportModel m = gdl::build_export_model(s, {}, d);
    // Strip triangles (0 1 2) (2 1 2) (2 2 3) (3 2 4): two of them are degenerate.
    CHECK(m.triangle_count() == 2);
    const auto& idx = m.nodes.at(0).primitives.at(0).indices;
    CHECK(idx == std::vector<std::uint32_t>{0, 1, 2, 3, 2, 4});
}

TEST_CASE("a large primitive's bounds, found in two halves, are those of one pass") {
    // 1.2M vertices (the halves are read on two threads from 1M): the extremes
    // in either half, and -0 against +0 where one half holds each.
    gdl::Node n;
    const std::size_t count = 1200000;
    std::mt19937 rng(20261221);
    std::uniform_real_distribution<float> coord(-100.f, 100.f);
    n.positions.resize(count);
    for (gdl::Vec3f& v : n.positions) v = {coord(rng), coord(rng), coord(rng)};
    n.positions[10] = {-0.f, 500.f, 0.f};
    n.positions[count - 10] = {0.f, -500.f, -0.f};
    n.positions[count / 2 + 1] = {-700.f, 0.f, 900.f};
    // x's least: -0 in the first half, +0 in the second.
    for (std::size_t i = 0; i < count; ++i)
        n.positions[i].x() = std::max(n.positions[i].x(), i < count / 2 ? -0.f : 0.f);
    gdl::Diagnostics d;
    const gdl::Scene s = one_node_scene(n, implied_triangles(count));
    const gdl::ExportModel m = gdl::build_export_model(s, {}, d);
    const gdl::ExportPrimitive& e = m.nodes.at(0).primitives.at(0);
    REQUIRE(e.vertices.size() == count);
    gdl::Vec3f lo = gdl::Vec3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
    for (const gdl::Vec3f& v : n.positions) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    for (int k = 0; k < 3; ++k) {
        INFO("component " << k);
        CHECK(std::signbit(e.min[k]) == std::signbit(lo[k]));
        CHECK(e.min[k] == lo[k]);
        CHECK(e.max[k] == hi[k]);
    }
    CHECK(e.min.y() == -500.f);
    CHECK(e.max.z() == 900.f);
}

TEST_CASE("normals written four at a time are each as one at a time, and Eigen's unit vector") {
    // 1,002 normals written (four at a time, then two): random, zero, tiny,
    // huge, and -0 parts.
    gdl::Node n;
    const std::size_t count = 1003;
    std::mt19937 rng(20261221);
    std::uniform_real_distribution<float> part(-1.f, 1.f);
    n.positions.resize(count);
    n.normals.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        n.positions[i] = {float(i), float(i % 7), 0.f};
        n.normals[i] = {part(rng), part(rng), part(rng)};
    }
    n.normals[5] = {0.f, 0.f, 0.f};
    n.normals[6] = {1e-30f, 0.f, -0.f};
    n.normals[7] = {-0.f, 3e30f, 1.f};
    n.normals[1002] = {0.f, -0.f, 0.f};
    gdl::Diagnostics d;
    const gdl::Scene s = one_node_scene(n, implied_triangles(count - count % 3));
    const gdl::ExportModel m = gdl::build_export_model(s, {}, d);
    const gdl::ExportNode& en = m.nodes.at(0);
    const gdl::ExportPrimitive& ep = en.primitives.at(0);
    REQUIRE(ep.vertices.is_range());
    const std::size_t written = ep.vertices.size();
    std::vector<float> out(3 * written);
    m.normals(en, ep, 0, written, out.data());
    auto same = [](float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    for (std::size_t i = 0; i < written; ++i) {
        INFO("normal " << i);
        const gdl::Vec3f one = m.normal(en, ep, i);
        const gdl::Vec3f& v = n.normals[ep.vertices[i]];
        const float len = v.norm();  // what the writers used before
        const gdl::Vec3f eigen = len > 1e-20f ? gdl::Vec3f(v / len) : gdl::Vec3f(0, 0, 1);
        for (int k = 0; k < 3; ++k) {
            CHECK(same(out[3 * i + std::size_t(k)], one[k]));
            CHECK(same(one[k], eigen[k]));
        }
    }
}

TEST_CASE("setcolor runs of one colour share one material; a new colour is another") {
    const auto l = flatten_text(
        "setcolor 1 0 0\npolygon 3 0 0 0 1 0 0 0 1 0\n"
        "setcolor 0 1 0\npolygon 3 2 0 0 3 0 0 2 1 0\n"
        "setcolor 1 0 0\npolygon 3 4 0 0 5 0 0 4 1 0\n");
    CHECK(l->model.materials.size() == 2);
    CHECK(l->model.nodes.at(0).primitives.size() == 2);
    const auto faithful = flatten_text(
        "setcolor 1 0 0\npolygon 3 0 0 0 1 0 0 0 1 0\n"
        "setcolor 0 1 0\npolygon 3 2 0 0 3 0 0 2 1 0\n"
        "setcolor 1 0 0\npolygon 3 4 0 0 5 0 0 4 1 0\n",
        true);
    CHECK(faithful->model.materials.size() == 2);
    CHECK(faithful->model.nodes.at(0).primitives.size() == 3);
}

TEST_CASE("a file of definitions only exports no node") {
    const auto l = flatten_text("defmaterial m diffuse 1 1 1 defend\n");
    CHECK(l->model.roots.empty());
    CHECK(l->model.nodes.empty());
    // ... and still writes a valid, empty glTF.
    const std::string path = scratch_dir("converters/export-empty") + "/empty.glb";
    gdl::write_model(l->model, path, gdl::OutputFormat::Glb);
    const auto reports = validate({path});
    INFO(reports.at(0).messages);
    CHECK(reports.at(0).total() == 0);
}

TEST_CASE("scale multiplies positions and keeps normals unit") {
    const auto l = flatten_text("setcolor 1 1 1\npolygon 3 0 0 0 100 0 0 0 200 0\n", false, 0.01);
    const gdl::ExportNode& n = l->model.nodes.at(0);
    const gdl::ExportPrimitive& p = n.primitives.at(0);
    CHECK(p.max.x() == Approx(1.0f));
    CHECK(p.max.y() == Approx(2.0f));
    CHECK(l->model.normal(n, p, 0).norm() == Approx(1.0f));
}

TEST_CASE("spheremap texgen and the BLEND environment warn at their primitive") {
    const auto sphere = flatten_text(
        "deftexture t \"textures/stripes.rgb\" defend deftexenv e modulate defend\n"
        "settexture t settexenv e texgen spheremap\n"
        "polygon 3 0 0 0 1 0 0 0 1 0\npolygon 3 2 0 0 3 0 0 2 1 0\n");
    REQUIRE(sphere->diagnostics.warning_count() == 1);  // once per state, not per primitive
    CHECK(sphere->diagnostics.all()[0].line == 3);
    CHECK_THAT(sphere->diagnostics.all()[0].message, Catch::Contains("spheremap"));
    const auto blend = flatten_text(
        "deftexture t \"textures/gray.bw\" defend deftexenv e blend defend\n"
        "settexture t settexenv e\npolygon 3 0 0 0 1 0 0 0 1 0\n");
    REQUIRE(blend->diagnostics.warning_count() == 1);
    CHECK_THAT(blend->diagnostics.all()[0].message, Catch::Contains("BLEND"));
}

TEST_CASE("node transforms (set by assemblies) become glTF matrices and are baked into OBJ") {
    gdl::Scene s;
    s.files = {"arm.gdl"};
    s.states.push_back({});
    auto tri = [](const std::string& name) {
        gdl::Node n;
        n.name = name;
        n.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        n.normals.assign(3, gdl::Vec3f(0, 0, 1));
        n.indices = {0, 1, 2};
        gdl::Primitive p;
        p.topology = gdl::Topology::Triangles;
        p.index_count = 3;
        n.primitives.push_back(p);
        return n;
    };
    s.nodes.push_back(tri("upper"));
    s.nodes.push_back(tri("lower"));
    s.nodes[1].transform(0, 3) = 10;  // translate x by 10
    s.nodes[1].parent = 0;
    s.nodes[0].children.push_back(1);
    s.roots.push_back(0);
    gdl::Diagnostics d;
    gdl::ExportOptions o;
    o.scale = 0.5;
    const gdl::ExportModel m = gdl::build_export_model(s, o, d);
    const std::string dir = scratch_dir("converters/export-transform");
    gdl::write_model(m, dir + "/arm.gltf", gdl::OutputFormat::Gltf);
    gdl::write_model(m, dir + "/arm.obj", gdl::OutputFormat::Obj);
    GltfFile g(dir + "/arm.gltf");
    const auto& lower = g.json()["nodes"][1];
    CHECK(lower["name"] == "lower");
    CHECK(lower["matrix"][12] == 5.0);  // column-major translation, scaled with the model
    CHECK_FALSE(g.json()["nodes"][0].contains("matrix"));  // identity is left out
    std::ifstream obj(dir + "/arm.obj");
    const std::string text((std::istreambuf_iterator<char>(obj)), std::istreambuf_iterator<char>());
    CHECK(text.find("v 5.5 0 0") != std::string::npos);  // (1, 0, 0) * 0.5 + (5, 0, 0)
    const auto reports = validate({dir + "/arm.gltf"});
    INFO(reports.at(0).messages);
    CHECK(reports.at(0).total() == 0);
}

TEST_CASE("an instance exports as a copy of what it shows; a lod switch as its fixed level alone") {
    gdl::Scene s;
    s.files = {"leg.gdl"};
    s.states.push_back({});
    gdl::Node pad;
    pad.name = "pad";
    pad.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    pad.normals.assign(3, gdl::Vec3f(0, 0, 1));
    pad.indices = {0, 1, 2};
    gdl::Primitive p;
    p.topology = gdl::Topology::Triangles;
    p.index_count = 3;
    p.loc = {0, 1, 1};
    pad.primitives.push_back(p);
    gdl::Node coarse = pad;
    coarse.name = "coarse";
    s.nodes = {gdl::Node{}, pad, coarse};  // the root, then two prototypes
    s.nodes[0].name = "body";
    s.roots = {0};
    auto add = [&](std::uint32_t parent, gdl::Node n) {
        n.parent = int(parent);
        s.nodes.push_back(std::move(n));
        s.nodes[parent].children.push_back(std::uint32_t(s.nodes.size() - 1));
        return std::uint32_t(s.nodes.size() - 1);
    };
    for (int leg = 0; leg < 2; ++leg) {
        gdl::Node instance;
        instance.name = "leg" + std::to_string(leg) + ":pad";
        instance.instance_of = 1;
        instance.transform(0, 3) = 10.0 * (leg + 1);
        add(0, instance);
    }
    gdl::Node lod;
    lod.name = "body:lod";
    lod.lod_ranges = {0, 10, 100};
    lod.fixed_level = 0;
    lod.transform(1, 3) = 7;
    const std::uint32_t sw = add(0, lod);
    for (std::uint32_t level : {1u, 2u}) {
        gdl::Node instance;
        instance.name = "body:" + s.nodes[level].name;
        instance.instance_of = int(level);
        add(sw, instance);
    }
    REQUIRE(gdl::validate(s).empty());

    gdl::Diagnostics d;
    const gdl::ExportModel m = gdl::build_export_model(s, {}, d);
    std::vector<std::string> names;
    for (const gdl::ExportNode& n : m.nodes) names.push_back(n.name);
    CHECK(names == std::vector<std::string>{"body", "leg0:pad", "leg1:pad", "body:pad"});
    REQUIRE(m.nodes.size() == 4);
    CHECK(m.nodes[1].node == 1);  // the prototype's geometry, for each instance
    CHECK(m.nodes[2].node == 1);
    CHECK(m.nodes[2].transform(0, 3) == 20);
    CHECK(m.nodes[3].parent == 0);  // in the switch's place, with its transform
    CHECK(m.nodes[3].transform(1, 3) == 7);
    CHECK(m.triangle_count() == 3);

    s.nodes[sw].fixed_level = -1;  // every level, under the switch
    const gdl::ExportModel all = gdl::build_export_model(s, {}, d);
    CHECK(all.nodes.size() == 6);
    CHECK(all.triangle_count() == 4);
}

namespace {

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

struct BothLoads {
    gdl::Scene compact, general;
    std::vector<std::string> compact_messages, general_messages;
    std::string compact_glb, general_glb;
};

// `text` loaded by load_model_compact and by load_model, each written as .glb.
BothLoads load_both(const std::string& name, const std::string& text) {
    const std::string dir = scratch_dir("converters/compact");
    const std::string path = dir + "/" + name + ".gdl";
    std::ofstream(path) << text;
    BothLoads b;
    for (bool compact : {true, false}) {
        gdl::Diagnostics d;
        std::vector<std::string>& messages = compact ? b.compact_messages : b.general_messages;
        d.on_report = [&messages](const gdl::Diagnostic& x) { messages.push_back(format(x)); };
        gdl::Scene& scene = compact ? b.compact : b.general;
        scene = compact ? gdl::load_model_compact(path, {}, d) : gdl::load_model(path, {}, d);
        gdl::ExportOptions o;
        o.images = &gdl::osg_image_reader();  // a texture's image: its coordinates kept
        const gdl::ExportModel model = gdl::build_export_model(scene, o, d);
        // The same file name (the glTF names its scene after it).
        const std::string out =
            scratch_dir(std::string("converters/compact/") + (compact ? "compact" : "general")) +
            "/" + name + ".glb";
        gdl::write_model(model, out, gdl::OutputFormat::Glb);
        (compact ? b.compact_glb : b.general_glb) = file_bytes(out);
    }
    return b;
}

}  // namespace

TEST_CASE("a terrain of triangles loads compact for glTF and writes the same bytes") {
    const std::string tris = "polygon 3 0 0 0 1 0 0 0 1 0\npolygon 3 1 0 0 2 0 0 1 1 0\n";
    const std::string kRedefined =  // a warning before the first triangle
        "defmaterial m diffuse 1 0 0 defend\ndefmaterial m diffuse 0 1 0 defend\n";
    SECTION("flat facets: one primitive a state run, no normals held") {
        const BothLoads b = load_both("flat", "setcolor 1 0 0\n" + tris + "setcolor 0 1 0\n" +
                                                  tris + "setcolor 1 0 0\n" + tris);
        const gdl::Node& n = b.compact.nodes.at(0);
        CHECK(n.positions.size() == 18);
        CHECK(n.normals.empty());
        CHECK(n.indices.empty());
        REQUIRE(n.primitives.size() == 3);
        CHECK(n.primitives[0].indices_implied);
        CHECK(n.primitives[0].index_count == 6);
        CHECK(n.primitives[0].loc.line == 2);
        CHECK(b.general.nodes.at(0).primitives.size() == 6);
        CHECK(b.compact_glb == b.general_glb);
    }
    SECTION("given normals are held for every vertex") {
        const BothLoads b =
            load_both("normals",
                      "polygon 3 vertexnormals 0 0 0 0 0 1 1 0 0 0 0 1 0 1 0 0 0 1\n"
                      "polygon 3 normal 0 0 1 1 0 0 2 0 0 1 1 0\n");
        CHECK(b.compact.nodes.at(0).normals.size() == 6);
        CHECK(b.compact.nodes.at(0).primitives.size() == 1);
        CHECK(b.compact_glb == b.general_glb);
    }
    SECTION("anything else is loaded the general way, each warning once") {
        for (const std::string& other :
             {std::string("tmesh 3 0 0 1 1 0 1 0 1 1\n"),
              std::string("polygon 4 0 0 1 1 0 1 1 1 1 0 1 1\n"),
              std::string("polygon 3 normal 0 0 1 0 0 1 1 0 1 0 1 1\n")}) {
            const BothLoads b = load_both("other", kRedefined + tris + other);
            CHECK(b.compact.nodes.at(0).indices.size() == b.general.nodes.at(0).indices.size());
            CHECK_FALSE(b.compact.nodes.at(0).primitives.at(0).indices_implied);
            CHECK(b.compact_messages.size() == 1);
            CHECK(b.compact_messages == b.general_messages);
            CHECK(b.compact_glb == b.general_glb);
        }
    }
    SECTION("errors are the general load's, after its warnings") {
        const std::string path = scratch_dir("converters/compact") + "/bad.gdl";
        std::ofstream(path) << kRedefined + tris + "polygon 3 0 0 0 1 0 0 2 0 0\n";
        gdl::Diagnostics d;
        std::vector<std::string> messages;
        d.on_report = [&messages](const gdl::Diagnostic& x) { messages.push_back(format(x)); };
        CHECK_THROWS_WITH(gdl::load_model_compact(path, {}, d),
                          Catch::Contains("bad.gdl:5:1: error: degenerate polygon"));
        CHECK(messages.size() == 1);
    }
}

TEST_CASE("a large terrain of triangles is read in pieces on every core, the same bytes",
          "[pieces]") {
    // 70,000 triangles, about 6 MB: pieces of 256 KiB and more, on threads.
    // Vertex normals with zero components, -0 ones and none (the identity's
    // shortcut takes only the last).
    const char* const vertex_normals[] = {" 0.0000 1.0000 0.0000", " -0.0028 0.9999 0.0038",
                                          " -0.0000 1.0000 -0.0000", " 0.3 -0.2 -0.9"};
    auto terrain = [&](int triangles, bool normals, const std::string& inside) {
        std::ostringstream s;
        s << "/* a terrain */\n";
        for (int t = 0; t < triangles; ++t) {
            const int x = t % 500, z = t / 500;
            s << (t % 3 ? "polygon 3" : "POLYGON 3") << (normals ? " vertexnormals" : "") << "\n";
            for (int k = 0; k < 3; ++k) {
                s << "  " << x + (k == 1) << ".00 " << (x * 7 + z * 3 + k) % 11 << ".25 "
                  << z + (k == 2) << ".00" << (normals ? vertex_normals[(t + k) % 4] : "") << "\n";
            }
            if (t == triangles / 2) s << inside;
        }
        return s.str();
    };
    const std::string comment_of_polygons = [] {
        std::string c = "/* lines that look like commands\n";
        for (int i = 0; i < 40000; ++i) c += "polygon 3\n 0 0 0 1 0 0 0 1 0\n";
        return c + "*/\n";
    }();
    for (bool normals : {false, true}) {
        for (const std::string& inside :
             {std::string(), std::string("// a line comment\n"), comment_of_polygons,
              std::string("tmesh 3 0 0 1 1 0 1 0 1 1\n")}) {
            const BothLoads b = load_both("large", terrain(70000, normals, inside));
            CHECK(b.compact.nodes.at(0).positions.size() == b.general.nodes.at(0).positions.size());
            CHECK(b.compact_messages == b.general_messages);
            CHECK(b.compact_glb == b.general_glb);
        }
    }
    const std::string path = scratch_dir("converters/compact") + "/large_bad.gdl";
    std::ofstream(path) << terrain(70000, false, "polygon 3 0 0 0 1 0 0 2 0 0\n");
    gdl::Diagnostics d;
    CHECK_THROWS_WITH(gdl::load_model_compact(path, {}, d),
                      Catch::Contains("large_bad.gdl:140006:1: error: degenerate polygon"));
}

namespace {

// A terrain of convex planar quads, each with a face normal (`normal` on the
// polygon line), none, or each vertex's; `inside` halfway. Where `warped(q)`,
// a corner is half a unit up, so that the quad is not planar (a warning;
// without normals, the face normal at its vertices). Each polygon's layout
// words are followed by `layout`, each vertex by `fields`.
enum class Normals { Face, None, Vertex };
std::string quad_terrain(int quads, Normals normals, const std::string& inside,
                         bool (*warped)(int) = nullptr, const std::string& layout = "",
                         const std::string& fields = "") {
    std::ostringstream s;
    s << "/* a terrain of quads */\n";
    for (int q = 0; q < quads; ++q) {
        const int x = q % 400, z = q / 400, h = (x * 7 + z * 3) % 11;
        s << (q % 3 ? "polygon 4" : "POLYGON 4")
          << (normals == Normals::Face     ? " normal -0.0993 0.9951 0.0001"
              : normals == Normals::Vertex ? " vertexnormals"
                                           : "")
          << layout << "\n";
        const bool up = warped && warped(q);
        const int dx[4] = {0, 0, 1, 1}, dz[4] = {0, 1, 1, 0};
        for (int k = 0; k < 4; ++k) {
            s << "  " << x + dx[k] << ".00 " << h << (k == 2 && up ? ".75 " : ".25 ") << z + dz[k]
              << ".00" << (normals == Normals::Vertex ? " 0.0000 1.0000 0.0000" : "") << fields
              << "\n";
        }
        if (q == quads / 2) s << inside;
    }
    return s.str();
}

}  // namespace

TEST_CASE("a large terrain of quads is read in pieces on every core, the same bytes", "[pieces]") {
    // 60,000 quads, about 6 to 9 MB: pieces on threads; the general path's
    // strip 0 1 3 2 of every quad.
    const std::vector<std::string> insides = {
        std::string(),
        std::string("polygon 4 0 0 0 0 0 10 10 3 10 10 0 0\n"),  // not planar: a warning
        std::string("polygon 3 0 0 0 1 0 0 0 0 1\n"),
        std::string("// a line comment\n"),
        std::string("polygon 4 normal 0 1 0 0 0 0 0 0 10 2 0 2 10 0 0\n"),  // not convex
        std::string("polygon 4 normal 0 1 0 0 0 0 0 0 10 10 3 10 10 0 0\n"),
        std::string("polygon 4 normal 0 1 0 0 0 0 10 0 10 0 0 10 20 0 0\n")};
    for (Normals normals : {Normals::Face, Normals::None, Normals::Vertex}) {
        // Every inside with face normals (the 1990s form), the first three
        // with the others.
        const std::size_t tried = normals == Normals::Face ? insides.size() : 3;
        for (std::size_t i = 0; i < tried; ++i) {
            const std::string& inside = insides[i];
            const BothLoads b = load_both("quads", quad_terrain(60000, normals, inside));
            const gdl::Node& n = b.compact.nodes.at(0);
            CHECK(n.positions.size() == b.general.nodes.at(0).positions.size());
            if (inside.empty()) {  // read directly: one list of triangles
                REQUIRE(n.primitives.size() == 1);
                CHECK_FALSE(n.primitives[0].indices_implied);
                CHECK(n.primitives[0].index_count == 360000);
                CHECK(n.normals.size() == (normals == Normals::None ? 0 : 240000));
            }
            CHECK(b.compact_messages == b.general_messages);
            CHECK(b.compact_glb == b.general_glb);
        }
    }
    const std::string path = scratch_dir("converters/compact") + "/quads_bad.gdl";
    std::ofstream(path) << quad_terrain(60000, Normals::Face,
                                        "polygon 4 normal 0 1 0 0 0 0 1 0 0 2 0 0 3 0 0\n");
    gdl::Diagnostics d;
    CHECK_THROWS_WITH(gdl::load_model_compact(path, {}, d),
                      Catch::Contains("quads_bad.gdl:150007:1: error: degenerate polygon"));
}

namespace {

// A texture and an environment defined and made current: the glTF keeps
// texture coordinates only under both. The image by its absolute path:
// load_both writes the terrain elsewhere.
std::string current_texture() {
    const std::string image =
        std::filesystem::absolute("tests/converters/data/textures/stripes.rgb").string();
    return "deftexture sand \"" + image + "\" defend\n" +
           "deftexenv modulate_env modulate defend\n" + "settexture sand settexenv modulate_env\n";
}

// 70,000 small triangles, each `polygon 3` followed by `layout` and each of
// its vertices by `fields`; the one numbered `odd` (unless -1) by
// `odd_layout` and `odd_fields` instead.
std::string small_triangles(const std::string& layout, const std::string& fields, int odd,
                            const std::string& odd_layout, const std::string& odd_fields) {
    std::string t;
    for (int i = 0; i < 70000; ++i) {
        const std::string x = std::to_string(i % 500), z = std::to_string(i / 500);
        const std::string& f = i == odd ? odd_fields : fields;
        t += "polygon 3" + (i == odd ? odd_layout : layout) + "\n" + x + " 0.5 " + z + f + "\n" +
             x + " 0.25 " + z + ".5" + f + "\n" + x + ".5 0 " + z + f + "\n";
    }
    return t;
}

}  // namespace

TEST_CASE("a terrain of quads without normals, some not planar, is read directly, the same bytes") {
    // A measured heightfield written as `polygon 4`: its quads are seldom
    // planar. The general path gives such a quad's vertices its face normal
    // (and warns), so the export writes normals for the node once one quad
    // is not planar; the direct reading does the same.
    const std::string texgen = current_texture() + "texgen linear 0.01 0 0 0   0 0 0.01 0\n";
    struct Case {
        const char* name;
        bool (*warped)(int);
        std::string header, layout, fields;
    };
    const std::vector<Case> cases = {
        {"every quad", [](int) { return true; }, "", "", ""},
        {"one in a thousand", [](int q) { return q % 1000 == 999; }, "", "", ""},
        {"rows in turn", [](int q) { return (q / 400) % 2 == 1; }, "", "", ""},
        {"the last", [](int q) { return q == 59999; }, "", "", ""},
        {"under a texgen", [](int q) { return q % 3 == 0; }, texgen, "", ""},
        {"with colours", [](int q) { return q % 5 == 0; }, "", " colors", " 0.5 0.25 0.125 1"},
        {"with coordinates", [](int q) { return q > 30000; }, current_texture(), " texcoords",
         " 0.5 0.75"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const BothLoads b = load_both(
            "warped",
            c.header + quad_terrain(60000, Normals::None, "", c.warped, c.layout, c.fields));
        const gdl::Node& n = b.compact.nodes.at(0);
        REQUIRE(n.primitives.size() == 1);  // read directly: one list of triangles
        CHECK_FALSE(n.primitives[0].indices_implied);
        CHECK_FALSE(n.primitives[0].flat);
        CHECK(n.primitives[0].index_count == 360000);
        CHECK(n.normals.size() == n.positions.size());
        CHECK(n.normals == b.general.nodes.at(0).normals);
        CHECK_FALSE(b.compact_messages.empty());
        CHECK(b.compact_messages == b.general_messages);
        CHECK(b.compact_glb == b.general_glb);
    }
    // All planar: flat, no normals held.
    const BothLoads b = load_both("warped", quad_terrain(60000, Normals::None, ""));
    const gdl::Node& n = b.compact.nodes.at(0);
    REQUIRE(n.primitives.size() == 1);
    CHECK(n.primitives[0].flat);
    CHECK(n.normals.empty());
    CHECK(b.compact_messages.empty());
    CHECK(b.compact_glb == b.general_glb);
}

TEST_CASE("a terrain after a header of state commands is read directly, the same bytes",
          "[direct]") {
    // A header of state commands is lowered, and the quads after it read
    // directly (60,000: on threads, from the first polygon on), with the
    // texture coordinates a texgen makes (a sphere map's from the normals);
    // a header that moves vertices (a matrix) sends the file the general way.
    const std::string texture = current_texture();
    for (const auto& [header, direct] : std::vector<std::pair<std::string, bool>>{
             {"setcolor 0.5 0.4 0.3\n", true},
             {"defmaterial sand diffuse 0.8 0.7 0.5 defend\n"
              "defmaterial sand diffuse 0.8 0.7 0.4 defend  // redefined: a warning\n"
              "/* a comment */ setmaterial sand\n",
              true},
             {"translate 10 0 0\n", false},
             {texture + "texgen linear 0.01 0 0 0   0 0 0.01 0\n", true},
             {texture + "texgen contour 0.013 0.002 -0.0 0.5   0 -0.0 0.011 -0.25\n", true},
             {texture + "texgen spheremap\n", true},
             {texture + "texgen linear 1 0 0 0 0 0 1 0\ntexgen off\n", true},
             {"texgen spheremap\n" + texture + "texgen linear 0.01 0 0 0 0 0 0.01 0\n", true}}) {
        CAPTURE(header);
        for (Normals normals : {Normals::Face, Normals::None}) {
            const BothLoads b =
                load_both("quads_header", header + quad_terrain(60000, normals, ""));
            const gdl::Node& n = b.compact.nodes.at(0);
            REQUIRE(!n.primitives.empty());
            CHECK((n.primitives.size() == 1 && !n.primitives[0].indices_implied) == direct);
            CHECK(n.texcoords.size() == b.general.nodes.at(0).texcoords.size());
            CHECK(b.compact_messages == b.general_messages);
            CHECK(b.compact_glb == b.general_glb);
        }
    }
    // An error in the header is the general path's, at its line.
    const std::string path = scratch_dir("converters/compact") + "/quads_nosuch.gdl";
    std::ofstream(path) << "setmaterial nosuch\n" + quad_terrain(2000, Normals::Face, "");
    gdl::Diagnostics d;
    CHECK_THROWS_WITH(gdl::load_model_compact(path, {}, d),
                      Catch::Contains("quads_nosuch.gdl:1:13: error: undefined material 'nosuch'"));
}

TEST_CASE("a terrain of triangles under a texgen is read directly, the same bytes", "[direct]") {
    const std::string tris = small_triangles("", "", -1, "", "");
    const BothLoads b =
        load_both("tris_texgen", current_texture() + "texgen linear 0.1 0 0 0 0 0 0.1 0\n" + tris);
    const gdl::Node& n = b.compact.nodes.at(0);
    REQUIRE(n.primitives.size() == 1);
    CHECK(n.primitives[0].indices_implied);
    CHECK(n.primitives[0].has_texcoords);
    CHECK(n.texcoords.size() == 210000);
    CHECK(b.compact_glb == b.general_glb);
    // An s beyond float at the first triangle: the general load's error.
    const std::string path = scratch_dir("converters/compact") + "/tris_texgen_big.gdl";
    std::ofstream(path) << current_texture() + "texgen linear 1e300 0 0 0 0 0 1 0\n" + tris;
    gdl::Diagnostics d;
    CHECK_THROWS_WITH(gdl::load_model_compact(path, {}, d),
                      Catch::Contains("tris_texgen_big.gdl:5:1: error:"));
}

TEST_CASE("a terrain under a sphere map is read directly, the same bytes", "[direct]") {
    // A sphere map's coordinates come from each vertex's final normal: the
    // given one, made unit and placed, or the face's. Given coordinates are
    // read (a value beyond float is an error) and replaced.
    const std::string sphere = current_texture() + "texgen spheremap\n";
    const std::vector<std::pair<const char*, std::string>> cases = {
        {"flat triangles", small_triangles("", "", -1, "", "")},
        {"vertex normals", small_triangles(" vertexnormals", " 0.1 0.9 -0.2", -1, "", "")},
        {"a normal and coordinates",
         small_triangles(" normal 0.2 1 0 texcoords", " 0.25 0.5", -1, "", "")},
        {"quads, some not planar",
         quad_terrain(60000, Normals::None, "", [](int q) { return q % 3 == 0; })},
    };
    for (const auto& [name, text] : cases) {
        CAPTURE(name);
        const BothLoads b = load_both("sphere", sphere + text);
        const gdl::Node& n = b.compact.nodes.at(0);
        REQUIRE(n.primitives.size() == 1);  // read directly
        CHECK(n.primitives[0].has_texcoords);
        CHECK(n.texcoords.size() == n.positions.size());
        CHECK(n.texcoords == b.general.nodes.at(0).texcoords);
        CHECK(b.compact_messages == b.general_messages);
        CHECK(b.compact_glb == b.general_glb);
    }
    // A given s beyond float: the general load's error, at its line.
    const std::string path = scratch_dir("converters/compact") + "/sphere_big.gdl";
    std::ofstream(path) << sphere + small_triangles(" texcoords", " 0.5 0.5", 5, " texcoords",
                                                    " 1e300 0");
    std::string errors[2];
    for (bool compact : {true, false}) {
        gdl::Diagnostics d;
        try {
            compact ? gdl::load_model_compact(path, {}, d) : gdl::load_model(path, {}, d);
        } catch (const gdl::Error& e) {
            errors[compact] = e.what();
        }
    }
    CHECK_THAT(errors[1], Catch::Contains("sphere_big.gdl:") && Catch::Contains("error"));
    CHECK(errors[1] == errors[0]);
}

TEST_CASE("a terrain with texture coordinates and colours given is read directly, the same bytes") {
    // 70,000 triangles (on threads), each vertex with its own coordinates and
    // colour; a translucent colour makes the material blend. Polygons that
    // differ in what they give, or in whether a colour is translucent (the
    // export gives those a blending material, the others an opaque one),
    // send the file the general way.
    struct Case {
        std::string layout, fields;
        bool direct;
        std::string odd_layout, odd_fields;  // the 40,000th polygon's, when not empty
    };
    auto terrain = [](const Case& c) {
        return small_triangles(c.layout, c.fields, c.direct ? -1 : 40000, c.odd_layout,
                               c.odd_fields);
    };
    for (const Case& c :
         {Case{" texcoords", " 0.5 -0.25", true, "", ""},
          Case{" colors", " 0.9 0.8 0.7 1", true, "", ""},
          Case{" texcoords colors", " 1.5 2.25 0.5 0.4 0.3 0.5", true, "", ""},
          Case{" vertexnormals texcoords colors", " 0 1 0 1.5 2.25 0.5 0.4 0.3 0.5", true, "", ""},
          Case{" texcoords", " 0.5 -0.25", false, "", ""},
          Case{" colors", " 0.9 0.8 0.7 1", false, "", ""},
          Case{" colors", " 0.9 0.8 0.7 1", false, " colors", " 0.9 0.8 0.7 0.5"}}) {
        CAPTURE(c.layout, c.odd_layout, c.odd_fields);
        const BothLoads b = load_both("given", current_texture() + terrain(c));
        const gdl::Node& n = b.compact.nodes.at(0);
        REQUIRE(!n.primitives.empty());
        CHECK((n.primitives.size() == 1 && n.primitives[0].indices_implied) == c.direct);
        CHECK(n.texcoords.size() == b.general.nodes.at(0).texcoords.size());
        CHECK(n.colors.size() == b.general.nodes.at(0).colors.size());
        CHECK(b.compact_messages == b.general_messages);
        CHECK(b.compact_glb == b.general_glb);
    }
}

TEST_CASE("a flood of warnings: the first are printed and kept whole, the rest counted",
          "[export][compact]") {
    // More non-planar quads than Diagnostics keeps: those neither printed
    // nor kept are only counted, on the direct path and the general one.
    const std::size_t quads = gdl::Diagnostics::kKept + 250;
    std::ostringstream s;
    for (std::size_t q = 0; q < quads; ++q) {
        const std::size_t x = q % 100, z = q / 100;
        s << "polygon 4 normal 0 1 0\n"
          << x << " 0 " << z << "\n"
          << x << " 0 " << z + 1 << "\n"
          << x + 1 << " 1 " << z + 1 << "\n"
          << x + 1 << " 0 " << z << "\n";
    }
    const std::string path = scratch_dir("converters/compact") + "/flood.gdl";
    std::ofstream(path) << s.str();
    for (std::size_t limit : {std::size_t(5), std::size_t(0)}) {
        for (bool compact : {true, false}) {
            DYNAMIC_SECTION("limit " << limit << (compact ? ", direct" : ", general")) {
                std::vector<std::string> printed;
                gdl::DiagnosticPrinter printer(
                    [&printed](const std::string& line) { printed.push_back(line); }, limit);
                gdl::Diagnostics d;
                printer.attach(d);
                const gdl::Scene scene =
                    compact ? gdl::load_model_compact(path, {}, d) : gdl::load_model(path, {}, d);
                CHECK(scene.nodes.at(0).positions.size() == 4 * quads);
                CHECK(d.warning_count() == quads);
                REQUIRE(d.all().size() == gdl::Diagnostics::kKept);
                CHECK(d.dropped() == quads - gdl::Diagnostics::kKept);
                // The last one kept is whole: its line and its text.
                const gdl::Diagnostic& last = d.all().back();
                CHECK(last.line == 5 * (gdl::Diagnostics::kKept - 1) + 1);
                CHECK_THAT(last.message, Catch::StartsWith("polygon is not planar"));
                CHECK(last.source_line == "polygon 4 normal 0 1 0");
                if (limit) {
                    REQUIRE(printed.size() == limit);
                    CHECK_THAT(printed.back(), Catch::StartsWith(path + ":21:1: warning: polygon "
                                                                        "is not planar"));
                    CHECK(printer.held_back() == quads - limit);
                } else {
                    REQUIRE(printed.size() == quads);
                    CHECK_THAT(printed.back(),
                               Catch::StartsWith(path + ":" + std::to_string(5 * quads - 4) +
                                                 ":1: warning: polygon is not planar"));
                    CHECK(printer.held_back() == 0);
                }
            }
        }
    }
}
