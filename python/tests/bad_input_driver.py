"""The property test's child process (run by ``test_bad_input_property.py``): hypothesis drives
every public function and method of the package with arbitrary shapes, dtypes and values, and
asserts that each call returns finite numbers or raises ``ValueError``, ``TypeError`` or
``MemoryError`` (``OverflowError`` too: Python's own error for an integer too large for its
parameter). A panic (pyo3's ``PanicException``), any other exception, an abort or a hang is a
failure: the parent sees a non-zero exit or a time-out.

Each target (a group of functions) gets an equal share of the budget and runs batches of fresh
random examples until it is spent; a failure is reported with hypothesis' shrunk example.

Usage: ``python bad_input_driver.py SECONDS`` (the budget of the whole run)."""

import math
import sys
import time

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import cdts

ALLOWED = (ValueError, TypeError, MemoryError, OverflowError)
BUDGET = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
START = time.monotonic()
# Each target runs batches of this many examples (fresh random ones each batch) until its share
# of the budget is spent.
BATCH = 40

DTYPES = [np.float64, np.float32, np.float16, np.int64, np.int8, np.uint16, np.bool_, np.complex128, "U3"]
floats = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from([0.0, 1e-300, 1e300, -1e7, 1e6, 0.3])
shapes = hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=16)


@st.composite
def arrays(draw, sizes=None):
    dtype = np.dtype(draw(st.sampled_from(DTYPES)))
    shape = draw(sizes) if sizes is not None else draw(shapes)
    # float64 with the extreme values; every other dtype with hypothesis' own elements.
    return draw(hnp.arrays(dtype, shape, elements=floats if dtype == np.float64 else None))


def joint_vectors(n):
    """Arrays of the right length most of the time, with extreme values."""
    right = hnp.arrays(np.float64, (n,), elements=floats)
    return right | right.map(list) | arrays()


def batches(n):
    return hnp.arrays(np.float64, st.tuples(st.integers(0, 40), st.just(n)), elements=floats) | arrays()


anything = (
    arrays()
    | floats
    | st.integers(-(2**70), 2**70)
    | st.booleans()
    | st.none()
    | st.text(max_size=8)
    | st.lists(floats, max_size=16)
    | st.lists(st.lists(floats, max_size=4), max_size=4)
    | st.dictionaries(st.text(max_size=3), floats, max_size=2)
)


#: The numeric entries of the dicts the package returns (solver reports, closed-chain results,
#: plate states).
CHECKED_KEYS = {"q", "residual_norm", "distances", "task_error", "constraint_norm", "cost", "ddq", "plate_acceleration", "plate_angular_acceleration",
                "weld_wrench", "weld_error", "translation", "quaternion", "velocity", "angular_velocity"}


def check(value):
    """Every number of a result is finite."""
    if isinstance(value, np.ndarray):
        assert value.dtype == np.float64 and np.all(np.isfinite(value)), value
    elif isinstance(value, cdts.Result):
        for v in value.to_dict().values():
            check(v)
    elif isinstance(value, dict):
        for k, v in value.items():
            if k in CHECKED_KEYS and v is not None:
                check(np.asarray(v, dtype=float))
    elif isinstance(value, (tuple, list)):
        for v in value:
            check(v)
    elif isinstance(value, float):
        assert math.isfinite(value), value
    elif isinstance(value, cdts.dq.DQ):
        check(value.vec8())
    elif hasattr(value, "coefficients") and type(value).__module__ in ("cdts.cga", "cdts.pga"):
        check(value.coefficients)


def call(f, *args, **kwargs):
    try:
        check(f(*args, **kwargs))
    except ALLOWED:
        pass


ARMS = {a: cdts.DualArm.panda(algebra=a, backend=b) for a, b in [("cga", "native"), ("dq", "canonical"), ("pga", "native")]}
BARE = cdts.DualArm.panda(ee_frame="panda_link0", algebra="dq")
CHAINS = [cdts.Chain.panda(algebra="cga", backend="native"), cdts.Chain.panda(algebra="dq"), cdts.Chain.panda(ee_frame="panda_link0")]
DYNAMICS = cdts.Dynamics.panda()
GRASPS = [([-0.3, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]), ([0.3, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0])]
CLOSED = cdts.ClosedChain.panda(grasps=GRASPS, plate_mass=1.0, plate_size=[0.8, 0.2, 0.02], baumgarte=(2500.0, 100.0))
TASK = cdts.Task.distance(0.3)
MPC = cdts.Mpc(ARMS["dq"], [TASK], horizon=3)
QP = {a: cdts.QPController(ARMS[a]) for a in ("cga", "pga")}

RUNS = settings(max_examples=BATCH, deadline=None, database=None, suppress_health_check=list(HealthCheck))
targets = []


def target(f):
    targets.append(f)
    return f


@target
@RUNS
@given(st.sampled_from(sorted(ARMS)), joint_vectors(14), batches(14), batches(0), joint_vectors(14))
def dual_arm(algebra, q, many, none, dq):
    call(ARMS[algebra].evaluate, q)
    call(ARMS[algebra].evaluate, q, dq)
    call(ARMS[algebra].evaluate_batch, many)
    call(BARE.evaluate, none)
    call(BARE.evaluate_batch, none)


