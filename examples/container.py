"""The collision experiment as one FMU made of FMUs: fmucontainer (fmu_manipulation_toolbox) packs
the chain of examples/chain.py into an FMI 2.0 Co-Simulation FMU whose own library runs the four
FMUs natively, so a tool takes the whole experiment as one block. The SSP-composition example:
the native `fmu/UR10e_CollisionExperiment.fmu` of `cargo run --release` is the same experiment
as a model of ours (parameters, FMU state, Model Exchange, glibc 2.17); this container is
`fmu/container/UR10e_CollisionContainer.fmu` (docs/container.md).

    UR10e_CircleTrajectory -> UR10e_IK -> UR10e_ComputedTorque -> UR10e (plant, built-in observer)

Inputs: the plant's external torque `tau_ext[1..6]` (the master applies the push). Outputs: `q`,
`qd`, the TCP pose (`x`, `y`, `z`, `quat.*`), the motor torques `tau`, the built-in observer's
`r`, `collision`, `collision_joint`. The plant starts at the IK solution of the first circle pose
with the joint velocity of the first twist (start values of `q0`, `qd0` inside the container).
The container steps its FMUs one after the other every 1 ms (sequential mode), the plant first:
each FMU then reads the values of the same communication point, as in chain.run, and the
container's outputs are those of chain.run one step later, bit for bit. At initialization
fmucontainer orders the FMUs along the links (trajectory, IK, plant, controller), cutting the
feedback loop before the plant, whose outputs do not depend on its torques.

    .venv/bin/python examples/container.py [--fmu fmu/container/UR10e_CollisionContainer.fmu] [--run]
        [--runs 5]

`--run` simulates 5 s with fmpy (20 N.m on joint 2 from 2.0 s to 2.5 s through `tau_ext[2]`) at
1 ms steps and in three steps, checks the detection and the residuals against chain.run on the
same experiment, and times all three (`--runs` interleaved runs of each, median wall and CPU
time).
"""

import importlib.metadata
import json
import logging
import math
import os
import statistics
import tempfile
import time
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import _cli  # before numpy and fmpy: without the test venv, one sentence instead of a traceback
import numpy as np
from fmpy import read_model_description

import chain
from chain import POSE, TRAJ_OUT, Setup
from fmu_session import ROOT, Fmu, vec

NAME = 'UR10e_CollisionContainer'
H = 1e-3  # the container's internal step, s (the chain's communication step)
JOINT, MAGNITUDE, ONSET, END = 2, 20.0, 2.0, 2.5  # the push: N.m on joint 2 from 2.0 s to 2.5 s
# Sequential mode steps the FMUs in this order, each with the outputs the previous ones just
# computed: the plant first, so the controller sees the new joint state and the new reference.
FMUS = ['UR10e.fmu', 'UR10e_CircleTrajectory.fmu', 'UR10e_IK.fmu', 'UR10e_ComputedTorque.fmu']

LINKS = (
    [('UR10e_CircleTrajectory.fmu', n, 'UR10e_IK.fmu', n) for n in TRAJ_OUT]
    + [('UR10e_IK.fmu', f'{a}[{i}]', 'UR10e_ComputedTorque.fmu', f'{b}[{i}]')
       for a, b in (('q', 'q_d'), ('qd', 'qd_d'), ('qdd', 'qdd_d')) for i in range(1, 7)]
    + [('UR10e.fmu', n, 'UR10e_ComputedTorque.fmu', n) for n in vec('q') + vec('qd')]
    + [('UR10e_ComputedTorque.fmu', n, 'UR10e.fmu', n) for n in vec('tau')]
)
INPUTS = vec('tau_ext')
ROBOT_OUT = vec('q') + vec('qd') + POSE + vec('r')
# (FMU, output): exposed under the output's own name.
OUTPUTS = ([('UR10e.fmu', n) for n in ROBOT_OUT + ['collision', 'collision_joint']]
           + [('UR10e_ComputedTorque.fmu', n) for n in vec('tau')])


def description(q0, qd0):
    """The container in fmucontainer's JSON description format."""
    return {
        'name': NAME + '.fmu',
        'step_size': H,
        'sequential': True,
        'auto_link': False, 'auto_input': False, 'auto_output': False,
        'auto_parameter': False, 'auto_local': False,
        'fmu': FMUS,
        'link': [list(link) for link in LINKS],
        'input': [[n, 'UR10e.fmu', n] for n in INPUTS],
        'output': [[fmu, n, n] for fmu, n in OUTPUTS],
        'drop': unused_outputs(),
        'start': [['UR10e.fmu', n, repr(float(x))]
                  for names, values in ((vec('q0'), q0), (vec('qd0'), qd0)) for n, x in zip(names, values)],
    }


