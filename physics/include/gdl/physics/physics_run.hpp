// `aquasim --headless --physics mujoco [--medium water|air]`: the headless
// run followed by MuJoCo (MujocoWalk), its summary's "physics" object and
// its CSV's per-foot normal force and slip. physics/README.md.
#pragma once

#include "gdl/physics/mujoco_walk.hpp"
#include "gdl/sim/headless.hpp"

#include <memory>
#include <string>
#include <vector>

namespace gdl::physics {

// A frame where the kinematic static-stability margin is positive but the
// physics disagrees: MuJoCo's body tilts this much further from the vertical
// than the kinematic body, or a standing pad is this far from where it was
// set down (issue 22's slip bound).
constexpr double kDisagreeTiltDeg = 5;
constexpr double kDisagreeSlipCm = 2;

// "water" or "air"; throws gdl::Error for anything else.
Medium medium_from_name(const std::string& name);

class PhysicsRun : public sim::RunFollower {
public:
    explicit PhysicsRun(Medium medium) : medium_(medium) {}
    ~PhysicsRun() override;

    // Exports the assembly's MJCF (gdl2gltf's writer) into a temporary
    // folder, puts the world's terrain in it as a height field, loads it and
    // removes it, and places the robot as the simulation has it at rest.
    // Throws gdl::Error when the world has no terrain.
    void start(const sim::Simulation& sim) override;
    void follow(const sim::Simulation& sim) override;
    std::string csv_columns() const override;
    std::string csv_values() const override;
    std::string summary_key() const override { return "physics"; }
    std::string summary_json() const override;
    // MuJoCo's robot, for the window (aquasim --physics mujoco without --headless).
    bool pose(gdl::Posture& posture) const override;

private:
    Medium medium_;
    std::unique_ptr<MujocoWalk> walk_;
    const Assembly* assembly_ = nullptr;
    double wall_s_ = 0, sim_s_ = 0, force_sum_ = 0;
    long frames_ = 0;
    int field_rows_ = 0, field_cols_ = 0;  // 0: the floor plane
    double field_cell_cm_ = 0, field_height_cm_ = 0;
    std::vector<double> path_cm_, tilt_deg_, slip_cm_;
    std::array<Vec3d, 6> stance_start_;
    std::array<bool, 6> down_{};
    std::array<double, 6> slip_now_{};
    PhysicsFrame last_;
    bool disagrees_ = false;
    long disagree_frames_ = 0, disagree_tilt_frames_ = 0, disagree_slip_frames_ = 0;
    long positive_margin_frames_ = 0, unstable_but_standing_frames_ = 0;
    double first_disagree_t_ = 0;
};

}  // namespace gdl::physics
