"""buoysim.fit: the CLI's fit from Python, on a one-parameter fit of short coarse runs (about
a second): the same report and fitted scene as `buoysim fit`, a dict for a fit file, the
CLI's messages for a bad one, and Ctrl-C (KeyboardInterrupt) that leaves the cache resumable."""

import json
import os
import pathlib
import signal
import threading
import time

import pytest

import buoysim
from conftest import REPO, read_json, run_cli

SMALL_FIT = {
    "name": "py_fit",
    "scene": str(REPO / "scenes" / "paper.yaml"),
    "set": {"line.elements": 10, "simulation.duration_s": 60, "simulation.analysis_start_s": 30},
    "parameters": [{"key": "buoy.mass_kg", "bounds": [150, 600], "log": True, "start": 200}],
    "cases": [{"name": "u050", "set": {"current.speed_m_s": 0.5},
               "targets": [{"output": "top_tension", "statistic": "mean", "value": 160, "unit": "lbf"},
                           {"output": "top_tension", "statistic": "std", "value": 20, "unit": "lbf", "weight": 0.5}]}],
    "search": {"global": {"algorithm": "crs2", "evaluations": 6, "population": 4},
               "local": {"algorithm": "bobyqa", "evaluations": 8}},
}


def write_fit(path, fit):
    path.write_text(json.dumps(fit, indent=2) + "\n")  # JSON is YAML
    return path


def without_wall_time(report):
    return {key: value for key, value in report.items() if key != "wall_time_s"}


@pytest.fixture(scope="module")
def cli_fit(binary, tmp_path_factory):
    """The CLI's fit of SMALL_FIT: (fit file, output folder)."""
    folder = tmp_path_factory.mktemp("cli_fit")
    path = write_fit(folder / "small.fit.yaml", SMALL_FIT)
    run_cli(binary, "fit", path, "-o", folder / "out")
    return path, folder / "out"


def test_a_fit_file_gives_the_cli_report_and_fitted_scene(cli_fit, tmp_path):
    path, cli_out = cli_fit
    result = buoysim.fit(str(path), output_dir=str(tmp_path / "out"), threads=1)
    assert result["stopped"] is None
    assert without_wall_time(result["report"]) == without_wall_time(read_json(cli_out / "fit_report.json"))
    assert result["report"] == read_json(tmp_path / "out" / "fit_report.json")
    assert result["fitted_scene"] == str(tmp_path / "out" / "fitted.yaml")
    assert (tmp_path / "out" / "fitted.yaml").read_bytes() == (cli_out / "fitted.yaml").read_bytes()
    assert (tmp_path / "out" / "fit_convergence.csv").read_bytes() == (cli_out / "fit_convergence.csv").read_bytes()
    parameter = result["report"]["parameters"][0]
    assert parameter["key"] == "buoy.mass_kg" and 150 <= parameter["fitted"] <= 600
    assert "standard_error" in parameter and "correlation" in parameter
    objective = result["report"]["objective"]
    assert objective["after"] <= objective["before"]


def test_a_dict_is_a_fit_file_kept_beside_its_outputs(binary, cli_fit, tmp_path):
    _, cli_out = cli_fit
    output = tmp_path / "out"
    events = []
    # A scene path relative to the working directory (the repository), as a Path.
    result = buoysim.fit({**SMALL_FIT, "scene": pathlib.Path("scenes/paper.yaml")}, output_dir=output,
                         progress=events.append)
    cli_report = read_json(cli_out / "fit_report.json")
    kept = output / "py_fit.fit.yaml"
    assert result["report"]["fit_file"] == str(kept)
    ignored = {"wall_time_s", "fit_file"}
    assert {k: v for k, v in result["report"].items() if k not in ignored} == \
        {k: v for k, v in cli_report.items() if k not in ignored}
    assert [event["number"] for event in events] == list(range(1, cli_report["evaluations"]["total"] + 1))
    assert events[0]["stage"] == "start" and events[0]["values"] == {"buoy.mass_kg": pytest.approx(200)}
    assert events[-1]["line"].startswith("fit py_fit: evaluation ")
    # The kept file is the fit: the CLI run on it finds every evaluation in the cache.
    again = run_cli(binary, "fit", kept, "-o", output)
    assert f"resuming: {len(events)} evaluations" in again.stderr
    assert read_json(output / "fit_report.json")["evaluations"]["new"] == 0


