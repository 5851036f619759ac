//! The plants' integrators through the fmi2 functions (in-process): solver 1 (fixed RK4) gives
//! exactly the bits it gave before the error-controlled solver existed.

mod inproc;

use inproc::Session;
use sha2::{Digest, Sha256};
use ur10e_fmu::fmi::ffi::fmi2Status::fmi2OK as OK;
use ur10e_fmu::models::all_infos;
use ur10e_fmu::models::variables::ModelInfo;
use ur10e_fmu::robot::math;

fn info(id: &str) -> &'static ModelInfo {
    all_infos()
        .into_iter()
        .find(|i| i.identifier == id)
        .unwrap()
}

/// Torques of the golden runs: strong sinusoids on every joint and a push on joint 2.
fn golden_inputs(t: f64) -> [f64; 12] {
    let amp = [60.0, 150.0, 80.0, 20.0, 15.0, 10.0];
    let mut u = [0.0; 12];
    for j in 0..6 {
        u[j] = amp[j] * math::sin(7.0 * t + 1.3 * j as f64);
    }
    if (0.2..0.35).contains(&t) {
        u[7] = 25.0;
    }
    u
}

/// SHA-256 of every Real output after every step of a 0.6 s run with communication steps
/// cycling through 1 ms, 2.5 ms (3 substeps at the default `step_max`) and 0.7 ms.
fn digest(id: &str, reals: &[(&str, f64)], integers: &[(&str, i32)]) -> String {
    let mut f = Session::start_with(info(id), None, reals, integers);
    let mut hash = Sha256::new();
    let steps = [1e-3, 2.5e-3, 0.7e-3];
    let mut k = 0;
    while f.t < 0.6 {
        let u = golden_inputs(f.t);
        assert_eq!(f.set_inputs(&u), OK);
        assert_eq!(f.step(steps[k % 3]), OK, "{id}: step {k}");
        assert_eq!(f.get_outputs(), OK);
        for x in &f.out {
            hash.update(x.to_bits().to_le_bytes());
        }
        k += 1;
    }
    hash.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

/// Golden digests of the fixed-RK4 plant, first computed before the error-controlled solver was
/// added (commit 92b103c) and recomputed whenever the dynamics' rounding changed on purpose
/// (Newton-Euler and CRBA in joint frames, the Coriolis matrix by fewer products, the L D L^T
/// solve): solver 1 must reproduce them bit for bit.
#[test]
fn solver_1_is_the_fixed_rk4_of_before_bit_for_bit() {
    let loaded: &[(&str, f64)] = &[
        ("step_max", 4e-4),
        ("friction.viscous[2]", 3.0),
        ("friction.coulomb[3]", 2.0),
        ("payload.mass", 2.5),
        ("payload.com[3]", 0.05),
    ];
    type Case<'a> = (&'a str, &'a [(&'a str, f64)], &'a str);
    let cases: [Case; 3] = [
        (
            "UR10e_Dynamics",
            &[],
            "9875b5607381aadf315dfe61612237ebc463a5d279418b0d6e89080f941d2961",
        ),
        (
            "UR10e_Dynamics",
            loaded,
            "7f1936c997b3ce66bbcf9b523244c6b4335806cc69ce32dd7d90345fe6565bbc",
        ),
        (
            "UR10e",
            &[],
            "b2cf3a2f4dec18941ddba5d02040c6c805164d57f21076325bfdd448f1a275b9",
        ),
    ];
    let mut failed = Vec::new();
    for (id, reals, want) in cases {
        let got = digest(id, reals, &[("solver", 1)]);
        if got != want {
            failed.push(format!("{id} {reals:?}: {got}"));
        }
    }
    assert!(failed.is_empty(), "digests differ:\n{}", failed.join("\n"));
}

// ---------------------------------------------------------------------------------------------
// Solver 0 (error-controlled) through the fmi2 functions.

use nalgebra::Vector6;
use ur10e_fmu::fmi::exports::{
    fmi2DeSerializeFMUstate, fmi2FreeFMUstate, fmi2GetFMUstate, fmi2GetInteger,
    fmi2SerializeFMUstate, fmi2SerializedFMUstateSize, fmi2SetFMUstate,
};
use ur10e_fmu::fmi::ffi::fmi2FMUstate;
use ur10e_fmu::robot::dynamics::integrator::{self, State};
use ur10e_fmu::robot::dynamics::rnea::gravity_torque;
use ur10e_fmu::robot::dynamics::DynModel;
use ur10e_fmu::robot::params::Q_HOME;

