//! Speed of the robot maths, per call, on a fixed pool of random states.
//!
//! Every bench cycles through the same 1024 states (seeded, identical on every run): with one
//! repeated state the branch predictor learns the paths of the trigonometry and flatters the
//! figures (glibc's sincos costs about 16 ns on random arguments, 8 on a repeated one). The one
//! fixed-state bench is labelled as such. Criterion's figure is the time of one call (the
//! iteration advances to the next state of the pool).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::Vector6;
use ur10e_fmu::robot::dynamics::coriolis::coriolis_matrix;
use ur10e_fmu::robot::dynamics::crba::mass_matrix;
use ur10e_fmu::robot::dynamics::forward::forward_dynamics;
use ur10e_fmu::robot::dynamics::integrator::{rk4_substep, State};
use ur10e_fmu::robot::dynamics::rnea::{gravity_torque, rnea};
use ur10e_fmu::robot::dynamics::DynModel;
use ur10e_fmu::robot::fk::{ChainFrames, Frame};
use ur10e_fmu::robot::ik;
use ur10e_fmu::robot::jacobian::TcpKinematics;
use ur10e_fmu::robot::observer::MomentumObserver;
use ur10e_fmu::robot::params::DhTable;

const POOL: usize = 1024;

/// splitmix64: a fixed seed gives the same pool on every run and machine.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [-a, a].
    fn sym(&mut self, a: f64) -> f64 {
        a * (2.0 * self.next() - 1.0)
    }
    fn vec(&mut self, a: f64) -> Vector6<f64> {
        Vector6::from_fn(|_, _| self.sym(a))
    }
}

struct Sample {
    q: Vector6<f64>,
    qd: Vector6<f64>,
    qdd: Vector6<f64>,
    tau: Vector6<f64>,
    target: Frame,
}

fn pool(dh: &DhTable, model: &DynModel) -> Vec<Sample> {
    let mut rng = Rng(0x5eed_0f10_e000_0001);
    let tool = Frame::identity();
    (0..POOL)
        .map(|_| {
            let q = rng.vec(std::f64::consts::PI);
            let qd = rng.vec(2.0);
            let qdd = rng.vec(5.0);
            let tau = rnea(model, &q, &qd, &qdd);
            let target = TcpKinematics::new(dh, &q, &tool).tcp;
            Sample {
                q,
                qd,
                qdd,
                tau,
                target,
            }
        })
        .collect()
}

/// `f` on the pool's states in turn.
fn cycle<'a, R>(
    c: &mut Criterion,
    name: &str,
    pool: &'a [Sample],
    mut f: impl FnMut(&'a Sample) -> R,
) {
    let mut i = 0;
    c.bench_function(name, |b| {
        b.iter(|| {
            let s = &pool[i];
            i = (i + 1) % POOL;
            f(black_box(s))
        })
    });
}

fn bench(c: &mut Criterion) {
    let dh = DhTable::ur10e();
    let model = DynModel::ur10e();
    let tool = Frame::identity();
    let p = pool(&dh, &model);

    cycle(c, "fk (all frames)", &p, |s| ChainFrames::new(&dh, &s.q));
    let fixed = p[0].q;
    c.bench_function("fk (all frames), fixed state", |b| {
        b.iter(|| ChainFrames::new(&dh, black_box(&fixed)))
    });
    cycle(c, "fk + jacobian", &p, |s| {
        TcpKinematics::new(&dh, &s.q, &tool)
    });
    // The in-place forms (a workspace, as bench/compare.sh times them against Pinocchio's Data).
    let mut kin = TcpKinematics::new(&dh, &p[0].q, &tool);
    let mut chain = kin.chain;
    cycle(c, "fk (all frames), in place", &p, |s| {
        chain.set(&dh, &s.q);
        black_box(&chain);
    });
    cycle(c, "fk + jacobian, in place", &p, |s| {
        kin.set(&dh, &s.q, &tool);
        black_box(&kin);
    });
    cycle(c, "ik (all 8 solutions, verified)", &p, |s| {
        ik::solve(&dh, &s.target, &tool, &s.q)
    });
    cycle(c, "rnea", &p, |s| rnea(&model, &s.q, &s.qd, &s.qdd));
    cycle(c, "gravity", &p, |s| gravity_torque(&model, &s.q));
    cycle(c, "mass matrix (crba)", &p, |s| mass_matrix(&model, &s.q));
    cycle(c, "coriolis matrix", &p, |s| {
        coriolis_matrix(&model, &s.q, &s.qd)
    });
    cycle(c, "forward dynamics", &p, |s| {
        forward_dynamics(&model, &s.q, &s.qd, &s.tau)
    });
    cycle(c, "rk4 substep", &p, |s| {
        rk4_substep(&model, &State { q: s.q, qd: s.qd }, &s.tau, 1e-3)
    });
    let obs = MomentumObserver::start(&model, Vector6::repeat(50.0), &p[0].q, &p[0].qd);
    cycle(c, "observer step (evaluate + commit)", &p, |s| {
        let mut o = obs;
        let now = o.evaluate(&model, &s.q, &s.qd);
        o.commit_step(&now, &s.tau, 1e-3);
        o
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
