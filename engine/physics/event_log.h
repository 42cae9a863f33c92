// Contact events as lines of DIR/events.jsonl (docs/events.md): one JSON object a line, e.g.
// {"t": 3.4667, "type": "contact-begin", "a": "ball1", "b": "hero.R_Hand", "point": [x, y, z],
//  "normal": [..], "impulse": 0.8, "speed": 2.1}
#pragma once

#include <string>
#include <vector>

#include "physics/contact.h"

namespace shaker::physics {

// Values are rounded to kEventDecimals decimals (0.1 mm, 0.1 ms): the log is for reading and
// for triggers, and rounding keeps the text short while still telling 240 Hz substeps apart.
inline constexpr int kEventDecimals = 4;

// A number of the log, rounded so (every line of DIR/events.jsonl writes its numbers with it).
std::string event_number(double v);
std::string event_line(const ContactEvent& e);                     // no newline
std::string event_lines(const std::vector<ContactEvent>& events);  // each ending in '\n'

}  // namespace shaker::physics
