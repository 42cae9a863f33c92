// Joint maps for retargeting (which source joint drives which bodypart of the target
// character): the shipped maps for every naming convention of the CMU conversions in
// ../shared/mocap/ and for our own hierarchy, automatic recognition, and user map files.
//
// Map file syntax (one entry a line, '#' starts a comment):
//   name MAP_NAME            optional, the name reports use
//   BODYPART SOURCE_JOINT    e.g. "L_Thigh LeftUpLeg"
// Bodyparts left out keep their rest rotation; source joints left out are folded into their
// nearest mapped parent (their rotation carries on into the mapped joints below them).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"
#include "io/bvh.h"
#include "skeleton/character_model.h"

namespace shaker {

struct JointMap {
  std::string name;
  // (target bodypart, source joint) pairs in the order written.
  std::vector<std::pair<std::string, std::string>> entries;
  // For a map file, where each entry's bodypart and source joint words are (parallel to
  // entries), so binding errors point into the file; empty for the shipped maps.
  std::vector<std::pair<SourceLocation, SourceLocation>> locations;
};

// "cgspeed-motionbuilder", "cgspeed-3dsmax", "cmu-asf", "daz", "shaker" (our own hierarchy as
// the BVH writer writes it).
const std::vector<JointMap>& shipped_joint_maps();

// Parses a map file; errors are "source:line:column: ...".
JointMap parse_joint_map(std::string_view text, const std::string& source);
inline constexpr size_t kMaxJointMapBytes = size_t(1) << 20;
// A `name` line's name: it stands for the file in later messages.
inline constexpr size_t kMaxJointMapNameBytes = 64;
JointMap read_joint_map_file(const std::string& path);

// The shipped map all of whose source joints the file has (the one with most entries when
// several do); throws naming each map and the joints it misses otherwise.
const JointMap& recognise_joint_map(const BvhMotion& motion);

// A map bound to one file and one target: source[b] is the BVH joint driving bodypart b, or -1.
struct BoundJointMap {
  std::string name;
  std::vector<int> source;
};

// Validates the map against both skeletons: known bodyparts (did_you_mean), known source joints
// (did_you_mean), no bodypart or source joint mapped twice, the root and both legs (thigh, shin,
// foot) mapped, and every mapped bodypart's nearest mapped ancestor mapped to an ancestor of its
// source joint.
BoundJointMap bind_joint_map(const JointMap& map, const BvhMotion& motion,
                             const CharacterModel& target);

}  // namespace shaker
