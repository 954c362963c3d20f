#include "gdl/scene.hpp"

#include "gdl/scene_geometry.hpp"

#include <algorithm>
#include <unordered_map>

namespace gdl {

const char* to_string(PrimitiveKind k) {
    switch (k) {
    case PrimitiveKind::Polygon: return "polygon";
    case PrimitiveKind::TMesh: return "tmesh";
    case PrimitiveKind::QStrip: return "qstrip";
    case PrimitiveKind::Line: return "line";
    case PrimitiveKind::ClosedLine: return "closedline";
    }
    return "?";
}

std::uint32_t Primitive::triangle_count() const {
    switch (topology) {
    case Topology::TriangleStrip: return index_count >= 3 ? index_count - 2 : 0;
    case Topology::Triangles: return index_count / 3;
    default: return 0;
    }
}

std::vector<Group> Node::faithful_groups() const {
    std::vector<Group> out;
    for (std::uint32_t i = 0; i < primitives.size(); ++i) {
        if (out.empty() || out.back().state != primitives[i].state)
            out.push_back({primitives[i].state, {}});
        out.back().primitives.push_back(i);
    }
    return out;
}

std::vector<Group> Node::merged_groups() const {
    std::vector<Group> out;
    std::unordered_map<std::uint32_t, std::size_t> slot;
    std::size_t last = 0;  // the group of the previous primitive: runs share one
    for (std::uint32_t i = 0; i < primitives.size(); ++i) {
        const std::uint32_t state = primitives[i].state;
        if (out.empty() || out[last].state != state) {
            auto [it, fresh] = slot.emplace(state, out.size());
            if (fresh) out.push_back({state, {}});
            last = it->second;
        }
        out[last].primitives.push_back(i);
    }
    return out;
}

std::uint32_t Scene::content_of(std::uint32_t node) const {
    const int instanced = nodes[node].instance_of;
    return instanced >= 0 ? std::uint32_t(instanced) : node;
}

int Scene::fixed_level_child(std::uint32_t node) const {
    const Node& n = nodes[node];
    if (n.lod_ranges.empty() || n.fixed_level < 0 || n.children.empty()) return -1;
    return int(n.children[std::min(std::size_t(n.fixed_level), n.children.size() - 1)]);
}

Box Scene::bounding_box() const {
    Box b;
    // Each shown node's vertices through its world transform (identity but
    // in assemblies, whose joints place their parts).
    for_each_shown(*this, [&](const ShownNode& s) {
        const Node& n = nodes[s.content];
        if (s.world.isIdentity()) {
            for (const auto& p : n.positions) b.extend(p.cast<double>());
        } else {
            const Eigen::Matrix3d r = s.world.topLeftCorner<3, 3>();
            const Eigen::Vector3d t = s.world.topRightCorner<3, 1>();
            for (const auto& p : n.positions) b.extend(r * p.cast<double>() + t);
        }
    });
    return b;
}

}  // namespace gdl
