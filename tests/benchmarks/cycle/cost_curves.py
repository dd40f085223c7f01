#!/usr/bin/python3
"""Cost curves of the control cycle: how the cycle time grows with the work the hierarchy asks for.

    /usr/bin/python3 tests/benchmarks/cycle/cost_curves.py [--out out/cost_curves] [--repeat 5] [--quick]

Generates variants of the walking hierarchy (configs/hrp2_walking.xml) into a scratch folder, checks each
with stride-check, replays one recorded run through each with stride-bench-cycle (the same states for
every variant: each cycle's time is its fastest of K replays) and writes, into the output folder,
results.csv (one row per variant), fits.csv (growth exponents, what fits in 1 ms) and cost_curves.png.

Curves (docs/performance.md, "Cost curves"):
  tasks    extra frame_position terms (3 rows each, different frames) and, as a second series, extra
           one-joint joint_pd terms (1 row each), on the objectives level, weight 0.1;
  pairs    distance pairs of the self_collision term, 0 to 200 (the shipped collision model with shapes
           for the left arm, the head and the chest-yaw link; links more than two joints apart);
  samples  N of the step schedule (the preview's samples), 8 to 32;
  levels   the shipped terms regrouped into 2 to 8 levels (LEVEL_PLANS);
  dofs     HRP-2 (nv 36) with 0 to 4 generated three-joint fingers per hand (nv 60), same hierarchy; the
           recording is extended with the fingers at rest.
"""
import argparse
import copy
import csv
import math
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
CONFIGS = os.path.join(ROOT, "configs")
WALKING = os.path.join(CONFIGS, "hrp2_walking.xml")
SCENARIO = os.path.join(CONFIGS, "scenarios", "reach_push.xml")
RECORDING = os.path.join(HERE, "reach_push_ideal_2.8s.csv")
HRP2_URDF = os.path.join(ROOT, "robots", "hrp2", "hrp2.urdf")
HRP2_DESCRIPTION = os.path.join(ROOT, "robots", "hrp2", "hrp2.robot.xml")
BUDGET_MS = 1.0
FINGER_MASS = 0.005  # kg per finger link

FULL = {
    "tasks": [0, 1, 2, 4, 8, 16, 30],
    "pairs": [0, 20, 50, 100, 150, 200],
    "samples": [8, 12, 16, 24, 32],
    "levels": [2, 3, 4, 5, 6, 7, 8],
    "dofs": [0, 1, 2, 3, 4],  # fingers per hand: nv = 36 + 6 per finger
}
QUICK = {"tasks": [0, 2], "pairs": [0, 50], "samples": [8, 16], "levels": [2, 6], "dofs": [0, 1]}

# Frames of the extra Cartesian tasks, in the order they are added (r_hand is the shipped hand task's).
TASK_FRAMES = [
    "l_hand", "gaze", "r_sole", "l_sole", "CHEST_LINK0", "HEAD_LINK0", "RARM_LINK3", "LARM_LINK3",
    "RARM_LINK2", "LARM_LINK2", "RLEG_LINK3", "LLEG_LINK3", "RLEG_LINK2", "LLEG_LINK2", "imu", "RARM_LINK1",
    "LARM_LINK1", "RARM_LINK0", "LARM_LINK0", "RLEG_LINK1", "LLEG_LINK1", "RLEG_LINK0", "LLEG_LINK0",
    "RARM_LINK4", "LARM_LINK4", "RARM_LINK6", "LARM_LINK6", "HEAD_LINK1", "r_ankle_ft", "l_ankle_ft",
]
# Joints of the extra one-joint tasks.
TASK_JOINTS = (["CHEST_JOINT0", "CHEST_JOINT1", "HEAD_JOINT0", "HEAD_JOINT1"]
               + [f"{s}ARM_JOINT{i}" for i in range(7) for s in "LR"]
               + [f"{s}LEG_JOINT{i}" for i in range(6) for s in "LR"])[:30]

