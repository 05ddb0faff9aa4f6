// SPDX-License-Identifier: BSD-3-Clause
#include "lubrication.hpp"

#include <cmath>
#include <numbers>

namespace grainpack::dem {

double impact_stokes(double rho_s, double rho_f, double added_mass_coefficient, double d, double v, double mu) {
  return (rho_s + added_mass_coefficient * rho_f) * d * v / (9.0 * mu);
}

double wet_restitution(double e_dry, double st_impact, double st_c) {
  if (!(st_impact > 0)) return 0;
  return e_dry * std::exp(-st_c / st_impact);
}

double damping_ratio_for_restitution(double e) {
  if (!(e > 0)) return 1.0;
  const double le = std::log(e);
  return -le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
}

}  // namespace grainpack::dem
