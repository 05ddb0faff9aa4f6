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

// The contact stiffness a shape needs (kn = auto's impact term), for shape = sphere, globular or
// dendrite (nothing for another shape): in N/m at a 3.13 m/s impact, or with scaling = grain the
// same as kn / (rho_s d v^2) at the tables' grain (7.7 mm, 1484 kg/m3). The values of the tables'
// sweeps, whose runs keep the largest overlap under 0.8 of a contact sphere's radius
// (docs/table_builder.md).
std::map<std::string, std::string> shape_rules(const std::string& shape, bool grain_scaling);

// The Stokes number below which the rules scale the grains' inertia (the viscous plateau).
inline constexpr double kPlateauStokes = 0.01;
// The Stokes number below which no grain sleeps and the run stops with every grain at rest.
inline constexpr double kNoSleepStokes = 10;

}  // namespace grainpack::sweep

#endif  // GRAINPACK_PRECOMPUTE_SWEEP_RULES_HPP
