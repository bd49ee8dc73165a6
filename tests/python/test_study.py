"""buoysim.sweep, buoysim.render and buoysim.figures call the CLI's code: the same sweep.csv,
a playable MP4 of the video window, the run's figures."""

import numpy as np
import pytest

import buoysim
from conftest import read_csv, run_cli

SHORT = {"simulation.duration_s": 30, "simulation.analysis_start_s": 20}


def test_sweep_of_a_scene_equals_the_clis_sweep_file(binary, repo, tmp_path):
    sweep_file = tmp_path / "currents.sweep.yaml"
    sweep_file.write_text(
        f"name: currents\nscene: {repo / 'scenes' / 'paper.yaml'}\n"
        "set: {simulation.duration_s: 30, simulation.analysis_start_s: 20}\n"
        "vary:\n  current.speed_m_s: [0.1, 0.5]\n  waves.height_m: [0.5, 1.5]\n")
    run_cli(binary, "sweep", sweep_file, "-o", tmp_path / "cli", "--threads", 2)
    header, units, rows = read_csv(tmp_path / "cli" / "sweep.csv")

    scene = buoysim.load("scenes/paper.yaml", set=SHORT)
    table = buoysim.sweep(scene, vary={"current.speed_m_s": [0.1, 0.5], "waves.height_m": [0.5, 1.5]}, threads=2)
    assert list(table) == header
    assert table["status"] == ["completed"] * 4
    np.testing.assert_array_equal(table["current.speed_m_s"], [0.1, 0.1, 0.5, 0.5])  # first key slowest
    for c, name in enumerate(header):
        if name in ("run_id", "status"):
            assert table[name] == [row[c] for row in rows]
        else:
            np.testing.assert_array_equal(table[name], [float(row[c]) for row in rows], err_msg=name)

    from_file = buoysim.sweep(str(sweep_file), threads=2, output_dir=str(tmp_path / "module"))
    assert (tmp_path / "module" / "sweep.csv").read_bytes() == (tmp_path / "cli" / "sweep.csv").read_bytes()
    np.testing.assert_array_equal(from_file["top_tension_max"], table["top_tension_max"])


def test_sweep_errors_name_the_key_path():
    with pytest.raises(buoysim.SceneError, match="heigth_m"):
        buoysim.sweep(buoysim.load("scenes/paper.yaml"), vary={"waves.heigth_m": [1.0]})


VIDEO = {"video.start_s": 20, "video.duration_s": 1, "video.fps": 10, "video.width": 320, "video.height": 180,
         "video.msaa": 0}


def test_render_a_scene_and_a_run(tmp_path):
    scene = buoysim.load("scenes/paper.yaml", set={**SHORT, **VIDEO})
    video = buoysim.render(scene, str(tmp_path / "scene.mp4"))
    assert video["frames"] == 10 and not video["interrupted"]
    assert (tmp_path / "scene.mp4").stat().st_size > 1000
    run = buoysim.simulate(scene)
    again = buoysim.render(run, str(tmp_path / "run.mp4"), set={"video.start_s": 25})
    assert again["frames"] == 10
    assert [p.name for p in tmp_path.iterdir() if ".tmp-" in p.name] == []
    assert (tmp_path / "run.mp4").stat().st_size > 1000


def test_figures_of_a_run(tmp_path):
    run = buoysim.simulate(buoysim.load("scenes/paper.yaml", set=SHORT))
    images = buoysim.figures(run, str(tmp_path))
    names = sorted(p.split("/")[-1] for p in images)
    for expected in ("profile.png", "tension_timeseries.png", "watch_circle.png"):
        assert expected in names
    assert all((tmp_path / name).stat().st_size > 1000 for name in names)
    with open(tmp_path / "tension_timeseries.csv") as file:
        assert "top" in file.readline()
