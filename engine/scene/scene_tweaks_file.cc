#include "scene/scene_tweaks_file.h"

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

// The level-0 action the id names (a layered action takes no tweak: its timing is its layer's).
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

script::Tweak read_tweak(const TomlReader& r, const toml::table& t, const ActorScript& s) {
  r.check_keys(t, script::kTweakFields, "a tweak");
  script::Tweak w;
  w.kind = keyword(r, r.required(t, "kind", "a tweak"), "kind", kKinds).kind;
  w.action = action_of(r, r.required(t, "action", "a tweak"), s);
  w.at = r.number_in(r.required(t, "at", "a tweak"), "at", 0.0, kMaxCanonical, "(canonical)");
  if (const toml::node* n = t.get("until"))
    w.until = r.number_in(*n, "until", 0.0, kMaxCanonical, "(canonical)");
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
