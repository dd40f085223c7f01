#!/usr/bin/python3
"""A live session in a real browser: stride-sim --live (ideal engine) on 127.0.0.1, its page in headless
Chromium driven over the DevTools protocol with the mouse as a user drives it.

    - the page connects, the run is resumed from the page's button, and the robot is drawn at the base pose
      of the last streamed state;
    - the hand target's gizmo dragged with the mouse reaches the controller: acknowledged, written to
      live_commands.jsonl with its cycle, and from that cycle on the log's target columns hold it;
    - a body clicked on the robot is pushed from the push form: acknowledged, in summary.json's pushes,
      its impulse (typed into the form) delivered whole;
    - pause, three single steps (the state advances by exactly three cycles) and resume;
    - a parameter set from the form generated from its schema (hand.kp), and one out of its declared range
      refused with the range named beside the field; a term switched off and on from its box;
    - the run bar's plots button shows the plots of the states received (their values at the last drawn
      row), and brings the controls back;
    - bad messages each get an error reply that names what was wrong (not JSON, unknown command, missing
      field, out-of-range parameter, unknown object, a reload outside the config directory, a message of
      200 KB) and the run goes on;
    - a session with --token refuses a WebSocket without the token or with a wrong one (HTTP 403) and its page
      says so, and one from a page of another origin even with the token; --bind off 127.0.0.1 without
      --token is refused before anything runs;
    - the scenario --save-scenario wrote reruns the session: every logged value of every cycle but the
      wall-clock timings is the live run's.

Usage: test_live.py --sim stride-sim --log-tool stride-log --root SOURCE_DIR [--chromium chromium]
"""

import json
import math
import os
import subprocess
import sys
import tempfile
import time

import websocket

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(HERE, "..", "..", "sim", "viewer")]
from chromium import Chromium  # noqa: E402
from live_session import arguments, check, LiveSim, copy_configs, drag, log_rows, open_page, write_scenario  # noqa: E402

WALL_CLOCK = ("ms_",)
PUSH_NS = 5


def element_centre(browser, selector):
    rect = browser.evaluate(f"(() => {{ const r = document.querySelector({json.dumps(selector)}).getBoundingClientRect();"
                            " return [r.left + r.width / 2, r.top + r.height / 2]; })()")
    check(rect, f"no element {selector}")
    return rect


def press(browser, selector):
    """A real click (mouse pressed and released) on the element's centre."""
    browser.click(*element_centre(browser, selector))


def replies(browser, command=None):
    found = browser.evaluate("window.strideViewer.replies")
    return [r for r in found if command is None or r.get("command") == command]


def wait_reply(browser, predicate, what, timeout=15):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        for r in replies(browser):
            if predicate(r):
                return r
        time.sleep(0.05)
    raise AssertionError(f"no reply {what}; replies: {replies(browser)[-6:]}")


def wait_state(browser, predicate, what, timeout=20):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        s = browser.evaluate("window.strideViewer.state()")
        if s and predicate(s):
            return s
        time.sleep(0.02)
    raise AssertionError(f"the page's state never {what}: {browser.evaluate('window.strideViewer.state()')}")


def drag_target(browser):
    """Drags the hand target's gizmo; returns the target the controller took last and its acknowledgement."""
    # The camera stays put while the pointer holds the gizmo (following the walking robot would move it away).
    browser.evaluate("document.querySelector('[data-key=follow]').click()")
    browser.next_frames(2)
    before = browser.evaluate("window.strideViewer.targetPosition()")
    start = browser.evaluate("window.strideViewer.targetScreen()")
    drag(browser, (start["x"], start["y"]), (start["x"] + 70, start["y"] - 25))
    check(browser.evaluate("window.strideViewer.gizmoSent()") >= 2, "the drag sent fewer than 2 targets")
    time.sleep(1.0)  # the last one, sent on release, is answered
    sets = [r for r in replies(browser, "set") if r["ok"] and r["message"].startswith("hand.target = ")]
    check(sets, f"the controller acknowledged no dragged target: {replies(browser)[-5:]}")
    last = sets[-1]
    target = [float(x) for x in last["message"].split("= ")[1].split()]
    moved = math.dist(before, target)
    check(moved > 0.02, f"the dragged target moved {moved:.4f} m (from {before} to {target})")
    shown = browser.evaluate("window.strideViewer.targetPosition()")
    check(math.dist(shown, target) < 1e-7, f"the gizmo sits at {shown}, the controller's target is {target}")
    return target, last


