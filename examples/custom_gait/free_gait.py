#!/usr/bin/python3
"""A free gait in Python: the C++ example's FreeGait (free_gait.cpp) written
over aquasim.Gait, and its walk (free_gait_walk.cpp): 20 s over the bundled
world, then where the robot got to, in the same words as the C++ program.

    PYTHONPATH=build/python python3 examples/custom_gait/free_gait.py

Not periodic: before each step it swings the one leg that has fallen farthest
behind its rest place along the direction of travel, and sets it down half a
stroke ahead. Five feet stay down, as in a wave gait, but the order comes from
where the feet are, so it recovers by itself from any posture.
"""
import math

import numpy as np

import aquasim

STEP_TIME = 0.35  # s per step; one leg at a time


class FreeGait(aquasim.Gait):
    def __init__(self):
        super().__init__()  # aquasim.Gait's own: required
        self.ball_joint_reports = 0

    def name(self):
        return "free"

    def plan(self, view):
        if not view.command.moving():
            return None  # this simple gait stands where it is
        direction = math.radians(view.body.heading_deg + view.command.direction_deg)
        travel = np.array([math.cos(direction), math.sin(direction)])
        # How far each foot lies ahead of its rest place along the travel.
        rest = np.array([aquasim.to_world(view.body, view.neutral[leg]) for leg in range(6)])
        ahead = (view.feet[:, [0, 2]] - rest) @ travel
        behind = int(np.argmin(ahead))  # the first of equals, as the C++ loop
        plan = aquasim.StepPlan(legs=[behind], min_duration_s=STEP_TIME)
        plan.body_goal = aquasim.advance(view.body, view.command, STEP_TIME)
        # Land where the rest place will be 2.5 steps later: half of a
        # five-step stance's stroke ahead, so the stroke is centred on it.
        mid = aquasim.advance(plan.body_goal, view.command, 2.5 * STEP_TIME)
        plan.foot_goal[behind] = aquasim.to_world(mid, view.neutral[behind])
        plan.speed_cm_s = (view.command.speed_cm_s +
                           aquasim.FOOT_RADIUS * abs(math.radians(view.command.turn_deg_s)))
        return plan

    def ball_joint_limited(self, leg, sole):
        self.ball_joint_reports += 1


def main():
    sim = aquasim.Simulation(gait=FreeGait())
    for _ in range(600):
        if sim.stopped:
            break
        sim.step()
    s = sim.summary()
    x, y, z = sim.body[:3]
    print("free gait: %.1f s, body at (%.1f, %.1f, %.1f) cm, %d touchdowns, %d IK failures"
          % (sim.t, x, y, z, s["touchdowns"], s["ik_failures"]))


if __name__ == "__main__":
    main()
