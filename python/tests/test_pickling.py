"""Objects that travel: `Chain`, `DualArm`, `Dynamics`, `Task` and `Mpc` pickle (so they work with
Ray, Dask and `multiprocessing` alike), carrying the URDF's text rather than its path (and an
`Mpc` its tasks and warm start), and evaluate bit for bit as the originals do after the round
trip, also where the file is gone."""

import copy
import os
import pickle

import numpy as np
import pytest

import cdts

RNG = np.random.default_rng(7)
Q14 = RNG.uniform(-1.0, 1.0, 14)
Q7 = Q14[:7]
BASES = [([0.1, 0.5, 0.0], [0.9238795325112867, 0.0, 0.0, 0.3826834323650898]), ([0.0, -0.4, 0.2], [1.0, 0.0, 0.0, 0.0])]


def same(a, b):
    assert np.array_equal(np.asarray(a), np.asarray(b)), (a, b)


@pytest.mark.parametrize("algebra", ["cga", "dq", "pga"])
@pytest.mark.parametrize("backend", ["native", "canonical"])
def test_a_dual_arm_round_trips_bit_for_bit(algebra, backend):
    arm = cdts.DualArm.panda(algebra=algebra, backend=backend, log="screw", bases=BASES)
    back = pickle.loads(pickle.dumps(arm))
    assert (back.algebra, back.backend, back.log, back.joint_names) == (algebra, backend, "screw", arm.joint_names)
    a, b = arm.evaluate(Q14), back.evaluate(Q14)
    for field in ["Mr", "Ma", "Jr", "Ja", "J1", "J2"]:
        same(getattr(a, field), getattr(b, field))


def test_a_chain_and_a_dynamics_round_trip_bit_for_bit():
    chain = cdts.Chain.panda(algebra="pga", base=BASES[0], ee_frame="panda_link8")
    back = copy.deepcopy(chain)
    assert (back.ee_frame, back.algebra, back.dof) == ("panda_link8", "pga", 7)
    same(chain.fk(Q7), back.fk(Q7))
    same(chain.geometric_jacobian(Q7), back.geometric_jacobian(Q7))
    dynamics = cdts.Dynamics.panda(backend="canonical", base=BASES[1])
    back = pickle.loads(pickle.dumps(dynamics))
    v, a = Q7[::-1], 0.5 * Q7
    same(dynamics.rnea(Q7, v, a), back.rnea(Q7, v, a))
    same(dynamics.mass_matrix(Q7), back.mass_matrix(Q7))


def test_objects_from_a_file_unpickle_without_the_file(tmp_path):
    """The URDF's text travels, not its path: a worker without the file unpickles them."""
    path = tmp_path / "robot.urdf"
    path.write_text(cdts.PANDA_URDF)
    arm = cdts.DualArm.from_urdf(str(path), "panda_hand", BASES, algebra="dq")
    chain = cdts.Chain.from_urdf(str(path), "panda_link7", algebra="cga", root="panda_link1", locked={"panda_joint1": 0.3})
    dynamics = cdts.Dynamics.from_urdf(str(path), "panda_hand")
    blobs = [pickle.dumps(x) for x in [arm, chain, dynamics]]
    os.remove(path)
    arm2, chain2, dynamics2 = [pickle.loads(b) for b in blobs]
    same(arm.evaluate(Q14).Jr, arm2.evaluate(Q14).Jr)
    assert chain2.locked_joints == {"panda_joint1": 0.3} and chain2.dof == 6
    same(chain.fk(Q7[:6]), chain2.fk(Q7[:6]))
    same(dynamics.gravity(Q7), dynamics2.gravity(Q7))


def test_a_dual_arm_of_two_chains_keeps_their_cuts_and_held_joints(tmp_path):
    """A DualArm of two chains (the second cut below its first joint, held at 0.2 rad) keeps the
    joints it holds and the cut through a round trip."""
    path = tmp_path / "robot.urdf"
    path.write_text(cdts.PANDA_URDF)
    left = cdts.Chain.panda(algebra="cga")
    right = cdts.Chain.from_urdf(str(path), "panda_hand_tcp", algebra="cga", base=BASES[1], root="panda_link1",
                                 locked={"panda_joint1": 0.2})
    arm = cdts.DualArm(left, right)
    back = pickle.loads(pickle.dumps(arm))
    assert back.locked_joints == arm.locked_joints == {"panda_joint1": 0.2}
    assert back.joint_names == arm.joint_names and len(arm.joint_names) == 13
    q = Q14[:13]
    same(arm.evaluate(q).pointpair, back.evaluate(q).pointpair)


