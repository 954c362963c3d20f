// The world's terrain as MuJoCo sees it: a height field sampled from the
// world's own triangles by vertical ray queries (World::ground_below, the
// terrain mask; water surfaces are not ground). A height field rather than
// meshes because MuJoCo collides a mesh as its convex hull: a terrain mesh
// would have to be cut into thousands of convex pieces, while an hfield is
// MuJoCo's own terrain, collided cell by cell. It cannot hold an overhang:
// the highest surface at each (x, z) is the ground.
#pragma once

#include "gdl/sim/world.hpp"

#include <string>
#include <vector>

namespace gdl::physics {

// Cells of this size (cm) unless the terrain is so large that a side would
// need more than kMaxFieldSide samples; then the cells grow to fit. A pad,
// 45 cm across, stands on about 4 x 4 cells, each two triangles MuJoCo
// collides one by one: at 5 cm cells the walk ran at 0.8x real time.
constexpr double kFieldCellCm = 10;
constexpr int kMaxFieldSide = 1024;
// Where the world has no ground (past its edge, a hole), the field lies this
// far below the lowest ground, so that nothing stands there.
constexpr double kFieldHoleDepthCm = 100;

// Samples on a regular grid in MuJoCo's axes (Z up, metres): column c at
// MuJoCo x = x0 + c * cell, row r at MuJoCo y = y0 + r * cell (world
// x = 100 x, world z = -100 y, as the MJCF's quarter turn puts them).
struct TerrainField {
    int rows = 0, cols = 0;
    double x0_m = 0, y0_m = 0, cell_m = 0;
    std::vector<double> height_m;  // rows * cols, row-major; MuJoCo z (the world's y / 100)
    double min_m = 0, max_m = 0;   // over height_m
    int holes = 0;                 // samples without ground
};

// Throws gdl::Error when the world has no terrain triangles.
TerrainField sample_terrain(const sim::World& world, double cell_cm = kFieldCellCm);

// One height everywhere and no holes: MuJoCo's plane does for it.
bool is_flat(const TerrainField& field);

// The height field's extent, half-sizes and elevation as MuJoCo's <hfield
// size> wants them: "rx ry elevation base".
std::string hfield_size(const TerrainField& field);

// `mjcf`, the text gdl2gltf writes, with its floor plane replaced by the
// field: an <hfield> asset named "terrain" and a geom of the floor's contact
// attributes; a flat field keeps the plane, at its height. Throws gdl::Error
// when the text has no floor plane.
std::string mjcf_with_terrain(const std::string& mjcf, const TerrainField& field);

}  // namespace gdl::physics
