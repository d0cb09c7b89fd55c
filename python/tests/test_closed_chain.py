"""`cdts.ClosedChain`: two Pandas welded to one plate, against Pinocchio's `constraintDynamics`
(the repository's tests/data/pinocchio_closed_chain.json, 12 closed states) at 1e-9 relative,
its own physics (the plate's Newton equation), and bad input as ValueError."""

import json
import os

import numpy as np
import pytest

import cdts

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "data", "pinocchio_closed_chain.json")


def pose(p):
    return (p["translation"], p["quaternion"])


@pytest.fixture(scope="module")
def reference():
    with open(DATA) as f:
        return json.load(f)


def chain(reference, sample, backend="native"):
    return cdts.ClosedChain.panda(
        grasps=[pose(g) for g in sample["grasps"]],
        plate_mass=reference["plate"]["mass"],
        plate_size=reference["plate"]["size"],
        bases=[pose(b) for b in reference["bases"]],
        ee_frame=reference["ee_frame"],
        backend=backend,
    )


def relative(a, b):
    return np.abs(np.asarray(a) - np.asarray(b)).max() / max(1.0, np.abs(b).max())


@pytest.mark.parametrize("backend", ["native", "canonical"])
def test_closed_chain_matches_pinocchio(reference, backend):
    for sample in reference["samples"]:
        cc = chain(reference, sample, backend)
        plate = sample["plate"]
        for given in [plate, None]:  # the plate as given, and where hand 1 holds it
            r = cc.forward(sample["q"], sample["v"], sample["tau"], plate=given)
            assert relative(r["ddq"], sample["ddq"]) < 1e-9
            assert relative(r["plate_acceleration"], sample["plate_acceleration"]) < 1e-9
            assert relative(r["plate_angular_acceleration"], sample["plate_angular_acceleration"]) < 1e-9
            assert np.abs(r["weld_error"]).max() < 1e-12
            # Newton: m a = m g - Σ f_k (the plate feels -λ_k).
            m = reference["plate"]["mass"]
            newton = m * (r["plate_acceleration"] - np.array([0, 0, -9.81])) + r["weld_wrench"][:, :3].sum(axis=0)
            assert np.abs(newton).max() < 1e-9
        held = cc.plate_state(sample["q"], sample["v"], arm=1)
        assert np.abs(held["translation"] - plate["translation"]).max() < 1e-12
        assert np.abs(held["velocity"] - plate["velocity"]).max() < 1e-12


def test_bad_input_is_a_value_error(reference):
    sample = reference["samples"][0]
    grasps = [pose(g) for g in sample["grasps"]]
    cases = [
        (dict(grasps=grasps, plate_mass=0.0, plate_size=[0.8, 0.2, 0.02]), "plate.mass"),
        (dict(grasps=grasps, plate_mass=1.0), "exactly one of"),
        (dict(grasps=grasps, plate_mass=1.0, plate_inertia=[[1, 0, 0], [0, -1, 0], [0, 0, 1]]), "positive definite"),
        (dict(grasps=grasps[:1], plate_mass=1.0, plate_size=[1, 1, 1]), "grasps: expected 2 grasps"),
        (dict(grasps=[grasps[0], ([0, 0, 0], [2, 0, 0, 0])], plate_mass=1.0, plate_size=[1, 1, 1]), "grasps[1]"),
        (dict(grasps=grasps, plate_mass=1.0, plate_size=[1, 1, 1], baumgarte=(-1.0, 0.0)), "baumgarte.position"),
        (dict(grasps=grasps, plate_mass=1.0, plate_size=[1, 1, 1], backend="x"), "backend"),
    ]
    for kwargs, message in cases:
        with pytest.raises(ValueError, match=message.replace("[", r"\[").replace(".", r"\.")):
            cdts.ClosedChain.panda(**kwargs)
    cc = chain(reference, sample)
    q, v, tau = sample["q"], sample["v"], sample["tau"]
    with pytest.raises(ValueError, match="q: expected 14 joint values, found 7"):
        cc.forward(q[:7], v, tau)
    with pytest.raises(ValueError, match="not finite"):
        cc.forward(q, v, np.full(14, 1e308))
    with pytest.raises(ValueError, match="plate: missing \"quaternion\""):
        cc.forward(q, v, tau, plate={"translation": [0, 0, 0]})
    with pytest.raises(ValueError, match="plate.quaternion"):
        cc.forward(q, v, tau, plate={"translation": [0, 0, 0], "quaternion": [1, 1, 0, 0]})
    with pytest.raises(ValueError, match="plate.velocity: not finite"):
        cc.forward(q, v, tau, plate=dict(sample["plate"], velocity=[np.nan, 0, 0]))
    with pytest.raises(ValueError, match="arm: expected 0 or 1"):
        cc.plate_state(q, v, arm=2)
    assert repr(cc) == "cdts.ClosedChain(dof=14)"
