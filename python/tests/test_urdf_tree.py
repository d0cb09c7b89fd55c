"""The project's one URDF reader from Python: cdts.urdf_tree is what the Rust model reads, and
the MuJoCo scenes are built from it."""

import numpy as np
import pytest

import cdts
from cdts import mujoco_scene


def test_the_panda_tree_is_the_rust_reader_s():
    tree = cdts.urdf_tree(cdts.PANDA_URDF)
    kinds = [j["type"] for j in tree["joints"]]
    assert kinds.count("revolute") == 7 and kinds.count("prismatic") == 2
    for joint in tree["joints"]:
        assert np.isclose(np.linalg.norm(joint["quaternion"]), 1.0, atol=1e-15)
    # The chain the kinematics reads: seven revolute joints of the tree, with the tree's limits.
    chain = cdts.Chain.panda()
    assert chain.dof == 7
    link1 = next(j for j in tree["joints"] if j["name"] == "panda_joint1")
    assert link1["limit"]["lower"] == pytest.approx(-2.8973) and link1["axis"] == [0.0, 0.0, 1.0]
    # The MuJoCo scene has the tree's hinge joints, one per revolute joint.
    assert mujoco_scene.scene([([0, 0, 0], [1, 0, 0, 0])]).count("<joint ") == 7


@pytest.mark.parametrize("text", ["", "<robot>", "<notrobot/>", "<robot name='r'><joint name='j'/></robot>", "x" * 100])
def test_bad_urdf_text_is_a_value_error(text):
    with pytest.raises(ValueError):
        cdts.urdf_tree(text)
