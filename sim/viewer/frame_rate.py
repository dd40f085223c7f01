#!/usr/bin/python3
"""Measures how smoothly the replay page of one stride-sim run folder draws, in headless Chromium, and exits.

Usage:  frame_rate.py RUN_DIR --frame-rate --bundle DIR --urdf FILE [--seconds 5] [--size 1280x800]
                      [--quality high|fast] [--chromium chromium]

Opens the page (served as `./stride view` serves it), reports the time it took to be ready, the renderer
and the drawing quality it chose (quality.js), then for the run paused and playing at 1x: animation frames
per second over --seconds, and per frame the CPU time of each of the browser's processes (the page's script
runs in the renderer, WebGL in the GPU process: with no GPU, SwiftShader draws there). Frames per second
depend on what else the machine runs; a process's CPU time per frame does much less — a frame is drawn at
the screen's rate when every process needs less than its period (16.7 ms at 60 Hz).
"""

import argparse
import glob
import os
import platform
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from chromium import Chromium  # noqa: E402
from serve import check_inputs, make_server  # noqa: E402

TICKS = os.sysconf("SC_CLK_TCK")
COUNT_FRAMES = "window.strideFrames = 0; (function count() { window.strideFrames++; requestAnimationFrame(count); })()"


def fail(message):
    sys.exit(f"stride view --frame-rate: {message}")


def parse_args():
    def size(text):
        w, _, h = text.partition("x")
        if not (w.isdigit() and h.isdigit() and int(w) >= 16 and int(h) >= 16):
            raise argparse.ArgumentTypeError(f"'{text}': expected WIDTHxHEIGHT in pixels, e.g. 1280x800")
        return int(w), int(h)

    def seconds(text):
        value = float(text)
        if not value >= 1:
            raise argparse.ArgumentTypeError(f"'{text}': expected at least 1 s")
        return value

    parser = argparse.ArgumentParser(prog="stride view --frame-rate", description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--frame-rate", action="store_true", required=True, help="measure, then exit")
    parser.add_argument("--bundle", required=True, help="the built page (build/viewer)")
    parser.add_argument("--urdf", required=True, help="the robot the run simulated")
    parser.add_argument("--seconds", type=seconds, default=5, help="length of each measurement (default 5)")
    parser.add_argument("--size", type=size, default=(1280, 800), help="WIDTHxHEIGHT of the window (default 1280x800)")
    parser.add_argument("--quality", choices=("high", "fast"), help="the page's drawing quality (default: its own choice)")
    parser.add_argument("--chromium", default="chromium", help="the browser (Debian chromium)")
    return parser.parse_args()


def process_kind(pid):
    """'browser', 'renderer', 'gpu-process', … from Chromium's --type= argument."""
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            arguments = f.read().replace(b"\0", b" ").split()  # children rewrite theirs as one string
    except OSError:
        return None
    kinds = [a.split(b"=", 1)[1].decode() for a in arguments if a.startswith(b"--type=")]
    return kinds[0] if kinds else "browser"


def cpu_seconds(group):
    """CPU time (user + system, seconds) of every process of the process group, summed per kind."""
    total = {}
    for stat in glob.glob("/proc/[0-9]*/stat"):
        try:
            with open(stat) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue  # ended meanwhile
        if int(fields[2]) != group:
            continue
        kind = process_kind(stat.split("/")[2])
        if kind:
            total[kind] = total.get(kind, 0.0) + (int(fields[11]) + int(fields[12])) / TICKS
    return total


def measure(browser, group, seconds):
    """Frames per second over `seconds`, and each process kind's CPU milliseconds per frame."""
    cpu0, frames0, t0 = cpu_seconds(group), browser.evaluate("window.strideFrames"), time.monotonic()
    time.sleep(seconds)
    cpu1, frames1, t1 = cpu_seconds(group), browser.evaluate("window.strideFrames"), time.monotonic()
    frames = max(frames1 - frames0, 1)
    per_frame = {k: 1000 * (cpu1[k] - cpu0.get(k, 0.0)) / frames for k in cpu1}
    return frames / (t1 - t0), per_frame


def machine():
    model = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")),
                 platform.processor())
    return f"{model}, {os.cpu_count()} cores, load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}"


def main():
    args = parse_args()
    check_inputs(args.run_dir, args.bundle, args.urdf)
    server = make_server(args.run_dir, args.bundle, args.urdf)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    query = f"?quality={args.quality}" if args.quality else ""
    try:
        with Chromium(args.chromium, *args.size) as browser:
            browser.open(f"http://127.0.0.1:{server.server_port}/{query}")
            browser.wait_for("document.body && document.body.dataset.ready", timeout=60)
            error = browser.evaluate("window.strideViewer.error || null")
            if error:
                fail(f"the page could not show the run: {error}")
            page = browser.evaluate("({ms: strideViewer.loadMs, rows: strideViewer.rows, span: strideViewer.span,"
                                    " renderer: strideViewer.renderer, quality: strideViewer.quality})")
            span = page["span"][1] - page["span"][0]
            if span < args.seconds + 1:
                fail(f"the run lasts {span:.2f} s: too short to play for --seconds {args.seconds:g} (and 1 s to settle)")
            print(f"machine: {machine()}")
            print(f"page: {page['rows']} rows ({span:.1f} s) ready in {page['ms']:.0f} ms; quality {page['quality']} "
                  f"on {page['renderer']}; window {args.size[0]}x{args.size[1]}")
            browser.evaluate(COUNT_FRAMES)
            group = os.getpgid(browser.process.pid)
            for state, action in (("paused", None), ("playing 1x", "strideViewer.play(1)")):
                if action:
                    browser.evaluate(action)
                time.sleep(1)  # settled
                fps, per_frame = measure(browser, group, args.seconds)
                busiest = sorted(per_frame.items(), key=lambda kv: -kv[1])
                print(f"{state}: {fps:.1f} frames/s; CPU per frame: "
                      + ", ".join(f"{kind} {ms:.1f} ms" for kind, ms in busiest if ms >= 0.05))
    finally:
        server.shutdown()


if __name__ == "__main__":
    try:
        main()
    except KeyboardInterrupt:
        sys.exit(130)
