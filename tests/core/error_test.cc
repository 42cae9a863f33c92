#include "core/error.h"

#include <gtest/gtest.h>

namespace shaker {
namespace {

TEST(SourceLocation, FormatsFileLineColumn) {
  EXPECT_EQ((SourceLocation{"a.style", 3, 7}).str(), "a.style:3:7");
  EXPECT_EQ((SourceLocation{"a.style", 3, 0}).str(), "a.style:3");
  EXPECT_EQ((SourceLocation{"", 0, 0}).str(), "<input>");
}

TEST(Error, PrefixesTheLocation) {
  const Error e({"f.tsv", 2, 5}, "expected a number");
  EXPECT_STREQ(e.what(), "f.tsv:2:5: expected a number");
  EXPECT_EQ(e.where().line, 2);
}

TEST(ClosestName, SuggestsTypoFixesOnly) {
  const std::vector<std::string> names = {"L_Hand", "R_Hand", "L_Forearm", "Head"};
  EXPECT_EQ(closest_name("L_hnad", names), "L_Hand");
  EXPECT_EQ(closest_name("head", names), "Head");
  EXPECT_EQ(closest_name("Spaceship", names), "");
  EXPECT_EQ(did_you_mean("R_Hnd", names), ", did you mean 'R_Hand'?");
  EXPECT_EQ(did_you_mean("xyzzy", names), "");
}

}  // namespace
}  // namespace shaker
