"""Distances with their Jacobians against DQ Robotics' distance Jacobians (live, in all three
algebras), the QP controller's statuses and bad input, and the ``DQ_ClassicQPController`` facade
against DQ Robotics' own."""

import numpy as np
import pytest

import cdts

dq = pytest.importorskip("dqrobotics")
from dqrobotics import DQ, E_, i_, j_, k_, vec4, vec8  # noqa: E402
from dqrobotics.robot_modeling import DQ_Kinematics  # noqa: E402
from dqrobotics.utils import DQ_Geometry  # noqa: E402

FLANGE = [0.0, 0.0, 0.107]  # panda_link8 in joint 7's frame


def dqrobotics_panda():
    from dqrobotics.robots import FrankaEmikaPandaRobot

    robot = FrankaEmikaPandaRobot.kinematics()
    robot.set_reference_frame(DQ([1, 0, 0, 0, 0, 0, 0, 0]))
    return robot


def pure(v):
    return DQ([0.0, *v])


def line(point, direction):
    u = np.asarray(direction, float) / np.linalg.norm(direction)
    return pure(u) + E_ * pure(np.cross(point, u))


@pytest.fixture(scope="module")
def arms():
    bases = [([0, 0, 0], [1, 0, 0, 0]), ([0, 0.8, 0], [1, 0, 0, 0])]
    return {a: cdts.DualArm.panda(algebra=a, ee_frame="panda_link8", bases=bases) for a in ("dq", "cga", "pga")}


def world(**shape):
    return {"body": "world", **shape}


def flange(**shape):
    return {"body": (0, 6), **shape}


@pytest.mark.parametrize("algebra", ["dq", "cga", "pga"])
def test_distance_jacobians_match_dqroboticss(arms, algebra, rng):
    robot = dqrobotics_panda()
    arm = arms[algebra]
    p, n, d = np.array([0.4, -0.2, 0.5]), np.array([0.2, -0.3, 1.0]), 0.3
    n_unit = n / np.linalg.norm(n)
    workspace_line = line(p, [1.0, 0.5, -0.2])
    for q in rng.uniform(-1.5, 1.5, (8, 7)):
        theta = np.concatenate([q, np.zeros(7)])
        x, J = robot.fkm(q), robot.pose_jacobian(q)
        t = x.translation()
        Jt = DQ_Kinematics.translation_jacobian(J, x)
        Jl = DQ_Kinematics.line_jacobian(J, x, k_)
        Jpi = DQ_Kinematics.plane_jacobian(J, x, k_)
        lz = x.P() * k_ * x.P().conj()
        plane_z = lz + E_ * DQ([float(np.dot(vec4(t)[1:], vec4(lz)[1:]))])
        plane = pure(n_unit) + E_ * DQ([d])
        cases = [
            ("point-point", flange(point=FLANGE), world(point=p), DQ_Geometry.point_to_point_squared_distance(t, pure(p)),
             DQ_Kinematics.point_to_point_distance_jacobian(Jt, t, pure(p))),
            ("point-line", flange(point=FLANGE), world(line={"point": p, "direction": [1.0, 0.5, -0.2]}),
             DQ_Geometry.point_to_line_squared_distance(t, workspace_line),
             DQ_Kinematics.point_to_line_distance_jacobian(Jt, t, workspace_line)),
            ("point-plane", flange(point=FLANGE), world(plane={"normal": n, "offset": d}),
             DQ_Geometry.point_to_plane_distance(t, plane), DQ_Kinematics.point_to_plane_distance_jacobian(Jt, t, plane)),
            ("line-point", flange(line={"point": FLANGE, "direction": [0, 0, 1]}), world(point=p),
             DQ_Geometry.point_to_line_squared_distance(pure(p), lz + E_ * pure(np.cross(vec4(t)[1:], vec4(lz)[1:]))),
             DQ_Kinematics.line_to_point_distance_jacobian(Jl, lz + E_ * pure(np.cross(vec4(t)[1:], vec4(lz)[1:])), pure(p))),
            ("line-line", flange(line={"point": FLANGE, "direction": [0, 0, 1]}), world(line={"point": p, "direction": [1.0, 0.5, -0.2]}),
             DQ_Geometry.line_to_line_squared_distance(lz + E_ * pure(np.cross(vec4(t)[1:], vec4(lz)[1:])), workspace_line),
             DQ_Kinematics.line_to_line_distance_jacobian(Jl, lz + E_ * pure(np.cross(vec4(t)[1:], vec4(lz)[1:])), workspace_line)),
            ("plane-point", world(point=p), flange(plane={"normal": [0, 0, 1], "offset": FLANGE[2]}),
             DQ_Geometry.point_to_plane_distance(pure(p), plane_z), DQ_Kinematics.plane_to_point_distance_jacobian(Jpi, pure(p))),
        ]
        for name, a, b, value, jacobian in cases:
            ours, measure, row = arm.distance(theta, a, b)
            assert measure == ("signed" if "plane" in name else "squared"), name
            assert abs(ours - value) < 1e-12 * max(1.0, abs(value)), f"{name}: {ours} vs {value}"
            jacobian = np.asarray(jacobian).ravel()
            assert np.abs(row[:7] - jacobian).max() < 1e-12 * max(1.0, np.abs(jacobian).max()), name
            assert np.all(row[7:] == 0.0)


