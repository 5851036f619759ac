"""UR10e_CollisionExperiment, the native experiment in one FMU (src/models/experiment.rs): bit for
bit the fmpy-driven chain of examples/chain.py at every 1 ms point, the document's alarm, one long
step against 5000 short ones, the FMU state mid-run, and Model Exchange under CVode."""

import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import fmu_path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
import chain  # noqa: E402
from fmu_session import Fmu, vec  # noqa: E402

NAME = "UR10e_CollisionExperiment"
PUSH = {"contact.joint": 2, "contact.magnitude": 20.0, "contact.start": 2.0, "contact.duration": 0.5}
H = 1e-3
REALS = (vec("q") + vec("qd") + ["x", "y", "z", "quat.w", "quat.x", "quat.y", "quat.z"]
         + ["ref.x", "ref.y", "ref.z", "ref.quat.w", "ref.quat.x", "ref.quat.y", "ref.quat.z"]
         + ["tracking_error"] + vec("tau") + vec("r") + ["first_alarm_time"])


def native(start_values=None):
    return Fmu(NAME, start_values, path=str(fmu_path(NAME))).start()


def run_native(n, start_values=None):
    """n points at 1 ms steps: every Real output and the flags, read at each point before its step."""
    fmu = native(start_values)
    port = fmu.port(REALS)
    out = np.empty((n, len(REALS)))
    flags = np.empty((n, 3), int)
    for k in range(n):
        out[k] = port.get()
        flags[k] = fmu.flag("collision"), fmu.integer("collision_joint"), fmu.integer("first_alarm_joint")
        fmu.step(k * H, H)
    fmu.close()
    return {name: out[:, i] for i, name in enumerate(REALS)}, flags


def test_validates():
    assert validate_fmu(str(fmu_path(NAME))) == []


def test_equals_the_fmpy_driven_chain_bit_for_bit():
    """The nominal run with the document's push, 5 s: every output at every 1 ms point."""
    stop = 5.0
    n = int(round(stop / H))
    ref = chain.run(chain.Setup(stop=stop, contact_joint=2, contact_magnitude=20.0, contact_onset=2.0,
                                contact_duration=0.5), full=True)
    out, flags = run_native(n, PUSH)
    col = lambda base: np.column_stack([out[x] for x in vec(base)])  # noqa: E731
    for name, mine, theirs in [("q", col("q"), ref["q"]), ("qd", col("qd"), ref["qd"]),
                               ("tau", col("tau"), ref["tau"]), ("r", col("r"), ref["r"]),
                               ("tcp", np.column_stack([out["x"], out["y"], out["z"]]), ref["tcp"]),
                               ("reference", np.column_stack([out["ref.x"], out["ref.y"], out["ref.z"]]),
                                ref["target"])]:
        assert np.array_equal(mine, theirs), f"{name}: largest difference {np.abs(mine - theirs).max():.3e}"
    assert np.array_equal(flags[:, 0].astype(bool), ref["collision"])
    assert np.array_equal(flags[:, 1], ref["collision_joint"])
    # The document's alarm: 6 ms after the push, on joint 2; -1 and 0 before it.
    k = int(np.argmax(ref["collision"]))
    assert ref["t"][k] == pytest.approx(2.006, abs=1e-12)
    assert out["first_alarm_time"][k] == ref["t"][k] and flags[k, 2] == 2
    assert (out["first_alarm_time"][:k] == -1).all() and (flags[:k, 2] == 0).all()
    err = np.hypot(np.hypot(out["x"] - out["ref.x"], out["y"] - out["ref.y"]), out["z"] - out["ref.z"])
    assert np.allclose(out["tracking_error"], err, rtol=1e-12, atol=1e-15)


def test_no_alarm_without_the_push():
    fmu = native()
    fmu.step(0.0, 5.0)
    assert fmu.get(["first_alarm_time"])[0] == -1.0 and fmu.integer("first_alarm_joint") == 0
    assert not fmu.flag("collision")
    fmu.close()


def test_one_long_step_equals_5000_short_ones():
    long = native(PUSH)
    long.step(0.0, 5.0)
    short = native(PUSH)
    for k in range(5000):
        short.step(k * H, H)
    names = REALS + ["qdd[1]", "qdd[6]"]
    assert np.array_equal(long.get(names), short.get(names))
    assert (long.flag("collision"), long.integer("collision_joint")) == (short.flag("collision"),
                                                                         short.integer("collision_joint"))
    assert long.get(["first_alarm_time"])[0] == pytest.approx(2.006, abs=1e-12)
    long.close()
    short.close()


def test_fmu_state_round_trip_mid_run_continues_bit_for_bit():
    a = native(PUSH)
    a.step(0.0, 1.95)
    state = a.fmu.serializeFMUstate(a.fmu.getFMUstate())
    a.step(1.95, 0.3)
    want = a.get(REALS)
    b = native()  # other parameters: the state brings the push's back
    b.fmu.setFMUstate(b.fmu.deSerializeFMUstate(state))
    b.step(1.95, 0.3)
    assert np.array_equal(b.get(REALS), want)
    a.close()
    b.close()


def test_model_exchange_under_cvode_agrees_with_co_simulation():
    """ME: the plant's q, qd are continuous states (CVode), the chain runs at the 1 ms time
    events. The residuals agree with CS to the observer's tolerance of the ME observer test
    (1e-6 N.m), the joint angles to 1e-7 rad, and the alarm is the same."""
    stop = 2.2
    outs = vec("r") + vec("q") + ["collision", "collision_joint", "first_alarm_time"]
    me = simulate_fmu(str(fmu_path(NAME)), fmi_type="ModelExchange", record_events=False, solver="CVode",
                      relative_tolerance=1e-12, stop_time=stop, output_interval=H, start_values=PUSH,
                      output=outs)
    cs, _ = run_native(int(round(stop / H)) + 1, PUSH)
    r_me = np.column_stack([me[x] for x in vec("r")])
    r_cs = np.column_stack([cs[x] for x in vec("r")])
    q_me = np.column_stack([me[x] for x in vec("q")])
    q_cs = np.column_stack([cs[x] for x in vec("q")])
    assert r_me.shape == r_cs.shape
    dr, dq = np.abs(r_me - r_cs).max(), np.abs(q_me - q_cs).max()
    print(f"ME (CVode 1e-12) vs CS: |r| {dr:.1e} N.m, |q| {dq:.1e} rad")
    assert dr < 1e-6 and dq < 1e-7
    assert me["first_alarm_time"][-1] == pytest.approx(2.006, abs=1e-9)
    assert me["collision_joint"][-1] == 2
