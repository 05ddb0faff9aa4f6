// SPDX-License-Identifier: BSD-3-Clause
#include "resolve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "hydro.hpp"  // the library's free fall (Eq. A2) and Stokes number (Eq. 9)
#include "liquid.hpp"

namespace grainpack::dem {

template <>
const std::vector<const char*>& enum_names<Shape>() {
  static const std::vector<const char*> n = {"dendrite", "globular", "sphere", "spheroid", "file"};
  return n;
}
template <>
const std::vector<const char*>& enum_names<Lateral>() {
  static const std::vector<const char*> n = {"walls", "periodic"};
  return n;
}
template <>
const std::vector<const char*>& enum_names<Fluid>() {
  static const std::vector<const char*> n = {"none", "glycerol", "glycerol_water", "water", "air", "custom", "groups"};
  return n;
}
template <>
const std::vector<const char*>& enum_names<Lubrication>() {
  static const std::vector<const char*> n = {"none", "legendre"};
  return n;
}
template <>
const std::vector<const char*>& enum_names<Release>() {
  static const std::vector<const char*> n = {"rest", "terminal", "free_fall"};
  return n;
}
template <>
const std::vector<const char*>& enum_names<StopScope>() {
  static const std::vector<const char*> n = {"all", "omega"};
  return n;
}
template <>
const std::vector<const char*>& enum_names<Scaling>() {
  static const std::vector<const char*> n = {"physical", "grain"};
  return n;
}
template <>
const std::vector<const char*>& enum_names<DragLaw>() {
  static const std::vector<const char*> n = {"none", "stokes", "appendix_a"};
  return n;
}

void resolve_liquid(Case& c) {
  if (!has_liquid(c)) return;
  if (c.liquid.fluid == Fluid::groups) {
    c.liquid.fluid_density_kg_m3 = c.liquid.density_ratio * c.grain.density_kg_m3;
    if (c.scene.release == Release::free_fall) {
      // St of the impact after the fall (Eq. A2's speed, as case_groups reports it): Eq. 9 solved
      // for the viscosity directly.
      const double v = grainpack::detail::free_fall_velocity(c.integration.gravity_m_s2, c.scene.release_drop_m);
      c.liquid.fluid_viscosity_pa_s = c.grain.density_kg_m3 * c.grain.d_env_m * v / (9.0 * c.liquid.stokes_number);
    } else {
      c.liquid.fluid_viscosity_pa_s = viscosity_for_stokes(c.liquid.stokes_number, c.grain.density_kg_m3, c.liquid.fluid_density_kg_m3, c.grain.d_env_m, c.integration.gravity_m_s2);
    }
  } else if (c.liquid.fluid != Fluid::custom) {
    const FluidProperties f = fluid_preset(to_string(c.liquid.fluid));
    c.liquid.fluid_density_kg_m3 = f.density_kg_m3;
    c.liquid.fluid_viscosity_pa_s = f.viscosity_pa_s;
  }
  c.groups = case_groups(c);
}

Groups case_groups(const Case& c) {
  Groups gr;
  if (!has_liquid(c)) return gr;
  const double rs = c.grain.density_kg_m3, rf = c.liquid.fluid_density_kg_m3, mu = c.liquid.fluid_viscosity_pa_s, d = c.grain.d_env_m;
  gr.density_ratio = rf / rs;
  gr.free_fall = c.scene.release == Release::free_fall;
  gr.v_sed = gr.free_fall ? grainpack::detail::free_fall_velocity(c.integration.gravity_m_s2, c.scene.release_drop_m)
                          : settling_speed(c.liquid.drag_law, rs, rf, mu, d, c.integration.gravity_m_s2);
  gr.re = rf * d * gr.v_sed / mu;
  gr.stokes = grainpack::detail::stokes_number(rs, d, gr.v_sed, mu);
  return gr;
}

// The grain-scaled forms of the physical caps and floor below, in sqrt(g d) and sqrt(d / g):
// their values for the tables' grain (d = 7.7 mm), where the physical rules were measured.
constexpr double kSleepCapFroude = 2e-3 / 0.27484, kWakeCapFroude = 2e-2 / 0.27484, kTimeFloorFree = 10.0 / 0.028017;

void resolve_auto(Case& cs) {
  const double d = cs.grain.d_env_m, volume = std::numbers::pi / 6 * d * d * d;
  const double area = cs.scene.domain_m[0] * cs.scene.domain_m[1], column = cs.scene.n_grains * volume / area;  // m of solid
  if (cs.scene.fill_fraction > 0) {
    cs.scene.fill_height_m = column / cs.scene.fill_fraction;
    if (cs.scene.fill_height_m > cs.scene.domain_m[2])
      throw ResolveError("fill_fraction", "needs a fill region " + std::to_string(cs.scene.fill_height_m) + " m tall, above the domain's height");
  }
  const double v = cs.groups.v_sed, g = cs.integration.gravity_m_s2;
  if (cs.stopping.max_time_tau > 0) {
    cs.stopping.max_time_s = cs.stopping.max_time_tau * d / v;
    if (cs.measurement.trace_every_auto) cs.measurement.trace_every_s = cs.stopping.max_time_s / 100;
  }
  if (!(cs.contact.kn_auto || cs.stopping.sleep_speed_auto || cs.stopping.wake_speed_auto || cs.stopping.max_time_auto)) return;
  const bool grain = cs.scaling == Scaling::grain;
  if (cs.contact.kn_auto) {
    const double w = (cs.grain.density_kg_m3 - cs.liquid.fluid_density_kg_m3) * volume * g;
    const double impact = grain ? cs.contact.kn_impact_ratio * cs.grain.density_kg_m3 * d * v * v
                                : cs.contact.kn_impact_n_m * (v / 3.13) * (v / 3.13);
    cs.contact.kn_n_m = std::max(cs.contact.kn_static_ratio * w / d, impact);
  }
  const double froude_speed = std::sqrt(g * d);
  if (cs.stopping.sleep_speed_auto) cs.stopping.sleep_speed_m_s = std::min(0.004 * v, grain ? kSleepCapFroude * froude_speed : 2e-3);
  if (cs.stopping.wake_speed_auto) cs.stopping.wake_speed_m_s = std::min(0.02 * v, grain ? kWakeCapFroude * froude_speed : 2e-2);
  if (cs.stopping.max_time_auto) {
    const double top = cs.scene.fill_height_m > 0 ? std::min(cs.scene.fill_height_m, cs.scene.domain_m[2]) : cs.scene.domain_m[2];
    const double phi = column / top;
    const double floor = grain ? kTimeFloorFree * std::sqrt(d / g) : 10.0;
    cs.stopping.max_time_s = std::max(floor, 2.0 * column / (phi * std::pow(1 - phi, 4.65) * v));
    if (cs.measurement.trace_every_auto) cs.measurement.trace_every_s = cs.stopping.max_time_s / 100;
  }
}

namespace {

bool output_only(const std::string& k) {
  // Output-only keys do not change the trajectory, so they do not invalidate a checkpoint.
  return k == "output_prefix" || k == "checkpoint_wall_s" || k == "vtk" || k == "progress_wall_s" || k == "trace_every_s" ||
         k.rfind("groups_", 0) == 0;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::uint64_t fnv(std::uint64_t h, const std::string& s) {
  for (char ch : s) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> resolved_inputs(const Case& c) {
  auto b = [](bool v) { return std::string(v ? "true" : "false"); };
  auto arr = [](const auto& a) {
    std::string s;
    for (double v : a) {
      if (!s.empty()) s += ' ';
      s += fmt(v);
    }
    return s;
  };
  std::vector<std::pair<std::string, std::string>> r = {
      {"shape", to_string(c.grain.shape)}, {"theta_deg", fmt(c.grain.theta_deg)}, {"n_spheres", std::to_string(c.grain.n_spheres)},
      {"sphere_inset", c.grain.sphere_inset_volume ? "volume" : fmt(c.grain.sphere_inset)}, {"xi", fmt(c.grain.xi)}, {"aspect", fmt(c.grain.aspect)},
      {"sphere_file", c.grain.sphere_file}, {"d_env_m", fmt(c.grain.d_env_m)}, {"density_kg_m3", fmt(c.grain.density_kg_m3)},
      {"n_grains", std::to_string(c.scene.n_grains)}, {"domain_m", arr(c.scene.domain_m)}, {"lateral", to_string(c.scene.lateral)}, {"seed", std::to_string(c.scene.seed)},
      {"fill_height_m", fmt(c.scene.fill_height_m)}, {"kn_n_m", fmt(c.contact.kn_n_m)}, {"wall_stiffness_ratio", fmt(c.contact.wall_stiffness_ratio)},
      {"restitution", fmt(c.contact.restitution)}, {"friction", fmt(c.contact.friction)},
      {"tangential_stiffness_ratio", fmt(c.contact.tangential_stiffness_ratio)}, {"dashpot_tension", b(c.contact.dashpot_tension)},
      {"implicit_dashpot", b(c.contact.implicit_dashpot)},
      {"gravity_m_s2", fmt(c.integration.gravity_m_s2)}, {"drag_time_s", fmt(c.integration.drag_time_s)}, {"dt_fraction", fmt(c.integration.dt_fraction)},
      {"dt_s", fmt(c.integration.dt_s)}, {"max_overlap_fraction", fmt(c.integration.max_overlap_fraction)}, {"list_skin", fmt(c.integration.list_skin)},
      {"free_flight_steps", std::to_string(c.integration.free_flight_steps)}, {"number_by_x", b(c.integration.number_by_x)},
      {"inertia_scale", fmt(c.integration.inertia_scale)},
      {"sleep", b(c.stopping.sleep)}, {"sleep_speed_m_s", fmt(c.stopping.sleep_speed_m_s)}, {"sleep_force_fraction", fmt(c.stopping.sleep_force_fraction)},
      {"sleep_steps", std::to_string(c.stopping.sleep_steps)}, {"wake_speed_m_s", fmt(c.stopping.wake_speed_m_s)}, {"max_time_s", fmt(c.stopping.max_time_s)},
      {"stop_scope", to_string(c.stopping.stop_scope)}, {"stop_margin_d", fmt(c.stopping.stop_margin_d)}, {"omega_m", arr(c.measurement.omega_m)},
      {"profile", b(c.measurement.profile)}, {"output_prefix", c.measurement.output_prefix}, {"checkpoint_wall_s", fmt(c.measurement.checkpoint_wall_s)},
      {"vtk", b(c.measurement.vtk)}, {"progress_wall_s", fmt(c.measurement.progress_wall_s)}, {"trace_every_s", fmt(c.measurement.trace_every_s)},
      {"fluid", to_string(c.liquid.fluid)}, {"fluid_density_kg_m3", fmt(c.liquid.fluid_density_kg_m3)}, {"fluid_viscosity_pa_s", fmt(c.liquid.fluid_viscosity_pa_s)},
      {"stokes_number", fmt(c.liquid.stokes_number)}, {"density_ratio", fmt(c.liquid.density_ratio)},
      {"added_mass_coefficient", fmt(c.liquid.added_mass_coefficient)}, {"drag_law", to_string(c.liquid.drag_law)}, {"hindered", b(c.liquid.hindered)},
      {"slab_height_d", fmt(c.liquid.slab_height_d)}, {"lubrication", to_string(c.liquid.lubrication)}, {"wall_friction", fmt(c.contact.wall_friction)},
      {"rolling_friction", fmt(c.contact.rolling_friction)}, {"release", to_string(c.scene.release)}, {"release_drop_m", fmt(c.scene.release_drop_m)},
      // The groups as resolved for every fluid (a preset or custom fluid gives stokes_number = 0
      // above: those come from its density and viscosity); derived, so out of the hash.
      {"scaling", to_string(c.scaling)}, {"groups_stokes_number", fmt(c.groups.stokes)}, {"groups_density_ratio", fmt(c.groups.density_ratio)},
      {"groups_reynolds", fmt(c.groups.re)}, {"groups_v_sed_m_s", fmt(c.groups.v_sed)},
  };
  std::sort(r.begin(), r.end());
  return r;
}

// Keys added after result format v3: at their default they stay out of the hash, so that the
// results made before they existed still match the cases they were made for.
namespace {
bool hash_neutral(const std::string& k, const std::string& v) {
  return (k == "lateral" && v == "walls") || (k == "free_flight_steps" && v == "1") ||
         (k == "number_by_x" && v == "false") || (k == "inertia_scale" && v == "1") ||
         (k == "implicit_dashpot" && v == "false") || (k == "scaling" && v == "physical");
}
}  // namespace

std::uint64_t case_hash(const Case& c) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the sorted resolved key = value lines
  for (const auto& [k, v] : resolved_inputs(c))
    if (!output_only(k) && !hash_neutral(k, v)) h = fnv(h, k + "=" + v + "\n");
  return h;
}

std::uint64_t legacy_case_hash(const Case& c) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the key = value text in file order
  for (const auto& [k, v] : c.echo)
    if (!output_only(k)) h = fnv(h, k + "=" + v + "\n");
  return h;
}


}  // namespace grainpack::dem
