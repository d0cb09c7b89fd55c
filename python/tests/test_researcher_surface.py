"""The friction points a researcher met in the package, each gone (issue "Python for
researchers"): the module list, signatures, reprs, messages, the dtype rule on the new objects,
and where example-robot-data's URDFs are."""

import os
import site
import subprocess
import sys

import numpy as np
import pytest

import cdts
from cdts import cga, dq, pga

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def test_the_readme_modules_come_with_import_cdts():
    code = "import cdts; print(cdts.mujoco_scene.__name__, cdts.dq.DQ, cdts.cga.Motor, cdts.pga.Motor, cdts.CooperativeArms)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.startswith("cdts.mujoco_scene ")


def test_every_class_has_a_useful_repr():
    arm = cdts.DualArm.panda()
    objects = [
        arm, cdts.Chain.panda(), cdts.Dynamics.panda(), cdts.Mpc(arm, stage=[(cdts.Task.distance(0.3), 1.0)], horizon=3, dt=0.01),
        cdts.Task.distance(0.3), dq.DQ(1), cga.Motor(), cga.Multivector(), cga.Point([1, 2, 3]), pga.Motor(), pga.Point([1, 2, 3]),
        cdts.CooperativeArms([cdts.Chain.panda(), cdts.Chain.panda(base=(np.ones(3), np.eye(4)[0]))]),
    ]
    for o in objects:
        text = repr(o)
        assert " object at 0x" not in text and ("(" in text or text[0].isdigit()), text
    assert "dof=7" in repr(cdts.Dynamics.panda()) and "horizon=3" in repr(objects[3])


def test_reach_pose_says_what_it_takes():
    with pytest.raises(ValueError, match="4 x 4 matrix, a pinocchio.SE3 or"):
        cdts.Task.reach_pose("Ma", np.eye(3))
    t, q = np.array([0.4, 0, 0.5]), np.array([0, 1.0, 0, 0])
    a = cdts.Task.reach_pose("Ma", (t, q))
    b = cdts.Task.reach_pose("Ma", (t, np.roll(q, -1)), quaternion_order="xyzw")
    arm, x = cdts.DualArm.panda(), np.linspace(-0.5, 0.5, 14)
    assert np.array_equal(cdts.residual(arm, [a], x)[0], cdts.residual(arm, [b], x)[0])


@pytest.mark.parametrize(
    "make",
    [lambda a: dq.DQ(a), lambda a: cga.Motor(a), lambda a: pga.Motor(a), lambda a: cga.Multivector(np.resize(a, 32))],
)
def test_the_dtype_rule_holds_on_the_algebra_objects(make):
    identity = np.eye(8)[0]
    for ok in (identity.astype(np.int64), identity.astype(np.float32), identity.astype(np.uint8), list(identity)):
        make(ok)
    for bad in (identity.astype(bool), identity.astype(complex), np.array(["1"] * 8)):
        with pytest.raises(TypeError):
            make(bad)


def test_the_readme_says_where_example_robot_data_puts_its_urdfs():
    with open(os.path.join(ROOT, "README.md")) as f:
        readme = f.read()
    where = "/cmeel.prefix/share/example-robot-data/robots"
    assert where in readme and "ur_description/urdf/ur5_robot.urdf" in readme
    found = [p for p in site.getsitepackages() if os.path.isfile(p + where + "/ur_description/urdf/ur5_robot.urdf")]
    if not found:
        pytest.skip("example-robot-data is not installed")


def test_numpy_does_not_make_arrays_of_algebra_objects():
    for x in (dq.DQ(1), cga.Motor(), pga.Motor(), cga.Multivector()):
        with pytest.raises(TypeError):
            np.ones(3) * x
        with pytest.raises(TypeError):
            x * np.ones(3)


def test_the_type_stubs_name_what_the_package_has():
    import ast

    stub = ast.parse(open(os.path.join(os.path.dirname(cdts.__file__), "__init__.pyi")).read())
    stubbed = set()
    for node in stub.body:
        if isinstance(node, ast.ClassDef):
            stubbed.add(node.name)
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and item.name != "__init__":
                    assert hasattr(getattr(cdts, node.name), item.name), f"{node.name}.{item.name}"
        elif isinstance(node, (ast.FunctionDef, ast.AnnAssign)):
            stubbed.add(node.name if isinstance(node, ast.FunctionDef) else node.target.id)
        elif isinstance(node, ast.ImportFrom):
            stubbed.update(a.asname or a.name for a in node.names)
    missing = [name for name in cdts.__all__ if name not in stubbed]
    assert not missing, missing
    # The new parameters are in the stubs too.
    text = open(os.path.join(os.path.dirname(cdts.__file__), "__init__.pyi")).read()
    for needle in ("quaternion_order", "root: Optional[str]", "frame: Optional[str]", "joint_names", "Jr_twist"):
        assert needle in text, needle
