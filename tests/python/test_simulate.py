"""buoysim.simulate against `buoysim simulate` on the same scene: the same files byte for
byte, and arrays whose numbers are the files' numbers, in the documented shapes and units."""

import numpy as np
import pytest

import buoysim
from conftest import cli_number, read_csv, read_json, run_cli

DURATION_S = 40


def without_timing(summary):
    summary = dict(summary)
    summary["run"] = {k: v for k, v in summary["run"].items() if k not in ("wall_time_s", "real_time_factor")}
    return summary


@pytest.fixture(scope="module")
def cli_run(binary, tmp_path_factory):
    directory = tmp_path_factory.mktemp("cli")
    run_cli(binary, "simulate", "scenes/paper.yaml", "--duration", DURATION_S, "--set", "waves.height_m=2",
            "--set", "simulation.element_tensions=true", "-o", directory)
    return directory


@pytest.fixture(scope="module")
def module_run(tmp_path_factory):
    directory = tmp_path_factory.mktemp("module")
    scene = buoysim.load("scenes/paper.yaml", set={"waves.height_m": 2})
    with pytest.warns(UserWarning, match="the statistics start at the end of the wave ramp, 20 s"):
        run = buoysim.simulate(scene, duration=DURATION_S, element_tensions=True, output_dir=str(directory))
    return run, directory


def test_files_equal_the_clis_byte_for_byte(cli_run, module_run):
    run, directory = module_run
    for name in ("timeseries.csv", "nodes.csv"):
        assert (directory / name).read_bytes() == (cli_run / name).read_bytes(), name
    module_summary, cli_summary = read_json(directory / "summary.json"), read_json(cli_run / "summary.json")
    assert without_timing(module_summary) == without_timing(cli_summary)
    # Equal but for the scene file's name: both say the CLI's note about the moved window.
    assert module_summary["analysis_start_adjusted"]["to_s"] == 20
    assert without_timing(run.summary) == without_timing(module_summary)


def test_arrays_are_the_files_numbers(cli_run, module_run):
    run, _ = module_run
    header, units, rows = read_csv(cli_run / "timeseries.csv")
    assert len(rows) == len(run.time) == DURATION_S * 10 + 1
    columns = run.columns()
    assert list(columns) == header
    for c, name in enumerate(header):
        assert [row[c] for row in rows] == [cli_number(v) for v in columns[name]], name
    node_header, _, node_rows = read_csv(cli_run / "nodes.csv")
    flat = run.nodes.reshape(len(run.time), -1)
    for row, values in zip(node_rows[::37], flat[::37]):
        assert row[1:] == [cli_number(v) for v in values]


def test_shapes_and_units(module_run):
    run, _ = module_run
    n_times, n_nodes = DURATION_S * 10 + 1, 41
    assert run.status == "completed"
    assert run.time.shape == (n_times,) and run.time.dtype == np.float64
    np.testing.assert_allclose(np.diff(run.time), 0.1, rtol=1e-9)  # s
    assert run.nodes.shape == (n_times, n_nodes, 3)
    assert run.element_tension.shape == (n_times, n_nodes - 1)
    np.testing.assert_array_equal(run.element_tension[:, 0], run.top_tension)
    np.testing.assert_array_equal(run.element_tension[:, -1], run.anchor_tension)
    # m, Z down: the anchor stays on the 60 m seabed; at t = 0 (a calm surface, the waves
    # ramp up from 0) the buoy's bottom lies its draft below the surface.
    np.testing.assert_array_equal(run.nodes[:, -1, 2], 60.0)
    assert run.nodes[0, 0, 2] == pytest.approx(run.buoy_draft[0], abs=1e-9)
    assert 0.1 < run.buoy_draft[0] < 4.0
    np.testing.assert_array_equal(run.nodes[:, 0, 0], run.columns()["buoy_x"])
    # N: the paper scene's top tension lies between a few hundred and a few thousand newtons.
    assert 200 < run.top_tension.mean() < 5000
    assert run.summary["top_tension"]["max_N"] == pytest.approx(run.top_tension[200:].max(), rel=0, abs=0)


def test_arrays_share_the_runs_memory(module_run):
    run, _ = module_run
    nodes = run.nodes
    assert not nodes.flags.owndata and not nodes.flags.writeable
    assert nodes.base is not None
    assert np.shares_memory(run.nodes, nodes)  # the same buffer each time, not a copy
    with pytest.raises(ValueError):
        nodes[0, 0, 0] = 1.0


def test_element_tensions_only_when_asked():
    run = buoysim.simulate(buoysim.load("scenes/paper.yaml"), duration=2)
    assert run.element_tension is None
    assert "tension_e0" not in run.columns()


def test_to_pandas_or_a_clear_import_error(module_run):
    run, _ = module_run
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="needs pandas"):
            run.to_pandas()
        return
    frame = run.to_pandas()
    assert list(frame.columns) == list(run.columns())
    assert frame["top_tension"].to_numpy().tolist() == run.top_tension.tolist()


def test_an_output_folder_holding_a_run_is_refused(module_run):
    _, directory = module_run
    with pytest.raises(buoysim.UsageError, match="--force|force"):
        buoysim.simulate(buoysim.load("scenes/paper.yaml"), duration=1, output_dir=str(directory))


def test_statics_the_line_cannot_carry_refuse_to_start():
    scene = buoysim.load("scenes/paper.yaml", set={"current.speed_m_s": 50})
    with pytest.raises(RuntimeError, match="breaking strength"):
        buoysim.simulate(scene, duration=1)


def test_a_prescribed_tops_columns_are_the_files(binary, tmp_path):
    """A fairlead run: the top's columns named for the fairlead, its load, no draft."""
    run_cli(binary, "simulate", "scenes/fairlead_airy.yaml", "--duration", 5, "-o", tmp_path / "cli")
    run = buoysim.simulate(buoysim.load("scenes/fairlead_airy.yaml"), duration=5)
    header, _, rows = read_csv(tmp_path / "cli" / "timeseries.csv")
    columns = run.columns()
    assert list(columns) == header
    assert "fairlead_fx" in header and "buoy_draft" not in header
    for c, name in enumerate(header):
        assert [row[c] for row in rows] == [cli_number(v) for v in columns[name]], name
    assert run.fairlead_force.shape == (len(run.time), 3)
    np.testing.assert_array_equal(run.fairlead_force[:, 2], columns["fairlead_fz_down"])


def test_a_sinkers_columns_are_the_files(binary, tmp_path):
    """With a sinker, timeseries.csv gains its track, drag and bed force; columns() the same."""
    sinker = {"anchor.type": "sinker", "anchor.mass_kg": 2000, "anchor.friction": 0.7}
    run_cli(binary, "simulate", "scenes/paper.yaml", "--duration", 5,
            *[arg for key, value in sinker.items() for arg in ("--set", f"{key}={value}")], "-o", tmp_path / "cli")
    run = buoysim.simulate(buoysim.load("scenes/paper.yaml", set=sinker), duration=5)
    header, _, rows = read_csv(tmp_path / "cli" / "timeseries.csv")
    columns = run.columns()
    assert list(columns) == header
    assert header[-5:] == ["sinker_x", "sinker_y", "sinker_z_down", "sinker_drag_distance", "sinker_bed_force"]
    for c, name in enumerate(header):
        assert [row[c] for row in rows] == [cli_number(v) for v in columns[name]], name
    np.testing.assert_array_equal(columns["sinker_x"], run.nodes[:, -1, 0])