# Shapes added to configs/hrp2_collision.xml for the pairs curve, each containing the URDF collision
# geometry of its link: the left arm (the right arm's shapes), the head box and the chest-yaw cylinder.
# With the shipped 14 shapes: 22 shapes, 231 pairs of which 203 are more than two joints apart.
EXTRA_SHAPES = """
        LARM_LINK0  sphere    0 0 0  0.05
        LARM_LINK2  capsule   0 0 -0.07   0 0 -0.22   0.045
        LARM_LINK3  capsule   0 0 -0.04   0 0 -0.21   0.04
        LARM_LINK4  sphere    0 0 0  0.035
        LARM_LINK5  capsule  -0.005 0 -0.05   -0.005 0 -0.09   0.055
        LARM_LINK6  capsule   0.035 0 -0.07   0.035 0 -0.13   0.04
        HEAD_LINK1  box       0 0 0.13   0 0 0   0.2 0.2 0.22
        CHEST_LINK0 capsule   0 0 -0.01   0 0 -0.15   0.085
"""

# The shipped terms regrouped into 2 to 8 levels, highest priority first; "level:term,term" takes only those
# terms of a shipped level. Level 0 (simple bounds) stays alone. Fewer levels merge the shipped ones from
# the top (the feasible whole body and collision levels first), more levels split the whole-body level's
# equalities, which are feasible together: the split leaves the optimum where it is.
WB_DYNAMICS = "whole_body:dynamics,torque_limits"
WB_CONTACT = "whole_body:contact,wrench_limits"
LEVEL_PLANS = {
    2: [["bounds"], ["whole_body", "collision", "capturability", "orientations", "obstacles", "objectives"]],
    3: [["bounds"], ["whole_body", "collision"], ["capturability", "orientations", "obstacles", "objectives"]],
    4: [["bounds"], ["whole_body", "collision"], ["capturability", "orientations", "obstacles"], ["objectives"]],
    5: [["bounds"], ["whole_body", "collision"], ["capturability"], ["orientations", "obstacles"], ["objectives"]],
    6: [["bounds"], ["whole_body"], ["collision"], ["capturability"], ["orientations", "obstacles"], ["objectives"]],
    7: [["bounds"], [WB_DYNAMICS, WB_CONTACT], ["whole_body"], ["collision"], ["capturability"],
        ["orientations", "obstacles"], ["objectives"]],
    8: [["bounds"], [WB_DYNAMICS], [WB_CONTACT], ["whole_body"], ["collision"], ["capturability"],
        ["orientations", "obstacles"], ["objectives"]],
}

PHASES = ["model", "assembly", "solve", "post", "total"]


class VariantError(RuntimeError):
    """A variant that did not load or did not replay; the message names it."""


# ----------------------------------------------------------------------------------------------------
# Variant files
# ----------------------------------------------------------------------------------------------------

def stride_file(children):
    """A <stride> element holding the given children."""
    root = ET.Element("stride", version="1")
    root.extend(children)
    return root


def write_xml(path, root, comment):
    """Writes an element tree with an explanatory comment."""
    ET.indent(root, space="  ")
    with open(path, "w") as f:
        f.write(f'<?xml version="1.0"?>\n<!-- {comment} -->\n')
        f.write(ET.tostring(root, encoding="unicode"))
        f.write("\n")


def include(path):
    return ET.Element("include", file=path)


def override(name, **params):
    return ET.Element("override", name=name, **params)


def shipped_levels():
    """The levels of the shipped walking hierarchy: [(name, [term elements])] and its other children."""
    root = ET.parse(WALKING).getroot()
    levels = [(lv.get("name"), list(lv.findall("term"))) for lv in root.find("hierarchy").findall("level")]
    others = [copy.deepcopy(c) for c in root if c.tag not in ("include", "hierarchy")]
    return levels, others


def hierarchy_file(path, levels, comment):
    """A full walking file: the shipped components and collision model, the given levels."""
    _, others = shipped_levels()
    hierarchy = ET.Element("hierarchy")
    for name, terms in levels:
        level = ET.SubElement(hierarchy, "level", name=name)
        level.extend(copy.deepcopy(t) for t in terms)
    children = [include(os.path.join(CONFIGS, "hrp2_walking_components.xml")),
                include(os.path.join(CONFIGS, "hrp2_collision.xml"))] + others + [hierarchy]
    write_xml(path, stride_file(children), comment)


def override_file(path, overrides, comment):
    """The shipped walking file, included, with overrides."""
    write_xml(path, stride_file([include(WALKING)] + overrides), comment)


