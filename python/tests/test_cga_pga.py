"""``cdts.cga`` and ``cdts.pga``: the algebras as objects, against pygafro (live) where the two
libraries define the same operation, and the three algebras against each other through the
isomorphism (every motor and every moved point the same motion).

Exclusions from the pygafro comparison, each a documented gafro defect: its log goes through
acos and drops rotations below about 3e-5 rad (generators are drawn with rotations above 1e-2
rad), and its exp and log Jacobians are wrong at zero rotation and at the identity (the
Jacobians are compared away from both).
"""

import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cdts import cga, dq, pga

TOL = 1e-12


def random_generators(rng, n=100):
    for _ in range(n):
        g = rng.uniform(-1.5, 1.5, 6)
        if np.linalg.norm(g[:3]) > 1e-2:
            yield g


def close(a, b, tol=TOL):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and np.max(np.abs(a - b)) <= tol * max(1.0, np.max(np.abs(b)))


def embedded(blades, values):
    """A pygafro multivector's (blades, coefficients) as this package's 32 coefficients."""
    out = np.zeros(32)
    out[np.asarray(blades, dtype=int)] = values
    return out


def test_the_multivector_products_are_the_generated_tables():
    e1, e2, e0, ei = (cga.Multivector.blade(b) for b in ("e1", "e2", "e0", "ei"))
    assert close((e1 * e1).coefficients, cga.Multivector(np.eye(32)[0]).coefficients)
    assert close((e0 | ei).coefficients, -np.eye(32)[0])
    assert close((e1 ^ e2).coefficients, cga.Multivector.blade("e12").coefficients)
    assert close((e1 * e2 + e2 * e1).coefficients, np.zeros(32))
    x = cga.Multivector(np.arange(32.0))
    assert close(x.dual().undual().coefficients, x.coefficients)
    assert close(sum(x.grade(k) for k in range(6)).coefficients, x.coefficients)
    assert close(x.reverse().reverse().coefficients, x.coefficients)
    with pytest.raises(ValueError, match="grade"):
        x.grade(6)
    with pytest.raises(ValueError, match="blade"):
        cga.Multivector.blade("e4")
    with pytest.raises(ValueError, match="32 finite"):
        cga.Multivector([1.0, float("nan")] + [0.0] * 30)


def test_motor_and_primitives_round_trip_and_pickle(rng):
    for g in random_generators(rng, 20):
        for module in (cga, pga):
            m = module.Motor.exp(g)
            assert close(module.Motor(m.coefficients).coefficients, m.coefficients)
            assert close(pickle.loads(pickle.dumps(m)).coefficients, m.coefficients)
            assert close((m * m.reverse()).coefficients, np.eye(8)[0])
            for log in ("decoupled", "screw"):
                assert close(module.Motor.exp(m.log(log=log), log=log).coefficients, m.coefficients)
    x = cga.Circle([1, 0, 0], [0, 1, 0], [0, 0, 1])
    assert close(pickle.loads(pickle.dumps(x)).coefficients, x.coefficients)
    assert "cdts.cga.Circle(" in repr(x) and "cdts.cga.Motor(" in repr(cga.Motor())


def test_exp_and_log_jacobians_are_their_finite_differences(rng):
    h = 1e-6
    for g in random_generators(rng, 10):
        for module in (cga, pga):
            for log in ("decoupled", "screw"):
                m, j = module.Motor.exp_with_jacobian(g, log=log)
                fd = np.column_stack([
                    (module.Motor.exp(g + h * e, log=log).coefficients - module.Motor.exp(g - h * e, log=log).coefficients) / (2 * h)
                    for e in np.eye(6)
                ])
                assert np.max(np.abs(j - fd)) < 1e-8
                lg, lj = m.log_with_jacobian(log=log)
                assert close(lj @ j, np.eye(6), 1e-10)  # the log's Jacobian inverts the exp's on the manifold


