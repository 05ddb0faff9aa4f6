// SPDX-License-Identifier: BSD-3-Clause
// The threads change the speed of a run, never its trajectory: every parallel loop writes only
// its own grain's results (or sets flags), and every sum is taken in grain order afterwards.
// Two threads are asked for whatever the processors: on one core they take turns, and the
// comparison holds the same.
#include <gtest/gtest.h>
#include <omp.h>

#include "scenes.hpp"

namespace grainpack::dem {
namespace {

// Runs the case on `threads` OpenMP threads for `steps` steps.
System run_on(const Case& c, int threads, int steps) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  System s(c, make_template(c));
  s.initialise();
  for (int k = 0; k < steps; ++k) s.step();
  omp_set_num_threads(before);
  return s;
}

// A frictional dendrite bed settling with sleepers (so that the contact memory merges the records
// of sleeping pairs with those of the step, and pairs keyed on a sleeping partner), rebuilding
// its sphere lists as it goes, on one thread and on two: the same grains, bit for bit.
TEST(ThreadsTest, FrictionalBedWithSleepersIsTheSameOnOneAndTwoThreads) {
  Case c = test::small_dendrite_case();
  c.friction = 0.3;
  c.wall_friction = 0.3;
  c.sleep_speed_m_s = 2e-3;  // sleepers early in the run
  const int steps = 12000;
  const System one = run_on(c, 1, steps), two = run_on(c, 2, steps);
  int asleep = 0;
  for (const auto& b : two.bodies()) asleep += b.asleep;
  ASSERT_GT(asleep + two.stats().wakeups, 0) << "no grain slept: the test tests nothing";
  ASSERT_GT(two.stats().list_builds, 1);
  ASSERT_GT(two.stats().threaded_steps, steps / 4) << "the threaded loops hardly ran";
  test::expect_same_grains(one, two);
  EXPECT_EQ(one.stats().contact_evals, two.stats().contact_evals);
  EXPECT_EQ(one.stats().wakeups, two.stats().wakeups);
}

// The same with multirate stepping: fliers, skipped far pairs and the boundary checks.
TEST(ThreadsTest, MultirateBedIsTheSameOnOneAndTwoThreads) {
  Case c = test::small_dendrite_case();
  c.friction = 0.3;
  c.sleep = false;
  c.free_flight_steps = 16;
  const int steps = 9600;
  const System one = run_on(c, 1, steps), two = run_on(c, 2, steps);
  ASSERT_GT(two.stats().flights, 0);
  ASSERT_GT(two.stats().threaded_steps, steps / 4) << "the threaded loops hardly ran";
  test::expect_same_grains(one, two);
  EXPECT_EQ(one.stats().contact_evals, two.stats().contact_evals);
  EXPECT_EQ(one.stats().flights, two.stats().flights);
}

// The implicit dashpots: each grain's damping matrix summed in its list's order, whatever the threads.
TEST(ThreadsTest, ImplicitDashpotBedIsTheSameOnOneAndTwoThreads) {
  Case c = test::small_dendrite_case();
  c.friction = 0.3;
  c.sleep = false;
  c.implicit_dashpot = true;
  c.dt_fraction = 0.2;
  const int steps = 6000;
  const System one = run_on(c, 1, steps), two = run_on(c, 2, steps);
  ASSERT_GT(two.stats().threaded_steps, steps / 4) << "the threaded loops hardly ran";
  ASSERT_GT(two.stats().contact_evals, 0);
  test::expect_same_grains(one, two);
  EXPECT_EQ(one.stats().contact_evals, two.stats().contact_evals);
}

}  // namespace
}  // namespace grainpack::dem
