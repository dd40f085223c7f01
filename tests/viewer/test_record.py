#!/usr/bin/python3
"""The replay recorder (sim/viewer/record.py) on a short run, checked with ffprobe and ffmpeg:

    - 1 s of replay at 30 frames per second is a video of exactly 30 frames, H.264 in yuv420p, of the size
      asked for; the first and the last frame show the robot (its blue) and differ where the robot is;
    - a missing run folder, a missing output folder and a missing browser each give an error naming what was
      expected, a non-zero exit and no file;
    - a recording stopped by SIGTERM exits non-zero, leaves no video (not even a partial one) and no browser
      or ffmpeg process of its own behind.

Usage: test_record.py --sim stride-sim --recorder record.py --bundle DIR --urdf FILE --scenario FILE
                      [--chromium chromium] [--ffmpeg ffmpeg] [--ffprobe ffprobe]
"""

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png import decode_png, robot_blue  # noqa: E402
from runs import simulate  # noqa: E402

WIDTH, HEIGHT, FPS = 480, 270, 30
FROM_S, TO_S = 0.2, 1.2


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def recorder(args, run, out, *extra):
    return [sys.executable, args.recorder, run, "--record", out, "--bundle", args.bundle, "--urdf", args.urdf,
            "--chromium", args.chromium, "--ffmpeg", args.ffmpeg, *extra]


def probe(args, video):
    result = subprocess.run([args.ffprobe, "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                             "stream=codec_name,pix_fmt,width,height,nb_read_frames,avg_frame_rate", "-of", "json",
                             video], capture_output=True, text=True, check=True)
    return json.loads(result.stdout)["streams"][0]


def frame(args, video, index, folder):
    path = os.path.join(folder, f"frame{index}.png")
    subprocess.run([args.ffmpeg, "-v", "error", "-y", "-i", video, "-vf", f"select=eq(n\\,{index})", "-frames:v", "1",
                    "-pix_fmt", "rgb24", path], check=True)
    with open(path, "rb") as f:
        return decode_png(f.read())


def check_video(args, run, folder):
    video = os.path.join(folder, "run.mp4")
    started = time.monotonic()
    result = subprocess.run(recorder(args, run, video, "--fps", str(FPS), "--from", str(FROM_S), "--to", str(TO_S),
                                     "--size", f"{WIDTH}x{HEIGHT}"), capture_output=True, text=True)
    check(result.returncode == 0, f"record.py exited with {result.returncode}:\n{result.stderr[-2000:]}")
    check("100%" in result.stderr, f"no progress to 100 % on stderr:\n{result.stderr[-2000:]}")
    stream = probe(args, video)
    frames = round((TO_S - FROM_S) * FPS)
    check(stream["codec_name"] == "h264" and stream["pix_fmt"] == "yuv420p", f"stream {stream}: expected h264, yuv420p")
    check((stream["width"], stream["height"]) == (WIDTH, HEIGHT), f"stream {stream}: expected {WIDTH}x{HEIGHT}")
    check(int(stream["nb_read_frames"]) == frames, f"{stream['nb_read_frames']} frames, expected {frames}")
    check(stream["avg_frame_rate"] == f"{FPS}/1", f"frame rate {stream['avg_frame_rate']}, expected {FPS}/1")
    print(f"video: {frames} frames of {WIDTH}x{HEIGHT}, h264 yuv420p at {FPS} fps, in {time.monotonic() - started:.1f} s")
    first, last = frame(args, video, 0, folder), frame(args, video, frames - 1, folder)
    blues = []
    for name, (width, height, pixels) in (("first", first), ("last", last)):
        blue = {(x, y) for y in range(height) for x in range(width) if robot_blue(pixels[y][x])}
        check(len(blue) > 0.01 * width * height, f"the {name} frame has {len(blue)} pixels of the robot's blue "
              f"of {width * height} (expected more than 1 %)")
        blues.append(blue)
    moved = len(blues[0] ^ blues[1])
    check(moved > 0.05 * len(blues[0]), f"the robot's blue pixels of the first and the last frame differ in {moved} "
          f"of {len(blues[0])} (expected more than 5 %: the robot walks)")
    print(f"frames: robot blue in {len(blues[0])} and {len(blues[1])} pixels, {moved} differ from first to last")


