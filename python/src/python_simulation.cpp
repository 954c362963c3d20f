#include "python_simulation.hpp"

#include "gdl/physics/physics_run.hpp"
#include "gdl/sim/headless.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>

namespace aquasim {

using namespace gdl::sim;

PythonSimulation::Lease::Lease(PythonSimulation& s, Use use)
    : s_(&s), lock_(s.mutex_, std::try_to_lock) {
    if (!lock_.owns_lock()) {
        if (s.owner_.load() == std::this_thread::get_id()) {
            if (use == Use::Read) return;  // the holder's own thread, in its gait
            throw std::runtime_error(
                "this Simulation is busy in this thread (a gait cannot step, reset or command "
                "its own simulation while it plans)");
        }
        py::gil_scoped_release nogil;
        lock_.lock();
    }
    s.owner_ = std::this_thread::get_id();
}

PythonSimulation::Lease::~Lease() {
    if (lock_.owns_lock()) s_->owner_ = std::thread::id();
}

PythonSimulation::Lease PythonSimulation::lease(Use use) { return Lease(*this, use); }

PythonSimulation::PythonSimulation(const SimSettings& settings, py::handle gait, bool record_frames,
                                   const std::string& physics, const std::string& medium)
    : physics_(physics), medium_(medium), record_frames_(record_frames) {
    if (!physics_.empty() && physics_ != "mujoco")
        throw py::value_error("physics must be None or 'mujoco', not '" + physics_ + "'");
    if (!physics_.empty() && medium_ != "water" && medium_ != "air")
        throw py::value_error("medium must be 'water' or 'air', not '" + medium_ + "'");
    std::unique_ptr<Gait> own = gait.is_none() ? nullptr : lend_gait(gait);
    {
        py::gil_scoped_release nogil;
        sim_ = std::make_unique<Simulation>(settings);
        start_follower();
    }
    // Taken over at the first step, when every foot is down, as the window's
    // gait key does.
    if (own) sim_->set_gait(std::move(own));
    start_ = sim_->frame().body_pos;
}

PythonSimulation::~PythonSimulation() = default;

void PythonSimulation::start_follower() {
    // A fresh run each time, as aquasim starts one for each walk.
    follower_rows_.clear();
    if (physics_.empty()) return;
    follower_ = std::make_unique<gdl::physics::PhysicsRun>(gdl::physics::medium_from_name(medium_));
    follower_->start(*sim_);
}

std::string PythonSimulation::follower_columns() const {
    return follower_ ? follower_->csv_columns() : std::string();
}

std::string PythonSimulation::follower_sample() const {
    return follower_ ? follower_->csv_values() : std::string();
}

void PythonSimulation::timed_step() {
    if (sim_->stopped()) return;
    using clock = std::chrono::steady_clock;
    const auto a = clock::now();
    sim_->step();
    stepping_s_ += std::chrono::duration<double>(clock::now() - a).count();
    if (follower_) follower_->follow(*sim_);
    if (record_frames_) {
        frames_.push_back(sim_->frame());
        if (follower_) follower_rows_.push_back(follower_->csv_values());
    }
}

void PythonSimulation::step() {
    Lease held(*this, Use::Change);
    py::gil_scoped_release nogil;
    timed_step();
}

long PythonSimulation::run(double seconds) {
    Lease held(*this, Use::Change);
    const double dt = sim_->settings().dt;
    if (!std::isfinite(seconds) || seconds < 0 || seconds / dt > 1e9)
        throw py::value_error("seconds must be a finite number >= 0 of at most a billion frames");
    const long frames = long(std::llround(seconds / dt));
    long done = 0;
    py::gil_scoped_release nogil;
    for (; done < frames && !sim_->stopped(); ++done) {
        timed_step();
        // Ctrl-C: Python's handler runs only when it gets the GIL.
        if ((done & 1023) == 1023) {
            py::gil_scoped_acquire gil;
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        }
    }
    return done;
}

void PythonSimulation::reset() {
    Lease held(*this, Use::Change);
    sim_->reset();
    frames_.clear();
    stepping_s_ = 0;
    start_follower();
    start_ = sim_->frame().body_pos;
}

double PythonSimulation::time() {
    Lease held(*this, Use::Read);
    return sim_->time();
}

std::string PythonSimulation::summary_json() const {
    // As run_headless makes it: the distance on the ground plane from the
    // start, the stop reason or the duration's end, the walked time as the
    // duration.
    HeadlessSettings h;
    h.sim = sim_->settings();
    h.duration_s = sim_->time();
    const gdl::Vec3d end = sim_->frame().body_pos;
    const double distance = std::hypot(end.x() - start_.x(), end.z() - start_.z());
    const double fps = stepping_s_ > 0 ? double(sim_->counters().frames) / stepping_s_ : 0.0;
    const std::string reason = sim_->stopped() ? sim_->stop_reason() : "the duration was reached";
    std::string text = gdl::sim::summary_json(*sim_, h, distance, fps, reason);
    if (!follower_) return text;
    // As run_headless adds it: the follower's object last, in the same layout.
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
    j[follower_->summary_key()] = nlohmann::ordered_json::parse(follower_->summary_json());
    return j.dump(2) + "\n";
}

}  // namespace aquasim
