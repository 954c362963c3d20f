// `aquasim sweep`: reads its options, then plans, runs, submits or collects.
#include "sweep_engine.hpp"

#include <CLI/CLI.hpp>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <thread>

#include <sys/wait.h>

namespace gdl::experiments {

namespace {

using namespace sweep;
namespace fs = std::filesystem;

struct SweepOptions {
    std::string spec, dir, emit_jobs;
    unsigned jobs = 0;
    bool slurm = false, resume = false, quiet = false, collect = false;
    std::string task;  // a run's index or id
    std::vector<std::string> sbatch_args;
};

int run_task(const SweepOptions& o) {
    Plan plan = read_plan(o.dir);
    const SweepRun* found = nullptr;
    for (const SweepRun& r : plan.runs)
        if (r.id == o.task || std::to_string(r.index) == o.task) found = &r;
    if (!found)
        throw Error("--task " + o.task + ": no such run in " + plan.dir + "/plan.json (runs 0 to " +
                    std::to_string(plan.runs.size() - 1) + ", or a run's id)");
    const SweepRun& run = *found;
    int pid = start_run(plan, run);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    std::string why = finish_run(plan, run, status);
    if (why.empty()) return kOk;
    std::cerr << "aquasim sweep: run " << run.index << " (" << run.id << ") failed: " << why
              << "\n";
    return kRunsFailed;
}

int run_collect(const SweepOptions& o) {
    Plan plan = read_plan(o.dir);
    std::size_t bad = collect(plan);
    if (!o.quiet)
        std::cerr << "sweep: " << plan.dir << "/results.csv: " << plan.runs.size() << " runs, "
                  << plan.runs.size() - bad << " ok, " << bad << " failed or missing\n";
    return bad ? kRunsFailed : kOk;
}

std::string shape(const SweepSpec& spec) {
    std::string s = std::to_string(spec.worlds.size()) + " worlds";
    for (const SweepAxis& a : spec.axes)
        if (a.values.size() > 1)
            s += " x " + std::to_string(a.values.size()) + " " + a.option + "s";
    return s;
}

int run_sweep(const SweepOptions& o) {
    SweepSpec spec = load_sweep_spec(o.spec);  // every spec error before anything is written
    Plan plan = make_plan(spec, o.dir);
    std::error_code ec;
    if (!o.resume && fs::exists(plan.dir + "/plan.json", ec)) {
        std::cerr << "aquasim sweep: " << plan.dir
                  << " already holds a sweep: --resume continues it, or give another -o DIR\n";
        return kUsage;
    }
    write_plan(plan);
    std::vector<const SweepRun*> todo;
    for (const SweepRun& r : plan.runs)
        if (!o.resume || !run_complete(plan, r)) todo.push_back(&r);
    unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
    if (!o.quiet) {
        std::cerr << "sweep '" << plan.name << "': " << plan.runs.size() << " runs (" << shape(spec)
                  << ") into " << plan.dir;
        if (o.resume) std::cerr << ", " << plan.runs.size() - todo.size() << " already complete";
        std::cerr << "\n";
    }
    if (!o.emit_jobs.empty()) {
        emit_jobs(plan, todo, o.emit_jobs);
        if (!o.quiet)
            std::cerr << "sweep: " << todo.size() << " command lines in " << o.emit_jobs
                      << "; run them (parallel < " << o.emit_jobs
                      << "), then: aquasim sweep --collect -o " << plan.dir << "\n";
        return kOk;
    }
    if (o.slurm && !todo.empty()) return submit_slurm(plan, todo, o.sbatch_args, o.quiet);
    int rc = run_local(plan, todo, jobs, o.quiet);
    std::size_t bad = collect(plan);
    if (!o.quiet)
        std::cerr << "sweep: " << plan.dir << "/results.csv: " << plan.runs.size() << " runs, "
                  << plan.runs.size() - bad << " ok, " << bad << " failed\n";
    return bad ? kRunsFailed : rc;
}

}  // namespace

int sweep_main(int argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "sweep") == 0) {
        argv[1] = argv[0];
        --argc;
        ++argv;
    }
    SweepOptions o;
    CLI::App app{
        "aquasim sweep: many aquasim --headless runs over the product of the worlds and\n"
        "option lists a spec names (docs/sweeps.md), locally in parallel, as command lines\n"
        "for GNU parallel, or as a Slurm job array; results in DIR/results.csv.\n\n"
        "  aquasim sweep SPEC -o DIR [--jobs N] [--resume]\n"
        "  aquasim sweep SPEC -o DIR --emit-jobs FILE     then: parallel < FILE\n"
        "  aquasim sweep SPEC -o DIR --slurm [--sbatch-arg ARG]...\n"
        "  aquasim sweep --collect -o DIR                 results.csv from DIR/runs\n"
        "  aquasim sweep --task INDEX|ID -o DIR           one run of DIR's plan\n",
        "aquasim sweep"};
    app.add_option("SPEC", o.spec, "the sweep spec, TOML (.toml) or JSON (.json)");
    app.add_option("-o,--output", o.dir, "the sweep's directory")->required();
    app.add_option("-j,--jobs", o.jobs, "runs at a time on this machine (default: all cores)")
        ->check(CLI::PositiveNumber);
    app.add_option("--emit-jobs", o.emit_jobs,
                   "write one command line per run to FILE instead of running them");
    app.add_flag("--slurm", o.slurm, "submit the runs as a Slurm job array (sbatch --array)");
    app.add_option("--sbatch-arg", o.sbatch_args, "an extra sbatch argument (--partition=...)")
        ->allow_extra_args(false);
    app.add_flag("--resume", o.resume, "skip the runs whose summaries are complete in DIR");
    app.add_flag("--collect", o.collect, "only write DIR/results.csv from the runs there");
    app.add_option("--task", o.task,
                   "run one run of DIR's plan, by index or id (job lists call this)");
    app.add_flag("-q,--quiet", o.quiet, "no progress, errors only");
    app.footer(
        "Exit codes:\n"
        "  0  every run succeeded (or the job list was written / submitted)\n"
        "  1  usage error\n"
        "  2  a bad spec (file:line), nothing run; or some runs failed, each recorded\n"
        "     in results.csv with its error, the others run to the end; or sbatch\n"
        "     refused the submission (its message above)\n"
        "  3  the sweep directory or a file in it could not be written\n"
        "  4  internal error");
    try {
        app.parse(argc, argv);
        int modes = !o.task.empty() + o.collect + (!o.emit_jobs.empty()) + o.slurm;
        if (modes > 1)
            throw CLI::ValidationError(
                "--task, --collect, --emit-jobs and --slurm exclude each other");
        if (o.task.empty() && !o.collect && o.spec.empty()) throw CLI::RequiredError("SPEC");
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? kOk : kUsage;
    }
    try {
        if (!o.task.empty()) return run_task(o);
        if (o.collect) return run_collect(o);
        return run_sweep(o);
    } catch (const ParseError& e) {
        std::cerr << e.what() << "\n";
        return kBadInput;
    } catch (const OutputError& e) {
        std::cerr << "aquasim sweep: " << e.what() << "\n";
        return kOutput;
    } catch (const Error& e) {
        std::cerr << "aquasim sweep: " << e.what() << "\n";
        return kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "aquasim sweep: internal error: " << e.what() << "\n";
        return kInternal;
    }
}

}  // namespace gdl::experiments
