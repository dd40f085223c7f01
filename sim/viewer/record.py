#!/usr/bin/python3
"""Records the replay of one stride-sim run folder to an MP4 video (H.264, yuv420p) and exits.

Usage:  record.py RUN_DIR --record OUT.mp4 --bundle DIR --urdf FILE [--fps 30] [--speed 1]
                  [--from SECONDS] [--to SECONDS] [--size 1280x720] [--chromium chromium] [--ffmpeg ffmpeg]

The page (serve.py) is opened in headless Chromium in its recording layout (the 3D view and its text, no
plots or timeline) and stepped in simulated time, not wall time: frame k shows the run at
from + k · speed / fps, so the video is the same however slowly the machine renders. Each frame is a
screenshot piped to ffmpeg. The video is written under a temporary name beside OUT and renamed at the end;
the browser and ffmpeg are stopped on every exit (Ctrl-C, SIGTERM, an error).
"""

import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

import tqdm  # Debian python3-tqdm

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from chromium import Chromium  # noqa: E402
from serve import check_inputs, make_server  # noqa: E402


def fail(message):
    sys.exit(f"stride view --record: {message}")


def parse_size(text):
    found = re.fullmatch(r"(\d+)x(\d+)", text)
    if not found:
        raise argparse.ArgumentTypeError(f"'{text}': expected WIDTHxHEIGHT in pixels, e.g. 1280x720")
    width, height = int(found.group(1)), int(found.group(2))
    # H.264 in yuv420p halves the colour resolution both ways: odd sizes are refused by the encoder.
    if width < 16 or height < 16 or width % 2 or height % 2:
        raise argparse.ArgumentTypeError(f"'{text}': expected even width and height of at least 16 pixels")
    return width, height


def positive(text):
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"'{text}': expected a number > 0")
    return value


