// A live assembly scene: an Assembly loaded once into one Scene whose
// posture changes in place. The viewer and the simulation pose it many times
// a second; the converters export it in one posture.
//
// The scene holds, besides the part models' own nodes (each part loaded
// once, a prototype: Node::instance_of), one node per frame named like the
// frame, its transform relative to its parent frame's node; under it each
// hung part as an instance node "FRAME:PART" and each hung lod as a switch
// node "FRAME:LOD" (Node::lod_ranges) whose children are instances of its
// levels' parts. scene().roots holds the root frame's node only.
#pragma once

#include "gdl/assembly.hpp"
#include "gdl/diagnostics.hpp"
#include "gdl/scene.hpp"

#include <cstdint>
#include <vector>

namespace gdl {

// One lod hung on one frame, as it stands in the scene.
struct LodSwitch {
    int frame = -1;                     // Assembly::frames index it hangs on
    int lod = -1;                       // Assembly::lods index
    std::uint32_t node = 0;             // the switch node in scene()
    std::vector<double> ranges;         // levels.size() + 1 ascending distances, model units
    std::vector<std::uint32_t> levels;  // the levels' instance nodes, most detailed first
};

class AssemblyScene {
public:
    // Loads the assembly's libraries, then each part once, through one
    // gdl::Session, and builds the scene in the rest posture. Every lod
    // keeps all its levels; options.lod_level sets the Node::fixed_level of
    // every switch (clamped to its last level; -1: all levels shown), the
    // level a converter exports. Throws ParseError from the part models;
    // their warnings go to `diagnostics` when given.
    static AssemblyScene load(const Assembly&, const AssemblySceneOptions& = {},
                              Diagnostics* diagnostics = nullptr);

    const Assembly& assembly() const { return assembly_; }
    const Scene& scene() const { return scene_; }
    // The scene node of frame `frame`, and the frame of node `node` (-1 for
    // the part models' nodes, instances and switches).
    int node_of_frame(int frame) const;
    int frame_of_node(int node) const;
    // The prototype node holding part `part`'s geometry.
    int node_of_part(int part) const;
    const std::vector<LodSwitch>& lods() const { return lods_; }

    // Poses the assembly: only the joint and free frames' node transforms
    // and the frames' world transforms change; nothing is loaded, copied or
    // allocated. Throws gdl::Error when the posture is not as long as the
    // assembly's frames.
    void set_posture(const Posture&);
    const Posture& posture() const { return posture_; }
    // Frame `frame`'s transform relative to the root frame in the current
    // posture (as world_transforms(assembly(), posture())[frame]).
    const Mat4d& world_transform(int frame) const;

private:
    AssemblyScene() = default;
    Assembly assembly_;
    Scene scene_;
    Posture posture_;
    std::vector<std::uint32_t> frame_node_;  // by frame
    std::vector<int> node_frame_;            // by node
    std::vector<std::uint32_t> part_node_;   // by part
    std::vector<LodSwitch> lods_;
    std::vector<Mat4d> world_;  // by frame
};

}  // namespace gdl
