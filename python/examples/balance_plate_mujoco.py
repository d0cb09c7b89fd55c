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
from balance_plate import WEIGHTS, grasp  # the Rust experiment's weights and grasp geometry
from example_checks import failed_steps, markdown, report
from cdts import mujoco_scene

DT, PLANT_DT, DURATION, LIFT_END, LIFT = 0.01, 0.001, 7.0, 1.5, 0.2
KP, KD = 400.0, 40.0
PLATE_MASS, PLATE_HALF_WIDTH, PLATE_HALF_THICKNESS = 1.0, 0.1, 0.01
WELD_SOLREF = (0.002, 1.0)
BASES = [([0.0, 0.4, 0.0], [1.0, 0.0, 0.0, 0.0]), ([0.0, -0.4, 0.0], [1.0, 0.0, 0.0, 0.0])]
PUSHES = [
    dict(time=2.0, duration=0.1, body="a2_panda_link4", force=[0.0, 30.0, 0.0]),
    dict(time=3.5, duration=0.1, body="a1_panda_link5", force=[10.0, -20.0, 10.0]),
    dict(time=5.0, duration=0.1, body="plate", force=[8.0, 0.0, -10.0]),
]
#: Bound on each weld's force (N): the plate's weight plus the largest push, twice.
WELD_FORCE_BOUND = 2.0 * (PLATE_MASS * 9.81 + max(np.linalg.norm(p["force"]) for p in PUSHES))
TCP = ["a1_panda_hand_tcp", "a2_panda_hand_tcp"]


def ready():
    q = np.array([0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0, np.pi / 2, np.pi / 4])
    return np.concatenate([q, q])


def plate_pose(s):
    """The plate between the TCPs: centred, x from hand 1 to hand 2, z up."""
    p1, p2 = s.T1[:3, 3], s.T2[:3, 3]
    x = (p2 - p1) / np.linalg.norm(p2 - p1)
    z = np.array([0.0, 0.0, 1.0]) - x * x[2]
    z /= np.linalg.norm(z)
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = np.column_stack([x, np.cross(z, x), z]), 0.5 * (p1 + p2)
    return t, float(np.linalg.norm(p2 - p1))


def build(q0):
    s0 = cdts.DualArm.panda(algebra="dq", bases=BASES).evaluate(q0)
    plate, length = plate_pose(s0)
    welds = []
    for body, t in zip(TCP, [s0.T1, s0.T2]):
        rel = np.linalg.inv(t) @ plate  # the plate in the TCP's frame
        welds.append((body, list(rel[:3, 3]) + list(mujoco_scene.matrix_quaternion(rel[:3, :3]))))
    spec = dict(
        position=plate[:3, 3],
        quaternion=mujoco_scene.matrix_quaternion(plate[:3, :3]),
        half_size=(0.5 * length, PLATE_HALF_WIDTH, PLATE_HALF_THICKNESS),
        mass=PLATE_MASS,
        welds=welds,
        solref=WELD_SOLREF,
    )
    model = mujoco.MjModel.from_xml_string(mujoco_scene.scene(BASES, plate=spec, timestep=PLANT_DT))
    return model, spec, s0


def plate_inertia(spec):
    """The plate's inertia about its centre in its axes: a uniform box."""
    a, b, c = (2.0 * h for h in spec["half_size"])
    return PLATE_MASS / 12.0 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])


def hand_loads(model, data, chains, q, plate_body, tcp, inertia, acceleration):
    """The Rust plant's feed-forward (experiments/src/welded.rs): hand k's share of the wrench the
    plate needs, `[m (a - g); I α + ω × I ω]` at its last acceleration, half the force and half
    of the moment left after both forces' moments about the centre, as joint torques
    `J_kᵀ [f; n]` at the hand."""
    r = data.xmat[plate_body].reshape(3, 3)
    world_inertia = r @ inertia @ r.T
    omega = np.zeros(6)
    mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, plate_body, omega, 0)
    w = omega[:3]
    alpha, a = acceleration[:3], acceleration[3:]
    half = 0.5 * PLATE_MASS * (a - np.array([0.0, 0.0, -9.81]))
    moment = world_inertia @ alpha + np.cross(w, world_inertia @ w)
    centre = data.xpos[plate_body]
    arms = [data.xpos[b] - centre for b in tcp]
    left = 0.5 * (moment - np.cross(arms[0], half) - np.cross(arms[1], half))
    loads = []
    for i in range(2):
        j = chains[i].geometric_jacobian(q[7 * i : 7 * i + 7], frame="local_world_aligned")
        loads.append(j.T @ np.concatenate([half, left]))
    return loads


