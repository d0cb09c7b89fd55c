"""The balance-plate scenario in Python: the Rust experiment's weights, grasp, workcell and
pushes, and its MuJoCo plant (``simulate``): two Pandas hold one plate welded to both hand TCPs
(MuJoCo weld constraints, ``solref 0.002 1``), gravity, 1 kHz, no contacts; the project's MPC at
100 Hz and, between its steps, computed torque about its plan with the project's RNEA plus each
hand's share of the plate's wrench (as ``experiments/src/welded.rs``), the motors clipped at the
URDF's effort limits; pushes are external forces (``xfrc_applied``).

``python/examples/balance_plate_mujoco.py`` runs the scenario and checks it; ``cdts.episodes``
runs it under other pushes (``plant="mujoco"``). MuJoCo is imported when a function needs it."""

import time

import numpy as np

import cdts
from . import mujoco_scene
from ._cdts import balance_bounds as _bounds

WEIGHTS = dict(lift=60.0, grasp=30.0, axis=30.0, distance=30.0, hold=30.0)


def balance_bounds():
    """The Rust episode's bounds and push duration: ``{name: value}``."""
    return dict(_bounds())


DT, PLANT_DT, DURATION, LIFT_END, LIFT = 0.01, 0.001, 7.0, 1.5, 0.2
KP, KD = 400.0, 40.0
PLATE_MASS, PLATE_HALF_WIDTH, PLATE_HALF_THICKNESS = 1.0, 0.1, 0.01
WELD_SOLREF = (0.002, 1.0)
BASES = [([0.0, 0.4, 0.0], [1.0, 0.0, 0.0, 0.0]), ([0.0, -0.4, 0.0], [1.0, 0.0, 0.0, 0.0])]
PUSH_DURATION = balance_bounds()["push_duration_s"]
#: The scenario's pushes (the Rust experiment's): external forces for 0.1 s.
PUSHES = [
    dict(time=2.0, duration=0.1, body="a2_panda_link4", force=[0.0, 30.0, 0.0]),
    dict(time=3.5, duration=0.1, body="a1_panda_link5", force=[10.0, -20.0, 10.0]),
    dict(time=5.0, duration=0.1, body="plate", force=[8.0, 0.0, -10.0]),
]
#: Bound on each weld's force (N): the plate's weight plus the largest push, twice.
WELD_FORCE_BOUND = 2.0 * (PLATE_MASS * 9.81 + max(np.linalg.norm(p["force"]) for p in PUSHES))
TCP = ["a1_panda_hand_tcp", "a2_panda_hand_tcp"]


def ready():
    """Both arms in the Panda's ready configuration (14 values)."""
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
    import mujoco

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
    import mujoco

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
    import mujoco

    rows = []
    for e in range(model.neq):
        index = np.nonzero((data.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY) & (data.efc_id == e))[0]
        rows.append(index)
    return rows


def simulate(algebra, q0, pushes=PUSHES, backend="native", frames=True):
    """The scenario's run on MuJoCo's plant under ``pushes`` (dicts of ``time``, ``body`` (MuJoCo's
    name), ``force`` and, default ``PUSH_DURATION``, ``duration``), the MPC in ``algebra`` on
    ``backend``: ``(series, violation, spec, frames)``: the series per control step, the welds'
    violation at the start, the plate's spec and, with ``frames``, the 3-D page's frames."""
    import mujoco

    pushes = [{"duration": PUSH_DURATION, **p} for p in pushes]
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

    arm = cdts.DualArm.panda(algebra=algebra, backend=backend, bases=BASES)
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
    pushed = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, p["body"]) for p in pushes]
    links = [[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{mujoco_scene.arm_prefix(i)}{b}") for b in VIEW_BODIES] for i in range(2)]
    page = []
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
            for p, body in zip(pushes, pushed):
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
        if frames and step % 2 == 1:  # every 20 ms: 350 frames, as the Rust pages keep at most 400
            page.append(view_frame(t + DT, data, links, plate_body, spec, model, pushes))
    # MuJoCo resets a simulation whose accelerations leave double precision: a failed run.
    series["bad_qacc"] = int(data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number)
    return series, violation, spec, page


#: The bodies drawn as an arm on the 3-D page: base, the seven joint frames, the TCP.
VIEW_BODIES = ["panda_link0"] + [f"panda_link{k}" for k in range(1, 8)] + ["panda_hand_tcp"]


def view_frame(t, data, links, plate_body, spec, model, pushes):
    """One frame of the 3-D page from MuJoCo's state: the arms' bodies, the plate's top face and
    the pushes acting now."""
    r4 = lambda p: [round(float(x), 4) for x in p]
    arms = [[r4(data.xpos[b]) for b in arm] for arm in links]
    pose = mujoco_scene.pose_matrix(data.xpos[plate_body], data.xquat[plate_body])
    hx, hy, hz = spec["half_size"]
    corners = [pose[:3, :3] @ np.array([sx * hx, sy * hy, hz]) + pose[:3, 3] for sx, sy in [(-1, -1), (1, -1), (1, 1), (-1, 1)]]
    shapes = [{"kind": "polygon", "points": [r4(c) for c in corners], "color": "#8c6d31", "filled": True, "label": "plate"}]
    import mujoco

    for p in pushes:
        if p["time"] <= t < p["time"] + p["duration"] + DT:
            at = data.xipos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, p["body"])]
            tail = at - 0.01 * np.array(p["force"])
            shapes.append({"kind": "arrow", "points": [r4(tail), r4(at)], "color": "#d62728", "label": "push (1 cm per N)"})
    q = [[round(float(x), 5) for x in data.qpos[7 * k:7 * k + 7]] for k in range(2)]
    return {"at": round(t, 4), "arms": arms, "shapes": shapes, "q": q}




def grasp(s):
    """The grasp: each hand's line toward the other (in its own frame), and their distance."""
    r1, p1, r2, p2 = s.T1[:3, :3], s.T1[:3, 3], s.T2[:3, :3], s.T2[:3, 3]
    d = p2 - p1
    u = d / np.linalg.norm(d)
    return r1.T @ u, r2.T @ -u, float(np.linalg.norm(d))
