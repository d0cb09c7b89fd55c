//! Iterative LQR (Gauss-Newton DDP) for `min Σ_k ½|r_k(x_k)|² + ½ u_kᵀ R u_k + ½|r_N(x_N)|²`
//! subject to `x_{k+1} = f(x_k, u_k)`.
//!
//! The cost Hessians are the Gauss-Newton ones (`r_xᵀ r_x`); the backward pass is regularised
//! on `Q_uu` (Levenberg-style, adapted); the forward pass has a backtracking line search on the
//! true cost; controls may be boxed (clamped in the forward pass, their feedback rows dropped);
//! equality constraints enter as penalty residuals (weights on rows of `r_k`). Warm starts take a
//! control sequence (MPC shifts its previous one). The solver owns every buffer: after
//! [`Ilqr::new`], iterations allocate nothing.
//!
//! [`DoubleIntegrator`] is the joint-space plant of the paper (`x = [q; v]`, `u = q̈`) with its
//! constant, sparse `A` and `B`, whose products the backward pass exploits.

use crate::least_squares::Status;
use crate::linalg::{
    backward_substitute_many, cholesky_in_place, cholesky_solve, column, dot, forward_substitute_many,
};
use crate::problem::ProblemError;
use nalgebra::{DMatrix, DVector};

/// Discrete dynamics `x_{k+1} = f(x_k, u_k)`.
pub trait Dynamics {
    /// `(dim x, dim u)`.
    fn dimensions(&self) -> (usize, usize);
    /// `x_next = f(x, u)`.
    fn step(&self, x: &DVector<f64>, u: &DVector<f64>, x_next: &mut DVector<f64>);
    /// `f_x` and `f_u` at `(x, u)` (every entry).
    fn jacobians(&self, x: &DVector<f64>, u: &DVector<f64>, fx: &mut DMatrix<f64>, fu: &mut DMatrix<f64>);
    /// The double integrator's structure, if this is one (`n` joints, time step `dt`): lets the
    /// backward pass use block products instead of dense ones.
    fn double_integrator(&self) -> Option<(usize, f64)> {
        None
    }
}

/// `q⁺ = q + dt v + ½ dt² a`, `v⁺ = v + dt a`: exact for a constant acceleration over the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DoubleIntegrator {
    /// Number of joints.
    pub dof: usize,
    /// Time step (s).
    pub dt: f64,
}

impl Dynamics for DoubleIntegrator {
    fn dimensions(&self) -> (usize, usize) {
        (2 * self.dof, self.dof)
    }
    fn step(&self, x: &DVector<f64>, u: &DVector<f64>, x_next: &mut DVector<f64>) {
        let (n, dt) = (self.dof, self.dt);
        for i in 0..n {
            x_next[i] = x[i] + dt * x[n + i] + 0.5 * dt * dt * u[i];
            x_next[n + i] = x[n + i] + dt * u[i];
        }
    }
    fn jacobians(&self, _x: &DVector<f64>, _u: &DVector<f64>, fx: &mut DMatrix<f64>, fu: &mut DMatrix<f64>) {
        let (n, dt) = (self.dof, self.dt);
        fx.fill_with_identity();
        fu.fill(0.0);
        for i in 0..n {
            fx[(i, n + i)] = dt;
            fu[(i, i)] = 0.5 * dt * dt;
            fu[(n + i, i)] = dt;
        }
    }
    fn double_integrator(&self) -> Option<(usize, f64)> {
        Some((self.dof, self.dt))
    }
}

/// State residuals of every stage (`k < N`) and of the terminal state (`k = N`).
pub trait StageResiduals {
    /// Number of rows of `r_k`.
    fn dim(&self, k: usize) -> usize;
    /// Writes `r_k(x)` and `∂r_k/∂x` (rows `0..dim(k)`, every entry).
    fn evaluate(
        &mut self,
        k: usize,
        x: &DVector<f64>,
        r: &mut DVector<f64>,
        rx: &mut DMatrix<f64>,
    ) -> Result<(), ProblemError>;
}

