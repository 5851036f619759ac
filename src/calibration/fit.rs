//! The identification: per joint `j`,
//!
//! `tau_gain_j tau_meas_j + tau_bias_j = tau_rb_j(q, qd, qdd) + armature_j qdd_j + viscous_j qd_j
//!  + coulomb_j tanh(qd_j / epsilon) + offset_j`,
//!
//! with `tau_rb` the rigid-body torque of [`rnea::rnea`] (published inertias, payload) taken as
//! known. A constant in the measured torque could be `tau_bias` or `friction.offset`; one log
//! cannot tell them apart, so the constant is fitted as `friction.offset` (then every FMU, the
//! plant included, carries it) and `tau_bias = 0`. For a fixed `epsilon` the equation is linear
//! in `beta_j = (1, armature, viscous, coulomb, offset) / gain`: the regression
//! `tau_meas_j = beta_j . (tau_rb_j, qdd_j, qd_j, tanh(qd_j / epsilon), 1)`, the measurement on
//! the noisy side (written for the rigid-body torque instead, a joint with almost none, as the
//! last wrist without payload, would fit `theta = 0`). The Coulomb column is the smoothed `tanh`
//! of the raw velocities ([`Data::coulomb`]), the same filter as the measured torque. A gain the
//! logs do not determine (relative standard error above [`GAIN_REL_SE`]) is held at 1 and said
//! so. `1/gain`, armature, viscous and Coulomb friction are held non-negative (exact active-set solve, [`Normal::solve`]); robust Huber weights (k = 2 robust
//! sigmas, a few reweighting passes) keep outliers of a real log from pulling the fit.
//! `epsilon` (one scalar for all joints, as the FMUs have it) is found by a 1-D search on the
//! total normalised residual: a log-spaced grid, then golden-section refinement.
//! With `--payload`, the payload's mass and centre of mass (nonlinear in the COM) are found by
//! variable projection: Levenberg-Marquardt over the 4 payload parameters, whose residual is that
//! of the linear per-joint solve at those parameters.
//!
//! Standard errors: `sigma^2 H_FF^-1` with `sigma^2` the weighted residual variance, inflated by
//! the residuals' autocorrelation (the smoothing and slow model errors make neighbouring
//! residuals alike, and white-noise formulas would then claim too much).

use super::filter::{smooth, Smoother};
use super::log::Log;
use super::lsq::{huber, inflation, robust_sigma, Normal, Solution};
use super::progress::Progress;
use crate::robot::dynamics::crba::mass_matrix;
use crate::robot::dynamics::rnea::rnea;
use crate::robot::dynamics::DynModel;
use crate::robot::math;
use crate::robot::params::{Friction, Payload};
use nalgebra::{DMatrix, DVector, Matrix4, Vector3, Vector4, Vector6};

/// Names of the five per-joint parameters, in `theta` order. The regression itself is in
/// measured-torque units, `tau_meas = beta . (tau_rb, qdd, qd, tanh, 1)` with
/// `beta = (1, armature, viscous, coulomb, offset) / gain`: the measurement is the noisy side, and
/// a joint with little rigid-body torque cannot make the trivial `theta = 0` fit.
pub const PARAMS: [&str; 5] = [
    "tau_gain",
    "armature",
    "friction.viscous",
    "friction.coulomb",
    "friction.offset",
];
/// Which of them are held non-negative.
pub const NONNEG: [bool; 5] = [true, true, true, true, false];
/// Bounds of the epsilon search (rad/s). Below 0.01 rad/s the tanh is a step that RK4 at the
/// plant's 1 ms substep cannot follow on the light wrists (INTERFACE.md's stability rule).
pub const EPS_RANGE: (f64, f64) = (0.01, 1.0);
/// Huber's constant in robust sigmas.
pub const HUBER_K: f64 = 2.0;

/// Smoothed samples of every identification segment, concatenated.
#[derive(Clone, Debug, Default)]
pub struct Data {
    pub t: Vec<f64>,
    pub q: Vec<Vector6<f64>>,
    pub qd: Vec<Vector6<f64>>,
    pub qdd: Vec<Vector6<f64>>,
    pub tau: Vec<Vector6<f64>>,
    /// Lengths of the runs (one per segment) in the concatenation.
    pub runs: Vec<usize>,
    /// Raw velocities of the segments, concatenated, and each kept sample's smoothing window
    /// over them (start, value weights): the Coulomb term is smoothed from the raw samples.
    pub raw_qd: Vec<Vector6<f64>>,
    pub window: Vec<(usize, Vec<f64>)>,
    /// Variance of the noise in each sample's `qdd` (rad2/s4): the velocity noise variance
    /// per joint (estimated from raw minus smoothed velocity, white-noise assumption) times
    /// the sample's derivative gain. Used to correct the errors-in-variables bias.
    pub qdd_noise: Vec<Vector6<f64>>,
    /// The velocity noise's standard deviation per joint (rad/s).
    pub qd_noise: Vector6<f64>,
}

