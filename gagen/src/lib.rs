//! # cdts-gagen: product tables and kernels from a metric
//!
//! One engine for every geometric algebra of the project, as gafro has one for CGA, PGA and DQ:
//! an algebra is its metric — the squares of an orthonormal basis (`+1`, `-1` or `0`) and, where
//! the algebra's own basis vectors are not orthonormal (CGA's `e0` and `e∞`), the change of basis
//! both ways. Blades are bitmasks over the algebra's basis vectors, a blade being the outer
//! product of its vectors in ascending bit order; products of orthonormal blades follow the
//! bitmask sign rule times the squares of the shared vectors. Outer product and left contraction
//! of blades are grade parts of the geometric product (`A_r ∧ B_s = <AB>_{r+s}`,
//! `A_r ⌋ B_s = <AB>_{s-r}`), the commutator is `½(AB - BA)`.
//!
//! The algebras' build scripts (`cga/build.rs`, `pga/build.rs`) call [`Generator::generate`] and
//! write its Rust source into `$OUT_DIR`. A kernel term outside its declared output blades is an
//! error, which fails the build: a wrong table can never be compiled in.

use std::collections::BTreeMap;
use std::error::Error;
use std::fmt::Write as _;

/// A linear combination of blades: `(bitmask, coefficient)`.
pub type Terms = Vec<(usize, f64)>;

/// The result of generation.
pub type GenResult<T> = Result<T, Box<dyn Error>>;

/// A metric: the squares of an orthonormal basis and the algebra's own basis in terms of it.
#[derive(Clone, Debug)]
pub struct Metric {
    /// Names of the algebra's basis vectors, in bit order (`["0", "1", "2", "3", "i"]`).
    pub names: Vec<&'static str>,
    squares: Vec<f64>,
    /// Algebra vector `k` in the orthonormal basis.
    to_orthonormal: Vec<Terms>,
    /// Orthonormal vector `k` in the algebra's basis.
    from_orthonormal: Vec<Terms>,
}

impl Metric {
    /// An algebra whose basis is orthonormal, with these squares (`0` for a degenerate vector).
    pub fn orthonormal(names: Vec<&'static str>, squares: Vec<f64>) -> Self {
        let unit: Vec<Terms> = (0..names.len()).map(|k| vec![(k, 1.0)]).collect();
        Metric { names, squares, to_orthonormal: unit.clone(), from_orthonormal: unit }
    }

    /// An algebra with its own basis, given in an orthonormal one of these squares, and back.
    pub fn with_basis(
        names: Vec<&'static str>,
        squares: Vec<f64>,
        to_orthonormal: Vec<Terms>,
        from_orthonormal: Vec<Terms>,
    ) -> Self {
        Metric { names, squares, to_orthonormal, from_orthonormal }
    }

    /// CGA G(4,1) in the null basis `e0, e1, e2, e3, e∞` (`e0·e∞ = -1`), through the orthonormal
    /// `e+, e1, e2, e3, e-` with `e0 = ½(e- - e+)`, `e∞ = e+ + e-`.
    pub fn conformal() -> Self {
        Metric::with_basis(
            vec!["0", "1", "2", "3", "i"],
            vec![1.0, 1.0, 1.0, 1.0, -1.0],
            vec![vec![(0, -0.5), (4, 0.5)], vec![(1, 1.0)], vec![(2, 1.0)], vec![(3, 1.0)], vec![(0, 1.0), (4, 1.0)]],
            vec![vec![(4, 0.5), (0, -1.0)], vec![(1, 1.0)], vec![(2, 1.0)], vec![(3, 1.0)], vec![(4, 0.5), (0, 1.0)]],
        )
    }

    /// Projective GA G(3,0,1): `e0² = 0`, `e1² = e2² = e3² = 1`.
    pub fn projective() -> Self {
        Metric::orthonormal(vec!["0", "1", "2", "3"], vec![0.0, 1.0, 1.0, 1.0])
    }

    /// Number of basis vectors.
    pub fn dim(&self) -> usize {
        self.names.len()
    }