/// iLQR options.
#[derive(Clone, Debug, PartialEq)]
pub struct IlqrOptions {
    /// Iteration budget.
    pub max_iterations: usize,
    /// Diagonal of `R`.
    pub control_weight: Vec<f64>,
    /// Control bounds.
    pub lower: Option<Vec<f64>>,
    /// Control bounds.
    pub upper: Option<Vec<f64>>,
    /// Converged when the relative cost decrease of an iteration is below this.
    pub tolerance: f64,
    /// Initial `Q_uu` regularisation.
    pub regularisation: f64,
}

impl Default for IlqrOptions {
    fn default() -> Self {
        IlqrOptions {
            max_iterations: 50,
            control_weight: Vec::new(),
            lower: None,
            upper: None,
            tolerance: 1e-9,
            regularisation: 1e-9,
        }
    }
}

/// The result of a solve (the trajectory stays in the solver: [`Ilqr::states`], [`Ilqr::controls`]).
#[derive(Clone, Debug, PartialEq)]
pub struct IlqrReport {
    /// How it ended.
    pub status: Status,
    /// Iterations.
    pub iterations: usize,
    /// Cost of the initial (warm-start) rollout.
    pub initial_cost: f64,
    /// Final cost.
    pub cost: f64,
}

/// The iLQR solver and its buffers, for horizon `N`.
#[derive(Clone, Debug)]
pub struct Ilqr {
    n: usize,
    nx: usize,
    nu: usize,
    xs: Vec<DVector<f64>>,
    us: Vec<DVector<f64>>,
    xs_new: Vec<DVector<f64>>,
    us_new: Vec<DVector<f64>>,
    gains: Vec<DMatrix<f64>>,
    feedforward: Vec<DVector<f64>>,
    fx: DMatrix<f64>,
    fu: DMatrix<f64>,
    /// Stage residuals and their Jacobians along the current trajectory (kept from the accepted
    /// rollout, so that the backward pass does not evaluate them again) and along the trial one.
    rs: Vec<DVector<f64>>,
    rxs: Vec<DMatrix<f64>>,
    rs_new: Vec<DVector<f64>>,
    rxs_new: Vec<DMatrix<f64>>,
    vx: DVector<f64>,
    vxx: DMatrix<f64>,
    qx: DVector<f64>,
    qu: DVector<f64>,
    qxx: DMatrix<f64>,
    quu: DMatrix<f64>,
    qux: DMatrix<f64>,
    vxx_fx: DMatrix<f64>,
    vxx_fu: DMatrix<f64>,
    column: DVector<f64>,
    dx: DVector<f64>,
    clamped: Vec<bool>,
    /// The rows `[first, end)` outside which a column of a stage's `r_x` is zero.
    spans: Vec<(usize, usize)>,
    /// `-Q_ux`, then `K`, row-major (the multi-right-hand-side solve's layout).
    gain_rows: Vec<f64>,
}

fn clamp(u: &mut DVector<f64>, options: &IlqrOptions, clamped: &mut [bool]) {
    for i in 0..u.len() {
        let mut v = u[i];
        if let Some(l) = &options.lower {
            v = v.max(l[i]);
        }
        if let Some(h) = &options.upper {
            v = v.min(h[i]);
        }
        clamped[i] = v != u[i];
        u[i] = v;
    }
}

