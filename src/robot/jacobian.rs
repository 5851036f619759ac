//! Differential kinematics of the TCP: geometric Jacobian, the bias acceleration `Jdot qd`, the
//! determinant and the singularity report.
//!
//! Twists are `[v; w]`: linear velocity of the TCP point first, then angular velocity, both in the
//! base frame.

use super::fk::{ChainFrames, Frame};
use super::params::DhTable;
use super::spatial::Motion;
use nalgebra::{Matrix6, Vector3, Vector6};

/// Geometric Jacobian of the point `p` (base frame) carried by the last link.
#[inline]
pub fn jacobian_at(chain: &ChainFrames, p: &Vector3<f64>) -> Matrix6<f64> {
    let mut j = Matrix6::zeros();
    for k in 0..6 {
        let z = chain.axis(k);
        let lin = z.cross(&(p - chain.axis_point(k)));
        j.fixed_view_mut::<3, 1>(0, k).copy_from(&lin);
        j.fixed_view_mut::<3, 1>(3, k).copy_from(&z);
    }
    j
}

/// Geometric Jacobian of the TCP for joint angles `q` and tool offset `tool`.
pub fn jacobian(dh: &DhTable, q: &Vector6<f64>, tool: &Frame) -> Matrix6<f64> {
    let chain = ChainFrames::new(dh, q);
    let tcp = chain.flange().compose(tool);
    jacobian_at(&chain, &tcp.pos)
}

/// `Jdot(q, qd) qd` at the point `p` of the last link: the TCP acceleration `[a; alpha]` when
/// `qdd = 0`, computed exactly from the joint twists (no finite differences).
pub fn jdot_qd_at(chain: &ChainFrames, p: &Vector3<f64>, qd: &Vector6<f64>) -> Vector6<f64> {
    // Spatial velocity V and bias acceleration A = sum_j (V_{j-1} x s_j) qd_j.
    let mut v = Motion::zero();
    let mut a = Motion::zero();
    for k in 0..6 {
        let s = Motion::revolute(&chain.axis(k), &chain.axis_point(k));
        a = a.add(&v.cross(&s).scale(qd[k]));
        v = v.add(&s.scale(qd[k]));
    }
    // Classical acceleration of the point p: a_O + alpha x p + w x v_p.
    let vp = v.point_velocity(p);
    let ap = a.point_velocity(p) + v.ang.cross(&vp);
    Vector6::new(ap.x, ap.y, ap.z, a.ang.x, a.ang.y, a.ang.z)
}

/// Everything the FK model and the IK rates need at once.
#[derive(Clone, Copy, Debug)]
pub struct TcpKinematics {
    pub chain: ChainFrames,
    pub tcp: Frame,
    pub jacobian: Matrix6<f64>,
}

impl TcpKinematics {
    pub fn new(dh: &DhTable, q: &Vector6<f64>, tool: &Frame) -> Self {
        // Speed: built in place (the result is the one value returned), not from a chain, a
        // pose and a matrix moved into it: with `ChainFrames::from_trig` likewise, 1833 -> 1760
        // instructions per call (callgrind), the copies of the frames saved.
        let mut k = TcpKinematics {
            chain: ChainFrames::new(dh, q),
            tcp: Frame::identity(),
            jacobian: Matrix6::zeros(),
        };
        k.tcp = k.chain.flange().compose(tool);
        k.jacobian = jacobian_at(&k.chain, &k.tcp.pos);
        k
    }

    /// [`TcpKinematics::new`] in place, for a caller that keeps it as a workspace (as
    /// Pinocchio's `Data`): no copy of its 1.1 KB (see [`ChainFrames::set`]).
    #[inline]
    pub fn set(&mut self, dh: &DhTable, q: &Vector6<f64>, tool: &Frame) {
        self.chain.set(dh, q);
        self.tcp = self.chain.flange().compose(tool);
        self.jacobian = jacobian_at(&self.chain, &self.tcp.pos);
    }

    pub fn jdot_qd(&self, qd: &Vector6<f64>) -> Vector6<f64> {
        jdot_qd_at(&self.chain, &self.tcp.pos, qd)
    }
}

