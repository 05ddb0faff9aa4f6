// SPDX-License-Identifier: BSD-3-Clause
// The liquid a case's grains settle in: its properties (Table III presets or custom), the
// buoyancy and added mass of a grain, and the case's dimensionless groups (St by Eq. 9 with the
// library's Appendix A settling speed). The forces themselves: drag.hpp, collective.hpp,
// lubrication.hpp.
#ifndef GRAINPACK_PRECOMPUTE_DEM_LIQUID_HPP
#define GRAINPACK_PRECOMPUTE_DEM_LIQUID_HPP

#include <string>

#include "drag.hpp"

namespace grainpack::dem {

struct Case;

// A fluid of Table III of the paper (glycerol 1262 kg/m3, 1.180 Pa s; glycerol + 22.3 vol %
// water 1201 kg/m3, 0.0504 Pa s; water 1000 kg/m3, 1.0e-3 Pa s; air 1.2 kg/m3, 1.8e-5 Pa s).
struct FluidProperties {
  double density_kg_m3 = 0;
  double viscosity_pa_s = 0;
};
// Throws on an unknown name; "none" and "custom" are not presets.
FluidProperties fluid_preset(const std::string& name);

// The liquid as the integrator sees it, resolved from a case.
struct Liquid {
  bool on = false;
  double rho_f = 0, mu = 0;        // kg/m3, Pa s
  double d = 0, volume = 0;        // grain equivalent diameter (m) and envelope volume (m3)
  double rho_s = 0;                // grain density, kg/m3
  double added_mass_coefficient = 0;
  // Derived.
  double buoyant_weight = 0;       // (rho_s - rho_f) V g, N (the dry weight when off)
  double translational_mass = 0;   // (rho_s + C_m rho_f) V, kg: what the forces accelerate
  double rotational_drag = 0;      // pi mu d^3, N m s (Stokes torque on the equivalent sphere)
};
// Needs the case's resolved fluid (resolve_liquid) and the template's volume.
Liquid make_liquid(const Case& c, double volume);

// Single-grain settling speed by a drag law (Stokes, else Appendix A), m/s.
double settling_speed(DragLaw law, double rho_s, double rho_f, double mu, double d, double g);

// Viscosity at which a grain of density rho_s and diameter d in a fluid of density rho_f settles
// with Stokes number st (Eq. 9, v by Appendix A). Throws when no viscosity gives it.
double viscosity_for_stokes(double st, double rho_s, double rho_f, double d, double g);

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_LIQUID_HPP
