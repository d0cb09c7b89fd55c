"""MuJoCo 3.17 as a second, independent reference for the dynamics (beside Pinocchio): one free
Panda, generated from the project's URDF by ``cdts.mujoco_scene``, at 20 random states — its
inverse dynamics (``mj_inverse``) and mass matrix (``mj_fullM``) against the project's RNEA and
CRBA at 1e-9 relative, its end-effector pose against ``Chain.fk_matrix``; and the balance-plate
scene's welds hold at the start (no constraint violation)."""

import os

import numpy as np
import pytest

# MuJoCo is optional for a user's run of the suite; CI sets CDTS_REQUIRE_MUJOCO so that a missing
# package fails instead of skipping.
mujoco = __import__("mujoco") if os.environ.get("CDTS_REQUIRE_MUJOCO") else pytest.importorskip("mujoco")

import cdts
from cdts import mujoco_scene

QUATERNION = np.array([0.9, 0.1, -0.2, 0.3]) / np.linalg.norm([0.9, 0.1, -0.2, 0.3])
BASE = ([0.1, -0.2, 0.05], QUATERNION.tolist())


@pytest.fixture(scope="module")
def free_panda():
    model = mujoco.MjModel.from_xml_string(mujoco_scene.scene([BASE]))
    return model, mujoco.MjData(model)


def relative(a, b):
    return np.abs(a - b).max() / max(1.0, np.abs(b).max())


def random_states(model, count=20, seed=7):
    rng = np.random.default_rng(seed)
    lower, upper = model.jnt_range[:, 0], model.jnt_range[:, 1]
    for _ in range(count):
        # Inside the limits (no limit constraint acts), away from them by 5 %.
        span = upper - lower
        yield rng.uniform(lower + 0.05 * span, upper - 0.05 * span), rng.normal(size=7), rng.normal(size=7)


def test_the_scene_has_the_urdf_model(free_panda):
    model, _ = free_panda
    assert (model.nq, model.nv, model.nu) == (7, 7, 7)
    assert np.allclose(model.actuator_ctrlrange[:, 1], [87, 87, 87, 87, 12, 12, 12])
    assert np.all(model.dof_armature == 0) and np.all(model.dof_damping == 0)
    # Every URDF link's mass is there, the fingers' on the hand (locked, as in the Rust model).
    import xml.etree.ElementTree as ET

    masses = [float(m.get("value")) for m in ET.fromstring(cdts.PANDA_URDF).iter("mass")]
    assert abs(model.body_subtreemass[1] - sum(masses)) < 1e-12


def test_inverse_dynamics_and_mass_matrix_match_the_project(free_panda):
    model, data = free_panda
    dynamics = cdts.Dynamics.panda(base=BASE)
    worst_tau, worst_mass = 0.0, 0.0
    for q, v, a in random_states(model):
        data.qpos[:], data.qvel[:], data.qacc[:] = q, v, a
        mujoco.mj_inverse(model, data)
        mass = np.zeros((7, 7))
        mujoco.mj_fullM(model, data, mass)
        worst_tau = max(worst_tau, relative(dynamics.rnea(q, v, a), data.qfrc_inverse))
        worst_mass = max(worst_mass, relative(dynamics.mass_matrix(q), mass))
    assert worst_tau < 1e-9, worst_tau
    assert worst_mass < 1e-9, worst_mass


def test_the_end_effector_pose_matches_the_chain(free_panda):
    model, data = free_panda
    chain = cdts.Chain.panda(base=BASE)
    tcp = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "a1_panda_hand_tcp")
    for q, _, _ in random_states(model, count=5, seed=3):
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        ours = chain.fk_matrix(q)
        assert np.abs(ours[:3, 3] - data.xpos[tcp]).max() < 1e-12
        assert np.abs(ours[:3, :3] - data.xmat[tcp].reshape(3, 3)).max() < 1e-12


def test_a_wrong_inertia_is_seen(free_panda):
    """The comparison can fail: one link 1 % heavier moves the torques by more than 1e-9."""
    model, data = free_panda
    heavier = mujoco.MjModel.from_xml_string(mujoco_scene.scene([BASE]))
    heavier.body_mass[4] *= 1.01
    d = mujoco.MjData(heavier)
    q, v, a = next(random_states(model))
    d.qpos[:], d.qvel[:], d.qacc[:] = q, v, a
    mujoco.mj_inverse(heavier, d)
    assert relative(cdts.Dynamics.panda(base=BASE).rnea(q, v, a), d.qfrc_inverse) > 1e-6


def test_the_scenario_on_mujoco_is_a_successful_episode_and_a_shove_a_failed_one():
    from cdts import balance_scenario, episodes

    scenario = [{k: p[k] for k in ("time", "body", "force")} for p in balance_scenario.PUSHES]
    row = episodes.balance_plate(0, scenario, "dq", "native", plant="mujoco")
    assert row["plant"] == "mujoco" and row["success"] and row["failure"] is None, row
    bounds = balance_scenario.balance_bounds()
    assert 0.01 < row["max_tilt_deg"] <= bounds["tilt_deg"] and row["max_grasp_drift_m"] <= bounds["grasp_drift_m"], row
    assert row["recovery_s"] <= bounds["recovery_s"] and row["step_us_median"] > 0, row
    shove = episodes.balance_plate(0, [{"time": 2.0, "body": "plate", "force": [0.0, 200.0, 0.0]}], "cga", "canonical",
                                   plant="mujoco")
    assert not shove["success"] and shove["max_tilt_deg"] > bounds["tilt_deg"], shove


def test_bad_pushes_and_plants_are_refused_before_mujoco_runs():
    from cdts import episodes

    with pytest.raises(ValueError, match="body"):
        episodes.balance_plate(0, [{"time": 2.0, "body": "a3_panda_link1", "force": [1, 0, 0]}], plant="mujoco")
    with pytest.raises(ValueError, match="plant"):
        episodes.balance_plate(0, [], plant="bullet")
    with pytest.raises(ValueError, match="algebra"):
        episodes.balance_plate(0, [], "quaternion", plant="mujoco")
    with pytest.raises(ValueError, match="backend"):
        episodes.balance_plate(0, [], "dq", "fast", plant="mujoco")
