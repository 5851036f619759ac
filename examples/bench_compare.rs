//! Our side of `bench/compare.sh`: the side-by-side comparison with Pinocchio, a classic
//! closed-form UR IK and MuJoCo (bench/reference_bench.cpp is the other side).
//!
//! cargo run --release --example bench_compare -- write DIR N
//!     writes DIR/model.txt (the parameter table every engine is built from: DH rows, link
//!     masses, centres of mass and inertia tensors in the link frames, gravity, all printed with
//!     round-trip precision), DIR/states.bin (N seeded random states q, qd, qdd, tau) and
//!     DIR/ours.bin (our results on the first CHECKED states, which the C++ side compares with
//!     its own: to 1e-12, and the derivatives to 1e-9 of each matrix's largest entry).
//! cargo run --release --example bench_compare -- time DIR
//!     times every operation once over the whole pool (after one warm-up sweep) and prints
//!     `op<TAB>ns per call`.
//!
//! Every call's result goes through `black_box`, so it is computed and stored as the C++ side
//! stores its results in `pinocchio::Data`.

use nalgebra::Vector6;
use std::hint::black_box;
use std::io::Write;
use std::time::Instant;
use ur10e_fmu::robot::dynamics::coriolis::coriolis_matrix;
use ur10e_fmu::robot::dynamics::crba::mass_matrix;
use ur10e_fmu::robot::dynamics::forward::forward_dynamics;
use ur10e_fmu::robot::dynamics::forward_derivatives::forward_dynamics_derivatives;
use ur10e_fmu::robot::dynamics::integrator::{rk4_substep, State};
use ur10e_fmu::robot::dynamics::rnea::{gravity_torque, rnea};
use ur10e_fmu::robot::dynamics::rnea_derivatives::rnea_derivatives;
use ur10e_fmu::robot::dynamics::DynModel;
use ur10e_fmu::robot::fk::{ChainFrames, Frame};
use ur10e_fmu::robot::ik;
use ur10e_fmu::robot::jacobian::TcpKinematics;

/// States whose results are cross-checked (the timing uses the whole pool).
const CHECKED: usize = 1000;
/// The RK4 substep of the comparison (MuJoCo's timestep on the C++ side).
const H: f64 = 1e-3;

struct Sample {
    q: Vector6<f64>,
    qd: Vector6<f64>,
    qdd: Vector6<f64>,
    tau: Vector6<f64>,
}

/// splitmix64, as in benches/robot.rs.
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
    fn vec(&mut self, a: f64) -> Vector6<f64> {
        Vector6::from_fn(|_, _| a * (2.0 * self.next() - 1.0))
    }
}

fn model() -> DynModel {
    DynModel::ur10e()
}

fn write_model(path: &str, m: &DynModel) {
    let mut s = String::new();
    s += "# UR10e parameter table written by examples/bench_compare.rs (the crate's own tables).\n";
    s += "# dh i d a alpha  (standard DH: Rz(q) Tz(d) Tx(a) Rx(alpha))\n";
    for (i, r) in m.robot.dh.rows.iter().enumerate() {
        s += &format!("dh {i} {:?} {:?} {:?}\n", r.d, r.a, r.alpha);
    }
    s += "# link i mass cx cy cz Ixx Ixy Ixz Iyx Iyy Iyz Izx Izy Izz  (link frame i, about the COM)\n";
    for (i, l) in m.links.iter().enumerate() {
        s += &format!(
            "link {i} {:?} {:?} {:?} {:?}",
            l.mass, l.com.x, l.com.y, l.com.z
        );
        for r in 0..3 {
            for c in 0..3 {
                s += &format!(" {:?}", l.inertia[(r, c)]);
            }
        }
        s += "\n";
    }
    s += &format!(
        "gravity {:?} {:?} {:?}\nh {:?}\n",
        m.gravity.x, m.gravity.y, m.gravity.z, H
    );
    std::fs::write(path, s).unwrap();
}

