// The clip (thesis 4.2.2, appendix A.1): a motion, or an operator on motions, evaluated at a
// continuous time in seconds. Clips are immutable expression trees; building one is cheap and
// evaluating one allocates nothing. A clip holds a pointer to its character model, which must
// outlive it.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/math.h"
#include "skeleton/character_model.h"
#include "skeleton/pose.h"

namespace shaker {

struct TimeInterval {
  double start = 0.0;
  double end = 0.0;

  double duration() const { return end - start; }
  bool contains(double t) const { return t >= start && t <= end; }
  double clamp(double t) const { return t < start ? start : (t > end ? end : t); }
};

// A rigid motion of the root's curves alone (what a clip-pivot applies):
//   rot'(t) = rotate * rot(t),   pos'(t) = final_pos + rotate (pos(t) - pivot_point).
struct RootTransform {
  Vec3 pivot_point{0.0};
  Quat rotate{1.0, 0.0, 0.0, 0.0};
  Vec3 final_pos{0.0};

  void apply(Pose& p) const {
    p.rotations[0] = rotate * p.rotations[0];
    p.root = final_pos + rotate * (p.root - pivot_point);
  }
};

class Clip;

// A clip that is its operand with only the root's curves moved rigidly (see Clip::rigid_view).
struct RigidView {
  const Clip* operand = nullptr;
  RootTransform transform;
};

class Clip {
 public:
  explicit Clip(const CharacterModel& model) : model_(&model) {}
  virtual ~Clip() = default;
  Clip(const Clip&) = delete;
  Clip& operator=(const Clip&) = delete;

  const CharacterModel& model() const { return *model_; }

  // The time span over which the clip is defined. Evaluation outside it holds the nearest end
  // unless an operator says otherwise.
  virtual TimeInterval interval() const = 0;

  // The bodypart-groups the clip provides motion curves for at time t (thesis DefinedGroups),
  // read with the same `below` as evaluate() (a composite below a level defines fewer).
  virtual GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const = 0;

  // Writes the rotations of every bodypart in `groups` into `out` (and the root translation when
  // the root's group is among them), leaving the rest of `out` untouched. Asking for a group the
  // clip does not define at t throws shaker::Error. `below` is passed through to operands; only
  // the composite and mix read it (thesis A.8).
  virtual void evaluate(double t, GroupSet groups, Pose& out,
                        const BelowLevels* below = nullptr) const = 0;

  // Set when this clip is another clip with only the root's curves moved rigidly — the same
  // interval and groups, every other curve equal (a pivot, or any operator that declares it):
  // operators combining several such views of one clip (a blend stepping into a new direction,
  // thesis figure 5-3) then evaluate that clip once. The operand lives as long as this clip.
  virtual std::optional<RigidView> rigid_view() const { return std::nullopt; }

  // One motion curve (thesis GetMotionCurveValue). The defaults evaluate the bodypart's group;
  // leaf clips override them with direct lookups.
  virtual Quat rotation(int bodypart, double t, const BelowLevels* below = nullptr) const;
  virtual Vec3 translation(double t, const BelowLevels* below = nullptr) const;

  // Every defined group at t.
  void pose(double t, Pose& out, const BelowLevels* below = nullptr) const {
    evaluate(t, defined_groups(t, below), out, below);
  }
  // True iff every group of the character model is defined at t (thesis FullComplement).
  bool full_complement(double t) const { return defined_groups(t) == model().all_groups(); }

  // Velocities by central finite differences over +-h seconds, one-sided at the interval's
  // ends (thesis GetMotionCurveVelocity). Angular velocity is in the parent's frame, rad/s.
  Vec3 angular_velocity(int bodypart, double t, double h = 1.0 / 240.0) const;
  Vec3 translation_velocity(double t, double h = 1.0 / 240.0) const;

 protected:
  // Throws when `groups` asks for something absent from `defined`.
  void require_groups(GroupSet groups, GroupSet defined, double t) const;

 private:
  const CharacterModel* model_;
};

using ClipPtr = std::shared_ptr<const Clip>;

// "Left_Arm, Head_Neck": the names of the groups of `groups`, for messages.
std::string group_set_names(const CharacterModel& model, GroupSet groups);

// The root bodypart's group, which also carries the root translation.
inline int root_group(const CharacterModel& m) { return m.bodypart(0).group; }

}  // namespace shaker