const H: f64 = 1e-3;
const T_END: f64 = 1.0;

/// The two accuracy scenarios over 1 s from the home pose at rest: the free fall (no torque),
/// and strong sinusoidal torques on top of gravity compensation (the master's torque law,
/// sampled at each communication point from the plant's state), which drive the joints to
/// 5..100 rad/s (the light wrists fastest) while the motion stays regular (a reference at
/// 2e-6 s agrees with the one at 1e-6 s to 1e-10 rad).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Scenario {
    FreeFall,
    Sinusoids,
}

fn torque(sc: Scenario, model: &DynModel, t: f64, q: &Vector6<f64>) -> Vector6<f64> {
    match sc {
        Scenario::FreeFall => Vector6::zeros(),
        Scenario::Sinusoids => {
            let amp = [60.0, 120.0, 60.0, 1.0, 1.0, 0.05];
            let w = [9.0, 7.0, 11.0, 13.0, 15.0, 17.0];
            gravity_torque(model, q)
                + Vector6::from_fn(|j, _| amp[j] * math::sin(w[j] * t + 0.7 * j as f64))
        }
    }
}

/// Fixed RK4 with substeps `sub` (the robot layer's own integrator), the torque law sampled
/// every `H`: the angles at every communication point.
fn reference(sc: Scenario, sub: f64) -> Vec<Vector6<f64>> {
    let model = DynModel::ur10e();
    let mut s = State {
        q: Vector6::from(Q_HOME),
        qd: Vector6::zeros(),
    };
    let n = (T_END / H).round() as usize;
    let mut out = vec![s.q];
    for k in 0..n {
        let tau = torque(sc, &model, k as f64 * H, &s.q);
        s = integrator::advance(&model, &s, &tau, H, sub).unwrap();
        out.push(s.q);
    }
    out
}

/// The references, computed once: RK4 at 1e-6 s, checked against RK4 at 2e-6 s.
fn converged(sc: Scenario) -> &'static Vec<Vector6<f64>> {
    use std::sync::OnceLock;
    static FALL: OnceLock<Vec<Vector6<f64>>> = OnceLock::new();
    static SINE: OnceLock<Vec<Vector6<f64>>> = OnceLock::new();
    let cell = if sc == Scenario::FreeFall {
        &FALL
    } else {
        &SINE
    };
    cell.get_or_init(|| {
        let fine = reference(sc, 1e-6);
        let coarse = reference(sc, 2e-6);
        let d = max_diff(&fine, &coarse);
        eprintln!("{sc:?}: reference RK4 1e-6 s vs 2e-6 s: {d:.1e} rad");
        assert!(d < 1e-10, "{sc:?}: reference not converged ({d:e})");
        fine
    })
}

fn max_diff(a: &[Vector6<f64>], b: &[Vector6<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs().max())
        .fold(0.0, f64::max)
}

const Q: std::ops::Range<usize> = 0..6;
const QD: std::ops::Range<usize> = 6..12;

/// The Real outputs of the plants start with q[6], qd[6].
fn q_of(f: &Session) -> Vector6<f64> {
    Vector6::from_column_slice(&f.out[Q])
}

fn integer(f: &Session, name: &str) -> i32 {
    let vr = f.info.variables.iter().find(|v| v.name == name).unwrap().vr;
    let mut x = 0;
    assert_eq!(unsafe { fmi2GetInteger(f.c, &vr, 1, &mut x) }, OK);
    x
}

/// Run `id` over the scenario at 1 ms steps: the angles at every point and the substeps.
fn run_fmu(
    id: &str,
    sc: Scenario,
    tolerance: Option<f64>,
    integers: &[(&str, i32)],
) -> (Vec<Vector6<f64>>, u64) {
    let model = DynModel::ur10e();
    let mut f = Session::start_with(info(id), tolerance, &[], integers);
    assert_eq!(f.get_outputs(), OK);
    let mut qs = vec![q_of(&f)];
    let mut substeps = 0u64;
    let n = (T_END / H).round() as usize;
    for k in 0..n {
        let mut u = [0.0; 12];
        let tau = torque(sc, &model, k as f64 * H, &q_of(&f));
        u[..6].copy_from_slice(tau.as_slice());
        assert_eq!(f.set_inputs(&u), OK);
        assert_eq!(f.step(H), OK, "{id} {sc:?}: step {k}");
        assert_eq!(f.get_outputs(), OK);
        substeps += integer(&f, "solver_steps") as u64;
        qs.push(q_of(&f));
    }
    (qs, substeps)
}

