// SPDX-License-Identifier: BSD-3-Clause
#include "liquid.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "case.hpp"
#include "drag.hpp"
#include "hydro.hpp"  // the library's settling speed (Eq. A1) and free fall (Eq. A2)

namespace grainpack::dem {

FluidProperties fluid_preset(const std::string& name) {
  // Table III of the paper.
  if (name == "glycerol") return {1262, 1.180};
  if (name == "glycerol_water") return {1201, 50.4e-3};
  if (name == "water") return {1000, 1.0e-3};
  if (name == "air") return {1.2, 0.018e-3};
  throw std::invalid_argument("unknown fluid '" + name + "' (none, glycerol, glycerol_water, water, air, custom, groups)");
}

double settling_speed(DragLaw law, double rho_s, double rho_f, double mu, double d, double g) {
  if (law == DragLaw::stokes) return (rho_s - rho_f) * g * d * d / (18.0 * mu);
  return grainpack::detail::settling_velocity(rho_s, rho_f, mu, d, g).v;
}

double viscosity_for_stokes(double st, double rho_s, double rho_f, double d, double g) {
  if (!(st > 0) || !(rho_s > rho_f)) throw std::invalid_argument("stokes_number must be > 0 and the grain denser than the fluid");
  // St falls monotonically with mu; a viscosity too low for the drag correlation (terminal
  // Re > 1.18e5) counts as "St too high".
  auto log_st = [&](double log_mu, bool& ok) {
    ok = true;
    try {
      const double mu = std::exp(log_mu);
      return std::log(grainpack::detail::stokes_number(rho_s, d, settling_speed(DragLaw::appendix_a, rho_s, rho_f, mu, d, g), mu));
    } catch (const std::exception&) {
      ok = false;
      return 0.0;
    }
  };
  double lo = std::log(1e-9), hi = std::log(1e9);
  bool ok;
  const double st_hi = log_st(hi, ok);
  if (!ok || st_hi > std::log(st))
    throw std::invalid_argument("stokes_number " + std::to_string(st) + " is below what any viscosity up to 1e9 Pa s gives");
  const double st_lo = log_st(lo, ok);
  if (ok && st_lo < std::log(st))
    throw std::invalid_argument("stokes_number " + std::to_string(st) +
                                " is above what the drag correlation allows for this grain (terminal Re > 1.18e5)");
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double s = log_st(mid, ok);
    if (!ok || s > std::log(st)) lo = mid;
    else hi = mid;
  }
  const double mu = std::exp(0.5 * (lo + hi));
  const double got = std::exp(log_st(std::log(mu), ok));
  if (!ok || std::abs(got / st - 1) > 1e-6)
    throw std::invalid_argument("stokes_number " + std::to_string(st) +
                                " is above what the drag correlation allows for this grain (terminal Re > 1.18e5)");
  return mu;
}

Liquid make_liquid(const Case& c, double volume) {
  Liquid l;
  l.rho_s = c.grain.density_kg_m3;
  l.d = c.grain.d_env_m;
  l.volume = volume;
  l.on = has_liquid(c);
  if (l.on) {
    l.rho_f = c.liquid.fluid_density_kg_m3;
    l.mu = c.liquid.fluid_viscosity_pa_s;
    l.added_mass_coefficient = c.liquid.added_mass_coefficient;
  }
  l.buoyant_weight = (l.rho_s - l.rho_f) * volume * c.integration.gravity_m_s2;
  l.translational_mass = (l.rho_s + l.added_mass_coefficient * l.rho_f) * volume;
  l.rotational_drag = std::numbers::pi * l.mu * l.d * l.d * l.d;
  return l;
}

}  // namespace grainpack::dem
