// SPDX-License-Identifier: BSD-3-Clause
// The numerical inputs a table node needs, from its Stokes number alone (sweep key
// `node_rules = table`), so that no sweep carries them as hand-written lines. Each rule cites the
// measurement behind it; docs/table_builder.md lists them.
#ifndef GRAINPACK_PRECOMPUTE_SWEEP_RULES_HPP
#define GRAINPACK_PRECOMPUTE_SWEEP_RULES_HPP

#include <map>
#include <string>

namespace grainpack::sweep {

// Key = value overrides for a node at Eq. 9's Stokes number st (> 0). A sweep's vary and
// st_node lines still override them.
std::map<std::string, std::string> node_rules(double stokes_number);

// The sweep line halfway between two lines that differ in one numeric key (the geometric mean for
// stokes_number), named after the first ("dendrite50" and "dendrite60": "dendrite55"); "" and
// why when they differ otherwise (another fluid, another family).
std::string line_between(const std::string& a, const std::string& b, std::string& why);

// The Stokes number below which the rules scale the grains' inertia (the viscous plateau).
inline constexpr double kPlateauStokes = 0.01;
// The Stokes number below which no grain sleeps and the run stops with every grain at rest.
inline constexpr double kNoSleepStokes = 10;

}  // namespace grainpack::sweep

#endif  // GRAINPACK_PRECOMPUTE_SWEEP_RULES_HPP
