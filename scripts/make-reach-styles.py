#!/usr/bin/env python3
# Authoring aid for styles/reach/*.style (not part of the build): writes the lattice of base
# motions with goal lines that the style loader solves by IK. `scripts/make-reach-styles.py`
# rewrites both styles; check them with `shaker validate styles/reach/*.style`, look at them with
# `shaker preview`, and run the reach sweeps (tests/motion/reach_model_test.cc).
import os, sys

LATTICE_X = {"side": -0.45, "across": 0.15}
LATTICE_Y = {"low": 0.2, "mid": 1.05, "high": 1.8}
LATTICE_Z = {"near": 0.3, "far": 0.6}

# Per (height, distance, side): lean (deg forward flexion of the spine), twist (+ left), tilt
# (+ leans to the right), and for low targets the root's pitch, drop and shift back.
def body(hy, dz, sx, s):
    lean = {"high": {"near": -4, "far": 12}, "mid": {"near": 6, "far": 20},
            "low": {"near": LOW["lean_near"], "far": LOW["lean_far"]}}[hy][dz]
    twist = {"side": -12, "across": 24}[sx]
    tilt = {"side": 6, "across": -2}[sx]
    root_pitch, drop, back = 0.0, 0.0, 0.0
    if hy == "low":
        root_pitch = {"near": LOW["pitch_near"], "far": LOW["pitch_far"]}[dz]
        drop = {"near": LOW["drop_near"], "far": LOW["drop_far"]}[dz]
        back = {"near": LOW["back_near"], "far": LOW["back_far"]}[dz]
    # The low reaches are already bent as far as they go: a style's extra lean is above them.
    factor = 1.0 if hy == "low" else s["lean"]
    lean *= factor; twist *= s["twist"]; root_pitch *= factor
    return lean, twist, tilt, root_pitch, drop, back

def key_lines(t, lean, twist, tilt, pitch, drop, back, target, comment, feet):
    out = ["  key %s%s" % (fmt(t), ("                      # " + comment) if comment else "")]
    out.append("    Waist      0 %s %s  %s 0 0" % (fmt(1.0 - drop), fmt(-back), fmt(pitch)))
    out.append("    Abdomen    %s %s %s" % (fmt(twist), fmt(0.6 * lean), fmt(tilt)))
    out.append("    Chest      %s" % fmt(0.4 * lean))
    # The free arm hangs: as the trunk bends forward it swings forward from the shoulder.
    out.append("    L_Bicep    0 %s 0" % fmt(-0.9 * (pitch + lean) if pitch + lean > 0 else 0.0))
    # (bent at the elbow when the trunk is far over, so that the hand stays off the floor)
    out.append("    L_Forearm  %s 0" % fmt(-0.45 * (pitch + lean) if pitch + lean > 30 else -6))
    if target is not None:
        out.append("    goal R_Hand.palm %s %s %s" % tuple(fmt(v) for v in target))
        out.append("    goal Head.eyes aim %s %s %s" % tuple(fmt(v) for v in target))
    if feet:
        for h, p in (("L_Foot.heel", (0.09, 0.02, -0.05)), ("L_Foot.ball", (0.09, 0.02, 0.14)),
                     ("R_Foot.heel", (-0.09, 0.02, -0.05)), ("R_Foot.ball", (-0.09, 0.02, 0.14))):
            out.append("    goal %s %s %s %s" % ((h,) + tuple(fmt(v) for v in p)))
    out.append("  end")
    return out

def fmt(v):
    s = ("%.3f" % v).rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s

def rest_key(t, comment):
    return ["  key %s                      # %s" % (fmt(t), comment),
            "    Waist      0 1 0  0 0 0", "    Abdomen    0 0 0", "    Chest      0",
            "    Neck       0 0", "    Head       0 0 0", "    R_Shoulder 0 0", "    R_Bicep    0 0 0",
            "    R_Forearm  0 0", "    R_Hand     0 0", "    L_Bicep    0 0 0", "    L_Forearm  0 0",
            "    L_Thigh    0 0 0", "    L_Shin     0", "    L_Foot     0 0 0",
            "    R_Thigh    0 0 0", "    R_Shin     0", "    R_Foot     0 0 0", "  end"]

# MODEL=catch writes styles/catch/ instead: the same lattice under the catch model's key-time
# names (grasp for touch, secure for release), quicker and with a short hold.
MODEL = os.environ.get("MODEL", "reach")
TOUCH, RELEASE = ("grasp", "secure") if MODEL == "catch" else ("touch", "release")

