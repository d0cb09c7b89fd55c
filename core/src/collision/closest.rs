//! Closest points of segments: Euclidean geometry on positions, which only chooses the points
//! whose distance the algebra then measures (by the envelope theorem the distance's derivative is
//! that of the distance between these points held fixed on their bodies).

use nalgebra::Vector3;

/// The parameter `s ∈ [0, 1]` of the point of the segment `a + s (b - a)` closest to `x`.
pub fn point_segment(x: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let d = b - a;
    let l2 = d.norm_squared();
    if l2 <= f64::MIN_POSITIVE {
        return 0.0;
    }
    ((x - a).dot(&d) / l2).clamp(0.0, 1.0)
}

/// The parameters `(s, t) ∈ [0, 1]²` of the closest points `a1 + s (b1 - a1)` and
/// `a2 + t (b2 - a2)` of two segments (for parallel segments, one of the closest pairs; for a
/// degenerate segment, its point).
pub fn segment_segment(a1: &Vector3<f64>, b1: &Vector3<f64>, a2: &Vector3<f64>, b2: &Vector3<f64>) -> (f64, f64) {
    let (d1, d2, r) = (b1 - a1, b2 - a2, a1 - a2);
    let (a, e, f) = (d1.norm_squared(), d2.norm_squared(), d2.dot(&r));
    let tiny = f64::MIN_POSITIVE;
    if a <= tiny && e <= tiny {
        return (0.0, 0.0);
    }
    if a <= tiny {
        return (0.0, (f / e).clamp(0.0, 1.0));
    }
    let c = d1.dot(&r);
    if e <= tiny {
        return ((-c / a).clamp(0.0, 1.0), 0.0);
    }
    let b = d1.dot(&d2);
    let denominator = a * e - b * b;
    // Non-parallel: the closest points of the lines, s clamped; parallel: any s (take 0).
    let mut s = if denominator > 1e-14 * a * e { ((b * f - c * e) / denominator).clamp(0.0, 1.0) } else { 0.0 };
    let mut t = (b * s + f) / e;
    if t < 0.0 {
        t = 0.0;
        s = (-c / a).clamp(0.0, 1.0);
    } else if t > 1.0 {
        t = 1.0;
        s = ((b - c) / a).clamp(0.0, 1.0);
    }
    (s, t)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closest pair by brute force over a fine grid (and the parameters found there).
    fn brute(a1: &Vector3<f64>, b1: &Vector3<f64>, a2: &Vector3<f64>, b2: &Vector3<f64>) -> f64 {
        let n = 400;
        let mut best = f64::INFINITY;
        for i in 0..=n {
            let p = a1 + (b1 - a1) * (i as f64 / n as f64);
            let t = point_segment(&p, a2, b2);
            best = best.min((p - (a2 + (b2 - a2) * t)).norm());
        }
        best
    }

    #[test]
    fn segments_against_brute_force() {
        let mut seed = 7u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for k in 0..300 {
            let mut v = || Vector3::new(next(), next(), next());
            let (a1, b1, a2) = (v(), v(), v());
            // Every tenth pair parallel, every seventh with a degenerate segment.
            let b2 = if k % 10 == 0 {
                a2 + (b1 - a1) * 0.7
            } else if k % 7 == 0 {
                a2
            } else {
                v()
            };
            let (s, t) = segment_segment(&a1, &b1, &a2, &b2);
            let d = ((a1 + (b1 - a1) * s) - (a2 + (b2 - a2) * t)).norm();
            assert!(d <= brute(&a1, &b1, &a2, &b2) + 1e-12, "case {k}: {d} > {}", brute(&a1, &b1, &a2, &b2));
            assert!((0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t));
        }
    }
}
