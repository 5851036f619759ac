//! The Coriolis matrix `C(q, qd)` built from the Christoffel symbols of `M(q)`, so that
//! `Mdot - 2C` is skew-symmetric and `C^T qd` is the one the momentum observer needs.
//!
//! Per body, with base-frame Jacobian columns `s_j` and their rates `sdot_j = V_{j-1} x s_j`,
//! the Christoffel-consistent factorisation (Echeandia and Wensing, 2021) is
//! `C = sum_b J_b^T (I_b Jdot_b + B_b J_b)`, `B_b = 1/2 (Idot_b + (I_b V_b) xbar*)`,
//! `Idot_b = (V_b x*) I_b - I_b (V_b x)`. Summed over the subtree like the composite-rigid-body
//! algorithm, with `m = max(i, j)`:
//!
//! `C_ij = s_i . (I^c_m sdot_j) + 1/2 s_i . (Idot^c_m s_j) + 1/2 (s_i x s_j) . H^c_m`
//!
//! where `I^c`, `Idot^c` and `H^c` (momentum) are sums over links m..6. Symmetry of the spatial
//! inertia and of its rate lets every entry reuse three products per `m`: `O(n^2)` dot products.
//! With `(u x v) . f = -v . (u x* f)`, the last term is `s_i . (s_m x* H^c_m)` above the
//! diagonal and `-s_j . (s_m x* H^c_m)` below it, so an entry above is one dot product with
//! `I^c_m sdot_m + 1/2 (Idot^c_m s_m + s_m x* H^c_m)` and one below two.

use super::{Bodies, DynModel};
use crate::robot::spatial::{inertia_rate, Force, Inertia, Motion};
use nalgebra::{Matrix6, Vector6};

/// Composite inertias `I^c_k = sum_{j >= k} I_j` (base frame).
#[inline]
fn composite(b: &Bodies) -> [Inertia; 6] {
    let mut c = [Inertia::default(); 6];
    let mut acc = Inertia::default();
    for k in (0..6).rev() {
        acc.add_assign(&b.inertia[k]);
        c[k] = acc;
    }
    c
}

#[inline]
pub fn coriolis_matrix_bodies(b: &Bodies, qd: &Vector6<f64>) -> Matrix6<f64> {
    let v = b.velocities(qd);
    let comp = composite(b);
    let mut sdot = [Motion::zero(); 6];
    for j in 1..6 {
        sdot[j] = v[j - 1].cross(&b.axis[j]);
    }
    let mut rate = [Inertia::default(); 6];
    let mut momentum = [Force::zero(); 6];
    let mut rate_acc = Inertia::default();
    let mut mom_acc = Force::zero();
    for k in (0..6).rev() {
        rate_acc.add_assign(&inertia_rate(
            b.mass[k],
            &b.com[k],
            &b.inertia_com[k],
            &v[k],
        ));
        mom_acc = mom_acc.add(&b.inertia[k].apply(&v[k]));
        rate[k] = rate_acc;
        momentum[k] = mom_acc;
    }
    // Speed: the per-m forces below make an entry one or two dot products instead of three
    // dot products and a spatial cross product: 11708 -> 9327 instructions per call.
    let mut c = Matrix6::zeros();
    for m in 0..6 {
        let s_m = &b.axis[m];
        let i_s = comp[m].apply(s_m);
        let id_s = rate[m].apply(s_m);
        let s_h = s_m.cross_force(&momentum[m]);
        let above = comp[m].apply(&sdot[m]).add(&id_s.add(&s_h).scale(0.5));
        let below = id_s.sub(&s_h).scale(0.5);
        for i in 0..=m {
            c[(i, m)] = b.axis[i].dot(&above);
        }
        for j in 0..m {
            c[(m, j)] = sdot[j].dot(&i_s) + b.axis[j].dot(&below);
        }
    }
    c
}

/// `C(q, qd)`.
pub fn coriolis_matrix(model: &DynModel, q: &Vector6<f64>, qd: &Vector6<f64>) -> Matrix6<f64> {
    coriolis_matrix_bodies(&model.bodies(q), qd)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::dynamics::crba::mass_matrix;
    use crate::robot::dynamics::rnea::coriolis_torque;
    use crate::robot::dynamics::test_support::{loaded_model, random_vec};
    use crate::robot::params::InertiaModel;
    use crate::robot::testutil::{random_q, Rng};

    #[test]
    fn c_qd_is_rnea_and_mdot_minus_2c_is_skew() {
        let model = loaded_model(InertiaModel::Published);
        let mut rng = Rng::new(41);
        let (mut worst_vec, mut worst_skew): (f64, f64) = (0.0, 0.0);
        for _ in 0..1000 {
            let q = random_q(&mut rng);
            let qd = random_vec(&mut rng, 2.0);
            let c = coriolis_matrix(&model, &q, &qd);
            let cv = coriolis_torque(&model, &q, &qd);
            worst_vec = worst_vec.max((c * qd - cv).abs().max());
            let h = 1e-6;
            let mdot = (mass_matrix(&model, &(q + qd * h)) - mass_matrix(&model, &(q - qd * h)))
                / (2.0 * h);
            let n = mdot - c * 2.0;
            worst_skew = worst_skew.max((n + n.transpose()).abs().max());
        }
        assert!(worst_vec < 1e-12, "C qd vs RNEA: {worst_vec}");
        assert!(worst_skew < 1e-7, "Mdot - 2C not skew: {worst_skew}");
    }

    #[test]
    fn equals_christoffel_symbols_of_m() {
        let model = loaded_model(InertiaModel::Cylinder);
        let mut rng = Rng::new(42);
        let mut worst: f64 = 0.0;
        for _ in 0..200 {
            let q = random_q(&mut rng);
            let qd = random_vec(&mut rng, 2.0);
            let h = 1e-6;
            let dm: [Matrix6<f64>; 6] = std::array::from_fn(|k| {
                let mut qp = q;
                let mut qm = q;
                qp[k] += h;
                qm[k] -= h;
                (mass_matrix(&model, &qp) - mass_matrix(&model, &qm)) / (2.0 * h)
            });
            let mut c_ref = Matrix6::zeros();
            for i in 0..6 {
                for j in 0..6 {
                    for k in 0..6 {
                        c_ref[(i, j)] +=
                            0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * qd[k];
                    }
                }
            }
            worst = worst.max((coriolis_matrix(&model, &q, &qd) - c_ref).abs().max());
        }
        assert!(worst < 1e-8, "{worst}");
    }
}
