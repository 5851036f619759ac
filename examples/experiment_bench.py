"""The collision experiment's speed, side by side in one session: the native FMU
UR10e_CollisionExperiment (one fmi2DoStep of 5 s, and 5000 steps of 1 ms from Python), the
fmucontainer product of examples/container.py (three steps, and 1 ms steps from fmpy) and the
fmpy-driven five-FMU chain of examples/chain.py; 5 s of the nominal experiment with the
document's push, median wall and CPU time of `--runs` interleaved runs. The native FMU's own
criterion benchmark is `cargo bench --bench experiment`.

    .venv/bin/python examples/experiment_bench.py [--runs 5] [--container PATH]
"""

import os
import statistics
import tempfile
import time

import _cli  # before numpy and fmpy: without the test venv, one sentence instead of a traceback
import numpy as np

import chain
import container
from fmu_session import Fmu, vec

STOP = 5.0
PUSH = {'contact.joint': container.JOINT, 'contact.magnitude': container.MAGNITUDE,
        'contact.start': container.ONSET, 'contact.duration': container.END - container.ONSET}


def native_one_step():
    fmu = Fmu(chain.experiment(), PUSH).start()
    wall, cpu = time.perf_counter(), time.process_time()
    fmu.step(0.0, STOP)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    alarm = fmu.get(['first_alarm_time'])[0]
    fmu.close()
    assert abs(alarm - 2.006) < 1e-9, alarm
    return {'wall_time': wall, 'cpu_time': cpu}


def native_1ms():
    setup = container.chain_setup(STOP)
    return chain.run_native(setup)


def main():
    ap = _cli.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--runs', type=_cli.positive(int), default=5)
    ap.add_argument('--container', help='an fmucontainer product built before (default: build one in a '
                                        'temporary folder)')
    args = ap.parse_args()
    _cli.require_fmus(*chain.FMUS, chain.experiment())
    with tempfile.TemporaryDirectory() as tmp:
        path = args.container
        if path is None:
            _cli.require('fmu_manipulation_toolbox')
            path = os.path.join(tmp, container.NAME + '.fmu')
            container.build(path)
        loops = {
            'native UR10e_CollisionExperiment, one fmi2DoStep of 5 s': native_one_step,
            'native UR10e_CollisionExperiment, 1 ms steps from Python (r read every step)': native_1ms,
            'fmucontainer product, 3 communication steps': lambda: container.run_native(path, STOP),
            'fmucontainer product, fmpy loop at 1 ms': lambda: container.run(path, STOP),
            'chain.run: 5 FMUs, fmpy loop at 1 ms': lambda: chain.run(container.chain_setup(STOP), full=True),
        }
        times = {name: [] for name in loops}
        for _ in range(args.runs):  # interleaved: a change of the machine's load hits every loop
            for name, loop in loops.items():
                o = loop()
                times[name].append((o['wall_time'], o['cpu_time']))
    print(f'{STOP:g} s simulated, median of {args.runs} interleaved runs (load average '
          f'{" ".join(open("/proc/loadavg").read().split()[:3]) if os.path.exists("/proc/loadavg") else "?"})')
    print('| run | wall (ms) | x real time (wall) | CPU (ms) | x real time (CPU) |')
    print('| --- | ---: | ---: | ---: | ---: |')
    for name, w in times.items():
        wall, cpu = (statistics.median(x) for x in zip(*w))
        print(f'| {name} | {wall * 1e3:.1f} | {STOP / wall:.0f} | {cpu * 1e3:.1f} | {STOP / cpu:.0f} |')


if __name__ == '__main__':
    _cli.run(main)
