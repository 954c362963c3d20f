// Sweeps: many aquasim runs over the product of worlds and option lists, run
// locally in parallel, through GNU parallel, or as a Slurm job array, and
// the report that compares them. docs/sweeps.md describes the spec and the
// result directory.
//
// Every run is one `aquasim --headless` process; the sweep only plans runs,
// starts them, and collects their summaries, so a run in a sweep is exactly
// the run a user would start by hand with the same arguments.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace gdl::experiments {

// `aquasim sweep ...` and `aquasim report ...`; argv[0] is the program and
// argv[1] may be the word `sweep` / `report` (it is skipped). They return the
// exit status (docs/sweeps.md) and print their own diagnostics.
int sweep_main(int argc, char** argv);
int report_main(int argc, char** argv);

// One world of a sweep: a set of files handed to aquasim as --terrain,
// --water and --library. No files at all means aquasim's bundled world.
struct SweepWorld {
    std::string name;
    std::vector<std::string> terrain, water, libraries;  // absolute paths
    // The files as the spec names them ("terrain=worlds/slope.gdl\n..."):
    // part of each run's identity, so a world given other files under the
    // same name gets new runs, while moving spec and worlds together keeps them.
    std::string files_as_given;
    // `start = [x, z]` or `[x, z, heading]`: each run's --start ("x,z[,h]",
    // the numbers' canonical texts); empty: aquasim's default, the origin.
    std::string start;
    // `unit = "m"`: each run's --world-unit; empty: aquasim's default, cm.
    std::string unit;
    // `up = "z"`: each run's --world-up; empty: aquasim's default, y.
    std::string up;
};

// One option of aquasim and the values the sweep takes it through, each in
// its canonical text (numbers in their shortest round-trip form), which is
// what the command line gets and what the run's seed is derived from.
struct SweepAxis {
    std::string option;  // "speed", "gait", ... (without the dashes)
    std::vector<std::string> values;
};

struct SweepSpec {
    std::string path;  // the spec file as given
    std::string name;
    std::uint64_t seed = 0;
    std::vector<SweepWorld> worlds;
    std::vector<SweepAxis> axes;  // in kSweepOptions order, only those named
    bool csv = false, plot = false, record = false, record_world = false;
};

// The options a spec may list, in the order runs are expanded and columns
// are written.
extern const std::vector<std::string> kSweepOptions;

// Reads a TOML (.toml) or JSON (.json) spec. Throws gdl::ParseError naming
// the spec's file:line (and column where known) for a syntax error, an
// unknown key or option, an empty list, a value out of range, a duplicate,
// or a world file that does not exist; gdl::Error if the file is unreadable.
SweepSpec load_sweep_spec(const std::string& path);

// One run of a sweep.
struct SweepRun {
    std::size_t index = 0;  // position in the product, 0-based (Slurm's task id)
    std::string id;         // "<world>-<12 hex digits>": stable for its parameters
    std::string world;
    std::vector<std::pair<std::string, std::string>> params;  // option -> value
    std::uint64_t seed = 0;                                   // the run's --seed
    std::vector<std::string> args;  // aquasim's arguments, without the program
                                    // and without the per-run output files
};

// The product of the spec's worlds and axes: worlds outermost, then the axes
// in kSweepOptions order, each list in the spec's order. Each run's seed and
// id come from a stable hash (FNV-1a, then a SplitMix64 finalizer) of the
// spec's seed, the world's name and files as given, and the run's option
// values, so they do not depend on where the sweep runs or which other runs
// it has.
std::vector<SweepRun> expand_sweep(const SweepSpec& spec);

}  // namespace gdl::experiments
