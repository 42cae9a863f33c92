// The jump's flight (thesis 5.1.4, 5.3: "in-between lift-off and touchdown the feet are not
// fixed to the ground, and the character's centre of mass follows a ballistic trajectory"): a
// base motion authored in the actor's frame is carried from the take-off place to the landing
// place and facing, its flight retimed to the time the ballistic arc takes, and its centre of
// mass put on that arc by the clip-trajectory. Around the flight the root is displaced by
// Hermite curves — zero at the crouch and at the end of the absorption, zero at take-off and
// landing — whose slopes there are the difference between the arc's velocity and the motion's,
// so the centre of mass leaves and meets the arc without a kink (a higher jump pushes from a
// deeper crouch and absorbs more).
#pragma once

#include "clip/clip.h"
#include "motion/actor_frame.h"

namespace shaker::motion {

inline constexpr double kGravity = 9.81;  // m/s^2

// The time a ballistic centre of mass takes from height y0 up to `apex` and down to y1 (m, s).
double flight_seconds(double y0, double y1, double apex, double gravity = kGravity);
// The apex of the arc from y0 to y1 in `seconds`.
double apex_of_flight(double y0, double y1, double seconds, double gravity = kGravity);

struct FlightPlan {
  // Seconds of the motion (animation time): the push begins at `crouch`, the feet leave at
  // `takeoff`, land at `landing`, the absorption ends at `absorb`.
  double crouch = 0.0, takeoff = 0.0, landing = 0.0, absorb = 0.0;
  ActorFrame from;          // the take-off place in the world (origin y: the surface's height)
  ActorFrame base_landing;  // where the base motion lands, in its own (actor) frame
  ActorFrame to;            // where the jump lands, in `from`'s coordinates
  double fps = 30.0;        // the base motion is sampled at this rate
};

// The motion in the world: `base` (actor frame, already retimed so that its key-times fall on
// the plan's) as described above. Throws shaker::Error when the plan's times are not in order
// or outside the base motion.
ClipPtr ballistic_jump(const ClipPtr& base, const FlightPlan& plan, double gravity = kGravity);

}  // namespace shaker::motion
