"""Per-call times from Python of cdts beside Pinocchio and DQ Robotics, in the same run, and the
batch rate against a single-threaded loop and the Rust kernel's own rate (``cdts bench``).

    python python/bench/bench.py [--rust path/to/cdts]

Each figure is the best of five rounds of a timed loop (load bursts on a shared machine only
ever add time)."""

import argparse
import json
import os
import site
import subprocess
import time

import numpy as np

import cdts


def best_us(f, calls=20000, rounds=5):
    f()
    best = float("inf")
    for _ in range(rounds):
        t = time.perf_counter()
        for _ in range(calls):
            f()
        best = min(best, (time.perf_counter() - t) / calls * 1e6)
    return best


def robots_dir():
    for base in site.getsitepackages():
        path = os.path.join(base, "cmeel.prefix", "share", "example-robot-data", "robots")
        if os.path.isdir(path):
            return path
    return None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--rust", help="the cdts program, for the Rust kernel's own rate", default=None)
    args = parser.parse_args()
    q7 = np.array([0.1, -0.6, 0.2, -2.1, 0.3, 1.7, 0.8])
    q14 = np.concatenate([q7, q7[::-1] * 0.9])
    rows = []
    chain = cdts.Chain.panda(algebra="dq")
    rows.append(("cdts Chain.fk", best_us(lambda: chain.fk(q7))))
    rows.append(("cdts Chain.jacobian", best_us(lambda: chain.jacobian(q7))))
    rows.append(("cdts Chain.geometric_jacobian (LWA)", best_us(lambda: chain.geometric_jacobian(q7))))
    robots = robots_dir()
    try:
        import pinocchio as pin

        model = pin.buildModelFromUrdf(os.path.join(robots, "panda_description/urdf/panda.urdf"))
        model = pin.buildReducedModel(model, [8, 9], pin.neutral(model))
        data, fid = model.createData(), model.getFrameId("panda_hand_tcp")

        def pin_fk():
            pin.forwardKinematics(model, data, q7)
            pin.updateFramePlacement(model, data, fid)

        rows.append(("pin forwardKinematics + updateFramePlacement", best_us(pin_fk)))
        rows.append(
            (
                "pin computeFrameJacobian (LWA)",
                best_us(lambda: pin.computeFrameJacobian(model, data, q7, fid, pin.LOCAL_WORLD_ALIGNED)),
            )
        )
    except ImportError:
        pass
    try:
        from dqrobotics.robots import FrankaEmikaPandaRobot

        robot = FrankaEmikaPandaRobot.kinematics()
        rows.append(("dqrobotics fkm", best_us(lambda: robot.fkm(q7))))
        rows.append(("dqrobotics pose_jacobian", best_us(lambda: robot.pose_jacobian(q7), calls=5000)))
    except ImportError:
        pass
    for algebra in ["dq", "cga"]:
        arm = cdts.DualArm.panda(algebra=algebra)
        rows.append((f"cdts DualArm.evaluate ({algebra})", best_us(lambda: arm.evaluate(q14))))

        def with_arrays():
            s = arm.evaluate(q14)
            return s.Mr, s.Ma, s.Jr, s.Ja

        rows.append((f"cdts DualArm.evaluate + Mr, Ma, Jr, Ja ({algebra})", best_us(with_arrays)))
    print("| call | µs per call |\n|---|---|")
    for name, us in rows:
        print(f"| {name} | {us:.2f} |")
    n = 100_000
    Q = np.random.default_rng(0).uniform(-1.5, 1.5, (n, 14))
    print("\n| batch of 10^5 two-arm configurations | µs per configuration |\n|---|---|")
    for algebra in ["dq", "cga"]:
        arm = cdts.DualArm.panda(algebra=algebra)
        arm.evaluate_batch(Q[:1000])
        batch = min(_timed(lambda: arm.evaluate_batch(Q)) for _ in range(3)) / n * 1e6
        loop = min(_timed(lambda: [arm.evaluate(q) for q in Q[:20000]]) for _ in range(3)) / 20000 * 1e6
        out = arm.evaluate_batch(Q)
        out.Mr  # the arrays exist: later batches write into them
        reused = min(_timed(lambda: arm.evaluate_batch(Q, out=out)) for _ in range(3)) / n * 1e6
        print(f"| evaluate_batch ({algebra}) | {batch:.3f} |")
        print(f"| evaluate_batch into its previous arrays (out=, {algebra}) | {reused:.3f} |")
        print(f"| loop of evaluate ({algebra}, one thread) | {loop:.3f} |")
        print(f"| batch speed-up over the loop ({algebra}) | {loop / batch:.2f}x |")
    if args.rust:
        out = subprocess.run([args.rust, "bench", "--json", "--millis", "300"], capture_output=True, text=True, check=True)
        kernels = json.loads(out.stdout)
        # `cdts bench`'s pointpair kernel is the CDTS and the point pair together.
        for algebra, kernel in [("dq", "cdts"), ("cga", "pointpair")]:
            print(f"| Rust kernel `{kernel}`, one thread ({algebra}) | {kernels[kernel][algebra] / 1000:.3f} |")


def _timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


if __name__ == "__main__":
    main()
