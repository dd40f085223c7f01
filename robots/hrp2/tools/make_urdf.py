#!/usr/bin/python3
"""Writes robots/hrp2/hrp2.urdf, the HRP-2-like model, from the tables below.

    /usr/bin/python3 robots/hrp2/tools/make_urdf.py            # rewrite hrp2.urdf next to this folder
    /usr/bin/python3 robots/hrp2/tools/make_urdf.py --check    # also print mass, CoM and sole heights

The URDF is the artefact every engine loads; this script exists so that the right and left sides stay
mirror images and every inertia is computed from the primitive it stands for. Edit the tables here, then
regenerate. Source tags (P published, L public open-licence code, D derived, A our approximation) are
explained in the header written into the URDF.
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
URDF_PATH = os.path.join(HERE, "..", "hrp2.urdf")

# ---------------------------------------------------------------------------------------------------
# Published numbers (P/L) and what is derived from them (D)
# ---------------------------------------------------------------------------------------------------
THIGH = 0.300             # D: 0.3 cos26° + 0.3 cos24° + 0.105 = 0.648702 (L half-sitting base height)
SHANK = 0.300             # D: same identity
ANKLE_TO_SOLE = 0.105     # L: RIGHT_FOOT_SOLE_XYZ = {0, 0, -0.105}
ANKLE_TO_FT = 0.085       # L: RIGHT_FOOT_FORCE_SENSOR_XYZ = {0, 0, -0.085}
HIP_Y = 0.095             # L: feet 0.19 m apart in half-sitting; A: all hip axes at (0, ±0.095, 0)
IMU_XYZ = (-0.13, 0.0, 0.118)   # L: IMU in the chest frame
# Right sole rectangle about the ankle (L: RIGHT_FOOT_SIZES); the left foot is its mirror image.
SOLE_X = (-0.100, 0.130)
SOLE_Y_RIGHT = (-0.075, 0.056)   # (outer, inner)
CORNER_R = 0.005          # A: radius of the four contact spheres per foot

# Joint position limits [rad] (L: hrp2-common.hh JointUtil::create_id_2_limits_map).
LIMITS = {
    "RLEG_JOINT0": (-0.785398, 0.523599), "RLEG_JOINT1": (-0.610865, 0.349066),
    "RLEG_JOINT2": (-2.18166, 0.733038), "RLEG_JOINT3": (-0.0349066, 2.61799),
    "RLEG_JOINT4": (-1.309, 0.733038), "RLEG_JOINT5": (-0.349066, 0.610865),
    "LLEG_JOINT0": (-0.523599, 0.785398), "LLEG_JOINT1": (-0.349066, 0.610865),
    "LLEG_JOINT2": (-2.18166, 0.733038), "LLEG_JOINT3": (-0.0349066, 2.61799),
    "LLEG_JOINT4": (-1.309, 0.733038), "LLEG_JOINT5": (-0.610865, 0.349066),
    "CHEST_JOINT0": (-0.785398, 0.785398), "CHEST_JOINT1": (-0.0872665, 1.0472),
    # the source prints 0.78539 for the upper head-yaw limit; we use 45° = 0.785398 like its other 45° limits
    "HEAD_JOINT0": (-0.785398, 0.785398), "HEAD_JOINT1": (-0.523599, 0.785398),
    "RARM_JOINT0": (-3.14159, 1.0472), "RARM_JOINT1": (-1.65806, 0.174533),
    "RARM_JOINT2": (-1.6057, 1.6057), "RARM_JOINT3": (-2.3911, 0.0349066),
    "RARM_JOINT4": (-1.6057, 1.6057), "RARM_JOINT5": (-1.6057, 1.6057), "RARM_JOINT6": (-1.0, 1.0),
    "LARM_JOINT0": (-3.14159, 1.0472), "LARM_JOINT1": (-0.174533, 1.65806),
    "LARM_JOINT2": (-1.6057, 1.6057), "LARM_JOINT3": (-2.3911, 0.0349066),
    "LARM_JOINT4": (-1.6057, 1.6057), "LARM_JOINT5": (-1.6057, 1.6057), "LARM_JOINT6": (-1.0, 1.0),
}

# Velocity [rad/s] and torque [N m] limits: A, NOT OFFICIAL (velocity ≈ 840 rad/s motor speed / L gear
# ratio; torque = static single-support load of this 58 kg model times a 3–4× dynamic margin).
LEG_VEL_EFFORT = [(2.2, 80), (3.5, 150), (4.7, 200), (4.2, 250), (4.7, 150), (8.0, 100)]
CHEST_VEL_EFFORT = [(4.0, 150), (2.2, 200)]
HEAD_VEL_EFFORT = [(8.4, 10), (8.4, 10)]
ARM_VEL_EFFORT = [(3.8, 60), (3.6, 60), (3.2, 60), (3.4, 40), (5.8, 20), (2.4, 20), (4.2, 10)]

# Half-sitting (L: sot-hrp2 hrp2_14/robot.py.in), used only by --check.
HALF_SITTING_BASE_Z = 0.648702
HALF_SITTING = {
    "LEG": (0.0, 0.0, -0.453786, 0.872665, -0.418879, 0.0),
    "RARM": (0.261799, -0.17453, 0.0, -0.523599, 0.0, 0.0, 0.1),
    "LARM": (0.261799, 0.17453, 0.0, -0.523599, 0.0, 0.0, 0.1),
}

AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}

# ---------------------------------------------------------------------------------------------------
# Inertia of primitives about their own centre, in link axes (diagonal)
# ---------------------------------------------------------------------------------------------------


def box_inertia(m, sx, sy, sz):
    return (m / 12 * (sy**2 + sz**2), m / 12 * (sx**2 + sz**2), m / 12 * (sx**2 + sy**2))


def cylinder_z_inertia(m, r, length):
    across = m * (3 * r**2 + length**2) / 12
    return (across, across, m * r**2 / 2)


def sphere_inertia(m, r):
    i = 2 / 5 * m * r**2
    return (i, i, i)


# ---------------------------------------------------------------------------------------------------
# Geometry helpers: ("box", (sx, sy, sz), xyz) | ("cylinder", (r, length), xyz) | ("sphere", (r,), xyz)
# ---------------------------------------------------------------------------------------------------


def box(sx, sy, sz, xyz, name=None):
    return ("box", (sx, sy, sz), xyz, name)


def cyl(r, length, xyz, name=None):
    return ("cylinder", (r, length), xyz, name)


def sph(r, xyz, name=None):
    return ("sphere", (r,), xyz, name)


class Link:
    """A moving link: mass [kg], CoM [m] and principal inertias [kg m²] in link axes, geometry."""

    def __init__(self, name, mass, com, inertia, inertia_note, collision, visual=None, material="grey"):
        self.name, self.mass, self.com, self.inertia = name, mass, com, inertia
        self.inertia_note = inertia_note
        self.collision = collision
        self.visual = visual if visual is not None else [g[:3] + (None,) for g in collision]
        self.material = material


class Joint:
    def __init__(self, name, parent, child, xyz, axis=None, limits=None, vel_effort=None):
        self.name, self.parent, self.child, self.xyz = name, parent, child, xyz
        self.axis, self.limits, self.vel_effort = axis, limits, vel_effort


def mirror_y(xyz):
    return (xyz[0], -xyz[1], xyz[2])


# ---------------------------------------------------------------------------------------------------
# The model (A values unless tagged)
# ---------------------------------------------------------------------------------------------------
links, joints, frames = [], [], []   # frames: (name, parent link, xyz)

# Waist (root, floating base). Its origin is at hip-pitch height (D). Its collision box stops 45 mm above
# the hip centres, leaving room for the hip-yaw housings.
links.append(Link("BODY", 11.0, (-0.01, 0.0, 0.08), box_inertia(11.0, 0.20, 0.25, 0.15), "box 0.20x0.25x0.15",
                  [box(0.20, 0.25, 0.11, (-0.01, 0.0, 0.10))], material="blue"))


def add_leg(side):
    s = -1.0 if side == "R" else 1.0
    p = side + "LEG_"
    pre = side.lower()
    y_out, y_in = SOLE_Y_RIGHT
    sole_y = (s * -y_out, s * -y_in) if side == "L" else (y_out, y_in)   # (outer, inner) in the foot frame
    ymin, ymax = min(sole_y), max(sole_y)
    foot_cx = 0.5 * (SOLE_X[0] + SOLE_X[1])
    foot_cy = 0.5 * (ymin + ymax)
    foot_dx = SOLE_X[1] - SOLE_X[0]
    foot_dy = ymax - ymin
    # Foot box for self-collision and drawing: it stops 5 mm above the sole plane so that only the
    # corner spheres can touch the ground.
    foot_box_h = 0.045
    foot_box_z = -ANKLE_TO_SOLE + CORNER_R + foot_box_h / 2
    corners = []
    for fx, xn in ((SOLE_X[1], "f"), (SOLE_X[0], "b")):
        for fy in (ymin, ymax):
            yn = "r" if fy == ymin else "l"
            corners.append(sph(CORNER_R, (fx, fy, -ANKLE_TO_SOLE + CORNER_R), f"{pre}_sole_corner_{xn}{yn}"))
    specs = [
        # name suffix, mass, com, inertia, note, collision
        ("LINK0", 1.2, (0.0, 0.0, 0.02), box_inertia(1.2, 0.08, 0.08, 0.08), "box 0.08^3",
         [box(0.08, 0.08, 0.035, (0.0, 0.0, 0.0225))]),
        ("LINK1", 0.6, (0.0, 0.0, 0.0), box_inertia(0.6, 0.08, 0.08, 0.08), "box 0.08^3",
         [sph(0.035, (0.0, 0.0, 0.0))]),
        ("LINK2", 3.2, (0.0, 0.0, -0.12), cylinder_z_inertia(3.2, 0.05, THIGH), "cylinder r=0.05 L=0.30",
         [cyl(0.05, 0.20, (0.0, 0.0, -0.15))]),
        ("LINK3", 2.0, (0.0, 0.0, -0.12), cylinder_z_inertia(2.0, 0.05, SHANK), "cylinder r=0.05 L=0.30",
         [cyl(0.05, 0.20, (0.0, 0.0, -0.15))]),
        ("LINK4", 0.6, (0.0, 0.0, 0.0), box_inertia(0.6, 0.08, 0.08, 0.08), "box 0.08^3",
         [sph(0.035, (0.0, 0.0, 0.0))]),
        ("LINK5", 1.2, (foot_cx, foot_cy, -0.07), box_inertia(1.2, foot_dx, foot_dy, 0.05),
         f"box {foot_dx:.3f}x{foot_dy:.3f}x0.05",
         [box(foot_dx, foot_dy, foot_box_h, (foot_cx, foot_cy, foot_box_z), f"{pre}_foot_box")] + corners),
    ]
    # Joint origins in the parent joint frame at q=0 and axes (P/L structure, D lengths).
    origins = [(0.0, s * HIP_Y, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, -THIGH), (0.0, 0.0, -SHANK),
               (0.0, 0.0, 0.0)]
    axes = ["z", "x", "y", "y", "y", "x"]
    parent = "BODY"
    for i, (suffix, m, com, inertia, note, coll) in enumerate(specs):
        lname = p + suffix
        vis = None
        if suffix == "LINK5":   # draw the foot as a plate down to the sole, not the corner spheres
            vis = [box(foot_dx, foot_dy, 0.05, (foot_cx, foot_cy, -ANKLE_TO_SOLE + 0.025))]
        elif suffix in ("LINK2", "LINK3"):
            vis = [cyl(0.05, 0.30, (0.0, 0.0, -0.15))]
        links.append(Link(lname, m, com, inertia, note, coll, vis, "grey" if suffix != "LINK5" else "dark"))
        jname = p + f"JOINT{i}"
        joints.append(Joint(jname, parent, lname, origins[i], axes[i], LIMITS[jname], LEG_VEL_EFFORT[i]))
        parent = lname
    frames.append((f"{pre}_ankle_ft", parent, (0.0, 0.0, -ANKLE_TO_FT)))
    frames.append((f"{pre}_sole", parent, (0.0, 0.0, -ANKLE_TO_SOLE)))


add_leg("R")
add_leg("L")

# Chest and head.
links.append(Link("CHEST_LINK0", 1.0, (0.0, 0.0, 0.0), box_inertia(1.0, 0.08, 0.08, 0.08), "box 0.08^3",
                  [cyl(0.08, 0.14, (0.0, 0.0, -0.08))]))
joints.append(Joint("CHEST_JOINT0", "BODY", "CHEST_LINK0", (0.0, 0.0, 0.32), "z", LIMITS["CHEST_JOINT0"],
                    CHEST_VEL_EFFORT[0]))
# Torso: the mass sits high (computers and batteries of the upper chest), so its CoM is above the
# centre of the collision box, which stops at the neck. CoM x = 0 puts the half-sitting CoM of the whole
# robot above the ankles (L: COM_DES x = 0.01 with the ankles at x = 0.0095).
links.append(Link("CHEST_LINK1", 18.0, (0.0, 0.0, 0.18), box_inertia(18.0, 0.30, 0.35, 0.35),
                  "box 0.30x0.35x0.35", [box(0.30, 0.35, 0.26, (-0.03, 0.0, 0.13))], material="blue"))
joints.append(Joint("CHEST_JOINT1", "CHEST_LINK0", "CHEST_LINK1", (0.0, 0.0, 0.0), "y", LIMITS["CHEST_JOINT1"],
                    CHEST_VEL_EFFORT[1]))
frames.append(("torso", "CHEST_LINK1", (0.0, 0.0, 0.0)))
frames.append(("imu", "CHEST_LINK1", IMU_XYZ))

links.append(Link("HEAD_LINK0", 0.2, (0.0, 0.0, 0.0), cylinder_z_inertia(0.2, 0.04, 0.06), "cylinder r=0.04 L=0.06",
                  [cyl(0.03, 0.02, (0.0, 0.0, 0.0))]))
joints.append(Joint("HEAD_JOINT0", "CHEST_LINK1", "HEAD_LINK0", (0.0, 0.0, 0.27), "z", LIMITS["HEAD_JOINT0"],
                    HEAD_VEL_EFFORT[0]))
links.append(Link("HEAD_LINK1", 2.0, (0.0, 0.0, 0.10), box_inertia(2.0, 0.20, 0.20, 0.22), "box 0.20x0.20x0.22",
                  [box(0.20, 0.20, 0.22, (0.0, 0.0, 0.13))], material="dark"))
joints.append(Joint("HEAD_JOINT1", "HEAD_LINK0", "HEAD_LINK1", (0.0, 0.0, 0.0), "y", LIMITS["HEAD_JOINT1"],
                    HEAD_VEL_EFFORT[1]))
# Camera: x is the optical axis, y left, z up (aligned with the head at q=0), on the face of the head.
frames.append(("gaze", "HEAD_LINK1", (0.10, 0.0, 0.13)))


def add_arm(side):
    s = -1.0 if side == "R" else 1.0
    p = side + "ARM_"
    pre = side.lower()
    specs = [
        ("LINK0", 0.8, (0.0, 0.0, 0.0), box_inertia(0.8, 0.08, 0.08, 0.08), "box 0.08^3",
         [sph(0.045, (0.0, 0.0, 0.0))]),
        ("LINK1", 0.4, (0.0, 0.0, 0.0), box_inertia(0.4, 0.06, 0.06, 0.06), "box 0.06^3",
         [cyl(0.03, 0.04, (0.0, 0.0, -0.05))]),
        ("LINK2", 1.1, (0.0, 0.0, -0.125), cylinder_z_inertia(1.1, 0.04, 0.25), "cylinder r=0.04 L=0.25",
         [cyl(0.04, 0.15, (0.0, 0.0, -0.145))]),
        ("LINK3", 0.6, (0.0, 0.0, -0.10), cylinder_z_inertia(0.6, 0.035, 0.20), "cylinder r=0.035 L=0.20",
         [cyl(0.035, 0.17, (0.0, 0.0, -0.125))]),
        ("LINK4", 0.4, (0.0, 0.0, 0.0), box_inertia(0.4, 0.06, 0.06, 0.06), "box 0.06^3",
         [sph(0.03, (0.0, 0.0, 0.0))]),
        ("LINK5", 0.3, (0.0, 0.0, -0.03), box_inertia(0.3, 0.06, 0.06, 0.06), "box 0.06^3",
         [box(0.05, 0.08, 0.08, (-0.005, 0.0, -0.07))]),
        ("LINK6", 0.5, (0.02, 0.0, -0.08), box_inertia(0.5, 0.04, 0.08, 0.12), "box 0.04x0.08x0.12",
         [box(0.02, 0.06, 0.10, (0.035, 0.0, -0.10))]),
    ]
    origins = [(0.0, s * 0.25, 0.18), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, -0.25), (0.0, 0.0, -0.25),
               (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)]
    axes = ["y", "x", "z", "y", "z", "y", "y"]
    parent = "CHEST_LINK1"
    for i, (suffix, m, com, inertia, note, coll) in enumerate(specs):
        lname = p + suffix
        vis = None
        if suffix == "LINK2":
            vis = [cyl(0.04, 0.21, (0.0, 0.0, -0.125))]
        elif suffix == "LINK3":
            vis = [cyl(0.035, 0.21, (0.0, 0.0, -0.125))]
        links.append(Link(lname, m, com, inertia, note, coll, vis))
        jname = p + f"JOINT{i}"
        joints.append(Joint(jname, parent, lname, origins[i], axes[i], LIMITS[jname], ARM_VEL_EFFORT[i]))
        parent = lname
        if suffix == "LINK5":
            # The hand frame rides on the wrist-pitch link, so the gripper joint does not move it.
            frames.append((f"{pre}_hand", lname, (0.0, 0.0, -0.17)))


add_arm("R")
add_arm("L")

# ---------------------------------------------------------------------------------------------------
# Writer
# ---------------------------------------------------------------------------------------------------


def fmt(x):
    if abs(x) < 1e-15:
        return "0"
    return f"{x:.10g}"


def vec(v):
    return " ".join(fmt(c) for c in v)


HEADER = """<?xml version="1.0"?>
<!--
  HRP-2-like humanoid (Stride project). NOT the official HRP-2 model: no public HRP-2 model exists under an
  open licence, so this one is authored from published numbers and our own approximations. Generated by
  robots/hrp2/tools/make_urdf.py: edit the tables there and regenerate.

  Conventions: 30 revolute joints, axes yaw = z, roll = x, pitch = y, x forward, z up; every frame is aligned
  with the world at q = 0. Root link BODY is the floating base (loaders add the free flyer; no world link).
  Units SI. All inertias are diagonal about the link CoM, in link axes.

  Source tags: P published paper/specification, L public open-licence code (numbers only), D derived by
  arithmetic from P/L, A our approximation (non-official).
    P  Kaneko et al., "Humanoid robot HRP-2", ICRA 2004: 30 DoF (legs 6x2, arms 6x2, hands 1x2, chest 2,
       neck 2), 58 kg, about 1.54 m tall.
    L  joint names and order, axes convention: sot-torque-control (LGPL-3) hrp2-common.hh, robot_data_test.py.
    L  joint position limits [rad]: sot-torque-control hrp2-common.hh (head-yaw upper limit printed 0.78539
       there, taken as 0.785398 = 45 deg).
    L  ankle -> sole 0.105 m (r_sole/l_sole); ankle -> F/T sensor 0.085 m (r_ankle_ft/l_ankle_ft);
       IMU at (-0.13, 0, 0.118) in the chest frame (imu): hrp2-common.hh, sot-hrp2 hrp2.py.
    L  sole rectangle about the ankle, right foot x in [-0.100, 0.130], y in [-0.075 (outer), 0.056 (inner)],
       left foot mirrored: sot-torque-control test_balance_ctrl_sim_conf.py (RIGHT/LEFT_FOOT_SIZES).
    L  feet 0.19 m apart in half-sitting (ankles at y = +-0.095): jrl-walkgen / sot scripts.
    L  half-sitting: legs (0, 0, -0.453786, 0.872665, -0.418879, 0), base z 0.648702: sot-hrp2 robot.py.in.
    D  thigh = shank = 0.300 m: 0.3 cos(26 deg) + 0.3 cos(24 deg) + 0.105 = 0.648702 (the L base height),
       which also puts the root origin at hip-pitch height.
    A  hip axes all at (0, +-0.095, 0) on the root (the real crotch is cantilevered; no public split).
    A  upper body: chest-yaw axis 0.32 m above the hips, neck 0.27 m above the chest, shoulders at
       (0, +-0.25, 0.18) in the chest, upper arm 0.25 m, forearm 0.25 m, hand point 0.17 m below the wrist,
       gaze camera 0.10 m ahead of and 0.13 m above the head-pitch axis; total height 1.535 m (P: ~1.54).
    A  gripper joint axis = y (pitch) at the wrist.
    A  all masses (sum 58.0 kg, the P total: legs 2 x 8.8, arms 2 x 4.1, chest + torso 19, head 2.2,
       waist 11), CoM positions and inertias (each from the primitive named next to it, floor 1e-4 kg m2,
       triangle inequality holds). Half-sitting CoM 0.8145 m high (L: 0.81 standing, 0.814 walking).
    A  velocity and effort limits: NOT OFFICIAL (no public data). Velocity ~ 840 rad/s motor speed over the
       L gear ratios; effort = static single-support load of this model times a 3-4x margin.
    A  no rotor inertia (armature 0), damping 0, friction 0 on every joint (ODE cannot model them; MuJoCo
       would turn them into passive forces).
    A  collision: primitives only. Each foot touches the ground through four spheres of radius 0.005 named
       <r|l>_sole_corner_<f|b><r|l> (front/back, right/left in the foot frame), centred at the sole corners
       0.100 m below the ankle, so their bottoms lie on the sole plane. The foot boxes (<r|l>_foot_box) stop
       5 mm above the sole plane and are meant for self-collision only. Only parent-child pairs of links
       overlap (around their shared joint), at q = 0 and in half-sitting: exclude parent-child pairs from
       self-collision (MuJoCo does so by default).
  Fixed frames (merged into their parent by loaders): r_sole, l_sole, r_ankle_ft, l_ankle_ft, r_hand, l_hand,
  torso, imu, gaze (x = optical axis).
