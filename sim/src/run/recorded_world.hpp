// The simulation's world as aquasim --record-world puts it in a recording
// (docs/recording.md): each --terrain NPSGDL2 file as its scene (materials,
// textures, node names as gdl2gltf writes them), every other file (.glb,
// .gltf, .obj terrain, and every --water file, all of whose triangles are
// water) as the triangle surfaces the simulation walks on.
#pragma once

#include "gdl/sim/simulation.hpp"
#include "gdl/walk_recording.hpp"

#include <memory>
#include <vector>

namespace gdl::sim {

class RecordedWorldFiles {
public:
    // Loads the --terrain .gdl files again (after the libraries); throws
    // what gdl::load_scene throws.
    explicit RecordedWorldFiles(const Simulation& sim);
    const gdl::RecordedWorld& world() const { return world_; }

private:
    std::vector<std::unique_ptr<gdl::Scene>> scenes_;
    gdl::RecordedWorld world_;
};

}  // namespace gdl::sim
