"""The dynamics FMUs' directional derivatives against Pinocchio's analytic derivatives
(computeRNEADerivatives, computeABADerivatives; Carpentier and Mansard, RSS 2018) on the same
parameters: friction off, armature on (Pinocchio's model.armature), a payload and a tilted
gravity, at random states, every robot, to 1e-9 of each matrix's largest entry.

* UR10e_InverseDynamics (Co-Simulation): d tau/d q, d tau/d qd, d tau/d qdd = M.
* UR10e_Dynamics (Model Exchange): d qdd/d q, d qdd/d qd (the states), d qdd/d tau = M^-1.
"""

from __future__ import annotations

from ctypes import c_double

import numpy as np
import pinocchio as pin
import pytest
from fmpy.fmi2 import FMU2Model, FMU2Slave

import reference as ref
from conftest import load_model
from fmu_helpers import _CALLBACKS

ROBOTS = ["UR10e", "UR3e", "UR5e", "UR16e"]
STATES = 20
TOL = 1e-9
PARAMS = dict(
    armature=[5.0, 5.2, 1.3, 0.4, 0.38, 0.35],
    payload_mass=2.5,
    payload_com=[0.01, -0.02, 0.08],
    gravity=[0.3, -0.5, -9.7],
)


def _instance(identifier, me):
    m = load_model(identifier)
    md = m.md
    cls = FMU2Model if me else FMU2Slave
    fmu = cls(guid=md.guid, unzipDirectory=str(m.unzipdir), modelIdentifier=m.identifier,
              instanceName=f"pin_{identifier}")
    fmu.instantiate(callbacks=_CALLBACKS)
    fmu.setupExperiment(startTime=0.0)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    for j in range(6):
        fmu.setReal([vr[f"armature[{j + 1}]"]], [PARAMS["armature"][j]])
    for j in range(3):
        fmu.setReal([vr[f"payload.com[{j + 1}]"]], [PARAMS["payload_com"][j]])
        fmu.setReal([vr[f"gravity[{j + 1}]"]], [PARAMS["gravity"][j]])
    fmu.setReal([vr["payload.mass"]], [PARAMS["payload_mass"]])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    if me:
        fmu.newDiscreteStates()
        fmu.enterContinuousTimeMode()
    return fmu, vr


def _jacobian(fmu, unknowns, knowns):
    """d unknowns / d knowns, one unit seed per known."""
    return np.array([fmu.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]).T


def _rel(ours, theirs):
    return np.abs(ours - theirs).max() / np.abs(theirs).max()


def _vrs(vr, name):
    return [vr[f"{name}[{j + 1}]"] for j in range(6)]


@pytest.mark.parametrize("robot", ROBOTS)
def test_inverse_dynamics_derivatives_against_pinocchio(robot):
    p = ref.UR10eReference(robot=robot, **PARAMS)
    fmu, vr = _instance(f"{robot}_InverseDynamics", me=False)
    rng = np.random.default_rng(1901)
    worst = {"dtau_dq": 0.0, "dtau_dv": 0.0, "M": 0.0}
    try:
        tau = _vrs(vr, "tau")
        for _ in range(STATES):
            q = rng.uniform(-np.pi, np.pi, 6)
            qd = rng.uniform(-2, 2, 6)
            qdd = rng.uniform(-5, 5, 6)
            for name, x in (("q", q), ("qd", qd), ("qdd", qdd)):
                fmu.setReal(_vrs(vr, name), list(x))
            pin.computeRNEADerivatives(p.model, p.data, q, qd, qdd)
            M = np.triu(p.data.M) + np.triu(p.data.M, 1).T
            worst["dtau_dq"] = max(worst["dtau_dq"],
                                   _rel(_jacobian(fmu, tau, _vrs(vr, "q")), p.data.dtau_dq))
            worst["dtau_dv"] = max(worst["dtau_dv"],
                                   _rel(_jacobian(fmu, tau, _vrs(vr, "qd")), p.data.dtau_dv))
            worst["M"] = max(worst["M"], _rel(_jacobian(fmu, tau, _vrs(vr, "qdd")), M))
    finally:
        fmu.terminate()
        fmu.freeInstance()
    assert max(worst.values()) <= TOL, worst


@pytest.mark.parametrize("robot", ROBOTS)
def test_forward_dynamics_derivatives_against_pinocchio(robot):
    p = ref.UR10eReference(robot=robot, **PARAMS)
    fmu, vr = _instance(f"{robot}_Dynamics", me=True)
    rng = np.random.default_rng(1902)
    worst = {"ddq_dq": 0.0, "ddq_dv": 0.0, "Minv": 0.0}
    try:
        qdd, q, qd = _vrs(vr, "qdd"), _vrs(vr, "q"), _vrs(vr, "qd")
        for _ in range(STATES):
            x = np.concatenate([rng.uniform(-np.pi, np.pi, 6), rng.uniform(-2, 2, 6)])
            tau = rng.uniform(-30, 30, 6)
            fmu.setContinuousStates((c_double * 12)(*x), 12)
            fmu.setReal(_vrs(vr, "tau"), list(tau))
            pin.computeABADerivatives(p.model, p.data, x[:6], x[6:], tau)
            minv = np.triu(p.data.Minv) + np.triu(p.data.Minv, 1).T
            worst["ddq_dq"] = max(worst["ddq_dq"], _rel(_jacobian(fmu, qdd, q), p.data.ddq_dq))
            worst["ddq_dv"] = max(worst["ddq_dv"], _rel(_jacobian(fmu, qdd, qd), p.data.ddq_dv))
            worst["Minv"] = max(worst["Minv"], _rel(_jacobian(fmu, qdd, _vrs(vr, "tau")), minv))
            # tau_ext enters as tau does.
            assert np.array_equal(_jacobian(fmu, qdd, _vrs(vr, "tau_ext")),
                                  _jacobian(fmu, qdd, _vrs(vr, "tau")))
    finally:
        fmu.terminate()
        fmu.freeInstance()
    assert max(worst.values()) <= TOL, worst