def check_refused(args, run, folder):
    """Each bad input: an error that names it, a non-zero exit, and nothing written."""
    video = os.path.join(folder, "bad", "out.mp4")
    os.makedirs(os.path.dirname(video))
    cases = [
        ("a missing run folder", recorder(args, os.path.join(folder, "no-run"), video), "no-run/log.stlog: no such file"),
        ("a missing output folder", recorder(args, run, os.path.join(folder, "none", "out.mp4")), "does not exist"),
        ("a missing browser", recorder(args, run, video, "--chromium", os.path.join(folder, "no-chromium")),
         "no-chromium: not found (expected the program of Debian's chromium package"),
    ]
    for what, command, expected in cases:
        result = subprocess.run(command, capture_output=True, text=True)
        check(result.returncode != 0, f"{what}: exit code 0")
        check(expected in result.stderr, f"{what}: stderr {result.stderr!r} lacks {expected!r}")
        check(os.listdir(os.path.dirname(video)) == [], f"{what}: left {os.listdir(os.path.dirname(video))}")
        check(not os.path.exists(os.path.join(folder, "none")), f"{what}: created the output folder")
    print(f"refused: {', '.join(what for what, _, _ in cases)}")


def stat(pid):
    """(state, parent) of a process, None when it is gone: /proc/PID/stat after the name in parentheses."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return fields[0], int(fields[1])
    except (OSError, ValueError, IndexError):
        return None


def descendants(pid):
    children = {}
    for entry in os.listdir("/proc"):
        found = stat(entry) if entry.isdigit() else None
        if found:
            children.setdefault(found[1], []).append(int(entry))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def check_interrupted(args, run, folder):
    """SIGTERM once frames are being written: no video, no partial file, no process of the recorder's left."""
    out = os.path.join(folder, "stopped")
    os.makedirs(out)
    process = subprocess.Popen(recorder(args, run, os.path.join(out, "run.mp4"), "--size", f"{WIDTH}x{HEIGHT}"),
                               stderr=subprocess.PIPE, text=True)
    seen = ""
    while "recording:" not in seen and process.poll() is None:
        seen += process.stderr.read(1)
    helpers = descendants(process.pid)
    check(process.poll() is None and len(helpers) >= 2, f"the recorder ran no browser and ffmpeg: {seen!r}")
    process.send_signal(signal.SIGTERM)
    code = process.wait(timeout=30)
    check(code != 0, "stopped by SIGTERM, the recorder exited with 0")
    check(os.listdir(out) == [], f"stopped by SIGTERM, the recorder left {os.listdir(out)}")
    time.sleep(0.5)
    alive = [pid for pid in helpers if stat(pid) and stat(pid)[0] != "Z"]  # a zombie has ended
    check(not alive, f"stopped by SIGTERM, the recorder left processes {alive} running")
    print(f"SIGTERM: exit {code}, no file, its {len(helpers)} helper processes gone")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for option in ("--sim", "--recorder", "--bundle", "--urdf", "--scenario"):
        parser.add_argument(option, required=True)
    parser.add_argument("--chromium", default="chromium")
    parser.add_argument("--ffmpeg", default="ffmpeg")
    parser.add_argument("--ffprobe", default="ffprobe")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="stride-record-test-") as folder:
        run = simulate(args.sim, args.scenario, folder, TO_S + 0.05)
        check_refused(args, run, folder)
        check_video(args, run, folder)
        check_interrupted(args, run, folder)
    print("viewer record: all checks passed")


if __name__ == "__main__":
    main()
