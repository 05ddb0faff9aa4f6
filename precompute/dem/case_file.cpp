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

}  // namespace

using Setter = std::function<void(const Ctx&)>;

namespace {

// The fill region from fill_fraction, and the numerical inputs given as auto, scaled to the
// impact speed v of the case's groups. The rules reproduce the hand-set values of the validated
// experiment cases (precompute/cases/experiments/make_case.sh, docs/validation.md section 9):
//   kn = max(kn_static_ratio W' / d, kn_impact_n_m (v / 3.13 m/s)^2)
//   sleep speed = min(0.004 v, 2 mm/s), wake speed = min(0.02 v, 2 cm/s)
//   max_time = max(10 s, 2 T), T = the time a suspension at the fill fraction phi takes to
//   deliver the grains at the Richardson-Zaki flux phi (1 - phi)^4.65 v.
template <class Given, class At>
void resolve_auto(Case& cs, const Given& given, const At& at) {
  const double volume = std::numbers::pi / 6 * cs.d_env_m * cs.d_env_m * cs.d_env_m;
  const double area = cs.domain_m[0] * cs.domain_m[1], column = cs.n_grains * volume / area;  // m of solid
  if (cs.fill_fraction > 0) {
    if (given("fill_height_m")) at("fill_height_m").fail("give fill_height_m or fill_fraction, not both");
    cs.fill_height_m = column / cs.fill_fraction;
    if (cs.fill_height_m > cs.domain_m[2])
      at("fill_fraction").fail("needs a fill region " + std::to_string(cs.fill_height_m) + " m tall, above the domain's height");
  }
  if (cs.trace_every_auto && !cs.max_time_auto) at("trace_every_s").fail("auto (a hundredth of max_time_s) needs max_time_s = auto");
  const bool any = cs.kn_auto || cs.sleep_speed_auto || cs.wake_speed_auto || cs.max_time_auto;
  for (const char* k : {"kn_static_ratio", "kn_impact_n_m"})
    if (given(k) && !cs.kn_auto) at(k).fail("applies only with kn_n_m = auto");
  if (!any) return;
  const char* first = cs.kn_auto ? "kn_n_m" : cs.sleep_speed_auto ? "sleep_speed_m_s" : cs.wake_speed_auto ? "wake_speed_m_s" : "max_time_s";
  if (cs.fluid == "none") at(first).fail("auto scales to the liquid's settling speed: it needs a liquid (set fluid)");
  const double v = case_groups(cs).v_sed;
  if (cs.kn_auto) {
    if (!given("kn_impact_n_m")) at("kn_n_m").fail("kn_n_m = auto needs kn_impact_n_m (the stiffness at a 3.13 m/s impact)");
    const double w = (cs.density_kg_m3 - cs.fluid_density_kg_m3) * volume * cs.gravity_m_s2;
    cs.kn_n_m = std::max(cs.kn_static_ratio * w / cs.d_env_m, cs.kn_impact_n_m * (v / 3.13) * (v / 3.13));
  }
  if (cs.sleep_speed_auto) cs.sleep_speed_m_s = std::min(0.004 * v, 2e-3);
  if (cs.wake_speed_auto) cs.wake_speed_m_s = std::min(0.02 * v, 2e-2);
  if (cs.max_time_auto) {
    const double top = cs.fill_height_m > 0 ? std::min(cs.fill_height_m, cs.domain_m[2]) : cs.domain_m[2];
    const double phi = column / top;
    cs.max_time_s = std::max(10.0, 2.0 * column / (phi * std::pow(1 - phi, 4.65) * v));
    if (cs.trace_every_auto) cs.trace_every_s = cs.max_time_s / 100;
  }
}

}  // namespace

