"""Against the real peers, installed from PyPI at test time: Pinocchio (``pin``) on the Panda and
four more arms of example-robot-data, and DQ Robotics (``dqrobotics``) on its Panda and its
cooperative dual-task space."""

import os

import numpy as np
import pytest

import cdts

pin = pytest.importorskip("pinocchio")

# (URDF below example-robot-data's robots/, end-effector frame)
ARMS = [
    ("panda_description/urdf/panda.urdf", "panda_hand_tcp"),
    ("ur_description/urdf/ur5_robot.urdf", "tool0"),
    ("z1_description/urdf/z1.urdf", "link06"),
    ("xarm_description/urdf/xarm7.urdf", "link_eef"),
    ("kinova_description/robots/kinova.urdf", "j2s6s200_end_effector"),
]


def pinocchio_chain(path, frame):
    """Pinocchio's model with every joint off the path to `frame` locked at 0 (as the Rust
    model treats them), its data and the frame id."""
    model = pin.buildModelFromUrdf(path)
    fid = model.getFrameId(frame)
    on_path, j = set(), model.frames[fid].parentJoint
    while j > 0:
        on_path.add(j)
        j = model.parents[j]
    locked = [j for j in range(1, model.njoints) if j not in on_path]
    if locked:
        model = pin.buildReducedModel(model, locked, pin.neutral(model))
        fid = model.getFrameId(frame)
    return model, model.createData(), fid


def samples(model, rng, n=10):
    """`(angles, pinocchio configuration)` pairs: continuous joints are (cos, sin) in Pinocchio's
    configuration and one angle in ours; angles inside the limits, or ±3 rad where there are none."""
    out = []
    for _ in range(n):
        q = np.empty(model.nv)
        for joint in model.joints[1:]:
            i, iq = joint.idx_v, joint.idx_q
            bounded = joint.nq == 1
            lo = model.lowerPositionLimit[iq] if bounded and np.isfinite(model.lowerPositionLimit[iq]) else -3.0
            hi = model.upperPositionLimit[iq] if bounded and np.isfinite(model.upperPositionLimit[iq]) else 3.0
            q[i] = rng.uniform(max(lo, -3.0), min(hi, 3.0))
        out.append((q, pin.integrate(model, pin.neutral(model), q)))
    return out


@pytest.mark.parametrize("urdf,frame", ARMS)
@pytest.mark.parametrize("algebra", ["cga", "dq", "pga"])
def test_kinematics_match_pinocchio(robots, rng, urdf, frame, algebra):
    path = os.path.join(robots, urdf)
    model, data, fid = pinocchio_chain(path, frame)
    chain = cdts.Chain.from_urdf(path, frame, algebra=algebra)
    assert chain.dof == model.nv
    for q, qp in samples(model, rng):
        pin.forwardKinematics(model, data, qp)
        pin.updateFramePlacements(model, data)
        assert np.abs(chain.fk_matrix(q) - data.oMf[fid].homogeneous).max() < 1e-12
        for name, ref in [
            ("local_world_aligned", pin.LOCAL_WORLD_ALIGNED),
            ("world", pin.WORLD),
            ("local", pin.LOCAL),
        ]:
            expected = pin.computeFrameJacobian(model, data, qp, fid, ref)
            assert np.abs(chain.geometric_jacobian(q, frame=name) - expected).max() < 1e-12, name


@pytest.mark.parametrize("urdf,frame", ARMS)
def test_dynamics_match_pinocchio(robots, rng, urdf, frame):
    path = os.path.join(robots, urdf)
    model, data, _ = pinocchio_chain(path, frame)
    dyn = cdts.Dynamics.from_urdf(path, frame)
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    for q, qp in samples(model, rng, 5):
        v, a = rng.uniform(-1, 1, model.nv), rng.uniform(-1, 1, model.nv)
        scale = lambda x: 1.0 + np.abs(x).max()
        tau = pin.rnea(model, data, qp, v, a)
        assert np.abs(dyn.rnea(q, v, a) - tau).max() < 1e-9 * scale(tau)
        M = pin.crba(model, data, qp)
        M = np.triu(M) + np.triu(M, 1).T
        assert np.abs(dyn.mass_matrix(q) - M).max() < 1e-9 * scale(M)
        g = pin.computeGeneralizedGravity(model, data, qp)
        assert np.abs(dyn.gravity(q) - g).max() < 1e-9 * scale(g)
        ddq = pin.aba(model, data, qp, v, tau)
        assert np.abs(dyn.aba(q, v, tau) - ddq).max() < 1e-9 * scale(ddq)


