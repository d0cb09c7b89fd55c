"""DQ Robotics' names for kinematics and the cooperative dual-task space.

For users coming from ``dqrobotics.robot_modeling``: ``DQ_SerialManipulator``-style kinematics of
one :class:`cdts.Chain` and ``DQ_CooperativeDualTaskSpace`` on the stacked configuration
``theta = [q1; q2]``, over a ``"dq"`` arm. Poses come back as :class:`cdts.dq.DQ` (as DQ Robotics
returns them), Jacobians as numpy arrays in DQ Robotics' ``vec8`` order ``[1, i, j, k, E, Ei, Ej,
Ek]`` (the ``"dq"`` algebra's own order).

One difference, on purpose: DQ Robotics' ``absolute_pose_jacobian`` is not the derivative of its
``absolute_pose`` (it takes the derivative of ``sqrt(xr)`` as ``0.5 * haminus4(...) @ Jr``); this
one is the exact derivative, which central differences confirm (``python/tests``).

>>> import cdts, numpy as np
>>> from cdts.dqrobotics import DQ_CooperativeDualTaskSpace, DQ_SerialManipulator
>>> space = DQ_CooperativeDualTaskSpace(cdts.DualArm.panda(algebra="dq", ee_frame="panda_link8"))
>>> space.relative_pose_jacobian(np.zeros(14)).shape
(8, 14)
>>> robot = DQ_SerialManipulator(cdts.Chain.panda(algebra="dq", ee_frame="panda_link8"))
>>> robot.get_dim_configuration_space(), type(robot.fkm(np.zeros(7))).__name__
(7, 'DQ')

``DQ_ClassicQPController`` is DQ Robotics' controller of the same name (``dqrobotics.robot_control``)
for the pose, translation, rotation and distance objectives: ``u = argmin ½ |J u + η (x - xd)|² +
½ λ |u|²`` (``x`` the objective's task variable, ``J`` its Jacobian) subject to the
inequalities and equalities set on it, solved by Clarabel (``cdts.solve_qp``) where DQ Robotics
asks its ``DQ_QuadprogSolver``. The two-arm controller with link VFIs is :class:`cdts.QPController`.

>>> from cdts.dqrobotics import ControlObjective, DQ_ClassicQPController
>>> controller = DQ_ClassicQPController(robot)
>>> controller.set_control_objective(ControlObjective.Pose)
>>> controller.set_gain(1.0); controller.set_damping(0.01)
>>> u = controller.compute_setpoint_control_signal(np.zeros(7), robot.fkm(np.full(7, 0.1)).vec8())
>>> u.shape
(7,)
"""

import numpy as np

from ._cdts import Chain, DualArm, solve_qp
from .dq import DQ

__all__ = ["ControlObjective", "DQ_ClassicQPController", "DQ_CooperativeDualTaskSpace", "DQ_SerialManipulator"]


def _require_dq(obj, what):
    if obj.algebra != "dq":
        raise ValueError(f'{what} speaks DQ Robotics\' vec8: build it with algebra="dq" (got "{obj.algebra}")')


class DQ_SerialManipulator:
    """One arm's ``fkm``, ``pose_jacobian`` and ``pose_jacobian_derivative`` in DQ Robotics'
    names, from a :class:`cdts.Chain` in the ``"dq"`` algebra (its base is the reference frame)."""

    def __init__(self, chain: Chain):
        _require_dq(chain, "DQ_SerialManipulator")
        self._chain = chain

    def get_dim_configuration_space(self):
        """The number of joints."""
        return self._chain.dof

    def fkm(self, q):
        """The end-effector pose (a :class:`cdts.dq.DQ`)."""
        return DQ(self._chain.fk(q))

    def pose_jacobian(self, q):
        """``∂ vec8(fkm) / ∂ q`` (8, n)."""
        return self._chain.jacobian(q)

    def pose_jacobian_derivative(self, q, q_dot):
        """The time derivative of ``pose_jacobian`` along ``q_dot`` (8, n)."""
        return self._chain.jacobian_derivative(q, q_dot)

    def __repr__(self):
        return f"cdts.dqrobotics.DQ_SerialManipulator({self._chain!r})"


class DQ_CooperativeDualTaskSpace:
    """The relative pose ``x2* x1`` and the absolute pose ``x2 (x2* x1)^½`` of two arms, with
    their 8 x 2n Jacobians, in DQ Robotics' names. Built from a :class:`cdts.DualArm` in the
    ``"dq"`` algebra (its coefficients are DQ Robotics' ``vec8``)."""

    def __init__(self, arm: DualArm):
        _require_dq(arm, "DQ_CooperativeDualTaskSpace")
        self._arm = arm

    def relative_pose(self, theta):
        """``x2* x1`` (a :class:`cdts.dq.DQ`)."""
        return DQ(self._arm.evaluate(theta).Mr)

    def absolute_pose(self, theta):
        """``x2 (x2* x1)^½`` (a :class:`cdts.dq.DQ`)."""
        return DQ(self._arm.evaluate(theta).Ma)

    def relative_pose_jacobian(self, theta):
        """``∂ vec8(x2* x1) / ∂ theta`` (8, 2n)."""
        return self._arm.evaluate(theta).Jr

    def absolute_pose_jacobian(self, theta):
        """``∂ vec8(absolute pose) / ∂ theta`` (8, 2n), exact (see the module documentation)."""
        return self._arm.evaluate(theta).Ja

    def __repr__(self):
        return f"cdts.dqrobotics.DQ_CooperativeDualTaskSpace({self._arm!r})"


