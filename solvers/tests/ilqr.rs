//! iLQR on problems with known optima, its derivatives, and MPC warm starts.

use cdts_solvers::{DoubleIntegrator, Dynamics, Ilqr, IlqrOptions, Mpc, ProblemError, StageResiduals, Status};
use nalgebra::{DMatrix, DVector};

/// General linear dynamics (no structure flag).
struct Linear {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
}

impl Dynamics for Linear {
    fn dimensions(&self) -> (usize, usize) {
        (self.a.nrows(), self.b.ncols())
    }
    fn step(&self, x: &DVector<f64>, u: &DVector<f64>, x_next: &mut DVector<f64>) {
        x_next.copy_from(&(&self.a * x + &self.b * u));
    }
    fn jacobians(&self, _: &DVector<f64>, _: &DVector<f64>, fx: &mut DMatrix<f64>, fu: &mut DMatrix<f64>) {
        fx.copy_from(&self.a);
        fu.copy_from(&self.b);
    }
}

/// `r_k = W (x - x_ref)` at every stage, `r_N = 3 W (x - x_ref)`.
struct Tracking {
    w: DMatrix<f64>,
    reference: DVector<f64>,
    n: usize,
}

impl StageResiduals for Tracking {
    fn dim(&self, _k: usize) -> usize {
        self.w.nrows()
    }
    fn evaluate(
        &mut self,
        k: usize,
        x: &DVector<f64>,
        r: &mut DVector<f64>,
        rx: &mut DMatrix<f64>,
    ) -> Result<(), ProblemError> {
        let s = if k == self.n { 3.0 } else { 1.0 };
        let m = self.w.nrows();
        r.rows_mut(0, m).copy_from(&(&self.w * (x - &self.reference) * s));
        rx.rows_mut(0, m).copy_from(&(&self.w * s));
        Ok(())
    }
}

/// The LQ optimum by eliminating the states: `x = Φ x0 + Γ u`, then the dense normal equations.
fn dense_optimum(a: &DMatrix<f64>, b: &DMatrix<f64>, cost: &Tracking, r: f64, x0: &DVector<f64>) -> DVector<f64> {
    let (nx, nu, n) = (a.nrows(), b.ncols(), cost.n);
    let m = cost.w.nrows();
    let rows = m * (n + 1) + nu * n;
    let mut jac = DMatrix::zeros(rows, nu * n);
    let mut rhs = DVector::zeros(rows);
    // Stage k's state: A^k x0 + Σ_{j<k} A^{k-1-j} B u_j.
    let mut powers = vec![DMatrix::identity(nx, nx)];
    for k in 1..=n {
        powers.push(a * &powers[k - 1]);
    }
    for k in 0..=n {
        let s = if k == n { 3.0 } else { 1.0 };
        let free = &powers[k] * x0 - &cost.reference;
        rhs.rows_mut(k * m, m).copy_from(&(-(&cost.w * free) * s));
        for j in 0..k {
            let block = &cost.w * &powers[k - 1 - j] * b * s;
            jac.view_mut((k * m, j * nu), (m, nu)).copy_from(&block);
        }
    }
    for j in 0..n * nu {
        jac[(m * (n + 1) + j, j)] = r.sqrt();
    }
    (jac.transpose() * &jac).cholesky().unwrap().solve(&(jac.transpose() * rhs))
}

fn lq() -> (Linear, Tracking, DVector<f64>) {
    let nx = 4;
    let a = DMatrix::from_fn(nx, nx, |i, j| if i == j { 1.0 } else { 0.1 * ((i * 7 + j * 3) as f64).sin() });
    let b = DMatrix::from_fn(nx, 2, |i, j| 0.2 * ((i + 2 * j) as f64).cos());
    let w = DMatrix::from_fn(3, nx, |i, j| if i == j { 1.0 } else { 0.3 * ((i + j) as f64).sin() });
    let reference = DVector::from_vec(vec![0.5, -0.2, 0.1, 0.3]);
    (Linear { a, b }, Tracking { w, reference, n: 8 }, DVector::from_vec(vec![1.0, 0.0, -0.5, 0.2]))
}

