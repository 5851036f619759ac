"""The momentum-observer document's experiment as one co-simulation of five FMUs, shared by
examples/circle_experiment.py and examples/campaign.py.

    UR10e_CircleTrajectory -> UR10e_IK -> UR10e_ComputedTorque -> UR10e (the plant)
                                                  measured q, qd, tau -> UR10e_MomentumObserver

The plant is the whole-robot block `UR10e` on the published inertias (`inertia_model` 0, the
truth), optionally with joint friction and a payload. The controller and the detecting observer
(`UR10e_MomentumObserver`) each believe their own model: an inertia model, a payload or none, and
no friction. The plant's built-in observer always believes the plant's own model; it is logged
as `r_builtin` (with an exact observer model the two agree to 1e-9), the detection uses the
separate observer.

With a calibration (`Setup.calibration`, the values of a calibration.ssv or .json of
`cargo run --release --bin calibrate`, see examples/calibration_set.py) the plant is the
calibrated arm (armature, friction with offset, payload), the controller and the observer
believe that model, the observer takes the recommended thresholds, and it reads the torque the
way the real arm's sensor does: `(tau - tau_bias) / tau_gain`, mapped back by its measurement
model.

An external torque `contact_magnitude` on joint `contact_joint` is applied at the communication
points `contact_onset <= t < contact_onset + contact_duration` (zero-order hold, INTERFACE.md).
"""

import ctypes
import dataclasses
import math
import time

import _cli  # before numpy and fmpy: without the test venv, one sentence instead of a traceback
import numpy as np

import calibration_set
from fmu_session import Fmu, vec

# Every FMU the chain instantiates (its plant's stability check reads UR10e_InverseDynamics).
FMUS = ('UR10e_CircleTrajectory', 'UR10e_IK', 'UR10e_ComputedTorque', 'UR10e', 'UR10e_MomentumObserver',
        'UR10e_InverseDynamics')


def fmus(robot='UR10e'):
    """The FMUs the chain of `robot` uses (FMUS for the UR10e)."""
    return tuple(f.replace('UR10e', robot, 1) for f in FMUS)
POSE = ['x', 'y', 'z', 'quat.w', 'quat.x', 'quat.y', 'quat.z']
TRAJ_OUT = POSE + vec('v') + vec('a')

# The unmodelled friction of the document's section 4.3.1 (issue 9), on the plant only.
FRICTION_VISCOUS = np.array([1.0, 1.0, 0.5, 0.1, 0.1, 0.1])  # N.m.s/rad
FRICTION_COULOMB = np.array([2.0, 2.0, 1.0, 0.0, 0.0, 0.0])  # N.m
FRICTION_EPSILON = 0.1  # rad/s, the FMUs' default
DEFAULT_THRESHOLD = np.array([5.0, 5.0, 5.0, 2.0, 2.0, 2.0])  # N.m, the observer's default
TAU_MAX = np.array([330.0, 330.0, 150.0, 56.0, 56.0, 56.0])  # N.m, the controller's default
RK4_LIMIT = 2.7  # INTERFACE.md: RK4 stays stable while step_max * stiffness < 2.7


@dataclasses.dataclass
class Setup:
    stop: float = 5.0           # s
    h: float = 1e-3             # communication step, s
    period: float = 5.0         # circle period, s (the speed)
    radius: float = None        # circle radius, m; None = the robot's CircleTrajectory default
    friction_scale: float = 0.0  # plant friction = scale * the document's friction
    payload_mass: float = 0.0   # kg, on the plant
    payload_com: tuple = (0.0, 0.0, 0.0)  # m, flange frame
    payload_known: bool = True  # controller and observer believe the payload
    ctl_inertia: int = 0        # inertia model of the controller
    obs_inertia: int = 0        # inertia model of the detecting observer
    threshold: tuple = tuple(DEFAULT_THRESHOLD)  # the detecting observer's thresholds, N.m
    contact_joint: int = 0      # 1..6, 0 = no contact
    contact_magnitude: float = 0.0  # N.m
    contact_onset: float = 2.0  # s
    contact_duration: float = 0.5  # s
    step_max: float = 0.0       # the plant's largest substep; 0 = 1 ms or the friction-safe one
    calibration: dict = None    # {FMU variable name: value} of a calibration, or None
    robot: str = 'UR10e'        # the e-Series arm: UR3e, UR5e, UR10e or UR16e
    fmi: int = 2                # 2: fmu/*.fmu; 3: the FMI 3.0 archives fmu/fmi3/*.fmu (arrays)

    def fmu(self, model=None):
        """The identifier of one of this robot's FMUs (None = the whole robot)."""
        return self.robot if model is None else f'{self.robot}_{model}'

    def plant_params(self):
        p = {'payload.mass': self.payload_mass, 'payload.com': list(self.payload_com)}
        if self.friction_scale:
            p['friction.viscous'] = list(self.friction_scale * FRICTION_VISCOUS)
            p['friction.coulomb'] = list(self.friction_scale * FRICTION_COULOMB)
        if self.calibration:
            p = calibration_set.expand_into(p, calibration_set.drive(self.calibration))
        return p

    def believed(self, inertia_model):
        p = {'inertia_model': int(inertia_model)}
        if self.payload_known:
            p.update({'payload.mass': self.payload_mass, 'payload.com': list(self.payload_com)})
        if self.calibration:
            p = calibration_set.expand_into(p, calibration_set.drive(self.calibration))
        return p

    def observer_params(self):
        p = {**self.believed(self.obs_inertia), 'threshold': list(self.threshold)}
        if self.calibration:
            p = calibration_set.expand_into(p, calibration_set.measurement(self.calibration))
            th = calibration_set.thresholds(self.calibration)
            if th is not None and tuple(self.threshold) == tuple(DEFAULT_THRESHOLD):
                p['threshold'] = th
        return p


