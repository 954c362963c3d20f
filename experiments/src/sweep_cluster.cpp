// Beyond one machine, on existing engines: a job list for GNU parallel, and a
// Slurm job array. Every task is `aquasim sweep --task RUN -o DIR`, the same
// code path as a local run, so the results land in DIR exactly as they do
// locally and `aquasim sweep --collect` (here, a job that waits for the array)
// builds results.csv from them.
#include "gdl/diagnostics.hpp"
#include "sweep_engine.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace gdl::experiments::sweep {

namespace fs = std::filesystem;

namespace {

std::string task_line(const Plan& plan, const SweepRun& run) {
    return shell_quote(plan.aquasim) + " sweep --task " + run.id + " -o " + shell_quote(plan.dir);
}

// Slurm's --array syntax, consecutive indices as ranges: "0-47" or "3,7,9-12".
std::string array_ranges(const std::vector<const SweepRun*>& todo) {
    std::string out;
    for (std::size_t i = 0; i < todo.size();) {
        std::size_t j = i;
        while (j + 1 < todo.size() && todo[j + 1]->index == todo[j]->index + 1) ++j;
        out += (out.empty() ? "" : ",") + std::to_string(todo[i]->index);
        if (j > i) out += "-" + std::to_string(todo[j]->index);
        i = j + 1;
    }
    return out;
}

struct Captured {
    int status = -1;
    std::string out;
};

// Runs a program found on PATH, its standard output captured, its standard
// error passed through (sbatch says there why it refused).
Captured run_capture(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int pipe_fd[2];
    if (::pipe(pipe_fd) != 0) throw Error(std::string("pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_adddup2(&files, pipe_fd[1], 1);
    posix_spawn_file_actions_addclose(&files, pipe_fd[0]);
    pid_t pid = 0;
    int rc = posix_spawnp(&pid, argv[0], &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    ::close(pipe_fd[1]);
    Captured c;
    if (rc != 0) {
        ::close(pipe_fd[0]);
        throw Error(args[0] + ": error: cannot run it: " + std::strerror(rc) +
                    (rc == ENOENT ? " (is Slurm installed? Debian: slurm-client)" : ""));
    }
    char buf[4096];
    ssize_t n;
    while ((n = ::read(pipe_fd[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
        if (n > 0) c.out.append(buf, static_cast<std::size_t>(n));
    ::close(pipe_fd[0]);
    while (::waitpid(pid, &c.status, 0) < 0 && errno == EINTR) {}
    return c;
}

std::string job_id(const Captured& c, const std::string& what) {
    if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0)
        throw Error("sbatch refused the " + what + " (see its message above)");
    std::string id = c.out.substr(0, c.out.find_first_of(";\n"));  // --parsable: "ID[;CLUSTER]"
    if (id.empty()) throw Error("sbatch gave no job id for the " + what);
    return id;
}

}  // namespace

void emit_jobs(const Plan& plan, const std::vector<const SweepRun*>& todo,
               const std::string& file) {
    std::string text;
    for (const SweepRun* run : todo) text += task_line(plan, *run) + "\n";
    write_atomic(file, text);
}

int submit_slurm(const Plan& plan, const std::vector<const SweepRun*>& todo,
                 const std::vector<std::string>& sbatch_args, bool quiet) {
    std::string dir = plan.dir + "/slurm";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw OutputError(dir + ": error: cannot create the directory: " + ec.message());
    std::string script = dir + "/array.sbatch";
    std::string name = "aquasim-" + (plan.name.empty() ? std::string("sweep") : plan.name);
    // The job's name and output go on sbatch's command line, not in #SBATCH
    // lines, where a directory with a space in it could not be quoted.
    write_atomic(script,
                 "#!/bin/sh\n"
                 "# One run of the sweep per array task (the run's index in plan.json);\n"
                 "# written and submitted by aquasim sweep --slurm.\n"
                 "#SBATCH --ntasks=1\n"
                 "#SBATCH --cpus-per-task=1\n"
                 "exec " +
                     shell_quote(plan.aquasim) + " sweep --task \"$SLURM_ARRAY_TASK_ID\" -o " +
                     shell_quote(plan.dir) + "\n");
    fs::permissions(script, fs::perms::owner_exec, fs::perm_options::add, ec);

    std::vector<std::string> array = {"sbatch", "--parsable", "--array=" + array_ranges(todo),
                                      "--job-name=" + name, "--output=" + dir + "/task-%A_%a.out"};
    array.insert(array.end(), sbatch_args.begin(), sbatch_args.end());
    array.push_back(script);
    std::string array_job = job_id(run_capture(array), "job array");

    std::vector<std::string> gather = {"sbatch", "--parsable", "--job-name=" + name + "-collect",
                                       "--dependency=afterany:" + array_job,
                                       "--output=" + dir + "/collect-%j.out"};
    gather.insert(gather.end(), sbatch_args.begin(), sbatch_args.end());
    gather.push_back("--wrap=exec " + shell_quote(plan.aquasim) + " sweep --collect -o " +
                     shell_quote(plan.dir));
    std::string collect_job = job_id(run_capture(gather), "collection job");

    write_atomic(dir + "/jobs", array_job + " " + collect_job + "\n");
    if (!quiet)
        std::fprintf(stderr,
                     "sweep: submitted job array %s (%zu runs) and collection job %s;\n"
                     "       %s/results.csv is written when they end (squeue -j %s,%s)\n",
                     array_job.c_str(), todo.size(), collect_job.c_str(), plan.dir.c_str(),
                     array_job.c_str(), collect_job.c_str());
    std::printf("%s %s\n", array_job.c_str(), collect_job.c_str());
    return kOk;
}

}  // namespace gdl::experiments::sweep
