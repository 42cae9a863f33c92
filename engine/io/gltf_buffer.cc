#include "io/gltf_buffer.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/error.h"
#include "io/number_text.h"

namespace shaker::gltf {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian");

namespace {

struct TypeInfo {
  AccessorType type;
  const char* name;  // glTF's accessor.type
  int components;
};
constexpr TypeInfo kTypes[] = {
    {AccessorType::kScalar, "SCALAR", 1},
    {AccessorType::kVec3, "VEC3", 3},
    {AccessorType::kVec4, "VEC4", 4},
};

const TypeInfo& info(AccessorType t) {
  for (const TypeInfo& i : kTypes) {
    if (i.type == t) return i;
  }
  return kTypes[0];
}

void append_list(std::string& out, const std::vector<double>& v) {
  out += "[";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    append_number(out, v[i]);
  }
  out += "]";
}

}  // namespace

size_t BufferBuilder::append(const void* data, size_t length) {
  bytes_.resize((bytes_.size() + 3) / 4 * 4, '\0');
  const size_t offset = bytes_.size();
  bytes_.append(static_cast<const char*>(data), length);
  return offset;
}

int BufferBuilder::add_floats(std::span<const float> values, AccessorType type, ViewTarget target) {
  const int n = info(type).components;
  if (values.empty() || values.size() % size_t(n) != 0)
    throw Error("glTF buffer: " + std::to_string(values.size()) + " floats are not whole " +
                info(type).name + " elements");
  Accessor a;
  a.length = values.size() * sizeof(float);
  a.offset = append(values.data(), a.length);
  a.target = target;
  a.component_type = 5126;
  a.count = int(values.size() / size_t(n));
  a.type = type;
  a.min.assign(size_t(n), HUGE_VAL);
  a.max.assign(size_t(n), -HUGE_VAL);
  for (size_t i = 0; i < values.size(); ++i) {
    a.min[i % size_t(n)] = std::min(a.min[i % size_t(n)], double(values[i]));
    a.max[i % size_t(n)] = std::max(a.max[i % size_t(n)], double(values[i]));
  }
  accessors_.push_back(std::move(a));
  return int(accessors_.size()) - 1;
}

int BufferBuilder::add_indices(std::span<const uint16_t> indices) {
  if (indices.empty() || indices.size() % 3 != 0)
    throw Error("glTF buffer: " + std::to_string(indices.size()) + " indices are not triangles");
  Accessor a;
  a.length = indices.size() * sizeof(uint16_t);
  a.offset = append(indices.data(), a.length);
  a.target = ViewTarget::kIndices;
  a.component_type = 5123;
  a.count = int(indices.size());
  accessors_.push_back(std::move(a));
  return int(accessors_.size()) - 1;
}

std::string BufferBuilder::json_members(const std::string& uri) const {
  std::string out = "  \"buffers\": [{\"uri\": \"" + uri +
                    "\", \"byteLength\": " + std::to_string(bytes_.size()) + "}],\n";
  out += "  \"bufferViews\": [";
  for (size_t i = 0; i < accessors_.size(); ++i) {
    const Accessor& a = accessors_[i];
    out += i ? ",\n    " : "\n    ";
    out += "{\"buffer\": 0, \"byteOffset\": " + std::to_string(a.offset) +
           ", \"byteLength\": " + std::to_string(a.length);
    if (a.target == ViewTarget::kVertices) out += ", \"target\": 34962";
    if (a.target == ViewTarget::kIndices) out += ", \"target\": 34963";
    out += "}";
  }
  out += "\n  ],\n  \"accessors\": [";
  for (size_t i = 0; i < accessors_.size(); ++i) {
    const Accessor& a = accessors_[i];
    out += i ? ",\n    " : "\n    ";
    out += "{\"bufferView\": " + std::to_string(i) +
           ", \"componentType\": " + std::to_string(a.component_type) +
           ", \"count\": " + std::to_string(a.count) + ", \"type\": \"" + info(a.type).name + "\"";
    if (!a.min.empty()) {
      out += ", \"min\": ";
      append_list(out, a.min);
      out += ", \"max\": ";
      append_list(out, a.max);
    }
    out += "}";
  }
  return out + "\n  ]";
}

}  // namespace shaker::gltf
