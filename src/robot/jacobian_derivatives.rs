//! Derivatives of the differential kinematics with respect to the joint angles: the kinematic
//! Hessian `dJ/dq`, `d(J qd)/dq`, and the determinant and singularity factors of
//! [`super::jacobian::Singularity`].
//!
//! With `z_i`, `o_i` the axis and origin of joint i (0-based, base frame) and `p` the TCP,
//! joint k moves `z_i`, `o_i` only for `k < i` and always moves `p`:
//! `d z_i / d q_k = z_k x z_i` (k < i), `d p / d q_k = z_k x (p - o_k)`, so for the column
//! `J_i = [z_i x (p - o_i); z_i]`:
//! `d J_i / d q_k = [z_k x (z_i x (p - o_i)); z_k x z_i]` for `k < i` and
//! `[z_i x (z_k x (p - o_k)); 0]` for `k >= i`.

use super::fk::ChainFrames;
use super::params::DhTable;
use nalgebra::{Matrix6, RowVector6, SMatrix, Vector3, Vector6};

/// `dJ/dq_k` for k = 0..5, of the Jacobian of the point `p` (base frame) carried by the last
/// link ([`super::jacobian::jacobian_at`]).
pub fn jacobian_hessian(chain: &ChainFrames, p: &Vector3<f64>) -> [Matrix6<f64>; 6] {
    let mut h = [Matrix6::zeros(); 6];
    let z: [Vector3<f64>; 6] = std::array::from_fn(|i| chain.axis(i));
    let o: [Vector3<f64>; 6] = std::array::from_fn(|i| chain.axis_point(i));
    for (k, hk) in h.iter_mut().enumerate() {
        for i in 0..6 {
            let (lin, ang) = if k < i {
                (z[k].cross(&z[i].cross(&(p - o[i]))), z[k].cross(&z[i]))
            } else {
                (z[i].cross(&z[k].cross(&(p - o[k]))), Vector3::zeros())
            };
            hk.fixed_view_mut::<3, 1>(0, i).copy_from(&lin);
            hk.fixed_view_mut::<3, 1>(3, i).copy_from(&ang);
        }
    }
    h
}

/// `dJ/dq` as the derivative of the `J[6,6]` output: row `6 r + c` is `d J[r, c]` (row-major
/// names), column k is `d/dq_k`.
pub fn jacobian_matrix(h: &[Matrix6<f64>; 6]) -> SMatrix<f64, 36, 6> {
    let mut d = SMatrix::<f64, 36, 6>::zeros();
    for (k, hk) in h.iter().enumerate() {
        for r in 0..6 {
            for c in 0..6 {
                d[(6 * r + c, k)] = hk[(r, c)];
            }
        }
    }
    d
}

/// `d(J qd)/dq`: column k is `(dJ/dq_k) qd` (and `d(J qd)/dqd = J`).
pub fn twist_wrt_q(h: &[Matrix6<f64>; 6], qd: &Vector6<f64>) -> Matrix6<f64> {
    let mut d = Matrix6::zeros();
    for (k, hk) in h.iter().enumerate() {
        d.set_column(k, &(hk * qd));
    }
    d
}

/// `d(Jdot qd)/dqd` (with `Jdot qd = sum_k qd_k (dJ/dq_k) qd`, the bias acceleration of
/// [`super::jacobian::jdot_qd_at`]): column j is `(dJ/dq_j) qd + Jdot e_j`.
pub fn bias_wrt_qd(h: &[Matrix6<f64>; 6], qd: &Vector6<f64>) -> Matrix6<f64> {
    let mut jdot = Matrix6::zeros();
    for (k, hk) in h.iter().enumerate() {
        jdot += hk * qd[k];
    }
    let mut d = jdot;
    for (j, hj) in h.iter().enumerate() {
        let c = d.column(j) + hj * qd;
        d.set_column(j, &c);
    }
    d
}

