//! Forward dynamics: `qdd = M(q)^-1 (tau - C(q, qd) qd - g(q) - friction(qd))`.
//!
//! The mass matrix by CRBA and the bias by one RNEA pass share the same kinematics; the solve is
//! a 6x6 Cholesky factorisation on the stack. For six joints this is as fast as the
//! articulated-body algorithm and exact to rounding, and it also gives `M` for the energy and
//! the observer.

use super::crba::mass_matrix_frames;
use super::rnea::rnea_frames;
use super::{DynModel, JointFrames};
use nalgebra::{Cholesky, Matrix6, Vector6, U6};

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
        let chol: Cholesky<f64, U6> = Cholesky::new(self.mass)?;
        Some(chol.solve(&(tau - self.bias)))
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