def tasks_variant(path, n, kind):
    """n extra tasks on the objectives level: frame_position (3 rows) or one-joint joint_pd (1 row)."""
    levels, _ = shipped_levels()
    extra = []
    for i in range(n):
        if kind == "frame":
            # kp 0: damps the frame's velocity (no target to pick); the rows are those of a tracking task.
            extra.append(ET.Element("term", name=f"extra_{i}", type="frame_position", frame=TASK_FRAMES[i],
                                    target="0 0 0.8", kp="0", kd="10", weight="0.1"))
        else:
            extra.append(ET.Element("term", name=f"extra_{i}", type="joint_pd", joints=TASK_JOINTS[i],
                                    kp="0", kd="6.32", weight="0.1"))
    levels = [(name, terms + extra if name == "objectives" else terms) for name, terms in levels]
    hierarchy_file(path, levels, f"cost curve 'tasks': {n} extra {kind} tasks on the objectives level")


def link_pairs(n):
    """n self-collision pairs as 'A:B' entries: the shipped term's 20 first, then the other pairs of links
    with a shape that are more than two joints apart (nearer ones overlap around their joints)."""
    shipped = []
    for entry in shipped_term("self_collision").get("pairs").split():
        left, right = (side.split(",") for side in entry.split(":"))
        shipped += [f"{a}:{b}" for a in left for b in right]
    shapes = collision_links()
    parent = urdf_parents(HRP2_URDF)
    near = lambda a, b: b in (parent.get(a), parent.get(parent.get(a)))
    others = [f"{a}:{b}" for i, a in enumerate(shapes) for b in shapes[i + 1:]
              if not near(a, b) and not near(b, a) and f"{a}:{b}" not in shipped and f"{b}:{a}" not in shipped]
    # Interleaved, so that every prefix spreads over the body (not all pairs of one link first).
    step = next(k for k in (7, 11, 13) if math.gcd(k, len(others)) == 1)
    pairs = shipped + [others[(k * step) % len(others)] for k in range(len(others))]
    if n > len(pairs):
        raise VariantError(f"pairs_{n}: only {len(pairs)} link pairs with shapes are more than two joints apart")
    return pairs[:n]


def shipped_term(name):
    """The <term> element called name in the shipped walking hierarchy."""
    levels, _ = shipped_levels()
    return next(t for _, terms in levels for t in terms if t.get("name") == name)


def collision_links():
    """The links with a shape: the shipped collision model's and EXTRA_SHAPES'."""
    root = ET.parse(os.path.join(CONFIGS, "hrp2_collision.xml")).getroot()
    text = root.find("components/component/param").text + EXTRA_SHAPES
    return [line.split()[0] for line in text.strip().splitlines() if line.strip()]


def urdf_parents(urdf):
    """child link -> parent link of every joint of a URDF."""
    root = ET.parse(urdf).getroot()
    return {j.find("child").get("link"): j.find("parent").get("link") for j in root.findall("joint")}


def pairs_variant(path, n):
    """The self_collision term with n link pairs (0: the term switched off)."""
    root = ET.parse(os.path.join(CONFIGS, "hrp2_collision.xml")).getroot()
    shapes = root.find("components/component/param").text.rstrip() + EXTRA_SHAPES
    shape_override = override("collision")
    ET.SubElement(shape_override, "param", name="shapes").text = shapes
    term = override("self_collision", active="false") if n == 0 else override("self_collision")
    if n:
        ET.SubElement(term, "param", name="pairs").text = " ".join(link_pairs(n))
    override_file(path, [shape_override, term], f"cost curve 'pairs': {n} self-collision link pairs")


def samples_variant(path, n):
    """N preview samples of 0.1 s; max_steps covers the footsteps of the longer horizon."""
    steps = max(4, math.ceil(n * 0.1 / 0.8) + 1)
    override_file(path, [override("schedule", samples=str(n)), override("preview", max_steps=str(steps))],
                  f"cost curve 'samples': N = {n} preview samples, max_steps {steps}")


