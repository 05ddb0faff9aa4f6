// SPDX-License-Identifier: BSD-3-Clause
#include "run_rules.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "run.hpp"

namespace grainpack::dem {

double plateau_drift(const std::string& prefix, double g_final) {
  std::ifstream in(prefix + ".trace.tsv");
  std::vector<std::pair<double, double>> tg;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    double t, step, awake, ke, g;
    if (ls >> t >> step >> awake >> ke >> g) tg.emplace_back(t, g);
  }
  if (tg.size() < 5) return NAN;
  const double t_from = (1 - kPlateauWindow) * tg.back().first;
  for (const auto& [t, g] : tg)
    if (t >= t_from) return g_final - g;
  return NAN;
}

RunVerdict judge_run(const std::string& prefix) {
  RunVerdict v;
  double awake = 0;
  const std::string path = prefix + ".result.json";
  if (!read_result_g(path, v.g, v.g_se, v.chi, v.status, &awake, &v.code_version, &v.core_s)) return v;  // one read of the file
  if (v.status == "equilibrium" || v.status == "omega_equilibrium") {
    v.state = RunState::counts;
    return v;
  }
  v.state = RunState::not_counted;
  if (v.status != "time_limit") {
    v.why = "status " + v.status;
    return v;
  }
  if (awake <= kMaxAwakeAtTimeLimit) {
    v.state = RunState::counts;
    return v;
  }
  const double drift = plateau_drift(prefix, v.g);
  if (std::abs(drift) <= v.g_se) {
    v.state = RunState::counts;
    return v;
  }
  char b[160];
  std::snprintf(b, sizeof b, "time_limit with %.1f %% of the grains awake and g_omega %+.4f over the last fifth (se %.4f)", 100 * awake,
                drift, v.g_se);
  v.why = b;
  return v;
}

}  // namespace grainpack::dem
