#include "clip/mix.h"

#include <cmath>
#include <string>

#include "clip/pose_blend.h"
#include "core/error.h"

namespace shaker {

ClipMix::ClipMix(ClipPtr first, ClipPtr second, std::vector<double> weights, MixOptions o)
    : Clip(first ? first->model() : throw Error("mix: the first operand clip is null")),
      first_(std::move(first)),
      second_(std::move(second)),
      weights_(std::move(weights)),
      mode_(o.mode),
      below_first_(o.below_first),
      below_second_(o.below_second) {
  const CharacterModel& m = model();
  if (!second_) throw Error("mix: the second operand clip is null");
  if (&second_->model() != &m) throw Error("mix: the operands animate different character models");
  if (weights_.size() != size_t(m.group_count()))
    throw Error("mix: expected " + std::to_string(m.group_count()) + " group weights, found " +
                std::to_string(weights_.size()));
  for (int g = 0; g < m.group_count(); ++g) {
    if (!(weights_[g] >= 0.0 && weights_[g] <= 1.0))
      throw Error("mix: the weight of group " + m.group_name(g) + " must lie in [0, 1], found " +
                  std::to_string(weights_[g]));
    if (weights_[g] > 0.0) weighted_ |= group_bit(g);
  }
  if (mode_ == MixMode::kDifferential) {
    const double tref = o.reference_time.value_or(second_->interval().start);
    if (!std::isfinite(tref)) throw Error("mix: the reference time must be finite");
    const GroupSet have = second_->defined_groups(tref, below_second(nullptr));
    for (int g = 0; g < m.group_count(); ++g) {
      if (has_group(weighted_, g) && !has_group(have, g))
        throw Error("mix: differential weight on group " + m.group_name(g) +
                    ", which the second clip does not define at the reference time " +
                    std::to_string(tref) + " s");
    }
    second_->evaluate(tref, weighted_, reference_, below_second(nullptr));
  }
}

GroupSet ClipMix::defined_groups(double t, const BelowLevels* below) const {
  const GroupSet a = first_->defined_groups(t, below_first(below));
  if (mode_ == MixMode::kDifferential) return a;
  return a | (second_->defined_groups(t, below_second(below)) & weighted_);
}

void ClipMix::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  const CharacterModel& m = model();
  const GroupSet a = first_->defined_groups(t, below_first(below));
  const GroupSet b = second_->defined_groups(t, below_second(below)) & weighted_;
  if (mode_ == MixMode::kDifferential) {
    first_->evaluate(t, groups, out, below_first(below));
    const GroupSet layered = groups & b;
    if (!layered) return;
    Pose cur;
    second_->evaluate(t, layered, cur, below_second(below));
    for (int g = 0; g < m.group_count(); ++g) {
      if (has_group(layered, g))
        add_pose_difference(m, group_bit(g), out, cur, reference_, weights_[g], out);
    }
    return;
  }
  require_groups(groups, a | b, t);
  const GroupSet from_a = groups & a, from_b = groups & b;
  if (from_a) first_->evaluate(t, from_a, out, below_first(below));
  if (!from_b) return;
  Pose pb;
  second_->evaluate(t, from_b, pb, below_second(below));
  for (int g = 0; g < m.group_count(); ++g) {
    if (!has_group(from_b, g)) continue;
    if (has_group(from_a, g))
      blend_poses(m, group_bit(g), out, pb, weights_[g], out);
    else
      copy_groups(m, group_bit(g), pb, out);
  }
}

ClipPtr make_mix(ClipPtr first, ClipPtr second, std::vector<double> weights, MixOptions options) {
  return std::make_shared<const ClipMix>(std::move(first), std::move(second), std::move(weights),
                                         std::move(options));
}

std::vector<double> uniform_weights(const CharacterModel& model, double w) {
  return std::vector<double>(model.group_count(), w);
}

}  // namespace shaker
