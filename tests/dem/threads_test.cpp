// SPDX-License-Identifier: BSD-3-Clause
// The threads change the speed of a run, never its trajectory: every parallel loop writes only
// its own grain's results (or sets flags), and every sum is taken in grain order afterwards.
// Two threads are asked for whatever the processors: on one core they take turns, and the
// comparison holds the same.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "case_file.hpp"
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
  c.contact.friction = 0.3;
  c.contact.wall_friction = 0.3;
  c.stopping.sleep_speed_m_s = 2e-3;  // sleepers early in the run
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
  c.contact.friction = 0.3;
  c.stopping.sleep = false;
  c.integration.free_flight_steps = 16;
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
  c.contact.friction = 0.3;
  c.stopping.sleep = false;
  c.contact.implicit_dashpot = true;
  c.integration.dt_fraction = 0.2;
  const int steps = 6000;
  const System one = run_on(c, 1, steps), two = run_on(c, 2, steps);
  ASSERT_GT(two.stats().threaded_steps, steps / 4) << "the threaded loops hardly ran";
  ASSERT_GT(two.stats().contact_evals, 0);
  test::expect_same_grains(one, two);
  EXPECT_EQ(one.stats().contact_evals, two.stats().contact_evals);
}

// The threads' slabs (threads.cpp) move half way towards equal busy times, keep a grain each,
// and stay where nothing was measured.
TEST(ThreadsTest, SlabsMoveHalfWayTowardsEqualBusyTimes) {
  using Split = std::vector<std::ptrdiff_t>;
  // Thread 0 took twice as long on as many grains: it runs at half the speed, so equal times
  // want it at 1000/3 grains; half way from 500 is 416.7.
  EXPECT_EQ(rebalanced_split(Split{0, 500, 1000}, {2.0, 1.0}), (Split{0, 417, 1000}));
  EXPECT_EQ(rebalanced_split(Split{0, 500, 1000}, {1.0, 1.0}), (Split{0, 500, 1000}));
  // Repeated, the bound converges on 1000/3 (the speeds per grain held fixed).
  Split s{0, 500, 1000};
  for (int k = 0; k < 40; ++k) {
    const double n0 = double(s[1]), n1 = double(1000 - s[1]);
    s = rebalanced_split(s, {2.0 * n0 / 500, 1.0 * n1 / 500});
  }
  EXPECT_NEAR(double(s[1]), 1000.0 / 3, 1.0);
  // Three threads: the middle one slow.
  const Split three = rebalanced_split(Split{0, 300, 600, 900}, {1.0, 3.0, 1.0});
  EXPECT_EQ(three.front(), 0);
  EXPECT_EQ(three.back(), 900);
  EXPECT_LT(three[2] - three[1], 300);
  EXPECT_GT(three[1], 300);
  // However lopsided the times, every thread keeps a grain.
  const Split lop = rebalanced_split(Split{0, 2, 4}, {1e6, 1e-9});
  EXPECT_GE(lop[1], 1);
  EXPECT_LE(lop[1], 3);
  // Nothing measured (a thread idle, or a malformed split): unchanged.
  EXPECT_EQ(rebalanced_split(Split{0, 500, 1000}, {0.0, 1.0}), (Split{0, 500, 1000}));
  EXPECT_EQ(rebalanced_split(Split{0, 1000}, {1.0, 1.0}), (Split{0, 1000}));
}

// The contact records merged on the threads (a bed with nothing asleep) or by the one serial
// merge: the same records, so the same grains bit for bit.
TEST(ThreadsTest, RecordsMergedOnTheThreadsAreThoseOfTheSerialMerge) {
  Case c = test::small_dendrite_case();
  c.contact.friction = 0.3;
  c.contact.wall_friction = 0.3;
  c.stopping.sleep = false;
  const int steps = 6000;
  auto run = [&](bool in_place) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(2);
    System s(c, make_template(c));
    s.merge_springs_in_place(in_place);
    s.initialise();
    for (int k = 0; k < steps; ++k) s.step();
    omp_set_num_threads(before);
    return s;
  };
  const System threaded = run(true), serial = run(false);
  ASSERT_GT(threaded.steps_merged_in_place(), steps / 4) << "the threaded merge hardly ran";
  EXPECT_EQ(serial.steps_merged_in_place(), 0);
  ASSERT_GT(threaded.stats().contact_evals, 0);
  test::expect_same_grains(threaded, serial);
  EXPECT_EQ(threaded.stats().contact_evals, serial.stats().contact_evals);
}

// number_by_x relabels the placed grains in lateral order, so that each thread's slab is one
// stretch of every per-grain array: the same poses, the labels sorted by (wrapped) x.
TEST(ThreadsTest, NumberingByXRelabelsThePlacementInLateralOrder) {
  Case c = test::free_space(60);
  c.scene.lateral = Lateral::periodic;
  c.integration.gravity_m_s2 = 9.81;
  auto placed = [&](bool by_x) {
    Case k = c;
    k.integration.number_by_x = by_x;
    return test::placed_dendrites(k, 60, 60, {0.04, 0.04, 0.08});
  };
  const auto in_order_owned = placed(false), by_x_owned = placed(true);
  System &in_order = *in_order_owned, &by_x = *by_x_owned;
  const double L = 0.04;
  auto wrapped = [&](double x) { return x - L * std::floor(x / L); };
  bool sorted_already = true;
  for (std::size_t g = 1; g < 60; ++g) {
    EXPECT_LE(wrapped(by_x.bodies()[g - 1].x.x()), wrapped(by_x.bodies()[g].x.x())) << "grain " << g;
    sorted_already &= wrapped(in_order.bodies()[g - 1].x.x()) <= wrapped(in_order.bodies()[g].x.x());
  }
  EXPECT_FALSE(sorted_already) << "the placement order should not be lateral already";
  // Every relabelled grain is one placed grain, pose for pose.
  std::vector<bool> used(60, false);
  for (const auto& b : by_x.bodies()) {
    int match = -1;
    for (std::size_t g = 0; g < 60 && match < 0; ++g)
      if (!used[g] && in_order.bodies()[g].x == b.x && in_order.bodies()[g].q.coeffs() == b.q.coeffs()) match = int(g);
    ASSERT_GE(match, 0) << "a relabelled grain at x = " << b.x.transpose() << " was never placed";
    used[static_cast<std::size_t>(match)] = true;
  }
  EXPECT_THROW(parse_case("shape = sphere\nn_grains = 2\ndomain_m = 0.1 0.1 0.1\nnumber_by_x = maybe\n", "x.case"), std::runtime_error);
}

}  // namespace
}  // namespace grainpack::dem