@target
@RUNS
@given(
    st.integers(0, 2),
    joint_vectors(7),
    batches(7),
    st.sampled_from(["world", "local", "LOCAL_WORLD_ALIGNED", "x"]),
    joint_vectors(7),
)
def chain(k, q, many, frame, dq):
    c = CHAINS[k]
    for f in (c.fk, c.fk_matrix, c.jacobian):
        call(f, q)
    call(c.geometric_jacobian, q, frame=frame)
    call(c.jacobian_derivative, q, dq)
    call(c.geometric_jacobian_derivative, q, dq, frame=frame)
    for f in (c.fk_batch, c.fk_matrix_batch, c.jacobian_batch):
        call(f, many)
    call(c.geometric_jacobian_batch, many)


@target
@RUNS
@given(joint_vectors(7), joint_vectors(7), joint_vectors(7))
def dynamics(q, v, a):
    call(DYNAMICS.rnea, q, v, a)
    call(DYNAMICS.mass_matrix, q)
    call(DYNAMICS.gravity, q)
    call(DYNAMICS.aba, q, v, a)


@target
@RUNS
@given(joint_vectors(14), joint_vectors(14), joint_vectors(14), anything, floats, anything, st.integers(-1, 2))
def closed_chain(q, v, tau, plate, mass, size, arm):
    call(CLOSED.forward, q, v, tau)
    call(CLOSED.forward, q, v, tau, plate=plate)
    call(CLOSED.forward, q, v, tau, plate={"translation": size, "quaternion": plate, "velocity": plate})
    call(CLOSED.plate_state, q, v, arm=arm)
    call(cdts.ClosedChain.panda, grasps=GRASPS, plate_mass=mass, plate_size=size)
    call(cdts.ClosedChain.panda, grasps=plate, plate_mass=1.0, plate_inertia=size)


SOURCES = st.sampled_from(["M1", "M2", "Mr", "Ma", "x"])


@target
@RUNS
@given(SOURCES, anything, anything, anything)
def tasks(source, x, y, s):
    T = cdts.Task
    for f, args in [
        (T.reach_motor, (source, x)), (T.reach_pose, (source, x)), (T.position, (source, x)), (T.distance, (s,)),
        (T.point_on_plane, (source, x, s)), (T.absolute_axis, (x,)), (T.cooperative_point, (x,)),
        (T.point_pair_in_circle, (x, y, s)), (T.point_pair_in_sphere, (x, s)), (T.point_on_sphere, (source, x, s)),
        (T.joint_target, (x,)), (T.joint_limits, (x, y)), (T.line_alignment, ((x, y), (y, x))),
    ]:
        try:
            task = f(*args)
        except ALLOWED:
            continue
        for arm in ARMS.values():
            call(cdts.residual, arm, [task], np.zeros(14))


# Iteration counts small, or past the bound (a valid count in between is a long solve, not bad input).
COUNTS = st.integers(-5, 30) | st.integers(100_001, 2**64)
# Horizons and rows small, or past what memory or the bounds allow.
SIZES = st.integers(-5, 40) | st.integers(10**6, 2**64)


@target
@RUNS
@given(joint_vectors(14), COUNTS, floats, floats, st.sampled_from([None, "gauss_newton", "sqp", "x"]))
def solving(q0, iterations, tolerance, weight, method):
    arm = ARMS["dq"]
    call(cdts.residual, arm, [(TASK, weight)], q0)
    call(cdts.solve, arm, [(TASK, weight)], q0, method=method, max_iterations=iterations, tolerance=tolerance)


@target
@RUNS
@given(SIZES, floats, floats, floats, st.none() | SIZES, joint_vectors(28))
def mpc(horizon, dt, weight, bound, rows, x):
    call(MPC.step, x)
    call(cdts.Mpc, ARMS["cga"], [TASK], horizon=horizon, dt=dt, velocity_weight=weight, bound=bound, max_rows=rows)


@target
@RUNS
@given(st.sampled_from(["cga", "pga"]), joint_vectors(14), floats, floats, anything, anything, arrays(), arrays())
def constrained_control(algebra, q, weight, gain, a, b, h, f):
    call(QP[algebra].step, q, [(TASK, weight)])
    call(QP[algebra].step, q, [TASK], equalities=[(TASK, weight)])
    call(cdts.QPController, ARMS[algebra], gain=gain, safe_distance=weight, monitored=a, obstacles=b)
    call(ARMS[algebra].distance, q, a, b)
    call(ARMS[algebra].distance, q, {"body": (0, 6), "point": [weight, gain, 0.0]}, {"body": "world", "capsule": {"a": [0, 0, 0], "b": [weight, 0, 0], "radius": gain}})
    call(cdts.solve_qp, h, f, A=h, b=f)
    call(cdts.solve_qp, h, f, lower=f, upper=f, method=a)
    call(cdts.QPController, ARMS[algebra], method=a)


