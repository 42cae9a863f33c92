// Validation does work linear in the size of a style (issue 16): duplicate names are found
// through a hash table that reads each name once — asserted by counting the reads, not by a timer
// — and styles of 10^5 defaults, invariants, base motions, key-times, annotations, footsteps and
// key lines validate with exactly the findings expected (each took 11-29 s while the checks
// compared every pair). Names built in code are cut in messages as the parser cuts tokens.
#include <gtest/gtest.h>

#include <string>

#include "style/style_validator.h"
#include "style/validation_report.h"
#include "style_test_util.h"

namespace shaker {
namespace {

constexpr int kMany = 100000;

Style small() { return parse_style(testing::join(testing::small_style()), "t.style", humanoid()); }

std::vector<std::string> messages(const Style& s) {
  std::vector<std::string> out;
  for (const Error& e : validate_style(s, humanoid())) out.push_back(e.what());
  return out;
}

TEST(StyleScaling, RepeatedNamesReadsEachNameOnce) {
  std::vector<std::string> names;
  for (int i = 0; i < kMany; ++i) names.push_back("n" + std::to_string(i % (kMany - 2)));
  size_t reads = 0;
  const std::vector<char> repeated =
      style_rules::repeated_names(names, [&](const std::string& n) -> const std::string& {
        ++reads;
        return n;
      });
  EXPECT_EQ(reads, size_t(kMany));
  size_t count = 0;
  for (char r : repeated) count += r;
  EXPECT_EQ(count, 2u);
  EXPECT_TRUE(repeated[kMany - 2]);
  EXPECT_TRUE(repeated[kMany - 1]);
  EXPECT_FALSE(repeated[kMany - 3]);
}

TEST(StyleScaling, ManyDefaultsInvariantsAndBaseMotions) {
  Style s = small();
  for (int i = 0; i < kMany; ++i) s.defaults.push_back({"p" + std::to_string(i), {1.0}, ""});
  s.defaults.push_back({"p7", {2.0}, ""});
  Invariant inv;
  inv.handle = {"L_Hand.palm", kLHand, humanoid().handle("L_Hand.palm").point};
  inv.to = 1.0;
  for (int i = 0; i < kMany; ++i) {
    inv.name = "i" + std::to_string(i);
    s.invariants.push_back(inv);
  }
  inv.name = "i9";
  s.invariants.push_back(inv);
  const BaseMotion wave = s.base_motions[0];
  for (int i = 1; i < kMany; ++i) {
    s.base_motions.push_back(wave);
    s.base_motions.back().name = "b" + std::to_string(i);
  }
  s.base_motions.push_back(wave);
  s.base_motions.back().name = "b5";
  EXPECT_EQ(messages(s), (std::vector<std::string>{
                             "style 'test': defaults: expected a new parameter name, found 'p7' "
                             "a second time",
                             "style 'test': invariant 'i9': expected a new invariant name, found "
                             "'i9' a second time",
                             "style 'test': base motion 'b5': expected a new base-motion name, "
                             "found 'b5' a second time",
                         }));
}

TEST(StyleScaling, ManyKeyTimesAnnotationsAndFootsteps) {
  Style s = small();
  BaseMotion& b = s.base_motions[0];
  b.keys[1].time = kMany;  // the curves span the key-times
  b.key_times.clear();
  for (int i = 0; i < kMany; ++i) b.key_times.push_back({"k" + std::to_string(i), double(i)});
  b.key_times[kMany - 1].name = "k3";
  for (int i = 0; i < kMany; ++i) b.annotations.push_back({"a" + std::to_string(i), -1, {1.0}});
  b.annotations.push_back({"a4", -1, {2.0}});
  // Half the footsteps on each foot, all the left ones first: each right footstep's predecessor
  // is found without passing the left ones. The last right one overlaps its predecessor.
  for (int foot : {kLFoot, kRFoot}) {
    for (int i = 0; i < kMany / 2; ++i) b.footsteps.push_back({foot, 2.0 * i, 2.0 * i + 1, {}});
  }
  b.footsteps.back().lift_off = 2.0 * (kMany / 2 - 2) + 0.5;
  const std::vector<std::string> m = messages(s);
  ASSERT_EQ(m.size(), 3u) << m[0];
  EXPECT_EQ(m[0],
            "style 'test': base motion 'wave': expected a new key-time name, found 'k3' a second "
            "time");
  EXPECT_EQ(m[1],
            "style 'test': base motion 'wave', footstep 100000: expected this R_Foot footstep "
            "after the previous one (which ends at 99997 s), found it starting at 99996.5 s");
  EXPECT_EQ(m[2],
            "style 'test': base motion 'wave': expected a new annotation name, found 'a4' a "
            "second time");
}

TEST(StyleScaling, ManyLinesInOneKey) {
  Style s = small();
  PoseKey& key = s.base_motions[0].keys[1];
  for (int i = 0; i < kMany; ++i) key.joints.push_back({kLShin, {10.0}});
  KeyGoal g;
  g.handle = {"R_Hand.palm", kRHand, humanoid().handle("R_Hand.palm").point};
  for (int i = 0; i < kMany; ++i) key.goals.push_back(g);
  // 2 * 10^5 - 2 findings: the first kMaxStyleFindings are kept, the rest counted, so that the
  // report's memory does not grow with the number of wrong lines.
  const std::vector<std::string> m = messages(s);
  ASSERT_EQ(m.size(), kMaxStyleFindings + 1);
  EXPECT_EQ(m.front(),
            "style 'test': base motion 'wave', key 2: expected one goal per handle in a key, found "
            "R_Hand.palm a second time");
  EXPECT_EQ(m[kMaxStyleFindings - 1], m.front());
  EXPECT_EQ(m.back(), "style 'test': and " + std::to_string(2 * kMany - 2 - kMaxStyleFindings) +
                          " more findings (the first 1000 are shown)");
}

TEST(StyleScaling, NamesBuiltInCodeAreCutInMessages) {
  Style s = small();
  s.base_motions[0].name = std::string(1000000, 'x');
  s.base_motions[0].annotations.push_back({std::string("bad\nname"), -1, {1.0}});
  const std::vector<std::string> m = messages(s);
  ASSERT_EQ(m.size(), 2u);
  const std::string cut = "'" + std::string(40, 'x') + "...'";
  EXPECT_EQ(m[0],
            "style 'test': base motion " + cut + ": expected a base-motion name, found " + cut);
  EXPECT_EQ(m[1], "style 'test': base motion " + cut +
                      ": expected an annotation name, found 'bad\\x0aname'");
}

}  // namespace
}  // namespace shaker
