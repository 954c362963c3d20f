// What `gdlinfo` reports about a loaded scene: the questions a user asks
// first about a model file.
#pragma once

#include "gdl/diagnostics.hpp"
#include "gdl/scene.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gdl {

struct SceneInfo {
    std::array<std::uint64_t, 5> primitives{};  // by PrimitiveKind
    std::uint64_t primitive_total = 0;
    std::uint64_t source_vertices = 0;  // vertex counts as written in the files
    std::uint64_t vertices = 0;         // in the scene model (after flat-normal splitting)
    std::uint64_t triangles = 0;
    std::uint64_t line_segments = 0;
    std::uint64_t groups_faithful = 0;  // one per state run (the 1994 loader)
    std::uint64_t groups_merged = 0;    // identical states merged
    std::uint64_t nodes = 0;
    std::vector<std::string> materials_used;  // names; setcolor ones as "setcolor(r g b a)"
    std::vector<std::string> textures_used;
    std::uint64_t lights = 0;
    Box bounds;
    std::vector<std::string> files;
};

SceneInfo summarize(const Scene& scene);
// `warnings` as kept by Diagnostics::all(); `not_listed`: warnings reported
// but not kept (Diagnostics::dropped()), counted in the total.
std::string to_text(const SceneInfo& info, const std::vector<Diagnostic>& warnings,
                    std::size_t not_listed = 0);
std::string to_json(const SceneInfo& info, const std::vector<Diagnostic>& warnings,
                    std::size_t not_listed = 0);

}  // namespace gdl
