"""aquasim.Simulation as a researcher scripts it: the state of a frame, run
and step, reset, commands as the window's keys give them, the frames and the
summary of the walk."""
import numpy as np
import pytest

import aquasim
from conftest import SLOPE


def test_the_module_says_its_version_and_what_it_binds():
    assert aquasim.__version__.count(".") == 2
    assert issubclass(aquasim.Error, Exception)
    assert aquasim.placement_names() == ["1994", "improved"]


def test_the_robot_starts_at_rest_on_the_ground_under_the_origin():
    sim = aquasim.Simulation()
    assert sim.t == 0 and not sim.stopped and sim.stop_reason == ""
    body = sim.body
    assert body.shape == (6,) and body.dtype == np.float64
    assert body[0] == pytest.approx(0) and body[2] == pytest.approx(0)
    assert body[1] == pytest.approx(aquasim.ROBOT_HEIGHT, abs=10)  # joint 1 over the soles
    feet, contact = sim.feet, sim.contact
    assert feet.shape == (6, 3) and contact.shape == (6,) and contact.dtype == np.bool_
    assert contact.all()
    radii = np.hypot(feet[:, 0], feet[:, 2])
    assert radii == pytest.approx(np.full(6, aquasim.FOOT_RADIUS), abs=1)
    assert sim.joint_angles.shape == (6, 3)


def test_run_steps_seconds_of_frames_and_the_robot_walks_along_x():
    sim = aquasim.Simulation(speed=0.6)
    assert sim.run(10) == 300
    assert sim.t == pytest.approx(10)
    x, y, z = sim.body[:3]
    # 60% of MAX_SPEED for 10 s, less the start's acceleration.
    assert 150 < x < 0.6 * aquasim.MAX_SPEED * 10 and abs(z) < 1
    assert sim.contact.sum() >= 3
    sim.step()
    assert sim.t == pytest.approx(10 + 1 / 30)


def test_the_walk_stops_at_the_worlds_edge_and_run_returns_the_frames_walked():
    sim = aquasim.Simulation(terrain=SLOPE)  # it ends at x = 900 cm
    frames = sim.run(60)
    assert sim.stopped and "no terrain under" in sim.stop_reason
    assert frames < 1800 and frames == sim.summary()["frames"]
    assert sim.run(5) == 0 and sim.frames()["t"].size == frames


def test_reset_walks_the_same_walk_again():
    sim = aquasim.Simulation(gait="ripple", turn=5.0)
    sim.run(8)
    first, body = sim.frames(), sim.body
    sim.reset()
    assert sim.t == 0 and sim.frames()["t"].size == 0 and sim.summary()["frames"] == 0
    sim.run(8)
    again = sim.frames()
    assert all(np.array_equal(first[k], again[k]) for k in first)
    assert np.array_equal(body, sim.body)


def test_start_puts_the_robot_where_the_world_is_and_reset_brings_it_back_there(tmp_path):
    far = tmp_path / "far.gdl"  # measured terrain in its own coordinates: no origin in it
    far.write_text("polygon 4 normal 0 1 0\n 5000 30 -2600\n 5000 30 -1400\n"
                   " 6000 30 -1400\n 6000 30 -2600\n")
    sim = aquasim.Simulation(terrain=far, start=(5200.0, -2000.0, -90.0))
    x, y, z, roll, pitch, yaw = sim.body
    assert (x, z, yaw) == pytest.approx((5200, -2000, -90))
    assert y == pytest.approx(30 + aquasim.ROBOT_HEIGHT, abs=10)
    sim.run(6)
    # Heading -90 degrees: from +X toward -Z.
    assert sim.body[0] == pytest.approx(5200, abs=1) and sim.body[2] < -2000 - 40
    assert sim.summary()["settings"]["start"] == {"x": 5200.0, "z": -2000.0, "heading_deg": -90.0}
    sim.reset()
    assert tuple(sim.body[[0, 2, 5]]) == pytest.approx((5200, -2000, -90))
    assert aquasim.Simulation(terrain=far, start=(5500, -1500)).body[5] == pytest.approx(0)


def test_world_unit_reads_measured_terrain_in_metres(tmp_path):
    grid = tmp_path / "ground_m.ply"  # 10 m square, numbers in metres, no unit stated
    grid.write_text("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 2\n"
                    "property list uchar int vertex_indices\nend_header\n"
                    "-5 0.2 -5\n-5 0.2 5\n5 0.2 5\n5 0.2 -5\n3 0 1 2\n3 0 2 3\n")
    sim = aquasim.Simulation(terrain=grid, world_unit="m")
    assert sim.body[1] == pytest.approx(20 + aquasim.ROBOT_HEIGHT, abs=10)
    sim.run(5)
    assert sim.summary()["settings"]["world_unit"] == "m" and not sim.stopped
    with pytest.raises(aquasim.Error, match="another unit than cm"):
        aquasim.Simulation(terrain=grid)  # 10 cm across: smaller than the robot