def levels_variant(path, n):
    """The shipped terms regrouped into n levels (LEVEL_PLANS)."""
    shipped, _ = shipped_levels()
    by_name = dict(shipped)
    taken, levels = set(), []
    for k, members in enumerate(LEVEL_PLANS[n]):
        terms = []
        for m in members:
            level, _, names = m.partition(":")
            for t in by_name[level]:
                key = t.get("name")
                if key not in taken and (not names or key in names.split(",")):
                    terms.append(t)
                    taken.add(key)
        levels.append((f"level{k}", terms))
    missing = {t.get("name") for _, terms in shipped for t in terms} - taken
    if missing:
        raise VariantError(f"levels_{n}: LEVEL_PLANS leaves out the terms {sorted(missing)}")
    hierarchy_file(path, levels, f"cost curve 'levels': the shipped terms on {n} levels")


# ----------------------------------------------------------------------------------------------------
# The generated robots of the dofs curve: HRP-2 with three-joint fingers on both hands
# ----------------------------------------------------------------------------------------------------

def finger_joints(fingers):
    """Names of the finger joints, both hands."""
    return [f"{s}FINGER{f}_JOINT{j}" for s in "RL" for f in range(fingers) for j in range(3)]


def finger_urdf(fingers):
    """URDF text of the fingers: per hand `fingers` chains of 3 pitch joints on the wrist-pitch link.

    Light links (FINGER_MASS): the robot keeps HRP-2's mass within 0.12 kg, so the replayed problems are
    HRP-2's in more columns. (At 20 g a link the 0.24 kg per hand change the problems: at nv 60 the
    active-set changes double, p99 10 -> 32.)
    """
    out = []
    for side in "RL":
        for f in range(fingers):
            parent = f"{side}ARM_LINK5"
            for j in range(3):
                link = f"{side}FINGER{f}_LINK{j}"
                xyz = f"0.03 {0.03 * (f - 1.5):.3f} -0.12" if j == 0 else "0 0 -0.03"
                out.append(f"""
  <joint name="{side}FINGER{f}_JOINT{j}" type="revolute">
    <parent link="{parent}"/>
    <child link="{link}"/>
    <origin xyz="{xyz}" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" velocity="5" effort="2"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="{link}">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="{FINGER_MASS}"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>""")
                parent = link
    return "".join(out)


def finger_robot(folder, fingers):
    """Writes the URDF and the robot description of HRP-2 with fingers; returns the description's path."""
    name = f"hrp2_fingers{fingers}"
    with open(HRP2_URDF) as f:
        urdf = f.read()
    urdf = urdf.replace('<robot name="hrp2">', f'<robot name="{name}">', 1)
    urdf = urdf.replace("</robot>", finger_urdf(fingers) + "\n</robot>", 1)
    with open(os.path.join(folder, name + ".urdf"), "w") as f:
        f.write(urdf)
    with open(HRP2_DESCRIPTION) as f:
        desc = f.read()
    desc = desc.replace('name="hrp2"', f'name="{name}"', 1).replace('file="hrp2.urdf"', f'file="{name}.urdf"', 1)
    joints = "".join(f'\n    <joint name="{j}" q="0"/>' for j in finger_joints(fingers))
    desc = desc.replace("</posture>", joints + "\n  </posture>", 1)
    path = os.path.join(folder, name + ".robot.xml")
    with open(path, "w") as f:
        f.write(desc)
    return path


def dofs_variant(path, fingers):
    """The shipped walking file on HRP-2 with `fingers` fingers per hand."""
    if fingers == 0:
        override_file(path, [], "cost curve 'dofs': HRP-2, nv 36")
        return
    desc = finger_robot(os.path.dirname(path), fingers)
    override_file(path, [override("robot", description=desc)],
                  f"cost curve 'dofs': HRP-2 with {fingers} three-joint fingers per hand, nv {36 + 6 * fingers}")


