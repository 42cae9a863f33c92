// The entity registry: ids with generations, dense pools, views over several pools.
#include "scene/registry.h"

#include <gtest/gtest.h>

#include <string>

#include "scene/scene_model.h"

namespace shaker::scene {
namespace {

struct Position {
  double x = 0.0;
};
struct Label {
  std::string text;
};

TEST(Registry, ComponentsAreAddedReadAndCounted) {
  Registry r;
  const Entity a = r.create(), b = r.create();
  r.add(a, Position{1.5});
  r.add(b, Position{-2.0});
  r.add(b, Label{"b"});
  EXPECT_DOUBLE_EQ(r.get<Position>(a).x, 1.5);
  EXPECT_EQ(r.get<Label>(b).text, "b");
  EXPECT_TRUE(r.has<Label>(b));
  EXPECT_FALSE(r.has<Label>(a));
  EXPECT_EQ(r.count<Position>(), 2u);
  EXPECT_EQ(r.count<Label>(), 1u);
}

TEST(Registry, AViewVisitsTheEntitiesWithEveryTypeInTheOrderOfTheFirst) {
  Registry r;
  std::vector<Entity> e;
  for (int i = 0; i < 5; ++i) e.push_back(r.create());
  for (int i : {3, 0, 4, 1}) r.add(e[i], Position{double(i)});
  for (int i : {1, 3, 2}) r.add(e[i], Label{std::to_string(i)});
  std::vector<std::string> seen;
  r.each<Position, Label>([&](Entity, const Position& p, const Label& l) {
    seen.push_back(std::to_string(int(p.x)) + l.text);
  });
  EXPECT_EQ(seen, (std::vector<std::string>{"33", "11"}));
}

TEST(Registry, ADestroyedEntitysIdIsStaleAndItsSlotReusedWithANewGeneration) {
  Registry r;
  const Entity a = r.create();
  r.add(a, Position{1.0});
  r.destroy(a);
  EXPECT_FALSE(r.valid(a));
  EXPECT_FALSE(r.has<Position>(a));
  const Entity b = r.create();
  EXPECT_EQ(b.index, a.index);
  EXPECT_EQ(b.generation, a.generation + 1);
  EXPECT_FALSE(r.has<Position>(b));  // the old component went with the old entity
  EXPECT_THROW(r.add(a, Position{2.0}), Error);
  EXPECT_THROW(r.get<Position>(a), Error);
  EXPECT_EQ(r.count<Position>(), 0u);
}

TEST(Registry, RemovingFromTheMiddleKeepsTheOthersReachable) {
  Registry r;
  const Entity a = r.create(), b = r.create(), c = r.create();
  r.add(a, Position{1.0});
  r.add(b, Position{2.0});
  r.add(c, Position{3.0});
  r.destroy(a);  // c's component moves into a's place
  EXPECT_DOUBLE_EQ(r.get<Position>(b).x, 2.0);
  EXPECT_DOUBLE_EQ(r.get<Position>(c).x, 3.0);
  EXPECT_EQ(r.count<Position>(), 2u);
}

TEST(Registry, RefusesASecondComponentOfAType) {
  Registry r;
  const Entity a = r.create();
  r.add(a, Position{1.0});
  EXPECT_THROW(r.add(a, Position{2.0}), Error);
  EXPECT_THROW(r.get<Label>(a), Error);
  EXPECT_FALSE(r.valid(kNoEntity));
}

TEST(Registry, EachFromVisitsTheComponentsAddedSinceAndDestroysAreCounted) {
  Registry r;
  std::vector<Entity> e;
  for (int i = 0; i < 5; ++i) {
    e.push_back(r.create());
    r.add(e.back(), Label{"l" + std::to_string(i)});
  }
  std::string seen;
  r.each_from<Label>(3, [&](Entity, const Label& l) { seen += l.text; });
  EXPECT_EQ(seen, "l3l4");
  r.each_from<Position>(0, [&](Entity, const Position&) { seen += "?"; });  // no pool: nothing
  EXPECT_EQ(r.destroyed(), 0u);
  r.destroy(e[1]);
  EXPECT_EQ(r.destroyed(), 1u);
}

// SceneModel::find through its incremental index (issue 16: the parser's look-up of every name
// it adds was a scan): names added after a look-up are found, the last of a name wins as a scan
// would have it, and a destroy (which reorders the pool) rebuilds the index.
TEST(SceneModelFind, FindsNamesAddedAfterEarlierLookUpsAndSurvivesADestroy) {
  SceneModel m;
  std::vector<Entity> e;
  for (int i = 0; i < 20000; ++i) {
    e.push_back(m.registry.create());
    m.registry.add(e.back(), Named{"p" + std::to_string(i)});
    ASSERT_EQ(m.find("p" + std::to_string(i)), e.back());
    ASSERT_EQ(m.find("p" + std::to_string(i + 1)), kNoEntity);
  }
  EXPECT_EQ(m.find("p0"), e[0]);
  EXPECT_EQ(m.find("p19999"), e[19999]);
  const Entity again = m.registry.create();
  m.registry.add(again, Named{"p7"});
  EXPECT_EQ(m.find("p7"), again);
  m.registry.destroy(e[5]);
  EXPECT_EQ(m.find("p5"), kNoEntity);
  EXPECT_EQ(m.find("p19999"), e[19999]);
  const Entity reused = m.registry.create();  // the destroyed slot, a new generation
  m.registry.add(reused, Named{"p5"});
  EXPECT_EQ(m.find("p5"), reused);
}

}  // namespace
}  // namespace shaker::scene
