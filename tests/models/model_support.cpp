#include "model_support.hpp"

#include "gdl/imageio.hpp"
#include "gdl/scene_geometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <set>

namespace models_test {

namespace fs = std::filesystem;

std::vector<std::string> all_model_files() {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator("models"))
        if (e.is_regular_file() && e.path().extension() == ".gdl")
            out.push_back(e.path().generic_string());
    std::sort(out.begin(), out.end());
    return out;
}

bool is_library(const std::string& path) { return path == kMaterials || path == kTextures; }

gdl::LoadOptions load_options() {
    gdl::LoadOptions o;
    o.images = &gdl::osg_image_reader();
    return o;
}

std::vector<gdl::Vec3d> world_positions(const gdl::Scene& s, std::uint32_t node, bool subtree) {
    std::vector<gdl::Vec3d> out;
    bool first = true;
    gdl::for_each_shown(s, node, [&](const gdl::ShownNode& shown) {
        if (!first && !subtree) return;
        first = false;
        for (const gdl::Vec3f& p : s.nodes[shown.content].positions)
            out.push_back((shown.world * p.cast<double>().homogeneous()).head<3>());
    });
    return out;
}

int find_node(const gdl::Scene& s, const std::string& name) {
    for (std::size_t i = 0; i < s.nodes.size(); ++i)
        if (s.nodes[i].name == name) return int(i);
    return -1;
}

namespace {
std::vector<std::array<std::uint32_t, 3>> triangles(const gdl::Node& n, const gdl::Primitive& p) {
    std::vector<std::array<std::uint32_t, 3>> t;
    gdl::for_each_triangle_index(n, p, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        t.push_back({a, b, c});
    });
    return t;
}
}  // namespace

double primitive_area(const gdl::Node& n, const gdl::Primitive& p) {
    double a = 0;
    gdl::for_each_triangle(n, p, gdl::Mat4d::Identity(),
                           [&](const gdl::Vec3d& p0, const gdl::Vec3d& p1, const gdl::Vec3d& p2) {
                               a += 0.5 * (p1 - p0).cross(p2 - p0).norm();
                           });
    return a;
}

double primitive_hull_area(const gdl::Node& n, const gdl::Primitive& p) {
    std::set<std::uint32_t> ids(n.indices.begin() + p.first_index,
                                n.indices.begin() + p.first_index + p.index_count);
    std::vector<gdl::Vec3d> pts;
    for (std::uint32_t i : ids) pts.push_back(n.positions[i].cast<double>());
    if (pts.size() < 3) return 0;
    // Project onto the plane of the primitive's first triangle.
    auto tri = triangles(n, p);
    gdl::Vec3d a = n.positions[tri[0][0]].cast<double>(), b = n.positions[tri[0][1]].cast<double>(),
               c = n.positions[tri[0][2]].cast<double>();
    gdl::Vec3d normal = (b - a).cross(c - a).normalized();
    gdl::Vec3d u = (b - a).normalized(), v = normal.cross(u);
    std::vector<Eigen::Vector2d> q;
    for (const auto& x : pts) q.emplace_back((x - a).dot(u), (x - a).dot(v));
    std::sort(q.begin(), q.end(),
              [](auto& l, auto& r) { return l.x() < r.x() || (l.x() == r.x() && l.y() < r.y()); });
    auto turn = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2) {
        return (p1 - o).x() * (p2 - o).y() - (p1 - o).y() * (p2 - o).x();
    };
    std::vector<Eigen::Vector2d> h(2 * q.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {  // Andrew's monotone chain
        while (k >= 2 && turn(h[k - 2], h[k - 1], q[i]) <= 0) --k;
        h[k++] = q[i];
    }
    for (std::size_t i = q.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && turn(h[k - 2], h[k - 1], q[i]) <= 0) --k;
        h[k++] = q[i];
    }
    double area = 0;
    for (std::size_t i = 0; i + 1 < k; ++i)
        area += h[i].x() * h[i + 1].y() - h[i + 1].x() * h[i].y();
    return std::abs(area) / 2;
}

}  // namespace models_test
