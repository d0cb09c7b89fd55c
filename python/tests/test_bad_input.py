"""Bad input to every surface of the package (issue 25's reproductions, each once): no panic,
abort, deadlock, hang or silent non-finite number; a ``ValueError``, ``TypeError`` or
``MemoryError`` that names what is wrong. The property test over arbitrary input is in
``test_bad_input_property.py``."""

import threading

import numpy as np
import pytest

import cdts

Q = np.array([0.3, -0.6, 0.2, -2.1, 0.4, 1.7, -0.5, -0.4, 0.3, -0.7, -1.5, -0.2, 2.2, 1.1])


@pytest.mark.parametrize("algebra", ["cga", "dq", "pga"])
@pytest.mark.parametrize("backend", ["native", "canonical"])
def test_chains_without_joints_batch_to_the_right_shapes(algebra, backend):
    arm = cdts.DualArm.panda(ee_frame="panda_link0", algebra=algebra, backend=backend)
    r = arm.evaluate_batch(np.zeros((3, 0)))
    assert r["J1"].shape == (3, 8, 0) and r["M1"].shape == (3, 8)
    assert arm.evaluate_batch(np.zeros((3, 0)), out=r) is r
    chain = cdts.Chain.panda(ee_frame="panda_link0", algebra=algebra, backend=backend)
    assert chain.jacobian_batch(np.zeros((3, 0))).shape == (3, 8, 0)
    assert chain.geometric_jacobian_batch(np.zeros((3, 0))).shape == (3, 6, 0)
    assert chain.fk_batch(np.zeros((0, 0))).shape == (0, 8)


def test_sizes_beyond_memory_are_memory_errors_not_aborts():
    arm = cdts.DualArm.panda()
    with pytest.raises(MemoryError):
        arm.evaluate_batch(np.broadcast_to(Q, (10**9, 14)))
    with pytest.raises(MemoryError):
        cdts.Chain.panda().jacobian_batch(np.broadcast_to(Q[:7], (10**9, 7)))
    task = [cdts.Task.distance(0.3)]
    with pytest.raises(MemoryError, match="needs"):
        cdts.Mpc(arm, task, horizon=10**6)
    with pytest.raises(ValueError, match="bound"):
        cdts.Mpc(arm, task, horizon=2**62)
    with pytest.raises(ValueError, match="bound"):
        cdts.Mpc(arm, task, max_rows=10**12)
    with pytest.raises(ValueError, match="max_iterations"):
        cdts.solve(arm, task, Q, max_iterations=10**12)


