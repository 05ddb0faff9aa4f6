// SPDX-License-Identifier: BSD-3-Clause
// A DEM case as the run uses it: the inputs of docs/dem_case_format.md, each enumerated input an
// enum (its names in one table, enum_names). Filled by the reader (case_file.hpp) and completed by
// the resolve step (resolve.hpp); what lies below reads this and never the parser.
#ifndef GRAINPACK_PRECOMPUTE_DEM_CASE_HPP
#define GRAINPACK_PRECOMPUTE_DEM_CASE_HPP

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "drag.hpp"

namespace grainpack::dem {

enum class Shape { dendrite, globular, sphere, spheroid, file };
enum class Lateral { walls, periodic };  // semirigid x and y walls, or x and y periodic
enum class Fluid { none, glycerol, glycerol_water, water, air, custom, groups };
enum class Lubrication { none, legendre };
enum class Release { rest, terminal, free_fall };
enum class StopScope { all, omega };
// How the auto inputs scale: physical (caps and floors in m/s and s, the impact stiffness in
// N/m) or grain (every one in the grain's own units, so that two realisations of one set of groups
// are one dimensionless case: docs/dem_case_format.md, "Scaling").
enum class Scaling { physical, grain };

// Each enum's names as a case file writes them, in declaration order.
template <class E>
const std::vector<const char*>& enum_names();
template <>
const std::vector<const char*>& enum_names<Shape>();
template <>
const std::vector<const char*>& enum_names<Lateral>();
template <>
const std::vector<const char*>& enum_names<Fluid>();
template <>
const std::vector<const char*>& enum_names<Lubrication>();
template <>
const std::vector<const char*>& enum_names<Release>();
template <>
const std::vector<const char*>& enum_names<StopScope>();
template <>
const std::vector<const char*>& enum_names<DragLaw>();
template <>
const std::vector<const char*>& enum_names<Scaling>();
template <class E>
std::string to_string(E e) { return enum_names<E>()[static_cast<std::size_t>(e)]; }
// The value named s; false (e untouched) if none is.
template <class E>
bool from_string(const std::string& s, E& e) {
  const auto& n = enum_names<E>();
  for (std::size_t k = 0; k < n.size(); ++k)
    if (s == n[k]) {
      e = static_cast<E>(k);
      return true;
    }
  return false;
}
// "a, b, c": the allowed names, for error messages.
template <class E>
std::string allowed_names() {
  std::string out;
  for (const char* n : enum_names<E>()) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// The case's groups, recorded with every result.
struct Groups {
  double v_sed = 0;        // single-grain settling speed (Appendix A, Eq. A1), or free fall (A2) in air, m/s
  double re = 0;           // rho_f d v_sed / mu
  double stokes = 0;       // Eq. 9: rho_s d v_sed / (9 mu)
  double density_ratio = 0;  // rho_f / rho_s
  bool free_fall = false;    // v_sed from Eq. A2 (release = free_fall)
};

// The grain: its shape and size.
struct GrainInputs {
  Shape shape = Shape::dendrite;
  double theta_deg = 45;
  int n_spheres = 527;             // dendrite surface spheres; spheroid axis spheres
  double sphere_inset = 1;         // dendrite sphere centres this many radii inside the surface
  bool sphere_inset_volume = false;  // sphere_inset = volume: the inset whose contact shape has the envelope's volume
  double xi = 1.0;
  double aspect = 1.5625;          // spheroid a/b (Table I: 1.25:0.8:0.8)
  std::string sphere_file;
  double d_env_m = 7e-3;
  double density_kg_m3 = 1400;
};

// The scene: how many grains, the box, how they start.
struct SceneInputs {
  int n_grains = 1000;
  std::array<double, 3> domain_m = {0.084, 0.084, 0.5};
  std::uint64_t seed = 1;
  // Semirigid x and y walls (the paper's box), or x and y periodic (a bulk bed with no side
  // walls; the floor stays a wall).
  Lateral lateral = Lateral::walls;
  double fill_height_m = 0;        // RSA region top (0 = the whole domain height)
  double fill_fraction = 0;        // > 0: the fill region's height is set so its envelope fraction is this
  Release release = Release::rest;  // terminal: the single-grain settling speed; free_fall: from release_drop_m
  double release_drop_m = 0.5;     // free-fall drop before the grains reach the fill region (Eq. A2's h)
  bool domain_in_d = false, release_drop_in_d = false;  // given as domain_d / release_drop_d (x d_env_m at reading)
};

// The contact model.
struct ContactInputs {
  double kn_n_m = 2000;            // sphere-sphere normal stiffness
  bool kn_auto = false;            // kn_n_m = auto: scaled to the impact speed (resolve.hpp)
  double kn_static_ratio = 5000;   // auto kn: a resting grain compresses a contact by d / this ...
  double kn_impact_n_m = 0;        // ... or kn = this (v / 3.13 m/s)^2, the larger
  double kn_impact_ratio = 0;      // scaling = grain: ... or kn = this rho_s d v^2, the larger
  double wall_stiffness_ratio = 0.5;  // semirigid walls: k_wall = ratio * kn
  double restitution = 0.0;        // 0 = critical damping (the paper's low-St protocol); the dry one with a liquid
  double friction = 0.0;           // Coulomb coefficient between grains (0: frictionless, as the paper)
  double wall_friction = 0;        // Coulomb coefficient between grains and walls
  double rolling_friction = 0;     // rolling resistance coefficient (torque mu_r R f_n per sphere contact)
  double tangential_stiffness_ratio = 2.0 / 7.0;  // k_t / k_n of the tangential spring
  // Classical Kelvin-Voigt: the dashpot may pull while the spheres still overlap, which gives
  // zero restitution at critical damping (the paper's protocol). false: force clamped at >= 0
  // (no pull; then critical damping still rebounds with e ~ 0.1).
  bool dashpot_tension = true;
  // The contact dashpots (normal, and tangential where a spring sticks) act on the grain's
  // velocity at the step's end, its partners' at the step's start: one 6 x 6 solve a grain.
  bool implicit_dashpot = false;
};

// The background drag, the step and the numerical devices.
struct IntegrationInputs {
  double gravity_m_s2 = 9.81;
  double drag_time_s = 0.05;       // background drag (no liquid): v decays as exp(-t/tau); 0 = off
  double dt_fraction = 0.05;       // time step as a fraction of the contact duration
  double dt_s = 0;                 // if > 0, the time step itself (overrides dt_fraction)
  double max_overlap_fraction = 0.25;  // abort when an overlap exceeds this x sphere radius
  double list_skin = 1.0;          // neighbour-list skin / largest sphere radius, (0, 2]: speed only
  // Multirate: every this many steps, a grain that nothing can touch within them (no sphere pair
  // or wall within a reach bounded by the fastest grain's motion) flies them in one exact step
  // of its own free motion and is left out of the steps between; 1 = off.
  int free_flight_steps = 1;
  // Number the placed grains by lateral position x, not in placement order: the threads work on
  // lateral slabs, so their grains then sit in separate stretches of every per-grain array.
  // The same initial state relabelled; the trajectory changes (chaotically) from false.
  bool number_by_x = false;
  // Density scaling, the quasi-static DEM device: the grains' inertia (mass, added mass and
  // moments of inertia) times this, their weight, buoyancy, drag and wet restitution unchanged.
  // The contact time and so the step grow as its square root; static overlaps do not change.
  // The dynamics then run at St x inertia_scale (recorded in the result as effective_stokes_number).
  double inertia_scale = 1;
};

// Sleeping and stopping.
struct StoppingInputs {
  bool sleep = true;
  double sleep_speed_m_s = 2e-4;   // a grain sleeps after sleep_steps below this speed ...
  double sleep_force_fraction = 0.05;  // ... and with net force below this x its weight
  int sleep_steps = 400;
  double wake_speed_m_s = 2e-3;    // a sleeper wakes when hit faster than this
  double max_time_s = 30;          // simulated-time limit
  bool sleep_speed_auto = false, wake_speed_auto = false, max_time_auto = false;  // given as auto (resolve.hpp)
  double max_time_tau = 0;         // > 0: the time limit is this many d / v_sed (resolve.hpp)
  // Which grains must be at rest and balanced before the run stops: all, or those with centres
  // below the top of Omega plus stop_margin_d equivalent diameters (the grains that shape the
  // Voronoi cells measured in Omega), once no other grain moves faster than wake_speed_m_s;
  // grains still creeping above are left moving.
  StopScope stop_scope = StopScope::all;
  double stop_margin_d = 3;
};

// Measurement and outputs.
struct MeasurementInputs {
  std::array<double, 6> omega_m = {0.022, 0.062, 0.022, 0.062, 0.010, 0.020};  // Omega: x0 x1 y0 y1 z0 z1
  bool region_in_d = false;        // true: Omega given in units of d_env (key omega_d)
  bool profile = true;
  std::string output_prefix;       // default: case file path without extension
  double checkpoint_wall_s = 30;
  bool vtk = true;
  double progress_wall_s = 2;
  double trace_every_s = 0;        // > 0: g in Omega every this many simulated seconds -> PREFIX.trace.tsv
  bool trace_every_auto = false;   // a hundredth of the auto max_time_s
};

// The liquid (none: the paper's model, with the background drag drag_time_s).
struct LiquidInputs {
  Fluid fluid = Fluid::none;       // none: the paper's model; Table III presets; custom; or by its groups
  double fluid_density_kg_m3 = 0;  // custom; otherwise filled from the preset or the groups
  double fluid_viscosity_pa_s = 0;
  double stokes_number = 0;        // fluid = groups: St by Eq. 9 ...
  double density_ratio = 0;        // ... and rho_f / rho_s; the viscosity is solved for
  double added_mass_coefficient = 0.5;  // C_m of a sphere
  DragLaw drag_law = DragLaw::appendix_a;  // Oseen / Mikhailov-Freire
  bool hindered = true;            // collective settling: liquid velocity of zero net flux, Di Felice voidage
  double slab_height_d = 1;        // slab height for the liquid velocity and voidage, in d_env
  Lubrication lubrication = Lubrication::legendre;  // restitution = restitution x exp(-35 / St_impact)
};

// A case, in the sections of docs/dem_case_format.md.
struct Case {
  GrainInputs grain;
  SceneInputs scene;
  ContactInputs contact;
  IntegrationInputs integration;
  StoppingInputs stopping;
  MeasurementInputs measurement;
  LiquidInputs liquid;
  Scaling scaling = Scaling::physical;  // of the auto inputs
  // The normalised key = value text, for the result file and the checkpoint hash.
  std::vector<std::pair<std::string, std::string>> echo;
  // Resolved (resolve.hpp): the case's groups, from its grain and fluid.
  Groups groups;
};

inline bool has_liquid(const Case& c) { return c.liquid.fluid != Fluid::none; }
// Most grains a case may hold: contact records key grains in 20 bits.
inline constexpr int kMaxGrains = (1 << 20) - 9;
// Smallest dendrite apex angle: below it the arms outgrow the clump's sphere budget and the
// surface lattice (placement time grows as 1/theta^3; 10 deg takes 4 s).
inline constexpr double kMinThetaDeg = 10;

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_CASE_HPP