#[test]
fn defaults_are_within_1e6_rad_of_a_converged_reference() {
    for sc in [Scenario::FreeFall, Scenario::Sinusoids] {
        let r = converged(sc);
        for id in ["UR10e_Dynamics", "UR10e"] {
            // The parameter's default (no master tolerance) and fmpy's way (the
            // DefaultExperiment tolerance passed to fmi2SetupExperiment) are the same run.
            let (q0, n0) = run_fmu(id, sc, None, &[]);
            let (q0m, _) = run_fmu(id, sc, Some(1e-8), &[]);
            assert!(
                q0 == q0m,
                "{id} {sc:?}: master tolerance 1e-8 = parameter 1e-8"
            );
            let (q1, n1) = run_fmu(id, sc, None, &[("solver", 1)]);
            let (e0, e1) = (max_diff(&q0, r), max_diff(&q1, r));
            eprintln!(
                "{id} {sc:?}: max |q - q_ref| over 1 s: solver 0 {e0:.2e} rad ({:.3} substeps/step), solver 1 {e1:.2e} rad ({:.3}): {:.0}x",
                n0 as f64 / 1000.0,
                n1 as f64 / 1000.0,
                e1 / e0
            );
            assert!(e0 < 1e-6, "{id} {sc:?}: {e0:e}");
            assert_eq!(n1, 1000, "solver 1: one RK4 substep per 1 ms step");
            if sc == Scenario::FreeFall {
                assert!(
                    e1 >= 100.0 * e0,
                    "{id}: free-fall error drops 100x: {e1:e} vs {e0:e}"
                );
            }
        }
    }
}

/// Tolerance proportionality at the defaults otherwise (1 ms steps, `step_max` = 1 ms): the
/// error stays within a factor 10 of the tolerance down to 1e-10; above about 1e-8 it plateaus
/// below the tolerance because the substep cannot grow past the 1 ms communication step (the
/// error of one Dormand-Prince step of 1 ms), which the test checks: every step was then a
/// single substep.
#[test]
fn error_follows_the_tolerance() {
    for sc in [Scenario::FreeFall, Scenario::Sinusoids] {
        let r = converged(sc);
        let mut errors = Vec::new();
        for e in 4..=10 {
            let tol = 10f64.powi(-e);
            let (q, n) = run_fmu("UR10e_Dynamics", sc, Some(tol), &[]);
            let err = max_diff(&q, r);
            eprintln!(
                "{sc:?}: tolerance {tol:.0e}: error {err:.2e} rad = {:.3} x tolerance, {:.3} substeps/step",
                err / tol,
                n as f64 / 1000.0
            );
            assert!(
                err <= 10.0 * tol || n == 1000,
                "{sc:?}: tolerance {tol:e}: error {err:e} with {n} substeps"
            );
            errors.push((tol, err, n));
        }
        // The plateau is the capped error, the same for every tolerance that never shrank a step.
        let capped: Vec<f64> = errors.iter().filter(|e| e.2 == 1000).map(|e| e.1).collect();
        assert!(
            capped.windows(2).all(|w| w[0] == w[1]),
            "{sc:?}: {capped:?}"
        );
        // Below the plateau the tolerance rules: the tightest run is the most accurate.
        let (first, last) = (errors[0].1, errors[errors.len() - 1].1);
        assert!(last < first / 3.0, "{sc:?}: {first:e} -> {last:e}");
    }
}