def test_world_up_z_reads_a_z_up_mesh_as_its_y_up_twin(tmp_path):
    # The same 10 m square, 20 cm up, written Y-up and Z-up (x east, y north, z up).
    header = ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
              "property float y\nproperty float z\nelement face 2\n"
              "property list uchar int vertex_indices\nend_header\n")
    faces = "3 0 1 2\n3 0 2 3\n"
    y_up, z_up = tmp_path / "y_up.ply", tmp_path / "z_up.ply"
    y_up.write_text(header + "-5 0.2 -5\n-5 0.2 5\n5 0.2 5\n5 0.2 -5\n" + faces)
    z_up.write_text(header + "-5 5 0.2\n-5 -5 0.2\n5 -5 0.2\n5 5 0.2\n" + faces)
    a = aquasim.Simulation(terrain=y_up, world_unit="m")
    b = aquasim.Simulation(terrain=z_up, world_unit="m", world_up="z")
    a.run(5)
    b.run(5)
    fa, fb = a.frames(), b.frames()
    assert fa.keys() == fb.keys()
    assert all((fa[k] == fb[k]).all() for k in fa)  # the same walk, to the bit
    assert b.summary()["settings"]["world_up"] == "z"
    with pytest.raises(aquasim.Error, match="stands on its edge: a Z-up mesh"):
        aquasim.Simulation(terrain=z_up, world_unit="m")


def test_set_command_changes_the_walk_as_the_windows_keys_do():
    straight, turning = aquasim.Simulation(), aquasim.Simulation()
    straight.run(4), turning.run(4)
    turning.set_command(turn=20.0)
    straight.run(8), turning.run(8)
    assert abs(straight.body[5]) < 0.5 and turning.body[5] > 45  # yaw, degrees
    stop = aquasim.Simulation()
    stop.run(4)
    stop.set_command(speed=0.0)
    stop.run(6)
    x = stop.body[0]
    stop.run(3)
    assert stop.body[0] == pytest.approx(x, abs=0.01)  # standing
    side = aquasim.Simulation(heading=90.0)
    side.run(6)
    assert side.body[2] > 50 and abs(side.body[0]) < 5
    s = side.summary()["settings"]
    side.set_command(gait="wave", placement="1994", heading=0.0)
    s = side.summary()["settings"]
    assert (s["gait"], s["placement"], s["heading_deg"]) == ("wave", "1994", 0.0)


def test_frames_are_the_csv_columns_a_row_a_frame():
    sim = aquasim.Simulation()
    empty = sim.frames()
    sim.run(3)
    frames = sim.frames()
    # 87 columns, and 3 more for the collisions (checked and reported by default).
    assert list(frames) == list(empty) and len(frames) == 90
    assert list(frames)[-3:] == ["collisions", "clearance_terrain_cm", "clearance_self_cm"]
    assert frames["t"] == pytest.approx(np.arange(1, 91) / 30, abs=1e-4)
    assert frames["body_x"][-1] == pytest.approx(sim.body[0], abs=1e-4)
    assert frames["foot6_z"][-1] == pytest.approx(sim.feet[5, 2], abs=1e-4)
    assert frames["foot1_contact"].dtype == np.int64 and empty["foot1_contact"].dtype == np.int64
    assert set(np.unique(frames["foot1_contact"])) <= {0, 1}
    assert np.array_equal(frames["feet_in_contact"],
                          sum(frames["foot%d_contact" % n] for n in range(1, 7)))
    with pytest.raises(ValueError, match="record_frames=False"):
        aquasim.Simulation(record_frames=False).frames()


def test_the_summary_measures_the_walk_against_the_true_terrain():
    sim = aquasim.Simulation(terrain=SLOPE, placement="1994")
    sim.run(20)
    s = sim.summary()
    assert s["distance_cm"] > 200 and s["touchdowns"] > 20
    assert s["penetration_cm"]["p95"] > 0.1  # the 1994 pads sink into the slope
    assert s["settings"]["terrain"] == [str(SLOPE)]
    improved = aquasim.Simulation(terrain=SLOPE)
    improved.run(20)
    assert improved.summary()["penetration_cm"]["p95"] < s["penetration_cm"]["p95"]
    off = aquasim.Simulation(ground_truth=False)
    off.run(5)
    assert off.summary()["measured_touchdowns"] == 0


def test_ctrl_c_interrupts_a_long_run(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time
    script = ("import aquasim\n"
              "sim = aquasim.Simulation(turn=6.0, record_frames=False)\n"
              "try:\n"
              "    print('walking', flush=True)\n"
              "    sim.run(1e6)\n"
              "except KeyboardInterrupt:\n"
              "    print('interrupted at', sim.t)\n")
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                         env=dict(os.environ), preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert p.stdout.readline().strip() == "walking"
    time.sleep(0.5)  # into run()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=30)
    assert p.returncode == 0 and out.startswith("interrupted at")
    assert 0 < float(out.split()[-1]) < 1e6


def test_collisions_are_checked_reported_or_avoided_as_the_command_line_does():
    off, report = aquasim.Simulation(collisions="off"), aquasim.Simulation()
    off.run(5), report.run(5)
    assert len(off.frames()) == 87 and "collisions" not in off.summary()
    s = report.summary()
    assert s["settings"]["collisions"] == "report"
    assert set(s["collisions"]) >= {"robot_terrain", "self", "first"}
    assert s["clearance_cm"]["terrain_min"] > 0  # no part but the stance pads touches the floor
    assert (report.frames()["clearance_terrain_cm"] > 0).all()
    # Off, the walk is the same; only what is measured differs.
    assert off.summary()["final_body"] == s["final_body"]
    with pytest.raises(ValueError, match=r"unknown collision mode 'sometimes' \(known: off, report, avoid\)"):
        aquasim.Simulation(collisions="sometimes")
