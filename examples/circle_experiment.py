"""The momentum-observer document's experiment (seed 000, figures 3 to 5), complete.

UR10e_CircleTrajectory gives the TCP path, UR10e_IK turns it into joint references,
UR10e_ComputedTorque closes the loop around the plant UR10e, and UR10e_MomentumObserver,
fed with the measured joint state and the motor torques, detects and isolates an external
torque pulse (by default 20 N.m on joint 2 from 2.0 s to 2.5 s). `--robot UR3e|UR5e|UR16e` runs
the same chain on that arm's FMUs (its own circle and defaults; the UR10e by default). Two
scenarios:

* nominal: every FMU on its defaults (the observer believes the plant exactly);
* --mismatch (the document's section 4.3.1): the plant on the published inertias
  (`inertia_model` 0) with unmodelled friction, viscous [1, 1, 0.5, 0.1, 0.1, 0.1] N.m.s/rad and
  Coulomb [2, 2, 1, 0, 0, 0] N.m; controller and observer on the cylinder model
  (`inertia_model` 1) without friction.

Each scenario runs twice: a calibration run without the pulse measures the residual floor per
joint; the thresholds are the defaults in the nominal case and `--margin` times the floor under
mismatch; the second run, with the pulse and those thresholds in the observer, gives the
detection. Writes a CSV of every signal, three PNGs (joint tracking, Cartesian path,
residuals) and prints the table of figures.

`--fmi 3` runs the same chain on the FMI 3.0 archives (fmu/fmi3/), the vectors as arrays.

    .venv/bin/python examples/circle_experiment.py [--robot UR5e] [--fmi 3] [--mismatch] [--out DIR]
        [--pulse-joint 2] [--magnitude 20] [--start 2.0] [--end 2.5] [--margin 2]
"""

import math
import os

import _cli  # before numpy and fmpy: without the test venv, one sentence instead of a traceback
import numpy as np

import calibration_set
import chain
from chain import FRICTION_COULOMB, FRICTION_EPSILON, FRICTION_VISCOUS, Setup
from fmu_session import vec

DECAY = 0.5  # s after the pulse during which the residual decays (K = 50: 25 time constants)


def setup(mismatch, pulse_joint=2, magnitude=20.0, start=2.0, end=2.5, stop=5.0, calibration=None,
          robot='UR10e', fmi=2):
    s = Setup(robot=robot, fmi=fmi, stop=stop, contact_joint=pulse_joint, contact_magnitude=magnitude,
              contact_onset=start, contact_duration=end - start, calibration=calibration)
    if mismatch:
        s.friction_scale, s.ctl_inertia, s.obs_inertia = 1.0, 1, 1
    return s


def round_up(x, digits=2):
    """x rounded up to `digits` significant digits."""
    if x <= 0:
        return x
    e = math.floor(math.log10(x)) - digits + 1
    return math.ceil(x / 10 ** e - 1e-9) * 10 ** e


def thresholds_from_floor(floor, margin):
    """Per joint: margin times the floor, rounded up to two significant digits."""
    return np.array([round_up(margin * f) for f in floor])


def quiet_mask(t, s):
    """Outside the pulse and the residual's decay after it."""
    end = s.contact_onset + s.contact_duration
    return (t < s.contact_onset) | (t >= end + DECAY)


def run(mismatch=False, margin=2.0, progress=None, **kw):
    """Calibration run (no pulse) and detection run. Returns (setup, thresholds, floor, log)."""
    s = setup(mismatch, **kw)
    calibration = chain.run(Setup(**{**vars(s), 'contact_joint': 0}), full=False,
                            progress=progress and (lambda k: progress(k, 'calibration')))
    floor = np.abs(calibration['r']).max(axis=0)
    calibrated = s.calibration and calibration_set.thresholds(s.calibration)
    if mismatch:
        thresholds = thresholds_from_floor(floor, margin)
    elif calibrated:
        thresholds = np.array(calibrated)
    else:
        thresholds = chain.DEFAULT_THRESHOLD.copy()
    s.threshold = tuple(thresholds)
    log = chain.run(s, full=True, progress=progress and (lambda k: progress(k, 'detection')))
    return s, thresholds, floor, log


def friction_torque(qd, scale=1.0):
    return scale * (FRICTION_VISCOUS * qd + FRICTION_COULOMB * np.tanh(qd / FRICTION_EPSILON))