def unused_outputs():
    """The outputs of the FMUs that are neither linked nor exposed, dropped explicitly (else
    fmucontainer warns about each of them)."""
    used = {(fmu, n) for fmu, n, _, _ in LINKS} | set(OUTPUTS)
    return [[fmu, v.name] for fmu in FMUS
            for v in read_model_description(os.path.join(ROOT, 'fmu', fmu)).modelVariables
            if v.causality == 'output' and (fmu, v.name) not in used]


def start_state():
    """The plant's start state on the default circle (chain.start_state)."""
    traj, ik, q0, qd0 = chain.start_state(Setup())
    traj.close()
    ik.close()
    return q0, qd0


def build(path):
    """Write the container to `path` from the FMUs in fmu/, its model description completed
    (model_description); its JSON description and the toolbox's licence (BSD-2-Clause, which
    covers the container's own library) go into the container's documentation/. Returns the
    plant's start state."""
    from fmu_manipulation_toolbox.assembly import Assembly
    logging.getLogger('fmu_manipulation_toolbox').setLevel(logging.WARNING)
    q0, qd0 = start_state()
    path = Path(path).resolve()
    with tempfile.TemporaryDirectory() as tmp:
        desc = Path(tmp) / (NAME + '.json')
        desc.write_text(json.dumps(description(q0, qd0), indent=2) + '\n')
        Assembly(desc, fmu_directory=Path(ROOT) / 'fmu').make_fmu(filename=path)
    with zipfile.ZipFile(path) as zf:
        members = {i.filename: zf.read(i) for i in zf.infolist()}
    members['modelDescription.xml'] = model_description(members['modelDescription.xml'])
    members['documentation/licenses/fmu_manipulation_toolbox.txt'] = (
        importlib.metadata.distribution('fmu_manipulation_toolbox').read_text('licenses/LICENSE.txt'))
    with zipfile.ZipFile(path, 'w', zipfile.ZIP_DEFLATED) as zf:
        for name, data in members.items():
            zf.writestr(name, data)
    return q0, qd0


def link_name(fmu, name):
    """fmucontainer's name for a variable of an embedded FMU (a link's variable in the container)."""
    return f'{Path(fmu).stem.lower()}.{name}'


def model_description(xml):
    """fmucontainer's modelDescription.xml, completed. Each Real variable gets the unit of the
    FMU variable it stands for (an exposed input or output, or a link), and the container the
    UnitDefinitions of the FMUs; `license` says what the archive holds instead of fmucontainer's
    fixed "Proprietary", and the builder's login name is not kept as `author`."""
    units, definitions = {}, {}
    for fmu in FMUS:
        with zipfile.ZipFile(os.path.join(ROOT, 'fmu', fmu)) as zf:
            root = ET.fromstring(zf.read('modelDescription.xml'))
        definitions.update({u.get('name'): u for u in root.iter('Unit')})
        for v in root.iter('ScalarVariable'):
            real = v.find('Real')
            if real is not None and real.get('unit'):
                units[link_name(fmu, v.get('name'))] = real.get('unit')
    exposed = {n: link_name('UR10e.fmu', n) for n in INPUTS} | {n: link_name(fmu, n) for fmu, n in OUTPUTS}
    root = ET.fromstring(xml)
    used = set()
    for v in root.iter('ScalarVariable'):
        unit = units.get(exposed.get(v.get('name'), v.get('name')))
        if unit:
            v.find('Real').set('unit', unit)
            used.add(unit)
    unit_definitions = ET.Element('UnitDefinitions')
    unit_definitions.extend(definitions[u] for u in sorted(used))
    root.insert(list(root).index(root.find('CoSimulation')) + 1, unit_definitions)
    root.set('license', 'MIT (the UR10e FMUs); BSD-2-Clause (the container library, fmu_manipulation_toolbox: '
                        'documentation/licenses/fmu_manipulation_toolbox.txt)')
    root.attrib.pop('author', None)
    return ET.tostring(root, encoding='UTF-8', xml_declaration=True)


def push(t, magnitude=MAGNITUDE):
    """tau_ext at time t: the push on joint 2 from 2.0 s to 2.5 s."""
    tau_ext = np.zeros(6)
    if ONSET <= t < END:
        tau_ext[JOINT - 1] = magnitude
    return tau_ext


