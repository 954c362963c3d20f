#include "gdl/info.hpp"

#include "gdl/scene_geometry.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

namespace gdl {

namespace {
std::string material_label(const Material& m) {
    if (!m.from_setcolor) return m.name;
    char buf[96];
    std::snprintf(buf, sizeof buf, "setcolor(%g %g %g %g)", double(m.diffuse.x()),
                  double(m.diffuse.y()), double(m.diffuse.z()), double(m.alpha));
    return buf;
}
}  // namespace

SceneInfo summarize(const Scene& scene) {
    SceneInfo info;
    std::set<int> mats, texs;
    // What a fixed picture shows: an assembly's part counts once for each
    // frame it hangs on, and only its lods' fixed levels count.
    for_each_shown(scene, [&](const ShownNode& shown) {
        const Node& n = scene.nodes[shown.content];
        ++info.nodes;
        info.vertices += n.positions.size();
        info.groups_faithful += n.faithful_groups().size();
        info.groups_merged += n.merged_groups().size();
        info.lights += n.lights.size();
        for (const auto& p : n.primitives) {
            ++info.primitives[std::size_t(p.kind)];
            ++info.primitive_total;
            info.source_vertices += p.source_vertices;
            info.triangles += p.triangle_count();
            if (p.topology == Topology::LineStrip) info.line_segments += p.index_count - 1;
            if (p.topology == Topology::LineLoop) info.line_segments += p.index_count;
            const State& s = scene.states[p.state];
            if (s.material >= 0) mats.insert(s.material);
            if (s.textured()) texs.insert(s.texture);
        }
    });
    std::set<std::string> names;
    for (int m : mats) names.insert(material_label(scene.materials[std::size_t(m)]));
    info.materials_used.assign(names.begin(), names.end());
    names.clear();
    for (int t : texs) names.insert(scene.textures[std::size_t(t)].name);
    info.textures_used.assign(names.begin(), names.end());
    info.bounds = scene.bounding_box();
    info.files = scene.files;
    return info;
}

std::string to_text(const SceneInfo& i, const std::vector<Diagnostic>& warnings,
                    std::size_t not_listed) {
    std::ostringstream o;
    o << "files:       " << i.files.size() << "\n";
    o << "primitives:  " << i.primitive_total << " (polygon " << i.primitives[0] << ", tmesh "
      << i.primitives[1] << ", qstrip " << i.primitives[2] << ", line " << i.primitives[3]
      << ", closedline " << i.primitives[4] << ")\n";
    o << "vertices:    " << i.source_vertices << " in the files, " << i.vertices
      << " in the model\n";
    o << "triangles:   " << i.triangles << "\n";
    o << "lines:       " << i.line_segments << " segments\n";
    o << "groups:      " << i.groups_faithful << " faithful (one per state run), "
      << i.groups_merged << " merged\n";
    o << "materials:   " << i.materials_used.size();
    for (std::size_t k = 0; k < i.materials_used.size(); ++k)
        o << (k ? ", " : " (") << i.materials_used[k]
          << (k + 1 == i.materials_used.size() ? ")" : "");
    o << "\ntextures:    " << i.textures_used.size();
    for (std::size_t k = 0; k < i.textures_used.size(); ++k)
        o << (k ? ", " : " (") << i.textures_used[k]
          << (k + 1 == i.textures_used.size() ? ")" : "");
    o << "\nlights:      " << i.lights << "\n";
    o << "bounds:      ";
    if (i.bounds.empty())
        o << "empty\n";
    else {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%g %g %g .. %g %g %g", i.bounds.min.x(), i.bounds.min.y(),
                      i.bounds.min.z(), i.bounds.max.x(), i.bounds.max.y(), i.bounds.max.z());
        o << buf << "\n";
    }
    std::size_t nw =
        std::size_t(std::count_if(warnings.begin(), warnings.end(), [](const Diagnostic& d) {
            return d.severity == Severity::Warning;
        }));
    o << "warnings:    " << nw + not_listed << "\n";
    return o.str();
}

std::string to_json(const SceneInfo& i, const std::vector<Diagnostic>& warnings,
                    std::size_t not_listed) {
    nlohmann::ordered_json j;
    j["files"] = i.files;
    nlohmann::ordered_json prims;
    static const char* kinds[] = {"polygon", "tmesh", "qstrip", "line", "closedline"};
    for (std::size_t k = 0; k < 5; ++k) prims[kinds[k]] = i.primitives[k];
    prims["total"] = i.primitive_total;
    j["primitives"] = prims;
    j["source_vertices"] = i.source_vertices;
    j["vertices"] = i.vertices;
    j["triangles"] = i.triangles;
    j["line_segments"] = i.line_segments;
    j["groups"] = {{"faithful", i.groups_faithful}, {"merged", i.groups_merged}};
    j["nodes"] = i.nodes;
    j["materials"] = i.materials_used;
    j["textures"] = i.textures_used;
    j["lights"] = i.lights;
    if (i.bounds.empty())
        j["bounds"] = nullptr;
    else
        j["bounds"] = {{"min", {i.bounds.min.x(), i.bounds.min.y(), i.bounds.min.z()}},
                       {"max", {i.bounds.max.x(), i.bounds.max.y(), i.bounds.max.z()}}};
    auto arr = nlohmann::ordered_json::array();
    for (const auto& d : warnings) {
        if (d.severity != Severity::Warning) continue;
        arr.push_back(
            {{"file", d.file}, {"line", d.line}, {"column", d.column}, {"message", d.message}});
    }
    j["warning_count"] = arr.size() + not_listed;
    j["warnings"] = arr;  // the first Diagnostics::kKept
    // File names are bytes (old archives hold Latin-1 names); JSON is UTF-8.
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace gdl