#[test]
fn one_iteration_solves_a_linear_quadratic_problem() {
    let (dynamics, mut cost, x0) = lq();
    let exact = dense_optimum(&dynamics.a, &dynamics.b, &cost, 0.1, &x0);
    let mut ilqr = Ilqr::new(4, 2, 8, 3);
    let options =
        IlqrOptions { max_iterations: 1, control_weight: vec![0.1; 2], regularisation: 0.0, ..IlqrOptions::default() };
    let report = ilqr.solve(&dynamics, &mut cost, &x0, &options);
    assert_eq!(report.iterations, 1);
    let us: Vec<f64> = ilqr.controls().iter().flat_map(|u| u.iter().copied()).collect();
    let err = (DVector::from_vec(us) - &exact).amax();
    assert!(err < 1e-10, "one Riccati pass vs the dense KKT solution: {err}");
    // More iterations change nothing and report convergence.
    let report = ilqr.solve(&dynamics, &mut cost, &x0, &IlqrOptions { max_iterations: 10, ..options });
    assert_eq!(report.status, Status::Converged, "{report:?}");
}

#[test]
fn the_double_integrator_structure_matches_the_dense_path() {
    let di = DoubleIntegrator { dof: 3, dt: 0.01 };
    let (nx, nu) = di.dimensions();
    let (mut fx, mut fu) = (DMatrix::zeros(nx, nu * 2), DMatrix::zeros(nx, nu));
    di.jacobians(&DVector::zeros(nx), &DVector::zeros(nu), &mut fx, &mut fu);
    // Its Jacobians by central differences.
    let x = DVector::from_fn(nx, |i, _| (i as f64).sin());
    let u = DVector::from_fn(nu, |i, _| (i as f64).cos());
    let h = 1e-6;
    for j in 0..nx + nu {
        let (mut xp, mut xm, mut up, mut um) = (x.clone(), x.clone(), u.clone(), u.clone());
        if j < nx {
            xp[j] += h;
            xm[j] -= h;
        } else {
            up[j - nx] += h;
            um[j - nx] -= h;
        }
        let (mut fp, mut fm) = (DVector::zeros(nx), DVector::zeros(nx));
        di.step(&xp, &up, &mut fp);
        di.step(&xm, &um, &mut fm);
        let column = (fp - fm) / (2.0 * h);
        let analytic = if j < nx { fx.column(j).into_owned() } else { fu.column(j - nx).into_owned() };
        assert!((column - analytic).amax() < 1e-9);
    }
    // The structured backward pass equals the dense one.
    let dense = Linear { a: fx.clone(), b: fu.clone() };
    let w = DMatrix::from_fn(4, nx, |i, j| if i == j { 1.0 } else { 0.2 * ((i * 2 + j) as f64).cos() });
    let mut cost = Tracking { w, reference: DVector::from_element(nx, 0.3), n: 10 };
    let options = IlqrOptions { max_iterations: 3, control_weight: vec![1e-4; nu], ..IlqrOptions::default() };
    let x0 = DVector::from_fn(nx, |i, _| 0.1 * i as f64);
    let (mut a, mut b) = (Ilqr::new(nx, nu, 10, 4), Ilqr::new(nx, nu, 10, 4));
    a.solve(&di, &mut cost, &x0, &options);
    b.solve(&dense, &mut cost, &x0, &options);
    for (ua, ub) in a.controls().iter().zip(b.controls()) {
        assert!((ua - ub).amax() < 1e-9);
    }
}

