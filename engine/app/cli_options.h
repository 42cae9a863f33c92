// Option values the commands share.
#pragma once

#include <functional>
#include <iosfwd>
#include <span>
#include <string>

namespace shaker::app {

// The whole of `value` as a number; NaN when it is not one.
double whole_number(const std::string& value);

// Seconds of a source given to `option`: a finite number >= 0, or shaker::Error saying so.
double parse_seconds(const std::string& option, const std::string& value);

// A frame rate given to `option`: a number with 0 < N <= 10000, or shaker::Error saying so.
double parse_frame_rate(const std::string& option, const std::string& value);

// The value of the option at args[i], moving i onto it; shaker::Error "option X needs a value"
// when args ends first.
const std::string& option_value(std::span<const std::string> args, size_t& i);

struct ImageSize {
  int width = 1280, height = 720;
};
// --size's WxH, 16..7680 by 16..4320 pixels; throws shaker::Error otherwise.
ImageSize parse_image_size(const std::string& value);

// "[#########...........]  45/120" on `err`, redrawn in place (commands call it only on a
// terminal).
void progress_bar(std::ostream& err, int done, int total);
// "rendered 30% (27/91 images)" on `err`, one line at each tenth (a log or CI keeps them).
void progress_lines(std::ostream& err, int done, int total);
// The bar on a terminal, the lines otherwise: what a rendering command reports as it goes.
std::function<void(int done, int total)> render_progress(std::ostream& err);

}  // namespace shaker::app
