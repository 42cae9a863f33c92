#include "io/frame_placement.h"

#include <algorithm>
#include <cmath>

#include "io/footsteps.h"
#include "io/leg_fit.h"

namespace shaker {

FramePlacement::FramePlacement(const CharacterModel& t, const BoundJointMap& m,
                               const std::array<Leg, 2>& l, std::vector<Quat> a)
    : target(t),
      map(m),
      legs(l),
      align(std::move(a)),
      achieved(t.bodypart_count()),
      at(t.bodypart_count()),
      moved(t.bodypart_count()) {
  for (int s = 0; s < 2; ++s) {
    // Our ball in the foot frame: the toes joint (or, without toes, the foot's solid's front).
    const Shape& sh = target.bodypart(legs[s].foot).shape;
    ball_local[s] = legs[s].toes >= 0 ? target.bodypart(legs[s].toes).offset
                                      : sh.centre + Vec3(0.0, 0.0, 0.5 * sh.extent.z);
  }
  hip_mid = 0.5 * (target.bodypart(legs[0].thigh).offset + target.bodypart(legs[1].thigh).offset);
}

Quat FramePlacement::place(int b, const Quat& wanted_local) {
  const Bodypart& part = target.bodypart(b);
  double d[3];
  joint_from_quat(part.joint, wanted_local, d);
  // A ball joint expresses every rotation: only the other joints lose something.
  const Quat projected = part.joint.type == JointType::kBallSocket
                             ? canonical(glm::normalize(wanted_local))
                             : joint_to_quat(part.joint, d);
  Quat local = projected;
  moved[b] = -1.0;
  if (joint_clamp(part.joint, d)) {
    local = joint_to_quat(part.joint, d);
    moved[b] = angle_between(projected, local) * kRadToDeg;
  }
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
    const Quat wanted = s >= 0 ? glm::normalize(source.global[s] * align[b])
                               : achieved[part.parent];  // unmapped: rest rotation
    rot[b] = quat_log(place(b, glm::normalize(glm::inverse(achieved[part.parent]) * wanted)));
    if (b == legs[0].toes || b == legs[1].toes) lift_toes(b, rot);
  }
  return at[0];
}

void FramePlacement::place_leg(const SourcePoser& source, const SourceFeet& feet, int side,
                               Vec3* rot) {
  const Leg& leg = legs[side];
  const int b = leg.thigh, k = leg.shin, ft = leg.foot;
  const Bodypart& part = target.bodypart(b);
  const Vec3 hip = at[part.parent] + achieved[part.parent] * part.offset;
  // A captured ball below the floor (marker noise) is put on it.
  double ball_height = source.position[feet.ball[side]].y + ball_lift;
  if (floor_known) ball_height = std::max(ball_height, our_ball);
  // The ankle goes to the source's; when the ankle's limits keep our foot from pitching as far
  // as the source's (a deep squat with the heel down) and so push our toes into the floor, the
  // ankle is raised until they are out of it.
  Vec3 ankle_goal = source.position[map.source[ft]];
  for (int pass = 0; pass < 3; ++pass) {
    const LegFit fit =
        fit_leg(source.global[map.source[b]] * align[b], hip, ankle_goal, target.bodypart(k).offset,
                target.bodypart(ft).offset, target.bodypart(k).joint);
    rot[b] = quat_log(place(b, glm::inverse(achieved[part.parent]) * fit.thigh_world));
    rot[k] = quat_log(place(k, axis_angle(unit_axis(target.bodypart(k).joint.axes[0]), fit.knee)));
    // The foot keeps the source's heading and roll; its pitch puts our ball at the height of the
    // source's.
    const Quat foot_world =
        pitch_foot(glm::normalize(source.global[map.source[ft]] * align[ft]),
                   at[k] + achieved[k] * target.bodypart(ft).offset, ball_local[side], ball_height);
    rot[ft] = quat_log(place(ft, glm::normalize(glm::inverse(achieved[k]) * foot_world)));
    const double low =
        std::min(ball_height, our_ball) - (at[ft] + achieved[ft] * ball_local[side]).y;
    if (low < 1e-4) break;
    ankle_goal.y += low;
  }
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
