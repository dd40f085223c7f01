#!/usr/bin/python3
"""The replay viewer in a real browser: a short run recorded by stride-sim, served by sim/viewer/serve.py,
opened in headless Chromium.

    - the page loads the run and says it is ready, with the log's number of rows; every column of rows on
      both sides of chunk boundaries and of the last row, as the page decoded it, is the CSV's;
    - the robot is drawn: the 3D view with the robot differs from the view without it in a region of
      robot size, and holds the robot's blue;
    - scrubbing (the timeline's slider, and seek(t)) sets the joint angles and the base pose logged at t,
      read back from the page's robot model, against `stride-log csv` of the same run;
    - the plots hold the logged values at the cursor, and a click on a plot moves the replay to the time
      under the pointer; opened at a time (?t=), every plot's legend and time line show it at once;
    - the log's collision pairs hold each pair's closest points at the pair's distance, and the page draws
      exactly the pairs closer than their term's influence distance, each as a segment between the logged
      closest points, and lists them;
    - the drawing quality: on this machine's software renderer the page draws 'fast' (no multisampling,
      coarser primitives: fewer than half the triangles of 'high'), ?quality=high draws the robot over the
      same pixels, and ?quality= with another value fails naming the choices;
    - the robot is posed with the logged angles where they pass the URDF's limits (every limit narrowed).

Usage: test_replay.py --sim stride-sim --log-tool stride-log --serve serve.py --bundle DIR --urdf FILE
                      --scenario FILE [--chromium chromium]
"""

import argparse
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(HERE, "..", "..", "sim", "viewer")]
from chromium import Chromium  # noqa: E402
from png import decode_png, robot_blue  # noqa: E402
from runs import simulate  # noqa: E402

DURATION_S = "1.5"
TOLERANCE = 1e-8  # the CSV keeps 9 significant digits
FIXED_DIGITS = 5e-7  # and 6 decimals of the `fixed` columns: time and the ms_* durations
WIDTH, HEIGHT = 1100, 700


def record_run(args, folder):
    run = simulate(args.sim, args.scenario, folder, DURATION_S)
    table = os.path.join(folder, "log.csv")
    subprocess.run([args.log_tool, "csv", os.path.join(run, "log.stlog"), "-o", table], check=True)
    with open(table, newline="") as f:
        rows = [{k: float(v) if v not in ("", None) and k not in ("status", "solver_status") else v
                 for k, v in row.items()} for row in csv.DictReader(f)]
    return run, rows


class Server:
    def __init__(self, args, run, urdf=None):
        self.process = subprocess.Popen([sys.executable, args.serve, run, "--bundle", args.bundle,
                                         "--urdf", urdf or args.urdf], stdout=subprocess.PIPE, text=True)
        line = self.process.stdout.readline()
        self.url = line[line.index("http://"):].split()[0] if "http://" in line else None
        if not self.url:
            raise RuntimeError(f"serve.py printed no URL: {line!r}")

    def stop(self):
        self.process.terminate()
        self.process.wait(timeout=10)


def close(a, b, column=""):
    fixed = column == "time" or column.startswith("ms_")
    return abs(a - b) <= (FIXED_DIGITS if fixed else TOLERANCE * max(1.0, abs(b)))


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def row_at(rows, t):
    return max((r for r in rows if r["time"] <= t + 1e-9), key=lambda r: r["time"])


def view_pixels(browser):
    box = browser.evaluate("(() => { const r = document.getElementById('view').getBoundingClientRect();"
                           " return {x: r.x, y: r.y, width: r.width, height: r.height}; })()")
    browser.next_frames()
    width, height, pixels = decode_png(browser.screenshot(box))
    return width, height, pixels


def check_decoded_rows(browser, rows):
    """The page's reading of log.stlog against stride-log csv, on rows either side of the 0.5 s chunks."""
    for r in (0, 99, 100, 201, len(rows) - 1):
        decoded = browser.evaluate(f"strideViewer.logRow({r})")
        check(decoded.keys() == rows[r].keys(), f"row {r}: the page has columns {sorted(decoded.keys() ^ rows[r].keys())} "
              "that stride-log csv has not, or the other way round")
        for column, value in decoded.items():
            logged = rows[r][column]
            if isinstance(logged, str):
                check(value == logged, f"row {r}: {column} = {value!r} in the page, {logged!r} logged")
            elif value is None:  # NaN or ±∞, which JSON cannot carry
                check(not math.isfinite(logged), f"row {r}: {column} is not finite in the page, {logged} logged")
            else:
                check(close(value, logged, column), f"row {r}: {column} = {value} in the page, {logged} logged")
    print(f"log read by the page: {len(rows[0])} columns equal to stride-log csv on 5 rows")


