//! The packaged FMUs driven through their C ABI, as a co-simulation master drives them: each test
//! unpacks `fmu/<id>.fmu` (run `cargo run --release` first), `dlopen`s the library and calls the
//! `fmi2*` functions. Value references come from the archive's `modelDescription.xml`.

mod common;

use common::*;
use libc::{c_char, c_int};
use std::collections::BTreeSet;
use std::f64::consts::{FRAC_PI_2, PI};
use std::ffi::CStr;
use std::sync::atomic::Ordering;

const HOME: [f64; 6] = [0.0, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2, 0.0];
const HOME_XYZ: [f64; 3] = [-0.6914, -0.17415, 0.67685];

/// The list build.rs puts into the linker version script.
const EXPORT_LIST: &str = include_str!(concat!(env!("OUT_DIR"), "/fmi2_functions.txt"));

/// The FMI 2.0 common, Co-Simulation and Model Exchange functions (fmi2Functions.h).
const FMI2_FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

#[track_caller]
fn assert_close(got: &[f64], want: &[f64], tol: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= tol,
            "{what}[{k}]: got {g}, expected {w} (tol {tol}); all: {got:?}"
        );
    }
}

fn quat_mul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    [
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ]
}

/// The inputs a test master sets at communication point `k` (deterministic, varying).
fn drive(i: &Instance, k: usize) {
    let kf = k as f64;
    let st = match i.fmu.id.as_str() {
        "UR10e_Dynamics" | "UR10e" => {
            let tau: Vec<f64> = (0..6)
                .map(|j| 20.0 * (0.1 * kf + j as f64).sin() / (1.0 + j as f64))
                .collect();
            i.set_real(&names("tau", 6), &tau)
        }
        "UR10e_MomentumObserver" => {
            let mut v = Vec::new();
            for (j, h) in HOME.iter().enumerate() {
                v.push(h + 0.05 * (0.07 * kf + j as f64).sin());
            }
            for j in 0..6 {
                v.push(0.3 * (0.07 * kf + j as f64).cos());
            }
            for j in 0..6 {
                v.push(30.0 * (0.05 * kf + 0.5 * j as f64).sin());
            }
            let mut n = names("q", 6);
            n.extend(names("qd", 6));
            n.extend(names("tau", 6));
            i.set_real(&n, &v)
        }
        "UR10e_IK" => {
            // The home pose rotated about the tool z axis by a growing angle: joint 6 winds past
            // pi, which only the IK's memory of its previous solution keeps continuous.
            let th = 0.25 * kf;
            let s = std::f64::consts::FRAC_1_SQRT_2;
            let q = quat_mul(
                [0.0, s, s, 0.0],
                [(th / 2.0).cos(), 0.0, 0.0, (th / 2.0).sin()],
            );
            i.set_real(
                &["x", "y", "z", "quat.w", "quat.x", "quat.y", "quat.z"],
                &[
                    HOME_XYZ[0],
                    HOME_XYZ[1],
                    HOME_XYZ[2],
                    q[0],
                    q[1],
                    q[2],
                    q[3],
                ],
            )
        }
        "UR10e_FK" => {
            let q: Vec<f64> = (0..6)
                .map(|j| HOME[j] + 0.3 * (0.1 * kf + j as f64).sin())
                .collect();
            i.set_real(&names("q", 6), &q)
        }
        "UR10e_InverseDynamics" => {
            let mut v = Vec::new();
            for (j, h) in HOME.iter().enumerate() {
                v.push(h + 0.3 * (0.1 * kf + j as f64).sin());
            }
            for j in 0..6 {
                v.push(0.5 * (0.1 * kf + j as f64).cos());
            }
            for j in 0..6 {
                v.push(-0.2 * (0.1 * kf + j as f64).sin());
            }
            let mut n = names("q", 6);
            n.extend(names("qd", 6));
            n.extend(names("qdd", 6));
            i.set_real(&n, &v)
        }
        "UR10e_ComputedTorque" => {
            let mut v = Vec::new();
            for (j, h) in HOME.iter().enumerate() {
                v.push(h + 0.2 * (0.1 * kf + j as f64).sin());
            }
            for (j, h) in HOME.iter().enumerate() {
                v.push(h + 0.1 * (0.13 * kf + j as f64).cos());
            }
            let mut n = names("q_d", 6);
            n.extend(names("q", 6));
            i.set_real(&n, &v)
        }
        // No inputs: the path is a function of time.
        "UR10e_CircleTrajectory" => OK,
        other => panic!("no inputs defined for {other}"),
    };
    assert_eq!(
        st,
        OK,
        "{}: setting the inputs of step {k}: {:?}",
        i.fmu.id,
        i.logs()
    );
}

/// Drive `m` steps of `h` from `t` (steps `k0..k0+m`), recording every output before and after
/// each step.
fn run(i: &Instance, k0: usize, m: usize, t0: f64, h: f64) -> (Vec<Vec<u64>>, f64) {
    let mut t = t0;
    let mut rec = Vec::new();
    for k in k0..k0 + m {
        drive(i, k);
        rec.push(i.output_bits());
        let st = i.step(t, h);
        assert_eq!(st, OK, "{}: doStep at t = {t}: {:?}", i.fmu.id, i.logs());
        t += h;
        rec.push(i.output_bits());
    }
    (rec, t)
}

/// A fresh instance, initialized at t = 0.
fn fresh(id: &str) -> Instance {
    let i = Instance::new(fmu(id));
    i.init();
    i
}

// ---------------------------------------------------------------------------------------------

#[test]
fn exported_symbols_are_exactly_the_fmi2_functions() {
    let listed: BTreeSet<String> = EXPORT_LIST
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .map(String::from)
        .collect();
    let standard: BTreeSet<String> = FMI2_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    assert_eq!(
        listed, standard,
        "build.rs lists exactly the FMI 2.0 functions (common, CS and ME)"
    );
    for id in MODELS {
        let f = fmu(id);
        let syms = dynamic_symbols(&f.so_bytes);
        let exported: Vec<&DynSym> = syms
            .iter()
            .filter(|s| s.defined && !s.name.is_empty() && matches!(s.bind, 1 | 2 | 10))
            .filter(|s| s.visibility == 0 || s.visibility == 3)
            .collect();
        let names: BTreeSet<String> = exported.iter().map(|s| s.name.clone()).collect();
        let extra: Vec<_> = names.difference(&listed).collect();
        let missing: Vec<_> = listed.difference(&names).collect();
        assert!(
            extra.is_empty() && missing.is_empty(),
            "{id}.so: exports beyond the fmi2 list: {extra:?}; missing: {missing:?}"
        );
        for s in &exported {
            assert_eq!(s.kind, 2, "{id}.so: {} is a function (STT_FUNC)", s.name);
        }
        // Cross-check with binutils where installed.
        let dir =
            std::env::temp_dir().join(format!("ur10e_fmi_abi_nm_{}_{id}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{id}.so"));
        std::fs::write(&path, &f.so_bytes).unwrap();
        let nm = std::process::Command::new("nm")
            .args(["-D", "--defined-only"])
            .arg(&path)
            .output();
        let _ = std::fs::remove_dir_all(&dir);
        if let Ok(out) = nm {
            if out.status.success() {
                let text = String::from_utf8_lossy(&out.stdout);
                let nm_names: BTreeSet<String> = text
                    .lines()
                    .filter_map(|l| l.split_whitespace().last())
                    .map(|n| n.split('@').next().unwrap().to_string())
                    .collect();
                assert_eq!(nm_names, listed, "{id}.so: nm -D --defined-only");
            }
        }
    }
}