    /// Number of blades, `2^dim`.
    pub fn blades(&self) -> usize {
        1 << self.dim()
    }

    fn bits(&self, mask: usize) -> Vec<usize> {
        (0..self.dim()).filter(|b| mask & (1 << b) != 0).collect()
    }

    /// A blade of one basis expanded in the other.
    fn change_basis(&self, mask: usize, vectors: &[Terms]) -> Terms {
        let mut acc: Vec<(Vec<usize>, f64)> = vec![(vec![], 1.0)];
        for b in self.bits(mask) {
            let mut next = vec![];
            for (seq, c) in &acc {
                for &(v, cv) in &vectors[b] {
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

    /// Geometric product of orthonormal blades: the reordering sign times the squares of the
    /// shared vectors, and the mask.
    fn orthonormal_product(&self, a: usize, b: usize) -> (f64, usize) {
        let mut swaps = 0;
        let mut x = a >> 1;
        while x != 0 {
            swaps += (x & b).count_ones();
            x >>= 1;
        }
        let mut s = if swaps % 2 == 0 { 1.0 } else { -1.0 };
        for k in self.bits(a & b) {
            s *= self.squares[k];
        }
        (s, a ^ b)
    }

    /// The geometric product of two of the algebra's blades.
    pub fn geometric(&self, a: usize, b: usize) -> Terms {
        let n = self.blades();
        let mut out = vec![0.0; n];
        for (oa, ca) in self.change_basis(a, &self.to_orthonormal) {
            for (ob, cb) in self.change_basis(b, &self.to_orthonormal) {
                let (s, m) = self.orthonormal_product(oa, ob);
                if s == 0.0 {
                    continue;
                }
                for (k, ck) in self.change_basis(m, &self.from_orthonormal) {
                    out[k] += s * ca * cb * ck;
                }
            }
        }
        (0..n).filter(|&k| out[k].abs() > 1e-12).map(|k| (k, out[k])).collect()
    }

    /// The product `kind` of two blades.
    pub fn product(&self, kind: Kind, a: usize, b: usize) -> Terms {
        let grade = |m: usize| m.count_ones() as i32;
        match kind {
            Kind::Geometric => self.geometric(a, b),
            Kind::Outer => self.geometric(a, b).into_iter().filter(|&(k, _)| grade(k) == grade(a) + grade(b)).collect(),
            Kind::LeftContraction => {
                self.geometric(a, b).into_iter().filter(|&(k, _)| grade(k) == grade(b) - grade(a)).collect()
            }
            Kind::Commutator => {
                let n = self.blades();
                let mut out = vec![0.0; n];
                for (k, c) in self.geometric(a, b) {
                    out[k] += 0.5 * c;
                }
                for (k, c) in self.geometric(b, a) {
                    out[k] -= 0.5 * c;
                }
                (0..n).filter(|&k| out[k].abs() > 1e-12).map(|k| (k, out[k])).collect()
            }
        }
    }

    /// The blades of the given grades, in ascending bitmask order.
    pub fn grades(&self, grades: &[u32]) -> Vec<usize> {
        (0..self.blades()).filter(|m| grades.contains(&m.count_ones())).collect()
    }

    /// A blade's name: `1`, or `e` and its vectors' names in bit order.
    pub fn blade_name(&self, mask: usize) -> String {
        if mask == 0 {
            return "1".to_string();
        }
        format!("e{}", self.bits(mask).iter().map(|&b| self.names[b]).collect::<String>())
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

/// A product of blades.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `AB`.
    Geometric,
    /// `A ∧ B`.
    Outer,
    /// `A ⌋ B`.
    LeftContraction,
    /// `½(AB - BA)`.
    Commutator,
}

/// A typed product to emit as one straight-line function: `name(a: left, b: right) -> output`.
/// Without `project`, a term outside `output` fails the generation: the kernel is closed.
#[derive(Clone, Copy, Debug)]
pub struct Kernel {
    /// Function name.
    pub name: &'static str,
    /// The product.
    pub kind: Kind,
    /// Blade set of the left factor.
    pub left: &'static str,
    /// Blade set of the right factor.
    pub right: &'static str,
    /// Blade set of the result.
    pub output: &'static str,
    /// Drop terms outside `output` (a projection) instead of failing.
    pub project: bool,
}

impl Kernel {
    /// A kernel (see the fields).
    pub const fn new(
        name: &'static str,
        kind: Kind,
        left: &'static str,
        right: &'static str,
        output: &'static str,
        project: bool,
    ) -> Self {
        Kernel { name, kind, left, right, output, project }
    }
}

/// The sandwich kernels `M X M̃` of a motor (a blade set named `motor`) for a grade's blade set
/// `grade` inside the even or odd part `part`: `motor_gp_{grade}` (the left product, closed) and
/// `{part}_gp_motor_to_{grade}` (the right one, projected back onto the grade).
pub fn sandwich(names: &'static [(&'static str, &'static str, &'static str, &'static str)]) -> Vec<Kernel> {
    names
        .iter()
        .flat_map(|&(left, right, grade, part)| {
            [
                Kernel::new(left, Kind::Geometric, "motor", grade, part, false),
                Kernel::new(right, Kind::Geometric, part, "motor", grade, true),
            ]
        })
        .collect()
}

/// Writes `source` to `$OUT_DIR/{file}` and asks Cargo to rerun the build script only when it
/// changes: what every algebra's `build.rs` ends with.
pub fn write_out(file: &str, source: &str) -> GenResult<()> {
    let path = std::path::Path::new(&std::env::var("OUT_DIR")?).join(file);
    std::fs::write(path, source)?;
    println!("cargo:rerun-if-changed=build.rs");
    Ok(())
}

/// Checks that the kernels checked in at `checked_in` (an algebra's `src/generated/products.rs`,
/// there to be read) are the ones its build script just generated (`generated`, from
/// `$OUT_DIR`). With `CDTS_REGENERATE=1` in the environment the file is rewritten instead; the
/// error says so. An algebra's test calls this.
pub fn check_checked_in(generated: &str, checked_in: &str, path: &str) -> Result<(), String> {
    if generated == checked_in {
        return Ok(());
    }
    if std::env::var_os("CDTS_REGENERATE").is_some() {
        return std::fs::write(path, generated).map_err(|e| format!("cannot write {path}: {e}"));
    }
    let differ = generated.lines().zip(checked_in.lines()).position(|(a, b)| a != b);
    let at = differ.map_or("in its length".to_string(), |k| format!("from line {}", k + 1));
    Err(format!(
        "{path} is not what the build script generates ({at}): run the tests with CDTS_REGENERATE=1 to rewrite \
         it, and commit it"
    ))
}

/// An algebra's metric and its named blade sets (the typed containers).
pub struct Generator {
    /// The metric.
    pub metric: Metric,
    /// Named blade sets, each in its container's coefficient order.
    pub sets: Vec<(&'static str, Vec<usize>)>,
    /// Sets closed under the geometric product whose blade products are emitted as a table
    /// `{SET}_PRODUCTS[i][j] = (k, sign)`: blade i times blade j is `sign` times blade k (`sign`
    /// 0 for a zero product). The generic sparse kernels read a motor algebra's from it.
    pub tables: Vec<&'static str>,
}

impl Generator {
    fn set(&self, name: &str) -> GenResult<&[usize]> {
        self.sets
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, s)| s.as_slice())
            .ok_or_else(|| format!("unknown blade set {name}").into())
    }

    /// The Rust source: full term tables of the geometric, outer and left-contraction products,
    /// blade names, the blade sets, and one function per kernel.
    pub fn generate(&self, header: &str, kernels: &[Kernel]) -> GenResult<String> {
        let m = &self.metric;
        let n = m.blades();
        let mut out = String::new();
        writeln!(out, "{header}\n")?;
        for (kind, name) in
            [(Kind::Geometric, "GEOMETRIC"), (Kind::Outer, "OUTER"), (Kind::LeftContraction, "LEFT_CONTRACTION")]
        {
            let mut terms = vec![];
            for a in 0..n {
                for b in 0..n {
                    for (k, c) in m.product(kind, a, b) {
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
            for &(a, b, k, c) in &terms {
                writeln!(out, "    ({a}, {b}, {k}, {c:?}),")?;
            }
            writeln!(out, "];\n")?;
            // The terms are in the order of `a`: row `a` is `ROWS[a]..ROWS[a + 1]`, so that a
            // product walks only the rows of its left operand's non-zero blades.
            let rows: Vec<usize> = (0..=n).map(|a| terms.iter().take_while(|t| t.0 < a).count()).collect();
            writeln!(out, "/// Where each left blade's terms start in [`{name}_TERMS`] (and where they end).")?;
            writeln!(out, "pub const {name}_ROWS: [u16; {}] = {:?};\n", n + 1, rows)?;
            if kind == Kind::Outer {
                // One grade of a wedge costs only its own terms (the pseudoscalar of a point and a
                // sphere: 32 of G(4,1)'s 243).
                writeln!(out, "/// [`OUTER_TERMS`] grouped by the grade of the result blade.")?;
                writeln!(out, "pub const OUTER_TERMS_BY_GRADE: [&[(u8, u8, u8, f64)]; {}] = [", m.dim() + 1)?;
                for grade in 0..=m.dim() as u32 {
                    let of_grade = terms.iter().filter(|t| t.2.count_ones() == grade);
                    let listed: Vec<String> = of_grade.map(|(a, b, k, c)| format!("({a}, {b}, {k}, {c:?})")).collect();
                    writeln!(out, "    &[{}],", listed.join(", "))?;
                }
                writeln!(out, "];\n")?;
            }
        }
        let names: Vec<String> = (0..n).map(|b| m.blade_name(b)).collect();
        writeln!(out, "/// Blade names by bitmask (indices joined in the order {}).", m.names.join(" "))?;
        writeln!(out, "pub const BLADE_NAMES: [&str; {n}] = {:?};\n", names)?;
        for (set, blades) in &self.sets {
            writeln!(out, "/// Blades (bitmasks) of the `{set}` container, in order.")?;
            writeln!(out, "pub const {}_BLADES: [u8; {}] = {:?};\n", set.to_uppercase(), blades.len(), blades)?;
        }
        for set in &self.tables {
            self.emit_table(&mut out, set)?;
        }
        for k in kernels {
            self.emit_kernel(&mut out, k)?;
        }
        Ok(out)
    }

    /// `{SET}_PRODUCTS`: the geometric product of the set's blades, each a signed blade of the
    /// set or zero. A product outside the set, or with a coefficient other than ±1, is an error.
    fn emit_table(&self, out: &mut String, name: &str) -> GenResult<()> {
        let set = self.set(name)?;
        let mut rows = vec![];
        for &a in set {
            let mut row = vec![];
            for &b in set {
                let entry = match self.metric.geometric(a, b).as_slice() {
                    [] => (0, 0),
                    &[(k, c)] if c == 1.0 || c == -1.0 => {
                        let slot = set
                            .iter()
                            .position(|&m| m == k)
                            .ok_or_else(|| format!("{name}: blade {a:b} times {b:b} is {k:b}, outside the set"))?;
                        (slot, c as i8)
                    }
                    terms => {
                        return Err(format!("{name}: blade {a:b} times {b:b} is {terms:?}, not a signed blade").into())
                    }
                };
                row.push(format!("({}, {})", entry.0, entry.1));
            }
            rows.push(format!("    [{}],", row.join(", ")));
        }
        let n = set.len();
        writeln!(out, "/// The geometric product on the `{name}` blades: `[i][j] = (k, sign)`, blade i times blade j")?;
        writeln!(out, "/// is `sign` times blade k (`sign` 0: the product vanishes).")?;
        writeln!(
            out,
            "pub const {}_PRODUCTS: [[(u8, i8); {n}]; {n}] = [\n{}\n];\n",
            name.to_uppercase(),
            rows.join("\n")
        )?;
        Ok(())
    }

    fn emit_kernel(&self, out: &mut String, k: &Kernel) -> GenResult<usize> {
        let (sa, sb, sc) = (self.set(k.left)?, self.set(k.right)?, self.set(k.output)?);
        let mut sums: Vec<Vec<(usize, usize, f64)>> = vec![vec![]; sc.len()];
        let mut count = 0;
        for (ia, &ma) in sa.iter().enumerate() {
            for (ib, &mb) in sb.iter().enumerate() {
                for (mk, coef) in self.metric.product(k.kind, ma, mb) {
                    match sc.iter().position(|&m| m == mk) {
                        Some(ic) => {
                            sums[ic].push((ia, ib, coef));
                            count += 1;
                        }
                        None if k.project => {}
                        None => {
                            return Err(
                                format!("{}: term in blade {mk:b} outside the output set {}", k.name, k.output).into()
                            )
                        }
                    }
                }
            }
        }
        let (na, nb, nc) = (sa.len(), sb.len(), sc.len());
        let op = match k.kind {
            Kind::Geometric => "*",
            Kind::Outer => "∧",
            Kind::LeftContraction => "⌋",
            Kind::Commutator => "×",
        };
        writeln!(
            out,
            "/// `{} {op} {} -> {}`: {count} multiplications (generated from the metric).",
            k.left, k.right, k.output
        )?;
        writeln!(out, "#[inline(always)]\n#[allow(clippy::all)]")?;
        writeln!(out, "pub fn {}<T: Scalar>(a: &[T; {na}], b: &[T; {nb}]) -> [T; {nc}] {{", k.name)?;
        writeln!(out, "    [")?;
        for terms in &sums {
            if terms.is_empty() {
                writeln!(out, "        T::zero(),")?;
                continue;
            }
            let mut expr = String::new();
            for (i, &(ia, ib, coef)) in terms.iter().enumerate() {
                let prod = format!("a[{ia}] * b[{ib}]");
                let first = i == 0;
                let piece = if coef == 1.0 {
                    if first {
                        prod
                    } else {
                        format!(" + {prod}")
                    }
                } else if coef == -1.0 {
                    if first {
                        format!("-({prod})")
                    } else {
                        format!(" - {prod}")
                    }
                } else if first {
                    format!("lit::<T>({coef:?}) * ({prod})")
                } else {
                    format!(" + lit::<T>({coef:?}) * ({prod})")
                };
                expr.push_str(&piece);
            }
            writeln!(out, "        {expr},")?;
        }
        writeln!(out, "    ]\n}}\n")?;
        writeln!(
            out,
            "/// Number of multiplications of [`{}`].\npub const {}_TERMS: usize = {count};\n",
            k.name,
            k.name.to_uppercase()
        )?;
        Ok(count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_metrics_square_as_declared() {
        let cga = Metric::conformal();
        // e0·e∞ = -1 (the symmetric part of e0 e∞), e0² = e∞² = 0, e1² = 1.
        let (e0, e1, ei) = (1, 2, 16);
        assert_eq!(cga.product(Kind::LeftContraction, e0, ei), vec![(0, -1.0)]);
        assert!(cga.geometric(e0, e0).is_empty() && cga.geometric(ei, ei).is_empty());
        assert_eq!(cga.geometric(e1, e1), vec![(0, 1.0)]);
        let pga = Metric::projective();
        // e0² = 0, e1 e2 = e12 = -e2 e1, and the pseudoscalar squares to zero.
        assert!(pga.geometric(1, 1).is_empty() && pga.geometric(15, 15).is_empty());
        assert_eq!(pga.geometric(2, 4), vec![(6, 1.0)]);
        assert_eq!(pga.geometric(4, 2), vec![(6, -1.0)]);
        assert_eq!(pga.blade_name(6), "e12");
    }
}
