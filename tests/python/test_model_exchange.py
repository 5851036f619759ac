"""Model Exchange: every FMU under fmpy's ME simulation (CVode and the explicit Euler solver),
the ME plant against the CS plant and MuJoCo, the sampled observer in ME against the CS run, and
the modelDescription's ME view."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

import reference as ref
from conftest import fmu_path
from interface_spec import REQUIRED_FMUS, vec

STATE = vec("q") + vec("qd")
PLANTS = ("UR10e_Dynamics", "UR10e")


def md_of(identifier):
    return read_model_description(str(fmu_path(identifier)))


@pytest.mark.parametrize("identifier", REQUIRED_FMUS)
def test_model_description_declares_model_exchange(identifier):
    md = md_of(identifier)
    me = md.modelExchange
    assert me is not None and md.coSimulation is not None
    assert me.modelIdentifier == md.coSimulation.modelIdentifier == identifier
    assert me.canGetAndSetFMUstate and me.canSerializeFMUstate
    # (which models provide them: test_derivatives.py)
    assert me.providesDirectionalDerivative == md.coSimulation.providesDirectionalDerivative
    assert me.needsCompletedIntegratorStep == (identifier == "UR10e_IK")
    assert md.numberOfEventIndicators == 0
    if identifier in PLANTS:
        assert md.numberOfContinuousStates == 12
        states = [d.variable.derivative.name for d in md.derivatives]
        ders = [d.variable.name for d in md.derivatives]
        assert states == STATE
        assert ders == vec("qd") + vec("qdd")
        index = {v.name: k + 1 for k, v in enumerate(md.modelVariables)}
        for d in md.derivatives:
            deps = sorted(v.name for v in d.dependencies)
            if d.variable.name.startswith("qdd"):
                assert deps == sorted(STATE + vec("tau") + vec("tau_ext")), deps
            else:
                assert deps == [d.variable.name], deps
        assert index["q[1]"] < index["qd[1]"]
    else:
        assert md.numberOfContinuousStates == 0 and not md.derivatives
    period = [v for v in md.modelVariables if v.name == "observer.period"]
    if identifier in ("UR10e_MomentumObserver", "UR10e"):
        (p,) = period
        assert (p.causality, p.variability, p.unit, float(p.start)) == ("parameter", "fixed", "s", 1e-3)
        assert float(p.min) > 0 and float(p.max) >= 1e-3
    else:
        assert not period


@pytest.mark.parametrize("solver", ["CVode", "Euler"])
@pytest.mark.parametrize("identifier", REQUIRED_FMUS)
def test_simulate_model_exchange(identifier, solver):
    """fmpy's ME loop with each of its solvers, against the CS run of the same FMU: algebraic
    models give the CS outputs (they read only inputs, parameters and the time), the plants
    stay close to it (Euler at 1e-4 s: first order)."""
    path = str(fmu_path(identifier))
    md = md_of(identifier)
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    T = 0.2
    kw = dict(stop_time=T, output_interval=1e-3, output=outputs)
    me = simulate_fmu(path, fmi_type="ModelExchange", record_events=False, solver=solver,
                      step_size=1e-4 if solver == "Euler" else None, **kw)
    cs = simulate_fmu(path, fmi_type="CoSimulation", step_size=1e-3, **kw)
    assert len(me) == len(cs) == 201
    assert np.allclose(me["time"], cs["time"], rtol=0, atol=1e-12)
    for n in outputs:
        assert np.all(np.isfinite(me[n])), n
    if identifier in PLANTS:
        # The joint angles (the accelerations of the whipping wrists differ far more).
        compared = vec("q")
        tol = 1e-2 if solver == "Euler" else 1e-6
    else:
        compared = outputs
        tol = 1e-12
    worst = max(np.abs(me[n] - cs[n]).max() for n in compared)
    print(f"{identifier} ME {solver} vs CS over {T} s: max output difference {worst:.1e}")
    assert worst < tol, worst


def _zoh_table(times, values, names):
    """A piecewise-constant input (zero-order hold of `values[k]` on [t_k, t_k+1)): each
    sample point appears twice, so fmpy's ME loop sees an input event there and applies the new
    value after it, as a CS step from t_k holds it."""
    rows = []
    for k, t in enumerate(times):
        if k > 0:
            rows.append((t, *values[k - 1]))
        rows.append((t, *values[k]))
    return np.array(rows, dtype=[("time", "f8")] + [(n, "f8") for n in names])


def _cs_plant(dyn_fmu, instances, taus, h, tolerance):
    inst = instances(dyn_fmu, tolerance=tolerance)
    qs = [inst.get_real(vec("q"))]
    for tau in taus:
        inst.set("tau", tau)
        inst.do_step(h)
        qs.append(inst.get_real(vec("q")))
    return np.array(qs)


def _me_plant(taus, h, T, rtol):
    times = np.arange(len(taus)) * h
    table = None if not taus.any() else _zoh_table(times, taus, vec("tau"))
    res = simulate_fmu(str(fmu_path("UR10e_Dynamics")), fmi_type="ModelExchange", record_events=False, solver="CVode",
                       relative_tolerance=rtol, stop_time=T, output_interval=h, input=table,
                       output=vec("q"))
    return np.column_stack([res[n] for n in vec("q")])


def _gravity_torque(id_fmu, instances, q):
    inst = instances(id_fmu, inputs={"q": q})
    return inst.get_real(vec("g"))


def _sinusoids(g0, t):
    amp = np.array([60.0, 120.0, 60.0, 1.0, 1.0, 0.05])
    freq = np.array([1.0, 1.5, 2.0, 2.5, 3.0, 3.5])
    return g0 + amp * np.sin(2 * np.pi * freq * t)


# The largest |q_ME - q_CS| over 1 s by fmpy's CVode (BDF) relative tolerance (measured: free fall
# 5.4e-6 at 1e-10, 6.9e-8 at 1e-12; the whipping wrist 3 carries it, joints 1-3 stay within
# 2.3e-8 at 1e-10): CVode's global error is about 5e4 times its tolerance on this motion, so the
# 1e-7 rad match needs rtol 1e-12.
ME_PLANT_TOLERANCE = {1e-10: 2e-5, 1e-12: 1e-7}


@pytest.mark.parametrize("rtol", sorted(ME_PLANT_TOLERANCE))
@pytest.mark.parametrize("motion", ["free fall", "sinusoids"])
def test_me_plant_matches_the_cs_plant_and_mujoco(dyn_fmu, id_fmu, instances, motion, rtol):
    """UR10e_Dynamics in ME, integrated by fmpy's CVode, against the CS plant (solver 0, master
    tolerance 1e-12, 1 ms steps) under the same zero-order-hold torques (an input event every
    1 ms in ME) over 1 s, and against MuJoCo's RK4 at 1e-5 s."""
    T, h = 1.0, 1e-3
    n = int(round(T / h))
    t = np.arange(n) * h
    if motion == "free fall":
        taus = np.zeros((n, 6))
    else:
        g0 = _gravity_torque(id_fmu, instances, ref.Q_INIT)
        taus = np.array([_sinusoids(g0, tk) for tk in t])
    q_cs = _cs_plant(dyn_fmu, instances, taus, h, 1e-12)
    q_me = _me_plant(taus, h, T, rtol)
    assert q_me.shape == q_cs.shape == (n + 1, 6)
    err = np.abs(q_me - q_cs).max()
    mj = ref.default_mujoco()
    held = lambda tk, q, qd: taus[min(int(np.floor(tk / h + 1e-9)), n - 1)]  # noqa: E731
    _, q_mj, _ = mj.trajectory(ref.Q_INIT, np.zeros(6), held, 1e-5, T)
    err_mj = np.abs(q_me - q_mj[::100]).max()
    print(f"{motion}: |q_ME(CVode {rtol:.0e}) - q_CS(solver 0, 1e-12)| max {err:.2e} rad, "
          f"|q_ME - q_MuJoCo(RK4 1e-5 s)| max {err_mj:.2e} rad, max |q - q0| "
          f"{np.abs(q_cs - q_cs[0]).max():.2f} rad")
    assert err < ME_PLANT_TOLERANCE[rtol]
    assert err_mj < ME_PLANT_TOLERANCE[rtol] + 1e-7


