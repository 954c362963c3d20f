// results.csv: a row per run of the plan, its parameters, its status, and
// every figure of its summary (nested objects flattened with '_':
// penetration_cm.p95 -> penetration_cm_p95), columns in the order the
// summaries name them.
#include "gdl/diagnostics.hpp"
#include "sweep_engine.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>

namespace gdl::experiments::sweep {

using nlohmann::ordered_json;

namespace {

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

void flatten(const ordered_json& j, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
    for (const auto& [k, v] : j.items()) {
        std::string key = prefix.empty() ? k : prefix + "_" + k;
        if (v.is_object()) {
            flatten(v, key, out);
        } else if (v.is_string()) {
            out.emplace_back(key, v.get<std::string>());
        } else if (v.is_null()) {
            out.emplace_back(key, "");
        } else {
            out.emplace_back(key, v.dump());  // numbers in nlohmann's shortest form
        }
    }
}

ordered_json read_json(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return ordered_json();
    ordered_json j = ordered_json::parse(in, nullptr, false);
    return j.is_discarded() ? ordered_json() : j;
}

}  // namespace

std::size_t collect(const Plan& plan) {
    struct Row {
        const SweepRun* run;
        std::string status, error;
        std::map<std::string, std::string> figures;
    };
    std::vector<Row> rows;
    std::vector<std::string> figure_columns;
    std::size_t not_ok = 0;
    for (const SweepRun& run : plan.runs) {
        Row row{&run, "missing", "", {}};
        ordered_json summary =
            run_complete(plan, run) ? read_json(summary_path(plan, run)) : ordered_json();
        if (summary.is_object()) {
            row.status = "ok";
            std::vector<std::pair<std::string, std::string>> flat;
            flatten(summary, "", flat);
            for (auto& [k, v] : flat) {
                if (std::find(figure_columns.begin(), figure_columns.end(), k) ==
                    figure_columns.end())
                    figure_columns.push_back(k);
                row.figures[k] = v;
            }
        } else {
            ordered_json err = read_json(error_path(plan, run));
            if (err.is_object()) {
                row.status = "failed";
                row.error = err.value("error", "");
            }
            ++not_ok;
        }
        rows.push_back(std::move(row));
    }

    std::string csv = "index,id,world";
    for (const std::string& a : plan.axes) csv += "," + a;
    csv += ",run_seed,status,error";
    for (const std::string& c : figure_columns) csv += "," + csv_field(c);
    csv += "\n";
    for (const Row& row : rows) {
        csv += std::to_string(row.run->index) + "," + row.run->id + "," + row.run->world;
        for (const std::string& a : plan.axes) {
            auto it = std::find_if(row.run->params.begin(), row.run->params.end(),
                                   [&](const auto& p) { return p.first == a; });
            csv += "," + csv_field(it == row.run->params.end() ? "" : it->second);
        }
        csv += "," + std::to_string(row.run->seed) + "," + row.status + "," + csv_field(row.error);
        for (const std::string& c : figure_columns) {
            auto it = row.figures.find(c);
            csv += "," + csv_field(it == row.figures.end() ? "" : it->second);
        }
        csv += "\n";
    }
    write_atomic(plan.dir + "/results.csv", csv);
    return not_ok;
}

}  // namespace gdl::experiments::sweep
