"""Start-up benchmark: one impact case against ``python -c "import matplotlib.pyplot"``.

Run by hand: ``python tests/benchmarks/bench_start.py [--runs N] [--against TREE]``.

Runs, interleaved (one of each in turn, ``--runs`` rounds), the baseline ``python -c "import
matplotlib.pyplot"`` and one impact case (``examples/impact/nonlinear-target.yaml``) with
``--format md,html`` (its figures drawn, as in a first run: ``ACTIONS_CLI_FIGURE_CACHE=off``; and
read from the figure cache, as in a run of a case met before), ``--format none`` and ``--json
--format none``, and prints for each the
median wall time and CPU time (user + system of the child) as ratios to the baseline's, and
the ratio of the least CPU times (the run least slowed by other load). With
``--against TREE`` (another checkout of the project, such as the main branch's) the same
runs of that tree's code (``PYTHONPATH=TREE``) are interleaved too, so that a change is
measured against what it changes in one run.

The runs use compiled bytecode as an installed package does: where the environment says
``PYTHONDONTWRITEBYTECODE`` (these machines do), it is dropped for the runs and the bytecode
goes to a temporary ``PYTHONPYCACHEPREFIX`` (written in the warm-up round, so neither tree's
folders are written to); otherwise every run would compile the package's modules from source
again (about 0.1 s) and measure that.

The runs use a user cache of their own (``XDG_CACHE_HOME``), filled in the warm-up round.
Targets: md,html at most 1.6x the baseline; none and --json at most 0.6x. These machines are
shared and noisy: the numbers are printed, never asserted on.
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

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "impact" / "nonlinear-target.yaml"


NEUTRAL = tempfile.mkdtemp(prefix="bench-cwd-")
"""The runs' working folder: ``python -m`` puts the working folder first on the path, so a run
from a checkout would import that checkout's package whatever ``PYTHONPATH`` says."""


def timed(cmd: list[str], env: dict[str, str]) -> tuple[float, float]:
    """Wall and CPU time (user + system of the child) of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env=env, cwd=NEUTRAL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("--against", type=Path, help="another checkout whose code is measured in the same run")
    args = parser.parse_args()
    py = sys.executable
    out = tempfile.mkdtemp()
    case = [py, "-m", "actions_cli", "impact", str(EXAMPLE), "--jobs", "1"]
    drawn = {"ACTIONS_CLI_FIGURE_CACHE": "off"}
    variants = {  # name: (command, environment added)
        "md,html figures drawn": ([*case, "-o", out, "--quiet"], drawn),
        "md,html figures kept": ([*case, "-o", out, "--quiet"], {}),
        "none": ([*case, "-o", out, "--quiet", "--format", "none"], {}),
        "--json --format none": ([*case, "--json", "--format", "none"], {}),
    }
    env = dict(os.environ)
    env["XDG_CACHE_HOME"] = tempfile.mkdtemp(prefix="bench-cache-")  # the user's cache neither read nor written
    if env.pop("PYTHONDONTWRITEBYTECODE", None):
        env["PYTHONPYCACHEPREFIX"] = tempfile.mkdtemp(prefix="bench-pycache-")
    trees = {"this tree": env}
    if args.against:
        trees[f"{args.against}"] = {**env, "PYTHONPATH": str(args.against.resolve())}
    runs: dict[tuple[str, str], list[tuple[float, float]]] = {("baseline", ""): []}
    for tree in trees:
        for name in variants:
            runs[(tree, name)] = []
    timed([py, "-c", "import matplotlib.pyplot"], env)  # warm the file cache (and the bytecode)
    for tree_env in trees.values():
        for cmd, extra in variants.values():
            timed(cmd, {**tree_env, **extra})
    for _ in range(args.runs):
        runs[("baseline", "")].append(timed([py, "-c", "import matplotlib.pyplot"], env))
        for tree, tree_env in trees.items():
            for name, (cmd, extra) in variants.items():
                runs[(tree, name)].append(timed(cmd, {**tree_env, **extra}))
    base_wall = statistics.median(w for w, _ in runs[("baseline", "")])
    base_cpu = statistics.median(c for _, c in runs[("baseline", "")])
    base_min = min(c for _, c in runs[("baseline", "")])
    print(
        f"baseline: import matplotlib.pyplot  wall {base_wall * 1e3:6.0f} ms  cpu {base_cpu * 1e3:6.0f} ms"
        f"  (least cpu {base_min * 1e3:.0f} ms)"
    )
    for (tree, name), times in runs.items():
        if tree == "baseline":
            continue
        wall = statistics.median(w for w, _ in times)
        cpu = statistics.median(c for _, c in times)
        least = min(c for _, c in times)
        target = "1.6" if name.startswith("md,html") else "0.6"
        print(
            f"{tree:>12s}  {name:22s} wall {wall / base_wall:5.2f}x  cpu {cpu / base_cpu:5.2f}x  "
            f"least cpu {least / base_min:5.2f}x  (target {target}x)"
        )


if __name__ == "__main__":
    main()