/// `qxx = r_xᵀ r_x`, `qx = r_xᵀ r` over the first `m` rows, as dot products of the (contiguous)
/// columns, each over the rows where both columns can be non-zero. A stage's residuals are
/// usually blocks — task rows that depend on the configuration, penalty rows on the velocities —
/// so most pairs of columns overlap in few rows or none (the skipped products are exact zeros).
/// A free function: separate borrows let the compiler keep the loops tight.
fn gauss_newton_terms(
    r: &DVector<f64>,
    rx: &DMatrix<f64>,
    m: usize,
    qxx: &mut DMatrix<f64>,
    qx: &mut DVector<f64>,
    spans: &mut [(usize, usize)],
) {
    let nx = rx.ncols();
    for (i, span) in spans.iter_mut().enumerate().take(nx) {
        let c = column(rx, i, 0..m);
        let first = c.iter().position(|&v| v != 0.0).unwrap_or(m);
        let end = c.iter().rposition(|&v| v != 0.0).map_or(first, |last| last + 1);
        *span = (first, end);
    }
    for i in 0..nx {
        let (lo_i, hi_i) = spans[i];
        for j in i..nx {
            let (lo, hi) = (lo_i.max(spans[j].0), hi_i.min(spans[j].1));
            let v = if lo < hi { dot(column(rx, i, lo..hi), column(rx, j, lo..hi)) } else { 0.0 };
            qxx[(i, j)] = v;
            qxx[(j, i)] = v;
        }
        qx[i] = if lo_i < hi_i { dot(column(rx, i, lo_i..hi_i), &r.as_slice()[lo_i..hi_i]) } else { 0.0 };
    }
}

/// Marks the controls sitting on a bound.
fn at_bounds(u: &DVector<f64>, options: &IlqrOptions, out: &mut [bool]) {
    for i in 0..u.len() {
        let low = options.lower.as_ref().is_some_and(|l| u[i] <= l[i]);
        let high = options.upper.as_ref().is_some_and(|h| u[i] >= h[i]);
        out[i] = low || high;
    }
}

impl Ilqr {
    /// The bytes [`Ilqr::new`] allocates for these sizes (its trajectories, gains and stage
    /// residual Jacobians), or `None` where the count overflows: a caller checks a request
    /// against its memory before building the solver.
    pub fn workspace_bytes(nx: usize, nu: usize, n: usize, m: usize) -> Option<usize> {
        let per_stage = [2 * nx, 3 * nu, nu.checked_mul(nx)?, 2 * m, 2 * m.checked_mul(nx)?]
            .iter()
            .try_fold(0usize, |a, &b| a.checked_add(b))?;
        let fixed = 8 * nx * nx + 4 * nu * nx + 4 * nx + 2 * nu;
        n.checked_add(1)?.checked_mul(per_stage)?.checked_add(fixed)?.checked_mul(8)
    }

    /// Buffers for `nx` states, `nu` controls, horizon `n` and at most `m` residual rows per stage.
    pub fn new(nx: usize, nu: usize, n: usize, m: usize) -> Self {
        Ilqr {
            n,
            nx,
            nu,
            xs: vec![DVector::zeros(nx); n + 1],
            us: vec![DVector::zeros(nu); n],
            xs_new: vec![DVector::zeros(nx); n + 1],
            us_new: vec![DVector::zeros(nu); n],
            gains: vec![DMatrix::zeros(nu, nx); n],
            feedforward: vec![DVector::zeros(nu); n],
            fx: DMatrix::zeros(nx, nx),
            fu: DMatrix::zeros(nx, nu),
            rs: vec![DVector::zeros(m); n + 1],
            rxs: vec![DMatrix::zeros(m, nx); n + 1],
            rs_new: vec![DVector::zeros(m); n + 1],
            rxs_new: vec![DMatrix::zeros(m, nx); n + 1],
            vx: DVector::zeros(nx),
            vxx: DMatrix::zeros(nx, nx),
            qx: DVector::zeros(nx),
            qu: DVector::zeros(nu),
            qxx: DMatrix::zeros(nx, nx),
            quu: DMatrix::zeros(nu, nu),
            qux: DMatrix::zeros(nu, nx),
            vxx_fx: DMatrix::zeros(nx, nx),
            vxx_fu: DMatrix::zeros(nx, nu),
            column: DVector::zeros(nu),
            dx: DVector::zeros(nx),
            clamped: vec![false; nu],
            spans: vec![(0, 0); nx],
            gain_rows: vec![0.0; nu * nx],
        }
    }

