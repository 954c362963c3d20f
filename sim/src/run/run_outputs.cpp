// aquasim's CSV rows and JSON summary. Fixed formats: the same run gives
// the same bytes.
#include "gdl/sim/headless.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gdl::sim {
namespace {

void put(std::string& out, const char* fmt, double v) {
    char b[48];
    // -0.0000 and 0.0000 print alike: a sign flip in the fifth decimal must
    // not change the bytes between machines.
    if (std::abs(v) < 5e-5) v = 0;
    int n = std::snprintf(b, sizeof b, fmt, v);
    out.append(b, std::size_t(n));
}

// Nearest-rank percentiles over the touchdowns' dense-truth measures.
nlohmann::ordered_json stats(std::vector<double> v) {
    nlohmann::ordered_json j;
    if (v.empty()) {
        j["p50"] = nullptr, j["p95"] = nullptr, j["max"] = nullptr;
        return j;
    }
    std::sort(v.begin(), v.end());
    auto rank = [&](double p) {
        std::size_t k = std::size_t(std::ceil(p * double(v.size())));
        return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
    };
    auto round6 = [](double x) { return std::round(x * 1e6) / 1e6; };
    j["p50"] = round6(rank(0.50));
    j["p95"] = round6(rank(0.95));
    j["max"] = round6(v.back());
    return j;
}

double round3(double x) { return std::round(x * 1e3) / 1e3; }

}  // namespace

std::string percentiles_json(std::vector<double> values) { return stats(std::move(values)).dump(); }

std::string csv_header(bool collisions) {
    std::string h = "t,body_x,body_y,body_z,body_roll_deg,body_pitch_deg,body_yaw_deg";
    for (int n = 1; n <= 6; ++n)
        for (const char* c : {"_yaw_deg", "_pitch_deg", "_knee_deg"})
            h += ",leg" + std::to_string(n) + c;
    for (int n = 1; n <= 6; ++n)
        for (const char* c : {"_x", "_y", "_z", "_nx", "_ny", "_nz", "_contact", "_water"})
            h += ",foot" + std::to_string(n) + c;
    h += ",stability_margin_cm,feet_in_contact";
    for (int n = 1; n <= 6; ++n) h += ",foot" + std::to_string(n) + "_ik_failed";
    for (int n = 1; n <= 6; ++n) h += ",foot" + std::to_string(n) + "_ball_limit";
    if (collisions) h += ",collisions,clearance_terrain_cm,clearance_self_cm";
    return h + "\n";
}

void append_csv_row(std::string& out, const FrameRecord& f) {
    put(out, "%.4f", f.t);
    for (int i = 0; i < 3; ++i) put(out, ",%.4f", f.body_pos[i]);
    for (int i = 0; i < 3; ++i) put(out, ",%.4f", f.body_rpy_deg[i]);
    for (const LegAngles& q : f.legs) {
        put(out, ",%.4f", q.yaw);
        put(out, ",%.4f", q.pitch);
        put(out, ",%.4f", q.knee);
    }
    for (const FootState& s : f.feet) {
        for (int i = 0; i < 3; ++i) put(out, ",%.4f", s.sole[i]);
        for (int i = 0; i < 3; ++i) put(out, ",%.6f", s.normal[i]);
        out += s.contact ? ",1" : ",0";
        out += s.in_water ? ",1" : ",0";
    }
    put(out, std::isfinite(f.stability_margin_cm) ? ",%.4f" : ",%f", f.stability_margin_cm);
    out += "," + std::to_string(f.feet_in_contact);
    for (const FootState& s : f.feet) out += s.ik_failed ? ",1" : ",0";
    for (const FootState& s : f.feet) out += s.ball_joint_limited ? ",1" : ",0";
    if (f.collisions_checked) {
        out += "," + std::to_string(f.collisions.contacts.size());
        for (double d : {f.collisions.terrain_clearance_cm, f.collisions.self_clearance_cm})
            put(out, std::isfinite(d) ? ",%.4f" : ",%f", d);
    }
    out += '\n';
}

