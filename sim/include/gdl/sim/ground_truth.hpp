// How well a placed pad sits on the true terrain: measured by dense sampling
// of the terrain under the pad, independent of the placement's own segments.
#pragma once

#include "gdl/sim/foot_placement.hpp"
#include "gdl/sim/terrain.hpp"

namespace gdl::sim {

struct PadTruth {
    bool valid = false;  // enough samples hit terrain to fit a plane
    int samples = 0;     // points on the disc
    int hits = 0;        // of them, with terrain found under/over the sole
    // penetration and gap come from the highest terrain, refined on a finer
    // grid around the three highest samples.
    double penetration_cm = 0;  // max height of terrain above the sole's plane (>= 0)
    double gap_cm = 0;          // height of the sole above the highest terrain under it (>= 0)
    double orientation_error_deg = 0;  // pad normal vs the terrain's least-squares plane
};

struct TruthOptions {
    int samples = 1024;          // >= 1000 points on the disc (a sunflower pattern)
    double reach_above_cm = 30;  // vertical segments from this far above the sole...
    double reach_below_cm = 30;  // ...to this far below it
    std::uint32_t mask = kTerrainMask;
};

PadTruth measure_pad(const TerrainQuery& terrain, const PadContact& pad,
                     const PadGeometry& geometry = {}, const TruthOptions& options = {});

}  // namespace gdl::sim