def run(path, stop=5.0, magnitude=MAGNITUDE):
    """The experiment on the container at 1 ms communication steps: the push set before each step,
    every output read after it (at t + h). Returns a dict of arrays (`outputs`: the Real outputs,
    ROBOT_OUT then tau) and the wall and CPU time of the loop."""
    n = int(round(stop / H))
    fmu = Fmu(NAME, path=path).start()
    inp, out = fmu.port(INPUTS), fmu.port(ROBOT_OUT + vec('tau'))
    t = np.arange(1, n + 1) * H
    values = np.empty((n, len(ROBOT_OUT) + 6))
    collision, joint = np.empty(n, bool), np.empty(n, int)
    wall, cpu = time.perf_counter(), time.process_time()
    for k in range(n):
        inp.set(push(k * H, magnitude))
        fmu.step(k * H, H)
        values[k] = out.get()
        collision[k], joint[k] = fmu.flag('collision'), fmu.integer('collision_joint')
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    fmu.close()
    cols = dict(zip(['q', 'qd', 'pose', 'r', 'tau'], np.split(values, [6, 12, 19, 25], axis=1)))
    return {'t': t, 'outputs': values, **cols, 'collision': collision, 'collision_joint': joint,
            'wall_time': wall, 'cpu_time': cpu}


def run_native(path, stop=5.0):
    """The same experiment in three communication steps (the push changes only at 2.0 s and
    2.5 s): the container takes its 1 ms steps natively, with no call from Python in between.
    Returns the Real outputs at `stop` (a row of run's `outputs`) and the wall and CPU time."""
    fmu = Fmu(NAME, path=path).start()
    inp, out = fmu.port(INPUTS), fmu.port(ROBOT_OUT + vec('tau'))
    edges = [0.0, ONSET, END, stop]
    wall, cpu = time.perf_counter(), time.process_time()
    for a, b in zip(edges, edges[1:]):
        inp.set(push(a))
        fmu.step(a, b - a)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    values = out.get()
    fmu.close()
    return {'outputs': values, 'wall_time': wall, 'cpu_time': cpu}


def chain_setup(stop=5.0, magnitude=MAGNITUDE):
    """The same experiment for chain.run: every FMU on its defaults, the same push."""
    return Setup(stop=stop, contact_joint=JOINT, contact_magnitude=magnitude, contact_onset=ONSET,
                 contact_duration=END - ONSET)


def first_alarm(t, collision, joint):
    """(time, joint) of the first alarm, or (nan, 0)."""
    idx = np.flatnonzero(collision)
    return (float(t[idx[0]]), int(joint[idx[0]])) if idx.size else (math.nan, 0)


def main():
    ap = _cli.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--fmu', default=os.path.join(ROOT, 'fmu', 'container', NAME + '.fmu'))
    ap.add_argument('--run', action='store_true')
    ap.add_argument('--runs', type=_cli.positive(int), default=5)
    args = ap.parse_args()
    _cli.require('fmu_manipulation_toolbox')
    _cli.out_file(args.fmu, '--fmu')
    # The container packs these four; --run also runs chain.run, which needs every FMU of the chain.
    _cli.require_fmus(*(chain.FMUS if args.run else (Path(f).stem for f in FMUS)))
    build(args.fmu)
    print(f'wrote {args.fmu}')
    if not args.run:
        return
    stop = 5.0
    loops = {'container, fmpy loop at 1 ms': lambda: run(args.fmu, stop),
             'container, 3 communication steps': lambda: run_native(args.fmu, stop),
             'chain.run, 5 FMUs, fmpy loop at 1 ms': lambda: chain.run(chain_setup(stop), full=True)}
    times = {name: [] for name in loops}
    for _ in range(args.runs):  # interleaved, so that a change of the machine's load hits every loop
        out = {name: loop() for name, loop in loops.items()}
        for name, o in out.items():
            times[name].append((o['wall_time'], o['cpu_time']))
    res, native, ref = out.values()
    t_alarm, j_alarm = first_alarm(res['t'], res['collision'], res['collision_joint'])
    ref_alarm, ref_joint = first_alarm(ref['t'], ref['collision'], ref['collision_joint'])
    # The chain logs at t_k before stepping, the container after its step to t_k + h.
    diff = np.abs(res['r'][:-1] - ref['r_builtin'][1:]).max()
    last = np.abs(native['outputs'] - res['outputs'][-1]).max()
    print(f'container: first alarm at {t_alarm:.3f} s on joint {j_alarm}; chain: {ref_alarm:.3f} s on '
          f'joint {ref_joint}; largest difference of the residuals {diff:.2e} N.m; 3 steps vs 1 ms loop '
          f'at {stop:g} s: largest difference of the outputs {last:.2e}')
    print(f'{stop:g} s simulated, median of {args.runs} interleaved runs; real-time factor = wall / simulated')
    for name, w in times.items():
        wall, cpu = (statistics.median(x) for x in zip(*w))
        print(f'{name}: wall {wall:.3f} s (real-time factor {wall / stop:.4f}, {stop / wall:.1f} x real time), '
              f'CPU {cpu:.3f} s; walls {", ".join(f"{x:.3f}" for x, _ in w)}')


if __name__ == '__main__':
    _cli.run(main)
