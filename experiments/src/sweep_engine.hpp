// The parts of `aquasim sweep` behind its options: the plan a sweep directory
// holds, one run as a process, the local pool, the job lists for GNU parallel
// and Slurm, and the collection into results.csv.
//
// A sweep directory:
//   plan.json            the runs (ids, parameters, arguments), the aquasim binary
//   runs/ID.json         a finished run's summary (renamed into place when whole)
//   runs/ID.error.json   a failed run: exit status and the end of its output
//   logs/ID.log          each run's standard output and error
//   results.csv          a row per run: parameters, status, every summary figure
//   slurm/               the job-array script and the tasks' output (--slurm)
#pragma once

#include "gdl/diagnostics.hpp"
#include "gdl/experiments/sweep.hpp"

#include <string>
#include <vector>

namespace gdl::experiments::sweep {

// Exit statuses of `aquasim sweep` (docs/sweeps.md).
// As gdl2gltf's batch mode: a run that failed is bad input (2), the others still ran.
enum Exit { kOk = 0, kUsage = 1, kBadInput = 2, kOutput = 3, kInternal = 4, kRunsFailed = 2 };

// A file or directory of the sweep could not be written (exit 3).
class OutputError : public Error {
public:
    using Error::Error;
};

struct Plan {
    std::string dir;   // absolute
    std::string spec;  // the spec it came from, absolute
    std::string name;
    std::string aquasim;            // the binary every run executes, absolute
    std::vector<std::string> axes;  // option columns, in order
    bool csv = false, plot = false, record = false, record_world = false;
    std::vector<SweepRun> runs;
};

Plan make_plan(const SweepSpec& spec, const std::string& dir);
// Creates dir/, runs/, logs/ and writes plan.json. Throws OutputError.
void write_plan(const Plan& plan);
Plan read_plan(const std::string& dir);  // throws gdl::Error

std::string summary_path(const Plan& plan, const SweepRun& run);
std::string error_path(const Plan& plan, const SweepRun& run);
std::string log_path(const Plan& plan, const SweepRun& run);

// Writes `content` to a temporary beside `path`, then renames it into place.
// Throws OutputError naming the path.
void write_atomic(const std::string& path, const std::string& content);

// Whether the run's summary is in place and reads as a JSON object.
bool run_complete(const Plan& plan, const SweepRun& run);

// Starts one run as a child process (posix_spawn of plan.aquasim), its output
// into its log; returns the pid. Throws gdl::Error when it cannot start.
int start_run(const Plan& plan, const SweepRun& run);
// Records a run that could not even start.
void record_failure(const Plan& plan, const SweepRun& run, const std::string& error);
// After the child exited with wait status `status`: moves the summary into
// place, or records the failure. Returns an empty string on success, else a
// one-line description of the failure.
std::string finish_run(const Plan& plan, const SweepRun& run, int status);

// The local pool: `jobs` runs at a time, progress on stderr unless quiet.
// Returns kOk, or kRunsFailed when any run failed.
int run_local(const Plan& plan, const std::vector<const SweepRun*>& todo, unsigned jobs,
              bool quiet);

// Writes results.csv from what runs/ holds; returns the number of runs that
// failed or are missing.
std::size_t collect(const Plan& plan);

// One line per run in `todo`, each `aquasim sweep --task ID -o DIR` (by id,
// so a line still means its run after the plan is rewritten).
void emit_jobs(const Plan& plan, const std::vector<const SweepRun*>& todo, const std::string& file);
// Writes slurm/array.sbatch, submits it as an array over `todo`, and a
// collection job after it. Returns the exit status to give.
int submit_slurm(const Plan& plan, const std::vector<const SweepRun*>& todo,
                 const std::vector<std::string>& sbatch_args, bool quiet);

// POSIX shell quoting of one word.
std::string shell_quote(const std::string& word);

}  // namespace gdl::experiments::sweep
