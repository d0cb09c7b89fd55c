//! Generates the product tables and sparse product kernels of CGA G(4,1) from its metric.
//!
//! Blades are bitmasks in the null basis (bit0 = e0, bit1..3 = e1..e3, bit4 = ei), a blade being
//! the outer product of its vectors in ascending bit order. Products are computed in the
//! orthonormal basis (o0 = e+, o1..o3 = e1..e3, o4 = e-; squares +1 +1 +1 +1 -1) by the bitmask
//! sign rule, with `e0 = ½(e- - e+)`, `ei = e+ + e-` and back `e+ = ½ei - e0`, `e- = ½ei + e0`.
//! Outer product and left contraction of blades are grade parts of their geometric product:
//! `A_r ∧ B_s = <AB>_{r+s}`, `A_r ⌋ B_s = <AB>_{s-r}`.
//!
//! Output: `$OUT_DIR/products.rs` with the full term tables and one straight-line function per
//! typed product listed in `KERNELS`.
//!
//! Error handling: this runs at build time only. An unknown blade set or a kernel term outside
//! its declared output blades is returned as an error, which fails the build, so that a wrong
//! table can never be compiled in.

use std::collections::BTreeMap;
use std::error::Error;
use std::fmt::Write as _;

type BuildResult<T> = Result<T, Box<dyn Error>>;

type Terms = Vec<(usize, f64)>;

/// Vectors of the null basis in the orthonormal one.
fn null_vector(bit: usize) -> Terms {
    match bit {
        0 => vec![(0, -0.5), (4, 0.5)],
        1..=3 => vec![(bit, 1.0)],
        4 => vec![(0, 1.0), (4, 1.0)],
        // Callers pass the bits of a 5-bit blade mask only.
        _ => unreachable!("basis vector index {bit} > 4"),
    }
}

/// Vectors of the orthonormal basis in the null one.
fn orth_vector(bit: usize) -> Terms {
    match bit {
        0 => vec![(4, 0.5), (0, -1.0)],
        1..=3 => vec![(bit, 1.0)],
        4 => vec![(4, 0.5), (0, 1.0)],
        // Callers pass the bits of a 5-bit blade mask only.
        _ => unreachable!("basis vector index {bit} > 4"),
    }
}

/// Sign of sorting a sequence of distinct indices (`None` if an index repeats).
fn sort_sign(seq: &[usize]) -> Option<f64> {
    let mut s = 1.0;
    for i in 0..seq.len() {
        for j in i + 1..seq.len() {
            if seq[i] == seq[j] {
                return None;
            }
            if seq[i] > seq[j] {
                s = -s;
            }
        }
    }
    Some(s)
}

fn bits(mask: usize) -> Vec<usize> {
    (0..5).filter(|b| mask & (1 << b) != 0).collect()
}

/// A blade (outer product of basis vectors of one basis, in ascending order) expanded in the
/// other basis.
fn change_basis(mask: usize, vector: fn(usize) -> Terms) -> Terms {
    let mut acc: Vec<(Vec<usize>, f64)> = vec![(vec![], 1.0)];
    for b in bits(mask) {
        let mut next = vec![];
        for (seq, c) in &acc {
            for (v, cv) in vector(b) {
                let mut s = seq.clone();
                s.push(v);
                next.push((s, c * cv));
            }
        }
        acc = next;
    }
    let mut out = BTreeMap::new();
    for (seq, c) in acc {
        if let Some(sign) = sort_sign(&seq) {
            let m: usize = seq.iter().map(|b| 1 << b).sum();
            *out.entry(m).or_insert(0.0) += sign * c;
        }
    }
    out.into_iter().filter(|(_, c)| *c != 0.0).collect()
}

/// Geometric product of orthonormal blades: sign and mask.
fn orth_product(a: usize, b: usize) -> (f64, usize) {
    let mut swaps = 0;
    let mut x = a >> 1;
    while x != 0 {
        swaps += (x & b).count_ones();
        x >>= 1;
    }
    let mut s = if swaps % 2 == 0 { 1.0 } else { -1.0 };
    if a & b & (1 << 4) != 0 {
        s = -s; // e-² = -1
    }
    (s, a ^ b)
}

/// Geometric product of null-basis blades.
fn null_product(a: usize, b: usize) -> Terms {
    let mut out = [0.0; 32];
    for (oa, ca) in change_basis(a, null_vector) {
        for (ob, cb) in change_basis(b, null_vector) {
            let (s, m) = orth_product(oa, ob);
            for (n, cn) in change_basis(m, orth_vector) {
                out[n] += s * ca * cb * cn;
            }
        }
    }
    (0..32).filter(|&k| out[k].abs() > 1e-12).map(|k| (k, out[k])).collect()
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Geometric,
    Outer,
    LeftContraction,
    /// `½(AB - BA)`.
    Commutator,
}

fn grade(m: usize) -> i32 {
    m.count_ones() as i32
}

