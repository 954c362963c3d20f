// One run as one process, and the local pool that keeps `--jobs` of them
// going with a progress bar.
#include "gdl/diagnostics.hpp"
#include "sweep_engine.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace gdl::experiments::sweep {

namespace fs = std::filesystem;

namespace {

std::string partial_path(const Plan& plan, const SweepRun& run) {
    return summary_path(plan, run) + ".part";
}

std::vector<std::string> run_argv(const Plan& plan, const SweepRun& run) {
    std::vector<std::string> argv = {plan.aquasim, "--headless"};
    argv.insert(argv.end(), run.args.begin(), run.args.end());
    std::string base = plan.dir + "/runs/" + run.id;
    argv.insert(argv.end(), {"--summary", partial_path(plan, run)});
    if (plan.csv) argv.insert(argv.end(), {"--csv", base + ".csv"});
    if (plan.plot) argv.insert(argv.end(), {"--plot", base + ".svg"});
    if (plan.record) argv.insert(argv.end(), {"--record", base + ".glb"});
    if (plan.record && plan.record_world) argv.push_back("--record-world");
    argv.push_back("-q");
    return argv;
}

// The last lines of a run's log: where aquasim says what went wrong.
std::string log_tail(const std::string& path, std::size_t max_lines) {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) lines.push_back(line);
    std::string out;
    std::size_t first = lines.size() > max_lines ? lines.size() - max_lines : 0;
    for (std::size_t i = first; i < lines.size(); ++i) out += (out.empty() ? "" : "\n") + lines[i];
    return out;
}

std::string first_error_line(const std::string& text) {
    std::istringstream in(text);
    std::string line, first;
    while (std::getline(in, line)) {
        if (first.empty()) first = line;
        if (line.find("error") != std::string::npos) return line;
    }
    return first;
}

std::string duration_text(double s) {
    long t = static_cast<long>(s + 0.5);
    char buf[32];
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
    else if (t >= 60)
        std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%lds", t);
    return buf;
}

class Progress {
public:
    Progress(std::size_t total, bool quiet)
        : total_(total), quiet_(quiet), tty_(::isatty(2)), start_(Clock::now()) {}

    void update(std::size_t done, std::size_t failed, std::size_t running, bool force) {
        if (quiet_) return;
        auto now = Clock::now();
        if (!tty_ && !force) return;
        if (tty_ && !force && now - last_ < std::chrono::milliseconds(250)) return;
        last_ = now;
        double elapsed = std::chrono::duration<double>(now - start_).count();
        std::string eta = "ETA --";
        if (done > 0 && done < total_)
            eta = "ETA " + duration_text(elapsed / static_cast<double>(done) *
                                         static_cast<double>(total_ - done));
        if (done == total_) eta = "took " + duration_text(elapsed);
        const int width = 30;
        int filled = total_ ? static_cast<int>(width * done / total_) : width;
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.resize(width, '.');
        std::fprintf(stderr, "%ssweep [%s] %zu/%zu done, %zu failed, %zu running, %s%s",
                     tty_ ? "\r" : "", bar.c_str(), done, total_, failed, running, eta.c_str(),
                     tty_ ? "\033[K" : "\n");
        std::fflush(stderr);
    }
    void note(const std::string& line) {
        if (quiet_) return;
        std::fprintf(stderr, "%s%s\n", tty_ ? "\r\033[K" : "", line.c_str());
    }
    void finish() {
        if (!quiet_ && tty_) std::fputc('\n', stderr);
    }

private:
    using Clock = std::chrono::steady_clock;
    std::size_t total_;
    bool quiet_, tty_;
    Clock::time_point start_, last_{};
};

}  // namespace

