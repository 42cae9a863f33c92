// The scene file's top level and its entities; the actors' scripts are scene_script_file.cc's.
#include "scene/scene_file.h"

#include <fstream>
#include <sstream>

#include "core/text_file.h"
#include "scene/scene_script_file.h"
#include "scene/scene_text.h"
#include "scene/scene_toml.h"
#include "scene/scene_triggers_file.h"
#include "scene/scene_tweaks_file.h"
#include "skeleton/humanoid.h"

namespace shaker::scene {

namespace {

constexpr const char* kTopKeys[] = {"version", "fps",    "duration", "actor",  "prop",
                                    "body",    "camera", "light",    "trigger"};
constexpr const char* kActorKeys[] = {"name",   "character", "position", "facing",
                                      "colour", "action",    "tweak"};
constexpr const char* kPropKeys[] = {"name", "shape", "size", "position", "facing", "colour"};
constexpr const char* kBodyKeys[] = {"name",     "shape",    "size",        "mass",
                                     "position", "rotation", "velocity",    "angular-velocity",
                                     "colour",   "friction", "restitution", "rolling-friction",
                                     "points"};
constexpr const char* kCameraKeys[] = {"name",      "mode", "position", "target",
                                       "direction", "fov",  "actor",    "margin"};
constexpr const char* kLightKeys[] = {"name", "direction", "intensity"};

struct ShapeName {
  const char* name;
  Shape shape;
};
constexpr ShapeName kShapes[] = {
    {"box", Shape::kBox}, {"sphere", Shape::kSphere}, {"capsule", Shape::kCapsule}};
constexpr ShapeName kBodyShapes[] = {{"box", Shape::kBox},
                                     {"sphere", Shape::kSphere},
                                     {"capsule", Shape::kCapsule},
                                     {"cylinder", Shape::kCylinder},
                                     {"convex-hull", Shape::kConvexHull}};

struct CameraModeName {
  const char* name;
  CameraMode mode;
};
constexpr CameraModeName kCameraModes[] = {{"frame-all", CameraMode::kFrameAll},
                                           {"follow", CameraMode::kFollow},
                                           {"fixed", CameraMode::kFixed}};

// Names are referenced as NAME or NAME.PART and become file names (DIR/<actor>.bvh).
void check_name(const TomlReader& r, const toml::node& n, const SceneModel& scene) {
  const std::string& name = r.text(n, "name");
  bool ok = !name.empty() && name.size() <= 64 && !std::isdigit((unsigned char)name[0]);
  for (const char c : name) ok = ok && (std::isalnum((unsigned char)c) || c == '_' || c == '-');
  if (!ok) {
    r.fail(n,
           "'name': expected letters, digits, '_' or '-' (not starting with a digit, at most "
           "64), got " +
               describe_token(name));
  }
  if (scene.find(name) != kNoEntity)
    r.fail(n, "'name': a second entity named " + describe_token(name));
}

Entity named_entity(const TomlReader& r, const toml::table& t, std::string_view what,
                    SceneModel& scene) {
  const toml::node& n = r.required(t, "name", what);
  check_name(r, n, scene);
  if (int(scene.registry.count<Named>()) >= kMaxEntities)
    r.fail(n, "more than " + std::to_string(kMaxEntities) + " entities");
  const Entity e = scene.registry.create();
  scene.registry.add(e, Named{r.text(n, "name")});
  return e;
}

Colour colour(const TomlReader& r, const toml::node& n) {
  const Vec3 c = r.vec3(n, "colour");
  for (int i = 0; i < 3; ++i)
    if (c[i] < 0.0 || c[i] > 1.0) r.fail(n, "'colour': expected components in 0..1");
  return c;
}

Vec3 positive_size(const TomlReader& r, const toml::node& n) {
  const Vec3 s = r.vec3(n, "size");
  for (int i = 0; i < 3; ++i)
    if (!(s[i] > 0.0) || s[i] > 100.0) r.fail(n, "'size': expected each in (0, 100] m");
  return s;
}

double radians(const TomlReader& r, const toml::node& n, std::string_view key) {
  return r.number_in(n, key, -360.0, 360.0, "degrees") * kDegToRad;
}

void read_actor(const TomlReader& r, const toml::table& t, SceneModel& scene) {
  r.check_keys(t, kActorKeys, "an actor");
  const Entity e = named_entity(r, t, "an actor", scene);
  ActorComponent a;
  a.character = &humanoid();
  if (const toml::node* n = t.get("character"); n && r.text(*n, "character") != "humanoid")
    r.fail(*n, "'character': expected humanoid (the one character model)");
  if (const toml::node* n = t.get("position")) a.start.origin = r.vec3(*n, "position");
  if (const toml::node* n = t.get("facing")) a.start.facing = radians(r, *n, "facing");
  if (const toml::node* n = t.get("colour")) a.colour = colour(r, *n);
  a.script = int(scene.scripts.size());
  scene.registry.add(e, a);
  scene.scripts.push_back({e, {}, {}});
}

void read_prop(const TomlReader& r, const toml::table& t, SceneModel& scene) {
  r.check_keys(t, kPropKeys, "a prop");
  const Entity e = named_entity(r, t, "a prop", scene);
  PropComponent p;
  if (const toml::node* n = t.get("shape")) p.shape = keyword(r, *n, "shape", kShapes).shape;
  p.size = positive_size(r, r.required(t, "size", "a prop"));
  p.centre = r.vec3(r.required(t, "position", "a prop"), "position");
  if (const toml::node* n = t.get("facing")) p.facing = radians(r, *n, "facing");
  if (const toml::node* n = t.get("colour")) p.colour = colour(r, *n);
  scene.registry.add(e, p);
}

// A convex hull's points (4 to 256, within 100 m of its centre); its size is their bounds.
void read_hull(const TomlReader& r, const toml::table& t, RigidBodyComponent& b) {
  const toml::node& n = r.required(t, "points", "a convex-hull body");
  const toml::array* a = n.as_array();
  if (!a || a->size() < 4 || a->size() > 256)
    r.fail(n, "'points': expected an array of 4 to 256 [x, y, z] points");
  Vec3 lo(1e300), hi(-1e300);
  for (const toml::node& p : *a) {
    const Vec3 v = r.vec3(p, "points");
    if (glm::length(v) > 100.0) r.fail(p, "'points': expected within 100 m of the centre");
    b.points.push_back(v);
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  b.size = hi - lo;
  for (int i = 0; i < 3; ++i)
    if (!(b.size[i] >= 1e-3)) r.fail(n, "'points': a flat hull (extent under 1 mm)");
}

void read_material(const TomlReader& r, const toml::table& t, RigidBodyComponent& b) {
  if (const toml::node* n = t.get("friction")) b.friction = r.number_in(*n, "friction", 0, 10, "");
  if (const toml::node* n = t.get("restitution"))
    b.restitution = r.number_in(*n, "restitution", 0, 1, "");
  if (const toml::node* n = t.get("rolling-friction"))
    b.rolling_friction = r.number_in(*n, "rolling-friction", 0, 1, "");
}

void read_body(const TomlReader& r, const toml::table& t, SceneModel& scene) {
  r.check_keys(t, kBodyKeys, "a body");
  const Entity e = named_entity(r, t, "a body", scene);
  RigidBodyComponent b;
  if (const toml::node* n = t.get("shape")) b.shape = keyword(r, *n, "shape", kBodyShapes).shape;
  if (b.shape == Shape::kConvexHull)
    read_hull(r, t, b);
  else
    b.size = positive_size(r, r.required(t, "size", "a body"));
  if (const toml::node* n = t.get("points"); n && b.shape != Shape::kConvexHull)
    r.fail(*n, "'points': only a convex-hull body has points");
  if (b.shape == Shape::kCapsule && b.size.y < b.size.x)
    r.fail(*t.get("size"), "'size': a capsule's length (y) must be at least its diameter (x)");
  if (const toml::node* n = t.get("mass")) b.mass = r.number_in(*n, "mass", 1e-3, 1e4, "kg");
  b.position = r.vec3(r.required(t, "position", "a body"), "position");
  if (const toml::node* n = t.get("rotation")) {
    const Vec3 d = r.vec3(*n, "rotation") * kDegToRad;  // about x, then y, then z
    b.rotation =
        axis_angle({0, 0, 1}, d.z) * axis_angle({0, 1, 0}, d.y) * axis_angle({1, 0, 0}, d.x);
  }
  if (const toml::node* n = t.get("velocity")) b.velocity = r.vec3(*n, "velocity");
  if (const toml::node* n = t.get("angular-velocity"))
    b.angular_velocity = r.vec3(*n, "angular-velocity");
  if (const toml::node* n = t.get("colour")) b.colour = colour(r, *n);
  read_material(r, t, b);
  scene.registry.add(e, b);
}

void read_camera(const TomlReader& r, const toml::table& t, SceneModel& scene) {
  r.check_keys(t, kCameraKeys, "a camera");
  const Entity e = named_entity(r, t, "a camera", scene);
  CameraComponent c;
  if (const toml::node* n = t.get("mode")) c.mode = keyword(r, *n, "mode", kCameraModes).mode;
  if (const toml::node* n = t.get("position")) c.position = r.vec3(*n, "position");
  if (const toml::node* n = t.get("target")) c.target = r.vec3(*n, "target");
  if (const toml::node* n = t.get("direction")) c.direction = r.vec3(*n, "direction");
  if (const toml::node* n = t.get("fov")) c.fov_deg = r.number_in(*n, "fov", 5.0, 150.0, "degrees");
  if (const toml::node* n = t.get("margin")) c.margin = r.number_in(*n, "margin", 0.5, 10.0, "");
  if (c.mode == CameraMode::kFixed && glm::length(c.position - c.target) < 1e-6)
    r.fail(t, "a fixed camera needs its position away from its target");
  if (const toml::node* n = t.get("actor")) {
    const std::string& who = r.text(*n, "actor");
    c.actor = scene.find(who);
    if (c.actor == kNoEntity || !scene.registry.has<ActorComponent>(c.actor)) {
      std::vector<std::string> actors;
      for (const ActorScript& s : scene.scripts) actors.push_back(scene.name_of(s.actor));
      r.fail(*n, "'actor': no actor named " + describe_token(who) + did_you_mean(who, actors));
    }
  } else if (c.mode == CameraMode::kFollow) {
    r.fail(t, "a follow camera needs 'actor'");
  }
  scene.registry.add(e, c);
}

void read_light(const TomlReader& r, const toml::table& t, SceneModel& scene) {
  r.check_keys(t, kLightKeys, "a light");
  bool have_light = false;
  scene.registry.each<LightComponent>([&](Entity, const LightComponent&) { have_light = true; });
  if (have_light)
    r.fail(t,
           "a second [[light]]: the renderer draws one directional light (the sky's ambient "
           "fills the shadows)");
  const Entity e = named_entity(r, t, "a light", scene);
  LightComponent l;
  if (const toml::node* n = t.get("direction")) {
    l.direction = r.vec3(*n, "direction");
    const double len = glm::length(l.direction);
    if (len < 1e-9) r.fail(*n, "'direction': expected a non-zero vector");
    // Shadows of a light lower than this stretch beyond the floor (render::RenderSettings).
    if (-l.direction.y / len < kMinLightElevation)
      r.fail(*n,
             "'direction': the light must travel downwards, at least 6 degrees below the "
             "horizon (a negative y)");
  }
  if (const toml::node* n = t.get("intensity"))
    l.intensity = r.number_in(*n, "intensity", 0.0, 10.0, "");
  scene.registry.add(e, l);
}

void read_header(const TomlReader& r, const toml::table& root, SceneModel& scene) {
  r.check_keys(root, kTopKeys, "the scene");
  const toml::node* v = root.get("version");
  if (!v)
    throw Error(SourceLocation{r.file, 1, 1},
                "expected 'version = 1' (the scene format's version)");
  scene.version = r.integer(*v, "version");
  if (scene.version > kSceneVersion) {
    r.fail(*v, "the scene is written for scene format version " + std::to_string(scene.version) +
                   "; this shaker reads version " + std::to_string(kSceneVersion) +
                   " (a newer shaker is needed)");
  }
  if (scene.version < 1) r.fail(*v, "'version': expected 1");
  if (const toml::node* n = root.get("fps")) scene.fps = r.number_in(*n, "fps", 1.0, 240.0, "");
  if (const toml::node* n = root.get("duration"))
    scene.duration = r.number_in(*n, "duration", 0.1, 3600.0, "s");
}

toml::table* named_table(toml::table& root, std::string_view key, std::string_view name,
                         std::string_view id_key, const std::string& what) {
  std::vector<std::string> names;
  if (toml::array* a = root[key].as_array()) {
    for (toml::node& n : *a) {
      toml::table* t = n.as_table();
      if (!t) continue;
      const std::optional<std::string> v = (*t)[id_key].value<std::string>();
      if (v == name) return t;
      if (v) names.push_back(*v);
    }
  }
  throw Error(what + ": no " + std::string(key) + " " + describe_token(name) +
              did_you_mean(name, names));
}

// The action with that id, or "action-N" for the N-th (its default id).
toml::table* action_table(toml::table& actor, const std::string& id, const std::string& what) {
  if (id.starts_with("action-") && id.size() > 7 && id.size() < 12 &&
      id.find_first_not_of("0123456789", 7) == std::string::npos) {
    const size_t n = std::stoul(id.substr(7));
    toml::array* a = actor["action"].as_array();
    if (a && n >= 1 && n <= a->size() && (*a)[n - 1].is_table() &&
        !(*a)[n - 1].as_table()->contains("id"))
      return (*a)[n - 1].as_table();
  }
  return named_table(actor, "action", id, "id", what);
}

void apply_override(toml::table& root, const std::string& o) {
  const std::string what = "--set " + describe_token(o);
  const size_t eq = o.find('='), d1 = o.find('.'),
               d2 = d1 == std::string::npos ? d1 : o.find('.', d1 + 1);
  if (eq == std::string::npos || d2 == std::string::npos || d2 > eq)
    throw Error(what + ": expected ACTOR.ACTION.PARAM=VALUE");
  toml::table* actor = named_table(root, "actor", o.substr(0, d1), "name", what);
  toml::table* action = action_table(*actor, o.substr(d1 + 1, d2 - d1 - 1), what);
  const std::string key = o.substr(d2 + 1, eq - d2 - 1), value = o.substr(eq + 1);
  try {
    toml::table v = toml::parse("v = " + value, what);
    action->insert_or_assign(key, std::move(*v.get("v")));
  } catch (const toml::parse_error&) {
    action->insert_or_assign(key, value);
  }
}

}  // namespace

SceneModel parse_scene(std::string_view text, const std::string& source,
                       const SceneLoadOptions& options) {
  if (text.size() > kMaxSceneBytes)
    throw Error(source + ": the scene file is over " + std::to_string(kMaxSceneBytes >> 20) +
                " MiB");
  check_scene_text(text, source);
  const TomlReader r{source};
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw Error(r.at(e.source()), std::string(e.description()));
  }
  for (const std::string& o : options.overrides) apply_override(root, o);
  SceneModel scene;
  scene.source = source;
  read_header(r, root, scene);
  struct Kind {
    const char* key;
    void (*read)(const TomlReader&, const toml::table&, SceneModel&);
  };
  // Props and bodies before actors and cameras, which may name them.
  for (const Kind& k : {Kind{"prop", read_prop}, Kind{"body", read_body}, Kind{"actor", read_actor},
                        Kind{"light", read_light}, Kind{"camera", read_camera}}) {
    const toml::node* n = root.get(k.key);
    if (!n) continue;
    for (const toml::table* t : r.tables(*n, k.key)) k.read(r, *t, scene);
  }
  if (scene.scripts.empty())
    throw Error(SourceLocation{source, 1, 1}, "the scene has no [[actor]]");
  if (int(scene.scripts.size()) > kMaxActors)
    throw Error(source + ": more than " + std::to_string(kMaxActors) + " actors");
  read_scripts(r, root, scene, options);
  read_tweaks(r, root, scene);
  read_triggers(r, root, scene, options);
  return scene;
}

SceneModel load_scene(const std::string& path, const SceneLoadOptions& options) {
  return parse_scene(read_text_file(path, "scene", kMaxSceneBytes), path, options);
}

}  // namespace shaker::scene