def base_motion(name, hy, dz, sx, s):
    target = (LATTICE_X[sx], LATTICE_Y[hy], LATTICE_Z[dz])
    lean, twist, tilt, pitch, drop, back = body(hy, dz, sx, s)
    touch = s["touch"] + (0.2 if hy == "low" else 0.0)
    release = touch + s["hold"]
    end = release + s["settle"] + (0.2 if hy == "low" else 0.0)
    feet = hy == "low"
    lines = ["base-motion %s" % name, "  fps 30",
             "  key-times start 0 %s %s %s %s end %s" % (TOUCH, fmt(touch), RELEASE, fmt(release), fmt(end)),
             "  handedness right",
             "  footstep L_Foot lift-off none heel-strike 0 toe-strike 0",
             "  footstep R_Foot lift-off none heel-strike 0 toe-strike 0",
             "  annotation target %s %s %s" % tuple(fmt(v) for v in target), ""]
    lines += rest_key(0, "start: rest")
    a = s["anticipation"]
    if a:
        # The body gathers before the arm goes: a small counter-move of the spine.
        lines += ["  key %s                    # anticipation" % fmt(a * touch),
                  "    Abdomen    %s %s 0" % (fmt(-0.2 * twist), fmt(-3 if hy != "low" else 4)),
                  "  end"]
    # On the way: the spine (and the root) partway there; low reaches go down in two steps, so
    # that the loader's IK follows the legs from one key to the next.
    fractions = [0.3, 0.55, 0.8] if hy == "low" else [0.6]
    first = a * touch if a else 0.0
    for i, f in enumerate(fractions):
        t = first + (s["mid"] * touch - first) * (i + 1) / len(fractions)
        lines += key_lines(t, f * lean, min(1, f + 0.1) * twist, f * tilt, f * pitch, f * drop,
                           f * back, None, "on the way", feet)
    lines += key_lines(touch, lean, twist, tilt, pitch, drop, back, target, "touch: the palm on the target", feet)
    lines += key_lines(release, lean, twist, tilt, pitch, drop, back, target, "release", feet)
    lines += rest_key(end, "end: back at rest")
    lines += ["end", ""]
    return lines

import json, os
LOW = dict(lean_near=60, lean_far=62, pitch_near=55, pitch_far=60, drop_near=0.18, drop_far=0.15,
           back_near=0.15, back_far=0.12)
LOW.update(json.loads(os.environ.get("LOW", "{}")))
ONLY = os.environ.get("ONLY")
STYLES = {
    "default": dict(lean=1.0, twist=1.0, touch=1.0, hold=0.5, settle=0.9, mid=0.55, anticipation=0.0,
                    gaze_from=0.5, duration="proportional",
                    title="reach, default style: a calm, deliberate reach. The eyes find the target first,\n# the spine turns and leans as far as the target asks, the palm settles on it, holds, and the\n# body returns to rest."),
    "eager": dict(lean=1.15, twist=1.25, touch=0.8, hold=0.4, settle=0.6, mid=0.55, anticipation=0.0,
                  gaze_from=0.5, duration="fast-as-possible",
                  title="reach, eager style: quick and committed. The whole upper body goes for the target —\n# more lean and twist than the default style — a short touch, and a brisk return."),
}

if MODEL == "catch":
    STYLES = {
        "default": dict(lean=1.0, twist=1.1, touch=0.7, hold=0.2, settle=0.8, mid=0.55,
                        anticipation=0.0, gaze_from=0.3, duration="fast-as-possible",
                        title="catch, default style: the reach lattice played quickly — the eyes on the hand\n# early, the palm out to meet the body, a short hold as it is taken, and back to rest."),
    }

def style(name):
    s = STYLES[name]
    out = ["# " + s["title"],
           "# Format: docs/style-format.md. Angles in degrees in each joint's native DOFs (humanoid.md).",
           "#",
           "# Key-times (canonical time in brackets):",
           "#   start   [0]  at rest",
           "#   %-7s [1]  the palm on the target (goal achieved)" % TOUCH,
           "#   %-7s [2]  the palm leaves the target (goal released)" % RELEASE,
           "#   end     [3]  back at rest",
           "#",
           "# Base motions: a lattice of right-handed reaches, one per target point (the `target`",
           "# annotation, metres in the actor's frame: x left, y up, z forward) — side/across x",
           "# {-0.45, 0.15}, low/mid/high y {0.2, 1.05, 1.8}, near/far z {0.3, 0.6}. The left hand",
           "# mirrors them. Each key gives the spine (and, for low targets, the root) explicitly and",
           "# the palm, the gaze and, where the root moves, the feet as goals: the loader solves the",
           "# arm, the head and the legs by IK.",
           "", "style %s" % name, "motion-model %s" % MODEL, "character humanoid", "",
           "transition", "  duration %s" % s["duration"], "  geometry pose-to-pose", "  enter 1", "  exit 2", "end", "",
           "# The eyes follow the hand from half-way to the touch until it lets go.",
           "invariant gaze-on-hand", "  kind aim", "  handle Head.eyes", "  target R_Hand.palm",
           "  axis 0 0 1", "  during %s 2" % fmt(s["gaze_from"]), "end", ""]
    for hy in ("low", "mid", "high"):
        for dz in ("near", "far"):
            for sx in ("side", "across"):
                n = "%s-%s-%s" % (hy, dz, sx)
                if ONLY and n != ONLY: continue
                out += base_motion(n, hy, dz, sx, s)
    return "\n".join(out)

OUT = os.environ.get("OUT", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "styles", MODEL))
for n in STYLES:
    open("%s/%s.style" % (OUT, n), "w").write(style(n))
