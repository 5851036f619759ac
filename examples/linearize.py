"""Linearize the plant at a pose: A, B, C, D of UR10e_Dynamics in Model Exchange from the FMU's
own directional derivatives (fmi2GetDirectionalDerivative), their eigenvalues, and the same
from central finite differences of the FMU, side by side.

    x = (q, qd)        the continuous states
    u = (tau, tau_ext)  the inputs
    y = the Real outputs (q, qd, qdd, energy)
    dx/dt = f(x, u) ~ A dx + B du,   y ~ C dx + D du

    .venv/bin/python examples/linearize.py                       # at the home pose, at rest
    .venv/bin/python examples/linearize.py --q 0 -1.2 1.4 -1.8 -1.57 0.3 --qd 0 0.5 0 0 0 0
"""

import _cli  # before numpy and fmpy: without the test venv, one sentence instead of a traceback

import ctypes

import numpy as np
from fmpy.fmi2 import FMU2Model

# The shared logger (messages kept off stdout) and one extracted copy per process.
from fmu_session import _CALLBACKS as CALLBACKS, _extracted


def get_states(fmu, n):
    """fmi2GetContinuousStates as an array (fmpy passes the C array through)."""
    x = (ctypes.c_double * n)()
    fmu.getContinuousStates(x, n)
    return np.array(x)


def set_states(fmu, x):
    x = np.ascontiguousarray(x, dtype=float)
    fmu.setContinuousStates((ctypes.c_double * len(x))(*x), len(x))


def get_derivatives(fmu, n):
    dx = (ctypes.c_double * n)()
    fmu.getDerivatives(dx, n)
    return np.array(dx)


def open_plant(path, q, qd, tau):
    md, folder = _extracted(path)
    if not md.modelExchange.providesDirectionalDerivative:
        raise _cli.UsageError(f'{md.modelName} does not provide directional derivatives '
                              f'(providesDirectionalDerivative="false" in {path})')
    fmu = FMU2Model(guid=md.guid, unzipDirectory=folder,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName='linearize')
    fmu.instantiate(callbacks=CALLBACKS)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    set_states(fmu, np.concatenate([q, qd]))
    fmu.setReal([vr[f'tau[{i}]'] for i in range(1, 7)], list(tau))
    return md, fmu


def matrices(md, fmu, exact, h=1e-6):
    """A, B, C, D from unit seeds of fmi2GetDirectionalDerivative (`exact`) or from central
    differences of fmi2GetDerivatives and fmi2GetReal."""
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    ders = [d.variable.valueReference for d in md.derivatives]
    inputs = [v.valueReference for v in md.modelVariables
              if v.causality == 'input' and v.type == 'Real']
    outputs = [v.valueReference for v in md.modelVariables
               if v.causality == 'output' and v.type == 'Real']
    nx = len(states)

    def column(known, is_state, index):
        if exact:
            return (np.array(fmu.getDirectionalDerivative(ders, [known], [1.0])),
                    np.array(fmu.getDirectionalDerivative(outputs, [known], [1.0])))
        res = []
        for sign in (1.0, -1.0):
            if is_state:
                x0 = get_states(fmu, nx)
                x = x0.copy()
                x[index] += sign * h
                set_states(fmu, x)
            else:
                u0 = fmu.getReal([known])[0]
                fmu.setReal([known], [u0 + sign * h])
            res.append((get_derivatives(fmu, nx), np.array(fmu.getReal(outputs))))
            if is_state:
                set_states(fmu, x0)
            else:
                fmu.setReal([known], [u0])
        (dp, yp), (dm, ym) = res
        return (dp - dm) / (2 * h), (yp - ym) / (2 * h)

    cols_x = [column(s, True, i) for i, s in enumerate(states)]
    cols_u = [column(u, False, i) for i, u in enumerate(inputs)]
    A = np.array([c[0] for c in cols_x]).T
    C = np.array([c[1] for c in cols_x]).T
    B = np.array([c[0] for c in cols_u]).T
    D = np.array([c[1] for c in cols_u]).T
    assert A.shape == (nx, nx)
    return A, B, C, D


def linearize(path, q, qd, tau):
    md, fmu = open_plant(path, q, qd, tau)
    try:
        exact = matrices(md, fmu, exact=True)
        fd = matrices(md, fmu, exact=False)
    finally:
        fmu.terminate()
        fmu.freeInstance()
    return exact, fd


def main(argv=None):
    ap = _cli.ArgumentParser(description='A, B, C, D of the plant at a pose, from the FMU\'s directional derivatives and from finite differences.')
    ap.add_argument('--fmu', default=None, help='the plant FMU (default fmu/UR10e_Dynamics.fmu)')
    ap.add_argument('--q', type=float, nargs=6, default=[0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], help='joint angles, rad')
    ap.add_argument('--qd', type=float, nargs=6, default=[0.0] * 6, help='joint velocities, rad/s')
    ap.add_argument('--tau', type=float, nargs=6, default=[0.0] * 6, help='motor torques, N.m')
    args = ap.parse_args(argv)
    path = _cli.fmu_path('UR10e_Dynamics', args.fmu)
    exact, fd = linearize(path, np.array(args.q), np.array(args.qd), np.array(args.tau))
    np.set_printoptions(precision=4, suppress=True, linewidth=150)
    for name, m, f in zip('ABCD', exact, fd):
        scale = max(1.0, np.abs(m).max())
        print(f'{name} {m.shape[0]}x{m.shape[1]}: largest |exact - finite differences| / scale = '
              f'{np.abs(m - f).max() / scale:.2e}')
    ev = np.linalg.eigvals(exact[0])
    ev_fd = np.linalg.eigvals(fd[0])
    print('eigenvalues of A (exact):           ', np.sort_complex(ev))
    print('eigenvalues of A (finite differences):', np.sort_complex(ev_fd))
    print('A[6:, :6] = d qdd / d q:')
    print(exact[0][6:, :6])
    return exact, fd


if __name__ == '__main__':
    _cli.run(main)
