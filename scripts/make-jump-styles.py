#!/usr/bin/env python3
# Authoring aid for styles/jump/*.style (not part of the build): writes each style's two base
# motions — a jump in place and one straight ahead (annotation `distance`, metres forward) — keyed
# with the root, spine, neck and arms explicitly and `goal` lines putting each foot's heel and
# ball where it stands or swings, which the style loader solves by IK for the legs. Both feet
# lift off at `takeoff` and land flat at `land`. The flight's root path is only a sketch: the
# jump model replaces it by the ballistic one its parameters ask for (engine/motion/models/
# jump.cc). `scripts/make-jump-styles.py` rewrites both styles; check them with `shaker validate
# styles/jump/*.style` and run tests/motion/jump_model_test.cc.
import os
import textwrap
import sys

# The humanoid's left heel and ball at rest (docs/humanoid.md); the right mirrors x.
HEEL = (0.09, 0.02, -0.05)
BALL = (0.09, 0.02, 0.14)

STYLES = {
    "default": dict(
        title="a standing broad jump: a deep crouch with the arms swung back, a full extension "
              "with the arms thrown forward and up, the knees tucked in the air, a deep "
              "absorbing landing",
        distances=[0.0, 0.9],
        # seconds of each phase
        wind=0.3, crouch=0.75, push=0.25, flight=0.5, absorb=0.25, recover=0.8,
        crouch_y=0.70, crouch_z=-0.1, takeoff_y=0.95, land_y=0.90, absorb_y=0.72,
        lean=(8, 30, 18, 12, 28),  # root pitch (deg): wind, crouch, takeoff, land, absorb
        arms=(-35, 55, -100, -75, -55), arm_peak=-122,  # bicep sx: wind, crouch, takeoff, land, absorb
        elbow=(-15, -10, -20, -30, -40),
        tuck=(-75, 105, 20), apex=0.3),
    "hop": dict(
        title="an energetic hop: a quick shallow dip, a springy push with the forearms pumping, "
              "a light landing on bent knees",
        distances=[0.0, 0.5],
        wind=0.15, crouch=0.35, push=0.2, flight=0.34, absorb=0.15, recover=0.45,
        crouch_y=0.84, crouch_z=-0.03, takeoff_y=0.96, land_y=0.93, absorb_y=0.84,
        lean=(3, 12, 6, 4, 10),
        arms=(-10, 20, -35, -20, -12), arm_peak=-45,
        elbow=(-70, -60, -95, -80, -75),
        tuck=(-50, 75, 20), apex=0.2),
}


def fmt(v):
    s = ("%.5f" % v).rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def feet_at(z, up=0.0, point=0.0):
    """Both feet, heel and ball, at forward offset z, raised `up`, the ball `point` lower."""
    out = {}
    for side, sx in (("L", 1.0), ("R", -1.0)):
        heel = (sx * HEEL[0], HEEL[1] + up, HEEL[2] + z)
        length = BALL[2] - HEEL[2]  # the foot keeps its length as it points
        ball = (sx * BALL[0], BALL[1] + up - point,
                HEEL[2] + z + (length ** 2 - point ** 2) ** 0.5)
        out[side] = (heel, ball)
    return out


def key(t, comment, root, pitch, arm, elbow, feet=None, rest=False, legs=None):
    out = ["  key %s%s" % (fmt(t), ("                    # " + comment) if comment else "")]
    out.append("    Waist      %s %s %s  %s 0 0" % (fmt(root[0]), fmt(root[1]), fmt(root[2]),
                                                    fmt(pitch)))
    # The spine takes a little of the lean back so the head stays up; the neck looks ahead.
    out.append("    Abdomen    0 %s 0" % fmt(0.3 * pitch))
    out.append("    Chest      %s" % fmt(0.2 * pitch))
    out.append("    Neck       %s 0" % fmt(-0.9 * pitch))
    out.append("    L_Bicep    0 %s 6" % fmt(arm))
    out.append("    R_Bicep    0 %s -6" % fmt(arm))
    out.append("    L_Forearm  %s 0" % fmt(elbow))
    out.append("    R_Forearm  %s 0" % fmt(elbow))
    if legs:
        thigh, shin, foot = legs
        for leg in ("L", "R"):
            out += ["    %s_Thigh    0 %s 0" % (leg, fmt(thigh)), "    %s_Shin     %s" % (leg, fmt(shin)),
                    "    %s_Foot     0 %s 0" % (leg, fmt(foot))]
    elif rest:
        for leg in ("L", "R"):
            out += ["    %s_Thigh    0 0 0" % leg, "    %s_Shin     0" % leg,
                    "    %s_Foot     0 0 0" % leg]
    else:
        for side in ("L", "R"):
            heel, ball = feet[side]
            out.append("    goal %s_Foot.heel %s %s %s" % ((side,) + tuple(fmt(v) for v in heel)))
            out.append("    goal %s_Foot.ball %s %s %s" % ((side,) + tuple(fmt(v) for v in ball)))
    out.append("  end")
    return out


