#!/usr/bin/env python3
"""Loads a report.html from disk in headless Chromium and checks it as a reviewer's browser
shows it.

    report_browser_check.py REPORT.html --checks N [--video-duration S] [--figures F]
                            [--screenshot PNG] [--timeout S]

Chromium (Debian's `chromium`; $BUOYSIM_CHROMIUM to choose another) is driven over the
DevTools protocol on a pipe (--remote-debugging-pipe: JSON messages ending in NUL on file
descriptors 3 and 4), so nothing beyond Python's standard library is needed and no port is
opened. The report is the file itself, unchanged: the checks run as an evaluation in the
loaded page, not as a script inside the report. Findings, each a failure when it is one:

  console      every console.error/console.assert, uncaught exception and browser log entry
               of level "error" (a resource that failed to load, a refused data: URI, ...)
  network      every request that leaves the machine (a scheme other than file:, data:,
               blob:, about:): a self-contained report makes none
  figures      every <figure>'s content (svg, img, video, canvas) has a rendered width and
               height above zero; with --figures, there are that many figures holding an svg
  videos       every <video>'s metadata loads (no media error), it plays to its end (muted, at
               16 times its speed: the whole file is there), and its duration matches the report's data-duration-s (and
               --video-duration when given) within 2 % or a frame at 12 fps
  verdicts     the verdict table (table.verdicts) has --checks rows in its body

Prints the findings as JSON and exits 1 when any check fails (2 when Chromium cannot run).
"""

import argparse
import base64
import fcntl
import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

VIEWPORT = (1280, 900)
LOCAL_SCHEMES = ("file:", "data:", "blob:", "about:", "chrome:", "chrome-extension:", "devtools:")
DURATION_TOLERANCE = 0.02  # of the declared duration; at least one frame at 12 fps

# Runs in the loaded page once it and its fonts are ready: sizes of the figures, the
# videos' metadata (waiting for each to load or fail), the verdict table's rows.
PAGE_PROBE = r"""
(async () => {
  await document.fonts.ready;
  await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  const figures = [...document.querySelectorAll('figure')].map((figure, index) => {
    const content = figure.querySelector('svg, img, video, canvas');
    const box = content ? content.getBoundingClientRect() : {width: 0, height: 0};
    return {index: index + 1, kind: content ? content.tagName.toLowerCase() : 'none',
            width: box.width, height: box.height,
            caption: (figure.querySelector('figcaption') || {}).textContent || ''};
  });
  const metadata = video => new Promise(resolve => {
    const done = () => resolve({duration_s: video.duration, error: video.error ? video.error.code : null,
                                width: video.videoWidth, height: video.videoHeight});
    if (video.readyState >= 1 || video.error) return done();
    video.addEventListener('loadedmetadata', done, {once: true});
    video.addEventListener('error', done, {once: true});
    setTimeout(() => resolve({duration_s: null, error: 'timeout', width: 0, height: 0}), 20000);
  });
  // The whole video plays (muted, 16 times as fast: 60 s of video in about 4 s) to its end:
  // a file cut short has the right duration in its header but stops with a decode error.
  const playThrough = video => new Promise(resolve => {
    const done = ended => { video.pause(); resolve({ended, stopped_at_s: video.currentTime,
                                                    frames: video.getVideoPlaybackQuality().totalVideoFrames}); };
    video.addEventListener('ended', () => done(true), {once: true});
    video.addEventListener('error', () => done(false), {once: true});
    setTimeout(() => done(false), 10000 + 1000 * video.duration / 16);
    video.muted = true;
    video.playbackRate = 16;
    video.play().catch(() => done(false));
  });
  const videos = [];
  for (const video of document.querySelectorAll('video')) {
    const found = await metadata(video);
    const declared = video.dataset.durationS;
    const played = found.error === null ? await playThrough(video) : {ended: false, stopped_at_s: 0, frames: 0};
    video.currentTime = 0;
    videos.push({...found, ...played, declared_s: declared === undefined ? null : Number(declared)});
  }
  // The first frame on screen before the screenshot (not a pass/fail condition).
  await Promise.all([...document.querySelectorAll('video')].map(video => video.readyState >= 4 || video.error ? 0 :
      new Promise(r => { video.addEventListener('canplaythrough', r, {once: true}); setTimeout(r, 10000); })));
  const table = document.querySelector('table.verdicts');
  return {figures, videos,
          verdict_rows: table ? table.querySelectorAll('tbody > tr').length : null,
          title: document.title};
})()
"""


class BrowserError(RuntimeError):
    pass


def chromium_executable():
    chosen = os.environ.get("BUOYSIM_CHROMIUM")
    if chosen:
        return chosen
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        found = shutil.which(name)
        if found:
            return found
    raise BrowserError("no Chromium found: install Debian's chromium (scripts/install-deps.sh) or set BUOYSIM_CHROMIUM")