namespace {

// The case file's keys and what each sets in cs.
std::map<std::string, Setter> setters(Case& cs) {
  return {
      {"shape", [&](const Ctx& c) {
         static const std::set<std::string> ok = {"dendrite", "globular", "sphere", "spheroid", "file"};
         if (!ok.count(c.value)) c.fail("unknown shape (dendrite, globular, sphere, spheroid, file)");
         cs.shape = c.value; }},
      {"theta_deg", [&](const Ctx& c) {
         cs.theta_deg = positive(c);
         if (cs.theta_deg >= 180) c.fail("must be < 180");
         if (cs.theta_deg < kMinThetaDeg) c.fail("must be >= 10 (narrower arms outgrow the clump's spheres; placement would take hours)");
       }},
      {"n_spheres", [&](const Ctx& c) { cs.n_spheres = integer(c, 1); if (cs.n_spheres > 4095) c.fail("must be <= 4095 (contact records key spheres in 12 bits)"); }},
      {"sphere_inset", [&](const Ctx& c) {
         cs.sphere_inset_volume = c.value == "volume";  // solved for at set-up (make_template)
         if (cs.sphere_inset_volume) return;
         cs.sphere_inset = nonneg(c);
         if (cs.sphere_inset > 1) c.fail("must be in [0, 1], or volume");
       }},
      {"xi", [&](const Ctx& c) { cs.xi = nonneg(c); if (cs.xi > 1) c.fail("must be in [0, 1]"); }},
      {"aspect", [&](const Ctx& c) { cs.aspect = number(c, c.value); if (!(cs.aspect >= 1)) c.fail("must be >= 1 (prolate)"); }},
      {"sphere_file", [&](const Ctx& c) { cs.sphere_file = c.value; }},
      {"d_env_m", [&](const Ctx& c) { cs.d_env_m = positive(c); }},
      {"density_kg_m3", [&](const Ctx& c) { cs.density_kg_m3 = positive(c); }},
      {"n_grains", [&](const Ctx& c) { cs.n_grains = integer(c, 1); if (cs.n_grains > kMaxGrains) c.fail("must be <= " + std::to_string(kMaxGrains) + " (contact records key grains in 20 bits)"); }},
      {"domain_m", [&](const Ctx& c) { cs.domain_m = numbers<3>(c); for (double v : cs.domain_m) if (!(v > 0)) c.fail("sizes must be > 0"); }},
      {"seed", [&](const Ctx& c) { cs.seed = static_cast<std::uint64_t>(integer(c, 0)); }},
      {"lateral", [&](const Ctx& c) {
         if (c.value != "walls" && c.value != "periodic") c.fail("must be walls or periodic");
         cs.lateral = c.value; }},
      {"fill_height_m", [&](const Ctx& c) { cs.fill_height_m = nonneg(c); }},
      {"fill_fraction", [&](const Ctx& c) { cs.fill_fraction = positive(c); if (cs.fill_fraction >= 0.38) c.fail("must be below 0.38 (random sequential addition jams)"); }},
      {"kn_n_m", [&](const Ctx& c) { cs.kn_auto = c.value == "auto"; if (!cs.kn_auto) cs.kn_n_m = positive(c); }},
      {"kn_static_ratio", [&](const Ctx& c) { cs.kn_static_ratio = positive(c); }},
      {"kn_impact_n_m", [&](const Ctx& c) { cs.kn_impact_n_m = positive(c); }},
      {"wall_stiffness_ratio", [&](const Ctx& c) { cs.wall_stiffness_ratio = positive(c); }},
      {"restitution", [&](const Ctx& c) { cs.restitution = nonneg(c); if (cs.restitution >= 1) c.fail("must be in [0, 1)"); }},
      {"friction", [&](const Ctx& c) { cs.friction = nonneg(c); }},
      {"tangential_stiffness_ratio", [&](const Ctx& c) { cs.tangential_stiffness_ratio = positive(c); if (cs.tangential_stiffness_ratio > 1) c.fail("must be <= 1 (the step is set by the normal stiffness)"); }},
      {"dashpot_tension", [&](const Ctx& c) { cs.dashpot_tension = boolean(c); }},
      {"implicit_dashpot", [&](const Ctx& c) { cs.implicit_dashpot = boolean(c); }},
      {"gravity_m_s2", [&](const Ctx& c) { cs.gravity_m_s2 = nonneg(c); }},
      {"drag_time_s", [&](const Ctx& c) { cs.drag_time_s = nonneg(c); }},
      {"dt_fraction", [&](const Ctx& c) { cs.dt_fraction = positive(c); if (cs.dt_fraction > 0.5) c.fail("must be <= 0.5 (unstable beyond)"); }},
      {"dt_s", [&](const Ctx& c) { cs.dt_s = positive(c); }},
      {"max_overlap_fraction", [&](const Ctx& c) { cs.max_overlap_fraction = positive(c); }},
      {"list_skin", [&](const Ctx& c) { cs.list_skin = positive(c); if (cs.list_skin > 2) c.fail("must be <= 2 (the template's cell query reaches 4 sphere radii)"); }},
      {"number_by_x", [&](const Ctx& c) { cs.number_by_x = boolean(c); }},
      {"inertia_scale", [&](const Ctx& c) { cs.inertia_scale = positive(c); if (cs.inertia_scale < 1) c.fail("must be >= 1 (it scales the inertia up to lengthen the step)"); }},
      {"free_flight_steps", [&](const Ctx& c) { cs.free_flight_steps = integer(c, 1); if (cs.free_flight_steps > 4096) c.fail("must be <= 4096"); }},
      {"sleep", [&](const Ctx& c) { cs.sleep = boolean(c); }},
      {"sleep_speed_m_s", [&](const Ctx& c) { cs.sleep_speed_auto = c.value == "auto"; if (!cs.sleep_speed_auto) cs.sleep_speed_m_s = positive(c); }},
      {"sleep_force_fraction", [&](const Ctx& c) { cs.sleep_force_fraction = positive(c); }},
      {"sleep_steps", [&](const Ctx& c) { cs.sleep_steps = integer(c, 1); }},
      {"wake_speed_m_s", [&](const Ctx& c) { cs.wake_speed_auto = c.value == "auto"; if (!cs.wake_speed_auto) cs.wake_speed_m_s = positive(c); }},
      {"max_time_s", [&](const Ctx& c) { cs.max_time_auto = c.value == "auto"; if (!cs.max_time_auto) cs.max_time_s = positive(c); }},
      {"stop_scope", [&](const Ctx& c) {
         if (c.value != "all" && c.value != "omega") c.fail("must be all or omega");
         cs.stop_scope = c.value; }},
      {"stop_margin_d", [&](const Ctx& c) { cs.stop_margin_d = nonneg(c); }},
      {"omega_m", [&](const Ctx& c) { cs.omega_m = numbers<6>(c); cs.omega_scaled = false; }},
      {"omega_d", [&](const Ctx& c) { cs.omega_m = numbers<6>(c); cs.omega_scaled = true; }},
      {"profile", [&](const Ctx& c) { cs.profile = boolean(c); }},
      {"output_prefix", [&](const Ctx& c) { cs.output_prefix = c.value; }},
      {"checkpoint_wall_s", [&](const Ctx& c) { cs.checkpoint_wall_s = positive(c); }},
      {"vtk", [&](const Ctx& c) { cs.vtk = boolean(c); }},
      {"progress_wall_s", [&](const Ctx& c) { cs.progress_wall_s = positive(c); }},
      {"trace_every_s", [&](const Ctx& c) { cs.trace_every_auto = c.value == "auto"; if (!cs.trace_every_auto) cs.trace_every_s = nonneg(c); }},
      {"fluid", [&](const Ctx& c) {
         static const std::set<std::string> ok = {"none", "glycerol", "glycerol_water", "water", "air", "custom", "groups"};
         if (!ok.count(c.value)) c.fail("unknown fluid (none, glycerol, glycerol_water, water, air, custom, groups)");
         cs.fluid = c.value; }},
      {"fluid_density_kg_m3", [&](const Ctx& c) { cs.fluid_density_kg_m3 = positive(c); }},
      {"fluid_viscosity_pa_s", [&](const Ctx& c) { cs.fluid_viscosity_pa_s = positive(c); }},
      {"stokes_number", [&](const Ctx& c) { cs.stokes_number = positive(c); }},
      {"density_ratio", [&](const Ctx& c) { cs.density_ratio = positive(c); if (cs.density_ratio >= 1) c.fail("must be < 1 (rho_f / rho_s: the grains must sink)"); }},
      {"added_mass_coefficient", [&](const Ctx& c) { cs.added_mass_coefficient = nonneg(c); }},
      {"drag_law", [&](const Ctx& c) {
         if (c.value != "none" && c.value != "stokes" && c.value != "appendix_a") c.fail("must be none, stokes or appendix_a");
         cs.drag_law = c.value; }},
      {"hindered", [&](const Ctx& c) { cs.hindered = boolean(c); }},
      {"slab_height_d", [&](const Ctx& c) { cs.slab_height_d = positive(c); }},
      {"lubrication", [&](const Ctx& c) {
         if (c.value != "none" && c.value != "legendre") c.fail("must be none or legendre");
         cs.lubrication = c.value; }},
      {"wall_friction", [&](const Ctx& c) { cs.wall_friction = nonneg(c); }},
      {"rolling_friction", [&](const Ctx& c) { cs.rolling_friction = nonneg(c); }},
      {"release", [&](const Ctx& c) {
         if (c.value != "rest" && c.value != "terminal" && c.value != "free_fall") c.fail("must be rest, terminal or free_fall");
         cs.release = c.value; }},
      {"release_drop_m", [&](const Ctx& c) { cs.release_drop_m = positive(c); }},
  };
}

}  // namespace

