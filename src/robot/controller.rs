//! Computed-torque control with a PD outer loop (seed 000 eq. 102, friction included in N):
//! `tau = M(q) (qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd)`, `e = q_d - q`,
//! each joint clipped to `[-tau_max, tau_max]`. One RNEA pass computes it.

use super::dynamics::rnea::inverse_dynamics;
use super::dynamics::rnea_derivatives::inverse_dynamics_derivatives;
use super::dynamics::DynModel;
use nalgebra::{Matrix6, Vector6};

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

/// The derivatives of [`computed_torque`] with respect to each of its inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComputedTorqueDerivatives {
    pub d_q_d: Matrix6<f64>,
    pub d_qd_d: Matrix6<f64>,
    pub d_qdd_d: Matrix6<f64>,
    pub d_q: Matrix6<f64>,
    pub d_qd: Matrix6<f64>,
}

/// The derivatives of [`computed_torque`]: with `a = qdd_d + Kv e_dot + Kp e` and `ID` the
/// inverse dynamics, `d tau/d qdd_d = M`, `d tau/d qd_d = M Kv`, `d tau/d q_d = M Kp`,
/// `d tau/d q = d ID/d q (at a) - M Kp`, `d tau/d qd = d ID/d qd - M Kv`. The row of a joint
/// whose unclipped torque is strictly beyond `tau_max` is zero (the clipped torque is constant
/// there); at exactly `+-tau_max` the row is the unclipped one (the derivative from inside).
pub fn computed_torque_derivatives(
    model: &DynModel,
    gains: &Gains,
    d: &Desired,
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
) -> ComputedTorqueDerivatives {
    let e = d.q - q;
    let e_dot = d.qd - qd;
    let qdd_ref = d.qdd + gains.kv.component_mul(&e_dot) + gains.kp.component_mul(&e);
    let id = inverse_dynamics_derivatives(model, q, qd, &qdd_ref);
    let m_kp = id.mass * Matrix6::from_diagonal(&gains.kp);
    let m_kv = id.mass * Matrix6::from_diagonal(&gains.kv);
    let mut out = ComputedTorqueDerivatives {
        d_q_d: m_kp,
        d_qd_d: m_kv,
        d_qdd_d: id.mass,
        d_q: id.dtau_dq - m_kp,
        d_qd: id.dtau_dqd - m_kv,
    };
    for j in 0..6 {
        let lim = gains.tau_max[j];
        if id.tau[j] > lim || id.tau[j] < -lim {
            for m in [
                &mut out.d_q_d,
                &mut out.d_qd_d,
                &mut out.d_qdd_d,
                &mut out.d_q,
                &mut out.d_qd,
            ] {
                m.set_row(j, &nalgebra::RowVector6::zeros());
            }
        }
    }
    out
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

    #[test]
    fn derivatives_match_central_differences_and_vanish_when_clipped() {
        use crate::robot::dynamics::test_support::{loaded_model, random_vec};
        use crate::robot::params::InertiaModel;
        use crate::robot::testutil::{random_q, Rng};
        let model = loaded_model(InertiaModel::Published);
        let mut rng = Rng::new(198);
        let mut clipped_rows = 0;
        for _ in 0..200 {
            let gains = Gains {
                kp: random_vec(&mut rng, 1.0).map(|x| 100.0 * (1.5 + x)),
                kv: random_vec(&mut rng, 1.0).map(|x| 20.0 * (1.5 + x)),
                tau_max: random_vec(&mut rng, 1.0).map(|x| 60.0 * (1.5 + x)),
            };
            let d = Desired {
                q: random_q(&mut rng),
                qd: random_vec(&mut rng, 1.0),
                qdd: random_vec(&mut rng, 2.0),
            };
            let (q, qd) = (d.q + random_vec(&mut rng, 0.05), random_vec(&mut rng, 1.0));
            let an = computed_torque_derivatives(&model, &gains, &d, &q, &qd);
            let h = 1e-6;
            let tau = |d: &Desired, q: &Vector6<f64>, qd: &Vector6<f64>| {
                computed_torque(&model, &gains, d, q, qd).0
            };
            let (raw, _) = computed_torque(
                &model,
                &Gains {
                    tau_max: Vector6::repeat(1e9),
                    ..gains
                },
                &d,
                &q,
                &qd,
            );
            // Skip states within a finite-difference step of a limit (the kink).
            if (0..6).any(|j| (raw[j].abs() - gains.tau_max[j]).abs() < 1e-2) {
                continue;
            }
            clipped_rows += (0..6).filter(|&j| raw[j].abs() > gains.tau_max[j]).count();
            let mut worst: f64 = 0.0;
            for k in 0..6 {
                let e = Vector6::from_fn(|r, _| if r == k { h } else { 0.0 });
                let cols = [
                    (
                        tau(&Desired { q: d.q + e, ..d }, &q, &qd)
                            - tau(&Desired { q: d.q - e, ..d }, &q, &qd),
                        an.d_q_d,
                    ),
                    (
                        tau(&Desired { qd: d.qd + e, ..d }, &q, &qd)
                            - tau(&Desired { qd: d.qd - e, ..d }, &q, &qd),
                        an.d_qd_d,
                    ),
                    (
                        tau(
                            &Desired {
                                qdd: d.qdd + e,
                                ..d
                            },
                            &q,
                            &qd,
                        ) - tau(
                            &Desired {
                                qdd: d.qdd - e,
                                ..d
                            },
                            &q,
                            &qd,
                        ),
                        an.d_qdd_d,
                    ),
                    (tau(&d, &(q + e), &qd) - tau(&d, &(q - e), &qd), an.d_q),
                    (tau(&d, &q, &(qd + e)) - tau(&d, &q, &(qd - e)), an.d_qd),
                ];
                for (diff, m) in cols {
                    let fd = diff / (2.0 * h);
                    worst = worst.max((fd - m.column(k)).abs().max() / m.abs().max().max(1.0));
                }
            }
            assert!(worst < 1e-6, "{worst}");
        }
        assert!(clipped_rows > 50, "{clipped_rows}");
    }
}
