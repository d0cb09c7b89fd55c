"""Episodes of the research sweeps, each a pure function of its seed and parameters (the same
seed gives the same row on any worker, its timing fields aside), run single-threaded.

``balance_plate(seed, pushes, algebra, backend)`` is the Rust ``balance-plate`` experiment's own
loop (the welded plant at 1 kHz, the MPC at 100 Hz) under ``pushes``, not a re-write in Python
(``plant="mujoco"``: the same controller on MuJoCo's welded plate, judged by the same rule);
``random_pushes(seed, magnitude)`` draws the pushes of a seed.

``ik_basin(seed, task, formulation, algebra, backend, spread)`` solves one of the paper's
inverse-kinematics tasks by the experiments' own formulation and solver from the start and towards
the target ``random_ik_problem(seed, task, spread)`` draws; ``FORMULATIONS`` lists them."""

import json

import numpy as np

from ._cdts import (Chain, balance_outcome, balance_plate_episode, balance_pushes, ik_basin_episode, ik_formulations,
                    ready_configuration)

#: The plants a balance-plate episode runs on: the Rust closed chain, or MuJoCo (``mujoco``
#: installed).
PLANTS = ("rust", "mujoco")

#: The bodies a push may act on, by their MuJoCo names (the plate, and every link of either arm).
BODIES = ["plate"] + [f"a{arm}_panda_link{link}" for arm in (1, 2) for link in range(1, 8)]

#: When pushes may start (s): after the lift has settled, and 2 s before the run's end (7 s), so
#: that recovery can be seen.
PUSH_WINDOW = (2.0, 5.0)


def random_pushes(seed, magnitude, count=1):
    """``count`` pushes of ``magnitude`` N drawn from ``seed``: each at a uniform time in
    ``PUSH_WINDOW`` (sorted), on a uniform body of ``BODIES``, along a uniform direction."""
    rng = np.random.default_rng(seed)
    times = np.sort(rng.uniform(*PUSH_WINDOW, size=count))
    pushes = []
    for t in times:
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        body = BODIES[int(rng.integers(len(BODIES)))]
        pushes.append({"time": float(t), "body": body, "force": [float(x) for x in magnitude * direction]})
    return pushes


def balance_plate(seed, pushes, algebra="cga", backend="native", plant="rust"):
    """One ``balance-plate`` episode under ``pushes`` (a list of ``{"time", "body", "force"}``) as
    a dict: ``seed``, ``algebra``, ``backend``, ``plant``, and the outcome (``success``,
    ``max_tilt_deg``, ``max_grasp_drift_m``, ``max_grasp_turn_deg``, ``max_height_loss_m``,
    ``recovery_s``, ``failed_steps``, ``failure``, and the timing fields ``step_us_median``,
    ``step_us_max``). ``plant="rust"`` is the Rust experiment's loop; ``plant="mujoco"`` the same
    controller on MuJoCo's welded plate (``cdts.balance_scenario``), its outcome judged by the
    Rust episode's own rule and bounds. A simulation that fails is a row with ``success`` false
    and ``failure`` saying why; bad input is a ``ValueError``."""
    if plant == "rust":
        outcome = json.loads(balance_plate_episode(pushes, algebra, backend))
    elif plant == "mujoco":
        outcome = _mujoco_outcome(pushes, algebra, backend)
    else:
        raise ValueError(f"unknown plant {plant!r}: expected one of {PLANTS}")
    return {"seed": int(seed), "algebra": algebra, "backend": backend, "plant": plant, **outcome}


def _failed(reason):
    """The row of a simulation that stopped: as the Rust episode writes one."""
    measures = ["max_tilt_deg", "max_grasp_drift_m", "max_grasp_turn_deg", "max_height_loss_m", "recovery_s",
                "step_us_median", "step_us_max"]
    return {"failure": reason, **{m: None for m in measures}, "success": False, "failed_steps": 0}


def _mujoco_outcome(pushes, algebra, backend):
    from . import balance_scenario

    if algebra not in ("cga", "dq", "pga"):
        raise ValueError(f"unknown algebra {algebra!r}: expected \"cga\", \"dq\" or \"pga\"")
    if backend not in ("native", "canonical"):
        raise ValueError(f"unknown backend {backend!r}: expected \"native\" or \"canonical\"")
    checked = [{"time": t, "body": b, "force": list(f), "duration": d} for t, b, f, d in balance_pushes(pushes)]
    try:
        s = balance_scenario.simulate(algebra, np.array(ready_configuration()), checked, backend, frames=False)[0]
    except ValueError as e:  # the MPC refuses a state that is no longer finite
        return _failed(str(e))
    if s["bad_qacc"]:
        return _failed("MuJoCo reset the simulation: its accelerations left double precision")
    series = {"time": s["time"], "tilt_deg": s["tilt_deg"], "height_m": s["height_m"], "status": s["status"],
              "weld_position_m": s["hand_drift_m"], "weld_angle_deg": s["hand_turn_deg"], "solve_time_us": s["step_us"]}
    return json.loads(balance_outcome(series, checked))


