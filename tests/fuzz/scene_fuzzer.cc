// libFuzzer target for the scene parser: any byte sequence either fails with a shaker::Error or
// reads into a scene whose every actor has a script of at least one action, whose `after`s name
// actions that exist and make no cycle, and whose actors all come once in the order the director
// takes them. Anything else (a crash, a sanitizer report, another exception, a broken
// invariant) is a finding. The scene is not run: loading runs nothing but the parser.
#include <cstdint>
#include <algorithm>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "scene/coordination.h"
#include "scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace shaker;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  scene::SceneModel s;
  try {
    s = scene::parse_scene(text, "fuzz.toml", {});
  } catch (const Error&) {
    return 0;
  }
  if (s.scripts.empty()) std::abort();
  for (const scene::ActorScript& a : s.scripts) {
    if (a.script.actions.empty() || a.actions.size() != a.script.actions.size()) std::abort();
    for (const scene::SceneAction& x : a.actions) {
      if (!x.after) continue;
      const size_t other = size_t(x.after->actor_script);
      if (other >= s.scripts.size()) std::abort();
      if (size_t(x.after->action_index) >= s.scripts[other].actions.size()) std::abort();
    }
  }
  std::vector<int> order = scene::actor_order(s);
  std::sort(order.begin(), order.end());
  for (size_t i = 0; i < order.size(); ++i)
    if (order[i] != int(i)) std::abort();
  if (order.size() != s.scripts.size()) std::abort();
  return 0;
}
