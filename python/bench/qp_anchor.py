"""One constrained control step of two Pandas in DQ Robotics (Python) beside cdts', in the same
run: the anchor of the QP controller's speed.

    python python/bench/qp_anchor.py

DQ Robotics' step: the relative and absolute pose Jacobians of its DQ_CooperativeDualTaskSpace
(14 joints), the pose errors, 36 point-to-point distance Jacobians between the joint origins of
links 3-7 and the flange of one arm and of the other (pose_jacobian to each link, translation
Jacobian, point_to_point_distance_jacobian), joint limits as bounds, and the QP by its
DQ_QuadprogSolver (quadprog, an active-set solver), as DQ_ClassicQPController asks it. cdts'
step: cdts.QPController on the same two arms (the relative and absolute tasks, the 36 capsule
pairs, joint position and velocity limits), from Python, at a configuration where VFIs are
active. Best of five rounds of timed loops; the Rust step alone is `cdts bench`'s
qp_control_step (Clarabel) and qp_control_step_osqp (OSQP, in a build with the `osqp` feature):

    python python/bench/qp_anchor.py --cdts target/release/cdts

runs that binary's `cdts bench --json` between the rounds and prints its steps over the anchor."""

import argparse
import json
import subprocess
import time

import numpy as np
from dqrobotics import DQ, vec4, vec8
from dqrobotics.robot_modeling import DQ_CooperativeDualTaskSpace, DQ_Kinematics
from dqrobotics.robots import FrankaEmikaPandaRobot
from dqrobotics.solvers import DQ_QuadprogSolver

import cdts


def best_us(f, calls=200, rounds=5):
    f()
    best = float("inf")
    for _ in range(rounds):
        t = time.perf_counter()
        for _ in range(calls):
            f()
        best = min(best, (time.perf_counter() - t) / calls * 1e6)
    return best


def dqrobotics_step():
    r1, r2 = FrankaEmikaPandaRobot.kinematics(), FrankaEmikaPandaRobot.kinematics()
    r2.set_reference_frame(DQ([1, 0, 0, 0, 0, 0, -0.4, 0]))
    r1.set_reference_frame(DQ([1, 0, 0, 0, 0, 0, 0.4, 0]))
    space = DQ_CooperativeDualTaskSpace(r1, r2)
    solver = DQ_QuadprogSolver()
    q = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785] * 2)
    xr_d, xa_d = space.relative_pose(q + 0.1), space.absolute_pose(q + 0.1)
    links = [3, 4, 5, 6, 7]  # pose_jacobian(q, i): frames of joints 3-7 (0-based 2-6) and the flange
    lower, upper = np.tile([-2.9, -1.76, -2.9, -3.07, -2.9, -0.02, -2.9], 2), np.tile([2.9, 1.76, 2.9, -0.07, 2.9, 3.75, 2.9], 2)

    def step():
        Jr, Ja = space.relative_pose_jacobian(q), space.absolute_pose_jacobian(q)
        e = np.concatenate([vec8(space.relative_pose(q) - xr_d), vec8(space.absolute_pose(q) - xa_d)])
        J = np.vstack([Jr, Ja])
        H = J.T @ J + 1e-3 * np.eye(14)
        f = 5.0 * J.T @ e
        points = []
        for robot, qi in ((r1, q[:7]), (r2, q[7:])):
            arm = []
            for i in links + [7]:
                Ji = robot.pose_jacobian(qi, i - 1) if i < 7 else robot.pose_jacobian(qi)
                xi = robot.fkm(qi, i - 1) if i < 7 else robot.fkm(qi)
                arm.append((xi.translation(), DQ_Kinematics.translation_jacobian(Ji, xi)))
            points.append(arm)
        rows, b = [], []
        for t1, Jt1 in points[0]:
            for t2, Jt2 in points[1]:
                d1 = DQ_Kinematics.point_to_point_distance_jacobian(Jt1, t1, t2)
                d2 = DQ_Kinematics.point_to_point_distance_jacobian(Jt2, t2, t1)
                row = np.zeros(14)
                row[: Jt1.shape[1]] = d1.ravel()
                row[7 : 7 + Jt2.shape[1]] = d2.ravel()
                D = np.sum((vec4(t1 - t2)) ** 2)
                rows.append(-row)
                b.append(2.0 * (D - 0.15**2))
        A = np.vstack([np.array(rows), np.eye(14), -np.eye(14)])
        b = np.concatenate([b, np.minimum(2.0, 2.0 * (upper - q)), np.minimum(2.0, 2.0 * (q - lower))])
        return solver.solve_quadratic_program(H, f, A, b, None, None)

    return step


def cdts_step():
    arm = cdts.DualArm.panda(algebra="dq")
    controller = cdts.QPController(arm, safe_distance=0.03)
    q = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785] * 2)
    s = arm.evaluate(q + 0.1)
    tasks = [cdts.Task.reach_motor("Mr", s.Mr), cdts.Task.reach_motor("Ma", s.Ma)]
    return lambda: controller.step(q, tasks)


def rust_steps(binary):
    """The Rust steps (µs, per algebra) of `binary bench --json`."""
    report = json.loads(subprocess.run([binary, "bench", "--json", "--millis", "300"], check=True, capture_output=True, text=True).stdout)
    rows = ("qp_control_step", "qp_control_step_osqp")
    return {row: {a: ns / 1e3 for a, ns in report[row].items() if ns is not None} for row in rows if row in report}


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cdts", help="a cdts binary whose `bench` steps are measured between the rounds")
    args = parser.parse_args()
    theirs, ours = dqrobotics_step(), cdts_step()
    rounds, rust = [], []
    for _ in range(3):
        rounds.append((best_us(theirs, 50, 1), best_us(ours, 200, 1)))
        if args.cdts:
            rust.append(rust_steps(args.cdts))
    t, o = min(r[0] for r in rounds), min(r[1] for r in rounds)
    print(f"DQ Robotics step (Python, quadprog): {t:.0f} µs")
    print(f"cdts.QPController.step (Python, Clarabel): {o:.0f} µs")
    print(f"cdts / DQ Robotics: {o / t:.3f}")
    for row in rust[0] if rust else []:
        for algebra in rust[0][row]:
            best = min(r[row][algebra] for r in rust)
            print(f"{row} {algebra} (Rust, best of 3): {best:.0f} µs, / DQ Robotics: {best / t:.3f}")
