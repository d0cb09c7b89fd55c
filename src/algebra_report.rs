//! `cdts algebra`: a self-check of the motor algebras (CGA, DQ, PGA) and of their isomorphisms.

use crate::rng::SplitMix;
use cdts_algebra::{check_isomorphism, Isomorphism, LogConvention, MotorAlgebra, RigidMotion};
use cdts_cga::Motor;
use cdts_dq::DualQuaternion;

type Pga = cdts_pga::Motor<f64>;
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
    let pga_pairs: Vec<(Pga, Pga)> = pairs
        .iter()
        .map(|(a, b)| (Isomorphism::<Motor<f64>, Pga>::map(a), Isomorphism::<Motor<f64>, Pga>::map(b)))
        .collect();
    let pga_report = check_isomorphism::<Pga, DualQuaternion<f64>>(&pga_pairs);
    let cga: Vec<Motor<f64>> = pairs.iter().map(|p| p.0).collect();
    let dq: Vec<DualQuaternion<f64>> = cga.iter().map(Isomorphism::<Motor<f64>, DualQuaternion<f64>>::map).collect();
    let pga: Vec<Pga> = pga_pairs.iter().map(|p| p.0).collect();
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
    writeln!(w, "| {} | {} | {} |", Pga::NAME, Pga::BASIS.join(" "), Pga::GENERATOR_BASIS.join(" ")).ok();
    writeln!(w).ok();
    writeln!(w, "Isomorphisms onto DQ on {samples} random motor pairs:").ok();
    writeln!(w, "| check | CGA → DQ | PGA → DQ |").ok();
    writeln!(w, "|---|---|---|").ok();
    writeln!(w, "| products φ(ab) = φ(a)φ(b) | {:.1e} | {:.1e} |", report.product, pga_report.product).ok();
    writeln!(w, "| reverse φ(ã) = conj φ(a) | {:.1e} | {:.1e} |", report.reverse, pga_report.reverse).ok();
    writeln!(w, "| identity | {:.1e} | {:.1e} |", report.identity, pga_report.identity).ok();
    writeln!(w, "| bijective | {} | {} |", report.bijective, pga_report.bijective).ok();
    writeln!(w).ok();
    writeln!(w, "| exp(log M) = M, each algebra's own | cga | dq | pga |").ok();
    writeln!(w, "|---|---|---|---|").ok();
    for c in LogConvention::ALL {
        let (a, b, p) = (max_round_trip(&cga, c)?, max_round_trip(&dq, c)?, max_round_trip(&pga, c)?);
        writeln!(w, "| {} | {a:.1e} | {b:.1e} | {p:.1e} |", c.name()).ok();
    }
    if !report.holds(1e-12) || !pga_report.holds(1e-12) {
        return Err(format!("isomorphism check failed:\n{out}"));
    }
    Ok(out)
}
