//! Error-controlled integration of the state `(q, qd)`: the embedded explicit Runge-Kutta pair
//! of Dormand and Prince, order 5(4), with local extrapolation, FSAL and a PI step-size
//! controller (Hairer, Norsett and Wanner, *Solving ODEs I*, section II.4, and their `DOPRI5`).
//!
//! # Why Dormand-Prince 5(4)
//!
//! The two candidates were Dormand-Prince 5(4) (DP5) and Tsitouras 5(4) (Tsit5). Both have seven
//! stages of which six are new per accepted step (first same as last), both are order 5 with an
//! order-4 error estimate. DP5 was chosen because
//! - its coefficients are small exact rationals: every one is written here as `p / q` of two
//!   exactly representable integers, so the constants are the correctly rounded values on every
//!   platform and compiler, and anyone can check them against the paper (Tsit5 is published as
//!   30-digit decimals, whose transcription is the usual source of bugs);
//! - it is the reference explicit method of the field (MATLAB `ode45`, SciPy `RK45`, Hairer's
//!   `DOPRI5`, Julia's `DP5`): its error constants, stability region (real axis to about -3.3,
//!   beyond RK4's -2.79) and controller settings are documented and measured for decades, so a
//!   user can reproduce our numbers with any of these tools;
//! - Tsit5's advantage (error constants about 20 % smaller) does not pay here: on this plant at
//!   a 1 ms communication step the substep is usually capped by `step_max`, where the accuracy per
//!   evaluation of both pairs is far better than the tolerance and only the stage count (equal)
//!   sets the cost.
//!
//! # Error norm and tolerance rule
//!
//! The local error estimate `e = y5 - y4` of a substep is measured in the weighted RMS norm of
//! its twelve components, `err = sqrt(1/12 sum (e_i / sc_i)^2)`, accepted when `err <= 1`, with
//! - angles: `sc_i = atol_q + rtol * max(|q_i|)` over the substep, **`atol_q = rtol * 1 rad`**;
//! - speeds: `sc_i = atol_qd = rtol * 1 rad/s`, **no relative part**: a speed error `dv` turns
//!   into an angle error `dv * t` over the following motion, so speeds are held to the angle
//!   tolerance per second of motion however fast the joint turns. (A part relative to `|qd_i|`
//!   lets the light wrists, which whip at up to 100 rad/s in a free fall, carry speed errors
//!   100 times larger: measured on a 1 s free fall with substeps free to grow, the angle error
//!   was then 130 to 600 times the tolerance over 1e-10 .. 1e-4, against 11 to 140 times with
//!   this rule, for up to 1.6 times the substeps.)
//!
//! The solution carried on is the fifth-order one (local extrapolation). With `rtol` at least
//! 1e-12 (the declared range of the FMUs' `tolerance`) the speed weight stays above the rounding
//! of speeds up to about 1000 rad/s; a tolerance that rounding cannot meet ends in the step-size
//! floor (below), not in an endless loop.
//!
//! # Step-size control
//!
//! After a substep of length `h` with error `err`, the next step is
//! `h * clamp(0.9 * err^-0.17 * err_prev^0.04, 0.2, 10)` (Gustafsson's PI controller with
//! Hairer's `DOPRI5` constants: `beta = 0.04`, exponent `1/5 - 0.75 beta`, safety 0.9, factor
//! bounds 0.2 and 10); `err_prev` is the error of the previous accepted substep (at least 1e-4).
//! After a rejection the step shrinks by `0.9 * err^-0.2` (at least 0.2) and the next accepted
//! step may not grow. A trial whose stages are not finite is rejected with the factor 0.2.
//! Substeps never exceed `step_max`; the last one ends exactly on the communication point, and
//! when less than two planned steps remain the rest is split in two halves (so no sliver step is
//! left). The first step of a run is chosen by Hairer's starting-step rule (one extra
//! evaluation); afterwards the step size proposed at the end of one communication step seeds the
//! next ([`StepControl`], part of the FMU state).
//!
//! # Failure
//!
//! A step that needs more than `1e6` substeps by the `step_max` rule is refused before any
//! substep; more than `1e6` trial substeps (accepted or rejected) in one call, or a proposed step
//! below [`H_MIN`] (1e-12 s), fails with the state unchanged; an accepted state that is not finite
//! or faster than [`MAX_JOINT_SPEED`] is a divergence.
//!
//! # Cost
//!
//! The mass matrix and the bias torques `C qd + g + friction` at a state do not depend on the
//! torque, so the seventh stage of the last accepted substep ([`Fsal`]) also gives the first
//! stage of the next communication step after the master has changed the torque: one Cholesky
//! solve instead of a full evaluation. A communication step of one substep thus costs six
//! evaluations of the dynamics (RK4: four).

