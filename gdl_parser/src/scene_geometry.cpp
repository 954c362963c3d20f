#include "gdl/scene_geometry.hpp"

#include <cmath>

namespace gdl {

Vec3d grid_point(const Vec3d& p, double grid) {
    return p.unaryExpr(
        [grid](double c) { return std::isfinite(c) ? std::round(c / grid) * grid : 0.0; });
}

Mat4d rotation(int axis, double degrees) {
    double r = std::fmod(degrees, 360.0);
    if (r < 0) r += 360.0;
    double c, s;
    if (r == 0)
        c = 1, s = 0;
    else if (r == 90)
        c = 0, s = 1;
    else if (r == 180)
        c = -1, s = 0;
    else if (r == 270)
        c = 0, s = -1;
    else {
        const double rad = degrees * M_PI / 180.0;
        c = std::cos(rad);
        s = std::sin(rad);
    }
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the plane it turns: y->z, z->x, x->y
    Mat4d m = Mat4d::Identity();
    m(i, i) = c;
    m(i, j) = -s;
    m(j, i) = s;
    m(j, j) = c;
    return m;
}

Mat4d world_transform(const Scene& scene, std::uint32_t node) {
    const Node& n = scene.nodes[node];
    const Mat4d chain = compose_to_root(
        n.transform, n.parent, [&](int i) { return scene.nodes[std::size_t(i)].parent; },
        [&](int i) -> const Mat4d& { return scene.nodes[std::size_t(i)].transform; });
    const std::uint32_t content = scene.content_of(node);
    if (content == node) return chain;
    return compose(chain, scene.nodes[content].transform);
}

namespace {

template <typename Vec>
bool in_range(int i, const Vec& v) {
    return i >= -1 && (i < 0 || std::size_t(i) < v.size());
}

// Collects the broken invariants of one scene, each named once.
class Checker {
public:
    explicit Checker(const Scene& scene) : s_(scene) {}

    std::vector<std::string> run() {
        for (const State& st : s_.states) {
            check(in_range(st.material, s_.materials), "state material in range");
            check(in_range(st.texture, s_.textures), "state texture in range");
            check(in_range(st.texenv, s_.texenvs), "state texenv in range");
        }
        for (std::uint32_t r : s_.roots) {
            check(r < s_.nodes.size(), "root in range");
            if (r < s_.nodes.size()) check(s_.nodes[r].parent < 0, "a root has no parent");
        }
        for (std::size_t k = 0; k < s_.nodes.size(); ++k) node(k);
        return std::move(problems_);
    }

private:
    void check(bool ok, const char* what) {
        if (ok) return;
        for (const std::string& p : problems_)
            if (p == what) return;
        problems_.emplace_back(what);
    }

    void node(std::size_t k) {
        const Node& n = s_.nodes[k];
        const std::size_t nv = n.positions.size();
        check(n.normals.size() == nv, "one normal per position");
        check(n.texcoords.empty() || n.texcoords.size() == nv, "texcoords empty or per position");
        check(n.colors.empty() || n.colors.size() == nv, "colors empty or per position");
        check(n.file < s_.files.size(), "node file in range");
        for (std::uint32_t i : n.indices) check(i < nv, "index below the vertex count");
        for (std::uint32_t c : n.children) {
            check(c < s_.nodes.size(), "child in range");
            if (c < s_.nodes.size())
                check(s_.nodes[c].parent == int(k), "child's parent is the node");
        }
        check(n.parent < int(s_.nodes.size()), "parent in range");
        // A chain longer than the node count has a cycle, where every walk
        // up or down the tree would never end.
        std::size_t steps = 0;
        for (int p = n.parent;
             p >= 0 && std::size_t(p) < s_.nodes.size() && steps <= s_.nodes.size();
             p = s_.nodes[std::size_t(p)].parent)
            ++steps;
        check(steps <= s_.nodes.size(), "the node tree has no cycle");
        for (int l : n.lights) check(l >= 0 && std::size_t(l) < s_.lights.size(), "light in range");
        check(in_range(n.light_model, s_.light_models), "light model in range");
        for (const Primitive& p : n.primitives) primitive(n, p);
        if (n.instance_of >= 0) instance(n);
        if (!n.lod_ranges.empty()) {
            check(n.lod_ranges.size() == n.children.size() + 1,
                  "a switch has a range more than levels");
            for (std::size_t i = 1; i < n.lod_ranges.size(); ++i)
                check(n.lod_ranges[i - 1] < n.lod_ranges[i], "a switch's ranges ascend");
            check(n.fixed_level >= -1 && n.fixed_level < int(n.children.size()),
                  "a switch's fixed level is one of its levels");
        }
    }

    void primitive(const Node& n, const Primitive& p) {
        check(std::size_t(p.first_index) + p.index_count <= n.indices.size(),
              "primitive inside the node's indices");
        check(p.state < s_.states.size(), "primitive state in range");
        check(p.loc.file < s_.files.size(), "primitive file in range");
        check(p.loc.line >= 1 && p.loc.column >= 1, "primitive has a source position");
        if (p.topology == Topology::Triangles)
            check(p.index_count % 3 == 0, "a triangle list holds whole triangles");
        if (p.has_texcoords) check(!n.texcoords.empty(), "textured primitive has texcoords");
        if (p.has_colors) check(!n.colors.empty(), "coloured primitive has colors");
    }

    void instance(const Node& n) {
        check(std::size_t(n.instance_of) < s_.nodes.size(), "instanced node in range");
        check(n.positions.empty() && n.primitives.empty() && n.children.empty(),
              "an instance holds no geometry or children of its own");
        if (std::size_t(n.instance_of) >= s_.nodes.size()) return;
        const Node& proto = s_.nodes[std::size_t(n.instance_of)];
        check(proto.instance_of < 0, "an instanced node is no instance");
        check(proto.parent < 0, "an instanced node has no parent");
        bool root = false;
        for (std::uint32_t r : s_.roots) root = root || r == std::uint32_t(n.instance_of);
        check(!root, "an instanced node is no root");
    }

    const Scene& s_;
    std::vector<std::string> problems_;
};

}  // namespace

std::vector<std::string> validate(const Scene& scene) { return Checker(scene).run(); }

}  // namespace gdl
