#include "skeleton/humanoid.h"

#include "skeleton/character_table.h"

namespace shaker {

namespace {

// The project's definition of the canonical humanoid, in the layout of humanoid.tsv. Limits may
// be refined here (keeping humanoid.md's sign conventions), each listed with its source in
// docs/humanoid.md, which prints this table; every other column is the design's.
constexpr const char* kTable =
    R"TSV(# Canonical humanoid "adult-male-180" — one row per bodypart, parent before child. See humanoid.md.
# Frame: metres, right-handed, +Y up, actor faces +Z, actor's left is +X (glTF conventions).
# Rest pose = every joint rotation identity: standing upright, arms hanging straight down, palms facing the thighs, feet forward.
# offset_*: this bodypart's joint centre in the parent's frame, at rest (for the root: its world position at rest).
# type: rigid6 = free root (3 translation + 3 rotation); ball3 = ball-and-socket; pivot2 = two rotation axes (axes column);
#   elbow2 = bend about x then twist about y; hinge1 = one axis. Angles in degrees, right-hand rule (humanoid.md).
# limits_deg: hinge/pivot/elbow: axis:min:max per axis. ball3: twist:min:max about the local Y axis, then the swing's
#   rotation-vector components sx:min:max and sz:min:max, the swing bounded by the ellipse quadrants through those half-axes.
# mass_kg: segment mass (Dempster-style fractions of 75 kg); shape: ellipsoid or box with full extents x,y,z in metres,
#   centred at centre_* in the bodypart's own frame (origin at its joint centre).
name	parent	group	type	axes	offset_x	offset_y	offset_z	mass_kg	shape	extent_x	extent_y	extent_z	centre_x	centre_y	centre_z	limits_deg	mirror
Waist	-	Waist	rigid6	-	0	1.00	0	10.65	ellipsoid	0.32	0.20	0.20	0	-0.03	0	-	Waist
Abdomen	Waist	Torso	ball3	-	0	0.10	0	10.40	ellipsoid	0.30	0.20	0.19	0	0.085	0	twist:-35:35 sx:-25:50 sz:-30:30	Abdomen
Chest	Abdomen	Torso	hinge1	x	0	0.17	0	15.21	box	0.34	0.26	0.21	0	0.13	0	x:-20:35	Chest
Neck	Chest	Head_Neck	pivot2	x,z	0	0.25	0	1.08	ellipsoid	0.10	0.11	0.10	0	0.05	0	x:-40:50 z:-35:35	Neck
Head	Neck	Head_Neck	ball3	-	0	0.10	0	5.00	ellipsoid	0.17	0.23	0.20	0	0.09	0.01	twist:-70:70 sx:-40:30 sz:-30:30	Head
L_Shoulder	Chest	Left_Arm	pivot2	z,y	0.02	0.20	0	0.50	ellipsoid	0.17	0.06	0.06	0.085	0	0	z:-10:40 y:-25:25	R_Shoulder
L_Bicep	L_Shoulder	Left_Arm	ball3	-	0.17	0	0	2.10	ellipsoid	0.09	0.33	0.09	0	-0.165	0	twist:-90:90 sx:-170:60 sz:-30:170	R_Bicep
L_Forearm	L_Bicep	Left_Arm	elbow2	x,y	0	-0.33	0	1.20	ellipsoid	0.07	0.26	0.07	0	-0.13	0	x:-150:0 y:-80:90	R_Forearm
L_Hand	L_Forearm	Left_Arm	pivot2	z,x	0	-0.26	0	0.45	box	0.03	0.19	0.09	0	-0.095	0	z:-70:60 x:-20:35	R_Hand
R_Shoulder	Chest	Right_Arm	pivot2	z,y	-0.02	0.20	0	0.50	ellipsoid	0.17	0.06	0.06	-0.085	0	0	z:-40:10 y:-25:25	L_Shoulder
R_Bicep	R_Shoulder	Right_Arm	ball3	-	-0.17	0	0	2.10	ellipsoid	0.09	0.33	0.09	0	-0.165	0	twist:-90:90 sx:-170:60 sz:-170:30	L_Bicep
R_Forearm	R_Bicep	Right_Arm	elbow2	x,y	0	-0.33	0	1.20	ellipsoid	0.07	0.26	0.07	0	-0.13	0	x:-150:0 y:-90:80	L_Forearm
R_Hand	R_Forearm	Right_Arm	pivot2	z,x	0	-0.26	0	0.45	box	0.03	0.19	0.09	0	-0.095	0	z:-60:70 x:-20:35	L_Hand
L_Thigh	Waist	Left_Leg	ball3	-	0.09	-0.07	0	7.50	ellipsoid	0.15	0.44	0.15	0	-0.22	0	twist:-40:40 sx:-120:20 sz:-25:45	R_Thigh
L_Shin	L_Thigh	Left_Leg	hinge1	x	0	-0.44	0	3.49	ellipsoid	0.10	0.42	0.10	0	-0.21	0	x:0:150	R_Shin
L_Foot	L_Shin	Left_Leg	ball3	-	0	-0.42	0	0.90	box	0.09	0.07	0.19	0	-0.035	0.045	twist:-25:25 sx:-40:50 sz:-30:20	R_Foot
L_Toes	L_Foot	Left_Leg	hinge1	x	0	-0.05	0.14	0.19	box	0.09	0.03	0.06	0	0	0.03	x:-60:45	R_Toes
R_Thigh	Waist	Right_Leg	ball3	-	-0.09	-0.07	0	7.50	ellipsoid	0.15	0.44	0.15	0	-0.22	0	twist:-40:40 sx:-120:20 sz:-45:25	L_Thigh
R_Shin	R_Thigh	Right_Leg	hinge1	x	0	-0.44	0	3.49	ellipsoid	0.10	0.42	0.10	0	-0.21	0	x:0:150	L_Shin
R_Foot	R_Shin	Right_Leg	ball3	-	0	-0.42	0	0.90	box	0.09	0.07	0.19	0	-0.035	0.045	twist:-25:25 sx:-40:50 sz:-20:30	L_Foot
R_Toes	R_Foot	Right_Leg	hinge1	x	0	-0.05	0.14	0.19	box	0.09	0.03	0.06	0	0	0.03	x:-60:45	L_Toes
)TSV";

std::vector<Handle> standard_handles(const CharacterModel& m) {
  std::vector<Handle> h;
  for (const char* side : {"L_", "R_"}) {
    const std::string s(side);
    const int foot = m.bodypart_index(s + "Foot");
    const int toes = m.bodypart_index(s + "Toes");
    const int hand = m.bodypart_index(s + "Hand");
    h.push_back({s + "Foot.ball", foot, m.bodypart(toes).offset});
    h.push_back({s + "Foot.heel", foot, Vec3(0, -0.05, -0.05)});
    h.push_back({s + "Hand.palm", hand, Vec3(0, -0.08, 0)});
    h.push_back({s + "Hand.fingertip", hand, Vec3(0, -0.19, 0)});
  }
  h.push_back({"Head.eyes", m.bodypart_index("Head"), Vec3(0, 0.08, 0.08)});
  return h;
}

CharacterModel build() {
  CharacterTable t = parse_character_table(
      kTable, "humanoid.tsv",
      {"Waist", "Torso", "Head_Neck", "Left_Leg", "Right_Leg", "Left_Arm", "Right_Arm"});
  CharacterModel plain("humanoid", t.bodyparts, t.group_names, {});
  return CharacterModel("humanoid", t.bodyparts, t.group_names, standard_handles(plain));
}

}  // namespace

const CharacterModel& humanoid() {
  static const CharacterModel model = build();
  return model;
}

std::string humanoid_table() {
  const CharacterTable t = parse_character_table(kTable, "humanoid.tsv");
  return format_character_table(humanoid(), t.preamble);
}

}  // namespace shaker
