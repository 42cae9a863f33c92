#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "run_command.h"

namespace shaker::test {
namespace {

TEST(Cli, HelpListsTheCommands) {
  const CommandResult r = run_shaker("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("skeleton"), std::string::npos);
  EXPECT_NE(r.out.find("usage: shaker COMMAND"), std::string::npos);
}

TEST(Cli, VersionPrintsTheProjectVersion) {
  const CommandResult r = run_shaker("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("shaker ", 0), 0u);
}

TEST(Cli, CommandHelp) {
  const CommandResult r = run_shaker("skeleton --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: shaker skeleton"), std::string::npos);
}

TEST(Cli, UnknownCommandSuggestsTheClosest) {
  const CommandResult r = run_shaker("skeletn");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown command 'skeletn', did you mean 'skeleton'?"), std::string::npos);
  EXPECT_TRUE(r.out.empty());
}

TEST(Cli, NoArgumentsIsAUsageError) { EXPECT_EQ(run_shaker("").status, 2); }

// The project's definition: the table docs/humanoid.md prints (tests/skeleton compares it with
// the design's).
TEST(Cli, SkeletonPrintsTheDocumentedTable) {
  const CommandResult r = run_shaker("skeleton");
  EXPECT_EQ(r.status, 0);
  std::ifstream in(std::string(SHAKER_SOURCE_DIR) + "/docs/humanoid.md", std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string doc = s.str();
  const size_t a = doc.find("```tsv\n");
  ASSERT_NE(a, std::string::npos) << "docs/humanoid.md has no ```tsv table";
  const size_t b = doc.find("\n```", a + 7);
  EXPECT_EQ(r.out, doc.substr(a + 7, b + 1 - a - 7));
}

TEST(Cli, SkeletonRejectsArguments) {
  const CommandResult r = run_shaker("skeleton extra");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unexpected argument 'extra'"), std::string::npos);
}

TEST(Cli, DemoAnimatesTheCheckWatchStyleAndItsMirror) {
  const CommandResult r = run_shaker("demo " SHAKER_SOURCE_DIR "/styles/check-watch/default.style");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("style 'default' of motion model 'check-watch'"), std::string::npos)
      << r.out;
  // At 'start' the watch hand hangs at rest, the left palm at (+0.19, 0.80, 0); the mirror
  // puts the right palm at exactly the opposite x.
  EXPECT_NE(r.out.find("L_Hand.palm = (+0.190, 0.800, 0.000) m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("R_Hand.palm = (-0.190, 0.800, 0.000) m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frames outside joint limits: 0 authored, 0 mirrored"), std::string::npos)
      << r.out;
}

TEST(Cli, DemoFindsItsDefaultStyleFromAnyDirectory) {
  const MergedResult r = run_shaker_merged("demo", "cd / &&");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("style 'default' of motion model 'check-watch'"), std::string::npos)
      << r.output;
}

TEST(Cli, DemoOfAMissingStyleIsAnError) {
  const CommandResult r = run_shaker("demo /nonexistent/x.style");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent/x.style"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace shaker::test
