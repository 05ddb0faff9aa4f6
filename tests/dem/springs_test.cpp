// SPDX-License-Identifier: BSD-3-Clause
// The contact history alone (precompute/dem/springs.hpp): lookup, and the merge that keeps the
// records no force pass saw (two sleepers, a sleeper on a wall) and drops the separated ones.
#include <gtest/gtest.h>

#include "springs.hpp"

namespace {

using namespace grainpack::dem;

Spring record(std::uint64_t lo, std::uint64_t hi, double x) { return {spring_key(lo, hi, 1, 2), Eigen::Vector3d(x, 0, 0), 0.5}; }

// n grains in index order on the threads, an empty history.
struct Grains {
  std::vector<Body> bodies;
  ThreadPartition threads;
  ContactHistory h;
  explicit Grains(std::size_t n) : bodies(n) {
    threads.reset(n);
    h.reset(n);
  }
};

TEST(ContactHistoryTest, MergeKeepsSleepersRecordsAndTheStepsOwn) {
  Grains s(4);
  auto& [bodies, threads, h] = s;
  bodies[2].asleep = bodies[3].asleep = 1;
  // Step 1: pairs (0,1), (2,3) and sleeper 2 on the floor are written.
  h.written(0).push_back(record(0, 1, 1.0));
  h.written(2).push_back(record(2, 3, 2.0));
  h.written(2).push_back(record(2, kWallBase + 4, 3.0));
  h.merge(bodies, threads, false);
  ASSERT_EQ(h.records().size(), 3u);
  ASSERT_NE(h.find(spring_key(2, 3, 1, 2)), nullptr);
  EXPECT_EQ(h.find(spring_key(2, 3, 1, 2))->xi.x(), 2.0);
  EXPECT_EQ(h.find(spring_key(0, 3, 1, 2)), nullptr);
  // Step 2: nothing written. The awake pair (0,1) separated and loses its record; the sleepers'
  // records, which no force pass saw, stay.
  h.merge(bodies, threads, false);
  EXPECT_EQ(h.records().size(), 2u);
  EXPECT_EQ(h.find(spring_key(0, 1, 1, 2)), nullptr);
  EXPECT_NE(h.find(spring_key(2, kWallBase + 4, 1, 2)), nullptr);
}

TEST(ContactHistoryTest, RecordsWrittenOutOfOrderAreSorted) {
  Grains s(3);
  auto& [bodies, threads, h] = s;
  // Grain 2 wrote a record keyed on 0 (its partner was asleep or flying): the merge sorts.
  h.written(1).push_back(record(1, 2, 1.0));
  h.written(2).push_back(record(0, 2, 2.0));
  h.merge(bodies, threads, false);
  ASSERT_EQ(h.records().size(), 2u);
  EXPECT_LT(h.records()[0].key, h.records()[1].key);
  EXPECT_EQ(h.find(spring_key(0, 2, 1, 2))->xi.x(), 2.0);
  EXPECT_EQ(h.find(spring_key(1, 2, 1, 2))->xi.x(), 1.0);
}

TEST(ContactHistoryTest, MergeOnTheThreadsGivesTheSerialResult) {
  const std::size_t n = 64;
  std::vector<Body> bodies(n);
  ThreadPartition threads;
  threads.reset(n);
  ContactHistory serial, threaded;
  serial.reset(n);
  threaded.reset(n);
  for (std::size_t g = 0; g + 1 < n; ++g) {
    serial.written(g).push_back(record(g, g + 1, double(g)));
    threaded.written(g).push_back(record(g, g + 1, double(g)));
  }
  serial.merge_in_place = false;
  serial.merge(bodies, threads, true);
  threaded.merge(bodies, threads, true);
  EXPECT_EQ(threaded.steps_merged_in_place(), 1);
  ASSERT_EQ(serial.records().size(), threaded.records().size());
  for (std::size_t k = 0; k < serial.records().size(); ++k) {
    EXPECT_EQ(serial.records()[k].key, threaded.records()[k].key);
    EXPECT_EQ(serial.records()[k].xi, threaded.records()[k].xi);
  }
  for (std::size_t g = 0; g + 1 < n; ++g) EXPECT_NE(threaded.find(spring_key(g, g + 1, 1, 2)), nullptr);
}

}  // namespace
