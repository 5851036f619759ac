"""INTERFACE.md's variable tables as data: name -> (type, causality, variability, unit, start).

``start`` is the contract's default (None: not checked / no start, e.g. outputs).  Only what the
contract promises is listed; an FMU may have extra variables.
"""

from __future__ import annotations

import math

Q_INIT = [0.0, -math.pi / 2, math.pi / 2, -math.pi / 2, -math.pi / 2, 0.0]

# unit name -> BaseUnit exponents (kg, m, s, rad)
UNIT_EXPONENTS = {
    "m": dict(m=1),
    "rad": dict(rad=1),
    "rad/s": dict(rad=1, s=-1),
    "rad/s2": dict(rad=1, s=-2),
    "m/s": dict(m=1, s=-1),
    "m/s2": dict(m=1, s=-2),
    "N.m": dict(kg=1, m=2, s=-2),
    "N.m.s/rad": dict(kg=1, m=2, s=-1, rad=-1),
    "kg": dict(kg=1),
    "kg.m2": dict(kg=1, m=2),
    "m3": dict(m=3),
    "s": dict(s=1),
    "1/s": dict(s=-1),
    "1/s2": dict(s=-2),
    "J": dict(kg=1, m=2, s=-2),
    "1": dict(),
}

REQUIRED_FMUS = ["UR10e_FK", "UR10e_IK", "UR10e_InverseDynamics", "UR10e_Dynamics",
                 "UR10e_MomentumObserver"]


def vec(name, n=6):
    return [f"{name}[{i}]" for i in range(1, n + 1)]


def mat(name, rows, cols):
    return [f"{name}[{i},{j}]" for i in range(1, rows + 1) for j in range(1, cols + 1)]


class Spec:
    def __init__(self):
        self.vars: dict[str, tuple] = {}
        self.arrays: list[list[str]] = []   # names that must be contiguous, row-major

    def add(self, names, type_, causality, variability, unit, start=None, array=True):
        names = [names] if isinstance(names, str) else list(names)
        units = unit if isinstance(unit, list) else [unit] * len(names)
        starts = start if isinstance(start, list) else [start] * len(names)
        for n, u, s in zip(names, units, starts):
            self.vars[n] = (type_, causality, variability, u, s)
        if array and len(names) > 1:
            self.arrays.append(names)

    # shorthands
    def real_in(self, names, unit, start):
        self.add(names, "Real", "input", "continuous", unit, start)

    def real_out(self, names, unit):
        self.add(names, "Real", "output", "continuous", unit)

    def par(self, names, unit, start, tunable=False, type_="Real", array=True):
        self.add(names, type_, "parameter", "tunable" if tunable else "fixed", unit, start,
                 array=array)


def _tcp(s: Spec):
    s.par(["tcp.x", "tcp.y", "tcp.z"], "m", 0.0, tunable=True, array=False)
    s.par(["tcp.rx", "tcp.ry", "tcp.rz"], "rad", 0.0, tunable=True, array=False)


def _model_params(s: Spec, payload_tunable=True):
    s.par(vec("gravity", 3), "m/s2", [0.0, 0.0, -9.81])
    s.par("payload.mass", "kg", 0.0, tunable=payload_tunable)
    s.par(vec("payload.com", 3), "m", 0.0, tunable=payload_tunable)
    s.par(vec("friction.viscous"), "N.m.s/rad", 0.0)
    s.par(vec("friction.coulomb"), "N.m", 0.0)
    s.par("friction.epsilon", "rad/s", 0.1)
    s.par(vec("friction.offset"), "N.m", 0.0)
    s.par(vec("armature"), "kg.m2", 0.0)
    s.par("inertia_model", None, 0, type_="Integer")


TWIST_UNITS = ["m/s"] * 3 + ["rad/s"] * 3
ACC_UNITS = ["m/s2"] * 3 + ["rad/s2"] * 3


def spec_fk() -> Spec:
    s = Spec()
    s.real_in(vec("q"), "rad", Q_INIT)
    s.real_in(vec("qd"), "rad/s", 0.0)
    _tcp(s)
    for n in ("x", "y", "z"):
        s.real_out(n, "m")
    s.real_out(mat("R", 3, 3), "1")
    s.add(["quat.w", "quat.x", "quat.y", "quat.z"], "Real", "output", "continuous", "1",
          array=False)
    for n in ("roll", "pitch", "yaw", "rx", "ry", "rz"):
        s.real_out(n, "rad")
    s.real_out(mat("J", 6, 6), ["m"] * 18 + ["1"] * 18)
    s.real_out(vec("v"), TWIST_UNITS)
    s.real_out("detJ", "m3")
    return s


def spec_ik() -> Spec:
    s = Spec()
    for n, v in zip(("x", "y", "z"), (-0.6914, -0.17415, 0.67685)):
        s.add(n, "Real", "input", "continuous", "m", v)
    r = 0.70710678118654752
    for n, v in zip(("quat.w", "quat.x", "quat.y", "quat.z"), (0.0, r, r, 0.0)):
        s.add(n, "Real", "input", "continuous", "1", v)
    s.real_in(vec("v"), TWIST_UNITS, 0.0)
    s.real_in(vec("a"), ACC_UNITS, 0.0)
    _tcp(s)
    s.par(vec("q_init"), "rad", Q_INIT)
    s.par("branch", None, 0, tunable=True, type_="Integer")
    s.real_out(vec("q"), "rad")
    s.real_out(vec("qd"), "rad/s")
    s.real_out(vec("qdd"), "rad/s2")
    s.add("reachable", "Boolean", "output", "discrete", None)
    s.add("solutions", "Integer", "output", "discrete", None)
    s.add(vec("valid", 8), "Boolean", "output", "discrete", None)
    s.real_out(mat("q_all", 8, 6), "rad")
    s.real_out("position_error", "m")
    s.real_out("orientation_error", "rad")
    return s


