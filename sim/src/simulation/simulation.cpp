// The Simulation: set-up, commands and the order of one frame's stages
// (the stages are in simulation_step.cpp).
#include "simulation/simulation_state.hpp"

#include "gdl/diagnostics.hpp"
#include "gdl/install_paths.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace gdl::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

void check_settings(const SimSettings& s) {
    if (!std::isfinite(s.dt) || s.dt <= 0 || s.dt > 1)
        throw Error("the time step must be a number in (0, 1] s, not " + std::to_string(s.dt));
    if (!std::isfinite(s.speed) || s.speed < 0 || s.speed > 1)
        throw Error("the speed must be a fraction of MAX_SPEED in 0..1, not " +
                    std::to_string(s.speed));
    if (!std::isfinite(s.heading_deg))
        throw Error("the heading must be a finite number of degrees");
    if (!std::isfinite(s.turn_deg_per_s))
        throw Error("the turn rate must be a finite number of degrees per second");
    if (!std::isfinite(s.start.x) || !std::isfinite(s.start.z) ||
        !std::isfinite(s.start.heading_deg))
        throw Error("the start must be finite numbers: x and z in cm, a heading in degrees");
}

// Centimetres as a user types them back into --start: to the hundredth,
// without trailing zeros or an exponent (5001000.37, 1509, -200).
std::string number(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.2f", v);
    std::string out = text;
    out.erase(out.find_last_not_of('0') + 1);
    if (out.back() == '.') out.pop_back();
    return out == "-0" ? "0" : out;
}

std::shared_ptr<const World> load_world(const SimSettings& s) {
    return std::make_shared<const World>(World::load(s.world));
}

}  // namespace

Simulation::Simulation(const SimSettings& settings) : Simulation(settings, nullptr) {}

Simulation::Simulation(const SimSettings& settings, std::shared_ptr<const World> world)
    : s_(std::make_unique<State>()) {
    check_settings(settings);
    State& s = *s_;
    s.settings = settings;
    s.gait = make_gait(settings.gait);
    s.placement = make_placement(settings.placement);
    std::string path = settings.assembly_path.empty()
                           ? gdl::bundled_data_root() + "/models/aquarobot/aquarobot.assembly"
                           : settings.assembly_path;
    s.assembly = read_assembly(path);
    s.kin = std::make_unique<LegKinematics>(s.assembly);
    s.world = world ? std::move(world) : load_world(settings);
    s.collision_mode = parse_collision_mode(settings.collisions);
    if (s.collision_mode != CollisionMode::Off)
        s.collisions = std::make_unique<RobotCollisions>(s.assembly, *s.kin, *s.world);
    for (int leg = 0; leg < 6; ++leg) {
        double a = leg * kPi / 3;  // legs at 60-degree steps from leg 1's +X, toward +Z
        s.neutral[std::size_t(leg)] = {kFootRadius * std::cos(a), kFootRadius * std::sin(a)};
    }
    reset();
}

Simulation::~Simulation() = default;

void Simulation::reset() {
    State& s = *s_;
    s.t = 0;
    s.counters = SimCounters{};
    s.counters.min_stability_margin_cm = std::numeric_limits<double>::infinity();
    s.touchdowns.clear();
    s.ahead.clear();
    s.ahead_next = 0;
    s.stopped = false;
    s.stop_reason.clear();
    s.in_step = false;
    s.body = s.settings.start;
    s.body_speed = 0;
    if (s.next_gait) s.gait = std::move(s.next_gait);
    s.gait->reset();
    s.command.speed_cm_s = s.settings.speed * kMaxSpeed;
    s.command.direction_deg = s.settings.heading_deg;
    s.command.turn_deg_s = s.settings.turn_deg_per_s;
    s.posture = rest_posture(s.assembly);
    for (auto& c : s.cast) c.clear();
    s.foothold_offset = {};
    s.frame.collisions = CollisionFrame{};
    s.leaving_ground = {};
    s.stood = {};

    // The robot at rest on the ground beneath its start (the origin by
    // default): each pad placed on the terrain under its rest place, as the
    // thesis dropped the robot onto its terrain at the start.
    // Where the world is, for an error saying there is no ground here.
    auto extent = [&] {
        const gdl::Box world = s.world->bounds();
        std::string e = " (the world spans x " + number(world.min.x()) + ".." +
                        number(world.max.x()) + ", z " + number(world.min.z()) + ".." +
                        number(world.max.z()) + " cm)";
        // Narrower than the robot stands: most likely numbers in another unit.
        if (std::max(world.max.x() - world.min.x(), world.max.z() - world.min.z()) <
            2 * kFootRadius)
            e += "; a world smaller than the robot may be in another unit than cm (aquasim "
                 "--world-unit, Python world_unit)";
        // Taller than it is wide or deep: a Z-up mesh read as Y-up stands on its edge.
        const double tall = world.max.y() - world.min.y();
        if (tall > 10 * std::min(world.max.x() - world.min.x(), world.max.z() - world.min.z()))
            e += "; a world " + number(tall) +
                 " cm tall stands on its edge: a Z-up mesh? (aquasim --world-up z, Python "
                 "world_up)";
        return e;
    };
    if (!s.world->ground_below(s.body.x, s.body.z))
        throw Error("no ground under the robot's start (x = " + number(s.body.x) + ", z = " +
                    number(s.body.z) + "): the world must hold terrain there" + extent());
    for (int leg = 0; leg < 6; ++leg) {
        auto [x, z] = to_world(s.body, s.neutral[std::size_t(leg)]);
        auto g = s.world->ground_below(x, z);
        if (!g)
            throw Error("no ground under leg " + std::to_string(leg + 1) + "'s rest place at (" +
                        number(x) + ", " + number(z) + "): the world must hold terrain there" +
                        extent());
        FootProbe probe{g->point, -s.body.heading_deg, true, false};
        std::optional<PadContact> c = s.placement->place(s.world->query(), probe, nullptr);
        FootState& f = s.feet[std::size_t(leg)];
        f = FootState{};
        f.sole = c ? c->sole_center : g->point;
        f.normal = c ? c->normal : (g->normal.y() < 0 ? -g->normal : g->normal);
        f.in_water = c && c->in_water;
        f.ground_y = g->point.y();
        s.target_sole[std::size_t(leg)] = f.sole;
        s.target_normal[std::size_t(leg)] = f.normal;
        s.foot_heading[std::size_t(leg)] = s.body.heading_deg;
        s.angles[std::size_t(leg)] = s.kin->angles(s.posture, leg);
    }
    settle_body(s, s.settings.dt, true);
    solve_legs(s);
    finish_frame(s);
    check_collisions(s);
}

