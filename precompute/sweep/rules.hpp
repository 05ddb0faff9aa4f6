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

// The Stokes number below which the rules scale the grains' inertia (the viscous plateau).
inline constexpr double kPlateauStokes = 0.01;
// The Stokes number below which no grain sleeps and the run stops with every grain at rest.
inline constexpr double kNoSleepStokes = 10;

}  // namespace grainpack::sweep

#endif  // GRAINPACK_PRECOMPUTE_SWEEP_RULES_HPP
