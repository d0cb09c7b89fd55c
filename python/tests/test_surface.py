"""The package on its own: shapes, names, errors, batches equal to single evaluations bit for
bit, the GIL released during a batch, the three algebras agreeing."""

import threading
import time

import numpy as np
import pytest

import cdts
from cdts.dqrobotics import DQ_CooperativeDualTaskSpace

ALGEBRAS = ["cga", "dq", "pga"]


def ready():
    q = np.array([0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0, np.pi / 2, np.pi / 4])
    return np.concatenate([q, q])


@pytest.mark.parametrize("algebra", ALGEBRAS)
def test_shapes_and_names(algebra):
    arm = cdts.DualArm.panda(algebra=algebra)
    assert (arm.algebra, arm.log, arm.backend, arm.dof) == (algebra, "decoupled", "native", 14)
    assert len(arm.motor_basis) == 8 and arm.motor_basis[0] == "1"
    s = arm.evaluate(ready())
    for name in ["M1", "M2", "Mr", "Ma"]:
        assert getattr(s, name).shape == (8,) and getattr(s, name).dtype == np.float64
    assert s.J1.shape == s.J2.shape == (8, 7) and s.Jr.shape == s.Ja.shape == (8, 14)
    assert all(getattr(s, t).shape == (4, 4) for t in ["T1", "T2", "Tr", "Ta"])
    if algebra == "cga":
        assert s.pointpair.shape == (10,) and s.pointpair_jacobian.shape == (10, 14)
    else:
        with pytest.raises(AttributeError):
            s.pointpair
    assert s["Mr"] is s.Mr and set(s.to_dict()) == set(s.keys())


def test_the_algebras_agree_on_every_pose_and_the_backends_too(rng):
    q = rng.uniform(-1.5, 1.5, 14)
    results = [cdts.DualArm.panda(algebra=a, backend=b).evaluate(q) for a in ALGEBRAS for b in ["canonical", "native"]]
    for t in ["T1", "T2", "Tr", "Ta"]:
        for r in results[1:]:
            assert np.abs(getattr(r, t) - getattr(results[0], t)).max() < 1e-12


def test_the_jacobians_are_the_derivatives(rng):
    arm = cdts.DualArm.panda(algebra="cga")
    q, h = rng.uniform(-1.5, 1.5, 14), 1e-6
    s = arm.evaluate(q)
    for motor, jac in [("Mr", "Jr"), ("Ma", "Ja"), ("pointpair", "pointpair_jacobian")]:
        fd = np.stack(
            [(arm.evaluate(q + h * e)[motor] - arm.evaluate(q - h * e)[motor]) / (2 * h) for e in np.eye(14)], axis=1
        )
        assert np.abs(fd - s[jac]).max() < 1e-7, motor


@pytest.mark.parametrize("algebra", ALGEBRAS)
def test_a_batch_is_the_single_evaluations_bit_for_bit(algebra, rng):
    arm = cdts.DualArm.panda(algebra=algebra, backend="native")
    Q = rng.uniform(-2.0, 2.0, (600, 14))  # more than one parallel chunk
    b = arm.evaluate_batch(Q)
    assert b.Ja.shape == (600, 8, 14)
    for k in [0, 257, 599]:
        s = arm.evaluate(Q[k])
        for name in s.keys():
            assert np.array_equal(b[name][k], s[name]), (name, k)
    # out=: the same numbers written into the earlier result's arrays.
    other = rng.uniform(-2.0, 2.0, (600, 14))
    again = arm.evaluate_batch(other, out=b)
    assert again is b and np.array_equal(b.Jr[11], arm.evaluate(other[11]).Jr)
    with pytest.raises(ValueError, match="out"):
        arm.evaluate_batch(other[:10], out=b)
    chain = cdts.Chain.panda(algebra=algebra)
    J = chain.geometric_jacobian_batch(Q[:, :7], frame="world")
    assert np.array_equal(J[3], chain.geometric_jacobian(Q[3, :7], frame="world"))
    assert np.array_equal(chain.fk_batch(Q[:, :7])[5], chain.fk(Q[5, :7]))
    assert np.array_equal(chain.jacobian_batch(Q[:, :7])[7], chain.jacobian(Q[7, :7]))


def test_the_gil_is_released_during_a_batch():
    arm = cdts.DualArm.panda(algebra="cga")
    Q = np.tile(ready(), (200_000, 1))
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    time.sleep(0.01)
    start = time.perf_counter()
    arm.evaluate_batch(Q)
    end = time.perf_counter()
    done.set()
    thread.join()
    during = [t for t in ticks if start < t < end]
    # The other thread kept ticking while the batch ran (it would be starved under a held GIL).
    assert end - start > 0.05 and len(during) >= 5, (end - start, len(during))


