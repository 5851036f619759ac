"""Table and bar chart of bench/compare.sh from its pass files.

    python bench/compare_table.py DIR PASSES CHART STATES CPU

Each side's figure is its fastest of the interleaved passes (the least disturbed one); the
ratio is ours / reference, the target the one of issue 11.
"""

import platform
import subprocess
import sys

# (label, our op, reference op, reference name, target ratio)
ROWS = [
    ("FK (all frames)", "fk", "fk", "Pinocchio forwardKinematics", 0.6),
    ("FK + Jacobian", "fk+jacobian", "fk+jacobian", "Pinocchio computeFrameJacobian", 0.45),
    ("RNEA", "rnea", "rnea", "Pinocchio rnea", 0.45),
    ("gravity", "gravity", "gravity", "Pinocchio computeGeneralizedGravity", 0.45),
    ("mass matrix", "mass matrix", "mass matrix", "Pinocchio crba", 0.7),
    ("Coriolis matrix", "coriolis matrix", "coriolis matrix", "Pinocchio computeCoriolisMatrix", 0.4),
    ("forward dynamics", "forward dynamics", "forward dynamics", "Pinocchio aba", 0.4),
    ("RNEA derivatives", "rnea derivatives", "rnea derivatives", "Pinocchio computeRNEADerivatives", 0.5),
    ("forward dynamics derivatives", "forward dynamics derivatives", "aba derivatives",
     "Pinocchio computeABADerivatives", 0.5),
    ("IK, all solutions", "ik", "ik (classic)", "classic ur_kinematics (C++)", 0.5),
    ("IK vs CLIK", "ik", "ik (pinocchio clik)", "Pinocchio CLIK, Newton from 0.05 rad", None),
    ("RK4 substep", "rk4 substep", "rk4 substep (mujoco)", "MuJoCo mj_step, RK4", 0.4),
]


def read(path):
    out = {}
    with open(path) as f:
        for line in f:
            op, ns = line.rstrip("\n").split("\t")
            out[op] = float(ns)
    return out


def best(folder, side, passes):
    runs = [read(f"{folder}/{side}.{p}.tsv") for p in range(1, passes + 1)]
    return {op: min(r[op] for r in runs) for op in runs[0]}, runs


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def version(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        return "?"


def main():
    folder, passes, chart, states, cpu = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
    ours, ours_runs = best(folder, "ours", passes)
    ref, ref_runs = best(folder, "reference", passes)
    lines = [
        f"Machine: {cpu_name()}, {platform.system()} {platform.release()}; pinned to core {cpu}; "
        f"{states} random states, {passes} interleaved passes (fastest shown); "
        f"{version(['rustc', '-V'])} (portable build, no target-cpu), "
        f"{version(['g++', '--version'])} -O3 -march=native.",
        "",
        "| operation | ours (ns) | reference | reference (ns) | ratio | target |",
        "| --- | ---: | --- | ---: | ---: | ---: |",
    ]
    table = []
    for label, o, r, name, target in ROWS:
        ratio = ours[o] / ref[r]
        met = "" if target is None else (f"<= {target} met" if ratio <= target else f"<= {target} missed")
        lines.append(f"| {label} | {ours[o]:.0f} | {name} | {ref[r]:.0f} | {ratio:.2f} | {met} |")
        table.append((label, ours[o], ref[r], ratio, target))
    spread = max(max(r[op] for r in runs) / min(r[op] for r in runs) - 1
                 for runs in (ours_runs, ref_runs) for op in runs[0])
    lines += ["", f"Largest spread between passes of one figure: {100 * spread:.0f} %."]
    text = "\n".join(lines)
    print(text)
    with open(f"{folder}/compare.md", "w") as f:
        f.write(text + "\n")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.6))
    y = list(range(len(table)))[::-1]
    colors = ["#2ca02c" if t[4] is None or t[3] <= t[4] else "#d62728" for t in table]
    ax.barh(y, [t[3] for t in table], height=0.6, color=colors)
    for v, t in zip(y, table):
        if t[4] is not None:
            ax.plot([t[4], t[4]], [v - 0.4, v + 0.4], color="black", lw=2)
        # (The label right of both the bar and the target tick, so that neither hides it.)
        ax.text(max(t[3], t[4] or 0.0) + 0.02, v, f"{t[3]:.2f}  ({t[1]:.0f} / {t[2]:.0f} ns)",
                va="center", fontsize=8)
    ax.axvline(1.0, color="grey", lw=0.8, ls="--")
    ax.set_yticks(y)
    ax.set_yticklabels([f"{t[0]}" for t in table])
    ax.set_xlim(0, max(1.6, max(t[3] for t in table) + 0.5))
    ax.set_xlabel("time ours / reference (black tick: target; green: met, red: missed)")
    ax.set_title(f"UR10e on {states} random states, {cpu_name()}", fontsize=9)
    fig.tight_layout()
    fig.savefig(chart, dpi=110)
    print(f"\nchart: {chart}")


if __name__ == "__main__":
    main()
