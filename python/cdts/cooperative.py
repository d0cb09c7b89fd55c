"""N arms in one cooperative task space (``cdts.CooperativeArms``).

Each arm is a :class:`cdts.Chain` (its own URDF, end effector and base); ``evaluate(q)`` answers
what ``cdts eval`` answers for an ``"arms"`` request: for three or more arms every arm's motor,
Jacobian and pose, the mean motor with its Jacobian, and in CGA the cooperative primitive and the
similarity; for two arms the cooperative dual-task space (``Mr``, ``Ma``, ...). Numbers come back as
float64 numpy arrays, names as in ``cdts eval``'s response.

>>> import cdts, numpy as np
>>> chains = [cdts.Chain.panda(base=(np.array([np.cos(a), np.sin(a), 0.0]), np.array([1.0, 0, 0, 0])))
...           for a in (0.0, 2.1, 4.2)]
>>> r = cdts.CooperativeArms(chains).evaluate(np.zeros(21))
>>> r["mean"]["M"].shape, r["mean"]["J"].shape, len(r["arms"])
((8,), (8, 21), 3)
"""

import numpy as np

from ._cdts import cooperative_evaluate


class CooperativeArms:
    """N arms (1 to 16 :class:`cdts.Chain` objects of one algebra and backend) in one
    cooperative task space, ``q`` their joints stacked in order."""

    def __init__(self, chains, log="decoupled"):
        self.chains = list(chains)
        self.log = log
        # Checks the arms once, at an in-range configuration.
        self.evaluate(np.zeros(self.dof))

    @property
    def dof(self):
        """Joints of all arms (the length of ``q``)."""
        return sum(c.dof for c in self.chains)

    @property
    def joint_names(self):
        """Every arm's joint names, in the order of ``q``."""
        return [n for c in self.chains for n in c.joint_names]

    def evaluate(self, q):
        """``cdts eval``'s result at ``q`` as a dict of numpy arrays (see the module's doc)."""
        return cooperative_evaluate(self.chains, q, self.log)

    def __repr__(self):
        return f"cdts.CooperativeArms(arms={len(self.chains)}, dof={self.dof}, log={self.log!r})"