def _plant_friction(setup):
    """The plant's viscous, Coulomb coefficients and epsilon (what plant_params sets)."""
    flat = calibration_set.expand_into(setup.plant_params(), {})
    viscous = np.array([flat.get(f'friction.viscous[{j}]', 0.0) for j in range(1, 7)])
    coulomb = np.array([flat.get(f'friction.coulomb[{j}]', 0.0) for j in range(1, 7)])
    return viscous, coulomb, flat.get('friction.epsilon', FRICTION_EPSILON)


def friction_stiffness(setup, q0):
    """Per joint (viscous + coulomb / epsilon) / m_eff at the start state, m_eff = 1 / (M^-1)[j, j]
    of the plant (its inertias, armature and payload): 1/s."""
    params = {k: v for k, v in calibration_set.expand_into(setup.plant_params(), {}).items()
              if k.startswith(('payload.', 'armature['))}
    inv = Fmu(setup.fmu('InverseDynamics'), params, fmi=setup.fmi)
    inv.set(vec('q'), q0)
    inv.start()
    M = inv.get([f'M[{i},{j}]' for i in range(1, 7) for j in range(1, 7)]).reshape(6, 6)
    inv.close()
    m_eff = 1.0 / np.diag(np.linalg.inv(M))
    viscous, coulomb, epsilon = _plant_friction(setup)
    return (viscous + coulomb / epsilon) / m_eff


def plant_step_max(setup, q0):
    """1 ms (the FMU's default), or half the largest RK4-stable substep for the plant's friction."""
    if setup.step_max:
        return setup.step_max
    viscous, coulomb, _ = _plant_friction(setup)
    stiff = friction_stiffness(setup, q0).max() if (viscous.any() or coulomb.any()) else 0.0
    if stiff * 1e-3 < RK4_LIMIT / 2:
        return 1e-3
    return RK4_LIMIT / 2 / stiff


def start_state(setup):
    """The trajectory, the IK at the first pose, and the plant's start state (the IK solution of
    the first pose with the joint velocity of the first twist)."""
    circle = {'period': setup.period}
    if setup.radius is not None:
        circle['radius'] = setup.radius
    traj = Fmu(setup.fmu('CircleTrajectory'), circle, fmi=setup.fmi).start()
    ik = Fmu(setup.fmu('IK'), fmi=setup.fmi)
    ik.set(TRAJ_OUT, traj.get(TRAJ_OUT))
    ik.start()
    return traj, ik, ik.get(vec('q')), ik.get(vec('qd'))


