"""Gait optimisation from Python: progress through the callback with the GIL released, and
the callback stops the solve."""
import threading

import hzdhlip


def coarse():
    return hzdhlip.load_hzd_config(hzdhlip.data_dir() / "hzd" / "coarse.yaml")


def test_callback_stops_the_solve_and_the_gil_is_released():
    seen = []
    ticks = []
    done = threading.Event()

    def count():  # runs only while solve_gait has released the GIL
        while not done.is_set():
            ticks.append(1)
            done.wait(0.001)

    t = threading.Thread(target=count)
    t.start()
    try:
        r = hzdhlip.solve_gait(0.3, coarse(), progress=lambda info: seen.append(info["iteration"]) or len(seen) < 5)
    finally:
        done.set()
        t.join()
    assert seen[:5] == list(range(5))
    assert len(seen) == 5 and not r["success"] and r["gait"] is None
    assert len(ticks) > 3


def test_exception_in_callback_is_raised():
    def boom(info):
        raise KeyError("stop here")

    try:
        hzdhlip.solve_gait(0.3, coarse(), progress=boom)
    except KeyError as e:
        assert "stop here" in str(e)
    else:
        raise AssertionError("the callback's exception was swallowed")


def test_warm_start_at_a_solution_stays_there():
    # Started at a gait this solver has just solved, with a small barrier parameter (monotone,
    # as every start from a gait file), the optimiser is at a solution already: few iterations,
    # the same outputs (docs/hzd.md).
    config = coarse()
    cold = hzdhlip.solve_gait(0.3, config)
    assert cold["success"], cold["status"]
    config.init_mu_init = 1e-6
    iterations = []
    r = hzdhlip.solve_gait(0.3, config, init=cold["gait"], progress=lambda info: iterations.append(info["iteration"]))
    assert r["success"], r["status"]
    assert r["iterations"] < min(50, cold["iterations"]) and len(iterations) >= r["iterations"]
    for tau in (0.0, 0.5, 1.0):
        assert abs(r["gait"].outputs(tau) - cold["gait"].outputs(tau)).max() < 1e-3
