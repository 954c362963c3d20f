// Articulated assemblies: a part tree of static offsets (the 1994 loader's
// pfSCS), revolute joints about local Z (pfDCS) and free placements, with
// NPSGDL2 part models hung on its frames. The text format is documented in
// docs/assembly.md; models/aquarobot/aquarobot.assembly is the Aquarobot's.
//
// Everything here uses the column-vector convention of gdl::Mat4d
// (p' = M * p) and degrees for angles, as the assembly files do.
#pragma once

#include "gdl/diagnostics.hpp"
#include "gdl/scene.hpp"
#include "gdl/scene_geometry.hpp"
#include "gdl/session.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gdl {

enum class FrameKind {
    Root,    // the assembly's world frame (exactly one, the first frame)
    Static,  // `scs`: a fixed offset from the parent
    Joint,   // `joint`: a rotation about the local Z axis by offset + angle
    Free,    // `free`: a whole matrix set at run time (robot body, foot pads)
};
const char* to_string(FrameKind);

struct AssemblyLocation {
    std::uint32_t line = 0, column = 0;  // 1-based, in the assembly file
};

struct AssemblyFrame {
    std::string name;  // instanced frames are "INSTANCE.NAME", e.g. "leg3.knee"
    FrameKind kind = FrameKind::Static;
    int parent = -1;                   // index into Assembly::frames; -1 only for the root
    Mat4d offset = Mat4d::Identity();  // Static: the offset; Free: the rest placement
    double angle_offset = 0;           // Joint: degrees added to the joint angle (thesis knee: 180)
    double rest = 0;                   // Joint: rest angle, degrees
    bool has_limits = false;           // Joint: whether [min, max] was given
    double min = 0, max = 0;           // Joint: angle limits, degrees (the offset not included)
    bool has_tilt_limit = false;       // Free: whether a `balljoint` statement names it
    double tilt_limit = 0;   // Free: the ball joint's limit, degrees of tilt from the limb
    std::vector<int> parts;  // geometry hung on this frame: indices into Assembly::parts
    std::vector<int> lods;   // ... and into Assembly::lods
    AssemblyLocation loc;
};

struct AssemblyPart {
    std::string name;
    std::string file;  // as written
    std::string path;  // resolved against the assembly file's directory
    AssemblyLocation loc;
};

// A level-of-detail switch (pfLOD): part i is drawn at viewing distances in
// [ranges[i], ranges[i+1]). parts[0] is the most detailed.
struct AssemblyLod {
    std::string name;
    std::vector<double> ranges;  // parts.size() + 1 ascending distances, model units
    std::vector<int> parts;
    AssemblyLocation loc;
};

struct Assembly {
    std::string name;
    std::string units = "cm";
    std::string file;                    // the assembly file, as opened
    std::vector<std::string> libraries;  // resolved paths of GDL2 libraries, load order
    std::vector<AssemblyPart> parts;
    std::vector<AssemblyLod> lods;
    std::vector<AssemblyFrame> frames;  // parents precede children; frames[0] is the root

    // Index of the frame, part or lod so named, or -1.
    int find_frame(std::string_view name) const;
    int find_part(std::string_view name) const;
    int find_lod(std::string_view name) const;
    // Like find_frame, but throws gdl::Error naming the frame when absent.
    int frame(std::string_view name) const;
};

// Reads an assembly file. Throws ParseError (file:line:col) for any error in
// it: bad syntax, an unknown or duplicate name, a missing part file, a lod
// whose ranges do not ascend. gdl::Error when the file cannot be opened.
Assembly read_assembly(const std::string& path);
// Whether `path` names an assembly file: its extension is .assembly, in any case.
bool is_assembly_path(const std::string& path);
// The same for text held in memory, named `name` in diagnostics; relative
// file names resolve against `base_dir`.
Assembly parse_assembly(std::string_view text, const std::string& name,
                        const std::string& base_dir = ".");

// A posture: the joint angles and free placements of every frame, indexed
// like Assembly::frames (entries of other kinds are ignored).
struct Posture {
    std::vector<double> angles;     // degrees, Joint frames
    std::vector<Mat4d> placements;  // relative to the parent, Free frames

    void set_angle(const Assembly& a, std::string_view joint, double degrees);
    double angle(const Assembly& a, std::string_view joint) const;
};

// The posture the assembly file states: joints at `rest`, free frames at
// their rest placement.
Posture rest_posture(const Assembly&);

// The frame's matrix relative to its parent in `posture`.
Mat4d local_transform(const Assembly&, const Posture&, int frame);
// Every frame's matrix relative to the root (forward kinematics).
std::vector<Mat4d> world_transforms(const Assembly&, const Posture&);

// How an assembly's scene is loaded (AssemblyScene::load, build_scene).
struct AssemblySceneOptions {
    // The level of every lod a fixed picture (a converter) shows: 0 the most
    // detailed, k the k-th (clamped), -1 every level. The scene holds all.
    int lod_level = 0;
    LoadOptions load;  // include directories, texture image reader
};

// The scene of AssemblyScene::load (gdl/assembly_scene.hpp) in `posture`,
// for a caller that poses it once: a node per frame, named like the frame,
// with Node::transform relative to its parent node; each hung part an
// instance node "FRAME:PART" of the part's one prototype; each lod a switch
// "FRAME:LOD". scene.roots holds the root frame only. Throws ParseError from
// the part models; their warnings go to `diagnostics` when given.
Scene build_scene(const Assembly&, const Posture&, const AssemblySceneOptions& = {},
                  Diagnostics* diagnostics = nullptr);

// Column-vector building blocks, as the assembly steps use them (rotation:
// gdl/scene_geometry.hpp, shared with the matrix stack).
Mat4d translation(const Vec3d& t);

}  // namespace gdl
