#!/usr/bin/env python3
"""The robot's step-to-step map, identified from `hzdhlip sim --log` CSV logs, against the H-LIP's.

Per plane (sagittal x, frontal y), at every touchdown k the pre-impact error
e_k = (p, v) - (p_H, v_H) (the COM relative to the old stance foot and the COM velocity, heading
frame, minus the orbit the regulator aimed at: the columns com_*, nom_p_*, nom_v_*) and the
step actually taken, du_k = (new stance foot - old stance foot) - the orbit's step (step_nom_*).
A least-squares fit of

    e_{k+1} = A e_k + B du_k + c + s_k d        (s_k = +1 in left stance, -1 in right)

over the steps that are autonomous (from `--after` on, no push force during the step, the step
time within `--period-tolerance` of the median) is printed with the H-LIP's A, B for the median step time
(T, z0 from the log's hlip_period and hlip_z0), the RMS of both predictions over all steps and
over the perturbed ones (|e_k,v| > `--perturbed`), and the eigenvalues of the H-LIP deadbeat
gain K (its entries scaled by `--gain-scale`, the controller's stepping.gain_scale_*) closed
on the fitted map (A + B K): near 0 where the H-LIP's gain is deadbeat for the
robot as well.

    scripts/step_to_step.py LOG.csv [LOG.csv ...] [--plane y] [--velocity alip] [--json]

Needs numpy (Debian: python3-numpy).
"""
import argparse
import csv
import json
import sys

import numpy as np

GRAVITY = 9.81