class Chromium:
    """A headless Chromium in a process group of its own, spoken to over its DevTools pipe."""

    def __init__(self, timeout_s):
        self.timeout_s = timeout_s
        self.profile = tempfile.mkdtemp(prefix="buoysim-browser-")
        self.events = []
        self.buffer = b""
        self.next_id = 0
        commands_read, self.commands = os.pipe()    # we write, Chromium reads on fd 3
        self.replies, replies_write = os.pipe()     # Chromium writes on fd 4, we read
        # Copies at free descriptors of 100 and above (inheritable, unlike os.pipe()'s), so that
        # putting them at 3 and 4 in the child cannot overwrite one another.
        child_read = fcntl.fcntl(commands_read, fcntl.F_DUPFD, 100)
        child_write = fcntl.fcntl(replies_write, fcntl.F_DUPFD, 100)
        arguments = [chromium_executable(), "--headless", "--disable-gpu", "--remote-debugging-pipe",
                     "--no-first-run", "--no-default-browser-check", "--disable-extensions",
                     "--disable-background-networking", "--disable-component-update", "--disable-sync",
                     "--mute-audio", "--hide-scrollbars", f"--user-data-dir={self.profile}", "about:blank"]
        if os.geteuid() == 0:
            arguments.insert(1, "--no-sandbox")  # root (a container, CI) cannot use the sandbox

        def put_pipes_at_3_and_4():
            os.dup2(child_read, 3)
            os.dup2(child_write, 4)
            os.close(child_read)
            os.close(child_write)

        self.log = open(os.path.join(self.profile, "chromium.log"), "w")
        try:
            # close_fds=False: the child keeps only inheritable descriptors (3 and 4; Python
            # opens every other one close-on-exec).
            self.process = subprocess.Popen(arguments, stdin=subprocess.DEVNULL, stdout=self.log,
                                            stderr=subprocess.STDOUT, close_fds=False,
                                            preexec_fn=put_pipes_at_3_and_4, start_new_session=True)
        finally:
            for fd in (commands_read, replies_write, child_read, child_write):
                os.close(fd)

    def __enter__(self):
        return self

    def __exit__(self, *exception):
        self.close()

    def close(self):
        try:
            self.send("Browser.close")
            self.process.wait(timeout=10)
        except Exception:
            pass
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGKILL)  # the group this Chromium leads
            self.process.wait()
        for fd in (self.commands, self.replies):
            try:
                os.close(fd)
            except OSError:
                pass
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def send(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.commands, json.dumps(message).encode() + b"\0")
        return self.next_id

    def receive_until(self, wanted, timeout_s=None):
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            while b"\0" in self.buffer:
                raw, self.buffer = self.buffer.split(b"\0", 1)
                message = json.loads(raw)
                if wanted(message):
                    return message
                self.events.append(message)
            remaining = deadline - time.monotonic()
            ready, _, _ = select.select([self.replies], [], [], max(0.0, remaining))
            if not ready:
                raise BrowserError("Chromium did not answer in time")
            chunk = os.read(self.replies, 1 << 20)
            if not chunk:
                raise BrowserError("Chromium closed its DevTools pipe" + self.log_tail())
            self.buffer += chunk

    def call(self, method, params=None, session=None):
        number = self.send(method, params, session)
        reply = self.receive_until(lambda m: m.get("id") == number)
        if "error" in reply:
            raise BrowserError(f"{method}: {reply['error']}")
        return reply["result"]

    def log_tail(self):
        self.log.flush()
        with open(self.log.name) as log:
            lines = [line.rstrip() for line in log if line.strip()]
        return "".join("\n  " + line for line in lines[-5:])


def console_findings(events):
    found = []
    for event in events:
        method, params = event.get("method"), event.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", []))
            found.append(f"console.{params['type']}: {text}")
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            found.append("uncaught exception: " + details.get("exception", {}).get("description", details.get("text", "")))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            entry = params["entry"]
            found.append(f"browser log ({entry.get('source')}): {entry.get('text')} {entry.get('url', '')}".strip())
    return found


def network_findings(events):
    return [event["params"]["request"]["url"] for event in events
            if event.get("method") == "Network.requestWillBeSent"
            and not event["params"]["request"]["url"].startswith(LOCAL_SCHEMES)]


def write_screenshot(browser, session, path):
    """The whole page at the viewport's width. The viewport is made as tall as the page and
    given 2.5 s first: Chromium keeps drawing a video's loading spinner until the video has
    been on screen a moment (cosmetic: no check depends on it)."""
    metrics = browser.call("Page.getLayoutMetrics", session=session)
    size = metrics.get("cssContentSize") or metrics["contentSize"]
    width, height = VIEWPORT[0], max(VIEWPORT[1], int(size["height"] + 0.5))
    browser.call("Emulation.setDeviceMetricsOverride", {"width": width, "height": height, "deviceScaleFactor": 1,
                                                        "mobile": False}, session=session)
    browser.call("Runtime.evaluate", {"expression": "new Promise(r => setTimeout(r, 2500))", "awaitPromise": True},
                 session=session)
    shot = browser.call("Page.captureScreenshot", {"format": "png"}, session=session)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_bytes(base64.b64decode(shot["data"]))


