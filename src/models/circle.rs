//! UR10e_CircleTrajectory: the reference path of the momentum-observer document.

use super::arm::{text, Arm, Ur10e};
use super::common::{
    accel_unit, declare_quaternion, set_position, set_quaternion, twist_unit, J6, TOOL_REACH,
};
use super::jacobian::Jacobian;
use super::variables::{Builder, Group, ModelInfo, Shape, Values};
use super::{Log, Model};
use crate::robot::family::RobotSpec;
use crate::robot::rotation::Quat;
use crate::robot::trajectory::Circle;
use std::marker::PhantomData;

/// The circle's parameters (shared with the collision experiment, which declares them under
/// `circle.`).
#[derive(Clone, Copy, Debug)]
pub struct CircleParams {
    pub center: [Group; 2],
    pub radius: Group,
    pub height: Group,
    pub period: Group,
    pub ramp: Group,
    pub orientation: [Group; 4],
}

impl CircleParams {
    pub fn declare(b: &mut Builder, robot: &RobotSpec) -> Self {
        // Ranges: positions within 2 m of the base (the UR10e reaches 1.3 m), a revolution in
        // 1 ms to 11.6 days, a ramp up to as long, a quaternion of components in [-1, 1].
        let mut param =
            |name: &str, unit: &'static str, start: f64, range: (f64, f64), desc: &str| {
                b.param(name, Shape::Scalar)
                    .unit(unit)
                    .start(start)
                    .min(range.0)
                    .max(range.1)
                    .desc(desc)
                    .add()
            };
        let reach = (-TOOL_REACH, TOOL_REACH);
        let center = [
            param(
                "center.x",
                "m",
                robot.circle.center[0],
                reach,
                "Circle centre x in the base frame",
            ),
            param(
                "center.y",
                "m",
                robot.circle.center[1],
                reach,
                "Circle centre y in the base frame",
            ),
        ];
        let radius = param(
            "radius",
            "m",
            robot.circle.radius,
            (0.0, TOOL_REACH),
            "Circle radius",
        );
        let height = param(
            "height",
            "m",
            robot.circle.height,
            reach,
            "Height of the circle's plane z = height",
        );
        let period = param(
            "period",
            "s",
            5.0,
            (MIN_PERIOD, 1e6),
            "Time for one revolution at full speed",
        );
        let ramp = param("ramp", "s", 0.0, (0.0, 1e6), "0 = start at full angular speed; > 0 = smooth speed-up over this time (0 or at least 1e-3 s)");
        let unit_range = (-1.0, 1.0);
        let orientation = [
            param(
                "orientation.w",
                "1",
                0.0,
                unit_range,
                "Constant TCP orientation quaternion, scalar part (normalised inside)",
            ),
            param(
                "orientation.x",
                "1",
                1.0,
                unit_range,
                "Constant TCP orientation quaternion, x",
            ),
            param(
                "orientation.y",
                "1",
                0.0,
                unit_range,
                "Constant TCP orientation quaternion, y",
            ),
            param(
                "orientation.z",
                "1",
                0.0,
                unit_range,
                "Constant TCP orientation quaternion, z",
            ),
        ];
        CircleParams {
            center,
            radius,
            height,
            period,
            ramp,
            orientation,
        }
    }

    /// The circle of the current values (the orientation normalised; the identity below norm
    /// 1e-12).
    pub fn circle(&self, v: &Values) -> Circle {
        let q = Quat::from_fn(|i, _| v.scalar(self.orientation[i]));
        let n = q.norm();
        Circle {
            center: [v.scalar(self.center[0]), v.scalar(self.center[1])],
            radius: v.scalar(self.radius),
            height: v.scalar(self.height),
            period: v.scalar(self.period),
            ramp: v.scalar(self.ramp),
            orientation: if n >= 1e-12 {
                q / n
            } else {
                Quat::new(1.0, 0.0, 0.0, 0.0)
            },
        }
    }

    /// [`crate::models::Model::check`]'s rule for the ramp.
    pub fn check(&self, v: &Values) -> Result<(), String> {
        // theta'' = (2 pi / period) s'(u) / ramp grows without bound as ramp -> 0+.
        let ramp = v.scalar(self.ramp);
        if ramp > 0.0 && ramp < MIN_PERIOD {
            return Err(format!("ramp = {ramp:e} s is neither 0 (no speed-up) nor at least {MIN_PERIOD:e} s (a shorter speed-up has no finite acceleration in double precision)"));
        }
        Ok(())
    }

    /// Whether the orientation quaternion is too small to normalise.
    pub fn degenerate_orientation(&self, v: &Values) -> bool {
        Quat::from_fn(|i, _| v.scalar(self.orientation[i])).norm() < 1e-12
    }
}

pub struct Layout {
    circle: CircleParams,
    pos: [Group; 3],
    quat: [Group; 4],
    twist: Group,
    accel: Group,
}

