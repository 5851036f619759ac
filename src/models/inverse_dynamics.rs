//! UR10e_InverseDynamics: torques for a motion, and the terms of the equation of motion.

use super::arm::{text, Arm, Ur10e};
use super::common::{home, DynParams, J6};
use super::jacobian::Jacobian;
use super::variables::{Builder, Group, ModelInfo, Shape, Values};
use super::{Log, Model};
use crate::robot::dynamics::crba::mass_matrix_frames;
use crate::robot::dynamics::rnea::{gravity_torque, rnea_frames};
use crate::robot::dynamics::rnea_derivatives::{
    coriolis_torque_derivatives, gravity_derivative, inverse_dynamics_derivatives,
    mass_matrix_derivatives,
};
use crate::robot::dynamics::DynModel;
use crate::robot::dynamics::JointFrames;
use nalgebra::{SMatrix, Vector3, Vector6};
use std::marker::PhantomData;

pub struct Layout {
    q: Group,
    qd: Group,
    qdd: Group,
    params: DynParams,
    tau: Group,
    mass: Group,
    coriolis: Group,
    gravity: Group,
}

fn declared<A: Arm>() -> &'static (ModelInfo, Layout) {
    A::declarations().inverse_dynamics.get_or_init(|| {
        let robot = A::SPEC;

        let mut b = Builder::new(text::<A>("UR10e_InverseDynamics"), text::<A>("UR10e inverse dynamics: joint torques for a motion by recursive Newton-Euler, with the mass matrix, Coriolis and gravity terms"));
        let q = b.input("q", J6).unit("rad").starts(&home()).desc("Joint angles").add();
        let qd = b.input("qd", J6).unit("rad/s").start(0.0).desc("Joint velocities").add();
        let qdd = b.input("qdd", J6).unit("rad/s2").start(0.0).desc("Joint accelerations").add();
        let p = DynParams::declare(&mut b, robot);
        let inertial = p.inertial();
        // M and C qd do not depend on q[1]: the first joint turns the whole arm about the
        // vertical base axis, and neither depends on gravity (tau and g do, through a tilted
        // gravity).
        let q_wrist = tail(q);
        let tau = b
            .output("tau", J6)
            .unit("N.m")
            .desc("Joint torques M(q) qdd + C(q, qd) qd + g(q) + friction(qd)")
            .depends(&[q, qd, qdd])
            .init_depends(&p.groups())
            .add();
        let mass = b
            .output("M", Shape::Matrix(6, 6))
            .unit("kg.m2")
            .desc("Joint-space inertia matrix M(q), symmetric positive definite")
            // M[i, j] on q[k] for k > min(i, j) only (M[6,6] is constant).
            .depends_each(|e| {
                let m = (e / 6).min(e % 6) as u32 + 1;
                if m == 6 { vec![] } else { vec![Group { first: q.first + m, len: 6 - m }] }
            })
            .init_depends(&inertial)
            .add();
        let coriolis = b
            .output("c", J6)
            .unit("N.m")
            .desc("Coriolis and centrifugal torques C(q, qd) qd")
            // (c[6] not on qd[6]: M does not depend on q[6] and M[6,6] is constant, so no
            // Christoffel symbol of joint 6 with itself.)
            .depends_each(|e| {
                if e == 5 { vec![q_wrist, Group { first: qd.first, len: 5 }] } else { vec![q_wrist, qd] }
            })
            .init_depends(&inertial)
            .add();
        let gravity = b
            .output("g", J6)
            .unit("N.m")
            .desc("Gravity torques g(q)")
            .depends(&[q])
            .init_depends(&[p.gravity, p.payload_mass, p.payload_com])
            .add();
        b.exact_jacobian();
        let info = b.finish(text::<A>(DOC), text::<A>(EXAMPLE));
        (info, Layout { q, qd, qdd, params: p, tau, mass, coriolis, gravity })
    })
}

/// `q[2..6]`, the joint angles after the first.
fn tail(q: Group) -> Group {
    Group {
        first: q.first + 1,
        len: q.len - 1,
    }
}

const DOC: &str = r#"<p>Inverse dynamics of the UR10e with the published link masses, centres of mass and
inertia tensors of its parameter table (below; for the UR10e also the cylinder approximation,
<code>inertia_model = 1</code>), a point-mass payload
and joint friction:</p>
<pre>tau = M(q) qdd + C(q, qd) qd + g(q) + friction(qd)
friction(qd) = viscous .* qd + coulomb .* tanh(qd / epsilon) + offset</pre>
<p>The drive effects of a real arm: <code>armature[j]</code>, the reflected rotor inertia of joint
j's drive, is added to the diagonal of <code>M</code> (so <code>tau</code> carries
<code>armature .* qdd</code>), and <code>friction.offset[j]</code> is a constant friction torque.
Both default to 0; <code>cargo run --release --bin calibrate</code> fits them to a joint log of a
real arm.</p>
<p><code>tau</code> comes from one recursive Newton-Euler pass; <code>M</code> from the
composite-rigid-body algorithm; <code>c = C qd</code> and <code>g</code> from Newton-Euler with
gravity, respectively velocity, switched off. All outputs follow the inputs without a step.</p>
<p>Directional derivatives are exact (analytic, to round-off) for every pair the ModelStructure
lists: <code>d tau/d q</code>, <code>d tau/d qd</code> (friction's slope
<code>viscous + coulomb (1 - tanh^2(qd/epsilon))/epsilon</code> included) and
<code>d tau/d qdd = M</code> from the analytic derivatives of recursive Newton-Euler;
<code>d M/d q</code>, <code>d c/d (q, qd)</code> and <code>d g/d q</code> likewise. <code>M</code> and
<code>c</code> do not depend on <code>q[1]</code> (the first joint turns the whole arm about the
vertical), and the ModelStructure says so.</p>"#;

