"""What the live session's browser tests share: a copy of the shipped configs to edit, a `stride-sim --live`
process on 127.0.0.1 with its page's address, and the page opened in headless Chromium."""

import argparse
import glob
import os
import re
import shutil
import signal
import subprocess
import time


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def arguments(log_tool=False):
    """--sim, --root, --chromium (and --log-tool): what the live tests are run with."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--sim", required=True)
    if log_tool:
        parser.add_argument("--log-tool", required=True)
    parser.add_argument("--root", required=True)
    parser.add_argument("--chromium", default="chromium")
    return parser.parse_args()


def copy_configs(root, folder):
    """configs/*.xml and configs/scenarios/*.xml under folder/configs, the robot's paths made absolute (the
    tests edit the copies, never the shipped files); returns the copy's folder."""
    configs = os.path.join(folder, "configs")
    os.makedirs(os.path.join(configs, "scenarios"))
    robots = os.path.join(os.path.abspath(root), "robots") + "/"
    for path in glob.glob(os.path.join(root, "configs", "*.xml")):
        with open(path) as f:
            text = f.read().replace("../robots/", robots)
        with open(os.path.join(configs, os.path.basename(path)), "w") as f:
            f.write(text)
    for path in glob.glob(os.path.join(root, "configs", "scenarios", "*.xml")):
        shutil.copy(path, os.path.join(configs, "scenarios"))
    return configs


def write_scenario(configs, name, source, drop=None):
    """scenarios/<name>.xml from the copy of scenarios/<source>.xml without the lines that match `drop`."""
    with open(os.path.join(configs, "scenarios", source + ".xml")) as f:
        lines = [line for line in f if not (drop and re.search(drop, line))]
    path = os.path.join(configs, "scenarios", name + ".xml")
    with open(path, "w") as f:
        f.writelines(lines)
    return path


class LiveSim:
    """stride-sim SCENARIO --live … as a process; `url` is the page's address it printed."""

    def __init__(self, sim, scenario, out, *options):
        self.out = out
        self.log_path = out + ".stdout"
        os.makedirs(os.path.dirname(out), exist_ok=True)
        self.log = open(self.log_path, "w+")
        self.process = subprocess.Popen([sim, scenario, "--live", "--no-plots", "--out", out, *options],
                                        stdout=self.log, stderr=subprocess.STDOUT, text=True)
        self.url = self._wait_url()

    def _wait_url(self, timeout=60):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            found = re.search(r"(http://127\.0\.0\.1:\d+/\S*)", self.output())
            if found:
                return found.group(1)
            if self.process.poll() is not None:
                break
            time.sleep(0.1)
        raise AssertionError(f"stride-sim --live printed no address; it wrote:\n{self.output()[-3000:]}")

    def output(self):
        with open(self.log_path) as f:
            return f.read()

    def running(self):
        return self.process.poll() is None

    def stop(self):
        """SIGINT (the run ends after its cycle and writes its files); returns the exit status."""
        if self.running():
            self.process.send_signal(signal.SIGINT)
        try:
            return self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            return self.process.wait()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
        self.log.close()


def open_page(browser, url, timeout=60):
    """Opens the live page and waits until it has its first state; returns the page's state()."""
    browser.set_viewport(1280, 800)
    browser.open(url)
    ready = browser.wait_for("document.body && document.body.dataset.ready", timeout)
    if ready != "true":
        raise AssertionError(f"the live page did not start: {browser.evaluate('window.strideViewer && window.strideViewer.error')}")
    return browser.wait_for("window.strideViewer.state()", timeout)


def drag(browser, start, end, steps=12):
    """A left-button drag with the mouse from start to end (page pixels), as a user makes it."""
    browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=start[0], y=start[1])
    browser.call("Input.dispatchMouseEvent", type="mousePressed", x=start[0], y=start[1], button="left", clickCount=1)
    for i in range(1, steps + 1):
        x = start[0] + (end[0] - start[0]) * i / steps
        y = start[1] + (end[1] - start[1]) * i / steps
        browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=x, y=y, button="left", buttons=1)
        time.sleep(0.03)
    browser.call("Input.dispatchMouseEvent", type="mouseReleased", x=end[0], y=end[1], button="left", clickCount=1)


def log_rows(log_tool, run, folder):
    """The run's log.stlog as rows of floats (text columns as text), by `stride-log csv`."""
    import csv
    table = os.path.join(folder, os.path.basename(run) + ".csv")
    subprocess.run([log_tool, "csv", os.path.join(run, "log.stlog"), "-o", table], check=True)
    with open(table, newline="") as f:
        return [{k: (float(v) if v not in ("", None) and k not in ("status", "solver_status") else v) for k, v in row.items()}
                for row in csv.DictReader(f)]