#[test]
fn version_and_types_platform() {
    for id in MODELS {
        let f = fmu(id);
        let v = unsafe { CStr::from_ptr((f.api.get_version)()) };
        let p = unsafe { CStr::from_ptr((f.api.get_types_platform)()) };
        assert_eq!(v.to_str().unwrap(), "2.0", "{id}: fmi2GetVersion");
        assert_eq!(p.to_str().unwrap(), "default", "{id}: fmi2GetTypesPlatform");
        assert_eq!(f.md.fmi_version, "2.0", "{id}: fmiVersion");
        assert_eq!(f.md.model_identifier, id);
    }
}

#[test]
fn fk_full_life_cycle_and_algebraic_outputs() {
    let i = Instance::new(fmu("UR10e_FK"));
    i.expect_ok(i.setup(0.0), "fmi2SetupExperiment");
    i.expect_ok(i.enter_init(), "fmi2EnterInitializationMode");
    i.expect_ok(
        i.set_real(&names("q", 6), &HOME),
        "set q in initialization mode",
    );
    i.expect_ok(i.exit_init(), "fmi2ExitInitializationMode");
    assert_close(
        &i.real(&["x", "y", "z"]),
        &HOME_XYZ,
        1e-9,
        "FK at the home pose",
    );

    // Algebraic outputs follow fmi2SetReal without a doStep.
    i.expect_ok(i.set_real(&["q[1]"], &[FRAC_PI_2]), "set q[1]");
    assert_close(
        &i.real(&["x", "y", "z"]),
        &[-HOME_XYZ[1], HOME_XYZ[0], HOME_XYZ[2]],
        1e-9,
        "FK after rotating the base by pi/2",
    );
    i.expect_ok(i.set_real(&["qd[1]"], &[1.0]), "set qd[1]");
    // v = w x p for a pure base rotation: (0, 0, 1) x (x, y, z) = (-y, x, 0).
    assert_close(
        &i.real(&names("v", 6)),
        &[-HOME_XYZ[0], -HOME_XYZ[1], 0.0, 0.0, 0.0, 1.0],
        1e-9,
        "TCP twist for qd[1] = 1",
    );
    i.expect_ok(i.set_real(&["q[1]", "qd[1]"], &[0.0, 0.0]), "restore q[1]");

    let mut t = 0.0;
    for k in 0..100 {
        drive(&i, k);
        i.expect_ok(i.step(t, 1e-3), "fmi2DoStep");
        t += 1e-3;
    }
    assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, t));
    assert_eq!(i.boolean_status(TERMINATED), (OK, FALSE));
    i.expect_ok(i.terminate(), "fmi2Terminate");
    let x = i.real(&["x", "y", "z"]);
    assert!(x.iter().all(|v| v.is_finite()));
    assert_eq!(i.boolean_status(TERMINATED), (OK, TRUE));
    assert!(i.logs().is_empty(), "{:?}", i.logs());
}

#[test]
fn life_cycle_of_every_model_twice_with_reset() {
    for id in MODELS {
        let i = Instance::new(fmu(id));
        let mut cycles = Vec::new();
        for _ in 0..2 {
            i.init();
            let start = i.output_bits();
            for x in i.real(&i.md().names("output", "Real")) {
                assert!(
                    x.is_finite(),
                    "{id}: outputs after initialization are finite"
                );
            }
            let (rec, t) = run(&i, 0, 25, 0.0, 1e-3);
            assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, t), "{id}");
            i.expect_ok(i.terminate(), "fmi2Terminate");
            // doStep after terminate is a wrong-state call.
            i.expect_error(i.step(t, 1e-3), "fmi2DoStep after fmi2Terminate");
            i.expect_ok(i.reset(), "fmi2Reset");
            cycles.push((start, rec));
        }
        assert!(
            cycles[0] == cycles[1],
            "{id}: a run after fmi2Reset repeats the first bit for bit"
        );
    }
}

#[test]
fn instantiate_checks_guid_type_and_callbacks() {
    let guids: BTreeSet<&str> = MODELS.iter().map(|id| fmu(id).md.guid.as_str()).collect();
    assert_eq!(guids.len(), MODELS.len(), "every model has its own GUID");
    for id in MODELS {
        let f = fmu(id);
        let with = |o: Options| instantiate_raw(f, &o);

        let i = with(Options {
            name: "wrong-guid",
            guid: Some(Some("{00000000-0000-0000-0000-000000000000}")),
            ..Default::default()
        });
        assert!(i.c.is_null(), "{id}: a wrong GUID is rejected");
        let logs = i.logs();
        assert_eq!(logs.len(), 1, "{id}: {logs:?}");
        assert_eq!(
            (logs[0].status, logs[0].category.as_str()),
            (ERROR, "logStatusError")
        );
        assert_eq!(logs[0].instance, "wrong-guid");

        let i = with(Options {
            fmu_type: MODEL_EXCHANGE,
            ..Default::default()
        });
        assert!(!i.c.is_null(), "{id}: ModelExchange is accepted");
        assert_eq!(i.logs().len(), 0, "{id}: {:?}", i.logs());
        drop(i);

        let i = with(Options {
            fmu_type: 2,
            ..Default::default()
        });
        assert!(i.c.is_null(), "{id}: fmuType 2 is rejected");
        assert_eq!(i.logs().len(), 1, "{id}: {:?}", i.logs());

        let i = with(Options {
            guid: Some(None),
            ..Default::default()
        });
        assert!(i.c.is_null(), "{id}: a NULL GUID is rejected");

        for other in MODELS.iter().filter(|o| **o != id) {
            let i = with(Options {
                guid: Some(Some(&fmu(other).md.guid)),
                ..Default::default()
            });
            assert!(i.c.is_null(), "{id}.fmu accepts the GUID of {other}");
            assert_eq!(i.logs().len(), 1, "{id}: {:?}", i.logs());
        }
        let own = with(Options::default());
        assert!(!own.c.is_null(), "{id}.fmu accepts its own GUID");

        // No logger at all: nothing may crash, wrong GUIDs are still refused.
        for cb in [Callbacks::NullPointer, Callbacks::NullLogger] {
            let bad = with(Options {
                callbacks: cb,
                guid: Some(Some("{bad}")),
                ..Default::default()
            });
            assert!(bad.c.is_null(), "{id} ({cb:?}): wrong GUID");
            let bad = with(Options {
                callbacks: cb,
                fmu_type: 2,
                ..Default::default()
            });
            assert!(bad.c.is_null(), "{id} ({cb:?}): fmuType 2");
            let i = with(Options {
                callbacks: cb,
                logging_on: true,
                ..Default::default()
            });
            if !i.c.is_null() {
                assert_eq!(
                    i.step(0.0, 1e-3),
                    ERROR,
                    "{id} ({cb:?}): doStep before init"
                );
                assert_eq!(i.reset(), OK);
                i.init();
                run(&i, 0, 3, 0.0, 1e-3);
                assert_eq!(i.set_debug_logging(true, &["nonsense"]), ERROR);
                assert_eq!(i.reset(), OK);
            }
            assert!(
                i.logs().is_empty(),
                "{id} ({cb:?}): nothing reaches the sink"
            );
        }
    }
}

