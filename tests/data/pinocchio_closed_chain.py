"""Writes pinocchio_closed_chain.json: Pinocchio's constraintDynamics on two Pandas holding a plate.

One Pinocchio model holds both arms (example-robot-data's panda.urdf, reduced to the chain to
panda_hand_tcp, fingers locked at 0) on their bases and the plate on a free-flyer joint; two
6-D rigid constraints (CONTACT_6D, LOCAL) weld each panda_hand_tcp to the plate at its grasp.
Baumgarte gains are zero. States satisfy the closure: the plate's pose is the one hand 1 holds,
hand 2's grasp is where it is; velocities lie in the null space of the constraint Jacobian
(arm 1 and the plate free, arm 2 following by the pseudo-inverse plus a null-space motion).
The plate's acceleration is written in the world (centre-of-mass acceleration and angular
acceleration), converted from Pinocchio's LOCAL free-flyer acceleration.

    python tests/data/pinocchio_closed_chain.py > tests/data/pinocchio_closed_chain.json
"""

import json

import numpy as np
import pinocchio as pin

from peer_models import panda_chain



def pose(se3):
    q = pin.Quaternion(se3.rotation)
    return {"translation": list(se3.translation), "quaternion": [q.w, q.x, q.y, q.z]}


MASS, SIZE = 1.0, np.array([0.8, 0.2, 0.02])
BASES = [
    pin.SE3(np.eye(3), np.array([0.0, 0.4, 0.0])),
    pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, 0.3), np.array([0.05, -0.4, 0.02])),
]


def build():
    arm = panda_chain()
    model = pin.Model()
    tcp_frames = []
    for k, base in enumerate(BASES):
        prefixed = arm.copy()
        for f in prefixed.frames:
            f.name = f"a{k + 1}_{f.name}"
        for i in range(1, prefixed.njoints):
            prefixed.names[i] = f"a{k + 1}_{prefixed.names[i]}"
        model = pin.appendModel(model, prefixed, 0, base)
        tcp_frames.append(model.getFrameId(f"a{k + 1}_panda_hand_tcp"))
    inertia = MASS / 12.0 * np.diag([SIZE[1] ** 2 + SIZE[2] ** 2, SIZE[0] ** 2 + SIZE[2] ** 2, SIZE[0] ** 2 + SIZE[1] ** 2])
    plate = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "plate")
    model.appendBodyToJoint(plate, pin.Inertia(MASS, np.zeros(3), inertia), pin.SE3.Identity())
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    return model, tcp_frames, plate


def main():
    model, tcp, plate = build()
    data = model.createData()
    rng = np.random.default_rng(20261223)
    samples = []
    while len(samples) < 12:
        q_arms = np.concatenate([rng.uniform(model.lowerPositionLimit[:7], model.upperPositionLimit[:7]) for _ in range(2)])
        qp = np.concatenate([q_arms, [0, 0, 0, 0, 0, 0, 1]])
        pin.framesForwardKinematics(model, data, qp)
        hand1, hand2 = data.oMf[tcp[0]], data.oMf[tcp[1]]
        grasp1 = pin.SE3(pin.utils.rpyToMatrix(*rng.uniform(-0.3, 0.3, 3)), np.array([-0.3, 0.0, 0.01]) + rng.uniform(-0.02, 0.02, 3))
        plate_pose = hand1 * grasp1.inverse()
        grasp2 = plate_pose.inverse() * hand2
        qp[14:21] = pin.SE3ToXYZQUAT(plate_pose)
        # Velocities: arm 1 free, the plate from hand 1, arm 2 from the plate.
        v1 = rng.uniform(-1, 1, 7)
        pin.computeJointJacobians(model, data, qp)
        J1 = pin.getFrameJacobian(model, data, tcp[0], pin.LOCAL_WORLD_ALIGNED)[:, :7]
        J2 = pin.getFrameJacobian(model, data, tcp[1], pin.LOCAL_WORLD_ALIGNED)[:, 7:14]
        twist1 = J1 @ v1  # [v; ω] of hand 1 at its point, world axes
        omega = twist1[3:]
        centre = plate_pose.translation
        v_c = twist1[:3] + np.cross(omega, centre - hand1.translation)
        v_hand2 = v_c + np.cross(omega, hand2.translation - centre)
        J2p = np.linalg.pinv(J2)
        null = (np.eye(7) - J2p @ J2) @ rng.uniform(-1, 1, 7)
        v2 = J2p @ np.concatenate([v_hand2, omega]) + null
        R = plate_pose.rotation
        v = np.concatenate([v1, v2, R.T @ v_c, R.T @ omega])
        tau = np.concatenate([rng.uniform(-20, 20, 14), np.zeros(6)])
        constraints = pin.StdVec_RigidConstraintModel()
        for k, grasp in enumerate([grasp1, grasp2]):
            f = model.frames[tcp[k]]
            constraints.append(pin.RigidConstraintModel(pin.ContactType.CONTACT_6D, model, f.parentJoint, f.placement, plate, grasp, pin.LOCAL))
        datas = pin.StdVec_RigidConstraintData()
        for c in constraints:
            datas.append(c.createData())
        pin.initConstraintDynamics(model, data, constraints, datas)
        settings = pin.ProximalSettings(1e-14, 0.0, 1)
        a = pin.constraintDynamics(model, data, qp, v, tau, constraints, datas, settings)
        vb, wb = v[14:17], v[17:20]
        a_c = R @ (a[14:17] + np.cross(wb, vb))
        alpha = R @ a[17:20]
        samples.append({
            "q": list(q_arms), "v": list(v[:14]), "tau": list(tau[:14]),
            "plate": {**pose(plate_pose), "velocity": list(v_c), "angular_velocity": list(omega)},
            "grasps": [pose(grasp1), pose(grasp2)],
            "ddq": list(a[:14]), "plate_acceleration": list(a_c), "plate_angular_acceleration": list(alpha),
        })
    out = {
        "origin": "Pinocchio 4.1.0 constraintDynamics, example-robot-data 6.0.0 Panda (tests/data/pinocchio_closed_chain.py)",
        "bases": [pose(b) for b in BASES], "ee_frame": "panda_hand_tcp",
        "plate": {"mass": MASS, "size": list(SIZE)}, "gravity": [0, 0, -9.81], "samples": samples,
    }
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
