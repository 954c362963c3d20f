// A recorded walk as an animated glTF 2.0 file (.glb, or .gltf + .bin).
//
// The file holds the assembly exactly as `gdl2gltf ROBOT.assembly` writes it
// (a node per frame, named like the frame, the parts hung on them as
// "FRAME:PART" nodes) plus one animation: a rotation channel for every joint
// and a translation and a rotation channel for every free frame (the robot's
// body, the foot pads), LINEAR, in seconds. Optionally the world the robot
// walked on (terrain, water) is put in the same file as further root nodes.
// Documented in docs/recording.md.
#pragma once

#include "gdl/assembly.hpp"
#include "gdl/diagnostics.hpp"
#include "gdl/image.hpp"
#include "gdl/scene.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace gdl {

// The assembly's posture at one time of the walk.
struct PostureSample {
    double time = 0;  // seconds; strictly increasing along a recording
    Posture posture;  // as gdl::rest_posture gives it: indexed like Assembly::frames
};

// A world surface given as triangles, for worlds that are not NPSGDL2 files
// (.glb, .obj terrain read by assimp): written with a plain material,
// sand-coloured for terrain, translucent blue for water.
enum class SurfaceKind { Terrain, Water };
struct TriangleSurface {
    std::string name;                    // the node's name, e.g. the file it came from
    Vec3d origin = Vec3d::Zero();        // world coordinates, model units: the node's translation
    std::vector<Vec3f> vertices;         // from `origin` (small numbers for terrain far out)
    std::vector<std::uint32_t> indices;  // three per triangle
    SurfaceKind kind = SurfaceKind::Terrain;
};

// What to put beside the robot. Scenes are the --terrain/--water NPSGDL2
// files as gdl::load_scene loaded them, written as gdl2gltf writes them.
struct RecordedWorld {
    std::vector<const Scene*> scenes;
    std::vector<TriangleSurface> surfaces;
    bool empty() const { return scenes.empty() && surfaces.empty(); }
};

// Linear-interpolation key reduction. A sample is dropped when the LINEAR
// interpolation (slerp for rotations) between the keys kept around it
// reproduces it within both tolerances; both 0 keep a key at every sample.
// Rotation keys are also never more than kMaxKeyGapDegrees apart, so a reader
// that interpolates quaternions component-wise (Blender's f-curves) stays
// within 0.04 degrees of slerp.
struct KeyReduction {
    double angle_tolerance_deg = 0;  // rotation error, degrees
    double position_tolerance = 0;   // translation error, model units (cm), before scale
};
inline constexpr double kMaxKeyGapDegrees = 30;

struct RecordingOptions {
    KeyReduction reduction;
    const RecordedWorld* world = nullptr;  // null or empty: the robot alone
    double scale = 1.0;                    // as gdl2gltf --scale
    std::string animation_name = "walk";
    // Include directories and the texture image reader for the parts and
    // the world. A null image reader: the real one (gdl_imageio).
    LoadOptions load;
};

struct RecordingReport {
    std::size_t samples = 0;
    std::size_t channels = 0;  // animation channels written
    std::size_t keys = 0;      // over all channels
    std::size_t triangles = 0;
    double duration = 0;             // seconds, last sample time minus first
    double max_angle_error_deg = 0;  // of the kept keys' interpolation at every sample
    double max_position_error = 0;   // model units
};

// Writes `samples` of `assembly` to `path` (.glb or .gltf, by extension, any
// case). Key times are the sample times less the first one, so the animation
// starts at 0. The nodes' default transforms are the first sample's pose.
// Deterministic: the same input gives the same bytes. Nothing is left at
// `path` on failure (temporary files renamed on success).
// Throws gdl::Error for bad samples (none, times not increasing, a posture
// sized for another assembly, a free placement that is not a rigid motion),
// ParseError from the part models, OutputError when the file cannot be written.
RecordingReport write_walk_recording(const Assembly& assembly,
                                     const std::vector<PostureSample>& samples,
                                     const std::string& path, const RecordingOptions& options = {},
                                     Diagnostics* diagnostics = nullptr);

// Collects a walk frame by frame (a simulation calls add() after each step)
// and writes it at the end.
class WalkRecorder {
public:
    explicit WalkRecorder(const Assembly& assembly) : assembly_(assembly) {}
    void add(double time, const Posture& posture) { samples_.push_back({time, posture}); }
    const std::vector<PostureSample>& samples() const { return samples_; }
    RecordingReport write(const std::string& path, const RecordingOptions& options = {},
                          Diagnostics* diagnostics = nullptr) const {
        return write_walk_recording(assembly_, samples_, path, options, diagnostics);
    }

private:
    const Assembly& assembly_;
    std::vector<PostureSample> samples_;
};

}  // namespace gdl

namespace gdl {

// Reads a walk from a posture file (JSON; docs/recording.md):
//   {"samples": [{"t": 0.0,
//                 "joints": {"leg1.knee": 86.46, ...},            // degrees
//                 "free": {"body": {"translation": [0, 0, -102],   // cm, parent's axes
//                                   "rotation": [0, 0, 0, 1]}}},   // x y z w
//                ...]}
// What a sample leaves out keeps the assembly's rest value (for a free frame:
// its rest translation or rotation). Throws ParseError at the file's
// line:col for bad JSON syntax; gdl::Error naming the file, the sample and
// the key for an unknown frame, a frame of the wrong kind, a value of the
// wrong type, or a file that cannot be read.
std::vector<PostureSample> read_posture_samples(const Assembly& assembly, const std::string& path);

}  // namespace gdl
