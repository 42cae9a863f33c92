#include "io/gltf_writer.h"

#include <cctype>
#include <filesystem>

#include "core/error.h"
#include "io/gltf_animation.h"
#include "io/gltf_buffer.h"
#include "io/gltf_shape_mesh.h"
#include "io/number_text.h"

namespace shaker {

namespace {

// The JSON arrays of the document, built in order, each entry one line.
struct Document {
  gltf::BufferBuilder buffer;
  std::vector<std::string> nodes, meshes, materials;
  std::vector<int> scene_nodes;
  std::vector<gltf::NodeTrack> tracks;
  struct Geometry {
    Shape shape;
    int positions = 0, normals = 0, indices = 0;  // accessors
  };
  std::vector<Geometry> geometries;  // one per distinct shape, shared by the meshes
};

std::string numbers(std::initializer_list<double> values) {
  std::string out = "[";
  for (const double v : values) {
    if (out.size() > 1) out += ", ";
    append_number(out, v);
  }
  return out + "]";
}

const Document::Geometry& geometry(Document& d, const Shape& s) {
  for (const Document::Geometry& g : d.geometries) {
    if (g.shape.kind == s.kind && g.shape.extent == s.extent && g.shape.centre == s.centre)
      return g;
  }
  const gltf::ShapeMesh m = gltf::make_shape_mesh(s);
  using gltf::AccessorType, gltf::ViewTarget;
  d.geometries.push_back(
      {s, d.buffer.add_floats(m.positions, AccessorType::kVec3, ViewTarget::kVertices),
       d.buffer.add_floats(m.normals, AccessorType::kVec3, ViewTarget::kVertices),
       d.buffer.add_indices(m.indices)});
  return d.geometries.back();
}

int add_material(Document& d, const std::string& name, const Vec3& colour) {
  d.materials.push_back("{\"name\": \"" + name +
                        "\", \"pbrMetallicRoughness\": {\"baseColorFactor\": " +
                        numbers({colour.r, colour.g, colour.b, 1.0}) +
                        ", \"metallicFactor\": 0, \"roughnessFactor\": 0.8}}");
  return int(d.materials.size()) - 1;
}

int add_mesh(Document& d, const std::string& name, const Shape& shape, int material) {
  const Document::Geometry& g = geometry(d, shape);
  d.meshes.push_back("{\"name\": \"" + name + "\", \"primitives\": [{\"attributes\": " +
                     "{\"POSITION\": " + std::to_string(g.positions) + ", \"NORMAL\": " +
                     std::to_string(g.normals) + "}, \"indices\": " + std::to_string(g.indices) +
                     ", \"material\": " + std::to_string(material) + ", \"mode\": 4}]}");
  return int(d.meshes.size()) - 1;
}

std::string node_json(const std::string& name, int mesh, const Vec3& t, const Quat& q,
                      const std::vector<int>& children) {
  std::string out = "{\"name\": \"" + name + "\", \"mesh\": " + std::to_string(mesh) +
                    ", \"translation\": " + numbers({t.x, t.y, t.z}) +
                    ", \"rotation\": " + numbers({q.x, q.y, q.z, q.w});
  if (!children.empty()) {
    out += ", \"children\": [";
    for (size_t i = 0; i < children.size(); ++i)
      out += (i ? ", " : "") + std::to_string(children[i]);
    out += "]";
  }
  return out + "}";
}

void add_character(Document& d, const GltfCharacter& c) {
  const CharacterModel& m = *c.model;
  const int first = int(d.nodes.size());
  const int material = add_material(d, c.name, c.colour);
  for (int b = 0; b < m.bodypart_count(); ++b) {
    const Bodypart& part = m.bodypart(b);
    std::vector<int> children;
    for (int k = b + 1; k < m.bodypart_count(); ++k) {
      if (m.bodypart(k).parent == b) children.push_back(first + k);
    }
    const std::string name = gltf_node_name(c, b);
    const int mesh = add_mesh(d, name, part.shape, material);
    const Vec3 t = part.parent < 0 ? c.frames.root[0] : part.offset;
    d.nodes.push_back(node_json(name, mesh, t, gltf::initial_rotation(c, b), children));
    if (part.parent < 0) d.scene_nodes.push_back(first + b);
  }
  for (gltf::NodeTrack& t : gltf::character_tracks(c, first)) d.tracks.push_back(std::move(t));
}

void add_solid(Document& d, const GltfSolid& s) {
  const int node = int(d.nodes.size());
  const int mesh = add_mesh(d, s.name, s.shape, add_material(d, s.name, s.colour));
  const Transform& p = s.poses[0];
  d.nodes.push_back(node_json(s.name, mesh, p.translation, glm::normalize(p.rotation), {}));
  d.scene_nodes.push_back(node);
  for (gltf::NodeTrack& t : gltf::solid_tracks(s, node)) d.tracks.push_back(std::move(t));
}

void append_array(std::string& out, const char* key, const std::vector<std::string>& items) {
  out += "  \"" + std::string(key) + "\": [";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ",\n    " : "\n    ") + items[i];
  out += "\n  ],\n";
}

void check_uri(const std::string& uri) {
  bool ok = !uri.empty() && uri.size() <= kMaxGltfNameBytes;
  for (const char c : uri)
    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-');
  if (!ok)
    throw Error("glTF export: the .bin's name " + describe_token(uri) +
                " must be letters, digits, '.', '_' and '-' (it is the .gltf's buffer URI)");
}

}  // namespace

GltfFiles format_gltf(const GltfScene& scene, const std::string& bin_uri) {
  check_uri(bin_uri);
  validate_gltf_scene(scene);
  Document d;
  for (const GltfCharacter& c : scene.characters) add_character(d, c);
  for (const GltfSolid& s : scene.solids) add_solid(d, s);
  // Written after the meshes so that the buffer holds the geometry first, then the animation.
  const std::string animations = gltf::animations_json(d.tracks, "scene", d.buffer);
  std::string out = "{\n  \"asset\": {\"version\": \"2.0\", \"generator\": \"Shaker\"},\n";
  out += "  \"scene\": 0,\n  \"scenes\": [{\"name\": \"scene\", \"nodes\": [";
  for (size_t i = 0; i < d.scene_nodes.size(); ++i)
    out += (i ? ", " : "") + std::to_string(d.scene_nodes[i]);
  out += "]}],\n";
  append_array(out, "nodes", d.nodes);
  append_array(out, "meshes", d.meshes);
  append_array(out, "materials", d.materials);
  if (!animations.empty()) out += animations + ",\n";
  out += d.buffer.json_members(bin_uri) + "\n}\n";
  return {std::move(out), d.buffer.take_bytes()};
}

std::vector<OutputFile> gltf_output_files(const GltfScene& scene, const std::string& gltf_path) {
  const std::filesystem::path path(gltf_path);
  if (path.extension() != ".gltf" || path.stem().empty())
    throw Error("glTF export: the output must be a FILE.gltf, found " + describe_token(gltf_path));
  std::filesystem::path bin = path;
  bin.replace_extension(".bin");
  GltfFiles files = format_gltf(scene, bin.filename().string());
  return {{gltf_path, std::move(files.gltf)}, {bin.string(), std::move(files.bin)}};
}

void write_gltf(const GltfScene& scene, const std::string& gltf_path) {
  write_output_files(gltf_output_files(scene, gltf_path));
}

}  // namespace shaker
