"""An assessment's report in a real browser: `buoysim assess` on a small assessment of the worked
example's scene (tests/assessment/data/tiny.assess.yaml: four runs of 60 s), then headless Chromium loads its report.html from disk
(tests/report/report_browser_check.py): no console error, no request over the network, every
figure (one per check) of a rendered size above zero, the design storm's video loading with
its duration and playing to its end, and the verdict table with one row per check. The screenshot stays in the build tree's artefacts/ for a reviewer to look at.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "report"))
from report_browser_check import check_report  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
TINY = Path("tests/assessment/data/tiny.assess.yaml")  # from the project root, as ctest runs it
CHECKS = ["line_safety", "sinker_holding", "anchor_uplift", "chain_on_seabed", "reserve_buoyancy", "watch_circle",
          "fatigue"]


def test_assessment_report_in_chromium(tmp_path):
    program = os.environ.get("BUOYSIM_EXE")
    assert program, "BUOYSIM_EXE must name the buoysim binary (ctest sets it)"
    artefacts = Path(os.environ.get("BUOYSIM_ASSESS_ARTEFACTS") or tmp_path / "artefacts")
    artefacts.mkdir(parents=True, exist_ok=True)
    out = tmp_path / "out"
    subprocess.run([program, "assess", str(TINY), "-o", str(out), "--threads", "2"], check=True, cwd=ROOT)
    verdicts = json.loads((out / "assessment.json").read_text())
    assert [check["check"] for check in verdicts["checks"]] == list(CHECKS)

    screenshot = artefacts / "assessment_report_screenshot.png"
    page = check_report(out / "report.html", len(CHECKS), video_duration_s=2.0, figures=len(CHECKS),
                        screenshot=screenshot)
    assert page["failures"] == []
    assert page["verdict_rows"] == len(CHECKS)
    # A figure per check, then the design storm's video (2 s at 12 frames a second, as the file sets it).
    assert [figure["kind"] for figure in page["figures"]] == ["svg"] * len(CHECKS) + ["video"]
    for figure in page["figures"]:
        assert figure["width"] > 400 and figure["height"] > 200, figure
    assert page["videos"][0]["duration_s"] == 2.0 and page["videos"][0]["ended"]
    assert (page["videos"][0]["width"], page["videos"][0]["height"]) == (480, 270)
    assert screenshot.stat().st_size > 0