def _collision_inputs(g0, T, h):
    """Holding torques g(q0) on tau, the 20 N.m joint-2 pulse from 2.0 s to 2.5 s on tau_ext."""
    names = vec("tau") + ["tau_ext[2]"]
    rows = [(0.0, *g0, 0.0), (2.0, *g0, 0.0), (2.0, *g0, 20.0), (2.5, *g0, 20.0),
            (2.5, *g0, 0.0), (T, *g0, 0.0)]
    return np.array(rows, dtype=[("time", "f8")] + [(n, "f8") for n in names])


def test_observer_in_model_exchange(id_fmu, instances):
    """UR10e in ME (fmpy's CVode), held at the home pose by g(q) with the 20 N.m joint-2 pulse
    from 2.0 s to 2.5 s: the sampled observer (1 ms) raises collision on joint 2 within 10 ms of
    2.0 s, never before; its residuals are those of the CS observer fed with the ME plant's
    joint states at 1 ms (to 1e-9 N.m: the same recursion), and stay within 1e-6 N.m of the
    whole CS run at 1 ms steps (where the two integrators' plant states differ by ~1e-10)."""
    T, h = 3.0, 1e-3
    g0 = _gravity_torque(id_fmu, instances, ref.Q_INIT)
    table = _collision_inputs(g0, T, h)
    outs = vec("r") + ["collision", "collision_joint"] + vec("q") + vec("qd")
    path = str(fmu_path("UR10e"))
    me = simulate_fmu(path, fmi_type="ModelExchange", record_events=False, solver="CVode", relative_tolerance=1e-12,
                      stop_time=T, output_interval=h, input=table, output=outs)
    # The CS run at 1 ms, the same torques at the communication points (t_k in [2.0, 2.5)).
    from conftest import load_model
    cs_inst = instances(load_model("UR10e"), tolerance=1e-12)
    n = int(round(T / h))
    r_cs = [cs_inst.get_real(vec("r"))]
    for k in range(n):
        cs_inst.set("tau", g0)
        cs_inst.set("tau_ext[2]", 20.0 if 2000 <= k < 2500 else 0.0)
        cs_inst.do_step(h)
        r_cs.append(cs_inst.get_real(vec("r")))
    r_cs = np.array(r_cs)
    r_me = np.column_stack([me[x] for x in vec("r")])
    # The CS observer fed with the ME plant's samples.
    obs = instances(load_model("UR10e_MomentumObserver"))
    q_me = np.column_stack([me[x] for x in vec("q")])
    qd_me = np.column_stack([me[x] for x in vec("qd")])
    r_obs = []
    for k in range(n + 1):
        obs.set("q", q_me[k])
        obs.set("qd", qd_me[k])
        obs.set("tau", g0)
        r_obs.append(obs.get_real(vec("r")))
        if k < n:
            obs.do_step(h)
    same_recursion = np.abs(r_me - np.array(r_obs)).max()
    assert r_me.shape == r_cs.shape
    t = me["time"]
    alarm = me["collision"].astype(bool)
    first = t[np.argmax(alarm)]
    joints = set(me["collision_joint"][alarm])
    false_alarm = alarm[t < 2.0].any()
    diff = np.abs(r_me - r_cs).max()
    held_diff = np.abs(r_me[t < 2.0] - r_cs[t < 2.0]).max()
    floor = np.abs(r_me[t < 2.0]).max()
    print(f"ME observer: first alarm at {first:.3f} s (joint {sorted(joints)}), residual floor "
          f"before the pulse {floor:.1e} N.m, peak r[2] {r_me[:, 1].max():.3f} N.m, "
          f"|r_ME - r_CS| max {diff:.1e} N.m (before the pulse {held_diff:.1e}), "
          f"|r_ME - r_CS observer on the ME states| max {same_recursion:.1e} N.m")
    assert not false_alarm
    assert 2.0 <= first <= 2.010
    assert joints == {2}
    assert held_diff < 1e-9
    assert same_recursion < 1e-9
    assert diff < 1e-6