#[test]
fn null_component_and_null_arguments_do_not_crash() {
    for id in MODELS {
        let f = fmu(id);
        let a = &f.api;
        let null = std::ptr::null_mut();
        let vr = [0u32];
        let mut r = [0.0f64];
        let mut n = [0 as c_int];
        let mut s: FmuState = null;
        unsafe {
            (a.free_instance)(null);
            assert_eq!(
                (a.setup_experiment)(null, FALSE, 0.0, 0.0, FALSE, 0.0),
                ERROR
            );
            assert_eq!((a.enter_initialization_mode)(null), ERROR);
            assert_eq!((a.exit_initialization_mode)(null), ERROR);
            assert_eq!((a.terminate)(null), ERROR);
            assert_eq!((a.reset)(null), ERROR);
            assert_eq!((a.get_real)(null, vr.as_ptr(), 1, r.as_mut_ptr()), ERROR);
            assert_eq!((a.set_real)(null, vr.as_ptr(), 1, r.as_ptr()), ERROR);
            assert_eq!((a.get_integer)(null, vr.as_ptr(), 1, n.as_mut_ptr()), ERROR);
            assert_eq!((a.do_step)(null, 0.0, 1e-3, TRUE), ERROR);
            assert_eq!((a.get_fmu_state)(null, &mut s), ERROR);
            assert_eq!(
                (a.set_debug_logging)(null, TRUE, 0, std::ptr::null()),
                ERROR
            );
            assert_eq!((a.cancel_step)(null), ERROR);
        }
        let i = fresh(id);
        let out = i.vr(&i.md().names("output", "Real")[0]);
        let what = "fmi2GetReal with NULL vr";
        i.expect_error(
            unsafe { (a.get_real)(i.c, std::ptr::null(), 1, r.as_mut_ptr()) },
            what,
        );
        assert_eq!(i.reset(), OK);
        i.init();
        let what = "fmi2GetReal with NULL value";
        i.expect_error(
            unsafe { (a.get_real)(i.c, [out].as_ptr(), 1, std::ptr::null_mut()) },
            what,
        );
        assert_eq!(i.reset(), OK);
        i.init();
        let what = "fmi2GetFMUstate with NULL";
        i.expect_error(
            unsafe { (a.get_fmu_state)(i.c, std::ptr::null_mut()) },
            what,
        );
        assert_eq!(i.reset(), OK);
        i.init();
        i.expect_error(i.set_state(std::ptr::null_mut()), "fmi2SetFMUstate(NULL)");
        assert_eq!(i.reset(), OK);
        i.init();
        let mut none: FmuState = std::ptr::null_mut();
        i.expect_ok(i.free_state(&mut none), "fmi2FreeFMUstate of a NULL state");
        // Zero-length calls with NULL arrays are fine.
        i.expect_ok(
            unsafe { (a.get_real)(i.c, std::ptr::null(), 0, std::ptr::null_mut()) },
            "fmi2GetReal with nvr = 0",
        );
        i.expect_ok(
            unsafe { (a.get_string)(i.c, std::ptr::null(), 0, std::ptr::null_mut()) },
            "fmi2GetString with nvr = 0",
        );
        let mut p: *const c_char = std::ptr::null();
        i.expect_error(
            unsafe { (a.get_string)(i.c, vr.as_ptr(), 1, &mut p) },
            "fmi2GetString of a non-String variable",
        );
    }
}

