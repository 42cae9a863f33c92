#include "core/statistics.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace shaker {
namespace {

TEST(Percentile, NearestRankOfTheSortedValues) {
  const std::vector<double> v = {5.0, 1.0, 4.0, 2.0, 3.0};
  EXPECT_EQ(percentile(v, 0.0), 1.0);
  EXPECT_EQ(percentile(v, 0.5), 3.0);
  EXPECT_EQ(percentile(v, 1.0), 5.0);
  EXPECT_EQ(percentile(v, 0.3), 2.0);   // rank 1.2 rounds to 1
  EXPECT_EQ(percentile(v, 0.99), 5.0);  // rank 3.96 rounds to 4
  EXPECT_EQ(percentile({7.5}, 0.99), 7.5);
}

TEST(Percentile, RejectsNoValues) { EXPECT_THROW(percentile({}, 0.5), Error); }

}  // namespace
}  // namespace shaker
