// gdl/scene_geometry.hpp: triangles of strips and lists, world transforms of
// nested nodes and instances, what a fixed picture shows, and the model's
// invariants.
#include "gdl/scene_geometry.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <string>
#include <vector>

namespace {

using Tri = std::array<std::uint32_t, 3>;

gdl::Primitive primitive(gdl::Topology t, std::uint32_t first, std::uint32_t count) {
    gdl::Primitive p;
    p.topology = t;
    p.first_index = first;
    p.index_count = count;
    p.loc = {0, 1, 1};
    return p;
}

// A node of `vertices` positions along x (and as many normals).
gdl::Node node_with(std::size_t vertices, std::vector<std::uint32_t> indices) {
    gdl::Node n;
    for (std::size_t i = 0; i < vertices; ++i) n.positions.emplace_back(float(i), 0.f, 0.f);
    n.normals.assign(vertices, gdl::Vec3f(0, 0, 1));
    n.indices = std::move(indices);
    return n;
}

std::vector<Tri> index_triangles(const gdl::Node& n, const gdl::Primitive& p) {
    std::vector<Tri> out;
    gdl::for_each_triangle_index(n, p, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        out.push_back({a, b, c});
    });
    return out;
}

// A scene of one file: a root, and one triangle in a prototype.
gdl::Scene one_file_scene() {
    gdl::Scene s;
    s.files = {"test.gdl"};
    s.states.emplace_back();
    gdl::Node root;
    root.name = "root";
    s.nodes.push_back(root);
    s.roots = {0};
    return s;
}

std::uint32_t add_child(gdl::Scene& s, std::uint32_t parent, gdl::Node n) {
    n.parent = int(parent);
    s.nodes.push_back(std::move(n));
    const auto index = std::uint32_t(s.nodes.size() - 1);
    s.nodes[parent].children.push_back(index);
    return index;
}

gdl::Node triangle_node(const std::string& name) {
    gdl::Node n;
    n.name = name;
    n.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    n.normals.assign(3, gdl::Vec3f(0, 0, 1));
    n.indices = {0, 1, 2};
    n.primitives.push_back(primitive(gdl::Topology::Triangles, 0, 3));
    return n;
}

gdl::Node instance_of(std::uint32_t prototype, const std::string& name,
                      const gdl::Mat4d& transform) {
    gdl::Node n;
    n.name = name;
    n.instance_of = int(prototype);
    n.transform = transform;
    return n;
}

gdl::Mat4d translation(double x, double y, double z) {
    gdl::Mat4d m = gdl::Mat4d::Identity();
    m.block<3, 1>(0, 3) = gdl::Vec3d(x, y, z);
    return m;
}

}  // namespace

TEST_CASE("a strip decodes to its triangles with the odd ones swapped back, as GL draws them") {
    const gdl::Node n = node_with(5, {0, 1, 2, 3, 4});
    const gdl::Primitive strip = primitive(gdl::Topology::TriangleStrip, 0, 5);
    CHECK(index_triangles(n, strip) == std::vector<Tri>{{0, 1, 2}, {2, 1, 3}, {2, 3, 4}});
    CHECK(index_triangles(n, primitive(gdl::Topology::TriangleStrip, 1, 2)).empty());
}

TEST_CASE("a triangle list decodes three indices at a time; lines have no triangles") {
    const gdl::Node n = node_with(6, {5, 4, 3, 2, 1, 0});
    CHECK(index_triangles(n, primitive(gdl::Topology::Triangles, 0, 6)) ==
          std::vector<Tri>{{5, 4, 3}, {2, 1, 0}});
    CHECK(index_triangles(n, primitive(gdl::Topology::LineStrip, 0, 6)).empty());
    CHECK(index_triangles(n, primitive(gdl::Topology::LineLoop, 0, 6)).empty());
}

TEST_CASE("a primitive's triangles come placed by the matrix given") {
    const gdl::Node n = node_with(3, {0, 1, 2});
    std::vector<gdl::Vec3d> corners;
    gdl::for_each_triangle(n, primitive(gdl::Topology::Triangles, 0, 3), translation(0, 5, 0),
                           [&](const gdl::Vec3d& a, const gdl::Vec3d& b, const gdl::Vec3d& c) {
                               corners = {a, b, c};
                           });
    REQUIRE(corners.size() == 3);
    CHECK(corners[2] == gdl::Vec3d(2, 5, 0));
}

TEST_CASE("quarter turns are exact and turn each axis into the next") {
    const gdl::Vec4d x(1, 0, 0, 1), y(0, 1, 0, 1), z(0, 0, 1, 1);
    CHECK(gdl::rotation(2, 90) * x == gdl::Vec4d(0, 1, 0, 1));
    CHECK(gdl::rotation(0, 90) * y == gdl::Vec4d(0, 0, 1, 1));
    CHECK(gdl::rotation(1, 90) * z == gdl::Vec4d(1, 0, 0, 1));
    CHECK(gdl::rotation(2, -270) == gdl::rotation(2, 90));
    CHECK(gdl::rotation(2, 180) * x == gdl::Vec4d(-1, 0, 0, 1));
    const gdl::Vec4d turned = gdl::rotation(2, 30) * x;
    CHECK(turned.x() == Approx(std::sqrt(3.0) / 2));
    CHECK(turned.y() == Approx(0.5));
}

