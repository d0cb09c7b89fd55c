"""What the reference scripts beside this file share: example-robot-data's Panda in Pinocchio."""

import os
import site

import pinocchio as pin


def robots_dir():
    """example-robot-data's robots directory (its wheel installs it under cmeel.prefix)."""
    for base in site.getsitepackages():
        path = os.path.join(base, "cmeel.prefix", "share", "example-robot-data", "robots")
        if os.path.isdir(path):
            return path
    raise SystemExit("example-robot-data is not installed")


def panda_chain():
    """panda.urdf reduced to the chain to panda_hand_tcp, the fingers locked at 0."""
    model = pin.buildModelFromUrdf(os.path.join(robots_dir(), "panda_description/urdf/panda.urdf"))
    fid = model.getFrameId("panda_hand_tcp")
    on_path, j = set(), model.frames[fid].parentJoint
    while j > 0:
        on_path.add(j)
        j = model.parents[j]
    locked = [j for j in range(1, model.njoints) if j not in on_path]
    return pin.buildReducedModel(model, locked, pin.neutral(model))