def weld_rows(model, data):
    """The rows of each weld in the constraint arrays (3 translational, then 3 rotational)."""
    rows = []
    for e in range(model.neq):
        index = np.nonzero((data.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY) & (data.efc_id == e))[0]
        rows.append(index)
    return rows


def run(algebra, q0):
    model, spec, s0 = build(q0)
    data = mujoco.MjData(model)
    n = 14
    plate_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "plate")
    tcp = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, b) for b in TCP]
    plate_joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "plate")
    plate_q = model.jnt_qposadr[plate_joint]
    data.qpos[:n] = q0
    data.qpos[plate_q : plate_q + 3] = spec["position"]
    data.qpos[plate_q + 3 : plate_q + 7] = spec["quaternion"]
    mujoco.mj_forward(model, data)
    violation = float(np.abs(data.efc_pos).max()) if data.nefc else 0.0

    arm = cdts.DualArm.panda(algebra=algebra, bases=BASES)
    dynamics = [cdts.Dynamics.panda(base=b) for b in BASES]
    chains = [cdts.Chain.panda(base=b) for b in BASES]
    limits = np.abs(model.actuator_ctrlrange[:, 1])
    z0 = spec["position"][2]
    target = s0.Ta.copy()
    target[2, 3] += LIFT
    w, scale = WEIGHTS, arm.generator_scale
    g = grasp(s0)
    lines = cdts.Task.line_alignment(([0, 0, 0], g[0]), ([0, 0, 0], g[1]))
    distance = cdts.Task.distance(g[2])
    lift = [(cdts.Task.reach_pose("Ma", target), w["lift"] * scale), (lines, w["grasp"]), (distance, w["distance"])]
    hold = [
        (lines, w["grasp"]),
        (cdts.Task.absolute_axis([0, 0, 1]), w["axis"]),
        (distance, w["distance"]),
        (cdts.Task.position("Ma", target[:3, 3]), w["hold"]),
    ]
    rows = max(cdts.residual(arm, tasks, q0)[0].size for tasks in [lift, hold])
    mpc = cdts.Mpc(arm, lift, max_rows=rows)

    def hands_in_plate():
        plate = mujoco_scene.pose_matrix(data.xpos[plate_body], data.xquat[plate_body])
        return [np.linalg.inv(plate) @ mujoco_scene.pose_matrix(data.xpos[b], data.xquat[b]) for b in tcp]

    grasp0 = hands_in_plate()
    pushed = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, p["body"]) for p in PUSHES]
    links = [[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{mujoco_scene.arm_prefix(i)}{b}") for b in VIEW_BODIES] for i in range(2)]
    frames = []
    keys = ["time", "q", "plate_position", "plate_quaternion", "tilt_deg", "height_m", "weld_force_n"]
    keys += ["squeeze_n", "hand_drift_m", "hand_turn_deg", "torque_ratio", "status", "step_us"]
    series = {k: [] for k in keys}
    inertia = plate_inertia(spec)
    acceleration = np.zeros(6)  # the plate's [α; a] over the last substep (world)
    for step in range(int(round(DURATION / DT))):
        t = step * DT
        q, v = data.qpos[:n].copy(), data.qvel[:n].copy()
        if abs(t - LIFT_END) < 0.5 * DT:
            mpc.set_tasks(hold)
        start = time.perf_counter()
        u = mpc.step(np.concatenate([q, v]))
        series["step_us"].append((time.perf_counter() - start) * 1e6)
        series["status"].append(mpc.report["status"])
        ratio = 0.0
        for k in range(int(round(DT / PLANT_DT))):
            elapsed = k * PLANT_DT  # since the MPC step: the plan is its double integrator
            q_plan, v_plan = q + v * elapsed + 0.5 * u * elapsed**2, v + u * elapsed
            qm, vm = data.qpos[:n], data.qvel[:n]
            command = u + KP * (q_plan - qm) + KD * (v_plan - vm)
            load = hand_loads(model, data, chains, qm, plate_body, tcp, inertia, acceleration)
            torque = np.concatenate(
                [dynamics[i].rnea(qm[7 * i : 7 * i + 7], vm[7 * i : 7 * i + 7], command[7 * i : 7 * i + 7]) + load[i] for i in range(2)]
            )
            ratio = max(ratio, float(np.max(np.abs(torque) / np.tile(limits[:7], 2))))
            data.ctrl[:] = torque
            data.xfrc_applied[:] = 0.0
            now = t + k * PLANT_DT
            for p, body in zip(PUSHES, pushed):
                if p["time"] <= now < p["time"] + p["duration"]:
                    data.xfrc_applied[body, :3] = p["force"]
            mujoco.mj_step(model, data)
            # The plate's acceleration over the step (its free joint's: linear in world axes,
            # angular in its own), as the Rust plant's feed-forward takes the last substep's.
            r = data.xmat[plate_body].reshape(3, 3)
            dv = model.jnt_dofadr[plate_joint]
            acceleration = np.concatenate([r @ data.qacc[dv + 3 : dv + 6], data.qacc[dv : dv + 3]])
        # Measured after the 10 ms.
        position, quaternion = data.xpos[plate_body].copy(), data.xquat[plate_body].copy()
        normal = mujoco_scene.pose_matrix(position, quaternion)[:3, 2]
        forces = [data.efc_force[r[:3]] for r in weld_rows(model, data)]
        line = data.xpos[tcp[1]] - data.xpos[tcp[0]]
        line /= np.linalg.norm(line)
        hands = hands_in_plate()
        drift = max(np.linalg.norm(now_[:3, 3] - then[:3, 3]) for now_, then in zip(hands, grasp0))
        turn = max(np.arccos(np.clip(0.5 * (np.trace(then[:3, :3].T @ now_[:3, :3]) - 1.0), -1, 1)) for now_, then in zip(hands, grasp0))
        series["time"].append(round(t + DT, 10))
        series["q"].append(data.qpos[:n].tolist())
        series["plate_position"].append(position.tolist())
        series["plate_quaternion"].append(quaternion.tolist())
        series["tilt_deg"].append(float(np.degrees(np.arccos(min(1.0, abs(normal[2]))))))
        series["height_m"].append(float(position[2] - z0))
        series["weld_force_n"].append([float(np.linalg.norm(f)) for f in forces])
        series["squeeze_n"].append(float(0.5 * np.dot(forces[0] - forces[1], line)) if len(forces) == 2 else 0.0)
        series["hand_drift_m"].append(float(drift))
        series["hand_turn_deg"].append(float(np.degrees(turn)))
        series["torque_ratio"].append(ratio)
        if step % 2 == 1:  # every 20 ms: 350 frames, as the Rust pages keep at most 400
            frames.append(view_frame(t + DT, data, links, plate_body, spec, model))
    return series, violation, spec, frames


#: The bodies drawn as an arm on the 3-D page: base, the seven joint frames, the TCP.
VIEW_BODIES = ["panda_link0"] + [f"panda_link{k}" for k in range(1, 8)] + ["panda_hand_tcp"]


def view_frame(t, data, links, plate_body, spec, model):
    """One frame of the 3-D page from MuJoCo's state: the arms' bodies, the plate's top face and
    the pushes acting now."""
    r4 = lambda p: [round(float(x), 4) for x in p]
    arms = [[r4(data.xpos[b]) for b in arm] for arm in links]
    pose = mujoco_scene.pose_matrix(data.xpos[plate_body], data.xquat[plate_body])
    hx, hy, hz = spec["half_size"]
    corners = [pose[:3, :3] @ np.array([sx * hx, sy * hy, hz]) + pose[:3, 3] for sx, sy in [(-1, -1), (1, -1), (1, 1), (-1, 1)]]
    shapes = [{"kind": "polygon", "points": [r4(c) for c in corners], "color": "#8c6d31", "filled": True, "label": "plate"}]
    for p in PUSHES:
        if p["time"] <= t < p["time"] + p["duration"] + DT:
            at = data.xipos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, p["body"])]
            tail = at - 0.01 * np.array(p["force"])
            shapes.append({"kind": "arrow", "points": [r4(tail), r4(at)], "color": "#d62728", "label": "push (1 cm per N)"})
    q = [[round(float(x), 5) for x in data.qpos[7 * k:7 * k + 7]] for k in range(2)]
    return {"at": round(t, 4), "arms": arms, "shapes": shapes, "q": q}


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
    results = {a: run(a, q0) for a in ["cga", "dq"]}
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
