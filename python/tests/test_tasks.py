"""Tasks, solvers and MPC from Python: every task's Jacobian against central differences in
every algebra that expresses it, the algebras' formulations agreeing, typed refusals, and the two
examples reproducing the Rust experiments."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import cdts

T = cdts.Task
HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def ready():
    q = np.array([0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0, np.pi / 2, np.pi / 4])
    return np.concatenate([q, q])


def every_algebra():
    pose = np.eye(4)
    pose[:3, 3] = [0.4, 0.1, 0.5]
    return [
        T.reach_pose("Ma", pose),
        T.reach_motor("Mr", cdts.DualArm.panda(algebra="dq").evaluate(ready()).Mr),
        T.position("M1", [0.5, 0.2, 0.3]),
        T.distance(0.3),
        T.point_on_plane("M1", [0.2, -0.3, 1.0], 0.4),
        T.line_alignment(([0, 0, 0], [1, 0, 0]), ([0.1, 0, -0.03], [0.2, 1.0, -0.1])),
        T.absolute_axis([0, 0, 1]),
        T.joint_target(ready()),
    ]


CGA_ONLY = [
    T.cooperative_point([0.45, 0.32, 0.32]),
    T.point_pair_in_circle([0.45, 0.0, 0.42], [1, 0, 0], 0.3),
    T.point_pair_in_sphere([0.45, 0.0, 0.42], 0.4),
    T.point_on_sphere("M2", [0.45, 0.0, 0.42], 0.4),
]


def fd_error(arm, task, q, h=1e-6):
    value, jacobian = cdts.residual(arm, [task], q)
    fd = np.stack(
        [(cdts.residual(arm, [task], q + h * e)[0] - cdts.residual(arm, [task], q - h * e)[0]) / (2 * h) for e in np.eye(q.size)],
        axis=1,
    )
    return np.abs(fd - jacobian).max() / (1.0 + np.abs(jacobian).max())


@pytest.mark.parametrize("algebra", ["cga", "dq", "pga"])
def test_every_task_jacobian_is_its_derivative(algebra):
    arm = cdts.DualArm.panda(algebra=algebra)
    q = ready() + 0.1 * np.sin(np.arange(14.0))
    tasks = every_algebra() + (CGA_ONLY if algebra == "cga" else [])
    for task in tasks:
        assert fd_error(arm, task, q) < 1e-7, task


@pytest.mark.parametrize("algebra", ["dq", "pga"])
def test_conformal_tasks_are_refused_where_the_algebra_has_no_primitive(algebra):
    arm = cdts.DualArm.panda(algebra=algebra)
    for task in CGA_ONLY:
        with pytest.raises(ValueError, match=f"not expressible in {algebra}"):
            cdts.residual(arm, [task], ready())


def test_the_formulations_agree_across_algebras():
    # Distance and point on a plane: CGA's, PGA's and DQ's residuals are the same numbers.
    q = ready() + 0.2 * np.cos(np.arange(14.0))
    for task in [T.distance(0.3), T.point_on_plane("M1", [0.2, -0.3, 1.0], 0.4), T.absolute_axis([0, 0, 1])]:
        values = [np.abs(cdts.residual(cdts.DualArm.panda(algebra=a), [task], q)[0]) for a in ["cga", "dq", "pga"]]
        norms = [np.linalg.norm(v) for v in values]
        assert max(norms) - min(norms) < 1e-12 * (1 + max(norms)), (task, norms)


def test_solve_reaches_a_pose_in_every_algebra():
    target = cdts.DualArm.panda(algebra="dq").evaluate(ready() + 0.15).Ta
    solutions = []
    for algebra in ["cga", "dq", "pga"]:
        arm = cdts.DualArm.panda(algebra=algebra)
        r = cdts.solve(arm, [(T.reach_pose("Ma", target), arm.generator_scale)], ready())
        assert r["success"] and r["residual_norm"] < 1e-10, r
        assert np.abs(arm.evaluate(r["q"]).Ta - target).max() < 1e-9
        solutions.append(r["q"])
    assert np.abs(solutions[0] - solutions[1]).max() < 1e-8


def test_bad_task_and_solver_input():
    arm = cdts.DualArm.panda(algebra="cga")
    with pytest.raises(ValueError, match="unknown motor"):
        T.position("M3", [0, 0, 0])
    with pytest.raises(ValueError, match="positive"):
        T.distance(-1.0)
    with pytest.raises(ValueError, match="last row of a homogeneous matrix"):
        T.reach_pose("Ma", np.ones((4, 4)))
    with pytest.raises(ValueError, match="not a rotation"):
        T.reach_pose("Ma", np.diag([1.0, 2.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match="method"):
        cdts.solve(arm, [T.distance(0.3)], ready(), method="sqp")
    with pytest.raises(ValueError, match="q0"):
        cdts.solve(arm, [T.distance(0.3)], np.zeros(3))
    mpc = cdts.Mpc(arm, [T.distance(0.3)])
    with pytest.raises(ValueError, match="finite"):
        mpc.step(np.full(28, np.nan))
    with pytest.raises(ValueError, match="rows"):
        mpc.set_tasks([T.distance(0.3), T.absolute_axis([0, 0, 1])])
    u = mpc.step(np.concatenate([ready(), np.zeros(14)]))
    assert u.shape == (14,) and mpc.report["iterations"] >= 1


def run_example(name, tmp_path):
    out = subprocess.run(
        [sys.executable, os.path.join(REPO, "python", "examples", name), "--out", str(tmp_path)],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    return out.stdout


def test_reach_circle_reproduces_the_rust_experiment(tmp_path):
    stdout = run_example("reach_circle.py", tmp_path)
    assert "FAIL" not in stdout
    ours = json.load(open(tmp_path / "reach_circle.json"))
    rust = json.load(open(os.path.join(REPO, "results", "reach-circle.json")))
    # The same solver on the same kinematics: the Rust experiment's solution, to rounding.
    assert np.abs(np.array(ours["q_final"]) - np.array(rust["solves"][0]["q_final"])).max() < 1e-9


def test_balance_plate_passes_its_checks(tmp_path):
    stdout = run_example("balance_plate.py", tmp_path)
    assert "FAIL" not in stdout and stdout.count("pass") == 23
