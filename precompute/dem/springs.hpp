// SPDX-License-Identifier: BSD-3-Clause
// Contact history: for each touching sphere pair between grains, or sphere and wall, the
// tangential spring of Coulomb friction (the pair's accumulated tangential displacement, of the
// higher-index grain's sphere relative to the lower's, in the tangent plane) and the damping
// ratio set at its impact, sorted by key. Each step's force pass writes the records of touching
// pairs anew, each grain into its own list (a pair that separates loses its record); merge()
// then makes them the history, keeping the records of pairs of two sleepers and of a sleeper's
// wall contacts, which no force pass saw.
#ifndef GRAINPACK_PRECOMPUTE_DEM_SPRINGS_HPP
#define GRAINPACK_PRECOMPUTE_DEM_SPRINGS_HPP

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "body.hpp"
#include "threads.hpp"

namespace grainpack::dem {

// Walls in contact keys: grain index kWallBase + w (w = 0..4: x = 0, x = Lx, y = 0, y = Ly, floor).
inline constexpr std::uint64_t kWallBase = (1u << 20) - 8;
// Grain pair (lo < hi) and their sphere indices in 20 + 20 + 12 + 12 bits.
inline std::uint64_t spring_key(std::uint64_t lo, std::uint64_t hi, std::uint64_t s_lo, std::uint64_t s_hi) {
  return lo << 44 | hi << 24 | s_lo << 12 | s_hi;
}

struct Spring {
  std::uint64_t key;
  Eigen::Vector3d xi;  // tangential displacement, m
  double zeta;         // damping ratio fixed at the impact that began the contact
};

class ContactHistory {
 public:
  // No records, n grains.
  void reset(std::size_t n_grains);
  // The stored record of a key, or null.
  const Spring* find(std::uint64_t key) const;
  // Grain g's records written in this step's force pass (only g's thread writes them).
  std::vector<Spring>& written(std::size_t g) { return out_[g]; }
  // The step's written records become the history (see above). threaded: the parallel region's
  // threads may copy their own grains' records into place (merge_in_place, where it applies).
  void merge(const std::vector<Body>& bodies, const ThreadPartition& threads, bool threaded);
  // The history, sorted by key; after changing it (a checkpoint's load), index().
  const std::vector<Spring>& records() const { return records_; }
  std::vector<Spring>& records() { return records_; }
  void index();
  // Merge on the threads where that applies (on by default; the results must not change: tests
  // compare the two), and how many steps did.
  bool merge_in_place = true;
  std::int64_t steps_merged_in_place() const { return steps_merged_in_place_; }

 private:
  bool merge_on_threads(const std::vector<Body>& bodies, const ThreadPartition& threads);
  std::vector<Spring> records_, next_;  // (next: merge scratch, kept for its capacity)
  // records_' keys alone, dense (8 bytes a record, not 40): the lookup's binary search, once per
  // touching sphere pair, then stays in cache.
  std::vector<std::uint64_t> keys_;
  // Per grain g, the first record keyed on g as the lower grain (n + 1 entries): a lookup searches
  // only its own grain's few records, in a line or two of cache, not the whole key array.
  std::vector<std::uint32_t> first_;
  std::vector<std::vector<Spring>> out_;  // per grain: the records it wrote this step
  std::vector<std::uint32_t> count_;      // scratch: per grain, its records this step, then their offset
  std::int64_t steps_merged_in_place_ = 0;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_SPRINGS_HPP