type Scenario = (&'static str, fn(&Instance) -> c_int);

fn first(i: &Instance, causality: &str, ty: &str) -> Option<String> {
    i.md().names(causality, ty).into_iter().next()
}

fn fixed_parameter(i: &Instance) -> Option<String> {
    i.md()
        .vars
        .iter()
        .find(|v| v.causality == "parameter" && v.variability == "fixed" && v.ty == "Real")
        .map(|v| v.name.clone())
}

fn first_output_vr(i: &Instance) -> u32 {
    i.vr(&first(i, "output", "Real").unwrap())
}

const WRONG_STATE: [Scenario; 14] = [
    ("fmi2DoStep in the instantiated state", |i| {
        i.step(0.0, 1e-3)
    }),
    ("fmi2DoStep in initialization mode", |i| {
        assert_eq!(i.setup(0.0), OK);
        assert_eq!(i.enter_init(), OK);
        i.step(0.0, 1e-3)
    }),
    ("fmi2GetReal in the instantiated state", |i| {
        i.get_real_vr(&[first_output_vr(i)]).0
    }),
    ("fmi2GetRealStatus in the instantiated state", |i| {
        i.real_status(LAST_SUCCESSFUL_TIME).0
    }),
    ("fmi2ExitInitializationMode twice", |i| {
        i.init();
        i.exit_init()
    }),
    ("fmi2ExitInitializationMode without enter", |i| {
        i.exit_init()
    }),
    ("fmi2EnterInitializationMode twice", |i| {
        assert_eq!(i.enter_init(), OK);
        i.enter_init()
    }),
    ("fmi2SetupExperiment after initialization", |i| {
        i.init();
        i.setup(0.0)
    }),
    ("fmi2Terminate in the instantiated state", |i| i.terminate()),
    ("fmi2SetReal on an output (instantiated)", |i| {
        i.set_real_vr(&[first_output_vr(i)], &[0.0])
    }),
    ("fmi2SetReal on an output (step complete)", |i| {
        i.init();
        i.set_real_vr(&[first_output_vr(i)], &[0.0])
    }),
    (
        "fmi2SetReal on a fixed parameter after initialization",
        |i| {
            i.init();
            match fixed_parameter(i) {
                Some(p) => {
                    let v = i.real1(&p);
                    i.set_real(&[p], &[v])
                }
                // UR10e_FK has tunable parameters only: use an output instead.
                None => i.set_real_vr(&[first_output_vr(i)], &[0.0]),
            }
        },
    ),
    ("fmi2SetReal on an input after fmi2Terminate", |i| {
        i.init();
        assert_eq!(i.terminate(), OK);
        let inp = first(i, "input", "Real").unwrap();
        i.set_real(&[inp], &[0.0])
    }),
    ("fmi2DoStep twice from the same point", |i| {
        i.init();
        assert_eq!(i.step(0.0, 1e-3), OK);
        i.step(0.0, 1e-3)
    }),
];

#[test]
fn wrong_state_calls_give_error_state_until_reset() {
    for id in MODELS_WITH_INPUTS {
        let reference = fresh(id);
        let (want, _) = run(&reference, 0, 3, 0.0, 1e-3);
        for (what, call) in WRONG_STATE {
            let i = Instance::new(fmu(id));
            let st = call(&i);
            i.expect_error(st, &format!("{id}: {what}"));
            // The instance is now in the error state.
            i.expect_error(
                i.step(0.0, 1e-3),
                &format!("{id}: doStep in the error state after {what}"),
            );
            i.expect_error(
                i.enter_init(),
                &format!("{id}: enter init in the error state after {what}"),
            );
            // fmi2Reset recovers; a full life cycle works again.
            i.expect_ok(i.reset(), "fmi2Reset");
            i.init();
            let (got, t) = run(&i, 0, 3, 0.0, 1e-3);
            assert!(
                got == want,
                "{id}: after {what} and fmi2Reset, the run differs"
            );
            i.expect_ok(i.terminate(), "fmi2Terminate");
            let _ = t;
        }
    }
}

#[test]
fn bad_values_are_rejected_and_nothing_is_applied() {
    for id in MODELS_WITH_INPUTS {
        let owned = fresh(id);
        let i = &owned;
        let md = i.md().clone();
        let inputs: Vec<String> = md.names("input", "Real").into_iter().take(2).collect();
        let a: Vec<f64> = i.real(&inputs).iter().map(|x| x + 0.01).collect();
        i.expect_ok(i.set_real(&inputs, &a), "set A");
        let out_a = i.output_bits();
        let saved = i.get_state();
        let vin_owned = i.vrs(&inputs);
        let vin: &[u32] = &vin_owned;
        let vout = first_output_vr(i);
        let unused = md.unused_vr();
        let b = [a[0] + 0.5, a[1] - 0.5];
        let int_vr = md.vars.iter().find(|v| v.ty == "Integer").map(|v| v.vr);
        let mut cases: Vec<(String, Box<dyn Fn() -> c_int + '_>)> = vec![
            (
                format!("fmi2SetReal with the unknown value reference {unused}"),
                Box::new(|| i.set_real_vr(&[vin[0], vin[1], unused], &[b[0], b[1], 0.0])),
            ),
            (
                "fmi2SetReal with NaN".into(),
                Box::new(|| i.set_real_vr(vin, &[b[0], f64::NAN])),
            ),
            (
                "fmi2SetReal with +Inf".into(),
                Box::new(|| i.set_real_vr(vin, &[b[0], f64::INFINITY])),
            ),
            (
                "fmi2SetReal with -Inf".into(),
                Box::new(|| i.set_real_vr(vin, &[f64::NEG_INFINITY, b[1]])),
            ),
            (
                "fmi2SetInteger with a Real value reference".into(),
                Box::new(|| i.set_integer_vr(vin, &[1, 2])),
            ),
            (
                "fmi2SetBoolean with a Real value reference".into(),
                Box::new(|| unsafe {
                    (i.fmu.api.set_boolean)(i.c, vin.as_ptr(), 1, [TRUE].as_ptr())
                }),
            ),
            (
                "fmi2GetInteger with a Real value reference".into(),
                Box::new(|| i.get_integer_vr(&[vout]).0),
            ),
            (
                "fmi2GetBoolean with a Real value reference".into(),
                Box::new(|| i.get_boolean_vr(&[vout]).0),
            ),
            (
                format!("fmi2GetReal with the unknown value reference {unused}"),
                Box::new(|| i.get_real_vr(&[vout, unused]).0),
            ),
        ];
        if let Some(ivr) = int_vr {
            cases.push((
                "fmi2SetReal with an Integer value reference".into(),
                Box::new(move || i.set_real_vr(&[vin[0], ivr], &[b[0], 0.0])),
            ));
            cases.push((
                "fmi2GetReal with an Integer value reference".into(),
                Box::new(move || i.get_real_vr(&[ivr]).0),
            ));
        }
        for (what, call) in &cases {
            i.expect_error(call(), &format!("{id}: {what}"));
            // Values may be read in the error state (for debugging): nothing was applied.
            let (st, now) = i.get_real_vr(vin);
            assert_eq!(st, OK, "{id}: fmi2GetReal in the error state");
            assert_eq!(bits(&now), bits(&a), "{id}: {what} applied a value");
            assert_eq!(i.output_bits(), out_a, "{id}: {what} changed the outputs");
            // fmi2SetFMUstate recovers from the error state.
            i.expect_ok(i.set_state(saved), "fmi2SetFMUstate after an error");
            assert_eq!(i.output_bits(), out_a);
            i.expect_ok(i.step(0.0, 1e-3), "doStep after recovery");
            i.expect_ok(i.set_state(saved), "fmi2SetFMUstate");
        }
        let mut saved = saved;
        i.expect_ok(i.free_state(&mut saved), "free");
    }
}

#[test]
fn out_of_range_parameters_are_rejected() {
    let named: [(&str, &str, f64); 6] = [
        ("UR10e_Dynamics", "step_max", 0.0),
        ("UR10e_Dynamics", "step_max", -1e-3),
        ("UR10e_Dynamics", "payload.mass", -1.0),
        ("UR10e_Dynamics", "friction.epsilon", 0.0),
        ("UR10e_InverseDynamics", "payload.mass", -1.0),
        ("UR10e_MomentumObserver", "K[1]", -1.0),
    ];
    for (id, name, value) in named {
        let i = Instance::new(fmu(id));
        let start: f64 = i.md().var(name).start.as_deref().unwrap().parse().unwrap();
        i.expect_error(
            i.set_real(&[name], &[value]),
            &format!("{id}: {name} = {value}"),
        );
        // Readable in the error state: still the start value.
        let (st, now) = i.get_real_vr(&[i.vr(name)]);
        assert_eq!(
            (st, now[0].to_bits()),
            (OK, start.to_bits()),
            "{id}: {name}"
        );
    }
    for id in [
        "UR10e_Dynamics",
        "UR10e_InverseDynamics",
        "UR10e_MomentumObserver",
    ] {
        for bad in [2, -1] {
            let i = Instance::new(fmu(id));
            let what = format!("{id}: inertia_model = {bad}");
            i.expect_error(i.set_integer(&["inertia_model"], &[bad]), &what);
            assert_eq!(i.get_integer_vr(&[i.vr("inertia_model")]).1, vec![0]);
        }
    }
    // Tunable payload mass below its minimum between steps.
    let i = fresh("UR10e_Dynamics");
    i.expect_error(
        i.set_real(&["payload.mass"], &[-1.0]),
        "payload.mass = -1 after init",
    );
    // Every min and max the XML declares is enforced.
    for id in MODELS {
        let f = fmu(id);
        for v in f.md.vars.iter().filter(|v| v.causality == "parameter") {
            let mut bad = Vec::new();
            if let Some(min) = v.min {
                bad.push(if v.ty == "Integer" {
                    min - 1.0
                } else {
                    min - 1e-3 * min.abs().max(1e-6)
                });
            }
            if let Some(max) = v.max {
                bad.push(if v.ty == "Integer" {
                    max + 1.0
                } else {
                    max + 1e-3 * max.abs().max(1e-6)
                });
            }
            for x in bad {
                let i = Instance::new(f);
                let st = match v.ty.as_str() {
                    "Integer" => i.set_integer(&[&v.name], &[x as c_int]),
                    _ => i.set_real(&[&v.name], &[x]),
                };
                i.expect_error(
                    st,
                    &format!(
                        "{id}: {} = {x} (outside [{:?}, {:?}])",
                        v.name, v.min, v.max
                    ),
                );
            }
        }
    }
}

#[test]
fn do_step_communication_point_tolerance_and_step_size() {
    for id in ["UR10e_FK", "UR10e_Dynamics"] {
        let i = fresh(id);
        let t0 = 0.9e-9;
        i.expect_ok(i.step(t0, 1e-3), "doStep 0.9e-9 off the start");
        // The master's point is the truth.
        assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, t0 + 1e-3), "{id}");
        let t1 = t0 + 1e-3;
        i.expect_ok(i.step(t1 - 0.9e-9, 1e-3), "doStep 0.9e-9 early");
        let t2 = t1 - 0.9e-9 + 1e-3;
        assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, t2), "{id}");
        i.expect_error(
            i.step(t2 + 1.5e-9, 1e-3),
            &format!("{id}: doStep 1.5e-9 late"),
        );
        i.expect_error(
            i.step(t2 - 1.5e-9, 1e-3),
            &format!("{id}: doStep in the error state"),
        );

        // Relative tolerance at large times: 1e-9 * |t|.
        assert_eq!(i.reset(), OK);
        i.init_at(1e4);
        i.expect_ok(i.step(1e4 + 5e-6, 1e-3), "doStep 5e-6 off at t = 1e4");
        let t = 1e4 + 5e-6 + 1e-3;
        i.expect_error(
            i.step(t - 2e-5, 1e-3),
            &format!("{id}: doStep 2e-5 off at t = 1e4"),
        );

        for (what, t, h) in [
            ("step size 0", 0.0, 0.0),
            ("negative step size", 0.0, -1e-3),
            ("NaN step size", 0.0, f64::NAN),
            ("infinite step size", 0.0, f64::INFINITY),
            ("NaN communication point", f64::NAN, 1e-3),
            ("communication point behind", -1e-3, 1e-3),
        ] {
            assert_eq!(i.reset(), OK);
            i.init();
            i.expect_error(i.step(t, h), &format!("{id}: {what}"));
            assert_eq!(i.reset(), OK);
        }
    }
}

