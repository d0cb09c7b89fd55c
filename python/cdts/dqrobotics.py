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
"""

from ._cdts import Chain, DualArm
from .dq import DQ

__all__ = ["DQ_CooperativeDualTaskSpace", "DQ_SerialManipulator"]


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
