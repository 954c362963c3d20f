// Large synthetic terrains for the benchmarks: one heightfield written as
// NPSGDL2 (triangles as `polygon 3`, one `tmesh` strip per row, or each cell
// a `polygon 4` with its face normal, as 1990s terrain files were written)
// and, from the same vertices and the same diagonals, as Wavefront OBJ.
#pragma once

#include <cstdint>
#include <string>

namespace gdl {

enum class TerrainMesh { Polygons, TMesh, Quads };

struct TerrainSettings {
    std::uint32_t cells = 1000;  // per side: 2 * cells^2 triangles
    double size = 10000;         // side length, centimetres (GDL units)
    double amplitude = 20;       // peak height, cm (the foot's reach)
    std::uint32_t seed = 1994;   // picks the waves' phases
    TerrainMesh mesh = TerrainMesh::TMesh;
    bool vertex_normals = false;  // not with Quads: each has its face normal
    std::string material;         // `setmaterial` it (from materials.gdl) when set
    std::string texture;          // `settexture` + texgen 1 m tiles when set (the OBJ: vt)
    std::string texenv = "modulate_env";
    std::string gdl_path;  // empty: no GDL output
    std::string obj_path;  // empty: no OBJ output
};

struct TerrainReport {
    std::uint64_t triangles = 0, vertices = 0;
    std::uint64_t gdl_bytes = 0, obj_bytes = 0;
};

// Writes the requested files (each through a gdl::OutputFile: a temporary
// renamed into place). Throws gdl::OutputError when one cannot be written
// (nothing is left at its path), gdl::UsageError for no cells or no size.
TerrainReport write_terrain(const TerrainSettings&);

}  // namespace gdl
