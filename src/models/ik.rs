//! UR10e_IK: analytic inverse kinematics with memory of its last solution.

use super::arm::{text, Arm, Ur10e};
use super::common::{accel_unit, home, twist_unit, ToolParams, J6, JOINT_RANGE};
use super::jacobian::Jacobian;
use super::variables::{Builder, Group, ModelInfo, Shape, Values};
use super::{Log, Model};
use crate::robot::fk::Frame;
use crate::robot::ik::{joint_rates, nearest, pose_error, shift_towards, solve, IkSolutions};
use crate::robot::ik_derivatives::{self as ikd, PoseMatrix};
use crate::robot::jacobian::TcpKinematics;
use crate::robot::rotation::Quat;
use nalgebra::{Vector3, Vector6};
use std::marker::PhantomData;

pub struct Layout {
    pos: [Group; 3],
    quat: [Group; 4],
    twist: Group,
    accel: Group,
    tool: ToolParams,
    q_init: Group,
    branch: Group,
    q: Group,
    qd: Group,
    qdd: Group,
    reachable: Group,
    solutions: Group,
    valid: Group,
    q_all: Group,
    position_error: Group,
    orientation_error: Group,
}

fn declared<A: Arm>() -> &'static (ModelInfo, Layout) {
    A::declarations().ik.get_or_init(|| {
        let robot = A::SPEC;

        let mut b = Builder::new(text::<A>("UR10e_IK"), text::<A>("UR10e analytic inverse kinematics: all eight branches verified by forward kinematics, the solution nearest the previous one, joint rates"));
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let mut scalar_in = |name: &str, unit: &'static str, start: f64, desc: &str| {
            b.input(name, Shape::Scalar).unit(unit).start(start).desc(desc).add()
        };
        let pos = [
            scalar_in("x", "m", robot.home_tcp[0], "Target TCP position x in the base frame"),
            scalar_in("y", "m", robot.home_tcp[1], "Target TCP position y in the base frame"),
            scalar_in("z", "m", robot.home_tcp[2], "Target TCP position z in the base frame"),
        ];
        let quat = [
            scalar_in("quat.w", "1", 0.0, "Target TCP orientation quaternion, scalar part (normalised inside)"),
            scalar_in("quat.x", "1", h, "Target TCP orientation quaternion, x"),
            scalar_in("quat.y", "1", h, "Target TCP orientation quaternion, y"),
            scalar_in("quat.z", "1", 0.0, "Target TCP orientation quaternion, z"),
        ];
        let twist = b.input("v", J6).units(twist_unit).start(0.0).desc("Target TCP twist [v; w] in the base frame").add();
        let accel = b
            .input("a", J6)
            .units(accel_unit)
            .start(0.0)
            .desc("Target TCP acceleration, the time derivative of v")
            .add();
        let tool = ToolParams::declare(&mut b);
        let q_init = b.param("q_init", J6).unit("rad").starts(&home()).min(-JOINT_RANGE).max(JOINT_RANGE).desc("First reference for the nearest solution").add();
        let branch = b
            .param("branch", Shape::Scalar)
            .integer()
            .tunable()
            .start(0.0)
            .min(0.0)
            .max(8.0)
            .desc("0 = the solution nearest the previous output; 1..8 = that branch (1 + 4 shoulder + 2 wrist + elbow)")
            .add();
        let mut pose: Vec<Group> = pos.to_vec();
        pose.extend_from_slice(&quat);
        let mut pose_twist = pose.clone();
        pose_twist.push(twist);
        let mut pose_all = pose_twist.clone();
        pose_all.push(accel);
        let mut params: Vec<Group> = tool.all.to_vec();
        params.push(q_init);
        params.push(branch);
        // Joints 1, 5 and 6 do not depend on the target's height z (the wrist centre's
        // horizontal position and the orientation decide them), nor their rates on v[3], a[3]
        // (J's row 3 has no joint-1 entry and joints 5, 6 move no z component alone).
        let no_z: Vec<Group> = [pos[0], pos[1]].into_iter().chain(quat).collect();
        let except3 = |g: Group| [Group { first: g.first, len: 2 }, Group { first: g.at(3), len: 3 }];
        let vertical_free = |j: usize| j == 0 || j >= 4;
        let q = b
            .output("q", J6)
            .unit("rad")
            .desc("Chosen solution, each angle shifted by multiples of 2 pi to lie nearest the previous output, within [-2 pi, 2 pi]")
            .depends_each(|j| if vertical_free(j) { no_z.clone() } else { pose.clone() })
            .init_depends(&params)
            .add();
        let qd = b
            .output("qd", J6)
            .unit("rad/s")
            .desc("Joint velocities J(q)^-1 v (damped least squares where |det J| < 1e-9)")
            .depends_each(|j| if vertical_free(j) { [no_z.clone(), except3(twist).to_vec()].concat() } else { pose_twist.clone() })
            .init_depends(&params)
            .add();
        let qdd = b
            .output("qdd", J6)
            .unit("rad/s2")
            .desc("Joint accelerations J(q)^-1 (a - Jdot qd) (damped least squares where |det J| < 1e-9)")
            .depends_each(|j| {
                if vertical_free(j) {
                    [no_z.clone(), except3(twist).to_vec(), except3(accel).to_vec()].concat()
                } else {
                    pose_all.clone()
                }
            })
            .init_depends(&params)
            .add();
        let reachable = b
            .output("reachable", Shape::Scalar)
            .boolean()
            .desc("False when the requested solution does not exist; q then keeps the last valid solution and qd, qdd are 0")
            .depends(&pose)
            .init_depends(&params)
            .add();
        let solutions = b
            .output("solutions", Shape::Scalar)
            .integer()
            .desc("Number of branches holding a solution (0..8)")
            .depends(&pose)
            .init_depends(&tool.all)
            .add();
        let valid = b
            .output("valid", Shape::Vector(8))
            .boolean()
            .desc("valid[b]: branch b holds a solution")
            .depends(&pose)
            .init_depends(&tool.all)
            .add();
        let q_all = b
            .output("q_all", Shape::Matrix(8, 6))
            .unit("rad")
            .desc("Row b: branch b's solution, angles in (-pi, pi]; zeros where valid[b] is false")
            .depends_each(|e| if vertical_free(e % 6) { no_z.clone() } else { pose.clone() })
            .init_depends(&params)
            .add();
        let position_error = b
            .output("position_error", Shape::Scalar)
            .unit("m")
            .desc("TCP position residual of the chosen q against the target")
            .depends(&pose)
            .init_depends(&params)
            .add();
        let orientation_error = b
            .output("orientation_error", Shape::Scalar)
            .unit("rad")
            .desc("TCP orientation residual (rotation angle) of the chosen q against the target")
            .depends(&pose)
            .init_depends(&params)
            .add();
        // Model Exchange: the reference is a discrete state, committed at completed
        // integrator steps and at events.
        b.needs_completed_integrator_step();
        b.exact_jacobian();
        let info = b.finish(text::<A>(DOC), text::<A>(EXAMPLE));
        let layout = Layout {
            pos,
            quat,
            twist,
            accel,
            tool,
            q_init,
            branch,
            q,
            qd,
            qdd,
            reachable,
            solutions,
            valid,
            q_all,
            position_error,
            orientation_error,
        };
        (info, layout)
    })
}

