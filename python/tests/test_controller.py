"""The controller driven from Python: the same walk as the C++ downstream program
(tests/install/downstream, hzdhlip::core only) gives the same result, and bad input gives
the safe state."""
import json
import os

import numpy
import pytest

import hzdhlip


def walk(robot, library, seconds):
    """The loop of tests/install/downstream/main.cpp, tick for tick."""
    controller = hzdhlip.Controller(robot, library)
    sim = hzdhlip.MujocoSim(robot)
    in_place = library.interpolate(0.0)  # start on its orbit: the first node
    sim.set_state(in_place.q[0], in_place.qd[0])
    state = hzdhlip.RobotState(sim.time, *sim.state())
    command = hzdhlip.Command()
    first = True
    while sim.time < seconds - 1e-9:
        state.t = sim.time
        state.q[:], state.qd[:] = sim.state()
        if first:
            controller.reset(state)
            first = False
        command.vx = 0.3 if sim.time > 1.0 else 0.0
        sim.step(controller.update(state, command))
        if sim.body_position("torso")[2] < 0.35:
            break
    return sim, controller


def test_same_walk_as_the_cpp_program(robot, library):
    result = os.environ.get("HZDHLIP_DOWNSTREAM_RESULT")
    assert result, "set HZDHLIP_DOWNSTREAM_RESULT to the output of walk_core 3 (tests/install/run.sh does)"
    with open(result) as f:
        expected = json.load(f)
    sim, controller = walk(robot, library, 3.0)
    assert not expected["fell"]
    assert sim.time == pytest.approx(expected["t"], abs=1e-12)
    assert controller.status["steps"] == expected["steps"] > 4
    assert sim.state()[0][0] == pytest.approx(expected["x"], abs=1e-9)


def test_torques_within_bounds_and_state_is_a_view(robot, library):
    controller = hzdhlip.Controller(robot, library)
    sim = hzdhlip.MujocoSim(robot)
    sim.reset_keyframe("stand")
    state = hzdhlip.RobotState(0.0, *sim.state())
    view = state.q
    view[0] = 0.125
    assert state.q[0] == 0.125  # q is the C++ vector itself
    state.q[:] = sim.state()[0]
    controller.reset(state)
    tau = controller.update(state, hzdhlip.Command())
    assert tau.shape == (robot.nu,) and numpy.all(numpy.abs(tau) <= 33.5)
    assert not controller.status["safe_stop"]
    # The command the tick acted on: v_y within heading.vy_max (0.4 m/s), on flat ground.
    controller.update(state, hzdhlip.Command(0.0, 1.0, 0.0))
    assert controller.status["command"].vy == pytest.approx(0.4)
    assert not controller.status["uneven"]


def test_nan_state_gives_the_safe_state(robot, library):
    controller = hzdhlip.Controller(robot, library)
    sim = hzdhlip.MujocoSim(robot)
    sim.reset_keyframe("stand")
    state = hzdhlip.RobotState(0.0, *sim.state())
    controller.reset(state)
    state.q[3] = float("nan")
    tau = controller.update(state, hzdhlip.Command())
    assert controller.status["safe_stop"] and numpy.all(numpy.isfinite(tau))


def test_wrong_state_size_raises(robot, library):
    controller = hzdhlip.Controller(robot, library)
    with pytest.raises(ValueError, match="size"):
        controller.update(hzdhlip.RobotState(0.0, numpy.zeros(3), numpy.zeros(3)), hzdhlip.Command())