TEST_CASE("a nested node's world transform applies its own transform first, then its parents'") {
    gdl::Scene s = one_file_scene();
    s.nodes[0].transform = translation(10, 0, 0);
    gdl::Node mid, leaf;
    mid.transform = gdl::rotation(2, 90);
    leaf.transform = translation(0, 1, 0);
    const std::uint32_t m = add_child(s, 0, mid);
    const std::uint32_t l = add_child(s, m, leaf);
    const gdl::Vec4d p = gdl::world_transform(s, l) * gdl::Vec4d(1, 0, 0, 1);
    CHECK(p == gdl::Vec4d(9, 1, 0, 1));  // (1,0,0) +y -> (1,1,0), turned -> (-1,1,0), +x 10
}

TEST_CASE("an instance shows its prototype's triangle in its own place, once per instance") {
    gdl::Scene s = one_file_scene();
    s.nodes.push_back(triangle_node("proto"));  // node 1, out of the tree
    add_child(s, 0, instance_of(1, "left", translation(-10, 0, 0)));
    add_child(s, 0, instance_of(1, "right", translation(10, 0, 0)));
    CHECK(gdl::validate(s).empty());

    std::vector<std::string> shown;
    gdl::for_each_shown(s, [&](const gdl::ShownNode& n) {
        shown.push_back(s.nodes[n.node].name + "/" + s.nodes[n.content].name);
    });
    CHECK(shown == std::vector<std::string>{"root/root", "left/proto", "right/proto"});

    std::vector<gdl::Vec3d> right;
    gdl::for_each_triangle(s, 3, gdl::Space::World,
                           [&](const gdl::Vec3d& a, const gdl::Vec3d& b, const gdl::Vec3d& c) {
                               right = {a, b, c};
                           });
    REQUIRE(right.size() == 3);
    CHECK(right[1] == gdl::Vec3d(11, 0, 0));
    const gdl::Box box = s.bounding_box();
    CHECK(box.min == gdl::Vec3d(-10, 0, 0));
    CHECK(box.max == gdl::Vec3d(11, 1, 0));
}

TEST_CASE("a switch shows its fixed level alone in its place, or every level at -1") {
    gdl::Scene s = one_file_scene();
    s.nodes.push_back(triangle_node("detailed"));  // 1
    s.nodes.push_back(triangle_node("coarse"));    // 2
    gdl::Node sw;
    sw.name = "lod";
    sw.lod_ranges = {0, 10, 100};
    sw.fixed_level = 1;
    sw.transform = translation(0, 0, 5);
    const std::uint32_t w = add_child(s, 0, sw);
    add_child(s, w, instance_of(1, "level0", gdl::Mat4d::Identity()));
    add_child(s, w, instance_of(2, "level1", gdl::Mat4d::Identity()));
    CHECK(gdl::validate(s).empty());

    std::vector<std::string> shown;
    gdl::Vec3d origin(0, 0, 0);
    gdl::for_each_shown(s, [&](const gdl::ShownNode& n) {
        shown.push_back(s.nodes[n.node].name);
        if (n.node == 5) {
            origin = n.world.block<3, 1>(0, 3);
            CHECK(n.parent == 0);  // in the switch's place
        }
    });
    CHECK(shown == std::vector<std::string>{"root", "level1"});
    CHECK(origin == gdl::Vec3d(0, 0, 5));  // the switch's transform still applies

    s.nodes[w].fixed_level = -1;
    shown.clear();
    gdl::for_each_shown(s, [&](const gdl::ShownNode& n) { shown.push_back(s.nodes[n.node].name); });
    CHECK(shown == std::vector<std::string>{"root", "lod", "level0", "level1"});
}

TEST_CASE("validate names each broken invariant and passes a sound scene") {
    gdl::Scene s = one_file_scene();
    const std::uint32_t t = add_child(s, 0, triangle_node("tri"));
    CHECK(gdl::validate(s).empty());

    SECTION("an index beyond the vertices") {
        s.nodes[t].indices[2] = 3;
        CHECK(gdl::validate(s) == std::vector<std::string>{"index below the vertex count"});
    }
    SECTION("a child whose parent is another node") {
        s.nodes[t].parent = -1;
        CHECK(gdl::validate(s) == std::vector<std::string>{"child's parent is the node"});
    }
    SECTION("a primitive reaching past its node's indices") {
        s.nodes[t].primitives[0].index_count = 6;
        const auto broken = gdl::validate(s);
        CHECK(std::find(broken.begin(), broken.end(), "primitive inside the node's indices") !=
              broken.end());
    }
    SECTION("an instance of a node in the tree, holding geometry of its own") {
        gdl::Node bad = triangle_node("bad");
        bad.instance_of = int(t);
        add_child(s, 0, bad);
        const auto broken = gdl::validate(s);
        CHECK(std::find(broken.begin(), broken.end(),
                        "an instance holds no geometry or children of its own") != broken.end());
        CHECK(std::find(broken.begin(), broken.end(), "an instanced node has no parent") !=
              broken.end());
    }
    SECTION("a switch with a range missing") {
        s.nodes[0].lod_ranges = {0};
        CHECK(gdl::validate(s) ==
              std::vector<std::string>{"a switch has a range more than levels"});
    }
    SECTION("a cycle of parents") {
        s.nodes[0].parent = int(t);
        s.nodes[t].children.push_back(0);
        s.roots.clear();
        const auto broken = gdl::validate(s);
        CHECK(std::find(broken.begin(), broken.end(), "the node tree has no cycle") !=
              broken.end());
    }
}
