#include "style/canonical_time.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace shaker {
namespace {

const std::vector<KeyTime> kKeys = {
    {"start", 0.0}, {"raise", 0.8}, {"look", 1.1}, {"lower", 2.3}, {"end", 3.0}};

TEST(CanonicalTime, KeyTimesAreIntegers) {
  for (size_t i = 0; i < kKeys.size(); ++i) {
    EXPECT_DOUBLE_EQ(canonical_to_seconds(kKeys, double(i)), kKeys[i].seconds);
    EXPECT_DOUBLE_EQ(seconds_to_canonical(kKeys, kKeys[i].seconds), double(i));
  }
}

TEST(CanonicalTime, FractionsInterpolateBetweenKeyTimes) {
  EXPECT_DOUBLE_EQ(canonical_to_seconds(kKeys, 0.5), 0.4);
  EXPECT_DOUBLE_EQ(canonical_to_seconds(kKeys, 2.5), 1.7);     // half way from look to lower
  EXPECT_DOUBLE_EQ(canonical_to_seconds(kKeys, 3.25), 2.475);  // a quarter from lower to end
  EXPECT_DOUBLE_EQ(seconds_to_canonical(kKeys, 1.7), 2.5);
  EXPECT_DOUBLE_EQ(seconds_to_canonical(kKeys, 0.95), 1.5);
}

TEST(CanonicalTime, ConversionsRoundTrip) {
  for (int i = 0; i <= 400; ++i) {
    const double c = i / 100.0;
    EXPECT_NEAR(seconds_to_canonical(kKeys, canonical_to_seconds(kKeys, c)), c, 1e-12);
    const double t = 3.0 * i / 400.0;
    EXPECT_NEAR(canonical_to_seconds(kKeys, seconds_to_canonical(kKeys, t)), t, 1e-12);
  }
}

TEST(CanonicalTime, KeyTimesByName) {
  BaseMotion b;
  b.name = "check";
  b.key_times = kKeys;
  EXPECT_EQ(key_time_index(b, "look"), 2);
  EXPECT_EQ(key_time_seconds(b, "lower"), 2.3);
  try {
    key_time_index(b, "lok");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(
        e.what(),
        "base motion 'check': expected a key-time name, found 'lok', did you mean 'look'?");
  }
}

TEST(CanonicalTime, InvalidInputsAreErrors) {
  EXPECT_THROW(canonical_to_seconds(kKeys, -0.1), Error);
  EXPECT_THROW(canonical_to_seconds(kKeys, 4.01), Error);
  EXPECT_THROW(canonical_to_seconds(kKeys, std::nan("")), Error);
  EXPECT_THROW(seconds_to_canonical(kKeys, 3.5), Error);
  EXPECT_THROW(seconds_to_canonical(kKeys, -1e-3), Error);
  const std::vector<KeyTime> one = {{"start", 0.0}};
  EXPECT_THROW(canonical_to_seconds(one, 0.0), Error);
  const std::vector<KeyTime> flat = {{"start", 0.0}, {"end", 0.0}};
  EXPECT_THROW(seconds_to_canonical(flat, 0.0), Error);
}

}  // namespace
}  // namespace shaker
