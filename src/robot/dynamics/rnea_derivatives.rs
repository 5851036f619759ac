//! Analytic derivatives of inverse dynamics, `d tau / d q`, `d tau / d qd` and
//! `d tau / d qdd = M` (the problem of Pinocchio's `computeRNEADerivatives`, Carpentier and
//! Mansard, RSS 2018), in the base frame, derived here for a serial chain of revolute joints.
//!
//! With base-frame joint twists `s_j`, link velocities `v_i = sum_{j <= i} s_j qd_j`,
//! `u_j = v_{j-1} x s_j` (the rate of `s_j`), accelerations `a_i = a_{i-1} + u_i qd_i + s_i qdd_i`
//! from `a_{-1} = (0, -gravity)`, body forces `f_k = I_k a_k + v_k x* I_k v_k`, their sums over
//! the subtree `F_i` and `tau_i = s_i . F_i`: a change of `q_j` turns every body `k >= j` about
//! `s_j`, so each quantity of those bodies changes covariantly (`s_j x` or `s_j x*`) plus the
//! terms from the parent's motion, which does not turn:
//!
//! - `d v_k / d q_j = s_j x v_k + u_j`,
//! - `d a_k / d q_j = s_j x a_k + u_j x v_k + w_j`, `w_j = a_{j-1} x s_j + v_{j-1} x u_j`,
//! - `d f_k / d q_j = s_j x* f_k + B_k u_j + I_k w_j`, with `B_k x = Idot_k x + x x* (I_k v_k)`
//!   and `Idot_k = v_k x* I_k - I_k v_k x` the inertia's rate;
//! - `d f_k / d qd_j = B_k s_j + 2 I_k u_j`.
//!
//! The covariant part drops out of `tau_i` for `i >= j` (`(s_j x s_i) . F_i + s_i . (s_j x* F_i)
//! = 0`), so with composite sums `I^c`, `B^c` over links `max(i, j)..6`:
//!
//! - `i >= j`: `dtau_i/dq_j = (B^c_i^T s_i) . u_j + (I^c_i s_i) . w_j`,
//!   `dtau_i/dqd_j = (B^c_i^T s_i) . s_j + 2 (I^c_i s_i) . u_j`;
//! - `i < j`: `dtau_i/dq_j = s_i . (s_j x* F_j + B^c_j u_j + I^c_j w_j)`,
//!   `dtau_i/dqd_j = s_i . (B^c_j s_j + 2 I^c_j u_j)`;
//! - `M_ij = (I^c_i s_i) . s_j` for `i >= j`, mirrored,
//!
//! where `B^c^T x = Idot^c x - x x* H^c` (`Idot^c` is symmetric, `x -> x x* H` antisymmetric;
//! `H^c` the subtree's momentum). One pass down the chain, one up, then two dot products per
//! entry: `O(n^2)`, no 6x6 matrix formed.
//!
//! Friction `viscous qd + coulomb tanh(qd / eps) + offset` adds the diagonal
//! `viscous + coulomb (1 - tanh^2(qd / eps)) / eps` to `d tau / d qd`; the armature adds
//! `diag(armature)` to `M` and nothing else.

// Index loops: the entries of a 6x6 matrix by row and column read clearest as such.
#![allow(clippy::needless_range_loop)]

use super::{Bodies, DynModel};
use crate::robot::math;
use crate::robot::params::Friction;
use crate::robot::spatial::{inertia_rate, Force, Inertia, Motion};
use nalgebra::{Matrix6, Vector3, Vector6};

/// The derivatives of inverse dynamics at one state (and the torque itself).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RneaDerivatives {
    /// `tau` at the state.
    pub tau: Vector6<f64>,
    /// `d tau / d q`.
    pub dtau_dq: Matrix6<f64>,
    /// `d tau / d qd`.
    pub dtau_dqd: Matrix6<f64>,
    /// `d tau / d qdd = M` (with the armature), exactly symmetric.
    pub mass: Matrix6<f64>,
}

