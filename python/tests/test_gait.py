"""Gaits and libraries: the file contents, outputs at a phase, the convex blend."""
import numpy
import pytest

import hzdhlip


def test_library_is_sorted_and_blends_at_its_speeds(library):
    speeds = library.speeds
    assert len(library) == len(speeds) >= 2 and speeds == sorted(speeds)
    b = library.blend_weights(speeds[1])
    assert (b["lo"], b["hi"], b["w_hi"], b["clamped"]) in [(1, 2, 0.0, False), (0, 1, 1.0, False)]
    below = library.blend_weights(speeds[0] - 1.0)
    assert below["clamped"] and below["w_hi"] == 0.0 and below["lo"] == 0


def test_interpolated_outputs_are_the_convex_combination(library):
    lo, hi = library[0], library[1]
    vx = 0.25 * lo.vx + 0.75 * hi.vx
    g = library.interpolate(vx)
    assert g.vx == pytest.approx(vx)
    assert g.solver_status == "interpolated"
    for tau in (0.0, 0.3, 1.0):
        # Outputs are linear in the Bezier coefficients, so they blend like them.
        numpy.testing.assert_allclose(g.outputs(tau), 0.25 * lo.outputs(tau) + 0.75 * hi.outputs(tau), atol=1e-12)
    numpy.testing.assert_allclose(g.q, 0.25 * lo.q + 0.75 * hi.q, atol=1e-12)


def test_gait_outputs_and_nodes(library, robot):
    g = library[0]
    names = g.output_names
    assert names[0] == "com_z" and len(names) == robot.nu
    y = g.outputs(0.5)
    assert y[0] == g.output("com_z", 0.5)
    assert g.q.shape == (len(g.time), robot.n) and g.time[-1] == pytest.approx(g.period)
    # The COM height output starts on the node trajectory's COM height (relative to the stance foot).
    assert g.output("com_z", 0.0) == pytest.approx(g.com[0, 2], abs=1e-6)
    with pytest.raises(ValueError, match="no_such_output"):
        g.output("no_such_output", 0.5)


def test_gait_file_round_trip(library, tmp_path):
    g = library[2]
    g.save(tmp_path / "g.yaml")
    r = hzdhlip.load_gait(tmp_path / "g.yaml")
    assert r.vx == g.vx and r.period == g.period and r.output_names == g.output_names
    numpy.testing.assert_array_equal(r.q, g.q)
    numpy.testing.assert_array_equal(r.outputs(0.7), g.outputs(0.7))


def test_missing_file_names_the_file(tmp_path):
    with pytest.raises(ValueError, match="nope.yaml"):
        hzdhlip.load_gait_library(tmp_path / "nope.yaml")