-->
"""


def geometry_xml(kind, dims):
    if kind == "box":
        return f'<box size="{vec(dims)}"/>'
    if kind == "cylinder":
        return f'<cylinder radius="{fmt(dims[0])}" length="{fmt(dims[1])}"/>'
    return f'<sphere radius="{fmt(dims[0])}"/>'


def write_urdf(path):
    out = [HEADER, '<robot name="hrp2">', "",
           '  <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>',
           '  <material name="blue"><color rgba="0.25 0.35 0.65 1"/></material>',
           '  <material name="dark"><color rgba="0.25 0.25 0.28 1"/></material>', ""]
    by_child = {j.child: j for j in joints}
    for link in links:
        j = by_child.get(link.name)
        if j is not None:
            lo, hi = j.limits
            vel, eff = j.vel_effort
            out.append(f'  <joint name="{j.name}" type="revolute">')
            out.append(f'    <parent link="{j.parent}"/>')
            out.append(f'    <child link="{j.child}"/>')
            out.append(f'    <origin xyz="{vec(j.xyz)}" rpy="0 0 0"/>')
            out.append(f'    <axis xyz="{vec(AXES[j.axis])}"/>')
            out.append(f'    <limit lower="{fmt(lo)}" upper="{fmt(hi)}" velocity="{fmt(vel)}" effort="{fmt(eff)}"/>'
                       '  <!-- velocity, effort: A, non-official -->')
            out.append('    <dynamics damping="0" friction="0"/>')
            out.append("  </joint>")
        ixx, iyy, izz = link.inertia
        out.append(f'  <link name="{link.name}">')
        out.append("    <inertial>")
        out.append(f'      <origin xyz="{vec(link.com)}" rpy="0 0 0"/>')
        out.append(f'      <mass value="{fmt(link.mass)}"/>')
        out.append(f'      <inertia ixx="{fmt(ixx)}" ixy="0" ixz="0" iyy="{fmt(iyy)}" iyz="0" izz="{fmt(izz)}"/>'
                   f'  <!-- {link.inertia_note} -->')
        out.append("    </inertial>")
        for kind, dims, xyz, _ in link.visual:
            out.append("    <visual>")
            out.append(f'      <origin xyz="{vec(xyz)}" rpy="0 0 0"/>')
            out.append(f"      <geometry>{geometry_xml(kind, dims)}</geometry>")
            out.append(f'      <material name="{link.material}"/>')
            out.append("    </visual>")
        for kind, dims, xyz, name in link.collision:
            out.append(f'    <collision name="{name}">' if name else "    <collision>")
            out.append(f'      <origin xyz="{vec(xyz)}" rpy="0 0 0"/>')
            out.append(f"      <geometry>{geometry_xml(kind, dims)}</geometry>")
            out.append("    </collision>")
        out.append("  </link>")
        for fname, parent, xyz in frames:
            if parent == link.name:
                out.append(f'  <joint name="{fname}_joint" type="fixed">')
                out.append(f'    <parent link="{parent}"/>')
                out.append(f'    <child link="{fname}"/>')
                out.append(f'    <origin xyz="{vec(xyz)}" rpy="0 0 0"/>')
                out.append("  </joint>")
                out.append(f'  <link name="{fname}"/>')
        out.append("")
    out.append("</robot>")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


# ---------------------------------------------------------------------------------------------------
# Self-check: total mass, half-sitting CoM and sole heights by forward kinematics of the tables
# ---------------------------------------------------------------------------------------------------


def rot(axis, q):
    c, s = math.cos(q), math.sin(q)
    if axis == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def half_sitting_q():
    q = {}
    for side in "RL":
        for i, v in enumerate(HALF_SITTING["LEG"]):
            q[f"{side}LEG_JOINT{i}"] = v
        for i, v in enumerate(HALF_SITTING[side + "ARM"]):
            q[f"{side}ARM_JOINT{i}"] = v
    return q


def check():
    q = half_sitting_q()
    pose = {"BODY": (np.eye(3), np.array([0.0, 0.0, HALF_SITTING_BASE_Z]))}
    pending = list(joints)
    while pending:
        for j in list(pending):
            if j.parent in pose:
                R, p = pose[j.parent]
                pose[j.child] = (R @ rot(j.axis, q.get(j.name, 0.0)), p + R @ np.array(j.xyz))
                pending.remove(j)
    mass = sum(link.mass for link in links)
    com = sum(link.mass * (pose[link.name][1] + pose[link.name][0] @ np.array(link.com)) for link in links) / mass
    for fname, parent, xyz in frames:
        R, p = pose[parent]
        pose[fname] = (R, p + R @ np.array(xyz))
    print(f"total mass {mass:.12f} kg")
    print(f"half-sitting CoM {com[0]:.6f} {com[1]:.6f} {com[2]:.6f}")
    for f in ("r_sole", "l_sole", "r_hand", "l_hand", "gaze"):
        print(f"{f:7s} {pose[f][1][0]:+.6f} {pose[f][1][1]:+.6f} {pose[f][1][2]:+.9f}")
    for link in links:
        i = sorted(link.inertia)
        assert i[0] >= 1e-4 and i[0] + i[1] >= i[2], link.name


if __name__ == "__main__":
    write_urdf(URDF_PATH)
    if "--check" in sys.argv:
        check()
