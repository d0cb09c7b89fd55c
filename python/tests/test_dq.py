"""``cdts.dq``: DQ Robotics' ``DQ`` over the project's dual quaternion.

Three sources of truth: DQ Robotics' own MATLAB test data (``tests/data/dqrobotics_matlab``, the
data of ``dqrobotics/python-tests``' ``DQ_test.py``) at the tolerances that test asks; DQ Robotics
itself, live, for what that data does not cover (pow, inv, norm, hamiplus/haminus, tplus, Q4 and
Q8 at more points, the errors); and identities, by hypothesis.
"""

import json
import math
import os

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cdts import dq
from cdts.dq import DQ, E_, i_, j_, k_

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "data", "dqrobotics_matlab", "DQ_test_06_04_2023.json")

with open(DATA) as f:
    MATLAB = json.load(f)
A = [DQ(v) for v in MATLAB["random_dq_a"]]
B = [DQ(v) for v in MATLAB["random_dq_b"]]

# DQ_test.py's tolerances: DQ's == (every coefficient within DQ_threshold = 1e-12) for most;
# assert_almost_equal to 11 decimals ("relaxed", for Ad and Adsharp) and to 12 (Q4, Q8).
DECIMALS = -math.log10(dq.DQ_threshold)


def results(name):
    return MATLAB["result_of_" + name]


def test_the_data_is_dq_roboticss_whole_file():
    assert len(A) == len(B) == 1000
    assert dq.DQ_threshold == 1e-12
    assert "LGPL" in MATLAB["license"]


@pytest.mark.parametrize(
    "name, operation",
    [
        ("plus", lambda a, b: a + b),
        ("minus", lambda a, b: a - b),
        ("times", lambda a, b: a * b),
        ("dot", dq.dot),
        ("cross", dq.cross),
    ],
)
def test_binary_operations_match_the_matlab_data(name, operation):
    for a, b, c in zip(A, B, results(name)):
        assert operation(a, b) == DQ(c), name


@pytest.mark.parametrize("name, operation", [("Ad", dq.Ad), ("Adsharp", dq.Adsharp)])
def test_adjoints_match_the_matlab_data_at_the_relaxed_tolerance(name, operation):
    for a, b, c in zip(A, B, results(name)):
        np.testing.assert_almost_equal(dq.vec8(operation(a, b)), c, DECIMALS - 1, name)


@pytest.mark.parametrize(
    "name, operation",
    [
        ("conj", dq.conj),
        ("sharp", dq.sharp),
        ("normalize", dq.normalize),
        ("translation", lambda a: dq.translation(dq.normalize(a))),
        ("rotation", lambda a: dq.rotation(dq.normalize(a))),
        ("log", lambda a: dq.log(dq.normalize(a))),
        ("exp", lambda a: dq.exp(DQ(dq.vec6(a)))),
        ("rotation_axis", lambda a: dq.rotation_axis(dq.normalize(a))),
        ("rotation_angle", lambda a: DQ([dq.rotation_angle(dq.normalize(a))])),
    ],
)
def test_unary_operations_match_the_matlab_data(name, operation):
    for a, c in zip(A, results(name)):
        assert operation(a) == DQ(c), name


def test_q4_and_q8_match_the_matlab_data():
    for a, q4, q8 in zip(A, results("Q4"), results("Q8")):
        np.testing.assert_almost_equal(dq.Q4(dq.normalize(dq.P(a))), q4, DECIMALS)
        np.testing.assert_almost_equal(dq.Q8(dq.normalize(a)), q8, DECIMALS)


def test_constructors_take_dq_roboticss_lengths():
    assert DQ([1, 2, 3, 4, 5, 6, 7, 8]) == DQ(1, 2, 3, 4, 5, 6, 7, 8)
    assert DQ([1, 2, 3, 4, 5, 6]) == DQ(0, 1, 2, 3, 0, 4, 5, 6)
    assert DQ([1, 2, 3]) == DQ(0, 1, 2, 3, 0, 0, 0, 0)
    assert DQ([1, 2, 3, 4]) == DQ(1, 2, 3, 4, 0, 0, 0, 0)
    assert DQ([1]) == DQ(1, 0, 0, 0, 0, 0, 0, 0) == DQ(1) == 1
    assert DQ() == 0 and DQ(np.arange(8)) == DQ(0, 1, 2, 3, 4, 5, 6, 7)
    assert DQ(DQ(np.float32(2))) == 2
    for n in (2, 5, 7, 9):
        with pytest.raises(ValueError, match=f"size of {n}"):
            DQ(list(range(n)))


