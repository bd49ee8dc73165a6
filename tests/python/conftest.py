"""Shared fixtures of the Python module's tests. ctest runs them with the build tree's module
on PYTHONPATH, the CLI in BUOYSIM_BINARY and the repository root as the working directory."""

import csv
import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def binary():
    path = os.environ.get("BUOYSIM_BINARY")
    assert path, "BUOYSIM_BINARY names the buoysim executable (ctest sets it)"
    return pathlib.Path(path)


@pytest.fixture(autouse=True)
def at_repo_root(monkeypatch):
    monkeypatch.chdir(REPO)


def run_cli(binary, *arguments, check=True):
    result = subprocess.run([str(binary), *map(str, arguments)], capture_output=True, text=True, cwd=REPO)
    if check:
        assert result.returncode == 0, result.stderr
    return result


def read_csv(path):
    """(header, units, rows of strings) of a buoysim CSV file."""
    with open(path, newline="") as file:
        rows = list(csv.reader(file))
    return rows[0], rows[1], rows[2:]


def read_json(path):
    with open(path) as file:
        return json.load(file)


def cli_number(value):
    """A number as buoysim's CSV writer formats it ({:.10g})."""
    return "%.10g" % value
