"""Two Simulation objects are independent and run side by side in two
threads; run() releases the GIL; one object shared between threads is safe."""
import threading
import time

import numpy as np

import aquasim


def walk(kwargs, seconds, out, key):
    sim = aquasim.Simulation(**kwargs)
    sim.run(seconds)
    out[key] = (sim.summary(), sim.frames())


def test_two_simulations_in_two_threads_walk_as_they_do_alone():
    settings = {"a": dict(gait="tripod", speed=0.8), "b": dict(gait="wave", turn=8.0)}
    alone, together = {}, {}
    for k, kw in settings.items():
        walk(kw, 15, alone, k)
    threads = [threading.Thread(target=walk, args=(kw, 15, together, k)) for k, kw in settings.items()]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in settings:
        a, b = alone[k], together[k]
        assert {**a[0], "frames_per_second": 0} == {**b[0], "frames_per_second": 0}
        assert all(np.array_equal(a[1][c], b[1][c]) for c in a[1])
    assert alone["a"][0]["final_body"] != alone["b"][0]["final_body"]


def test_run_releases_the_gil():
    sim = aquasim.Simulation(ground_truth=True)
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.01)
    before = len(ticks)
    start, calls = time.perf_counter(), 0
    while time.perf_counter() - start < 0.5:
        sim.reset()
        sim.run(30)
        calls += 1
    done.set()
    t.join()
    # Were the GIL held through run(), the other thread could tick only
    # between the calls, about twice a call.
    assert len(ticks) - before > 4 * calls


def test_one_simulation_shared_by_threads_steps_each_frame_once():
    sim = aquasim.Simulation()
    errors = []

    def worker():
        try:
            for _ in range(100):
                sim.step()
                sim.body, sim.feet, sim.t
        except Exception as e:  # noqa: BLE001 - the assertion below reports it
            errors.append(e)

    threads = [threading.Thread(target=worker) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert sim.summary()["frames"] == 300 and sim.frames()["t"].size == 300


def test_python_gaits_in_two_threads():
    class Tripod(aquasim.Gait):
        def __init__(self):
            super().__init__()
            self.inner = aquasim.make_gait("tripod")

        def name(self):
            return "py-tripod"

        def plan(self, view):
            return self.inner.plan(view)

    out = {}
    threads = [threading.Thread(target=walk, args=(dict(gait=Tripod()), 10, out, k)) for k in "ab"]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    reference = aquasim.Simulation()
    reference.run(10)
    for k in "ab":
        assert out[k][0]["final_body"] == reference.summary()["final_body"]
