"""scripts/step_to_step.py against known answers: logs of a linear step-to-step map, written
the way `hzdhlip sim --log` writes them, must give that map back."""
import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "step_to_step.py"
COLUMNS = ["t", "steps", "stance", "hlip_period", "hlip_z0", "fx", "fy", "fz"] + [
    c.format(d) for d in "xy" for c in ("com_{}", "com_v{}", "alip_v{}", "nom_p_{}", "nom_v_{}", "stance_foot_{}", "step_nom_{}")
]
T, Z0 = 0.25, 0.6


def hlip(T, z0):
    lam = np.sqrt(9.81 / z0)
    A = np.array([[np.cosh(lam * T), np.sinh(lam * T) / lam], [lam * np.sinh(lam * T), np.cosh(lam * T)]])
    return A, -A[:, 0]


def deadbeat(A, B):
    adj = np.array([[A[1, 1], -A[0, 1]], [-A[1, 0], A[0, 0]]])
    return np.linalg.solve(np.array([B, adj @ B]), np.array([-np.trace(A), -np.linalg.det(A)]))


def write_log(path, A, B, steps=120, push_at=None, seed=1):
    """Two rows per step (its start and its end) of a sagittal walk in place whose pre-impact
    error obeys e_{k+1} = A e_k + B du_k, the step du_k = K e_k + noise (K the map's deadbeat
    gain, so that it stays bounded). A push force is logged within step `push_at`, whose end
    state is then thrown off the map."""
    rng = np.random.default_rng(seed)
    K = deadbeat(A, B)
    e, du, foot, t, rows = np.array([0.01, -0.05]), 0.0, 0.0, 2.5, []
    for k in range(steps):
        # Step k: from the touchdown at foot (the step du of the last one) to its pre-impact error e.
        pushed = push_at is not None and k == push_at
        if k > 0:
            e = A @ e + B * du + (np.array([0.05, 0.3]) if pushed else 0)
        base = dict(stance="left" if k % 2 == 0 else "right", steps=k, hlip_period=T, hlip_z0=Z0, stance_foot_x=foot)
        rows.append(dict(base, t=t, fx=60.0 if pushed else 0.0))  # the step's start
        t += T
        rows.append(dict(base, t=t, com_x=e[0], com_vx=e[1], alip_vx=e[1]))  # its end, before the touchdown
        du = K @ e + rng.normal(0, 0.03)
        foot += du
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({c: r.get(c, 0) for c in COLUMNS})


def fit(*args):
    out = subprocess.run([sys.executable, str(SCRIPT), *map(str, args), "--json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def test_an_exact_hlip_log_gives_the_hlip_map_back(tmp_path):
    A, B = hlip(T, Z0)
    write_log(tmp_path / "a.csv", A, B)
    s = fit(tmp_path / "a.csv", "--plane", "x", "--after", 0)
    assert np.allclose(s["fit"]["A"], A, atol=1e-6) and np.allclose(s["fit"]["B"], B, atol=1e-6)
    assert np.allclose(s["fit"]["A"], s["hlip"]["A"], atol=1e-6)
    assert max(s["rms_hlip"]) < 1e-9 and max(s["rms_fit"]) < 1e-9
    assert max(s["hlip_gain_on_fit_eigenvalues_abs"]) < 1e-3  # the H-LIP's deadbeat is deadbeat here


def test_another_map_is_identified_and_the_hlip_prediction_misses_it(tmp_path):
    A, B = hlip(T, Z0)
    A2, B2 = A * np.array([[1.2, 1.0], [0.6, 0.9]]), 0.8 * B
    write_log(tmp_path / "b.csv", A2, B2, seed=4)
    s = fit(tmp_path / "b.csv", "--plane", "x", "--after", 0)
    assert np.allclose(s["fit"]["A"], A2, atol=1e-6) and np.allclose(s["fit"]["B"], B2, atol=1e-6)
    assert s["rms_hlip"][1] > 100 * max(s["rms_fit"][1], 1e-12)
    assert max(s["fit_deadbeat_K"]) != pytest.approx(max(s["hlip"]["K"]), abs=1e-3)


def test_a_pushed_step_is_left_out(tmp_path):
    A, B = hlip(T, Z0)
    write_log(tmp_path / "c.csv", A, B, push_at=40)
    s = fit(tmp_path / "c.csv", "--plane", "x", "--after", 0)
    assert max(s["rms_fit"]) < 1e-9  # the push's jump is not in the fit
    assert s["steps"] == 117  # 119 touchdowns, 118 steps between them, less the pushed one


def test_a_missing_log_is_exit_code_2(tmp_path):
    out = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "none.csv")], capture_output=True, text=True)
    assert out.returncode == 2 and "none.csv" in out.stderr and out.stdout == ""