def test_the_three_algebras_are_one_motion(rng):
    for g in random_generators(rng, 30):
        c = cga.Motor.exp(g)
        d, p = c.to_dq(), c.to_pga()
        assert close(d.to_matrix(), c.to_matrix()) and close(p.to_matrix(), c.to_matrix())
        assert close(cga.Motor.from_dq(d).coefficients, c.coefficients)
        assert close(pga.Motor.from_dq(d).coefficients, p.coefficients)
        assert close(d.to_cga().coefficients, c.coefficients) and close(d.to_pga().coefficients, p.coefficients)
        x = rng.uniform(-2, 2, 3)
        moved = c.apply(cga.Point(x)).position()
        assert close(p.apply(pga.Point(x)).position(), moved)
        assert close(dq.vec3(dq.Ad(d, dq.DQ(x))) + dq.vec3(dq.translation(d)), moved)
        assert close(cga.Motor.from_pose(c.to_matrix()).to_matrix(), c.to_matrix())


def test_primitives_are_what_they_are_made_of():
    a, b, c = np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, 1.0])
    circle = cga.Circle(a, b, c)
    assert close(circle.center(), np.ones(3) / 3) and close(circle.radius(), np.sqrt(2 / 3))
    plane = cga.Plane(a, b, c)
    n, d = plane.normal_distance()
    assert close(n, np.ones(3) / np.sqrt(3)) and close(d, 1 / np.sqrt(3))
    sphere = cga.Sphere.from_center_radius([1, 2, 3], 0.5)
    center, radius = sphere.center_radius()
    assert close(center, [1, 2, 3]) and close(radius, 0.5)
    assert sphere.incidence([1.5, 2, 3]) < 1e-12 < sphere.incidence([1.6, 2, 3])
    line = cga.Line.from_point_direction([0, 0, 1], [1, 0, 0])
    assert line.incidence([5, 0, 1]) < 1e-12
    assert pga.Plane([0, 0, 1], 2.0).incidence(pga.Point([3, 4, 2])) == 0
    for bad in (lambda: cga.Line(a, a), lambda: cga.Circle(a, a, b), lambda: pga.Line(a, [0, 0, 0]), lambda: cga.Point([1, 2])):
        with pytest.raises(ValueError):
            bad()
    with pytest.raises(TypeError):
        cga.Motor().apply(pga.Point(a))


def test_bad_motors_raise():
    with pytest.raises(ValueError, match="8 finite"):
        cga.Motor([1, 0, 0])
    with pytest.raises(ValueError, match="6 finite"):
        pga.Motor.exp([0, 0, float("inf"), 0, 0, 0])
    with pytest.raises(ValueError):
        cga.Motor([2.0, 0, 0, 0, 0, 0, 0, 0]).log()
    with pytest.raises(ValueError, match="log"):
        cga.Motor().log(log="neither")
    for module in (cga, pga):
        with pytest.raises(ValueError, match="too large"):
            module.Motor.exp([0.0, 0.0, 1.3407807929942597e154, 0.0, 0.0, 0.0])
    with pytest.raises(TypeError):
        cga.Motor() * pga.Motor()


def test_primitives_that_overflow_are_refused():
    # ½|x|² of a point at 1e154 overflows: the primitive is refused, not made of inf and nan (a
    # point pair of two such points was, found by the bad-input property test).
    far, near = [0.0, 0.0, 1.3407807929942597e154], [0.0, 0.0, 0.0]
    for make in (lambda: cga.Point(far), lambda: cga.PointPair(near, far), lambda: cga.Point(near).wedge(cga.Point(far)),
                 lambda: cga.Sphere.from_center_radius(far, 1.0), lambda: cga.Circle(near, far, [1.0, 0.0, 0.0]),
                 lambda: cga.Plane.from_normal_distance([0.0, 0.0, 1.0], 1e308)):
        try:
            x = make()
        except ValueError as e:
            assert "not finite" in str(e) or "too large" in str(e) or "degenerate" in str(e), e
        else:
            assert np.all(np.isfinite(x.coefficients)), x
    with pytest.raises(ValueError, match="not finite"):
        cga.PointPair(near, far)
    # A point at 1e308 moved by 1e308 more: refused, or finite.
    try:
        x = pga.Motor.exp([0.0, 0.0, 0.0, 1e308, 1e308, 1e308]).apply(pga.Point([1e308, 1e308, 1e308]))
    except ValueError as e:
        assert "not finite" in str(e), e
    else:
        assert np.all(np.isfinite(x.coefficients)), x


