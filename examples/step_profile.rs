//! A driver for `valgrind --tool=callgrind` (instruction counts do not depend on the machine's
//! load): `step_profile <FMU> <steps>` makes `steps` co-simulation steps of one FMU as
//! `benches/fmu_step.rs` times them (set the start inputs, fmi2DoStep 1 ms, get every Real
//! output; the plants with solver 1); `step_profile maths <steps>` does only the maths such a
//! step of UR10e_Dynamics must do (one RK4 substep, then `qdd` and `energy` at the new state),
//! on the same free fall (`step_profile maths <steps> check` also checks that it ends in the
//! FMU's state bit for bit). Per step: the difference of the counts of two step numbers.
//!
//! `cargo build --profile bench --example step_profile`, then
//! `valgrind --tool=callgrind target/release/examples/step_profile UR10e_Dynamics 5000`.

use nalgebra::Vector6;
use std::hint::black_box;
use ur10e_fmu::fmi::ffi::fmi2Status;
use ur10e_fmu::models::all_infos;
use ur10e_fmu::robot::dynamics::energy;
use ur10e_fmu::robot::dynamics::forward::DynTerms;
use ur10e_fmu::robot::dynamics::integrator::{advance, State};
use ur10e_fmu::robot::dynamics::DynModel;

#[path = "../tests/inproc/mod.rs"]
mod inproc;
use inproc::Session;

fn session(id: &str) -> Session {
    let info = all_infos()
        .into_iter()
        .find(|i| i.identifier == id)
        .unwrap_or_else(|| panic!("no FMU {id}"));
    if info.variables.iter().any(|v| v.name == "solver") {
        Session::start_with(info, None, &[], &[("solver", 1)])
    } else {
        Session::start(info)
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (what, steps) = (args[1].as_str(), args[2].parse::<usize>().unwrap());
    // Both runs start from the instance made here (home pose at rest, zero torque).
    let mut f = session("UR10e_Dynamics");
    f.get_outputs();
    let home = State {
        q: Vector6::from_column_slice(&f.out[..6]),
        qd: Vector6::from_column_slice(&f.out[6..12]),
    };
    if what == "maths" {
        let model = DynModel::ur10e();
        let tau = Vector6::zeros();
        let mut s = home;
        for _ in 0..steps {
            s = advance(&model, black_box(&s), &tau, 1e-3, 1e-3).unwrap();
            let b = model.bodies(&s.q);
            let qdd = DynTerms::new(&model, &b, &s.qd).acceleration(&tau).unwrap();
            black_box((qdd, energy::total_of(&model, &b, &s.qd)));
        }
        if args.get(3).is_some_and(|a| a == "check") {
            for _ in 0..steps {
                f.step(1e-3);
            }
            f.get_outputs();
            assert_eq!(&f.out[..6], s.q.as_slice(), "the maths left the FMU's path");
        }
        println!("maths of {steps} UR10e_Dynamics steps: q[2] = {}", s.q[1]);
    } else {
        let mut f = session(what);
        for _ in 0..steps {
            f.set_start_inputs();
            assert_eq!(f.step(1e-3), fmi2Status::fmi2OK);
            f.get_outputs();
        }
        println!("{steps} steps of {what}: out[1] = {:?}", f.out.get(1));
    }
}
