// What a glTF file animates, for the writer: key times and values laid out
// as glTF wants them, addressed by ExportModel node. walk_recording.cpp fills
// it; gltf_writer.cpp streams it into the BIN chunk after the meshes.
#pragma once

#include "gdl/export_model.hpp"

#include <map>
#include <string>
#include <vector>

namespace gdl {

enum class AnimatedPath { Translation, Rotation };

struct GltfTrack {
    std::uint32_t node = 0;  // ExportModel::nodes index
    AnimatedPath path = AnimatedPath::Rotation;
    std::size_t times = 0;      // GltfAnimation::times index (tracks may share one)
    std::vector<float> values;  // per key: x y z (scaled) or a unit quaternion x y z w
};

// A node's transform as glTF's translation and rotation: an animated node
// may not carry a matrix.
struct GltfPose {
    Vec3d translation{0, 0, 0};  // scaled
    Vec4d rotation{0, 0, 0, 1};  // x y z w
};

struct GltfAnimation {
    std::string name;
    std::vector<std::vector<float>> times;    // seconds, strictly increasing
    std::vector<GltfTrack> tracks;            // one sampler and one channel each, LINEAR
    std::map<std::uint32_t, GltfPose> poses;  // every animated node: its pose at rest
};

}  // namespace gdl