use super::forward::DynTerms;
use super::integrator::{substep_count, State, StepError, MAX_JOINT_SPEED, MAX_SUBSTEPS};
use super::DynModel;
use crate::robot::math;
use nalgebra::Vector6;

/// The smallest step size the controller may propose (s).
pub const H_MIN: f64 = 1e-12;

/// Absolute tolerance per unit relative tolerance: angles (rad), added to the relative part.
pub const ATOL_SCALE_Q: f64 = 1.0;
/// Absolute tolerance per unit relative tolerance: speeds (rad/s), with no relative part.
pub const ATOL_SCALE_QD: f64 = 1.0;

const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;
const EXPO: f64 = 0.2 - 0.75 * BETA;
const ERR_PREV_MIN: f64 = 1e-4;

// Dormand and Prince (1980), table 5.2 of Hairer, Norsett and Wanner.
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error coefficients: fifth-order weights (row 7) minus the fourth-order ones.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// What the step-size control carries from one communication step to the next: part of the
/// FMU state, so a restored run continues bit for bit.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct StepControl {
    /// Step size proposed after the last accepted substep (s); 0 before the first one.
    pub h: f64,
    /// Error norm of the last accepted substep (the PI controller's memory), 0 before the first.
    pub err_prev: f64,
}

/// The torque-independent dynamics at a state: mass matrix and bias torques. The last stage of
/// a substep is evaluated at its end state, so this is known there for free.
#[derive(Clone, Copy, Debug)]
pub struct Fsal {
    pub state: State,
    pub terms: DynTerms,
}

impl Fsal {
    #[inline]
    pub fn new(model: &DynModel, s: &State) -> Self {
        Fsal {
            state: *s,
            terms: DynTerms::new(model, &s.q, &s.qd),
        }
    }

    /// Whether this belongs to exactly the state `s` (bit for bit).
    #[inline]
    pub fn is_for(&self, s: &State) -> bool {
        (0..6).all(|i| {
            self.state.q[i].to_bits() == s.q[i].to_bits()
                && self.state.qd[i].to_bits() == s.qd[i].to_bits()
        })
    }
}

/// The tolerance and the largest substep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Relative tolerance (the absolute one follows by the module's rule).
    pub rtol: f64,
    /// Largest substep (s).
    pub step_max: f64,
}

/// The result of one communication step.
#[derive(Clone, Copy, Debug)]
pub struct Advanced {
    pub state: State,
    pub control: StepControl,
    /// The dynamics at `state` (for the next step and the outputs).
    pub fsal: Fsal,
    pub accepted: u32,
    pub rejected: u32,
}

impl Advanced {
    /// Trial substeps taken (accepted plus rejected).
    pub fn substeps(&self) -> u32 {
        self.accepted + self.rejected
    }
}

/// Weights of the angles and the speeds for a substep from `a` to `b`: `rtol (1 rad + max |q_i|)`
/// and `rtol 1 rad/s`.
#[inline]
fn scales(rtol: f64, a: &State, b: &State) -> (Vector6<f64>, Vector6<f64>) {
    let q = Vector6::from_fn(|i, _| rtol * ATOL_SCALE_Q + rtol * a.q[i].abs().max(b.q[i].abs()));
    let qd = Vector6::repeat(rtol * ATOL_SCALE_QD);
    (q, qd)
}

/// Weighted RMS norm of `(eq, ev)` with weights `(sq, sv)`.
#[inline]
fn rms(eq: &Vector6<f64>, ev: &Vector6<f64>, sq: &Vector6<f64>, sv: &Vector6<f64>) -> f64 {
    let mut sum = 0.0;
    for i in 0..6 {
        let (a, b) = (eq[i] / sq[i], ev[i] / sv[i]);
        sum += a * a + b * b;
    }
    (sum / 12.0).sqrt()
}