/// The chain's base-frame quantities at `(q, qd)` that do not depend on `qdd`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Kinematics {
    pub qd: Vector6<f64>,
    /// Joint twists `s_j`.
    pub s: [Motion; 6],
    /// Link velocities `v_j`.
    pub v: [Motion; 6],
    /// `u_j = v_{j-1} x s_j` (`u_0 = 0`).
    pub u: [Motion; 6],
    /// Composite inertias `I^c_j` (links j..6).
    pub comp: [Inertia; 6],
    /// Composite inertia rates `Idot^c_j`.
    pub rate: [Inertia; 6],
    /// Composite momenta `H^c_j`.
    pub momentum: [Force; 6],
    /// `I^c_j s_j`.
    pub i_s: [Force; 6],
    /// Each body's velocity-product force `v_j x* I_j v_j`.
    pub vxh: [Force; 6],
}

impl Kinematics {
    #[inline]
    pub fn new(b: &Bodies, qd: &Vector6<f64>) -> Self {
        let s = b.axis;
        let mut v = [Motion::zero(); 6];
        let mut u = [Motion::zero(); 6];
        let mut prev = Motion::zero();
        for j in 0..6 {
            if j > 0 {
                u[j] = prev.cross(&s[j]);
            }
            prev = prev.add(&s[j].scale(qd[j]));
            v[j] = prev;
        }
        let mut comp = [Inertia::default(); 6];
        let mut rate = [Inertia::default(); 6];
        let mut momentum = [Force::zero(); 6];
        let mut i_s = [Force::zero(); 6];
        let mut vxh = [Force::zero(); 6];
        let mut c = Inertia::default();
        let mut r = Inertia::default();
        let mut h = Force::zero();
        for k in (0..6).rev() {
            c.add_assign(&b.inertia[k]);
            r.add_assign(&inertia_rate(
                b.mass[k],
                &b.com[k],
                &b.inertia_com[k],
                &v[k],
            ));
            let hk = b.inertia[k].apply(&v[k]);
            vxh[k] = v[k].cross_force(&hk);
            h = h.add(&hk);
            comp[k] = c;
            rate[k] = r;
            momentum[k] = h;
            i_s[k] = c.apply(&s[k]);
        }
        Kinematics {
            qd: *qd,
            s,
            v,
            u,
            comp,
            rate,
            momentum,
            i_s,
            vxh,
        }
    }

    /// `M` (links only) from the composite inertias: `M_ij = (I^c_i s_i) . s_j`, `i >= j`.
    #[inline]
    pub fn mass_matrix(&self, armature: &Vector6<f64>) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        for i in 0..6 {
            for j in 0..i {
                let x = self.s[j].dot(&self.i_s[i]);
                m[(i, j)] = x;
                m[(j, i)] = x;
            }
            m[(i, i)] = self.s[i].dot(&self.i_s[i]) + armature[i];
        }
        m
    }
}

/// The accelerations' part of the forward pass: `w_j = a_{j-1} x s_j + v_{j-1} x u_j` and the
/// body forces `f_j = I_j a_j + v_j x* I_j v_j` for joint accelerations `qdd` and `gravity`.
#[inline]
pub(crate) fn body_forces(
    k: &Kinematics,
    b: &Bodies,
    gravity: &Vector3<f64>,
    qdd: &Vector6<f64>,
) -> ([Motion; 6], [Force; 6]) {
    let mut w = [Motion::zero(); 6];
    let mut f = [Force::zero(); 6];
    let mut a = Motion {
        ang: Vector3::zeros(),
        lin: -gravity,
    };
    let mut v_prev = Motion::zero();
    for j in 0..6 {
        w[j] = a.cross(&k.s[j]).add(&v_prev.cross(&k.u[j]));
        a = a.add(&k.u[j].scale(k.qd[j])).add(&k.s[j].scale(qdd[j]));
        f[j] = b.inertia[j].apply(&a).add(&k.vxh[j]);
        v_prev = k.v[j];
    }
    (w, f)
}

/// [`body_forces`] at `qdd` from its result at `qdd = 0` (both are affine in `qdd`): with
/// `alpha_j = sum_{l <= j} s_l qdd_l`, `w_j += alpha_{j-1} x s_j` and `f_j += I_j alpha_j`.
#[inline]
pub(crate) fn add_accelerations(
    k: &Kinematics,
    b: &Bodies,
    qdd: &Vector6<f64>,
    w: &mut [Motion; 6],
    f: &mut [Force; 6],
) {
    let mut alpha = Motion::zero();
    for j in 0..6 {
        if j > 0 {
            w[j] = w[j].add(&alpha.cross(&k.s[j]));
        }
        alpha = alpha.add(&k.s[j].scale(qdd[j]));
        f[j] = f[j].add(&b.inertia[j].apply(&alpha));
    }
}

