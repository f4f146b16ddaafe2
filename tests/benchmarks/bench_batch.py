"""Batch benchmark (run by hand: `python tests/benchmarks/bench_batch.py [--against TREE] [--only COMMAND]
[--repeat N]`, or `--files-only DIR` to write the batch files and stop).

Writes 50 one-case impact files and 20 one-case pier-collision files (varied inputs, hard and
soft projectiles, lumped and column piers) into a temporary folder, then runs each batch
with reports (md,html) serially (`--jobs 1`) and with `--jobs 2`, and prints the wall times
and the marginal cost per file: (time of the batch − time of a run of one file) / (files − 1),
so the start-up of the interpreter and the imports are not counted per file. Every figure is
drawn (``ACTIONS_CLI_FIGURE_CACHE=off``), as in a first run of new cases; a last measurement
runs the batch again with the figure cache on (a batch re-run after its figures were kept).
The runs use a user cache of their own (``XDG_CACHE_HOME``).

It prints the speed-up of ``--jobs 2`` over the serial run (serial wall time / --jobs 2 wall
time, the medians). With ``--against TREE`` (another checkout, such as the main branch's) the
same runs of that tree's code (``PYTHONPATH=TREE``) are interleaved with this tree's. As in
bench_start.py, the runs use compiled bytecode (a temporary ``PYTHONPYCACHEPREFIX`` where the
environment says ``PYTHONDONTWRITEBYTECODE``).

These machines are shared and noisy: the numbers are printed, never asserted on; the CPU
time (the process and its workers) is printed too, as it depends less on other load.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

IMPACT = """\
command: impact
project: {{title: Batch impact {i}}}
cases:
  - name: Impact {i}
    projectile: {{mass: {m} kg, velocity: {v} m/s, restitution: {nu}{soft}}}
    target: {{mass: {M} kg, period: {T} s, damping: 2 %}}
"""

PIER = """\
command: pier-collision
project: {{title: Batch pier {i}}}
cases:
  - name: Pier {i}
    vehicle: {{mass: {m} t, speed: {v} km/h, stiffness: 300 kN/m}}
{pier}
"""

LUMPED = "    pier: {{mass: {M} t, stiffness: {K} MN/m}}"
COLUMN = """\
    pier:
      column:
        section: {{shape: circular, diameter: {d} mm}}
        height: 6 m
        impact_height: 1.2 m
        elastic_modulus: 32 GPa
        density: 2500 kg/m^3
        support: cantilever"""


def write_impact_files(folder: Path, count: int = 50) -> list[Path]:
    """``count`` one-case impact files; every third one a soft projectile."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for i in range(count):
        soft = f", stiffness: {20 + 5 * (i % 7)} kN/m" if i % 3 == 0 else ""
        text = IMPACT.format(
            i=i,
            m=5 + i % 11,
            v=4 + (i % 9),
            nu=(0.0, 0.5, 1.0)[i % 3],
            soft=soft,
            M=80 + 10 * (i % 13),
            T=round(0.1 + 0.02 * (i % 15), 3),
        )
        path = folder / f"impact-{i:02d}.yaml"
        path.write_text(text, encoding="utf-8")
        paths.append(path)
    return paths


def write_pier_files(folder: Path, count: int = 20) -> list[Path]:
    """``count`` one-case pier-collision files; every other one a column pier."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for i in range(count):
        if i % 2:
            pier = COLUMN.format(d=900 + 50 * (i % 6))
        else:
            pier = LUMPED.format(M=10 + 2 * (i % 5), K=50 + 10 * (i % 7))
        text = PIER.format(i=i, m=10 + i % 20, v=40 + 5 * (i % 9), pier=pier)
        path = folder / f"pier-{i:02d}.yaml"
        path.write_text(text, encoding="utf-8")
        paths.append(path)
    return paths


NEUTRAL = tempfile.mkdtemp(prefix="bench-cwd-")
"""The runs' working folder: ``python -m`` puts the working folder first on the path, so a run
from a checkout would import that checkout's package whatever ``PYTHONPATH`` says."""


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(
    command: str, files: list[Path], out: Path, *options: str, env: dict[str, str] | None = None
) -> tuple[float, float]:
    """(wall time, CPU time of the process and its workers) of one run, s."""
    start, cpu = time.perf_counter(), _children_cpu()
    subprocess.run(
        [sys.executable, "-m", "actions_cli", command, *map(str, files), "-o", str(out), "--quiet", *options],
        check=True,
        capture_output=True,
        env=env,
        cwd=NEUTRAL,
    )
    return time.perf_counter() - start, _children_cpu() - cpu


def jobs_supported(env: dict[str, str]) -> bool:
    help_text = subprocess.run(
        [sys.executable, "-m", "actions_cli", "impact", "--help"],
        capture_output=True,
        text=True,
        check=True,
        env=env,
        cwd=NEUTRAL,
    ).stdout
    return "--jobs" in help_text