def extended_recording(tools, hierarchy, recording, path):
    """The recording with the generated robot's columns: the fingers at rest (q = 0, v = 0).

    The column order of the generated model is taken from a log of stride-sim on it (ideal engine, 2 cycles).
    """
    folder = os.path.dirname(path)
    scenario = os.path.join(folder, os.path.basename(path) + ".scenario.xml")
    root = ET.parse(SCENARIO).getroot()
    root.find("controller").set("hierarchy", hierarchy)
    for push in root.findall("pushes"):
        root.remove(push)
    ET.ElementTree(root).write(scenario)
    out = os.path.join(folder, os.path.basename(path) + ".sim")
    run([tools.sim, scenario, "--engine", "ideal", "--duration", "0.01", "--no-plots", "--log-csv", "--out", out],
        f"{os.path.basename(hierarchy)}: stride-sim (column order of the generated robot)")
    with open(os.path.join(out, "log.csv")) as f:
        columns = [c for c in f.readline().strip().split(",") if c == "time" or c[:2] in ("q_", "v_")]
    with open(recording) as f:
        rows = list(csv.DictReader(f))
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([r.get(c, "0") for c in columns])
    return path


# ----------------------------------------------------------------------------------------------------
# Running the tools
# ----------------------------------------------------------------------------------------------------

def run(cmd, what):
    """Runs a command; raises VariantError with `what` and the tool's message when it fails."""
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        message = (p.stderr.strip() or p.stdout.strip()).splitlines()
        raise VariantError(f"{what}: exit status {p.returncode}: " + "\n  ".join(message[-8:]))
    return p.stdout


def check(tools, path, label):
    """stride-check of a variant: nv and {term: rows at the initial state, 0 if inactive}; fails with stride-check's message."""
    out = run([tools.check, path], f"variant {label} ({path}) does not load")
    term = re.compile(r"^ {6}(\S+)\s+(\S+)\s+(\d+) (?:bounds|rows  ) \(max \d+\)(.*)$", re.M)
    rows = {m.group(1): 0 if "inactive" in m.group(4) else int(m.group(3)) for m in term.finditer(out)}
    nv = re.search(r"^robot: nq \d+, nv (\d+)", out, re.M)
    if not rows or not nv:
        raise VariantError(f"variant {label}: unexpected stride-check output:\n{out}")
    return int(nv.group(1)), rows


def bench(tools, path, label, recording, repeat):
    """stride-bench-cycle on the recording: {phase: (mean, median, p99, max)} in ms and the changes."""
    out = run([tools.bench, SCENARIO, recording, "--hierarchy", path, "--repeat", str(repeat), "--top", "1"],
              f"variant {label} ({path}) did not replay")
    stats = {}
    for line in out.splitlines():
        f = line.split()
        if f and f[0] in PHASES + ["changes"] and len(f) >= 5:
            stats[f[0]] = tuple(float(x) for x in f[1:5])
    if set(stats) != set(PHASES + ["changes"]):
        raise VariantError(f"variant {label}: unexpected stride-bench-cycle output:\n{out}")
    return stats


# ----------------------------------------------------------------------------------------------------
# The curves
# ----------------------------------------------------------------------------------------------------

def variants(points, scratch):
    """(curve, series, size, label, path, writer) of every variant; size is the curve's x."""
    out = []
    for n in points["tasks"]:
        for kind, series in (("frame", "Cartesian (frame_position: 3 rows)"), ("joint", "joint (joint_pd: 1 row)")):
            if n == 0 and kind == "joint":
                continue  # the same file as frame/0
            out.append(("tasks", series, n, f"tasks_{kind}_{n}", lambda p, n=n, k=kind: tasks_variant(p, n, k)))
    for n in points["pairs"]:
        out.append(("pairs", "self-collision pairs", n, f"pairs_{n}", lambda p, n=n: pairs_variant(p, n)))
    for n in points["samples"]:
        out.append(("samples", "preview samples N", n, f"samples_{n}", lambda p, n=n: samples_variant(p, n)))
    for n in points["levels"]:
        out.append(("levels", "levels", n, f"levels_{n}", lambda p, n=n: levels_variant(p, n)))
    for n in points["dofs"]:
        out.append(("dofs", "HRP-2 + fingers", 36 + 6 * n, f"dofs_{36 + 6 * n}", lambda p, n=n: dofs_variant(p, n)))
    return [(c, s, x, label, os.path.join(scratch, label + ".xml"), w) for c, s, x, label, w in out]