class ControlObjective:
    """DQ Robotics' control objectives this facade controls: the pose (``vec8``), the translation
    and the rotation (``vec4``), and the squared distance of the end effector from the
    reference frame's origin."""

    Pose = "Pose"
    Translation = "Translation"
    Rotation = "Rotation"
    Distance = "Distance"


_OBJECTIVES = ("Pose", "Translation", "Rotation", "Distance")
_C4 = np.diag([1.0, -1.0, -1.0, -1.0])


def _task(objective, x, J):
    """DQ Robotics' task variable and its Jacobian for ``objective`` at the pose ``x`` (a DQ) with
    pose Jacobian ``J`` (``DQ_Kinematics``' translation, rotation and distance Jacobians)."""
    if objective == "Pose":
        return x.vec8(), J
    if objective == "Rotation":
        return x.P().vec4(), J[:4]
    t = x.translation()
    Jt = 2.0 * x.P().conj().haminus4() @ J[4:] + 2.0 * x.D().hamiplus4() @ _C4 @ J[:4]
    if objective == "Translation":
        return t.vec4(), Jt
    return np.array([t.vec4() @ t.vec4()]), 2.0 * t.vec4()[None, :] @ Jt


class DQ_ClassicQPController:
    """DQ Robotics' ``DQ_ClassicQPController`` for four of its objectives (see the module
    documentation): its names, gain ``η`` and damping ``λ``; ``solver`` is accepted for the same
    signature and ignored (Clarabel solves)."""

    def __init__(self, robot: DQ_SerialManipulator, solver=None):
        self._robot = robot
        self._gain, self._damping = 0.0, 0.0
        self._objective = None
        self._inequality = (None, None)
        self._equality = (None, None)
        self._last_error = None
        self.last_status = None

    def set_control_objective(self, objective):
        name = getattr(objective, "name", objective)
        if name not in _OBJECTIVES:
            raise ValueError(f"this DQ_ClassicQPController controls the objectives {', '.join(_OBJECTIVES)}, not {objective!r}")
        self._objective = name

    def get_control_objective(self):
        return self._objective

    def set_gain(self, gain):
        self._gain = float(gain)

    def get_gain(self):
        return self._gain

    def set_damping(self, damping):
        self._damping = float(damping)

    def get_damping(self):
        return self._damping

    def set_inequality_constraint(self, A, b):
        """``A u ≤ b``."""
        self._inequality = (np.asarray(A, float), np.asarray(b, float).ravel())

    def set_equality_constraint(self, Aeq, beq):
        """``Aeq u = beq``."""
        self._equality = (np.asarray(Aeq, float), np.asarray(beq, float).ravel())

    def get_last_error_signal(self):
        return self._last_error

    def compute_objective_function_symmetric_matrix(self, J, task_error):
        """``Jᵀ J + λ I``."""
        J = np.asarray(J, float)
        return J.T @ J + self._damping * np.eye(J.shape[1])

    def compute_objective_function_linear_component(self, J, task_error):
        """``η Jᵀ e``."""
        return self._gain * np.asarray(J, float).T @ np.asarray(task_error, float).ravel()

    def compute_setpoint_control_signal(self, q, task_reference):
        """The joint velocities toward ``task_reference`` (the objective's task variable: a
        ``vec8`` pose, a ``vec4`` translation or rotation, a squared distance), or a
        ``ValueError`` naming the QP's status when it has no solution."""
        if self._objective is None:
            raise ValueError("set_control_objective first")
        q = np.asarray(q, float).ravel()
        x, J = _task(self._objective, self._robot.fkm(q), self._robot.pose_jacobian(q))
        reference = np.asarray(task_reference, float).ravel()
        if reference.shape != x.shape:
            raise ValueError(f"task_reference: {self._objective} takes {x.size} numbers, found {reference.size}")
        error = x - reference
        self._last_error = error
        H = self.compute_objective_function_symmetric_matrix(J, error)
        f = self.compute_objective_function_linear_component(J, error)
        u, status = solve_qp(H, f, *self._inequality, *self._equality)
        self.last_status = status
        if status not in ("solved", "almost-solved"):
            raise ValueError(f"the QP has no solution: {status}")
        return u