@pytest.mark.parametrize(
    "bad, error",
    [
        ([float("nan")] * 8, ValueError),
        ([1, 2, float("inf"), 4], ValueError),
        (["a", "b", "c", "d"], TypeError),
        ([True, False, True, False], TypeError),
        ([[1, 2], [3, 4]], ValueError),
        ((1, 2), ValueError),
    ],
)
def test_bad_coefficients_raise(bad, error):
    with pytest.raises(error):
        DQ(bad) if not isinstance(bad, tuple) else DQ(*bad)


def test_overflow_and_division_by_zero_raise_instead_of_returning_nan_or_inf():
    big = DQ([1e200] * 8)
    with pytest.raises(ValueError, match="not finite"):
        big * big
    with pytest.raises(ValueError, match="primary part is zero"):
        dq.inv(E_ * i_)
    with pytest.raises(ValueError, match="primary part is zero"):
        dq.normalize(E_ * i_)
    assert dq.norm(DQ()) == 0
    with pytest.raises(TypeError):
        DQ(1) * "x"
    with pytest.raises(TypeError):
        DQ(1) + True


@pytest.mark.parametrize("name", ["log", "translation", "rotation", "rotation_axis", "rotation_angle", "Q8", "tplus"])
def test_unit_only_operations_refuse_others_with_dq_roboticss_message(name):
    with pytest.raises(ValueError, match=f"Bad {name}\\(\\) call: Not a unit dual quaternion"):
        getattr(dq, name)(DQ([1, 2, 3, 4, 5, 6, 7, 8]))
    with pytest.raises(ValueError, match="Bad exp\\(\\) call"):
        dq.exp(DQ([1, 2, 3, 4]))
    with pytest.raises(ValueError, match="Bad Q4\\(\\) call"):
        dq.Q4(dq.normalize(DQ([1, 2, 3, 4, 5, 6, 7, 8])))


def test_names_and_printing():
    x = DQ([1, -2, 0, 4, 0, 6, 7, -8])
    assert str(x) == "1 - 2i + 4k + E*(6i + 7j - 8k)"
    assert eval(repr(x), {"DQ": DQ}) == x
    assert str(DQ()) == "0" and str(E_) == "E*(1)"
    assert x.q == [1, -2, 0, 4, 0, 6, 7, -8]
    assert dq.rotation_axis(DQ(1)) == k_ and dq.rotation_angle(DQ(1)) == 0
    assert i_ * j_ == k_ and E_ * E_ == 0
    assert "DQ Robotics" in DQ.__doc__ or "vec8" in DQ.__doc__
    assert dq.log.__doc__ == DQ.log.__doc__
    missing = [n for n in dq.__all__ if not hasattr(dq, n)]
    assert not missing


def test_hash_is_refused_since_equality_has_a_threshold():
    with pytest.raises(TypeError):
        hash(DQ(1))


def test_poses_in_and_out():
    x = dq.exp(0.5 * 0.7 * dq.normalize(DQ([0, 1, 2, 3]))) * (1 + 0.5 * E_ * DQ([0.1, -0.2, 0.3]))
    m = x.to_matrix()
    assert m.shape == (4, 4) and np.allclose(m[3], [0, 0, 0, 1])
    assert DQ.from_pose(m) == x or DQ.from_pose(m) == -x
    t, r = dq.vec3(dq.translation(x)), dq.vec4(dq.rotation(x))
    assert DQ.from_pose((t, r)) == x
    assert DQ.from_pose((t, np.roll(r, -1)), quaternion_order="xyzw") == x
    for bad in [np.eye(3), np.diag([1, 1, -1, 1.0]), (t, [1, 1, 0, 0]), np.zeros((4, 4))]:
        with pytest.raises(ValueError):
            DQ.from_pose(bad)
    with pytest.raises(ValueError, match="quaternion_order"):
        DQ.from_pose((t, r), quaternion_order="zyx")


# --- live against DQ Robotics -------------------------------------------------------------

dqr = pytest.importorskip("dqrobotics")


def ours_and_theirs(rng, unit=True, n=200):
    for _ in range(n):
        v = rng.uniform(-10, 10, 8)
        ours, theirs = DQ(v), dqr.DQ(v)
        yield (ours.normalize(), dqr.normalize(theirs)) if unit else (ours, theirs)


def close(ours, theirs, tol=1e-12):
    a = np.asarray(ours.vec8() if isinstance(ours, DQ) else ours, dtype=float)
    b = np.asarray(dqr.vec8(theirs) if isinstance(theirs, dqr.DQ) else theirs, dtype=float)
    return np.max(np.abs(a - b)) <= tol * max(1.0, np.max(np.abs(b)))


