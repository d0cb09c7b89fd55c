"""Projective geometric algebra G(3,0,1), computed in Rust by the project's own products.

``Motor`` (compose, reverse, exp and log in both conventions with their Jacobians, poses,
``to_dq``/``to_cga``) and the primitives ``Point`` (a trivector), ``Line`` (a bivector) and
``Plane`` (a vector), each moved by ``motor.apply(X) = M X M̃``.

>>> from cdts.pga import Motor, Point
>>> m = Motor.exp([0, 0, 0, 0.05, 0.1, 0.15])        # a translation by (0.1, 0.2, 0.3)
>>> m.apply(Point([1.0, 0, 0])).position().round(12).tolist()
[1.1, 0.2, 0.3]
"""

from ._cdts import pga_Line as Line
from ._cdts import pga_Motor as Motor
from ._cdts import pga_Plane as Plane
from ._cdts import pga_Point as Point

__all__ = ["Line", "Motor", "Plane", "Point"]