def summary(s, thresholds, floor, log, at=None):
    """The figures. The residual's amplitude is read at `at`, by default 80 % into the pulse
    (2.4 s for the document's pulse from 2.0 s to 2.5 s)."""
    if at is None:
        at = round(s.contact_onset + 0.8 * s.contact_duration, 6)
    t, r = log['t'], log['r']
    alarm = log['collision']
    quiet = quiet_mask(t, s)
    after = alarm & (t >= s.contact_onset)
    first = float(t[after][0]) if after.any() else math.nan
    j = s.contact_joint - 1
    k = int(np.searchsorted(t, at))
    path_err = np.linalg.norm(log['tcp'] - log['target'], axis=1)
    e = log['q_ref'] - log['q']
    return {
        'tracking_rms': np.sqrt(np.mean(e[quiet] ** 2, axis=0)),
        'tracking_rms_all': np.sqrt(np.mean(e ** 2, axis=0)),
        'path_rms': float(np.sqrt(np.mean(path_err[quiet] ** 2))),
        'path_max': float(path_err[quiet].max()),
        'path_max_all': float(path_err.max()),
        'floor': floor,
        'thresholds': thresholds,
        'margin': thresholds / floor if np.all(floor > 0) else np.full(6, math.inf),
        'first_alarm': first,
        'delay': first - s.contact_onset,
        'isolated_joint': int(log['collision_joint'][after][0]) if after.any() else 0,
        'false_alarms': int(np.sum(alarm & quiet)),
        'joints_flagged': sorted(set(int(x) for x in log['collision_joint'][~quiet]) - {0}),
        'amplitude_at': at,
        'amplitude_error': float(r[k, j] - s.contact_magnitude),
        'amplitude_error_builtin': float(log['r_builtin'][k, j] - s.contact_magnitude),
        'friction_at': float(friction_torque(log['qd'][k], s.friction_scale)[j]),
        'builtin_difference': float(np.abs(log['r_builtin'] - r).max()),
        'real_time_factor': log['real_time_factor'],
        'step_max': log['step_max'],
        'stiffness_step': float(chain.friction_stiffness(s, log['q0']).max() * log['step_max']),
        'plant_warnings': log['plant_warnings'],
        'reachable': bool(np.all(log['reachable'])),
    }


def table(name, s, f):
    """The table of figures, as Markdown."""
    j = s.contact_joint
    fmt = lambda a, p=3: ', '.join(f'{x:.{p}g}' for x in a)  # noqa: E731
    rows = [
        ('tracking RMS per joint, outside the pulse (rad)', fmt(f['tracking_rms'])),
        ('tracking RMS per joint, whole run (rad)', fmt(f['tracking_rms_all'])),
        ('TCP path error RMS / max, outside the pulse (mm)',
         f"{1e3 * f['path_rms']:.3g} / {1e3 * f['path_max']:.3g} (max {1e3 * f['path_max_all']:.3g} during the pulse)"),
        ('residual floor per joint, no pulse (N.m)', fmt(f['floor'])),
        ('thresholds (N.m)', fmt(f['thresholds'])),
        ('threshold / floor', fmt(f['margin'])),
        (f'detection delay ({s.contact_magnitude:g} N.m on joint {j} at {s.contact_onset:g} s)',
         f"{1e3 * f['delay']:.0f} ms" if not math.isnan(f['delay']) else 'not detected'),
        ('isolated joint (collision_joint at the first alarm)', str(f['isolated_joint'])),
        ('collision_joint values during the pulse and 0.5 s after', ', '.join(map(str, f['joints_flagged'])) or 'none'),
        ('false alarms (samples outside the pulse and 0.5 s after it)', str(f['false_alarms'])),
        (f"residual amplitude error r[{j}] - {s.contact_magnitude:g} at {f['amplitude_at']:g} s (N.m)",
         f"{f['amplitude_error']:+.3f}" + (f" (plant friction on joint {j} then: {f['friction_at']:.3f})"
                                           if s.friction_scale else '')),
        (f'same, built-in observer of {s.robot} (believes the plant) (N.m)', f"{f['amplitude_error_builtin']:+.3f}"),
        ('real-time factor', f"{f['real_time_factor']:.1f}"),
        ('plant step_max (s); step_max x friction stiffness (RK4 limit 2.7)',
         f"{f['step_max']:g}; {f['stiffness_step']:.2f}"),
    ]
    lines = [f'| {name} | |', '| --- | --- |'] + [f'| {a} | {b} |' for a, b in rows]
    return '\n'.join(lines)