/// The links' torques `s_i . sum_{k >= i} f_k` of the body forces `f`.
#[inline]
pub(crate) fn joint_torques(k: &Kinematics, f: &[Force; 6]) -> Vector6<f64> {
    let mut tau = Vector6::zeros();
    let mut fc = Force::zero();
    for i in (0..6).rev() {
        fc = fc.add(&f[i]);
        tau[i] = k.s[i].dot(&fc);
    }
    tau
}

/// The derivatives of the links' inverse dynamics `M qdd + C qd + g` (armature in `M`, no
/// friction) from the kinematics `k` and the forward pass `(w, f)` of [`body_forces`] at `qdd`;
/// `mass` is `M` ([`Kinematics::mass_matrix`]), passed through.
#[inline]
pub(crate) fn rnea_derivatives_kin(
    model: &DynModel,
    k: &Kinematics,
    w: &[Motion; 6],
    f: &[Force; 6],
    qdd: &Vector6<f64>,
    mass: Matrix6<f64>,
) -> RneaDerivatives {
    let mut out = RneaDerivatives {
        tau: Vector6::zeros(),
        dtau_dq: Matrix6::zeros(),
        dtau_dqd: Matrix6::zeros(),
        mass,
    };
    let mut fc = Force::zero();
    for i in (0..6).rev() {
        fc = fc.add(&f[i]);
        let (s, u) = (&k.s[i], &k.u[i]);
        let (comp, rate, h) = (&k.comp[i], &k.rate[i], &k.momentum[i]);
        out.tau[i] = s.dot(&fc);
        // Row i, columns j <= i.
        let (rate_s, s_h) = (rate.apply(s), s.cross_force(h));
        let row_b = rate_s.sub(&s_h);
        let row_i = &k.i_s[i];
        for j in 0..=i {
            out.dtau_dq[(i, j)] = k.u[j].dot(&row_b) + w[j].dot(row_i);
            out.dtau_dqd[(i, j)] = k.s[j].dot(&row_b) + 2.0 * k.u[j].dot(row_i);
        }
        // Column i, rows above it.
        if i > 0 {
            let hq = s
                .cross_force(&fc)
                .add(&rate.apply(u))
                .add(&u.cross_force(h))
                .add(&comp.apply(&w[i]));
            let g = rate_s.add(&s_h).add(&comp.apply(u).scale(2.0));
            for r in 0..i {
                out.dtau_dq[(r, i)] = k.s[r].dot(&hq);
                out.dtau_dqd[(r, i)] = k.s[r].dot(&g);
            }
        }
    }
    // The armature's torque `armature .* qdd` (its derivatives are in `mass` alone).
    model.add_armature_torque(qdd, &mut out.tau);
    out
}

/// The derivatives of `rnea` (`M qdd + C qd + g`, armature in `M`, no friction), as
/// Pinocchio's `computeRNEADerivatives` with `model.armature`.
pub fn rnea_derivatives(
    model: &DynModel,
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
    qdd: &Vector6<f64>,
) -> RneaDerivatives {
    let b = model.bodies(q);
    let k = Kinematics::new(&b, qd);
    let (w, f) = body_forces(&k, &b, &model.gravity, qdd);
    rnea_derivatives_kin(model, &k, &w, &f, qdd, k.mass_matrix(&model.armature))
}

/// `d (C qd) / d q` and `d (C qd) / d qd` of the Coriolis and centrifugal torques
/// [`coriolis_torque`](super::rnea::coriolis_torque) (inverse dynamics without gravity at
/// `qdd = 0`).
pub fn coriolis_torque_derivatives(
    model: &DynModel,
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
) -> (Matrix6<f64>, Matrix6<f64>) {
    let b = model.bodies(q);
    let k = Kinematics::new(&b, qd);
    let zero = Vector6::zeros();
    let (w, f) = body_forces(&k, &b, &Vector3::zeros(), &zero);
    let d = rnea_derivatives_kin(model, &k, &w, &f, &zero, Matrix6::zeros());
    (d.dtau_dq, d.dtau_dqd)
}