#[test]
fn control_bounds_and_failures() {
    let (dynamics, mut cost, x0) = lq();
    let mut ilqr = Ilqr::new(4, 2, 8, 3);
    let options = IlqrOptions {
        control_weight: vec![1e-3; 2],
        lower: Some(vec![-0.05; 2]),
        upper: Some(vec![0.05; 2]),
        ..IlqrOptions::default()
    };
    let report = ilqr.solve(&dynamics, &mut cost, &x0, &options);
    assert!(report.cost < report.initial_cost);
    assert!(ilqr.controls().iter().all(|u| u.iter().all(|v| v.abs() <= 0.05 + 1e-15)));
    // A non-finite initial state is a status, not a panic.
    let bad = ilqr.solve(&dynamics, &mut cost, &DVector::from_element(4, f64::NAN), &options);
    assert!(matches!(bad.status, Status::Failed(_)));
}

#[test]
fn mpc_tracks_with_warm_starts() {
    let di = DoubleIntegrator { dof: 2, dt: 0.01 };
    let w = DMatrix::from_fn(2, 4, |i, j| if i == j { 10.0 } else { 0.0 });
    let mut cost = Tracking { w, reference: DVector::from_vec(vec![0.3, -0.2, 0.0, 0.0]), n: 10 };
    let options = IlqrOptions { max_iterations: 2, control_weight: vec![1e-3; 2], ..IlqrOptions::default() };
    let mut mpc = Mpc::new(4, 2, 10, 2, options);
    let mut x = DVector::zeros(4);
    let (mut u, mut next) = (DVector::zeros(2), DVector::zeros(4));
    for _ in 0..300 {
        let report = mpc.step(&di, &mut cost, &x, &mut u);
        assert!(!matches!(report.status, Status::Failed(_)));
        di.step(&x, &u, &mut next);
        x.copy_from(&next);
    }
    assert!((x[0] - 0.3).abs() < 1e-3 && (x[1] + 0.2).abs() < 1e-3, "{x}");
}

#[test]
fn a_warm_start_carried_to_another_controller_resumes_it_bit_for_bit() {
    let di = DoubleIntegrator { dof: 2, dt: 0.01 };
    let w = DMatrix::from_fn(2, 4, |i, j| if i == j { 10.0 } else { 0.0 });
    let mut cost = Tracking { w, reference: DVector::from_vec(vec![0.3, -0.2, 0.0, 0.0]), n: 10 };
    let options = IlqrOptions { max_iterations: 2, control_weight: vec![1e-3; 2], ..IlqrOptions::default() };
    let mut a = Mpc::new(4, 2, 10, 2, options.clone());
    assert!(a.warm_start().is_none());
    let x = DVector::from_vec(vec![0.05, 0.02, 0.1, -0.1]);
    let mut u = DVector::zeros(2);
    for _ in 0..5 {
        a.step(&di, &mut cost, &x, &mut u);
    }
    let warm: Vec<DVector<f64>> = a.warm_start().expect("warm after a step").to_vec();
    let (mut b, mut cold) = (Mpc::new(4, 2, 10, 2, options.clone()), Mpc::new(4, 2, 10, 2, options));
    assert!(
        !b.set_warm_start(&warm[1..]) && !b.set_warm_start(&vec![DVector::zeros(3); 10]) && b.warm_start().is_none()
    );
    assert!(b.set_warm_start(&warm));
    let (mut ua, mut ub, mut uc) = (DVector::zeros(2), DVector::zeros(2), DVector::zeros(2));
    let ra = a.step(&di, &mut cost, &x, &mut ua);
    let rb = b.step(&di, &mut cost, &x, &mut ub);
    let rc = cold.step(&di, &mut cost, &x, &mut uc);
    assert_eq!((ua, ra.clone()), (ub, rb));
    // From zero controls the first rollout costs more: the warm start is what was carried.
    assert!(rc.initial_cost > ra.initial_cost * 1.01, "{rc:?} {ra:?}");
    b.reset();
    assert!(b.warm_start().is_none());
}
