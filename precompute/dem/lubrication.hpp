// SPDX-License-Identifier: BSD-3-Clause
// Lubrication before impact, as an effective wet restitution. The squeeze film between two
// approaching surfaces dissipates their relative motion before they touch; Gondret et al.
// (Phys. Fluids 14, 643 (2002)) and Legendre et al. (Chem. Eng. Sci. 61, 3543 (2006)) measured
// the rebound of spheres through liquids and found e / e_dry = exp(-35 / St) with the impact
// Stokes number St = (rho_s + C_m rho_f) d v / (9 mu) (v the normal approach speed). We use this
// law rather than a regularised squeeze-film force because a contact sphere of a clump is not
// the grain's surface: a film force between contact spheres would need gaps resolved far below
// their radius (and a time step to match) and would still not be the film between envelopes,
// whereas the measured law is a property of the whole grain at its impact speed.
#ifndef GRAINPACK_PRECOMPUTE_DEM_LUBRICATION_HPP
#define GRAINPACK_PRECOMPUTE_DEM_LUBRICATION_HPP

namespace grainpack::dem {

// Legendre et al.'s constant: e / e_dry = exp(-kLegendreSt / St).
inline constexpr double kLegendreSt = 35.0;

// (rho_s + C_m rho_f) d v / (9 mu); v >= 0 the normal approach speed.
double impact_stokes(double rho_s, double rho_f, double added_mass_coefficient, double d, double v, double mu);
// e_dry exp(-st_c / st); 0 for st <= 0.
double wet_restitution(double e_dry, double st_impact, double st_c = kLegendreSt);
// Damping ratio zeta of the linear spring-dashpot that rebounds with restitution e (1 at e = 0).
double damping_ratio_for_restitution(double e);

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_LUBRICATION_HPP
