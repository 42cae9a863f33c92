#include "scene/scene_tweaks_file.h"

#include "motion/motion_model.h"
#include "script/tweak.h"

namespace shaker::scene {

namespace {

constexpr double kMaxCanonical = 1000.0;

struct KindRow {
  const char* name;
  script::TweakKind kind;
};
constexpr KindRow kKinds[] = {{"key", script::TweakKind::kKey},
                              {"nail", script::TweakKind::kNail},
                              {"time", script::TweakKind::kTime},
                              {"warp", script::TweakKind::kWarp}};

// Keys a scene's tweak takes besides script::kTweakFields: `layer = N`, the N-th layered action
// over `action` (in the file's order) rather than `action` itself.
constexpr const char* kSceneTweakKeys[] = {"kind",   "action", "layer", "at",    "until", "target",
                                           "rotate", "offset", "point", "shift", "scale"};

// The level-0 action the id names.
int action_of(const TomlReader& r, const toml::node& n, const ActorScript& s) {
  const std::string& id = r.text(n, "action");
  std::vector<std::string> ids;
  for (size_t i = 0; i < s.actions.size(); ++i) {
    if (s.actions[i].id == id) return int(i);
    ids.push_back(s.actions[i].id);
  }
  r.fail(n, "'action': expected the id of one of the actor's actions, got " + describe_token(id) +
                did_you_mean(id, ids));
}

// `layer = N`: the N-th layered action over level-0 action `under`, as the script's layer and
// the action's place in its stream (w.layer, w.action); its model in `model`.
void layered_of(const TomlReader& r, const toml::node& n, const ActorScript& s, int under,
                script::Tweak& w, std::string& model) {
  const double want = r.number_in(n, "layer", 1.0, 1e6, "");
  int count = 0;
  for (size_t l = 0; l < s.script.layers.size(); ++l) {
    const script::ScriptLayer& layer = s.script.layers[l];
    if (layer.spec.under != under) continue;
    for (size_t k = 0; k < layer.actions.size(); ++k) {
      if (++count != want) continue;
      w.layer = int(l);
      w.action = int(k);
      model = layer.actions[k].action.motion_model;
      return;
    }
  }
  r.fail(n, "'layer': expected 1.." + std::to_string(count) + ", the layered actions over " +
                describe_token(s.actions[size_t(under)].id) + ", got " + format_number(want));
}

// A canonical time of an action of motion model `model`: 0 up to its last key-time, which the
// model declares, so that a tweak off its action is refused here rather than when directed.
double canonical_in(const TomlReader& r, const toml::node& n, const char* key,
                    const std::string& model) {
  const std::vector<std::string>& k = motion::motion_model_entry(model).requirements.key_times;
  const double last = k.empty() ? kMaxCanonical : double(k.size()) - 1.0;
  const double v = r.number_in(n, key, 0.0, kMaxCanonical, "(canonical)");
  if (v > last)
    r.fail(n, "'" + std::string(key) + "': expected 0.." + format_number(last) +
                  " (canonical: " + model + "'s key-times " + k.front() + ".." + k.back() +
                  "), got " + format_number(v));
  return v;
}

script::Tweak read_tweak(const TomlReader& r, const toml::table& t, const ActorScript& s) {
  r.check_keys(t, kSceneTweakKeys, "a tweak");
  script::Tweak w;
  w.kind = keyword(r, r.required(t, "kind", "a tweak"), "kind", kKinds).kind;
  w.action = action_of(r, r.required(t, "action", "a tweak"), s);
  std::string model = s.script.actions[size_t(w.action)].action.motion_model;
  if (const toml::node* n = t.get("layer")) layered_of(r, *n, s, w.action, w, model);
  w.at = canonical_in(r, r.required(t, "at", "a tweak"), "at", model);
  if (const toml::node* n = t.get("until")) w.until = canonical_in(r, *n, "until", model);
  if (const toml::node* n = t.get("target")) {
    w.target = r.text(*n, "target");
    try {
      script::check_tweak_target(w, *s.script.actor.character);
    } catch (const Error& e) {
      r.fail(*n, e.what());
    }
  }
  if (const toml::node* n = t.get("rotate")) w.rotate = r.vec3(*n, "rotate");
  if (const toml::node* n = t.get("offset")) w.offset = r.vec3(*n, "offset");
  if (const toml::node* n = t.get("point")) w.point = r.vec3(*n, "point");
  if (const toml::node* n = t.get("shift")) w.shift = r.number_in(*n, "shift", -60.0, 60.0, "s");
  if (const toml::node* n = t.get("scale")) w.scale = r.number_in(*n, "scale", 0.01, 100.0, "");
  try {
    script::check_tweak(w, *s.script.actor.character);
  } catch (const Error& e) {
    r.fail(t, e.what());
  }
  return w;
}

}  // namespace

void read_tweaks(const TomlReader& r, const toml::table& root, SceneModel& scene) {
  const std::vector<const toml::table*> actors = r.tables(*root.get("actor"), "actor");
  for (size_t i = 0; i < actors.size(); ++i) {
    const toml::node* n = actors[i]->get("tweak");
    if (!n) continue;
    ActorScript& s = scene.scripts[i];
    for (const toml::table* t : r.tables(*n, "tweak"))
      s.script.tweaks.push_back(read_tweak(r, *t, s));
  }
}

}  // namespace shaker::scene
