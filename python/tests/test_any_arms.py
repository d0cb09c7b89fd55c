"""Any two arms: a ``DualArm`` of two ``Chain`` objects, each from its own URDF, end effector and
base (a Panda and a UR5), or two chains cut from one bimanual URDF with the shared torso held
and reported; poses as 4 x 4 matrices, ``pinocchio.SE3`` or (translation, quaternion) in either
order. Against Pinocchio at 1e-12, the Jacobians against central differences."""

import os

import numpy as np
import pytest

import cdts

pin = pytest.importorskip("pinocchio")

HERE = os.path.dirname(__file__)
BIMANUAL = os.path.join(HERE, "..", "..", "tests", "data", "bimanual.urdf")


def rotation(axis, angle):
    return pin.AngleAxis(angle, np.asarray(axis, dtype=float) / np.linalg.norm(axis)).matrix()


def pose(axis, angle, t):
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = rotation(axis, angle), t
    return m


def pin_fk(model, frame, values):
    """The world pose of `frame` in Pinocchio's model with the joints at `values` (by name; the
    others at zero)."""
    data = model.createData()
    v = np.zeros(model.nv)
    for name, value in values.items():
        v[model.joints[model.getJointId(name)].idx_v] = value
    q = pin.integrate(model, pin.neutral(model), v)
    pin.framesForwardKinematics(model, data, q)
    return data.oMf[model.getFrameId(frame)].homogeneous


def central_difference(f, q, h=1e-6):
    return np.column_stack([(f(q + h * e) - f(q - h * e)) / (2 * h) for e in np.eye(len(q))])


def test_a_panda_and_a_ur5_together_match_pinocchio(robots, rng):
    ur5_path = os.path.join(robots, "ur_description/urdf/ur5_robot.urdf")
    base1, base2 = pose([0, 0, 1], 0.3, [0.1, 0.5, 0.0]), pose([1, 1, 0], 0.2, [0.2, -0.6, 0.1])
    panda_model, ur5_model = pin.buildModelFromUrdf(os.path.join(robots, "panda_description/urdf/panda.urdf")), pin.buildModelFromUrdf(ur5_path)
    for algebra in ("cga", "dq", "pga"):
        panda = cdts.Chain.panda(algebra=algebra, base=base1)
        ur5 = cdts.Chain.from_urdf(ur5_path, "tool0", algebra=algebra, base=pin.SE3(base2))
        arm = cdts.DualArm(panda, ur5)
        assert (arm.dof, arm.locked_joints) == (13, {})
        assert arm.joint_names == panda.joint_names + ur5.joint_names
        assert ur5.joint_names == ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
        for _ in range(5):
            q = rng.uniform(-2, 2, 13)
            s = arm.evaluate(q)
            q1 = dict(zip(panda.joint_names, q[:7]))
            t1 = base1 @ pin_fk(panda_model, "panda_hand_tcp", {**q1, "panda_finger_joint1": 0, "panda_finger_joint2": 0})
            t2 = base2 @ pin_fk(ur5_model, "tool0", dict(zip(ur5.joint_names, q[7:])))
            assert np.abs(s.T1 - t1).max() < 1e-12 and np.abs(s.T2 - t2).max() < 1e-12
            assert np.abs(s.Tr - np.linalg.inv(t2) @ t1).max() < 1e-12
            assert s.Jr.shape == (8, 13) and s.J1.shape == (8, 7) and s.J2.shape == (8, 6)
            jr = central_difference(lambda x: arm.evaluate(x).Mr, q)
            assert np.abs(s.Jr - jr).max() < 1e-7


def test_two_chains_of_one_bimanual_urdf_share_the_held_torso(rng):
    model = pin.buildModelFromUrdf(BIMANUAL)
    base = pose([0, 1, 0], 0.1, [0.0, 0.0, 0.2])
    for algebra in ("cga", "dq", "pga"):
        left = cdts.Chain.from_urdf(BIMANUAL, "left_tool", algebra=algebra, base=base)
        right = cdts.Chain.from_urdf(BIMANUAL, "right_tool", algebra=algebra, base=base)
        assert left.joint_names[0] == right.joint_names[0] == "torso_joint"
        arm = cdts.DualArm(left, right, locked={"torso_joint": 0.4})
        assert arm.locked_joints == {"torso_joint": 0.4}
        assert arm.joint_names == ["left_shoulder", "left_elbow", "left_wrist", "right_shoulder", "right_elbow", "right_wrist"]
        for _ in range(5):
            q = rng.uniform(-0.09, 0.09, 6) * [20, 20, 1, 20, 20, 20]
            s = arm.evaluate(q)
            values = {"torso_joint": 0.4, **dict(zip(arm.joint_names, q))}
            assert np.abs(s.T1 - base @ pin_fk(model, "left_tool", values)).max() < 1e-12
            assert np.abs(s.T2 - base @ pin_fk(model, "right_tool", values)).max() < 1e-12
        # Held at the URDF's zero without a value.
        assert cdts.DualArm(left, right).locked_joints == {"torso_joint": 0.0}
    with pytest.raises(ValueError, match="not one of the shared joints"):
        cdts.DualArm(left, right, locked={"left_elbow": 0.1})
    with pytest.raises(ValueError, match="same algebra"):
        cdts.DualArm(cdts.Chain.from_urdf(BIMANUAL, "left_tool", algebra="dq"), right)
    with pytest.raises(ValueError, match="place them at different bases"):
        cdts.DualArm(cdts.Chain.panda(), cdts.Chain.panda())


