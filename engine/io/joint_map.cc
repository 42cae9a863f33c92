#include "io/joint_map.h"

#include <cctype>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"
#include "io/legs.h"

namespace shaker {

namespace {

// Target bodyparts in humanoid order, then the source names of each convention.
const char* const kParts[] = {
    "Waist",     "Abdomen", "Chest",      "Neck",    "Head",      "L_Shoulder", "L_Bicep",
    "L_Forearm", "L_Hand",  "R_Shoulder", "R_Bicep", "R_Forearm", "R_Hand",     "L_Thigh",
    "L_Shin",    "L_Foot",  "L_Toes",     "R_Thigh", "R_Shin",    "R_Foot",     "R_Toes"};
constexpr int kPartCount = sizeof(kParts) / sizeof(kParts[0]);

// The forearm's twist lives in the CMU wrist joint (ASF lwrist = cgspeed LeftHand, a zero-length
// bone at the forearm's end), so our forearm (bend + twist) follows the wrist joint and our hand
// the joint after it (ASF lhand = cgspeed LeftFingerBase); the elbow's rotation reaches the
// forearm through the chain.
// The spine's lowest zero-length joint (LowerBack, lowerback) and the hip joints (LHipJoint) are
// left out: they are folded into the mapped joints above them.
const char* const kMotionBuilder[kPartCount] = {
    "Hips",         "Spine",       "Spine1",          "Neck",           "Head",
    "LeftShoulder", "LeftArm",     "LeftHand",        "LeftFingerBase", "RightShoulder",
    "RightArm",     "RightHand",   "RightFingerBase", "LeftUpLeg",      "LeftLeg",
    "LeftFoot",     "LeftToeBase", "RightUpLeg",      "RightLeg",       "RightFoot",
    "RightToeBase"};
// The 3dsMax-friendly release hangs the arms down and moves the forearm's twist into the elbow
// (LeftElbow: bend and twist) and the hand's rotation into the wrist (LeftWrist); its lhand is a
// zero-length joint whose channels stay zero. So our forearm follows the elbow and our hand the
// wrist (following LeftWrist with the forearm turned our forearm by the hand's bend, up to 179
// degrees past its limits).
const char* const k3dsMax[kPartCount] = {
    "Hips",         "Chest",      "Chest2",    "lowerneck",   "Head",          "LeftCollar",
    "LeftShoulder", "LeftElbow",  "LeftWrist", "RightCollar", "RightShoulder", "RightElbow",
    "RightWrist",   "LeftHip",    "LeftKnee",  "LeftAnkle",   "LeftToe",       "RightHip",
    "RightKnee",    "RightAnkle", "RightToe"};
const char* const kAsf[kPartCount] = {
    "hip",    "upperback", "thorax",    "lowerneck", "head",   "lclavicle", "lhumerus",
    "lwrist", "lhand",     "rclavicle", "rhumerus",  "rwrist", "rhand",     "lfemur",
    "ltibia", "lfoot",     "ltoes",     "rfemur",    "rtibia", "rfoot",     "rtoes"};
// The Daz/Poser skeleton has no toe joints; the buttocks fold into the pelvis.
const char* const kDaz[kPartCount] = {
    "hip",      "abdomen", "chest",   "neck",   "head",     "lCollar", "lShldr",
    "lForeArm", "lHand",   "rCollar", "rShldr", "rForeArm", "rHand",   "lThigh",
    "lShin",    "lFoot",   nullptr,   "rThigh", "rShin",    "rFoot",   nullptr};

JointMap make_map(const char* name, const char* const (&names)[kPartCount]) {
  JointMap m{name, {}, {}};
  for (int i = 0; i < kPartCount; ++i) {
    if (names[i]) m.entries.emplace_back(kParts[i], names[i]);
  }
  return m;
}

std::vector<JointMap> build_maps() {
  std::vector<JointMap> maps = {make_map("cgspeed-motionbuilder", kMotionBuilder),
                                make_map("cgspeed-3dsmax", k3dsMax), make_map("cmu-asf", kAsf),
                                make_map("daz", kDaz), make_map("shaker", kParts)};
  return maps;
}

bool is_ancestor(const BvhMotion& m, int ancestor, int j) {
  for (int p = m.joints[j].parent; p >= 0; p = m.joints[p].parent) {
    if (p == ancestor) return true;
  }
  return false;
}

}  // namespace

const std::vector<JointMap>& shipped_joint_maps() {
  static const std::vector<JointMap> maps = build_maps();
  return maps;
}

JointMap parse_joint_map(std::string_view text, const std::string& source) {
  JointMap map{source, {}, {}};
  int line_no = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    std::vector<std::pair<std::string, int>> words;  // word and its column
    for (size_t i = 0; i < line.size();) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const size_t s = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i > s) words.emplace_back(std::string(line.substr(s, i - s)), int(s) + 1);
    }
    if (words.empty()) continue;
    if (words.size() != 2)
      throw Error(SourceLocation{source, line_no, words[0].second},
                  "expected 'BODYPART SOURCE_JOINT' (or 'name MAP_NAME'), found " +
                      std::to_string(words.size()) + " words");
    if (words[0].first == "name") {
      // The name stands for the file in later messages: a bounded one keeps them short.
      if (words[1].first.size() > kMaxJointMapNameBytes)
        throw Error(SourceLocation{source, line_no, words[1].second},
                    "expected a map name of at most " + std::to_string(kMaxJointMapNameBytes) +
                        " bytes, found " + std::to_string(words[1].first.size()) + " (" +
                        describe_token(words[1].first) + ")");
      map.name = words[1].first;
    } else {
      map.entries.emplace_back(words[0].first, words[1].first);
      map.locations.emplace_back(SourceLocation{source, line_no, words[0].second},
                                 SourceLocation{source, line_no, words[1].second});
    }
  }
  if (map.entries.empty()) throw Error(SourceLocation{source, 0, 0}, "the map has no entries");
  return map;
}

