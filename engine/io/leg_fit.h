// Fitting a leg (hip ball, knee hinge) so its ankle lands where the source's ankle is: the
// analytic two-bone solution. Direction matching alone cannot do it when the source's knee
// bends where ours cannot (the CMU skeletons stand with knees hyperextended by up to 16 degrees
// against their own thigh axes), and the feet are what a retargeted motion must keep.
#pragma once

#include "core/math.h"
#include "skeleton/character_model.h"
#include "skeleton/joint.h"

namespace shaker {

struct LegFit {
  Quat thigh_world;   // the thigh's world rotation
  double knee = 0.0;  // the knee hinge's angle, radians, within its limits
};

// `wanted_thigh` (world) gives the knee's plane and the thigh's twist; `hip` and `ankle` are
// world positions; `knee_offset` is the shin's offset in the thigh frame and `ankle_offset` the
// foot's in the shin frame; the knee bends about its hinge axis toward the side its limits
// allow. An ankle out of reach straightens (or folds) the leg as far as the limits allow and
// points it at the ankle.
LegFit fit_leg(const Quat& wanted_thigh, const Vec3& hip, const Vec3& ankle,
               const Vec3& knee_offset, const Vec3& ankle_offset, const Joint& knee);

struct FootPitch {
  Quat foot_world;    // the pitched foot's world rotation
  double turn = 0.0;  // radians about the foot's x axis, in (-pi, pi]
};

// Pitches the foot about its own x axis (through the ankle) so the point `ball_offset` of the
// foot frame is at world height `ball_height`, or the closest height the foot can reach: of the
// two turns that do, the one nearer none, except that while the other is within 20 degrees of
// being as near, the one nearer `previous_turn` (the turn of the frame before, so that the foot
// does not flip between solutions about as far from none; 0 for a first frame). Our feet are longer
// than the CMU subjects' (scaled by leg length), so the source's foot angles alone would push
// our toes through the floor when the heel is up.
FootPitch pitch_foot(const Quat& foot_world, const Vec3& ankle, const Vec3& ball_offset,
                     double ball_height, double previous_turn = 0.0);

// The hinge angle of the toes nearest to `angle` that keeps their solid out of the floor
// (y >= 0) below a foot placed at `foot_world`, searched towards the limit that lifts them:
// `angle` when it already does, that limit when no angle does. The CMU toe joints bend down as
// the heel rises, and our longer feet would push the toes through the floor.
double toes_above_floor(const Bodypart& toes, const Transform& foot_world, double angle);

}  // namespace shaker
