// Numbers in the text files io writes for other tools: the shortest decimal that reads back to
// the same double (std::to_chars), so a CSV carries exactly the bits an NPY file does.
#pragma once

#include <string>

namespace shaker {

void append_number(std::string& out, double v);

}  // namespace shaker
