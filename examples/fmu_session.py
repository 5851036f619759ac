"""A small convenience over fmpy's FMU2Slave for the examples: one instance of one FMU from
fmu/, variables by name, whole vectors in one call (each ctypes call costs about 1 us).

`Fmu(name, fmi=3)` runs the FMI 3.0 archive fmu/fmi3/<name>.fmu instead (fmpy's FMU3Slave): the
same names (`q[1]`..), but a port of whole vectors is read and written as FMI 3.0 arrays, one
value reference per array (`q`, `qd`: one fmi3GetFloat64 of 12 values).

`Fmu.port(names)` gives a cached pair of ctypes arrays for a fixed list of variables, for
co-simulation loops that set and get the same vectors every step. Every instance logs through
one callback that keeps the FMU's messages (`Fmu.log`), so a master can read the warnings the
FMU gives at initialization (the plant's friction-stability warning, say).
"""

import atexit
import ctypes
import itertools
import os
import shutil

import _cli  # before numpy and fmpy: without the test venv, one sentence instead of a traceback
import numpy as np
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi3 import FMU3Slave
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Real, fmi2ValueReference)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Messages per instance name: (status, category, message).
LOG = {}

# fmi2CallbackLogger is a C variadic function, which ctypes cannot receive. fmpy's native logger
# proxy formats the message, but it keeps one Python logger for the whole process (the last one
# installed), so installing it here would take the messages away from any other master in the
# process (the test suite's). These FMUs always call the logger with the format "%s" and the
# message as its one variadic argument (src/fmi/logger.rs), and on the x86-64 System V and
# Windows x64 conventions a first variadic pointer travels exactly like a sixth fixed one: the
# callback below declares it and reads it.
_LOGGER6 = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                            ctypes.c_char_p, ctypes.c_char_p)


def _logger(env, instance_name, status, category, fmt, arg):
    name = instance_name.decode('utf-8', 'replace') if instance_name else ''
    message = arg if fmt == b'%s' and arg is not None else fmt
    LOG.setdefault(name, []).append((int(status), (category or b'').decode('utf-8', 'replace'),
                                     (message or b'').decode('utf-8', 'replace')))


_LOGGER_CB = _LOGGER6(_logger)
_CALLBACKS = fmi2CallbackFunctions()
_CALLBACKS.logger = ctypes.cast(_LOGGER_CB, fmi2CallbackLoggerTYPE)
_CALLBACKS.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
_CALLBACKS.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

_names = itertools.count()
# One extracted copy of each FMU per process, shared by its instances (a campaign makes
# thousands of instances) and removed when the process ends.
_EXTRACTED = {}


def _extracted(path):
    if path not in _EXTRACTED:
        _EXTRACTED[path] = (read_model_description(path), extract(path))
    return _EXTRACTED[path]


@atexit.register
def _remove_extracted():
    for _, d in _EXTRACTED.values():
        shutil.rmtree(d, ignore_errors=True)


def vec(base, n=6):
    """The names `base[1]`..`base[n]`."""
    return [f'{base}[{i}]' for i in range(1, n + 1)]


def expand(values):
    """{'friction.viscous': [6 values], 'K[1]': 50, ...} -> one entry per scalar name."""
    out = {}
    for k, v in (values or {}).items():
        if isinstance(v, (list, tuple, np.ndarray)):
            out.update({f'{k}[{i}]': x for i, x in enumerate(v, start=1)})
        else:
            out[k] = v
    return out


def arrays(md, names):
    """FMI 3.0: the array value references that `names` (element names, `q[1]`..`q[6]`, whole
    arrays in row-major order) cover, and how many values they hold."""
    by_name = {v.name: v for v in md.modelVariables}
    vrs, i = [], 0
    while i < len(names):
        base = names[i].split('[', 1)[0]
        v = by_name.get(base)
        if v is None:
            raise KeyError(f'{names[i]} is no variable of {md.modelName}')
        dims = [int(d.start) for d in v.dimensions]
        n = int(np.prod(dims)) if dims else 1
        if len(dims) == 2:
            whole = [f'{base}[{r},{c}]' for r in range(1, dims[0] + 1) for c in range(1, dims[1] + 1)]
        elif dims:
            whole = vec(base, n)
        else:
            whole = [base]
        if list(names[i:i + n]) != whole:
            raise ValueError(f'{names[i:i + n]} are not the whole array {base} in order')
        vrs.append(v.valueReference)
        i += n
    return vrs, i


class Port3:
    """FMI 3.0: a fixed list of whole arrays of one instance, read and written in one call."""

    def __init__(self, fmu, names):
        self.fmu = fmu.fmu
        self.vrs, self.n = arrays(fmu.md, names)

    def get(self):
        return np.array(self.fmu.getFloat64(self.vrs, self.n))

    def set(self, values):
        self.fmu.setFloat64(self.vrs, [float(x) for x in values])


