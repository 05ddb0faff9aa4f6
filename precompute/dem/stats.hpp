// SPDX-License-Identifier: BSD-3-Clause
// A run's counters (a checkpoint keeps those that say "over restarts").
#ifndef GRAINPACK_PRECOMPUTE_DEM_STATS_HPP
#define GRAINPACK_PRECOMPUTE_DEM_STATS_HPP

#include <cstdint>

namespace grainpack::dem {

struct Stats {
  std::int64_t steps = 0;
  double time = 0;              // simulated, s
  double max_overlap_frac = 0;  // largest overlap / sphere radius seen
  std::int64_t wakeups = 0;
  std::int64_t contact_evals = 0;  // sphere-pair contact tests that found an overlap
  std::int64_t list_builds = 0;    // grain-level neighbour-list rebuilds, over restarts
  double wall_s = 0;               // wall time of the run up to the last save, over restarts
  // Multirate (free_flight_steps > 1), this process only (not in checkpoints): flights flown, and
  // flights cut short because a grain touched the flier before it was due (0 when the reach
  // bound holds).
  std::int64_t flights = 0;
  std::int64_t flights_cut_short = 0;
  std::int64_t far_pairs_found_touching = 0;  // skipped pairs touching when next tested (0 when it holds)
  std::int64_t threaded_steps = 0;            // steps whose loops ran on the threads (this process only)
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_STATS_HPP