    /// The horizon.
    pub fn horizon(&self) -> usize {
        self.n
    }

    /// The state trajectory `x_0 .. x_N` of the last solve.
    pub fn states(&self) -> &[DVector<f64>] {
        &self.xs
    }

    /// The controls `u_0 .. u_{N-1}` of the last solve.
    pub fn controls(&self) -> &[DVector<f64>] {
        &self.us
    }

    /// Sets the warm-start controls.
    pub fn set_controls(&mut self, us: &[DVector<f64>]) {
        for (a, b) in self.us.iter_mut().zip(us) {
            a.copy_from(b);
        }
    }

    /// Shifts the controls one step (MPC warm start): `u_k ← u_{k+1}`, the last one repeated.
    pub fn shift(&mut self) {
        self.us.rotate_left(1);
        if self.n >= 2 {
            let (head, tail) = self.us.split_at_mut(self.n - 1);
            tail[0].copy_from(&head[self.n - 2]);
        }
    }

    /// The cost of stage k of the trial trajectory, its residual and Jacobian kept in `rs_new[k]`,
    /// `rxs_new[k]`.
    fn stage_cost<C: StageResiduals>(
        &mut self,
        cost: &mut C,
        k: usize,
        options: &IlqrOptions,
    ) -> Result<f64, ProblemError> {
        let m = cost.dim(k);
        cost.evaluate(k, &self.xs_new[k], &mut self.rs_new[k], &mut self.rxs_new[k])?;
        let mut c = 0.5 * self.rs_new[k].rows(0, m).norm_squared();
        if k < self.n {
            let u = &self.us_new[k];
            for i in 0..self.nu {
                c += 0.5 * options.control_weight.get(i).copied().unwrap_or(0.0) * u[i] * u[i];
            }
        }
        Ok(c)
    }

    /// Makes the trial trajectory (states, controls, residuals) the current one.
    fn accept(&mut self) {
        std::mem::swap(&mut self.xs, &mut self.xs_new);
        std::mem::swap(&mut self.us, &mut self.us_new);
        std::mem::swap(&mut self.rs, &mut self.rs_new);
        std::mem::swap(&mut self.rxs, &mut self.rxs_new);
    }

    /// Rolls out `us_new` from `x0` (with feedback `K (x - x̄)` and step `α k`) and returns its cost.
    fn rollout<D: Dynamics, C: StageResiduals>(
        &mut self,
        dynamics: &D,
        cost: &mut C,
        x0: &DVector<f64>,
        alpha: Option<f64>,
        options: &IlqrOptions,
    ) -> Result<f64, ProblemError> {
        self.xs_new[0].copy_from(x0);
        let mut total = 0.0;
        for k in 0..self.n {
            if let Some(alpha) = alpha {
                self.dx.copy_from(&self.xs_new[k]);
                self.dx -= &self.xs[k];
                for i in 0..self.nu {
                    let mut v = self.us[k][i] + alpha * self.feedforward[k][i];
                    for j in 0..self.nx {
                        v += self.gains[k][(i, j)] * self.dx[j];
                    }
                    self.us_new[k][i] = v;
                }
            } else {
                let (a, b) = (&mut self.us_new[k], &self.us[k]);
                a.copy_from(b);
            }
            clamp(&mut self.us_new[k], options, &mut self.clamped);
            let (head, tail) = self.xs_new.split_at_mut(k + 1);
            dynamics.step(&head[k], &self.us_new[k], &mut tail[0]);
            total += self.stage_cost(cost, k, options)?;
        }
        total += self.stage_cost(cost, self.n, options)?;
        if !total.is_finite() {
            return Err(ProblemError::new("the rollout diverged (non-finite cost)"));
        }
        Ok(total)
    }

