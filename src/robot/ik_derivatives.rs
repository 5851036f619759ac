//! Derivatives of the inverse kinematics and its joint rates with respect to the target:
//! `dq/d(pose) = J(q)^-1 G` where the solution is regular, with `G` the target's twist per
//! unit change of the pose parameters (position, and the quaternion as given, normalised
//! inside); the rates `qd = J^-1 v`, `qdd = J^-1 (a - Jdot qd)` differentiated through `J(q)`
//! and the bias acceleration (third-order kinematics of [`super::jacobian_derivatives`]).
//!
//! A solution is regular where `|det J| >= DAMPED_DET` (the rule of [`super::ik::joint_rates`]);
//! at a singularity the derivatives do not exist and [`rates`] returns `None`. The 2 pi shifts
//! and the wrapping to (-pi, pi] are constant between branch switches, so they do not enter the
//! derivatives; at a switch the output jumps and the derivative is the one of the branch in use.

use super::fk::Frame;
use super::ik::DAMPED_DET;
use super::jacobian::TcpKinematics;
use super::jacobian_derivatives::{bias_wrt_q, bias_wrt_qd, jacobian_hessian, twist_wrt_q};
use super::rotation::Quat;
use nalgebra::{Matrix3x4, Matrix6, RowVector4, SMatrix, Vector3, Vector6};

/// The columns of the target's pose parameters `(x, y, z, quat.w, quat.x, quat.y, quat.z)`.
pub type PoseMatrix = SMatrix<f64, 6, 7>;

/// `d omega / d quat` of the raw (unnormalised) quaternion input: with `(w, v)` the normalised
/// quaternion and `n` the input's norm, `omega = 2 (w dv - dw v + v x dv) / n` (the radial
/// part of `d quat` gives no rotation).
pub fn omega_wrt_quat(quat: &Quat) -> Matrix3x4<f64> {
    let n = quat.norm();
    let q = quat / n;
    let (w, v) = (q[0], Vector3::new(q[1], q[2], q[3]));
    let mut m = Matrix3x4::zeros();
    m.set_column(0, &(-v * (2.0 / n)));
    let b = (nalgebra::Matrix3::identity() * w + v.cross_matrix()) * (2.0 / n);
    m.fixed_view_mut::<3, 3>(0, 1).copy_from(&b);
    m
}

/// `G`: the target twist `[dp; omega]` per unit change of each pose parameter.
pub fn pose_twist(quat: &Quat) -> PoseMatrix {
    let mut g = PoseMatrix::zeros();
    for i in 0..3 {
        g[(i, i)] = 1.0;
    }
    g.fixed_view_mut::<3, 4>(3, 3)
        .copy_from(&omega_wrt_quat(quat));
    g
}

/// `dq / d(pose) = J(q)^-1 G` at a regular solution (`None` at a singular one).
pub fn solution(k: &TcpKinematics, g: &PoseMatrix) -> Option<PoseMatrix> {
    let lu = k.jacobian.lu();
    // (NaN counts as singular.)
    let regular = lu.determinant().abs() >= DAMPED_DET;
    if !regular {
        return None;
    }
    lu.solve(g)
}

/// The derivatives of the chosen solution and its rates.
#[derive(Clone, Copy, Debug)]
pub struct RateDerivatives {
    pub q_pose: PoseMatrix,
    pub qd_pose: PoseMatrix,
    pub qd_v: Matrix6<f64>,
    pub qdd_pose: PoseMatrix,
    pub qdd_v: Matrix6<f64>,
    pub qdd_a: Matrix6<f64>,
}

/// The derivatives of `q`, `qd = J^-1 v` and `qdd = J^-1 (a - Jdot qd)` with respect to the
/// pose parameters, `v` and `a`, at the regular solution of `k` with the rates `qd`, `qdd`:
/// `d qd = J^-1 (dv - dJ qd)`, `d qdd = J^-1 (da - d(Jdot qd) - dJ qdd)`. `None` where
/// `|det J| < DAMPED_DET` (where the outputs switch to damped least squares).
pub fn rates(
    k: &TcpKinematics,
    g: &PoseMatrix,
    qd: &Vector6<f64>,
    qdd: &Vector6<f64>,
) -> Option<RateDerivatives> {
    let lu = k.jacobian.lu();
    // (NaN counts as singular.)
    let regular = lu.determinant().abs() >= DAMPED_DET;
    if !regular {
        return None;
    }
    let jinv = lu.try_inverse()?;
    let q_pose = jinv * g;
    let h = jacobian_hessian(&k.chain, &k.tcp.pos);
    let dj_qd = twist_wrt_q(&h, qd);
    let dj_qdd = twist_wrt_q(&h, qdd);
    let c_q = bias_wrt_q(&k.chain, &k.tcp.pos, qd);
    let c_qd = bias_wrt_qd(&h, qd);
    let qd_pose = -(jinv * dj_qd * q_pose);
    let qd_v = jinv;
    let qdd_pose = -(jinv * ((c_q + dj_qdd) * q_pose + c_qd * qd_pose));
    let qdd_v = -(jinv * c_qd * jinv);
    Some(RateDerivatives {
        q_pose,
        qd_pose,
        qd_v,
        qdd_pose,
        qdd_v,
        qdd_a: jinv,
    })
}