/// `d(Jdot qd)/dq`: column m is `sum_{k,i} qd_k qd_i d(dJ_i/dq_k)/dq_m`, the third-order
/// kinematics of the columns of [`jacobian_hessian`], differentiated with the same rules
/// (`d z_a/dq_m = z_m x z_a` for m < a; `d(p - o_a)/dq_m = z_m x (p - o_a)` for m < a,
/// `z_m x (p - o_m)` otherwise).
pub fn bias_wrt_q(chain: &ChainFrames, p: &Vector3<f64>, qd: &Vector6<f64>) -> Matrix6<f64> {
    let z: [Vector3<f64>; 6] = std::array::from_fn(|i| chain.axis(i));
    let o: [Vector3<f64>; 6] = std::array::from_fn(|i| chain.axis_point(i));
    let r: [Vector3<f64>; 6] = std::array::from_fn(|i| p - o[i]);
    // d z_a / dq_m and d r_a / dq_m.
    let dz = |a: usize, m: usize| {
        if m < a {
            z[m].cross(&z[a])
        } else {
            Vector3::zeros()
        }
    };
    let dr = |a: usize, m: usize| {
        if m < a {
            z[m].cross(&r[a])
        } else {
            z[m].cross(&r[m])
        }
    };
    let mut d = Matrix6::zeros();
    for m in 0..6 {
        let (mut lin, mut ang) = (Vector3::zeros(), Vector3::zeros());
        for k in 0..6 {
            for i in 0..6 {
                let w = qd[k] * qd[i];
                if w == 0.0 {
                    continue;
                }
                if k < i {
                    // lin = z_k x (z_i x r_i), ang = z_k x z_i
                    let zi_ri = z[i].cross(&r[i]);
                    lin += (dz(k, m).cross(&zi_ri)
                        + z[k].cross(&(dz(i, m).cross(&r[i]) + z[i].cross(&dr(i, m)))))
                        * w;
                    ang += (dz(k, m).cross(&z[i]) + z[k].cross(&dz(i, m))) * w;
                } else {
                    // lin = z_i x (z_k x r_k), ang = 0
                    let zk_rk = z[k].cross(&r[k]);
                    lin += (dz(i, m).cross(&zk_rk)
                        + z[i].cross(&(dz(k, m).cross(&r[k]) + z[k].cross(&dr(k, m)))))
                        * w;
                }
            }
        }
        d.fixed_view_mut::<3, 1>(0, m).copy_from(&lin);
        d.fixed_view_mut::<3, 1>(3, m).copy_from(&ang);
    }
    d
}

/// Derivatives of the singularity factors and of `det J`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingularityDerivatives {
    /// `d sin(q3) / dq`, `d sin(q5) / dq`, `d shoulder / dq`.
    pub elbow: RowVector6<f64>,
    pub wrist: RowVector6<f64>,
    pub shoulder: RowVector6<f64>,
    /// `d det(J) / dq` from the closed form `det J = a2 a3 sin(q3) sin(q5) shoulder`.
    pub det: RowVector6<f64>,
}

