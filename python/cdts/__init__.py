"""The cooperative dual-task space (CDTS) of two arms in dual quaternions (DQ), conformal
geometric algebra (CGA) and projective geometric algebra (PGA), computed in Rust.

Every array is float64 numpy; bad input raises ``ValueError`` with the message of the ``cdts``
command line. Names follow ``cdts eval`` and the Rust API (``M1 M2 Mr Ma``, ``J1 J2 Jr Ja``,
``T1 T2 Tr Ta``); :mod:`cdts.dqrobotics` offers DQ Robotics' names.

>>> import cdts, numpy as np
>>> arm = cdts.DualArm.panda(algebra="cga")
>>> s = arm.evaluate(np.zeros(arm.dof))
>>> s.Mr.shape, s.Jr.shape, s.pointpair.shape
((8,), (8, 14), (10,))
"""

from . import cga, dq, episodes, pga
from .cooperative import CooperativeArms
from ._cdts import PANDA_URDF, Chain, ClosedChain, DualArm, Dynamics, Mpc, QPController, Result, Task, __version__, panda_view_robot, residual, schema, solve, solve_qp, urdf_tree, view_page

__all__ = ["cga", "dq", "episodes", "pga", "mujoco_scene", "CooperativeArms", "PANDA_URDF", "Chain", "ClosedChain", "DualArm", "Dynamics", "Mpc", "QPController", "Result", "Task", "__version__", "panda_view_robot", "residual", "schema", "solve", "solve_qp", "urdf_tree", "view_page"]

from . import mujoco_scene  # noqa: E402 (it reads PANDA_URDF and urdf_tree above)
