// gdl2gltf as a library: NPSGDL2 models to glTF 2.0 (.glb, .gltf + .bin),
// OBJ/MTL, and the formats assimp exports (fbx, dae, stl, ply, 3mf, x3d).
#pragma once

#include "gdl/diagnostics.hpp"
#include "gdl/exit_code.hpp"
#include "gdl/export_model.hpp"
#include "gdl/output_file.hpp"  // OutputError: every writer's failure
#include "gdl/scene.hpp"

#include <string>
#include <vector>

namespace gdl {

// Urdf and Mjcf (".xml") describe an assembly as a robot (converters/README.md,
// "URDF and MJCF"); the others write any model.
enum class OutputFormat { Glb, Gltf, Obj, Fbx, Collada, Stl, Ply, ThreeMf, X3d, Urdf, Mjcf };
// Whether `format` describes a robot (URDF, MJCF): only an assembly can be one.
bool is_robot_format(OutputFormat format);

// "glb", "gltf", "obj", "fbx", "dae", "stl", "ply", "3mf", "x3d", "urdf",
// "xml" or "mjcf" (MJCF; any case).
// Throws gdl::Error for any other name.
OutputFormat format_from_name(const std::string& name);
// The format of an output path, by its extension; throws gdl::Error if unknown.
OutputFormat format_from_path(const std::string& path);
const char* extension_of(OutputFormat);  // without the dot

// Writes `model` to `path`. Textures go into a .glb, beside other formats as
// `<stem>_<texture>.png`. Throws OutputError.
void write_model(const ExportModel& model, const std::string& path, OutputFormat format);

struct Settings {
    std::vector<std::string> inputs;  // .gdl files, or directories (batch)
    std::string output;               // a file, or a directory for batch mode
    std::string format;               // empty: from the output's extension (batch: glb)
    std::vector<std::string> include_dirs;
    std::vector<std::string> libraries;  // loaded before each input
    bool keep_order = false;
    double scale = 1.0;
    // The input's length unit (gdl/length_unit.hpp: m, cm, mm, ...). Given, a
    // glTF is written in metres; empty: the numbers are kept as written and
    // asset.extras.gdl.unit says "unknown".
    std::string unit;
    unsigned jobs = 0;  // batch workers; 0: one per core
    bool werror = false;
    std::size_t max_warnings = 20;  // printed per input file; 0: all (all are counted)
    bool quiet = false;             // no warnings, no progress, no summary
    bool progress = true;           // a progress bar, when stderr is a terminal
    // Single-file mode: a file without geometry writes nothing and is not an
    // error, as in batch mode (the job lines of emit_jobs use it).
    bool skip_empty = false;
    // Batch mode: write one gdl2gltf command line per input file to this file
    // ("-": standard output), for GNU parallel or a Slurm array, instead of
    // converting. Running every line gives the same files as the batch.
    std::string emit_jobs;

    // A recorded walk (docs/recording.md): the one .assembly input animated
    // by this posture file (JSON), written as .glb or .gltf.
    std::string animate;
    std::vector<std::string> world;  // NPSGDL2 files beside the robot, after `libraries`
    double angle_tolerance = 0;      // key reduction, degrees; 0: a key at every sample
    double position_tolerance = 0;   // key reduction, model units; 0: a key at every sample
};

// Runs a conversion as the command line asked for it; prints diagnostics to
// stderr. Batch mode: BadInput if any input failed, else OutputFailed if any
// output did. Throws only on a bug (gdl::run_tool makes that Internal).
ExitCode convert(const Settings& settings);

}  // namespace gdl