def test_operations_the_data_lacks_match_dq_robotics_live(rng):
    for (x, X), (y, Y) in zip(ours_and_theirs(rng, unit=False), ours_and_theirs(rng, unit=False)):
        assert close(dq.norm(x), dqr.norm(X)) and close(dq.inv(x), dqr.inv(X))
        for name in ("hamiplus4", "haminus4", "hamiplus8", "haminus8"):
            assert close(getattr(dq, name)(x), getattr(dqr, name)(X)), name
        assert close(2.5 * x - y * 0.5 + 1, 2.5 * X - Y * 0.5 + 1)
    for (x, X), a in zip(ours_and_theirs(rng), rng.uniform(-3, 3, 200)):
        assert close(dq.pow(x, a), dqr.pow(X, a)) and close(dq.tplus(x), dqr.tplus(X))
        assert close(dq.Q8(x), dqr.Q8(X)) and close(dq.Q4(dq.P(x).normalize()), dqr.Q4(dqr.normalize(dqr.P(X))))
        assert dq.is_unit(x) == dqr.is_unit(X) == True  # noqa: E712


def test_predicates_match_dq_robotics_live():
    samples = [DQ(1), E_, i_, i_ + E_ * j_, DQ([0, 0.6, 0.8, 0, 2, 0, 0, 0]), DQ([0.6, 0.8, 0, 0]), DQ([1, 2, 3, 4, 5, 6, 7, 8])]
    for x in samples:
        X = dqr.DQ(x.vec8())
        for name in ("is_unit", "is_pure", "is_real", "is_real_number", "is_quaternion", "is_pure_quaternion", "is_line", "is_plane"):
            assert getattr(dq, name)(x) == getattr(dqr, name)(X), (name, str(x))


def test_small_and_large_angles_match_dq_robotics_live():
    # log on both sides of the half turn (not wrapped: θ in [0, 2π]) and exp near zero rotation.
    # Against the exact generator at every angle; against DQ Robotics away from w = ±1 only: its
    # rotation_angle is 2 acos(w), which loses digits there (at θ = 1e-9 it returns 0, at
    # θ = 2π − 1e-3 it is 4.7e-10 off; ours is within 1e-15 of the exact generator at both).
    axis = np.array([1, -2, 0.5]) / np.linalg.norm([1, -2, 0.5])
    for theta in (1e-9, 1e-5, 1e-4, 0.3, math.pi - 1e-6, math.pi, math.pi + 1e-6, 2 * math.pi - 1e-3):
        r = dq.exp(DQ(0.5 * theta * axis))
        x = r * (1 + 0.5 * E_ * DQ([0.3, 0.2, -0.1]))
        exact = np.concatenate([0.5 * theta * axis, 0.5 * dq.vec3(dq.translation(x))])
        assert np.max(np.abs(dq.vec6(dq.log(x)) - exact)) < 1e-15 * max(1, theta), theta
        assert dq.exp(dq.log(x)) == x
        if 1e-4 <= theta <= 2 * math.pi - 1e-2:
            X = dqr.DQ(x.vec8())
            assert close(dq.log(x), dqr.log(X), 1e-12), theta
            assert close(dq.exp(dq.log(x)), dqr.exp(dqr.log(X)))


# --- identities -------------------------------------------------------------------------

coefficient = st.floats(-10, 10, allow_nan=False)
vec8 = st.lists(coefficient, min_size=8, max_size=8).filter(lambda v: np.linalg.norm(v[:4]) > 1e-3)


@settings(max_examples=150, deadline=None)
@given(vec8, vec8)
def test_identities(a, b):
    x, y = DQ(a), DQ(b)
    # The log of -1 (a full turn) is not unique: refused here, 0 in DQ Robotics.
    assume(np.linalg.norm(a[1:4]) > 1e-6 * np.linalg.norm(a[:4]) or a[0] > 0)
    u = x.normalize()
    assert dq.is_unit(u) and u * u.conj() == 1
    assert np.allclose(dq.hamiplus8(x) @ dq.vec8(y), dq.vec8(x * y), rtol=1e-13, atol=1e-12)
    assert np.allclose(dq.haminus8(y) @ dq.vec8(x), dq.vec8(x * y), rtol=1e-13, atol=1e-12)
    assert dq.exp(dq.log(u)) == u
    assert (x * dq.inv(x)).normalize() == 1
    w = y.normalize()
    line = dq.Ad(w, i_)
    assert dq.is_line(line) and dq.Ad(u * w, i_) == dq.Ad(u, line)
