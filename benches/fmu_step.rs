//! Time of one co-simulation step of each FMU through the fmi2 functions (in-process, the same
//! code the C ABI runs): set the inputs, fmi2DoStep, get all outputs, as a master does.
//!
//! And the plants (UR10e_Dynamics, UR10e) with each solver on the motion of the collision
//! experiment (examples/circle_experiment.py): the torques of that closed loop (circle ->
//! IK -> computed torque -> UR10e, a 20 N.m push on joint 2 from 2.0 s to 2.5 s), recorded once
//! in-process and replayed step by step, with the substeps per communication step.

use criterion::{criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};
use ur10e_fmu::fmi::exports::{fmi2FreeFMUstate, fmi2GetFMUstate, fmi2GetInteger, fmi2SetFMUstate};
use ur10e_fmu::fmi::ffi::{fmi2FMUstate, fmi2Status};
use ur10e_fmu::models::all_infos;

#[path = "../tests/inproc/mod.rs"]
mod inproc;
use inproc::experiment::{info, record_experiment, H};
use inproc::Session;

/// Steps of one timed run: the first second of the motion, started again from the state after
/// initialization (restored untimed), so that every figure is of the same states however many
/// iterations criterion asks for (as `examples/step_profile.rs`, which also times the bare
/// maths of a UR10e_Dynamics step on them).
const RUN: u64 = 1000;

/// Time `iters` calls of `step`, in runs of [`RUN`] after an untimed `restart` each.
fn timed_runs(iters: u64, mut restart: impl FnMut(), mut step: impl FnMut()) -> Duration {
    let mut took = Duration::ZERO;
    let mut left = iters;
    while left > 0 {
        restart();
        let n = left.min(RUN);
        let clock = Instant::now();
        for _ in 0..n {
            step();
        }
        took += clock.elapsed();
        left -= n;
    }
    took
}

fn bench(c: &mut Criterion) {
    for info in all_infos() {
        // The plants hold zero torque here: a free fall from the home pose; timed with solver 1
        // (one RK4 substep), solver 0 is timed on the experiment below.
        let plant = info.variables.iter().any(|v| v.name == "solver");
        let mut f = Session::start_rk4(info);
        let mut start: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe { fmi2GetFMUstate(f.c, &mut start) },
            fmi2Status::fmi2OK
        );
        let c_ = f.c;
        c.bench_function(
            &format!(
                "{} step (set inputs, doStep 1 ms, get outputs){}",
                info.identifier,
                if plant { ", solver 1" } else { "" }
            ),
            |b| {
                b.iter_custom(|iters| {
                    let t = std::cell::Cell::new(0.0);
                    timed_runs(
                        iters,
                        || {
                            assert_eq!(unsafe { fmi2SetFMUstate(c_, start) }, fmi2Status::fmi2OK);
                            t.set(0.0);
                        },
                        || {
                            f.t = t.get();
                            f.set_start_inputs();
                            assert_eq!(f.step(1e-3), fmi2Status::fmi2OK);
                            f.get_outputs();
                            t.set(f.t);
                        },
                    )
                })
            },
        );
        assert_eq!(
            unsafe { fmi2FreeFMUstate(f.c, &mut start) },
            fmi2Status::fmi2OK
        );
    }
}

fn solver_steps(f: &Session) -> i32 {
    let vr = f
        .info
        .variables
        .iter()
        .find(|v| v.name == "solver_steps")
        .unwrap()
        .vr;
    let mut n = 0;
    assert_eq!(
        unsafe { fmi2GetInteger(f.c, &vr, 1, &mut n) },
        fmi2Status::fmi2OK
    );
    n
}

fn experiment(c: &mut Criterion) {
    let (start, inputs) = record_experiment();
    let start_ref: Vec<(&str, f64)> = start.iter().map(|(n, x)| (n.as_str(), *x)).collect();
    for id in ["UR10e_Dynamics", "UR10e"] {
        for solver in [0, 1] {
            let mut f = Session::start_with(info(id), None, &start_ref, &[("solver", solver)]);
            // Substeps over the whole experiment.
            let mut st: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut st) }, fmi2Status::fmi2OK);
            let (mut total, mut most) = (0i64, 0);
            for u in &inputs {
                assert_eq!(f.set_inputs(u), fmi2Status::fmi2OK);
                assert_eq!(f.step(H), fmi2Status::fmi2OK);
                let n = solver_steps(&f);
                total += n as i64;
                most = most.max(n);
            }
            eprintln!(
                "{id} solver {solver} on the collision experiment: {:.4} substeps per 1 ms step (max {most}, {total} in 5000 steps)",
                total as f64 / inputs.len() as f64
            );
            c.bench_function(
                &format!("{id} solver {solver}: step of the collision experiment (set inputs, doStep 1 ms, get outputs)"),
                |b| {
                    b.iter_custom(|iters| {
                        let mut took = Duration::ZERO;
                        let mut k = inputs.len();
                        for _ in 0..iters {
                            if k == inputs.len() {
                                assert_eq!(unsafe { fmi2SetFMUstate(f.c, st) }, fmi2Status::fmi2OK);
                                f.t = 0.0;
                                k = 0;
                            }
                            let clock = Instant::now();
                            f.set_inputs(&inputs[k]);
                            assert_eq!(f.step(H), fmi2Status::fmi2OK);
                            f.get_outputs();
                            took += clock.elapsed();
                            k += 1;
                        }
                        took
                    })
                },
            );
            assert_eq!(
                unsafe { fmi2FreeFMUstate(f.c, &mut st) },
                fmi2Status::fmi2OK
            );
        }
    }
}

criterion_group!(benches, bench, experiment);
criterion_main!(benches);