/// `d M / d q_k` for each joint k: `out[k][(i, j)] = d M_ij / d q_k`. Column j of `M` is the
/// torque `M e_j` of inverse dynamics at rest without gravity for `qdd = e_j`, so its `q`
/// derivative is that pass's `d tau / d q`: six passes on one set of kinematics.
pub fn mass_matrix_derivatives(model: &DynModel, q: &Vector6<f64>) -> [Matrix6<f64>; 6] {
    let b = model.bodies(q);
    let zero = Vector6::zeros();
    let k = Kinematics::new(&b, &zero);
    let mut out = [Matrix6::zeros(); 6];
    for j in 0..6 {
        let e = Vector6::from_fn(|r, _| if r == j { 1.0 } else { 0.0 });
        let (w, f) = body_forces(&k, &b, &Vector3::zeros(), &e);
        let d = rnea_derivatives_kin(model, &k, &w, &f, &e, Matrix6::zeros());
        for (kq, dm) in out.iter_mut().enumerate() {
            for i in 0..6 {
                dm[(i, j)] = d.dtau_dq[(i, kq)];
            }
        }
    }
    out
}

/// `d friction / d qd` (diagonal): `viscous + coulomb (1 - tanh^2(qd / eps)) / eps`.
#[inline]
pub fn friction_derivative(friction: &Friction, qd: &Vector6<f64>) -> Vector6<f64> {
    let mut d = friction.viscous;
    for j in 0..6 {
        if friction.coulomb[j] != 0.0 {
            let t = math::tanh(qd[j] / friction.epsilon);
            d[j] += friction.coulomb[j] * (1.0 - t * t) / friction.epsilon;
        }
    }
    d
}

/// The derivatives of full inverse dynamics (`inverse_dynamics`: `rnea` plus friction).
pub fn inverse_dynamics_derivatives(
    model: &DynModel,
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
    qdd: &Vector6<f64>,
) -> RneaDerivatives {
    let mut d = rnea_derivatives(model, q, qd, qdd);
    d.tau += model.friction.torque(qd);
    let df = friction_derivative(&model.friction, qd);
    for j in 0..6 {
        d.dtau_dqd[(j, j)] += df[j];
    }
    d
}

