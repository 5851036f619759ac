"""Threshold-calibration campaigns for the momentum observer, on Dask.

A campaign is a table of scenarios sampled reproducibly from a seed (scenario i always gets the
same parameters, whatever the campaign size): payload mass and centre of mass, known or unknown
to the controller and observer; the plant's unmodelled friction (a scale of the document's
section 4.3.1 friction); the inertia model believed by the controller and by the observer; circle
period and radius; contact joint (or none, a false-alarm run), magnitude, onset and duration.
Each scenario is one run of the native experiment FMU UR10e_CollisionExperiment (the chain of
examples/chain.py in one library: trajectory, IK, computed torque, UR10e plant, momentum
observer; `--engine chain` runs the five FMUs from Python instead, with the same table) and returns the per-joint residual floor
outside the contact, the peak residual during it, and for each candidate threshold scale (times
the observer's default thresholds [5, 5, 5, 2, 2, 2] N.m) the first alarm time and joint and the
false alarms.

The scenarios run on `dask.distributed`: a LocalCluster sized to the machine by default, or an
existing cluster with `--scheduler ADDRESS` (its workers must import this folder's modules and
see the FMUs: start them from the repository, e.g.
`PYTHONPATH=examples .venv/bin/dask worker ADDRESS`). Writes the table (CSV), PNG plots (ROC per
joint over the threshold scale, detection delay vs contact magnitude, floor vs payload and
speed) and the recommended per-joint thresholds with the detection rate and delay they give.

    .venv/bin/python examples/campaign.py --scenarios 200 [--seed 9] [--workers 2]
        [--scheduler tcp://host:8786] [--batch 1] [--serial] [--margin 1.5] [--out campaign]
"""

import csv
import math
import os
import sys
import time

import _cli  # before numpy and fmpy: without the test venv, one sentence instead of a traceback
import numpy as np

import calibration_set
import chain
from chain import DEFAULT_THRESHOLD, Setup

# A calibration applied to every scenario (--calibration): the values of a calibration.ssv or
# .json of `cargo run --release --bin calibrate`. The plant is the calibrated arm, the controller
# and observer believe it, and the candidate thresholds are scales of its recommended ones.
CALIBRATION = None


def base_threshold(calibration=None):
    """The thresholds the candidate scales multiply: the calibration's, else the default."""
    calibration = CALIBRATION if calibration is None else calibration
    th = calibration_set.thresholds(calibration) if calibration else None
    return DEFAULT_THRESHOLD if th is None else np.array(th)

HERE = os.path.dirname(os.path.abspath(__file__))
# Candidate threshold scales: thresholds = scale x DEFAULT_THRESHOLD, 2^(k/2) from 0.001 to 64
# (the wrist floors under mismatch sit near 0.005 of the default, an unknown payload's above 10).
SCALES = 2.0 ** (np.arange(-20, 13) / 2)
AFTER = 0.3      # s after the contact still counted as its response (decay and the arm's recovery)
TAIL = 0.5       # s simulated after the contact ends
RATED_PAYLOAD = 12.5  # kg, the UR10e's rated payload

PARAMS = ['index', 'seed', 'payload_mass', 'payload_com_x', 'payload_com_y', 'payload_com_z', 'payload_known',
          'friction_scale', 'ctl_inertia', 'obs_inertia', 'period', 'radius', 'contact_joint',
          'contact_magnitude', 'contact_onset', 'contact_duration', 'stop']