CSV_BLOCKS = [('q_ref', 'q_ref'), ('q', 'q'), ('qd_ref', 'qd_ref'), ('qd', 'qd'), ('tau', 'tau'),
              ('tau_ext', 'tau_ext'), ('r', 'r'), ('r_builtin', 'r_builtin')]


def write_csv(path, log):
    cols, names = [log['t'][:, None]], ['time']
    for key, base in CSV_BLOCKS:
        cols.append(log[key])
        names += vec(base)
    cols += [log['target'], log['tcp'], log['collision'][:, None].astype(float),
             log['collision_joint'][:, None].astype(float)]
    names += ['x_ref', 'y_ref', 'z_ref', 'x', 'y', 'z', 'collision', 'collision_joint']
    np.savetxt(path, np.hstack(cols), delimiter=',', header=','.join(names), comments='', fmt='%.10g')


def plots(prefix, title, s, f, log):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    t = log['t']
    on, off = s.contact_onset, s.contact_onset + s.contact_duration
    paths = []

    # Figure 3: joint tracking, reference vs actual, per joint.
    fig, axes = plt.subplots(3, 2, figsize=(10, 7), sharex=True)
    for j, ax in enumerate(axes.T.flat):
        ax.plot(t, log['q_ref'][:, j], 'k--', lw=1, label='reference')
        ax.plot(t, log['q'][:, j], lw=1.3, label='actual')
        ax.axvspan(on, off, color='tab:red', alpha=0.08)
        ax.set_ylabel(f'q{j + 1} (rad)')
        ax.text(0.02, 0.9, f'RMS error {f["tracking_rms_all"][j]:.2g} rad', transform=ax.transAxes, fontsize=8, va='top')
    axes[0, 0].legend(fontsize=8, loc='lower right')
    for ax in axes[-1]:
        ax.set_xlabel('time (s)')
    fig.suptitle(f'Joint tracking, {title} (pulse shaded)')
    fig.tight_layout()
    paths.append(f'{prefix}_joints.png')
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)

    # Figure 4: the Cartesian path vs the circle.
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(log['target'][:, 0], log['target'][:, 1], 'k--', lw=1, label='reference circle')
    ax.plot(log['tcp'][:, 0], log['tcp'][:, 1], lw=1.3, label='TCP')
    p = (t >= on) & (t < off + DECAY)
    ax.plot(log['tcp'][p, 0], log['tcp'][p, 1], color='tab:red', lw=1.3, label='TCP, pulse and 0.5 s after')
    ax.set_aspect('equal')
    ax.set_xlabel('x (m)')
    ax.set_ylabel('y (m)')
    ax.set_title(f'TCP path, {title}\npath error RMS {1e3 * f["path_rms"]:.2g} mm outside the pulse')
    ax.legend(fontsize=8)
    fig.tight_layout()
    paths.append(f'{prefix}_cartesian.png')
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)

    # Figure 5: residuals of all six joints with thresholds, the pulse marked.
    fig, axes = plt.subplots(3, 2, figsize=(10, 7), sharex=True)
    alarm_t = f['first_alarm']
    for j, ax in enumerate(axes.T.flat):
        ax.plot(t, log['r'][:, j], lw=1.2, color=f'C{j}')
        ax.plot(t, log['tau_ext'][:, j], 'k:', lw=1, label='applied external torque')
        thr = f['thresholds'][j]
        ax.axhline(thr, color='tab:red', ls='--', lw=0.9, label='threshold')
        ax.axhline(-thr, color='tab:red', ls='--', lw=0.9)
        ax.axvspan(on, off, color='tab:red', alpha=0.08)
        if not math.isnan(alarm_t):
            ax.axvline(alarm_t, color='tab:green', lw=0.8, label='first alarm')
        lim = max(np.abs(log['r'][:, j]).max(), np.abs(log['tau_ext'][:, j]).max(), thr) * 1.15
        ax.set_ylim(-lim, lim)
        ax.set_ylabel(f'r{j + 1} (N.m)')
        ax.text(0.02, 0.92, f'floor {f["floor"][j]:.2g}, threshold {thr:.2g}', transform=ax.transAxes, fontsize=8, va='top')
    axes[0, 0].legend(fontsize=7, loc='lower left')
    for ax in axes[-1]:
        ax.set_xlabel('time (s)')
    fig.suptitle(f'Momentum-observer residuals, {title}: {s.contact_magnitude:g} N.m on joint '
                 f'{s.contact_joint} from {on:g} s to {off:g} s, alarm after {1e3 * f["delay"]:.0f} ms '
                 f'on joint {f["isolated_joint"]}', fontsize=10)
    fig.tight_layout()
    paths.append(f'{prefix}_residuals.png')
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)
    return paths


