#include "style/canonical_time.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"

namespace shaker {

namespace {

void check_key_times(std::span<const KeyTime> k) {
  if (k.size() < 2) {
    throw Error("canonical time: expected at least 2 key-times, found " + std::to_string(k.size()));
  }
  for (size_t i = 0; i < k.size(); ++i) {
    if (!std::isfinite(k[i].seconds) || (i > 0 && !(k[i].seconds > k[i - 1].seconds))) {
      throw Error("canonical time: expected finite, strictly increasing key-times, found " +
                  describe_token(k[i].name) + " at " + std::to_string(k[i].seconds) + " s");
    }
  }
}

}  // namespace

double canonical_to_seconds(std::span<const KeyTime> k, double c) {
  check_key_times(k);
  const double last = double(k.size() - 1);
  if (!(c >= 0.0 && c <= last)) {
    throw Error("canonical time: expected a value in [0, " + std::to_string(k.size() - 1) +
                "], found " + std::to_string(c));
  }
  const size_t i = c >= last ? k.size() - 2 : size_t(c);
  const double f = c - double(i);
  return k[i].seconds + f * (k[i + 1].seconds - k[i].seconds);
}

double seconds_to_canonical(std::span<const KeyTime> k, double t) {
  check_key_times(k);
  if (!(t >= k.front().seconds && t <= k.back().seconds)) {
    throw Error("canonical time: expected seconds within the key-times [" +
                std::to_string(k.front().seconds) + ", " + std::to_string(k.back().seconds) +
                "], found " + std::to_string(t));
  }
  size_t i = 0;
  while (i + 2 < k.size() && t >= k[i + 1].seconds) ++i;
  const double f = (t - k[i].seconds) / (k[i + 1].seconds - k[i].seconds);
  return double(i) + (f > 1.0 ? 1.0 : f);
}

int key_time_index(const BaseMotion& b, std::string_view name) {
  std::vector<std::string> names;
  for (size_t i = 0; i < b.key_times.size(); ++i) {
    if (b.key_times[i].name == name) return int(i);
    names.push_back(b.key_times[i].name);
  }
  throw Error("base motion " + describe_token(b.name) + ": expected a key-time name, found " +
              describe_token(name) + did_you_mean(name, names));
}

double key_time_seconds(const BaseMotion& b, std::string_view name) {
  return b.key_times[size_t(key_time_index(b, name))].seconds;
}

}  // namespace shaker
