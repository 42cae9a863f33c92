#!/usr/bin/env python3
# Authoring aid for styles/peer/*.style (not part of the build): writes each style's lattice of
# gaze base motions — azimuth x elevation, seen from the eyes at rest — keyed with the torso given
# explicitly and `goal Head.eyes aim` lines that the style loader solves by IK for the neck and
# head. `scripts/make-peer-styles.py` rewrites the three styles (the thesis' peer-normal as
# `default`, peer-stealthy, peer-fast); check them with `shaker validate styles/peer/*.style` and
# run the peer sweeps (tests/motion/peer_model_test.cc).
import math
import os
import sys

AZIMUTHS = [-90, -45, 0, 45, 90]     # degrees, + to the actor's left
ELEVATIONS = [-70, -35, 0, 40]       # degrees, + up
EYES = (0.0, 1.7, 0.08)              # Head.eyes at rest (docs/style-format.md)
DISTANCE = 1.5                       # metres from the eyes to each annotated target

STYLES = {
    "default": dict(
        title="the thesis' peer-normal: the head leads, the chest follows a little; a plain look",
        look=0.7, away=1.7, end=2.5, twist=0.3, hunch=0.0, lean=1.0, mid=0.4,
        duration="proportional"),
    "stealthy": dict(
        title="the thesis' peer-stealthy: a slow, exaggerated look, hunched forward, the body "
              "turning more",
        look=1.5, away=2.7, end=4.0, twist=0.38, hunch=5.0, lean=1.3, mid=0.4,
        duration="proportional"),
    "fast": dict(
        title="the thesis' peer-fast: the actor whips about to locate the target, most of the "
              "turn in the first half",
        look=0.35, away=1.05, end=1.5, twist=0.3, hunch=0.0, lean=1.0, mid=0.75,
        duration="proportional"),
}


def fmt(v):
    s = ("%.5f" % v).rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def target(az, el):
    a, e = math.radians(az), math.radians(el)
    d = (math.sin(a) * math.cos(e), math.sin(e), math.cos(a) * math.cos(e))
    return tuple(EYES[i] + DISTANCE * d[i] for i in range(3))


def torso(az, el, s, f):
    """Abdomen (twist, forward lean, tilt) and chest bend at fraction f of the way to the look."""
    twist = s["twist"] * az
    lean = (-0.12 * el if el < 0 else -0.05 * el) * s["lean"] + s["hunch"]
    chest = (-0.2 * el if el < 0 else -0.12 * el) * s["lean"] + s["hunch"]
    return (f * twist, f * lean + (1 - f) * 0.0, 0.0), f * chest


def key(t, comment, az, el, s, f, goal):
    (tw, ln, tl), ch = torso(az, el, s, f)
    out = ["  key %s%s" % (fmt(t), ("                    # " + comment) if comment else ""),
           "    Abdomen    %s %s %s" % (fmt(tw), fmt(ln), fmt(tl)),
           "    Chest      %s" % fmt(ch)]
    if goal:
        out.append("    goal Head.eyes aim %s %s %s" % tuple(fmt(v) for v in target(az, el)))
    if f == 0.0:
        out += ["    Neck       0 0", "    Head       0 0 0"]
    out.append("  end")
    return out


def base_motion(az, el, s):
    name = "az%s-el%s" % (("m%d" % -az) if az < 0 else az, ("m%d" % -el) if el < 0 else el)
    lines = ["base-motion %s" % name, "  fps 30",
             "  key-times start 0 look %s away %s end %s" % (fmt(s["look"]), fmt(s["away"]),
                                                             fmt(s["end"])),
             "  footstep L_Foot lift-off none heel-strike 0 toe-strike 0",
             "  footstep R_Foot lift-off none heel-strike 0 toe-strike 0",
             "  annotation target %s %s %s" % tuple(fmt(v) for v in target(az, el)), ""]
    lines += key(0, "start: rest", az, el, s, 0.0, False)
    lines += key(0.5 * s["look"], "on the way", az, el, s, s["mid"], False)
    lines += key(s["look"], "look: the eyes on the target", az, el, s, 1.0, True)
    lines += key(s["away"], "away: the hold ends", az, el, s, 1.0, True)
    lines += key(0.5 * (s["away"] + s["end"]), "on the way back", az, el, s, 0.3, False)
    lines += key(s["end"], "end: rest", az, el, s, 0.0, False)
    lines.append("end")
    return lines


def style_text(name, s):
    lines = ["# peer, %s style: %s." % (name, s["title"]),
             "# Written by scripts/make-peer-styles.py; format: docs/style-format.md.",
             "#",
             "# Key-times (canonical time in brackets):",
             "#   start [0]  at rest",
             "#   look  [1]  the eyes on the target (goal achieved)",
             "#   away  [2]  the hold ends, the actor looks away (goal released)",
             "#   end   [3]  back at rest",
             "#",
             "# Base motions: a lattice of gazes, azimuth %s x elevation %s degrees seen from the"
             % ("/".join(map(str, AZIMUTHS)), "/".join(map(str, ELEVATIONS))),
             "# eyes at rest (0 1.7 0.08), each annotated with the point %s m away it looks at."
             % fmt(DISTANCE),
             "# The torso is keyed; the neck and head are solved by IK from the aim goals.",
             "",
             "style %s" % name, "motion-model peer", "character humanoid", "",
             "transition",
             "  duration %s" % s["duration"],
             "  geometry pose-to-pose",
             "  enter 1                  # the transition into peer ends at 'look'",
             "  exit 2                   # a transition out may begin at 'away'",
             "end", ""]
    for el in ELEVATIONS:
        for az in AZIMUTHS:
            lines += base_motion(az, el, s)
            lines.append("")
    return "\n".join(lines)


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "styles", "peer")
    for name, s in STYLES.items():
        with open(os.path.join(root, name + ".style"), "w") as f:
            f.write(style_text(name, s))
    return 0


if __name__ == "__main__":
    sys.exit(main())
