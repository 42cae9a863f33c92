// libFuzzer target for command-line option parsing (app/cli_options.h): the bytes, split at
// NUL into arguments, read as the commands read them. An accepted number of seconds is finite
// and >= 0, an accepted frame rate lies in (0, 10000]; anything else is a shaker::Error whose
// message stays short however long the argument (every echoed token is cut).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli_options.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace shaker;
  std::vector<std::string> args(1);
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.emplace_back();
    } else {
      args.back() += char(data[i]);
    }
  }
  auto short_message = [](const Error& e) {
    if (std::string(e.what()).size() > 200) std::abort();
  };
  for (const std::string& value : args) {
    // What the commands' option loops do with `--to VALUE` and with a trailing `--to`.
    const std::vector<std::string> pair = {"--to", value};
    size_t i = 0;
    if (value.empty()) {  // an empty value is refused like a missing one
      try {
        app::option_value(pair, i);
        std::abort();
      } catch (const Error& e) {
        short_message(e);
      }
    } else if (&app::option_value(pair, i) != &pair[1] || i != 1) {
      std::abort();
    }
    try {
      const std::vector<std::string> alone = {"--to"};
      size_t j = 0;
      app::option_value(alone, j);
      std::abort();
    } catch (const Error& e) {
      short_message(e);
    }
    const double n = app::whole_number(value);
    if (value.empty() && !std::isnan(n)) std::abort();  // nothing is not zero
    try {
      const double s = app::parse_seconds("--from", value);
      if (!std::isfinite(s) || s < 0.0 || s != n) std::abort();
    } catch (const Error& e) {
      short_message(e);
    }
    try {
      const double fps = app::parse_frame_rate("--fps", value);
      if (!(fps > 0.0 && fps <= 10000.0) || fps != n) std::abort();
    } catch (const Error& e) {
      short_message(e);
    }
  }
  return 0;
}
