"""Gaits from Python: the built-in ones callable, aquasim.Gait subclassed,
GaitView and StepPlan with numpy arrays, and every misuse an exception."""
import math

import numpy as np
import pytest

import aquasim


def standing_view(speed=20.0):
    """The GaitView the simulation shows a gait at the start (feet at rest)."""
    view = aquasim.GaitView()
    for leg in range(6):
        a = leg * math.pi / 3
        view.neutral[leg] = (aquasim.FOOT_RADIUS * math.cos(a), aquasim.FOOT_RADIUS * math.sin(a))
        view.feet[leg] = (view.neutral[leg][0], 0.0, view.neutral[leg][1])
    view.contact = [True] * 6
    view.command = aquasim.GaitCommand(speed_cm_s=speed)
    return view


class Forward(aquasim.Gait):
    """One leg at a time, the one farthest behind, half a stroke ahead (as the
    C++ example's free gait)."""

    def __init__(self):
        super().__init__()
        self.views = []
        self.resets = 0

    def name(self):
        return "forward"

    def plan(self, view):
        self.views.append(view)
        if not view.command.moving():
            return None
        rest = np.array([aquasim.to_world(view.body, view.neutral[l]) for l in range(6)])
        behind = int(np.argmin(view.feet[:, 0] - rest[:, 0]))
        plan = aquasim.StepPlan(legs=[behind], speed_cm_s=view.command.speed_cm_s, min_duration_s=0.35)
        plan.body_goal = aquasim.advance(view.body, view.command, 0.35)
        mid = aquasim.advance(plan.body_goal, view.command, 2.5 * 0.35)
        plan.foot_goal[behind] = aquasim.to_world(mid, view.neutral[behind])
        return plan

    def reset(self):
        self.resets += 1


def test_built_in_gaits_are_callable_from_python():
    assert aquasim.gait_names() == ["tripod", "wave", "ripple"]
    tripod = aquasim.make_gait("tripod")
    assert tripod.name() == "tripod"
    plan = tripod.plan(standing_view())
    assert isinstance(plan, aquasim.StepPlan)
    assert sorted(plan.legs.tolist()) in ([0, 2, 4], [1, 3, 5])
    assert plan.foot_goal.shape == (6, 2)
    assert plan.body_goal.x > 0 and plan.speed_cm_s == pytest.approx(20.0)
    # Standing still, a fresh gait has nothing to do.
    assert aquasim.make_gait("wave").plan(standing_view(speed=0.0)) is None


def test_gait_view_and_step_plan_hold_numpy_arrays_that_write_through():
    view = standing_view()
    assert view.feet.shape == (6, 3) and view.feet.dtype == np.float64
    assert view.contact.shape == (6,) and view.contact.dtype == np.bool_
    assert view.neutral.shape == (6, 2)
    view.feet[2, 1] = 7.5
    assert view.feet[2, 1] == 7.5
    plan = aquasim.StepPlan(legs=[1, 4], foot_goal=np.ones((6, 2)))
    plan.foot_goal[4] = (10.0, -3.0)
    assert plan.foot_goal[4].tolist() == [10.0, -3.0] and plan.foot_goal[0].tolist() == [1.0, 1.0]
    assert plan.legs.tolist() == [1, 4]
    with pytest.raises(ValueError):
        plan.legs[0] = 2  # a copy: set legs whole
    plan.legs = [3]
    assert plan.legs.tolist() == [3]
    with pytest.raises(ValueError, match=r"shape \(6, 2\)"):
        plan.foot_goal = np.zeros((5, 2))
    with pytest.raises(ValueError, match="0..5"):
        plan.legs = [6]


def test_a_python_gait_walks_the_robot_forward():
    gait = Forward()
    sim = aquasim.Simulation(gait=gait)
    assert sim.gait == "forward"
    sim.run(10)
    s = sim.summary()
    assert s["settings"]["gait"] == "forward"
    assert s["distance_cm"] > 100 and s["ik_failures"] == 0
    assert s["touchdowns"] >= 20
    assert sim.body[0] > 100 and abs(sim.body[2]) < 5
    # Between steps the simulation shows every foot down.
    assert all(v.contact.all() for v in gait.views)
    assert gait.views[-1].command.speed_cm_s == pytest.approx(0.6 * aquasim.MAX_SPEED)
    sim.reset()
    assert gait.resets == 1 and sim.t == 0


