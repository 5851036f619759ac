//! The exact Jacobians of the models that provide them ([`Model::jacobian`]) against central
//! differences of their own `evaluate` at random points, in Co-Simulation (outputs with
//! respect to the inputs) and Model Exchange (also with respect to the continuous states), for
//! every robot; and their nonzeros within the declared dependencies.

use super::jacobian::Jacobian;
use super::variables::{Causality, ModelInfo, Values, VarType};
use super::{visit_all, Model, ModelVisitor, NoLog};
use crate::robot::testutil::Rng;

/// A random point near the start values: each Real input moved by up to `scale(unit)`, the
/// states (ME) drawn around the start state.
fn random_point(info: &ModelInfo, rng: &mut Rng) -> Values {
    let mut v = Values(info.start_values());
    for d in &info.variables {
        if d.causality == Causality::Input && d.ty == VarType::Real {
            let scale = match d.unit {
                Some("N.m") => 20.0,
                Some("rad/s2") => 3.0,
                _ => 0.8,
            };
            v.0[d.vr as usize] += rng.uniform(-scale, scale);
        }
    }
    v
}

/// The Real outputs at `values` (and, in ME, at the states `x`) of a copy of `m`.
fn outputs<M: Model>(m: &M, values: &Values, x: Option<&[f64]>, rows: &[u32]) -> Vec<f64> {
    let mut m = *m;
    let mut v = Values(values.0.clone());
    if let Some(x) = x {
        m.set_states(x);
    }
    m.evaluate(&mut v, &mut NoLog);
    rows.iter().map(|&r| v.get(r)).collect()
}

struct Check {
    /// Only the models whose identifier ends with one of these.
    models: &'static [&'static str],
    checked: Vec<String>,
    failures: Vec<String>,
}

impl ModelVisitor for Check {
    fn visit<M: Model>(&mut self) {
        let info = M::info();
        if !info.directional_derivatives
            || !self.models.iter().any(|s| info.identifier.ends_with(s))
        {
            return;
        }
        let mut rng = Rng::new(1900 + info.identifier.len() as u64);
        let mut worst: f64 = 0.0;
        for me in [false, true] {
            let n_states = info.me.states.len();
            for _ in 0..8 {
                let mut values = random_point(info, &mut rng);
                let mut m = M::new(&values);
                if me {
                    m.model_exchange();
                }
                m.start(&values, &mut NoLog, 0.0, true);
                let mut x = vec![0.0; n_states];
                if me {
                    m.states(&mut x);
                    for (i, xi) in x.iter_mut().enumerate() {
                        // Angles anywhere, speeds up to 2 rad/s.
                        *xi = if i < n_states / 2 {
                            rng.uniform(-3.0, 3.0)
                        } else {
                            rng.uniform(-2.0, 2.0)
                        };
                    }
                    m.set_states(&x);
                }
                m.evaluate(&mut values, &mut NoLog);
                let mut jac = Jacobian::new(info, me);
                if let Err(e) = m.jacobian(&values, &mut jac) {
                    self.failures
                        .push(format!("{}: refused: {e}", info.identifier));
                    return;
                }
                jac.finish();
                let rows = jac.unknowns().to_vec();
                let state_vrs: Vec<u32> = info.me.states.iter().map(|s| s.state).collect();
                for (c, &known) in jac.knowns().to_vec().iter().enumerate() {
                    let h = 1e-6;
                    let (plus, minus) = match state_vrs.iter().position(|&s| s == known) {
                        Some(k) if me => {
                            let (mut xp, mut xm) = (x.clone(), x.clone());
                            xp[k] += h;
                            xm[k] -= h;
                            (
                                outputs(&m, &values, Some(&xp), &rows),
                                outputs(&m, &values, Some(&xm), &rows),
                            )
                        }
                        _ => {
                            let (mut vp, mut vm) =
                                (Values(values.0.clone()), Values(values.0.clone()));
                            vp.0[known as usize] += h;
                            vm.0[known as usize] -= h;
                            let xs = me.then_some(&x[..]);
                            (outputs(&m, &vp, xs, &rows), outputs(&m, &vm, xs, &rows))
                        }
                    };
                    for (r, &unknown) in rows.iter().enumerate() {
                        let fd = (plus[r] - minus[r]) / (2.0 * h);
                        let an = jac.at(r, c);
                        // Relative to the row's scale (its largest entry, at least 1).
                        let scale = (0..jac.knowns().len())
                            .map(|k| jac.at(r, k).abs())
                            .fold(1.0, f64::max);
                        let err = (an - fd).abs() / scale;
                        worst = worst.max(err);
                        let name = |vr: u32| &info.variables[vr as usize].name;
                        if err > 1e-6 {
                            self.failures.push(format!(
                                "{} (ME {me}): d {}/d {} = {an:e}, central difference {fd:e}",
                                info.identifier,
                                name(unknown),
                                name(known)
                            ));
                        }
                        let declared = info.variables[unknown as usize].depends.contains(&known)
                            || unknown == known;
                        if an != 0.0 && !declared {
                            self.failures.push(format!(
                                "{} (ME {me}): d {}/d {} = {an:e} is not a declared dependency",
                                info.identifier,
                                name(unknown),
                                name(known)
                            ));
                        }
                    }
                }
            }
        }
        self.checked.push(format!(
            "{}: worst relative error {worst:.1e}",
            info.identifier
        ));
    }
}

fn run(models: &'static [&'static str], expect: usize) {
    let mut c = Check {
        models,
        checked: Vec::new(),
        failures: Vec::new(),
    };
    visit_all(&mut c);
    c.failures.truncate(20);
    assert!(c.failures.is_empty(), "{:#?}", c.failures);
    eprintln!("{:#?}", c.checked);
    assert_eq!(c.checked.len(), expect, "{:?}", c.checked);
}

#[test]
fn inverse_dynamics_and_computed_torque_jacobians_match_central_differences() {
    run(&["_InverseDynamics", "_ComputedTorque"], 8);
}

/// `UR10e_Dynamics` and the whole robot `UR10e` (identifier without a suffix).
#[test]
fn plant_jacobians_match_central_differences() {
    run(&["_Dynamics", "UR10e", "UR3e", "UR5e", "UR16e"], 8);
}
