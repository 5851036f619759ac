//! UR10e_ComputedTorque: computed-torque control with a PD outer loop (algebraic).

use super::arm::{text, Arm, Ur10e};
use super::common::{home, DynParams, J6};
use super::jacobian::Jacobian;
use super::variables::{Builder, Group, ModelInfo, Values};
use super::{Log, Model};
use crate::robot::controller::{computed_torque, computed_torque_derivatives, Desired, Gains};
use crate::robot::dynamics::DynModel;
use std::marker::PhantomData;

pub struct Layout {
    q_d: Group,
    qd_d: Group,
    qdd_d: Group,
    q: Group,
    qd: Group,
    kp: Group,
    kv: Group,
    tau_max: Group,
    params: DynParams,
    tau: Group,
}

impl Layout {
    fn read(&self, v: &Values) -> (Gains, Desired) {
        (
            Gains {
                kp: v.vector::<6>(self.kp),
                kv: v.vector::<6>(self.kv),
                tau_max: v.vector::<6>(self.tau_max),
            },
            Desired {
                q: v.vector::<6>(self.q_d),
                qd: v.vector::<6>(self.qd_d),
                qdd: v.vector::<6>(self.qdd_d),
            },
        )
    }
}

fn declared<A: Arm>() -> &'static (ModelInfo, Layout) {
    A::declarations().computed_torque.get_or_init(|| {
        let robot = A::SPEC;

        let mut b = Builder::new(text::<A>("UR10e_ComputedTorque"), text::<A>("UR10e computed-torque controller with a PD outer loop and per-joint torque saturation"));
        let q_d = b.input("q_d", J6).unit("rad").starts(&home()).desc("Desired joint angles").add();
        let qd_d = b.input("qd_d", J6).unit("rad/s").start(0.0).desc("Desired joint velocities").add();
        let qdd_d = b.input("qdd_d", J6).unit("rad/s2").start(0.0).desc("Desired joint accelerations").add();
        let q = b.input("q", J6).unit("rad").starts(&home()).desc("Measured joint angles").add();
        let qd = b.input("qd", J6).unit("rad/s").start(0.0).desc("Measured joint velocities").add();
        let kp = b.param("Kp", J6).tunable().unit("1/s2").start(100.0).min(0.0).max(1e6).desc("Proportional gains").add();
        let kv = b.param("Kv", J6).tunable().unit("1/s").start(20.0).min(0.0).max(1e4).desc("Derivative gains").add();
        let tau_max = b
            .param("tau_max", J6)
            .tunable()
            .unit("N.m")
            .starts(&robot.tau_max)
            .min(0.0)
            .max(1e6) // far above any joint (330 N.m): no saturation in practice
            .desc(&robot.text("Torque saturation of each joint (the UR10e joint sizes)"))
            .add();
        let params = DynParams::declare(&mut b, robot);
        let mut init = vec![kp, kv, tau_max];
        init.extend_from_slice(&params.groups());
        let tau = b
            .output("tau", J6)
            .unit("N.m")
            .desc("M(q)(qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd), e = q_d - q, clipped to [-tau_max, tau_max]")
            .depends(&[q_d, qd_d, qdd_d, q, qd])
            .init_depends(&init)
            .add();
        b.exact_jacobian();
        let info = b.finish(text::<A>(DOC), text::<A>(EXAMPLE));
        (info, Layout { q_d, qd_d, qdd_d, q, qd, kp, kv, tau_max, params, tau })
    })
}

