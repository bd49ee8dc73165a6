#!/usr/bin/env python3
"""The spar scenes' targets (issue 21): each scene's real-time factor at its own tolerances, and
every statistic of its summary.json against the same run at tolerances FACTOR (default 100) times
tighter. Runs the real binary (`buoysim simulate`), as a user does: the real-time factor is the
summary's (simulated seconds over the run's wall seconds: the dynamics and the writing of every
sample of timeseries.csv and nodes.csv, the statics excluded; `bench_simulation` times the
dynamics alone, per wall and per CPU second), the median of REPEATS runs (default 3) with their
range, beside the machine's load. A benchmark: it prints numbers and never fails on them.

What is compared: every number in summary.json outside `parameters`, `run` (wall time, step
counts) and `statics` (the equilibrium, which the dynamics' tolerance does not touch):
  - values (means, extremes, standard deviations, MPMs, fractions, distances): the relative
    difference |run - tight| / |tight|, or, where |tight| is below 1e-3 of the largest value of
    its block (`top_tension`, `spar`, `sinker`, ... with its unit: lengths beside lengths), as a
    share of that largest (a sinker's micrometre displacement is not judged against itself);
    judged against the limit (default 0.1 %);
  - the times at which extremes happen (`max_time_s`, `min_freeboard_time_s`, ...) and counts
    (`samples`, `upcrossings`), printed, not judged: in a periodic steady state the largest of
    nearly equal peaks, one wave period apart, may fall in another cycle in a run as accurate as
    the other, and a count moves by whole crossings.

    python3 bench/bench_spar.py [--repeat N] [--factor F] [--limit L] [--set KEY=VALUE ...] [SCENE ...]
    (from the project root, after scripts/build.sh buoysim; default scenes: scenes/spar.yaml,
    scenes/spar_storm.yaml)
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

SKIPPED_BLOCKS = {"parameters", "run", "statics"}


def load_text():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3]) + f" (1, 5, 15 min) on {os.cpu_count()} cores"


def scene_tolerances(binary, scene, overrides):
    """The scene's rtol and atol as `buoysim check` resolves them."""
    out = subprocess.run([binary, "check", scene, *overrides], capture_output=True, text=True, check=True).stdout
    found = {}
    for line in out.splitlines():
        words = line.split()
        if len(words) >= 2 and words[0] in ("simulation.integrator.rtol", "simulation.integrator.atol"):
            found[words[0].rsplit(".", 1)[1]] = float(words[1])
    return found["rtol"], found["atol"]


def simulate(binary, scene, overrides, folder):
    result = subprocess.run([binary, "simulate", scene, "-o", folder, "--force", *overrides], capture_output=True,
                            text=True)
    if result.returncode != 0:
        sys.exit(f"bench_spar: {scene} failed (exit {result.returncode}):\n{result.stderr}")
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def numbers(node, path=""):
    """The summary's numbers by their key path (lists by index)."""
    if isinstance(node, dict):
        for key, value in node.items():
            if path == "" and key in SKIPPED_BLOCKS:
                continue
            yield from numbers(value, f"{path}.{key}" if path else key)
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from numbers(value, f"{path}[{i}]")
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield path, float(node)


def unit_of(path):
    leaf = path.split(".")[-1].split("[")[0]
    for suffix in ("_lbf", "_N", "_m", "_deg", "_s"):
        if leaf.endswith(suffix):
            return suffix
    return "-"


def is_label(path, siblings):
    """A count, or the time at which one of the block's statistics happened (`max_time_s` beside
    `max`, `min_freeboard_time_s` beside `min_freeboard_m`; not `awash_time_s`, a duration)."""
    leaf = path.split(".")[-1]
    if leaf in ("samples", "upcrossings"):
        return True
    if not leaf.endswith("_time_s"):
        return False
    stem = leaf[: -len("_time_s")]
    return any(other != leaf and (other == stem or other.startswith(stem + "_")) for other in siblings)


