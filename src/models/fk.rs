//! UR10e_FK: forward kinematics of the TCP (algebraic).

use super::arm::{text, Arm, Ur10e};
use super::common::{
    declare_quaternion, home, set_position, set_quaternion, twist_unit, ToolParams, J6,
};
use super::jacobian::Jacobian;
use super::variables::{Builder, Group, ModelInfo, Shape, Values};
use super::{Log, Model};
use crate::robot::jacobian::{Singularity, TcpKinematics};
use crate::robot::jacobian_derivatives::{
    jacobian_hessian, jacobian_matrix, singularity_derivatives, twist_wrt_q,
};
use crate::robot::rotation::{matrix_to_rpy, quat_to_rotvec};
use crate::robot::rotation_derivatives as rotd;
use nalgebra::{Matrix3x6, RowVector6, SMatrix};
use std::marker::PhantomData;

pub struct Layout {
    q: Group,
    qd: Group,
    tool: ToolParams,
    pos: [Group; 3],
    rot: Group,
    quat: [Group; 4],
    rpy: [Group; 3],
    rotvec: [Group; 3],
    jac: Group,
    twist: Group,
    det: Group,
    singularity: [Group; 3],
}

fn declared<A: Arm>() -> &'static (ModelInfo, Layout) {
    A::declarations().fk.get_or_init(|| {
        let mut b = Builder::new(text::<A>("UR10e_FK"), text::<A>("UR10e forward kinematics: TCP pose, orientation in four forms, geometric Jacobian and TCP twist"));
        let q = b.input("q", J6).unit("rad").starts(&home()).desc("Joint angles").add();
        let qd = b.input("qd", J6).unit("rad/s").start(0.0).desc("Joint velocities (only v depends on them)").add();
        let tool = ToolParams::declare(&mut b);
        let dq = [q];
        let tp = tool.all;
        // The exact dependencies follow from the arm's structure (every e-Series arm): axis 1
        // is the base z axis, so joint 1 changes no z component (z, R[3,*], roll, pitch, J[3,*],
        // J[6,*], v[3], v[6]); axes 2, 3, 4 are parallel and horizontal (z1 = z2 = z3, moved by
        // joint 1 only, with no z component); the axis of joint j is moved by joints 1..j-1.
        let qs = |a: usize, last: usize| Group { first: q.at(a - 1), len: (last + 1 - a) as u32 };
        let qds = |a: usize, last: usize| Group { first: qd.at(a - 1), len: (last + 1 - a) as u32 };
        let pos = ["x", "y", "z"].map(|c| {
            b.output(c, Shape::Scalar)
                .unit("m")
                .desc(&format!("TCP position {c} in the base frame"))
                .depends(&[if c == "z" { qs(2, 6) } else { q }])
                .init_depends(&tp)
                .add()
        });
        let rot = b
            .output("R", Shape::Matrix(3, 3))
            .unit("1")
            .desc("TCP orientation: rotation matrix from the TCP frame to the base frame")
            .depends_each(|e| vec![if e < 6 { q } else { qs(2, 6) }])
            .init_depends(&tp)
            .add();
        let quat = declare_quaternion(&mut b, &dq, &[], &tp);
        let mut scalar = |name: &str, unit: &'static str, desc: &str, joints: Group| {
            b.output(name, Shape::Scalar).unit(unit).desc(desc).depends(&[joints]).init_depends(&tp).add()
        };
        let rpy = [
            // (roll and pitch come from R's third row)
            scalar("roll", "rad", "TCP orientation: roll about x, R = Rz(yaw) Ry(pitch) Rx(roll)", qs(2, 6)),
            scalar("pitch", "rad", "TCP orientation: pitch about y, in [-pi/2, pi/2]", qs(2, 6)),
            scalar("yaw", "rad", "TCP orientation: yaw about z", q),
        ];
        let rotvec = [
            scalar("rx", "rad", "TCP orientation, rotation vector x (axis times angle, angle in [0, pi])", q),
            scalar("ry", "rad", "TCP orientation, rotation vector y", q),
            scalar("rz", "rad", "TCP orientation, rotation vector z", q),
        ];
        // J[r, c] (1-based): rows 1-2 on every joint; row 3 the z component of
        // z_(c-1) x (p - o_(c-1)), zero for c = 1; rows 4-6 the axis z_(c-1).
        let jac_depends = |r: usize, c: usize| -> Vec<Group> {
            match (r, c) {
                (1 | 2, _) => vec![q],
                (3, 1) => vec![],
                (3, _) => vec![qs(2, 6)],
                (_, 1) => vec![],
                (4 | 5, 2..=4) => vec![qs(1, 1)],
                (4 | 5, _) => vec![qs(1, c - 1)],
                (_, 2..=4) => vec![],
                (_, _) => vec![qs(2, c - 1)],
            }
        };
        let jac = b
            .output("J", Shape::Matrix(6, 6))
            .units(|i| if i < 18 { "m" } else { "1" })
            .desc("Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame")
            .depends_each(|e| jac_depends(e / 6 + 1, e % 6 + 1))
            .init_depends(&tp)
            .add();
        let twist = b
            .output("v", J6)
            .units(twist_unit)
            .desc("TCP twist J qd: linear velocity of the TCP point, then angular velocity, base frame")
            // v[i] = sum_c J[i, c] qd[c], with the structure of J above.
            .depends_each(|e| match e {
                0 | 1 => vec![q, qd],
                2 => vec![qs(2, 6), qds(2, 6)],
                3 | 4 => vec![qs(1, 5), qds(2, 6)],
                _ => vec![qs(2, 5), qds(1, 1), qds(5, 6)],
            })
            .init_depends(&tp)
            .add();
        let det = b
            .output("detJ", Shape::Scalar)
            .unit("m3")
            .desc("Determinant of J: zero at the elbow, wrist and shoulder singularities")
            // a2 a3 sin(q3) sin(q5) shoulder: neither joint 1 nor joint 6 enters.
            .depends(&[qs(2, 5)])
            .add();
        let mut sing = |name: &str, unit: &'static str, desc: &str, joints: Group| {
            b.output(name, Shape::Scalar).unit(unit).desc(desc).depends(&[joints]).add()
        };
        let singularity = [
            sing("singularity.elbow", "1", "sin(q3): zero with the elbow stretched or folded (workspace boundary)", qs(3, 3)),
            sing("singularity.wrist", "1", "sin(q5): zero when the axes of joints 4 and 6 are parallel (interior wrist singularity)", qs(5, 5)),
            sing(
                "singularity.shoulder",
                "m",
                "Signed distance of the wrist centre from the plane of the first two joint axes: zero at the shoulder singularity",
                // (Invariant under joint 1; the wrist centre is on the axes of joints 5 and 6.)
                qs(2, 4),
            ),
        ];
        b.exact_jacobian();
        let info = b.finish(text::<A>(DOC), text::<A>(EXAMPLE));
        (info, Layout { q, qd, tool, pos, rot, quat, rpy, rotvec, jac, twist, det, singularity })
    })
}