def test_a_bad_dict_gives_the_cli_message(binary, tmp_path):
    bad = json.loads(json.dumps(SMALL_FIT))
    bad["parameters"][0]["bonds"] = bad["parameters"][0].pop("bounds")
    path = write_fit(tmp_path / "bad.fit.yaml", bad)
    cli = run_cli(binary, "fit", path, "-o", tmp_path / "cli", check=False)
    assert cli.returncode == 2
    messages = [line.split(": error: ", 1)[1] for line in cli.stderr.splitlines() if ": error: " in line]
    assert "unknown key 'bonds' in parameters[0] (did you mean 'bounds'?)" in messages
    with pytest.raises(buoysim.SceneError) as from_file:
        buoysim.fit(path, output_dir=tmp_path / "file")
    assert str(from_file.value).strip() == cli.stderr.strip()
    with pytest.raises(buoysim.SceneError) as from_dict:
        buoysim.fit(bad, output_dir=tmp_path / "dict")
    assert from_dict.value.diagnostics == [("fit dict", 0, 0, message) for message in messages]
    assert str(from_dict.value) == "\n".join(f"fit dict: error: {message}" for message in messages)
    assert not (tmp_path / "file").exists() and not (tmp_path / "dict").exists()
    with pytest.raises(TypeError):
        buoysim.fit(42)


def test_stop_after_then_resume(cli_fit, tmp_path):
    path, cli_out = cli_fit
    stopped = buoysim.fit(path, output_dir=tmp_path, stop_after=4)
    assert stopped["stopped"] == "stopped after 4 new evaluations (stop_after)"
    assert stopped["report"] is None and not (tmp_path / "fit_report.json").exists()
    resumed = buoysim.fit(path, output_dir=tmp_path)
    assert resumed["report"]["evaluations"]["from_cache"] == 4
    assert resumed["report"]["parameters"] == read_json(cli_out / "fit_report.json")["parameters"]


def test_keyboard_interrupt_from_the_progress_callback_leaves_the_cache_resumable(cli_fit, tmp_path):
    path, cli_out = cli_fit

    def interrupt_at_third(event):
        if event["number"] == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        buoysim.fit(path, output_dir=tmp_path, progress=interrupt_at_third)
    assert len(read_json(tmp_path / "fit_cache.json")["evaluations"]) == 3
    assert not (tmp_path / "fit_report.json").exists()
    resumed = buoysim.fit(path, output_dir=tmp_path)
    assert resumed["report"]["evaluations"]["from_cache"] == 3
    assert resumed["report"]["parameters"] == read_json(cli_out / "fit_report.json")["parameters"]
    assert (tmp_path / "fitted.yaml").read_bytes() == (cli_out / "fitted.yaml").read_bytes()


def test_ctrl_c_during_the_runs_raises_keyboard_interrupt_and_keeps_what_was_done(tmp_path):
    # Evaluations of about 2 s each, so that SIGINT lands inside the runs of the second, not
    # in the microseconds the progress callback holds the GIL.
    slow = json.loads(json.dumps(SMALL_FIT))
    slow["set"] = {"line.elements": 10, "simulation.duration_s": 15000, "simulation.analysis_start_s": 30}
    seen = []

    def send_sigint_soon(event):
        seen.append(event["number"])
        if len(seen) == 1:
            threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT)).start()

    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        buoysim.fit(slow, output_dir=tmp_path, threads=1, progress=send_sigint_soon)
    assert time.monotonic() - started < 60, "the fit went on long after Ctrl-C"
    assert len(read_json(tmp_path / "fit_cache.json")["evaluations"]) == len(seen)
    assert not [p for p in tmp_path.iterdir() if ".tmp-" in p.name]
    resumed = []
    buoysim.fit(slow, output_dir=tmp_path, stop_after=1, progress=resumed.append)
    assert [event["from_cache"] for event in resumed[:len(seen)]] == [True] * len(seen)


def test_a_cache_made_for_another_fit_is_a_warning_and_replaced(cli_fit, tmp_path):
    path, _ = cli_fit
    buoysim.fit(path, output_dir=tmp_path, stop_after=2)
    other = json.loads(json.dumps(SMALL_FIT))
    other["cases"][0]["set"] = {"current.speed_m_s": 0.6}
    with pytest.warns(UserWarning, match="made for other cases or parameters: not used"):
        result = buoysim.fit(other, output_dir=tmp_path, stop_after=1)
    assert result["stopped"] == "stopped after 1 new evaluations (stop_after)"
    assert len(read_json(tmp_path / "fit_cache.json")["evaluations"]) == 1