def test_two_threads_stepping_one_mpc_both_finish():
    arm = cdts.DualArm.panda(algebra="dq")
    mpc = cdts.Mpc(arm, [cdts.Task.distance(0.3)], horizon=5)
    x = np.concatenate([Q, np.zeros(14)])
    results, errors = [], []

    def step():
        try:
            for _ in range(20):
                results.append(mpc.step(x))
                assert mpc.report is not None
        except Exception as e:  # noqa: BLE001 - any failure is reported below
            errors.append(e)

    threads = [threading.Thread(target=step, daemon=True) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert not any(t.is_alive() for t in threads), "deadlock: a step never returned"
    assert not errors and len(results) == 40


PRISMATIC = """<robot name="p"><link name="a"/><link name="b"/>
  <joint name="j" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="{axis}"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"""


def test_numbers_at_the_edges(tmp_path):
    tiny = tmp_path / "tiny.urdf"
    tiny.write_text(PRISMATIC.format(axis="1e-300 0 0"))
    unit = tmp_path / "unit.urdf"
    unit.write_text(PRISMATIC.format(axis="1 0 0"))
    a, b = cdts.Chain.from_urdf(str(tiny), "b"), cdts.Chain.from_urdf(str(unit), "b")
    assert np.array_equal(a.fk([0.3]), b.fk([0.3])) and np.all(np.isfinite(a.jacobian([0.3])))
    for value in [1e7, 1e300]:
        with pytest.raises(ValueError, match="validity range"):
            b.fk([value])
    arm = cdts.DualArm.panda()
    with pytest.raises(ValueError, match="distance"):
        cdts.Task.distance(1e308)
    with pytest.raises(ValueError, match="q0"):
        cdts.solve(arm, [cdts.Task.distance(0.3)], np.full(14, np.nan))
    for bad in [dict(velocity_weight=np.nan), dict(control_weight=-1.0), dict(dt=1e300), dict(dt=np.nan)]:
        with pytest.raises(ValueError):
            cdts.Mpc(arm, [cdts.Task.distance(0.3)], **bad)


@pytest.mark.parametrize(
    "value, error",
    [
        (np.zeros(14, dtype=bool), TypeError),
        (np.zeros(14, dtype=complex), TypeError),
        (np.array(["0"] * 14), TypeError),
        (np.array([object()] * 14), TypeError),
        ([True] * 14, TypeError),
        ("00000000000000", TypeError),
        ([[0.0] * 14], ValueError),
        ([0.0] * 13 + [[0.0]], ValueError),
    ],
)
def test_one_dtype_rule(value, error):
    with pytest.raises(error):
        cdts.DualArm.panda().evaluate(value)


def test_integers_and_float32_are_converted():
    arm = cdts.DualArm.panda()
    q = np.array([0, 0, 0, -2, 0, 2, 0, 0, 0, 0, -2, 0, 2, 0])
    expected = arm.evaluate(q.astype(float))["Mr"]
    for same in [q, q.astype(np.int32), q.astype(np.float32), q.tolist()]:
        assert np.array_equal(arm.evaluate(same)["Mr"], expected)
    assert np.array_equal(arm.evaluate_batch(np.stack([q, q]).astype(np.int8))["Mr"][1], expected)


def panda_far_away(length):
    """The Panda's URDF with a fixed root joint at (L, L, L), turned a little."""
    root = (
        '<robot name="panda">\n  <link name="world"/>\n  <joint name="root" type="fixed"><parent link="world"/>'
        f'<child link="panda_link0"/><origin xyz="{length!r} {length!r} {length!r}" rpy="0.2 -0.1 0.3"/></joint>'
    )
    return cdts.PANDA_URDF.replace('<robot name="panda">', root, 1)


@pytest.mark.parametrize("length", [0.0, 1e3, 1e6])
def test_dynamics_far_from_the_origin_match_pinocchio(tmp_path, rng, length):
    pin = pytest.importorskip("pinocchio")
    path = tmp_path / "far.urdf"
    path.write_text(panda_far_away(length))
    model = pin.buildModelFromUrdf(str(path))
    # Only the joints on the path to the TCP move (the fingers are locked, as in the Rust model).
    on_path, j = set(), model.frames[model.getFrameId("panda_hand_tcp")].parentJoint
    while j > 0:
        on_path.add(j)
        j = model.parents[j]
    locked = [j for j in range(1, model.njoints) if j not in on_path]
    model = pin.buildReducedModel(model, locked, pin.neutral(model))
    assert model.nq == 7
    data = model.createData()
    dyn = cdts.Dynamics.from_urdf(str(path), "panda_hand_tcp")
    for _ in range(5):
        q = rng.uniform(-1.5, 1.5, 7)
        v, a = rng.uniform(-1, 1, 7), rng.uniform(-1, 1, 7)
        tau = pin.rnea(model, data, q, v, a)
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        ddq = pin.aba(model, data, q, v, tau)
        for mine, theirs in [(dyn.rnea(q, v, a), tau), (dyn.mass_matrix(q), M), (dyn.aba(q, v, tau), ddq)]:
            assert np.abs(mine - theirs).max() <= 1e-9 * np.abs(theirs).max()
    # The base pose as a (translation, quaternion): the same numbers.
    far = cdts.Dynamics.panda(base=([length, length, length], [1, 0, 0, 0]))
    near = cdts.Dynamics.panda()
    assert np.abs(far.mass_matrix(q) - near.mass_matrix(q)).max() <= 1e-12 * np.abs(near.mass_matrix(q)).max()


def test_a_batch_beyond_a_memory_limit_is_a_memory_error():
    """Under a 6 GB address-space limit, a 2e6-row batch (about 9 GB of results) raises
    MemoryError in a child process instead of aborting it."""
    import subprocess
    import sys

    code = (
        "import resource, numpy as np, cdts\n"
        "resource.setrlimit(resource.RLIMIT_AS, (6 << 30, 6 << 30))\n"
        "arm = cdts.DualArm.panda()\n"
        "try:\n"
        "    arm.evaluate_batch(np.zeros((2 * 10**6, 14)))\n"
        "    print('answered')\n"
        "except MemoryError as e:\n"
        "    print('MemoryError', e)\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"exit {run.returncode}: {run.stderr[-2000:]}"
    assert run.stdout.startswith("MemoryError"), run.stdout
