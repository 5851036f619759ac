"""The FMI 3.0 archives (fmu/fmi3/*.fmu) through fmpy: each validates; each UR10e model simulates
in Co-Simulation and in Model Exchange (CVode) with its arrays as arrays ((6,), (3,3), (6,6));
and the same inputs through the FMI 2.0 archive (fmu/*.fmu) and the FMI 3.0 archive give the
same bits, element by element, in both interfaces, the observer alarming at the same time on
the same joint."""

from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMI3 = ROOT / "fmu" / "fmi3"
FMI2 = ROOT / "fmu"
IDS = sorted(p.stem for p in (ROOT / "modelDescription" / "fmi3").glob("*.xml"))
UR10E = ["UR10e_FK", "UR10e_IK", "UR10e_InverseDynamics", "UR10e_Dynamics",
         "UR10e_MomentumObserver", "UR10e_ComputedTorque", "UR10e_CircleTrajectory", "UR10e"]

Q = [0.1, -1.2, 1.3, -1.0, -1.4, 0.2]
TAU = [10.0, -60.0, -20.0, 1.0, -1.0, 0.5]
# Inputs away from the defaults, so every model computes something that moves.
STARTS = {
    "UR10e_FK": {"q": Q, "qd": [0.1, 0.2, -0.1, 0.3, 0.1, -0.2]},
    "UR10e_InverseDynamics": {"q": Q, "qd": [0.1] * 6, "qdd": [0.5, -0.5, 0.2, 0.1, 0.0, 1.0]},
    "UR10e_Dynamics": {"tau": TAU},
    "UR10e_MomentumObserver": {"q": Q, "qd": [0.1] * 6, "tau": TAU},
    "UR10e_ComputedTorque": {"q": Q, "qd": [0.05] * 6},
    # A 20 N.m push on joint 2 from the start: the built-in observer alarms on it.
    "UR10e": {"tau_ext": [0.0, 20.0, 0.0, 0.0, 0.0, 0.0]},
}


def fmi2_starts(starts, md2):
    """The same start values under FMI 2.0's element names."""
    out = {}
    for name, values in starts.items():
        for i, v in enumerate(values, 1):
            out[f"{name}[{i}]"] = v
    known = {v.name for v in md2.modelVariables}
    assert set(out) <= known
    return out


def run(path, fmi_type, starts, stop=0.03):
    kwargs = dict(fmi_type=fmi_type, stop_time=stop, output_interval=1e-3, start_values=starts,
                  validate=False)
    if fmi_type == "ModelExchange":
        kwargs.update(solver="CVode", relative_tolerance=1e-8)
    else:
        kwargs.update(step_size=1e-3)
    return simulate_fmu(str(path), **kwargs)


def fmi2_columns(var, result2):
    """The FMI 2.0 columns of an FMI 3.0 array, row-major, as an array of shape (n, *dims)."""
    dims = [d.start for d in var.dimensions]
    dims = [int(d) for d in dims]
    if not dims:
        return result2[var.name]
    if len(dims) == 1:
        names = [f"{var.name}[{i}]" for i in range(1, dims[0] + 1)]
    else:
        names = [f"{var.name}[{i},{j}]" for i in range(1, dims[0] + 1)
                 for j in range(1, dims[1] + 1)]
    cols = np.stack([result2[n] for n in names], axis=-1)
    return cols.reshape((len(result2),) + tuple(dims))


@pytest.mark.parametrize("model", IDS)
def test_every_fmi3_archive_validates(model):
    path = FMI3 / f"{model}.fmu"
    assert path.is_file(), f"{path} is missing: run `cargo run --release`"
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    assert md.fmiVersion == "3.0"
    assert md.modelExchange is not None and md.coSimulation is not None