def push_body(browser):
    """Clicks the robot until a body is chosen (the robot walks under the pointer), then pushes it."""
    for _ in range(5):
        for name in ("BODY", "CHEST_LINK1", "RLEG_LINK3"):
            at = browser.evaluate(f"window.strideViewer.bodyScreen({json.dumps(name)})")
            if at:
                browser.click(at["x"], at["y"])
                browser.next_frames(1)
            if browser.evaluate("window.strideViewer.selectedBody()"):
                break
        else:
            continue
        break
    body = browser.evaluate("window.strideViewer.selectedBody()")
    check(body, "a click on the robot chose no body to push")
    # Typed as a user types it; half the lateral push survived at every moment of the gait (docs/balance.md),
    # so the session goes on wherever in the step the push lands (the form's default 15 N·s can topple it).
    browser.evaluate(f"document.querySelector('[data-field=impulse]').value = '{PUSH_NS}'")
    press(browser, "[data-act=push]")
    reply = wait_reply(browser, lambda r: r.get("command") == "push", "to the push")
    check(reply["ok"], f"the push was refused: {reply}")
    return body, reply


def pause_step_resume(browser):
    press(browser, "footer [data-act=pause]")
    paused = wait_state(browser, lambda s: s["paused"], "paused")
    time.sleep(0.3)
    still = browser.evaluate("window.strideViewer.state()")
    check(still["cycle"] == paused["cycle"], f"paused, the run went on: cycle {paused['cycle']} then {still['cycle']}")
    for _ in range(3):
        press(browser, "footer [data-act=step]")
        time.sleep(0.15)
    stepped = wait_state(browser, lambda s: s["cycle"] >= paused["cycle"] + 3, "stepped 3 cycles")
    time.sleep(0.3)
    stepped = browser.evaluate("window.strideViewer.state()")
    check(stepped["cycle"] == paused["cycle"] + 3 and stepped["paused"],
          f"three steps from cycle {paused['cycle']} ended at {stepped['cycle']} (paused: {stepped['paused']})")
    press(browser, "footer [data-act=resume]")
    wait_state(browser, lambda s: not s["paused"] and s["cycle"] > stepped["cycle"] + 10, "resumed")


def parameter_form(browser):
    browser.evaluate("(() => { const s = document.querySelector('[data-field=object]');"
                     " s.value = [...s.options].find((o) => o.textContent.startsWith('hand ')).value;"
                     " s.dispatchEvent(new Event('change')); })()")
    row = "(() => [...document.querySelectorAll('.param')].find((p) => p.querySelector('label').textContent.startsWith('kp ')))()"
    spec = browser.evaluate(f"{row}.querySelector('label').textContent")
    check("≥ 0" in spec, f"the kp field does not show its declared range: {spec!r}")
    for value, ok in (("40", True), ("-5", False)):
        browser.evaluate(f"{row}.querySelector('input').value = '{value}'")
        browser.evaluate(f"{row}.querySelector('[data-act=set]').click()")
        text = browser.wait_for(f"(() => {{ const t = {row}.querySelector('.result').textContent; return t !== '…' && t; }})()", 10)
        if ok:
            check(text == "hand.kp = 40", f"hand.kp = 40 from the form answered {text!r}")
        else:
            check("must be >= 0" in text and "-5" in text, f"hand.kp = -5 answered {text!r} (expected the range)")
        browser.evaluate(f"{row}.querySelector('.result').textContent = '…'")
    for on in (False, True):
        browser.evaluate("(() => { const b = document.querySelector('[data-term=cop_velocity]'); b.click(); })()")
        wait_reply(browser, lambda r: r.get("command") == "active" and r["message"] == f"cop_velocity {'on' if on else 'off'}",
                   f"switching cop_velocity {'on' if on else 'off'}")