const DOC: &str = r#"<p>Forward kinematics of the UR10e in Universal Robots' own convention (the official standard
DH table, no joint offsets): the pose of the TCP = flange (DH frame 6) composed with the tool offset
<code>tcp.*</code>, in the base frame (DH frame 0).</p>
<pre>T_06(q) = A_1(q1) ... A_6(q6),  A_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
T_TCP   = T_06 * Tool(tcp.x, tcp.y, tcp.z, tcp.rx, tcp.ry, tcp.rz)
J       = [ z_{i-1} x (p_TCP - o_{i-1}) ; z_{i-1} ],   v = J qd
detJ    = a2 a3 sin(q3) sin(q5) * (signed distance of the wrist centre from the plane of the first two joint axes)</pre>
<p>The three factors of <code>detJ</code> are also outputs, <code>singularity.elbow</code>,
<code>singularity.wrist</code> and <code>singularity.shoulder</code>: each is zero at its family of
singularities (seed 002, "Singularity Conditions"), so a master can see which one is near.</p>
<p>Orientation is given as the rotation matrix, a canonical quaternion (w &gt;= 0), Z-Y-X angles
(R = Rz(yaw) Ry(pitch) Rx(roll); roll = 0 at gimbal lock; -pi reported as +pi) and a rotation vector
(angle in [0, pi]). All outputs follow the inputs set most recently, without a step.</p>"#;

const EXAMPLE: &str = r#"from fmpy import simulate_fmu
import numpy as np
q = [0.1, -1.2, 1.4, -1.8, -1.57, 0.3]
inputs = np.array([(0.0, *q)], dtype=[('time', 'f8')] + [(f'q[{i}]', 'f8') for i in range(1, 7)])
res = simulate_fmu('UR10e_FK.fmu', stop_time=0.01, step_size=0.001, input=inputs, output=['x', 'y', 'z', 'detJ'])
print(res[-1])"#;