impl Data {
    pub fn len(&self) -> usize {
        self.t.len()
    }
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Smooth every segment of every log; segments shorter than two windows are left out and
    /// counted in the second value.
    pub fn from_logs(logs: &[Log], s: &Smoother) -> (Data, usize) {
        let mut d = Data::default();
        let mut skipped = 0;
        let mut ssq = Vector6::zeros();
        let mut nsq = 0usize;
        let mut gains = Vec::new();
        for log in logs {
            for seg in &log.segments {
                let sm = smooth(seg, s);
                if sm.t.len() < 4 * (s.degree + 2) {
                    skipped += 1;
                    continue;
                }
                d.runs.push(sm.t.len());
                let base = d.raw_qd.len();
                d.raw_qd.extend(seg.qd.iter().copied());
                d.window
                    .extend(sm.window.iter().map(|(lo, w)| (base + lo, w.clone())));
                for (m, &i) in sm.index.iter().enumerate() {
                    let diff = seg.qd[i] - sm.qd[m];
                    ssq += diff.component_mul(&diff) / sm.resid_gain[m].max(1e-6);
                    nsq += 1;
                }
                gains.extend(sm.deriv_gain.iter().copied());
                d.t.extend(sm.t);
                d.q.extend(sm.q);
                d.qd.extend(sm.qd);
                d.qdd.extend(sm.qdd);
                d.tau.extend(sm.tau);
            }
        }
        let var = ssq / nsq.max(1) as f64;
        d.qd_noise = var.map(f64::sqrt);
        d.qdd_noise = gains.iter().map(|g| var * *g).collect();
        (d, skipped)
    }

    /// `tanh(qd / eps)` of the raw samples, smoothed with each sample's own filter: the
    /// torque side is the smoothed measurement, so the strongly nonlinear Coulomb term must be
    /// smoothed after the tanh, not evaluated at the smoothed velocity (which differs near
    /// every reversal).
    pub fn coulomb(&self, eps: f64) -> Vec<Vector6<f64>> {
        let th: Vec<Vector6<f64>> = self
            .raw_qd
            .iter()
            .map(|v| v.map(|x| libm::tanh(x / eps)))
            .collect();
        self.window
            .iter()
            .map(|(lo, w)| {
                let mut acc = Vector6::zeros();
                for (m, wm) in w.iter().enumerate() {
                    acc += th[lo + m] * *wm;
                }
                acc
            })
            .collect()
    }
}

/// One joint's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointFit {
    /// gain, armature, viscous, coulomb, offset
    pub theta: [f64; 5],
    /// standard errors (0 where held at a bound)
    pub se: [f64; 5],
    pub at_bound: [bool; 5],
    /// The gain was not determined by the logs and is held at 1 ([`GAIN_REL_SE`]).
    pub gain_held: bool,
    /// Weighted RMS of the residual (N.m).
    pub rms: f64,
    /// Robust sigma of the residual (N.m).
    pub sigma: f64,
    /// Autocorrelation inflation applied to the variances.
    pub inflation: f64,
}

/// The whole identification result.
#[derive(Clone, Debug)]
pub struct Fit {
    pub joints: [JointFit; 6],
    pub epsilon: f64,
    pub payload: Payload,
    /// Standard errors of mass and COM (x, y, z), when the payload was fitted.
    pub payload_se: Option<[f64; 4]>,
    pub samples: usize,
    /// The residual (model minus mapped measurement) per sample of the identification data.
    pub residual: Vec<Vector6<f64>>,
}

impl Fit {
    pub fn gain(&self) -> Vector6<f64> {
        Vector6::from_fn(|j, _| self.joints[j].theta[0])
    }
    pub fn friction(&self) -> Friction {
        Friction {
            viscous: Vector6::from_fn(|j, _| self.joints[j].theta[2]),
            coulomb: Vector6::from_fn(|j, _| self.joints[j].theta[3]),
            offset: Vector6::from_fn(|j, _| self.joints[j].theta[4]),
            epsilon: self.epsilon,
        }
    }
    /// The calibrated dynamic model: `base` with the fitted payload, friction and armature.
    pub fn model(&self, base: &DynModel) -> DynModel {
        let mut m = *base;
        m.set_payload(self.payload);
        m.friction = self.friction();
        m.armature = Vector6::from_fn(|j, _| self.joints[j].theta[1]);
        m
    }
}

/// Options of the identification.
#[derive(Clone, Copy, Debug)]
pub struct FitOptions {
    pub fit_payload: bool,
    /// Fixed epsilon instead of the search.
    pub epsilon: Option<f64>,
    pub reweight: usize,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            fit_payload: false,
            epsilon: None,
            reweight: 4,
        }
    }
}

