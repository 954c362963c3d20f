// Batch mode: whole directory trees, converted in parallel. Each file gets
// its own loading session (with the libraries loaded first), so one bad file
// cannot spoil another.
#include "batch.hpp"
#include "convert_file.hpp"

#include "gdl/assembly.hpp"
#include "gdl/output_file.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>
#include <unistd.h>

namespace gdl {
namespace {

namespace fs = std::filesystem;

struct Job {
    std::string input, output;
    FileReport report;
};

bool is_model_input(const fs::path& p) {
    if (is_assembly_path(p.string())) return true;
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".gdl";
}

// Input files and where each goes: a directory's tree is mirrored under the
// output directory; a file named on its own goes to the top of it.
std::vector<Job> plan_jobs(const Settings& s, OutputFormat format,
                           std::vector<std::string>& errors) {
    std::vector<fs::path> libraries;
    for (const std::string& l : s.libraries) {
        std::error_code ec;
        libraries.push_back(fs::weakly_canonical(l, ec));
    }
    auto is_library = [&](const fs::path& p) {
        std::error_code ec;
        const fs::path c = fs::weakly_canonical(p, ec);
        return std::find(libraries.begin(), libraries.end(), c) != libraries.end();
    };
    const fs::path out_dir(s.output);
    std::vector<Job> jobs;
    auto add = [&](const fs::path& input, fs::path relative) {
        if (is_library(input)) return;  // definitions only, loaded before each file
        relative.replace_extension(extension_of(format));
        jobs.push_back({input.string(), (out_dir / relative).string(), {}});
    };
    for (const std::string& in : s.inputs) {
        std::error_code ec;
        if (fs::is_directory(in, ec)) {
            std::vector<fs::path> found;
            for (auto it = fs::recursive_directory_iterator(in, ec);
                 !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
                if (it->is_regular_file(ec) && is_model_input(it->path()))
                    found.push_back(it->path());
            if (ec) errors.push_back(in + ": " + ec.message());
            std::sort(found.begin(), found.end());
            for (const fs::path& p : found) add(p, fs::relative(p, in, ec));
        } else if (fs::is_regular_file(in, ec)) {
            add(fs::path(in), fs::path(in).filename());
        } else {
            errors.push_back(in + ": no such file or directory");
        }
    }
    return jobs;
}

// A word for a POSIX shell, as GNU parallel and Slurm's bash run job lines.
std::string shell_word(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// The gdl2gltf command that converts one file of the batch exactly as the
// batch would: the same options, the output format spelt out, and a file
// without geometry skipped rather than written empty.
std::string job_line(const Settings& s, const std::string& program, OutputFormat format,
                     const Job& job) {
    std::string line = shell_word(program) + " " + shell_word(job.input) + " -o " +
                       shell_word(job.output) + " --format " + extension_of(format) +
                       " --skip-empty --no-progress";
    for (const std::string& l : s.libraries) line += " --library " + shell_word(l);
    for (const std::string& d : s.include_dirs) line += " -I " + shell_word(d);
    if (s.keep_order) line += " --keep-order";
    if (s.scale != 1.0) {
        char scale[32];
        std::snprintf(scale, sizeof scale, "%.17g", s.scale);
        line += std::string(" --scale ") + scale;
    }
    if (!s.unit.empty()) line += " --unit " + shell_word(s.unit);
    if (s.werror) line += " --werror";
    if (s.quiet) line += " --quiet";
    if (s.max_warnings != 20) line += " --max-warnings " + std::to_string(s.max_warnings);
    return line + "\n";
}

// --emit-jobs: the batch as a job list, one command line per file. The
// lines name this very program by its absolute path and the files as they
// were given, so they run from the directory the list was made in.
ExitCode emit_job_list(const Settings& s, OutputFormat format, const std::vector<Job>& jobs,
                       bool input_errors) {
    std::error_code ec;
    std::string program = fs::read_symlink("/proc/self/exe", ec).string();
    if (ec) program = "gdl2gltf";
    std::string text;
    for (const Job& job : jobs) text += job_line(s, program, format, job);
    try {
        if (s.emit_jobs == "-") {
            std::cout << text << std::flush;
        } else {
            OutputSet outputs;
            outputs.add(s.emit_jobs).write(text);
            outputs.commit();
        }
    } catch (const Error& e) {
        std::cerr << "gdl2gltf: error: " << e.what() << "\n";
        return ExitCode::OutputFailed;
    }
    if (!s.quiet && s.emit_jobs != "-")
        std::cerr << "gdl2gltf: wrote " << jobs.size() << " job lines to " << s.emit_jobs
                  << " (nothing converted)\n";
    return input_errors ? ExitCode::BadInput : ExitCode::Ok;
}

class Progress {
public:
    Progress(std::size_t total, bool enabled) : total_(total), enabled_(enabled) {}

    // Prints a whole message above the bar, so messages of parallel jobs
    // never interleave.
    void message(const std::string& text) {
        std::lock_guard<std::mutex> lock(mutex_);
        clear();
        std::cerr << text << "\n";
        draw();
    }
    void done(const std::string& name) {
        std::lock_guard<std::mutex> lock(mutex_);
        ++done_;
        last_ = name;
        draw();
    }
    void finish() {
        std::lock_guard<std::mutex> lock(mutex_);
        clear();
        enabled_ = false;
    }

private:
    void clear() {
        if (enabled_) std::cerr << "\r\033[K";
    }
    void draw() {
        if (!enabled_) return;
        constexpr std::size_t kWidth = 30;
        const std::size_t filled = total_ ? done_ * kWidth / total_ : kWidth;
        std::string bar(filled, '#');
        bar.resize(kWidth, '.');
        std::string name = last_.size() > 40 ? "..." + last_.substr(last_.size() - 37) : last_;
        std::cerr << "\r\033[K[" << bar << "] " << done_ << "/" << total_ << " " << name
                  << std::flush;
    }

    std::mutex mutex_;
    std::size_t total_, done_ = 0;
    bool enabled_;
    std::string last_;
};

}  // namespace

ExitCode convert_batch(const Settings& settings, OutputFormat format) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> errors;
    std::vector<Job> jobs = plan_jobs(settings, format, errors);
    for (const std::string& e : errors) std::cerr << "gdl2gltf: error: " << e << "\n";
    if (jobs.empty()) {
        std::cerr << "gdl2gltf: error: no .gdl or .assembly files to convert\n";
        return ExitCode::BadInput;
    }
    if (!settings.emit_jobs.empty()) return emit_job_list(settings, format, jobs, !errors.empty());

    unsigned workers = settings.jobs ? settings.jobs : std::thread::hardware_concurrency();
    workers = std::max(1u, std::min<unsigned>(workers, unsigned(jobs.size())));
    Progress progress(jobs.size(), settings.progress && !settings.quiet && ::isatty(2));
    std::atomic<std::size_t> next{0};
    auto work = [&]() {
        for (std::size_t i; (i = next++) < jobs.size();) {
            Job& job = jobs[i];
            std::string messages;
            auto collect = [&messages](const std::string& m) { messages += m + "\n"; };
            std::error_code ec;
            fs::create_directories(fs::path(job.output).parent_path(), ec);
            if (ec) {
                collect("gdl2gltf: error: cannot create '" +
                        fs::path(job.output).parent_path().string() + "': " + ec.message());
                job.report.outcome = Outcome::OutputFailed;
            } else {
                // A bug met in one file must not end the batch (an exception
                // leaving a worker thread terminates the program): that file fails.
                try {
                    job.report =
                        convert_file(settings, job.input, job.output, format, false, collect);
                } catch (const std::exception& e) {
                    collect("gdl2gltf: internal error: " + job.input + ": " + e.what());
                    job.report.outcome = Outcome::InputFailed;
                }
            }
            if (!messages.empty()) progress.message(messages.substr(0, messages.size() - 1));
            progress.done(job.input);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    progress.finish();

    std::size_t converted = 0, empty = 0, input_failed = 0, output_failed = 0, triangles = 0;
    for (const Job& j : jobs) {
        switch (j.report.outcome) {
        case Outcome::Converted:
            ++converted;
            triangles += j.report.triangles;
            break;
        case Outcome::NoGeometry: ++empty; break;
        case Outcome::InputFailed: ++input_failed; break;
        case Outcome::OutputFailed: ++output_failed; break;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!settings.quiet) {
        char line[256];
        std::snprintf(line, sizeof line,
                      "gdl2gltf: %zu of %zu files converted (%zu triangles), %zu without "
                      "geometry skipped, %zu failed, in %.2f s with %u jobs",
                      converted, jobs.size(), triangles, empty, input_failed + output_failed,
                      seconds, workers);
        std::cerr << line << "\n";
        for (const Job& j : jobs)
            if (j.report.outcome == Outcome::InputFailed ||
                j.report.outcome == Outcome::OutputFailed)
                std::cerr << "  failed: " << j.input << "\n";
    }
    if (input_failed > 0 || !errors.empty()) return ExitCode::BadInput;
    if (output_failed > 0) return ExitCode::OutputFailed;
    return ExitCode::Ok;
}

}  // namespace gdl