class Port:
    """A fixed list of Real variables of one instance, with ctypes arrays made once."""

    def __init__(self, fmu, names):
        self.fmu = fmu.fmu
        self.n = len(names)
        self.vr = (fmi2ValueReference * self.n)(*fmu.refs(names))
        self.buf = (fmi2Real * self.n)()

    def get(self):
        self.fmu.fmi2GetReal(self.fmu.component, self.vr, self.n, self.buf)
        return np.frombuffer(self.buf, dtype=np.float64).copy()

    def set(self, values):
        self.buf[:] = [float(x) for x in values]
        self.fmu.fmi2SetReal(self.fmu.component, self.vr, self.n, self.buf)


class Fmu:
    """One instance, set up at t = 0 and left in initialization mode (call `start()`).

    `start_values` maps scalar names (or vector base names, see `expand`) to values, set with
    the variable's own type. `path`: the archive, when it is not fmu/<name>.fmu (a missing
    archive raises `_cli.UsageError`)."""

    def __init__(self, name, start_values=None, path=None, fmi=2):
        self.fmi = fmi
        if fmi == 3:
            self._init3(name, start_values, path)
            return
        path = _cli.fmu_path(name, path)
        self.md, self.dir = _extracted(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.instance_name = f'{name}#{next(_names)}'
        LOG[self.instance_name] = []
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=self.instance_name)
        self.fmu.instantiate(callbacks=_CALLBACKS)
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self._setup(start_values)

    def _setup(self, start_values):
        self.fmu.setupExperiment(startTime=0.0)
        for k, v in expand(start_values).items():
            if self.types[k] == 'Integer':
                self.fmu.setInteger([self.vr[k]], [int(v)])
            elif self.types[k] == 'Boolean':
                self.fmu.setBoolean([self.vr[k]], [bool(v)])
            else:
                self.fmu.setReal([self.vr[k]], [float(v)])
        self.fmu.enterInitializationMode()
        self.started = False

    def reset(self, start_values=None):
        """fmi2Reset, then set up at t = 0 with `start_values` as a new instance would be (in
        initialization mode: call `start()`). Cheaper than a new instance, whose first call
        into a freshly loaded library builds its tables again (about 14 ms)."""
        self.fmu.reset()
        LOG[self.instance_name] = []
        self._setup(start_values)
        return self

    def _init3(self, name, start_values, path):
        path = _cli.fmu_path(name, path or os.path.join(ROOT, 'fmu', 'fmi3', name + '.fmu'))
        self.md, self.dir = _extracted(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.instance_name = f'{name}#{next(_names)}'
        log = LOG.setdefault(self.instance_name, [])

        def log_message(env, status, category, message):
            log.append((int(status), (category or b'').decode('utf-8', 'replace'),
                        (message or b'').decode('utf-8', 'replace')))

        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=self.instance_name)
        self.fmu.instantiate(logMessage=log_message)
        # Element names (`K[1]`) and whole arrays (`K`: 6 values) alike: each array set whole.
        values = {}
        for k, v in expand(start_values).items():
            base = k.split('[', 1)[0]
            var = self.vars[base]
            if base not in values:
                start = '' if var.start is None else str(var.start)
                values[base] = [float(x) for x in start.replace(',', ' ').split()]
            if '[' in k:
                idx = [int(i) for i in k[len(base) + 1:-1].split(',')]
                dims = [int(d.start) for d in var.dimensions]
                flat = idx[0] - 1 if len(idx) == 1 else (idx[0] - 1) * dims[1] + idx[1] - 1
                values[base][flat] = v
            else:
                values[base] = [v]
        for base, vals in values.items():
            var = self.vars[base]
            if var.type == 'Int32':
                self.fmu.setInt32([var.valueReference], [int(x) for x in vals])
            elif var.type == 'Boolean':
                self.fmu.setBoolean([var.valueReference], [bool(x) for x in vals])
            else:
                self.fmu.setFloat64([var.valueReference], [float(x) for x in vals])
        self.fmu.enterInitializationMode(startTime=0.0)
        self.started = False

    def start(self):
        self.fmu.exitInitializationMode()
        self.started = True
        return self

    @property
    def log(self):
        return LOG.get(self.instance_name, [])

    def warnings(self):
        return [m for s, _, m in self.log if s >= 1]

    def refs(self, names):
        return [self.vr[n] for n in names]

    def port(self, names):
        return Port3(self, names) if self.fmi == 3 else Port(self, names)

    def get(self, names):
        if self.fmi == 3:
            return Port3(self, names).get()
        return np.array(self.fmu.getReal(self.refs(names)))

    def set(self, names, values):
        if self.fmi == 3:
            return Port3(self, names).set(values)
        self.fmu.setReal(self.refs(names), [float(x) for x in values])

    def flag(self, name):
        if self.fmi == 3:
            return bool(self.fmu.getBoolean([self.vars[name].valueReference])[0])
        return bool(self.fmu.getBoolean([self.vr[name]])[0])

    def integer(self, name):
        if self.fmi == 3:
            return int(self.fmu.getInt32([self.vars[name].valueReference])[0])
        return int(self.fmu.getInteger([self.vr[name]])[0])

    def step(self, t, h):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self):
        if self.started:  # fmi2Terminate is not allowed in initialization mode
            self.fmu.terminate()
        self.fmu.freeInstance()
        LOG.pop(self.instance_name, None)