/// With substeps free to grow (100 ms communication steps, `step_max` = 100 ms, free fall), the
/// error is proportional to the tolerance: the log-log slope over 1e-4 .. 1e-10 is 1 within
/// 0.3. Its level is the local tolerance amplified by the motion (the wrists whip at up to
/// 100 rad/s): printed for the record.
#[test]
fn error_is_proportional_to_the_tolerance_with_long_substeps() {
    let model = DynModel::ur10e();
    let big = 0.1;
    let mut s = State {
        q: Vector6::from(Q_HOME),
        qd: Vector6::zeros(),
    };
    let mut r = vec![s.q];
    for _ in 0..10 {
        s = integrator::advance(&model, &s, &Vector6::zeros(), big, 1e-6).unwrap();
        r.push(s.q);
    }
    let mut points = Vec::new();
    for e in 4..=10 {
        let tol = 10f64.powi(-e);
        let mut f =
            Session::start_with(info("UR10e_Dynamics"), Some(tol), &[("step_max", big)], &[]);
        assert_eq!(f.get_outputs(), OK);
        let mut q = vec![q_of(&f)];
        let mut n = 0;
        for _ in 0..10 {
            assert_eq!(f.set_start_inputs(), OK);
            assert_eq!(f.step(big), OK);
            assert_eq!(f.get_outputs(), OK);
            n += integer(&f, "solver_steps");
            q.push(q_of(&f));
        }
        let err = max_diff(&q, &r);
        eprintln!(
            "100 ms steps, tolerance {tol:.0e}: error {err:.2e} rad = {:.0} x tolerance, {n} substeps in 1 s",
            err / tol
        );
        points.push((math::log2(tol), math::log2(err)));
    }
    let m = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mx, my) = (sx / m, sy / m);
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |a, p| {
        (a.0 + (p.0 - mx) * (p.1 - my), a.1 + (p.0 - mx) * (p.0 - mx))
    });
    let slope = sxy / sxx;
    eprintln!("log-log slope of error against tolerance: {slope:.2}");
    assert!((slope - 1.0).abs() < 0.3, "slope {slope}");
}

/// Every output bit and `solver_steps` after each of `steps` steps of the sinusoid law.
fn continue_bits(f: &mut Session, steps: usize) -> Vec<u64> {
    continue_from(f, 0.0, steps)
}

#[test]
fn fmu_state_mid_run_continues_bit_identically() {
    for id in ["UR10e_Dynamics", "UR10e"] {
        let reals = [("step_max", 7e-3)];
        let mut f = Session::start_with(info(id), Some(1e-9), &reals, &[]);
        // Mid-run, while every joint is still within the declared range of q0 (|q| <= 2 pi),
        // so a fresh plant can start at the same joint state below.
        continue_bits(&mut f, 5);
        let t_mid = f.t;
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut st) }, OK);
        let mut size = 0;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(f.c, st, &mut size) },
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(f.c, st, bytes.as_mut_ptr() as *mut _, size) },
            OK
        );
        assert_eq!(f.get_outputs(), OK);
        let mid_state: Vec<f64> = f.out[..12].to_vec();
        let first = continue_bits(&mut f, 40);
        let steps: Vec<u64> = first
            .chunks(f.out.len() + 1)
            .map(|c| c[f.out.len()])
            .collect();
        assert!(
            steps.iter().any(|&n| n != steps[0]),
            "{id}: the controller varies the substeps ({steps:?})"
        );
        // Restored in place.
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, st) }, OK);
        f.t = t_mid;
        assert!(
            continue_bits(&mut f, 40) == first,
            "{id}: replay after fmi2SetFMUstate"
        );
        assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut st) }, OK);
        // Deserialized into a new instance.
        let mut g = Session::start_with(info(id), None, &[], &[]);
        let mut st2: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe { fmi2DeSerializeFMUstate(g.c, bytes.as_ptr() as *const _, size, &mut st2) },
            OK
        );
        assert_eq!(unsafe { fmi2SetFMUstate(g.c, st2) }, OK);
        assert_eq!(unsafe { fmi2FreeFMUstate(g.c, &mut st2) }, OK);
        g.t = t_mid;
        assert!(
            continue_bits(&mut g, 40) == first,
            "{id}: deserialized state"
        );
        // The step-size memory matters: a fresh plant started at the same joint state (so
        // without it) takes other substeps and gives other bits.
        let mut starts: Vec<(String, f64)> = Vec::new();
        for (k, x) in mid_state.iter().enumerate() {
            let name = if k < 6 {
                format!("q0[{}]", k + 1)
            } else {
                format!("qd0[{}]", k - 5)
            };
            starts.push((name, *x));
        }
        let mut reals2: Vec<(&str, f64)> = starts.iter().map(|(n, x)| (n.as_str(), *x)).collect();
        reals2.push(("step_max", 7e-3));
        let mut fresh = Session::start_with(info(id), Some(1e-9), &reals2, &[]);
        fresh.t = 0.0;
        let other = continue_from(&mut fresh, t_mid, 40);
        assert!(
            other != first,
            "{id}: the restored step-size memory made no difference"
        );
    }
}

