#include "scene/scene_script_file.h"

#include <algorithm>
#include <string>
#include <unordered_set>

#include "core/json_text.h"
#include "motion/motion_model.h"
#include "motion/style_library.h"
#include "scene/after.h"
#include "scene/coordination.h"
#include "script/action_words.h"
#include "skeleton/humanoid.h"

namespace shaker::scene {

namespace {

constexpr const char* kActionKeys[] = {"id", "model", "style", "after", "layered", "then"};

// NAME.PART as a target parameter's text: ACTOR:HANDLE for an actor's handle, body:NAME or
// body:NAME.top for a prop or a rigid body (its centre, the centre of its top).
std::string reference_text(const TomlReader& r, const toml::node& n, const SceneModel& scene) {
  const std::string& s = r.text(n, "target");
  const size_t dot = s.find('.');
  const std::string head = s.substr(0, dot),
                    part = dot == std::string::npos ? "" : s.substr(dot + 1);
  const Entity e = scene.find(head);
  if (e == kNoEntity) {
    r.fail(n, "expected [x, y, z] or an entity's name (NAME, NAME.top, ACTOR.HANDLE), got " +
                  describe_token(s) + did_you_mean(head, scene.names()));
  }
  if (const ActorComponent* a = scene.registry.has<ActorComponent>(e)
                                    ? &scene.registry.get<ActorComponent>(e)
                                    : nullptr) {
    std::vector<std::string> handles;
    for (const Handle& h : a->character->handles()) handles.push_back(h.name);
    for (const std::string& h : handles)
      if (h == part) return head + ":" + part;
    r.fail(n, "actor " + describe_token(head) + " has no handle " + describe_token(part) +
                  did_you_mean(part, handles));
  }
  if (scene.registry.has<PropComponent>(e) || scene.registry.has<RigidBodyComponent>(e)) {
    if (part.empty() || part == "top") return "body:" + s;
    r.fail(n, "expected " + head + " or " + head + ".top, got " + describe_token(s) +
                  did_you_mean(part, {"top"}));
  }
  r.fail(n, describe_token(head) + " is a camera or a light, not something to aim at");
}

// A parameter's value as `shaker act` writes it: [x, y, z] as X,Y,Z, numbers exactly.
std::string value_text(const TomlReader& r, const toml::node& n, std::string_view key,
                       const motion::ParameterDecl* decl, const SceneModel& scene) {
  if (decl && decl->type == motion::ParameterType::kTarget && n.is_string())
    return reference_text(r, n, scene);
  if (const toml::array* a = n.as_array()) {
    // [x, y, z] as X,Y,Z; a path [[x, z], [x, z]] as X,Z;X,Z.
    std::string out;
    for (const toml::node& e : *a) {
      out += out.empty() ? "" : e.is_array() ? ";" : ",";
      if (!e.is_array()) {
        out += json_number(r.number(e, key));
        continue;
      }
      std::string point;
      for (const toml::node& x : *e.as_array())
        point += (point.empty() ? "" : ",") + json_number(r.number(x, key));
      out += point;
    }
    return out;
  }
  if (n.is_number()) return json_number(r.number(n, key));
  if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
  return r.text(n, key);
}

const motion::MotionModelEntry& model_of(const TomlReader& r, const toml::node& n) {
  const std::string& name = r.text(n, "model");
  std::vector<std::string> names;
  for (const motion::MotionModelEntry& e : motion::motion_models()) {
    if (e.name == name) return e;
    names.push_back(e.name);
  }
  r.fail(n, "unknown motion model " + describe_token(name) + did_you_mean(name, names));
}

void check_style(const TomlReader& r, const toml::node& n, const std::string& model,
                 const SceneLoadOptions& o) {
  const std::string& style = r.text(n, "style");
  if (o.styles_dir.empty() || style.find('/') != std::string::npos) return;
  // A library for its listing only: nothing is loaded.
  const std::vector<std::string> styles =
      motion::StyleLibrary(o.styles_dir, humanoid()).style_names(model);
  for (const std::string& s : styles)
    if (s == style) return;
  std::string list;
  for (const std::string& s : styles) list += (list.empty() ? "" : ", ") + s;
  r.fail(n, "motion model '" + model + "' has no style " + describe_token(style) +
                " (its styles: " + list + ")" + did_you_mean(style, styles));
}

bool is_action_key(std::string_view k) {
  for (const char* a : kActionKeys)
    if (k == a) return true;
  return false;
}

// `layered = true`: the action goes on a layer over the last action before it (script/layer.h),
// its `start` and `groups` the layer's; it has no id or after (its start method times it). With
// `then = true` it is the next action of that layer's stream, on its groups.
void read_layered(const TomlReader& r, const toml::table& t, const SceneModel& scene,
                  const motion::MotionModelEntry& entry, ActorScript& out) {
  for (const char* k : {"id", "after"}) {
    if (const toml::node* n = t.get(k))
      r.fail(*n, "a layered action is timed by its 'start', it takes no '" + std::string(k) + "'");
  }
  script::ActionWords w;
  w.model = entry.name;
  w.layered = true;
  // `then = true`: the next action of the layer above, not a layer of its own.
  if (const toml::node* n = t.get("then")) w.layer_then = r.boolean(*n, "then");
  if (const toml::node* n = t.get("style")) w.style = r.text(*n, "style");
  for (auto&& [key, value] : t) {
    if (is_action_key(key.str())) continue;
    const motion::ParameterDecl* decl = motion::find_decl(entry.parameters, key.str());
    w.settings.push_back(std::string(key.str()) + "=" +
                         value_text(r, value, key.str(), decl, scene));
  }
  try {
    script::add_layer(out.script, w);
  } catch (const Error& e) {
    throw Error(r.at(t), e.what());
  }
}

// Each `hold-until = "ID"`: the hold released at the end of that later action of the actor.
void read_releases(const TomlReader& r, const std::vector<const toml::table*>& tables,
                   ActorScript& out) {
  int action = 0;
  for (const toml::table* t : tables) {
    const toml::node* layered = t->get("layered");
    if (layered && r.boolean(*layered, "layered")) continue;
    if (const toml::node* n = t->get("hold-until")) {
      const std::string& id = r.text(*n, "hold-until");
      std::vector<std::string> ids;
      int found = -1;
      for (size_t i = 0; i < out.actions.size(); ++i) {
        ids.push_back(out.actions[i].id);
        if (out.actions[i].id == id) found = int(i);
      }
      if (found <= action)
        r.fail(*n, "'hold-until': expected the id of a later action of the actor, got " +
                       describe_token(id) + (found < 0 ? did_you_mean(id, ids) : ""));
      if (!t->get("hold")) r.fail(*n, "'hold-until' needs 'hold': the groups held");
      script::add_hold_word(out.script, action, "hold-until", std::to_string(found + 1));
    }
    ++action;
  }
}

}  // namespace

std::string setting_text(const TomlReader& r, const toml::node& value, std::string_view key,
                         const std::string& model, const SceneModel& scene) {
  const motion::MotionModelEntry& entry = motion::motion_model_entry(model);
  return value_text(r, value, key, motion::find_decl(entry.parameters, key), scene);
}

void read_setting(const TomlReader& r, const toml::key& key, const toml::node& value,
                  const SceneModel& scene, script::Script& script, script::ScriptAction& a) {
  if (key.str() == "start-position" || key.str() == "start-facing") {
    throw Error(r.at(key.source()), "'" + std::string(key.str()) +
                                        "': set the actor's 'position' and 'facing' instead");
  }
  const std::string text = setting_text(r, value, key.str(), a.action.motion_model, scene);
  try {
    script::add_setting(script, a, std::string(key.str()), text);
  } catch (const Error& e) {
    throw Error(r.at(key.source()), e.what());
  }
}

namespace {

// read_action with `ids` the ids of out.actions, kept by the caller across an actor's actions.
void read_action_with_ids(const TomlReader& r, const toml::table& t, const SceneModel& scene,
                          const SceneLoadOptions& o, std::unordered_set<std::string>& ids,
                          ActorScript& out) {
  const motion::MotionModelEntry& entry = model_of(r, r.required(t, "model", "an action"));
  if (const toml::node* n = t.get("layered"); n && r.boolean(*n, "layered")) {
    if (const toml::node* st = t.get("style")) check_style(r, *st, entry.name, o);
    read_layered(r, t, scene, entry, out);
    return;
  }
  if (const toml::node* n = t.get("then"))
    r.fail(*n, "'then' continues a layer's stream: it needs 'layered = true'");
  script::ScriptAction a;
  a.action = {entry.name, "default", {}};
  if (const toml::node* n = t.get("style")) {
    check_style(r, *n, entry.name, o);
    a.action.style = r.text(*n, "style");
  }
  SceneAction sa;
  sa.where = r.at(t);
  sa.id = "action-" + std::to_string(out.actions.size() + 1);
  if (const toml::node* n = t.get("id")) sa.id = r.text(*n, "id");
  // A hash set, not a scan of the actions before: 4096 actions an actor stay linear.
  if (!ids.insert(sa.id).second)
    r.fail(t.get("id") ? *t.get("id") : t, "a second action with id " + describe_token(sa.id));
  if (const toml::node* n = t.get("after")) sa.after = parse_after(r.text(*n, "after"), r.at(*n));
  for (auto&& [key, value] : t) {
    if (is_action_key(key.str())) continue;
    if (key.str() == "hold-until") continue;  // an action's id, read once they all are
    if (script::is_hold_word(key.str())) {
      try {
        script::add_hold_word(out.script, int(out.script.actions.size()), std::string(key.str()),
                              r.text(value, key.str()));
      } catch (const Error& e) {
        throw Error(r.at(key.source()), e.what());
      }
      continue;
    }
    read_setting(r, key, value, scene, out.script, a);
  }
  out.script.actions.push_back(std::move(a));
  out.actions.push_back(std::move(sa));
}

}  // namespace

void read_action(const TomlReader& r, const toml::table& t, const SceneModel& scene,
                 const SceneLoadOptions& o, ActorScript& out) {
  std::unordered_set<std::string> ids;
  for (const SceneAction& a : out.actions) ids.insert(a.id);
  read_action_with_ids(r, t, scene, o, ids, out);
}

void read_scripts(const TomlReader& r, const toml::table& root, SceneModel& scene,
                  const SceneLoadOptions& options) {
  const std::vector<const toml::table*> actors = r.tables(*root.get("actor"), "actor");
  for (size_t i = 0; i < actors.size(); ++i) {
    ActorScript& s = scene.scripts[i];
    const ActorComponent& a = scene.registry.get<ActorComponent>(s.actor);
    s.script.actor = {scene.name_of(s.actor), a.character, a.start, std::nullopt};
    const toml::node* n = actors[i]->get("action");
    if (!n)
      throw Error(r.at(*actors[i]), "actor '" + s.script.actor.name + "' has no [[actor.action]]");
    const std::vector<const toml::table*> tables = r.tables(*n, "action");
    if (int(tables.size()) > kMaxActionsPerActor)
      r.fail(*n, "more than " + std::to_string(kMaxActionsPerActor) + " actions");
    std::unordered_set<std::string> ids;  // of the actions read so far
    ids.reserve(tables.size());
    for (const toml::table* t : tables) read_action_with_ids(r, *t, scene, options, ids, s);
    read_releases(r, tables, s);
  }
  resolve_afters(scene);
}

}  // namespace shaker::scene
