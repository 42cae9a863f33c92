// Readers of export-motion's files written for the tests alone, apart from the engine's writers
// (a second, independent reading of the bytes): NPY 1.0 by the format's specification, CSV by
// splitting on commas, and the motion's files exported to a scratch folder of the build tree.
#pragma once

#include <string>
#include <vector>

#include "clip/sampled_primitive.h"

namespace shaker::test {

struct Table {
  std::vector<std::string> columns;  // CSV only
  int rows = 0, cols = 0;
  std::vector<double> values;  // rows * cols, row-major
  std::string error;           // why the bytes are not what the format says; "" when they are
};

// NPY version 1.0, '<f8', C order, two dimensions; anything else is an error.
Table read_npy(const std::string& bytes);
// A header line of names, then rows of numbers (std::from_chars); every row as wide as the
// header.
Table read_csv(const std::string& text);

std::string slurp(const std::string& path);
// A fresh folder under the build tree.
std::string scratch_dir(const std::string& name);

// The path of a shared CMU trial, or "" when the shared folder does not have it.
std::string shared_trial(const std::string& file);

}  // namespace shaker::test
