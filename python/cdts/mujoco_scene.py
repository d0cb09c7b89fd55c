"""MuJoCo scenes (MJCF) of the project's arms, generated from the same URDF as the Rust model.

The URDF is read by the Rust reader (:func:`cdts.urdf_tree`), the one the kinematics and the
dynamics use. Each URDF link becomes a body at its joint's origin, each revolute joint a hinge with its axis and
limits and a torque motor with the URDF's effort limit; fixed joints attach their child rigidly,
and joints off the chain (the Panda's fingers) are locked at zero, as the Rust model locks them.
Inertials are copied as given (``fullinertia`` in the inertial frame); there is no armature, no
joint damping and no friction, and nothing collides (``contype = conaffinity = 0``): what moves
the bodies is gravity, the motors, the equality constraints and the pushes. This module needs
only the standard library and numpy; ``mujoco`` itself is imported by whoever compiles the XML.

>>> import cdts
>>> from cdts import mujoco_scene
>>> xml = mujoco_scene.scene([([0, 0, 0], [1, 0, 0, 0])])
>>> xml.count("<joint ")
7
"""

import math

import numpy as np

from . import PANDA_URDF, urdf_tree

#: MuJoCo's gravity here: the Rust dynamics' ``GRAVITY`` (-9.81 z).
GRAVITY = (0.0, 0.0, -9.81)


def _fmt(values):
    return " ".join(f"{float(v):.17g}" for v in values)


class _Urdf:
    """The link tree of a URDF, as the Rust reader reads it (:func:`cdts.urdf_tree`): inertials
    by link, joints by parent link."""

    def __init__(self, text):
        tree = urdf_tree(text)
        self.inertial = {}
        for link in tree["links"]:
            inertial = link["inertial"]
            if inertial is None:
                continue
            ixx, ixy, ixz, iyy, iyz, izz = inertial["inertia"]
            full = [ixx, iyy, izz, ixy, ixz, iyz]
            self.inertial[link["name"]] = (inertial["mass"], inertial["xyz"], inertial["quaternion"], full)
        self.children = {}
        children = set()
        for joint in tree["joints"]:
            children.add(joint["child"])
            self.children.setdefault(joint["parent"], []).append(joint)
        roots = [link["name"] for link in tree["links"] if link["name"] not in children]
        if len(roots) != 1:
            raise ValueError(f"the URDF must have one root link, found {roots}")
        self.root = roots[0]


def _inertial_xml(inertial):
    mass, xyz, quaternion, full = inertial
    if mass <= 0.0:
        return ""
    # MuJoCo's fullinertia is in the body frame: the URDF's, given in the inertial frame, turned.
    ixx, iyy, izz, ixy, ixz, iyz = full
    tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    r = pose_matrix([0, 0, 0], quaternion)[:3, :3]
    t = r @ tensor @ r.T
    body = [t[0, 0], t[1, 1], t[2, 2], t[0, 1], t[0, 2], t[1, 2]]
    return f'<inertial pos="{_fmt(xyz)}" mass="{mass:.17g}" fullinertia="{_fmt(body)}"/>'


def _body(urdf, link, prefix, out, actuated):
    out.append(_inertial_xml(urdf.inertial.get(link, (0.0, [0, 0, 0], [1, 0, 0, 0], [0] * 6))))
    for joint in urdf.children.get(link, []):
        child = joint["child"]
        out.append(f'<body name="{prefix}{child}" pos="{_fmt(joint["xyz"])}" quat="{_fmt(joint["quaternion"])}">')
        kind = joint["type"]
        if kind in ("revolute", "continuous"):
            name = prefix + joint["name"]
            limit = joint["limit"]
            limits = ""
            if kind == "revolute" and limit is not None:
                limits = f' range="{limit["lower"]:.17g} {limit["upper"]:.17g}"'
            out.append(f'<joint name="{name}" type="hinge" axis="{_fmt(joint["axis"])}"{limits}/>')
            effort = limit["effort"] if limit is not None else 0.0
            actuated.append((name, effort))
        elif kind not in ("fixed", "prismatic"):
            raise ValueError(f"joint type {kind} is not supported in a MuJoCo scene")
        # Prismatic joints (the fingers) are locked at zero, like the Rust model's off-chain joints.
        _body(urdf, child, prefix, out, actuated)
        out.append("</body>")


