// BVH motion capture (Biovision hierarchy): the data model of one file and its parser. The
// parser accepts what real files contain (any hierarchy, any channel order per joint, CRLF or
// mixed line ends, tabs, trailing spaces) and reports every malformed case as shaker::Error
// with file:line:column; it never crashes, hangs or allocates without bound on any input.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"

namespace shaker {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

const char* bvh_channel_name(BvhChannel c);

struct BvhJoint {
  std::string name;  // "End Site" joints are named after their parent + "_End"
  int parent = -1;   // index into BvhMotion::joints; -1 for the root
  Vec3 offset{0.0};  // from the parent's joint centre, in file units
  std::vector<BvhChannel> channels;
  int first_channel = 0;  // index of channels[0] within a frame line
  bool end_site = false;
  int line = 0;  // where the joint was declared
};

struct BvhMotion {
  std::string source;
  std::vector<BvhJoint> joints;  // parents before children, in file order
  int channel_count = 0;
  int frame_count = 0;
  double frame_time = 0.0;     // seconds, as the header says
  std::vector<double> values;  // frame_count * channel_count, frame-major, as written

  const double* frame(int f) const { return values.data() + size_t(f) * channel_count; }
  // -1 when absent (End Sites are never found by name).
  int find_joint(std::string_view name) const;
  std::vector<std::string> joint_names() const;
};

// Hard limits that keep hostile input from exhausting memory.
inline constexpr int kBvhMaxJoints = 4096;
inline constexpr int kBvhMaxDepth = 256;
inline constexpr long long kBvhMaxValues = 200'000'000;
// Bytes on one line: a frame line of kBvhMaxJoints joints of 6 channels fits a quarter of it.
inline constexpr size_t kBvhMaxLineBytes = 1u << 20;
// Offsets, positions and angles beyond this are corrupt data, not motion.
inline constexpr double kBvhMaxMagnitude = 1e9;

BvhMotion parse_bvh(std::string_view text, const std::string& source);
// A whole file: the longest CMU trials are ~20 MiB; this is ten hours of them at 120 Hz.
inline constexpr size_t kMaxBvhBytes = size_t(1) << 30;
// Reads (core/text_file.h: a directory or a missing file says so) and parses a file; errors name
// the path.
BvhMotion read_bvh_file(const std::string& path);

// A joint's rotation relative to its parent at frame f: the rotation channels applied in the
// order listed (R = R_first * R_second * R_third), angles in degrees.
Quat bvh_local_rotation(const BvhMotion& m, int joint, int frame);
// A joint's position in its parent's frame at frame f: the offset plus any position channels.
Vec3 bvh_local_translation(const BvhMotion& m, int joint, int frame);
// Joint centres in the zero-rotation pose (every channel zero), in file units.
std::vector<Vec3> bvh_rest_positions(const BvhMotion& m);

}  // namespace shaker
