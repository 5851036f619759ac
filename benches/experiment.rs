//! The whole collision experiment natively: UR10e_CollisionExperiment (src/models/experiment.rs),
//! 5 s simulated in one fmi2DoStep through the crate's fmi2 functions (in-process, the code the
//! C ABI runs), with the document's push (20 N.m on joint 2 from 2.0 s to 2.5 s); and the same
//! 5 s in 5000 steps of 1 ms (a master reading every point). Each timed run starts from a fresh
//! instance, initialised untimed. Each is timed twice: by the wall clock, and by the CPU time of
//! the calling thread (`CLOCK_THREAD_CPUTIME_ID`), which the load of a shared machine does not
//! inflate. The Python side of the comparison (the fmucontainer product and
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

/// The CPU time of this thread.
fn thread_cpu() -> Duration {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    assert_eq!(
        unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) },
        0
    );
    Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32)
}

fn timed(iters: u64, steps: u32, cpu: bool) -> Duration {
    let mut took = Duration::ZERO;
    for _ in 0..iters {
        let mut s = session();
        let h = STOP / steps as f64;
        let (clock, cpu0) = (Instant::now(), thread_cpu());
        for _ in 0..steps {
            assert_eq!(s.step(h), fmi2Status::fmi2OK);
        }
        took += if cpu {
            thread_cpu() - cpu0
        } else {
            clock.elapsed()
        };
    }
    took
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("UR10e_CollisionExperiment");
    g.sample_size(10);
    for (what, cpu) in [("wall", false), ("thread CPU", true)] {
        g.bench_function(format!("5 s in one fmi2DoStep, {what}"), |b| {
            b.iter_custom(|n| timed(n, 1, cpu))
        });
        g.bench_function(format!("5 s in 5000 fmi2DoStep of 1 ms, {what}"), |b| {
            b.iter_custom(|n| timed(n, 5000, cpu))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
