// The Simulation as Python drives it: a gdl::sim::Simulation with the frames
// it has walked (the --csv rows to be), the time spent stepping (the
// summary's frames_per_second) and a lock, so that two threads may share one
// object without a crash while each object runs with the GIL released.
#pragma once

#include "bindings.hpp"

#include "gdl/sim/headless.hpp"
#include "gdl/sim/simulation.hpp"

#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace aquasim {

class PythonSimulation {
public:
    // Loads the world and the assembly with the GIL released. `gait`: an
    // aquasim.Gait to walk with instead of settings.gait, or None.
    // `physics`: "" (none) or "mujoco", the walk followed by MuJoCo in
    // `medium` ("water" or "air"), as aquasim --physics.
    PythonSimulation(const gdl::sim::SimSettings& settings, py::handle gait, bool record_frames,
                     const std::string& physics = "", const std::string& medium = "water");
    ~PythonSimulation();

    void step();               // one frame (nothing once stopped)
    long run(double seconds);  // the frames of `seconds`, the GIL released; frames stepped
    void reset();              // back to rest at the start, time 0, no frames
    double time();

    // Called with the object locked (Lease).
    class Lease;
    enum class Use { Read, Change };
    Lease lease(Use use);
    gdl::sim::Simulation& sim() { return *sim_; }
    const std::vector<gdl::sim::FrameRecord>& frames() const { return frames_; }
    bool records_frames() const { return record_frames_; }
    // The summary JSON text the command line writes for the same walk.
    std::string summary_json() const;
    // The physics run's CSV columns (",name,..."; "" without physics) and
    // each recorded frame's values (",value,...").
    std::string follower_columns() const;
    const std::vector<std::string>& follower_rows() const { return follower_rows_; }
    std::string follower_sample() const;

private:
    void timed_step();

    void start_follower();

    std::unique_ptr<gdl::sim::Simulation> sim_;
    std::string physics_, medium_;
    std::unique_ptr<gdl::sim::RunFollower> follower_;  // the physics run, or none
    std::vector<gdl::sim::FrameRecord> frames_;
    std::vector<std::string> follower_rows_;
    bool record_frames_ = true;
    gdl::Vec3d start_ = gdl::Vec3d::Zero();
    double stepping_s_ = 0;  // seconds in Simulation::step, as the command line counts them
    std::mutex mutex_;
    std::atomic<std::thread::id> owner_{};
};

// Holds a PythonSimulation's lock; waits for it with the GIL released (the
// holder may be running a Python gait that needs the GIL). From the thread
// that holds it already (a Python gait planning inside a step of its own
// simulation), a Read goes ahead (nothing else can change the simulation
// meanwhile) and a Change raises RuntimeError instead of deadlocking.
class PythonSimulation::Lease {
public:
    Lease(PythonSimulation& s, Use use);
    Lease(Lease&&) = default;
    ~Lease();

private:
    PythonSimulation* s_;
    std::unique_lock<std::mutex> lock_;
};

}  // namespace aquasim
