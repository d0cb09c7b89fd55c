"""Episodes of the research sweeps, each a pure function of its seed and parameters (the same
seed gives the same row on any worker, its timing fields aside), run single-threaded.

``balance_plate(seed, pushes, algebra, backend)`` is the Rust ``balance-plate`` experiment's own
loop (the welded plant at 1 kHz, the MPC at 100 Hz) under ``pushes``, not a re-write in Python;
``random_pushes(seed, magnitude)`` draws the pushes of a seed."""

import json

import numpy as np

from ._cdts import balance_plate_episode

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


def balance_plate(seed, pushes, algebra="cga", backend="native"):
    """One ``balance-plate`` episode under ``pushes`` (a list of ``{"time", "body", "force"}``) as
    a dict: ``seed``, ``algebra``, ``backend``, and the outcome (``success``, ``max_tilt_deg``,
    ``max_grasp_drift_m``, ``max_grasp_turn_deg``, ``max_height_loss_m``, ``recovery_s``,
    ``failed_steps``, ``failure``, and the timing fields ``step_us_median``, ``step_us_max``).
    A simulation that fails is a row with ``success`` false and ``failure`` saying why; bad
    input is a ``ValueError``."""
    outcome = json.loads(balance_plate_episode(pushes, algebra, backend))
    return {"seed": int(seed), "algebra": algebra, "backend": backend, **outcome}