def test_arrays_come_back_with_their_shapes():
    r = run(FMI3 / "UR10e_FK.fmu", "CoSimulation", STARTS["UR10e_FK"], stop=0.005)
    n = len(r)
    assert r["v"].shape == (n, 6)
    assert r["R"].shape == (n, 3, 3)
    assert r["J"].shape == (n, 6, 6)
    # R is a rotation: orthonormal rows.
    assert np.allclose(r["R"][-1] @ r["R"][-1].T, np.eye(3), atol=1e-12)
    r = run(FMI3 / "UR10e_InverseDynamics.fmu", "CoSimulation",
            STARTS["UR10e_InverseDynamics"], stop=0.002)
    assert r["M"].shape == (len(r), 6, 6)
    assert np.array_equal(r["M"][-1], r["M"][-1].T)


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("model", UR10E)
def test_fmi3_gives_the_bits_of_fmi2(model, fmi_type):
    starts = STARTS.get(model, {})
    md2 = read_model_description(str(FMI2 / f"{model}.fmu"))
    r2 = run(FMI2 / f"{model}.fmu", fmi_type, fmi2_starts(starts, md2))
    r3 = run(FMI3 / f"{model}.fmu", fmi_type, starts)
    assert np.array_equal(r2["time"], r3["time"])
    md3 = read_model_description(str(FMI3 / f"{model}.fmu"))
    compared = 0
    for var in md3.modelVariables:
        if var.causality != "output":
            continue
        a = np.asarray(r3[var.name])
        b = np.asarray(fmi2_columns(var, r2))
        assert a.shape == b.shape, var.name
        if var.type == "Float64":
            assert np.array_equal(a.view(np.uint64), b.astype(np.float64).view(np.uint64)), \
                f"{model} {fmi_type} {var.name}"
        else:
            assert np.array_equal(a.astype(np.int64), b.astype(np.int64)), var.name
        compared += a.size
    assert compared > 0


def test_the_observer_alarms_at_the_same_time_on_the_same_joint():
    starts = STARTS["UR10e"]
    md2 = read_model_description(str(FMI2 / "UR10e.fmu"))
    for fmi_type in ["CoSimulation", "ModelExchange"]:
        r2 = run(FMI2 / "UR10e.fmu", fmi_type, fmi2_starts(starts, md2), stop=0.05)
        r3 = run(FMI3 / "UR10e.fmu", fmi_type, starts, stop=0.05)
        first2 = np.argmax(r2["collision"])
        first3 = np.argmax(r3["collision"])
        assert r3["collision"][first3], f"{fmi_type}: no alarm in 50 ms"
        assert r2["time"][first2] == r3["time"][first3]
        assert r2["collision_joint"][first2] == r3["collision_joint"][first3] == 2


def test_the_experiment_on_the_fmi3_archives_is_the_fmi2_one():
    """examples/chain.py (what circle_experiment.py --fmi 3 runs) with its vectors as FMI 3.0
    arrays: the same residuals, states and alarm, bit for bit, over 0.3 s with a push."""
    import sys
    sys.path.insert(0, str(ROOT / "examples"))
    import chain
    logs = []
    for fmi in (2, 3):
        s = chain.Setup(stop=0.3, contact_joint=2, contact_magnitude=20.0, contact_onset=0.1,
                        contact_duration=0.1, fmi=fmi)
        logs.append(chain.run(s, full=True))
    a, b = logs
    for key in ("r", "q", "qd", "tau", "r_builtin", "tcp", "q_ref"):
        assert np.array_equal(a[key].view(np.uint64), b[key].view(np.uint64)), key
    assert np.array_equal(a["collision"], b["collision"])
    assert np.array_equal(a["collision_joint"], b["collision_joint"])
    assert a["collision"].any()


def test_event_mode_with_early_return_in_fmpy_gives_the_fmi2_bits():
    """fmpy with use_event_mode and early_return_allowed: the whole robot's observer samples are
    events at every 1 ms step; the outputs stay the FMI 2.0 archive's, bit for bit, and the
    alarm comes at the same time on the same joint."""
    starts = STARTS["UR10e"]
    md2 = read_model_description(str(FMI2 / "UR10e.fmu"))
    r2 = run(FMI2 / "UR10e.fmu", "CoSimulation", fmi2_starts(starts, md2), stop=0.03)
    r3 = simulate_fmu(str(FMI3 / "UR10e.fmu"), fmi_type="CoSimulation", stop_time=0.03,
                      output_interval=1e-3, step_size=1e-3, start_values=starts,
                      use_event_mode=True, early_return_allowed=True, validate=False)
    # fmpy records the points after the events as well: compare at the FMI 2.0 points.
    keep = np.searchsorted(r3["time"], r2["time"], side="right") - 1
    assert np.array_equal(r3["time"][keep], r2["time"])
    for name in ("q", "qd", "r"):
        a = np.asarray(r3[name])[keep]
        b = fmi2_columns(next(v for v in read_model_description(str(FMI3 / "UR10e.fmu")).modelVariables
                              if v.name == name), r2)
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name
    assert np.array_equal(np.asarray(r3["collision"])[keep], r2["collision"])