const DOC: &str = r#"<p>Closed-form inverse kinematics of the UR10e for the TCP pose (position and quaternion).
All eight branches are computed and each is verified by forward kinematics (exact within 1e-9 m
and 1e-9 rad). Branch numbering, with <code>p5</code> the wrist-2 centre (flange position minus
d6 times the flange z axis):</p>
<pre>q1 = atan2(p5y, p5x) + pi/2 + s_sign acos(d4 / sqrt(p5x^2 + p5y^2)),  s = 0 for s_sign = +1, 1 for -1
w = 0 when q5 in [0, pi], 1 otherwise;  e = 0 when q3 in [0, pi], 1 otherwise
b = 1 + 4 s + 2 w + e</pre>
<p>Where branches coincide (a singularity) the lowest number holds the solution. At the wrist
singularity (|sin q5| &lt; 1e-9) joint 6 is free and takes the value nearest the reference.
With <code>branch = 0</code> the output is the solution nearest the reference (the previous output,
committed at each fmi2DoStep; before any, <code>q_init</code>) in the Euclidean norm after shifting
each angle by multiples of 2 pi towards it.</p>
<pre>qd  = J(q)^-1 v
qdd = J(q)^-1 (a - Jdot(q, qd) qd)
(where |det J| &lt; 1e-9: J^T (J J^T + 1e-6 I)^-1 instead, with a warning)</pre>
<p>An unreachable target (or a quaternion of norm below 1e-12) sets <code>reachable = false</code>,
keeps <code>q</code> at the last valid solution, sets <code>qd</code> and <code>qdd</code> to 0, returns
fmi2OK and logs one warning each time the target becomes unreachable.</p>"#;

