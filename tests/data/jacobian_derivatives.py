"""Writes jacobian_derivatives.json: time derivatives of the Panda's Jacobians by two peers.

- Pinocchio 4.1.0 (PyPI `pin`), example-robot-data 6.0.0's panda.urdf reduced to the chain to
  panda_hand_tcp (fingers locked at 0): `getFrameJacobianTimeVariation` of panda_hand_tcp in
  WORLD, LOCAL_WORLD_ALIGNED and LOCAL, at 8 random states (numpy seed 20261223, q within the
  joint limits, v uniform in [-1.5, 1.5]) and at q = 0 (the stretched, singular Panda).
- DQ Robotics 26.4.0a7 (PyPI `dqrobotics`): `FrankaEmikaPandaRobot.kinematics()` with its
  reference frame at the identity (its flange is then the URDF's panda_link8):
  `pose_jacobian_derivative` (8 x 7, vec8 order) at 8 random states (q, q̇ uniform in [-1.5, 1.5]
  and [-1, 1]) and at q = 0, with `fkm` (a dual quaternion is defined up to sign).

Matrices are row-major lists of rows.

    python tests/data/jacobian_derivatives.py > tests/data/jacobian_derivatives.json
"""

import json

import numpy as np
import pinocchio as pin
from dqrobotics import DQ, vec8
from dqrobotics.robots import FrankaEmikaPandaRobot

from peer_models import panda_chain



def rows(m):
    return [list(map(float, r)) for r in np.asarray(m)]


def pinocchio_samples(rng):
    model = panda_chain()
    data = model.createData()
    fid = model.getFrameId("panda_hand_tcp")
    states = [rng.uniform(model.lowerPositionLimit, model.upperPositionLimit) for _ in range(8)] + [np.zeros(7)]
    out = []
    for q in states:
        v = rng.uniform(-1.5, 1.5, 7)
        pin.computeJointJacobiansTimeVariation(model, data, q, v)
        pin.updateFramePlacements(model, data)
        frames = {}
        for name, ref in [("world", pin.WORLD), ("local_world_aligned", pin.LOCAL_WORLD_ALIGNED), ("local", pin.LOCAL)]:
            frames[name] = rows(pin.getFrameJacobianTimeVariation(model, data, fid, ref))
        out.append({"q": list(map(float, q)), "v": list(map(float, v)), "jacobian_dot": frames})
    return out


def dqrobotics_samples(rng):
    robot = FrankaEmikaPandaRobot.kinematics()
    robot.set_reference_frame(DQ([1, 0, 0, 0, 0, 0, 0, 0]))
    states = [rng.uniform(-1.5, 1.5, 7) for _ in range(8)] + [np.zeros(7)]
    out = []
    for q in states:
        dq = rng.uniform(-1.0, 1.0, 7)
        out.append(
            {
                "q": list(map(float, q)),
                "dq": list(map(float, dq)),
                "fkm": list(map(float, vec8(robot.fkm(q)))),
                "pose_jacobian_derivative": rows(robot.pose_jacobian_derivative(q, dq)),
            }
        )
    return out


def main():
    rng = np.random.default_rng(20261223)
    doc = {
        "origin": "tests/data/jacobian_derivatives.py: Pinocchio 4.1.0 + example-robot-data 6.0.0; DQ Robotics 26.4.0a7",
        "pinocchio": {"frame": "panda_hand_tcp", "samples": pinocchio_samples(rng)},
        "dqrobotics": {"frame": "panda_link8", "samples": dqrobotics_samples(rng)},
    }
    print(json.dumps(doc, indent=1))


if __name__ == "__main__":
    main()