def check_robot_drawn(browser):
    drawn = robot_pixels(browser)
    width, height, changed = drawn["width"], drawn["height"], drawn["changed"]
    check(len(changed) > 0.01 * width * height,
          f"the robot changes {len(changed)} of {width * height} pixels of the 3D view (expected more than 1 %)")
    ys = [y for _, y in changed]
    check(max(ys) - min(ys) > 0.25 * height,
          f"the robot spans {max(ys) - min(ys)} of {height} pixel rows (expected more than a quarter)")
    blue = sum(1 for x, y in changed if robot_blue(drawn["pixels"][y][x]))
    check(blue > 0.05 * len(changed), f"{blue} of the robot's {len(changed)} pixels are its blue (expected > 5 %)")
    print(f"robot drawn: {len(changed)} pixels changed of {width * height}, rows {min(ys)}..{max(ys)}, {blue} blue")


def robot_pixels(browser):
    """The 3D view at t = 0.5 s: its pixels, those the robot changes, and the triangles of that frame."""
    browser.evaluate("strideViewer.seek(0.5)")
    width, height, with_robot = view_pixels(browser)
    drawn = browser.evaluate("strideViewer.drawn()")
    browser.evaluate("strideViewer.setVisible('robot', false)")
    _, _, without_robot = view_pixels(browser)
    browser.evaluate("strideViewer.setVisible('robot', true)")
    changed = {(x, y) for y in range(height) for x in range(width)
               if sum(abs(a - b) for a, b in zip(with_robot[y][x], without_robot[y][x])) > 40}
    return {"width": width, "height": height, "pixels": with_robot, "changed": changed, "triangles": drawn["triangles"]}


def check_angles_beyond_limits(args, run, rows, folder, browser):
    """The page poses the robot with the logged angles even where they pass the URDF's limits (a simulated
    joint may, a little; the URDF loader would clamp them): here every limit narrowed to ±1 mrad."""
    with open(args.urdf) as f:
        text = f.read()
    narrow = re.sub(r'<limit lower="[^"]*" upper="[^"]*"', '<limit lower="-0.001" upper="0.001"', text)
    check(narrow.count('lower="-0.001"') > 20, "the test could not narrow the URDF's joint limits")
    urdf = os.path.join(folder, "narrow.urdf")
    with open(urdf, "w") as f:
        f.write(narrow)
    server = Server(args, run, urdf)
    try:
        browser.open(server.url)
        browser.wait_for("document.body && document.body.dataset.ready", timeout=40)
        browser.evaluate("strideViewer.seek(1.2)")
        check_pose(browser, rows, 1.2, "seek(1.2) with every URDF limit at ±1 mrad")
    finally:
        server.stop()
    print("angles beyond the URDF's limits: drawn as logged")


def check_opened_at(browser, url, rows):
    """Opened at ?t=0.777 and left alone, every plot shows that row: its time in the legend, and its time line
    drawn (before any row change or pointer move; the legends were empty until one)."""
    browser.open(url + "?t=0.777")
    browser.wait_for("document.body && document.body.dataset.ready", timeout=40)
    browser.next_frames(2)
    shown = browser.evaluate("[...document.querySelectorAll('#plots .uplot')].map((p) => ["
                             " p.querySelector('.u-legend .u-value').textContent,"
                             " getComputedStyle(p.querySelector('.time-cursor')).display])")
    expected = f"{row_at(rows, 0.777)['time']:.3f}"
    check(len(shown) >= 4 and all(value == expected and line == "block" for value, line in shown),
          f"opened at 0.777 s the plots show {shown} (expected the time {expected} and the time line in each)")
    print(f"opened at 0.777 s: {len(shown)} plots show row {expected} s")