fn product(kind: Kind, a: usize, b: usize) -> Terms {
    match kind {
        Kind::Geometric => null_product(a, b),
        Kind::Outer => null_product(a, b).into_iter().filter(|&(k, _)| grade(k) == grade(a) + grade(b)).collect(),
        Kind::LeftContraction => {
            null_product(a, b).into_iter().filter(|&(k, _)| grade(k) == grade(b) - grade(a)).collect()
        }
        Kind::Commutator => {
            let mut out = [0.0; 32];
            for (k, c) in null_product(a, b) {
                out[k] += 0.5 * c;
            }
            for (k, c) in null_product(b, a) {
                out[k] -= 0.5 * c;
            }
            (0..32).filter(|&k| out[k].abs() > 1e-12).map(|k| (k, out[k])).collect()
        }
    }
}

fn blades_of_grades(grades: &[i32]) -> Vec<usize> {
    (0..32).filter(|&m| grades.contains(&grade(m))).collect()
}

/// Blade sets of the typed containers (ascending bitmask order = the canonical order).
fn blade_set(name: &str) -> BuildResult<Vec<usize>> {
    const E0: usize = 1;
    const E1: usize = 2;
    const E2: usize = 4;
    const E3: usize = 8;
    const EI: usize = 16;
    Ok(match name {
        "scalar" => vec![0],
        "pseudoscalar" => vec![31],
        "vector" => blades_of_grades(&[1]),
        "bivector" => blades_of_grades(&[2]),
        "trivector" => blades_of_grades(&[3]),
        "quadvector" => blades_of_grades(&[4]),
        "even" => blades_of_grades(&[0, 2, 4]),
        "odd" => blades_of_grades(&[1, 3, 5]),
        "motor" => vec![0, E1 | E2, E1 | E3, E2 | E3, E1 | EI, E2 | EI, E3 | EI, E1 | E2 | E3 | EI],
        "rotor" => vec![0, E1 | E2, E1 | E3, E2 | E3],
        "translator" => vec![0, E1 | EI, E2 | EI, E3 | EI],
        "line" => vec![E0 | E1 | EI, E0 | E2 | EI, E1 | E2 | EI, E0 | E3 | EI, E1 | E3 | EI, E2 | E3 | EI],
        "plane" => vec![E0 | E1 | E2 | EI, E0 | E1 | E3 | EI, E0 | E2 | E3 | EI, E1 | E2 | E3 | EI],
        _ => return Err(format!("unknown blade set {name}").into()),
    })
}

/// (function name, product, left set, right set, output set, project onto the output set).
/// Without projection, a term outside the output set aborts the build: the kernel is closed.
const KERNELS: &[(&str, Kind, &str, &str, &str, bool)] = &[
    ("motor_gp_motor", Kind::Geometric, "motor", "motor", "motor", false),
    ("rotor_gp_rotor", Kind::Geometric, "rotor", "rotor", "rotor", false),
    ("translator_gp_rotor", Kind::Geometric, "translator", "rotor", "motor", false),
    // Sandwich M X M̃ of each grade, as (M X) then (· M̃) projected back onto the grade.
    ("motor_gp_vector", Kind::Geometric, "motor", "vector", "odd", false),
    ("odd_gp_motor_to_vector", Kind::Geometric, "odd", "motor", "vector", true),
    ("motor_gp_bivector", Kind::Geometric, "motor", "bivector", "even", false),
    ("even_gp_motor_to_bivector", Kind::Geometric, "even", "motor", "bivector", true),
    ("motor_gp_trivector", Kind::Geometric, "motor", "trivector", "odd", false),
    ("odd_gp_motor_to_trivector", Kind::Geometric, "odd", "motor", "trivector", true),
    ("motor_gp_quadvector", Kind::Geometric, "motor", "quadvector", "even", false),
    ("even_gp_motor_to_quadvector", Kind::Geometric, "even", "motor", "quadvector", true),
    // Constructions and incidence.
    ("vector_op_vector", Kind::Outer, "vector", "vector", "bivector", false),
    ("vector_op_bivector", Kind::Outer, "vector", "bivector", "trivector", false),
    ("vector_op_trivector", Kind::Outer, "vector", "trivector", "quadvector", false),
    ("vector_op_quadvector", Kind::Outer, "vector", "quadvector", "pseudoscalar", false),
    ("vector_ip_vector", Kind::LeftContraction, "vector", "vector", "scalar", false),
    // Containment and alignment: the commutator with a bivector preserves grade; that of two
    // trivectors (OPNS lines) is a bivector. Unprojected, so the build proves each closed.
    ("vector_cp_bivector", Kind::Commutator, "vector", "bivector", "vector", false),
    ("bivector_cp_bivector", Kind::Commutator, "bivector", "bivector", "bivector", false),
    ("trivector_cp_bivector", Kind::Commutator, "trivector", "bivector", "trivector", false),
    ("quadvector_cp_bivector", Kind::Commutator, "quadvector", "bivector", "quadvector", false),
    ("trivector_cp_trivector", Kind::Commutator, "trivector", "trivector", "bivector", false),
];

