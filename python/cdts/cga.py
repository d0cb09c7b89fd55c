"""Conformal geometric algebra G(4,1), computed in Rust by the project's own products.

``Multivector`` (``*`` geometric, ``^`` outer, ``|`` inner = left contraction, ``reverse``,
``dual``, ``grade``), ``Motor`` (compose, reverse, exp and log in both conventions with their
Jacobians, poses, ``to_dq``/``to_pga``), and the primitives in outer-product form ``Point``,
``PointPair``, ``Line``, ``Circle``, ``Plane``, ``Sphere``, each moved by ``motor.apply(X) = M X M̃``.
Coefficients are in pygafro's order (ascending blade bitmask over ``e0 e1 e2 e3 ei``).

>>> import numpy as np
>>> from cdts.cga import Motor, Point, PointPair
>>> m = Motor.from_pose((np.array([0.1, 0.2, 0.3]), np.array([1.0, 0, 0, 0])))
>>> m.apply(Point([1.0, 0, 0])).position().round(12).tolist()
[1.1, 0.2, 0.3]
>>> (PointPair([0, 0, 0], [1, 0, 0]).points() + 0.0).tolist()
[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
"""

from ._cdts import cga_Circle as Circle
from ._cdts import cga_Line as Line
from ._cdts import cga_Motor as Motor
from ._cdts import cga_Multivector as Multivector
from ._cdts import cga_Plane as Plane
from ._cdts import cga_Point as Point
from ._cdts import cga_PointPair as PointPair
from ._cdts import cga_Sphere as Sphere

__all__ = ["Circle", "Line", "Motor", "Multivector", "Plane", "Point", "PointPair", "Sphere"]