def base_motion(d, s):
    name = "ahead-%dcm" % round(100 * d) if d > 0 else "in-place"
    f = d / max(s["distances"])  # how much of the style's full forward lean this one has
    lean = [v * (0.5 + 0.5 * f) for v in s["lean"]]
    arms, elbow = s["arms"], s["elbow"]
    t_wind, t_crouch = s["wind"], s["crouch"]
    t_takeoff = t_crouch + s["push"]
    t_land = t_takeoff + s["flight"]
    t_absorb = t_land + s["absorb"]
    t_end = t_absorb + s["recover"]
    home, there = feet_at(0.0), feet_at(d)
    keys = []
    keys += key(0, "start: at rest", (0, 1, 0), 0, 0, 0, rest=True)
    keys += key(t_wind, "the arms swing forward, the knees give", (0, 0.97, 0.0), lean[0], arms[0],
                elbow[0], home)
    keys += key(t_crouch, "crouch: low, the arms back", (0, s["crouch_y"], s["crouch_z"] + 0.04 * f),
                lean[1], arms[1], elbow[1], home)
    keys += key(t_crouch + 0.6 * s["push"], "the push: the arms thrown forward",
                (0, 0.5 * (s["crouch_y"] + s["takeoff_y"]) + 0.03, 0.05 + 0.06 * f),
                0.5 * (lean[1] + lean[2]), 0.5 * (arms[1] + arms[2]), elbow[2], home)
    keys += key(t_takeoff, "takeoff: extended, the feet leave the floor",
                (0, s["takeoff_y"], 0.06 + 0.08 * f), lean[2], arms[2], elbow[2], home)
    # The flight: a sketch of the root's path (the model makes it ballistic), the legs tucked.
    for u, bend, comment in ((0.3, 0.8, "tucking"), (0.55, 1.0, "apex: the knees up"),
                             (0.82, 0.45, "reaching for the floor")):
        y = s["takeoff_y"] + 4 * s["apex"] * u * (1 - u) + u * (s["land_y"] - s["takeoff_y"])
        z = 0.06 + 0.08 * f + u * (d - 0.06 - 0.08 * f - 0.04)
        thigh, shin, foot = s["tuck"]
        legs = (bend * thigh, bend * shin, bend * foot)
        # The arms carry on up a little after take-off and come down for the landing, so their
        # swing eases out in the air rather than stopping at take-off.
        peak = s["arm_peak"]
        arm = peak + (u - 0.3) / 0.7 * (arms[3] - peak)
        keys += key(t_takeoff + u * s["flight"], comment, (0, y, z),
                    lean[2] + u * (lean[3] - lean[2]), arm,
                    elbow[2] + u * (elbow[3] - elbow[2]), legs=legs)
    keys += key(t_land, "land: both feet flat, the knees bending", (0, s["land_y"], d - 0.04),
                lean[3], arms[3], elbow[3], there)
    keys += key(t_absorb, "absorb: low, the arms forward", (0, s["absorb_y"], d + s["crouch_z"] + 0.01), lean[4],
                arms[4], elbow[4], there)
    keys += key(t_absorb + 0.5 * s["recover"], "rising", (0, 0.5 * (s["absorb_y"] + 1.0) + 0.02, d),
                0.4 * lean[4], 0.3 * arms[4], 0.4 * elbow[4], there)
    keys += key(t_end, "end: standing at the landing place", (0, 1, d), 0, 0, 0, rest=True)
    lines = ["base-motion %s" % name, "  fps 30",
             "  key-times start 0 crouch %s takeoff %s land %s absorb %s end %s" %
             tuple(fmt(v) for v in (t_crouch, t_takeoff, t_land, t_absorb, t_end))]
    for foot in ("L_Foot", "R_Foot"):
        lines.append("  footstep %s lift-off %s heel-strike %s toe-strike %s" %
                     (foot, fmt(t_takeoff), fmt(t_land), fmt(t_land)))
    lines += ["  annotation distance %s" % fmt(d), ""]
    lines += keys
    lines.append("end")
    return lines


def style_text(name, s):
    lines = textwrap.wrap("jump, %s style: %s." % (name, s["title"]), 96,
                          initial_indent="# ", subsequent_indent="# ")
    lines += [
             "# Keyed by hand; written by scripts/make-jump-styles.py; format: docs/style-format.md.",
             "#",
             "# Key-times (canonical time in brackets):",
             "#   start   [0]  at rest",
             "#   crouch  [1]  lowest before the push (a transition into the jump ends here)",
             "#   takeoff [2]  both feet leave the floor",
             "#   land    [3]  both feet flat on the floor at the landing place (goals achieved)",
             "#   absorb  [4]  lowest after landing",
             "#   end     [5]  standing at rest at the landing place",
             "#",
             "# Base motions: in place and %s m straight ahead (annotation `distance`); the root,"
             % fmt(max(s["distances"])),
             "# spine and arms keyed, the legs solved by IK from the heel and ball goals.",
             "",
             "style %s" % name, "motion-model jump", "character humanoid", "",
             "transition",
             "  enter 1                  # the transition into the jump ends at 'crouch'",
             "  exit 5                   # a transition out begins when it stands again at 'end'",
             "end", ""]
    for d in s["distances"]:
        lines += base_motion(d, s)
        lines.append("")
    return "\n".join(lines)


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "styles", "jump")
    os.makedirs(root, exist_ok=True)
    for name, s in STYLES.items():
        with open(os.path.join(root, name + ".style"), "w") as f:
            f.write(style_text(name, s))
    return 0


if __name__ == "__main__":
    sys.exit(main())