/// One trial substep: the fifth-order state, its error norm, and the dynamics at its end.
/// `None` when a stage has no finite acceleration.
#[inline]
fn trial(
    model: &DynModel,
    s: &State,
    k1: &Vector6<f64>,
    tau: &Vector6<f64>,
    h: f64,
    rtol: f64,
) -> Option<(State, f64, Fsal, Vector6<f64>)> {
    let eval = |q: Vector6<f64>, qd: Vector6<f64>| -> Option<(DynTerms, Vector6<f64>)> {
        let terms = DynTerms::new(model, &q, &qd);
        let qdd = terms.acceleration(tau)?;
        Some((terms, qdd))
    };
    // The angle rates of the stages are the stage speeds, so only the speeds need stage sums.
    let (q0, v0) = (&s.q, &s.qd);
    let v1 = *v0;
    let q2 = q0 + v1 * (h * A21);
    let v2 = v0 + k1 * (h * A21);
    let (_, k2) = eval(q2, v2)?;
    let q3 = q0 + (v1 * A31 + v2 * A32) * h;
    let v3 = v0 + (k1 * A31 + k2 * A32) * h;
    let (_, k3) = eval(q3, v3)?;
    let q4 = q0 + (v1 * A41 + v2 * A42 + v3 * A43) * h;
    let v4 = v0 + (k1 * A41 + k2 * A42 + k3 * A43) * h;
    let (_, k4) = eval(q4, v4)?;
    let q5 = q0 + (v1 * A51 + v2 * A52 + v3 * A53 + v4 * A54) * h;
    let v5 = v0 + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h;
    let (_, k5) = eval(q5, v5)?;
    let q6 = q0 + (v1 * A61 + v2 * A62 + v3 * A63 + v4 * A64 + v5 * A65) * h;
    let v6 = v0 + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h;
    let (_, k6) = eval(q6, v6)?;
    let q7 = q0 + (v1 * A71 + v3 * A73 + v4 * A74 + v5 * A75 + v6 * A76) * h;
    let v7 = v0 + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
    let (terms7, k7) = eval(q7, v7)?;
    let next = State { q: q7, qd: v7 };
    let eq = (v1 * E1 + v3 * E3 + v4 * E4 + v5 * E5 + v6 * E6 + v7 * E7) * h;
    let ev = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
    let (sq, sv) = scales(rtol, s, &next);
    let err = rms(&eq, &ev, &sq, &sv);
    let fsal = Fsal {
        state: next,
        terms: terms7,
    };
    Some((next, err, fsal, k7))
}

/// Hairer's starting step (*Solving ODEs I*, II.4): from the sizes of the state, its derivative
/// and a second derivative estimated by one explicit Euler step.
fn initial_step(
    model: &DynModel,
    s: &State,
    k1: &Vector6<f64>,
    tau: &Vector6<f64>,
    rtol: f64,
    h_max: f64,
) -> f64 {
    let (sq, sv) = scales(rtol, s, s);
    let norm2 = |a: &Vector6<f64>, b: &Vector6<f64>| -> f64 {
        (0..6)
            .map(|i| {
                let (x, y) = (a[i] / sq[i], b[i] / sv[i]);
                x * x + y * y
            })
            .sum::<f64>()
    };
    let dny = norm2(&s.q, &s.qd);
    let dnf = norm2(&s.qd, k1);
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        0.01 * (dny / dnf).sqrt()
    };
    h = h.min(h_max);
    let euler = State {
        q: s.q + s.qd * h,
        qd: s.qd + k1 * h,
    };
    let Some(k2) = DynTerms::new(model, &euler.q, &euler.qd).acceleration(tau) else {
        return h.max(H_MIN);
    };
    let der2 = norm2(&(euler.qd - s.qd), &(k2 - k1)).sqrt() / h;
    let der12 = der2.max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        math::pow(0.01 / der12, 0.2)
    };
    (100.0 * h).min(h1).min(h_max).max(H_MIN)
}

fn healthy(s: &State) -> bool {
    s.q.iter().all(|x| x.is_finite())
        && s.qd
            .iter()
            .all(|x| x.is_finite() && x.abs() <= MAX_JOINT_SPEED)
}