def main():
    ap = _cli.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--robot', default='UR10e', choices=['UR3e', 'UR5e', 'UR10e', 'UR16e'],
                    help='the e-Series arm whose FMUs run the experiment')
    ap.add_argument('--fmi', type=int, default=2, choices=[2, 3],
                    help='3: run the FMI 3.0 archives of fmu/fmi3/ (vectors and matrices as arrays)')
    ap.add_argument('--mismatch', action='store_true',
                    help='plant with friction on the published inertias; controller and observer on cylinders without friction')
    ap.add_argument('--pulse-joint', type=int, default=2, choices=range(1, 7))
    ap.add_argument('--magnitude', type=float, default=20.0, help='N.m')
    ap.add_argument('--start', type=float, default=2.0, help='pulse start, s')
    ap.add_argument('--end', type=float, default=2.5, help='pulse end, s')
    ap.add_argument('--stop', type=_cli.positive(), default=5.0, help='simulated time, s')
    ap.add_argument('--margin', type=_cli.positive(), default=2.0, help='mismatch thresholds = margin x floor')
    ap.add_argument('--out', default='.', help='folder for the CSV, the PNGs and the table')
    ap.add_argument('--calibration', metavar='FILE.ssv',
                    help='a calibration of `cargo run --release --bin calibrate` (.ssv or .json): '
                         'the plant is the calibrated arm, controller and observer believe it, the '
                         'observer takes its measurement model and thresholds')
    args = ap.parse_args()
    if args.mismatch and args.robot != 'UR10e':
        ap.error('--mismatch believes the cylinder model (inertia_model 1), which only the UR10e has')
    _cli.require('matplotlib', 'tqdm')
    if not 0 <= args.start < args.end:
        ap.error(f'the pulse must start at or after 0 s and end after its start (--start {args.start:g}, '
                 f'--end {args.end:g})')
    _cli.out_dir(args.out)
    if args.fmi == 3:
        for name in chain.fmus(args.robot):
            _cli.fmu_path(name, os.path.join(_cli.ROOT, 'fmu', 'fmi3', name + '.fmu'))
    else:
        _cli.require_fmus(*chain.fmus(args.robot))
    calibration = None
    if args.calibration:
        calibration = calibration_set.load_or_exit(args.calibration, 'circle_experiment')
    from tqdm import tqdm

    name = ('mismatch' if args.mismatch else 'nominal') + ('_calibrated' if calibration else '')
    if args.fmi == 3:
        name += '_fmi3'
    if args.robot != 'UR10e':
        name = f'{args.robot}_{name}'
    n = int(round(args.stop / 1e-3))
    bar = tqdm(total=2 * n, desc=name, unit='step', unit_scale=True, mininterval=0.5)
    done = {}

    def progress(k, phase):
        bar.update(k - done.get(phase, 0))
        done[phase] = k
        bar.set_postfix_str(phase)

    s, thresholds, floor, log = run(args.mismatch, args.margin, progress, pulse_joint=args.pulse_joint,
                                    magnitude=args.magnitude, start=args.start, end=args.end, stop=args.stop,
                                    calibration=calibration, robot=args.robot, fmi=args.fmi)
    bar.close()
    f = summary(s, thresholds, floor, log)
    prefix = os.path.join(args.out, f'circle_{name}')
    write_csv(prefix + '.csv', log)
    title = ('model mismatch' if args.mismatch else 'nominal') + ('' if args.robot == 'UR10e' else f', {args.robot}')
    paths = plots(prefix, title, s, f, log)
    text = table(f'{title} (margin {args.margin:g})' if args.mismatch else title, s, f)
    with open(prefix + '_figures.md', 'w') as fh:
        fh.write(text + '\n')
    print(text)
    for w in f['plant_warnings']:
        print('plant warning:', w)
    print('wrote', prefix + '.csv', *paths, prefix + '_figures.md')


if __name__ == '__main__':
    _cli.run(main)
