"""Paper Section IV-B in Python: both end effectors onto a circle, the relative motor kept close
to its start — `min |log(M̃r(q0) Mr(q))|² s.t. C × P_cdts = 0` (eq. 23), by the augmented
Lagrangian, as `cdts experiments reach-circle` does. Checks the same things, from the final
configuration by an independent computation (positions from the homogeneous matrices of a
dual-quaternion arm, the distance to the circle by plain geometry).

    python python/examples/reach_circle.py [--out DIR]
"""

import argparse
import json
import os
import sys

import numpy as np

import cdts

CENTER, NORMAL, RADIUS = np.array([0.45, 0.0, 0.42]), np.array([1.0, 0.0, 0.0]), 0.3


def ready():
    q = np.array([0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0, np.pi / 2, np.pi / 4])
    return np.concatenate([q, q])


def circle_distance(p):
    d = p - CENTER
    along = d @ NORMAL
    return float(np.hypot(along, np.linalg.norm(d - along * NORMAL) - RADIUS))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", help="write reach_circle.json here")
    args = parser.parse_args()
    arm = cdts.DualArm.panda(algebra="cga")
    q0 = ready()
    start = arm.evaluate(q0)
    result = cdts.solve(
        arm,
        objective=[cdts.Task.reach_motor("Mr", start.Mr)],
        q0=q0,
        constraints=[cdts.Task.point_pair_in_circle(CENTER, NORMAL, RADIUS)],
        method="augmented_lagrangian",
    )
    final = cdts.DualArm.panda(algebra="dq").evaluate(result["q"])
    p1, p2 = final.T1[:3, 3], final.T2[:3, 3]
    checks = [
        ("left end effector to the circle (m)", circle_distance(p1), "<=", 1e-6),
        ("right end effector to the circle (m)", circle_distance(p2), "<=", 1e-6),
        ("end effectors apart (m)", float(np.linalg.norm(p1 - p2)), ">=", 0.1),
    ]
    passed = True
    print(f"status {result['status']}, {result['iterations']} iterations, |c| {result['constraint_norm']:.2e}")
    for name, value, op, bound in checks:
        ok = value <= bound if op == "<=" else value >= bound
        passed &= ok
        print(f"{'pass' if ok else 'FAIL'}  {name}: {value:.3e} {op} {bound:g}")
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "reach_circle.json"), "w") as f:
            record = {"q_initial": q0.tolist(), "q_final": result["q"].tolist(), "status": result["status"]}
            record["checks"] = [{"name": n, "value": v, "bound": b, "op": o} for n, v, o, b in checks]
            json.dump(record, f, indent=1)
    return 0 if passed and result["success"] else 1


if __name__ == "__main__":
    sys.exit(main())
