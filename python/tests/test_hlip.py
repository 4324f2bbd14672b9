"""H-LIP: the bindings give what `hzdhlip hlip --json` gives, and the closed forms."""
import math

import numpy
import pytest

import hzdhlip


@pytest.mark.parametrize("z0,tssp,tdsp,vx,vy,width", [(0.6, 0.25, 0.0, 0.5, 0.0, 0.165), (0.55, 0.3, 0.1, -0.2, 0.1, 0.2)])
def test_hlip_matches_cli(cli, z0, tssp, tdsp, vx, vy, width):
    j = cli("hlip", "--z0", z0, "--tssp", tssp, "--tdsp", tdsp, "--vx", vx, "--vy", vy, "--width", width)
    h = hzdhlip.Hlip(z0=z0, t_ssp=tssp, t_dsp=tdsp)
    assert h.lam == pytest.approx(j["lambda"], rel=1e-14)
    assert h.period == pytest.approx(j["T"], rel=1e-14)
    numpy.testing.assert_allclose(h.A, numpy.array(j["A"]), rtol=1e-14, atol=0)
    numpy.testing.assert_allclose(h.B, numpy.array(j["B"]), rtol=1e-14, atol=0)
    K = h.deadbeat_gain()
    numpy.testing.assert_allclose(K.ravel(), j["K_deadbeat"], rtol=1e-12)
    numpy.testing.assert_allclose(h.closed_loop_eigenvalues(K), j["eig"], atol=1e-12)
    for key in "pvu":
        assert h.orbit_p1(vx)[key] == pytest.approx(j["p1"][key], rel=1e-13, abs=1e-15)
        p2 = h.orbit_p2(vy, width)
        assert p2["left"][key] == pytest.approx(j["p2"]["left"][key], rel=1e-13, abs=1e-15)
        assert p2["right"][key] == pytest.approx(j["p2"]["right"][key], rel=1e-13, abs=1e-15)


def test_step_to_step_map_closed_form():
    # T_D = 0: A = [[cosh, sinh / lam], [lam sinh, cosh]] of lam T, B = -(cosh, lam sinh).
    h = hzdhlip.Hlip(z0=0.6, t_ssp=0.25)
    lam = math.sqrt(9.81 / 0.6)
    c, s = math.cosh(lam * 0.25), math.sinh(lam * 0.25)
    numpy.testing.assert_allclose(h.A, [[c, s / lam], [lam * s, c]], rtol=1e-14)
    numpy.testing.assert_allclose(h.B, [-c, -lam * s], rtol=1e-14)
    # The flow over the whole single support is the same map without the step.
    numpy.testing.assert_allclose(h.flow(0.02, 0.3, 0.25), h.A @ [0.02, 0.3], rtol=1e-13)


def test_bad_parameters_raise_value_error():
    with pytest.raises(ValueError, match="z0"):
        hzdhlip.Hlip(z0=-1.0, t_ssp=0.25)