@pytest.mark.parametrize("urdf,frame", ARMS)
@pytest.mark.parametrize("algebra", ["cga", "dq", "pga"])
def test_jacobian_time_variation_matches_pinocchio(robots, rng, urdf, frame, algebra):
    """`geometric_jacobian_derivative` against `getFrameJacobianTimeVariation` in the three
    frames, at random states and at the zero configuration (the Panda stretched: singular)."""
    path = os.path.join(robots, urdf)
    model, data, fid = pinocchio_chain(path, frame)
    chain = cdts.Chain.from_urdf(path, frame, algebra=algebra)
    states = samples(model, rng, 6) + [(np.zeros(model.nv), pin.neutral(model))]
    for q, qp in states:
        v = rng.uniform(-1.5, 1.5, model.nv)
        pin.computeJointJacobiansTimeVariation(model, data, qp, v)
        pin.updateFramePlacements(model, data)
        for name, ref in [("local_world_aligned", pin.LOCAL_WORLD_ALIGNED), ("world", pin.WORLD), ("local", pin.LOCAL)]:
            expected = pin.getFrameJacobianTimeVariation(model, data, fid, ref)
            ours = chain.geometric_jacobian_derivative(q, v, frame=name)
            assert np.abs(ours - expected).max() < 1e-12 * (1.0 + np.abs(expected).max()), name


dq = pytest.importorskip("dqrobotics")


def dqrobotics_panda(translation=(0.0, 0.0, 0.0)):
    """DQ Robotics' Panda with its reference frame at `translation` (its default 0.0413 m offset
    removed: with it, its flange is the URDF's panda_link8)."""
    from dqrobotics import DQ
    from dqrobotics.robots import FrankaEmikaPandaRobot

    robot = FrankaEmikaPandaRobot.kinematics()
    x, y, z = translation
    robot.set_reference_frame(DQ([1, 0, 0, 0, 0, 0.5 * x, 0.5 * y, 0.5 * z]))
    return robot


def same_up_to_sign(a, b):
    s = 1.0 if np.dot(a.ravel()[:8], b.ravel()[:8]) >= 0 else -1.0
    return np.abs(a - s * b).max()


def test_fkm_and_pose_jacobian_match_dqrobotics(rng):
    from dqrobotics import vec8

    robot = dqrobotics_panda()
    chain = cdts.Chain.panda(ee_frame="panda_link8", algebra="dq")
    for q in rng.uniform(-1.5, 1.5, (20, 7)):
        x, J = vec8(robot.fkm(q)), robot.pose_jacobian(q)
        s = np.sign(x @ chain.fk(q))
        assert np.abs(chain.fk(q) - s * x).max() < 1e-12
        assert np.abs(chain.jacobian(q) - s * J).max() < 1e-12


def test_the_serial_manipulator_facade_is_dq_roboticss(rng):
    """`cdts.dqrobotics.DQ_SerialManipulator` answers DQ Robotics' calls with its names and types."""
    from dqrobotics import vec8

    from cdts.dqrobotics import DQ_SerialManipulator

    robot = dqrobotics_panda()
    ours = DQ_SerialManipulator(cdts.Chain.panda(ee_frame="panda_link8", algebra="dq"))
    assert ours.get_dim_configuration_space() == robot.get_dim_configuration_space() == 7
    for q, dq_ in zip(rng.uniform(-1.5, 1.5, (10, 7)), rng.uniform(-1.0, 1.0, (10, 7))):
        x = ours.fkm(q)
        assert isinstance(x, cdts.dq.DQ)
        s = np.sign(vec8(robot.fkm(q)) @ x.vec8())
        assert np.abs(x.vec8() - s * vec8(robot.fkm(q))).max() < 1e-12
        assert np.abs(ours.pose_jacobian(q) - s * robot.pose_jacobian(q)).max() < 1e-12
        assert np.abs(ours.pose_jacobian_derivative(q, dq_) - s * robot.pose_jacobian_derivative(q, dq_)).max() < 1e-12
    with pytest.raises(ValueError, match="algebra=\"dq\""):
        DQ_SerialManipulator(cdts.Chain.panda())