def check_quality(browser, url):
    face = browser.evaluate("({renderer: strideViewer.renderer, quality: strideViewer.quality})")
    check("SwiftShader" in face["renderer"] and face["quality"] == "fast",
          f"on the software renderer the page draws {face} (expected quality 'fast' on SwiftShader)")
    fast = robot_pixels(browser)
    browser.open(url + "?quality=high")
    browser.wait_for("document.body && document.body.dataset.ready", timeout=40)
    check(browser.evaluate("strideViewer.quality") == "high", "?quality=high did not draw 'high'")
    high = robot_pixels(browser)
    check(fast["triangles"] < 0.5 * high["triangles"],
          f"'fast' drew {fast['triangles']} triangles, 'high' {high['triangles']} (expected fewer than half)")
    shared = len(fast["changed"] & high["changed"]) / len(fast["changed"] | high["changed"])
    check(shared > 0.9, f"'fast' and 'high' draw the robot over different pixels ({shared:.1%} shared)")
    browser.open(url + "?quality=ultra")
    browser.wait_for("document.body && document.body.dataset.ready", timeout=40)
    text = browser.evaluate("document.getElementById('error').textContent")
    check("?quality=ultra" in text and "high, fast" in text, f"?quality=ultra shows {text!r}")
    print(f"quality: 'fast' on {face['renderer']!r}, {fast['triangles']} triangles against {high['triangles']} of 'high', "
          f"{shared:.1%} of the robot's pixels shared")


def check_pose(browser, rows, t, how):
    state = browser.evaluate("strideViewer.state()")
    expected = row_at(rows, t)
    check(close(state["time"], expected["time"], "time"), f"{how}: the page is at t = {state['time']}, expected {expected['time']}")
    joints = state["joints"]
    check(len(joints) == sum(1 for k in expected if k.startswith("q_") and not k.startswith("q_base_")),
          f"{how}: the page poses {len(joints)} joints")
    for name, angle in joints.items():
        check(close(angle, expected[f"q_{name}"]), f"{how}: {name} = {angle} in the page, {expected[f'q_{name}']} logged at t = {t}")
    for value, column in zip(state["base"], ["x", "y", "z", "qx", "qy", "qz", "qw"]):
        check(close(value, expected[f"q_base_{column}"]), f"{how}: base {column} = {value}, logged {expected[f'q_base_{column}']}")
    return state, expected


def check_plots(browser, expected):
    plots = browser.evaluate("strideViewer.plotValues()")
    check(len(plots) >= 4, f"{len(plots)} plots (expected at least 4)")
    compared = 0
    for title, series in plots.items():
        for column, value in series.items():
            logged = expected[column]
            if "log₁₀" in title:  # the plot draws the decimal logarithm, zeros not at all
                logged = math.log10(logged) if logged > 0 else None
            if value is None:
                check(logged is None or math.isnan(logged), f"plot '{title}': {column} not drawn, logged {logged}")
            else:
                check(logged is not None and close(value, logged, column), f"plot '{title}': {column} = {value}, logged {logged}")
            compared += 1
    print(f"plots: {compared} series values equal to the log at t = {expected['time']}")


def logged_pairs(row):
    """(term, pair) -> (distance, point a, point b, influence) of every pair a collision term logged in a row."""
    pairs = {}
    for column, d in row.items():
        found = re.fullmatch(r"(.+)\.distance_(.+)", column)
        if not found or f"{found.group(1)}.zone_influence" not in row:
            continue
        term, pair = found.groups()
        point = [[row[f"{term}.witness_{side}_{pair}_{k}"] for k in "xyz"] for side in "ab"]
        pairs[(term, pair)] = (d, *point, row[f"{term}.zone_influence"])
    return pairs