BAD = [
    ("{not json", "message: not JSON"),
    (json.dumps({"type": "fly", "id": 901}), "unknown command 'fly'"),
    (json.dumps({"type": "set", "id": 902, "object": "hand", "value": 1}), "field 'parameter' missing"),
    (json.dumps({"type": "set", "id": 903, "object": "hand", "parameter": "kp", "value": -1}), "must be >= 0"),
    (json.dumps({"type": "set", "id": 904, "object": "hnad", "parameter": "kp", "value": 1}), "hnad"),
    (json.dumps({"type": "push", "id": 905, "body": "torso", "impulse": [0, 1e6, 0], "duration": 0.1}), "expected at most"),
    (json.dumps({"type": "reload", "id": 906, "hierarchy": "../../../../etc/passwd"}), "not under the config directory"),
    # 200 KB: read and discarded in chunks, answered like any other bad message (its id is never read)
    (" " + json.dumps({"type": "set", "id": 907, "object": "hand", "parameter": "doc", "value": "x" * 200_000}),
     "bytes (expected at most 65536"),
]


def live_plots(browser):
    """The run bar's plots button shows the plots of the rows received, and its second press the controls."""
    press(browser, "footer [data-act=plots]")
    shown = browser.wait_for("window.strideViewer.plotValues()", 10)
    time.sleep(0.6)
    shown = browser.evaluate("window.strideViewer.plotValues()")
    x = shown["values"].get("x [m]", {})
    check(len(shown["values"]) >= 4 and all(v is not None for v in x.values()) and "hand_x" in x,
          f"the live plots hold {shown}")
    press(browser, "footer [data-act=plots]")
    check(browser.evaluate("getComputedStyle(document.getElementById('control')).display") == "block",
          "the controls are not back after the second press")


def bad_messages(browser):
    before = browser.evaluate("window.strideViewer.state()")["cycle"]
    for text, expected in BAD:
        count = len(replies(browser))
        browser.evaluate(f"window.strideViewer.sendRaw({json.dumps(text)})")
        sent = json.loads(text) if text.startswith('{"') else {}
        reply = wait_reply(browser, lambda r: r.get("id") == sent.get("id") and not r["ok"] and replies(browser).index(r) >= count,
                           f"to {text}")
        check(expected in reply["message"], f"{text}: answered {reply} (expected an error with {expected!r})")
    wait_state(browser, lambda s: s["cycle"] > before + 20, "went on after the bad messages")


def token_and_bind(args, folder, scenario):
    refused = subprocess.run([args.sim, scenario, "--live", "--bind", "0.0.0.0"], capture_output=True, text=True)
    check(refused.returncode == 2 and "--token" in refused.stderr, f"--bind 0.0.0.0 without --token: {refused.returncode} {refused.stderr}")
    with LiveSim(args.sim, scenario, os.path.join(folder, "token"), "--engine", "ideal", "--paused",
                 "--token", "s3cret-token-4711") as sim:
        check("token=s3cret-token-4711" in sim.url, f"the address {sim.url} does not carry the token")
        base = sim.url.split("?")[0].replace("http://", "ws://") + "live"
        for query in ("", "?token=wrong-token-0000"):
            try:
                websocket.create_connection(base + query, timeout=5).close()
                raise AssertionError(f"a WebSocket with {query or 'no token'} was accepted")
            except websocket.WebSocketBadStatusException as e:
                check(e.status_code == 403, f"{query or 'no token'}: status {e.status_code}")
        try:  # the right token from a page of another site (the user's browser on it)
            websocket.create_connection(base + "?token=s3cret-token-4711", timeout=5, origin="http://elsewhere.example").close()
            raise AssertionError("a WebSocket from another origin was accepted")
        except websocket.WebSocketBadStatusException as e:
            check(e.status_code == 403, f"another origin: status {e.status_code}")
        websocket.create_connection(base + "?token=s3cret-token-4711", timeout=5).close()
        with Chromium(args.chromium) as browser:
            browser.open(sim.url.split("?")[0])
            browser.wait_for("document.body && document.body.dataset.ready", 60)
            text = browser.evaluate("document.getElementById('error').textContent")
            check("token" in text, f"the page without the token says {text!r}")
        check(sim.running(), "stride-sim stopped after refused connections")


