// The humanoid against the project's documented definition (docs/humanoid.md): `shaker
// skeleton`'s table is the one printed there, and it departs from the design's table
// (SHAKER_SHARED_DIR/design/humanoid.tsv) only in the limits the page's "Refined limits" lists,
// each from the design's value to the project's; left and right limits mirror each other.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "skeleton/humanoid.h"

namespace shaker {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string documentation() {
  return read_file(std::string(SHAKER_SOURCE_DIR) + "/docs/humanoid.md");
}

// The page's fenced table.
std::string documented_table(const std::string& doc) {
  const std::string open = "```tsv\n";
  const size_t a = doc.find(open);
  if (a == std::string::npos) return "";
  const size_t b = doc.find("\n```", a + open.size());
  return b == std::string::npos ? "" : doc.substr(a + open.size(), b + 1 - a - open.size());
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string cell; std::getline(ss, cell, sep);) out.push_back(cell);
  return out;
}

// Bodypart rows of a table by name (comments and the header left out), cells by column name.
using Rows = std::map<std::string, std::map<std::string, std::string>>;
Rows rows_of(const std::string& table) {
  Rows rows;
  std::vector<std::string> header;
  for (const std::string& line : split(table, '\n')) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split(line, '\t');
    if (header.empty()) {
      header = cells;
      continue;
    }
    for (size_t i = 0; i < cells.size() && i < header.size(); ++i)
      rows[cells[0]][header[i]] = cells[i];
  }
  return rows;
}

struct Refinement {
  std::string design, project;
};

// "| L_Foot | `design limits` | `project limits` | why |" rows of the "Refined limits" section.
std::map<std::string, Refinement> refinements(const std::string& doc) {
  std::map<std::string, Refinement> out;
  const size_t start = doc.find("## Refined limits");
  const size_t end = doc.find("\n## ", start + 1);
  for (const std::string& line : split(doc.substr(start, end - start), '\n')) {
    const std::vector<std::string> cells = split(line, '|');
    if (cells.size() < 5) continue;
    auto code = [](const std::string& c) {
      const size_t a = c.find('`'), b = c.rfind('`');
      return a == std::string::npos || b == a ? std::string() : c.substr(a + 1, b - a - 1);
    };
    const std::string name = cells[1].substr(1, cells[1].size() - 2);
    if (!code(cells[2]).empty()) out[name] = {code(cells[2]), code(cells[3])};
  }
  return out;
}

TEST(HumanoidTable, ShakerSkeletonPrintsTheDocumentedTable) {
  const std::string table = documented_table(documentation());
  ASSERT_FALSE(table.empty()) << "docs/humanoid.md has no ```tsv table";
  EXPECT_EQ(humanoid_table(), table);
}

TEST(HumanoidTable, DiffersFromTheDesignOnlyInTheDocumentedLimits) {
  const std::string design = read_file(std::string(SHAKER_SHARED_DIR) + "/design/humanoid.tsv");
  if (design.empty()) GTEST_SKIP() << "no design table in " << SHAKER_SHARED_DIR;
  const std::string doc = documentation();
  const Rows ours = rows_of(documented_table(doc)), theirs = rows_of(design);
  const std::map<std::string, Refinement> refined = refinements(doc);
  ASSERT_EQ(ours.size(), theirs.size());
  ASSERT_GE(refined.size(), 4u);
  // The comment lines are the design's.
  EXPECT_EQ(design.substr(0, design.find("\nname\t")),
            humanoid_table().substr(0, humanoid_table().find("\nname\t")));
  for (const auto& [name, cells] : theirs) {
    ASSERT_TRUE(ours.count(name)) << name;
    for (const auto& [column, value] : cells) {
      if (column != "limits_deg") {
        EXPECT_EQ(ours.at(name).at(column), value) << name << " " << column;
      } else if (ours.at(name).at(column) != value) {
        ASSERT_TRUE(refined.count(name))
            << name << ": limits " << ours.at(name).at(column) << " differ from the design's "
            << value << " without a row in docs/humanoid.md";
        EXPECT_EQ(refined.at(name).design, value) << name;
        EXPECT_EQ(refined.at(name).project, ours.at(name).at(column)) << name;
      }
    }
  }
  for (const auto& [name, r] : refined) {
    ASSERT_TRUE(theirs.count(name)) << name;
    EXPECT_NE(r.design, r.project) << name << " is listed as refined but is the design's";
  }
}

// A left joint's limits map to its mirror's with x-rotations keeping their sign and y- and
// z-rotations flipping (humanoid.md "Mirror pairs").
TEST(HumanoidTable, RefinedLimitsMirror) {
  const CharacterModel& h = humanoid();
  for (int b = 0; b < h.bodypart_count(); ++b) {
    const Bodypart& part = h.bodypart(b);
    const Bodypart& m = h.bodypart(part.mirror);
    const int n = rotation_dof_count(part.joint.type);
    for (int k = 0; k < n && part.joint.type != JointType::kRigidBody; ++k) {
      // The DOF's axis: a ball's twist is y, its swing components x and z.
      const int axis = part.joint.type == JointType::kBallSocket ? (k == 0   ? 1
                                                                    : k == 1 ? 0
                                                                             : 2)
                                                                 : part.joint.axes[k];
      const Range r = part.joint.limits[k], mr = m.joint.limits[k];
      if (axis == 0) {
        EXPECT_DOUBLE_EQ(r.min, mr.min) << part.name << " " << k;
        EXPECT_DOUBLE_EQ(r.max, mr.max) << part.name << " " << k;
      } else {
        EXPECT_DOUBLE_EQ(r.min, -mr.max) << part.name << " " << k;
        EXPECT_DOUBLE_EQ(r.max, -mr.min) << part.name << " " << k;
      }
    }
  }
}

}  // namespace
}  // namespace shaker