fn declared<A: Arm>() -> &'static (ModelInfo, Layout) {
    A::declarations().circle.get_or_init(|| {
        let robot = A::SPEC;

        let mut b = Builder::new(text::<A>("UR10e_CircleTrajectory"), text::<A>("Circular TCP reference path with constant orientation (momentum-observer experiment): pose, twist and its derivative"));
        let c = CircleParams::declare(&mut b, robot);
        let CircleParams { center, radius, height, period, ramp, orientation } = c;
        let path: Vec<Group> = [center[0], center[1], radius, height, period, ramp].to_vec();
        // z follows the height alone, x and y the whole path.
        let mut coord = |c: &str, deps: &[Group]| {
            b.output(c, Shape::Scalar).unit("m").desc(&format!("TCP position {c} in the base frame at the current time")).init_depends(deps).add()
        };
        let pos = [coord("x", &path), coord("y", &path), coord("z", &[height])];
        let quat = declare_quaternion(&mut b, &[], &[], &orientation);
        let twist = b.output("v", J6).units(twist_unit).desc("TCP twist [v; w] in the base frame").init_depends(&path).add();
        let accel = b.output("a", J6).units(accel_unit).desc("Time derivative of the twist").init_depends(&path).add();
        // No inputs and no states: nothing is a known of fmi2GetDirectionalDerivative (time is
        // not one), so the Jacobian is empty and trivially exact.
        b.exact_jacobian();
        let info = b.finish(text::<A>(&format!("{DOC}\n{}", clearances(robot))), text::<A>(EXAMPLE));
        (info, Layout { circle: c, pos, quat, twist, accel })
    })
}

const DOC: &str = r#"<p>The circular path of the momentum-observer experiment (seed 000, eq. 88):</p>
<pre>x = center.x + radius cos(theta),  y = center.y + radius sin(theta),  z = height
ramp = 0:  theta(t) = 2 pi (t - t_start) / period
ramp > 0:  theta'(t) = (2 pi / period) s((t - t_start) / ramp),  s(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1], 1 after</pre>
<p><code>t_start</code> is the start time of fmi2SetupExperiment. The orientation is constant; the
twist and its derivative have zero angular parts. With the defaults the path stays clear of every
singularity of the UR10e: all 8 IK branches exist along the whole circle; a master starts the plant
at the IK solution of the first pose with the joint velocity of the first twist.</p>"#;

/// What the robot's default circle keeps (its table's figures, checked by
/// `robot::family::tests::circle_defaults_keep_their_clearances`).
fn clearances(robot: &RobotSpec) -> String {
    let c = robot.circle;
    format!(
        "<p>Defaults for the {}: centre ({}, {}) m, radius {} m, height {} m. Along the whole circle all 8 IK branches exist; on the branch nearest the default <code>q_init</code> (branch 3, elbow up) |sin q3| &gt;= {}, |sin q5| = 1, |detJ| &gt;= {} m3, the elbow at least {} m above the base, and the wrist centre at least {} m outside the shoulder-singularity cylinder; the circle does not enclose the base axis.</p>",
        robot.name, c.center[0], c.center[1], c.radius, c.height, c.min_sin_q3, c.min_det, c.min_elbow_height, c.min_shoulder_clearance
    )
}

const EXAMPLE: &str = r#"from fmpy import simulate_fmu
res = simulate_fmu('UR10e_CircleTrajectory.fmu', stop_time=5.0, step_size=0.001, output=['x', 'y', 'v[1]', 'v[2]'])
print(res[-1])"#;

/// The shortest period and the shortest nonzero ramp (s): with them and a 2 m radius the TCP
/// accelerates at most about 1e8 m/s2, so every output stays finite.
const MIN_PERIOD: f64 = 1e-3;

#[derive(Clone, Copy, Debug)]
pub struct CircleTrajectory<A: Arm = Ur10e> {
    arm: PhantomData<A>,
    start_time: f64,
    time: f64,
}

impl<A: Arm> Model for CircleTrajectory<A> {
    const STEP_READS_OUTPUTS: bool = false;

    fn info() -> &'static ModelInfo {
        &declared::<A>().0
    }

    fn check(v: &Values) -> Result<(), String> {
        declared::<A>().1.circle.check(v)
    }

    fn new(_: &Values) -> Self {
        CircleTrajectory {
            arm: PhantomData,
            start_time: 0.0,
            time: 0.0,
        }
    }

    fn start(&mut self, v: &Values, log: &mut dyn Log, start_time: f64, final_call: bool) {
        *self = CircleTrajectory {
            arm: PhantomData,
            start_time,
            time: start_time,
        };
        if final_call && declared::<A>().1.circle.degenerate_orientation(v) {
            log.warning(&format!("{}: the orientation quaternion has norm below 1e-12; the identity orientation is used instead.", Self::info().identifier));
        }
    }

    fn evaluate(&mut self, v: &mut Values, _: &mut dyn Log) {
        let l = &declared::<A>().1;
        let s = l.circle.circle(v).sample(self.time - self.start_time);
        set_position(v, &l.pos, &s.position);
        set_quaternion(v, &l.quat, &s.orientation);
        v.set_vector(l.twist, &s.twist);
        v.set_vector(l.accel, &s.accel);
    }

    fn do_step(&mut self, _: &mut Values, t: f64, h: f64, _: &mut dyn Log) -> Result<(), String> {
        self.time = t + h;
        Ok(())
    }

    fn jacobian(&mut self, _: &Values, _: &mut Jacobian) -> Result<(), String> {
        Ok(())
    }

    fn set_time(&mut self, t: f64) {
        self.time = t;
    }

    fn save(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[self.start_time, self.time]);
    }

    fn load(&mut self, _: &Values, w: &[f64]) -> Option<()> {
        let [start_time, time] = w.try_into().ok()?;
        *self = CircleTrajectory {
            arm: PhantomData,
            start_time,
            time,
        };
        Some(())
    }
}
