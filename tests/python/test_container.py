"""The collision experiment as one FMU (examples/container.py): fmucontainer builds it from the
FMUs in fmu/, fmpy validates it, and at 1 ms steps it detects the 20 N.m push on joint 2 exactly as
the fmpy-driven chain of examples/chain.py does."""

import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
import chain  # noqa: E402
import container  # noqa: E402
from fmu_session import Fmu, vec  # noqa: E402

STOP = 2.6  # s: the push starts at 2.0 s


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    path = tmp_path_factory.mktemp("container") / f"{container.NAME}.fmu"
    q0, qd0 = container.build(path)
    return path, q0, qd0


def test_container_validates_with_the_experiments_interface(built):
    path, _, _ = built
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    assert md.coSimulation.modelIdentifier == container.NAME
    by_causality = {c: [v.name for v in md.modelVariables if v.causality == c] for c in ("input", "output")}
    assert by_causality["input"] == vec("tau_ext")
    assert by_causality["output"] == [n for _, n in container.OUTPUTS]
    # fmucontainer writes no units: build() gives every Real variable its FMU variable's unit.
    units = {v.name: v.unit for v in md.modelVariables if v.type == "Real" and v.name != "time"}
    assert all(units.values()) and {u.name for u in md.unitDefinitions} == set(units.values())
    assert [units[n] for n in ("tau_ext[2]", "q[1]", "qd[1]", "x", "quat.w", "r[2]", "tau[2]")] == [
        "N.m", "rad", "rad/s", "m", "1", "N.m", "N.m"]
    assert units["ur10e_ik.qdd[1]"] == "rad/s2"
    with zipfile.ZipFile(path) as zf:
        names = zf.namelist()
    assert f"binaries/linux64/{container.NAME}.so" in names
    assert f"binaries/win64/{container.NAME}.dll" in names
    assert "documentation/licenses/fmu_manipulation_toolbox.txt" in names


def test_container_starts_the_plant_on_the_circle(built):
    path, q0, qd0 = built
    fmu = Fmu(container.NAME, path=path).start()
    q, qd = fmu.get(vec("q")), fmu.get(vec("qd"))
    fmu.close()
    assert np.array_equal(q, q0) and np.array_equal(qd, qd0)
    assert np.abs(qd0).max() > 0.01, "the circle starts at full speed"


def test_container_detects_the_push_like_the_chain(built):
    path, _, _ = built
    res = container.run(path, STOP)
    t = res["t"]
    t_alarm, joint = container.first_alarm(t, res["collision"], res["collision_joint"])
    assert not res["collision"][t < container.ONSET].any(), "no alarm before the push"
    assert container.ONSET < t_alarm <= container.ONSET + 0.010 and joint == container.JOINT
    assert abs(res["r"][np.searchsorted(t, 2.4), 1] - container.MAGNITUDE) < 0.01

    ref = chain.run(container.chain_setup(STOP), full=True)
    assert container.first_alarm(ref["t"], ref["collision"], ref["collision_joint"]) == (t_alarm, joint)
    # The same FMUs at the same step: the chain logs at t_k before its step, the container after
    # its step to t_k + h, so the container's row k is the chain's row k + 1.
    assert np.array_equal(res["r"][:-1], ref["r_builtin"][1:])
    assert np.array_equal(res["q"][:-1], ref["q"][1:])


def test_simulate_fmu_runs_the_container_with_the_push_as_an_input_signal(built):
    """fmpy's own master, as the README shows it: the same residual and alarm as container.run."""
    path, _, _ = built
    push = np.array([(0, 0), (2.0, 0), (2.0, 20), (2.5, 20), (2.5, 0), (STOP, 0)],
                    dtype=[("time", float), ("tau_ext[2]", float)])
    res = simulate_fmu(str(path), stop_time=STOP, step_size=1e-3, output_interval=1e-3, input=push,
                       output=["r[2]", "collision", "collision_joint"])
    loop = container.run(path, STOP)
    t_alarm, joint = container.first_alarm(res["time"], res["collision"], res["collision_joint"])
    t_loop, joint_loop = container.first_alarm(loop["t"], loop["collision"], loop["collision_joint"])
    assert abs(t_alarm - t_loop) < 1e-9 and joint == joint_loop == container.JOINT
    assert np.array_equal(res["r[2]"][1:], loop["r"][:, 1])  # simulate_fmu's first row is t = 0


def test_container_without_the_push_never_alarms(built):
    path, _, _ = built
    res = container.run(path, STOP, magnitude=0.0)
    assert not res["collision"].any()
    assert np.abs(res["r"]).max() < 1e-3


def test_three_steps_give_the_1ms_loop(built):
    """The container holds its input over a long communication step and takes its own 1 ms steps."""
    path, _, _ = built
    native = container.run_native(path, STOP)
    res = container.run(path, STOP)
    assert np.array_equal(native["outputs"], res["outputs"][-1])


def test_container_equals_the_native_experiment_where_both_are_defined(built):
    """fmu/UR10e_CollisionExperiment.fmu (cargo run --release) against the container, the push
    through the container's tau_ext and the native FMU's contact.*: the container's row k (after
    its step to t_k + h) is the native FMU's point k + 1, bit for bit for the joint state, the TCP
    pose and the torques; the residual is the plant's built-in observer in the container and the
    separate observer in the native FMU, both on the plant's own model."""
    path, _, _ = built
    res = container.run(path, STOP)
    n = res["outputs"].shape[0]
    names = container.ROBOT_OUT + vec("tau")
    fmu = Fmu("UR10e_CollisionExperiment", {"contact.joint": container.JOINT, "contact.magnitude": container.MAGNITUDE,
                                            "contact.start": container.ONSET,
                                            "contact.duration": container.END - container.ONSET}).start()
    port = fmu.port(names)
    mine = np.empty((n, len(names)))
    for k in range(n):
        fmu.step(k * container.H, container.H)
        mine[k] = port.get()
    fmu.close()
    r = slice(19, 25)  # q, qd, pose (19), r (6), tau (6)
    same = np.ones(len(names), bool)
    same[r] = False
    assert np.array_equal(mine[:, same], res["outputs"][:, same])
    assert np.abs(mine[:, r] - res["outputs"][:, r]).max() < 1e-9
