// SPDX-License-Identifier: BSD-3-Clause
// Which finished runs count: the one owner of the rule. gp_sweep applies it to its jobs (list,
// table), and scripts read it through `gp_dem judge --json RESULT...` (scripts/run_rules.py).
// A run counts when it stopped at rest, or at its time limit with at most 5 % of its grains still
// moving (rattlers that never sleep), or at its time limit on a plateau: g_omega moved by less
// than its own standard error over the last fifth of the simulated time. At St <= 1 the bed never
// sleeps whole: the equilibrium checks wake it in waves that settle again, so the awake count at
// the stop says only where in a wave it fell, and the trace says whether g still moves.
#ifndef GRAINPACK_PRECOMPUTE_DEM_RUN_RULES_HPP
#define GRAINPACK_PRECOMPUTE_DEM_RUN_RULES_HPP

#include <string>

namespace grainpack::dem {

inline constexpr double kMaxAwakeAtTimeLimit = 0.05;
inline constexpr double kPlateauWindow = 0.2;

enum class RunState { none, counts, not_counted };  // no result yet; a result that counts; one that does not

struct RunVerdict {
  RunState state = RunState::none;
  double g = 0, g_se = 0, chi = 0;  // of the result (when there is one)
  std::string status;                // the result's status
  std::string why;                   // for a result that does not count
  std::string code_version;          // the build that made the result ("" before result format v3)
  double core_s = 0;                 // its cost: wall time x threads
};

// g_omega's change over the last kPlateauWindow of the run's trace PREFIX.trace.tsv (NAN without one).
double plateau_drift(const std::string& prefix, double g_final);
// The state of the run whose outputs start with prefix (PREFIX.result.json, PREFIX.trace.tsv).
RunVerdict judge_run(const std::string& prefix);

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_RUN_RULES_HPP