/// The derivatives of the residuals `(|p - p_t|, angle(R^T R_t))` of a fixed `pose` against
/// the target with respect to the target's pose parameters (the residual of an unreachable
/// target, where `pose` is the kept solution's). Zero where a residual is zero (its
/// minimum: not differentiable, the one-sided derivative along any direction is >= 0) and,
/// for the angle, at a half turn (its maximum).
pub fn residuals(
    pose: &Frame,
    target: &Frame,
    quat: &Quat,
) -> (SMatrix<f64, 1, 7>, RowVector4<f64>) {
    let mut dpos = SMatrix::<f64, 1, 7>::zeros();
    let e = target.pos - pose.pos;
    let n = e.norm();
    if n > 0.0 {
        for i in 0..3 {
            dpos[i] = e[i] / n;
        }
    }
    // R_e = R^T R_t; a change omega of the target turns R_e by R^T omega on the left, and
    // its angle by u . (R^T omega), u the unit axis of R_e.
    let re = pose.rot.transpose() * target.rot;
    let v = Vector3::new(
        re[(2, 1)] - re[(1, 2)],
        re[(0, 2)] - re[(2, 0)],
        re[(1, 0)] - re[(0, 1)],
    );
    let vn = v.norm();
    let mut dang = RowVector4::zeros();
    if vn > 0.0 {
        let u = v / vn;
        dang = (pose.rot * u).transpose() * omega_wrt_quat(quat);
    }
    (dpos, dang)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::ik::{joint_rates, solve};
    use crate::robot::params::{DhTable, Q_HOME};

    /// `dq/d(pose)` and the rates' derivatives against central differences of the solver
    /// itself (each branch followed by continuity), at poses near the home pose.
    #[test]
    fn solution_and_rates_match_central_differences() {
        let dh = DhTable::ur10e();
        let tool = Frame::identity();
        let q0 = Vector6::from_column_slice(&Q_HOME) + Vector6::new(0.3, 0.2, -0.4, 0.1, 0.5, -0.2);
        let k = TcpKinematics::new(&dh, &q0, &tool);
        let quat = k.tcp.quat() * 1.3; // not normalised: the input is normalised inside
        let pose = |x: &[f64; 7]| {
            let qq = Quat::new(x[3], x[4], x[5], x[6]);
            Frame::from_quat(Vector3::new(x[0], x[1], x[2]), &(qq / qq.norm()))
        };
        let x0 = [
            k.tcp.pos.x,
            k.tcp.pos.y,
            k.tcp.pos.z,
            quat[0],
            quat[1],
            quat[2],
            quat[3],
        ];
        let v = Vector6::new(0.1, -0.2, 0.05, 0.3, -0.1, 0.2);
        let a = Vector6::new(-0.3, 0.1, 0.2, 0.0, 0.4, -0.2);
        let outputs = |x: &[f64; 7], v: &Vector6<f64>, a: &Vector6<f64>| {
            let sols = solve(&dh, &pose(x), &tool, &q0);
            let (_, q) = crate::robot::ik::nearest(&sols, &q0).unwrap();
            let kk = TcpKinematics::new(&dh, &q, &tool);
            let r = joint_rates(&kk, v, a);
            (q, r.qd, r.qdd)
        };
        let (q, qd, qdd) = outputs(&x0, &v, &a);
        assert!((q - q0).amax() < 1e-9);
        let kk = TcpKinematics::new(&dh, &q, &tool);
        let d = rates(&kk, &pose_twist(&quat), &qd, &qdd).unwrap();
        let eps = 1e-6;
        for c in 0..7 {
            let (mut p, mut m) = (x0, x0);
            p[c] += eps;
            m[c] -= eps;
            let (op, om) = (outputs(&p, &v, &a), outputs(&m, &v, &a));
            let fd = (op.0 - om.0) / (2.0 * eps);
            assert!((fd - d.q_pose.column(c)).amax() < 1e-6, "dq/dpose {c}");
            let fd = (op.1 - om.1) / (2.0 * eps);
            assert!((fd - d.qd_pose.column(c)).amax() < 1e-6, "dqd/dpose {c}");
            let fd = (op.2 - om.2) / (2.0 * eps);
            assert!(
                (fd - d.qdd_pose.column(c)).amax() < 1e-5,
                "dqdd/dpose {c}: {fd} {}",
                d.qdd_pose.column(c)
            );
        }
        for c in 0..6 {
            let (mut p, mut m) = (v, v);
            p[c] += eps;
            m[c] -= eps;
            let (op, om) = (outputs(&x0, &p, &a), outputs(&x0, &m, &a));
            assert!(((op.1 - om.1) / (2.0 * eps) - d.qd_v.column(c)).amax() < 1e-6);
            assert!(((op.2 - om.2) / (2.0 * eps) - d.qdd_v.column(c)).amax() < 1e-6);
        }
    }
}