/// `d g / d q` of the gravity torques `g(q)`: the `q` derivative at rest (no velocity, no
/// acceleration), where `u = 0`, `Idot = 0`, `H = 0` and `w_j = (0, -gravity) x s_j`.
pub fn gravity_derivative(model: &DynModel, q: &Vector6<f64>) -> Matrix6<f64> {
    let b = model.bodies(q);
    let a0 = Motion {
        ang: Vector3::zeros(),
        lin: -model.gravity,
    };
    let w: [Motion; 6] = std::array::from_fn(|j| a0.cross(&b.axis[j]));
    let mut d = Matrix6::zeros();
    let mut comp = Inertia::default();
    for i in (0..6).rev() {
        comp.add_assign(&b.inertia[i]);
        let s = &b.axis[i];
        let row_i = comp.apply(s);
        for j in 0..=i {
            d[(i, j)] = w[j].dot(&row_i);
        }
        if i > 0 {
            let fc = comp.apply(&a0);
            let hq = s.cross_force(&fc).add(&comp.apply(&w[i]));
            for r in 0..i {
                d[(r, i)] = b.axis[r].dot(&hq);
            }
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::dynamics::crba::mass_matrix;
    use crate::robot::dynamics::rnea::{gravity_torque, inverse_dynamics, rnea};
    use crate::robot::dynamics::test_support::{central, loaded_model, random_vec};
    use crate::robot::params::{InertiaModel, Robot};
    use crate::robot::testutil::{random_q, Rng};

    fn rel(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
        (a - b).abs().max() / b.abs().max().max(1.0)
    }

    /// Every model variant: bare, friction alone, armature alone, everything with a payload.
    fn variants() -> Vec<DynModel> {
        let full = loaded_model(InertiaModel::Published);
        let mut bare = DynModel::new(
            Robot::ur10e(),
            Default::default(),
            full.gravity,
            Default::default(),
        );
        bare.armature = Vector6::zeros();
        let mut friction_only = bare;
        friction_only.friction = full.friction;
        let armature_only = bare.with_armature(full.armature);
        vec![
            bare,
            friction_only,
            armature_only,
            full,
            loaded_model(InertiaModel::Cylinder),
        ]
    }

    #[test]
    fn inverse_dynamics_derivatives_match_central_differences() {
        let mut rng = Rng::new(191);
        for m in variants() {
            let (mut wq, mut wv, mut wa): (f64, f64, f64) = (0.0, 0.0, 0.0);
            for _ in 0..200 {
                let q = random_q(&mut rng);
                let qd = random_vec(&mut rng, 2.0);
                let qdd = random_vec(&mut rng, 5.0);
                let d = inverse_dynamics_derivatives(&m, &q, &qd, &qdd);
                assert!((d.tau - inverse_dynamics(&m, &q, &qd, &qdd)).abs().max() < 1e-10);
                let h = 1e-6;
                let fq = central(|x| inverse_dynamics(&m, x, &qd, &qdd), &q, h);
                let fv = central(|x| inverse_dynamics(&m, &q, x, &qdd), &qd, h);
                let fa = central(|x| inverse_dynamics(&m, &q, &qd, x), &qdd, h);
                wq = wq.max(rel(&d.dtau_dq, &fq));
                wv = wv.max(rel(&d.dtau_dqd, &fv));
                wa = wa.max(rel(&d.mass, &fa));
            }
            assert!(wq < 1e-7 && wv < 1e-7 && wa < 1e-7, "{wq} {wv} {wa}");
        }
    }

    /// `d tau / d qdd = M` (the CRBA's, armature included), exactly symmetric; the velocity
    /// term is quadratic in `qd`, so `(d tau / d qd) qd = 2 C qd` (Euler's theorem); at rest
    /// `d tau / d q = d g / d q`, the Hessian of the potential energy (symmetric), and
    /// `d tau / d qd = 0`.
    #[test]
    fn identities() {
        let mut rng = Rng::new(192);
        for m in variants() {
            for _ in 0..200 {
                let q = random_q(&mut rng);
                let qd = random_vec(&mut rng, 2.0);
                let qdd = random_vec(&mut rng, 5.0);
                let d = rnea_derivatives(&m, &q, &qd, &qdd);
                assert_eq!(d.mass, d.mass.transpose());
                assert!((d.mass - mass_matrix(&m, &q)).abs().max() < 1e-12);
                // The velocity term is quadratic in qd: d(C qd)/dqd qd = 2 C qd.
                let c_qd = rnea(&m, &q, &qd, &Vector6::zeros()) - gravity_torque(&m, &q);
                assert!((d.dtau_dqd * qd - c_qd * 2.0).abs().max() < 1e-10);
                let rest = rnea_derivatives(&m, &q, &Vector6::zeros(), &Vector6::zeros());
                assert!((rest.dtau_dq - gravity_derivative(&m, &q)).abs().max() < 1e-11);
                assert_eq!(rest.dtau_dqd, Matrix6::zeros());
                // d g / d q is the Hessian of the potential energy: symmetric.
                let dg = gravity_derivative(&m, &q);
                assert!((dg - dg.transpose()).abs().max() < 1e-11);
            }
        }
    }

    #[test]
    fn mass_matrix_and_coriolis_derivatives_match_central_differences() {
        use crate::robot::dynamics::rnea::coriolis_torque;
        let mut rng = Rng::new(196);
        for m in variants() {
            for _ in 0..100 {
                let q = random_q(&mut rng);
                let qd = random_vec(&mut rng, 2.0);
                let dm = mass_matrix_derivatives(&m, &q);
                let h = 1e-6;
                for (k, dmk) in dm.iter().enumerate() {
                    let (mut qp, mut qm) = (q, q);
                    qp[k] += h;
                    qm[k] -= h;
                    let fd = (mass_matrix(&m, &qp) - mass_matrix(&m, &qm)) / (2.0 * h);
                    assert!(rel(dmk, &fd) < 1e-7, "dM/dq{k}");
                }
                // The first joint turns the whole arm about the vertical: M does not change.
                assert!(dm[0].abs().max() < 1e-12);
                let (cq, cv) = coriolis_torque_derivatives(&m, &q, &qd);
                assert!(rel(&cq, &central(|x| coriolis_torque(&m, x, &qd), &q, h)) < 1e-7);
                assert!(rel(&cv, &central(|x| coriolis_torque(&m, &q, x), &qd, h)) < 1e-7);
            }
        }
    }

    #[test]
    fn gravity_derivative_matches_central_differences() {
        let mut rng = Rng::new(193);
        for m in variants() {
            for _ in 0..200 {
                let q = random_q(&mut rng);
                let fd = central(|x| gravity_torque(&m, x), &q, 1e-6);
                assert!(rel(&gravity_derivative(&m, &q), &fd) < 1e-8);
            }
        }
    }
}
