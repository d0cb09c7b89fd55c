"""The balance-plate episode from Python: the Rust experiment's loop under given pushes, a pure
function of its arguments, its failures rows and its bad input ValueErrors."""

import pytest

import cdts
from cdts import episodes

TIMING = {"step_us_median", "step_us_max"}


def without_timing(row):
    return {k: v for k, v in row.items() if k not in TIMING}


def test_the_experiments_pushes_hold_and_an_episode_repeats_bit_for_bit():
    pushes = [{"time": 2.0, "body": "a2_panda_link4", "force": [0.0, 30.0, 0.0]},
              {"time": 3.5, "body": "a1_panda_link5", "force": [10.0, -20.0, 10.0]},
              {"time": 5.0, "body": "plate", "force": [8.0, 0.0, -10.0]}]
    row = episodes.balance_plate(3, pushes, "dq", "native")
    assert row["success"] and row["failure"] is None and row["seed"] == 3, row
    assert 0.05 < row["max_tilt_deg"] <= 3.0 and row["max_grasp_drift_m"] <= 1e-3, row
    assert row["step_us_median"] > 0
    again = episodes.balance_plate(3, pushes, "dq", "native")
    assert without_timing(again) == without_timing(row)


def test_random_pushes_are_a_function_of_the_seed():
    a, b = episodes.random_pushes(11, 40.0, count=2), episodes.random_pushes(11, 40.0, count=2)
    assert a == b and a != episodes.random_pushes(12, 40.0, count=2)
    assert all(p["body"] in episodes.BODIES and 2.0 <= p["time"] <= 5.0 for p in a)
    assert all(abs(sum(f * f for f in p["force"]) ** 0.5 - 40.0) < 1e-9 for p in a)
    assert a[0]["time"] <= a[1]["time"]


def test_a_shove_too_hard_is_a_failed_row_not_an_exception():
    row = episodes.balance_plate(0, [{"time": 2.0, "body": "plate", "force": [0.0, 300.0, 0.0]}], "pga", "canonical")
    assert not row["success"] and "not finite" in row["failure"], row
    assert row["max_tilt_deg"] is None


@pytest.mark.parametrize("pushes, message", [
    ([{"time": 2.0, "body": "a3_panda_link1", "force": [1, 0, 0]}], "body"),
    ([{"time": 9.0, "body": "plate", "force": [1, 0, 0]}], "time"),
    ([{"time": 2.0, "body": "plate", "force": [float("nan"), 0, 0]}], "force"),
    ([{"time": 2.0, "body": "plate"}], "force"),
    (["push"], "dict"),
    ("pushes", "list"),
])
def test_bad_pushes_are_refused_with_a_message(pushes, message):
    with pytest.raises(ValueError, match=message):
        episodes.balance_plate(0, pushes)


def test_an_unknown_algebra_or_backend_is_refused():
    with pytest.raises(ValueError, match="algebra"):
        episodes.balance_plate(0, [], "quaternion")
    with pytest.raises(ValueError, match="backend"):
        episodes.balance_plate(0, [], "cga", "fast")
