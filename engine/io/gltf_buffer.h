// The binary side of a glTF file: one buffer (the .bin), one bufferView per accessor, each view
// starting on a 4-byte boundary, little-endian float32 and uint16 data. Float accessors carry
// their min and max (the validator checks them against the data, so they are written as the
// exact float values); vertex data and indices name their bufferView targets.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace shaker::gltf {

enum class AccessorType { kScalar, kVec3, kVec4 };
enum class ViewTarget { kNone, kVertices, kIndices };

class BufferBuilder {
 public:
  // Returns the accessor's index. `values` holds count * components of the type.
  int add_floats(std::span<const float> values, AccessorType type, ViewTarget target);
  int add_indices(std::span<const uint16_t> indices);

  // The bytes, moved out: the builder's last use (a long final-cut's buffer is not copied).
  std::string take_bytes() { return std::move(bytes_); }
  // The "buffers", "bufferViews" and "accessors" members of the glTF JSON, each on its own
  // lines, without a trailing comma; `uri` is the .bin's name as the .gltf refers to it.
  std::string json_members(const std::string& uri) const;

 private:
  struct Accessor {
    size_t offset = 0;  // of its bufferView in the buffer
    size_t length = 0;  // bytes
    ViewTarget target = ViewTarget::kNone;
    int component_type = 0;  // 5126 float, 5123 unsigned short
    int count = 0;
    AccessorType type = AccessorType::kScalar;
    std::vector<double> min, max;  // float accessors only
  };
  size_t append(const void* data, size_t length);

  std::string bytes_;
  std::vector<Accessor> accessors_;
};

}  // namespace shaker::gltf
