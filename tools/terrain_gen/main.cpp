// gdl_terrain_gen: writes a large synthetic terrain as NPSGDL2 and/or OBJ.
// Reads the options into gdl::TerrainSettings and calls gdl::write_terrain.
#include "terrain_writer.hpp"

#include "gdl/command_line.hpp"

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
    gdl::TerrainSettings s;
    std::uint64_t triangles = 0;
    std::string mesh = "tmesh";
    CLI::App app{
        "gdl_terrain_gen: a synthetic heightfield terrain as NPSGDL2 (polygons, tmesh\n"
        "strips, or quads with face normals) and as OBJ with the same vertices and\n"
        "diagonals, for the benchmarks.\n"
        "Exit codes: 0 success, 1 usage error, 3 an output could not be written,\n"
        "4 internal error."};
    app.add_option("-o,--gdl", s.gdl_path, "NPSGDL2 output file");
    app.add_option("--obj", s.obj_path, "OBJ output file");
    app.add_option("-t,--triangles", triangles, "about this many triangles (overrides --cells)");
    app.add_option("-c,--cells", s.cells, "grid cells per side (2 x cells^2 triangles)")
        ->check(CLI::PositiveNumber);
    app.add_option("--mesh", mesh,
                   "polygons (polygon 3), tmesh (a strip a row) or quads (polygon 4 normal, "
                   "a cell each)")
        ->check(CLI::IsMember({"polygons", "tmesh", "quads"}));
    app.add_flag("-n,--vertex-normals", s.vertex_normals, "write per-vertex normals");
    app.add_option("--size", s.size, "side length in cm")->check(CLI::PositiveNumber);
    app.add_option("--amplitude", s.amplitude, "peak height in cm");
    app.add_option("--seed", s.seed, "seed of the waves' phases");
    app.add_option("--material", s.material, "material to set (defined in materials.gdl)");
    app.add_option("--texture", s.texture,
                   "texture to set with a 1 m texgen (from textures.gdl); the OBJ gets the same "
                   "coordinates (vt)");
    app.callback([&] {
        if (s.gdl_path.empty() && s.obj_path.empty())
            throw CLI::ValidationError("give --gdl and/or --obj");
        if (mesh == "quads" && s.vertex_normals)
            throw CLI::ValidationError(
                "--vertex-normals does not apply to --mesh quads (each quad has its face normal)");
    });
    return gdl::run_tool("gdl_terrain_gen", app, argc, argv, [&] {
        if (triangles)
            s.cells = std::uint32_t(std::max(1.0, std::round(std::sqrt(triangles / 2.0))));
        s.mesh = mesh == "polygons" ? gdl::TerrainMesh::Polygons
                 : mesh == "quads"  ? gdl::TerrainMesh::Quads
                                    : gdl::TerrainMesh::TMesh;
        const gdl::TerrainReport r = gdl::write_terrain(s);
        std::printf("%llu triangles, %llu vertices; gdl %llu bytes, obj %llu bytes\n",
                    (unsigned long long)r.triangles, (unsigned long long)r.vertices,
                    (unsigned long long)r.gdl_bytes, (unsigned long long)r.obj_bytes);
        return gdl::ExitCode::Ok;
    });
}