REPEAT = 3
"""Runs of each setting, interleaved (serial, --jobs 2, serial, ...; each tree in turn), so
that a burst of other load falls on all; the medians are printed."""


def bench(command: str, files: list[Path], tmp: Path, trees: dict[str, dict[str, str]], repeat: int) -> None:
    jobs = {tree: jobs_supported(env) for tree, env in trees.items()}
    settings = {
        tree: [("serial", ("--jobs", "1")), ("--jobs 2", ("--jobs", "2"))] if jobs[tree] else [("serial", ())]
        for tree in trees
    }
    single: dict[str, list[tuple[float, float]]] = {tree: [] for tree in trees}
    times: dict[tuple[str, str], list[tuple[float, float]]] = {
        (tree, label): [] for tree in trees for label, _ in settings[tree]
    }
    for env in trees.values():  # warm the file cache, the bytecode and the user cache
        run(command, files[:2], tmp / "warm", env=env)
    for _ in range(repeat):
        for tree, env in trees.items():
            serial = ("--jobs", "1") if jobs[tree] else ()
            single[tree].append(run(command, files[:1], tmp / "single", *serial, env=env))
            for label, options in settings[tree]:
                times[(tree, label)].append(run(command, files, tmp / label.replace(" ", ""), *options, env=env))
    print(f"{command}: {len(files)} files with reports (md,html); medians of {repeat}")
    for tree in trees:
        single_wall = statistics.median(w for w, _ in single[tree])
        single_cpu = statistics.median(c for _, c in single[tree])
        print(f"  {tree}: one file alone {single_wall:.2f} s ({single_cpu:.2f} s CPU)")
        walls = {}
        for label, _ in settings[tree]:
            total = statistics.median(w for w, _ in times[(tree, label)])
            cpu = statistics.median(c for _, c in times[(tree, label)])
            walls[label] = total
            marginal = (total - single_wall) / (len(files) - 1)
            marginal_cpu = (cpu - single_cpu) / (len(files) - 1)
            print(
                f"    {label:9s} {total:6.2f} s wall, {marginal:.3f} s marginal per file "
                f"(CPU: {cpu:6.2f} s, {marginal_cpu:.3f} s per file)"
            )
        if "--jobs 2" in walls:
            print(f"    --jobs 2 speed-up over serial: {walls['serial'] / walls['--jobs 2']:.2f}x (target 1.7x)")
    for tree, env in trees.items():
        none, none_cpu = run(command, files, tmp / "none", "--format", "none", env=env)
        print(f"  {tree}: --format none {none:.2f} s wall ({none_cpu:.2f} s CPU)")
    for tree, env in trees.items():  # a batch run again: every figure read from the figure cache
        kept = {**env, "ACTIONS_CLI_FIGURE_CACHE": "on"}
        serial = ("--jobs", "1") if jobs[tree] else ()
        run(command, files, tmp / "fill", *serial, env=kept)
        alone = statistics.median(run(command, files[:1], tmp / "single", *serial, env=kept)[0] for _ in range(repeat))
        total = statistics.median(run(command, files, tmp / "kept", *serial, env=kept)[0] for _ in range(repeat))
        print(
            f"  {tree}: run again, figures kept: {total:.2f} s wall serial, "
            f"{(total - alone) / (len(files) - 1):.3f} s marginal per file"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--files-only", type=Path, help="write the batch files into this folder and stop")
    parser.add_argument("--against", type=Path, help="another checkout whose code is measured in the same run")
    parser.add_argument("--only", choices=("impact", "pier-collision"), help="one of the two batches")
    parser.add_argument("--repeat", type=int, default=REPEAT)
    args = parser.parse_args()
    if args.files_only:
        write_impact_files(args.files_only / "impact")
        write_pier_files(args.files_only / "pier")
        print(f"wrote the batch files under {args.files_only}")
        return
    env = dict(os.environ)
    env["XDG_CACHE_HOME"] = tempfile.mkdtemp(prefix="bench-cache-")  # the user's cache neither read nor written
    env["ACTIONS_CLI_FIGURE_CACHE"] = "off"  # every figure drawn, as in a first run (except where said)
    if env.pop("PYTHONDONTWRITEBYTECODE", None):
        env["PYTHONPYCACHEPREFIX"] = tempfile.mkdtemp(prefix="bench-pycache-")
    trees = {"this tree": env}
    if args.against:
        trees[str(args.against)] = {**env, "PYTHONPATH": str(args.against.resolve())}
    print(f"{os.cpu_count()} CPUs")
    with tempfile.TemporaryDirectory() as tmp_text:
        tmp = Path(tmp_text)
        if args.only in (None, "impact"):
            bench("impact", write_impact_files(tmp / "in" / "impact"), tmp / "impact", trees, args.repeat)
        if args.only in (None, "pier-collision"):
            bench("pier-collision", write_pier_files(tmp / "in" / "pier"), tmp / "pier", trees, args.repeat)


if __name__ == "__main__":
    main()
