//! The whole collision experiment natively: UR10e_CollisionExperiment (src/models/experiment.rs),
//! 5 s simulated in one fmi2DoStep through the crate's fmi2 functions (in-process, the code the
//! C ABI runs), with the document's push (20 N.m on joint 2 from 2.0 s to 2.5 s); and the same
//! 5 s in 5000 steps of 1 ms (a master reading every point). Each timed run starts from a fresh
//! instance, initialised untimed. The Python side of the comparison (the fmucontainer product and
//! the fmpy-driven chain, same session) is examples/experiment_bench.py.

use criterion::{criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};
use ur10e_fmu::fmi::ffi::fmi2Status;
use ur10e_fmu::models::all_infos;

#[path = "../tests/inproc/mod.rs"]
mod inproc;
use inproc::Session;

const STOP: f64 = 5.0;

fn session() -> Session {
    let info = all_infos()
        .into_iter()
        .find(|i| i.identifier == "UR10e_CollisionExperiment")
        .expect("the experiment is built");
    Session::start_with(
        info,
        None,
        &[("contact.magnitude", 20.0)],
        &[("contact.joint", 2)],
    )
}

fn timed(iters: u64, steps: u32) -> Duration {
    let mut took = Duration::ZERO;
    for _ in 0..iters {
        let mut s = session();
        let h = STOP / steps as f64;
        let clock = Instant::now();
        for _ in 0..steps {
            assert_eq!(s.step(h), fmi2Status::fmi2OK);
        }
        took += clock.elapsed();
    }
    took
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("UR10e_CollisionExperiment");
    g.sample_size(10);
    g.bench_function("5 s in one fmi2DoStep", |b| b.iter_custom(|n| timed(n, 1)));
    g.bench_function("5 s in 5000 fmi2DoStep of 1 ms", |b| {
        b.iter_custom(|n| timed(n, 5000))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