const DOC: &str = r#"<p>Computed-torque control with a PD outer loop (seed 000, eq. 102, friction included):</p>
<pre>e = q_d - q,  e_dot = qd_d - qd
tau = M(q) (qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd),  clipped to [-tau_max, tau_max]</pre>
<p>With an exact model and no saturation the error follows <code>e'' + Kv e' + Kp e = 0</code>. The
model the controller believes is set by <code>gravity</code>, <code>payload.*</code>,
<code>friction.*</code> and <code>inertia_model</code> (1 = the cylinder approximation: the document's
model-mismatch case against a plant on the published inertias). Entering and leaving saturation is
reported under logEvents.</p>
<p>Directional derivatives are exact (analytic, to round-off): <code>d tau/d qdd_d = M</code>,
<code>d tau/d qd_d = M Kv</code>, <code>d tau/d q_d = M Kp</code>, <code>d tau/d q = d ID/d q - M Kp</code>,
<code>d tau/d qd = d ID/d qd - M Kv</code> (<code>ID</code> the inverse dynamics at the reference
acceleration, friction's slope included). A saturated joint's torque is constant: where the
unclipped torque is strictly beyond <code>tau_max</code> its row is zero; at exactly
<code>+-tau_max</code> the row is the unclipped one (the one-sided derivative from inside the
limits).</p>"#;

const EXAMPLE: &str = r#"from fmpy import simulate_fmu
res = simulate_fmu('UR10e_ComputedTorque.fmu', stop_time=0.01, step_size=0.001,
                   start_values={'q_d[2]': -1.4}, output=['tau[2]', 'tau[3]'])
print(res[-1])"#;

#[derive(Clone, Copy, Debug)]
pub struct ComputedTorque<A: Arm = Ur10e> {
    arm: PhantomData<A>,
    model: DynModel,
    saturated: bool,
}

impl<A: Arm> Model for ComputedTorque<A> {
    const STEP_READS_OUTPUTS: bool = false;
    const STEP_CHANGES_OUTPUTS: bool = false;

    fn info() -> &'static ModelInfo {
        &declared::<A>().0
    }

    fn new(v: &Values) -> Self {
        ComputedTorque {
            arm: PhantomData,
            model: declared::<A>().1.params.model(v),
            saturated: false,
        }
    }

    fn start(&mut self, v: &Values, _: &mut dyn Log, _start_time: f64, _: bool) {
        *self = Self::new(v);
    }

    fn evaluate(&mut self, v: &mut Values, log: &mut dyn Log) {
        let l = &declared::<A>().1;
        let (gains, desired) = l.read(v);
        let (tau, saturated) = computed_torque(
            &self.model,
            &gains,
            &desired,
            &v.vector::<6>(l.q),
            &v.vector::<6>(l.qd),
        );
        if saturated != self.saturated && log.events_enabled() {
            let id = Self::info().identifier;
            log.event(&if saturated {
                format!("{id}: the torque command saturates at tau_max on at least one joint.")
            } else {
                format!("{id}: the torque command is back within tau_max on every joint.")
            });
        }
        self.saturated = saturated;
        v.set_vector(l.tau, &tau);
    }

    fn do_step(&mut self, _: &mut Values, _: f64, _: f64, _: &mut dyn Log) -> Result<(), String> {
        Ok(())
    }

    fn tunable_changed(&mut self, v: &Values) {
        self.model.set_payload(declared::<A>().1.params.payload(v));
    }

    /// `tau` with respect to every input (see the documentation for saturated joints).
    fn jacobian(&mut self, v: &Values, jac: &mut Jacobian) -> Result<(), String> {
        let l = &declared::<A>().1;
        let (gains, desired) = l.read(v);
        let d = computed_torque_derivatives(
            &self.model,
            &gains,
            &desired,
            &v.vector::<6>(l.q),
            &v.vector::<6>(l.qd),
        );
        jac.block(l.tau, l.q_d, &d.d_q_d);
        jac.block(l.tau, l.qd_d, &d.d_qd_d);
        jac.block(l.tau, l.qdd_d, &d.d_qdd_d);
        jac.block(l.tau, l.q, &d.d_q);
        jac.block(l.tau, l.qd, &d.d_qd);
        Ok(())
    }

    fn save(&self, out: &mut Vec<f64>) {
        out.push(if self.saturated { 1.0 } else { 0.0 });
    }

    fn load(&mut self, v: &Values, w: &[f64]) -> Option<()> {
        let [s] = w.try_into().ok()?;
        *self = ComputedTorque {
            arm: PhantomData,
            model: declared::<A>().1.params.model(v),
            saturated: s != 0.0,
        };
        Some(())
    }
}