fn put(out: &mut Vec<u8>, xs: impl IntoIterator<Item = f64>) {
    for x in xs {
        out.extend_from_slice(&x.to_le_bytes());
    }
}

fn read_states(path: &str) -> Vec<Sample> {
    let bytes = std::fs::read(path).unwrap();
    let f: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    f.chunks_exact(24)
        .map(|c| Sample {
            q: Vector6::from_column_slice(&c[0..6]),
            qd: Vector6::from_column_slice(&c[6..12]),
            qdd: Vector6::from_column_slice(&c[12..18]),
            tau: Vector6::from_column_slice(&c[18..24]),
        })
        .collect()
}

fn write(dir: &str, n: usize) {
    let m = model();
    write_model(&format!("{dir}/model.txt"), &m);
    let mut rng = Rng(0x5eed_c0a1_e000_0011);
    let mut states = Vec::with_capacity(n * 24 * 8);
    let mut ours = Vec::new();
    let tool = Frame::identity();
    // The frames and the Jacobian come from the in-place forms that `time` times.
    let mut kin = TcpKinematics::new(m.dh(), &Vector6::zeros(), &tool);
    for k in 0..n {
        let q = rng.vec(std::f64::consts::PI);
        let qd = rng.vec(2.0);
        let qdd = rng.vec(5.0);
        let tau = rnea(&m, &q, &qd, &qdd);
        put(
            &mut states,
            q.iter().chain(&qd).chain(&qdd).chain(&tau).copied(),
        );
        if k >= CHECKED {
            continue;
        }
        // Per checked state: 6 link frames (R row-major, p), flange J (6x6 row-major), rnea, g,
        // M, C (row-major), qdd of forward dynamics, the RK4 substep (q, qd), IK (count, then
        // 8 solutions, zeros where invalid), then the derivatives (row-major): d tau/d q,
        // d tau/d qd of RNEA at (q, qd, qdd), d qdd/d q, d qdd/d qd, M^-1 of forward dynamics
        // at (q, qd, tau).
        kin.set(m.dh(), &q, &tool);
        for f in &kin.chain.frames[1..] {
            put(&mut ours, (0..9).map(|i| f.rot[(i / 3, i % 3)]));
            put(&mut ours, f.pos.iter().copied());
        }
        put(&mut ours, (0..36).map(|i| kin.jacobian[(i / 6, i % 6)]));
        put(&mut ours, rnea(&m, &q, &qd, &qdd).iter().copied());
        put(&mut ours, gravity_torque(&m, &q).iter().copied());
        let mm = mass_matrix(&m, &q);
        put(&mut ours, (0..36).map(|i| mm[(i / 6, i % 6)]));
        let c = coriolis_matrix(&m, &q, &qd);
        put(&mut ours, (0..36).map(|i| c[(i / 6, i % 6)]));
        put(
            &mut ours,
            forward_dynamics(&m, &q, &qd, &tau).unwrap().iter().copied(),
        );
        let next = rk4_substep(&m, &State { q, qd }, &tau, H).unwrap();
        put(&mut ours, next.q.iter().chain(&next.qd).copied());
        let sol = ik::solve(m.dh(), &kin.tcp, &tool, &q);
        put(&mut ours, [sol.count as f64]);
        for b in 0..8 {
            put(&mut ours, sol.q[b].iter().copied());
        }
        let rd = rnea_derivatives(&m, &q, &qd, &qdd);
        let fd = forward_dynamics_derivatives(&m, &q, &qd, &tau).unwrap();
        for mat in [rd.dtau_dq, rd.dtau_dqd, fd.dqdd_dq, fd.dqdd_dqd, fd.minv] {
            put(&mut ours, (0..36).map(|i| mat[(i / 6, i % 6)]));
        }
    }
    std::fs::write(format!("{dir}/states.bin"), states).unwrap();
    std::fs::write(format!("{dir}/ours.bin"), ours).unwrap();
}