/// Rigid-body torques at every sample for the model `m` (progress ticks per sample).
pub fn rigid_body(m: &DynModel, d: &Data, p: &mut Progress) -> Rb {
    // the links only: the armature is a parameter of the fit
    let mut m = *m;
    m.armature = Vector6::zeros();
    let m = &m;
    let mut out = Rb {
        tau: Vec::with_capacity(d.len()),
        noise: Vec::with_capacity(d.len()),
    };
    for k in 0..d.len() {
        out.tau.push(rnea(m, &d.q[k], &d.qd[k], &d.qdd[k]));
        // noise moments of the (tau_rb_j, qdd_j) columns from qdd's noise: tau_rb's noise is
        // M n (rows of M), so Var = sum_i M_ji^2 s_i, Cov with n_j = M_jj s_j, Var(n_j) = s_j
        let mm = mass_matrix(m, &d.q[k]);
        let s = &d.qdd_noise[k];
        out.noise.push(std::array::from_fn(|j| {
            let var_rb: f64 = (0..6).map(|i| mm[(j, i)] * mm[(j, i)] * s[i]).sum();
            [var_rb, mm[(j, j)] * s[j], s[j]]
        }));
        if k % 4096 == 4095 {
            p.tick(4096);
            super::progress::tick(4096);
        }
    }
    p.tick(d.len() % 4096);
    super::progress::tick(d.len() % 4096);
    out
}

/// Rigid-body torques at every sample and the noise moments of the regression columns.
pub struct Rb {
    pub tau: Vec<Vector6<f64>>,
    /// Per sample and joint: Var(tau_rb noise), Cov(tau_rb noise, qdd noise), Var(qdd noise).
    pub noise: Vec<[[f64; 3]; 6]>,
}

/// One regression row of joint `j`: `(tau_rb, qdd, qd, smoothed tanh, 1)`.
fn row(d: &Data, rb: &Rb, ct: &[Vector6<f64>], k: usize, j: usize) -> [f64; 5] {
    [rb.tau[k][j], d.qdd[k][j], d.qd[k][j], ct[k][j], 1.0]
}