def run(setup, full=True, progress=None):
    """One co-simulation. `full`: log every signal (else only the residuals, for campaigns).
    `progress(k)`: called every 100 steps with the step count. Returns a dict of arrays."""
    h = setup.h
    n = int(round(setup.stop / h))
    traj, ik, q0, qd0 = start_state(setup)
    step_max = plant_step_max(setup, q0)
    robot = Fmu(setup.fmu(), {**setup.plant_params(), 'q0': list(q0), 'qd0': list(qd0),
                          'step_max': step_max}, fmi=setup.fmi).start()
    ctl = Fmu(setup.fmu('ComputedTorque'), setup.believed(setup.ctl_inertia), fmi=setup.fmi).start()
    obs = Fmu(setup.fmu('MomentumObserver'), setup.observer_params(), fmi=setup.fmi)
    # The torque the detecting observer reads: a real arm's sensor, when calibrated.
    sense = ((lambda tau: calibration_set.sensed_torque(setup.calibration, tau))
             if setup.calibration and calibration_set.measurement(setup.calibration)
             else (lambda tau: tau))
    obs.set(vec('q') + vec('qd'), np.concatenate([q0, qd0]))
    obs.start()
    fmus = (traj, ik, ctl, robot, obs)

    traj_out, ik_in = traj.port(TRAJ_OUT), ik.port(TRAJ_OUT)
    ik_out = ik.port(vec('q') + vec('qd') + vec('qdd'))
    robot_state = robot.port(vec('q') + vec('qd') + (['x', 'y', 'z'] + vec('r') if full else []))
    ctl_in, ctl_out = ctl.port(vec('q_d') + vec('qd_d') + vec('qdd_d') + vec('q') + vec('qd')), ctl.port(vec('tau'))
    robot_in = robot.port(vec('tau') + vec('tau_ext'))
    obs_in, obs_out = obs.port(vec('q') + vec('qd') + vec('tau')), obs.port(vec('r'))

    t = np.arange(n) * h
    r = np.empty((n, 6))
    if full:
        log = {k: np.empty((n, 6)) for k in ('q_ref', 'qd_ref', 'q', 'qd', 'tau', 'tau_ext', 'r_builtin')}
        log.update(tcp=np.empty((n, 3)), target=np.empty((n, 3)), collision=np.empty(n, bool),
                   collision_joint=np.empty(n, int), reachable=np.empty(n, bool))
    contact = np.zeros(6)
    j = setup.contact_joint
    t_on, t_off = setup.contact_onset, setup.contact_onset + setup.contact_duration
    wall, cpu = time.perf_counter(), time.process_time()
    for k in range(n):
        tk = t[k]
        ref = traj_out.get()
        ik_in.set(ref)
        desired = ik_out.get()
        state = robot_state.get()
        qqd = state[:12]
        ctl_in.set(np.concatenate([desired, qqd]))
        tau = ctl_out.get()
        contact[:] = 0.0
        if j and t_on <= tk < t_off:
            contact[j - 1] = setup.contact_magnitude
        robot_in.set(np.concatenate([tau, contact]))
        obs_in.set(np.concatenate([qqd, sense(tau)]))
        r[k] = obs_out.get()
        if full:
            log['q_ref'][k], log['qd_ref'][k] = desired[:6], desired[6:12]
            log['q'][k], log['qd'][k] = qqd[:6], qqd[6:]
            log['tau'][k], log['tau_ext'][k] = tau, contact
            log['tcp'][k], log['r_builtin'][k] = state[12:15], state[15:21]
            log['target'][k] = ref[:3]
            log['collision'][k] = obs.flag('collision')
            log['collision_joint'][k] = obs.integer('collision_joint')
            log['reachable'][k] = ik.flag('reachable')
        for f in fmus:
            f.step(tk, h)
        if progress is not None and (k + 1) % 100 == 0:
            progress(k + 1)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    out = {'t': t, 'r': r, 'wall_time': wall, 'cpu_time': cpu, 'real_time_factor': setup.stop / wall,
           'step_max': step_max, 'plant_warnings': robot.warnings(), 'q0': q0, 'qd0': qd0}
    if full:
        out.update(log)
    for f in fmus:
        f.close()
    return out


def experiment(robot='UR10e'):
    """The identifier of the native experiment FMU of `robot` (src/models/experiment.rs)."""
    return f'{robot}_CollisionExperiment'


def _prefixed(prefix, params):
    return {prefix + k: v for k, v in calibration_set.expand_into(params, {}).items()}


def native_params(setup):
    """The start values of `<robot>_CollisionExperiment` for `setup`: the same circle, plant,
    controller and observer models, contact and plant substep as run() gives the five FMUs."""
    p = {'circle.period': setup.period}
    if setup.radius is not None:
        p['circle.radius'] = setup.radius
    p.update(_prefixed('plant.', setup.plant_params()))
    p.update(_prefixed('controller.', setup.believed(setup.ctl_inertia)))
    p.update(_prefixed('observer.', setup.observer_params()))
    if setup.step_max:
        p['plant.step_max'] = setup.step_max
    else:  # plant_step_max's rule, applied inside at the start state
        p['plant.friction_safe_step'] = True
    if setup.contact_joint:
        p.update({'contact.joint': setup.contact_joint, 'contact.magnitude': setup.contact_magnitude,
                  'contact.start': setup.contact_onset, 'contact.duration': setup.contact_duration})
    return p


