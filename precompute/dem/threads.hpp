// SPDX-License-Identifier: BSD-3-Clause
// The threads' share of the grains. Every per-step parallel loop runs over one order of the
// grains, each thread over its own contiguous range of it (owned_range), the same in every loop
// and step. The order is the grains sorted by lateral position at each grain-level list build: a
// thread's grains neighbour each other, and their data and most of their partners' stay in its
// core's cache. (Dealt out by index, half of every grain's partners, and its own data from the
// loop before, sat in the other core's cache; on the 2-core dev VM a cache line takes ~240 ns to
// cross, docs/benchmarks.md 7.) The ranges' bounds follow the threads' busy time (balance).
// Which thread does what changes no sum: each grain's are in its own list's order.
#ifndef GRAINPACK_PRECOMPUTE_DEM_THREADS_HPP
#define GRAINPACK_PRECOMPUTE_DEM_THREADS_HPP

#include <cstddef>
#include <utility>
#include <vector>

namespace grainpack::dem {

// Threads' ranges of a grain order: split[t] to split[t + 1] for thread t (split[0] = 0,
// split[T] = n), after they ran busy_s[t] seconds on them. Returned: the bounds moved half way
// towards those at which all would have taken the same time, each range keeping a grain at least.
// Unchanged where a thread measured nothing.
std::vector<std::ptrdiff_t> rebalanced_split(const std::vector<std::ptrdiff_t>& split, const std::vector<double>& busy_s);

class ThreadPartition {
 public:
  // n grains in index order, even ranges.
  void reset(std::size_t n);
  // The grains sorted by key (ties by index).
  void sort_by(const std::vector<double>& key);
  std::size_t size() const { return order_.size(); }
  // The grain at place i of the order.
  int grain(std::ptrdiff_t i) const { return order_[static_cast<std::size_t>(i)]; }
  // This thread's [lo, hi) of the order (inside a parallel region). Each loop spells out its
  // range, clock and add_busy: a shared helper taking the loop body as a lambda ran 5-11 % slower
  // on the 1000-grain bed (A/B, one thread).
  std::pair<std::ptrdiff_t, std::ptrdiff_t> owned_range() const;
  void add_busy(double since);  // this thread's time in a loop since omp_get_wtime() read `since`
  // After a threaded step: every kBalanceSteps of them the ranges move by rebalanced_split.
  void balance();

 private:
  std::vector<int> order_;
  std::vector<std::ptrdiff_t> split_;
  struct alignas(64) Busy {  // a cache line each: the threads write them at once
    double s = 0;
  };
  std::vector<Busy> busy_;
  int balance_steps_ = 0;
  static constexpr int kBalanceSteps = 32;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_THREADS_HPP