def sample(index, seed):
    """Scenario `index` of the campaign `seed`: its own random stream, so it never depends on
    the campaign size or on the order the scenarios run in."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, index]))
    joint = 0 if rng.random() < 0.25 else int(rng.integers(1, 7))
    # A contact force of 2 to 40 N at about 1 m on the big joints, 0.1 m on the wrists.
    lo, hi = (2.0, 40.0) if joint <= 3 else (0.2, 4.0)
    magnitude = float(np.exp(rng.uniform(math.log(lo), math.log(hi)))) * (1 if rng.random() < 0.5 else -1)
    onset = float(rng.uniform(0.3, 0.8))
    duration = float(rng.uniform(0.05, 0.3))
    return {
        'index': index, 'seed': seed,
        'payload_mass': float(rng.uniform(0.0, RATED_PAYLOAD)),
        'payload_com_x': float(rng.uniform(-0.05, 0.05)),
        'payload_com_y': float(rng.uniform(-0.05, 0.05)),
        'payload_com_z': float(rng.uniform(0.0, 0.15)),
        'payload_known': bool(rng.random() < 0.5),
        'friction_scale': float(rng.uniform(0.0, 1.5)),
        'ctl_inertia': int(rng.integers(0, 2)),
        'obs_inertia': int(rng.integers(0, 2)),
        'period': float(rng.uniform(3.0, 8.0)),
        'radius': float(rng.uniform(0.05, 0.15)),
        'contact_joint': joint,
        'contact_magnitude': magnitude if joint else 0.0,
        'contact_onset': onset,
        'contact_duration': duration,
        'stop': round(onset + duration + TAIL, 3),
    }


def scenarios(n, seed, start=0):
    return [sample(i, seed) for i in range(start, start + n)]


def setup_of(p, threshold=None, calibration=None):
    calibration = CALIBRATION if calibration is None else calibration
    threshold = base_threshold(calibration) if threshold is None else threshold
    return Setup(calibration=calibration, stop=p['stop'], period=p['period'], radius=p['radius'], friction_scale=p['friction_scale'],
                 payload_mass=p['payload_mass'],
                 payload_com=(p['payload_com_x'], p['payload_com_y'], p['payload_com_z']),
                 payload_known=p['payload_known'], ctl_inertia=p['ctl_inertia'], obs_inertia=p['obs_inertia'],
                 threshold=tuple(threshold), contact_joint=p['contact_joint'],
                 contact_magnitude=p['contact_magnitude'], contact_onset=p['contact_onset'],
                 contact_duration=p['contact_duration'])


def windows(t, p):
    """(quiet, response): outside the contact and its response, and the contact with AFTER s."""
    if not p['contact_joint']:
        return np.ones(t.size, bool), np.zeros(t.size, bool)
    response = (t >= p['contact_onset']) & (t < p['contact_onset'] + p['contact_duration'] + AFTER)
    return ~response, response


def evaluate(p, t, r, base=DEFAULT_THRESHOLD):
    """The figures of one scenario from its residuals (rows: time, columns: joints), with the
    candidate levels `SCALES x base`."""
    a = np.abs(r)
    quiet, response = windows(t, p)
    out = dict(p)
    floor = a[quiet].max(axis=0)
    out.update({f'floor_{j + 1}': float(floor[j]) for j in range(6)})
    # before the contact only (the whole run when there is none)
    before = a[t < p['contact_onset']] if p['contact_joint'] else a
    out.update({f'floor_before_{j + 1}': float(before[:, j].max()) for j in range(6)})
    # the first communication point at which the contact torque is applied
    out['contact_applied'] = float(t[response][0]) if response.any() else math.nan
    levels = SCALES[:, None] * np.asarray(base)[None, :]  # (scale, joint)
    over_quiet = a[quiet][None, :, :] > levels[:, None, :]  # (scale, sample, joint)
    false = over_quiet.any(axis=2).sum(axis=1)
    if response.any():
        ar, tr = a[response], t[response]
        peak = ar.max(axis=0)
        runmax = np.maximum.accumulate(ar, axis=0)
        # first sample of the response where joint j exceeds each level (n = none)
        first = np.stack([np.searchsorted(runmax[:, j], levels[:, j], side='right') for j in range(6)], axis=1)
    else:
        peak = np.full(6, math.nan)
        first = np.zeros((len(SCALES), 6), int)
        tr = np.zeros(0)
    out.update({f'peak_{j + 1}': float(peak[j]) for j in range(6)})
    n = tr.size
    for s in range(len(SCALES)):
        k = first[s].min() if n else 0
        if k < n:
            out[f'alarm_t_{s}'] = float(tr[k])
            out[f'alarm_joint_{s}'] = int(np.flatnonzero(ar[k] > levels[s])[-1] + 1)
        else:
            out[f'alarm_t_{s}'], out[f'alarm_joint_{s}'] = math.nan, 0
        out[f'false_alarms_{s}'] = int(false[s])
    for j in range(6):
        for s in range(len(SCALES)):
            out[f'cross_{j + 1}_{s}'] = float(tr[first[s, j]]) if n and first[s, j] < n else math.nan
    return out


# How a scenario runs: 'native' = the one FMU UR10e_CollisionExperiment (chain.run_native),
# 'chain' = the five-FMU Python loop (chain.run); the same table either way (--engine).
ENGINE = 'native'


def simulate(p, calibration=None, engine=None):
    """One scenario: co-simulate, evaluate. Returns (row, (wall seconds, CPU seconds))."""
    wall, cpu = time.perf_counter(), time.process_time()
    setup = setup_of(p, calibration=calibration)
    log = chain.run(setup, full=False) if (engine or ENGINE) == 'chain' else chain.run_native(setup)
    row = evaluate(p, log['t'], log['r'], base_threshold(calibration))
    return row, (time.perf_counter() - wall, time.process_time() - cpu)


def simulate_batch(batch, calibration=None, engine=None):
    """Several scenarios in one task: [(row, seconds), ...]."""
    return [simulate(p, calibration, engine) for p in batch]


def columns():
    return (PARAMS + ['contact_applied'] + [f'floor_{j}' for j in range(1, 7)]
            + [f'floor_before_{j}' for j in range(1, 7)] + [f'peak_{j}' for j in range(1, 7)]
            + [f'{k}_{s}' for s in range(len(SCALES)) for k in ('alarm_t', 'alarm_joint', 'false_alarms')]
            + [f'cross_{j}_{s}' for j in range(1, 7) for s in range(len(SCALES))])


# --------------------------------------------------------------------------------------------
# Running: serial, or on a Dask cluster
# --------------------------------------------------------------------------------------------

def _bar(total, desc):
    from tqdm import tqdm
    return tqdm(total=total, desc=desc, unit='scenario', mininterval=1.0, file=sys.stderr)


def run_serial(params, progress=True):
    rows, seconds = {}, {}
    bar = _bar(len(params), 'serial') if progress else None
    for p in params:
        rows[p['index']], seconds[p['index']] = simulate(p, CALIBRATION)
        if bar:
            bar.update()
    if bar:
        bar.close()
    return [rows[i] for i in sorted(rows)], seconds


def _worker_can_run(examples):
    """Run on each worker: can it import the chain and see the FMUs?"""
    import importlib
    import sys as _sys
    if examples not in _sys.path:
        _sys.path.insert(0, examples)
    fs = importlib.import_module('fmu_session')
    return all(os.path.isfile(os.path.join(fs.ROOT, 'fmu', f + '.fmu')) for f in
               ('UR10e', 'UR10e_CircleTrajectory', 'UR10e_IK', 'UR10e_ComputedTorque', 'UR10e_MomentumObserver',
                'UR10e_InverseDynamics', 'UR10e_CollisionExperiment'))


def run_dask(params, client, progress=True, on_result=None, batch=1):
    """Every scenario (or every `batch` consecutive scenarios) as one task with a key of its own
    (campaign seed and indices). A task whose worker dies is run again by the scheduler on
    another worker; results are kept by scenario index, so a scenario is neither lost nor counted
    twice. `on_result(done, client)` is called after each task's results (tests use it to kill a
    worker mid-campaign)."""
    from dask.distributed import as_completed
    ok = client.run(_worker_can_run, HERE)
    if not all(ok.values()):
        raise RuntimeError(f'workers without the FMUs or this folder on their path: {ok}')
    batches = [params[k:k + batch] for k in range(0, len(params), batch)]
    keys = [f"ur10e-scenario-{b[0]['seed']}-{b[0]['index']}" + (f"-{b[-1]['index']}" if len(b) > 1 else '')
            for b in batches]
    futures = client.map(simulate_batch, batches, calibration=CALIBRATION, engine=ENGINE, key=keys, retries=2)
    rows, seconds, duplicates = {}, {}, 0
    bar = _bar(len(params), 'dask') if progress else None
    for fut in as_completed(futures):
        for row, sec in fut.result():
            i = row['index']
            if i in rows:
                duplicates += 1
                continue
            rows[i], seconds[i] = row, sec
            if bar:
                bar.update()
        if on_result:
            on_result(len(rows), client)
    if bar:
        bar.close()
    missing = {p['index'] for p in params} - set(rows)
    if missing or duplicates:
        raise RuntimeError(f'{len(missing)} scenarios missing, {duplicates} results received twice')
    return [rows[i] for i in sorted(rows)], seconds


def local_cluster(workers=None):
    """A LocalCluster of single-threaded worker processes, one per core by default (each
    co-simulation is one Python thread; processes keep the GIL out of the way)."""
    from dask.distributed import Client, LocalCluster
    n = workers or os.cpu_count() or 1
    # The nanny starts (and restarts) every worker with this folder on its path.
    path = os.pathsep.join([HERE] + [p for p in os.environ.get('PYTHONPATH', '').split(os.pathsep) if p])
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=':0',
                           env={'PYTHONPATH': path})
    return cluster, Client(cluster)


# --------------------------------------------------------------------------------------------
# Results: table, recommendation, plots
# --------------------------------------------------------------------------------------------

def write_table(path, rows):
    cols = columns()
    with open(path, 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([repr(r[c]) if isinstance(r[c], float) else r[c] for c in cols])


def read_table(path):
    with open(path) as f:
        rd = csv.DictReader(f)
        return [{k: _parse(v) for k, v in row.items()} for row in rd]


def _parse(v):
    if v in ('True', 'False'):
        return v == 'True'
    try:
        return int(v)
    except ValueError:
        return float(v)


def as_arrays(rows):
    return {c: np.array([r[c] for r in rows]) for c in columns()}


def level_index(value, joint):
    """The smallest candidate level of `joint` (1-based) at or above `value`."""
    levels = SCALES * base_threshold()[joint - 1]
    i = int(np.searchsorted(levels, value * (1 - 1e-12)))
    return min(i, len(SCALES) - 1) if i < len(SCALES) else None


def recommend(rows, margin=1.5, where=None):
    """Per joint: the smallest candidate level at or above `margin` times the largest residual
    without contact (of the rows selected by `where`): every no-contact run, and every contact run
    before its contact. Returns (thresholds, level indices, floors)."""
    sel = [r for r in rows if where is None or where(r)]
    if not any(not r['contact_joint'] for r in sel):
        raise ValueError('no no-contact runs to calibrate on')
    floor = np.array([max(r[f'floor_before_{j}'] for r in sel) for j in range(1, 7)])
    idx = [level_index(margin * floor[j - 1], j) for j in range(1, 7)]
    if None in idx:
        raise ValueError(f'floor {floor} beyond the candidate levels')
    thr = np.array([SCALES[i] * base_threshold()[j] for j, i in enumerate(idx)])
    return thr, idx, floor


def alarms_at(row, idx):
    """First alarm (time, joint) in the contact response for per-joint level indices `idx`."""
    times = [row[f'cross_{j}_{idx[j - 1]}'] for j in range(1, 7)]
    finite = [x for x in times if not math.isnan(x)]
    if not finite:
        return math.nan, 0
    t = min(finite)
    return t, max(j for j in range(1, 7) if times[j - 1] == t)


def false_alarm(row, thr):
    return any(row[f'floor_{j}'] > thr[j - 1] for j in range(1, 7))


def assess(rows, thr, idx, where=None):
    """Detection rate, delay and isolation of the contact runs, false alarms of all runs, for the
    thresholds `thr` (on the candidate levels `idx`)."""
    sel = [r for r in rows if where is None or where(r)]
    contact = [r for r in sel if r['contact_joint']]
    quiet = [r for r in sel if not r['contact_joint']]
    delays, isolated, per_joint, early = [], 0, {j: [0, 0] for j in range(1, 7)}, 0
    strong = [0, 0]  # contacts of at least twice their joint's threshold: (detected, assessed)
    for r in contact:
        if any(r[f'floor_before_{j}'] > thr[j - 1] for j in range(1, 7)):
            early += 1  # an alarm before the contact: not a detection of it
            continue
        t, j = alarms_at(r, idx)
        per_joint[r['contact_joint']][1] += 1
        if abs(r['contact_magnitude']) >= 2 * thr[r['contact_joint'] - 1]:
            strong[0] += not math.isnan(t)
            strong[1] += 1
        if not math.isnan(t):
            delays.append(t - r['contact_applied'])
            isolated += j == r['contact_joint']
            per_joint[r['contact_joint']][0] += 1
    d = np.array(delays)
    return {
        'runs': len(sel), 'contact_runs': len(contact), 'no_contact_runs': len(quiet),
        'alarm_before_contact': early, 'assessed': len(contact) - early,
        'detected': len(delays), 'detection_rate': len(delays) / max(len(contact) - early, 1),
        'per_joint': per_joint, 'strong': strong,
        'isolated_rate': isolated / max(len(delays), 1),
        'delay_median': float(np.median(d)) if d.size else math.nan,
        'delay_p90': float(np.percentile(d, 90)) if d.size else math.nan,
        'delay_max': float(d.max()) if d.size else math.nan,
        'false_alarm_runs': sum(false_alarm(r, thr) for r in quiet),
        'false_alarm_contact_runs': sum(false_alarm(r, thr) for r in contact),
    }


GROUPS = {
    'payload known': lambda r: r['payload_known'],
    'all runs': None,
}


def uncalibrated_groups(rows):
    """The groups of GROUPS without a no-contact run among `rows` (scenarios or results): their
    thresholds cannot be calibrated."""
    return [name for name, where in GROUPS.items()
            if not any(not r['contact_joint'] and (where is None or where(r)) for r in rows)]


def check_calibratable(n, seed, start=0):
    """Before any simulation: every group of the campaign's `n` scenarios needs a run without
    contact, else name the smallest campaign of this seed and start that has one."""
    groups = uncalibrated_groups(scenarios(n, seed, start))
    if not groups:
        return
    enough = next((m for m in range(n + 1, n + 10001) if not uncalibrated_groups(scenarios(m, seed, start))), None)
    fix = f'use --scenarios {enough} or more' if enough else 'use another --seed'
    raise _cli.UsageError(f'scenarios {start} to {start + n - 1} of seed {seed} contain no run without contact '
                          f'({", ".join(groups)}), which the thresholds are calibrated on: {fix}')


def report(rows, margin):
    lines = []
    out = {}
    for name, where in GROUPS.items():
        thr, idx, floor = recommend(rows, margin, where)
        a = assess(rows, thr, idx, where)
        out[name] = (thr, idx, floor, a)
        pj = ', '.join(f'{j}: {d}/{n}' for j, (d, n) in a['per_joint'].items())
        lines += [
            f'### {name} ({a["runs"]} runs, {a["no_contact_runs"]} without contact)',
            '',
            '| | joint 1 | joint 2 | joint 3 | joint 4 | joint 5 | joint 6 |',
            '| --- | --- | --- | --- | --- | --- | --- |',
            '| largest residual without contact (N.m) | ' + ' | '.join(f'{x:.3g}' for x in floor) + ' |',
            '| recommended threshold (N.m) | ' + ' | '.join(f'{x:.3g}' for x in thr) + ' |',
            '| threshold / floor | ' + ' | '.join(f'{x / f:.2f}' for x, f in zip(thr, floor)) + ' |',
            '',
            f'- thresholds: the smallest candidate level at or above {margin:g} x the largest residual without '
            f'contact (no-contact runs, and contact runs before their contact)',
            f'- false alarms: {a["false_alarm_runs"]} of {a["no_contact_runs"]} no-contact runs; '
            f'{a["false_alarm_contact_runs"]} of {a["contact_runs"]} contact runs outside their contact',
            f'- detection: {a["detected"]} of {a["assessed"]} contacts ({100 * a["detection_rate"]:.1f} %) '
            f'without an alarm before them ({a["alarm_before_contact"]} contact runs had one); per contact joint '
            f'(detected/assessed) {pj}; contacts of at least twice their joint\'s threshold: '
            f'{a["strong"][0]} of {a["strong"][1]}',
            f'- delay: median {1e3 * a["delay_median"]:.0f} ms, 90th percentile {1e3 * a["delay_p90"]:.0f} ms, '
            f'max {1e3 * a["delay_max"]:.0f} ms; first alarm on the contact joint in '
            f'{100 * a["isolated_rate"]:.1f} % of detections',
            '',
        ]
    return '\n'.join(lines), out


def roc(A, j, sel):
    """Joint j alone, per candidate scale: (false-alarm rate over the no-contact runs, detection
    rate over the contacts on joint j without an earlier excess of r_j)."""
    q = (A['contact_joint'] == 0) & sel
    c = (A['contact_joint'] == j) & sel
    far, det = [], []
    for s, scale in enumerate(SCALES):
        level = scale * base_threshold()[j - 1]
        far.append(np.mean(A[f'floor_{j}'][q] > level) if q.any() else math.nan)
        ok = c & (A[f'floor_before_{j}'] <= level)
        det.append(np.mean(~np.isnan(A[f'cross_{j}_{s}'][ok])) if ok.any() else math.nan)
    return np.array(far), np.array(det)


def plots(rows, rec, prefix):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    A = as_arrays(rows)
    paths = []
    known = A['payload_known'].astype(bool)
    quiet_runs = A['contact_joint'] == 0

    # ROC per joint over the threshold scale: joint j's own residual against its threshold
    # (scale x its default), detections among the contacts on joint j, false alarms among the
    # no-contact runs.
    fig, axes = plt.subplots(2, 3, figsize=(12, 7), sharex=True, sharey=True)
    thr, idx = rec['payload known'][0], rec['payload known'][1]
    for j, ax in enumerate(axes.flat, start=1):
        for name, sel, style in (('payload known', known, '-'), ('all runs', np.ones_like(known), '--')):
            far, det = roc(A, j, sel)
            ax.plot(far, det, style + 'o', ms=3, label=name)
        far, det = roc(A, j, known)
        ax.plot(far[idx[j - 1]], det[idx[j - 1]], 'k*', ms=10,
                label=f'recommended {thr[j - 1]:.3g} N.m' if j == 1 else None)
        ax.annotate(f'{thr[j - 1]:.3g} N.m', (far[idx[j - 1]], det[idx[j - 1]]), xytext=(8, -12),
                    textcoords='offset points', fontsize=8)
        ax.set_title(f'joint {j}: r{j} vs its threshold', fontsize=10)
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel('false-alarm rate (no-contact runs)')
    for ax in axes[:, 0]:
        ax.set_ylabel('detection rate (contacts on the joint)')
    axes[0, 0].legend(fontsize=8, loc='lower right')
    fig.suptitle(f'ROC per joint over the threshold scale (threshold = scale x default, scale '
                 f'{SCALES[0]:.3g} to {SCALES[-1]:.3g}; star: recommended, payload known), {len(rows)} scenarios',
                 fontsize=10)
    fig.tight_layout()
    paths.append(prefix + '_roc.png')
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)

    # Detection delay vs contact magnitude at the recommended thresholds (payload known).
    fig, ax = plt.subplots(figsize=(8, 5))
    idx = rec['payload known'][1]
    for j in range(1, 7):
        sel = [r for r in rows if r['contact_joint'] == j and r['payload_known']]
        mags = [abs(r['contact_magnitude']) for r in sel]
        al = [alarms_at(r, idx)[0] for r in sel]
        d = [1e3 * (t - r['contact_applied']) if not math.isnan(t) else math.nan for t, r in zip(al, sel)]
        det = [(m, x) for m, x in zip(mags, d) if not math.isnan(x)]
        miss = [m for m, x in zip(mags, d) if math.isnan(x)]
        if det:
            ax.scatter(*zip(*det), s=14, color=f'C{j - 1}', label=f'joint {j}')
        if miss:
            ax.scatter(miss, [1e3 * (0.3 + AFTER) * 1.05] * len(miss), s=18, marker='x', color=f'C{j - 1}')
    ax.axhline(1e3 * (0.3 + AFTER), color='k', lw=0.6, ls=':')
    ax.text(0.21, 1e3 * (0.3 + AFTER) * 1.1, 'x = not detected', fontsize=8)
    ax.set_xscale('log')
    ax.set_yscale('log')
    ax.set_xlabel('|contact torque| (N.m)')
    ax.set_ylabel('detection delay (ms)')
    ax.set_title('Detection delay at the recommended thresholds (payload known)\n'
                 'thresholds ' + ', '.join(f'{x:.3g}' for x in thr) + ' N.m', fontsize=10)
    ax.legend(fontsize=8, ncol=3)
    ax.grid(alpha=0.3, which='both')
    fig.tight_layout()
    paths.append(prefix + '_delay.png')
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)

    # Residual floor vs payload and speed.
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharey='row')
    speed = 2 * np.pi * A['radius'] / A['period']
    big = np.max([A[f'floor_{j}'] for j in (1, 2, 3)], axis=0)
    wrist = np.max([A[f'floor_{j}'] for j in (4, 5, 6)], axis=0)
    for row, (y, label) in enumerate(((big, 'joints 1-3'), (wrist, 'joints 4-6'))):
        for col, (x, xl) in enumerate(((A['payload_mass'], 'payload mass (kg)'), (speed, 'TCP speed (m/s)'))):
            ax = axes[row, col]
            ax.scatter(x[known], y[known], s=10, label='payload known to the observer')
            ax.scatter(x[~known], y[~known], s=10, marker='^', label='payload unknown')
            ax.set_yscale('log')
            ax.set_xlabel(xl)
            ax.grid(alpha=0.3, which='both')
        axes[row, 0].set_ylabel(f'largest residual floor, {label} (N.m)')
    axes[0, 0].legend(fontsize=8)
    fig.suptitle('Residual floor outside the contact, every scenario', fontsize=10)
    fig.tight_layout()
    paths.append(prefix + '_floor.png')
    fig.savefig(paths[-1], dpi=90)
    plt.close(fig)
    return paths


def verify_no_false_alarm(rows, thr, where=None, limit=None):
    """Re-run the no-contact scenarios with `thr` in the observer FMU and return the number of
    samples in which its own `collision` output was true (expected: 0)."""
    sel = [r for r in rows if not r['contact_joint'] and (where is None or where(r))][:limit]
    alarms = 0
    for r in sel:
        log = chain.run(setup_of({k: r[k] for k in PARAMS}, thr), full=True)
        alarms += int(log['collision'].sum())
    return alarms, len(sel)


def main(argv=None):
    ap = _cli.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--scenarios', type=_cli.positive(int), default=200)
    ap.add_argument('--seed', type=int, default=9)
    ap.add_argument('--start', type=int, default=0, help='index of the first scenario')
    ap.add_argument('--scheduler', help='address of an existing Dask scheduler')
    ap.add_argument('--workers', type=_cli.positive(int), help='LocalCluster workers (default: one per core)')
    ap.add_argument('--serial', action='store_true', help='no Dask: run the scenarios in this process')
    ap.add_argument('--batch', type=_cli.positive(int), default=1,
                    help='scenarios per Dask task (fewer, larger tasks for big campaigns)')
    ap.add_argument('--margin', type=_cli.positive(), default=1.5, help='thresholds >= margin x the no-contact floor')
    ap.add_argument('--out', default='campaign', help='folder for the table, the plots and the thresholds')
    ap.add_argument('--no-progress', action='store_true')
    ap.add_argument('--from-table', help='no simulation: the report and plots of a table written before')
    ap.add_argument('--verify', action='store_true',
                    help='re-run the no-contact scenarios with the recommended thresholds in the observer FMU')
    ap.add_argument('--calibration', metavar='FILE.ssv',
                    help='a calibration of `cargo run --release --bin calibrate` (.ssv or .json) '
                         'applied to every scenario; candidate thresholds scale its recommended ones')
    ap.add_argument('--engine', choices=('native', 'chain'), default='native',
                    help='native: each scenario on the one FMU UR10e_CollisionExperiment (default); '
                         'chain: the five-FMU loop of examples/chain.py (same table, about 7 times slower)')
    args = ap.parse_args(argv)
    _cli.require('matplotlib', 'tqdm')
    if args.start < 0:
        ap.error(f'--start {args.start} is below 0')
    _cli.out_dir(args.out)
    if args.from_table:
        if not os.path.isfile(args.from_table):
            raise _cli.UsageError(f'no table {args.from_table}: name a campaign_results.csv written before')
    else:
        check_calibratable(args.scenarios, args.seed, args.start)
        if not args.serial:
            _cli.require('dask', 'distributed')
    if not args.from_table or args.verify:
        _cli.require_fmus(*chain.FMUS, chain.experiment())
    global CALIBRATION, ENGINE
    CALIBRATION = None
    ENGINE = args.engine
    if args.calibration:
        CALIBRATION = calibration_set.load_or_exit(args.calibration, 'campaign')
    params = scenarios(args.scenarios, args.seed, args.start)
    wall = time.perf_counter()
    if args.from_table:
        rows, seconds = read_table(args.from_table), {}
        if uncalibrated_groups(rows):
            raise _cli.UsageError(f'{args.from_table} has no run without contact '
                                  f'({", ".join(uncalibrated_groups(rows))}) to calibrate on: '
                                  f'write it from a larger campaign')
        where = 'table ' + args.from_table
    elif args.serial:
        rows, seconds = run_serial(params, not args.no_progress)
        where = 'serial, in this process'
    else:
        from dask.distributed import Client
        cluster = None
        if args.scheduler:
            try:
                client = Client(args.scheduler)
            except (OSError, TimeoutError) as e:
                raise _cli.UsageError(f'no Dask scheduler answers at {args.scheduler} ({e}): start one or '
                                      f'leave out --scheduler for a local cluster') from None
        else:
            cluster, client = local_cluster(args.workers)
        n_workers = len(client.scheduler_info()['workers'])
        print(f'Dask: {n_workers} workers (up in {time.perf_counter() - wall:.1f} s), '
              f'dashboard {client.dashboard_link}', flush=True)
        wall = time.perf_counter()
        try:
            rows, seconds = run_dask(params, client, not args.no_progress, batch=args.batch)
        finally:
            client.close()
            if cluster:
                cluster.close()
        where = f'{n_workers} Dask workers' + (f', {args.batch} scenarios per task' if args.batch > 1 else '')
    wall = time.perf_counter() - wall
    table_path = os.path.join(args.out, 'campaign_results.csv')
    if not args.from_table:
        write_table(table_path, rows)
    sec = np.array([w for w, _ in seconds.values()])
    cpu = np.array([c for _, c in seconds.values()])
    sim = sum(r['stop'] for r in rows)
    load = ' (load average %s)' % ' '.join(open('/proc/loadavg').read().split()[:3]) if os.path.exists('/proc/loadavg') else ''
    cost = (f'{len(rows)} scenarios ({sim:.0f} s simulated) in {wall:.1f} s on {where}{load}: '
            f'{len(rows) / wall:.2f} scenarios/s; one scenario {sec.mean():.3f} s on average '
            f'(median {np.median(sec):.3f} s, {sim / sec.sum():.1f} x real time), {cpu.mean():.3f} CPU s' if sec.size else
            f'{len(rows)} scenarios ({sim:.0f} s simulated) from {where}')
    text, rec = report(rows, args.margin)
    paths = plots(rows, rec, os.path.join(args.out, 'campaign'))
    with open(os.path.join(args.out, 'campaign_thresholds.md'), 'w') as f:
        f.write(cost + '\n\n' + text)
    if args.verify:
        for name, where in GROUPS.items():
            alarms, runs = verify_no_false_alarm(rows, rec[name][0], where)
            text += (f'\nVerified ({name}): the observer FMU with the recommended thresholds raised '
                     f'its collision flag in {alarms} samples over the {runs} no-contact runs.\n')
        with open(os.path.join(args.out, 'campaign_thresholds.md'), 'w') as f:
            f.write(cost + '\n\n' + text)
    print(cost)
    print(text)
    print('wrote', table_path, *paths, os.path.join(args.out, 'campaign_thresholds.md'))
    return rows, rec


if __name__ == '__main__':
    _cli.run(main)
