"""The GIL is released while C++ simulates: Python threads run meanwhile, two simulations
run at once; Ctrl-C (SIGINT) stops a run with KeyboardInterrupt and leaves only complete files."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import buoysim
from conftest import read_csv, read_json

# A run of tens of seconds of CPU at 1000x real time, few samples (1 s apart).
LONG = {"simulation.output_dt_s": 1.0, "simulation.analysis_start_s": 0}
LONG_DURATION_S = 40000


def long_scene():
    return buoysim.load("scenes/paper.yaml", set=LONG)


def test_ctrl_c_raises_keyboard_interrupt_and_leaves_whole_files(tmp_path):
    output = tmp_path / "run"
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            buoysim.simulate(long_scene(), duration=LONG_DURATION_S, output_dir=str(output))
    finally:
        timer.cancel()
    assert time.monotonic() - started < 10, "the run went on long after Ctrl-C"
    assert sorted(p.name for p in output.iterdir()) == ["nodes.csv", "summary.json", "timeseries.csv"]
    summary = read_json(output / "summary.json")
    assert summary["run"]["status"] == "interrupted"
    end_s = summary["run"]["end_time_s"]
    assert 0 < end_s < LONG_DURATION_S
    _, _, rows = read_csv(output / "timeseries.csv")
    assert float(rows[-1][0]) == end_s and len(rows) == int(end_s) + 1
    assert all(len(row) == len(rows[0]) for row in rows)
    # The interpreter goes on normally afterwards.
    assert buoysim.simulate(buoysim.load("scenes/paper.yaml"), duration=1).status == "completed"


def test_ctrl_c_stops_a_sweep_on_all_its_threads(tmp_path):
    scene = buoysim.load("scenes/paper.yaml", set={**LONG, "simulation.duration_s": LONG_DURATION_S})
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            buoysim.sweep(scene, vary={"waves.height_m": [1.0, 1.5, 2.0]}, threads=2, output_dir=str(tmp_path))
    finally:
        timer.cancel()
    assert time.monotonic() - started < 10
    header, _, rows = read_csv(tmp_path / "sweep.csv")
    assert [row[header.index("status")] for row in rows] == ["interrupted"] * 3
    assert not [p for p in tmp_path.rglob("*") if ".tmp-" in p.name]
    started_runs = sorted((tmp_path / "runs").iterdir())
    assert len(started_runs) == 2  # one a thread; the third never started
    for run in started_runs:  # stopped with whole files
        assert read_json(run / "summary.json")["run"]["status"] == "interrupted"


def test_python_threads_run_while_a_simulation_runs():
    done = threading.Event()
    worker = threading.Thread(target=lambda: (buoysim.simulate(long_scene(), duration=8000), done.set()))
    worker.start()
    time.sleep(0.2)  # let it enter C++
    counted = 0
    deadline = time.monotonic() + 0.5
    while time.monotonic() < deadline:
        counted += 1
    still_running = not done.is_set()
    worker.join()
    assert still_running, "the run ended before the main thread counted: make it longer"
    assert counted > 10000  # the main thread ran Python all along: the GIL was free


def test_two_threads_simulate_at_once():
    scenes = [buoysim.load("scenes/paper.yaml", set={**LONG, "waves.height_m": h}) for h in (1.5, 2.0)]
    alone = [buoysim.simulate(scene, duration=3000) for scene in scenes]
    results = [None, None]
    threads = [threading.Thread(target=lambda i=i: results.__setitem__(i, buoysim.simulate(scenes[i], duration=3000)))
               for i in (0, 1)]
    for thread in threads:
        thread.start()
    # Sample both threads' CPU clocks from this one while they run. With the GIL held during a
    # run, only one thread could make progress (the other waits for the GIL, using no CPU),
    # and this thread could not even sample; released, both clocks advance in the same
    # intervals, however loaded the machine is.
    clocks = [time.pthread_getcpuclockid(thread.ident) for thread in threads]
    previous = [time.clock_gettime(clock) for clock in clocks]
    both_advanced = 0
    while all(thread.is_alive() for thread in threads):
        time.sleep(0.05)
        try:
            now = [time.clock_gettime(clock) for clock in clocks]
        except OSError:  # a thread ended between the check and the sample
            break
        both_advanced += all(b - a > 0.002 for a, b in zip(previous, now))
        previous = now
    for thread in threads:
        thread.join()
    for result, reference in zip(results, alone):  # concurrent runs are the runs alone, to the bit
        np.testing.assert_array_equal(result.nodes, reference.nodes)
        np.testing.assert_array_equal(result.top_tension, reference.top_tension)
    assert both_advanced >= 3
