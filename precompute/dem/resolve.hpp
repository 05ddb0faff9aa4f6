// SPDX-License-Identifier: BSD-3-Clause
// The resolve step: a parsed case into the inputs the run uses. The fluid from its preset or its
// groups (St by Eq. 9 and rho_f / rho_s: the viscosity solved for), the inputs given as `auto`
// scaled to the impact speed, and the case's groups computed once (Case::groups). Also the
// resolved inputs as key = value text and their hash (results and checkpoints carry it).
#ifndef GRAINPACK_PRECOMPUTE_DEM_RESOLVE_HPP
#define GRAINPACK_PRECOMPUTE_DEM_RESOLVE_HPP

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "case.hpp"

namespace grainpack::dem {

// An input the resolve step cannot resolve: the key it belongs to, and why.
struct ResolveError : std::invalid_argument {
  std::string key;
  ResolveError(std::string k, const std::string& why) : std::invalid_argument(why), key(std::move(k)) {}
};

// Fills the fluid's density and viscosity from its preset, or from its groups (stokes_number with
// density_ratio: the viscosity at which Eq. 9 on the case's own grain and Appendix A's settling
// speed give that St), then the groups. Throws std::invalid_argument naming the problem.
void resolve_liquid(Case& c);
// The case's groups from its grain and resolved fluid (zero without a liquid).
Groups case_groups(const Case& c);

// The inputs given as auto (a flag per input in Case) and the fill region from fill_fraction.
// The rules reproduce the hand-set values of the validated experiment cases
// (precompute/cases/experiments/make_case.sh, docs/validation.md section 9):
//   kn = max(kn_static_ratio W' / d, kn_impact_n_m (v / 3.13 m/s)^2)
//   sleep speed = min(0.004 v, 2 mm/s), wake speed = min(0.02 v, 2 cm/s)
//   max_time = max(10 s, 2 T), T = the time a suspension at the fill fraction phi takes to
//   deliver the grains at the Richardson-Zaki flux phi (1 - phi)^4.65 v,
// v the groups' settling (or free-fall) speed. With scaling = grain the same rules in the grain's
// own units: kn's impact term kn_impact_ratio rho_s d v^2, the caps 0.00728 and 0.0728 sqrt(g d),
// the floor 357 sqrt(d / g) (each the physical value at the tables' 7.7 mm grain). max_time_tau > 0
// sets the limit to that many d / v. Needs the fluid resolved.
void resolve_auto(Case& c);

// Every input of the case as the run uses it (defaults and derived liquid data included), by
// key, formatted to round-trip; the result file lists them.
std::vector<std::pair<std::string, std::string>> resolved_inputs(const Case& c);
// Hash of the resolved inputs that shape the trajectory (output-only keys left out): the order
// of the keys in the file and defaults written out do not change it.
std::uint64_t case_hash(const Case& c);
// The hash of versions before 0.3 (of the key = value text as written), still accepted when a
// result or checkpoint written by them is read back.
std::uint64_t legacy_case_hash(const Case& c);

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_RESOLVE_HPP
