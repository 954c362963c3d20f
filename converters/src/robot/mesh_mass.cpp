// Volume, centre and inertia of a part's solid, by the divergence theorem:
// the solid is the signed sum of the tetrahedra each triangle of its closed
// surface makes with the origin, so a closed surface of consistent (outward,
// counter-clockwise) winding gives its own volume whatever the origin.
#include "robot_model.hpp"

#include <array>
#include <map>

namespace gdl {
namespace {

// The caps that close a surface's holes: a fan from each boundary loop's
// centre. A part's solids often do not close on their own (a cylinder whose
// end sits on another solid's face, a T-junction); capped, every edge is
// used as often in each direction, and the signed sum is a volume that no
// longer depends on the origin. Positions are welded where they are equal:
// the parser writes a vertex per facet, so equal is the same corner.
std::vector<Vec3f> caps(const std::vector<Vec3f>& triangles, std::size_t& loops) {
    std::map<std::array<float, 3>, std::uint32_t> ids;
    std::vector<Vec3f> corner;
    auto id = [&](const Vec3f& p) {
        const auto [it, added] =
            ids.emplace(std::array<float, 3>{p.x(), p.y(), p.z()}, std::uint32_t(ids.size()));
        if (added) corner.push_back(p);
        return it->second;
    };
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;  // directed, counted
    for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
        const std::uint32_t v[3] = {id(triangles[i]), id(triangles[i + 1]), id(triangles[i + 2])};
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;  // no area
        for (int k = 0; k < 3; ++k) ++edges[{v[k], v[(k + 1) % 3]}];
    }
    // The boundary: each directed edge as often as it outnumbers its reverse.
    std::map<std::uint32_t, std::vector<std::uint32_t>> out;
    for (const auto& [e, count] : edges) {
        const auto back = edges.find({e.second, e.first});
        for (int k = count - (back == edges.end() ? 0 : back->second); k > 0; --k)
            out[e.first].push_back(e.second);
    }
    std::vector<Vec3f> added;
    loops = 0;
    for (auto& [first, next] : out) {
        while (!next.empty()) {
            std::vector<std::uint32_t> loop{first};
            for (std::uint32_t v = first;;) {
                std::vector<std::uint32_t>& from = out[v];
                if (from.empty()) break;  // not a loop: left open
                v = from.back();
                from.pop_back();
                if (v == first) break;
                loop.push_back(v);
            }
            Vec3d centre = Vec3d::Zero();
            for (std::uint32_t v : loop) centre += corner[v].cast<double>();
            centre /= double(loop.size());
            for (std::size_t k = 0; k < loop.size(); ++k) {  // the reverse of a -> b
                added.push_back(corner[loop[(k + 1) % loop.size()]]);
                added.push_back(corner[loop[k]]);
                added.push_back(centre.cast<float>());
            }
            ++loops;
        }
    }
    return added;
}

}  // namespace

void measure_closed_mesh(RobotMesh& mesh) {
    std::vector<Vec3f> solid = mesh.triangles;
    const std::vector<Vec3f> added = caps(mesh.triangles, mesh.capped_loops);
    solid.insert(solid.end(), added.begin(), added.end());
    // Per tetrahedron (0, a, b, c) of signed volume v: its first moment is
    // v (a + b + c) / 4 and its second moment  v / 20 (aa' + bb' + cc' +
    // (a + b + c)(a + b + c)').
    double volume = 0;
    Vec3d first = Vec3d::Zero();
    Mat3d second = Mat3d::Zero();
    for (std::size_t i = 0; i + 2 < solid.size(); i += 3) {
        const Vec3d a = solid[i].cast<double>();
        const Vec3d b = solid[i + 1].cast<double>();
        const Vec3d c = solid[i + 2].cast<double>();
        const double v = a.dot(b.cross(c)) / 6.0;
        const Vec3d s = a + b + c;
        volume += v;
        first += v * s / 4.0;
        second += v / 20.0 *
                  (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
    mesh.volume = volume;
    // A flat part (a number plate's decal) or one wound inside out has no
    // solid to weigh. 1 cm^3 is far below any part that bears a load.
    mesh.closed = volume > 1e-6;
    if (!mesh.closed) return;
    mesh.centroid = first / volume;
    const Mat3d central = second - volume * mesh.centroid * mesh.centroid.transpose();
    mesh.unit_inertia = central.trace() * Mat3d::Identity() - central;
}

}  // namespace gdl