#[test]
fn fmu_state_round_trip_is_bit_identical() {
    for id in [
        "UR10e_Dynamics",
        "UR10e_MomentumObserver",
        "UR10e_IK",
        "UR10e",
        "UR10e_CircleTrajectory",
    ] {
        let i = fresh(id);
        let h = 1e-3;
        let (_, t) = run(&i, 0, 15, 0.0, h);
        let mut s = i.get_state();
        let at_snapshot = i.output_bits();
        let (first_run, t_end) = run(&i, 15, 10, t, h);
        assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, t_end));
        i.expect_ok(i.set_state(s), "fmi2SetFMUstate");
        assert_eq!(
            i.real_status(LAST_SUCCESSFUL_TIME),
            (OK, t),
            "{id}: time restored"
        );
        assert_eq!(
            i.output_bits(),
            at_snapshot,
            "{id}: outputs at the snapshot"
        );
        let (second_run, _) = run(&i, 15, 10, t, h);
        assert!(
            first_run == second_run,
            "{id}: the replay after fmi2SetFMUstate differs"
        );
        // The same handle can be restored again (it is not consumed), and refreshed in place.
        i.expect_ok(i.set_state(s), "fmi2SetFMUstate again");
        let (third_run, _) = run(&i, 15, 10, t, h);
        assert!(first_run == third_run, "{id}: the second replay differs");
        let before = s;
        let st = unsafe { (i.fmu.api.get_fmu_state)(i.c, &mut s) };
        assert_eq!(
            (st, s),
            (OK, before),
            "{id}: fmi2GetFMUstate updates an existing state"
        );
        i.expect_ok(i.free_state(&mut s), "fmi2FreeFMUstate");
        assert!(
            s.is_null(),
            "{id}: fmi2FreeFMUstate sets the pointer to NULL"
        );
        if id == "UR10e_IK" {
            let q6 = i.vr("q[6]");
            let (_, q) = i.get_real_vr(&[q6]);
            assert!(
                q[0] > PI,
                "IK: joint 6 wound past pi ({}), so the memory mattered",
                q[0]
            );
        }
    }
}

#[test]
fn serialized_state_continues_in_a_new_instance_and_library() {
    for id in [
        "UR10e_Dynamics",
        "UR10e_MomentumObserver",
        "UR10e_IK",
        "UR10e",
        "UR10e_CircleTrajectory",
    ] {
        let h = 1e-3;
        let orig = fresh(id);
        let (_, t) = run(&orig, 0, 15, 0.0, h);
        let mut s = orig.get_state();
        let bytes = orig.serialize(s);
        orig.expect_ok(orig.free_state(&mut s), "free");
        assert!(s.is_null());
        let at_snapshot = orig.output_bits();
        let (want, _) = run(&orig, 15, 10, t, h);

        // A freshly instantiated instance of the same library, and one of a separate copy of the
        // library (its own code and globals, as in another process).
        for (where_, f) in [
            ("same library", fmu(id)),
            ("separate library copy", load_fresh(id)),
        ] {
            let j = Instance::new(f);
            let (st, mut s2) = j.deserialize(&bytes);
            j.expect_ok(st, &format!("{id} ({where_}): fmi2DeSerializeFMUstate"));
            assert!(!s2.is_null());
            assert_eq!(
                j.serialize(s2),
                bytes,
                "{id}: re-serializing gives the same bytes"
            );
            j.expect_ok(j.set_state(s2), "fmi2SetFMUstate of deserialized state");
            assert_eq!(j.real_status(LAST_SUCCESSFUL_TIME), (OK, t));
            assert_eq!(
                j.output_bits(),
                at_snapshot,
                "{id} ({where_}): outputs at the snapshot"
            );
            let (got, _) = run(&j, 15, 10, t, h);
            assert!(
                got == want,
                "{id} ({where_}): continuation differs from the original"
            );
            j.expect_ok(j.free_state(&mut s2), "free");
            assert!(s2.is_null());
        }
    }

    // Corrupted bytes.
    let i = fresh("UR10e_Dynamics");
    run(&i, 0, 5, 0.0, 1e-3);
    let mut s = i.get_state();
    let bytes = i.serialize(s);
    i.expect_ok(i.free_state(&mut s), "free");
    let check = |bad: &[u8], what: &str| {
        let j = Instance::new(fmu("UR10e_Dynamics"));
        let (st, s) = j.deserialize(bad);
        j.expect_error(st, what);
        assert!(s.is_null(), "{what}: no state is returned");
    };
    for n in [
        0,
        1,
        8,
        20,
        bytes.len() / 2,
        bytes.len() - 8,
        bytes.len() - 1,
    ] {
        check(
            &bytes[..n],
            &format!("bytes truncated to {n} of {}", bytes.len()),
        );
    }
    let mut longer = bytes.clone();
    longer.push(0);
    check(&longer, "one trailing byte");
    // Every single flipped byte is detected (one instance, reset between).
    let j = Instance::new(fmu("UR10e_Dynamics"));
    for k in 0..bytes.len() {
        for mask in [0x01u8, 0xff] {
            let mut bad = bytes.clone();
            bad[k] ^= mask;
            let (st, s) = j.deserialize(&bad);
            j.expect_error(st, &format!("byte {k} of {} xor {mask:#x}", bytes.len()));
            assert!(s.is_null());
            assert_eq!(j.reset(), OK);
        }
    }
    // Another model's state: its bytes, and its in-memory handle (made by another model's
    // library; fmi2SetFMUstate must check it rather than restore it).
    for id in MODELS {
        let a = fresh(id);
        let mut sa = a.get_state();
        let ba = a.serialize(sa);
        for other in MODELS.iter().filter(|o| **o != id) {
            let b = fresh(other);
            let (st, s) = b.deserialize(&ba);
            b.expect_error(
                st,
                &format!("{other}: fmi2DeSerializeFMUstate of {id}'s bytes"),
            );
            assert!(s.is_null());
            assert_eq!(b.reset(), OK);
            b.init();
            b.expect_error(
                b.set_state(sa),
                &format!("{other}: fmi2SetFMUstate with {id}'s in-memory state"),
            );
        }
        a.expect_ok(a.free_state(&mut sa), "free");
    }
}