const EXAMPLE: &str = r#"from fmpy import simulate_fmu
res = simulate_fmu('UR10e_IK.fmu', stop_time=0.01, step_size=0.001,
                   start_values={'x': -0.8, 'y': -0.2, 'z': 0.3, 'quat.w': 0.0, 'quat.x': 1.0, 'quat.y': 0.0, 'quat.z': 0.0},
                   output=['q[1]', 'q[2]', 'q[3]', 'reachable', 'solutions'])
print(res[-1])"#;

#[derive(Clone, Copy, Debug)]
pub struct InverseKinematics<A: Arm = Ur10e> {
    arm: PhantomData<A>,
    /// The previous output, committed at each step (before any: q_init).
    reference: Vector6<f64>,
    /// The output of the last evaluation.
    current: Vector6<f64>,
    was_reachable: bool,
    was_damped: bool,
}

impl<A: Arm> InverseKinematics<A> {
    fn begin(v: &Values) -> Self {
        let q_init = v.vector::<6>(declared::<A>().1.q_init);
        InverseKinematics {
            arm: PhantomData,
            reference: q_init,
            current: q_init,
            was_reachable: true,
            was_damped: false,
        }
    }
}

impl<A: Arm> Model for InverseKinematics<A> {
    fn info() -> &'static ModelInfo {
        &declared::<A>().0
    }

    fn new(v: &Values) -> Self {
        Self::begin(v)
    }

    fn start(&mut self, v: &Values, _: &mut dyn Log, _start_time: f64, _: bool) {
        *self = Self::begin(v);
    }

    fn evaluate(&mut self, v: &mut Values, log: &mut dyn Log) {
        let l = &declared::<A>().1;
        let dh = A::SPEC.dh();
        let tool = l.tool.frame(v);
        let pos = Vector3::new(v.scalar(l.pos[0]), v.scalar(l.pos[1]), v.scalar(l.pos[2]));
        let quat = Quat::from_fn(|i, _| v.scalar(l.quat[i]));
        let norm = quat.norm();
        let target = (norm >= 1e-12).then(|| Frame::from_quat(pos, &(quat / norm)));
        let sols = match &target {
            Some(t) => solve(&dh, t, &tool, &self.reference),
            None => IkSolutions::empty(),
        };
        let branch = v.int(l.branch);
        let chosen = if branch == 0 {
            nearest(&sols, &self.reference).map(|(_, q)| q)
        } else {
            sols.branch(branch as usize).copied()
        };
        for b in 0..8 {
            v.set(l.valid.at(b), if sols.valid[b] { 1.0 } else { 0.0 });
            for j in 0..6 {
                v.set(l.q_all.at(6 * b + j), sols.q[b][j]);
            }
        }
        v.set_scalar(l.solutions, sols.count as f64);
        let zero = Vector6::zeros();
        // The TCP pose of the output, for its residual against the target.
        let (q, qd, qdd, reachable, pose) = match chosen {
            Some(q) => {
                let (q, outside) = shift_towards(&q, &self.reference);
                if outside {
                    log.warning(&format!("{}: the solution nearest the previous output lies outside [-2 pi, 2 pi]; the other representative of the angle is output instead.", Self::info().identifier));
                }
                let k = TcpKinematics::new(&dh, &q, &tool);
                let rates = joint_rates(&k, &v.vector::<6>(l.twist), &v.vector::<6>(l.accel));
                if rates.damped && !self.was_damped {
                    log.warning(&format!("{}: |det J| < 1e-9 near a singularity; qd and qdd use damped least squares until the arm leaves that region.", Self::info().identifier));
                }
                self.was_damped = rates.damped;
                (q, rates.qd, rates.qdd, true, k.tcp)
            }
            None => {
                if self.was_reachable {
                    let why = if target.is_none() {
                        "the target quaternion has norm below 1e-12".to_string()
                    } else if sols.count == 0 {
                        "no exact solution exists for the target pose".to_string()
                    } else {
                        format!("branch {branch} holds no solution for the target pose")
                    };
                    log.warning(&format!("{}: the target became unreachable ({why}); q keeps the last valid solution and qd, qdd are 0.", Self::info().identifier));
                }
                let pose = crate::robot::fk::tcp(&dh, &self.reference, &tool);
                (self.reference, zero, zero, false, pose)
            }
        };
        if reachable && !self.was_reachable {
            log.event(&format!(
                "{}: the target is reachable again.",
                Self::info().identifier
            ));
        }
        self.was_reachable = reachable;
        self.current = q;
        v.set_vector(l.q, &q);
        v.set_vector(l.qd, &qd);
        v.set_vector(l.qdd, &qdd);
        v.set_bool(l.reachable, reachable);
        let (pe, oe) = match &target {
            Some(t) => pose_error(&pose, t),
            None => (f64::NAN, f64::NAN),
        };
        // With no usable target the residual is undefined; report zero rather than NaN.
        v.set_scalar(l.position_error, if pe.is_finite() { pe } else { 0.0 });
        v.set_scalar(l.orientation_error, if oe.is_finite() { oe } else { 0.0 });
    }

    fn do_step(&mut self, v: &mut Values, _: f64, _: f64, _: &mut dyn Log) -> Result<(), String> {
        self.commit(v);
        Ok(())
    }

    /// At a reachable target: `q`, `qd`, `qdd` and every valid row of `q_all` through
    /// `J(q)^-1` ([`crate::robot::ik_derivatives`]), the residuals zero (identically zero at
    /// an exact solution). Unreachable: `q` is held and `qd`, `qdd` are 0 (zero derivatives),
    /// the residuals those of the held pose against the target. Refused where a solution the
    /// outputs hold is singular (`|det J| < 1e-9`).
    fn jacobian(&mut self, v: &Values, jac: &mut Jacobian) -> Result<(), String> {
        let l = &declared::<A>().1;
        let dh = A::SPEC.dh();
        let tool = l.tool.frame(v);
        let quat = Quat::from_fn(|i, _| v.scalar(l.quat[i]));
        if quat.norm() < 1e-12 {
            return Ok(()); // no target: every output held, zero derivatives
        }
        let g = ikd::pose_twist(&quat);
        let pose_cols: [Group; 7] = [
            l.pos[0], l.pos[1], l.pos[2], l.quat[0], l.quat[1], l.quat[2], l.quat[3],
        ];
        let pose_block = |jac: &mut Jacobian, unknown: Group, m: &PoseMatrix| {
            for (c, g) in pose_cols.iter().enumerate() {
                jac.block(unknown, *g, &m.column(c).into_owned());
            }
        };
        let singular = |what: String| {
            format!("{what} is at a singularity (|det J| < 1e-9): its derivatives with respect to the target do not exist")
        };
        for b in 0..8 {
            if v.get(l.valid.at(b)) == 0.0 {
                continue;
            }
            let qb = Vector6::from_fn(|j, _| v.get(l.q_all.at(6 * b + j)));
            let k = TcpKinematics::new(&dh, &qb, &tool);
            let d = ikd::solution(&k, &g)
                .ok_or_else(|| singular(format!("the solution of branch {}", b + 1)))?;
            let row = Group {
                first: l.q_all.at(6 * b),
                len: 6,
            };
            pose_block(jac, row, &d);
        }
        let q = v.vector::<6>(l.q);
        let k = TcpKinematics::new(&dh, &q, &tool);
        if v.get(l.reachable.first) != 0.0 {
            let d = ikd::rates(&k, &g, &v.vector::<6>(l.qd), &v.vector::<6>(l.qdd))
                .ok_or_else(|| singular("the chosen solution q".to_string()))?;
            pose_block(jac, l.q, &d.q_pose);
            pose_block(jac, l.qd, &d.qd_pose);
            jac.block(l.qd, l.twist, &d.qd_v);
            pose_block(jac, l.qdd, &d.qdd_pose);
            jac.block(l.qdd, l.twist, &d.qdd_v);
            jac.block(l.qdd, l.accel, &d.qdd_a);
        } else {
            let pos = Vector3::new(v.scalar(l.pos[0]), v.scalar(l.pos[1]), v.scalar(l.pos[2]));
            let target = Frame::from_quat(pos, &(quat / quat.norm()));
            let (dpos, dang) = ikd::residuals(&k.tcp, &target, &quat);
            for (c, g) in pose_cols.iter().enumerate() {
                jac.set(l.position_error.first, g.first, dpos[c]);
                if c >= 3 {
                    jac.set(l.orientation_error.first, g.first, dang[c - 3]);
                }
            }
        }
        Ok(())
    }

    fn commit(&mut self, _: &Values) {
        self.reference = self.current;
    }

    fn save(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(self.reference.as_slice());
        out.extend_from_slice(self.current.as_slice());
        out.push(if self.was_reachable { 1.0 } else { 0.0 });
        out.push(if self.was_damped { 1.0 } else { 0.0 });
    }

    fn load(&mut self, _: &Values, w: &[f64]) -> Option<()> {
        if w.len() != 14 {
            return None;
        }
        self.reference = Vector6::from_column_slice(&w[..6]);
        self.current = Vector6::from_column_slice(&w[6..12]);
        self.was_reachable = w[12] != 0.0;
        self.was_damped = w[13] != 0.0;
        Some(())
    }
}