    /// `qxx += fxᵀ Vxx fx`, `qux = fuᵀ Vxx fx`, `quu += fuᵀ Vxx fu`, `qx += fxᵀ Vx`, `qu += fuᵀ Vx`.
    fn propagate(&mut self, structure: Option<(usize, f64)>) {
        let (nx, nu) = (self.nx, self.nu);
        match structure {
            Some((n, dt)) => {
                // A = [I dtI; 0 I], B = [½dt² I; dt I]: block products in O(n²).
                let h = 0.5 * dt * dt;
                let v = &self.vxx;
                // vxx_fx = Vxx A: columns [V_:q, V_:q dt + V_:v].
                for i in 0..nx {
                    for j in 0..n {
                        self.vxx_fx[(i, j)] = v[(i, j)];
                        self.vxx_fx[(i, n + j)] = dt * v[(i, j)] + v[(i, n + j)];
                    }
                    for j in 0..nu {
                        self.vxx_fu[(i, j)] = h * v[(i, j)] + dt * v[(i, n + j)];
                    }
                }
                // Aᵀ M: rows [M_q:, dt M_q: + M_v:]; Bᵀ M: rows h M_q: + dt M_v:.
                for j in 0..nx {
                    for i in 0..n {
                        let (mq, mv) = (self.vxx_fx[(i, j)], self.vxx_fx[(n + i, j)]);
                        self.qxx[(i, j)] += mq;
                        self.qxx[(n + i, j)] += dt * mq + mv;
                        self.qux[(i, j)] = h * mq + dt * mv;
                    }
                }
                for j in 0..nu {
                    for i in 0..n {
                        self.quu[(i, j)] += h * self.vxx_fu[(i, j)] + dt * self.vxx_fu[(n + i, j)];
                    }
                }
                for i in 0..n {
                    let (gq, gv) = (self.vx[i], self.vx[n + i]);
                    self.qx[i] += gq;
                    self.qx[n + i] += dt * gq + gv;
                    self.qu[i] += h * gq + dt * gv;
                }
            }
            None => {
                for i in 0..nx {
                    for j in 0..nx {
                        self.vxx_fx[(i, j)] = (0..nx).map(|p| self.vxx[(i, p)] * self.fx[(p, j)]).sum();
                    }
                    for j in 0..nu {
                        self.vxx_fu[(i, j)] = (0..nx).map(|p| self.vxx[(i, p)] * self.fu[(p, j)]).sum();
                    }
                }
                for i in 0..nx {
                    for j in 0..nx {
                        self.qxx[(i, j)] += (0..nx).map(|p| self.fx[(p, i)] * self.vxx_fx[(p, j)]).sum::<f64>();
                    }
                    self.qx[i] += (0..nx).map(|p| self.fx[(p, i)] * self.vx[p]).sum::<f64>();
                }
                for i in 0..nu {
                    for j in 0..nx {
                        self.qux[(i, j)] = (0..nx).map(|p| self.fu[(p, i)] * self.vxx_fx[(p, j)]).sum();
                    }
                    for j in 0..nu {
                        self.quu[(i, j)] += (0..nx).map(|p| self.fu[(p, i)] * self.vxx_fu[(p, j)]).sum::<f64>();
                    }
                    self.qu[i] += (0..nx).map(|p| self.fu[(p, i)] * self.vx[p]).sum::<f64>();
                }
            }
        }
    }

    /// Gauss-Newton `r_xᵀ r_x` into `qxx` and `r_xᵀ r` into `qx`, for stage k of the current
    /// trajectory.
    fn residual_terms(&mut self, k: usize, m: usize) {
        gauss_newton_terms(&self.rs[k], &self.rxs[k], m, &mut self.qxx, &mut self.qx, &mut self.spans);
    }

