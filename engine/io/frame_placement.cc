#include "io/frame_placement.h"

#include <algorithm>
#include <cmath>

#include "io/footsteps.h"
#include "io/leg_fit.h"

namespace shaker {

namespace {

// Bodyparts whose refused rotation their parent takes: the parent is no root, in the same group,
// has no other child (so nothing else moves with it), and the group holds no foot or hand (whose
// positions matter more than a joint's share of a bend).
std::vector<char> chains_that_push_up(const CharacterModel& t, const std::array<Leg, 2>& legs) {
  const int n = t.bodypart_count();
  std::vector<int> children(n, 0);
  std::vector<char> reaches(t.group_count(), 0);  // holds a foot or a hand
  for (int b = 1; b < n; ++b) ++children[t.bodypart(b).parent];
  for (const Leg& leg : legs) reaches[t.bodypart(leg.foot).group] = 1;
  for (const Handle& h : t.handles())
    if (h.name == t.bodypart(h.bodypart).name + ".palm") reaches[t.bodypart(h.bodypart).group] = 1;
  std::vector<char> out(n, 0);
  for (int b = 1; b < n; ++b) {
    const int p = t.bodypart(b).parent;
    out[b] = p > 0 && t.bodypart(p).group == t.bodypart(b).group && children[p] == 1 &&
             !reaches[t.bodypart(b).group];
  }
  return out;
}

}  // namespace

std::vector<double> eased_sole_raise(const std::vector<char>& planted,
                                     const std::vector<double>& raise, int ease_frames) {
  const int n = int(planted.size());
  std::vector<double> out(n, 0.0);
  auto fade = [&](int edge, int step) {
    for (int d = 1; d <= ease_frames; ++d) {
      const int f = edge + step * d;
      if (f < 0 || f >= n || planted[f]) return;
      out[f] += raise[edge] * 0.5 * (1.0 + std::cos(kPi * d / (ease_frames + 1)));
    }
  };
  for (int f = 0; f < n; ++f) {
    if (!planted[f]) continue;
    if (f > 0 && !planted[f - 1]) fade(f, -1);
    if (f + 1 < n && !planted[f + 1]) fade(f, 1);
  }
  return out;
}

FramePlacement::FramePlacement(const CharacterModel& t, const BoundJointMap& m,
                               const std::array<Leg, 2>& l, std::vector<Quat> a)
    : target(t),
      map(m),
      legs(l),
      align(std::move(a)),
      achieved(t.bodypart_count()),
      at(t.bodypart_count()),
      moved(t.bodypart_count()),
      wanted(t.bodypart_count()) {
  for (int s = 0; s < 2; ++s) {
    // Our ball in the foot frame: the toes joint (or, without toes, the foot's solid's front).
    const Shape& sh = target.bodypart(legs[s].foot).shape;
    ball_local[s] = legs[s].toes >= 0 ? target.bodypart(legs[s].toes).offset
                                      : sh.centre + Vec3(0.0, 0.0, 0.5 * sh.extent.z);
  }
  hip_mid = 0.5 * (target.bodypart(legs[0].thigh).offset + target.bodypart(legs[1].thigh).offset);
  pushes_up = chains_that_push_up(target, legs);
}

Quat FramePlacement::limited(int b, const Quat& wanted_local, double& moved_degrees) const {
  const Joint& joint = target.bodypart(b).joint;
  double d[3];
  joint_from_quat(joint, wanted_local, d);
  // A ball joint expresses every rotation: only the other joints lose something.
  const Quat projected = joint.type == JointType::kBallSocket
                             ? canonical(glm::normalize(wanted_local))
                             : joint_to_quat(joint, d);
  moved_degrees = -1.0;
  if (!joint_clamp(joint, d)) return projected;
  const Quat local = joint_to_quat(joint, d);
  const double moved = angle_between(projected, local);
  // A rotation placed on its limit a second time (push_up) may stray beyond it by rounding.
  if (moved < 1e-9) return local;
  moved_degrees = moved * kRadToDeg;
  return local;
}

Quat FramePlacement::place(int b, const Quat& wanted_local) {
  const Bodypart& part = target.bodypart(b);
  wanted[b] = wanted_local;
  const Quat local = limited(b, wanted_local, moved[b]);
  achieved[b] = achieved[part.parent] * local;
  at[b] = at[part.parent] + achieved[part.parent] * part.offset;
  return local;
}

Vec3 FramePlacement::place_frame(const SourcePoser& source, const SourceFeet& feet, Vec3* rot) {
  std::fill(moved.begin(), moved.end(), -1.0);
  achieved[0] = glm::normalize(source.global[map.source[0]] * align[0]);
  // The root where our hips land on the source's (the mid-points of the hip joints): the legs
  // then reach the source's ankles however the pelvis proportions differ.
  at[0] = 0.5 * (source.position[map.source[legs[0].thigh]] +
                 source.position[map.source[legs[1].thigh]]) -
          achieved[0] * hip_mid;
  rot[0] = quat_log(achieved[0]);
  const int n = target.bodypart_count();
  for (int b = 1; b < n; ++b) {
    const Bodypart& part = target.bodypart(b);
    const int s = map.source[b];
    const int side = b == legs[0].thigh ? 0 : b == legs[1].thigh ? 1 : -1;
    if (side >= 0) {
      place_leg(source, feet, side, rot);
      continue;
    }
    if (b == legs[0].shin || b == legs[1].shin || b == legs[0].foot || b == legs[1].foot)
      continue;  // placed with its thigh
    const bool toes = b == legs[0].toes || b == legs[1].toes;
    // The toes bend as the source's bend against its own foot: our foot is pitched to the
    // source's ball height, and the toes' world direction would carry that pitch into them.
    const Quat above =
        toes && s >= 0 && map.source[part.parent] >= 0
            ? glm::normalize(source.global[map.source[part.parent]] * align[part.parent])
            : achieved[part.parent];
    const Quat wanted = s >= 0 ? glm::normalize(source.global[s] * align[b])
                               : achieved[part.parent];  // unmapped: rest rotation
    rot[b] = quat_log(place(b, glm::normalize(glm::inverse(above) * wanted)));
    if (toes) lift_toes(b, rot);
    if (moved[b] > 0.0 && pushes_up[b]) push_up(b, wanted, rot);
  }
  return at[0];
}

// What b's limits refused goes to its parent (as far as the parent's limits allow), and b is
// placed again: the head keeps its world orientation when the source bends its neck joints in
// other proportions than ours.
void FramePlacement::push_up(int b, const Quat& wanted, Vec3* rot) {
  const int p = target.bodypart(b).parent;
  const Quat refused = glm::normalize(wanted * glm::inverse(achieved[b]));
  const Quat parent_wanted = glm::normalize(refused * achieved[p]);
  rot[p] = quat_log(
      place(p, glm::normalize(glm::inverse(achieved[target.bodypart(p).parent]) * parent_wanted)));
  rot[b] = quat_log(place(b, glm::normalize(glm::inverse(achieved[p]) * wanted)));
}

void FramePlacement::place_leg(const SourcePoser& source, const SourceFeet& feet, int side,
                               Vec3* rot) {
  const Leg& leg = legs[side];
  const int b = leg.thigh, k = leg.shin, ft = leg.foot;
  const Bodypart& part = target.bodypart(b);
  const Vec3 hip = at[part.parent] + achieved[part.parent] * part.offset;
  // A captured ball below the floor (marker noise) is put on it. A source without a ball point
  // (no toe joint, a zeroed End Site) keeps its foot's own orientation, our ball only kept out
  // of the floor.
  const bool has_ball = feet.ball[side] != feet.heel[side];
  double ball_height = has_ball ? source.position[feet.ball[side]].y + ball_lift[side] : our_ball;
  if (floor_known) ball_height = std::max(ball_height, our_ball);
  // The ankle goes to the source's; when the ankle's limits keep our foot from pitching as far
  // as the source's (a deep squat with the heel down) and so push our toes into the floor, the
  // ankle is raised until they are out of it.
  // Only an ankle's raise eases out: a planted foot pulled down is mostly held at the leg's full
  // reach (07_01's right ankle 33 mm under its goal at frame 70 at 120 fps), which an eased
  // pull-down leaves in one frame all the same. The ball's goal eases on its own (a foot on its
  // toes: 79_71's right ankle raised 26 mm, its ball lowered 43 mm, pitched 41 degrees the other
  // way the frame after when both took the ankle's raise).
  const double eased = planted[side] ? 0.0 : std::max(0.0, ease_raise[side]);
  const Vec3 source_ankle =
      source.position[map.source[ft]] + Vec3(0.0, foot_lift[side] + eased, 0.0);
  const double unplanted_ball = ball_height;
  // (A ball eased down stops at the floor; a foot far from any plant keeps its own goal.)
  if (!planted[side] && ease_ball_raise[side] != 0.0)
    ball_height = std::max(ball_height + ease_ball_raise[side], our_ball);
  const double source_ball = ball_height;
  Vec3 ankle_goal = source_ankle;
  bool on_floor = planted[side];
  double unplanted_clamp = 0.0;  // how far the limits moved the foot before any correction
  // Off the floor the foot follows on from the previous frame's pitch (nearer none by a hair, the
  // other solution flipped 07_01's right foot 42 degrees mid-swing); a planted foot takes the
  // turn nearer none, the flat one.
  const double previous_turn = planted[side] ? 0.0 : foot_turn[side];
  double turn = previous_turn;  // the pitch of the placement kept
  for (int pass = 0; pass < 4; ++pass) {
    const LegFit fit =
        fit_leg(source.global[map.source[b]] * align[b], hip, ankle_goal, target.bodypart(k).offset,
                target.bodypart(ft).offset, target.bodypart(k).joint);
    rot[b] = quat_log(place(b, glm::inverse(achieved[part.parent]) * fit.thigh_world));
    rot[k] = quat_log(place(k, axis_angle(unit_axis(target.bodypart(k).joint.axes[0]), fit.knee)));
    // The foot keeps the source's heading and roll; its pitch puts our ball at the height of the
    // source's.
    const Quat source_foot = glm::normalize(source.global[map.source[ft]] * align[ft]);
    const FootPitch pitch =
        has_ball ? pitch_foot(source_foot, at[k] + achieved[k] * target.bodypart(ft).offset,
                              ball_local[side], ball_height, previous_turn)
                 : FootPitch{source_foot, 0.0};
    const Quat foot_world = pitch.foot_world;
    turn = pitch.turn;
    rot[ft] = quat_log(place(ft, glm::normalize(glm::inverse(achieved[k]) * foot_world)));
    const double low =
        std::min(ball_height, our_ball) - (at[ft] + achieved[ft] * ball_local[side]).y;
    double sole = on_floor ? sole_correction(ft) : 0.0;
    // A sole further than that from the floor is no foot standing on it (a capture's feet sink
    // up to 4 cm into its floor), and a foot pitched to its limit (a squat past the ankle's
    // dorsiflexion), or that its limits would hold back more once moved, would only need more of
    // what it lacks: all left where the source has them.
    if (pass == 0) unplanted_clamp = std::max(0.0, moved[ft]);
    if (on_floor && (std::abs(sole) > kPlantedReach || pitched_to_limit(ft, rot[ft]) ||
                     moved[ft] > unplanted_clamp + 1.0)) {
      on_floor = false;
      if (pass > 0) {  // placed again as if never planted
        ankle_goal = source_ankle;
        ball_height = source_ball;
        --pass;
        continue;
      }
      sole = 0.0;
    }
    const double raise = std::max(low, sole);
    if (std::abs(raise) < 1e-4) break;
    // From where the ankle is: a goal beyond the leg's reach moves the ankle less than itself.
    ankle_goal.y = at[ft].y + raise;
    // A planted foot moves whole: its ball goal with its ankle.
    if (sole > low) ball_height += sole;
  }
  foot_turn[side] = turn;
  planted_raise[side] = on_floor ? at[ft].y - source_ankle.y : 0.0;
  planted_ball_raise[side] = on_floor ? ball_height - unplanted_ball : 0.0;
}

// Is the foot's pitch (a ball joint's sx) at one of its limits?
bool FramePlacement::pitched_to_limit(int foot, const Vec3& rotation) const {
  const Joint& joint = target.bodypart(foot).joint;
  if (joint.type != JointType::kBallSocket) return false;
  double d[3];
  joint_from_quat(joint, quat_exp(rotation), d);
  const double margin = 0.5 * kDegToRad;
  return d[1] <= joint.limits[1].min + margin || d[1] >= joint.limits[1].max - margin;
}

// How far a planted foot's sole must move up (> 0) or down to lie between 0 and kPlantedSole
// above the floor.
double FramePlacement::sole_correction(int foot) const {
  const double sole = lowest_point(target.bodypart(foot), Transform{at[foot], achieved[foot]});
  return sole < 0.0 ? -sole : sole > kPlantedSole ? kPlantedSole - sole : 0.0;
}

// The toes' solid in the floor: bent up until it is not (the limits' report unchanged).
void FramePlacement::lift_toes(int b, Vec3* rot) {
  const Bodypart& part = target.bodypart(b);
  if (lowest_point(part, Transform{at[b], achieved[b]}) >= -1e-4) return;
  const Transform foot_world{at[part.parent], achieved[part.parent]};
  const double clamped = moved[b];
  const Vec3 axis = unit_axis(part.joint.axes[0]);
  double d[1];
  joint_from_quat(part.joint, quat_exp(rot[b]), d);
  rot[b] = quat_log(place(b, axis_angle(axis, toes_above_floor(part, foot_world, d[0]))));
  moved[b] = clamped;
}

}  // namespace shaker
