#include "io/gltf_scene.h"

#include <cmath>
#include <set>

#include "core/error.h"

namespace shaker {

namespace {

// An upper bound of one node's mesh in the .bin (io/gltf_shape_mesh.h's meshes are under 12 KiB).
constexpr size_t kMeshBytesBound = 16 * 1024;

void check_name(const std::string& what, const std::string& name) {
  if (name.empty()) throw Error(what + " has an empty name");
  if (name.size() > kMaxGltfNameBytes)
    throw Error(what + " " + describe_token(name) + ": a name is at most " +
                std::to_string(kMaxGltfNameBytes) + " bytes");
  // Printable ASCII without quote or backslash: the name goes into JSON and tools' object names
  // as is, and the scene's entity names are identifiers anyway.
  for (const char c : name) {
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\')
      throw Error(what + " " + describe_token(name) +
                  ": a name is printable ASCII without '\"' or '\\'");
  }
}

void check_colour(const std::string& who, const Vec3& c) {
  for (int k = 0; k < 3; ++k) {
    if (!(c[k] >= 0.0 && c[k] <= 1.0))
      throw Error(who + ": colour components must be in [0, 1], found " + format_number(c[k]));
  }
}

void check_position(const std::string& who, const std::string& what, const Vec3& p) {
  for (int k = 0; k < 3; ++k) {
    if (!(std::fabs(p[k]) <= kMaxGltfCoordinate))
      throw Error(who + ": " + what + " must be finite and within " +
                  format_number(kMaxGltfCoordinate) + " m, found " + format_number(p[k]));
  }
}

// fps, start and count of a sampled track; float32 must tell its frame times apart.
void check_timing(const std::string& who, double fps, double start, size_t frames) {
  if (frames == 0) throw Error(who + ": no frames");
  if (frames > size_t(kMaxGltfFrames))
    throw Error(who + ": " + std::to_string(frames) + " frames, at most " +
                std::to_string(kMaxGltfFrames));
  if (!(fps > 0.0 && fps <= kMaxGltfFps))
    throw Error(who + ": fps must be in (0, " + format_number(kMaxGltfFps) + "], found " +
                format_number(fps));
  if (!(start >= 0.0 && start <= kMaxGltfCoordinate))
    throw Error(who + ": the start time must be in [0, " + format_number(kMaxGltfCoordinate) +
                "] s (glTF times are not negative), found " + format_number(start));
  const float end = float(start + double(frames - 1) / fps);
  const double ulp = double(std::nextafter(end, HUGE_VALF) - end);
  if (frames > 1 && !(1.0 / fps > 2.0 * ulp))
    throw Error(who + ": frames 1/" + format_number(fps) + " s apart near " + format_number(end) +
                " s are closer than float32 times can tell apart");
}

void check_shape(const std::string& who, const Shape& s) {
  for (int k = 0; k < 3; ++k) {
    if (!(s.extent[k] > 0.0 && s.extent[k] <= kMaxGltfExtent))
      throw Error(who + ": shape extents must be in (0, " + format_number(kMaxGltfExtent) +
                  "] m, found " + format_number(s.extent[k]));
  }
  check_position(who, "the shape's centre", s.centre);
  if (s.kind == ShapeKind::kCapsule && (s.extent.z != s.extent.x || s.extent.y < s.extent.x))
    throw Error(who + ": a capsule's extents are (diameter, length with both caps, diameter)");
}

size_t check_character(const GltfCharacter& c, std::set<std::string>& names) {
  check_name("a character", c.name);
  const std::string who = "character '" + c.name + "'";
  if (!c.model) throw Error(who + ": no character model");
  const CharacterModel& m = *c.model;
  const SampledFrames& f = c.frames;
  check_colour(who, c.colour);
  check_timing(who, f.fps, f.start, size_t(f.frame_count < 0 ? 0 : f.frame_count));
  if (f.groups != m.all_groups())
    throw Error(who + ": the frames must define every group of the model '" + m.class_name() + "'");
  const size_t n = size_t(f.frame_count), parts = size_t(m.bodypart_count());
  if (f.root.size() != n || f.rotations.size() != n * parts)
    throw Error(who + ": " + std::to_string(n) + " frames need " + std::to_string(n) +
                " root translations and " + std::to_string(n * parts) + " rotations, found " +
                std::to_string(f.root.size()) + " and " + std::to_string(f.rotations.size()));
  for (size_t i = 0; i < n; ++i) check_position(who, "the root translation", f.root[i]);
  for (const Vec3& r : f.rotations) {
    if (!is_finite(r)) throw Error(who + ": a rotation is not finite");
  }
  for (int b = 0; b < m.bodypart_count(); ++b) {
    check_shape(who + ", bodypart '" + m.bodypart(b).name + "'", m.bodypart(b).shape);
    if (!names.insert(gltf_node_name(c, b)).second)
      throw Error(who + ": the node name '" + gltf_node_name(c, b) + "' is used twice");
  }
  return parts * kMeshBytesBound + n * (4 + 12 + 16 * parts);
}

size_t check_solid(const GltfSolid& s, std::set<std::string>& names) {
  check_name("a solid", s.name);
  const std::string who = "solid '" + s.name + "'";
  check_colour(who, s.colour);
  check_shape(who, s.shape);
  if (s.poses.empty()) throw Error(who + ": no pose");
  if (s.poses.size() > 1) check_timing(who, s.fps, s.start, s.poses.size());
  for (const Transform& p : s.poses) {
    check_position(who, "a translation", p.translation);
    const double len = glm::length(p.rotation);
    if (!is_finite(p.rotation) || !(std::fabs(len - 1.0) <= 1e-6))
      throw Error(who + ": a rotation is not a unit quaternion (length " + format_number(len) +
                  ")");
  }
  if (!names.insert(s.name).second)
    throw Error(who + ": the node name '" + s.name + "' is used twice");
  return kMeshBytesBound + s.poses.size() * (4 + 12 + 16);
}

}  // namespace

std::string gltf_node_name(const GltfCharacter& character, int bodypart) {
  return character.name + "." + character.model->bodypart(bodypart).name;
}

void validate_gltf_scene(const GltfScene& scene) {
  const size_t objects = scene.characters.size() + scene.solids.size();
  if (objects == 0) throw Error("glTF export: the scene has no character and no solid");
  if (objects > kMaxGltfObjects)
    throw Error("glTF export: " + std::to_string(objects) + " characters and solids, at most " +
                std::to_string(kMaxGltfObjects));
  std::set<std::string> names;
  size_t bytes = 0;
  for (const GltfCharacter& c : scene.characters) bytes += check_character(c, names);
  for (const GltfSolid& s : scene.solids) bytes += check_solid(s, names);
  if (bytes > kMaxGltfBinBytes)
    throw Error("glTF export: the scene needs about " + std::to_string(bytes >> 20) +
                " MiB of buffer data, at most " + std::to_string(kMaxGltfBinBytes >> 20));
}

}  // namespace shaker
