"""An assessment's report in a real browser: `buoysim assess` on a small assessment of the worked
example's scene (four runs of 60 s), then headless Chromium loads its report.html from disk
(tests/report/report_browser_check.py): no console error, no request over the network, every
figure (one per check) of a rendered size above zero, and the verdict table with one row per
check. The screenshot stays in the build tree's artefacts/ for a reviewer to look at.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "report"))
from report_browser_check import check_report  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CHECKS = {"line_safety": "{}", "sinker_holding": "{}", "anchor_uplift": "{}", "chain_on_seabed": "{}",
          "reserve_buoyancy": "{}", "watch_circle": "{allowed_radius_m: 42}", "fatigue": "{}"}


def tiny_assessment(path):
    checks = "".join(f"  {key}: {value}\n" for key, value in CHECKS.items())
    path.write_text(
        "name: tiny\n"
        f"scene: {ROOT / 'scenes' / 'harbour_entrance.yaml'}\n"
        "set: {simulation.duration_s: 60, simulation.analysis_start_s: 20, line.elements: 10}\n"
        "design_life_years: 20\n"
        "conditions:\n"
        "  - {name: calm, probability: 0.6, waves: {height_m: 0.5, period_s: 4}}\n"
        "  - {name: rough, probability: 0.4, waves: {height_m: 1.5, period_s: 6}, current: {direction_deg: 270}}\n"
        "design_storms:\n"
        "  - {name: storm, return_period_years: 50, seeds: 2, waves: {height_m: 2.5, period_s: 7.5}}\n"
        "checks:\n" + checks)


def test_assessment_report_in_chromium(tmp_path):
    program = os.environ.get("BUOYSIM_EXE")
    assert program, "BUOYSIM_EXE must name the buoysim binary (ctest sets it)"
    artefacts = Path(os.environ.get("BUOYSIM_ASSESS_ARTEFACTS") or tmp_path / "artefacts")
    artefacts.mkdir(parents=True, exist_ok=True)
    assessment = tmp_path / "tiny.assess.yaml"
    tiny_assessment(assessment)
    out = tmp_path / "out"
    subprocess.run([program, "assess", str(assessment), "-o", str(out), "--threads", "2"], check=True)
    verdicts = json.loads((out / "assessment.json").read_text())
    assert [check["check"] for check in verdicts["checks"]] == list(CHECKS)

    screenshot = artefacts / "assessment_report_screenshot.png"
    page = check_report(out / "report.html", len(CHECKS), figures=len(CHECKS), screenshot=screenshot)
    assert page["failures"] == []
    assert page["verdict_rows"] == len(CHECKS)
    assert [figure["kind"] for figure in page["figures"]] == ["svg"] * len(CHECKS)
    for figure in page["figures"]:
        assert figure["width"] > 600 and figure["height"] > 300, figure
    assert screenshot.stat().st_size > 0
