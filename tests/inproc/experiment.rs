//! The collision experiment of examples/circle_experiment.py in-process: circle -> IK ->
//! computed torque -> UR10e, a 20 N.m push on joint 2 from 2.0 s to 2.5 s, 5 s at 1 ms.

use super::Session;
use ur10e_fmu::fmi::ffi::fmi2Status;
use ur10e_fmu::models::all_infos;
use ur10e_fmu::models::variables::ModelInfo;

pub const H: f64 = 1e-3;

pub fn info(id: &str) -> &'static ModelInfo {
    all_infos()
        .into_iter()
        .find(|i| i.identifier == id)
        .unwrap_or_else(|| panic!("no FMU {id}"))
}

fn names(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}

fn pose_twist_acc() -> Vec<String> {
    let mut v: Vec<String> = ["x", "y", "z", "quat.w", "quat.x", "quat.y", "quat.z"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    v.extend(names("v", 6));
    v.extend(names("a", 6));
    v
}

/// Output values of `f` by name (after `get_outputs`).
fn out(f: &Session, wanted: &[String]) -> Vec<f64> {
    wanted
        .iter()
        .map(|n| {
            let vr = f.info.variables.iter().find(|v| &v.name == n).unwrap().vr;
            f.out[f.outputs.iter().position(|&o| o == vr).unwrap()]
        })
        .collect()
}

/// Set the Real inputs of `f` given by name (the others keep their start values).
fn set(f: &mut Session, named: &[(String, f64)]) {
    let mut u = f.starts.clone();
    for (n, x) in named {
        let vr = f.info.variables.iter().find(|v| &v.name == n).unwrap().vr;
        u[f.inputs.iter().position(|&i| i == vr).unwrap()] = *x;
    }
    assert_eq!(f.set_inputs(&u), fmi2Status::fmi2OK);
}

fn zip(n: &[String], x: &[f64]) -> Vec<(String, f64)> {
    n.iter().cloned().zip(x.iter().copied()).collect()
}

/// The collision experiment's closed loop, 5 s at 1 ms: the plant's start state and the
/// inputs `[tau; tau_ext]` it received at every step.
pub fn record_experiment() -> (Vec<(String, f64)>, Vec<[f64; 12]>) {
    let pta = pose_twist_acc();
    let mut traj = Session::start(info("UR10e_CircleTrajectory"));
    assert_eq!(traj.get_outputs(), fmi2Status::fmi2OK);
    let first = zip(&pta, &out(&traj, &pta));
    let first_ref: Vec<(&str, f64)> = first.iter().map(|(n, x)| (n.as_str(), *x)).collect();
    let mut ik = Session::start_with(info("UR10e_IK"), None, &first_ref, &[]);
    assert_eq!(ik.get_outputs(), fmi2Status::fmi2OK);
    let (qn, qdn) = (names("q", 6), names("qd", 6));
    let mut start = zip(&names("q0", 6), &out(&ik, &qn));
    start.extend(zip(&names("qd0", 6), &out(&ik, &qdn)));
    let start_ref: Vec<(&str, f64)> = start.iter().map(|(n, x)| (n.as_str(), *x)).collect();
    let mut robot = Session::start_with(info("UR10e"), None, &start_ref, &[]);
    let mut ctl = Session::start(info("UR10e_ComputedTorque"));
    let desired_names: Vec<String> = [names("q", 6), names("qd", 6), names("qdd", 6)].concat();
    let ctl_names: Vec<String> = [
        names("q_d", 6),
        names("qd_d", 6),
        names("qdd_d", 6),
        names("q", 6),
        names("qd", 6),
    ]
    .concat();
    let (taun, extn) = (names("tau", 6), names("tau_ext", 6));
    let mut inputs = Vec::new();
    for k in 0..5000 {
        let t = k as f64 * H;
        assert_eq!(traj.get_outputs(), fmi2Status::fmi2OK);
        let r = out(&traj, &pta);
        set(&mut ik, &zip(&pta, &r));
        assert_eq!(ik.get_outputs(), fmi2Status::fmi2OK);
        let mut x = out(&ik, &desired_names);
        assert_eq!(robot.get_outputs(), fmi2Status::fmi2OK);
        x.extend(out(&robot, &[qn.clone(), qdn.clone()].concat()));
        set(&mut ctl, &zip(&ctl_names, &x));
        assert_eq!(ctl.get_outputs(), fmi2Status::fmi2OK);
        let tau = out(&ctl, &taun);
        let mut u = [0.0; 12];
        u[..6].copy_from_slice(&tau);
        if (2.0..2.5).contains(&t) {
            u[7] = 20.0;
        }
        let mut named = zip(&taun, &u[..6]);
        named.extend(zip(&extn, &u[6..]));
        set(&mut robot, &named);
        inputs.push(u);
        for f in [&mut traj, &mut ik, &mut ctl, &mut robot] {
            assert_eq!(f.step(H), fmi2Status::fmi2OK);
        }
    }
    (start, inputs)
}
