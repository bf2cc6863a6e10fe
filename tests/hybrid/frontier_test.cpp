// Frontier (services/hybrid/src/frontier.h): the hybrid search's open list picks the lowest
// priority of the whole list; ties go deeper first, then to the shorter motion, then to the newest.
#include "frontier.h"

#include <gtest/gtest.h>

namespace asymov::hybrid::internal {
namespace {

double byH(const Candidate& c) { return c.h; }

TEST(Frontier, PicksTheLowestPriorityThenDeeperThenShorterThenNewer) {
  Frontier f;
  double p = 0;
  EXPECT_EQ(f.best(byH, &p), Frontier::npos);
  EXPECT_EQ(p, symbolic::kInfinity);
  f.add(3.0, 1, 0, 10, 0.0, 1);  // order 0
  f.add(2.0, 1, 0, 11, 5.0, 1);  // order 1
  f.add(2.0, 2, 0, 12, 9.0, 1);  // order 2: deeper than 11
  f.add(2.0, 2, 0, 13, 4.0, 1);  // order 3: as deep, shorter motion
  f.add(2.0, 2, 0, 14, 4.0, 1);  // order 4: a tie in everything but newer
  const std::vector<symbolic::ActionId> expected{14, 13, 12, 11, 10};
  for (symbolic::ActionId want : expected) {
    const std::size_t i = f.best(byH, &p);
    ASSERT_NE(i, Frontier::npos);
    EXPECT_EQ(f.take(i).action, want);
  }
  EXPECT_TRUE(f.empty());
}

TEST(Frontier, AReaddedCandidateKeepsItsGenerationNumber) {
  Frontier f;
  f.add(1.0, 1, 0, 20, 0.0, 1);  // order 0
  double p = 0;
  const Candidate first = f.take(f.best(byH, &p));
  f.add(1.0, 1, 0, 21, 0.0, 1);  // order 1: newer
  f.readd(first);
  EXPECT_EQ(f[f.best(byH, &p)].action, 21);  // the newer wins the tie, not the re-added one
  f.eraseIf([](const Candidate& c) { return c.action == 21; });
  EXPECT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].order, 0u);
}

}  // namespace
}  // namespace asymov::hybrid::internal