fn emit_kernel(
    out: &mut String,
    name: &str,
    kind: Kind,
    a: &str,
    b: &str,
    c: &str,
    project: bool,
) -> BuildResult<usize> {
    let (sa, sb, sc) = (blade_set(a)?, blade_set(b)?, blade_set(c)?);
    let mut sums: Vec<Vec<(usize, usize, f64)>> = vec![vec![]; sc.len()];
    let mut count = 0;
    for (ia, &ma) in sa.iter().enumerate() {
        for (ib, &mb) in sb.iter().enumerate() {
            for (mk, coef) in product(kind, ma, mb) {
                match sc.iter().position(|&m| m == mk) {
                    Some(ic) => {
                        sums[ic].push((ia, ib, coef));
                        count += 1;
                    }
                    None if project => {}
                    None => return Err(format!("{name}: term in blade {mk:05b} outside the output set {c}").into()),
                }
            }
        }
    }
    let (na, nb, nc) = (sa.len(), sb.len(), sc.len());
    writeln!(
        out,
        "/// `{a} {op} {b} -> {c}`: {count} multiplications (generated from the metric).",
        op = match kind {
            Kind::Geometric => "*",
            Kind::Outer => "∧",
            Kind::LeftContraction => "⌋",
            Kind::Commutator => "×",
        }
    )?;
    writeln!(out, "#[inline(always)]\n#[allow(clippy::all)]")?;
    writeln!(out, "pub fn {name}<T: Scalar>(a: &[T; {na}], b: &[T; {nb}]) -> [T; {nc}] {{")?;
    writeln!(out, "    [")?;
    for terms in &sums {
        if terms.is_empty() {
            writeln!(out, "        T::zero(),")?;
            continue;
        }
        let mut expr = String::new();
        for (k, &(ia, ib, coef)) in terms.iter().enumerate() {
            let prod = format!("a[{ia}] * b[{ib}]");
            let piece = if coef == 1.0 {
                if k == 0 {
                    prod
                } else {
                    format!(" + {prod}")
                }
            } else if coef == -1.0 {
                if k == 0 {
                    format!("-({prod})")
                } else {
                    format!(" - {prod}")
                }
            } else {
                let lit = format!("lit::<T>({coef:?}) * ({prod})");
                if k == 0 {
                    lit
                } else {
                    format!(" + {lit}")
                }
            };
            expr.push_str(&piece);
        }
        writeln!(out, "        {expr},")?;
    }
    writeln!(out, "    ]\n}}\n")?;
    writeln!(
        out,
        "/// Number of multiplications of [`{name}`].\npub const {}_TERMS: usize = {count};\n",
        name.to_uppercase()
    )?;
    Ok(count)
}

fn main() -> BuildResult<()> {
    let mut out = String::new();
    writeln!(out, "// Generated by cga/build.rs from the metric of G(4,1). Do not edit.\n")?;
    for (kind, name) in
        [(Kind::Geometric, "GEOMETRIC"), (Kind::Outer, "OUTER"), (Kind::LeftContraction, "LEFT_CONTRACTION")]
    {
        let mut terms = vec![];
        for a in 0..32 {
            for b in 0..32 {
                for (k, c) in product(kind, a, b) {
                    terms.push((a, b, k, c));
                }
            }
        }
        writeln!(
            out,
            "/// Every non-zero term `(a, b, a*b blade, coefficient)` of the {} product of basis blades.",
            name.to_lowercase().replace('_', " ")
        )?;
        writeln!(out, "pub const {name}_TERMS: [(u8, u8, u8, f64); {}] = [", terms.len())?;
        for (a, b, k, c) in terms {
            writeln!(out, "    ({a}, {b}, {k}, {c:?}),")?;
        }
        writeln!(out, "];\n")?;
    }
    let names: Vec<String> = (0..32usize)
        .map(|m| {
            if m == 0 {
                return "1".to_string();
            }
            let idx = ["0", "1", "2", "3", "i"];
            format!("e{}", bits(m).iter().map(|&b| idx[b]).collect::<String>())
        })
        .collect();
    writeln!(out, "/// Blade names by bitmask (indices joined in the order 0 1 2 3 i).")?;
    writeln!(out, "pub const BLADE_NAMES: [&str; 32] = {:?};\n", names)?;
    for set in [
        "vector",
        "bivector",
        "trivector",
        "quadvector",
        "even",
        "odd",
        "motor",
        "rotor",
        "translator",
        "line",
        "plane",
    ] {
        let s = blade_set(set)?;
        writeln!(out, "/// Blades (bitmasks) of the `{set}` container, in order.")?;
        writeln!(out, "pub const {}_BLADES: [u8; {}] = {:?};\n", set.to_uppercase(), s.len(), s)?;
    }
    for &(name, kind, a, b, c, project) in KERNELS {
        emit_kernel(&mut out, name, kind, a, b, c, project)?;
    }
    let path = std::path::Path::new(&std::env::var("OUT_DIR")?).join("products.rs");
    std::fs::write(path, out)?;
    println!("cargo:rerun-if-changed=build.rs");
    Ok(())
}
