// The files of `shaker export-motion` (docs/motion-export.md): a joint trajectory in MuJoCo's
// qpos layout as CSV (a header of column names, a time column) or NPY (float64, frames x nq),
// the qvel trajectory beside it when asked, the per-frame contact labels as CSV and a sidecar
// JSON that names the joints, their types and their qpos and qvel addresses.
#pragma once

#include <string>
#include <vector>

#include "io/contact_labels.h"
#include "io/joint_trajectory.h"
#include "io/output_files.h"

namespace shaker {

struct MotionFileNames {
  bool npy = false;      // X.npy rather than X.csv
  std::string qpos;      // X.csv or X.npy, as given
  std::string qvel;      // X.qvel.csv or X.qvel.npy; empty without velocities
  std::string sidecar;   // X.json
  std::string contacts;  // X.contacts.csv
};

// The names beside `out` (X.csv or X.npy). Throws shaker::Error for any other ending or an
// empty stem.
MotionFileNames motion_file_names(const std::string& out, bool velocities);

// Rows of `values` (width names.size() each) as CSV: "time," then the names, then per frame
// start + frame / fps and the values, every number in shortest round-trip form.
std::string format_trajectory_csv(const std::vector<std::string>& names,
                                  const std::vector<double>& values, double fps, double start);

// The sidecar: model, frame rate, frame count, nq and nv, each file with its shape, and per
// joint its name, type, bodypart and qpos and qvel addresses, in MuJoCo's order.
std::string format_motion_sidecar(const CharacterModel& model, const JointTrajectory& trajectory,
                                  const MotionFileNames& names);

// Every file of the export, ready for write_output_files.
std::vector<OutputFile> motion_export_files(const CharacterModel& model,
                                            const JointTrajectory& trajectory,
                                            const HandleContacts& contacts,
                                            const MotionFileNames& names);

}  // namespace shaker