/// The derivatives of [`super::jacobian::Singularity`] and of `det J` (independent of the tool).
/// The shoulder distance `(o5 - o1) . n / |n|`, `n = z0 x z1`, is invariant under joint 1 (a
/// rotation of the whole arm about the base axis) and otherwise moves with `o5` only:
/// `d/dq_k = (z_k x (o5 - o_k)) . n / |n|` for k = 1..4, 0 for joint 6.
pub fn singularity_derivatives(dh: &DhTable, chain: &ChainFrames) -> SingularityDerivatives {
    let (s, c) = (&chain.trig.s, &chain.trig.c);
    let mut elbow = RowVector6::zeros();
    elbow[2] = c[2];
    let mut wrist = RowVector6::zeros();
    wrist[4] = c[4];
    let n = chain.axis(0).cross(&chain.axis(1));
    let nn = n.norm();
    let o5 = chain.frames[5].pos;
    let shoulder_value = (o5 - chain.frames[1].pos).dot(&n) / nn;
    let mut shoulder = RowVector6::zeros();
    for k in 1..5 {
        shoulder[k] = chain.axis(k).cross(&(o5 - chain.axis_point(k))).dot(&n) / nn;
    }
    let a = dh.a(1) * dh.a(2);
    let det = (elbow * (s[4] * shoulder_value)
        + wrist * (s[2] * shoulder_value)
        + shoulder * (s[2] * s[4]))
        * a;
    SingularityDerivatives {
        elbow,
        wrist,
        shoulder,
        det,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::fk::Frame;
    use crate::robot::jacobian::{jacobian, jdot_qd_at, Singularity, TcpKinematics};
    use crate::robot::params::DhTable;

    fn q_at(seed: u64) -> Vector6<f64> {
        let mut x = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        Vector6::from_fn(|_, _| {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 6.0
        })
    }

    #[test]
    fn hessian_and_determinant_match_central_differences() {
        let dh = DhTable::ur10e();
        let tool = Frame::from_pose(
            Vector3::new(0.01, -0.02, 0.15),
            Vector3::new(0.1, 0.2, -0.3),
        );
        for seed in 0..20 {
            let q = q_at(seed);
            let k = TcpKinematics::new(&dh, &q, &tool);
            let h = jacobian_hessian(&k.chain, &k.tcp.pos);
            let sd = singularity_derivatives(&dh, &k.chain);
            let eps = 1e-6;
            for j in 0..6 {
                let mut qp = q;
                qp[j] += eps;
                let mut qm = q;
                qm[j] -= eps;
                let fd = (jacobian(&dh, &qp, &tool) - jacobian(&dh, &qm, &tool)) / (2.0 * eps);
                assert!((fd - h[j]).amax() < 1e-8, "dJ/dq{j} at seed {seed}");
                let (sp, sm) = (
                    Singularity::new(&ChainFrames::new(&dh, &qp)),
                    Singularity::new(&ChainFrames::new(&dh, &qm)),
                );
                let fd = (sp.shoulder - sm.shoulder) / (2.0 * eps);
                assert!((fd - sd.shoulder[j]).abs() < 1e-8, "d shoulder/dq{j}");
                let fd = (jacobian(&dh, &qp, &tool).determinant()
                    - jacobian(&dh, &qm, &tool).determinant())
                    / (2.0 * eps);
                assert!(
                    (fd - sd.det[j]).abs() < 1e-8,
                    "d det/dq{j}: {fd} vs {}",
                    sd.det[j]
                );
            }
        }
    }

    #[test]
    fn bias_acceleration_derivatives_match_central_differences() {
        let dh = DhTable::ur10e();
        let tool = Frame::from_pose(Vector3::new(0.02, 0.01, 0.1), Vector3::new(-0.2, 0.1, 0.4));
        for seed in 0..20 {
            let q = q_at(seed);
            let qd = q_at(seed + 100) * 0.5;
            let k = TcpKinematics::new(&dh, &q, &tool);
            let h = jacobian_hessian(&k.chain, &k.tcp.pos);
            let mut jdot = Matrix6::zeros();
            for (j, hj) in h.iter().enumerate() {
                jdot += hj * qd[j];
            }
            assert!(
                (jdot * qd - k.jdot_qd(&qd)).amax() < 1e-12,
                "Jdot qd from the Hessian"
            );
            let (cq, cqd) = (bias_wrt_q(&k.chain, &k.tcp.pos, &qd), bias_wrt_qd(&h, &qd));
            let c = |q: &Vector6<f64>, qd: &Vector6<f64>| {
                let k = TcpKinematics::new(&dh, q, &tool);
                jdot_qd_at(&k.chain, &k.tcp.pos, qd)
            };
            let eps = 1e-6;
            for j in 0..6 {
                let (mut p, mut m) = (q, q);
                p[j] += eps;
                m[j] -= eps;
                let fd = (c(&p, &qd) - c(&m, &qd)) / (2.0 * eps);
                assert!(
                    (fd - cq.column(j)).amax() < 1e-7,
                    "d(Jdot qd)/dq{j} at {seed}"
                );
                let (mut p, mut m) = (qd, qd);
                p[j] += eps;
                m[j] -= eps;
                let fd = (c(&q, &p) - c(&q, &m)) / (2.0 * eps);
                assert!(
                    (fd - cqd.column(j)).amax() < 1e-7,
                    "d(Jdot qd)/dqd{j} at {seed}"
                );
            }
        }
    }
}
