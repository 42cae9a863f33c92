#include "io/gltf_animation.h"

namespace shaker::gltf {

namespace {

void append_rotation(std::vector<float>& out, Quat q) {
  if (!out.empty()) {
    const size_t p = out.size() - 4;
    const double dot = q.x * out[p] + q.y * out[p + 1] + q.z * out[p + 2] + q.w * out[p + 3];
    if (dot < 0.0) q = -q;
  } else {
    q = canonical(q);
  }
  q = glm::normalize(q);
  out.insert(out.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
}

void append_translation(std::vector<float>& out, const Vec3& t) {
  out.insert(out.end(), {float(t.x), float(t.y), float(t.z)});
}

std::vector<float> frame_times(const NodeTrack& t) {
  std::vector<float> times(size_t(t.frames));
  for (int f = 0; f < t.frames; ++f) times[size_t(f)] = float(t.start + f / t.fps);
  return times;
}

struct Sampler {
  int input = 0;
  int output = 0;
};

std::string channel_json(int sampler, int node, const char* path) {
  return "{\"sampler\": " + std::to_string(sampler) +
         ", \"target\": {\"node\": " + std::to_string(node) + ", \"path\": \"" + path + "\"}}";
}

}  // namespace

Quat initial_rotation(const GltfCharacter& character, int bodypart) {
  return canonical(quat_exp(character.frames.rotations[size_t(bodypart)]));
}

std::vector<NodeTrack> character_tracks(const GltfCharacter& character, int first_node) {
  const SampledFrames& f = character.frames;
  const int parts = character.model->bodypart_count();
  std::vector<NodeTrack> tracks;
  if (f.frame_count < 2) return tracks;
  for (int b = 0; b < parts; ++b) {
    NodeTrack t{first_node + b, f.fps, f.start, f.frame_count, {}, {}};
    t.rotations.reserve(size_t(f.frame_count) * 4);
    for (int i = 0; i < f.frame_count; ++i)
      append_rotation(t.rotations, quat_exp(f.rotations[size_t(i) * size_t(parts) + size_t(b)]));
    if (character.model->bodypart(b).parent < 0) {
      for (const Vec3& r : f.root) append_translation(t.translations, r);
    }
    tracks.push_back(std::move(t));
  }
  return tracks;
}

std::vector<NodeTrack> solid_tracks(const GltfSolid& solid, int node) {
  if (solid.poses.size() < 2) return {};
  NodeTrack t{node, solid.fps, solid.start, int(solid.poses.size()), {}, {}};
  for (const Transform& p : solid.poses) {
    append_translation(t.translations, p.translation);
    append_rotation(t.rotations, p.rotation);
  }
  return {std::move(t)};
}

std::string animations_json(std::span<const NodeTrack> tracks, const std::string& name,
                            BufferBuilder& buffer) {
  if (tracks.empty()) return "";
  std::vector<const NodeTrack*> timings;  // the first track of each timing, and its accessor
  std::vector<int> time_accessors;
  std::vector<Sampler> samplers;
  std::string channels;
  for (const NodeTrack& t : tracks) {
    size_t k = 0;
    while (k < timings.size() && !(timings[k]->fps == t.fps && timings[k]->start == t.start &&
                                   timings[k]->frames == t.frames))
      ++k;
    if (k == timings.size()) {
      timings.push_back(&t);
      time_accessors.push_back(
          buffer.add_floats(frame_times(t), AccessorType::kScalar, ViewTarget::kNone));
    }
    const int input = time_accessors[k];
    auto add = [&](const std::vector<float>& values, AccessorType type, const char* path) {
      samplers.push_back({input, buffer.add_floats(values, type, ViewTarget::kNone)});
      channels += channels.empty() ? "\n      " : ",\n      ";
      channels += channel_json(int(samplers.size()) - 1, t.node, path);
    };
    if (!t.translations.empty()) add(t.translations, AccessorType::kVec3, "translation");
    if (!t.rotations.empty()) add(t.rotations, AccessorType::kVec4, "rotation");
  }
  std::string out = "  \"animations\": [{\n    \"name\": \"" + name + "\",\n    \"channels\": [" +
                    channels + "\n    ],\n    \"samplers\": [";
  for (size_t i = 0; i < samplers.size(); ++i) {
    out += i ? ",\n      " : "\n      ";
    out += "{\"input\": " + std::to_string(samplers[i].input) + ", \"interpolation\": \"LINEAR\"" +
           ", \"output\": " + std::to_string(samplers[i].output) + "}";
  }
  return out + "\n    ]\n  }]";
}

}  // namespace shaker::gltf
