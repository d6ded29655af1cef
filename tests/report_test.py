#!/usr/bin/env python3
"""The run report in a real browser (docs/design.md, "The run report"):

    python3 tests/report_test.py build/bin/golem [SCREENSHOT.png]

golem records the paper's Section 5.2 run with --world and writes its
report; headless Chromium loads the page inside a driver page that presses
the report's own buttons, and the test checks the DOM it leaves: the
number of steps, and the towers right after each recovery and at the end,
written out below by hand from the paper's trace and its Figures 3-5 (not
from golem's output). A screenshot of the step after the last recovery is
made and checked to be a picture, not a blank page. Where Chromium is
missing, the test says so and is skipped (exit 77).
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
GOLEM = os.path.abspath(sys.argv[1])
SCREENSHOT = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else None
SKIPPED = 77
failures = []

# The paper's run, tower by tower (bottom block first), where the paper
# shows it: the first step of each recovery plan (moveToTable(r2) both
# times), and the end, "rome" built.
STACKED = ["m1 n f", "o3 i2", "o1 i1"]  # the first disturbance: move(n,m1), move(f,n), move(i2,o3)
TOWERS_AFTER_RECOVERY = [
    # move(i1,o1) : move(r2,o2) covered every o; moveToTable(r2) uncovers o2
    sorted(STACKED + ["r1", "r2", "o2", "m2", "e1", "a1", "s1"]),
    # m2 is on e1; move(a1,o2) : move(r1,a1) : move(r2,r1) piled a1, r1, r2 on o2 (Figure 5)
    sorted(STACKED + ["e1 m2", "o2 a1 r1", "r2", "s1"]),
]
TOWERS_AT_END = sorted(STACKED + ["e1 m2 o2 r1", "r2", "a1", "s1"])


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED: " + what)


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def browse(browser, profile, *arguments):
    command = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
               "--user-data-dir=" + profile, "--no-first-run", "--hide-scrollbars", *arguments]
    return subprocess.run(command, capture_output=True, text=True, timeout=180)


DRIVER = """<!DOCTYPE html>
<html><body><iframe id="report" src="run.html" width="1200" height="800"></iframe><pre id="result"></pre>
<script>
document.getElementById("report").addEventListener("load", () => {
  const page = document.getElementById("report").contentDocument;
  const view = page.getElementById("view");
  const seen = () => ({
    frame: Number(view.dataset.frame), kind: view.dataset.kind, n: view.dataset.n ? Number(view.dataset.n) : null,
    by: view.dataset.by || null,
    towers: [...page.querySelectorAll("#drawings g.tower")].map(g => g.getAttribute("data-blocks")),
    moved: [...page.querySelectorAll("#drawings g.block.moved")].map(g => g.getAttribute("data-block")),
    title: page.getElementById("frame-title").textContent });
  const result = { steps: page.querySelectorAll("#timeline li.step").length,
                   summary: { ...page.getElementById("summary").dataset }, forward: [], back: null, first: null };
  result.forward.push(seen());
  const frames = Number(page.getElementById("slider").max);
  for (let i = 0; i < frames; i++) { page.getElementById("forward").click(); result.forward.push(seen()); }
  page.getElementById("forward").click();
  result.past_the_end = seen();
  page.getElementById("back").click();
  result.back = seen();
  page.getElementById("first").click();
  result.first = seen();
  document.getElementById("result").textContent = JSON.stringify(result);
});
</script></body></html>
"""


def png_pixels(path):
    """The RGB(A) rows of an 8-bit PNG, decoded with the standard library."""
    with open(path, "rb") as f:
        data = f.read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "the screenshot is a PNG")
    position, chunks, header = 8, [], None
    while position < len(data):
        length, kind = struct.unpack(">I4s", data[position:position + 8])
        body = data[position + 8:position + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            chunks.append(body)
        position += 12 + length
    width, height, depth, color = header[:4]
    check(depth == 8 and color in (2, 6), "an 8-bit RGB(A) screenshot")
    channels = 3 if color == 2 else 4
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    rows, previous, offset = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[offset], bytearray(raw[offset + 1:offset + 1 + stride])
        offset += 1 + stride
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def main():
    browser = chromium()
    if browser is None:
        print("SKIPPED: Chromium is not installed (apt-get install chromium): the report's browser test did not run")
        return SKIPPED
    work = tempfile.mkdtemp(prefix="golem-report-")
    try:
        return check_report(browser, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def check_report(browser, work):
    """The report of the paper's run, written and read in `work`."""
    trace = os.path.join(work, "run.jsonl")
    page = os.path.join(work, "run.html")
    subprocess.run([GOLEM, "run", "domains/blocks/blocks.pl", "--exo", "domains/blocks/paper-5.2.exo", "--trace", "jsonl",
                    "--world", "--trace-file", trace], cwd=ROOT, check=True)
    made = subprocess.run([GOLEM, "report", trace, "-o", page], cwd=ROOT, capture_output=True, text=True)
    check(made.returncode == 0, "golem report writes the page: " + made.stderr)
    with open(page, encoding="utf-8") as f:
        text = f.read()
    check(not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", text), "the page loads nothing from the network")

    events = [json.loads(line) for line in open(trace)]
    steps = [e for e in events if e["event"] == "step"]
    recoveries = [i for i, e in enumerate(events) if e["event"] == "recovery"]
    check(len(recoveries) == 2, "the paper's run recovers twice")
    # the step right after each recovery, by the trace (the plan's first action)
    after = [next(e["n"] for e in events[i:] if e["event"] == "step") for i in recoveries]

    with open(os.path.join(work, "driver.html"), "w") as f:
        f.write(DRIVER)
    profile = tempfile.mkdtemp(prefix="golem-chromium-")
    dumped = browse(browser, profile, "--dump-dom", "file://" + os.path.join(work, "driver.html"))
    match = re.search(r'<pre id="result">(.*?)</pre>', dumped.stdout, re.S)
    check(match is not None and match.group(1), "the driver page reports what it saw: " + dumped.stderr[-500:])
    if not match or not match.group(1):
        return 1
    seen = json.loads(match.group(1).replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&"))

    check(seen["steps"] == len(steps) == 12, "the timeline lists every step: %r" % seen["steps"])
    check(seen["summary"].get("recoveries") == "2" and seen["summary"].get("disturbances") == "3",
          "the summary counts 3 disturbances and 2 recoveries: %r" % seen["summary"])
    forward = seen["forward"]
    check([f["frame"] for f in forward] == list(range(len(forward))), "forward steps through every frame in order")
    check(forward[0]["kind"] == "start" and len(forward[0]["towers"]) == 14, "the start: 14 blocks on the table")
    for number, expected in zip(after, TOWERS_AFTER_RECOVERY):
        frame = next((f for f in forward if f["kind"] == "step" and f["n"] == number), None)
        check(frame is not None, "step %d has a frame" % number)
        if frame:
            check(frame["by"] == "recovery", "step %d is the recovery's" % number)
            check(sorted(frame["towers"]) == expected, "the towers at step %d: %r" % (number, frame["towers"]))
            check(frame["moved"] == ["r2"], "step %d highlights the block it moved: %r" % (number, frame["moved"]))
    check(forward[-1]["kind"] == "end" and sorted(forward[-1]["towers"]) == TOWERS_AT_END,
          "the end: rome built as e1, m2, o2, r1: %r" % forward[-1]["towers"])
    check(seen["past_the_end"]["frame"] == forward[-1]["frame"], "forward stops at the end")
    check(seen["back"]["frame"] == forward[-2]["frame"], "back goes one frame back")
    check(seen["first"]["frame"] == 0, "the first button goes to the start")

    shot = os.path.join(work, "report.png")
    browse(browser, profile, "--screenshot=" + shot, "--window-size=1100,620",
           "file://" + page + "#step=%d" % after[-1])
    check(os.path.exists(shot), "Chromium made a screenshot")
    if os.path.exists(shot):
        width, height, channels, rows = png_pixels(shot)
        pixels = {}
        for row in rows[::4]:
            for x in range(0, width * channels, channels * 4):
                colour = row[x:x + 3]
                pixels[colour] = pixels.get(colour, 0) + 1
        most = max(pixels.values()) / sum(pixels.values())
        check(len(pixels) > 20 and most < 0.9, "the screenshot is not blank: %d colours, the commonest %.0f%%"
              % (len(pixels), 100 * most))
        if SCREENSHOT:
            shutil.copyfile(shot, SCREENSHOT)
    shutil.rmtree(profile, ignore_errors=True)
    print("%d failed" % len(failures) if failures else "all passed")
    return 1 if failures else 0


sys.exit(main())
