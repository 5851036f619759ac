"""FMI 2.0 behaviour promised by INTERFACE.md (common to all FMUs): logging, parameters, time,
step checks, FMU state across processes, default experiments."""

import ctypes
import math
import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import fmpy

import reference as ref
from conftest import HERE, fmu_path, load_model
from fmu_helpers import (COMPONENT_ENVIRONMENT, ENV_SEEN, FMI2_DISCARD, FMI2_ERROR, FMI2_OK,
                         FMI2_WARNING, FMICallError)
from interface_spec import REQUIRED_FMUS, vec

H = 1e-3


def test_logging_goes_to_the_callback_only(capfd, instances):
    """Warnings, errors and discards reach the master's logger with declared categories and the
    master's componentEnvironment; nothing is printed to stdout / stderr."""
    capfd.readouterr()
    # Only this test's calls: fmpy's logger proxy is one per process, so logs of other tests'
    # FMUs instantiated with other callbacks (test_container's, whose environment is NULL) can
    # reach this callback too.
    ENV_SEEN.clear()
    ik = instances(load_model("UR10e_IK"), inputs={"x": 5.0})
    ik.vec("q")                                       # unreachable: a warning
    dyn = instances(load_model("UR10e_Dynamics"), params={"step_max": 1e-7})
    dyn.do_step(0.5, allow=(FMI2_DISCARD,))           # refused: a discard
    obs = instances(load_model("UR10e_MomentumObserver"))
    with pytest.raises(FMICallError):
        obs.set("q[1]", float("inf"))                 # invalid value: an error
    out, err = capfd.readouterr()
    assert out == "" and err == "", (out, err)
    for inst, status in ((ik, FMI2_WARNING), (dyn, FMI2_DISCARD), (obs, FMI2_ERROR)):
        assert any(m[0] == status for m in inst.log), (inst.model.identifier, inst.log)
        declared = {c.name for c in inst.model.md.logCategories}
        assert declared, inst.model.identifier
        assert {m[1] for m in inst.log} <= declared, (inst.log, declared)
    assert ENV_SEEN == {COMPONENT_ENVIRONMENT}, ENV_SEEN


def test_fixed_parameters_refused_after_initialization(instances):
    dyn = instances(load_model("UR10e_Dynamics"))
    with pytest.raises(FMICallError):
        dyn.set("step_max", 1e-4)
    assert dyn.last_status == FMI2_ERROR
    dyn2 = instances(load_model("UR10e_Dynamics"))
    with pytest.raises(FMICallError):
        dyn2.set("inertia_model", 1)
    ik = instances(load_model("UR10e_IK"))
    with pytest.raises(FMICallError):
        ik.set("q_init", np.zeros(6))
    # tunable ones are fine between steps
    ik2 = instances(load_model("UR10e_IK"))
    ik2.do_step(H)
    assert ik2.set("branch", 2) == FMI2_OK
    assert ik2.set("tcp.z", 0.1) == FMI2_OK
    obs = instances(load_model("UR10e_MomentumObserver"))
    obs.do_step(H)
    assert obs.set("threshold", [6, 6, 6, 3, 3, 3]) == FMI2_OK
    with pytest.raises(FMICallError):
        instances(load_model("UR10e_MomentumObserver")).set("K", [10.0] * 6)


@pytest.mark.parametrize("identifier", REQUIRED_FMUS)
def test_communication_point_tolerance_and_bad_steps(identifier, instances):
    model = load_model(identifier)
    inst = instances(model, start_time=2.0)
    assert inst.do_step(H, t=2.0) == FMI2_OK
    # within 1e-9 * max(1, |t|) of the instance's time: accepted, the master's point is truth
    t = 2.0 + H + 1.5e-9
    assert inst.do_step(H, t=t) == FMI2_OK
    assert inst.do_step(H, t=t + H) == FMI2_OK
    # a fresh instance at t = 0: wrong communication point, non-positive or non-finite step
    for bad_t, bad_h in ((1e-8, H), (0.0, 0.0), (0.0, -H), (0.0, float("nan")),
                         (0.0, float("inf"))):
        fresh = instances(model, start_time=0.0)
        st = fresh._f["fmi2DoStep"](fresh.c, bad_t, bad_h, 1)
        assert st == FMI2_ERROR, (identifier, bad_t, bad_h, st)
    st = inst._f["fmi2DoStep"](inst.c, t + 2 * H + 1e-7, H, 1)
    assert st == FMI2_ERROR
    # error state: only reset (or set state) recovers
    assert inst._f["fmi2DoStep"](inst.c, t + 2 * H, H, 1) == FMI2_ERROR
    inst.reset()
    inst.setup(0.0)
    inst.enter_init()
    inst.exit_init()
    assert inst.do_step(H) == FMI2_OK


