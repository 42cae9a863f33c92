#include "physics/event_log.h"

#include <cmath>

#include "core/json_text.h"

namespace shaker::physics {

namespace {

double rounded(double v) {
  const double scale = std::pow(10.0, kEventDecimals);
  return std::round(v * scale) / scale;
}

std::string vec3(const Vec3& v) {
  return json_vec3(Vec3(rounded(v.x), rounded(v.y), rounded(v.z)));
}

}  // namespace

std::string event_number(double v) { return json_number(rounded(v)); }

std::string event_line(const ContactEvent& e) {
  return "{\"t\": " + event_number(e.t) +
         ", \"type\": " + json_string(contact_phase_name(e.phase)) +
         ", \"a\": " + json_string(e.a) + ", \"b\": " + json_string(e.b) +
         ", \"point\": " + vec3(e.contact.point) + ", \"normal\": " + vec3(e.contact.normal) +
         ", \"impulse\": " + event_number(e.contact.impulse) +
         ", \"speed\": " + event_number(e.contact.speed) + "}";
}

std::string event_lines(const std::vector<ContactEvent>& events) {
  std::string out;
  for (const ContactEvent& e : events) out += event_line(e) + "\n";
  return out;
}

}  // namespace shaker::physics