def check_report(report, checks, video_duration_s=None, figures=None, screenshot=None, timeout_s=90, browser=None):
    """The findings of one report, with "failures": a list of (kind, message). In a Chromium
    of its own, or in a new tab of browser (a Chromium shared by several checks)."""
    report = Path(report).resolve()
    if not report.is_file():
        raise BrowserError(f"no such report: {report}")
    if browser is None:
        with Chromium(timeout_s) as own:
            return check_report(report, checks, video_duration_s, figures, screenshot, timeout_s, own)
    target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Runtime", "Log", "Page", "Network"):
        browser.call(f"{domain}.enable", session=session)
    browser.call("Emulation.setDeviceMetricsOverride", {"width": VIEWPORT[0], "height": VIEWPORT[1],
                                                        "deviceScaleFactor": 1, "mobile": False}, session=session)
    browser.call("Page.navigate", {"url": report.as_uri()}, session=session)
    browser.receive_until(lambda m: m.get("method") == "Page.loadEventFired" and m.get("sessionId") == session)
    probe = browser.call("Runtime.evaluate", {"expression": PAGE_PROBE, "awaitPromise": True,
                                              "returnByValue": True}, session=session)
    if "exceptionDetails" in probe:
        raise BrowserError(f"the page probe failed: {probe['exceptionDetails']}")
    page = probe["result"]["value"]
    if screenshot:
        write_screenshot(browser, session, screenshot)
    # A round trip, so that everything logged so far (while the videos loaded) has arrived.
    browser.call("Runtime.evaluate", {"expression": "0"}, session=session)
    events = [event for event in browser.events if event.get("sessionId") == session]
    browser.events = [event for event in browser.events if event.get("sessionId") != session]
    browser.call("Target.closeTarget", {"targetId": target})

    failures = []
    page["console"] = console_findings(events)
    failures += [("console", text) for text in page["console"]]
    page["network"] = network_findings(events)
    failures += [("network", f"the report fetched {url}") for url in page["network"]]
    for figure in page["figures"]:
        if figure["kind"] == "none":
            failures.append(("figures", f"figure {figure['index']} holds no svg, img, video or canvas"))
        elif not (figure["width"] > 0 and figure["height"] > 0):
            failures.append(("figures", f"figure {figure['index']} ({figure['kind']}) is drawn "
                                        f"{figure['width']:g} x {figure['height']:g} px"))
    svg_figures = sum(1 for figure in page["figures"] if figure["kind"] == "svg")
    if figures is not None and svg_figures != figures:
        failures.append(("figures", f"{svg_figures} figures hold an svg, not {figures}"))
    for number, video in enumerate(page["videos"], 1):
        if video["error"] is not None:
            failures.append(("videos", f"video {number} did not load its metadata (media error {video['error']})"))
            continue
        if not video["ended"]:
            failures.append(("videos", f"video {number} stops at {video['stopped_at_s']:g} s instead of playing "
                                       "to its end"))
        wanted = [value for value in (video["declared_s"], video_duration_s) if value is not None]
        if not wanted:
            failures.append(("videos", f"video {number} declares no duration (data-duration-s)"))
        for expected in wanted:
            if abs(video["duration_s"] - expected) > max(DURATION_TOLERANCE * expected, 1.0 / 12):
                failures.append(("videos", f"video {number} lasts {video['duration_s']:g} s, not {expected:g} s"))
    if video_duration_s is not None and not page["videos"]:
        failures.append(("videos", "the report holds no video"))
    if page["verdict_rows"] is None:
        failures.append(("verdicts", "the report has no verdict table"))
    elif page["verdict_rows"] != checks:
        failures.append(("verdicts", f"the verdict table has {page['verdict_rows']} rows for {checks} checks"))
    page["failures"] = failures
    return page


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("report")
    parser.add_argument("--checks", type=int, required=True, help="rows the verdict table must hold")
    parser.add_argument("--video-duration", type=float, help="the embedded video's duration (s)")
    parser.add_argument("--figures", type=int, help="figures holding an svg")
    parser.add_argument("--screenshot", help="write a full-page PNG here")
    parser.add_argument("--timeout", type=float, default=90.0)
    options = parser.parse_args()
    try:
        page = check_report(options.report, options.checks, options.video_duration, options.figures,
                            options.screenshot, options.timeout)
    except BrowserError as error:
        print(f"report_browser_check: {error}", file=sys.stderr)
        return 2
    print(json.dumps(page, indent=2))
    for kind, message in page["failures"]:
        print(f"report_browser_check: {kind}: {message}", file=sys.stderr)
    return 1 if page["failures"] else 0


if __name__ == "__main__":
    sys.exit(main())