def test_set_command_hands_over_to_a_python_gait_between_steps():
    sim = aquasim.Simulation(gait="tripod")
    sim.run(3)
    gait = Forward()
    sim.set_command(gait=gait)
    sim.run(6)
    assert gait.views, "the Python gait planned no step"
    assert sim.gait == "forward" and sim.summary()["ik_failures"] == 0


class Raising(aquasim.Gait):
    def name(self):
        return "raising"

    def plan(self, view):
        raise KeyError("no plan today")


def test_an_exception_in_a_python_gait_comes_out_of_run_as_itself():
    sim = aquasim.Simulation(gait=Raising())
    with pytest.raises(KeyError, match="no plan today"):
        sim.run(5)
    with pytest.raises(KeyError):
        sim.step()
    sim.set_command(gait="tripod")  # the simulation is still usable
    sim.run(3)
    assert sim.summary()["distance_cm"] > 10


@pytest.mark.parametrize("returned, error, message", [
    (42, TypeError, "must return an aquasim.StepPlan or None, not int"),
    (aquasim.StepPlan(legs=[0, 0]), ValueError, "leg 0 is listed twice"),
    (aquasim.StepPlan(legs=[1], speed_cm_s=-1.0), ValueError, "speed_cm_s"),
    (aquasim.StepPlan(legs=[2], foot_goal=np.full((6, 2), np.nan)), ValueError, "foot_goal of leg 2"),
    (aquasim.StepPlan(body_goal=aquasim.PlanarPose(x=math.inf)), ValueError, "body_goal"),
])
def test_a_bad_plan_is_an_exception_naming_the_gait(returned, error, message):
    class Bad(aquasim.Gait):
        def name(self):
            return "bad"

        def plan(self, view):
            return returned

    with pytest.raises(error, match=message) as info:
        aquasim.Simulation(gait=Bad()).run(2)
    assert "Bad.plan()" in str(info.value)


def test_a_gait_missing_its_methods_or_init_is_an_error_not_a_crash():
    class NoPlan(aquasim.Gait):
        def name(self):
            return "noplan"

    with pytest.raises(TypeError, match=r"NoPlan must define plan\(self, view\)"):
        aquasim.Simulation(gait=NoPlan()).run(1)

    class NoInit(aquasim.Gait):
        def __init__(self):
            pass

    with pytest.raises(TypeError, match="__init__"):
        NoInit()
    with pytest.raises(TypeError, match="gait must be a name or an aquasim.Gait"):
        aquasim.Simulation(gait=3)


def test_a_gait_may_read_its_own_simulation_but_not_step_it():
    class Watching(Forward):
        sim, seen, change = None, [], None

        def plan(self, view):
            self.seen.append((self.sim.t, self.sim.body[0], self.sim.summary()["frames"]))
            if self.change:
                self.change(self.sim)
            return super().plan(view)

    gait = Watching()
    gait.sim = aquasim.Simulation(gait=gait)
    gait.sim.run(3)
    assert len(gait.seen) > 3 and gait.seen[-1][0] > 2 and gait.seen[-1][1] > 10
    for change in (lambda s: s.step(), lambda s: s.reset(), lambda s: s.run(1),
                   lambda s: s.set_command(speed=0.1)):
        gait.change = change
        with pytest.raises(RuntimeError, match="busy in this thread"):
            gait.sim.run(1)
    gait.sim = None  # break the cycle


def test_planning_helpers_match_the_plans_geometry():
    pose = aquasim.PlanarPose(x=10.0, z=5.0, heading_deg=90.0)
    assert aquasim.to_world(pose, (100.0, 0.0)) == pytest.approx([10.0, 105.0])
    moved = aquasim.advance(aquasim.PlanarPose(), aquasim.GaitCommand(speed_cm_s=10.0), 2.0)
    assert (moved.x, moved.z, moved.heading_deg) == pytest.approx((20.0, 0.0, 0.0))
    centre = aquasim.group_centre(standing_view(), [0, 2, 4])
    assert (centre.x, centre.z) == pytest.approx((0.0, 0.0), abs=1e-9)
