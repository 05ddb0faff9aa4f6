// SPDX-License-Identifier: BSD-3-Clause
#include "drag.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hydro.hpp"  // the library's Appendix A drag coefficient

namespace grainpack::dem {

DragLaw drag_law_from(const std::string& name) {
  if (name == "none") return DragLaw::none;
  if (name == "stokes") return DragLaw::stokes;
  if (name == "appendix_a") return DragLaw::appendix_a;
  throw std::invalid_argument("unknown drag law '" + name + "' (none, stokes, appendix_a)");
}

double di_felice_exponent(double re_p) {
  if (!(re_p > 0)) return 3.7;
  const double x = 1.5 - std::log10(re_p);
  return 3.7 - 0.65 * std::exp(-0.5 * x * x);
}

double DragModel::beta(double slip_speed, double eps) const {
  if (law == DragLaw::none) return 0;
  const double e = voidage ? std::clamp(eps, 1e-3, 1.0) : 1.0;
  const double re = rho_f * d * e * slip_speed / mu;
  double f = 1;  // C_D Re / 24
  // Below 1e-12 the Oseen term 3 Re / 16 is under one ulp of 1; above the correlation's range
  // the drag is held at its last value (C_D ~ 0.52 there, nearly constant).
  if (law == DragLaw::appendix_a && re > 1e-12) {
    const double re_c = std::min(re, grainpack::detail::kReMax);
    f = grainpack::detail::drag_coefficient(re_c) * re_c / 24.0;
  }
  const double corr = voidage ? std::pow(e, -di_felice_exponent(re)) : 1.0;
  return 3.0 * std::numbers::pi * mu * d * f * corr;
}

}  // namespace grainpack::dem
