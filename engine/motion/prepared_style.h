// A style made ready for its motion model (thesis 5.2.2, "geometric alignment"): loaded,
// validated against the model's requirements, and each base motion turned into a clip pivoted
// so that at the model's alignment key-time its root stands over the origin facing +Z. Built
// once per style and shared (an interactive edit re-executes the model against the same one).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "clip/clip.h"
#include "style/style.h"
#include "style/style_validator.h"

namespace shaker::motion {

struct PreparedBaseMotion {
  const BaseMotion* source = nullptr;  // within PreparedStyle::style()
  ClipPtr clip;                        // aligned at the alignment key-time
  double align_time = 0.0;             // that key-time, seconds of the base motion
};

class PreparedStyle {
 public:
  // Throws shaker::Error when the style does not meet `requirements` or lacks the alignment
  // key-time.
  PreparedStyle(Style style, const CharacterModel& model, std::string path,
                const MotionModelRequirements& requirements, const std::string& align_key_time);
  PreparedStyle(const PreparedStyle&) = delete;
  PreparedStyle& operator=(const PreparedStyle&) = delete;

  const Style& style() const { return style_; }
  const std::string& name() const { return style_.name; }
  const std::string& path() const { return path_; }
  const CharacterModel& model() const { return *model_; }
  const std::vector<PreparedBaseMotion>& base_motions() const { return base_motions_; }
  // The style's `defaults` entry for a parameter, or nullptr.
  const ParameterDefault* find_default(std::string_view name) const;

 private:
  Style style_;
  const CharacterModel* model_;
  std::string path_;
  std::vector<PreparedBaseMotion> base_motions_;
};

using PreparedStylePtr = std::shared_ptr<const PreparedStyle>;

// The rigid alignment of one base-motion clip: pivoted about its root's floor point at `time`
// so that the root stands over the origin facing +Z then.
ClipPtr align_base_motion(const ClipPtr& clip, double time);

}  // namespace shaker::motion
