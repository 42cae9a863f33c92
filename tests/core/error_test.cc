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

// The edit distance costs the product of the lengths, so names beyond kMaxSuggestedNameBytes get
// no suggestion even when a candidate matches exactly (a 10 MB BVH channel name took 3.4 s), and
// candidates whose length alone puts them out of reach are skipped.
TEST(ClosestName, BoundsTheLengthItCompares) {
  const std::string longest(kMaxSuggestedNameBytes, 'a');
  EXPECT_EQ(closest_name(longest, {longest}), longest);
  EXPECT_EQ(closest_name(longest + "a", {longest + "a"}), "");
  EXPECT_EQ(closest_name(std::string(100 << 20, 'a'), {"aaa"}), "");
  const std::vector<std::string> huge = {std::string(10 << 20, 'x'), "Neck"};
  EXPECT_EQ(closest_name("Nekc", huge), "Neck");
}

TEST(DescribeToken, QuotesEscapesAndCuts) {
  EXPECT_EQ(describe_token("Neck"), "'Neck'");
  EXPECT_EQ(describe_token("a'b\\c\n\xff"), "'a\\x27b\\x5cc\\x0a\\xff'");
  EXPECT_EQ(describe_token(std::string(100 << 20, 'r')),
            "'" + std::string(kShownTokenBytes, 'r') + "...'");
  EXPECT_EQ(did_you_mean("Nek", {"Neck"}), ", did you mean 'Neck'?");
  // Escapes count towards the cut: forty bytes of 0xcb show as nine escapes (the fuzzer's find).
  EXPECT_EQ(describe_token("x" + std::string(40, '\xcb')),
            "'x\\xcb\\xcb\\xcb\\xcb\\xcb\\xcb\\xcb\\xcb\\xcb...'");
}

}  // namespace
}  // namespace shaker
