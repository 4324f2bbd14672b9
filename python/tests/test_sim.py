"""The closed loop: a 3 s simulation's metrics equal `hzdhlip sim --json`'s, its log holds
every control tick, and a sweep's cells count what the single runs give."""

import pytest

import hzdhlip

# Wall-clock figures, different in every run.
TIMING = {"realtime_factor", "control_us_mean", "control_us_max"}


@pytest.fixture(scope="module")
def setup():
    return hzdhlip.SimSetup()


@pytest.fixture(scope="module")
def walk(setup, fixture_path):
    return hzdhlip.simulate(setup, fixture_path("walk_3s.yaml"))


def test_metrics_equal_the_cli(walk, cli, fixture_path):
    metrics, _ = walk
    j = cli("sim", fixture_path("walk_3s.yaml"), "-q")
    assert not metrics["fell"] and metrics["steps"] > 0
    for key, value in j.items():
        if key in TIMING or key == "outputs":
            continue
        if isinstance(value, float):
            assert metrics[key] == pytest.approx(value, rel=1e-12, abs=1e-12), key
        else:
            assert metrics[key] == value, key
    assert set(metrics) - TIMING <= set(j) - TIMING


def test_log_has_every_tick(walk):
    metrics, log = walk
    t = log["t"]
    ticks = len(t)
    assert ticks == pytest.approx(3.0 / (t[1] - t[0]), abs=1)
    assert t[-1] < metrics["sim_time"] <= t[-1] + (t[1] - t[0]) + 1e-9
    assert set(log["stance"]) <= {"left", "right"}
    assert int(log["steps"][-1]) == metrics["steps"]
    # The commanded speed ramps to 0.3 m/s over the first second (the scenario).
    assert log["cmd_vx"][-1] == pytest.approx(0.3)
    assert all(len(v) == ticks for v in log.values())


def test_sweep_cells_count_the_single_runs(setup, fixture_path, tmp_path):
    result = hzdhlip.run_sweep(setup, fixture_path("speeds_sweep.yaml"), jobs=2)
    assert result["runs"] == 2 and result["axes"] == ["vx"]
    assert [c["values"] for c in result["cells"]] == [["0.2"], ["0.4"]]
    for cell, vx in zip(result["cells"], (0.2, 0.4)):
        scenario = tmp_path / f"walk_{vx}.yaml"
        text = open(fixture_path("walk_3s.yaml")).read().replace("[1.0, 0.3, 0.0, 0.0]", f"[1.0, {vx}, 0.0, 0.0]")
        scenario.write_text(text)
        metrics, _ = hzdhlip.simulate(setup, scenario, log=False)
        assert cell["runs"] == 1 and cell["errors"] == 0
        assert cell["falls"] == int(metrics["fell"])
        assert cell["successes"] == int(not metrics["fell"])


def test_bad_scenario_names_the_key(setup, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("duration: -1\n")
    with pytest.raises(ValueError, match="duration"):
        hzdhlip.simulate(setup, bad)