def test_bad_input_raises_value_error_with_the_cli_message():
    arm = cdts.DualArm.panda(algebra="dq")
    with pytest.raises(ValueError, match="expected 14 joint values, found 13"):
        arm.evaluate(np.zeros(13))
    with pytest.raises(ValueError, match="NaN or infinite"):
        arm.evaluate(np.full(14, np.nan))
    with pytest.raises(ValueError, match="configuration 1"):
        arm.evaluate_batch(np.array([np.zeros(14), np.full(14, np.inf)]))
    with pytest.raises(ValueError, match=r"expected shape \(N, 14\)"):
        arm.evaluate_batch(np.zeros((3, 7)))
    with pytest.raises(ValueError, match="unknown algebra"):
        cdts.DualArm.panda(algebra="quaternions")
    with pytest.raises(ValueError, match="frame"):
        cdts.DualArm.panda(ee_frame="no_such_frame")
    with pytest.raises(ValueError, match="norm"):
        cdts.DualArm.panda(bases=[([0, 0, 0], [1, 0, 0, 0]), ([0, 0, 0], [2, 0, 0, 0])])
    with pytest.raises(ValueError, match="expected 2 bases"):
        cdts.DualArm.panda(bases=[([0, 0, 0], [1, 0, 0, 0])])
    with pytest.raises(ValueError):
        cdts.DualArm.from_urdf("/no/such/file.urdf", "tool0", bases=[([0, 0, 0], [1, 0, 0, 0])] * 2)
    with pytest.raises(ValueError, match="unknown frame"):
        cdts.Chain.panda().geometric_jacobian(np.zeros(7), frame="body")
    with pytest.raises(ValueError):
        cdts.Dynamics.panda().rnea(np.zeros(7), np.zeros(6), np.zeros(7))
    with pytest.raises(ValueError, match='algebra="dq"'):
        DQ_CooperativeDualTaskSpace(cdts.DualArm.panda(algebra="cga"))


def test_bases_move_the_arms():
    shifted = cdts.DualArm.panda(algebra="dq", bases=[([0, 0.5, 0], [1, 0, 0, 0]), ([0, -0.5, 0], [0, 0, 0, 1])])
    default = cdts.DualArm.panda(algebra="dq")
    a, b = shifted.evaluate(ready()), default.evaluate(ready())
    assert np.allclose(a.T1[:3, 3] - b.T1[:3, 3], [0, 0.1, 0], atol=1e-12)
    # Arm 2's base at y = -0.5 turned by π about z: its end effector's offset from the base flips.
    local = b.T2[:2, 3] - [0.0, -0.4]
    assert np.allclose(a.T2[:2, 3], [0.0, -0.5] - local, atol=1e-12)


@pytest.mark.parametrize("algebra", ["cga", "dq", "pga"])
@pytest.mark.parametrize("backend", ["native", "canonical"])
def test_evaluate_with_dq_adds_the_time_derivatives(algebra, backend, rng):
    """`evaluate(q, dq)`: the same values as `evaluate(q)`, and each `*_dot` the central
    difference of its Jacobian along dq (1e-7 relative); at the stretched Panda too."""
    arm = cdts.DualArm.panda(algebra=algebra, backend=backend)
    names = ["J1", "J2", "Jr", "Ja"] + (["pointpair_jacobian"] if algebra == "cga" else [])
    for q in [rng.uniform(-1.5, 1.5, 14), np.zeros(14)]:
        dq = rng.uniform(-1.0, 1.0, 14)
        plain, moving = arm.evaluate(q), arm.evaluate(q, dq)
        assert set(moving.keys()) == set(plain.keys()) | {n + "_dot" for n in names}
        for k in plain.keys():
            assert np.array_equal(plain[k], moving[k]) or np.abs(plain[k] - moving[k]).max() < 1e-14, k
        h = 1e-5
        ahead, behind = arm.evaluate(q + h * dq), arm.evaluate(q - h * dq)
        for n in names:
            fd = (ahead[n] - behind[n]) / (2 * h)
            scale = max(1.0, np.abs(fd).max())
            assert np.abs(moving[n + "_dot"] - fd).max() < 1e-7 * scale, n
    # Zero velocity: no change.
    assert np.abs(arm.evaluate(np.zeros(14), np.zeros(14)).Jr_dot).max() == 0.0
    with pytest.raises(ValueError, match="dq: expected 14 joint values, found 3"):
        arm.evaluate(np.zeros(14), np.zeros(3))
    with pytest.raises(ValueError, match="velocity of joint 0 is NaN or infinite"):
        arm.evaluate(np.zeros(14), np.full(14, np.nan))
    # Near the end of double precision: finite numbers or a ValueError, never an infinity.
    for scale in [1e300, 1e308]:
        try:
            r = arm.evaluate(np.full(14, 0.3), np.full(14, scale) * np.linspace(-1, 1, 14))
            assert all(np.isfinite(r[k]).all() for k in r.keys())
        except ValueError as e:
            assert "not finite" in str(e)