def test_bad_shapes_raise(arms):
    arm, theta = arms["dq"], np.zeros(14)
    for a, message in [
        ({"point": [0, 0, 0]}, "missing 'body'"),
        ({"body": (0, 6)}, "exactly one of"),
        ({"body": (0, 6), "point": [0, 0]}, "3 numbers"),
        ({"body": (5, 0), "point": [0, 0, 0]}, "no such body"),
        ({"body": (0, 6), "line": {"point": [0, 0, 0], "direction": [0, 0, 0]}}, "degenerate"),
        ({"body": (0, 6), "sphere": {"center": [0, 0, 0], "radius": -1}}, "degenerate"),
        ({"body": (0, 6), "point": [np.nan, 0, 0]}, "degenerate"),
        ("a string", "expected a dict"),
    ]:
        with pytest.raises(ValueError, match=message):
            arm.distance(theta, a, world(point=[0, 0, 0]))


def ready():
    return np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785] * 2)


def test_the_controller_steps_and_reports(arms):
    arm = cdts.DualArm.panda(algebra="cga")
    controller = cdts.QPController(arm)
    assert len(controller.pairs) == 36 and controller.pairs[0] == ("arm1.link3", "arm2.link3")
    q = ready()
    target = arm.evaluate(q).Ma
    step = controller.step(q, [cdts.Task.reach_motor("Ma", target)])
    assert step["status"] == "solved" and step["velocity"].shape == (14,)
    assert step["distances"].shape == (36,) and np.all(step["distances"] > 0.3)
    assert step["task_error"] < 1e-9 and np.abs(step["velocity"]).max() < 1e-6
    assert set(step["times"]) == {"kinematics", "distances", "qp"}


def test_infeasible_equalities_and_bad_input(arms):
    arm = arms["dq"]
    controller = cdts.QPController(arm)
    q = ready()
    far = q.copy()
    far[0] += 2.0  # the gain 5 asks 10 rad/s of joint 1: beyond its limit
    step = controller.step(q, [cdts.Task.joint_target(q)], equalities=[cdts.Task.joint_target(far)])
    assert step["status"] == "infeasible" and np.all(step["velocity"] == 0.0)
    with pytest.raises(ValueError):
        controller.step(np.full(14, np.nan), [cdts.Task.joint_target(q)])
    with pytest.raises(ValueError, match="monitored"):
        cdts.QPController(arm, monitored=["link9"])
    with pytest.raises(ValueError, match="gain"):
        cdts.QPController(arm, gain=np.nan)
    with pytest.raises(ValueError, match="links"):
        cdts.QPController(arm, obstacles=[{"plane": {"normal": [0, 0, 1], "offset": 0.0}}])
    table = cdts.QPController(arm, obstacles=[{"plane": {"normal": [0, 0, 1], "offset": 0.0}, "links": [(0, "hand"), (1, "hand")]}])
    assert table.step(q, [cdts.Task.joint_target(q)])["distances"].shape == (36 + 4,)


def test_solve_qp_statuses():
    x, status = cdts.solve_qp(np.eye(2), [-2.0, -2.0], A=[[1.0, 1.0]], b=[2.0])
    assert status == "solved" and np.abs(x - 1.0).max() < 1e-7
    x, status = cdts.solve_qp(np.eye(1), [0.0], A=[[1.0], [-1.0]], b=[-1.0, -1.0])
    assert status == "infeasible" and x[0] == 0.0
    _, status = cdts.solve_qp(np.eye(1), [np.nan])
    assert status.startswith("invalid-input")
    with pytest.raises(ValueError, match="rows"):
        cdts.solve_qp(np.eye(2), [0.0, 0.0], A=[[1.0]], b=[0.0])
    _, status = cdts.solve_qp(np.diag([1.0, -1.0]), [0.0, 0.0], lower=[-1, -1], upper=[1, 1])
    assert "semidefinite" in status
    with pytest.raises(ValueError, match="none of clarabel, osqp"):
        cdts.solve_qp(np.eye(1), [0.0], method="quadprog")


