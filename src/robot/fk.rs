//! Forward kinematics: every link frame, the flange and the tool centre point.

use super::math;
use super::params::DhTable;
use super::rotation::{matrix_to_quat, matrix_to_rotvec, rotvec_to_matrix, Quat};
use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3, Vector6};

/// A rigid transform as rotation matrix and position (cheaper to compose than `Isometry3`,
/// whose rotation is a quaternion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub rot: Matrix3<f64>,
    pub pos: Vector3<f64>,
}

impl Default for Frame {
    fn default() -> Self {
        Self::identity()
    }
}

impl Frame {
    pub fn identity() -> Self {
        Frame {
            rot: Matrix3::identity(),
            pos: Vector3::zeros(),
        }
    }

    /// `self * other`.
    #[inline]
    pub fn compose(&self, other: &Frame) -> Frame {
        Frame {
            rot: self.rot * other.rot,
            pos: self.pos + self.rot * other.pos,
        }
    }

    pub fn inverse(&self) -> Frame {
        let rt = self.rot.transpose();
        Frame {
            rot: rt,
            pos: -(rt * self.pos),
        }
    }

    #[inline]
    pub fn transform_point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.pos + self.rot * p
    }

    /// A UR-style pose: position and rotation vector.
    pub fn from_pose(pos: Vector3<f64>, rotvec: Vector3<f64>) -> Frame {
        Frame {
            rot: rotvec_to_matrix(&rotvec),
            pos,
        }
    }

    /// Position and canonical quaternion `[w, x, y, z]`.
    pub fn from_quat(pos: Vector3<f64>, q: &Quat) -> Frame {
        Frame {
            rot: super::rotation::quat_to_matrix(&(q / q.norm())),
            pos,
        }
    }

    pub fn quat(&self) -> Quat {
        matrix_to_quat(&self.rot)
    }

    pub fn rotvec(&self) -> Vector3<f64> {
        matrix_to_rotvec(&self.rot)
    }

    pub fn to_isometry(&self) -> Isometry3<f64> {
        let q = self.quat();
        Isometry3::from_parts(
            Translation3::from(self.pos),
            UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3])),
        )
    }

    pub fn from_isometry(iso: &Isometry3<f64>) -> Frame {
        Frame {
            rot: *iso.rotation.to_rotation_matrix().matrix(),
            pos: iso.translation.vector,
        }
    }
}

/// Sines and cosines of the six joint angles, computed once per call.
#[derive(Clone, Copy, Debug)]
pub struct JointTrig {
    pub s: [f64; 6],
    pub c: [f64; 6],
}

impl JointTrig {
    #[inline]
    pub fn new(dh: &DhTable, q: &Vector6<f64>) -> Self {
        // Speed: the six angles in one branch-free call (`math::sin_cos_n`, the bits of six
        // `math::sin_cos`), which saves the mispredicted branches of six scalar calls on
        // random angles.
        let angles: [f64; 6] = std::array::from_fn(|i| q[i] + dh.rows[i].offset);
        let (s, c) = math::sin_cos_n(&angles);
        JointTrig { s, c }
    }
}

/// The transform from DH frame i-1 to frame i: `Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
#[inline]
pub fn dh_transform(dh: &DhTable, i: usize, s: f64, c: f64) -> Frame {
    let (sa, ca) = (dh.sin_alpha[i], dh.cos_alpha[i]);
    let row = &dh.rows[i];
    Frame {
        rot: Matrix3::new(c, -s * ca, s * sa, s, c * ca, -c * sa, 0.0, sa, ca),
        pos: Vector3::new(row.a * c, row.a * s, row.d),
    }
}

/// `prev * A_i` without a general matrix product: with `X, Y, Z` the axes of `prev`,
/// `Rz(theta) Rx(alpha)` turns them into `x = c X + s Y`, `y = ca (c Y - s X) + sa Z`,
/// `z = ca Z - sa (c Y - s X)`, and the origin moves by `a x + d Z`.
#[inline]
pub fn next_frame(dh: &DhTable, i: usize, prev: &Frame, s: f64, c: f64) -> Frame {
    let (sa, ca) = (dh.sin_alpha[i], dh.cos_alpha[i]);
    let row = &dh.rows[i];
    let (px, py, pz) = (prev.rot.column(0), prev.rot.column(1), prev.rot.column(2));
    let x = px * c + py * s;
    let y_turned = py * c - px * s;
    let y = y_turned * ca + pz * sa;
    let z = pz * ca - y_turned * sa;
    let pos = prev.pos + x * row.a + pz * row.d;
    Frame {
        rot: Matrix3::from_columns(&[x, y, z]),
        pos,
    }
}

/// All frames of the chain in the base frame: `frames[0]` = base (identity), `frames[i]` = DH
/// frame i, `frames[6]` = flange.
#[derive(Clone, Copy, Debug)]
pub struct ChainFrames {
    pub frames: [Frame; 7],
    pub trig: JointTrig,
}

