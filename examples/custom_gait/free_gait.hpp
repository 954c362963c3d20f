// A free gait: a researcher's own gdl::sim::Gait, written outside sim/.
//
// Not periodic: before each step it swings the one leg that has fallen
// farthest behind its rest place along the direction of travel, and sets
// it down half a stroke ahead. Five feet stay down, as in a wave gait, but
// the order comes from where the feet are, so it recovers by itself from
// any posture (a gait switch, a foothold moved off an edge).
#pragma once

#include "gdl/sim/gait.hpp"

namespace example {

class FreeGait : public gdl::sim::Gait {
public:
    std::string name() const override { return "free"; }
    std::optional<gdl::sim::StepPlan> plan(const gdl::sim::GaitView& view) override;
    void ball_joint_limited(int leg, const gdl::Vec3d& sole) override;
    int ball_joint_reports() const { return ball_joint_reports_; }

private:
    int ball_joint_reports_ = 0;
};

}  // namespace example