def test_osqp_is_a_method_where_built(arms):
    """The wheel CI builds has no OSQP (cmake): asking for it is a clear error, not a crash."""
    try:
        x, status = cdts.solve_qp(np.eye(2), [-2.0, -2.0], A=[[1.0, 1.0]], b=[2.0], method="osqp")
    except ValueError as e:
        assert "osqp" in str(e) and "feature" in str(e)
        with pytest.raises(ValueError, match="feature"):
            cdts.QPController(arms["dq"], method="osqp")
    else:
        assert status == "solved" and np.abs(x - 1.0).max() < 1e-6


def test_the_classic_qp_controller_facade_matches_dqroboticss():
    from dqrobotics.robot_control import ControlObjective as Objective
    from dqrobotics.robot_control import DQ_ClassicQPController as Theirs
    from dqrobotics.solvers import DQ_QuadprogSolver

    from cdts.dqrobotics import ControlObjective, DQ_ClassicQPController, DQ_SerialManipulator

    robot, solver = dqrobotics_panda(), DQ_QuadprogSolver()
    theirs = Theirs(robot, solver)
    ours = DQ_ClassicQPController(DQ_SerialManipulator(cdts.Chain.panda(algebra="dq", ee_frame="panda_link8")))
    theirs.set_control_objective(Objective.Pose)
    ours.set_control_objective(ControlObjective.Pose)
    for c in (theirs, ours):
        c.set_gain(2.0)
        c.set_damping(0.01)
    q, xd = np.full(7, 0.2), vec8(robot.fkm(np.full(7, 0.35)))
    J, e = robot.pose_jacobian(q), vec8(robot.fkm(q)) - xd
    assert np.abs(theirs.compute_objective_function_symmetric_matrix(J, e) - ours.compute_objective_function_symmetric_matrix(J, e)).max() < 1e-15
    assert np.abs(theirs.compute_setpoint_control_signal(q, xd) - ours.compute_setpoint_control_signal(q, xd)).max() < 1e-6
    for c in (theirs, ours):
        c.set_inequality_constraint(np.eye(7), np.full(7, 0.05))
    a, b = theirs.compute_setpoint_control_signal(q, xd), ours.compute_setpoint_control_signal(q, xd)
    assert np.abs(a - b).max() < 1e-6 and b.max() <= 0.05 + 1e-7
    ours.set_equality_constraint(np.eye(7)[:1], [1.0])
    ours.set_inequality_constraint(np.eye(7), np.full(7, 0.05))
    with pytest.raises(ValueError, match="infeasible"):
        ours.compute_setpoint_control_signal(q, xd)


@pytest.mark.parametrize("objective", ["Translation", "Rotation", "Distance"])
def test_the_facades_other_objectives_match_dqroboticss(objective):
    from dqrobotics import vec4
    from dqrobotics.robot_control import ControlObjective as Objective
    from dqrobotics.robot_control import DQ_ClassicQPController as Theirs
    from dqrobotics.solvers import DQ_QuadprogSolver

    from cdts.dqrobotics import ControlObjective, DQ_ClassicQPController, DQ_SerialManipulator

    robot, solver = dqrobotics_panda(), DQ_QuadprogSolver()  # DQ Robotics keeps no reference to its solver
    theirs = Theirs(robot, solver)
    ours = DQ_ClassicQPController(DQ_SerialManipulator(cdts.Chain.panda(algebra="dq", ee_frame="panda_link8")))
    theirs.set_control_objective(getattr(Objective, objective))
    ours.set_control_objective(getattr(ControlObjective, objective))
    for c in (theirs, ours):
        c.set_gain(2.0)
        c.set_damping(0.01)
    target = robot.fkm(np.full(7, 0.35))
    reference = {
        "Translation": vec4(target.translation()),
        "Rotation": vec4(target.P()),
        "Distance": np.array([np.sum(vec4(target.translation()) ** 2)]),
    }[objective]
    for q in (np.full(7, 0.2), np.linspace(-0.5, 0.5, 7)):
        a, b = theirs.compute_setpoint_control_signal(q, reference), ours.compute_setpoint_control_signal(q, reference)
        assert np.abs(a - b).max() < 1e-6, (objective, a, b)
    with pytest.raises(ValueError, match="takes"):
        ours.compute_setpoint_control_signal(q, np.zeros(9))
    with pytest.raises(ValueError, match="objectives"):
        ours.set_control_objective("Line")
