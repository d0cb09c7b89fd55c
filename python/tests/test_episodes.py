"""The episodes from Python: balance-plate (the Rust experiment's loop under given pushes) and
ik-basin (the experiments' formulations from drawn starts and targets), each a pure function of
its arguments, its failures rows and its bad input ValueErrors."""

import numpy as np
import pytest

import cdts
from cdts import episodes

TIMING = {"step_us_median", "step_us_max", "solve_us"}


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


def test_every_formulation_is_listed_once_and_every_task_has_one():
    assert len(set(episodes.FORMULATIONS)) == len(episodes.FORMULATIONS) == 12
    assert episodes.TASKS == ["reach-point", "reach-circle", "align-axes", "absolute-axis", "reach-plane"]
    assert ("reach-plane", "point-pair", "cga") in episodes.FORMULATIONS
    assert {a for _, _, a in episodes.FORMULATIONS} == {"cga", "dq", "pga"}


def test_an_ik_problem_is_a_function_of_seed_and_task_within_the_limits():
    chain = cdts.Chain.panda()
    lower, upper = np.tile(chain.lower, 2), np.tile(chain.upper, 2)
    for task in episodes.TASKS:
        a, b = episodes.random_ik_problem(5, task, 1.0), episodes.random_ik_problem(5, task, 1.0)
        assert a == b and (task == "align-axes" or a != episodes.random_ik_problem(6, task, 1.0))
        q0 = np.array(a["q0"])
        assert q0.shape == (14,) and np.all(q0 >= lower + 0.049) and np.all(q0 <= upper - 0.049)
    start = np.array(episodes.random_ik_problem(5, "reach-point", 0.0)["q0"])
    assert np.array_equal(start, np.array(cdts.episodes.ready_configuration()))


@pytest.mark.parametrize("task, formulation, algebra", episodes.FORMULATIONS)
def test_each_formulation_converges_near_the_start_and_repeats_bit_for_bit(task, formulation, algebra):
    for backend in ("native", "canonical"):
        row = episodes.ik_basin(2, task, formulation, algebra, backend, spread=0.2)
        assert row["converged"] and row["task_error"] <= 1e-6 and row["iterations"] >= 1, row
        assert row["solve_us"] > 0 and row["task"] == task and row["spread"] == 0.2
        again = episodes.ik_basin(2, task, formulation, algebra, backend, spread=0.2)
        assert without_timing(again) == without_timing(row)


def test_the_algebras_agree_on_a_shared_formulation():
    # The same problem, solved by DQ, CGA and PGA lines: the same iterations and task error to 1e-12.
    rows = [episodes.ik_basin(7, "align-axes", "lines", a, "native", 1.0) for a in ("cga", "dq", "pga")]
    assert len({r["iterations"] for r in rows}) == 1, rows
    assert max(abs(r["task_error"] - rows[0]["task_error"]) for r in rows) <= 1e-12, rows


@pytest.mark.parametrize("call, message", [
    (lambda: episodes.ik_basin(0, "reach-sphere", "point-pair"), "unknown task"),
    (lambda: episodes.ik_basin(0, "reach-point", "lines", "dq"), "no formulation"),
    (lambda: episodes.ik_basin(0, "reach-point", "point-pair", spread=float("nan")), "spread"),
    (lambda: episodes.ik_basin_episode("reach-point", "point-pair", "cga", [0.0] * 7, {"point": [0.4, 0, 0.3]}), "14"),
    (lambda: episodes.ik_basin_episode("reach-point", "point-pair", "cga", [0.0] * 14, {}), "point"),
    (lambda: episodes.ik_basin_episode("reach-circle", "point-pair", "cga", [0.0] * 14,
                                       {"center": [0.4, 0, 0.3], "normal": [0, 0, 0], "radius": 0.2}), "zero"),
    (lambda: episodes.ik_basin_episode("reach-circle", "point-pair", "cga", [0.0] * 14,
                                       {"center": [0.4, 0, 0.3], "normal": [1, 0, 0], "radius": -1}), "radius"),
    (lambda: episodes.ik_basin_episode("reach-point", "point-pair", "cga", [0.0] * 14, {"point": [1e9, 0, 0]}), "point"),
    (lambda: episodes.ik_basin_episode("reach-point", "point-pair", "cga", [0.0] * 14, "target"), "dict"),
])
def test_bad_ik_input_is_refused_with_a_message(call, message):
    with pytest.raises(ValueError, match=message):
        call()
