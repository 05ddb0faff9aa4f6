// SPDX-License-Identifier: BSD-3-Clause
#include "liquid.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "case_file.hpp"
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

namespace {

// Single-grain settling speed by the case's drag law (Stokes, else Appendix A).
double settling_speed(DragLaw law, double rho_s, double rho_f, double mu, double d, double g) {
  if (law == DragLaw::stokes) return (rho_s - rho_f) * g * d * d / (18.0 * mu);
  return grainpack::detail::settling_velocity(rho_s, rho_f, mu, d, g).v;
}

}  // namespace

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

void resolve_liquid(Case& c) {
  if (c.fluid == "none") return;
  if (c.fluid == "groups") {
    c.fluid_density_kg_m3 = c.density_ratio * c.density_kg_m3;
    if (c.release == "free_fall") {
      // St of the impact after the fall (Eq. A2's speed, as case_groups reports it): Eq. 9 solved
      // for the viscosity directly.
      const double v = grainpack::detail::free_fall_velocity(c.gravity_m_s2, c.release_drop_m);
      c.fluid_viscosity_pa_s = c.density_kg_m3 * c.d_env_m * v / (9.0 * c.stokes_number);
    } else {
      c.fluid_viscosity_pa_s = viscosity_for_stokes(c.stokes_number, c.density_kg_m3, c.fluid_density_kg_m3, c.d_env_m, c.gravity_m_s2);
    }
  } else if (c.fluid != "custom") {
    const FluidProperties f = fluid_preset(c.fluid);
    c.fluid_density_kg_m3 = f.density_kg_m3;
    c.fluid_viscosity_pa_s = f.viscosity_pa_s;
  }
}

Liquid make_liquid(const Case& c, double volume) {
  Liquid l;
  l.rho_s = c.density_kg_m3;
  l.d = c.d_env_m;
  l.volume = volume;
  l.on = c.fluid != "none";
  if (l.on) {
    l.rho_f = c.fluid_density_kg_m3;
    l.mu = c.fluid_viscosity_pa_s;
    l.added_mass_coefficient = c.added_mass_coefficient;
  }
  l.buoyant_weight = (l.rho_s - l.rho_f) * volume * c.gravity_m_s2;
  l.translational_mass = (l.rho_s + l.added_mass_coefficient * l.rho_f) * volume;
  l.rotational_drag = std::numbers::pi * l.mu * l.d * l.d * l.d;
  return l;
}

Groups case_groups(const Case& c) {
  Groups gr;
  if (c.fluid == "none") return gr;
  const double rs = c.density_kg_m3, rf = c.fluid_density_kg_m3, mu = c.fluid_viscosity_pa_s, d = c.d_env_m;
  gr.density_ratio = rf / rs;
  gr.free_fall = c.release == "free_fall";
  gr.v_sed = gr.free_fall ? grainpack::detail::free_fall_velocity(c.gravity_m_s2, c.release_drop_m)
                          : settling_speed(drag_law_from(c.drag_law), rs, rf, mu, d, c.gravity_m_s2);
  gr.re = rf * d * gr.v_sed / mu;
  gr.stokes = grainpack::detail::stokes_number(rs, d, gr.v_sed, mu);
  return gr;
}

}  // namespace grainpack::dem