#[test]
fn state_of_one_instance_restores_into_another() {
    let a = fresh("UR10e_Dynamics");
    run(&a, 0, 5, 0.0, 1e-3);
    let mut s = a.get_state();
    let want = a.output_bits();
    let b = fresh("UR10e_Dynamics");
    b.expect_ok(
        b.set_state(s),
        "fmi2SetFMUstate with another instance's state",
    );
    assert_eq!(b.output_bits(), want);
    a.expect_ok(a.free_state(&mut s), "free");
}

#[test]
fn dynamics_refuses_a_step_with_too_many_substeps() {
    let i = Instance::new(fmu("UR10e_Dynamics"));
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    i.expect_ok(i.set_real(&["step_max"], &[1e-9]), "step_max = 1e-9");
    assert_eq!(i.exit_init(), OK);
    let t1 = 1e-7; // 100 substeps
    i.expect_ok(i.step(0.0, t1), "a short step");
    let before = i.output_bits();
    let mut saved = i.get_state();
    for round in 0..2 {
        let clock = std::time::Instant::now();
        let st = i.step(t1, 0.01); // 1e7 substeps
        let took = clock.elapsed();
        let logs = i.take_logs();
        assert_eq!(st, DISCARD, "round {round}: {logs:?}");
        assert!(
            took.as_secs_f64() < 0.5,
            "refused before any substep (took {took:?})"
        );
        assert_eq!(logs.len(), 1, "{logs:?}");
        assert_eq!(
            (logs[0].status, logs[0].category.as_str()),
            (DISCARD, "logStatusDiscard")
        );
        assert_eq!(i.output_bits(), before, "state rolled back");
        assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, t1));
        assert_eq!(i.boolean_status(TERMINATED), (OK, TRUE));
        if round == 1 {
            // A further doStep is a wrong-state call.
            i.expect_error(i.step(t1, 1e-7), "doStep in the step-failed state");
        }
        // fmi2SetFMUstate recovers, and a normal step works.
        i.expect_ok(i.set_state(saved), "fmi2SetFMUstate");
        assert_eq!(i.boolean_status(TERMINATED), (OK, FALSE));
        i.expect_ok(i.step(t1, 1e-7), "a short step after recovery");
        assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, t1 + 1e-7));
        i.expect_ok(i.set_state(saved), "back to the snapshot");
    }
    i.expect_ok(i.free_state(&mut saved), "free");
}

#[test]
fn dynamics_diverging_step_is_discarded_and_rolled_back() {
    let i = fresh("UR10e_Dynamics");
    let (_, t) = run(&i, 0, 5, 0.0, 1e-3);
    let mut saved = i.get_state();
    i.expect_ok(i.set_real(&["tau[6]"], &[1e9]), "tau[6] = 1e9");
    let before = i.output_bits();
    let st = i.step(t, 0.01);
    let logs = i.take_logs();
    assert_eq!(st, DISCARD, "{logs:?}");
    assert_eq!(logs.len(), 1, "{logs:?}");
    assert_eq!(
        (logs[0].status, logs[0].category.as_str()),
        (DISCARD, "logStatusDiscard")
    );
    assert_eq!(
        i.output_bits(),
        before,
        "outputs equal those before the step"
    );
    assert!(i.real(&names("q", 6)).iter().all(|x| x.is_finite()));
    assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME).1, t);
    assert_eq!(i.boolean_status(TERMINATED), (OK, TRUE));
    i.expect_ok(i.set_state(saved), "fmi2SetFMUstate");
    i.expect_ok(i.step(t, 0.01), "the step without the huge torque");
    i.expect_ok(i.free_state(&mut saved), "free");
}

#[test]
fn thousand_instantiate_free_cycles() {
    let f = fmu("UR10e_Dynamics");
    let cycle = |k: usize| {
        let i = Instance::named(f, &format!("cycle{k}"));
        if k.is_multiple_of(10) {
            i.init();
            assert_eq!(i.step(0.0, 1e-3), OK);
            let mut s = i.get_state();
            let b = i.serialize(s);
            assert_eq!(i.free_state(&mut s), OK);
            let (st, mut s2) = i.deserialize(&b);
            assert_eq!(st, OK);
            assert_eq!(i.free_state(&mut s2), OK);
            assert_eq!(i.step(0.0, 1e-3), ERROR); // and a logged error
        }
    };
    for k in 0..100 {
        cycle(k);
    }
    let rss0 = rss_bytes();
    for k in 0..1000 {
        cycle(k);
    }
    if let (Some(a), Some(b)) = (rss0, rss_bytes()) {
        assert!(
            b < a + 16 * 1024 * 1024,
            "RSS grew from {a} to {b} bytes over 1000 cycles"
        );
    }
    for id in MODELS {
        for k in 0..100usize {
            let i = Instance::named(fmu(id), &format!("c{k}"));
            if k.is_multiple_of(25) {
                i.init();
            }
        }
    }
}