def arm_bodies(prefix, base, urdf_text=PANDA_URDF):
    """The MJCF bodies of one arm at ``base = (translation, quaternion (w, x, y, z))``, names
    prefixed by ``prefix``; and its actuated joints with their effort limits."""
    urdf = _Urdf(urdf_text)
    translation, quaternion = base
    out, actuated = [f'<body name="{prefix}{urdf.root}" pos="{_fmt(translation)}" quat="{_fmt(quaternion)}">'], []
    _body(urdf, urdf.root, prefix, out, actuated)
    out.append("</body>")
    return "\n".join(out), actuated


def arm_prefix(i):
    """The name prefix of arm ``i`` (0-based) in a scene: ``a1_``, ``a2_``, ..."""
    return f"a{i + 1}_"


def scene(bases, plate=None, timestep=0.001, urdf_text=PANDA_URDF):
    """The MJCF of one arm per base and, optionally, a plate welded to bodies.

    ``plate``: a dict with ``position`` (3), ``quaternion`` (w, x, y, z), ``half_size`` (3),
    ``mass`` and ``welds``: a list of ``(body, relpose)``, ``relpose`` the plate's pose in that
    body's frame as ``[x, y, z, qw, qx, qy, qz]``, and optionally ``solref``."""
    bodies, motors = [], []
    for i, base in enumerate(bases):
        xml, actuated = arm_bodies(arm_prefix(i), base, urdf_text)
        bodies.append(xml)
        motors += actuated
    equality = []
    if plate is not None:
        hx, hy, hz = plate["half_size"]
        m = float(plate["mass"])
        # A solid box's inertia about its centre.
        inertia = [m / 3.0 * (hy**2 + hz**2), m / 3.0 * (hx**2 + hz**2), m / 3.0 * (hx**2 + hy**2)]
        bodies.append(
            f'<body name="plate" pos="{_fmt(plate["position"])}" quat="{_fmt(plate["quaternion"])}">'
            f'<freejoint name="plate"/><inertial pos="0 0 0" mass="{m:.17g}" diaginertia="{_fmt(inertia)}"/>'
            f'<geom type="box" size="{_fmt(plate["half_size"])}" contype="0" conaffinity="0"/></body>'
        )
        solref = plate.get("solref", (0.004, 1.0))
        for body, relpose in plate["welds"]:
            equality.append(
                f'<weld name="{body}_plate" body1="{body}" body2="plate" relpose="{_fmt(relpose)}" solref="{_fmt(solref)}"/>'
            )
    actuators = "\n".join(
        f'<motor name="{name}" joint="{name}" gear="1" ctrllimited="true" ctrlrange="{-e:.17g} {e:.17g}"/>'
        for name, e in motors
    )
    return f"""<mujoco model="cdts">
<compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
<option timestep="{timestep:.17g}" gravity="{_fmt(GRAVITY)}" integrator="implicitfast"/>
<default><geom contype="0" conaffinity="0"/></default>
<worldbody>
{chr(10).join(bodies)}
</worldbody>
<equality>
{chr(10).join(equality)}
</equality>
<actuator>
{actuators}
</actuator>
</mujoco>
"""


def pose_matrix(position, quaternion):
    """The 4 x 4 homogeneous matrix of a position and a quaternion (w, x, y, z)."""
    w, x, y, z = quaternion
    r = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = r, position
    return t


def matrix_quaternion(r):
    """The quaternion (w, x, y, z) of a rotation matrix (Shepperd's method, w >= 0)."""
    trace = np.trace(r)
    if trace > 0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = [0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k])
        q = [0.0, 0.0, 0.0, 0.0]
        q[0] = (r[k, j] - r[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (r[j, i] + r[i, j]) / s
        q[1 + k] = (r[k, i] + r[i, k]) / s
    q = np.array(q)
    return q if q[0] >= 0 else -q
