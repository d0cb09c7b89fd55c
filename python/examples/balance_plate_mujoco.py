"""balance-plate on a closed chain: two Pandas hold one rigid plate in MuJoCo, are pushed, and
the project's MPC keeps the plate level: the scenario of ``cdts experiments balance-plate``,
whose default plant is the Rust closed chain.

The scene (``cdts.mujoco_scene``, from the project's URDF): both Pandas at the built-in workcell's
bases, a 1 kg plate (0.02 m thick, 0.2 m wide, as long as the hands are apart) welded to both hand
TCPs by MuJoCo weld constraints (``solref 0.002 1``: a time constant of two steps, the stiffest
MuJoCo advises), gravity, 1 kHz, no contacts.

The loop is the Rust experiment's: the MPC (iLQR over the joint-space double integrator, horizon
10 x 0.01 s, the same code for CGA and DQ) at 100 Hz with the same tasks and weights (lift the
absolute pose 0.2 m keeping the grasp lines and distance; then hold them, the absolute z-axis
vertical and the lifted position); between its steps, at 1 kHz, computed torque about its plan
with the project's RNEA, ``tau = RNEA(q, v, u + Kp (q_plan - q) + Kd (v_plan - v)) + J^T w``,
where ``w`` is the hand's share of the wrench the plate needs at its last acceleration (as
``experiments/src/welded.rs``), and the motors clip at the URDF's effort limits. Pushes are
external forces (``xfrc_applied``) for 0.1 s: at 2 s on arm 2's link 4, at 3.5 s on arm 1's link
5, at 5 s on the plate.

Measured from MuJoCo's state per control step: the plate's position and quaternion, its tilt and
height, each weld's force and the squeeze along the grasp line, the hands' drift relative to the
plate, the demanded torque against the limits, the MPC step time. Checks: tilt at most 1 deg and
the height within 5 mm of the lifted one from 1 s after each push, hand-to-plate drift at most
5 mm, weld force under its bound, torques within the limits, no NaN, CGA and DQ agreeing; with
``--compare`` the Rust run's JSON, its plate trajectory within ``AGREEMENT_M`` and
``AGREEMENT_DEG`` of this one at every step.

    python python/examples/balance_plate_mujoco.py [--out DIR] [--compare results/balance-plate.json] [--markdown FILE]
"""

import argparse
import json
import os
import sys
import time

import mujoco
import numpy as np

import cdts
from example_checks import failed_steps, markdown, report
from cdts.balance_scenario import (BASES, DT, DURATION, KD, KP, LIFT, LIFT_END, PLANT_DT, PLATE_MASS, PUSHES,
                                   WELD_FORCE_BOUND, WELD_SOLREF, ready, simulate)

def view_scene(algebra, frames):
    markers = [{"at": p["time"], "label": f"push on {p['body']}"} for p in PUSHES]
    # The Pandas drawn from their meshes (cdts.panda_view_robot, the view's robot 0) at the bases.
    arms = [{"robot": 0, "base": list(t) + list(q)} for t, q in BASES]
    return {"name": f"MuJoCo ({algebra})", "axis": "time", "frames": frames, "shapes": [], "markers": markers, "arms": arms}


#: How far the MuJoCo run's plate may be from the Rust closed chain's at any step: position (m)
#: and tilt (deg). The plants differ in the welds (MuJoCo's soft constraints, which let the
#: hands drift about 0.5 mm from their grasp, against the Rust chain's exact closure with
#: Baumgarte stabilisation) and the integrators; controller, scenario and robot are the same.
AGREEMENT_M, AGREEMENT_DEG = 5e-3, 0.2


def agreement_with_rust(runs, rust):
    """Per algebra, the largest distance between the two runs' plate centres and the largest
    difference of their tilts, over every step both have (the Rust series is sampled at the start
    of each control step, MuJoCo's at its end: the same instants, shifted by one step)."""
    ours = [(p["time"], p["body"], list(p["force"])) for p in PUSHES]
    if [(p["time"], p["body"], list(p["force"])) for p in rust.get("pushes", [])] != ours:
        raise SystemExit("--compare: the Rust run's pushes are not this scenario's")
    out = {}
    for a, s in runs.items():
        theirs = next(r for r in rust["series"] if r["algebra"] == a)
        at = {round(t, 6): k for k, t in enumerate(theirs["time"])}
        pairs = [(k, at[round(t, 6)]) for k, t in enumerate(s["time"]) if round(t, 6) in at]
        if len(pairs) < 0.99 * len(s["time"]):
            raise SystemExit(f"--compare: the Rust run covers {len(pairs)} of {len(s['time'])} steps")
        position = max(np.linalg.norm(np.array(s["plate_position"][i]) - theirs["plate_position"][j]) for i, j in pairs)
        tilt = max(abs(s["tilt_deg"][i] - theirs["tilt_deg"][j]) for i, j in pairs)
        out[a] = (float(position), float(tilt))
    return out