def measure(tools, args, scratch):
    """Generates, checks and replays every variant; returns one dict per variant."""
    results = []
    todo = variants(QUICK if args.quick else FULL, scratch)
    for i, (curve, series, size, label, path, writer) in enumerate(todo):
        writer(path)
        nv, rows = check(tools, path, label)
        recording = args.recording
        if curve == "dofs" and size != 36:
            recording = extended_recording(tools, path, args.recording, os.path.join(scratch, label + ".csv"))
        stats = bench(tools, path, label, recording, args.repeat)
        row = {"curve": curve, "series": series, "size": size, "variant": label, "repeat": args.repeat, "nv": nv,
               "rows_self_collision": rows.get("self_collision", ""),
               "rows_total": sum(rows.values())}
        for phase in PHASES + ["changes"]:
            for k, stat in enumerate(["mean", "median", "p99", "max"]):
                row[f"{phase}_{stat}"] = stats[phase][k]
        results.append(row)
        print(f"[{i + 1}/{len(todo)}] {label:>18}: total mean {row['total_mean']:.4f} ms, p99 "
              f"{row['total_p99']:.4f} ms, max {row['total_max']:.3f} ms ({row['rows_total']} rows)", flush=True)
    return results


# How each curve's size is read: "added" curves (tasks, pairs) fit the increment over the variant without
# any (y - y0 = c x^b, x the number added); "size" curves fit the cycle itself (y = a x^b).
ADDED = ("tasks", "pairs")
# Fits start at these sizes: below 16 samples (two steps) the preview is a different problem for the
# replayed states (2-3x the active-set changes), not less work; the curve shows those points unfitted.
FIT_FROM = {"samples": 16}
FITTED = ["total_mean", "total_p99", "model_mean", "assembly_mean", "solve_mean"]


def power_fit(x, y):
    """(a, b) of y = a x^b by least squares in log-log over the points with x, y > 0; None if fewer than 2."""
    pts = [(u, v) for u, v in zip(x, y) if u > 0 and v > 0]
    if len(pts) < 2:
        return None
    b, loga = np.polyfit(np.log([p[0] for p in pts]), np.log([p[1] for p in pts]), 1)
    return math.exp(loga), float(b)


def curve_fit(curve, x, y):
    """The curve's growth: (exponent, size at which the fit reaches the 1 ms budget, or None)."""
    if curve in ADDED:
        fit = power_fit(x, [v - y[0] for v in y])
        if fit is None:
            return None, None
        (c, b), y0 = fit, y[0]
        return b, (0.0 if y0 >= BUDGET_MS else power_reach(c, b, BUDGET_MS - y0))
    fit = power_fit(x, y)
    if fit is None:
        return None, None
    a, b = fit
    return b, power_reach(a, b, BUDGET_MS)


def power_reach(a, b, y):
    """x with a x^b = y (b > 0; None otherwise), at most 1e6."""
    if b <= 0:
        return None
    return math.exp(min(math.log(y / a) / b, math.log(1e6)))


def series_rows(results, curve, series):
    """The variants of one series by size; the task series share the variant without extra tasks."""
    rs = [r for r in results if r["curve"] == curve and r["series"] == series]
    if curve == "tasks" and all(r["size"] != 0 for r in rs):
        rs += [r for r in results if r["variant"] == "tasks_frame_0"]
    return sorted(rs, key=lambda r: r["size"])


def fits(results):
    """Per curve and series: the exponent of each FITTED statistic and, for the mean and p99 of the
    cycle, the size at which the fit reaches 1 ms (for added curves: how many can be added)."""
    out = []
    for curve, series in dict.fromkeys((r["curve"], r["series"]) for r in results):
        rs = [r for r in series_rows(results, curve, series) if r["size"] >= FIT_FROM.get(curve, 0)]
        x = [r["size"] for r in rs]
        row = {"curve": curve, "series": series, "fit": "increment" if curve in ADDED else "cycle",
               "sizes": " ".join(str(v) for v in x)}
        for stat in FITTED:
            b, reach = curve_fit(curve, x, [r[stat] for r in rs])
            row[f"exponent_{stat}"] = b
            if stat.startswith("total"):
                row[f"at_1ms_{stat}"] = reach
        out.append(row)
    return out


def read_results(path):
    """results.csv as written by write_csv, numbers as numbers."""
    def value(v):
        try:
            return int(v)
        except ValueError:
            try:
                return float(v)
            except ValueError:
                return v
    with open(path) as f:
        return [{k: value(v) for k, v in r.items()} for r in csv.DictReader(f)]


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else ("" if v is None else v)) for k, v in r.items()})