def test_friction_stability_warning():
    """A plant whose friction breaks step_max (viscous + coulomb/eps) / m_eff < 2.7 warns at
    initialization, naming the joint and the largest safe step_max."""
    dyn = load_model("UR10e_Dynamics")
    coulomb = np.array([0, 0, 0, 0, 0, 1.0])
    inst = dyn.instantiate(params={"friction.coulomb": coulomb})
    try:
        warnings = [m[2] for m in inst.log if m[0] == FMI2_WARNING]
        assert warnings, inst.log
        Minv = np.linalg.inv(ref.mass_matrix(ref.Q_INIT))
        m_eff = 1.0 / Minv[5, 5]
        safe = 2.7 * m_eff / (1.0 / 0.1)
        text = " ".join(warnings)
        assert "6" in text
        numbers = [float(x) for x in re.findall(r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?", text)]
        assert any(abs(x - safe) <= 0.05 * safe for x in numbers), (text, safe)
    finally:
        inst.free()
    # within the limit: no warning
    inst = dyn.instantiate(params={"friction.coulomb": coulomb, "step_max": 0.5 * safe})
    try:
        assert not [m for m in inst.log if m[0] == FMI2_WARNING], inst.log
    finally:
        inst.free()


def test_serialized_state_restores_in_another_process(tmp_path, instances):
    dyn = load_model("UR10e_Dynamics")
    q0 = ref.Q_INIT + 0.3
    a = instances(dyn, params={"q0": q0})
    tau = ref.gravity(q0) + 1.0
    for _ in range(100):
        a.set("tau", tau)
        a.do_step(H)
    st = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(st)
    a.fmu.freeFMUstate(st)
    for _ in range(100):
        a.set("tau", tau)
        a.do_step(H)
    expected = a.get_real(vec("q") + vec("qd"))
    (tmp_path / "state.bin").write_bytes(bytes(blob))
    script = textwrap.dedent(f"""
        import sys, numpy as np
        sys.path.insert(0, {str(HERE)!r})
        from fmu_helpers import FMUModel
        m = FMUModel({str(fmu_path("UR10e_Dynamics"))!r})
        b = m.instantiate()
        blob = open({str(tmp_path / "state.bin")!r}, "rb").read()
        s = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(s)
        b.fmu.freeFMUstate(s)
        b.time = 0.1
        tau = np.array({list(tau)!r})
        for _ in range(100):
            b.set("tau", tau)
            b.do_step(1e-3)
        names = ["q[%d]" % i for i in range(1, 7)] + ["qd[%d]" % i for i in range(1, 7)]
        print(" ".join(repr(float(v)) for v in b.get_real(names)))
        m.close()
    """)
    res = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 0, res.stderr
    got = np.array([float(x) for x in res.stdout.split()])
    assert np.all(got == expected), (got, expected)


@pytest.mark.parametrize("identifier", REQUIRED_FMUS)
def test_simulate_default_experiment(identifier):
    """fmpy.simulate_fmu with the FMU's own DefaultExperiment and no inputs."""
    res = fmpy.simulate_fmu(str(fmu_path(identifier)), output_interval=0.01)
    assert abs(res["time"][-1] - 5.0) < 1e-9
    for name in res.dtype.names:
        assert np.all(np.isfinite(res[name].astype(float))), name
    if identifier == "UR10e_Dynamics":
        # 5 s of free fall from q_init at 1 ms RK4: energy stays (rounding, RK4 error)
        e = res["energy"]
        assert np.abs(e - e[0]).max() < 1e-3 * abs(e[0])
    if identifier == "UR10e_FK":
        assert abs(res["x"][-1] + 0.6914) < 1e-12


@pytest.mark.parametrize("identifier", REQUIRED_FMUS)
def test_set_debug_logging_selects_categories(identifier, instances):
    """FMI 2.0 (fmi2SetDebugLogging): with loggingOn = true and nCategories > 0 only the listed
    categories are logged -- also after instantiating with loggingOn = true (all categories)."""
    model = load_model(identifier)
    inst = instances(model, logging_on="instantiate")
    inst.vec("q" if identifier != "UR10e_IK" else "qd")
    assert any(m[1] == "logCalls" for m in inst.log), "loggingOn=true enables every category"
    inst.set_debug_logging(True, ["logStatusError"])
    inst.clear_log()
    inst.do_step(H)
    assert inst.log == [], f"only logStatusError was requested, got {inst.log[:3]}"
    inst.set_debug_logging(True, ["logCalls"])
    inst.clear_log()
    inst.do_step(H)
    assert [m[1] for m in inst.log] == ["logCalls"], inst.log
    inst.set_debug_logging(False)
    inst.clear_log()
    inst.do_step(H)
    assert inst.log == [], inst.log
