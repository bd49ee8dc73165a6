#!/usr/bin/env python3
"""The Python module's numbers: two runs on two Python threads against the same two one after
the other (the GIL is released while C++ simulates), and buoysim.simulate against the CLI's
`simulate` on the paper scene (600 s, its three files). Alternated REPEATS times (default 3)
so that both see the same machine load; prints every time, the best of each and the
speed-up. A benchmark: it prints numbers and never fails on them.

    PYTHONPATH=build/python python3 bench/bench_python.py [REPEATS]   (from the project root)
"""

import subprocess
import sys
import tempfile
import threading
import time

import buoysim


def wall(work):
    start = time.perf_counter()
    work()
    return time.perf_counter() - start


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    long = buoysim.load("scenes/paper.yaml", set={"simulation.output_dt_s": 1.0})

    def one():
        buoysim.simulate(long, duration=6000)

    def two_threads():
        threads = [threading.Thread(target=one) for _ in range(2)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()

    one()  # warm the caches
    serial, parallel = [], []
    for _ in range(repeats):
        serial.append(wall(lambda: (one(), one())))
        parallel.append(wall(two_threads))
    print("two 6000 s runs, one after the other (s):", " ".join(f"{t:.2f}" for t in serial))
    print("the same on two threads (s):             ", " ".join(f"{t:.2f}" for t in parallel))
    print(f"speed-up of the best: {min(serial) / min(parallel):.2f}x")

    paper = buoysim.load("scenes/paper.yaml")
    cli, module = [], []
    with tempfile.TemporaryDirectory() as work:
        for k in range(repeats):
            cli.append(wall(lambda: subprocess.run(["build/buoysim", "simulate", "scenes/paper.yaml", "-o",
                                                    f"{work}/cli{k}"], check=True, capture_output=True)))
            module.append(wall(lambda: buoysim.simulate(paper, output_dir=f"{work}/module{k}")))
    print("paper scene, 600 s with its files: CLI (s):", " ".join(f"{t:.3f}" for t in cli))
    print("                               module (s):", " ".join(f"{t:.3f}" for t in module))
    print(f"module / CLI of the best: {min(module) / min(cli):.2f}")


if __name__ == "__main__":
    main()
