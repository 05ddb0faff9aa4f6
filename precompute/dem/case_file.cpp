// SPDX-License-Identifier: BSD-3-Clause
// Strict parser of DEM case files.
#include "case_file.hpp"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <algorithm>

#include "keyvalue.hpp"
#include "liquid.hpp"
#include "resolve.hpp"

namespace grainpack::dem {
namespace {

using kv::trim;
using Ctx = kv::Field;  // one case-file line: file, line, key, value and its checks

double number(const Ctx& c, const std::string& s) { return c.number(s); }
double positive(const Ctx& c) { return c.positive(); }
double nonneg(const Ctx& c) { return c.nonneg(); }
template <std::size_t N>
std::array<double, N> numbers(const Ctx& c) { return c.numbers<N>(); }
int integer(const Ctx& c, int lo) { return static_cast<int>(c.integer(lo, 100000000)); }
bool boolean(const Ctx& c) { return c.boolean(); }
// An enumerated input: its value by name, or an error naming the allowed ones.
template <class E>
E enum_value(const Ctx& c, const std::string& what = "") {
  E e{};
  if (!from_string(c.value, e)) {
    const auto& n = enum_names<E>();
    std::string list;
    for (std::size_t i = 0; i < n.size(); ++i) list += (i == 0 ? "" : i + 1 == n.size() ? " or " : ", ") + std::string(n[i]);
    c.fail(what + "must be " + list);
  }
  return e;
}

}  // namespace

using Setter = std::function<void(const Ctx&)>;

namespace {

using Keys = std::map<std::string, Setter>;

// The grain: its shape and size.
void add_grain_keys(Keys& k, Case& cs) {
  k.insert({
      {"shape", [&](const Ctx& c) { cs.grain.shape = enum_value<Shape>(c, "unknown shape: "); }},
      {"theta_deg", [&](const Ctx& c) {
         cs.grain.theta_deg = positive(c);
         if (cs.grain.theta_deg >= 180) c.fail("must be < 180");
         if (cs.grain.theta_deg < kMinThetaDeg) c.fail("must be >= 10 (narrower arms outgrow the clump's spheres; placement would take hours)");
       }},
      {"n_spheres", [&](const Ctx& c) { cs.grain.n_spheres = integer(c, 1); if (cs.grain.n_spheres > 4095) c.fail("must be <= 4095 (contact records key spheres in 12 bits)"); }},
      {"sphere_inset", [&](const Ctx& c) {
         cs.grain.sphere_inset_volume = c.value == "volume";  // solved for at set-up (make_template)
         if (cs.grain.sphere_inset_volume) return;
         cs.grain.sphere_inset = nonneg(c);
         if (cs.grain.sphere_inset > 1) c.fail("must be in [0, 1], or volume");
       }},
      {"xi", [&](const Ctx& c) { cs.grain.xi = nonneg(c); if (cs.grain.xi > 1) c.fail("must be in [0, 1]"); }},
      {"aspect", [&](const Ctx& c) { cs.grain.aspect = number(c, c.value); if (!(cs.grain.aspect >= 1)) c.fail("must be >= 1 (prolate)"); }},
      {"sphere_file", [&](const Ctx& c) { cs.grain.sphere_file = c.value; }},
      {"d_env_m", [&](const Ctx& c) { cs.grain.d_env_m = positive(c); }},
      {"density_kg_m3", [&](const Ctx& c) { cs.grain.density_kg_m3 = positive(c); }},
  });
}

// The scene: how many grains, the box, how they start.
void add_scene_keys(Keys& k, Case& cs) {
  k.insert({
      {"n_grains", [&](const Ctx& c) { cs.scene.n_grains = integer(c, 1); if (cs.scene.n_grains > kMaxGrains) c.fail("must be <= " + std::to_string(kMaxGrains) + " (contact records key grains in 20 bits)"); }},
      {"domain_m", [&](const Ctx& c) { cs.scene.domain_m = numbers<3>(c); for (double v : cs.scene.domain_m) if (!(v > 0)) c.fail("sizes must be > 0"); }},
      {"domain_d", [&](const Ctx& c) { cs.scene.domain_m = numbers<3>(c); cs.scene.domain_in_d = true; for (double v : cs.scene.domain_m) if (!(v > 0)) c.fail("sizes must be > 0"); }},
      {"seed", [&](const Ctx& c) { cs.scene.seed = static_cast<std::uint64_t>(integer(c, 0)); }},
      {"lateral", [&](const Ctx& c) { cs.scene.lateral = enum_value<Lateral>(c); }},
      {"fill_height_m", [&](const Ctx& c) { cs.scene.fill_height_m = nonneg(c); }},
      {"fill_fraction", [&](const Ctx& c) { cs.scene.fill_fraction = positive(c); if (cs.scene.fill_fraction >= 0.38) c.fail("must be below 0.38 (random sequential addition jams)"); }},
      {"release", [&](const Ctx& c) { cs.scene.release = enum_value<Release>(c); }},
      {"release_drop_m", [&](const Ctx& c) { cs.scene.release_drop_m = positive(c); }},
      {"release_drop_d", [&](const Ctx& c) { cs.scene.release_drop_m = positive(c); cs.scene.release_drop_in_d = true; }},
  });
}

// The contact model.
void add_contact_keys(Keys& k, Case& cs) {
  k.insert({
      {"kn_n_m", [&](const Ctx& c) { cs.contact.kn_auto = c.value == "auto"; if (!cs.contact.kn_auto) cs.contact.kn_n_m = positive(c); }},
      {"kn_static_ratio", [&](const Ctx& c) { cs.contact.kn_static_ratio = positive(c); }},
      {"kn_impact_n_m", [&](const Ctx& c) { cs.contact.kn_impact_n_m = positive(c); }},
      {"kn_impact_ratio", [&](const Ctx& c) { cs.contact.kn_impact_ratio = positive(c); }},
      {"scaling", [&](const Ctx& c) { cs.scaling = enum_value<Scaling>(c); }},
      {"wall_stiffness_ratio", [&](const Ctx& c) { cs.contact.wall_stiffness_ratio = positive(c); }},
      {"restitution", [&](const Ctx& c) { cs.contact.restitution = nonneg(c); if (cs.contact.restitution >= 1) c.fail("must be in [0, 1)"); }},
      {"friction", [&](const Ctx& c) { cs.contact.friction = nonneg(c); }},
      {"wall_friction", [&](const Ctx& c) { cs.contact.wall_friction = nonneg(c); }},
      {"rolling_friction", [&](const Ctx& c) { cs.contact.rolling_friction = nonneg(c); }},
      {"tangential_stiffness_ratio", [&](const Ctx& c) { cs.contact.tangential_stiffness_ratio = positive(c); if (cs.contact.tangential_stiffness_ratio > 1) c.fail("must be <= 1 (the step is set by the normal stiffness)"); }},
      {"dashpot_tension", [&](const Ctx& c) { cs.contact.dashpot_tension = boolean(c); }},
      {"implicit_dashpot", [&](const Ctx& c) { cs.contact.implicit_dashpot = boolean(c); }},
  });
}

// The background drag, the step and the numerical devices.
void add_integration_keys(Keys& k, Case& cs) {
  k.insert({
      {"gravity_m_s2", [&](const Ctx& c) { cs.integration.gravity_m_s2 = nonneg(c); }},
      {"drag_time_s", [&](const Ctx& c) { cs.integration.drag_time_s = nonneg(c); }},
      {"dt_fraction", [&](const Ctx& c) { cs.integration.dt_fraction = positive(c); if (cs.integration.dt_fraction > 0.5) c.fail("must be <= 0.5 (unstable beyond)"); }},
      {"dt_s", [&](const Ctx& c) { cs.integration.dt_s = positive(c); }},
      {"max_overlap_fraction", [&](const Ctx& c) { cs.integration.max_overlap_fraction = positive(c); }},
      {"list_skin", [&](const Ctx& c) { cs.integration.list_skin = positive(c); if (cs.integration.list_skin > 2) c.fail("must be <= 2 (the template's cell query reaches 4 sphere radii)"); }},
      {"number_by_x", [&](const Ctx& c) { cs.integration.number_by_x = boolean(c); }},
      {"inertia_scale", [&](const Ctx& c) { cs.integration.inertia_scale = positive(c); if (cs.integration.inertia_scale < 1) c.fail("must be >= 1 (it scales the inertia up to lengthen the step)"); }},
      {"free_flight_steps", [&](const Ctx& c) { cs.integration.free_flight_steps = integer(c, 1); if (cs.integration.free_flight_steps > 4096) c.fail("must be <= 4096"); }},
  });
}

// Sleeping and stopping.
void add_stopping_keys(Keys& k, Case& cs) {
  k.insert({
      {"sleep", [&](const Ctx& c) { cs.stopping.sleep = boolean(c); }},
      {"sleep_speed_m_s", [&](const Ctx& c) { cs.stopping.sleep_speed_auto = c.value == "auto"; if (!cs.stopping.sleep_speed_auto) cs.stopping.sleep_speed_m_s = positive(c); }},
      {"sleep_force_fraction", [&](const Ctx& c) { cs.stopping.sleep_force_fraction = positive(c); }},
      {"sleep_steps", [&](const Ctx& c) { cs.stopping.sleep_steps = integer(c, 1); }},
      {"wake_speed_m_s", [&](const Ctx& c) { cs.stopping.wake_speed_auto = c.value == "auto"; if (!cs.stopping.wake_speed_auto) cs.stopping.wake_speed_m_s = positive(c); }},
      {"max_time_s", [&](const Ctx& c) { cs.stopping.max_time_auto = c.value == "auto"; if (!cs.stopping.max_time_auto) cs.stopping.max_time_s = positive(c); }},
      {"max_time_tau", [&](const Ctx& c) { cs.stopping.max_time_tau = positive(c); }},
      {"stop_scope", [&](const Ctx& c) { cs.stopping.stop_scope = enum_value<StopScope>(c); }},
      {"stop_margin_d", [&](const Ctx& c) { cs.stopping.stop_margin_d = nonneg(c); }},
  });
}

// Measurement and outputs.
void add_measurement_keys(Keys& k, Case& cs) {
  k.insert({
      {"omega_m", [&](const Ctx& c) { cs.measurement.omega_m = numbers<6>(c); cs.measurement.region_in_d = false; }},
      {"omega_d", [&](const Ctx& c) { cs.measurement.omega_m = numbers<6>(c); cs.measurement.region_in_d = true; }},
      {"profile", [&](const Ctx& c) { cs.measurement.profile = boolean(c); }},
      {"output_prefix", [&](const Ctx& c) { cs.measurement.output_prefix = c.value; }},
      {"checkpoint_wall_s", [&](const Ctx& c) { cs.measurement.checkpoint_wall_s = positive(c); }},
      {"vtk", [&](const Ctx& c) { cs.measurement.vtk = boolean(c); }},
      {"progress_wall_s", [&](const Ctx& c) { cs.measurement.progress_wall_s = positive(c); }},
      {"trace_every_s", [&](const Ctx& c) { cs.measurement.trace_every_auto = c.value == "auto"; if (!cs.measurement.trace_every_auto) cs.measurement.trace_every_s = nonneg(c); }},
  });
}

// The liquid.
void add_liquid_keys(Keys& k, Case& cs) {
  k.insert({
      {"fluid", [&](const Ctx& c) { cs.liquid.fluid = enum_value<Fluid>(c, "unknown fluid: "); }},
      {"fluid_density_kg_m3", [&](const Ctx& c) { cs.liquid.fluid_density_kg_m3 = positive(c); }},
      {"fluid_viscosity_pa_s", [&](const Ctx& c) { cs.liquid.fluid_viscosity_pa_s = positive(c); }},
      {"stokes_number", [&](const Ctx& c) { cs.liquid.stokes_number = positive(c); }},
      {"density_ratio", [&](const Ctx& c) { cs.liquid.density_ratio = positive(c); if (cs.liquid.density_ratio >= 1) c.fail("must be < 1 (rho_f / rho_s: the grains must sink)"); }},
      {"added_mass_coefficient", [&](const Ctx& c) { cs.liquid.added_mass_coefficient = nonneg(c); }},
      {"drag_law", [&](const Ctx& c) { cs.liquid.drag_law = enum_value<DragLaw>(c); }},
      {"hindered", [&](const Ctx& c) { cs.liquid.hindered = boolean(c); }},
      {"slab_height_d", [&](const Ctx& c) { cs.liquid.slab_height_d = positive(c); }},
      {"lubrication", [&](const Ctx& c) { cs.liquid.lubrication = enum_value<Lubrication>(c); }},
  });
}

// The case file's keys and what each sets in cs, by the sections of docs/dem_case_format.md.
Keys setters(Case& cs) {
  Keys k;
  add_grain_keys(k, cs);
  add_scene_keys(k, cs);
  add_contact_keys(k, cs);
  add_integration_keys(k, cs);
  add_stopping_keys(k, cs);
  add_measurement_keys(k, cs);
  add_liquid_keys(k, cs);
  return k;
}

}  // namespace

std::vector<std::string> case_file_keys() {
  Case c;
  std::vector<std::string> out;
  for (const auto& [k, v] : setters(c)) out.push_back(k);
  return out;
}

namespace {

// One file being read: its keys' lines, for errors found after the whole file is read.
struct Reading {
  const std::string& name;
  Case& cs;
  std::set<std::string> seen;
  std::map<std::string, int> key_line;
  int line = 0;  // the last line (errors about the whole file)
  bool given(const char* k) const { return key_line.count(k) > 0; }
  // The line of key k as a field, to fail at.
  Ctx at(const char* k) const {
    const auto it = std::find_if(cs.echo.begin(), cs.echo.end(), [&](const auto& e) { return e.first == k; });
    const auto kl = key_line.find(k);
    return Ctx{name, kl == key_line.end() ? 0 : kl->second, k, it == cs.echo.end() ? "" : it->second};
  }
};

// Required: what the case is about has no sensible default; and the keys that go with one shape.
void check_shape(Reading& r) {
  const Case& cs = r.cs;
  std::vector<std::string> required = {"shape", "n_grains", r.given("domain_d") ? "domain_d" : "domain_m"};
  if (cs.grain.shape == Shape::dendrite) required.push_back("theta_deg");
  if (cs.grain.shape == Shape::globular) required.push_back("xi");
  if (cs.grain.shape == Shape::spheroid) required.push_back("aspect");
  if (cs.grain.shape == Shape::file) required.push_back("sphere_file");
  std::string missing;
  for (const auto& k : required)
    if (!r.seen.count(k)) missing += (missing.empty() ? "" : ", ") + k;
  if (!missing.empty()) throw std::runtime_error(r.name + ": missing required key(s): " + missing + " (docs/dem_case_format.md)");
  if (cs.grain.shape == Shape::dendrite && cs.grain.n_spheres < 6) {
    Ctx w{r.name, r.given("n_spheres") ? r.key_line["n_spheres"] : r.line, "n_spheres", std::to_string(cs.grain.n_spheres)};
    w.fail("a dendrite needs at least 6 contact spheres (one per arm)");
  }
  if (r.given("sphere_inset") && cs.grain.shape != Shape::dendrite)
    r.at("sphere_inset").fail("applies to shape = dendrite only (the other shapes' spheres are the shape itself)");
  if (cs.stopping.stop_scope == StopScope::omega && !cs.stopping.sleep)
    r.at("stop_scope").fail("needs sleep = true (the region's rest is decided by its grains sleeping)");
  for (const auto& [a, b] : {std::pair<const char*, const char*>{"domain_m", "domain_d"}, {"release_drop_m", "release_drop_d"},
                             {"max_time_s", "max_time_tau"}, {"kn_impact_n_m", "kn_impact_ratio"}})
    if (r.given(a) && r.given(b)) r.at(b).fail(std::string("give ") + a + " or " + b + ", not both");
}

// Lengths given in grain diameters (domain_d, release_drop_d, omega_d) to metres.
void lengths_to_metres(Case& cs) {
  const double d = cs.grain.d_env_m;
  if (cs.measurement.region_in_d)
    for (double& v : cs.measurement.omega_m) v *= d;
  if (cs.scene.domain_in_d)
    for (double& v : cs.scene.domain_m) v *= d;
  if (cs.scene.release_drop_in_d) cs.scene.release_drop_m *= d;
}

// Which keys go with which fluid, and the liquid-free model's background drag; then the fluid resolved.
void check_and_resolve_liquid(Reading& r) {
  Case& cs = r.cs;
  if (!has_liquid(cs)) {
    for (const char* k : {"fluid_density_kg_m3", "fluid_viscosity_pa_s", "stokes_number", "density_ratio", "added_mass_coefficient",
                          "drag_law", "hindered", "slab_height_d", "lubrication"})
      if (r.given(k)) r.at(k).fail("applies only with a liquid (set fluid)");
    if (cs.scene.release == Release::terminal) r.at("release").fail("needs a liquid (set fluid): the settling speed is the liquid's");
    return;
  }
  if (r.given("drag_time_s") && cs.integration.drag_time_s > 0)
    r.at("drag_time_s").fail("is the liquid-free model's background drag; with fluid set the liquid's drag applies");
  cs.integration.drag_time_s = 0;
  const bool custom = cs.liquid.fluid == Fluid::custom, groups = cs.liquid.fluid == Fluid::groups;
  auto needs = [&](const char* k, bool with, const char* fluid) {
    if (r.given(k) == with) return;
    Ctx w = r.given(k) ? r.at(k) : Ctx{r.name, r.line, "fluid", to_string(cs.liquid.fluid)};
    w.fail(with ? std::string("fluid = ") + fluid + " needs " + k : std::string("applies only with fluid = ") + fluid);
  };
  for (const char* k : {"fluid_density_kg_m3", "fluid_viscosity_pa_s"}) needs(k, custom, "custom");
  for (const char* k : {"stokes_number", "density_ratio"}) needs(k, groups, "groups");
  if (custom && !(cs.liquid.fluid_density_kg_m3 < cs.grain.density_kg_m3))
    r.at("fluid_density_kg_m3").fail("must be below density_kg_m3 (the grains must sink)");
  if (!groups && !custom && !(fluid_preset(to_string(cs.liquid.fluid)).density_kg_m3 < cs.grain.density_kg_m3))
    r.at("fluid").fail("is denser than the grains (density_kg_m3)");
  try {
    resolve_liquid(cs);
  } catch (const std::invalid_argument& e) {
    r.at(groups ? "stokes_number" : "fluid").fail(e.what());
  }
}

// The inputs given as auto: which keys they need, then resolve_auto.
void check_and_resolve_auto(Reading& r) {
  Case& cs = r.cs;
  if (cs.scene.fill_fraction > 0 && r.given("fill_height_m")) r.at("fill_height_m").fail("give fill_height_m or fill_fraction, not both");
  if (cs.measurement.trace_every_auto && !cs.stopping.max_time_auto && !r.given("max_time_tau"))
    r.at("trace_every_s").fail("auto (a hundredth of max_time_s) needs max_time_s = auto or max_time_tau");
  if (r.given("max_time_tau") && !has_liquid(cs)) r.at("max_time_tau").fail("is in settling times d / v_sed: it needs a liquid (set fluid)");
  for (const char* k : {"kn_static_ratio", "kn_impact_n_m", "kn_impact_ratio"})
    if (r.given(k) && !cs.contact.kn_auto) r.at(k).fail("applies only with kn_n_m = auto");
  const bool grain = cs.scaling == Scaling::grain;
  if (grain && r.given("kn_impact_n_m")) r.at("kn_impact_n_m").fail("is in N/m: with scaling = grain give kn_impact_ratio (kn / (rho_s d v_sed^2))");
  if (!grain && r.given("kn_impact_ratio")) r.at("kn_impact_ratio").fail("applies only with scaling = grain (with physical scaling give kn_impact_n_m)");
  if (cs.contact.kn_auto || cs.stopping.sleep_speed_auto || cs.stopping.wake_speed_auto || cs.stopping.max_time_auto) {
    const char* first = cs.contact.kn_auto ? "kn_n_m" : cs.stopping.sleep_speed_auto ? "sleep_speed_m_s" : cs.stopping.wake_speed_auto ? "wake_speed_m_s" : "max_time_s";
    if (!has_liquid(cs)) r.at(first).fail("auto scales to the liquid's settling speed: it needs a liquid (set fluid)");
    if (cs.contact.kn_auto && !grain && !r.given("kn_impact_n_m")) r.at("kn_n_m").fail("kn_n_m = auto needs kn_impact_n_m (the stiffness at a 3.13 m/s impact)");
    if (cs.contact.kn_auto && grain && !r.given("kn_impact_ratio")) r.at("kn_n_m").fail("kn_n_m = auto with scaling = grain needs kn_impact_ratio (kn / (rho_s d v_sed^2))");
  }
  try {
    resolve_auto(cs);
  } catch (const ResolveError& e) {
    r.at(e.key.c_str()).fail(e.what());
  }
}

// Omega: a box, laterally in the domain; a relative 1e-5 over is the rounding of a width given in
// diameters (14.1421 d), which the measurement clips.
void check_omega(Reading& r) {
  const Case& cs = r.cs;
  const auto& o = cs.measurement.omega_m;
  if (!(o[0] < o[1] && o[2] < o[3] && o[4] < o[5])) {
    Ctx w{r.name, r.line, "omega", ""};
    w.fail("region must have x0 < x1, y0 < y1, z0 < z1");
  }
  const double tol = 1e-5 * std::max(cs.scene.domain_m[0], cs.scene.domain_m[1]);
  if ((r.given("omega_d") || r.given("omega_m")) && (o[0] < -tol || o[1] > cs.scene.domain_m[0] + tol || o[2] < -tol || o[3] > cs.scene.domain_m[1] + tol)) {
    char msg[240];
    std::snprintf(msg, sizeof msg, "reaches outside the domain in x or y (x %.9g to %.9g m, y %.9g to %.9g m; domain_m %.9g x %.9g m)",
                  o[0], o[1], o[2], o[3], cs.scene.domain_m[0], cs.scene.domain_m[1]);
    Ctx w = r.at(r.given("omega_d") ? "omega_d" : "omega_m");
    w.value = "";
    w.fail(msg);
  }
}

}  // namespace

Case parse_case(const std::string& text, const std::string& name) {
  Case cs;
  const Keys keys = setters(cs);
  Reading r{name, cs, {}, {}, 0};
  for (const Ctx& c : kv::read_fields(text, name)) {
    r.line = c.line;
    const auto it = keys.find(c.key);
    if (it == keys.end()) c.fail("unknown key");
    r.seen.insert(c.key);
    r.key_line[c.key] = c.line;
    it->second(c);
    cs.echo.emplace_back(c.key, c.value);
  }
  r.line = std::max(r.line, static_cast<int>(std::count(text.begin(), text.end(), '\n')));
  check_shape(r);
  lengths_to_metres(cs);
  check_and_resolve_liquid(r);
  for (const char* k : {"release_drop_m", "release_drop_d"})
    if (r.given(k) && cs.scene.release != Release::free_fall) r.at(k).fail("applies only with release = free_fall");
  check_and_resolve_auto(r);
  check_omega(r);
  return cs;
}

Case read_case(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open case file");
  std::ostringstream buf;
  buf << in.rdbuf();
  Case c = parse_case(buf.str(), path);
  if (c.measurement.output_prefix.empty()) {
    const auto dot = path.rfind('.');
    const auto slash = path.rfind('/');
    c.measurement.output_prefix = (dot != std::string::npos && (slash == std::string::npos || dot > slash)) ? path.substr(0, dot) : path;
  }
  return c;
}

}  // namespace grainpack::dem