std::string summary_json(const Simulation& sim, const HeadlessSettings& h, double distance_cm,
                         double frames_per_second, const std::string& stop_reason) {
    const SimCounters& c = sim.counters();
    std::vector<double> pen, gap, orient, early;
    long measured = 0;
    for (const Touchdown& t : sim.touchdowns()) {
        if (t.early_contact_cm > 0) early.push_back(t.early_contact_cm);
        if (!t.truth.valid) continue;
        ++measured;
        pen.push_back(t.truth.penetration_cm);
        gap.push_back(t.truth.gap_cm);
        orient.push_back(t.truth.orientation_error_deg);
    }
    nlohmann::ordered_json j;
    j["distance_cm"] = round3(distance_cm);
    j["duration_s"] = round3(sim.time());
    j["frames"] = c.frames;
    j["frames_per_second"] = std::round(frames_per_second);
    j["touchdowns"] = c.touchdowns;
    j["water_touchdowns"] = c.water_touchdowns;
    j["ik_failures"] = c.ik_failures;
    j["min_stability_margin_cm"] = std::isfinite(c.min_stability_margin_cm)
                                       ? nlohmann::ordered_json(round3(c.min_stability_margin_cm))
                                       : nullptr;
    j["stop_reason"] = stop_reason;
    j["stopped"] = sim.stopped();
    j["penetration_cm"] = stats(pen);
    j["gap_cm"] = stats(gap);
    j["orientation_error_deg"] = stats(orient);
    j["measured_touchdowns"] = measured;
    j["steps"] = c.steps;
    j["ball_joint_limits"] = c.ball_joint_limits;
    j["footholds_moved"] = c.footholds_moved;
    // Touchdowns whose placement reported contact before the swing's end,
    // and how high above its landing the sole then was.
    j["early_contacts"] = c.early_contacts;
    j["early_contact_cm"] = stats(early);
    if (sim.collisions()) {
        // Onsets (a pair entering contact), the earliest, the least clearances.
        auto finite = [](double v) {
            return std::isfinite(v) ? nlohmann::ordered_json(round3(v)) : nullptr;
        };
        nlohmann::ordered_json col;
        col["robot_terrain"] = c.terrain_collisions;
        col["self"] = c.self_collisions;
        col["first"] = c.first_collision
                           ? nlohmann::ordered_json{{"t", round3(c.first_collision_t)},
                                                    {"a", c.first_collision_a},
                                                    {"b", c.first_collision_b}}
                           : nlohmann::ordered_json(nullptr);
        j["collisions"] = col;
        j["clearance_cm"] = {{"terrain_min", finite(c.min_terrain_clearance_cm)},
                             {"self_min", finite(c.min_self_clearance_cm)}};
    }
    const FrameRecord& f = sim.frame();
    j["final_body"] = {{"x", round3(f.body_pos.x())},
                       {"y", round3(f.body_pos.y())},
                       {"z", round3(f.body_pos.z())},
                       {"yaw_deg", round3(f.body_rpy_deg.z())}};
    const SimSettings& s = sim.settings();
    j["settings"] = {
        {"gait", s.gait},
        {"placement", s.placement},
        {"speed", s.speed},
        {"heading_deg", s.heading_deg},
        {"turn_deg_per_s", s.turn_deg_per_s},
        {"start", {{"x", s.start.x}, {"z", s.start.z}, {"heading_deg", s.start.heading_deg}}},
        {"dt", s.dt},
        {"duration_s", h.duration_s},
        {"seed", s.seed},
        {"ground_truth", s.ground_truth},
        {"collisions", s.collisions},
        {"terrain", s.world.terrain},
        {"water", s.world.water},
        {"world_unit", s.world.unit},
        {"world_up", s.world.up}};
    return j.dump(2) + "\n";
}

}  // namespace gdl::sim