JointMap read_joint_map_file(const std::string& path) {
  return parse_joint_map(read_text_file(path, "joint map", kMaxJointMapBytes), path);
}

const JointMap& recognise_joint_map(const BvhMotion& motion) {
  const JointMap* best = nullptr;
  std::string misses;
  for (const JointMap& map : shipped_joint_maps()) {
    std::string missing;
    int n_missing = 0;
    for (const auto& [part, joint] : map.entries) {
      if (motion.find_joint(joint) < 0) {
        if (n_missing++ < 4) missing += (missing.empty() ? "" : ", ") + joint;
      }
    }
    if (n_missing == 0) {
      if (!best || map.entries.size() > best->entries.size()) best = &map;
    } else {
      misses += "\n  " + map.name + " lacks " + std::to_string(n_missing) + " joints (" + missing +
                (n_missing > 4 ? ", ..." : "") + ")";
    }
  }
  if (!best)
    throw Error(SourceLocation{motion.source, 0, 0},
                "no shipped joint map fits this skeleton (root " +
                    describe_token(motion.joints.empty() ? std::string() : motion.joints[0].name) +
                    "); give one with --map FILE:" + misses);
  return *best;
}

BoundJointMap bind_joint_map(const JointMap& map, const BvhMotion& motion,
                             const CharacterModel& target) {
  BoundJointMap bound{map.name, std::vector<int>(target.bodypart_count(), -1)};
  const std::vector<std::string> joint_names = motion.joint_names();
  std::vector<int> used_by(motion.joints.size(), -1);
  const SourceLocation where{map.name, 0, 0};
  for (size_t e = 0; e < map.entries.size(); ++e) {
    const auto& [part, joint] = map.entries[e];
    const bool located = e < map.locations.size();
    const SourceLocation& at_part = located ? map.locations[e].first : where;
    const SourceLocation& at_joint = located ? map.locations[e].second : where;
    const int b = target.find_bodypart(part);
    if (b < 0)
      throw Error(at_part, "unknown bodypart " + describe_token(part) + " of " +
                               target.class_name() + did_you_mean(part, target.bodypart_names()));
    const int j = motion.find_joint(joint);
    if (j < 0)
      throw Error(at_joint, "bodypart " + part + ": the BVH file has no joint " +
                                describe_token(joint) + did_you_mean(joint, joint_names));
    if (bound.source[b] >= 0) throw Error(at_part, "bodypart " + part + " is mapped twice");
    if (used_by[j] >= 0)
      throw Error(at_joint, "joint " + describe_token(joint) + " drives both " +
                                target.bodypart(used_by[j]).name + " and " + part);
    bound.source[b] = j;
    used_by[j] = b;
  }
  const int root = 0;
  if (bound.source[root] < 0)
    throw Error(where, "the root bodypart " + target.bodypart(root).name + " is not mapped");
  for (const Leg& leg : character_legs(target)) {
    for (const int b : {leg.thigh, leg.shin, leg.foot}) {
      if (bound.source[b] < 0)
        throw Error(where, "bodypart " + target.bodypart(b).name +
                               " is not mapped (the legs set the scale and the footsteps)");
    }
  }
  for (int b = 1; b < target.bodypart_count(); ++b) {
    if (bound.source[b] < 0) continue;
    int a = target.bodypart(b).parent;
    while (a > 0 && bound.source[a] < 0) a = target.bodypart(a).parent;
    if (!is_ancestor(motion, bound.source[a], bound.source[b]))
      throw Error(where, "joint " + describe_token(motion.joints[bound.source[b]].name) + " (for " +
                             target.bodypart(b).name + ") is not below joint " +
                             describe_token(motion.joints[bound.source[a]].name) + " (for " +
                             target.bodypart(a).name + ") in the BVH hierarchy");
  }
  return bound;
}

}  // namespace shaker
