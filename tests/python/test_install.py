"""cmake --install puts a working package into a virtual environment: its python imports
buoysim from the environment (not the build tree) and runs a scene; the CLI lands in bin/."""

import os
import subprocess
import sys


def test_install_into_a_virtual_environment(repo, tmp_path):
    build = os.environ["BUOYSIM_BUILD_DIR"]
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", "--system-site-packages", str(venv)], check=True)
    subprocess.run(["cmake", "--install", build, "--prefix", str(venv)], check=True, capture_output=True)
    assert (venv / "bin" / "buoysim").is_file()
    environment = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    result = subprocess.run(
        [str(venv / "bin" / "python"), "-c",
         "import buoysim, sys; run = buoysim.simulate(buoysim.load(sys.argv[1]), duration=2); "
         "print(buoysim.__file__); print(run.status, run.nodes.shape)", str(repo / "scenes" / "paper.yaml")],
        capture_output=True, text=True, env=environment, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    location, outcome = result.stdout.splitlines()
    assert location.startswith(str(venv / "lib")) and "site-packages" in location
    assert outcome == "completed (21, 41, 3)"
