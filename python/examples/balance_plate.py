"""Paper Section IV-D in Python: both hands lift a plate 0.2 m and hold it level through three
pushes, by MPC (iLQR over the joint-space double integrator, horizon 10 x 0.01 s, eq. 26), as
`cdts experiments --plant double-integrator balance-plate` does — the same tasks, weights,
phases and pushes, for CGA (its conformal lines) and DQ (Plücker lines). Checks, by
dual-quaternion kinematics of the simulated configurations: the height at the end of the lift,
the tilt and the grasp error after each push, no NaN, no failed step, and both algebras' joint
trajectories agreeing.

    python python/examples/balance_plate.py [--out DIR]
"""

import argparse
import json
import os
import sys
import time

import numpy as np

import cdts
from example_checks import failed_steps, report

DT, PLANT_DT, DURATION, LIFT_END, LIFT = 0.01, 0.001, 7.0, 1.5, 0.2
from cdts.balance_scenario import WEIGHTS, grasp  # the Rust experiment's weights and grasp geometry
# The Rust experiment's pushes on the double integrator (experiments/src/balance.rs, `pushes`):
# at 2 s (arm 2's link 4 in the rigid-body plants), 3.5 s (arm 1's link 5) and 5 s (the plate),
# each a displacement and a velocity impulse of [q1; q2].
Z = [0.0] * 7
PUSHES = [
    (2.0, Z + [0.06, -0.05, 0.04, 0.05, 0.0, 0.03, 0.0], Z + [0.5, -0.4, 0.0, 0.3, 0.0, 0.2, 0.0]),
    (3.5, [-0.05, 0.04, 0.0, -0.04, 0.05, 0.0, 0.0] + Z, [-0.4, 0.3, 0.2, 0.0, -0.3, 0.0, 0.0] + Z),
    (
        5.0,
        [0.04, 0.05, 0.0, 0.04, 0.0, -0.03, 0.0, -0.04, -0.03, 0.03, 0.0, 0.04, 0.0, 0.0],
        [0.3, 0.3, 0.0, 0.2, 0.0, -0.2, 0.0, -0.3, -0.2, 0.2, 0.0, 0.3, 0.0, 0.0],
    ),
]


def ready():
    q = np.array([0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0, np.pi / 2, np.pi / 4])
    return np.concatenate([q, q])


def metrics(s, g, z0):
    """Tilt (deg), grasp error (m) and height of the absolute frame."""
    r1, p1, r2, p2 = s.T1[:3, :3], s.T1[:3, 3], s.T2[:3, :3], s.T2[:3, 3]
    tilt = np.degrees(np.arccos(min(1.0, abs(s.Ta[2, 2]))))
    off = lambda p, o, u: np.linalg.norm(np.cross(p - o, u))
    error = off(p2, p1, r1 @ g[0]) + off(p1, p2, r2 @ g[1]) + abs(np.linalg.norm(p2 - p1) - g[2])
    return tilt, error, s.Ta[2, 3] - z0


def run(algebra, q0):
    arm = cdts.DualArm.panda(algebra=algebra)
    reference = cdts.DualArm.panda(algebra="dq")
    s0 = reference.evaluate(q0)
    g, z0 = grasp(s0), s0.Ta[2, 3]
    target = s0.Ta.copy()
    target[2, 3] += LIFT
    w = WEIGHTS
    lines = cdts.Task.line_alignment(([0, 0, 0], g[0]), ([0, 0, 0], g[1]))
    distance = cdts.Task.distance(g[2])
    lift = [
        (cdts.Task.reach_pose("Ma", target), w["lift"] * arm.generator_scale),
        (lines, w["grasp"]),
        (distance, w["distance"]),
    ]
    hold = [
        (lines, w["grasp"]),
        (cdts.Task.absolute_axis([0, 0, 1]), w["axis"]),
        (distance, w["distance"]),
        (cdts.Task.position("Ma", target[:3, 3]), w["hold"]),
    ]
    mpc = cdts.Mpc(arm, lift, max_rows=cdts.residual(arm, hold, q0)[0].size)
    n = arm.dof
    x = np.concatenate([q0, np.zeros(n)])
    series = dict(time=[], tilt_deg=[], grasp_error_m=[], height_m=[], status=[], q=[], step_us=[])
    for step in range(int(round(DURATION / DT))):
        t = step * DT
        for time_, displacement, impulse in PUSHES:
            if abs(time_ - t) < 0.5 * DT:
                x[:n] += displacement
                x[n:] += impulse
        if abs(t - LIFT_END) < 0.5 * DT:
            mpc.set_tasks(hold)
        start = time.perf_counter()
        u = mpc.step(x)
        series["step_us"].append((time.perf_counter() - start) * 1e6)
        tilt, error, height = metrics(reference.evaluate(x[:n]), g, z0)
        for key, value in zip(["time", "tilt_deg", "grasp_error_m", "height_m"], [t, tilt, error, height]):
            series[key].append(float(value))
        series["status"].append(mpc.report["status"])
        series["q"].append(x[:n].tolist())
        for _ in range(int(round(DT / PLANT_DT))):  # the plant: the double integrator at 1 kHz
            x[:n] += PLANT_DT * x[n:] + 0.5 * PLANT_DT**2 * u
            x[n:] += PLANT_DT * u
    return series


def window_max(series, key, lo, hi):
    values = [v for t, v in zip(series["time"], series[key]) if lo <= t < hi]
    return float(max(values)) if values else 0.0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", help="write balance_plate.json here")
    args = parser.parse_args()
    q0 = ready()
    runs = {a: run(a, q0) for a in ["cga", "dq"]}
    windows = [(LIFT_END + 0.3, PUSHES[0][0], "before the first push")]
    for i, p in enumerate(PUSHES):
        end = PUSHES[i + 1][0] if i + 1 < len(PUSHES) else DURATION
        windows.append((p[0] + 1.0, end, f"1 s after the push at {p[0]} s"))
    checks = []
    for a, s in runs.items():
        lifted = next(i for i, t in enumerate(s["time"]) if t >= LIFT_END)
        checks.append((f"{a}: lifted {LIFT} m at {LIFT_END} s, height error (m)", abs(s["height_m"][lifted] - LIFT), 5e-3))
        for lo, hi, what in windows:
            checks.append((f"{a}: tilt {what} (deg)", window_max(s, "tilt_deg", lo, hi), 1.0))
            checks.append((f"{a}: grasp error {what} (m)", window_max(s, "grasp_error_m", lo, hi), 1e-3))
        finite = np.all(np.isfinite(s["q"])) and np.all(np.isfinite(s["tilt_deg"]))
        checks.append((f"{a}: NaN present (0 = none)", 0.0 if finite else 1.0, 0.0))
        checks.append((f"{a}: MPC steps with a failed solve", failed_steps(s["status"]), 0.0))
    difference = float(np.abs(np.array(runs["cga"]["q"]) - np.array(runs["dq"]["q"])).max())
    checks.append(("CGA and DQ joint trajectories agree (rad)", difference, 1e-6))
    passed = report(checks)
    for a, s in runs.items():
        print(f"{a}: MPC step median {np.median(s['step_us']):.0f} µs from Python")
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "balance_plate.json"), "w") as f:
            record = {"plant": "double-integrator", "series": [{"algebra": a, **s} for a, s in runs.items()]}
            record["checks"] = [{"name": n, "value": v, "bound": b} for n, v, b in checks]
            json.dump(record, f)
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main())