impl ChainFrames {
    #[inline]
    pub fn new(dh: &DhTable, q: &Vector6<f64>) -> Self {
        let trig = JointTrig::new(dh, q);
        Self::from_trig(dh, trig)
    }

    /// [`ChainFrames::new`] in place, for a caller that keeps the frames as a workspace (as
    /// Pinocchio's `Data`).
    ///
    /// Speed: returning the 768 bytes of frames and sines by value makes the caller copy them
    /// (about 160 instructions of memcpy per call where the result is stored).
    #[inline]
    pub fn set(&mut self, dh: &DhTable, q: &Vector6<f64>) {
        self.trig = JointTrig::new(dh, q);
        for i in 0..6 {
            self.frames[i + 1] = next_frame(dh, i, &self.frames[i], self.trig.s[i], self.trig.c[i]);
        }
    }

    #[inline]
    pub fn from_trig(dh: &DhTable, trig: JointTrig) -> Self {
        // Speed: built in place in the returned value, which saves a copy of the seven frames
        // (about 100 instructions of memcpy per call).
        let mut chain = ChainFrames {
            frames: [Frame::identity(); 7],
            trig,
        };
        for i in 0..6 {
            chain.frames[i + 1] = next_frame(dh, i, &chain.frames[i], trig.s[i], trig.c[i]);
        }
        chain
    }

    pub fn flange(&self) -> &Frame {
        &self.frames[6]
    }

    /// Axis of joint j (0-based) in the base frame: z of frame j.
    #[inline]
    pub fn axis(&self, j: usize) -> Vector3<f64> {
        self.frames[j].rot.column(2).into_owned()
    }

    /// A point on the axis of joint j (0-based): the origin of frame j.
    #[inline]
    pub fn axis_point(&self, j: usize) -> Vector3<f64> {
        self.frames[j].pos
    }
}

/// Flange pose in the base frame.
pub fn flange(dh: &DhTable, q: &Vector6<f64>) -> Frame {
    *ChainFrames::new(dh, q).flange()
}

/// TCP pose: flange composed with the tool offset (in the flange frame).
pub fn tcp(dh: &DhTable, q: &Vector6<f64>, tool: &Frame) -> Frame {
    flange(dh, q).compose(tool)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::params::Q_HOME;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn zero_pose_is_stretched_horizontally() {
        let dh = DhTable::ur10e();
        let f = flange(&dh, &Vector6::zeros());
        // x: the two arm links along -x; y: -(d4 + d6) (wrist offsets); z: d1 - d5.
        let expect = Vector3::new(-0.6127 - 0.57155, -0.17415 - 0.11655, 0.1807 - 0.11985);
        assert!((f.pos - expect).norm() < 1e-15, "{}", f.pos);
    }

    #[test]
    fn home_pose_matches_interface_defaults() {
        let dh = DhTable::ur10e();
        let f = flange(&dh, &Vector6::from(Q_HOME));
        assert!(
            (f.pos - Vector3::new(-0.6914, -0.17415, 0.67685)).norm() < 1e-12,
            "{}",
            f.pos
        );
        let q = f.quat();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!((q - Quat::new(0.0, h, h, 0.0)).norm() < 1e-12, "{q}");
    }

    #[test]
    fn structured_step_equals_the_dh_product() {
        let dh = DhTable::ur10e();
        let prev = Frame::from_pose(Vector3::new(0.1, -0.2, 0.3), Vector3::new(0.4, -0.5, 0.6));
        for i in 0..6 {
            let (s, c) = math::sin_cos(0.3 + i as f64);
            let a = next_frame(&dh, i, &prev, s, c);
            let b = prev.compose(&dh_transform(&dh, i, s, c));
            assert!((a.rot - b.rot).abs().max() < 1e-15 && (a.pos - b.pos).abs().max() < 1e-15);
        }
    }

    #[test]
    fn frame_algebra() {
        let a = Frame::from_pose(Vector3::new(0.1, 0.2, 0.3), Vector3::new(0.3, -0.2, 1.0));
        let b = Frame::from_pose(
            Vector3::new(-0.4, 0.0, 0.7),
            Vector3::new(FRAC_PI_2, 0.0, 0.1),
        );
        let ab = a.compose(&b);
        let back = a.inverse().compose(&ab);
        assert!((back.rot - b.rot).norm() < 1e-14 && (back.pos - b.pos).norm() < 1e-14);
        let iso = ab.to_isometry();
        let p = Vector3::new(0.3, 0.1, -0.2);
        assert!((iso.transform_point(&p.into()).coords - ab.transform_point(&p)).norm() < 1e-14);
        let f2 = Frame::from_isometry(&iso);
        assert!((f2.rot - ab.rot).norm() < 1e-14);
    }
}