    /// Zeroes the couplings of the clamped controls in `Q_uu`, `Q_u` and `Q_ux`.
    fn decouple_clamped(&mut self) {
        let (nx, nu) = (self.nx, self.nu);
        for i in (0..nu).filter(|&i| self.clamped[i]) {
            for j in (0..nu).filter(|&j| j != i) {
                self.quu[(i, j)] = 0.0;
                self.quu[(j, i)] = 0.0;
            }
            self.qu[i] = 0.0;
            for j in 0..nx {
                self.qux[(i, j)] = 0.0;
            }
        }
    }

    /// `Vxx = Qxx - Gᵀ G` from the rows of `G` in `gain_rows`: the upper triangle column by
    /// column (contiguous in column-major storage), mirrored.
    fn value_hessian(&mut self) {
        let (nx, nu) = (self.nx, self.nu);
        self.vxx.copy_from(&self.qxx);
        let (g, vxx) = (&self.gain_rows, self.vxx.as_mut_slice());
        for p in 0..nu {
            let row = &g[p * nx..(p + 1) * nx];
            for j in 0..nx {
                let coefficient = row[j];
                for (v, gi) in vxx[j * nx..j * nx + j + 1].iter_mut().zip(&row[..=j]) {
                    *v -= gi * coefficient;
                }
            }
        }
        for j in 0..nx {
            for i in j + 1..nx {
                self.vxx[(i, j)] = self.vxx[(j, i)];
            }
        }
    }

    /// The backward pass with regularisation `mu`; false if `Q_uu` is not positive definite.
    fn backward<D: Dynamics, C: StageResiduals>(
        &mut self,
        dynamics: &D,
        cost: &mut C,
        mu: f64,
        options: &IlqrOptions,
    ) -> Result<bool, ProblemError> {
        let (nx, nu) = (self.nx, self.nu);
        self.residual_terms(self.n, cost.dim(self.n));
        self.vx.copy_from(&self.qx);
        self.vxx.copy_from(&self.qxx);
        let structure = dynamics.double_integrator();
        for k in (0..self.n).rev() {
            self.residual_terms(k, cost.dim(k));
            self.quu.fill(0.0);
            for i in 0..nu {
                let w = options.control_weight.get(i).copied().unwrap_or(0.0);
                self.quu[(i, i)] = w + mu;
                self.qu[i] = w * self.us[k][i];
            }
            if structure.is_none() {
                dynamics.jacobians(&self.xs[k], &self.us[k], &mut self.fx, &mut self.fu);
            }
            self.propagate(structure);
            // Controls at a bound get no feedback (their rows of Q_uu are decoupled).
            at_bounds(&self.us[k], options, &mut self.clamped);
            self.decouple_clamped();
            if !cholesky_in_place(&mut self.quu) {
                return Ok(false);
            }
            // k = -Quu⁻¹ Qu, K = -Quu⁻¹ Qux.
            for i in 0..nu {
                self.column[i] = -self.qu[i];
            }
            cholesky_solve(&self.quu, &mut self.column);
            self.feedforward[k].copy_from(&self.column);
            // With Q_uu = L Lᵀ and G = -L⁻¹ Q_ux (all nx columns in one multi-right-hand-side
            // substitution, row-major): K = L⁻ᵀ G, and Q_uxᵀ K = -Gᵀ G, so
            // Vxx = Qxx - Gᵀ G is symmetric by construction; Vx = Qx + Q_uxᵀ k.
            let g = &mut self.gain_rows;
            for i in 0..nu {
                for j in 0..nx {
                    g[i * nx + j] = -self.qux[(i, j)];
                }
            }
            forward_substitute_many(&self.quu, g, nx);
            self.value_hessian();
            for i in 0..nx {
                self.vx[i] = self.qx[i] + dot(column(&self.qux, i, 0..nu), self.feedforward[k].as_slice());
            }
            backward_substitute_many(&self.quu, &mut self.gain_rows, nx);
            for j in 0..nx {
                for i in 0..nu {
                    self.gains[k][(i, j)] = self.gain_rows[i * nx + j];
                }
            }
        }
        Ok(true)
    }