XLABELS = {
    "tasks": "extra tasks on the objectives level",
    "pairs": "self-collision distance pairs",
    "samples": "preview samples N (0.1 s each)",
    "levels": "levels of the hierarchy (same terms)",
    "dofs": "degrees of freedom nv",
}


def plot(results, fit_rows, path, title):
    """One panel per curve: mean and p99 of the cycle (total) against the size, the 1 ms budget."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    curves = [c for c in FULL if any(r["curve"] == c for r in results)]
    fig, axes = plt.subplots(2, 3, figsize=(15, 10))
    for ax, curve in zip(axes.flat, curves):
        for j, series in enumerate(dict.fromkeys(r["series"] for r in results if r["curve"] == curve)):
            rs = series_rows(results, curve, series)
            fr = next(f for f in fit_rows if f["curve"] == curve and f["series"] == series)
            x = [r["size"] for r in rs]
            color = f"C{j}"
            for stat, style, marker in (("mean", "-", "o"), ("p99", "--", "s")):
                e = fr[f"exponent_total_{stat}"]
                exp = "" if e is None else f" (b = {e:.2f})"
                name = f"{series.split()[0]}: {stat}{exp}" if curve == "tasks" else f"{stat}{exp}"
                ax.plot(x, [r[f"total_{stat}"] for r in rs], style, marker=marker, color=color, label=name)
            if curve != "tasks" or j == 0:
                tag = " (Cartesian)" if curve == "tasks" else ""
                ax.plot(x, [r["solve_mean"] for r in rs], ":", marker=".", color="grey", label="solve, mean" + tag)
                ax.plot(x, [r["model_mean"] + r["assembly_mean"] for r in rs], "-.", marker=".", color="tab:green",
                        label="model + assembly, mean" + tag)
        ax.axhline(BUDGET_MS, color="red", lw=1, label="1 ms budget")
        fitted = f", fitted from {FIT_FROM[curve]}" if curve in FIT_FROM else ""
        ax.set_title(f"{curve}: " + ("increment over none added ∝ sizeᵇ" if curve in ADDED else "cycle ∝ sizeᵇ")
                     + f" (b: exponent{fitted})", fontsize=10)
        ax.set_yscale("log")
        ax.set_ylim(0.015, 12)  # room above the budget line for the legend
        ax.set_xlabel(XLABELS[curve])
        ax.set_ylabel("cycle time [ms]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7.5, loc="upper left", ncol=2 if curve == "tasks" else 1, columnspacing=0.8)
    for ax in list(axes.flat)[len(curves):]:
        ax.axis("off")
    if len(curves) < 6:
        axes.flat[5].text(0, 0.95, summary_text(fit_rows), va="top", family="monospace", fontsize=9,
                          transform=axes.flat[5].transAxes)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def summary_text(fit_rows):
    """The fitted exponents and the sizes at 1 ms, as a small table for the figure."""
    fmt = lambda v, f: "–" if v is None else ">1e6" if v >= 1e6 * (1 - 1e-9) else format(v, f)
    lines = ["fitted exponent b and the size at which", "the fit reaches 1 ms (past the last", "point: extrapolated)", "",
             f"{'':<13}{'b mean':>7}{'b p99':>7}{'1 ms: mean':>11}{'p99':>6}"]
    for f in fit_rows:
        name = f["curve"] + (" joint" if "joint" in f["series"] else " Cart." if f["curve"] == "tasks" else "")
        lines.append(f"{name:<13}{fmt(f['exponent_total_mean'], '.2f'):>7}{fmt(f['exponent_total_p99'], '.2f'):>7}"
                     f"{fmt(f['at_1ms_total_mean'], '.0f'):>11}{fmt(f['at_1ms_total_p99'], '.0f'):>6}")
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------------------

class Tools:
    """Paths of the programs, from the options or the build tree."""

    def __init__(self, args):
        bin_dir = os.path.join(ROOT, "build", "bin")
        self.bench = args.bench or os.path.join(bin_dir, "stride-bench-cycle")
        self.check = args.check or os.path.join(bin_dir, "stride-check")
        self.sim = args.sim or os.path.join(bin_dir, "stride-sim")
        for p in (self.bench, self.check, self.sim):
            if not os.access(p, os.X_OK):
                sys.exit(f"cost_curves: {p} is not an executable (build it, or pass --bench/--check/--sim)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "cost_curves"), help="output folder")
    ap.add_argument("--scratch", help="folder of the variant files (default: a new folder under $TMPDIR)")
    ap.add_argument("--recording", default=RECORDING, help="stride-sim log.csv of a reach_push run")
    ap.add_argument("--repeat", type=int, default=5, help="replays per variant (each cycle: the fastest)")
    ap.add_argument("--quick", action="store_true", help="two points per curve (a test of the script)")
    ap.add_argument("--verify", action="store_true", help="check the outputs afterwards (the ctest)")
    ap.add_argument("--replot", action="store_true", help="fit and plot OUT/results.csv again, measure nothing")
    ap.add_argument("--bench", help="stride-bench-cycle")
    ap.add_argument("--check", help="stride-check")
    ap.add_argument("--sim", help="stride-sim")
    args = ap.parse_args()
    tools = Tools(args)
    os.makedirs(args.out, exist_ok=True)
    if args.scratch:
        os.makedirs(args.scratch, exist_ok=True)
    scratch = args.scratch or tempfile.mkdtemp(prefix="stride_cost_curves_")
    if not args.replot:
        print(f"variant files in {scratch}", flush=True)
    if args.replot:
        results = read_results(os.path.join(args.out, "results.csv"))
    else:
        try:
            results = measure(tools, args, scratch)
        except VariantError as e:
            sys.exit(f"cost_curves: {e}")
        write_csv(os.path.join(args.out, "results.csv"), results)
    fit_rows = fits(results)
    write_csv(os.path.join(args.out, "fits.csv"), fit_rows)
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    title = (f"Control cycle of the walking hierarchy, {os.path.basename(args.recording)} replayed "
             f"(each cycle: fastest of {results[0]['repeat']}); {cpu}, {os.cpu_count()} cores, Release")
    plot(results, fit_rows, os.path.join(args.out, "cost_curves.png"), title)
    for f in fit_rows:
        print(f"{f['curve']:>8} {f['series']:<36} exponents (of the {f['fit']}): mean {f['exponent_total_mean']}, "
              f"p99 {f['exponent_total_p99']}; 1 ms at {f['at_1ms_total_mean']} (mean), {f['at_1ms_total_p99']} (p99)")
    print(f"wrote {args.out}/results.csv, fits.csv, cost_curves.png ({len(results)} variants)")
    if args.verify:
        verify(args.out, QUICK if args.quick else FULL)


def verify(out, points):
    """Checks the outputs: one row per variant with a positive cycle time, the pairs counted by
    stride-check equal to those asked for, and a PNG figure."""
    with open(os.path.join(out, "results.csv")) as f:
        rows = {r["variant"]: r for r in csv.DictReader(f)}
    expected = [label for _, _, _, label, _, _ in variants(points, out)]
    problems = [f"{v}: missing from results.csv" for v in expected if v not in rows]
    problems += [f"{v}: total mean {r['total_mean']} ms" for v, r in rows.items() if not float(r["total_mean"]) > 0]
    problems += [f"pairs_{n}: stride-check reports {rows[f'pairs_{n}']['rows_self_collision']} self_collision rows"
                 for n in points["pairs"] if f"pairs_{n}" in rows and int(rows[f"pairs_{n}"]["rows_self_collision"]) != n]
    problems += [f"dofs_{x}: stride-check reports nv {rows[f'dofs_{x}']['nv']}"
                 for x in (36 + 6 * n for n in points["dofs"]) if f"dofs_{x}" in rows and int(rows[f"dofs_{x}"]["nv"]) != x]
    with open(os.path.join(out, "cost_curves.png"), "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            problems.append("cost_curves.png is not a PNG file")
    if not os.path.getsize(os.path.join(out, "fits.csv")):
        problems.append("fits.csv is empty")
    if problems:
        sys.exit("cost_curves: verification failed:\n  " + "\n  ".join(problems))
    print(f"verified: {len(rows)} variants loaded and replayed, results.csv, fits.csv and cost_curves.png written")


if __name__ == "__main__":
    main()
