// The target side of a retargeting, one frame at a time: each bodypart's wanted rotation turned
// into its joint's native DOFs and clamped to its limits (how far the limits moved it kept per
// frame), the legs fitted so our ankles land on the source's, the feet pitched to the source's
// ball height and the toes kept out of the floor.
#pragma once

#include <array>
#include <vector>

#include "io/joint_map.h"
#include "io/legs.h"
#include "io/source_pose.h"

namespace shaker {

inline constexpr double kPlantedSole = 0.008;   // metres
inline constexpr double kPlantedReach = 0.045;  // metres
inline constexpr double kSoleEase = 0.15;       // seconds the sole correction eases over

// Per frame, the raise a foot not planted there takes (FramePlacement::ease_raise): the
// planted_raise of the nearest planted frame within ease_frames, faded over them to none
// (raised cosine); where two plants are that near, both add. planted and raise have one entry a
// frame.
std::vector<double> eased_sole_raise(const std::vector<char>& planted,
                                     const std::vector<double>& raise, int ease_frames);

struct FramePlacement {
  const CharacterModel& target;
  const BoundJointMap& map;
  std::array<Leg, 2> legs;
  std::vector<Quat> align;         // rest_alignment
  std::array<Vec3, 2> ball_local;  // our ball in each foot's frame
  Vec3 hip_mid{0.0};               // the mid-point of our hip joints in the root's frame
  double our_ball = 0.0;           // our ball's height with the foot flat on the floor
  // Per foot: the source's ankle raised by foot_lift is our ankle's goal, its ball raised by
  // ball_lift our ball's (both 0 for our own files, whose floor is y = 0).
  std::array<double, 2> foot_lift{}, ball_lift{};
  // Per foot, this frame: planted in the source, so our foot's sole is kept on the floor (between
  // 0 and kPlantedSole above it; a capture's feet sink up to 4 cm into its floor or hover over it).
  std::array<bool, 2> planted{};
  // Per foot, this frame, when not planted: how far its ankle (ease_raise) and its ball's goal
  // height (ease_ball_raise) are moved from the source's (eased_sole_raise: the correction of the
  // nearest planted frame, easing to none), so
  // a sole lifted onto the floor does not drop back into it in one frame as the plant ends
  // (35_01 at 120 fps: 9.8 mm into the floor next to its plants, 0.5 mm eased).
  std::array<double, 2> ease_raise{}, ease_ball_raise{};
  // Per foot, out: how far the frame placed last has a planted foot's ankle above (< 0: below)
  // the source's, 0 when not planted or when the correction gave up.
  // planted_ball_raise: how far its ball's goal height moved with it.
  std::array<double, 2> planted_raise{}, planted_ball_raise{};
  bool floor_known = false;  // a captured ball below the floor is put on it
  // Per foot, the pitch pitch_foot gave it in the frame placed last (0 before the first): the
  // next frame's pitch follows on from it while the foot is not planted. Frames are placed in
  // order.
  std::array<double, 2> foot_turn{};

  // Per frame, world rotations and joint centres of our bodyparts, and how far the limits
  // moved each (< 0: not at all); a leg placed again overwrites its first try, so only the
  // placement kept counts.
  std::vector<Quat> achieved;
  std::vector<Vec3> at;
  std::vector<double> moved;
  std::vector<Quat> wanted;     // the local rotation each bodypart was placed from
  std::vector<char> pushes_up;  // per bodypart: its parent takes what its limits refuse

  // wanted_local turned into b's native DOFs and clamped to its limits; moved_degrees says how
  // far the limits moved it (< 0: not at all).
  Quat limited(int b, const Quat& wanted_local, double& moved_degrees) const;

  FramePlacement(const CharacterModel& target, const BoundJointMap& map,
                 const std::array<Leg, 2>& legs, std::vector<Quat> align);

  // Fills rot (one rotation vector per bodypart) from the source posed at this frame; returns
  // the root's position.
  Vec3 place_frame(const SourcePoser& source, const SourceFeet& feet, Vec3* rot);

 private:
  Quat place(int b, const Quat& wanted_local);
  void place_leg(const SourcePoser& source, const SourceFeet& feet, int side, Vec3* rot);
  void lift_toes(int b, Vec3* rot);
  void push_up(int b, const Quat& wanted, Vec3* rot);
  double sole_correction(int foot) const;
  bool pitched_to_limit(int foot, const Vec3& rotation) const;
};

}  // namespace shaker
