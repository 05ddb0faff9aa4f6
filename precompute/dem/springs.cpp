// SPDX-License-Identifier: BSD-3-Clause
#include "springs.hpp"

#include <omp.h>

#include <algorithm>

namespace grainpack::dem {

void ContactHistory::reset(std::size_t n_grains) {
  records_.clear();
  out_.assign(n_grains, {});
  first_.assign(n_grains + 1, 0);
  keys_.clear();
}

const Spring* ContactHistory::find(std::uint64_t key) const {
  const std::size_t lo = static_cast<std::size_t>(key >> 44);
  if (lo + 1 >= first_.size()) return nullptr;
  const auto end = keys_.begin() + first_[lo + 1];
  const auto it = std::lower_bound(keys_.begin() + first_[lo], end, key);
  return it != end && *it == key ? &records_[static_cast<std::size_t>(it - keys_.begin())] : nullptr;
}

void ContactHistory::index() {
  keys_.resize(records_.size());
  for (std::size_t k = 0; k < records_.size(); ++k) keys_[k] = records_[k].key;
  // The keys are sorted, so each grain's records are one run: its first is where the lower grain
  // index first reaches it.
  first_.assign(out_.size() + 1, 0);
  std::size_t k = 0;
  for (std::size_t g = 0; g <= out_.size(); ++g) {
    while (k < keys_.size() && (keys_[k] >> 44) < g) ++k;
    first_[g] = static_cast<std::uint32_t>(k);
  }
}


// The springs after a force pass: those written by it (touching pairs with an awake grain) and
// those of pairs whose grains both sleep (no force pass saw them), sorted by key. Written in grain
// order, the step's records are sorted already (unless a pair was keyed on a sleeping or flying
// partner's index: then everything is sorted), and are merged with the sleepers' in one pass.
// Keys are unique, so the result is that of one sort of everything.
void ContactHistory::merge(const std::vector<Body>& bodies, const ThreadPartition& threads, bool threaded) {
  if (threaded && merge_in_place && merge_on_threads(bodies, threads)) {
    ++steps_merged_in_place_;
    return;
  }
  const auto by_key = [](const Spring& x, const Spring& y) { return x.key < y.key; };
  std::vector<Spring>& next = next_;  // reused: no allocation per step
  next.clear();
  for (const auto& s : records_) {
    const std::uint64_t hi = (s.key >> 24) & 0xFFFFF;
    if (bodies[s.key >> 44].asleep && (hi >= kWallBase || bodies[hi].asleep)) next.push_back(s);
  }
  const auto kept = static_cast<std::ptrdiff_t>(next.size());
  for (auto& out : out_) {
    next.insert(next.end(), out.begin(), out.end());
    out.clear();
  }
  const auto mid = next.begin() + kept;
  if (std::is_sorted(mid, next.end(), by_key)) std::inplace_merge(next.begin(), mid, next.end(), by_key);
  else std::sort(next.begin(), next.end(), by_key);
  records_.swap(next);
  index();
}

// The common case of a bed with nothing asleep, on the threads: every grain's records are keyed
// on itself as the lower grain and written in key order, so the merge above is their
// concatenation in grain order. Each thread then copies its own grains' records into place (and
// their keys and runs), so the records stay in the cache of the thread that reads them next
// step, instead of all passing through the main thread's. Returns false, changing nothing, where
// a grain sleeps or a record is keyed on another grain (a sleeping or flying partner's).
bool ContactHistory::merge_on_threads(const std::vector<Body>& bodies, const ThreadPartition& threads) {
  count_.resize(bodies.size());
  bool ok = true;
#pragma omp parallel reduction(&& : ok)
  {
    const auto [lo, hi] = threads.owned_range();
    for (std::ptrdiff_t i = lo; i < hi && ok; ++i) {
      const std::size_t g = static_cast<std::size_t>(threads.grain(i));
      const auto& out = out_[g];
      ok = !bodies[g].asleep;
      for (std::size_t k = 0; k < out.size() && ok; ++k)
        ok = (out[k].key >> 44) == g && (k == 0 || out[k - 1].key < out[k].key);
      count_[g] = static_cast<std::uint32_t>(out.size());
    }
  }
  if (!ok) return false;
  std::uint32_t total = 0;
  for (std::size_t g = 0; g < bodies.size(); ++g) {
    const std::uint32_t c = count_[g];
    count_[g] = total;
    total += c;
  }
  std::vector<Spring>& next = next_;
  next.resize(total);
  keys_.resize(total);
  first_.resize(bodies.size() + 1);
#pragma omp parallel
  {
    const auto [lo, hi] = threads.owned_range();
    for (std::ptrdiff_t i = lo; i < hi; ++i) {
      const std::size_t g = static_cast<std::size_t>(threads.grain(i));
      auto& out = out_[g];
      const std::size_t at = count_[g];
      std::copy(out.begin(), out.end(), next.begin() + static_cast<std::ptrdiff_t>(at));
      for (std::size_t k = 0; k < out.size(); ++k) keys_[at + k] = out[k].key;
      first_[g] = static_cast<std::uint32_t>(at);
      out.clear();
    }
  }
  first_[bodies.size()] = total;
  records_.swap(next);
  return true;
}

}  // namespace grainpack::dem
