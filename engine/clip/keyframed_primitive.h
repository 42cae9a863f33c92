// Clip-primitive from keyframed curves (thesis 4.3.1, A.2): each bodypart's rotation is a C1
// spherical cubic through its keys (core/spherical_curve.h, one exponential map per evaluation),
// the root translation a Hermite spline (tangents clamped so that neither overshoots a key). Curves
// may have different key times; a bodypart of a defined group with no keys stays at rest.
#pragma once

#include <vector>

#include "clip/clip.h"
#include "core/spherical_curve.h"

namespace shaker {

struct RotationKeys {
  std::vector<double> times;
  std::vector<Quat> values;
};

struct TranslationKeys {
  std::vector<double> times;
  std::vector<Vec3> values;
};

struct KeyframedCurves {
  GroupSet groups = 0;
  TranslationKeys root;                 // empty: the model's rest offset
  std::vector<RotationKeys> rotations;  // one per bodypart (empty keys: identity)
};

class KeyframedPrimitive final : public Clip {
 public:
  // Validates: strictly increasing finite times, unit quaternions, matching sizes, at least one
  // key somewhere, groups known to the model. Throws shaker::Error otherwise.
  KeyframedPrimitive(const CharacterModel& model, KeyframedCurves curves);

  TimeInterval interval() const override { return interval_; }
  GroupSet defined_groups(double, const BelowLevels* = nullptr) const override {
    return curves_.groups;
  }
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;
  Quat rotation(int bodypart, double t, const BelowLevels* below = nullptr) const override;
  Vec3 translation(double t, const BelowLevels* below = nullptr) const override;

  const KeyframedCurves& curves() const { return curves_; }

 private:
  Quat eval_rotation(int bodypart, double t) const;
  Vec3 eval_translation(double t) const;

  KeyframedCurves curves_;
  std::vector<std::vector<SphericalCubic>> segments_;  // per bodypart
  std::vector<Vec3> root_tangents_;
  TimeInterval interval_;
};

}  // namespace shaker
