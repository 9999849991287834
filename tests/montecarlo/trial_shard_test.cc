// montecarlo::TrialShard: shard K of N holds the trials i % N == K - 1.
#include "smp/montecarlo/trial_shard.h"

#include <gtest/gtest.h>

#include <vector>

namespace smp::montecarlo {
namespace {

TEST(TrialShard, TheShardsHoldEveryTrialOnceAndDifferByOneAtMost) {
  for (std::size_t total = 0; total <= 23; ++total) {
    for (std::size_t n = 1; n <= 7; ++n) {
      std::vector<int> held(total, 0);
      std::size_t smallest = total, largest = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const TrialShard s{k, n};
        const std::size_t trials = s.trials(total);
        for (std::size_t j = 0; j < trials; ++j) {
          ASSERT_LT(s.trial(j), total) << k << "/" << n << " of " << total;
          EXPECT_TRUE(s.holds(s.trial(j)));
          ++held[s.trial(j)];
        }
        std::size_t holds = 0;
        for (std::size_t i = 0; i < total; ++i) holds += s.holds(i) ? 1 : 0;
        EXPECT_EQ(holds, trials) << k << "/" << n << " of " << total;
        smallest = std::min(smallest, trials);
        largest = std::max(largest, trials);
      }
      for (std::size_t i = 0; i < total; ++i) EXPECT_EQ(held[i], 1) << "trial " << i << " n " << n;
      if (total > 0) {
        EXPECT_LE(largest - smallest, 1u) << n << " shards of " << total;
      }
    }
  }
}

TEST(TrialShard, TheDefaultHoldsEveryTrialInOrder) {
  const TrialShard s;
  EXPECT_EQ(s.trials(10), 10u);
  EXPECT_EQ(s.trial(7), 7u);
  EXPECT_EQ(TrialShard({2, 4}).trial(1), 6u);  // shard 3/4: trials 2, 6, 10
  EXPECT_EQ(TrialShard({2, 4}).trials(11), 3u);
  EXPECT_EQ(TrialShard({3, 4}).trials(3), 0u);
}

}  // namespace
}  // namespace smp::montecarlo