/// As [`continue_bits`] for a session whose clock starts at 0 but whose torque law reads `t0 + t`.
fn continue_from(f: &mut Session, t0: f64, steps: usize) -> Vec<u64> {
    let model = DynModel::ur10e();
    let mut bits = Vec::new();
    for _ in 0..steps {
        assert_eq!(f.get_outputs(), OK);
        let tau = torque(Scenario::Sinusoids, &model, t0 + f.t, &q_of(f));
        let mut u = [0.0; 12];
        u[..6].copy_from_slice(tau.as_slice());
        assert_eq!(f.set_inputs(&u), OK);
        // Communication steps of 7 ms with step_max 7 ms: the controller picks the substeps.
        assert_eq!(f.step(7e-3), OK);
        assert_eq!(f.get_outputs(), OK);
        bits.extend(f.out.iter().map(|x| x.to_bits()));
        bits.push(integer(f, "solver_steps") as u64);
    }
    bits
}

/// Energy with no torque and no friction (gravity on), 1 s from a moving start at 1 ms steps
/// and the defaults otherwise: the drift of both solvers, printed for the record and bounded.
#[test]
fn energy_is_conserved_by_both_solvers() {
    let q0 = Vector6::from(Q_HOME) + Vector6::new(0.3, 0.4, -0.2, 0.5, 0.3, 0.1);
    let qd0 = [0.2, -0.3, 0.1, 0.5, -0.4, 0.6];
    let names: Vec<String> = (1..=6)
        .map(|i| format!("q0[{i}]"))
        .chain((1..=6).map(|i| format!("qd0[{i}]")))
        .collect();
    let values: Vec<f64> = q0.iter().copied().chain(qd0).collect();
    let reals: Vec<(&str, f64)> = names.iter().map(String::as_str).zip(values).collect();
    let energy_at = info("UR10e_Dynamics")
        .variables
        .iter()
        .filter(|v| {
            v.unit.is_some() && v.causality == ur10e_fmu::models::variables::Causality::Output
        })
        .position(|v| v.name == "energy")
        .unwrap();
    let mut drifts = [0.0; 2];
    for solver in [0, 1] {
        let mut f =
            Session::start_with(info("UR10e_Dynamics"), None, &reals, &[("solver", solver)]);
        assert_eq!(f.get_outputs(), OK);
        let e0 = f.out[energy_at];
        let mut worst: f64 = 0.0;
        let mut vmax: f64 = 0.0;
        for _ in 0..1000 {
            assert_eq!(f.set_start_inputs(), OK);
            assert_eq!(f.step(H), OK);
            assert_eq!(f.get_outputs(), OK);
            worst = worst.max((f.out[energy_at] - e0).abs());
            vmax = f.out[QD].iter().fold(vmax, |m, x| m.max(x.abs()));
        }
        eprintln!("energy drift over 1 s, solver {solver}: {worst:.2e} J (E0 = {e0:.3} J, max |qd| {vmax:.1} rad/s)");
        drifts[solver as usize] = worst;
    }
    assert!(drifts[0] < 1e-6, "{drifts:?}");
    assert!(drifts[1] < 1e-3, "{drifts:?}");
    assert!(drifts[0] * 100.0 < drifts[1], "{drifts:?}");
}

/// The plants on the torques of the collision experiment (recorded from its closed loop with
/// the default plant): solver 0 at its defaults needs exactly one substep per 1 ms step, the
/// cost the README's bench compares with solver 1.
#[test]
fn collision_experiment_takes_one_substep_per_step() {
    use inproc::experiment::record_experiment;
    let (start, inputs) = record_experiment();
    let start_ref: Vec<(&str, f64)> = start.iter().map(|(n, x)| (n.as_str(), *x)).collect();
    for id in ["UR10e_Dynamics", "UR10e"] {
        for solver in [0, 1] {
            let mut f = Session::start_with(info(id), None, &start_ref, &[("solver", solver)]);
            let mut total = 0;
            for u in &inputs {
                assert_eq!(f.set_inputs(u), OK);
                assert_eq!(f.step(H), OK);
                total += integer(&f, "solver_steps");
            }
            eprintln!(
                "{id} solver {solver}: {:.4} substeps per step on the collision experiment",
                total as f64 / inputs.len() as f64
            );
            assert_eq!(total as usize, inputs.len(), "{id} solver {solver}");
        }
    }
}
