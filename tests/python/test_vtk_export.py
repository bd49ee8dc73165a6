"""ParaView export read back with VTK's own readers (python3-vtk9): the positions, velocities
and tensions buoysim wrote, the buoy at its draft, the surface elevation, the .pvd's times."""

import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import buoysim
from conftest import read_csv, run_cli

DURATION_S = 12


def read(reader_class, path):
    reader = reader_class()
    reader.SetFileName(str(path))
    reader.Update()
    output = reader.GetOutput()
    assert output.GetNumberOfPoints() > 0, path
    return output


def collection(pvd):
    root = ElementTree.parse(pvd).getroot()
    assert root.get("type") == "Collection"
    return [(float(d.get("timestep")), int(d.get("part")), pvd.parent / d.get("file")) for d in root.iter("DataSet")]


def z_up(nodes):
    """buoysim (X north, Y east, Z down) -> the files' (x east, y north, z up)."""
    return np.stack([nodes[..., 1], nodes[..., 0], -nodes[..., 2]], axis=-1)


@pytest.fixture(scope="module")
def cli_vtk(binary, tmp_path_factory):
    directory = tmp_path_factory.mktemp("cli")
    run_cli(binary, "simulate", "scenes/paper.yaml", "--duration", DURATION_S, "--vtk", "-o", directory,
            "--set", "simulation.element_tensions=true", "--set", "waves.height_m=2")
    return directory


def test_cli_vtk_holds_the_runs_positions_and_tensions(cli_vtk):
    entries = collection(cli_vtk / "vtk" / "paper.pvd")
    times = sorted({t for t, _, _ in entries})
    assert len(entries) == 3 * len(times) and len(times) == DURATION_S * 10 + 1
    header, _, nodes_rows = read_csv(cli_vtk / "nodes.csv")
    series_header, _, series_rows = read_csv(cli_vtk / "timeseries.csv")
    tension_columns = [i for i, name in enumerate(series_header) if name.startswith("tension_e")]
    for k in (0, 57, len(times) - 1):
        line = [path for t, part, path in entries if part == 0 and t == times[k]][0]
        data = read(vtk.vtkXMLPolyDataReader, line)
        assert data.GetNumberOfLines() == 40  # a cell per element, each from node e to e + 1
        cell = data.GetCell(7)
        assert (cell.GetPointId(0), cell.GetPointId(1)) == (7, 8)
        positions = vtk_to_numpy(data.GetPoints().GetData())
        expected = z_up(np.array([float(v) for v in nodes_rows[k][1:]]).reshape(-1, 3))
        np.testing.assert_allclose(positions, expected, rtol=0, atol=1e-8)  # CSV keeps 10 digits
        np.testing.assert_array_equal(vtk_to_numpy(data.GetPointData().GetArray("position")), positions)
        tension = vtk_to_numpy(data.GetCellData().GetArray("tension"))
        assert tension.shape == (40,)
        np.testing.assert_allclose(tension, [float(series_rows[k][i]) for i in tension_columns], rtol=1e-9)
        utilisation = vtk_to_numpy(data.GetCellData().GetArray("utilisation"))
        np.testing.assert_allclose(utilisation, tension / 1.0e5, rtol=1e-12)  # B_s of paper.yaml
        assert data.GetCellData().GetArray("strain") is not None


