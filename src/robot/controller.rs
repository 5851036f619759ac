//! Computed-torque control with a PD outer loop (seed 000 eq. 102, friction included in N):
//! `tau = M(q) (qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd)`, `e = q_d - q`,
//! each joint clipped to `[-tau_max, tau_max]`. One RNEA pass computes it.

use super::dynamics::rnea::inverse_dynamics;
use super::dynamics::DynModel;
use nalgebra::Vector6;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// 1/s2
    pub kp: Vector6<f64>,
    /// 1/s
    pub kv: Vector6<f64>,
    /// N.m
    pub tau_max: Vector6<f64>,
}

/// Desired motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Desired {
    pub q: Vector6<f64>,
    pub qd: Vector6<f64>,
    pub qdd: Vector6<f64>,
}

/// The control torque, and whether any joint saturated.
pub fn computed_torque(
    model: &DynModel,
    gains: &Gains,
    d: &Desired,
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
) -> (Vector6<f64>, bool) {
    let e = d.q - q;
    let e_dot = d.qd - qd;
    let qdd_ref = d.qdd + gains.kv.component_mul(&e_dot) + gains.kp.component_mul(&e);
    let raw = inverse_dynamics(model, q, qd, &qdd_ref);
    let mut saturated = false;
    let tau = Vector6::from_fn(|j, _| {
        let lim = gains.tau_max[j];
        if raw[j] > lim || raw[j] < -lim {
            saturated = true;
        }
        raw[j].clamp(-lim, lim)
    });
    (tau, saturated)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::dynamics::crba::mass_matrix;
    use crate::robot::dynamics::rnea::inverse_dynamics;
    use crate::robot::params::{Q_HOME, UR10E_TAU_MAX};

    #[test]
    fn equals_textbook_formula_and_saturates() {
        let model = DynModel::ur10e();
        let gains = Gains {
            kp: Vector6::repeat(100.0),
            kv: Vector6::repeat(20.0),
            tau_max: Vector6::from(UR10E_TAU_MAX),
        };
        let q = Vector6::from(Q_HOME);
        let qd = Vector6::new(0.1, 0.2, -0.1, 0.0, 0.3, 0.1);
        let d = Desired {
            q: q + Vector6::repeat(0.01),
            qd: Vector6::zeros(),
            qdd: Vector6::repeat(0.5),
        };
        let (tau, sat) = computed_torque(&model, &gains, &d, &q, &qd);
        let qdd_ref = d.qdd + (d.qd - qd) * 20.0 + (d.q - q) * 100.0;
        let expect = mass_matrix(&model, &q) * qdd_ref
            + inverse_dynamics(&model, &q, &qd, &Vector6::zeros());
        assert!(!sat);
        assert!((tau - expect).abs().max() < 1e-10);
        let far = Desired {
            q: q + Vector6::repeat(3.0),
            ..d
        };
        let (tau, sat) = computed_torque(&model, &gains, &far, &q, &qd);
        assert!(
            sat && tau
                .iter()
                .zip(UR10E_TAU_MAX.iter())
                .all(|(t, m)| t.abs() <= *m)
        );
    }
}