/// ns per call of `f` over the pool, after one warm-up sweep.
fn sweep<R>(pool: &[Sample], mut f: impl FnMut(&Sample) -> R) -> f64 {
    if pool.is_empty() {
        return 0.0;
    }
    for s in pool {
        black_box(f(black_box(s)));
    }
    let t = Instant::now();
    for s in pool {
        black_box(f(black_box(s)));
    }
    t.elapsed().as_nanos() as f64 / pool.len() as f64
}

fn time(dir: &str, only: Option<&str>) {
    let m = model();
    let all = read_states(&format!("{dir}/states.bin"));
    // `time DIR OP` times OP alone (for callgrind: instructions per call = Ir / (2 N)).
    let pool = |op: &str| {
        if only.is_none_or(|o| o == op) {
            &all[..]
        } else {
            &all[..0]
        }
    };
    let tool = Frame::identity();
    // IK targets: the flange pose of each state (computed outside the timed loop).
    let targets: Vec<Frame> = all
        .iter()
        .map(|s| *ChainFrames::new(m.dh(), &s.q).flange())
        .collect();
    // FK and FK + Jacobian write into a workspace, as Pinocchio's do into its Data.
    let mut kin = TcpKinematics::new(m.dh(), &Vector6::zeros(), &tool);
    let mut chain = kin.chain;
    let mut k = 0;
    let rows: Vec<(&str, f64)> = vec![
        (
            "fk",
            sweep(pool("fk"), |s| {
                chain.set(m.dh(), &s.q);
                black_box(&chain);
            }),
        ),
        (
            "fk+jacobian",
            sweep(pool("fk+jacobian"), |s| {
                kin.set(m.dh(), &s.q, &tool);
                black_box(&kin);
            }),
        ),
        (
            "rnea",
            sweep(pool("rnea"), |s| rnea(&m, &s.q, &s.qd, &s.qdd)),
        ),
        (
            "gravity",
            sweep(pool("gravity"), |s| gravity_torque(&m, &s.q)),
        ),
        (
            "mass matrix",
            sweep(pool("mass matrix"), |s| mass_matrix(&m, &s.q)),
        ),
        (
            "coriolis matrix",
            sweep(pool("coriolis matrix"), |s| {
                coriolis_matrix(&m, &s.q, &s.qd)
            }),
        ),
        (
            "forward dynamics",
            sweep(pool("forward dynamics"), |s| {
                forward_dynamics(&m, &s.q, &s.qd, &s.tau)
            }),
        ),
        (
            "rnea derivatives",
            sweep(pool("rnea derivatives"), |s| {
                rnea_derivatives(&m, &s.q, &s.qd, &s.qdd)
            }),
        ),
        (
            "forward dynamics derivatives",
            sweep(pool("forward dynamics derivatives"), |s| {
                forward_dynamics_derivatives(&m, &s.q, &s.qd, &s.tau)
            }),
        ),
        (
            "ik",
            sweep(pool("ik"), |s| {
                let t = &targets[k % targets.len()];
                k += 1;
                ik::solve(m.dh(), t, &tool, &s.q)
            }),
        ),
        (
            "rk4 substep",
            sweep(pool("rk4 substep"), |s| {
                rk4_substep(&m, &State { q: s.q, qd: s.qd }, &s.tau, H)
            }),
        ),
    ];
    let mut out = std::io::stdout().lock();
    for (op, ns) in rows {
        if only.is_some_and(|o| o != op) {
            continue;
        }
        writeln!(out, "{op}\t{ns:.2}").unwrap();
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    match args.get(1).map(String::as_str) {
        Some("write") => write(&args[2], args[3].parse().unwrap()),
        Some("time") => time(&args[2], args.get(3).map(String::as_str)),
        _ => {
            eprintln!("usage: bench_compare write DIR N | time DIR [OP]");
            std::process::exit(2);
        }
    }
}
