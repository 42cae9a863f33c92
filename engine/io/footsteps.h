// Automatic footstep annotation (thesis 5.1.3): each foot is planted while its heel or ball is
// in stance, and each planted interval gives a heel-strike, a toe-strike and a lift-off time,
// the footsteps of a style's base motion. Speed is the main criterion, with hysteresis, against
// each point's own floor: a point enters stance slow and near its floor and leaves it fast or
// high, so a foot rolling over its toes (the ball joint rising 4 cm while the toe tips stay
// down), a toe marker standing 4 cm up, or a capture's jitter neither flicker nor lose a plant.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "clip/sampled_primitive.h"
#include "skeleton/character_model.h"

namespace shaker {

struct FootstepCriteria {
  // Handle contact (point_contacts): within max_height of the floor and slower than max_speed.
  double max_height = 0.03;  // metres above the floor
  double max_speed = 0.2;    // m/s
  // Stance (stance_frames): a point enters it near its floor and slow (within touch_height and
  // under touch_speed: a toe standing high, a foot at rest) or on it and slowing (within
  // strike_height and under strike_speed: a heel striking, a landing), and stays in it until it
  // is more than release_height above its floor or faster than release_speed; speeds over
  // +-1/30 s.
  double touch_height = 0.05, touch_speed = 0.3;
  double strike_height = 0.015, strike_speed = 1.0;
  double release_height = 0.06, release_speed = 1.0;
  double min_duration = 0.05;  // shorter plants are noise, seconds
};

// One planted interval of one foot (the style's footsteps pair each plant's strikes with the
// previous plant's lift-off: io/style_export.h).
struct FootPlant {
  int foot = 0;  // 0 left, 1 right
  int first_frame = 0, last_frame = 0;
  double heel_strike = 0.0;  // first frame the heel touches (the plant's start if it never does)
  double toe_strike = 0.0;   // first frame the ball touches (likewise)
  double lift_off = 0.0;     // last planted frame
};

// Per frame: is the point within max_height of `floor` and slower than max_speed (central
// differences, one-sided at the ends)?
std::vector<char> point_contacts(std::span<const Vec3> p, double fps, double floor,
                                 const FootstepCriteria& c = {});

// Per frame: is the point in stance (FootstepCriteria's touch and release, above `floor`)?
std::vector<char> stance_frames(std::span<const Vec3> p, double fps, double floor,
                                const FootstepCriteria& c = {});

// The points feet stand on, per foot ([0] left, [1] right), and each point's floor height.
struct FootPoints {
  std::array<std::vector<Vec3>, 2> heel, ball;
  std::array<double, 2> heel_floor{}, ball_floor{};
};

// Footsteps of feet: each foot is planted while its heel or ball is in stance (stance_frames),
// for at least min_duration; the strikes are the first frames its heel and its ball are in
// stance. Times are start + frame / fps. Sorted by first frame, then foot.
std::vector<FootPlant> detect_footsteps(const FootPoints& feet, double fps, double start,
                                        const FootstepCriteria& c = {});
// The world paths of each foot's heel and ball handles over `frames`, floors at 0.
FootPoints foot_points(const CharacterModel& model, const SampledFrames& frames);

// Footsteps from heel and ball trajectories of both feet ([0] left, [1] right) with each point's
// floor height; times are start + frame / fps. Sorted by time, then foot.
std::vector<FootPlant> detect_footsteps(const std::array<std::vector<Vec3>, 2>& heel,
                                        const std::array<std::vector<Vec3>, 2>& ball,
                                        const std::array<double, 2>& heel_floor,
                                        const std::array<double, 2>& ball_floor, double fps,
                                        double start, const FootstepCriteria& c = {});

// The footsteps of frames of a model with "L_Foot.heel", "L_Foot.ball" (and R_) handles, the
// floor at y = 0.
std::vector<FootPlant> detect_footsteps(const CharacterModel& model, const SampledFrames& frames,
                                        const FootstepCriteria& c = {});

// Plants detected at from_fps as plants of the same motion sampled at to_fps (frame_count
// frames from the same start): each plant the frames within its interval, its strikes within
// them; a plant between two frames is dropped.
std::vector<FootPlant> resample_plants(const std::vector<FootPlant>& plants, double from_fps,
                                       double to_fps, int frame_count);

// Per-frame planted flags of one foot from its plants.
std::vector<char> planted_frames(const std::vector<FootPlant>& steps, int foot, int frame_count);

// Per frame, per foot ([0] left, [1] right): is its heel / ball handle in contact
// (point_contacts with the floor at y = 0)?
struct HandleContacts {
  std::array<std::vector<char>, 2> heel, ball;
};
HandleContacts handle_contacts(const CharacterModel& model, const SampledFrames& frames,
                               const FootstepCriteria& c = {});
// The same of paths already taken (foot_points), at `fps`.
HandleContacts handle_contacts(const FootPoints& feet, double fps, const FootstepCriteria& c = {});

// Foot skate: the largest distance a foot's heel or ball handle moves from one frame to the
// next inside one of its plants while that handle is in contact in both frames, in metres (0
// without such a pair). `contacts` says where each handle touches (those of the motion the
// plants were detected on, so the cleaned motion is measured on the same frames); the second
// form takes the contacts of `frames` itself.
double max_plant_skate(const CharacterModel& model, const SampledFrames& frames,
                       const std::vector<FootPlant>& plants, const HandleContacts& contacts);
double max_plant_skate(const CharacterModel& model, const SampledFrames& frames,
                       const std::vector<FootPlant>& plants);

// The lowest world y of a bodypart's solid (skeleton/shape.h lowest_point of its shape).
double lowest_point(const Bodypart& part, const Transform& world);
// The lowest y of the foot and toes solids of one side (0 left, 1 right) of the humanoid.
double foot_lowest_point(const CharacterModel& model, std::span<const Transform> world, int foot);

// Frame `frame` of sampled frames as a pose of a model with n bodyparts (no copy of the frames,
// unlike building a SampledPrimitive).
void sampled_pose(const SampledFrames& frames, int frame, int n, Pose& out);

}  // namespace shaker
