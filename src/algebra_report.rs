//! `cdts algebra`: a self-check of both motor algebras and of their isomorphism.

use crate::rng::SplitMix;
use cdts_algebra::{check_isomorphism, Isomorphism, LogConvention, MotorAlgebra};
use cdts_cga::Motor;
use cdts_dq::DualQuaternion;
use std::fmt::Write as _;

fn max_round_trip<A: MotorAlgebra<Scalar = f64>>(motors: &[A], convention: LogConvention) -> Result<f64, String> {
    let mut worst = 0.0_f64;
    for m in motors {
        let g = m.log(convention).map_err(|e| e.to_string())?;
        let back = A::exp(&g, convention).coefficients();
        worst = worst.max((back - m.coefficients()).amax());
    }
    Ok(worst)
}

/// Runs the check on `samples` random motor pairs and returns the printed report.
pub fn run(samples: usize) -> Result<String, String> {
    if samples == 0 {
        return Err("--samples must be at least 1".into());
    }
    let mut rng = SplitMix(2024);
    let pairs: Vec<(Motor<f64>, Motor<f64>)> = (0..samples).map(|_| (rng.motor(), rng.motor())).collect();
    let report = check_isomorphism::<Motor<f64>, DualQuaternion<f64>>(&pairs);
    let cga: Vec<Motor<f64>> = pairs.iter().map(|p| p.0).collect();
    let dq: Vec<DualQuaternion<f64>> = cga.iter().map(Isomorphism::<Motor<f64>, DualQuaternion<f64>>::map).collect();
    let mut out = String::new();
    let w = &mut out;
    writeln!(w, "| algebra | motor basis | generator basis |").ok();
    writeln!(w, "|---|---|---|").ok();
    writeln!(
        w,
        "| {} | {} | {} |",
        Motor::<f64>::NAME,
        Motor::<f64>::BASIS.join(" "),
        Motor::<f64>::GENERATOR_BASIS.join(" ")
    )
    .ok();
    writeln!(
        w,
        "| {} | {} | {} |",
        DualQuaternion::<f64>::NAME,
        DualQuaternion::<f64>::BASIS.join(" "),
        DualQuaternion::<f64>::GENERATOR_BASIS.join(" ")
    )
    .ok();
    writeln!(w).ok();
    writeln!(w, "CGA → DQ isomorphism on {samples} random motor pairs:").ok();
    writeln!(w, "| check | max deviation |").ok();
    writeln!(w, "|---|---|").ok();
    writeln!(w, "| products φ(ab) = φ(a)φ(b) | {:.1e} |", report.product).ok();
    writeln!(w, "| reverse φ(ã) = conj φ(a) | {:.1e} |", report.reverse).ok();
    writeln!(w, "| identity | {:.1e} |", report.identity).ok();
    writeln!(w, "| bijective | {} |", report.bijective).ok();
    writeln!(w).ok();
    writeln!(w, "| exp(log M) = M | cga | dq |").ok();
    writeln!(w, "|---|---|---|").ok();
    for c in LogConvention::ALL {
        writeln!(w, "| {} | {:.1e} | {:.1e} |", c.name(), max_round_trip(&cga, c)?, max_round_trip(&dq, c)?).ok();
    }
    if !report.holds(1e-12) {
        return Err(format!("isomorphism check failed:\n{out}"));
    }
    Ok(out)
}
