"""Dual quaternions with DQ Robotics' names: ``DQ`` and its free functions.

A drop-in for the algebra part of ``from dqrobotics import *`` (``DQ``, ``i_``, ``j_``, ``k_``,
``E_``, ``DQ_threshold`` and the functions below), over the project's own dual quaternion in
Rust. The semantics are DQ Robotics': ``log`` and ``exp`` are its decoupled ones (``log x = ½θ n
+ ε ½ t``, the angle not wrapped), ``==`` compares every coefficient at ``DQ_threshold``, and the
operations DQ Robotics defines on unit or pure dual quaternions raise ``ValueError`` with its
message elsewhere. Where DQ Robotics would return a NaN or an infinity (the inverse of ``ε i``,
an overflow) or a value that is not the answer (``log(-1) = 0``: a full turn's log is not
unique), these raise ``ValueError`` too.

>>> import math
>>> from cdts.dq import DQ, E_, k_, exp, log, normalize, translation, vec3
>>> x = exp(0.5 * (math.pi / 2) * k_) * (1 + 0.5 * E_ * DQ([1, 2, 3]))
>>> vec3(translation(x)).round(6).tolist()
[-2.0, 1.0, 3.0]
>>> log(x) == log(normalize(x))
True
"""

from ._cdts import DQ, DQ_threshold
from ._cdts import dq_cross as cross
from ._cdts import dq_dot as dot
from ._cdts import dq_is_pure as is_pure
from ._cdts import dq_is_quaternion as is_quaternion
from ._cdts import dq_is_unit as is_unit

#: The imaginary units and the dual unit.
i_ = DQ([0, 1, 0, 0])
j_ = DQ([0, 0, 1, 0])
k_ = DQ([0, 0, 0, 1])
E_ = DQ([0, 0, 0, 0, 1, 0, 0, 0])

__all__ = [
    "DQ", "DQ_threshold", "E_", "i_", "j_", "k_",
    "Ad", "Adsharp", "D", "Im", "P", "Q4", "Q8", "Re", "conj", "cross", "dot", "exp", "haminus4", "haminus8",
    "hamiplus4", "hamiplus8", "inv", "is_line", "is_plane", "is_pure", "is_pure_quaternion", "is_quaternion",
    "is_real", "is_real_number", "is_unit", "log", "norm", "normalize", "pow", "rotation", "rotation_angle",
    "rotation_axis", "sharp", "to_se3", "tplus", "translation", "vec3", "vec4", "vec6", "vec8",
]


def _dq(x):
    return x if isinstance(x, DQ) else DQ(x)


def P(x): return _dq(x).P()
def D(x): return _dq(x).D()
def Re(x): return _dq(x).Re()
def Im(x): return _dq(x).Im()
def conj(x): return _dq(x).conj()
def sharp(x): return _dq(x).sharp()
def norm(x): return _dq(x).norm()
def inv(x): return _dq(x).inv()
def normalize(x): return _dq(x).normalize()
def translation(x): return _dq(x).translation()
def rotation(x): return _dq(x).rotation()
def rotation_axis(x): return _dq(x).rotation_axis()
def rotation_angle(x): return _dq(x).rotation_angle()
def log(x): return _dq(x).log()
def exp(x): return _dq(x).exp()
def pow(x, a): return _dq(x).pow(a)
def tplus(x): return _dq(x).tplus()
def Ad(x, y): return _dq(x).Ad(y)
def Adsharp(x, y): return _dq(x).Adsharp(y)
def vec3(x): return _dq(x).vec3()
def vec4(x): return _dq(x).vec4()
def vec6(x): return _dq(x).vec6()
def vec8(x): return _dq(x).vec8()
def hamiplus4(x): return _dq(x).hamiplus4()
def haminus4(x): return _dq(x).haminus4()
def hamiplus8(x): return _dq(x).hamiplus8()
def haminus8(x): return _dq(x).haminus8()
def Q4(x): return _dq(x).Q4()
def Q8(x): return _dq(x).Q8()
def to_se3(x): return _dq(x).to_se3()


for _f in list(globals().values()):
    # Each free function is its method's: the same documentation in help().
    if callable(_f) and getattr(_f, "__module__", None) == __name__ and hasattr(DQ, _f.__name__):
        _f.__doc__ = getattr(DQ, _f.__name__).__doc__
del _f


def is_real(x):
    """Every imaginary part zero at ``DQ_threshold``."""
    return _dq(x).Im() == 0


def is_real_number(x):
    """A real number: ``is_real`` and the dual part zero."""
    return is_real(x) and is_quaternion(x)


def is_pure_quaternion(x):
    """A pure quaternion: ``is_pure`` and the dual part zero."""
    return is_pure(x) and is_quaternion(x)


def is_line(x):
    """A Plücker line: a pure unit dual quaternion."""
    return is_pure(x) and is_unit(x)


def is_plane(x):
    """A plane ``n + ε d`` (DQ Robotics' test): unit norm and ``Im(D(x)) = 0``."""
    return is_unit(x) and Im(D(x)) == 0