const EXAMPLE: &str = r#"from fmpy import simulate_fmu
res = simulate_fmu('UR10e_InverseDynamics.fmu', stop_time=0.01, step_size=0.001,
                   start_values={'payload.mass': 2.0}, output=['g[2]', 'g[3]', 'M[1,1]'])
print(res[-1])"#;

#[derive(Clone, Copy, Debug)]
pub struct InverseDynamics<A: Arm = Ur10e> {
    arm: PhantomData<A>,
    model: DynModel,
}

impl<A: Arm> Model for InverseDynamics<A> {
    const STEP_READS_OUTPUTS: bool = false;
    const STEP_CHANGES_OUTPUTS: bool = false;

    fn info() -> &'static ModelInfo {
        &declared::<A>().0
    }

    fn new(v: &Values) -> Self {
        InverseDynamics {
            arm: PhantomData,
            model: declared::<A>().1.params.model(v),
        }
    }

    fn start(&mut self, v: &Values, _: &mut dyn Log, _start_time: f64, _: bool) {
        self.model = declared::<A>().1.params.model(v);
    }

    fn evaluate(&mut self, v: &mut Values, _: &mut dyn Log) {
        let l = &declared::<A>().1;
        let (q, qd, qdd) = (
            v.vector::<6>(l.q),
            v.vector::<6>(l.qd),
            v.vector::<6>(l.qdd),
        );
        let m = &self.model;
        let x = JointFrames::new(m, &q);
        let zero = Vector6::zeros();
        let mut tau = rnea_frames(m, &x, &m.gravity, &qd, &qdd);
        m.add_armature_torque(&qdd, &mut tau);
        v.set_vector(l.tau, &(tau + m.friction.torque(&qd)));
        v.set_matrix(l.mass, &mass_matrix_frames(m, &x));
        v.set_vector(
            l.coriolis,
            &rnea_frames(m, &x, &Vector3::zeros(), &qd, &zero),
        );
        v.set_vector(l.gravity, &gravity_torque(m, &q));
    }

    fn do_step(&mut self, _: &mut Values, _: f64, _: f64, _: &mut dyn Log) -> Result<(), String> {
        Ok(())
    }

    fn tunable_changed(&mut self, v: &Values) {
        self.model.set_payload(declared::<A>().1.params.payload(v));
    }

    /// Every Real output with respect to `q`, `qd`, `qdd` (CS and ME: the model has no state).
    fn jacobian(&mut self, v: &Values, jac: &mut Jacobian) -> Result<(), String> {
        let l = &declared::<A>().1;
        let (q, qd, qdd) = (
            v.vector::<6>(l.q),
            v.vector::<6>(l.qd),
            v.vector::<6>(l.qdd),
        );
        let m = &self.model;
        let d = inverse_dynamics_derivatives(m, &q, &qd, &qdd);
        jac.block(l.tau, l.q, &d.dtau_dq);
        jac.block(l.tau, l.qd, &d.dtau_dqd);
        jac.block(l.tau, l.qdd, &d.mass);
        let dm = mass_matrix_derivatives(m, &q);
        // M[i, j] depends on q[k] only for k > min(i, j) (joints up to min(i, j) turn both
        // axes and the composite body together): exact zeros elsewhere.
        let dm: SMatrix<f64, 36, 5> = SMatrix::from_fn(|r, c| {
            let (i, j, k) = (r / 6, r % 6, c + 1);
            if k > i.min(j) {
                dm[k][(i, j)]
            } else {
                0.0
            }
        });
        jac.block(l.mass, tail(l.q), &dm);
        let (cq, cv) = coriolis_torque_derivatives(m, &q, &qd);
        jac.block(
            l.coriolis,
            tail(l.q),
            &cq.fixed_columns::<5>(1).into_owned(),
        );
        // d c[6]/d qd[6] is zero (no Christoffel symbol of joint 6 with itself: M does not
        // depend on q[6] and M[6,6] is constant); the recursion leaves round-off there.
        let mut cv = cv;
        cv[(5, 5)] = 0.0;
        jac.block(l.coriolis, l.qd, &cv);
        jac.block(l.gravity, l.q, &gravity_derivative(m, &q));
        Ok(())
    }

    fn save(&self, _: &mut Vec<f64>) {}

    fn load(&mut self, v: &Values, words: &[f64]) -> Option<()> {
        self.model = declared::<A>().1.params.model(v);
        words.is_empty().then_some(())
    }
}
