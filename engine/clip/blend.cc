#include "clip/blend.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "clip/pose_blend.h"
#include "core/error.h"

namespace shaker {

ClipBlend::ClipBlend(ClipPtr first, ClipPtr second, BlendOptions o)
    : Clip(first ? first->model() : throw Error("blend: the first operand clip is null")),
      first_(std::move(first)),
      second_(std::move(second)) {
  if (!second_) throw Error("blend: the second operand clip is null");
  if (&second_->model() != &model())
    throw Error("blend: the operands animate different character models");
  const TimeInterval a = first_->interval(), b = second_->interval();
  const double lo = std::max(a.start, b.start), hi = std::min(a.end, b.end);
  if (lo > hi)
    throw Error("blend: the operands do not overlap in time ([" + format_number(a.start) + ", " +
                format_number(a.end) + "] and [" + format_number(b.start) + ", " +
                format_number(b.end) + "])");
  start_ = std::isnan(o.start) ? lo : o.start;
  end_ = std::isnan(o.end) ? hi : o.end;
  if (!std::isfinite(start_) || !std::isfinite(end_) || start_ > end_ || start_ < lo || end_ > hi)
    throw Error("blend: the blend region [" + format_number(start_) + ", " + format_number(end_) +
                "] must lie within the overlap [" + format_number(lo) + ", " + format_number(hi) +
                "]");
  if (!(o.start_slope >= 0.0 && o.start_slope <= 3.0 && o.end_slope >= 0.0 && o.end_slope <= 3.0))
    throw Error("blend: the weight curve's slopes must lie in [0, 3]");
  m0_ = o.start_slope;
  m1_ = o.end_slope;
  interval_ = {std::min(a.start, b.start), std::max(a.end, b.end)};
  const std::optional<RigidView> va = first_->rigid_view(), vb = second_->rigid_view();
  if (va && vb && va->operand == vb->operand) {
    shared_operand_ = va->operand;
    transform_a_ = va->transform;
    transform_b_ = vb->transform;
  }
}

double ClipBlend::weight(double t) const {
  if (t < start_) return 0.0;
  if (t > end_) return 1.0;
  if (end_ == start_) return t > start_ ? 1.0 : 0.0;
  return blend_weight((t - start_) / (end_ - start_), m0_, m1_);
}

GroupSet ClipBlend::defined_groups(double t, const BelowLevels* below) const {
  if (t < start_) return first_->defined_groups(t, below);
  if (t > end_) return second_->defined_groups(t, below);
  return first_->defined_groups(t, below) | second_->defined_groups(t, below);
}

void ClipBlend::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  if (t < start_) return first_->evaluate(t, groups, out, below);
  if (t > end_) return second_->evaluate(t, groups, out, below);
  const GroupSet a = first_->defined_groups(t, below), b = second_->defined_groups(t, below);
  require_groups(groups, a | b, t);
  const double w = weight(t);
  if (shared_operand_) {
    // One evaluation: slerp(q, q, w) = q on every curve but the root's.
    const int rg = root_group(model());
    shared_operand_->evaluate(t, groups, out, below);
    if (!has_group(groups, rg)) return;
    Pose pb;
    pb.root = out.root;
    pb.rotations[0] = out.rotations[0];
    transform_a_.apply(out);
    transform_b_.apply(pb);
    out.rotations[0] = slerp(out.rotations[0], pb.rotations[0], w);
    out.root += (pb.root - out.root) * w;
    return;
  }
  const GroupSet from_a = groups & a, from_b = groups & b;
  if (from_a) first_->evaluate(t, from_a, out, below);
  if (from_b) {
    Pose pb;
    second_->evaluate(t, from_b, pb, below);
    blend_poses(model(), from_a & from_b, out, pb, w, out);
    copy_groups(model(), from_b & ~from_a, pb, out);
  }
}

ClipPtr make_blend(ClipPtr first, ClipPtr second, BlendOptions options) {
  return std::make_shared<const ClipBlend>(std::move(first), std::move(second), options);
}

}  // namespace shaker
