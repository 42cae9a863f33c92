// Clip-space-warp (thesis 4.3.2.1, A.4): motion warping. Every motion curve of the operand gets
// its own displacement curve: added to the root translation, and applied to each bodypart's
// rotation as q'(t) = d(t) * q(t) with d(t) = exp(h(t)), h a Hermite spline through the rotation
// vectors of the key displacements (smooth, and exact at every key). Keys are whole poses or
// per-curve values (the desired value, or the displacement itself), zero keys limit a key's
// reach, and each key picks one of the three tangent modes of figures 4.2-4.3.
//
// Typical use by the constraint engine: build a SpaceWarpKeys once (IK poses on chosen
// bodyparts at chosen times, zeros around them), then construct the clip over the rough-cut.
#pragma once

#include <optional>
#include <vector>

#include "clip/clip.h"
#include "clip/displacement_curve.h"

namespace shaker {

enum class WarpKeyKind {
  kDesired,       // the value the curve should take at the key's time
  kDisplacement,  // the displacement itself (rotation: d with q' = d * q)
};

struct RotationWarpKey {
  double time = 0.0;
  Quat value{1.0, 0.0, 0.0, 0.0};
  WarpKeyKind kind = WarpKeyKind::kDesired;
  WarpTangents tangents = WarpTangents::kSmooth;
};

struct TranslationWarpKey {
  double time = 0.0;
  Vec3 value{0.0};
  WarpKeyKind kind = WarpKeyKind::kDesired;
  WarpTangents tangents = WarpTangents::kSmooth;
};

// The keys of a space-warp, per motion curve, in any time order (sorted on construction).
struct SpaceWarpKeys {
  std::vector<TranslationWarpKey> root;                 // the root translation
  std::vector<std::vector<RotationWarpKey>> rotations;  // by bodypart index (grown on demand)

  // The value `desired` for one bodypart's rotation at t.
  SpaceWarpKeys& rotation(int bodypart, double t, const Quat& desired,
                          WarpTangents tangents = WarpTangents::kSmooth);
  SpaceWarpKeys& rotation_displacement(int bodypart, double t, const Quat& displacement,
                                       WarpTangents tangents = WarpTangents::kSmooth);
  SpaceWarpKeys& translation(double t, const Vec3& desired,
                             WarpTangents tangents = WarpTangents::kSmooth);
  SpaceWarpKeys& translation_displacement(double t, const Vec3& displacement,
                                          WarpTangents tangents = WarpTangents::kSmooth);
  // Whole-pose key (thesis SetWarpPose): every bodypart of `groups` takes its rotation in
  // `desired` at t, and the root translation too when the root's group is among them.
  SpaceWarpKeys& pose(const CharacterModel& model, double t, const Pose& desired, GroupSet groups,
                      WarpTangents tangents = WarpTangents::kSmooth);
  // Zero displacement at t on every curve of `groups` (thesis SetZeroWarp).
  SpaceWarpKeys& zero(const CharacterModel& model, double t, GroupSet groups,
                      WarpTangents tangents = WarpTangents::kSmooth);
  SpaceWarpKeys& zero_rotation(int bodypart, double t,
                               WarpTangents tangents = WarpTangents::kSmooth);
  SpaceWarpKeys& zero_translation(double t, WarpTangents tangents = WarpTangents::kSmooth);
  // Removes every key at exactly time t, on every curve (thesis RemoveAllWarpsAtTime).
  SpaceWarpKeys& remove_at(double t);
  bool empty() const;
};

struct SpaceWarpOptions {
  std::optional<GroupSet> only_groups;  // warp only these groups (thesis onlyTheseGroups)
  double fps = 30.0;                    // keys closer than 3 frames get linear displacement
  double g1_scale = 0.5;                // inside/outside tangent ratio of kG1 keys
};

class ClipSpaceWarp final : public Clip {
 public:
  // Desired keys are turned into displacements by evaluating `base` at their times. Throws
  // shaker::Error for a null operand, a bodypart index outside the model, a key on a bodypart or
  // root outside `only_groups`, two keys at one time on one curve, non-finite times or values,
  // non-unit quaternions, a non-positive frame rate or a g1_scale outside (0, 1], and (from the
  // operand) a desired key at a time the operand does not define that curve.
  ClipSpaceWarp(ClipPtr base, const SpaceWarpKeys& keys, SpaceWarpOptions options = {});

  TimeInterval interval() const override { return base_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override {
    return base_->defined_groups(t, below);
  }
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;
  Quat rotation(int bodypart, double t, const BelowLevels* below = nullptr) const override;
  Vec3 translation(double t, const BelowLevels* below = nullptr) const override;

  // The displacement at t: rotation d(t) of a bodypart, root offset.
  Quat rotation_displacement(int bodypart, double t) const;
  Vec3 translation_displacement(double t) const { return root_.at(t); }
  GroupSet warped_groups() const { return groups_; }

 private:
  ClipPtr base_;
  GroupSet groups_;
  DisplacementCurve root_;
  std::vector<DisplacementCurve> rotations_;  // per bodypart (empty: no displacement)
  std::vector<int> warped_parts_;             // bodyparts with a non-empty curve
};

ClipPtr make_space_warp(ClipPtr base, const SpaceWarpKeys& keys, SpaceWarpOptions options = {});

}  // namespace shaker
