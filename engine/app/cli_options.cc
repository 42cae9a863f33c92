#include "app/cli_options.h"

#include <unistd.h>

#include <cmath>
#include <exception>
#include <ostream>

#include "core/error.h"

namespace shaker::app {

double whole_number(const std::string& value) {
  if (value.empty()) return std::nan("");  // std::stod reads nothing from "" and would give 0
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  return used == value.size() ? v : std::nan("");
}

double parse_seconds(const std::string& option, const std::string& value) {
  const double v = whole_number(value);
  if (!std::isfinite(v) || v < 0.0)
    throw Error(option + " expects seconds of the source (a number >= 0), got " +
                describe_token(value));
  return v;
}

double parse_frame_rate(const std::string& option, const std::string& value) {
  const double v = whole_number(value);
  if (!(v > 0.0) || v > 10000.0)
    throw Error(option + " expects a frame rate in fps (0 < N <= 10000), got " +
                describe_token(value));
  return v;
}

const std::string& option_value(std::span<const std::string> args, size_t& i) {
  if (i + 1 >= args.size()) throw Error("option " + args[i] + " needs a value");
  if (args[i + 1].empty()) throw Error("option " + args[i] + " needs a value, got an empty one");
  return args[++i];
}

ImageSize parse_image_size(const std::string& v) {
  const size_t x = v.find('x');
  const double w = x == std::string::npos ? NAN : whole_number(v.substr(0, x));
  const double h = x == std::string::npos ? NAN : whole_number(v.substr(x + 1));
  if (!(w >= 16 && w <= 7680 && h >= 16 && h <= 4320))
    throw Error("--size: expected WxH, 16..7680 by 16..4320 pixels, got " + describe_token(v));
  return {int(w), int(h)};
}

void progress_bar(std::ostream& err, int done, int total) {
  const int width = 30, filled = total > 0 ? done * width / total : width;
  err << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done
      << "/" << total << (done == total ? "\n" : "") << std::flush;
}

void progress_lines(std::ostream& err, int done, int total) {
  if (total <= 0 || done <= 0 || done > total) return;
  const int tenth = done * 10 / total;
  if (tenth == (done - 1) * 10 / total) return;  // no tenth crossed by this image
  err << "rendered " << tenth * 10 << "% (" << done << "/" << total << " images)\n" << std::flush;
}

std::function<void(int done, int total)> render_progress(std::ostream& err) {
  if (isatty(STDERR_FILENO)) return [&err](int d, int t) { progress_bar(err, d, t); };
  return [&err](int d, int t) { progress_lines(err, d, t); };
}

}  // namespace shaker::app