#: Every ``ik-basin`` formulation, as ``(task, formulation, algebra)``: ``point-pair`` is the
#: cooperative point pair (CGA's own), ``lines`` the end effectors' lines, ``axis-constraint`` the
#: absolute axis as a constraint, ``individual`` per-arm residuals stacked.
FORMULATIONS = [tuple(f) for f in ik_formulations()]

#: The tasks of ``ik-basin``, in the paper's order.
TASKS = list(dict.fromkeys(task for task, _, _ in FORMULATIONS))

#: How far inside the built-in Panda's joint limits starts are drawn (rad).
_MARGIN = 0.05
_PANDA = Chain.panda()
_LOWER, _UPPER = np.tile(_PANDA.lower, 2), np.tile(_PANDA.upper, 2)


def _unit(v):
    return [float(x) for x in v / np.linalg.norm(v)]


def random_ik_problem(seed, task, spread):
    """The start and target of ``task`` for ``seed``: ``{"q0": [14 values], "target": {...}}``.
    The start is the ready configuration with every joint moved by a uniform draw in
    ``[-spread, spread]`` rad, kept ``0.05`` rad inside the joint limits; the target is drawn
    around the experiment's own (``reach-point``: ``point``; ``reach-circle``: ``center``,
    ``normal``, ``radius``; ``align-axes``: none; ``absolute-axis``: ``raise``; ``reach-plane``:
    ``normal``, ``offset``). The same seed gives the same problem on any machine."""
    if task not in TASKS:
        raise ValueError(f"unknown task {task!r}: expected one of {TASKS}")
    if not (np.isfinite(spread) and 0.0 <= spread <= 2 * np.pi):
        raise ValueError(f"spread: {spread} is not in [0, 2 pi] rad")
    rng = np.random.default_rng([int(seed), TASKS.index(task)])
    q0 = np.clip(np.array(ready_configuration()) + rng.uniform(-spread, spread, 14), _LOWER + _MARGIN, _UPPER - _MARGIN)
    u = lambda low, high: rng.uniform(low, high)  # noqa: E731
    if task == "reach-point":
        target = {"point": [0.45 + u(-0.1, 0.1), u(-0.35, 0.35), 0.34 + u(-0.1, 0.1)]}
    elif task == "reach-circle":
        center = [0.45 + u(-0.05, 0.05), u(-0.05, 0.05), 0.42 + u(-0.05, 0.05)]
        target = {"center": center, "normal": _unit(np.array([1.0, 0, 0]) + rng.normal(0, 0.2, 3)), "radius": u(0.2, 0.35)}
    elif task == "align-axes":
        target = {}
    elif task == "absolute-axis":
        target = {"raise": [u(-0.05, 0.05), u(-0.05, 0.05), u(0.05, 0.2)]}
    else:
        normal = _unit(np.array([-0.35, 0, 1.0]) + rng.normal(0, 0.2, 3))
        point = np.array([0.45, 0.0, 0.3]) + rng.uniform(-0.05, 0.05, 3)
        target = {"normal": normal, "offset": float(np.dot(normal, point))}
    return {"q0": [float(x) for x in q0], "target": target}


def ik_basin(seed, task, formulation, algebra="cga", backend="native", spread=0.5):
    """One ``ik-basin`` episode as a dict: ``seed``, ``task``, ``formulation``, ``algebra``,
    ``backend``, ``spread``, and the outcome (``converged``: the task's own error, measured by
    forward kinematics apart from the solver, at most 1e-6; ``status``, ``iterations``,
    ``residual_norm``, ``constraint_norm``, ``task_error``, and the timing field ``solve_us``).
    Bad input is a ``ValueError``."""
    problem = random_ik_problem(seed, task, spread)
    outcome = json.loads(ik_basin_episode(task, formulation, algebra, problem["q0"], problem["target"], backend))
    row = {"seed": int(seed), "task": task, "formulation": formulation, "algebra": algebra, "backend": backend}
    return {**row, "spread": float(spread), **outcome}
