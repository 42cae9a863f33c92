#include "io/npy.h"

#include <bit>
#include <cstdint>

#include "core/error.h"

namespace shaker {

namespace {

constexpr size_t kAlign = 64;
constexpr char kMagic[] = "\x93NUMPY";

void append_le(std::string& out, uint64_t bits, int bytes) {
  for (int k = 0; k < bytes; ++k) out += char((bits >> (8 * k)) & 0xff);
}

}  // namespace

std::string format_npy(std::span<const double> values, int rows, int cols) {
  if (rows < 0 || cols < 0 || values.size() != size_t(rows) * size_t(cols))
    throw Error("NPY: " + std::to_string(values.size()) + " values do not fill a " +
                std::to_string(rows) + " x " + std::to_string(cols) + " array");
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) +
                     ", " + std::to_string(cols) + "), }";
  const size_t preamble = 6 + 2 + 2;  // magic, version, header length
  const size_t header = (preamble + dict.size() + 1 + kAlign - 1) / kAlign * kAlign - preamble;
  dict.append(header - dict.size() - 1, ' ');
  dict += '\n';
  std::string out(kMagic, 6);
  out += char(1);
  out += char(0);
  append_le(out, header, 2);
  out += dict;
  out.reserve(out.size() + 8 * values.size());
  for (double v : values) append_le(out, std::bit_cast<uint64_t>(v), 8);
  return out;
}

}  // namespace shaker
