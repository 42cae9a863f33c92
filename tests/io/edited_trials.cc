#include "edited_trials.h"

#include <algorithm>

namespace shaker::test {

std::filesystem::path shared_cmu_dir() {
  return std::filesystem::path(SHAKER_SHARED_DIR) / "mocap" / "cmu";
}

std::vector<std::string> shared_trials() {
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(shared_cmu_dir())) return out;
  for (const auto& e : std::filesystem::directory_iterator(shared_cmu_dir()))
    if (e.path().extension() == ".bvh") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool shared_trials_present() { return !shared_trials().empty(); }

BvhMotion shared_trial(const std::string& trial) {
  return read_bvh_file((shared_cmu_dir() / (trial + ".bvh")).string());
}

double shared_trial_fps(const std::string& trial) { return trial == "16_01" ? 120.0 : 0.0; }

void zero_end_sites(BvhMotion& m) {
  for (BvhJoint& j : m.joints)
    if (j.end_site) j.offset = Vec3(0.0);
}

void drop_frame(BvhMotion& m, int frame) {
  const auto at = m.values.begin() + ptrdiff_t(frame) * m.channel_count;
  m.values.erase(at, at + m.channel_count);
  --m.frame_count;
}

void prepend_rest_frame(BvhMotion& m, double root_turn_degrees) {
  std::vector<double> rest(m.frame(0), m.frame(0) + m.channel_count);
  for (const BvhJoint& j : m.joints) {
    for (size_t i = 0; i < j.channels.size(); ++i) {
      const BvhChannel c = j.channels[i];
      const bool rotation =
          c == BvhChannel::kXrotation || c == BvhChannel::kYrotation || c == BvhChannel::kZrotation;
      if (!rotation) continue;
      double& v = rest[size_t(j.first_channel) + i];
      v = j.parent < 0 && c == BvhChannel::kYrotation ? root_turn_degrees : 0.0;
    }
  }
  m.values.insert(m.values.begin(), rest.begin(), rest.end());
  ++m.frame_count;
}

}  // namespace shaker::test