int start_run(const Plan& plan, const SweepRun& run) {
    std::vector<std::string> args = run_argv(plan, run);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::string log = log_path(plan, run);
    std::error_code ec;
    fs::remove(partial_path(plan, run), ec);

    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
    pid_t pid = 0;
    int rc = posix_spawn(&pid, plan.aquasim.c_str(), &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (rc != 0) throw Error(plan.aquasim + ": error: cannot start a run: " + std::strerror(rc));
    return pid;
}

void record_failure(const Plan& plan, const SweepRun& run, const std::string& error) {
    nlohmann::ordered_json e;
    e["id"] = run.id;
    e["index"] = run.index;
    e["error"] = error;
    e["output"] = "";
    write_atomic(error_path(plan, run), e.dump(1) + "\n");
}

std::string finish_run(const Plan& plan, const SweepRun& run, int status) {
    std::string partial = partial_path(plan, run);
    std::error_code ec;
    std::string failure;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        std::ifstream in(partial, std::ios::binary);
        nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
        if (!j.is_discarded() && j.is_object()) {
            fs::rename(partial, summary_path(plan, run), ec);
            if (!ec) {
                fs::remove(error_path(plan, run), ec);
                return "";
            }
            failure = "the summary could not be moved into place: " + ec.message();
        } else {
            failure = "aquasim exited 0 but wrote no readable summary";
        }
    }
    fs::remove(partial, ec);
    nlohmann::ordered_json e;
    e["id"] = run.id;
    e["index"] = run.index;
    if (WIFEXITED(status)) e["exit_code"] = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) e["signal"] = WTERMSIG(status);
    std::string tail = log_tail(log_path(plan, run), 20);
    if (failure.empty()) {
        failure = WIFSIGNALED(status)
                      ? std::string("killed by signal ") + strsignal(WTERMSIG(status))
                      : "exit " + std::to_string(WEXITSTATUS(status));
        std::string why = first_error_line(tail);
        if (!why.empty()) failure += ": " + why;
    }
    e["error"] = failure;
    e["output"] = tail;
    write_atomic(error_path(plan, run), e.dump(1) + "\n");
    return failure;
}

int run_local(const Plan& plan, const std::vector<const SweepRun*>& todo, unsigned jobs,
              bool quiet) {
    if (jobs == 0) jobs = 1;
    Progress progress(todo.size(), quiet);
    std::map<int, const SweepRun*> running;
    std::size_t next = 0, done = 0, failed = 0;
    bool changed = true;  // redraw once the pool is refilled, so "running" is true
    while (next < todo.size() || !running.empty()) {
        while (running.size() < jobs && next < todo.size()) {
            const SweepRun* run = todo[next++];
            try {
                running[start_run(plan, *run)] = run;
            } catch (const OutputError&) {
                throw;
            } catch (const Error&
                         e) {  // the binary vanished (a rebuild): this run fails, the sweep goes on
                record_failure(plan, *run, e.what());
                ++done;
                ++failed;
                changed = true;
                progress.note("sweep: run " + std::to_string(run->index) + " (" + run->id +
                              ") failed: " + e.what());
            }
        }
        if (changed) progress.update(done, failed, running.size(), true);
        changed = false;
        if (running.empty()) continue;
        int status = 0;
        pid_t pid = ::waitpid(-1, &status, WNOHANG);
        if (pid == 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            progress.update(done, failed, running.size(), false);
            continue;
        }
        if (pid < 0) {
            if (errno == EINTR) continue;
            throw Error(std::string("waiting for runs: ") + std::strerror(errno));
        }
        auto it = running.find(pid);
        if (it == running.end()) continue;  // not one of ours
        const SweepRun* run = it->second;
        running.erase(it);
        std::string why = finish_run(plan, *run, status);
        ++done;
        if (!why.empty()) {
            ++failed;
            progress.note("sweep: run " + std::to_string(run->index) + " (" + run->id +
                          ") failed: " + why);
        }
        changed = true;
    }
    if (changed) progress.update(done, failed, running.size(), true);
    progress.finish();
    return failed ? kRunsFailed : kOk;
}

}  // namespace gdl::experiments::sweep
