#!/usr/bin/env python3
# Authoring aid for styles/foot-shuffle/*.style (not part of the build): writes each style's
# lattice of shuffles — displacement x {-0.5, 0, 0.5} m, z {-0.5, 0, 0.5} m, turn {-60, 0, 60}
# degrees, every one led by the left foot (the model mirrors them for a right lead) — keyed with
# the root explicitly and `goal` lines putting each foot's heel and ball where it stands or
# swings, which the style loader solves by IK for the legs. Every foot placement and the root's
# path are linear in the lattice parameters, so the model's trilinear blend lands the actor
# where asked. `scripts/make-foot-shuffle-styles.py` rewrites both styles; check them with
# `shaker validate styles/foot-shuffle/*.style` and run tests/motion/foot_shuffle_model_test.cc.
import math
import os
import sys

DISPLACEMENTS = [-0.5, 0.0, 0.5]
TURNS = [-60, 0, 60]
# The humanoid's heel and ball at rest (docs/humanoid.md), the left foot; the right mirrors x.
HEEL = (0.09, 0.02, -0.05)
BALL = (0.09, 0.02, 0.14)
ANKLE_ABOVE = 0.05           # the ankle above heel and ball
HIP = (0.09, -0.07, 0.0)     # the hip from the root
LEG = 0.86                   # hip to ankle, straight
FPS = 30.0

STYLES = {
    "default": dict(
        title="four small shuffling steps, left right left right, each foot moving half the way "
              "each time; unhurried",
        steps=[("L", 0.5), ("R", 0.5), ("L", 1.0), ("R", 1.0)],
        ready=0.3, swing=0.42, support=0.16, settle=0.45, lift=0.035, sway=0.03, crouch=0.02),
    "brisk": dict(
        title="three quick steps, left half-way, right all the way, left closing up",
        steps=[("L", 0.5), ("R", 1.0), ("L", 1.0)],
        ready=0.2, swing=0.3, support=0.18, settle=0.3, lift=0.045, sway=0.02, crouch=0.03),
}


def fmt(v):
    s = ("%.5f" % v).rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def frame(f, dx, dz, turn):
    """The actor's frame a fraction f of the way: origin (x, z) and facing (radians)."""
    return (f * dx, f * dz, f * math.radians(turn))


def to_world(fr, p):
    x, z, a = fr
    c, s = math.cos(a), math.sin(a)
    return (x + p[0] * c + p[2] * s, p[1], z - p[0] * s + p[2] * c)


def side(foot, p):
    return p if foot == "L" else (-p[0], p[1], p[2])


def placement(foot, f, shift, up=0.0):
    fr = frame(f, *shift)
    heel, ball = to_world(fr, side(foot, HEEL)), to_world(fr, side(foot, BALL))
    return (heel[0], heel[1] + up, heel[2]), (ball[0], ball[1] + up, ball[2])


def root_height(root, facing, feet, crouch):
    """Low enough that each leg reaches its ankle with the knee a little bent."""
    height = 1.0 - crouch
    for foot, (heel, ball) in feet.items():
        c, s = math.cos(facing), math.sin(facing)
        h = side(foot, HIP)
        hip = (root[0] + h[0] * c + h[2] * s, root[1] - h[0] * s + h[2] * c)
        # The ankle: above the heel, 0.05 forward of it along the foot.
        d = (ball[0] - heel[0], ball[2] - heel[2])
        n = math.hypot(*d)
        ankle = (heel[0] + 0.05 * d[0] / n, heel[2] + 0.05 * d[1] / n, heel[1] + ANKLE_ABOVE)
        horizontal = math.hypot(hip[0] - ankle[0], hip[1] - ankle[1])
        reach = math.sqrt(max(0.0, (0.95 * LEG) ** 2 - horizontal ** 2))
        height = min(height, ankle[2] + reach - HIP[1])
    return height


def key(t, comment, root_xz, facing, feet, crouch, rest=False):
    out = ["  key %s%s" % (fmt(t), ("                    # " + comment) if comment else "")]
    y = 1.0 if rest else root_height(root_xz, facing, feet, crouch)
    out.append("    Waist      %s %s %s  0 %s 0" % (fmt(root_xz[0]), fmt(y), fmt(root_xz[1]),
                                                    fmt(math.degrees(facing))))
    if rest:
        for leg in ("L", "R"):
            out += ["    %s_Thigh    0 0 0" % leg, "    %s_Shin     0" % leg,
                    "    %s_Foot     0 0 0" % leg]
    else:
        for foot in ("L", "R"):
            heel, ball = feet[foot]
            out.append("    goal %s_Foot.heel %s %s %s" % ((foot,) + tuple(fmt(v) for v in heel)))
            out.append("    goal %s_Foot.ball %s %s %s" % ((foot,) + tuple(fmt(v) for v in ball)))
    out.append("  end")
    return out


def root_between(fl, fr, shift, landed=None):
    """The root between the feet: the frame between theirs, nearer the foot that `landed` last
    (a long step behind would otherwise ask more hip extension than the leg has)."""
    w = {"L": 0.62, "R": 0.38, None: 0.5}[landed]
    x, z, _ = frame(w * fl + (1 - w) * fr, *shift)
    a = frame(0.5 * (fl + fr), *shift)[2]  # facing half-way between the feet's
    return (x, z), a


