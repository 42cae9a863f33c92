#include "style/style.h"

namespace shaker {

const Annotation* BaseMotion::find_annotation(std::string_view n) const {
  for (const Annotation& a : annotations) {
    if (a.name == n) return &a;
  }
  return nullptr;
}

const BaseMotion* Style::find_base_motion(std::string_view n) const {
  for (const BaseMotion& b : base_motions) {
    if (b.name == n) return &b;
  }
  return nullptr;
}

const char* handedness_name(Handedness h) {
  switch (h) {
    case Handedness::kNone:
      return "none";
    case Handedness::kLeft:
      return "left";
    case Handedness::kRight:
      return "right";
  }
  return "?";
}

const char* invariant_kind_name(InvariantKind k) {
  switch (k) {
    case InvariantKind::kPosition:
      return "position";
    case InvariantKind::kOrientation:
      return "orientation";
    case InvariantKind::kAim:
      return "aim";
  }
  return "?";
}

const char* transition_duration_name(TransitionDuration d) {
  switch (d) {
    case TransitionDuration::kUnspecified:
      return "unspecified";
    case TransitionDuration::kConstant:
      return "constant";
    case TransitionDuration::kFastAsPossible:
      return "fast-as-possible";
    case TransitionDuration::kProportional:
      return "proportional";
  }
  return "?";
}

const char* transition_geometry_name(TransitionGeometry g) {
  switch (g) {
    case TransitionGeometry::kUnspecified:
      return "unspecified";
    case TransitionGeometry::kBlend:
      return "blend";
    case TransitionGeometry::kPoseToPose:
      return "pose-to-pose";
  }
  return "?";
}

}  // namespace shaker