#[test]
fn ik_unreachable_target_warns_once_per_transition() {
    let i = fresh("UR10e_IK");
    assert_eq!(i.boolean(&["reachable"]), vec![true]);
    assert_close(
        &i.real(&names("q", 6)),
        &HOME,
        1e-9,
        "IK at the home target",
    );
    i.expect_ok(i.set_real(&["x"], &[-0.65]), "a reachable move");
    assert_eq!(i.boolean(&["reachable"]), vec![true]);
    i.expect_ok(i.step(0.0, 1e-3), "commit the solution");
    let q_a = i.real(&names("q", 6));
    let mut t = 1e-3;
    assert!(i.take_logs().is_empty());

    let warnings = |i: &Instance| -> Vec<LogLine> {
        let logs = i.take_logs();
        for l in &logs {
            assert!(l.status == OK || l.status == WARNING, "{l:?}");
        }
        logs.into_iter().filter(|l| l.status == WARNING).collect()
    };
    for round in 0..2 {
        i.expect_ok(i.set_real(&["x"], &[5.0]), "x = 5 m");
        assert_eq!(i.boolean(&["reachable"]), vec![false]);
        assert_eq!(
            bits(&i.real(&names("q", 6))),
            bits(&q_a),
            "q keeps the previous solution"
        );
        assert!(i.real(&names("qd", 6)).iter().all(|x| *x == 0.0));
        assert!(i.real(&names("qdd", 6)).iter().all(|x| *x == 0.0));
        let w = warnings(&i);
        assert_eq!(
            w.len(),
            1,
            "round {round}: one warning on becoming unreachable: {w:?}"
        );
        assert_eq!(w[0].category, "logStatusWarning");
        // Staying unreachable: more calls, steps and another unreachable target: no new warning.
        for _ in 0..3 {
            assert_eq!(i.step(t, 1e-3), OK);
            t += 1e-3;
            assert_eq!(i.boolean(&["reachable"]), vec![false]);
            assert_eq!(bits(&i.real(&names("q", 6))), bits(&q_a));
        }
        i.expect_ok(i.set_real(&["x"], &[5.1]), "x = 5.1 m");
        assert_eq!(i.boolean(&["reachable"]), vec![false]);
        assert!(
            warnings(&i).is_empty(),
            "no second warning while unreachable"
        );
        // Reachable again.
        i.expect_ok(i.set_real(&["x"], &[-0.65]), "back to reachable");
        assert_eq!(i.boolean(&["reachable"]), vec![true]);
        assert_close(
            &i.real(&names("q", 6)),
            &q_a,
            1e-12,
            "the same solution again",
        );
        assert_eq!(i.step(t, 1e-3), OK);
        t += 1e-3;
        assert!(warnings(&i).is_empty());
    }
    // A zero quaternion is unreachable too.
    i.expect_ok(
        i.set_real(&["quat.w", "quat.x", "quat.y", "quat.z"], &[0.0; 4]),
        "zero quaternion",
    );
    assert_eq!(i.boolean(&["reachable"]), vec![false]);
    assert_eq!(warnings(&i).len(), 1);
}

#[test]
fn logging_categories_and_debug_logging() {
    for id in MODELS {
        let f = fmu(id);
        let declared: BTreeSet<&str> = f.md.log_categories.iter().map(String::as_str).collect();
        for cat in ["logStatusError", "logCalls"] {
            assert!(declared.contains(cat), "{id} declares {cat}");
        }
        let mut all = Vec::new();

        let i = Instance::named(f, "logger-test");
        // Unknown category; '%' in it must travel as text (the format is always "%s").
        let st = i.set_debug_logging(true, &["%s%n%s"]);
        let logs = i.logs();
        i.expect_error(st, "fmi2SetDebugLogging with an unknown category");
        assert!(logs[0].message.contains("%s%n%s"), "{logs:?}");
        all.extend(logs);
        assert_eq!(i.reset(), OK);

        // logCalls on: calls are logged with status OK.
        i.expect_ok(i.set_debug_logging(true, &["logCalls"]), "enable logCalls");
        assert_eq!(i.setup(0.0), OK);
        assert_eq!(i.enter_init(), OK);
        let logs = i.take_logs();
        assert!(
            logs.iter()
                .any(|l| l.category == "logCalls" && l.message.contains("fmi2SetupExperiment"))
                && logs.iter().any(|l| l.category == "logCalls"
                    && l.message.contains("fmi2EnterInitializationMode")),
            "{id}: calls are logged: {logs:?}"
        );
        assert!(logs.iter().all(|l| l.status == OK));
        all.extend(logs);
        // Off again: nothing.
        assert_eq!(i.set_debug_logging(false, &["logCalls"]), OK);
        i.clear_logs();
        assert_eq!(i.exit_init(), OK);
        run(&i, 0, 2, 0.0, 1e-3);
        assert!(
            i.logs().is_empty(),
            "{id}: logCalls disabled: {:?}",
            i.logs()
        );
        // All categories on (empty list), then all off.
        assert_eq!(i.set_debug_logging(true, &[]), OK);
        run(&i, 2, 2, 2e-3, 1e-3);
        let logs = i.take_logs();
        assert!(
            logs.iter().any(|l| l.message.contains("fmi2DoStep")),
            "{logs:?}"
        );
        all.extend(logs);
        assert_eq!(i.set_debug_logging(false, &[]), OK);
        i.clear_logs();
        run(&i, 4, 2, 4e-3, 1e-3);
        assert!(i.logs().is_empty());
        // Errors are logged even with debug logging off.
        i.expect_error(i.step(0.0, 1e-3), "a wrong communication point");
        drop(i);

        // loggingOn = fmi2True at instantiation logs the calls from the start.
        let j = instantiate_raw(
            f,
            &Options {
                name: "logging-on",
                logging_on: true,
                ..Default::default()
            },
        );
        assert!(!j.c.is_null());
        j.init();
        run(&j, 0, 2, 0.0, 1e-3);
        assert_eq!(j.step(1.0, 1e-3), ERROR);
        let logs = j.take_logs();
        assert!(logs.iter().any(|l| l.category == "logCalls"), "{logs:?}");
        all.extend(logs);
        for l in &all {
            assert!(
                declared.contains(l.category.as_str()),
                "{id}: undeclared category in {l:?}"
            );
            assert_eq!(l.format, "%s", "{id}: the format is always %s");
            assert!(
                l.instance == "logger-test" || l.instance == "logging-on",
                "{l:?}"
            );
            assert!(!l.message.is_empty());
        }
    }
    // Lines of every kind, from the models that produce them.
    let d = fresh("UR10e_Dynamics");
    assert_eq!(d.set_debug_logging(true, &[]), OK);
    d.expect_ok(d.set_real(&["tau[6]"], &[1e9]), "huge torque");
    assert_eq!(d.step(0.0, 0.01), DISCARD);
    let k = fresh("UR10e_IK");
    assert_eq!(k.set_debug_logging(true, &[]), OK);
    assert_eq!(k.set_real(&["x"], &[5.0]), OK);
    assert_eq!(k.boolean(&["reachable"]), vec![false]);
    assert_eq!(k.set_real(&["x"], &[HOME_XYZ[0]]), OK);
    assert_eq!(k.boolean(&["reachable"]), vec![true]);
    for (i, want) in [(&d, DISCARD), (&k, WARNING)] {
        let declared: BTreeSet<&str> = i.md().log_categories.iter().map(String::as_str).collect();
        let logs = i.logs();
        assert!(logs.iter().any(|l| l.status == want), "{logs:?}");
        for l in &logs {
            assert!(
                declared.contains(l.category.as_str()),
                "undeclared category in {l:?}"
            );
            assert_eq!(l.format, "%s");
        }
    }
    assert_eq!(
        BAD_ENVIRONMENT.load(Ordering::SeqCst),
        0,
        "componentEnvironment passed back"
    );
}

