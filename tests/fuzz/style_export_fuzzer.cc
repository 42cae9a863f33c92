// libFuzzer target for the style export (`import-bvh --out X.style`): a BVH file that imports
// becomes a style, default key-times and a registered motion model's, whose written text must
// parse back (a written style is always valid) to the same number of frames and footsteps.
#include <cstdlib>

#include "fuzz_import.h"
#include "io/style_export.h"
#include "motion/motion_model.h"
#include "style/style_parser.h"
#include "style/style_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace shaker;
  static const bool registered = (motion::register_style_requirements(), true);
  (void)registered;
  const auto m = fuzz::import_bytes(data, size, 2000);
  if (!m) return 0;
  for (const char* model : {"imported", "check-watch"}) {
    Style s;
    try {
      s = imported_style(humanoid(), m->frames, m->footsteps, "fuzzed",
                         imported_style_options(model));
    } catch (const Error&) {
      continue;  // too few frames for the key-times
    }
    const std::string text = write_style(s, humanoid(), "fuzzed");
    try {
      const Style back = parse_style(text, "written.style", humanoid());
      if (back.base_motions.size() != 1 ||
          back.base_motions[0].sampled.frames.size() != s.base_motions[0].sampled.frames.size() ||
          back.base_motions[0].footsteps.size() != s.base_motions[0].footsteps.size())
        std::abort();
    } catch (const Error&) {
      std::abort();  // the export wrote a style its own parser refuses
    }
  }
  return 0;
}