def check_pairs(browser, rows, t):
    """At t: the pairs the page draws and lists are the logged pairs in danger, their segments the logged points."""
    browser.evaluate(f"strideViewer.seek({t})")
    browser.next_frames()
    logged = logged_pairs(row_at(rows, t))
    check(logged, "the log has no collision pair (expected the signals distance, witness_a, witness_b and zone of "
          "the scenario's collision terms)")
    for (term, pair), (d, a, b, _) in logged.items():
        if math.isfinite(d):  # the closest points are the distance apart
            check(abs(math.dist(a, b) - abs(d)) < 1e-7, f"{term} {pair}: points {a}, {b} are {math.dist(a, b)} apart, d = {d}")
    expected = {key for key, (d, _, _, influence) in logged.items() if d < influence}
    drawn = {(p["term"], p["pair"]): p for p in browser.evaluate("strideViewer.pairsInDanger()")}
    check(expected, f"no pair in danger at t = {t} s (the test needs one)")
    check(drawn.keys() == expected, f"t = {t} s: the page draws {sorted(drawn)}, the log has {sorted(expected)} in danger")
    for key, shown in drawn.items():
        d, a, b, _ = logged[key]
        check(close(shown["distance"], d), f"{key}: distance {shown['distance']} in the page, {d} logged")
        for drawn_end, logged_end in ((shown["a"], a), (shown["b"], b)):  # the segment is float32
            check(math.dist(drawn_end, logged_end) < 1e-6, f"{key}: the segment ends at {drawn_end}, logged {logged_end}")
    listed = browser.evaluate("document.getElementById('pairs').textContent")
    closest = min(drawn.values(), key=lambda p: p["distance"])
    check(closest["pair"] in listed and closest["label"], f"the closest pair {closest['pair']} is not named: {listed!r}")
    print(f"pairs at t = {t} s: {len(drawn)} in danger, segments at the logged points, closest {closest['pair']} "
          f"({closest['distance'] * 100:.1f} cm)")


def check_plot_click(browser, rows):
    target = browser.evaluate("""(() => { const over = document.querySelector('#plots .u-over');
        const r = over.getBoundingClientRect(); return {x: r.x + 0.75 * r.width, y: r.y + r.height / 2}; })()""")
    before = browser.evaluate("strideViewer.state().time")
    browser.click(target["x"], target["y"])
    after = browser.evaluate("strideViewer.state().time")
    end = rows[-1]["time"]
    check(abs(after - 0.75 * end) < 0.05 * end, f"a click at 3/4 of the plot moved the replay from {before} to {after} s "
          f"(expected about {0.75 * end:.3f} s)")
    check_pose(browser, rows, after, "after a click on a plot")
    print(f"click on a plot: t {before} -> {after} s")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for option in ("--sim", "--log-tool", "--serve", "--bundle", "--urdf", "--scenario"):
        parser.add_argument(option, required=True)
    parser.add_argument("--chromium", default="chromium")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="stride-viewer-test-") as folder:
        run, rows = record_run(args, folder)
        server = Server(args, run)
        try:
            with Chromium(args.chromium, WIDTH, HEIGHT) as browser:
                browser.open(server.url)
                browser.wait_for("document.body && document.body.dataset.ready", timeout=40)
                error = browser.evaluate("window.strideViewer.error || null")
                check(error is None, f"the page failed: {error}")
                loaded = browser.evaluate("({rows: strideViewer.rows, ms: strideViewer.loadMs})")
                check(loaded["rows"] == len(rows), f"the page read {loaded['rows']} rows, stride-log {len(rows)}")
                check(not browser.exceptions, f"the page threw: {browser.exceptions}")
                print(f"loaded {loaded['rows']} rows in {loaded['ms']:.0f} ms")
                check_decoded_rows(browser, rows)
                check_robot_drawn(browser)
                # The slider, as a user drags it: to the row of t = 0.777 s.
                row = max(i for i, r in enumerate(rows) if r["time"] <= 0.777)
                browser.evaluate(f"(() => {{ const s = document.querySelector('#timeline input');"
                                 f" s.value = '{row}'; s.dispatchEvent(new Event('input')); }})()")
                check_pose(browser, rows, 0.777, "slider at 0.777 s")
                for t in (0.3, 1.2):
                    browser.evaluate(f"strideViewer.seek({t})")
                    _, expected = check_pose(browser, rows, t, f"seek({t})")
                    check_plots(browser, expected)
                print("scrubbing: joint angles and base pose equal to the log at 0.777, 0.3 and 1.2 s")
                check_plot_click(browser, rows)
                for t in (0.5, 1.4):
                    check_pairs(browser, rows, t)
                check(not browser.exceptions, f"the page threw: {browser.exceptions}")
                check_opened_at(browser, server.url, rows)
                check_quality(browser, server.url)
                check_angles_beyond_limits(args, run, rows, folder, browser)
        finally:
            server.stop()
    print("viewer replay: all checks passed")


if __name__ == "__main__":
    main()