/// Advance `s` by `h` under the constant total torque `tau` with the relative tolerance and
/// largest substep of `set`, starting from the step-size memory `control`; `fsal` may hold the
/// dynamics at `s` (used only when it is for exactly `s`). On error nothing changes for the
/// caller.
pub fn advance(
    model: &DynModel,
    s: &State,
    tau: &Vector6<f64>,
    h: f64,
    set: &Settings,
    control: StepControl,
    fsal: Option<&Fsal>,
) -> Result<Advanced, StepError> {
    let (rtol, step_max) = (set.rtol, set.step_max);
    substep_count(h, step_max)?;
    let start = match fsal {
        Some(f) if f.is_for(s) => *f,
        _ => Fsal::new(model, s),
    };
    let mut k1 = start
        .terms
        .acceleration(tau)
        .ok_or(StepError::Diverged { substep: 1 })?;
    let mut cur = *s;
    let mut ctl = control;
    let mut plan = if ctl.h > 0.0 {
        ctl.h.min(step_max)
    } else {
        initial_step(model, s, &k1, tau, rtol, step_max.min(h))
    };
    let (mut accepted, mut rejected) = (0u32, 0u32);
    let mut elapsed = 0.0;
    let mut after_reject = false;
    loop {
        if (accepted + rejected) as f64 >= MAX_SUBSTEPS {
            return Err(StepError::TooManySubsteps((accepted + rejected + 1) as f64));
        }
        let remaining = h - elapsed;
        // The slack 1e-9 is the one of the `step_max` rule (a step of 1 ms + rounding is one
        // substep of `step_max` = 1 ms).
        let (dt, last_one) = if remaining <= plan * (1.0 + 1e-9) {
            (remaining, true)
        } else if remaining < 2.0 * plan {
            (0.5 * remaining, false)
        } else {
            (plan, false)
        };
        let result = trial(model, &cur, &k1, tau, dt, rtol);
        let err = match &result {
            Some((_, e, _, _)) if e.is_finite() => *e,
            _ => f64::INFINITY,
        };
        if err <= 1.0 {
            let (next, _, f, k7) = result.expect("an accepted trial has a result");
            accepted += 1;
            if !healthy(&next) {
                return Err(StepError::Diverged {
                    substep: (accepted + rejected) as u64,
                });
            }
            // Before the first accepted substep, Hairer's starting value of the memory.
            let err_prev = if ctl.err_prev > 0.0 {
                ctl.err_prev
            } else {
                ERR_PREV_MIN
            };
            let fac11 = math::pow(err, EXPO);
            let fac =
                (fac11 / math::pow(err_prev, BETA) / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
            let mut proposal = dt / fac;
            if after_reject {
                proposal = proposal.min(dt);
                after_reject = false;
            }
            ctl = StepControl {
                h: proposal.min(step_max),
                err_prev: err.max(ERR_PREV_MIN),
            };
            if last_one {
                return Ok(Advanced {
                    state: next,
                    control: ctl,
                    fsal: f,
                    accepted,
                    rejected,
                });
            }
            plan = ctl.h;
            cur = next;
            k1 = k7;
            elapsed += dt;
        } else {
            rejected += 1;
            let shrink = if err.is_finite() {
                (math::pow(err, 0.2) / SAFETY).min(1.0 / FAC_MIN)
            } else {
                1.0 / FAC_MIN
            };
            plan = dt / shrink;
            after_reject = true;
            if plan < H_MIN {
                return Err(StepError::StepSizeUnderflow(plan));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::dynamics::integrator;
    use crate::robot::params::Q_HOME;

    fn home() -> State {
        State {
            q: Vector6::from(Q_HOME),
            qd: Vector6::zeros(),
        }
    }

    const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
    const A: [[f64; 6]; 7] = [
        [0.0; 6],
        [A21, 0.0, 0.0, 0.0, 0.0, 0.0],
        [A31, A32, 0.0, 0.0, 0.0, 0.0],
        [A41, A42, A43, 0.0, 0.0, 0.0],
        [A51, A52, A53, A54, 0.0, 0.0],
        [A61, A62, A63, A64, A65, 0.0],
        [A71, 0.0, A73, A74, A75, A76],
    ];

    #[test]
    fn tableau_satisfies_the_order_conditions() {
        for (i, row) in A.iter().enumerate() {
            assert!((row.iter().sum::<f64>() - C[i]).abs() < 1e-14, "row {i}");
        }
        let b = A[6];
        let e = [E1, 0.0, E3, E4, E5, E6, E7];
        assert!(e.iter().sum::<f64>().abs() < 1e-16);
        // Quadrature conditions up to order 5 for the fifth-order weights, and up to order 4
        // for the embedded ones (b - e, with b7 = 0).
        for k in 0..5 {
            let s: f64 = (0..6).map(|i| b[i] * C[i].powi(k)).sum();
            assert!((s - 1.0 / (k + 1) as f64).abs() < 1e-14, "b, c^{k}");
            let s4: f64 = (0..7)
                .map(|i| (b.get(i).copied().unwrap_or(0.0) - e[i]) * C[i].powi(k))
                .sum();
            if k < 4 {
                assert!((s4 - 1.0 / (k + 1) as f64).abs() < 1e-14, "b^, c^{k}");
            }
        }
        // sum b_i a_ij c_j = 1/6 (an order-3 tree condition).
        let s: f64 = (0..6)
            .map(|i| b[i] * (0..6).map(|j| A[i][j] * C[j]).sum::<f64>())
            .sum();
        assert!((s - 1.0 / 6.0).abs() < 1e-14);
    }

    /// With every substep capped by `step_max` (a loose tolerance), halving the substep divides
    /// the error of a 0.2 s free fall by about 2^5.
    #[test]
    fn fifth_order_convergence() {
        let model = DynModel::ur10e();
        let tau = Vector6::zeros();
        let exact = integrator::advance(&model, &home(), &tau, 0.2, 1e-6).unwrap();
        let err = |step: f64| {
            let set = Settings {
                rtol: 1e-2,
                step_max: step,
            };
            let r = advance(
                &model,
                &home(),
                &tau,
                0.2,
                &set,
                StepControl::default(),
                None,
            )
            .unwrap();
            assert_eq!(r.rejected, 0);
            (r.state.q - exact.q).abs().max()
        };
        let (e1, e2) = (err(8e-3), err(4e-3));
        let order = math::log2(e1 / e2);
        assert!(
            (4.6..5.6).contains(&order),
            "order {order} ({e1:e}, {e2:e})"
        );
    }

    #[test]
    fn cached_dynamics_change_no_bit() {
        let model = DynModel::ur10e();
        let tau = Vector6::new(10.0, -30.0, 5.0, 1.0, 0.5, 0.1);
        let set = Settings {
            rtol: 1e-9,
            step_max: 1e-3,
        };
        let a = advance(
            &model,
            &home(),
            &tau,
            3e-3,
            &set,
            StepControl::default(),
            None,
        )
        .unwrap();
        let ctl = a.control;
        let plain = advance(&model, &a.state, &tau, 3e-3, &set, ctl, None).unwrap();
        let cached = advance(&model, &a.state, &tau, 3e-3, &set, ctl, Some(&a.fsal)).unwrap();
        // The cache of another state is ignored.
        let foreign = Fsal::new(&model, &home());
        let ignored = advance(&model, &a.state, &tau, 3e-3, &set, ctl, Some(&foreign)).unwrap();
        for r in [cached, ignored] {
            assert_eq!(r.state, plain.state);
            assert_eq!(r.control, plain.control);
        }
        // Substeps never exceed step_max: 3 ms in at least 3 substeps.
        assert!(a.accepted >= 3);
    }

    #[test]
    fn failures_leave_nothing_and_say_why() {
        let model = DynModel::ur10e();
        let tau = Vector6::zeros();
        let ctl = StepControl::default();
        // More than 1e6 substeps by the step_max rule: refused before any substep.
        let set = Settings {
            rtol: 1e-8,
            step_max: 1e-6,
        };
        assert!(matches!(
            advance(&model, &home(), &tau, 2.0, &set, ctl, None),
            Err(StepError::TooManySubsteps(_))
        ));
        // A tolerance below rounding can never be met: the step size falls through the floor.
        let set = Settings {
            rtol: 1e-30,
            step_max: 1e-3,
        };
        let moving = State {
            q: home().q,
            qd: Vector6::repeat(1.0),
        };
        assert!(matches!(
            advance(&model, &moving, &tau, 1e-3, &set, ctl, None),
            Err(StepError::StepSizeUnderflow(h)) if h < H_MIN
        ));
        // A runaway joint: divergence.
        let set = Settings {
            rtol: 1e-8,
            step_max: 1e-3,
        };
        let huge = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 1e9);
        assert!(matches!(
            advance(&model, &home(), &huge, 1e-2, &set, ctl, None),
            Err(StepError::Diverged { .. })
        ));
    }
}
