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

TEST(Cli, SkeletonPrintsTheDesignTable) {
  const CommandResult r = run_shaker("skeleton");
  EXPECT_EQ(r.status, 0);
  std::ifstream in(std::string(SHAKER_SHARED_DIR) + "/design/humanoid.tsv", std::ios::binary);
  if (!in) GTEST_SKIP() << "shared/design/humanoid.tsv not found";
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(r.out, s.str());
}

TEST(Cli, SkeletonRejectsArguments) {
  const CommandResult r = run_shaker("skeleton extra");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unexpected argument 'extra'"), std::string::npos);
}

TEST(Cli, DemoPrintsTheSynthesisedPalmPath) {
  const CommandResult r = run_shaker("demo");
  EXPECT_EQ(r.status, 0);
  // Frame 0 is the rest pose: the right palm hangs at (-0.19, 0.80, 0).
  EXPECT_NE(r.out.find("frame   0  t=0.000 s  R_Hand.palm = (-0.190, 0.800, 0.000) m"),
            std::string::npos);
}

}  // namespace
}  // namespace shaker::test
