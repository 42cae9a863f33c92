#include "io/motion_export.h"

#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "core/json_text.h"
#include "io/npy.h"
#include "io/number_text.h"

namespace shaker {

namespace {

std::string file_entry(const std::string& path, bool npy, int rows, int cols) {
  return "{\"file\": " + json_string(std::filesystem::path(path).filename().string()) +
         ", \"format\": \"" + (npy ? "npy" : "csv") + "\", \"shape\": [" + std::to_string(rows) +
         ", " + std::to_string(cols) + "]}";
}

}  // namespace

MotionFileNames motion_file_names(const std::string& out, bool velocities) {
  MotionFileNames n;
  n.npy = out.ends_with(".npy");
  const std::string stem = out.substr(0, out.size() < 4 ? 0 : out.size() - 4);
  const std::string file_stem = std::filesystem::path(stem).filename().string();
  if ((!n.npy && !out.ends_with(".csv")) || file_stem.empty())
    throw Error("--out must name a file ending in .csv or .npy, got '" + out + "'");
  const std::string ext = n.npy ? ".npy" : ".csv";
  n.qpos = out;
  if (velocities) n.qvel = stem + ".qvel" + ext;
  n.sidecar = stem + ".json";
  n.contacts = stem + ".contacts.csv";
  return n;
}

std::string format_trajectory_csv(const std::vector<std::string>& names,
                                  const std::vector<double>& values, double fps, double start) {
  const size_t width = names.size();
  if (width == 0 || values.size() % width != 0)
    throw Error("trajectory CSV: " + std::to_string(values.size()) + " values in rows of " +
                std::to_string(width));
  std::string s = "time";
  for (const std::string& n : names) s += ',' + n;
  s += '\n';
  s.reserve(s.size() + values.size() * 22);
  for (size_t f = 0, rows = values.size() / width; f < rows; ++f) {
    append_number(s, start + double(f) / fps);
    for (size_t k = 0; k < width; ++k) {
      s += ',';
      append_number(s, values[f * width + k]);
    }
    s += '\n';
  }
  return s;
}

std::string format_motion_sidecar(const CharacterModel& model, const JointTrajectory& t,
                                  const MotionFileNames& names) {
  const MjcfLayout& l = t.layout;
  std::string s = "{\n  \"generator\": \"shaker export-motion\",\n";
  s += "  \"model\": " + json_string(model.class_name()) + ",\n  \"fps\": ";
  append_number(s, t.fps);
  s += ",\n  \"start\": ";
  append_number(s, t.start);
  s += ",\n  \"frames\": " + std::to_string(t.frame_count) + ",\n";
  s += "  \"nq\": " + std::to_string(l.nq) + ",\n  \"nv\": " + std::to_string(l.nv) + ",\n";
  s += "  \"quaternion_order\": \"w,x,y,z\",\n";
  s += "  \"qpos\": " + file_entry(names.qpos, names.npy, t.frame_count, l.nq) + ",\n";
  s += "  \"qvel\": " +
       (names.qvel.empty() ? std::string("null")
                           : file_entry(names.qvel, names.npy, t.frame_count, l.nv)) +
       ",\n";
  s += "  \"contacts\": {\"file\": " +
       json_string(std::filesystem::path(names.contacts).filename().string()) +
       ", \"format\": \"csv\", \"columns\": [\"L_Foot.heel\", \"L_Foot.ball\", "
       "\"R_Foot.heel\", \"R_Foot.ball\"]},\n";
  s += "  \"joints\": [\n";
  for (size_t i = 0; i < l.joints.size(); ++i) {
    const MjcfJoint& j = l.joints[i];
    s += "    {\"name\": " + json_string(j.name) + ", \"type\": \"" + mjcf_joint_kind_name(j.kind) +
         "\", \"bodypart\": " + json_string(model.bodypart(j.bodypart).name) +
         ", \"qpos_address\": " + std::to_string(j.qpos_address) +
         ", \"qvel_address\": " + std::to_string(j.qvel_address) + "}" +
         (i + 1 < l.joints.size() ? ",\n" : "\n");
  }
  s += "  ]\n}\n";
  return s;
}

std::vector<OutputFile> motion_export_files(const CharacterModel& model, const JointTrajectory& t,
                                            const HandleContacts& contacts,
                                            const MotionFileNames& names) {
  if (contacts.heel[0].size() != size_t(t.frame_count))
    throw Error("motion export: contact labels of " + std::to_string(contacts.heel[0].size()) +
                " frames for a trajectory of " + std::to_string(t.frame_count));
  std::vector<OutputFile> files;
  const MjcfLayout& l = t.layout;
  files.push_back({names.qpos, names.npy
                                   ? format_npy(t.qpos, t.frame_count, l.nq)
                                   : format_trajectory_csv(qpos_names(l), t.qpos, t.fps, t.start)});
  if (!names.qvel.empty()) {
    if (t.qvel.size() != size_t(t.frame_count) * l.nv)
      throw Error("motion export: velocities asked for but not computed");
    files.push_back(
        {names.qvel, names.npy ? format_npy(t.qvel, t.frame_count, l.nv)
                               : format_trajectory_csv(qvel_names(l), t.qvel, t.fps, t.start)});
  }
  files.push_back({names.sidecar, format_motion_sidecar(model, t, names)});
  files.push_back({names.contacts, format_contacts_csv(contacts, t.fps, t.start)});
  return files;
}

}  // namespace shaker
