// SPDX-License-Identifier: BSD-3-Clause
// DEM threads: which grains each thread steps. Each thread keeps one lateral slab of grains in
// every per-step loop and from step to step, and the slabs' widths follow the threads' measured
// busy time. Nothing here changes a result: each grain's sums are in its own list's order.
#include "system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace grainpack::dem {

// Sorted by lateral position x (wrapped into the box when periodic), ties by index.
void System::order_by_x() {
  const double lx = case_.domain_m[0];
  std::vector<std::pair<double, int>> key(bodies_.size());
  for (std::size_t g = 0; g < bodies_.size(); ++g) {
    double x = bodies_[g].x.x();
    if (periodic_) x -= lx * std::floor(x / lx);
    key[g] = {x, static_cast<int>(g)};
  }
  std::sort(key.begin(), key.end());
  order_.resize(key.size());
  for (std::size_t i = 0; i < key.size(); ++i) order_[i] = key[i].second;
}

std::pair<std::ptrdiff_t, std::ptrdiff_t> System::owned_range() const {
  const auto n = static_cast<std::ptrdiff_t>(order_.size());
  const int T = omp_get_num_threads(), t = omp_get_thread_num();
  if (T == 1) return {0, n};
  if (split_.size() != static_cast<std::size_t>(T) + 1 || split_.back() != n) return {n * t / T, n * (t + 1) / T};
  return {split_[t], split_[t + 1]};
}

void System::add_busy(double since) {
  if (omp_get_num_threads() > 1 && busy_.size() > static_cast<std::size_t>(omp_get_thread_num()))
    busy_[omp_get_thread_num()].s += omp_get_wtime() - since;
}

// Every kBalanceSteps threaded steps: each thread's grains per busy second says its speed on its
// slab; the slabs move half way towards the widths at which all would finish together. (The
// thread that also runs the serial parts, and a slab with a denser bed, would otherwise wait.)
void System::balance_threads() {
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
  std::vector<double> speed(static_cast<std::size_t>(T));
  double total = 0;
  for (int t = 0; t < T; ++t) {
    if (busy_[t].s <= 0) return;  // a thread that did nothing measured nothing
    speed[t] = double(split_[t + 1] - split_[t]) / busy_[t].s;
    total += speed[t];
  }
  double start = 0;
  for (int t = 0; t < T; ++t) {
    const double now = double(split_[t + 1] - split_[t]), target = double(n) * speed[t] / total;
    start += now + 0.5 * (target - now);
    if (t + 1 < T) split_[t + 1] = std::clamp(static_cast<std::ptrdiff_t>(std::lround(start)), split_[t] + 1, n - (T - t - 1));
  }
  busy_.assign(static_cast<std::size_t>(T), Busy{});
}

}  // namespace grainpack::dem
