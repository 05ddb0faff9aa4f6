// SPDX-License-Identifier: BSD-3-Clause
// DEM threads: which grains each thread steps. Each thread keeps one lateral slab of grains in
// every per-step loop and from step to step, and the slabs' widths follow the threads' measured
// busy time. Nothing here changes a result: each grain's sums are in its own list's order.
#include "threads.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace grainpack::dem {

void ThreadPartition::reset(std::size_t n) {
  order_.resize(n);
  for (std::size_t g = 0; g < n; ++g) order_[g] = static_cast<int>(g);
}

void ThreadPartition::sort_by(const std::vector<double>& by) {
  std::vector<std::pair<double, int>> key(by.size());
  for (std::size_t g = 0; g < by.size(); ++g) key[g] = {by[g], static_cast<int>(g)};
  std::sort(key.begin(), key.end());
  order_.resize(key.size());
  for (std::size_t i = 0; i < key.size(); ++i) order_[i] = key[i].second;
}

std::pair<std::ptrdiff_t, std::ptrdiff_t> ThreadPartition::owned_range() const {
  const auto n = static_cast<std::ptrdiff_t>(order_.size());
  const int T = omp_get_num_threads(), t = omp_get_thread_num();
  if (T == 1) return {0, n};
  if (split_.size() != static_cast<std::size_t>(T) + 1 || split_.back() != n) return {n * t / T, n * (t + 1) / T};
  return {split_[t], split_[t + 1]};
}

void ThreadPartition::add_busy(double since) {
  if (omp_get_num_threads() > 1 && busy_.size() > static_cast<std::size_t>(omp_get_thread_num()))
    busy_[omp_get_thread_num()].s += omp_get_wtime() - since;
}

std::vector<std::ptrdiff_t> rebalanced_split(const std::vector<std::ptrdiff_t>& split, const std::vector<double>& busy_s) {
  const std::size_t T = busy_s.size();
  if (split.size() != T + 1 || T < 2) return split;
  const std::ptrdiff_t n = split.back();
  std::vector<double> speed(T);
  double total = 0;
  for (std::size_t t = 0; t < T; ++t) {
    if (!(busy_s[t] > 0) || split[t + 1] <= split[t]) return split;  // nothing measured
    speed[t] = double(split[t + 1] - split[t]) / busy_s[t];
    total += speed[t];
  }
  std::vector<std::ptrdiff_t> out(split);
  double start = 0;
  for (std::size_t t = 0; t + 1 < T; ++t) {
    const double now = double(split[t + 1] - split[t]), target = double(n) * speed[t] / total;
    start += now + 0.5 * (target - now);
    const auto lo = out[t] + 1, hi = n - static_cast<std::ptrdiff_t>(T - t - 1);
    out[t + 1] = std::clamp(static_cast<std::ptrdiff_t>(std::lround(start)), lo, hi);
  }
  return out;
}

// The thread that also runs the serial parts, and a slab with a denser bed, would otherwise wait
// at every loop's end.
void ThreadPartition::balance() {
  const auto n = static_cast<std::ptrdiff_t>(order_.size());
  const int T = omp_get_max_threads();
  if (T < 2 || n < 2 * T) return;
  if (split_.size() != static_cast<std::size_t>(T) + 1 || split_.back() != n) {
    split_.resize(static_cast<std::size_t>(T) + 1);
    for (int t = 0; t <= T; ++t) split_[t] = n * t / T;
    busy_.assign(static_cast<std::size_t>(T), Busy{});
    balance_steps_ = 0;
    return;
  }
  if (++balance_steps_ < kBalanceSteps) return;
  balance_steps_ = 0;
  std::vector<double> busy_s(static_cast<std::size_t>(T));
  for (int t = 0; t < T; ++t) busy_s[t] = busy_[t].s;
  split_ = rebalanced_split(split_, busy_s);
  busy_.assign(static_cast<std::size_t>(T), Busy{});
}

}  // namespace grainpack::dem
