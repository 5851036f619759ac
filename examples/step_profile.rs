//! The co-simulation steps of `benches/fmu_step.rs` (set the start inputs, fmi2DoStep 1 ms, get
//! every Real output; the plants with solver 1, free fall from the home pose) and the bare maths
//! of a UR10e_Dynamics step: one RK4 substep, then `qdd` and `energy` at its end (`q`, `qd` are
//! the state itself). The FMI layer's overhead is the step minus these maths.
//!
//! - `step_profile <FMU> <steps>`: `steps` steps of one FMU, and `step_profile maths <steps>`
//!   the maths alone on the same free fall (`... check` also checks that they end in the FMU's
//!   state bit for bit): for `valgrind --tool=callgrind` (instruction counts do not depend on
//!   the machine's load); per step, the difference of the counts of two step numbers.
//! - `step_profile time`: the fastest of 50 runs of 1000 steps from the initialized state, per
//!   step, for every FMU and the maths (pin it: `taskset -c 1`). The fastest run is what the
//!   code costs; the median of a loaded machine adds its load.
//!
//! `cargo build --profile bench --example step_profile`; the binary is
//! `target/release/examples/step_profile`.

use nalgebra::Vector6;
use std::hint::black_box;
use std::time::Instant;
use ur10e_fmu::fmi::exports::{fmi2FreeFMUstate, fmi2GetFMUstate, fmi2SetFMUstate};
use ur10e_fmu::fmi::ffi::{fmi2FMUstate, fmi2Status};
use ur10e_fmu::models::all_infos;
use ur10e_fmu::robot::dynamics::energy;
use ur10e_fmu::robot::dynamics::forward::DynTerms;
use ur10e_fmu::robot::dynamics::integrator::{advance, State};
use ur10e_fmu::robot::dynamics::DynModel;

#[path = "../tests/inproc/mod.rs"]
mod inproc;
use inproc::experiment::info;
use inproc::Session;

fn session(id: &str) -> Session {
    Session::start_rk4(info(id))
}

fn fmu_step(f: &mut Session) {
    f.set_start_inputs();
    assert_eq!(f.step(1e-3), fmi2Status::fmi2OK);
    f.get_outputs();
}

/// The maths of one UR10e_Dynamics step from `s` under zero torque.
#[inline]
fn maths_step(model: &DynModel, s: &State) -> State {
    let tau = Vector6::zeros();
    let next = advance(model, black_box(s), &tau, 1e-3, 1e-3).unwrap();
    let qdd = DynTerms::new(model, &next.q, &next.qd).acceleration(&tau);
    black_box((qdd, energy::total(model, &next.q, &next.qd)));
    next
}

/// The fastest of 50 runs of 1000 calls of `step` after `restart`, per call (ns).
fn fastest(mut restart: impl FnMut(), mut step: impl FnMut()) -> f64 {
    (0..50)
        .map(|_| {
            restart();
            let clock = Instant::now();
            for _ in 0..1000 {
                step();
            }
            clock.elapsed().as_secs_f64() * 1e6
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model = DynModel::ur10e();
    // Both start from the state of an initialized UR10e_Dynamics (home pose at rest).
    let mut f = session("UR10e_Dynamics");
    f.get_outputs();
    let home = State {
        q: Vector6::from_column_slice(&f.out[..6]),
        qd: Vector6::from_column_slice(&f.out[6..12]),
    };
    if args[1] == "time" {
        for info in all_infos() {
            let mut f = session(info.identifier);
            let mut start: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(
                unsafe { fmi2GetFMUstate(f.c, &mut start) },
                fmi2Status::fmi2OK
            );
            let c = f.c;
            let t = std::cell::Cell::new(0.0);
            let ns = fastest(
                || {
                    assert_eq!(unsafe { fmi2SetFMUstate(c, start) }, fmi2Status::fmi2OK);
                    t.set(0.0);
                },
                || {
                    f.t = t.get();
                    fmu_step(&mut f);
                    t.set(f.t);
                },
            );
            println!("{:<24} {ns:7.0} ns", info.identifier);
            assert_eq!(
                unsafe { fmi2FreeFMUstate(f.c, &mut start) },
                fmi2Status::fmi2OK
            );
        }
        let s = std::cell::Cell::new(home);
        let ns = fastest(|| s.set(home), || s.set(maths_step(&model, &s.get())));
        println!("{:<24} {ns:7.0} ns", "maths of a Dynamics step");
        return;
    }
    let steps = args[2].parse::<usize>().unwrap();
    if args[1] == "maths" {
        let mut s = home;
        for _ in 0..steps {
            s = maths_step(&model, &s);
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
        let mut f = session(&args[1]);
        for _ in 0..steps {
            fmu_step(&mut f);
        }
        println!("{steps} steps of {}: out[1] = {:?}", args[1], f.out.get(1));
    }
}