def spec_dynamics() -> Spec:
    s = Spec()
    s.real_in(vec("tau"), "N.m", 0.0)
    s.real_in(vec("tau_ext"), "N.m", 0.0)
    s.par(vec("q0"), "rad", Q_INIT)
    s.par(vec("qd0"), "rad/s", 0.0)
    _model_params(s)
    s.par("step_max", "s", 1e-3)
    s.par("solver", None, 0, type_="Integer")
    s.par("tolerance", "1", 1e-8)
    s.real_out(vec("q"), "rad")
    s.real_out(vec("qd"), "rad/s")
    s.real_out(vec("qdd"), "rad/s2")
    s.real_out("energy", "J")
    s.add("solver_steps", "Integer", "output", "discrete", None)
    return s


# DefaultExperiment tolerance of the continuous-state FMUs (their solver honours it)
DEFAULT_TOLERANCE = {"UR10e_Dynamics": 1e-8, "UR10e": 1e-8}


def spec_inverse_dynamics() -> Spec:
    s = Spec()
    s.real_in(vec("q"), "rad", Q_INIT)
    s.real_in(vec("qd"), "rad/s", 0.0)
    s.real_in(vec("qdd"), "rad/s2", 0.0)
    _model_params(s)
    s.real_out(vec("tau"), "N.m")
    s.real_out(mat("M", 6, 6), "kg.m2")
    s.real_out(vec("c"), "N.m")
    s.real_out(vec("g"), "N.m")
    return s


def spec_observer() -> Spec:
    s = Spec()
    s.real_in(vec("q"), "rad", Q_INIT)
    s.real_in(vec("qd"), "rad/s", 0.0)
    s.real_in(vec("tau"), "N.m", 0.0)
    s.par(vec("K"), "1/s", 50.0)
    s.par(vec("threshold"), "N.m", [5.0, 5.0, 5.0, 2.0, 2.0, 2.0], tunable=True)
    s.par(vec("tau_gain"), "1", 1.0, tunable=True)
    s.par(vec("tau_bias"), "N.m", 0.0, tunable=True)
    _model_params(s)
    s.real_out(vec("r"), "N.m")
    s.add("collision", "Boolean", "output", "discrete", None)
    s.add("collision_joint", "Integer", "output", "discrete", None)
    return s


SPECS = {
    "UR10e_FK": spec_fk,
    "UR10e_IK": spec_ik,
    "UR10e_Dynamics": spec_dynamics,
    "UR10e_InverseDynamics": spec_inverse_dynamics,
    "UR10e_MomentumObserver": spec_observer,
}

# Dependencies promised by the contract (the ModelStructure's <Outputs>): output -> the knowns
# it depends on, the inputs (direct feedthrough) and, for Model Exchange, the continuous states
_POSE = ["x", "y", "z", "quat.w", "quat.x", "quat.y", "quat.z"]
_NO_Z = [p for p in _POSE if p != "z"]


def _NOT_3(name):
    return [v for v in vec(name) if v != f"{name}[3]"]


FEEDTHROUGH = {
    # (exact, element by element: joint 1 turns about the vertical, so no z component depends
    # on it; detJ = a2 a3 sin q3 sin q5 shoulder; docs/derivatives.md)
    "UR10e_FK": {"x": vec("q"), "z": vec("q")[1:], "R[1,1]": vec("q"), "R[3,1]": vec("q")[1:],
                 "quat.w": vec("q"), "roll": vec("q")[1:], "yaw": vec("q"),
                 "rx": vec("q"), "J[1,1]": vec("q"), "J[3,1]": [], "J[4,2]": ["q[1]"],
                 "J[6,6]": vec("q")[1:5], "detJ": vec("q")[1:5],
                 "v[1]": vec("q") + vec("qd"),
                 "v[6]": vec("q")[1:5] + ["qd[1]", "qd[5]", "qd[6]"]},
    # (joints 1, 5, 6 do not depend on the target's height, nor their rates on v[3], a[3])
    "UR10e_IK": {"q[1]": _NO_Z, "q[2]": _POSE, "reachable": _POSE, "solutions": _POSE,
                 "valid[1]": _POSE, "q_all[1,1]": _NO_Z, "q_all[1,2]": _POSE,
                 "position_error": _POSE,
                 "qd[2]": _POSE + vec("v"), "qdd[2]": _POSE + vec("v") + vec("a"),
                 "qd[1]": _NO_Z + _NOT_3("v"), "qdd[6]": _NO_Z + _NOT_3("v") + _NOT_3("a")},
    "UR10e_Dynamics": {"q[1]": [], "qd[1]": [], "energy": vec("q") + vec("qd"),
                       "qdd[1]": vec("q") + vec("qd") + vec("tau") + vec("tau_ext")},
    # (M[i,j] on q[k] for k > min(i, j); M and c not on q[1]; c[6] not on qd[6])
    "UR10e_InverseDynamics": {"tau[1]": vec("q") + vec("qd") + vec("qdd"),
                              "M[1,1]": vec("q")[1:], "M[3,2]": vec("q")[2:], "M[6,6]": [],
                              "c[1]": vec("q")[1:] + vec("qd"),
                              "c[6]": vec("q")[1:] + vec("qd")[:5], "g[1]": vec("q")},
    "UR10e_MomentumObserver": {"r[1]": vec("q") + vec("qd"), "collision": vec("q") + vec("qd"),
                               "collision_joint": vec("q") + vec("qd")},
}