void Simulation::step() {
    State& s = *s_;
    if (s.stopped) return;
    if (take_frame_ahead(s)) return;
    // --collisions avoid: a step is walked ahead before it is taken (a swing
    // that would touch the terrain is lifted, a step that would still
    // collide is not taken), and a frame that would bring two parts, or a
    // part and the terrain, into contact is not taken: the robot stops as
    // it was.
    std::optional<RobotSnapshot> before;
    if (s.collision_mode == CollisionMode::Avoid) before = snapshot(s);
    s.t += s.settings.dt;
    for (auto& c : s.cast) c.clear();
    std::optional<std::string> blocked;
    if (!s.in_step) {
        begin_frame_step(s);
        if (before && s.in_step && !s.stopped) {
            blocked = look_ahead(s);
            // This frame is the first look_ahead walked.
            if (!blocked && take_frame_ahead(s)) return;
        }
    }
    if (!s.stopped && !blocked) move_robot(s);
    ++s.counters.frames;
    finish_frame(s);
    const std::vector<PartPair> onsets = blocked ? std::vector<PartPair>{} : check_collisions(s);
    if (before && (blocked || !onsets.empty())) {
        std::string why;
        if (blocked) {
            why = *blocked + ": the step was not taken";
        } else {
            const PartPair& p = onsets.front();
            why = s.collisions->name(p.a) + " would touch " + s.collisions->name(p.b) +
                  (p.b == PartPair::kTerrain ? "" : " (self)") + ": the robot stopped";
        }
        const double t = s.t;
        restore(s, *before);
        s.t = t;
        ++s.counters.frames;
        s.frame.t = s.t;
        stop(s, "collision avoided: " + why);
    }
}

double Simulation::time() const { return s_->t; }
const SimSettings& Simulation::settings() const { return s_->settings; }
const gdl::Assembly& Simulation::assembly() const { return s_->assembly; }
const LegKinematics& Simulation::kinematics() const { return *s_->kin; }
const gdl::Posture& Simulation::posture() const { return s_->posture; }
const FrameRecord& Simulation::frame() const { return s_->frame; }
const World& Simulation::world() const { return *s_->world; }
bool Simulation::stopped() const { return s_->stopped; }
std::string Simulation::stop_reason() const { return s_->stop_reason; }
const Gait& Simulation::gait() const { return s_->next_gait ? *s_->next_gait : *s_->gait; }
const FootPlacement& Simulation::placement() const { return *s_->placement; }
const std::vector<Segment>& Simulation::cast_segments(int leg) const {
    return s_->cast.at(std::size_t(leg));
}
const std::vector<Touchdown>& Simulation::touchdowns() const { return s_->touchdowns; }
const SimCounters& Simulation::counters() const { return s_->counters; }
const RobotCollisions* Simulation::collisions() const { return s_->collisions.get(); }

void Simulation::set_speed(double fraction) {
    if (!std::isfinite(fraction) || fraction < 0 || fraction > 1)
        throw Error("the speed must be a fraction of MAX_SPEED in 0..1");
    s_->settings.speed = fraction;
    s_->command.speed_cm_s = fraction * kMaxSpeed;
}

void Simulation::set_heading(double deg) {
    if (!std::isfinite(deg)) throw Error("the heading must be a finite number of degrees");
    s_->settings.heading_deg = deg;
    s_->command.direction_deg = deg;
}

void Simulation::set_turn(double deg_per_s) {
    if (!std::isfinite(deg_per_s))
        throw Error("the turn rate must be a finite number of degrees per second");
    s_->settings.turn_deg_per_s = deg_per_s;
    s_->command.turn_deg_s = deg_per_s;
}

void Simulation::set_gait(std::string_view name) {
    set_gait(make_gait(name));
    s_->settings.gait = std::string(name);
}

void Simulation::set_gait(std::unique_ptr<Gait> gait) {
    if (!gait) throw Error("set_gait: no gait given");
    // Taken over between steps, when every foot is down: no foot jumps.
    s_->settings.gait = gait->name();
    s_->next_gait = std::move(gait);
}

void Simulation::set_placement(std::string_view name) { set_placement(make_placement(name)); }

void Simulation::set_placement(std::unique_ptr<FootPlacement> placement) {
    if (!placement) throw Error("set_placement: no placement given");
    s_->settings.placement = placement->name();
    // A step walked ahead with the other placement is walked on with this one.
    s_->ahead.clear();
    s_->ahead_next = 0;
    s_->placement = std::move(placement);
}

}  // namespace gdl::sim