def touchdowns(path, plane, velocity, after):
    """Per touchdown: error e, step du, step time, stance sign, and whether a push acted."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return []
    vcol = {"com": f"com_v{plane}", "alip": f"alip_v{plane}"}[velocity]
    out = []
    pushed = False
    for a, b in zip(rows, rows[1:]):
        pushed = pushed or any(float(a[c]) != 0.0 for c in ("fx", "fy", "fz"))
        if a["steps"] == b["steps"]:
            continue
        if float(b["t"]) < after:  # the steps out of standing
            pushed = False
            continue
        g = lambda r, k: float(r[k])  # noqa: E731
        e = np.array([g(a, f"com_{plane}") - g(a, f"nom_p_{plane}"), g(a, vcol) - g(a, f"nom_v_{plane}")])
        du = g(b, f"stance_foot_{plane}") - g(a, f"stance_foot_{plane}") - g(a, f"step_nom_{plane}")
        out.append(dict(e=e, du=du, T=g(a, "hlip_period"), z0=g(a, "hlip_z0"),
                        side=1.0 if a["stance"] == "left" else -1.0, pushed=pushed))
        pushed = False
    return out


def hlip_map(T, z0):
    lam = np.sqrt(GRAVITY / z0)
    A = np.array([[np.cosh(lam * T), np.sinh(lam * T) / lam], [lam * np.sinh(lam * T), np.cosh(lam * T)]])
    return A, -A[:, 0]


def deadbeat(A, B):
    """K with A + B K nilpotent (trace and determinant 0)."""
    adj = np.array([[A[1, 1], -A[0, 1]], [-A[1, 0], A[0, 0]]])
    M = np.array([B, adj @ B])
    return np.linalg.solve(M, np.array([-np.trace(A), -np.linalg.det(A)]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("logs", nargs="+", help="CSV logs of hzdhlip sim --log")
    ap.add_argument("--plane", choices=["x", "y"], default="y", help="sagittal x or frontal y (default)")
    ap.add_argument("--velocity", choices=["com", "alip"], default="com",
                    help="the velocity state: the COM's (default, as the push metric) or the ALIP's L / (m h)")
    ap.add_argument("--period-tolerance", type=float, default=0.005, help="steps within this of the median step time [s]")
    ap.add_argument("--after", type=float, default=2.0, help="touchdowns from this time on [s] (default 2: not the steps out of standing)")
    ap.add_argument("--perturbed", type=float, default=0.05, help="a step is perturbed above this |e_v| [m/s]")
    ap.add_argument("--gain-scale", type=float, nargs=2, default=[1.0, 1.0], metavar=("S_P", "S_V"),
                    help="the plane's stepping.gain_scale: the eigenvalues are of K scaled by it (default 1 1)")
    ap.add_argument("--json", action="store_true", help="one JSON summary on stdout")
    args = ap.parse_args()

    X, U, Y, T, S, Z = [], [], [], [], [], []
    for path in args.logs:
        try:
            tds = touchdowns(path, args.plane, args.velocity, args.after)
        except OSError as err:
            print(f"step_to_step.py: {path}: {err.strerror}", file=sys.stderr)
            return 2
        except KeyError as err:
            print(f"step_to_step.py: {path}: no column {err} (a log of hzdhlip sim --log?)", file=sys.stderr)
            return 2
        except ValueError as err:
            print(f"step_to_step.py: {path}: {err}", file=sys.stderr)
            return 2
        for k, n in zip(tds, tds[1:]):
            if n["pushed"]:  # a push acted during step k
                continue
            X.append(k["e"]), U.append(k["du"]), Y.append(n["e"]), T.append(k["T"]), S.append(k["side"]), Z.append(k["z0"])
    X, U, Y, T, S = map(np.array, (X, U, Y, T, S))
    if len(X) < 8:
        print("step_to_step.py: fewer than 8 autonomous steps in the logs", file=sys.stderr)
        return 2
    Tm = float(np.median(T))
    keep = np.abs(T - Tm) <= args.period_tolerance
    M = np.column_stack([X, U, np.ones(len(X)), S])[keep]
    Yk, Xk = Y[keep], X[keep]
    coef = np.linalg.lstsq(M, Yk, rcond=None)[0].T  # 2 x 5: A | B | c | d
    A_fit, B_fit = coef[:, :2], coef[:, 2]
    A_h, B_h = hlip_map(Tm, float(np.median(Z)))
    pert = np.abs(Xk[:, 1]) > args.perturbed

    def rms(pred, sel):
        return np.sqrt(((Yk[sel] - pred[sel]) ** 2).mean(axis=0)).tolist() if sel.any() else [float("nan")] * 2

    every = np.ones(len(Yk), bool)
    pred_fit, pred_h = M @ coef.T, Xk @ A_h.T + np.outer(M[:, 2], B_h)
    K_h = deadbeat(A_h, B_h) * np.array(args.gain_scale)
    summary = {
        "plane": args.plane, "velocity": args.velocity, "steps": int(keep.sum()), "perturbed_steps": int(pert.sum()),
        "step_time": Tm, "fit": {"A": A_fit.tolist(), "B": B_fit.tolist(), "c": coef[:, 3].tolist(), "d": coef[:, 4].tolist()},
        "hlip": {"A": A_h.tolist(), "B": B_h.tolist(), "K": K_h.tolist()},
        "rms_fit": rms(pred_fit, every), "rms_hlip": rms(pred_h, every),
        "rms_fit_perturbed": rms(pred_fit, pert), "rms_hlip_perturbed": rms(pred_h, pert),
        "hlip_gain_on_fit_eigenvalues_abs": np.abs(np.linalg.eigvals(A_fit + np.outer(B_fit, K_h))).tolist(),
        "fit_deadbeat_K": deadbeat(A_fit, B_fit).tolist(),
    }
    if args.json:
        print(json.dumps(summary))
        return 0
    f = lambda v: " ".join(f"{x:+.4f}" for x in v)  # noqa: E731
    print(f"plane {args.plane}, velocity {args.velocity}: {summary['steps']} steps at T = {Tm:.4f} s "
          f"({summary['perturbed_steps']} perturbed)")
    for r in range(2):
        print(f"  fit   row {'pv'[r]}: A {f(A_fit[r])}  B {B_fit[r]:+.4f}  c {coef[r, 3]:+.4f}  d {coef[r, 4]:+.4f}")
    for r in range(2):
        print(f"  H-LIP row {'pv'[r]}: A {f(A_h[r])}  B {B_h[r]:+.4f}")
    print(f"  RMS (p, v), all steps:       fit {f(summary['rms_fit'])}   H-LIP {f(summary['rms_hlip'])}")
    print(f"  RMS (p, v), perturbed steps: fit {f(summary['rms_fit_perturbed'])}   H-LIP {f(summary['rms_hlip_perturbed'])}")
    print(f"  H-LIP deadbeat K scaled {f(K_h)}; |eig(A_fit + B_fit K)| {f(summary['hlip_gain_on_fit_eigenvalues_abs'])}; "
          f"the fit's deadbeat K {f(summary['fit_deadbeat_K'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
