//! Derivatives of the orientation parameterizations of [`super::rotation`] with respect to the
//! joint angles, from the angular part of the geometric Jacobian: column k of `W` is the
//! angular velocity (base frame) per unit `qd_k`, so `dR/dq_k = [w_k]x R`.
//!
//! Each derivative is that of the branch the conversion takes at the point (the tie rules of
//! [`super::rotation`]: the canonical quaternion's sign, the rotation vector's half-turn rule,
//! roll = 0 at gimbal lock): where a rule switches branch the output jumps and the derivative
//! is the one-sided derivative of the branch in use.

use super::rotation::{quat_to_rotvec, Quat};
use nalgebra::{Matrix3, Matrix3x6, Matrix4x6, SMatrix, Vector3, Vector4};

/// `dR/dq`: row `3 r + c` is `d R[r, c]` (the row-major order of the `R[3,3]` names).
pub fn rotation_matrix(r: &Matrix3<f64>, w: &Matrix3x6<f64>) -> SMatrix<f64, 9, 6> {
    let mut d = SMatrix::<f64, 9, 6>::zeros();
    for k in 0..6 {
        let wk: Vector3<f64> = w.column(k).into_owned();
        let dr = wk.cross_matrix() * r;
        for i in 0..3 {
            for j in 0..3 {
                d[(3 * i + j, k)] = dr[(i, j)];
            }
        }
    }
    d
}

/// `d quat / dq` of the unit quaternion `q = [w, x, y, z]` of the rotation:
/// `dq = 1/2 (0, omega) * q = 1/2 (-omega . v, w omega + omega x v)`.
pub fn quaternion(q: &Quat, w: &Matrix3x6<f64>) -> Matrix4x6<f64> {
    let v = Vector3::new(q[1], q[2], q[3]);
    let mut d = Matrix4x6::zeros();
    for k in 0..6 {
        let om: Vector3<f64> = w.column(k).into_owned();
        let dv = (om * q[0] + om.cross(&v)) * 0.5;
        d.set_column(k, &Vector4::new(-0.5 * om.dot(&v), dv.x, dv.y, dv.z));
    }
    d
}

/// `d (roll, pitch, yaw) / dq` for `R = Rz(yaw) Ry(pitch) Rx(roll)` at the angles the
/// conversion gave. Away from gimbal lock, `omega = E (roll', pitch', yaw')` with the columns
/// of `E` the roll, pitch and yaw axes in the base frame, inverted in closed form. At gimbal
/// lock (`|r31| >= 1 - 1e-12`, where the conversion sets roll = 0 and pitch = -+pi/2): the
/// derivative of that branch, roll and pitch constant and `yaw = atan2(-r12, r22)`.
pub fn roll_pitch_yaw(r: &Matrix3<f64>, w: &Matrix3x6<f64>) -> Matrix3x6<f64> {
    let mut d = Matrix3x6::zeros();
    if r[(2, 0)].abs() >= 1.0 - 1e-12 {
        let dr = rotation_matrix(r, w);
        let (r12, r22) = (r[(0, 1)], r[(1, 1)]);
        let n = r12 * r12 + r22 * r22;
        for k in 0..6 {
            d[(2, k)] = (-r22 * dr[(1, k)] + r12 * dr[(4, k)]) / n;
        }
        return d;
    }
    // The sines and cosines from R itself (no transcendental function): r31 = -sin(pitch),
    // (r11, r21) = cos(pitch) (cos(yaw), sin(yaw)) with cos(pitch) > 0 on this branch.
    let sp = -r[(2, 0)];
    let cp = (r[(0, 0)] * r[(0, 0)] + r[(1, 0)] * r[(1, 0)]).sqrt();
    let (cy, sy) = (r[(0, 0)] / cp, r[(1, 0)] / cp);
    for k in 0..6 {
        let (ox, oy, oz) = (w[(0, k)], w[(1, k)], w[(2, k)]);
        let roll = (cy * ox + sy * oy) / cp;
        d[(0, k)] = roll;
        d[(1, k)] = -sy * ox + cy * oy;
        d[(2, k)] = oz + sp * roll;
    }
    d
}