def window_max(series, key, lo, hi, reduce=max):
    values = [reduce(v) if isinstance(v, list) else v for t, v in zip(series["time"], series[key]) if lo <= t < hi]
    return float(max(values)) if values else 0.0


def figure(runs, path):
    """Tilt, plate height and weld force against time, every algebra that ran, the pushes marked
    and named, the checks' bounds drawn and labelled; drawn by matplotlib as SVG and, beside it,
    PNG (``<name>.chart.png``, as ``cdts experiments --png`` names its charts). The text is
    matplotlib's bundled DejaVu Sans, so the output is the same on every machine."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot as plt
    plt.rcParams.update({"font.family": "DejaVu Sans", "font.size": 10, "svg.hashsalt": "cdts", "svg.fonttype": "path"})
    styles = {"cga": ("#3a6fd8", "-", "CGA"), "dq": ("#e08a1e", "--", "DQ"), "pga": ("#2ca02c", ":", "PGA")}
    panels = [
        ("tilt (deg)", lambda s: s["tilt_deg"], (1.0, "tilt bound 1 deg, from 1 s after each push")),
        ("plate height (m)", lambda s: s["height_m"], (LIFT, f"lifted height {LIFT} m (bound ±5 mm once settled)")),
        ("weld force (N)", lambda s: [max(v) for v in s["weld_force_n"]], (WELD_FORCE_BOUND, f"bound {WELD_FORCE_BOUND:g} N")),
    ]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(11.5, 7.6), constrained_layout=True)
    fig.suptitle("balance-plate in MuJoCo: two Pandas hold one welded plate through three pushes", fontsize=12)
    for ax, (label, values, (bound, bound_label)) in zip(axes, panels):
        for algebra, s in runs.items():
            color, dash, name = styles.get(algebra, ("#555555", "-", algebra))
            ax.plot(s["time"], values(s), color=color, linestyle=dash, linewidth=1.3, label=name)
        ax.axhline(bound, color="#2ca02c", linestyle=(0, (2, 3)), linewidth=1.0, label=bound_label)
        for p in PUSHES:
            ax.axvline(p["time"], color="#d62728", linestyle=(0, (5, 4)), linewidth=0.8)
        ax.set_ylabel(label)
        ax.grid(True, color="#eeeeee")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    for p in PUSHES:
        axes[0].annotate(f"push on {p['body']}", (p["time"], 1.0), xycoords=("data", "axes fraction"),
                         xytext=(3, -12), textcoords="offset points", color="#d62728", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    axes[-1].set_xlim(0.0, DURATION)
    fig.savefig(path, format="svg", metadata={"Date": None})
    fig.savefig(path[:-len(".svg")] + ".chart.png", format="png", dpi=100, metadata={"Software": None})
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", help="write balance-plate-mujoco.{json,svg} here")
    parser.add_argument(
        "--compare",
        metavar="RUST_JSON",
        help="the Rust run of the same scenario (cdts experiments balance-plate: results/balance-plate.json): "
        "check that the plate's trajectories agree",
    )
    parser.add_argument("--markdown", metavar="FILE", help="write the checks as a Markdown table (the book's)")
    args = parser.parse_args()
    q0 = ready()
    results = {a: simulate(a, q0) for a in ["cga", "dq"]}
    resets = {a: r[0].pop("bad_qacc") for a, r in results.items()}
    runs = {a: r[0] for a, r in results.items()}
    scenes = [view_scene(a, r[3]) for a, r in results.items()]
    spec = results["cga"][2]
    checks = []
    for a, s in runs.items():
        checks.append((f"{a}: weld violation at the start (m or rad)", results[a][1], 1e-9))
        lifted = next(i for i, t in enumerate(s["time"]) if t >= LIFT_END)
        checks.append((f"{a}: plate lifted {LIFT} m at {LIFT_END} s, height error (m)", abs(s["height_m"][lifted] - LIFT), 0.01))
        windows = [(LIFT_END + 0.3, PUSHES[0]["time"], "before the first push")]
        for i, p in enumerate(PUSHES):
            end = PUSHES[i + 1]["time"] if i + 1 < len(PUSHES) else DURATION + DT
            windows.append((p["time"] + 1.0, end, f"from 1 s after the push at {p['time']} s"))
        for lo, hi, what in windows:
            checks.append((f"{a}: tilt {what} (deg)", window_max(s, "tilt_deg", lo, hi), 1.0))
        for lo, hi, what in windows:
            off = [abs(h - LIFT) for t, h in zip(s["time"], s["height_m"]) if lo <= t < hi]
            checks.append((f"{a}: plate height off the lifted {what} (m)", max(off), 5e-3))
        checks.append((f"{a}: hand-to-plate drift, whole run (m)", max(s["hand_drift_m"]), 5e-3))
        checks.append((f"{a}: hand-to-plate rotation, whole run (deg)", max(s["hand_turn_deg"]), 1.0))
        checks.append((f"{a}: weld force, whole run (N)", window_max(s, "weld_force_n", 0, DURATION + DT), WELD_FORCE_BOUND))
        checks.append((f"{a}: demanded torque / limit, whole run", max(s["torque_ratio"]), 1.0))
        finite = all(np.all(np.isfinite(np.array(s[k], dtype=float))) for k in ["q", "plate_position", "tilt_deg", "weld_force_n"])
        checks.append((f"{a}: NaN present (0 = none)", 0.0 if finite else 1.0, 0.0))
        checks.append((f"{a}: MuJoCo resets of the simulation (bad accelerations)", float(resets[a]), 0.0))
        checks.append((f"{a}: MPC steps with a failed solve", failed_steps(s["status"]), 0.0))
    difference = float(np.abs(np.array(runs["cga"]["plate_position"]) - np.array(runs["dq"]["plate_position"])).max())
    checks.append(("CGA and DQ plate trajectories agree (m)", difference, 1e-6))
    agreement = None
    if args.compare:
        with open(args.compare) as f:
            agreement = agreement_with_rust(runs, json.load(f))
        for a, (position, tilt) in agreement.items():
            checks.append((f"{a}: plate position, MuJoCo vs the Rust closed chain, whole run (m)", position, AGREEMENT_M))
            checks.append((f"{a}: plate tilt, MuJoCo vs the Rust closed chain, whole run (deg)", tilt, AGREEMENT_DEG))
    passed = report(checks)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(markdown(checks))
    for a, s in runs.items():
        squeeze = max(abs(v) for v in s["squeeze_n"])
        print(f"{a}: max tilt after the lift {window_max(s, 'tilt_deg', LIFT_END, DURATION + DT):.3f} deg, max squeeze {squeeze:.2f} N, MPC step median {np.median(s['step_us']):.0f} µs")
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        record = {
            "name": "balance-plate-mujoco",
            "plant": "mujoco",
            "mujoco": mujoco.__version__,
            "workcell": {"robot": "panda", "ee_frame": "panda_hand_tcp", "bases": [{"translation": t, "quaternion": q} for t, q in BASES]},
            "plate": {"mass_kg": PLATE_MASS, "half_size_m": list(spec["half_size"]), "welds": [b for b, _ in spec["welds"]], "solref": list(WELD_SOLREF)},
            "controller": {"mpc_dt": DT, "horizon": 10, "plant_dt": PLANT_DT, "kp": KP, "kd": KD, "law": "computed torque (project RNEA) about the MPC plan + half the plate's weight per hand"},
            "pushes": PUSHES,
            "agreement_with_rust": None if agreement is None else {a: {"plate_position_m": p, "tilt_deg": t} for a, (p, t) in agreement.items()},
            "series": [{"algebra": a, "plant": "mujoco", **s} for a, s in runs.items()],
            "view": {"title": "balance-plate-mujoco: two Pandas hold a welded plate through three pushes (MuJoCo 3.17)", "scenes": scenes,
                     "robots": [json.loads(cdts.panda_view_robot())]},
            "checks": [{"name": n, "value": float(v), "bound": float(b), "passed": bool(v <= b)} for n, v, b in checks],
        }
        with open(os.path.join(args.out, "balance-plate-mujoco.json"), "w") as f:
            json.dump(record, f)
        figure(runs, os.path.join(args.out, "balance-plate-mujoco.svg"))
        with open(os.path.join(args.out, "balance-plate-mujoco.html"), "w") as f:
            f.write(cdts.view_page(json.dumps(record)))
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main())
