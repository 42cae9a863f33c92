// The humanoid's mass-speed limits (thesis 6.1.3.4): per bodypart-group the fastest own-muscles
// mass speed in fast captured motion — CMU trials 79_91 (throw), 79_08 (boxing), 02_04 (jump),
// 49_04 (run, leap) and 06_14 (basketball), imported onto the humanoid and analysed at 30 fps
// by ik::analyse_mass_speed_limits, a lateral pair taking the larger of its two (one set of
// muscles, mirrored: the trials favour the right hand). tests/motion/mass_speed_table_test.cc
// recomputes them from
// ../shared/mocap and prints the table when it drifts.
#include <string_view>

#include "core/error.h"
#include "motion/transition_plan.h"

namespace shaker::motion {

namespace {

struct GroupLimit {
  std::string_view group;
  double kg_m_per_s;
};

constexpr GroupLimit kHumanoidLimits[] = {
    {"Waist", 40.5},     {"Torso", 44.7},    {"Head_Neck", 7.2},  {"Left_Leg", 48.9},
    {"Right_Leg", 48.9}, {"Left_Arm", 28.5}, {"Right_Arm", 28.5},
};

}  // namespace

std::vector<double> mass_speed_limits(const CharacterModel& model) {
  std::vector<double> out(model.group_count(), 0.0);
  for (int g = 0; g < model.group_count(); ++g) {
    const GroupLimit* found = nullptr;
    for (const GroupLimit& l : kHumanoidLimits) {
      if (l.group == model.group_name(g)) found = &l;
    }
    if (!found)
      throw Error("no mass-speed limit for bodypart-group '" + model.group_name(g) + "' of " +
                  model.class_name());
    out[g] = found->kg_m_per_s;
  }
  return out;
}

}  // namespace shaker::motion