@settings(max_examples=100, deadline=None)
@given(st.lists(st.floats(-3, 3), min_size=6, max_size=6), st.lists(st.floats(-3, 3), min_size=6, max_size=6))
def test_products_agree_through_the_isomorphism(a, b):
    ca, cb = cga.Motor.exp(a), cga.Motor.exp(b)
    assert close((ca * cb).to_dq().vec8(), (ca.to_dq() * cb.to_dq()).vec8())
    assert close((ca * cb).to_pga().coefficients, (ca.to_pga() * cb.to_pga()).coefficients)
    assert close(ca.reverse().to_dq().vec8(), ca.to_dq().conj().vec8())


# --- live against pygafro ------------------------------------------------------------

gafro = pytest.importorskip("pygafro")


def their_point(x):
    return gafro.Point(*map(float, x))


def test_motors_match_pygafro(rng):
    for g, h in zip(random_generators(rng), random_generators(rng)):
        ours, theirs = cga.Motor.exp(g), gafro.Motor(gafro.MotorGenerator(g))
        assert close(ours.coefficients, theirs.vector())
        # gafro's log is off the generator its own exp took by up to 2.2e-10 (measured over 300
        # draws: acos), ours by 7e-16: ours against the generator at 1e-12, against gafro at 1e-9.
        assert close(ours.log(), g) and close(ours.log(), theirs.log().evaluate().vector(), 1e-9)
        assert close(ours.reverse().coefficients, theirs.reverse().vector())
        other, their_other = cga.Motor.exp(h), gafro.Motor(gafro.MotorGenerator(h))
        assert close((ours * other).coefficients, (theirs * their_other).vector())
        assert close(ours.to_matrix(), theirs.toTransformationMatrix())
        _, exp_jacobian = cga.Motor.exp_with_jacobian(g)
        assert close(exp_jacobian, gafro.Motor.exp(gafro.MotorGenerator(g)).jacobian(gafro.MotorGenerator(g)))
        # A log Jacobian over 8 coefficients is fixed only on the motors' tangent space (gafro's and
        # ours differ off it, in the directions that leave the unit manifold): compared there.
        _, log_jacobian = ours.log_with_jacobian()
        assert close(log_jacobian @ exp_jacobian, theirs.log().jacobian(theirs) @ exp_jacobian)


def test_primitives_and_products_match_pygafro(rng):
    for g in random_generators(rng, 30):
        m, their_m = cga.Motor.exp(g), gafro.Motor(gafro.MotorGenerator(g))
        x = rng.uniform(-2, 2, (4, 3))
        p = [their_point(v) for v in x]
        assert close(cga.Point(x[0]).coefficients, p[0].vector())
        assert close(m.apply(cga.Point(x[0])).coefficients, their_m.apply(p[0]).vector())
        pair = cga.PointPair(x[0], x[1])
        assert close(pair.coefficients, gafro.PointPair(p[0], p[1]).vector())
        assert close(m.apply(pair).coefficients, their_m.apply(gafro.PointPair(p[0], p[1])).vector())
        line, their_line = cga.Line(x[0], x[1]), gafro.Line(p[0], p[1])
        assert close(line.to_multivector().coefficients, embedded(their_line.blades(), their_line.vector()))
        for ours, theirs in [
            (cga.Circle(*x[:3]), gafro.Circle(*p[:3])),
            # gafro's plane is ei ∧ X1 ∧ X2 ∧ X3 = −(X1 ∧ X2 ∧ X3 ∧ ei): the same plane.
            (cga.Plane(*x[:3]).to_multivector() * -1.0, gafro.Plane(*p[:3])),
            (cga.Sphere(*x).to_multivector() * -1.0, gafro.Sphere(*p)),  # the same sign convention
        ]:
            mine = ours if isinstance(ours, cga.Multivector) else ours.to_multivector()
            assert close(mine.coefficients, embedded(theirs.blades(), theirs.vector()))
        a, b = cga.Point(x[0]).to_multivector(), cga.Point(x[1]).to_multivector()
        for op in ("__mul__", "__xor__", "__or__"):
            theirs = getattr(p[0], op)(p[1])
            assert close(getattr(a, op)(b).coefficients, embedded(theirs.blades(), theirs.vector())), op