/// Distances to the three singularity families of the UR arm (seed 002, "Singularity Conditions").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Singularity {
    /// `sin q3`: zero with the elbow stretched or folded (workspace boundary).
    pub elbow: f64,
    /// `sin q5`: zero when the axes of joints 4 and 6 are parallel (interior wrist singularity).
    pub wrist: f64,
    /// Signed distance (m) of the wrist centre (origin of frame 5, where the axes of joints 5 and
    /// 6 cross) from the plane of the first two joint axes: zero at the shoulder singularity.
    pub shoulder: f64,
}

impl Singularity {
    pub fn new(chain: &ChainFrames) -> Self {
        let z0 = chain.axis(0);
        let z1 = chain.axis(1);
        let n = z0.cross(&z1);
        let shoulder = (chain.frames[5].pos - chain.frames[1].pos).dot(&n) / n.norm();
        Singularity {
            elbow: chain.trig.s[2],
            wrist: chain.trig.s[4],
            shoulder,
        }
    }

    /// `det J = a2 a3 sin(q3) sin(q5) * shoulder` (the closed form of seed 002 in UR's convention),
    /// independent of the tool offset.
    pub fn det_closed_form(&self, dh: &DhTable) -> f64 {
        dh.a(1) * dh.a(2) * self.elbow * self.wrist * self.shoulder
    }