def compare(run, tight, limit):
    """Rows (path, run, tight, difference or None, within) and the worst judged difference."""
    run_values, tight_values = dict(numbers(run)), dict(numbers(tight))
    leaves = {}  # block path -> its leaves' names
    for path in tight_values:
        parent, _, leaf = path.rpartition(".")
        leaves.setdefault(parent, set()).add(leaf)
    labels = {path for path in tight_values if is_label(path, leaves[path.rpartition(".")[0]])}
    scale = {}  # (block, unit) -> the largest |value| of the tight run's statistics there
    for path, value in tight_values.items():
        if path not in labels:
            key = (path.split(".")[0], unit_of(path))
            scale[key] = max(scale.get(key, 0.0), abs(value))
    rows, worst = [], (0.0, "")
    for path, reference in tight_values.items():
        value = run_values.get(path)
        if value is None:
            rows.append((path, float("nan"), reference, None, False))
            continue
        if path in labels:
            rows.append((path, value, reference, None, None))
            continue
        floor = 1e-3 * scale[(path.split(".")[0], unit_of(path))]
        difference = abs(value - reference) / max(abs(reference), floor) if max(abs(reference), floor) > 0 else 0.0
        rows.append((path, value, reference, difference, difference <= limit))
        if difference >= worst[0]:
            worst = (difference, path)
    return rows, worst


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenes", nargs="*", default=["scenes/spar.yaml", "scenes/spar_storm.yaml"])
    parser.add_argument("--repeat", type=int, default=3, help="timed runs at the scene's tolerances (median)")
    parser.add_argument("--factor", type=float, default=100.0, help="how much tighter the reference run is")
    parser.add_argument("--limit", type=float, default=1e-3, help="the largest relative difference judged within")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a scene override (repeatable)")
    parser.add_argument("--binary", default="build/buoysim")
    args = parser.parse_args()
    overrides = [word for item in args.set for word in ("--set", item)]
    print(f"bench_spar: load {load_text()} at the start")
    with tempfile.TemporaryDirectory() as work:
        for scene in args.scenes:
            rtol, atol = scene_tolerances(args.binary, scene, overrides)
            runs = [simulate(args.binary, scene, overrides, os.path.join(work, f"run{r}")) for r in range(args.repeat)]
            factors = sorted(r["run"]["real_time_factor"] for r in runs)
            tight_overrides = overrides + ["--set", f"simulation.integrator.rtol={rtol / args.factor:g}",
                                           "--set", f"simulation.integrator.atol={atol / args.factor:g}"]
            tight = simulate(args.binary, scene, tight_overrides, os.path.join(work, "tight"))
            rows, (worst, worst_path) = compare(runs[0], tight, args.limit)
            first = runs[0]["run"]
            print(f"\n{scene}: bdf2 rtol {rtol:g} atol {atol:g} against {rtol / args.factor:g} {atol / args.factor:g}")
            print(f"  real-time factor {statistics.median(factors):.0f} (median of {len(factors)}: "
                  f"{factors[0]:.0f} to {factors[-1]:.0f}); {first['accepted_steps']} steps, "
                  f"{first['rejected_steps']} rejected, {first['rhs_evaluations']} right-hand sides; "
                  f"the tight run {tight['run']['accepted_steps']} steps, RTF {tight['run']['real_time_factor']:.0f}")
            print(f"  load {load_text()}")
            print(f"  {'statistic':52s} {'run':>16s} {'tight':>16s} {'difference':>11s}")
            for path, value, reference, difference, within in rows:
                verdict = "" if within is None else ("" if within else "  OVER")
                shown = "when/count" if difference is None and within is None else (
                    "missing" if difference is None else f"{difference:.2e}")
                print(f"  {path:52s} {value:16.9g} {reference:16.9g} {shown:>11s}{verdict}")
            judged = [row for row in rows if row[4] is not None]
            over = [row[0] for row in judged if not row[4]]
            print(f"  {len(judged)} statistics judged, {len(over)} beyond {args.limit:.1%}; the largest difference "
                  f"{worst:.2e} ({worst_path})")
    print(f"\nbench_spar: load {load_text()} at the end")


if __name__ == "__main__":
    main()