    /// Solves from `x0`, warm-started with the controls already held (see [`Ilqr::set_controls`]).
    pub fn solve<D: Dynamics, C: StageResiduals>(
        &mut self,
        dynamics: &D,
        cost: &mut C,
        x0: &DVector<f64>,
        options: &IlqrOptions,
    ) -> IlqrReport {
        let failed = |e: ProblemError, it, c0| IlqrReport {
            status: Status::Failed(e),
            iterations: it,
            initial_cost: c0,
            cost: f64::NAN,
        };
        if x0.len() != self.nx || x0.iter().any(|v| !v.is_finite()) {
            return failed(
                ProblemError::new(format!("initial state: expected {} finite values", self.nx)),
                0,
                f64::NAN,
            );
        }
        let mut cost_value = match self.rollout(dynamics, cost, x0, None, options) {
            Ok(c) => c,
            Err(e) => return failed(e, 0, f64::NAN),
        };
        self.accept();
        let initial_cost = cost_value;
        let mut mu = options.regularisation;
        let mut status = Status::IterationLimit;
        let mut iterations = 0;
        while iterations < options.max_iterations {
            iterations += 1;
            let ok = match self.backward(dynamics, cost, mu, options) {
                Ok(ok) => ok,
                Err(e) => return failed(e, iterations, initial_cost),
            };
            if !ok {
                mu = (mu * 10.0).max(1e-6);
                if mu > 1e10 {
                    status = Status::Singular;
                    break;
                }
                continue;
            }
            let mut accepted = false;
            let mut alpha = 1.0;
            while alpha > 1e-4 {
                match self.rollout(dynamics, cost, x0, Some(alpha), options) {
                    Ok(c) if c < cost_value => {
                        let decrease = cost_value - c;
                        self.accept();
                        accepted = true;
                        let converged = decrease <= options.tolerance * cost_value.max(1e-300);
                        cost_value = c;
                        if converged {
                            status = Status::Converged;
                        }
                        break;
                    }
                    Ok(_) | Err(_) => alpha *= 0.5,
                }
            }
            if status == Status::Converged {
                break;
            }
            if accepted {
                mu = (mu / 10.0).max(options.regularisation);
            } else {
                // No decrease along the Newton direction: a (local) minimum, or too little damping.
                if mu >= 1e6 {
                    status = Status::Converged;
                    break;
                }
                mu = (mu * 100.0).max(1e-6);
            }
        }
        IlqrReport { status, iterations, initial_cost, cost: cost_value }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_newton_terms_skip_only_zero_products() {
        // Task rows on the first three columns, a penalty row per later column, a zero column,
        // a column with a hole, and rows past m that must be ignored.
        let (m, nx) = (9, 6);
        let mut rx = DMatrix::from_fn(m + 2, nx, |i, j| if i < 4 && j < 3 { ((i * nx + j) as f64).sin() } else { 0.0 });
        rx[(5, 3)] = 2.0;
        rx[(6, 4)] = -1.5;
        rx[(0, 4)] = 0.25;
        rx[(8, 4)] = 0.5;
        rx[(10, 5)] = 7.0; // beyond m
        let r = DVector::from_fn(m + 2, |i, _| 1.0 + i as f64);
        let (mut qxx, mut qx, mut spans) = (DMatrix::zeros(nx, nx), DVector::zeros(nx), vec![(0, 0); nx]);
        gauss_newton_terms(&r, &rx, m, &mut qxx, &mut qx, &mut spans);
        let j = rx.rows(0, m);
        assert!((qxx - j.transpose() * j).amax() < 1e-14);
        assert!((qx - j.transpose() * r.rows(0, m)).amax() < 1e-14);
        assert_eq!(spans[5], (m, m));
        assert_eq!(spans[4], (0, 9));
    }
}