def test_module_export_equals_the_runs_arrays(tmp_path):
    run = buoysim.simulate(buoysim.load("scenes/paper.yaml", set={"waves.height_m": 2}), duration=30,
                           element_tensions=True)
    pvd = buoysim.export_vtk(run, str(tmp_path / "vtk"), every=10)
    entries = collection(tmp_path / "vtk" / "paper.pvd")
    assert pvd.endswith("paper.pvd")
    assert sorted({t for t, _, _ in entries}) == pytest.approx(list(run.time[::10]))
    k = 25  # t = 25 s, after the waves' 20 s ramp
    paths = {part: path for t, part, path in entries if t == pytest.approx(run.time[10 * k])}
    line = read(vtk.vtkXMLPolyDataReader, paths[0])
    np.testing.assert_array_equal(vtk_to_numpy(line.GetPoints().GetData()), z_up(run.nodes[10 * k]))
    np.testing.assert_array_equal(vtk_to_numpy(line.GetCellData().GetArray("tension")), run.element_tension[10 * k])
    # Velocities by central differences of the positions, to the accuracy of 0.1 s steps.
    velocity = vtk_to_numpy(line.GetPointData().GetArray("velocity"))
    differenced = z_up((run.nodes[10 * k + 1] - run.nodes[10 * k - 1]) / 0.2)
    np.testing.assert_allclose(velocity, differenced, atol=0.02 + 0.02 * np.abs(differenced).max())
    assert np.abs(velocity[0]).max() > 0.05  # the buoy moves in 2 m waves
    np.testing.assert_array_equal(velocity[-1], 0.0)  # the anchor does not

    # The buoy: an upright cylinder of the scene's 1 m diameter and 4 m height on node 0.
    buoy = read(vtk.vtkXMLPolyDataReader, paths[1])
    hull = vtk_to_numpy(buoy.GetPoints().GetData())
    bottom = z_up(run.nodes[10 * k, 0])
    np.testing.assert_allclose(hull[:, 2].min(), bottom[2], atol=1e-12)
    np.testing.assert_allclose(hull[:, 2].max(), bottom[2] + 4.0, atol=1e-12)
    np.testing.assert_allclose(np.hypot(hull[:, 0] - bottom[0], hull[:, 1] - bottom[1]), 0.5, atol=1e-12)
    draft = vtk_to_numpy(buoy.GetFieldData().GetArray("draft"))[0]
    assert draft == run.buoy_draft[10 * k]

    # The surface: its elevation is the wave's, in [-H/2, H/2] of the 2 m waves, and the
    # grid's height; at the buoy it meets the surface elevation the run recorded.
    surface = read(vtk.vtkXMLStructuredGridReader, paths[2])
    points = vtk_to_numpy(surface.GetPoints().GetData())
    elevation = vtk_to_numpy(surface.GetPointData().GetArray("elevation"))
    assert surface.GetDimensions() == (33, 33, 1)
    np.testing.assert_array_equal(points[:, 2], elevation)
    assert 0.5 < elevation.max() <= 1.05 and -1.05 <= elevation.min() < -0.5
    nearest = np.argmin(np.hypot(points[:, 0] - bottom[0], points[:, 1] - bottom[1]))
    spacing = points[1, 0] - points[0, 0]
    assert abs(elevation[nearest] - run.surface_elevation[10 * k]) < 2 * np.pi * 1.0 * spacing / 150 + 1e-3


def test_a_second_export_into_the_same_folder_is_refused(tmp_path):
    run = buoysim.simulate(buoysim.load("scenes/paper.yaml"), duration=1)
    buoysim.export_vtk(run, str(tmp_path))
    with pytest.raises(buoysim.UsageError, match="force=True"):
        buoysim.export_vtk(run, str(tmp_path))
    buoysim.export_vtk(run, str(tmp_path), force=True)


def test_run_writes_every_nth_output_time(binary, tmp_path):
    run_cli(binary, "run", "scenes/paper.yaml", "--duration", 10, "--vtk", "--vtk-every", 5, "--video-start", 8,
            "--video-duration", 0.4, "--width", 160, "--height", 90, "--msaa", 0, "--fps", 5, "-o", tmp_path)
    entries = collection(tmp_path / "vtk" / "paper.pvd")
    assert sorted({t for t, _, _ in entries}) == pytest.approx([0.5 * k for k in range(21)])
    assert {part for _, part, _ in entries} == {0, 1, 2}
    _, _, rows = read_csv(tmp_path / "nodes.csv")
    last = read(vtk.vtkXMLPolyDataReader, [path for t, part, path in entries if part == 0 and t == 10][0])
    expected = z_up(np.array([float(v) for v in rows[-1][1:]]).reshape(-1, 3))
    np.testing.assert_allclose(vtk_to_numpy(last.GetPoints().GetData()), expected, rtol=0, atol=1e-8)