/// `d rotvec / dq` from the canonical quaternion `q` the rotation vector is computed from and
/// its derivative `dq` ([`quaternion`]): `rv = v f(s, w)`, `s = |v|`, `f = 2 atan2(s, w) / s`,
/// with series near the identity (`s < 1e-3`), and the sign of the half-turn rule of
/// [`quat_to_rotvec`].
pub fn rotation_vector(q: &Quat, dq: &Matrix4x6<f64>) -> Matrix3x6<f64> {
    let w = q[0];
    let v = Vector3::new(q[1], q[2], q[3]);
    let s2 = v.norm_squared();
    let s = s2.sqrt();
    let n2 = s2 + w * w;
    // f = 2 atan2(s, w) / s; g = (df/ds) / s; fw = df/dw.
    let (f, g) = if s < 1e-3 {
        let t2 = s2 / (w * w);
        (
            2.0 / w * (1.0 - t2 / 3.0 + t2 * t2 / 5.0),
            -4.0 / (3.0 * w * w * w) + 8.0 * s2 / (5.0 * w * w * w * w * w),
        )
    } else {
        let half = super::math::atan2(s, w);
        (2.0 * half / s, 2.0 * (s * w / n2 - half) / (s2 * s))
    };
    let fw = -2.0 / n2;
    let mut d = Matrix3x6::zeros();
    for k in 0..6 {
        let dw = dq[(0, k)];
        let dv = Vector3::new(dq[(1, k)], dq[(2, k)], dq[(3, k)]);
        let col = dv * f + v * (g * v.dot(&dv) + fw * dw);
        d.set_column(k, &col);
    }
    // The half-turn rule may report -v f: then the derivative is negated too.
    if quat_to_rotvec(q).dot(&v) < 0.0 {
        d = -d;
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::fk::Frame;
    use crate::robot::jacobian::TcpKinematics;
    use crate::robot::params::DhTable;
    use crate::robot::rotation::{matrix_to_rpy, quat_to_rotvec};
    use nalgebra::Vector6;

    /// Every parameterization against central differences of the conversion itself, at
    /// poses spread over the joint space (including near the identity and near half turns).
    #[test]
    fn orientation_derivatives_match_central_differences() {
        let dh = DhTable::ur10e();
        let tool = Frame::identity();
        let mut x = 12345u64;
        let mut next = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 6.0
        };
        let rpy_of = |q: &Vector6<f64>| {
            let k = TcpKinematics::new(&dh, q, &tool);
            let (r, p, y) = matrix_to_rpy(&k.tcp.rot);
            Vector3::new(r, p, y)
        };
        let quat_of = |q: &Vector6<f64>| TcpKinematics::new(&dh, q, &tool).tcp.quat();
        for _ in 0..50 {
            let q = Vector6::from_fn(|_, _| next());
            let k = TcpKinematics::new(&dh, &q, &tool);
            let w: Matrix3x6<f64> = k.jacobian.fixed_view::<3, 6>(3, 0).into_owned();
            let quat = k.tcp.quat();
            let dq = quaternion(&quat, &w);
            let drpy = roll_pitch_yaw(&k.tcp.rot, &w);
            let drv = rotation_vector(&quat, &dq);
            let dr = rotation_matrix(&k.tcp.rot, &w);
            let eps = 1e-6;
            for j in 0..6 {
                let (mut qp, mut qm) = (q, q);
                qp[j] += eps;
                qm[j] -= eps;
                let fd = (quat_of(&qp) - quat_of(&qm)) / (2.0 * eps);
                assert!((fd - dq.column(j)).amax() < 1e-8, "quat {j}");
                let fd = (rpy_of(&qp) - rpy_of(&qm)) / (2.0 * eps);
                assert!(
                    (fd - drpy.column(j)).amax() < 1e-7,
                    "rpy {j}: {fd} {}",
                    drpy.column(j)
                );
                let fd =
                    (quat_to_rotvec(&quat_of(&qp)) - quat_to_rotvec(&quat_of(&qm))) / (2.0 * eps);
                assert!((fd - drv.column(j)).amax() < 1e-7, "rotvec {j}");
                let rp = TcpKinematics::new(&dh, &qp, &tool).tcp.rot;
                let rm = TcpKinematics::new(&dh, &qm, &tool).tcp.rot;
                let fd = (rp - rm) / (2.0 * eps);
                for a in 0..3 {
                    for b in 0..3 {
                        assert!((fd[(a, b)] - dr[(3 * a + b, j)]).abs() < 1e-8, "R {j}");
                    }
                }
            }
        }
    }

    /// The rotation vector's derivative near the identity (the series branch) and just above
    /// its threshold agree with central differences of the conversion.
    #[test]
    fn rotation_vector_near_the_identity() {
        for &angle in &[1e-7, 1e-4, 9e-4, 2.1e-3, 0.5] {
            let axis = Vector3::new(0.3, -0.5, 0.8).normalize();
            let (s, c) = crate::robot::math::sin_cos(angle / 2.0);
            let q = Quat::new(c, axis.x * s, axis.y * s, axis.z * s);
            let w = Matrix3x6::from_fn(|i, j| ((i * 7 + j * 3) % 5) as f64 - 2.0);
            let dq = quaternion(&q, &w);
            let d = rotation_vector(&q, &dq);
            let eps = 1e-7;
            for j in 0..6 {
                let qp = (q + dq.column(j) * eps).normalize();
                let qm = (q - dq.column(j) * eps).normalize();
                let fd = (quat_to_rotvec(&qp) - quat_to_rotvec(&qm)) / (2.0 * eps);
                assert!(
                    (fd - d.column(j)).amax() < 1e-6,
                    "angle {angle}, column {j}"
                );
            }
        }
    }
}