def swayed(root, facing, toward, amount):
    """The root moved `amount` towards the stance foot `toward` (its side in the root's frame)."""
    s = amount if toward == "L" else -amount
    return (root[0] + s * math.cos(facing), root[1] - s * math.sin(facing))


def base_motion(dx, dz, turn, s):
    shift = (dx, dz, turn)
    # Displacements in centimetres: names have no dots.
    name = "x%s-z%s-t%s" % tuple(("m%d" % round(-v)) if v < 0 else "%d" % round(v)
                                 for v in (100 * dx, 100 * dz, turn))
    f = {"L": 0.0, "R": 0.0}
    keys, footsteps = [], []
    rest_feet = {foot: placement(foot, 0.0, shift) for foot in f}
    keys += key(0, "start: at rest", (0.0, 0.0), 0.0, rest_feet, s["crouch"], rest=True)
    t = s["ready"]
    first_stance = "R" if s["steps"][0][0] == "L" else "L"
    root, facing = root_between(0.0, 0.0, shift)
    keys += key(t, "ready: the weight over the %s foot" % first_stance,
                swayed(root, facing, first_stance, 0.5 * s["sway"]), facing, rest_feet, s["crouch"])
    last = None
    for i, (foot, to) in enumerate(s["steps"]):
        stance = "R" if foot == "L" else "L"
        frm = f[foot]
        feet = {k: placement(k, f[k], shift) for k in f}
        before, a0 = root_between(f["L"], f["R"], shift, last)
        if i > 0:
            keys += key(t, "%s lifts" % foot, swayed(before, a0, stance, 0.5 * s["sway"]), a0, feet,
                        s["crouch"])
        lift = t
        f[foot] = to
        after, a1 = root_between(f["L"], f["R"], shift, foot)
        mid_feet = dict(feet)
        mid_feet[foot] = placement(foot, 0.5 * (frm + to), shift, s["lift"])
        mid = ((before[0] + after[0]) / 2, (before[1] + after[1]) / 2)
        a_mid = 0.5 * (a0 + a1)
        keys += key(t + 0.5 * s["swing"], "%s mid-step" % foot,
                    swayed(mid, a_mid, stance, s["sway"]), a_mid, mid_feet, s["crouch"])
        t += s["swing"]
        strike = t
        feet = {k: placement(k, f[k], shift) for k in f}
        # The last strike centres the weight over both feet: the actor's frame there (a segue
        # out of the shuffle starts at 'planted') is the new one.
        sway = 0.0 if i + 1 == len(s["steps"]) else 0.5 * s["sway"]
        keys += key(t, "%s strikes" % foot, swayed(after, a1, stance, sway), a1, feet, s["crouch"])
        footsteps.append("  footstep %s_Foot lift-off %s heel-strike %s toe-strike %s" %
                         (foot, fmt(lift), fmt(strike), fmt(strike)))
        t += s["support"]
        last = foot
    planted = strike
    end = strike + s["settle"]
    final, a = root_between(1.0, 1.0, shift)
    keys += key(end, "end: standing at the new place", final, a, None, 0.0, rest=True)
    lines = ["base-motion %s" % name, "  fps 30",
             "  key-times start 0 ready %s planted %s end %s" % (fmt(s["ready"]), fmt(planted),
                                                                 fmt(end))]
    lines += sorted(footsteps, key=lambda l: l.split()[1])
    lines += ["  annotation displacement %s 0 %s" % (fmt(dx), fmt(dz)),
              "  annotation turn %s" % fmt(turn), ""]
    lines += keys
    lines.append("end")
    return lines


def style_text(name, s):
    lines = ["# foot-shuffle, %s style: %s." % (name, s["title"]),
             "# Written by scripts/make-foot-shuffle-styles.py; format: docs/style-format.md.",
             "#",
             "# Key-times (canonical time in brackets):",
             "#   start   [0]  at rest",
             "#   ready   [1]  the weight over the right foot, about to lift the left (a",
             "#                transition into the shuffle ends here: the steps are the motion)",
             "#   planted [2]  the last foot flat on the floor at the new place (goal achieved)",
             "#   end     [3]  standing at rest at the new place and facing",
             "#",
             "# Base motions: displacement x %s m, z %s m, turn %s degrees (annotations"
             % ("/".join(fmt(v) for v in DISPLACEMENTS), "/".join(fmt(v) for v in DISPLACEMENTS),
                "/".join(map(str, TURNS))),
             "# `displacement` and `turn`), all led by the left foot; the root keyed, the legs",
             "# solved by IK from the heel and ball goals.",
             "",
             "style %s" % name, "motion-model foot-shuffle", "character humanoid", "",
             "transition",
             "  duration proportional",
             "  geometry pose-to-pose",
             "  enter 1                  # the transition into the shuffle ends at 'ready'",
             "  exit 2                   # a transition out may begin at 'planted'",
             "end", ""]
    for dx in DISPLACEMENTS:
        for dz in DISPLACEMENTS:
            for turn in TURNS:
                lines += base_motion(dx, dz, turn, s)
                lines.append("")
    return "\n".join(lines)


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "styles",
                        "foot-shuffle")
    for name, s in STYLES.items():
        with open(os.path.join(root, name + ".style"), "w") as f:
            f.write(style_text(name, s))
    return 0


if __name__ == "__main__":
    sys.exit(main())
