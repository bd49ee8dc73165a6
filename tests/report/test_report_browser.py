"""The report in a real browser: headless Chromium loads report.html from disk
(report_browser_check.py). The sample report (the sample_report program, written into the
build tree's artefacts/ with its screenshot) must pass every check; hand-made reports, each
with one defect, show that each check can fail: a console error, an uncaught exception, a
zero-size figure, a video of the wrong duration, a video that does not load, one cut short, a
verdict row too few, and a request over the network.
"""

import base64
import json
import os
import struct
import subprocess
from pathlib import Path

import pytest

from report_browser_check import Chromium, check_report

HERE = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def sample(tmp_path_factory):
    program = os.environ.get("BUOYSIM_SAMPLE_REPORT")
    if not program:
        pytest.fail("BUOYSIM_SAMPLE_REPORT must name the sample_report program (ctest sets it)")
    artefacts = Path(os.environ.get("BUOYSIM_REPORT_ARTEFACTS") or tmp_path_factory.mktemp("artefacts"))
    directory = artefacts / "sample"
    subprocess.run([program, str(directory)], check=True)
    manifest = json.loads((directory / "manifest.json").read_text())
    manifest["directory"] = directory
    manifest["artefacts"] = artefacts
    return manifest


@pytest.fixture(scope="module")
def browser():
    # One Chromium for every page of the module, each page in a tab of its own.
    with Chromium(90) as chromium:
        yield chromium


def png_size(path):
    data = Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return struct.unpack(">II", data[16:24])


def test_sample_report_in_chromium(sample):
    # In a Chromium of its own, as the command line runs it.
    screenshot = sample["artefacts"] / "report_screenshot.png"
    page = check_report(sample["report"], sample["checks"], sample["video_duration_s"], sample["figures"],
                        screenshot=screenshot)
    assert page["failures"] == []
    assert page["verdict_rows"] == 7
    assert [figure["kind"] for figure in page["figures"]] == ["svg", "svg", "video"]
    for figure in page["figures"]:
        assert figure["width"] > 600 and figure["height"] > 300, figure
    assert page["videos"][0]["duration_s"] == pytest.approx(4.0, abs=0.05)
    assert (page["videos"][0]["width"], page["videos"][0]["height"]) == (480, 270)
    assert page["videos"][0]["ended"] and page["videos"][0]["frames"] == 48  # 4 s at 12 frames a second
    width, height = png_size(screenshot)
    assert width == 1280 and height > 2500, (width, height)


# A report made by hand, in the writer's shape, with the sample's video; each defect breaks one check.
def hand_made(directory, video, defect=None):
    rows = "".join(f"<tr class=\"pass\"><td>check {i}</td><td>-</td><td>1</td><td>1</td><td>Pass</td><td>-</td></tr>"
                   for i in range(2 if defect == "missing_row" else 3))
    figure_style = ' style="width:0;height:0"' if defect == "zero_size_figure" else ""
    declared = 7.5 if defect == "wrong_duration" else 4
    if defect == "broken_video":
        video = b"not an mp4 at all" * 50
    elif defect == "cut_video":
        video = video[:len(video) // 3]  # the header (faststart) and the first frames only
    source = "data:video/mp4;base64," + base64.b64encode(video).decode()
    extra = {"console_error": "<script>console.error('deliberate error for the harness')</script>",
             "uncaught_exception": "<script>null.property</script>",
             "network": '<img alt="" src="http://127.0.0.1:9/fetched.png">'}.get(defect, "")
    html = f"""<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>hand-made</title></head><body>
<table class="verdicts"><thead><tr><th>Check</th></tr></thead><tbody>{rows}</tbody></table>
<figure><svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 200" width="400" height="200"{figure_style}>
<rect x="10" y="10" width="380" height="180" fill="#28609b"/></svg><figcaption>Figure 1.</figcaption></figure>
<figure><video controls preload="auto" data-duration-s="{declared}" src="{source}"></video></figure>
{extra}</body></html>"""
    path = Path(directory) / f"hand_made_{defect or 'good'}.html"
    path.write_text(html)
    return path


def test_a_hand_made_report_without_defects_passes(sample, browser, tmp_path):
    video = (sample["directory"] / "video.mp4").read_bytes()
    page = check_report(hand_made(tmp_path, video), checks=3, video_duration_s=4.0, figures=1, browser=browser)
    assert page["failures"] == []


@pytest.mark.parametrize("defect, kinds, words", [
    ("console_error", {"console"}, "deliberate error for the harness"),
    ("uncaught_exception", {"console"}, "uncaught exception"),
    ("zero_size_figure", {"figures"}, "figure 1 (svg) is drawn 0 x 0 px"),
    ("wrong_duration", {"videos"}, "lasts 4 s, not 7.5 s"),
    ("broken_video", {"videos", "console"}, "did not load its metadata"),
    ("cut_video", {"videos", "console"}, "instead of playing to its end"),
    ("missing_row", {"verdicts"}, "2 rows for 3 checks"),
    ("network", {"network", "console"}, "fetched http://127.0.0.1:9/fetched.png"),
])
def test_each_check_fails_on_its_defect(sample, browser, tmp_path, defect, kinds, words):
    video = (sample["directory"] / "video.mp4").read_bytes()
    page = check_report(hand_made(tmp_path, video, defect), checks=3, figures=1, browser=browser)
    found = {kind for kind, _ in page["failures"]}
    assert found and found <= kinds, page["failures"]
    assert any(words in message for _, message in page["failures"]), page["failures"]