def test_a_chain_cut_at_a_root_reports_what_it_holds():
    chain = cdts.Chain.from_urdf(BIMANUAL, "right_tool", root="torso", locked={"torso_joint": -0.2})
    assert chain.locked_joints == {"torso_joint": -0.2} and chain.dof == 3
    assert chain.joint_names == ["right_shoulder", "right_elbow", "right_wrist"]
    assert chain.lower.tolist() == [-2, -np.inf, -3] and chain.upper.tolist() == [2, np.inf, 3]
    assert chain.velocity_limit.tolist() == [2, 2, 3] and chain.effort_limit.tolist() == [50, 40, 20]
    assert chain.ee_frame == "right_tool" and chain.backend == "native"
    assert "right_tool" in repr(chain) and "dof=3" in repr(chain)
    for bad, needle in [
        (dict(root="left_upper"), "not on the path"),
        (dict(root="torso", locked={"torso_joint": 9.0}), "outside its limits"),
        (dict(locked={"right_elbow": 0.0}), "not a movable joint above"),
    ]:
        with pytest.raises(ValueError, match=needle):
            cdts.Chain.from_urdf(BIMANUAL, "right_tool", **bad)


def test_poses_go_in_the_ways_pinocchio_users_write_them():
    t, wxyz = np.array([0.1, -0.4, 0.2]), np.array([np.cos(0.3), 0, 0, np.sin(0.3)])
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = pin.Quaternion(*wxyz).toRotationMatrix(), t
    reference = cdts.DualArm.panda(bases=[(t, wxyz), (-t, wxyz)]).evaluate(np.zeros(14)).M1
    for bases, order in [
        ([m, (-t, wxyz)], "wxyz"),
        ([pin.SE3(m), (-t, wxyz)], "wxyz"),
        ([(t, np.roll(wxyz, -1)), (-t, np.roll(wxyz, -1))], "xyzw"),
    ]:
        got = cdts.DualArm.panda(bases=bases, quaternion_order=order).evaluate(np.zeros(14)).M1
        assert np.abs(got - reference).max() < 1e-15
    assert np.abs(cdts.Chain.panda(base=pin.SE3(m)).base - m).max() < 1e-15
    for bad, needle in [
        ([np.eye(3), m], "bases\\[0\\]: expected a 4 x 4 matrix"),
        ([m, np.diag([1, 1, -1, 1.0])], "bases\\[1\\]: the rotation block is not a rotation"),
        ([(t, [1, 1, 0, 0]), m], "bases\\[0\\].quaternion: norm"),
    ]:
        with pytest.raises(ValueError, match=needle):
            cdts.DualArm.panda(bases=bad)
    with pytest.raises(ValueError, match="quaternion_order"):
        cdts.Chain.panda(base=m, quaternion_order="zyxw")


def test_frame_names_are_case_insensitive():
    chain = cdts.Chain.panda()
    q = np.linspace(-1, 1, 7)
    assert np.array_equal(chain.geometric_jacobian(q, frame="LOCAL_WORLD_ALIGNED"), chain.geometric_jacobian(q))
    assert np.array_equal(chain.geometric_jacobian(q, frame="World"), chain.geometric_jacobian(q, frame="world"))