/// Forward kinematics has no memory.
#[derive(Clone, Copy, Debug)]
pub struct ForwardKinematics<A: Arm = Ur10e>(PhantomData<A>);

impl<A: Arm> Model for ForwardKinematics<A> {
    const STEP_READS_OUTPUTS: bool = false;
    const STEP_CHANGES_OUTPUTS: bool = false;

    fn info() -> &'static ModelInfo {
        &declared::<A>().0
    }

    fn new(_: &Values) -> Self {
        ForwardKinematics(PhantomData)
    }

    fn start(&mut self, _: &Values, _: &mut dyn Log, _start_time: f64, _: bool) {}

    fn evaluate(&mut self, v: &mut Values, _: &mut dyn Log) {
        let l = &declared::<A>().1;
        let dh = A::SPEC.dh();
        let q = v.vector::<6>(l.q);
        let qd = v.vector::<6>(l.qd);
        let k = TcpKinematics::new(&dh, &q, &l.tool.frame(v));
        set_position(v, &l.pos, &k.tcp.pos);
        v.set_matrix(l.rot, &k.tcp.rot);
        let quat = k.tcp.quat();
        set_quaternion(v, &l.quat, &quat);
        let (roll, pitch, yaw) = matrix_to_rpy(&k.tcp.rot);
        v.set_scalar(l.rpy[0], roll);
        v.set_scalar(l.rpy[1], pitch);
        v.set_scalar(l.rpy[2], yaw);
        let rv = quat_to_rotvec(&quat);
        for i in 0..3 {
            v.set_scalar(l.rotvec[i], rv[i]);
        }
        v.set_matrix(l.jac, &k.jacobian);
        v.set_vector(l.twist, &(k.jacobian * qd));
        v.set_scalar(l.det, k.jacobian.determinant());
        let sing = Singularity::new(&k.chain);
        v.set_scalar(l.singularity[0], sing.elbow);
        v.set_scalar(l.singularity[1], sing.wrist);
        v.set_scalar(l.singularity[2], sing.shoulder);
    }

    fn do_step(&mut self, _: &mut Values, _: f64, _: f64, _: &mut dyn Log) -> Result<(), String> {
        Ok(())
    }

    /// Every Real output with respect to `q` (and `v` with respect to `qd`, which is `J`).
    fn jacobian(&mut self, v: &Values, jac: &mut Jacobian) -> Result<(), String> {
        let l = &declared::<A>().1;
        let dh = A::SPEC.dh();
        let q = v.vector::<6>(l.q);
        let qd = v.vector::<6>(l.qd);
        let k = TcpKinematics::new(&dh, &q, &l.tool.frame(v));
        let scalars = |jac: &mut Jacobian, gs: &[Group], d: &dyn Fn(usize) -> RowVector6<f64>| {
            for (i, g) in gs.iter().enumerate() {
                jac.block(*g, l.q, &d(i));
            }
        };
        let w: Matrix3x6<f64> = k.jacobian.fixed_view::<3, 6>(3, 0).into_owned();
        scalars(jac, &l.pos, &|i| k.jacobian.row(i).into_owned());
        jac.block(l.rot, l.q, &rotd::rotation_matrix(&k.tcp.rot, &w));
        let quat = k.tcp.quat();
        let dquat = rotd::quaternion(&quat, &w);
        scalars(jac, &l.quat, &|i| dquat.row(i).into_owned());
        let drpy = rotd::roll_pitch_yaw(&k.tcp.rot, &w);
        scalars(jac, &l.rpy, &|i| drpy.row(i).into_owned());
        let drv = rotd::rotation_vector(&quat, &dquat);
        scalars(jac, &l.rotvec, &|i| drv.row(i).into_owned());
        let h = jacobian_hessian(&k.chain, &k.tcp.pos);
        let dj: SMatrix<f64, 36, 6> = jacobian_matrix(&h);
        jac.block(l.jac, l.q, &dj);
        jac.block(l.twist, l.q, &twist_wrt_q(&h, &qd));
        jac.block(l.twist, l.qd, &k.jacobian);
        let sd = singularity_derivatives(&dh, &k.chain);
        jac.block(l.det, l.q, &sd.det);
        jac.block(l.singularity[0], l.q, &sd.elbow);
        jac.block(l.singularity[1], l.q, &sd.wrist);
        jac.block(l.singularity[2], l.q, &sd.shoulder);
        Ok(())
    }

    fn save(&self, _: &mut Vec<f64>) {}

    fn load(&mut self, _: &Values, words: &[f64]) -> Option<()> {
        words.is_empty().then_some(())
    }
}