type Call<'a> = (&'static str, Box<dyn Fn() -> c_int + 'a>);

#[test]
fn unsupported_functions_answer_error() {
    for id in MODELS_WITH_INPUTS {
        let i = fresh(id);
        let a = &i.fmu.api;
        let vin = i.vr(&first(&i, "input", "Real").unwrap());
        let vout = first_output_vr(&i);
        let order = [1 as c_int];
        let dv = [1.0f64];
        let mut out = [0.0f64];
        let outp = out.as_mut_ptr();
        // (fmi2GetDirectionalDerivative where a model provides none: tests/fmi_derivatives.rs.)
        let calls: [Call; 3] = [
            (
                "fmi2SetRealInputDerivatives",
                Box::new(|| unsafe {
                    (a.set_real_input_derivatives)(i.c, &vin, 1, order.as_ptr(), dv.as_ptr())
                }),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                Box::new(|| unsafe {
                    (a.get_real_output_derivatives)(i.c, &vout, 1, order.as_ptr(), outp)
                }),
            ),
            (
                "fmi2CancelStep",
                Box::new(|| unsafe { (a.cancel_step)(i.c) }),
            ),
        ];
        for (what, call) in &calls {
            i.expect_error(call(), &format!("{id}: {what}"));
            assert_eq!(i.reset(), OK);
            i.init();
        }
        // Status kinds that are not available: fmi2Discard, no crash.
        let mut st: c_int = -1;
        let mut n: c_int = -1;
        let mut s: *const c_char = std::ptr::null();
        unsafe {
            assert_eq!((a.get_status)(i.c, DO_STEP_STATUS, &mut st), DISCARD);
            assert_eq!((a.get_integer_status)(i.c, DO_STEP_STATUS, &mut n), DISCARD);
            assert_eq!((a.get_string_status)(i.c, PENDING_STATUS, &mut s), DISCARD);
        }
        assert_eq!(i.real_status(DO_STEP_STATUS).0, DISCARD);
        assert_eq!(i.boolean_status(DO_STEP_STATUS).0, DISCARD);
        assert!(i.logs().iter().all(|l| l.status != ERROR), "{:?}", i.logs());
    }
}

#[test]
fn two_instances_are_independent() {
    let f = fmu("UR10e_Dynamics");
    let a = Instance::named(f, "a");
    let b = Instance::named(f, "b");
    let c = Instance::named(f, "c");
    assert_eq!(b.setup(0.0), OK);
    assert_eq!(b.enter_init(), OK);
    b.expect_ok(
        b.set_real(&["payload.mass", "step_max"], &[5.0, 5e-4]),
        "b's parameters",
    );
    assert_eq!(b.exit_init(), OK);
    a.init();
    c.init();
    let (mut ta, mut tb) = (0.0, 0.0);
    let mut rec_a = Vec::new();
    for k in 0..30 {
        drive(&a, k);
        let tau: Vec<f64> = (0..6).map(|j| -(k as f64) * 0.3 * j as f64).collect();
        assert_eq!(b.set_real(&names("tau", 6), &tau), OK);
        assert_eq!(a.step(ta, 1e-3), OK);
        ta += 1e-3;
        if k == 10 {
            b.expect_error(b.step(tb + 1.0, 1e-3), "b: a wrong communication point");
            assert_eq!(b.reset(), OK);
            b.init();
            tb = 0.0;
        }
        assert_eq!(b.step(tb, 1e-3), OK);
        tb += 1e-3;
        rec_a.push(a.output_bits());
    }
    let mut tc = 0.0;
    for (k, want) in rec_a.iter().enumerate() {
        drive(&c, k);
        assert_eq!(c.step(tc, 1e-3), OK);
        tc += 1e-3;
        assert_eq!(&c.output_bits(), want, "a's step {k} was influenced by b");
    }
    assert!(a.logs().is_empty(), "{:?}", a.logs());
    assert!(c.logs().is_empty(), "{:?}", c.logs());
    assert!(b.logs().is_empty());

    // Algebraic models: different inputs, different outputs, at the same time.
    let f = fmu("UR10e_FK");
    let p = fresh("UR10e_FK");
    let q = Instance::new(f);
    q.init();
    assert_eq!(p.set_real(&["q[1]"], &[FRAC_PI_2]), OK);
    assert_close(&q.real(&["x", "y", "z"]), &HOME_XYZ, 1e-9, "q at home");
    assert_close(
        &p.real(&["x", "y"]),
        &[-HOME_XYZ[1], HOME_XYZ[0]],
        1e-9,
        "p rotated",
    );
}

#[test]
fn observer_with_an_unstable_gain_warns_once_and_discards_before_overflow() {
    // K h = 50 * 0.05 = 2.5 >= 2: the discrete recursion amplifies the residual by 1.5 a step.
    let i = fresh("UR10e_MomentumObserver");
    let mut t = 0.0;
    let mut discarded = None;
    for k in 0..1000 {
        let s = i.step(t, 0.05);
        if s == DISCARD {
            discarded = Some(k);
            break;
        }
        assert_eq!(s, OK, "step {k}: {:?}", i.logs());
        t += 0.05;
    }
    assert!(
        discarded.is_some(),
        "the diverging observer was never stopped"
    );
    let logs = i.logs();
    let warnings: Vec<_> = logs.iter().filter(|l| l.status == WARNING).collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].message.contains("unstable"));
    assert!(logs
        .iter()
        .any(|l| l.status == DISCARD && l.category == "logStatusDiscard"));
    // Every output is still finite, and the master is told to stop.
    let r = i.real(&names("r", 6));
    assert!(r.iter().all(|x| x.is_finite()), "{r:?}");
    assert_eq!(i.boolean_status(3), (OK, 1));
}

#[test]
fn ik_outputs_after_a_step_equal_a_fresh_evaluation() {
    // After a step the IK evaluates against its new reference; setting the same inputs again
    // forces another evaluation, which must give the same bits (outputs are a function of the
    // inputs and the committed state only).
    let i = fresh("UR10e_IK");
    let outputs: Vec<String> = i.md().names("output", "Real");
    let mut t = 0.0;
    for k in 0..200 {
        drive(&i, k);
        assert_eq!(i.step(t, 1e-3), OK);
        t += 1e-3;
        let after_step = bits(&i.real(&outputs));
        drive(&i, k);
        let fresh_eval = bits(&i.real(&outputs));
        assert_eq!(after_step, fresh_eval, "step {k}");
    }
}