def parse_args():
    parser = argparse.ArgumentParser(prog="stride view --record", description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--record", required=True, metavar="OUT.mp4", help="the video to write")
    parser.add_argument("--bundle", required=True, help="the built page (build/viewer)")
    parser.add_argument("--urdf", required=True, help="the robot the run simulated")
    parser.add_argument("--fps", type=positive, default=30, help="frames per second of video (default 30)")
    parser.add_argument("--speed", type=positive, default=1, help="seconds of replay per second of video (default 1)")
    parser.add_argument("--from", dest="start", type=float, help="first instant [s] (default: the run's start)")
    parser.add_argument("--to", dest="stop", type=float, help="last instant [s] (default: the run's end)")
    parser.add_argument("--size", type=parse_size, default=(1280, 720), help="WIDTHxHEIGHT (default 1280x720)")
    parser.add_argument("--chromium", default="chromium", help="the browser (Debian chromium)")
    parser.add_argument("--ffmpeg", default="ffmpeg", help="the encoder (Debian ffmpeg)")
    return parser.parse_args()


def program(name, package):
    path = shutil.which(name)
    if not path:
        fail(f"{name}: not found (expected the program of Debian's {package} package; ./stride build installs it)")
    return path


def writable_target(out):
    """Exits unless OUT can be written: an existing folder, not itself a folder, writable."""
    folder = os.path.dirname(os.path.abspath(out))
    if os.path.isdir(out):
        fail(f"{out}: is a folder (expected the name of the video file to write)")
    if not os.path.isdir(folder):
        fail(f"{out}: folder {folder} does not exist (expected an existing folder to write the video in)")
    if not os.access(folder, os.W_OK):
        fail(f"{out}: folder {folder} is not writable (expected a folder this user may write in)")


def frame_times(span, args):
    """The replay instants of the frames: from + k · speed / fps, k = 0 … n − 1, within the run's span."""
    first, last = span
    start = first if args.start is None else args.start
    stop = last if args.stop is None else args.stop
    if not first <= start < stop <= last + 1e-9:
        fail(f"--from {start:g} --to {stop:g}: expected {first:g} <= from < to <= {last:g} (the run's time span)")
    count = round((stop - start) / args.speed * args.fps)
    if count < 1:
        fail(f"--from {start:g} --to {stop:g} at --fps {args.fps:g} --speed {args.speed:g}: not one frame")
    return [start + k * args.speed / args.fps for k in range(count)]


def temporary_beside(out):
    """A new hidden file in OUT's folder (the rename to OUT stays on one file system), permissions as usual."""
    handle, path = tempfile.mkstemp(prefix=f".{os.path.basename(out)}.", suffix=".part",
                                    dir=os.path.dirname(os.path.abspath(out)))
    os.close(handle)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(path, 0o666 & ~umask)  # not mkstemp's 0600
    return path


def encoder(ffmpeg, fps, path, log):
    """ffmpeg reading PNG frames on its standard input, writing H.264 in yuv420p (what players open) to path."""
    return subprocess.Popen(
        [ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "image2pipe", "-framerate", f"{fps:g}",
         "-c:v", "png", "-i", "-", "-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p",
         "-movflags", "+faststart", "-f", "mp4", path],
        stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=log, start_new_session=True)


def stop(process):
    if process.poll() is None:
        process.kill()
        process.wait()


def open_page(browser, url, size):
    browser.set_viewport(*size)
    browser.open(url + "?record=1")
    browser.wait_for("document.body && document.body.dataset.ready", timeout=60)
    error = browser.evaluate("window.strideViewer.error || null")
    if error:
        fail(f"the page could not show the run: {error}")
    return browser.evaluate("strideViewer.span")


def record(browser, times, ffmpeg_process):
    progress = tqdm.tqdm(total=len(times), unit="frame", file=sys.stderr, desc="recording", mininterval=1)
    with progress:
        for t in times:
            browser.evaluate(f"strideViewer.frame({t!r})")  # the row of t, drawn: the screenshot shows it
            ffmpeg_process.stdin.write(browser.screenshot())
            progress.update()


def main():
    args = parse_args()
    check_inputs(args.run_dir, args.bundle, args.urdf)
    writable_target(args.record)
    chromium = program(args.chromium, "chromium")
    ffmpeg = program(args.ffmpeg, "ffmpeg")
    server = make_server(args.run_dir, args.bundle, args.urdf)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    # SIGTERM and SIGHUP end the program as Ctrl-C does: through the clean-up below.
    for number in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(number, lambda received, _: sys.exit(128 + received))
    started = time.monotonic()
    partial = None
    try:
        partial = temporary_beside(args.record)
        with Chromium(chromium, *args.size) as browser:
            times = frame_times(open_page(browser, f"http://127.0.0.1:{server.server_port}/", args.size), args)
            with tempfile.TemporaryFile() as log:
                process = encoder(ffmpeg, args.fps, partial, log)
                try:
                    record(browser, times, process)
                    process.stdin.close()
                    process.wait()
                except BrokenPipeError:
                    process.wait()  # ffmpeg stopped reading: its own message says why (below)
                finally:
                    stop(process)
                if process.returncode != 0:
                    log.seek(0)
                    fail(f"ffmpeg exited with {process.returncode}: {log.read().decode(errors='replace')[-2000:]}")
        os.replace(partial, args.record)
    finally:
        if partial and os.path.exists(partial):
            os.remove(partial)
        server.shutdown()
    elapsed = time.monotonic() - started
    print(f"{args.record}: {len(times)} frames of {args.size[0]}x{args.size[1]} at {args.fps:g} fps, "
          f"{times[0]:.3f}-{times[-1]:.3f} s of the run, in {elapsed:.1f} s", file=sys.stderr)


if __name__ == "__main__":
    try:
        main()
    except KeyboardInterrupt:
        print("stride view --record: interrupted; no video written", file=sys.stderr)
        sys.exit(130)  # 128 + SIGINT, as a shell reports Ctrl-C
