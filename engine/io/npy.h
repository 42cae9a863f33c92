// A writer of NumPy's NPY format, version 1.0, for one C-ordered 2-D array of little-endian
// float64 ('<f8'): the magic "\x93NUMPY", the version bytes 1 0, the header's length as a
// little-endian uint16, the header — the dict "{'descr': '<f8', 'fortran_order': False,
// 'shape': (ROWS, COLS), }" padded with spaces and ended by '\n' so that the data starts at a
// multiple of 64 bytes — then the values row by row.
#pragma once

#include <span>
#include <string>

namespace shaker {

// Throws shaker::Error unless values.size() == rows * cols.
std::string format_npy(std::span<const double> values, int rows, int cols);

}  // namespace shaker
