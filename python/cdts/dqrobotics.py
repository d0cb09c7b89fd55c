"""DQ Robotics' names for the cooperative dual-task space.

For users coming from ``dqrobotics.robot_modeling.DQ_CooperativeDualTaskSpace``: the same four
methods on the stacked configuration ``theta = [q1; q2]``, returning DQ Robotics' ``vec8``
coefficient order ``[1, i, j, k, E, Ei, Ej, Ek]`` (the ``"dq"`` algebra's own order) as numpy
arrays instead of ``DQ`` objects.

One difference, on purpose: DQ Robotics' ``absolute_pose_jacobian`` is not the derivative of its
``absolute_pose`` (it takes the derivative of ``sqrt(xr)`` as ``0.5 * haminus4(...) @ Jr``); this
one is the exact derivative, which central differences confirm (``python/tests``).

>>> import cdts, numpy as np
>>> from cdts.dqrobotics import DQ_CooperativeDualTaskSpace
>>> space = DQ_CooperativeDualTaskSpace(cdts.DualArm.panda(algebra="dq", ee_frame="panda_link8"))
>>> space.relative_pose_jacobian(np.zeros(14)).shape
(8, 14)
"""

from ._cdts import DualArm

__all__ = ["DQ_CooperativeDualTaskSpace"]


class DQ_CooperativeDualTaskSpace:
    """The relative pose ``x2* x1`` and the absolute pose ``x2 (x2* x1)^½`` of two arms, with
    their 8 x 2n Jacobians, in DQ Robotics' names. Built from a :class:`cdts.DualArm` in the
    ``"dq"`` algebra (its coefficients are DQ Robotics' ``vec8``)."""

    def __init__(self, arm: DualArm):
        if arm.algebra != "dq":
            raise ValueError(
                f'DQ_CooperativeDualTaskSpace speaks DQ Robotics\' vec8: build the arm with algebra="dq" (got "{arm.algebra}")'
            )
        self._arm = arm

    def relative_pose(self, theta):
        """``x2* x1`` (8,)."""
        return self._arm.evaluate(theta).Mr

    def absolute_pose(self, theta):
        """``x2 (x2* x1)^½`` (8,)."""
        return self._arm.evaluate(theta).Ma

    def relative_pose_jacobian(self, theta):
        """``∂ vec8(x2* x1) / ∂ theta`` (8, 2n)."""
        return self._arm.evaluate(theta).Jr

    def absolute_pose_jacobian(self, theta):
        """``∂ vec8(absolute pose) / ∂ theta`` (8, 2n), exact (see the module documentation)."""
        return self._arm.evaluate(theta).Ja