def test_n_arms_of_different_robots_in_one_cooperative_task_space(robots):
    ur5_path = os.path.join(robots, "ur_description/urdf/ur5_robot.urdf")
    bases = [pose([0, 0, 1], a, [0.8 * np.cos(a), 0.8 * np.sin(a), 0.0]) for a in (0.0, 2.1, 4.2)]
    for algebra in ("cga", "dq", "pga"):
        chains = [
            cdts.Chain.panda(algebra=algebra, base=bases[0]),
            cdts.Chain.from_urdf(ur5_path, "tool0", algebra=algebra, base=bases[1]),
            cdts.Chain.from_urdf(BIMANUAL, "left_tool", algebra=algebra, base=bases[2], root="torso"),
        ]
        space = cdts.CooperativeArms(chains)
        assert space.dof == 7 + 6 + 3 and len(space.joint_names) == 16 and "arms=3" in repr(space)
        q = np.linspace(-0.8, 0.9, 16) * np.r_[np.ones(15), 0.1]
        r = space.evaluate(q)
        start = 0
        for chain, arm in zip(chains, r["arms"]):
            assert np.abs(arm["M"] - chain.fk(q[start:start + chain.dof])).max() < 1e-15
            start += chain.dof
        mean = central_difference(lambda x: space.evaluate(x)["mean"]["M"], q)
        assert r["mean"]["J"].shape == (8, 16) and np.abs(r["mean"]["J"] - mean).max() < 1e-7
        assert ("primitive" in r) == (algebra == "cga")
    # Two arms: the cooperative dual-task space, as DualArm answers it.
    two = cdts.CooperativeArms(chains[:2]).evaluate(q[:13])
    assert np.abs(two["Mr"] - cdts.DualArm(*chains[:2]).evaluate(q[:13]).Mr).max() < 1e-15
    with pytest.raises(ValueError, match="belongs to two chains"):
        cdts.CooperativeArms([cdts.Chain.from_urdf(BIMANUAL, e) for e in ("left_tool", "right_tool", "left_tool")])
    with pytest.raises(ValueError, match="same algebra"):
        cdts.CooperativeArms([cdts.Chain.panda(algebra="dq"), cdts.Chain.panda()])
    with pytest.raises(ValueError, match="expected 16 joint values|16"):
        cdts.CooperativeArms(chains).evaluate(np.zeros(3))


def twist_of(f, q, dq, h=1e-6):
    """The twist [v; ω] of the pose f(q) along dq, in LOCAL_WORLD_ALIGNED, by central differences."""
    a, b, m = f(q - h * dq), f(q + h * dq), f(q)
    dt = (b[:3, 3] - a[:3, 3]) / (2 * h)
    w = (b[:3, :3] - a[:3, :3]) / (2 * h) @ m[:3, :3].T
    return np.r_[dt, w[2, 1], w[0, 2], w[1, 0]]


@pytest.mark.parametrize("algebra", ["cga", "dq", "pga"])
def test_twist_jacobians_of_the_relative_and_absolute_motors(algebra, rng):
    arm = cdts.DualArm.panda(algebra=algebra)
    q = rng.uniform(-1.5, 1.5, 14)
    s = arm.evaluate(q, frame="LOCAL_WORLD_ALIGNED")
    assert s.Jr_twist.shape == s.Ja_twist.shape == (6, 14)
    for k in range(14):
        e = np.eye(14)[k]
        assert np.abs(s.Jr_twist[:, k] - twist_of(lambda x: arm.evaluate(x).Tr, q, e)).max() < 1e-7
        assert np.abs(s.Ja_twist[:, k] - twist_of(lambda x: arm.evaluate(x).Ta, q, e)).max() < 1e-7
    world, local = arm.evaluate(q, frame="world"), arm.evaluate(q, frame="local")
    for twist, pose, w, l in [(s.Jr_twist, s.Tr, world.Jr_twist, local.Jr_twist), (s.Ja_twist, s.Ta, world.Ja_twist, local.Ja_twist)]:
        t, r = pose[:3, 3], pose[:3, :3]
        assert np.abs(w[:3] - (twist[:3] - np.cross(twist[3:].T, t).T)).max() < 1e-12
        assert np.abs(l - np.r_[r.T @ twist[:3], r.T @ twist[3:]]).max() < 1e-12
    assert "Jr_twist" not in arm.evaluate(q).keys()
    assert arm.evaluate(q, np.ones(14), frame="local").Ja_twist.shape == (6, 14)
    with pytest.raises(ValueError, match="unknown frame"):
        arm.evaluate(q, frame="base")


def test_every_signature_shows_its_real_defaults():
    import inspect

    import cdts.cga
    import cdts.dq
    import cdts.pga

    seen = 0
    for module in (cdts, cdts.dq, cdts.cga, cdts.pga):
        for name in dir(module):
            obj = getattr(module, name)
            for f in [obj] + [getattr(obj, m) for m in dir(obj) if not m.startswith("_")] if inspect.isclass(obj) else [obj]:
                sig = getattr(f, "__text_signature__", None)
                if sig:
                    seen += 1
                    assert "..." not in sig and "Ellipsis" not in sig, (name, getattr(f, "__name__", f), sig)
    assert seen > 100
    assert 'ee_frame="panda_hand_tcp"' in cdts.DualArm.panda.__text_signature__


def test_every_motion_goes_to_a_pinocchio_se3():
    from cdts import cga, dq, pga

    m = cga.Motor.exp([0.1, -0.2, 0.3, 0.4, 0.5, -0.6])
    for x in (m, m.to_dq(), m.to_pga()):
        se3 = x.to_se3()
        assert isinstance(se3, pin.SE3) and np.abs(se3.homogeneous - m.to_matrix()).max() < 1e-15
    assert np.abs(dq.to_se3(m.to_dq()).homogeneous - m.to_matrix()).max() < 1e-15
    with pytest.raises(ValueError):
        cga.Motor([2.0, 0, 0, 0, 0, 0, 0, 0]).to_se3()
