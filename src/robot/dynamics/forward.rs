//! Forward dynamics: `qdd = M(q)^-1 (tau - C(q, qd) qd - g(q) - friction(qd))`.
//!
//! The mass matrix by CRBA and the bias by one RNEA pass share the same joint frames; the solve
//! is a 6x6 `L D L^T` factorisation on the stack. For six joints this is as fast as the
//! articulated-body algorithm and exact to rounding, and it also gives `M` for the energy and
//! the observer.

use super::crba::mass_matrix_frames;
use super::rnea::rnea_frames;
use super::{DynModel, JointFrames};
use nalgebra::{Matrix6, Vector6};

/// Mass matrix and bias torques `C qd + g + friction` at one state.
#[derive(Clone, Copy, Debug)]
pub struct DynTerms {
    pub mass: Matrix6<f64>,
    pub bias: Vector6<f64>,
}

impl DynTerms {
    #[inline]
    pub fn new(model: &DynModel, q: &Vector6<f64>, qd: &Vector6<f64>) -> Self {
        let x = JointFrames::new(model, q);
        let mass = mass_matrix_frames(model, &x);
        let bias = rnea_frames(model, &x, &model.gravity, qd, &Vector6::zeros())
            + model.friction.torque(qd);
        DynTerms { mass, bias }
    }

    /// `qdd` for the total joint torque `tau` (motor plus external); `None` when `M` is not
    /// positive definite (a corrupted state).
    #[inline]
    pub fn acceleration(&self, tau: &Vector6<f64>) -> Option<Vector6<f64>> {
        solve_ldlt(&self.mass, &(tau - self.bias))
    }
}

/// `x` with `M x = b` for a symmetric positive definite `M`, by `M = L D L^T` (`L` unit lower
/// triangular, `D` diagonal); `None` unless every pivot is positive.
///
/// Speed: no square roots, and the triangular solves multiply by the pivots' reciprocals
/// instead of dividing (nalgebra's `Cholesky` divides twice per row), which shortens the chain
/// from `M` to `qdd` that each RK4 stage waits for: an RK4 substep took 0.79-0.80 of the
/// base-frame code's time instead of 0.87-0.89 (A/B of both in one process, 6 runs each),
/// although it executes more instructions (RK4 substep 21137 -> 22877).
#[inline]
fn solve_ldlt(m: &Matrix6<f64>, b: &Vector6<f64>) -> Option<Vector6<f64>> {
    Ldlt::new(m).map(|f| f.solve(b))
}

/// The factors `M = L D L^T` of a symmetric positive definite 6x6 matrix: `L` unit lower
/// triangular (below the diagonal of `l`), the reciprocals of `D`'s pivots in `inv_d`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ldlt {
    l: Matrix6<f64>,
    inv_d: [f64; 6],
}

impl Ldlt {
    /// `None` unless every pivot is positive.
    #[inline]
    pub fn new(m: &Matrix6<f64>) -> Option<Self> {
        // In place: L below the diagonal, D on it.
        let mut l = *m;
        let mut inv_d = [0.0; 6];
        for j in 0..6 {
            // ld[k] = L_jk D_k.
            let mut ld = [0.0; 6];
            for k in 0..j {
                ld[k] = l[(j, k)] * l[(k, k)];
                l[(j, j)] -= l[(j, k)] * ld[k];
            }
            let pivot = l[(j, j)];
            if pivot.is_nan() || pivot <= 0.0 {
                return None;
            }
            inv_d[j] = 1.0 / pivot;
            for i in j + 1..6 {
                let mut s = l[(i, j)];
                for k in 0..j {
                    s -= l[(i, k)] * ld[k];
                }
                l[(i, j)] = s * inv_d[j];
            }
        }
        Some(Ldlt { l, inv_d })
    }

    /// `x` with `M x = b`.
    #[inline]
    pub fn solve(&self, b: &Vector6<f64>) -> Vector6<f64> {
        let l = &self.l;
        // L y = b, then D z = y, then L^T x = z.
        let mut x = *b;
        for i in 0..6 {
            for k in 0..i {
                x[i] -= l[(i, k)] * x[k];
            }
        }
        for i in 0..6 {
            x[i] *= self.inv_d[i];
        }
        for i in (0..6).rev() {
            for k in i + 1..6 {
                x[i] -= l[(k, i)] * x[k];
            }
        }
        x
    }

    /// `M^-1 = L^-T D^-1 L^-1`, exactly symmetric (the lower triangle computed, mirrored).
    #[inline]
    pub fn inverse(&self) -> Matrix6<f64> {
        let l = &self.l;
        // Columns of L^-1 (unit lower triangular), by forward substitution.
        let mut li = Matrix6::identity();
        for c in 0..6 {
            for i in c + 1..6 {
                let mut s = -l[(i, c)];
                for k in c + 1..i {
                    s -= l[(i, k)] * li[(k, c)];
                }
                li[(i, c)] = s;
            }
        }
        // (M^-1)_ij = sum_{k >= max(i, j)} L^-1_ki D^-1_k L^-1_kj.
        let mut inv = Matrix6::zeros();
        for i in 0..6 {
            for j in 0..=i {
                let mut s = 0.0;
                for k in i..6 {
                    s += li[(k, i)] * self.inv_d[k] * li[(k, j)];
                }
                inv[(i, j)] = s;
                inv[(j, i)] = s;
            }
        }
        inv
    }
}

/// `qdd` for joint torques `tau` (motor plus external).
pub fn forward_dynamics(
    model: &DynModel,
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
    tau: &Vector6<f64>,
) -> Option<Vector6<f64>> {
    DynTerms::new(model, q, qd).acceleration(tau)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::dynamics::rnea::inverse_dynamics;
    use crate::robot::dynamics::test_support::{loaded_model, random_vec};
    use crate::robot::params::InertiaModel;
    use crate::robot::testutil::{random_q, Rng};

    #[test]
    fn forward_dynamics_inverts_inverse_dynamics() {
        let model = loaded_model(InertiaModel::Published);
        let mut rng = Rng::new(51);
        let mut worst: f64 = 0.0;
        for _ in 0..1000 {
            let q = random_q(&mut rng);
            let qd = random_vec(&mut rng, 2.0);
            let qdd = random_vec(&mut rng, 10.0);
            let tau = inverse_dynamics(&model, &q, &qd, &qdd);
            let back = forward_dynamics(&model, &q, &qd, &tau).unwrap();
            worst = worst.max((back - qdd).abs().max());
        }
        assert!(worst < 1e-8, "{worst}");
    }
}