fn dot5(a: &[f64; 5], b: &[f64; 5]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Per-joint solve of `tau_meas ~ x . beta` at `eps` with weights `w`; a joint whose gain is
/// held (`held[j]`) has `beta_0 = 1 / gain` fixed and `tau_meas - beta_0 tau_rb ~ rest`.
fn solve_all(
    d: &Data,
    rb: &Rb,
    eps: f64,
    w: &[Vector6<f64>],
    held: &[Option<f64>; 6],
) -> Result<Vec<(Normal, Solution)>, usize> {
    super::progress::tick(d.len());
    let mut out = Vec::with_capacity(6);
    let ct = d.coulomb(eps);
    for j in 0..6 {
        let mut n = Normal::new(5);
        let mut corr = [0.0; 3];
        let mut corr_b1 = 0.0;
        for k in 0..d.len() {
            let mut x = row(d, rb, &ct, k, j);
            let mut y = d.tau[k][j];
            if let Some(b0) = held[j] {
                y -= b0 * x[0];
                x[0] = 0.0;
            }
            n.add(&x, y, w[k][j]);
            let [vr, c, vq] = rb.noise[k][j];
            let wk = w[k][j];
            match held[j] {
                None => {
                    corr[0] += wk * vr;
                    corr[1] += wk * c;
                    corr[2] += wk * vq;
                }
                Some(b0) => {
                    corr[2] += wk * vq;
                    corr_b1 -= wk * b0 * c;
                }
            }
        }
        // Errors in variables: the noise of qdd enters both the acceleration column and the
        // rigid-body torque (M times it), and least squares on noisy regressors shrinks their
        // coefficients by var(noise) / var(column). Subtracting the noise's expected moments
        // from the normal matrix removes that bias ("corrected least squares"); the
        // correction is capped at half of each diagonal entry, in case the noise estimate
        // also caught real fast motion.
        let cap0 = (0.5 * n.h[(0, 0)] / corr[0].max(1e-300)).min(1.0);
        let cap1 = (0.5 * n.h[(1, 1)] / corr[2].max(1e-300)).min(1.0);
        let f = cap0.min(cap1);
        n.h[(0, 0)] -= f * corr[0];
        n.h[(0, 1)] -= f * corr[1];
        n.h[(1, 1)] -= f * corr[2];
        n.b[1] -= f * corr_b1;
        let s = match held[j] {
            None => n.solve(&NONNEG).ok_or(j)?,
            Some(b0) => {
                // the gain's column is empty: solve the other four, then put beta_0 back
                let mut sub = Normal::new(4);
                sub.h = n.h.view((1, 1), (4, 4)).into_owned();
                sub.b = n.b.rows(1, 4).into_owned();
                sub.yy = n.yy;
                sub.n = n.n;
                let s4 = sub.solve(&NONNEG[1..]).ok_or(j)?;
                let mut theta = DVector::zeros(5);
                theta[0] = b0;
                theta.rows_mut(1, 4).copy_from(&s4.theta);
                let mut at_bound = vec![true];
                at_bound.extend(s4.at_bound);
                n = sub_as_full(&sub);
                Solution {
                    theta,
                    at_bound,
                    cost: s4.cost,
                }
            }
        };
        out.push((n, s));
    }
    Ok(out)
}

/// A 4-parameter normal system as a 5-parameter one with an empty first column (for the
/// covariance of a held gain: that entry is at its "bound").
fn sub_as_full(sub: &Normal) -> Normal {
    let mut n = Normal::new(5);
    n.h.view_mut((1, 1), (4, 4)).copy_from(&sub.h);
    n.h[(0, 0)] = 1.0;
    n.b.rows_mut(1, 4).copy_from(&sub.b);
    n.yy = sub.yy;
    n.n = sub.n;
    n
}

fn beta5(s: &Solution) -> [f64; 5] {
    std::array::from_fn(|i| s.theta[i])
}

/// Residuals in measured-torque units, `tau_meas - x . beta`.
fn residuals(d: &Data, rb: &Rb, eps: f64, beta: &[[f64; 5]; 6]) -> Vec<Vector6<f64>> {
    let ct = d.coulomb(eps);
    (0..d.len())
        .map(|k| Vector6::from_fn(|j, _| d.tau[k][j] - dot5(&row(d, rb, &ct, k, j), &beta[j])))
        .collect()
}

fn dependent(j: usize) -> String {
    format!(
        "The identification logs do not separate joint {}'s parameters (rigid-body torque, acceleration, velocity, Coulomb and constant terms are linearly dependent in the data); record motions with varied speeds and accelerations in both directions.",
        j + 1
    )
}

/// Total normalised cost at `eps`.
fn eps_cost(
    d: &Data,
    rb: &Rb,
    eps: f64,
    w: &[Vector6<f64>],
    scale: &[f64; 6],
    held: &[Option<f64>; 6],
) -> Result<f64, String> {
    let sols = solve_all(d, rb, eps, w, held).map_err(dependent)?;
    Ok(sols
        .iter()
        .enumerate()
        .map(|(j, (_, s))| s.cost / scale[j])
        .sum())
}

/// 1-D search of epsilon: log grid then golden section on log(eps).
fn search_eps(
    d: &Data,
    rb: &Rb,
    w: &[Vector6<f64>],
    scale: &[f64; 6],
    held: &[Option<f64>; 6],
) -> Result<f64, String> {
    let (lo, hi) = (math::ln(EPS_RANGE.0), math::ln(EPS_RANGE.1));
    let n = 16;
    let grid: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    let mut costs = Vec::with_capacity(grid.len());
    for &g in &grid {
        costs.push(eps_cost(d, rb, math::exp(g), w, scale, held)?);
    }
    let ib = (0..costs.len())
        .min_by(|&a, &b| costs[a].total_cmp(&costs[b]))
        .unwrap_or(0);
    let (mut a, mut b) = (grid[ib.saturating_sub(1)], grid[(ib + 1).min(n)]);
    let gr = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - gr * (b - a);
    let mut e = a + gr * (b - a);
    let mut fc = eps_cost(d, rb, math::exp(c), w, scale, held)?;
    let mut fe = eps_cost(d, rb, math::exp(e), w, scale, held)?;
    // 14 golden steps shrink the bracket (two grid cells, 0.58 in ln eps) to 0.07 %
    for _ in 0..14 {
        if fc < fe {
            b = e;
            e = c;
            fe = fc;
            c = b - gr * (b - a);
            fc = eps_cost(d, rb, math::exp(c), w, scale, held)?;
        } else {
            a = c;
            c = e;
            fc = fe;
            e = a + gr * (b - a);
            fe = eps_cost(d, rb, math::exp(e), w, scale, held)?;
        }
    }
    let best = if fc < fe { c } else { e };
    Ok(math::exp(if costs[ib] < fc.min(fe) {
        grid[ib]
    } else {
        best
    }))
}

/// Robust weights from the current residuals.
fn reweight(e: &[Vector6<f64>]) -> (Vec<Vector6<f64>>, [f64; 6]) {
    let mut sig = [0.0; 6];
    for (j, s) in sig.iter_mut().enumerate() {
        let col: Vec<f64> = e.iter().map(|x| x[j]).collect();
        *s = robust_sigma(&col).max(1e-9);
    }
    let w = e
        .iter()
        .map(|x| Vector6::from_fn(|j, _| huber(x[j], sig[j], HUBER_K)))
        .collect();
    (w, sig)
}

/// The result of the linear stage at a fixed payload.
struct Linear {
    eps: f64,
    w: Vec<Vector6<f64>>,
    sig: [f64; 6],
    held: [Option<f64>; 6],
}

/// A gain is held at 1 when the logs do not determine it: its standard error (white-noise
/// formula) above [`GAIN_REL_SE`] of its value, or no positive value. That happens on a joint
/// whose rigid-body torque is too small to serve as the known torque (the last wrist without a
/// payload); its other parameters are then in measured-torque units.
pub const GAIN_REL_SE: f64 = 0.1;

fn gain_held(sols: &[(Normal, Solution)]) -> [Option<f64>; 6] {
    std::array::from_fn(|j| {
        let (n, s) = &sols[j];
        let b0 = s.theta[0];
        if s.at_bound[0] || b0 <= 0.0 {
            return Some(1.0);
        }
        let free = s.at_bound.iter().filter(|b| !**b).count();
        let sigma2 = s.cost.max(0.0) / (n.n.saturating_sub(free)).max(1) as f64;
        match n.covariance(s, sigma2) {
            Some(c) if c[(0, 0)].sqrt() <= GAIN_REL_SE * b0 => None,
            _ => Some(1.0),
        }
    })
}

/// Linear stage at a fixed payload: gains that the data determine, epsilon search, robust
/// reweighting.
fn linear_stage(d: &Data, rb: &Rb, o: &FitOptions) -> Result<Linear, String> {
    let mut w = vec![Vector6::repeat(1.0); d.len()];
    let eps0 = o.epsilon.unwrap_or(0.1);
    let free = [None; 6];
    let sols = solve_all(d, rb, eps0, &w, &free).map_err(dependent)?;
    let held = gain_held(&sols);
    let sols = solve_all(d, rb, eps0, &w, &held).map_err(dependent)?;
    let scale: [f64; 6] = std::array::from_fn(|j| (sols[j].1.cost / d.len() as f64).max(1e-12));
    let mut eps = match o.epsilon {
        Some(e) => e,
        None => search_eps(d, rb, &w, &scale, &held)?,
    };
    let mut sig = [1.0; 6];
    for pass in 0..o.reweight {
        let sols = solve_all(d, rb, eps, &w, &held).map_err(dependent)?;
        let beta: [[f64; 5]; 6] = std::array::from_fn(|j| beta5(&sols[j].1));
        let e = residuals(d, rb, eps, &beta);
        (w, sig) = reweight(&e);
        if pass == 0 && o.epsilon.is_none() {
            let scale: [f64; 6] = std::array::from_fn(|j| sig[j] * sig[j]);
            eps = search_eps(d, rb, &w, &scale, &held)?;
        }
    }
    Ok(Linear { eps, w, sig, held })
}

/// Stacked normalised residual of the variable projection at payload `p`.
fn projected(
    base: &DynModel,
    d: &Data,
    p: &Vector4<f64>,
    lin: &Linear,
) -> Result<DVector<f64>, String> {
    let (eps, w, sig) = (lin.eps, &lin.w, &lin.sig);
    let mut m = *base;
    m.set_payload(Payload {
        mass: p[0],
        com: Vector3::new(p[1], p[2], p[3]),
    });
    let rb = rigid_body(&m, d, &mut Progress::hidden());
    let sols = solve_all(d, &rb, eps, w, &lin.held).map_err(dependent)?;
    let beta: [[f64; 5]; 6] = std::array::from_fn(|j| beta5(&sols[j].1));
    let e = residuals(d, &rb, eps, &beta);
    let mut r = DVector::zeros(6 * d.len());
    for k in 0..d.len() {
        for j in 0..6 {
            r[6 * k + j] = w[k][j].sqrt() * e[k][j] / sig[j];
        }
    }
    Ok(r)
}

/// Levenberg-Marquardt over (mass, com) with forward-difference Jacobians. Returns the payload
/// and the inverse of `J^T J` at the optimum (for the standard errors).
fn fit_payload(
    base: &DynModel,
    d: &Data,
    start: Payload,
    lin: &Linear,
    prog: &mut Progress,
) -> Result<(Payload, Matrix4<f64>, f64), String> {
    let steps = [1e-3, 1e-4, 1e-4, 1e-4];
    let mut p = Vector4::new(start.mass.max(0.0), start.com.x, start.com.y, start.com.z);
    let mut r = projected(base, d, &p, lin)?;
    let mut cost = r.norm_squared();
    let mut lambda = 1e-3;
    let mut jtj = Matrix4::zeros();
    for _ in 0..30 {
        let mut jac = DMatrix::zeros(r.len(), 4);
        for i in 0..4 {
            let mut q = p;
            q[i] += steps[i];
            let ri = projected(base, d, &q, lin)?;
            jac.set_column(i, &((ri - &r) / steps[i]));
            prog.tick(d.len());
        }
        let jt = jac.transpose();
        jtj = Matrix4::from_fn(|a, b| (jt.row(a) * jac.column(b))[0]);
        let g = Vector4::from_fn(|a, _| (jt.row(a) * &r)[0]);
        let mut improved = false;
        for _ in 0..8 {
            let mut a = jtj;
            for i in 0..4 {
                a[(i, i)] *= 1.0 + lambda;
                a[(i, i)] += 1e-12;
            }
            let Some(step) = a.cholesky().map(|c| c.solve(&(-g))) else {
                lambda *= 10.0;
                continue;
            };
            let mut q = p + step;
            q[0] = q[0].max(0.0);
            let rq = projected(base, d, &q, lin)?;
            prog.tick(d.len());
            let cq = rq.norm_squared();
            if cq < cost {
                let rel = (cost - cq) / cost;
                p = q;
                r = rq;
                cost = cq;
                lambda = (lambda / 3.0).max(1e-9);
                improved = rel > 1e-10;
                break;
            }
            lambda *= 10.0;
        }
        if !improved {
            break;
        }
    }
    let inv = jtj.try_inverse().ok_or_else(|| {
        "The identification logs do not determine the payload's mass and centre of mass (move the wrists through varied orientations, or give the payload instead of --payload).".to_string()
    })?;
    Ok((
        Payload {
            mass: p[0],
            com: Vector3::new(p[1], p[2], p[3]),
        },
        inv,
        cost / (r.len() as f64 - 4.0 - 30.0).max(1.0),
    ))
}

/// Excitation checks: one sentence naming the joint and what is missing.
pub fn check_excitation(d: &Data) -> Result<(), String> {
    let n = d.len().max(1) as f64;
    for j in 0..6 {
        let vmax = d.qd.iter().map(|v| v[j].abs()).fold(0.0, f64::max);
        if vmax < 0.02 {
            return Err(format!(
                "Joint {} never moves in the identification logs (largest |qd| {vmax:.4} rad/s, under 0.02): its armature, viscous and Coulomb friction cannot be identified; record a log in which every joint moves.",
                j + 1
            ));
        }
        let pos = d.qd.iter().filter(|v| v[j] > 0.02).count() as f64 / n;
        let neg = d.qd.iter().filter(|v| v[j] < -0.02).count() as f64 / n;
        if pos < 0.02 || neg < 0.02 {
            return Err(format!(
                "Joint {} moves in one direction only in the identification logs ({:.0} % of samples above +0.02 rad/s, {:.0} % below -0.02): its Coulomb friction cannot be told from its offset; record motions in both directions.",
                j + 1,
                100.0 * pos,
                100.0 * neg
            ));
        }
        let arms = (d.qdd.iter().map(|a| a[j] * a[j]).sum::<f64>() / n).sqrt();
        if arms < 0.02 {
            return Err(format!(
                "Joint {} hardly accelerates in the identification logs (RMS acceleration {arms:.4} rad/s2, under 0.02): its armature cannot be identified; record motions with speed changes.",
                j + 1
            ));
        }
    }
    Ok(())
}

/// `theta = (gain, armature, viscous, coulomb, offset)` from `beta = (1/gain, armature/gain,
/// ...)`, and its covariance by the delta method.
fn to_theta(beta: &[f64; 5], cov: &DMatrix<f64>) -> ([f64; 5], [f64; 5]) {
    let b0 = beta[0];
    let mut th = [0.0; 5];
    th[0] = 1.0 / b0;
    for i in 1..5 {
        th[i] = beta[i] / b0;
    }
    let mut jac = DMatrix::zeros(5, 5);
    jac[(0, 0)] = -1.0 / (b0 * b0);
    for i in 1..5 {
        jac[(i, 0)] = -beta[i] / (b0 * b0);
        jac[(i, i)] = 1.0 / b0;
    }
    let c = &jac * cov * jac.transpose();
    (th, std::array::from_fn(|i| c[(i, i)].max(0.0).sqrt()))
}

/// Run the identification.
pub fn identify(
    base: &DynModel,
    d: &Data,
    o: &FitOptions,
    prog: &mut Progress,
) -> Result<Fit, String> {
    check_excitation(d)?;
    let mut payload = base.payload;
    let mut m = *base;
    let mut rb = rigid_body(&m, d, prog);
    let mut lin = linear_stage(d, &rb, o)?;
    let mut payload_se = None;
    let mut payload_cov: Option<Matrix4<f64>> = None;
    if o.fit_payload {
        // Two rounds: the robust weights of a fit at a wrong payload mark the samples where
        // the payload matters as outliers, so the first round runs on unit weights, the second
        // on the weights of the fit at the first round's payload.
        let unit = linear_stage(d, &rb, &FitOptions { reweight: 0, ..*o })?;
        let (p, _, _) = fit_payload(base, d, payload, &unit, prog)?;
        m.set_payload(p);
        rb = rigid_body(&m, d, prog);
        lin = linear_stage(d, &rb, o)?;
        let (p, inv, s2) = fit_payload(base, d, p, &lin, prog)?;
        payload = p;
        m.set_payload(p);
        rb = rigid_body(&m, d, prog);
        lin = linear_stage(d, &rb, o)?;
        // the normalised residuals' correlation inflates the variance as for the joints
        let sols = solve_all(d, &rb, lin.eps, &lin.w, &lin.held).map_err(dependent)?;
        let beta: [[f64; 5]; 6] = std::array::from_fn(|j| beta5(&sols[j].1));
        let e = residuals(d, &rb, lin.eps, &beta);
        let infl = (0..6)
            .map(|j| {
                let col: Vec<f64> = e.iter().map(|x| x[j]).collect();
                inflation(&col, &d.runs, 50)
            })
            .fold(1.0, f64::max);
        let cov_p = inv * (s2 * infl);
        payload_se = Some(std::array::from_fn(|i| cov_p[(i, i)].sqrt()));
        payload_cov = Some(cov_p);
    }
    let (eps, w) = (lin.eps, &lin.w);
    let sols = solve_all(d, &rb, eps, w, &lin.held).map_err(dependent)?;
    let beta: [[f64; 5]; 6] = std::array::from_fn(|j| beta5(&sols[j].1));
    let e = residuals(d, &rb, eps, &beta);
    let mut joints = [JointFit {
        theta: [0.0; 5],
        se: [0.0; 5],
        at_bound: [false; 5],
        gain_held: false,
        rms: 0.0,
        sigma: 0.0,
        inflation: 1.0,
    }; 6];
    // With a fitted payload, the joint parameters inherit its uncertainty: their change per
    // payload parameter (finite differences of the linear solve at fixed epsilon and weights)
    // carries the payload's covariance into theirs.
    let mut dtheta = [[[0.0; 4]; 5]; 6];
    if let Some(_cov) = &payload_cov {
        let steps = [1e-2, 1e-3, 1e-3, 1e-3];
        let p0 = Vector4::new(payload.mass, payload.com.x, payload.com.y, payload.com.z);
        for (i, h) in steps.iter().enumerate() {
            let mut p = p0;
            p[i] += h;
            let mut mm = *base;
            mm.set_payload(Payload {
                mass: p[0],
                com: Vector3::new(p[1], p[2], p[3]),
            });
            let rbi = rigid_body(&mm, d, &mut Progress::hidden());
            let si = solve_all(d, &rbi, eps, w, &lin.held).map_err(dependent)?;
            for j in 0..6 {
                let b1 = beta5(&si[j].1);
                let b0 = &beta[j];
                for k in 0..5 {
                    let t1 = if k == 0 { 1.0 / b1[0] } else { b1[k] / b1[0] };
                    let t0 = if k == 0 { 1.0 / b0[0] } else { b0[k] / b0[0] };
                    dtheta[j][k][i] = (t1 - t0) / h;
                }
            }
        }
    }
    let mut model_residual = vec![Vector6::zeros(); d.len()];
    for j in 0..6 {
        let (nrm, s) = &sols[j];
        let col: Vec<f64> = e.iter().map(|x| x[j]).collect();
        let sw: f64 = w.iter().map(|x| x[j]).sum();
        let free = s.at_bound.iter().filter(|b| !**b).count() as f64;
        let wss: f64 = e
            .iter()
            .zip(w.iter())
            .map(|(x, wk)| wk[j] * x[j] * x[j])
            .sum();
        let sigma2 = wss / (sw - free).max(1.0);
        let infl = inflation(&col, &d.runs, 50);
        let cov = nrm
            .covariance(s, sigma2 * infl)
            .ok_or_else(|| dependent(j))?;
        let (theta, mut se) = to_theta(&beta[j], &cov);
        if let Some(cp) = &payload_cov {
            for k in 0..5 {
                let g = Vector4::from_fn(|i, _| dtheta[j][k][i]);
                se[k] = (se[k] * se[k] + (g.transpose() * cp * g)[0]).sqrt();
            }
        }
        let g = theta[0];
        for k in 0..d.len() {
            // model torque minus mapped measurement: -gain times the measured-unit residual
            model_residual[k][j] = -g * e[k][j];
        }
        joints[j] = JointFit {
            theta,
            se,
            at_bound: std::array::from_fn(|i| i > 0 && s.at_bound[i]),
            gain_held: lin.held[j].is_some(),
            rms: g * (wss / sw).sqrt(),
            sigma: g * robust_sigma(&col),
            inflation: infl,
        };
    }
    Ok(Fit {
        joints,
        epsilon: eps,
        payload,
        payload_se,
        samples: d.len(),
        residual: model_residual,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::calibration::log::{Format, Segment};
    use crate::robot::dynamics::rnea::inverse_dynamics;
    use crate::robot::params::Q_HOME;
    use crate::robot::testutil::Rng;

    /// Multi-sine joint motion with exact derivatives.
    fn motion(t: f64, j: usize) -> (f64, f64, f64) {
        let (mut q, mut qd, mut qdd) = (Q_HOME[j], 0.0, 0.0);
        for (i, f) in [0.11, 0.23, 0.37].iter().enumerate() {
            let w = 2.0 * std::f64::consts::PI * f * (1.0 + 0.13 * j as f64);
            let a = 0.35 / (i as f64 + 1.0) * if j >= 3 { 1.4 } else { 1.0 };
            let ph = 0.7 * j as f64 + i as f64;
            q += a * (w * t + ph).sin();
            qd += a * w * (w * t + ph).cos();
            qdd -= a * w * w * (w * t + ph).sin();
        }
        (q, qd, qdd)
    }

    fn truth() -> (DynModel, Vector6<f64>) {
        let mut m = DynModel::ur10e();
        m.set_payload(Payload {
            mass: 3.0,
            com: Vector3::new(0.02, -0.01, 0.06),
        });
        m.armature = Vector6::new(5.0, 5.2, 1.3, 0.38, 0.35, 0.4);
        m.friction = Friction {
            viscous: Vector6::new(20.0, 25.0, 9.0, 2.5, 2.2, 2.8),
            coulomb: Vector6::new(13.0, 14.0, 5.5, 2.5, 2.2, 2.8),
            offset: Vector6::new(0.5, -0.8, 0.3, -0.2, 0.1, 0.15),
            epsilon: 0.05,
        };
        (m, Vector6::new(0.88, 0.86, 0.9, 0.87, 0.85, 0.89))
    }

    /// A log sampled at 125 Hz with jitter; tau_meas = true torque / gain plus noise.
    fn log(m: &DynModel, gain: &Vector6<f64>, dur: f64, seed: u64, noise: f64) -> Log {
        let mut rng = Rng::new(seed);
        let mut seg = Segment::default();
        let mut t = 0.0;
        while t < dur {
            let mv: Vec<(f64, f64, f64)> = (0..6).map(|j| motion(t, j)).collect();
            let q = Vector6::from_fn(|j, _| mv[j].0);
            let qd = Vector6::from_fn(|j, _| mv[j].1);
            let qdd = Vector6::from_fn(|j, _| mv[j].2);
            let tau = inverse_dynamics(m, &q, &qd, &qdd);
            seg.t.push(t);
            seg.q.push(q);
            seg.qd
                .push(qd + Vector6::from_fn(|_, _| noise * 1e-3 * rng.uniform(-1.7, 1.7)));
            seg.tau.push(Vector6::from_fn(|j, _| {
                tau[j] / gain[j] + noise * 0.1 * rng.uniform(-1.7, 1.7)
            }));
            t += 0.008 * rng.uniform(0.8, 1.2);
        }
        Log {
            name: "synthetic".into(),
            format: Format::Plain,
            samples: seg.len(),
            segments: vec![seg],
            duplicates: 0,
            gaps: Vec::new(),
            median_dt: 0.008,
            dt_range: (0.0064, 0.0096),
        }
    }

    #[test]
    fn recovers_drive_parameters_and_payload_from_exact_dynamics() {
        let (m, gain) = truth();
        let l = log(&m, &gain, 40.0, 5, 1.0);
        let (d, _) = Data::from_logs(&[l], &Smoother::default());
        let mut base = DynModel::ur10e();
        // payload known: the linear fit alone
        base.set_payload(m.payload);
        let fit = identify(&base, &d, &FitOptions::default(), &mut Progress::hidden()).unwrap();
        let check = |fit: &Fit, tol: f64| {
            for j in 0..6 {
                let th = fit.joints[j].theta;
                let want = [
                    gain[j],
                    m.armature[j],
                    m.friction.viscous[j],
                    m.friction.coulomb[j],
                    m.friction.offset[j],
                ];
                for i in 0..5 {
                    let err = (th[i] - want[i]).abs();
                    let ok = err <= tol * want[i].abs()
                        || err <= 3.0 * fit.joints[j].se[i]
                        || (i == 4 && err < 0.05);
                    assert!(
                        ok,
                        "joint {} {}: {} vs {} (se {})",
                        j + 1,
                        PARAMS[i],
                        th[i],
                        want[i],
                        fit.joints[j].se[i]
                    );
                }
            }
            assert!(
                (fit.epsilon - 0.05).abs() < 0.1 * 0.05,
                "epsilon {}",
                fit.epsilon
            );
        };
        check(&fit, 0.02);
        // payload fitted from no payload
        let fit = identify(
            &DynModel::ur10e(),
            &d,
            &FitOptions {
                fit_payload: true,
                ..FitOptions::default()
            },
            &mut Progress::hidden(),
        )
        .unwrap();
        check(&fit, 0.03);
        let se = fit.payload_se.unwrap();
        assert!(
            (fit.payload.mass - 3.0).abs() < 0.05 * 3.0 + 3.0 * se[0],
            "mass {} +- {}",
            fit.payload.mass,
            se[0]
        );
        for i in 0..3 {
            let err = (fit.payload.com[i] - m.payload.com[i]).abs();
            assert!(
                err < 0.005 + 3.0 * se[i + 1],
                "com {i}: {} vs {} (se {})",
                fit.payload.com[i],
                m.payload.com[i],
                se[i + 1]
            );
        }
    }

    #[test]
    fn a_joint_that_never_moves_or_moves_one_way_is_refused() {
        let (m, gain) = truth();
        let base = log(&m, &gain, 10.0, 1, 0.0);
        // Joint 3's recorded motion replaced by a bad excitation; the sentence it must give.
        type Motion = fn(f64) -> (f64, Option<f64>);
        let cases: [(Motion, &str); 3] = [
            (|_| (0.0, Some(1.0)), "Joint 3 never moves"),
            (
                |t| (0.3 + 0.1 * t.sin(), None),
                "Joint 3 moves in one direction only",
            ),
            (
                |t| (0.04 * (0.5 * t).sin(), None),
                "Joint 3 hardly accelerates",
            ),
        ];
        for (motion, sentence) in cases {
            let mut l = base.clone();
            for seg in &mut l.segments {
                for k in 0..seg.len() {
                    let (qd, q) = motion(seg.t[k]);
                    seg.qd[k][2] = qd;
                    if let Some(q) = q {
                        seg.q[k][2] = q;
                    }
                }
            }
            let (d, _) = Data::from_logs(&[l], &Smoother::default());
            let e = identify(
                &DynModel::ur10e(),
                &d,
                &FitOptions::default(),
                &mut Progress::hidden(),
            )
            .unwrap_err();
            assert!(e.starts_with(sentence), "{e}");
        }
    }
}