std::vector<std::string> case_file_keys() {
  Case c;
  std::vector<std::string> out;
  for (const auto& [k, v] : setters(c)) out.push_back(k);
  return out;
}

Case parse_case(const std::string& text, const std::string& name) {
  Case cs;
  const std::map<std::string, Setter> keys = setters(cs);
  std::set<std::string> seen;
  std::map<std::string, int> key_line;  // for errors found after the whole file is read
  int line = 0;                         // the last line read (errors about the whole file)
  for (const Ctx& c : kv::read_fields(text, name)) {
    line = c.line;
    const auto it = keys.find(c.key);
    if (it == keys.end()) c.fail("unknown key");
    seen.insert(c.key);
    key_line[c.key] = c.line;
    it->second(c);
    cs.echo.emplace_back(c.key, c.value);
  }
  line = std::max(line, static_cast<int>(std::count(text.begin(), text.end(), '\n')));
  // Required: what the case is about has no sensible default.
  {
    std::vector<std::string> required = {"shape", "n_grains", "domain_m"};
    if (cs.shape == "dendrite") required.push_back("theta_deg");
    if (cs.shape == "globular") required.push_back("xi");
    if (cs.shape == "spheroid") required.push_back("aspect");
    if (cs.shape == "file") required.push_back("sphere_file");
    std::string missing;
    for (const auto& k : required)
      if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + k;
    if (!missing.empty())
      throw std::runtime_error(name + ": missing required key(s): " + missing + " (docs/dem_case_format.md)");
  }
  Ctx whole{name, line, "shape", cs.shape};
  if (cs.shape == "dendrite" && cs.n_spheres < 6) {
    Ctx w{name, key_line.count("n_spheres") ? key_line["n_spheres"] : line, "n_spheres", std::to_string(cs.n_spheres)};
    w.fail("a dendrite needs at least 6 contact spheres (one per arm)");
  }
  for (const auto& [k, v] : cs.echo)
    if (k == "sphere_inset" && cs.shape != "dendrite") {
      Ctx w{name, key_line[k], k, v};
      w.fail("applies to shape = dendrite only (the other shapes' spheres are the shape itself)");
    }
  if (cs.stop_scope == "omega" && !cs.sleep) {
    Ctx w{name, key_line["stop_scope"], "stop_scope", cs.stop_scope};
    w.fail("needs sleep = true (the region's rest is decided by its grains sleeping)");
  }
  if (cs.omega_scaled)
    for (double& v : cs.omega_m) v *= cs.d_env_m;
  // The liquid: which keys go with which fluid, and the liquid-free model's background drag.
  auto given = [&](const char* k) { return key_line.count(k) > 0; };
  auto at = [&](const char* k) {
    const auto it = std::find_if(cs.echo.begin(), cs.echo.end(), [&](const auto& e) { return e.first == k; });
    return Ctx{name, key_line[k], k, it == cs.echo.end() ? "" : it->second};
  };
  if (cs.fluid == "none") {
    for (const char* k : {"fluid_density_kg_m3", "fluid_viscosity_pa_s", "stokes_number", "density_ratio", "added_mass_coefficient",
                          "drag_law", "hindered", "slab_height_d", "lubrication"})
      if (given(k)) at(k).fail("applies only with a liquid (set fluid)");
    if (cs.release == "terminal") at("release").fail("needs a liquid (set fluid): the settling speed is the liquid's");
  } else {
    if (given("drag_time_s") && cs.drag_time_s > 0)
      at("drag_time_s").fail("is the liquid-free model's background drag; with fluid set the liquid's drag applies");
    cs.drag_time_s = 0;
    const bool custom = cs.fluid == "custom", groups = cs.fluid == "groups";
    for (const char* k : {"fluid_density_kg_m3", "fluid_viscosity_pa_s"})
      if (given(k) != custom) {
        Ctx w = given(k) ? at(k) : Ctx{name, line, "fluid", cs.fluid};
        w.fail(custom ? std::string("fluid = custom needs ") + k : std::string("applies only with fluid = custom"));
      }
    for (const char* k : {"stokes_number", "density_ratio"})
      if (given(k) != groups) {
        Ctx w = given(k) ? at(k) : Ctx{name, line, "fluid", cs.fluid};
        w.fail(groups ? std::string("fluid = groups needs ") + k : std::string("applies only with fluid = groups"));
      }
    if (custom && !(cs.fluid_density_kg_m3 < cs.density_kg_m3))
      at("fluid_density_kg_m3").fail("must be below density_kg_m3 (the grains must sink)");
    if (!groups && !custom) {
      try {
        const auto f = fluid_preset(cs.fluid);
        if (!(f.density_kg_m3 < cs.density_kg_m3)) at("fluid").fail("is denser than the grains (density_kg_m3)");
      } catch (const std::invalid_argument& e) {
        at("fluid").fail(e.what());
      }
    }
    try {
      resolve_liquid(cs);
    } catch (const std::invalid_argument& e) {
      at(groups ? "stokes_number" : "fluid").fail(e.what());
    }
  }
  if (given("release_drop_m") && cs.release != "free_fall") at("release_drop_m").fail("applies only with release = free_fall");
  resolve_auto(cs, given, at);
  const auto& o = cs.omega_m;
  if (!(o[0] < o[1] && o[2] < o[3] && o[4] < o[5])) {
    Ctx w{name, line, "omega", ""};
    w.fail("region must have x0 < x1, y0 < y1, z0 < z1");
  }
  // A given Omega lies in the domain laterally; a relative 1e-5 over is the rounding of a width
  // given in diameters (14.1421 d), which the measurement clips.
  const double tol = 1e-5 * std::max(cs.domain_m[0], cs.domain_m[1]);
  const bool omega_given = key_line.count("omega_d") || key_line.count("omega_m");
  if (omega_given && (o[0] < -tol || o[1] > cs.domain_m[0] + tol || o[2] < -tol || o[3] > cs.domain_m[1] + tol)) {
    const std::string k = key_line.count("omega_d") ? "omega_d" : "omega_m";
    char msg[240];
    std::snprintf(msg, sizeof msg, "reaches outside the domain in x or y (x %.9g to %.9g m, y %.9g to %.9g m; domain_m %.9g x %.9g m)",
                  o[0], o[1], o[2], o[3], cs.domain_m[0], cs.domain_m[1]);
    Ctx w{name, key_line[k], k, ""};
    w.fail(msg);
  }
  return cs;
}

