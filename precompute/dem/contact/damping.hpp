// SPDX-License-Identifier: BSD-3-Clause
// Damping of a contact: the damping ratio its normal dashpot is set to. Dry, or without
// lubrication, the case's restitution everywhere; with lubrication (lubrication.hpp), the wet
// restitution of the impact that began the contact, fixed for its life and stored with the
// contact's record.
#ifndef GRAINPACK_PRECOMPUTE_DEM_CONTACT_DAMPING_HPP
#define GRAINPACK_PRECOMPUTE_DEM_CONTACT_DAMPING_HPP

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lubrication.hpp"

namespace grainpack::dem::contact {

// The dashpot coefficient, N s/m, of the linear spring-dashpot of stiffness k and mass m_eff that
// rebounds with restitution e (0: critical damping). The damping ratio of e is this at k = m = 1,
// halved; lubrication.hpp's damping_ratio_for_restitution is the same rule, rounded otherwise:
// each path keeps its own rounding, so that the recorded trajectories stand.
inline double dashpot_for_restitution(double e, double m_eff, double k) {
  if (e <= 0) return 2.0 * std::sqrt(k * m_eff);
  const double le = std::log(e);
  return -2.0 * le * std::sqrt(k * m_eff / (le * le + std::numbers::pi * std::numbers::pi));
}

struct ContactDamping {
  bool wet = false;            // lubrication = legendre: the impact's wet restitution
  double dry_ratio = 1;        // the damping ratio of the case's restitution
  double restitution_dry = 0;  // e_dry of the wet law
  // The impact Stokes number's inputs (lubrication.hpp): grain and fluid density, kg/m3, added
  // mass coefficient, equivalent diameter (m) and viscosity (Pa s).
  double rho_s = 0, rho_f = 0, added_mass_coefficient = 0, d = 0, mu = 0;

  ContactDamping() = default;
  explicit ContactDamping(double restitution) : dry_ratio(0.5 * dashpot_for_restitution(restitution, 1.0, 1.0)), restitution_dry(restitution) {}

  // The ratio of a contact whose record holds `stored` (null: it begins now, at normal speed vn,
  // > 0 separating).
  double ratio(const double* stored, double vn) const {
    if (!wet) return dry_ratio;
    return stored ? *stored : impact_ratio(-vn);  // set once, at the impact
  }
  // The wet ratio of an impact at normal approach speed vn_approach, m/s.
  double impact_ratio(double vn_approach) const {
    const double st = impact_stokes(rho_s, rho_f, added_mass_coefficient, d, std::max(0.0, vn_approach), mu);
    return damping_ratio_for_restitution(wet_restitution(restitution_dry, st));
  }
};

}  // namespace grainpack::dem::contact

#endif  // GRAINPACK_PRECOMPUTE_DEM_CONTACT_DAMPING_HPP
