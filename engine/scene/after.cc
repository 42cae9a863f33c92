#include "scene/after.h"

#include <charconv>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "motion/motion_model.h"
#include "scene/coordination.h"

namespace shaker::scene {

namespace {

constexpr const char* kForm = "ACTOR.ACTION.KEY-TIME, optionally followed by ' + S' or ' - S'";

[[noreturn]] void bad(std::string_view text, const SourceLocation& where, const std::string& why) {
  throw Error(where,
              "'after': " + why + " in " + describe_token(text) + " (expected " + kForm + ")");
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

double offset_of(std::string_view rest, std::string_view text, const SourceLocation& where) {
  rest = trim(rest);
  if (rest.empty()) return 0.0;
  const double sign = rest.front() == '+' ? 1.0 : rest.front() == '-' ? -1.0 : 0.0;
  if (sign == 0.0) bad(text, where, "expected '+' or '-' after the key-time");
  rest = trim(rest.substr(1));
  double v = 0.0;
  const auto r = std::from_chars(rest.data(), rest.data() + rest.size(), v);
  if (r.ec != std::errc() || r.ptr != rest.data() + rest.size() || !(v >= 0.0) || v > 3600.0)
    bad(text, where, "expected an offset of 0..3600 seconds");
  return sign * v;
}

std::string key_time_of(const After& a, const motion::MotionModelEntry& e) {
  return model_key_time(e, a.actor + "." + a.action, a.key_time, a.where, "after");
}

// Each actor's action ids, the first of an id winning as a scan in order would find it.
using ActionIndex = std::vector<std::unordered_map<std::string_view, int>>;

ActionIndex index_actions(const SceneModel& scene) {
  ActionIndex out(scene.scripts.size());
  for (size_t s = 0; s < scene.scripts.size(); ++s) {
    const std::vector<SceneAction>& actions = scene.scripts[s].actions;
    out[s].reserve(actions.size());
    for (size_t i = 0; i < actions.size(); ++i) out[s].emplace(actions[i].id, int(i));
  }
  return out;
}

// Lookups by hash, and the lists a message suggests from built only for the message: a 16 MiB
// scene of 10^5 references resolves in time linear in its size (tests/scene/scene_scaling_test).
void resolve(const SceneModel& scene, const ActionIndex& index, int own, After& a) {
  const Entity e = scene.find(a.actor);
  if (e == kNoEntity || !scene.registry.has<ActorComponent>(e)) {
    std::vector<std::string> actors;
    for (const ActorScript& s : scene.scripts) actors.push_back(scene.name_of(s.actor));
    throw Error(a.where,
                "'after': no actor " + describe_token(a.actor) + did_you_mean(a.actor, actors));
  }
  a.actor_script = scene.registry.get<ActorComponent>(e).script;
  if (a.actor_script == own)
    throw Error(a.where,
                "'after': an actor's own actions follow one another already; name another actor");
  const ActorScript& other = scene.scripts[size_t(a.actor_script)];
  const auto& ids = index[size_t(a.actor_script)];
  if (const auto it = ids.find(a.action); it != ids.end()) {
    a.action_index = it->second;
    a.key_time = key_time_of(a, motion::motion_model_entry(
                                    other.script.actions[size_t(it->second)].action.motion_model));
    return;
  }
  std::vector<std::string> names;
  for (const SceneAction& action : other.actions) names.push_back(action.id);
  throw Error(a.where, "'after': actor '" + a.actor + "' has no action " +
                           describe_token(a.action) + did_you_mean(a.action, names));
}

}  // namespace

std::string model_key_time(const motion::MotionModelEntry& e, const std::string& action,
                           const std::string& written, const SourceLocation& where,
                           std::string_view key) {
  const std::string name = written == "achieve-goal"   ? e.achieve_goal
                           : written == "release-goal" ? e.release_goal
                                                       : written;
  std::vector<std::string> names = {"achieve-goal", "release-goal"};
  for (const std::string& k : e.requirements.key_times) {
    if (k == name) return k;
    names.push_back(k);
  }
  throw Error(where, "'" + std::string(key) + "': motion model '" + e.name + "' (action " +
                         describe_token(action) + ") has no key-time " + describe_token(written) +
                         did_you_mean(written, names));
}

After parse_after(std::string_view text, const SourceLocation& where) {
  After a;
  a.where = where;
  const std::string_view s = trim(text);
  const size_t d1 = s.find('.');
  const size_t d2 = d1 == std::string_view::npos ? d1 : s.find('.', d1 + 1);
  if (d2 == std::string_view::npos) bad(text, where, "expected two dots");
  const size_t space = s.find(' ', d2);
  a.actor = std::string(s.substr(0, d1));
  a.action = std::string(s.substr(d1 + 1, d2 - d1 - 1));
  a.key_time =
      std::string(s.substr(d2 + 1, space == std::string_view::npos ? space : space - d2 - 1));
  if (a.actor.empty() || a.action.empty() || a.key_time.empty()) bad(text, where, "an empty name");
  a.offset = space == std::string_view::npos ? 0.0 : offset_of(s.substr(space), text, where);
  return a;
}

void resolve_afters(SceneModel& scene) {
  const ActionIndex index = index_actions(scene);
  for (size_t s = 0; s < scene.scripts.size(); ++s)
    for (SceneAction& a : scene.scripts[s].actions)
      if (a.after) resolve(scene, index, int(s), *a.after);
  check_no_cycle(scene);
}

}  // namespace shaker::scene
