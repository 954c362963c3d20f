// The sweep directory's plan.json and the files each run leaves there.
#include "gdl/diagnostics.hpp"
#include "sweep_engine.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace gdl::experiments::sweep {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

std::string self_exe() {
    std::error_code ec;
    fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw Error("cannot find the aquasim binary (/proc/self/exe): " + ec.message());
    return p.string();
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": error: cannot read it");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

Plan make_plan(const SweepSpec& spec, const std::string& dir) {
    Plan p;
    p.dir = fs::absolute(dir).lexically_normal().string();
    while (p.dir.size() > 1 && p.dir.back() == '/') p.dir.pop_back();
    p.spec = fs::absolute(spec.path).lexically_normal().string();
    p.name = spec.name;
    p.aquasim = self_exe();
    for (const SweepAxis& a : spec.axes) p.axes.push_back(a.option);
    p.csv = spec.csv;
    p.plot = spec.plot;
    p.record = spec.record;
    p.record_world = spec.record_world;
    p.runs = expand_sweep(spec);
    return p;
}

void write_plan(const Plan& plan) {
    for (const char* sub : {"", "/runs", "/logs"}) {
        std::error_code ec;
        fs::create_directories(plan.dir + sub, ec);
        if (ec)
            throw OutputError(plan.dir + sub +
                              ": error: cannot create the directory: " + ec.message());
    }
    ordered_json j;
    j["format"] = "aquasim-sweep-plan/1";
    j["name"] = plan.name;
    j["spec"] = plan.spec;
    j["aquasim"] = plan.aquasim;
    j["axes"] = plan.axes;
    j["outputs"] = {{"csv", plan.csv},
                    {"plot", plan.plot},
                    {"record", plan.record},
                    {"record_world", plan.record_world}};
    ordered_json runs = ordered_json::array();
    for (const SweepRun& r : plan.runs) {
        ordered_json params = ordered_json::object();
        for (const auto& [k, v] : r.params) params[k] = v;
        runs.push_back({{"index", r.index},
                        {"id", r.id},
                        {"world", r.world},
                        {"params", params},
                        {"seed", r.seed},
                        {"args", r.args}});
    }
    j["runs"] = std::move(runs);
    write_atomic(plan.dir + "/plan.json", j.dump(1) + "\n");
}

Plan read_plan(const std::string& dir) {
    Plan p;
    p.dir = fs::absolute(dir).lexically_normal().string();
    while (p.dir.size() > 1 && p.dir.back() == '/') p.dir.pop_back();
    std::string path = p.dir + "/plan.json";
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw Error(path +
                    ": error: no sweep here (plan.json is missing; start one with aquasim sweep "
                    "SPEC -o DIR)");
    try {
        ordered_json j = ordered_json::parse(read_text(path));
        if (j.value("format", "") != "aquasim-sweep-plan/1")
            throw Error(path + ": error: not an aquasim sweep plan");
        p.name = j.at("name").get<std::string>();
        p.spec = j.at("spec").get<std::string>();
        p.aquasim = j.at("aquasim").get<std::string>();
        p.axes = j.at("axes").get<std::vector<std::string>>();
        const auto& o = j.at("outputs");
        p.csv = o.at("csv");
        p.plot = o.at("plot");
        p.record = o.at("record");
        p.record_world = o.at("record_world");
        for (const auto& r : j.at("runs")) {
            SweepRun run;
            run.index = r.at("index");
            run.id = r.at("id");
            run.world = r.at("world");
            for (const auto& [k, v] : r.at("params").items()) run.params.emplace_back(k, v);
            run.seed = r.at("seed");
            run.args = r.at("args").get<std::vector<std::string>>();
            p.runs.push_back(std::move(run));
        }
    } catch (const nlohmann::json::exception& e) {
        throw Error(path + ": error: a broken sweep plan: " + e.what());
    }
    return p;
}

std::string summary_path(const Plan& plan, const SweepRun& run) {
    return plan.dir + "/runs/" + run.id + ".json";
}
std::string error_path(const Plan& plan, const SweepRun& run) {
    return plan.dir + "/runs/" + run.id + ".error.json";
}
std::string log_path(const Plan& plan, const SweepRun& run) {
    return plan.dir + "/logs/" + run.id + ".log";
}

void write_atomic(const std::string& path, const std::string& content) {
    std::string tmp = path + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << content;
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw OutputError(path + ": error: cannot write it: " + std::strerror(errno));
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw OutputError(path + ": error: cannot write it: " + ec.message());
    }
}

bool run_complete(const Plan& plan, const SweepRun& run) {
    std::ifstream in(summary_path(plan, run), std::ios::binary);
    if (!in) return false;
    ordered_json j = ordered_json::parse(in, nullptr, false);
    return !j.is_discarded() && j.is_object();
}

std::string shell_quote(const std::string& word) {
    bool plain = !word.empty();
    for (unsigned char c : word)
        if (!(std::isalnum(c) || std::strchr("/._-+=:,@%", c))) plain = false;
    if (plain) return word;
    std::string q = "'";
    for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

}  // namespace gdl::experiments::sweep
