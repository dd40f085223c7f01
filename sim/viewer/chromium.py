"""Headless Chromium driven over the DevTools protocol: open a page, evaluate JavaScript, take screenshots.
The viewer's recorder (record.py) and its browser tests (tests/viewer) drive the page through it.

    with Chromium(width=1200, height=760) as browser:
        browser.open("http://127.0.0.1:8000/")
        browser.wait_for("window.strideViewer && window.strideViewer.ready", timeout=30)
        png = browser.screenshot(clip)
"""

import base64
import json
import os
import re
import signal
import subprocess
import tempfile
import time
import urllib.request

import websocket  # Debian python3-websocket

# Software WebGL (no GPU on the machine), and none of the browser's own network traffic.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", "--hide-scrollbars", "--remote-debugging-port=0"]


class BrowserError(RuntimeError):
    pass


class Chromium:
    def __init__(self, executable="chromium", width=1280, height=800):
        self.executable = executable
        self.size = (width, height)
        self.process = None
        self.next_id = 0
        self.exceptions = []  # what the page threw and did not catch, as DevTools describes it

    def __enter__(self):
        self.folder = tempfile.TemporaryDirectory(prefix="stride-chromium-")
        stderr_path = os.path.join(self.folder.name, "stderr.txt")
        with open(stderr_path, "wb") as stderr:
            self.process = subprocess.Popen(
                [self.executable, *FLAGS, f"--user-data-dir={self.folder.name}/profile",
                 f"--window-size={self.size[0]},{self.size[1]}", "about:blank"],
                stdout=subprocess.DEVNULL, stderr=stderr, start_new_session=True)
        try:
            port = self._devtools_port(stderr_path)
            pages = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10))
            page = next(p for p in pages if p["type"] == "page")
            self.socket = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=60, suppress_origin=True)
        except BaseException:
            self.__exit__()  # a browser that never answered is stopped all the same
            raise
        return self

    def __exit__(self, *exc):
        if self.process and self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGTERM)  # the browser and the helpers it started
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
        self.folder.cleanup()

    def _devtools_port(self, stderr_path, timeout=30):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with open(stderr_path, encoding="utf-8", errors="replace") as f:
                found = re.search(r"DevTools listening on ws://127\.0\.0\.1:(\d+)/", f.read())
            if found:
                return int(found.group(1))
            if self.process.poll() is not None:
                break
            time.sleep(0.1)
        with open(stderr_path, encoding="utf-8", errors="replace") as f:
            raise BrowserError(f"{self.executable} did not open its DevTools port; it wrote:\n{f.read()[-2000:]}")

    def call(self, method, **params):
        self.next_id += 1
        self.socket.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get("method") == "Runtime.exceptionThrown":
                details = message["params"]["exceptionDetails"]
                self.exceptions.append(details.get("exception", {}).get("description") or details.get("text"))
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise BrowserError(f"{method}: {message['error']}")
                return message["result"]

    def open(self, url):
        self.call("Page.enable")
        self.call("Runtime.enable")
        self.call("Page.navigate", url=url)

    def evaluate(self, expression):
        """The value of a JavaScript expression (a promise is awaited), as JSON."""
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            raise BrowserError(f"{expression}: {result['exceptionDetails'].get('exception', {}).get('description')}")
        return result["result"].get("value")

    def wait_for(self, expression, timeout=30):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.1)
        raise BrowserError(f"waited {timeout} s for {expression}")

    def next_frames(self, count=2):
        """Returns once the page has drawn `count` more animation frames."""
        self.evaluate("new Promise((done) => { let n = %d; const f = () => (--n ? requestAnimationFrame(f) : done(true));"
                      " requestAnimationFrame(f); })" % count)

    def set_viewport(self, width, height):
        """The page's viewport in CSS pixels, one device pixel each (a screenshot is then width × height)."""
        self.call("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=False)

    def screenshot(self, clip=None):
        """PNG bytes of the page's rectangle clip = {x, y, width, height} (CSS pixels), or of the viewport."""
        params = {"clip": {**clip, "scale": 1}} if clip else {}
        # optimizeForSpeed: a larger PNG, encoded in about half the time (a recording's frames are many).
        return base64.b64decode(self.call("Page.captureScreenshot", format="png", optimizeForSpeed=True, **params)["data"])

    def click(self, x, y):
        for kind in ("mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left", clickCount=1)
