#!/usr/bin/python3
"""Serves the replay viewer of one stride-sim run folder on localhost and prints its URL.

Usage:  serve.py RUN_DIR --bundle DIR --urdf FILE [--port N] [--host ADDRESS]

The page (DIR: index.html, viewer.js, viewer.css, built by the `stride_viewer` target), the run's files
(log.stlog, summary.json, footsteps_plan.csv) under /run/, the robot's URDF and its folder under /robot/.
No display is needed: open the URL in a browser, on another machine through an SSH tunnel
(ssh -L PORT:127.0.0.1:PORT host).
"""

import argparse
import http.server
import json
import os
import sys
import urllib.parse

RUN_FILES = ("log.stlog", "summary.json", "footsteps_plan.csv")
TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8", ".css": "text/css",
         ".json": "application/json", ".csv": "text/csv", ".urdf": "application/xml", ".stlog": "application/octet-stream"}


def inside(folder, relative):
    """folder/relative if it stays inside folder, else None."""
    path = os.path.realpath(os.path.join(folder, relative))
    return path if path.startswith(os.path.realpath(folder) + os.sep) else None


def make_handler(run_dir, bundle, urdf):
    robot_dir = os.path.dirname(urdf)
    config = json.dumps({"run": os.path.basename(os.path.normpath(run_dir)),
                         "urdf": "robot/" + os.path.basename(urdf)}).encode()

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self):
            path = urllib.parse.urlparse(self.path).path
            if path == "/config.json":
                return self.send(200, "application/json", config)
            if path == "/":
                return self.send_file(os.path.join(bundle, "index.html"))
            if path.startswith("/run/") and path[5:] in RUN_FILES:
                return self.send_file(os.path.join(run_dir, path[5:]))
            if path.startswith("/robot/"):
                return self.send_file(inside(robot_dir, urllib.parse.unquote(path[7:])))
            return self.send_file(inside(bundle, path.lstrip("/")))

        def send(self, status, kind, body):
            self.send_response(status)
            self.send_header("Content-Type", kind)
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "no-store")  # a run folder is rewritten by the next run
            self.end_headers()
            self.wfile.write(body)

        def send_file(self, path):
            if not path or not os.path.isfile(path):
                return self.send(404, "text/plain", b"not found\n")
            with open(path, "rb") as f:
                body = f.read()
            self.send(200, TYPES.get(os.path.splitext(path)[1], "application/octet-stream"), body)

        def log_message(self, *args):  # one line per request would bury the URL
            pass

    return Handler


def check_inputs(run_dir, bundle, urdf):
    """Exits with a message naming the file that is missing and what it was expected to be."""
    log = os.path.join(run_dir, "log.stlog")
    if not os.path.isfile(log):
        sys.exit(f"stride view: {log}: no such file (expected a stride-sim run folder: log.stlog, summary.json)")
    page = os.path.join(bundle, "index.html")
    if not os.path.isfile(page):
        sys.exit(f"stride view: {page}: no such file (expected the viewer built by the stride_viewer target)")
    if not os.path.isfile(urdf):
        sys.exit(f"stride view: {urdf}: no such file (expected the robot's URDF)")


def make_server(run_dir, bundle, urdf, host="127.0.0.1", port=0):
    """The page's HTTP server for a checked run folder (port 0: a free one); serve_forever() serves it."""
    check_inputs(run_dir, bundle, urdf)
    return http.server.ThreadingHTTPServer((host, port), make_handler(os.path.abspath(run_dir), bundle, urdf))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--bundle", required=True, help="the built page (build/viewer)")
    parser.add_argument("--urdf", required=True, help="the robot the run simulated")
    parser.add_argument("--port", type=int, default=0, help="default: a free port")
    parser.add_argument("--host", default="127.0.0.1", help="default: 127.0.0.1 (this machine only)")
    args = parser.parse_args()
    server = make_server(args.run_dir, args.bundle, args.urdf, args.host, args.port)
    print(f"Stride viewer of {args.run_dir}: http://{args.host}:{server.server_port}/  (Ctrl-C stops)", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()