    /// The family nearest to singular, measured in comparable units (sines and shoulder distance
    /// over the forearm length).
    pub fn nearest(&self, dh: &DhTable) -> (&'static str, f64) {
        let shoulder = self.shoulder.abs() / dh.a(2).abs();
        let mut best = ("elbow", self.elbow.abs());
        if self.wrist.abs() < best.1 {
            best = ("wrist", self.wrist.abs());
        }
        if shoulder < best.1 {
            best = ("shoulder", shoulder);
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::fk::tcp;
    use crate::robot::testutil::{random_q, Rng};

    fn tool() -> Frame {
        Frame::from_pose(
            Vector3::new(0.01, -0.02, 0.15),
            Vector3::new(0.1, 0.2, -0.3),
        )
    }

    #[test]
    fn jacobian_matches_central_differences_of_fk() {
        let dh = DhTable::ur10e();
        let mut rng = Rng::new(11);
        let tool = tool();
        let mut worst: f64 = 0.0;
        for _ in 0..1000 {
            let q = random_q(&mut rng);
            let j = jacobian(&dh, &q, &tool);
            let t0 = tcp(&dh, &q, &tool);
            let h = 1e-6;
            for k in 0..6 {
                let mut qp = q;
                let mut qm = q;
                qp[k] += h;
                qm[k] -= h;
                let (tp, tm) = (tcp(&dh, &qp, &tool), tcp(&dh, &qm, &tool));
                let dp = (tp.pos - tm.pos) / (2.0 * h);
                // Angular velocity from dR R^T (skew part).
                let dr = (tp.rot - tm.rot) / (2.0 * h) * t0.rot.transpose();
                let w = Vector3::new(
                    dr[(2, 1)] - dr[(1, 2)],
                    dr[(0, 2)] - dr[(2, 0)],
                    dr[(1, 0)] - dr[(0, 1)],
                ) / 2.0;
                for r in 0..3 {
                    worst = worst
                        .max((j[(r, k)] - dp[r]).abs())
                        .max((j[(r + 3, k)] - w[r]).abs());
                }
            }
        }
        assert!(worst < 1e-8, "worst {worst}");
    }

    #[test]
    fn in_place_forms_give_the_same_values() {
        let dh = DhTable::ur10e();
        let mut rng = Rng::new(14);
        let tool = tool();
        let mut kin = TcpKinematics::new(&dh, &Vector6::zeros(), &tool);
        let mut chain = kin.chain;
        for _ in 0..1000 {
            let q = random_q(&mut rng);
            let fresh = TcpKinematics::new(&dh, &q, &tool);
            kin.set(&dh, &q, &tool);
            chain.set(&dh, &q);
            for (a, b) in [(&kin.chain, &fresh.chain), (&chain, &fresh.chain)] {
                assert_eq!(a.frames, b.frames);
                assert_eq!((a.trig.s, a.trig.c), (b.trig.s, b.trig.c));
            }
            assert_eq!(kin.tcp, fresh.tcp);
            assert_eq!(kin.jacobian, fresh.jacobian);
        }
    }

    #[test]
    fn jdot_qd_matches_finite_difference_of_j_qd() {
        let dh = DhTable::ur10e();
        let mut rng = Rng::new(12);
        let tool = tool();
        let mut worst: f64 = 0.0;
        for _ in 0..1000 {
            let q = random_q(&mut rng);
            let qd = Vector6::from_fn(|_, _| rng.uniform(-2.0, 2.0));
            let k = TcpKinematics::new(&dh, &q, &tool);
            let bias = k.jdot_qd(&qd);
            let h = 1e-6;
            let vp = jacobian(&dh, &(q + qd * h), &tool) * qd;
            let vm = jacobian(&dh, &(q - qd * h), &tool) * qd;
            let fd = (vp - vm) / (2.0 * h);
            worst = worst.max((bias - fd).abs().max() / (1.0 + fd.abs().max()));
        }
        assert!(worst < 1e-7, "worst {worst}");
    }

    #[test]
    fn determinant_closed_form_and_tool_independence() {
        let dh = DhTable::ur10e();
        let mut rng = Rng::new(13);
        for _ in 0..1000 {
            let q = random_q(&mut rng);
            let k = TcpKinematics::new(&dh, &q, &tool());
            let det = k.jacobian.determinant();
            let det0 = jacobian(&dh, &q, &Frame::identity()).determinant();
            let sing = Singularity::new(&k.chain);
            let closed = sing.det_closed_form(&dh);
            assert!((det - closed).abs() < 1e-12, "{det} vs {closed}");
            assert!((det - det0).abs() < 1e-12);
        }
    }

    #[test]
    fn home_pose_is_far_from_singular_and_zero_pose_is_triply_singular() {
        let dh = DhTable::ur10e();
        let s = Singularity::new(&ChainFrames::new(&dh, &Vector6::zeros()));
        assert!(s.elbow.abs() < 1e-15 && s.wrist.abs() < 1e-15);
        let home = Vector6::from(crate::robot::params::Q_HOME);
        let s = Singularity::new(&ChainFrames::new(&dh, &home));
        assert!((s.elbow.abs() - 1.0).abs() < 1e-15 && (s.wrist.abs() - 1.0).abs() < 1e-15);
        assert!(s.shoulder.abs() > 0.1);
        // Each family is reported nearest where it is singular.
        for (q, family) in [
            (Vector6::new(0.3, -1.0, 0.0, -1.0, 1.2, 0.0), "elbow"),
            (Vector6::new(0.3, -1.0, 1.5, -1.0, 0.0, 0.0), "wrist"),
        ] {
            let (name, d) = Singularity::new(&ChainFrames::new(&dh, &q)).nearest(&dh);
            assert_eq!((name, d), (family, 0.0));
        }
        // The home pose is a quarter turn from the elbow and wrist families.
        let (_, d) = Singularity::new(&ChainFrames::new(&dh, &home)).nearest(&dh);
        assert!((d - 1.0).abs() < 1e-15);
        // Otherwise the nearest family is the one at the least normalised distance.
        let mut rng = Rng::new(14);
        for _ in 0..200 {
            let q = random_q(&mut rng);
            let s = Singularity::new(&ChainFrames::new(&dh, &q));
            let (name, d) = s.nearest(&dh);
            let shoulder = s.shoulder.abs() / dh.a(2).abs();
            assert_eq!(d, s.elbow.abs().min(s.wrist.abs()).min(shoulder));
            let by_name = match name {
                "elbow" => s.elbow.abs(),
                "wrist" => s.wrist.abs(),
                _ => shoulder,
            };
            assert_eq!(by_name, d);
        }
    }
}