Case read_case(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open case file");
  std::ostringstream buf;
  buf << in.rdbuf();
  Case c = parse_case(buf.str(), path);
  if (c.output_prefix.empty()) {
    const auto dot = path.rfind('.');
    const auto slash = path.rfind('/');
    c.output_prefix = (dot != std::string::npos && (slash == std::string::npos || dot > slash)) ? path.substr(0, dot) : path;
  }
  return c;
}

bool has_liquid(const Case& c) { return c.fluid != "none"; }

namespace {

bool output_only(const std::string& k) {
  // Output-only keys do not change the trajectory, so they do not invalidate a checkpoint.
  return k == "output_prefix" || k == "checkpoint_wall_s" || k == "vtk" || k == "progress_wall_s" || k == "trace_every_s";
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
      {"shape", c.shape}, {"theta_deg", fmt(c.theta_deg)}, {"n_spheres", std::to_string(c.n_spheres)},
      {"sphere_inset", c.sphere_inset_volume ? "volume" : fmt(c.sphere_inset)}, {"xi", fmt(c.xi)}, {"aspect", fmt(c.aspect)},
      {"sphere_file", c.sphere_file}, {"d_env_m", fmt(c.d_env_m)}, {"density_kg_m3", fmt(c.density_kg_m3)},
      {"n_grains", std::to_string(c.n_grains)}, {"domain_m", arr(c.domain_m)}, {"lateral", c.lateral}, {"seed", std::to_string(c.seed)},
      {"fill_height_m", fmt(c.fill_height_m)}, {"kn_n_m", fmt(c.kn_n_m)}, {"wall_stiffness_ratio", fmt(c.wall_stiffness_ratio)},
      {"restitution", fmt(c.restitution)}, {"friction", fmt(c.friction)},
      {"tangential_stiffness_ratio", fmt(c.tangential_stiffness_ratio)}, {"dashpot_tension", b(c.dashpot_tension)},
      {"implicit_dashpot", b(c.implicit_dashpot)},
      {"gravity_m_s2", fmt(c.gravity_m_s2)}, {"drag_time_s", fmt(c.drag_time_s)}, {"dt_fraction", fmt(c.dt_fraction)},
      {"dt_s", fmt(c.dt_s)}, {"max_overlap_fraction", fmt(c.max_overlap_fraction)}, {"list_skin", fmt(c.list_skin)},
      {"free_flight_steps", std::to_string(c.free_flight_steps)}, {"number_by_x", b(c.number_by_x)},
      {"inertia_scale", fmt(c.inertia_scale)},
      {"sleep", b(c.sleep)}, {"sleep_speed_m_s", fmt(c.sleep_speed_m_s)}, {"sleep_force_fraction", fmt(c.sleep_force_fraction)},
      {"sleep_steps", std::to_string(c.sleep_steps)}, {"wake_speed_m_s", fmt(c.wake_speed_m_s)}, {"max_time_s", fmt(c.max_time_s)},
      {"stop_scope", c.stop_scope}, {"stop_margin_d", fmt(c.stop_margin_d)}, {"omega_m", arr(c.omega_m)},
      {"profile", b(c.profile)}, {"output_prefix", c.output_prefix}, {"checkpoint_wall_s", fmt(c.checkpoint_wall_s)},
      {"vtk", b(c.vtk)}, {"progress_wall_s", fmt(c.progress_wall_s)}, {"trace_every_s", fmt(c.trace_every_s)},
      {"fluid", c.fluid}, {"fluid_density_kg_m3", fmt(c.fluid_density_kg_m3)}, {"fluid_viscosity_pa_s", fmt(c.fluid_viscosity_pa_s)},
      {"stokes_number", fmt(c.stokes_number)}, {"density_ratio", fmt(c.density_ratio)},
      {"added_mass_coefficient", fmt(c.added_mass_coefficient)}, {"drag_law", c.drag_law}, {"hindered", b(c.hindered)},
      {"slab_height_d", fmt(c.slab_height_d)}, {"lubrication", c.lubrication}, {"wall_friction", fmt(c.wall_friction)},
      {"rolling_friction", fmt(c.rolling_friction)}, {"release", c.release}, {"release_drop_m", fmt(c.release_drop_m)},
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
         (k == "implicit_dashpot" && v == "false");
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