def rerun_matches(args, folder, saved, live_run):
    rerun = os.path.join(folder, "rerun")
    result = subprocess.run([args.sim, saved, "--no-plots", "--out", rerun], capture_output=True, text=True)
    check(result.returncode == 0, f"the saved scenario did not run: {result.stderr[-2000:]}")
    a, b = log_rows(args.log_tool, live_run, folder), log_rows(args.log_tool, rerun, folder)
    check(len(a) == len(b), f"the live run logged {len(a)} cycles, its rerun {len(b)}")
    for i, (ra, rb) in enumerate(zip(a, b)):
        for c, x in ra.items():
            if c.startswith(WALL_CLOCK):
                continue
            check(x == rb[c] or (x != x and rb[c] != rb[c]), f"cycle {i}, column {c}: live {x}, rerun {rb[c]}")
    return len(a)


def main():
    args = arguments(log_tool=True)
    with tempfile.TemporaryDirectory(prefix="stride-live-") as folder:
        configs = copy_configs(args.root, folder)
        # reach without its later target moves: the page's target is the only one after t = 0
        scenario = write_scenario(configs, "live_reach", "reach", r'time="(4\.6|6\.25|8\.0)".*parameter="target"')
        run = os.path.join(folder, "live")
        saved = os.path.join(folder, "saved.xml")
        with LiveSim(args.sim, scenario, run, "--engine", "ideal", "--paused", "--duration", "60",
                     "--save-scenario", saved) as sim:
            with Chromium(args.chromium) as browser:
                browser.set_viewport(1280, 800)
                browser.open(sim.url)
                check(browser.wait_for("document.body && document.body.dataset.ready", 60) == "true", "the live page did not start")
                press(browser, "footer [data-act=resume]")
                wait_state(browser, lambda s: s["time"] > 0.3, "ran")
                posed = browser.evaluate("[window.strideViewer.state(), window.strideViewer.logRow()]")
                base = [posed[1][f"q_base_{c}"] for c in ("x", "y", "z", "qx", "qy", "qz", "qw")]
                check(posed[0]["row"] == posed[0]["received"] - 1 and max(abs(a - b) for a, b in zip(posed[0]["base"], base)) < 1e-9,
                      f"the robot is not drawn at the last state: {posed[0]['base']} against {base}")
                target, ack = drag_target(browser)
                body, push = push_body(browser)
                pause_step_resume(browser)
                parameter_form(browser)
                live_plots(browser)
                bad_messages(browser)
                check(not browser.exceptions, f"the page threw: {browser.exceptions}")
            status = sim.stop()
            check(status == 130, f"stride-sim stopped by SIGINT exited {status}: {sim.output()[-2000:]}")
        with open(os.path.join(run, "live_commands.jsonl")) as f:
            commands = [json.loads(line) for line in f]
        taken = [c for c in commands if c["type"] == "set" and c["parameter"] == "target" and c["ok"]]
        check(taken and taken[-1]["cycle"] == ack["cycle"], f"live_commands.jsonl lacks the dragged target at cycle {ack['cycle']}")
        rows = log_rows(args.log_tool, run, folder)
        for row in rows[ack["cycle"]:ack["cycle"] + 50]:
            logged = [row[f"target_{c}"] for c in "xyz"]
            check(all(abs(x - y) < 1e-8 for x, y in zip(logged, target)), f"at {row['time']} s the log's target is {logged}, not {target}")
        with open(os.path.join(run, "summary.json")) as f:
            pushes = json.load(f)["pushes"]
        given = [p for p in pushes if p["body"] == body and abs(p["time_s"] - push["time"]) < 1e-9]
        check(given, f"summary.json's pushes {pushes} lack the page's push on {body} at {push['time']} s")
        check(given[0]["complete"] and math.dist(given[0]["delivered_Ns"], given[0]["impulse_Ns"]) < 1e-9
              and abs(math.hypot(*given[0]["impulse_Ns"]) - PUSH_NS) < 1e-9,
              f"the page's {PUSH_NS} N·s push was not delivered whole: {given[0]}")
        cycles = rerun_matches(args, folder, saved, run)
        token_and_bind(args, folder, scenario)
    print(f"live session: target dragged to {[round(x, 3) for x in target]} at cycle {ack['cycle']}, push on {body}; "
          f"the saved scenario reran {cycles} cycles identically")


if __name__ == "__main__":
    main()