def test_pose_jacobian_derivative_matches_dqrobotics(rng):
    """`Chain.jacobian_derivative` (DQ) against DQ Robotics' `pose_jacobian_derivative`."""
    from dqrobotics import vec8

    robot = dqrobotics_panda()
    chain = cdts.Chain.panda(ee_frame="panda_link8", algebra="dq")
    for q, dq_ in zip(rng.uniform(-1.5, 1.5, (20, 7)), rng.uniform(-1.0, 1.0, (20, 7))):
        s = np.sign(vec8(robot.fkm(q)) @ chain.fk(q))
        theirs = robot.pose_jacobian_derivative(q, dq_)
        assert np.abs(chain.jacobian_derivative(q, dq_) - s * theirs).max() < 1e-12


def test_the_cooperative_dual_task_space_matches_dqrobotics(rng):
    from dqrobotics import vec8
    from dqrobotics.robot_modeling import DQ_CooperativeDualTaskSpace as DQRoboticsCDTS

    from cdts.dqrobotics import DQ_CooperativeDualTaskSpace

    # DQ Robotics keeps pointers to the robots: they must outlive its object.
    robot1, robot2 = dqrobotics_panda(), dqrobotics_panda((0.0, 0.8, 0.0))
    theirs = DQRoboticsCDTS(robot1, robot2)
    arm = cdts.DualArm.panda(
        algebra="dq", ee_frame="panda_link8", bases=[([0, 0, 0], [1, 0, 0, 0]), ([0, 0.8, 0], [1, 0, 0, 0])]
    )
    ours = DQ_CooperativeDualTaskSpace(arm)
    worst_absolute_jacobian = 0.0
    for theta in rng.uniform(-1.2, 1.2, (20, 14)):
        xr, xa = vec8(theirs.relative_pose(theta)), vec8(theirs.absolute_pose(theta))
        # The relative pose is defined up to sign; the absolute pose then follows it.
        r8, a8 = ours.relative_pose(theta).vec8(), ours.absolute_pose(theta).vec8()
        s = np.sign(xr @ r8)
        assert np.abs(r8 - s * xr).max() < 1e-12
        assert np.abs(ours.relative_pose_jacobian(theta) - s * theirs.relative_pose_jacobian(theta)).max() < 1e-12
        if xr[0] < 0:
            # DQ Robotics halves xr as it comes; we take the relative motor in the identity's
            # hemisphere (the shorter arc): the same as its formula on -xr.
            from dqrobotics import DQ, pow as dq_pow

            xa = vec8(robot2.fkm(theta[7:]) * dq_pow(-DQ(xr), 0.5))
        assert same_up_to_sign(a8, xa) < 1e-12
        # Their absolute-pose Jacobian is not the derivative of their absolute pose; ours is.
        h = 1e-6
        fd = np.stack(
            [
                (vec8(theirs.absolute_pose(theta + h * e)) - vec8(theirs.absolute_pose(theta - h * e))) / (2 * h)
                for e in np.eye(14)
            ],
            axis=1,
        )
        if xr[0] < 0:
            continue  # their absolute pose is the other midpoint there: compare derivatives where it is ours
        sa = np.sign(xa @ a8)
        assert np.abs(sa * ours.absolute_pose_jacobian(theta) - fd).max() < 1e-7
        worst_absolute_jacobian = max(worst_absolute_jacobian, np.abs(theirs.absolute_pose_jacobian(theta) - fd).max())
    assert worst_absolute_jacobian > 1e-3, worst_absolute_jacobian
