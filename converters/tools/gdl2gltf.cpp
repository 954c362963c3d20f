// gdl2gltf: NPSGDL2 models to glTF 2.0, OBJ and the formats assimp exports.
// Reads the options into gdl::Settings and calls gdl::convert.
#include "gdl/command_line.hpp"
#include "gdl/convert.hpp"

int main(int argc, char** argv) {
    // No gdl::use_huge_pages: the parser asks for huge pages for the node
    // arrays itself, and starting again would cost more than it saves on
    // most files (bench/README.md, "The polygon form on 2 cores").
    gdl::Settings s;
    CLI::App app{
        "gdl2gltf: converts NPSGDL2 models to glTF 2.0 (.glb, .gltf + .bin), OBJ/MTL, or\n"
        "through assimp to fbx, dae, stl, ply, 3mf, x3d.\n\n"
        "  gdl2gltf INPUT.gdl -o OUTPUT.(glb|gltf|obj|...) [-I DIR]... [--library FILE]...\n"
        "  gdl2gltf ROBOT.assembly -o OUTPUT.glb\n"
        "  gdl2gltf ROBOT.assembly -o robot.urdf | robot.xml   (URDF, or MJCF for MuJoCo;\n"
        "      SI units, Z up, meshes in the folder robot/)\n"
        "  gdl2gltf DIR_OR_FILES... -o OUTDIR/ [--format glb] [--jobs N]\n"
        "  gdl2gltf DIR_OR_FILES... -o OUTDIR/ --emit-jobs JOBS.txt   (then: parallel < JOBS.txt)\n"
        "  gdl2gltf ROBOT.assembly --animate WALK.json -o WALK.glb [--world TERRAIN.gdl]...\n\n"
        "An .assembly file (docs/assembly.md) converts in its rest posture into one\n"
        "model whose node tree is its frame tree (a node per joint); it names its own\n"
        "libraries. Batch mode converts every .gdl and .assembly file it finds.\n",
        "gdl2gltf"};
    app.add_option("inputs", s.inputs,
                   "NPSGDL2 or .assembly files, or directories to convert whole")
        ->required();
    app.add_option("-o,--output", s.output,
                   "output file (format from its extension), or a directory (batch mode)")
        ->required();
    app.add_option("--format", s.format,
                   "glb, gltf, obj, fbx, dae, stl, ply, 3mf, x3d, or for an .assembly urdf or xml "
                   "(MJCF) (batch default: glb)");
    gdl::add_include_option(app, s.include_dirs);
    app.add_option("--library", s.libraries,
                   "definition file (materials, textures) loaded before each input")
        ->allow_extra_args(false);
    app.add_flag("--keep-order", s.keep_order,
                 "keep the 1994 grouping: one primitive per state run (default: one per "
                 "material)");
    app.add_option("--scale", s.scale, "scale factor, e.g. 0.01 for centimetres to metres")
        ->check(CLI::PositiveNumber);
    app.add_option("--unit", s.unit,
                   "the input's length unit (m, cm, mm, km, in, ft): the output is written in "
                   "metres (default: the numbers kept, and a glTF says its unit is unknown)");
    app.add_option("-j,--jobs", s.jobs, "parallel conversions in batch mode (default: all cores)");
    app.add_flag("--werror", s.werror, "treat warnings as errors (no output, exit 2)");
    app.add_flag("-q,--quiet", s.quiet, "print errors only");
    app.add_option("--max-warnings", s.max_warnings,
                   "print at most this many warnings per file (0: all; all are counted)")
        ->capture_default_str();
    app.add_option("--emit-jobs", s.emit_jobs,
                   "batch mode: write one gdl2gltf command line per file to FILE ('-': stdout), "
                   "for GNU parallel or a Slurm array, instead of converting");
    app.add_flag("--skip-empty", s.skip_empty,
                 "a file without geometry writes nothing (batch mode always skips it)");
    app.add_option("--animate", s.animate,
                   "record the .assembly input animated by this posture file (JSON, "
                   "docs/recording.md) as .glb/.gltf");
    app.add_option("--world", s.world,
                   "with --animate: an NPSGDL2 file put beside the robot (terrain, water), "
                   "loaded after the --library files")
        ->allow_extra_args(false);
    app.add_option("--angle-tolerance", s.angle_tolerance,
                   "with --animate: drop keys that interpolation reproduces within DEG degrees "
                   "(default 0: a key at every sample)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--position-tolerance", s.position_tolerance,
                   "with --animate: drop keys that interpolation reproduces within this "
                   "distance, model units (default 0)")
        ->check(CLI::NonNegativeNumber);
    bool no_progress = false;
    app.add_flag("--no-progress", no_progress, "no progress bar in batch mode");
    app.footer(
        "Exit codes:\n"
        "  0  success (warnings do not change it unless --werror)\n"
        "  1  usage error: bad options or arguments\n"
        "  2  input error: a file could not be read or has an error; in batch mode,\n"
        "     at least one file failed (the others are still converted)\n"
        "  3  output error: a file could not be written\n"
        "  4  internal error (a bug; please report it)\n"
        "On any error no output file is left behind: files are written to temporaries\n"
        "beside the output and renamed when complete.");
    return gdl::run_tool("gdl2gltf", app, argc, argv, [&] {
        s.progress = !no_progress;
        return gdl::convert(s);
    });
}