def test_a_broken_state_is_refused_with_a_message():
    state = cdts.Chain.panda().__reduce__()[1]
    urdf, ee_frame, root, locked, base = state[0]
    with pytest.raises(ValueError, match="no_such_link"):
        cdts.Chain._unpickle((urdf, "no_such_link", root, locked, base), "cga", "native")
    with pytest.raises(ValueError):
        cdts.Chain._unpickle((urdf, ee_frame, root, locked, base), "quaternions", "native")


def every_task(arm):
    q0 = np.zeros(arm.dof)
    return [
        cdts.Task.reach_motor("Mr", arm.evaluate(Q14).Mr),
        cdts.Task.reach_pose("M1", BASES[0]),
        cdts.Task.position("Ma", [0.4, 0.1, 0.3]),
        cdts.Task.distance(0.3),
        cdts.Task.point_on_plane("M2", [0.1, 0.2, 1.0], 0.2),
        cdts.Task.line_alignment(([0, 0, 0], [1, 0, 0]), ([0, 0.1, 0], [0, 1, 0])),
        cdts.Task.absolute_axis([0, 0, 1]),
        cdts.Task.joint_target(q0 + 0.1),
        cdts.Task.joint_limits(q0 - 0.5, q0 + 0.5),
    ] + ([cdts.Task.cooperative_point([0.45, 0.3, 0.3]),
          cdts.Task.point_pair_in_circle([0.45, 0, 0.4], [1, 0, 0], 0.3),
          cdts.Task.point_pair_in_sphere([0.45, 0, 0.4], 0.3),
          cdts.Task.point_on_sphere("M1", [0.45, 0, 0.4], 0.3)] if arm.algebra == "cga" else [])


@pytest.mark.parametrize("algebra", ["cga", "dq", "pga"])
def test_every_task_round_trips_to_the_same_residual_bit_for_bit(algebra):
    arm = cdts.DualArm.panda(algebra=algebra)
    tasks = every_task(arm)
    back = pickle.loads(pickle.dumps(tasks))
    assert [repr(t) for t in back] == [repr(t) for t in tasks]
    r, j = cdts.residual(arm, tasks, Q14)
    rb, jb = cdts.residual(arm, back, Q14)
    same(r, rb)
    same(j, jb)


def test_an_mpc_carries_its_tasks_and_warm_start_and_steps_on_bit_for_bit():
    arm = cdts.DualArm.panda(algebra="dq", backend="canonical")
    stage = [(cdts.Task.position("Ma", [0.45, 0.0, 0.45]), 2.0), cdts.Task.distance(0.35)]
    mpc = cdts.Mpc(arm, stage, terminal=[cdts.Task.distance(0.35)], horizon=6, dt=0.02, iterations=1,
                   control_weight=2e-3, bound=9.0)
    x = np.concatenate([Q14 * 0.3, np.zeros(14)])
    for _ in range(3):
        mpc.step(x)
    mpc.set_tasks([cdts.Task.position("Ma", [0.45, 0.05, 0.5])])
    back = pickle.loads(pickle.dumps(mpc))
    cold = pickle.loads(pickle.dumps(cdts.Mpc(arm, [cdts.Task.position("Ma", [0.45, 0.05, 0.5])], horizon=6,
                                              dt=0.02, iterations=1, control_weight=2e-3, bound=9.0)))
    assert repr(back) == repr(mpc) and back.report is None
    first = []
    for _ in range(3):
        u, ub, uc = mpc.step(x), back.step(x), cold.step(x)
        same(u, ub)
        assert mpc.report == back.report
        first = first or [u, uc]
    # A controller without the warm start (the same tasks and settings) steps elsewhere.
    assert np.abs(first[0] - first[1]).max() > 1e-6, first


def test_a_broken_mpc_state_is_a_value_error():
    arm = cdts.DualArm.panda(algebra="cga")
    tasks = [cdts.Task.distance(0.3)]
    settings = (4, 0.01, 0.1, 0.3, 1e-3, 15.0, 2, None)
    with pytest.raises(ValueError, match="warm start"):
        cdts.Mpc._unpickle(arm, tasks, tasks, settings, [[0.0] * 14] * 3)
    with pytest.raises(ValueError, match="warm start"):
        cdts.Mpc._unpickle(arm, tasks, tasks, settings, [[float("nan")] * 14] * 4)
    with pytest.raises(ValueError, match="horizon"):
        cdts.Mpc._unpickle(arm, tasks, tasks, (0,) + settings[1:], None)