# One instance per FMU and process, reset between runs (run_native).
_NATIVE = {}


def _native_instance(name, start_values, path=None):
    """The process's instance of `name`, reset and started with `start_values`."""
    key = (name, path)
    fmu = _NATIVE.get(key)
    if fmu is None:
        fmu = _NATIVE[key] = Fmu(name, start_values, path=path)
    else:
        fmu.reset(start_values)
    return fmu.start()


def run_native(setup, path=None):
    """run(setup, full=False) on the native experiment FMU: the residual read at every point of
    the setup's step h (two ctypes calls per step, no Python between the five blocks), on one
    instance per process reset between runs. Returns the same dict as run(full=False): t, r,
    the times."""
    h = setup.h
    n = int(round(setup.stop / h))
    fmu = _native_instance(experiment(setup.robot), native_params(setup), path)
    lib, comp = fmu.fmu.dll, fmu.fmu.component
    do_step, get_real = lib.fmi2DoStep, lib.fmi2GetReal
    do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    get_real.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
    vr = (ctypes.c_uint * 6)(*fmu.refs(vec('r')))
    t = np.arange(n) * h
    r = np.empty((n, 6))
    ptr = r.ctypes.data
    wall, cpu = time.perf_counter(), time.process_time()
    for k in range(n):
        if get_real(comp, vr, 6, ptr + 48 * k) or do_step(comp, t[k], h, 1):
            _NATIVE.pop((experiment(setup.robot), path), None)
            fmu.close()
            raise RuntimeError(f'{experiment(setup.robot)} failed at t = {t[k]} s: {fmu.warnings()}')
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    warnings = fmu.warnings()
    return {'t': t, 'r': r, 'wall_time': wall, 'cpu_time': cpu, 'real_time_factor': setup.stop / wall,
            'plant_warnings': warnings}


def first_crossing(t, x, level, start=0.0, stop=math.inf):
    """First time in [start, stop) where x > level, or nan."""
    idx = np.flatnonzero((t >= start) & (t < stop) & (x > level))
    return float(t[idx[0]]) if idx.size else math.nan


def main(argv=None):
    """One co-simulation from the command line: the circle, an optional contact, an optional
    calibration; prints the first alarm and the residual floor."""
    ap = _cli.ArgumentParser(description='The collision experiment as one co-simulation of five FMUs.')
    ap.add_argument('--stop', type=_cli.positive(), default=5.0, help='simulated time, s')
    ap.add_argument('--contact-joint', type=int, default=2, choices=range(0, 7), help='0 = no contact')
    ap.add_argument('--magnitude', type=float, default=20.0, help='contact torque, N.m')
    ap.add_argument('--onset', type=float, default=2.0, help='contact start, s')
    ap.add_argument('--duration', type=_cli.positive(), default=0.5, help='contact duration, s')
    ap.add_argument('--calibration', metavar='FILE.ssv',
                    help='a calibration of `cargo run --release --bin calibrate` (.ssv or .json): '
                         'the plant is the calibrated arm, controller and observer believe it')
    args = ap.parse_args(argv)
    if args.onset < 0:
        ap.error(f'--onset {args.onset:g} is before 0 s')
    _cli.require_fmus(*FMUS)
    calibration = calibration_set.load_or_exit(args.calibration, 'chain') if args.calibration else None
    s = Setup(stop=args.stop, contact_joint=args.contact_joint, contact_magnitude=args.magnitude,
              contact_onset=args.onset, contact_duration=args.duration, calibration=calibration)
    log = run(s, full=True)
    t, alarm = log['t'], log['collision']
    quiet = t < args.onset if args.contact_joint else np.ones(t.size, bool)
    floor = np.abs(log['r'][quiet]).max(axis=0) if quiet.any() else np.zeros(6)
    thr = s.observer_params()['threshold']
    print(f'thresholds {np.round(thr, 3).tolist()} N.m; residual floor before the contact '
          f'{np.round(floor, 4).tolist()} N.m')
    if alarm.any():
        k = int(np.flatnonzero(alarm)[0])
        print(f'first alarm at t = {t[k]:.3f} s on joint {int(log["collision_joint"][k])}')
    else:
        print('no alarm')
    print(f'{args.stop:g} s simulated in {log["wall_time"]:.2f} s ({log["real_time_factor"]:.1f} x real time)')


if __name__ == '__main__':
    _cli.run(main)
