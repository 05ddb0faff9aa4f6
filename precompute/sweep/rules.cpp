// SPDX-License-Identifier: BSD-3-Clause
#include "rules.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace grainpack::sweep {

namespace {
std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
}  // namespace

std::map<std::string, std::string> node_rules(double st) {
  if (!(st > 0) || !std::isfinite(st)) throw std::invalid_argument("node rules need a Stokes number > 0, got " + number(st));
  // Implicit dashpots at 0.14 of the contact time: the same g as the explicit step at t_c/20
  // (docs/validation.md section 18) in a third of the steps.
  std::map<std::string, std::string> r = {{"implicit_dashpot", "true"}, {"dt_fraction", "0.14"}};
  // Below St = 10 sleeping freezes creeping grains (docs/validation.md section 13).
  if (st < kNoSleepStokes) r["sleep"] = "false", r["stop_scope"] = "all";
  // On the viscous plateau (St <= 0.01: no shape's g depends on St, docs/validation.md
  // sections 16-17 and 19) the inertia is scaled up to St = 0.01's, and the multirate span K
  // shrinks as 1/sqrt(s) to keep its span in time (docs/dem_case_format.md, inertia_scale).
  const double s = st < kPlateauStokes ? kPlateauStokes / st : 1;
  if (s > 1) r["inertia_scale"] = number(s);
  r["free_flight_steps"] = std::to_string(std::max(1L, std::lround(32 / std::sqrt(s))));
  return r;
}

}  // namespace grainpack::sweep
