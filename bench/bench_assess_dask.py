#!/usr/bin/env python3
"""buoysim.assess on a Dask LocalCluster of two worker processes against one (each worker one
thread), on the worked example scenes/harbour_entrance.assess.yaml (21 runs of 900 s; with
--duration S, a copy of it whose `set` runs S seconds instead, the analysis from S/6), without
the video. Each timing is the assess call alone, on a cluster started beforehand, into a fresh
output folder (no run from a cache); the two clusters alternate REPEATS times (default 1) so that
both see the same machine load. Prints every time, the best of each, the speed-up, whether the
reports are the same bytes, and `uptime`'s load before and after. A benchmark: it prints
numbers and never fails on them.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_assess_dask.py [--duration S] [--repeats N]
"""

import argparse
import os
import pathlib
import subprocess
import tempfile
import time

import distributed
import yaml

import buoysim

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "scenes" / "harbour_entrance.assess.yaml"


def shortened(folder, duration_s):
    """The example with its runs shortened to duration_s, its scene named by absolute path."""
    definition = yaml.safe_load(EXAMPLE.read_text())
    definition["scene"] = str(EXAMPLE.parent / definition["scene"])
    definition["set"] = {**definition.get("set", {}), "simulation.duration_s": duration_s,
                         "simulation.analysis_start_s": duration_s / 6}
    path = pathlib.Path(folder) / "shortened.assess.yaml"
    path.write_text(yaml.safe_dump(definition, sort_keys=False))
    return path


def load():
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def timed_assess(assessment, client, output_dir):
    start = time.perf_counter()
    result = buoysim.assess(assessment, output_dir=output_dir, client=client, no_video=True)
    elapsed = time.perf_counter() - start
    assert result["ran"] == result["runs"], result
    return elapsed, result["runs"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, help="seconds a run simulates (default: the example's 900)")
    parser.add_argument("--repeats", type=int, default=1)
    arguments = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-assess-dask-") as folder:
        assessment = EXAMPLE if arguments.duration is None else shortened(folder, arguments.duration)
        print("assessment: {}{}".format(EXAMPLE.name, "" if arguments.duration is None else
                                        ", its runs shortened to {:g} s".format(arguments.duration)))
        print("load before: " + load())
        clusters = {}
        clients = {}
        try:
            for workers in (1, 2):
                clusters[workers] = distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                                             dashboard_address=":0")
                clients[workers] = distributed.Client(clusters[workers])
                clients[workers].wait_for_workers(workers)
            times = {1: [], 2: []}
            reports = {}
            for repeat in range(arguments.repeats):
                for workers in (1, 2):
                    output = pathlib.Path(folder) / "w{}_r{}".format(workers, repeat)
                    elapsed, runs = timed_assess(assessment, clients[workers], output)
                    times[workers].append(elapsed)
                    reports[workers] = (output / "report.html").read_bytes()
                    print("  {} worker{}: {} runs in {:.2f} s".format(workers, "s" if workers > 1 else "", runs, elapsed))
        finally:
            for workers in clients:
                clients[workers].close()
                clusters[workers].close()
        best = {workers: min(values) for workers, values in times.items()}
        print("best: 1 worker {:.2f} s, 2 workers {:.2f} s: speed-up {:.2f}".format(best[1], best[2], best[1] / best[2]))
        print("reports byte-identical: {}".format(reports[1] == reports[2]))
        print("cores: {}".format(os.cpu_count()))
        print("load after: " + load())


if __name__ == "__main__":
    main()
