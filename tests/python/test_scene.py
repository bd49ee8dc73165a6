"""buoysim.load and buoysim.statics against the CLI: the same validation, the same messages
with their line and column, the same equilibrium."""

import numpy as np
import pytest

import buoysim
from conftest import cli_number, read_csv, read_json, run_cli


def manifest_entries(repo, folder=""):
    for line in (repo / "tests/scene/malformed" / folder / "MANIFEST").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        name, where, fragment = (part.strip() for part in line.split("|", 2))
        yield name, where, fragment


def test_scene_error_is_the_clis_message_with_line_and_column(repo, binary):
    checked = 0
    for name, where, fragment in manifest_entries(repo):
        if where == "-":
            continue
        path = f"tests/scene/malformed/{name}"
        with pytest.raises(buoysim.SceneError) as raised:
            buoysim.load(path)
        error = raised.value
        line, column = (int(part) for part in where.split(":"))
        assert (error.file, error.line, error.column) == (path, line, column), name
        assert fragment in str(error)
        cli = run_cli(binary, "check", path, check=False)
        assert cli.returncode == 2
        assert cli.stderr.strip() == str(error), name
        checked += 1
    assert checked > 20


def test_malformed_sweep_file_error_is_the_clis_message_with_line_and_column(repo, binary, tmp_path):
    """The sweep files of the malformed-file corpus: buoysim.sweep reads them with the one
    strict YAML reader the CLI uses, and refuses each with the CLI's message, writing nothing."""
    checked = 0
    for name, where, fragment in manifest_entries(repo, "sweeps"):
        path = f"tests/scene/malformed/sweeps/{name}"
        with pytest.raises(buoysim.SceneError) as raised:
            buoysim.sweep(path, output_dir=str(tmp_path / "out"))
        error = raised.value
        line, column = (0, 0) if where == "-" else (int(part) for part in where.split(":"))
        assert (error.file, error.line, error.column) == (path, line, column), name
        assert fragment in str(error), name
        cli = run_cli(binary, "sweep", path, "-o", tmp_path / "out", check=False)
        assert cli.returncode == 2, name
        assert cli.stderr.strip() == str(error), name
        assert not (tmp_path / "out").exists(), name
        checked += 1
    assert checked >= 15


def test_scene_error_is_a_value_error_listing_every_problem():
    with pytest.raises(ValueError) as raised:
        buoysim.load("scenes/paper.yaml", set={"waves.heigth_m": 2, "current.speed_m_s": "fast"})
    error = raised.value
    assert isinstance(error, buoysim.SceneError)
    assert len(error.diagnostics) == 2
    assert error.file == "--set waves.heigth_m=2" and error.line == 0
    assert "did you mean 'height_m'" in str(error)
    assert "current.speed_m_s" in str(error).splitlines()[1]


def test_set_overrides_like_the_command_line():
    scene = buoysim.load("scenes/paper.yaml", set={"waves.height_m": 2, "line.elements": 20,
                                                   "simulation.element_tensions": True})
    parameters = scene.parameters
    assert parameters["waves"]["height_m"] == 2
    assert parameters["simulation"]["element_tensions"] is True
    assert scene.elements == 20
    assert scene.overrides == ["waves.height_m=2", "line.elements=20", "simulation.element_tensions=true"]
    with pytest.raises(TypeError):
        buoysim.load("scenes/paper.yaml", set={"waves.height_m": [1, 2]})


def test_statics_equal_the_clis(binary, tmp_path):
    run_cli(binary, "statics", "scenes/paper.yaml", "-o", tmp_path)
    expected = read_json(tmp_path / "statics.json")["statics"]
    header, units, rows = read_csv(tmp_path / "statics_profile.csv")
    statics = buoysim.statics(buoysim.load("scenes/paper.yaml"))

    assert statics.summary == expected
    assert statics.top_tension == expected["top_tension_N"]
    assert statics.buoy_draft == expected["buoy_draft_m"]
    assert statics.buoy_offset == expected["buoy_offset_m"]
    assert statics.converged and statics.problem is None
    positions = statics.node_positions
    assert positions.shape == (41, 3) and positions.dtype == np.float64
    # The profile's numbers, to the last digit the CSV writes.
    for row, position, tension in zip(rows, positions, list(statics.element_tension) + [statics.anchor_tension]):
        assert [row[header.index(axis)] for axis in ("x", "y", "z_down")] == [cli_number(v) for v in position]
        assert row[header.index("tension")] == cli_number(tension)
    # Z down, in metres: the anchor lies on the 60 m seabed.
    assert positions[-1, 2] == pytest.approx(60.0)
    assert statics.element_tension.shape == (40,)
    assert statics.element_tension[0] == statics.top_tension