@target
@RUNS
@given(st.text(max_size=200) | st.just('{"view": {"title": "t", "scenes": [{"name": "s", "axis": "time", "frames": [{"at": 0, "arms": [], "shapes": []}], "shapes": [], "markers": []}]}}'))
def pages(text):
    try:
        page = cdts.view_page(text)
        assert page.startswith("<!DOCTYPE html>")
    except ALLOWED:
        pass


@target
@RUNS
@given(anything, st.sampled_from(["cga", "dq", "pga", "x"]), st.sampled_from(["native", "canonical", "y"]))
def constructors(bases, algebra, backend):
    call(lambda: cdts.DualArm.panda(algebra=algebra, backend=backend, bases=bases).dof)
    call(lambda: cdts.Chain.panda(algebra=algebra, backend=backend, base=bases).dof)
    call(lambda: cdts.Dynamics.panda(backend=backend, base=bases).dof)


@target
@RUNS
@given(anything, anything, floats)
def dual_quaternions(x, y, a):
    from cdts import dq

    for v in (x, y):
        call(dq.DQ, v)
    try:
        u, w = dq.DQ(x), dq.DQ(y)
    except ALLOWED:
        u, w = dq.DQ(np.resize(np.nan_to_num(np.asarray(1.0)), 8) * 1e300), dq.DQ([1, 2, 3, 4, 5, 6, 7, 8])
    for name in ("P", "D", "Re", "Im", "conj", "sharp", "norm", "inv", "normalize", "translation", "rotation",
                 "rotation_axis", "rotation_angle", "log", "exp", "tplus", "vec3", "vec4", "vec6", "vec8",
                 "hamiplus4", "haminus4", "hamiplus8", "haminus8", "Q4", "Q8", "to_matrix", "to_cga", "to_pga"):
        call(getattr(u, name))
    for f in (lambda: u * w, lambda: u + w, lambda: u - w, lambda: a * u, lambda: u * x, lambda: x + u,
              lambda: u.pow(a), lambda: u.Ad(w), lambda: u.Adsharp(y), lambda: dq.cross(u, x), lambda: dq.dot(x, w),
              lambda: dq.DQ.from_pose(x), lambda: dq.DQ.from_pose((x, y), quaternion_order="xyzw")):
        call(f)


@target
@RUNS
@given(anything, anything, anything, st.sampled_from(["decoupled", "screw", "x"]), st.integers(-2, 7))
def geometric_algebras(x, y, z, log, k):
    from cdts import cga, pga

    for module in (cga, pga):
        call(module.Motor, x)
        call(module.Motor.exp, x, log=log)
        call(module.Motor.exp_with_jacobian, y, log=log)
        call(module.Motor.from_pose, x)
        m = module.Motor.exp([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
        for f in (m.log, m.log_with_jacobian):
            call(f, log=log)
        call(lambda: module.Motor(x).log(log=log))
        call(lambda: module.Motor(x).to_matrix())
        call(lambda: module.Point(x).position())
        call(lambda: m.apply(module.Point(y)).position())
    call(cga.Multivector, x)
    call(lambda: cga.Multivector(x) * cga.Multivector(y))
    call(lambda: cga.Multivector.blade(z))
    call(lambda: cga.Multivector(y).grade(k))
    for cls, args in [(cga.PointPair, (x, y)), (cga.Line, (x, y)), (cga.Circle, (x, y, z)), (cga.Plane, (x, y, z)),
                      (cga.Sphere, (x, y, z, x)), (pga.Line, (x, y)), (pga.Plane, (x, 1.0))]:
        call(cls, *args)
        call(cls.from_coefficients, x)
    for f in (lambda: cga.Sphere.from_center_radius(x, 0.5).center_radius(), lambda: cga.PointPair(x, y).points(),
              lambda: cga.Circle(x, y, z).radius(), lambda: cga.Plane.from_normal_distance(x, 1.0).normal_distance()):
        call(f)


UR5_LIKE = cdts.Chain.panda(base=([0.0, 0.8, 0.0], [1.0, 0.0, 0.0, 0.0]))


@target
@RUNS
@given(joint_vectors(14), anything, st.sampled_from(["world", "LOCAL", "local_world_aligned", "x"]), anything)
def any_arms(q, locked, frame, root):
    call(lambda: cdts.DualArm(CHAINS[0], CHAINS[0], locked=locked))
    call(lambda: cdts.DualArm(CHAINS[0], UR5_LIKE).evaluate(q, frame=frame))
    call(lambda: cdts.CooperativeArms([CHAINS[0], UR5_LIKE]).evaluate(q))
    call(lambda: cdts.Chain.from_urdf("/nonexistent.urdf", "x", root=root, locked=locked))


if __name__ == "__main__":
    share = BUDGET / len(targets)
    for t in targets:
        deadline, batches = time.monotonic() + share, 0
        while batches == 0 or time.monotonic() < deadline:
            t()  # a failure raises, with hypothesis' shrunk example
            batches += 1
        print(f"{t.__name__}: {batches * BATCH} examples ({time.monotonic() - START:.1f} s)", flush=True)
    print(f"{len(targets)} passed, 0 failed")
