// libFuzzer target for the style parser: any byte sequence either fails with a shaker::Error or
// parses into a style that writes and parses back to itself and converts (its key goals set
// aside) into clips whose poses are finite; the registered motion models' requirements are
// checked on it too, as `shaker validate` does. Anything else (a crash, a sanitizer report,
// another exception, a mismatch) is a finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "motion/motion_model.h"
#include "skeleton/humanoid.h"
#include "style/base_motion_clip.h"
#include "style/canonical_time.h"
#include "style/style_parser.h"
#include "style/style_validator.h"
#include "style/style_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace shaker;
  static const bool registered = (motion::register_style_requirements(), true);
  (void)registered;
  const CharacterModel& h = humanoid();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Style s;
  try {
    s = parse_style(text, "fuzz.style", h);
  } catch (const Error&) {
    return 0;
  }
  // The requirement checks report findings; they never throw.
  if (const auto req = find_motion_model_requirements(s.motion_model))
    (void)validate_style(s, h, &*req);
  // From here on nothing may throw: a parsed style is valid.
  const std::string written = write_style(s, h);
  if (!(parse_style(written, "written.style", h) == s)) std::abort();
  for (BaseMotion b : s.base_motions) {
    // Goals become joint values through the IK (ik/key_goals.h, not built here); the keys' own
    // values make a clip without them.
    for (PoseKey& k : b.keys) k.goals.clear();
    const ClipPtr clip = base_motion_clip(b, h);
    Pose p = h.rest_pose();
    const double last = double(b.key_times.size() - 1);
    for (double c = 0.0; c <= last; c += 0.25) {
      clip->pose(canonical_to_seconds(b.key_times, c), p);
      if (!is_finite(p.root)) std::abort();
      for (int i = 0; i < h.bodypart_count(); ++i) {
        if (!is_finite(p.rotations[size_t(i)])) std::abort();
      }
    }
    const double t = b.key_times.back().seconds;
    if (std::fabs(seconds_to_canonical(b.key_times, t) - last) > 1e-9) std::abort();
  }
  return 0;
}
