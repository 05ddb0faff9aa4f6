// SPDX-License-Identifier: BSD-3-Clause
// Case driver: progress line, periodic checkpoints, equilibrium check, outputs.
#include "run.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "file_io.hpp"
#include "git_version.h"
#include "liquid.hpp"
#include "resolve.hpp"
#include "system.hpp"
#include "table.hpp"

namespace grainpack::dem {

std::string trace_lines_to_step(const std::string& trace, std::int64_t step) {
  // By the step each line records (its second column), not by its time: the time is printed
  // rounded, so a line of the checkpoint's own step can read later than the checkpoint.
  std::istringstream in(trace);
  std::string line, kept;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double t = 0;
    long long s = -1;
    if (fields >> t >> s && s <= step) kept += line + "\n";
  }
  return kept;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void write_vtk(const System& sys, const std::string& prefix) {
  const auto& bodies = sys.bodies();
  std::ostringstream g;
  g << "# vtk DataFile Version 3.0\ngrainpack grains\nASCII\nDATASET POLYDATA\nPOINTS " << bodies.size() << " double\n";
  for (const auto& b : bodies) g << b.x.x() << ' ' << b.x.y() << ' ' << b.x.z() << '\n';
  g << "POINT_DATA " << bodies.size() << "\nSCALARS asleep int 1\nLOOKUP_TABLE default\n";
  for (const auto& b : bodies) g << b.asleep << '\n';
  const char* axis_name[3] = {"body_x", "body_y", "body_z"};
  for (int a = 0; a < 3; ++a) {
    g << "VECTORS " << axis_name[a] << " double\n";
    for (const auto& b : bodies) {
      const Eigen::Vector3d e = b.q.toRotationMatrix().col(a);
      g << e.x() << ' ' << e.y() << ' ' << e.z() << '\n';
    }
  }
  g << "FIELD quaternion 1\nq_wxyz 4 " << bodies.size() << " double\n";
  for (const auto& b : bodies) g << b.q.w() << ' ' << b.q.x() << ' ' << b.q.y() << ' ' << b.q.z() << '\n';
  detail::write_file_atomic(prefix + ".grains.vtk", g.str());

  const std::size_t ns = sys.grain().spheres.size();
  std::ostringstream s;
  s << "# vtk DataFile Version 3.0\ngrainpack contact spheres\nASCII\nDATASET POLYDATA\nPOINTS " << bodies.size() * ns
    << " double\n";
  std::vector<Eigen::Vector3d> p;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    sys.sphere_positions(k, p);
    for (const auto& q : p) s << q.x() << ' ' << q.y() << ' ' << q.z() << '\n';
  }
  s << "POINT_DATA " << bodies.size() * ns << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < bodies.size(); ++k)
    for (const auto& sp : sys.grain().spheres) s << sp.radius << '\n';
  s << "SCALARS grain int 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < bodies.size(); ++k)
    for (std::size_t j = 0; j < ns; ++j) s << k << '\n';
  detail::write_file_atomic(prefix + ".spheres.vtk", s.str());
}

namespace {
// A hash as the result file writes it: 16 hex digits.
std::string hash_text(std::uint64_t h) {
  char text[32];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}
}  // namespace

std::string case_hash_text(const Case& c) { return hash_text(case_hash(c)); }

namespace {
std::uint64_t final_state_hash(const std::vector<Body>& bodies) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](double x) {
    unsigned char b[sizeof x];
    std::memcpy(b, &x, sizeof x);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  };
  for (const Body& b : bodies) {
    for (int k = 0; k < 3; ++k) add(b.x[k]), add(b.v[k]), add(b.L[k]);
    for (double c : b.q.coeffs()) add(c);
  }
  return h;
}
}  // namespace

void write_result(const Case& c, const RunResult& r, const std::string& path) {
  using json = nlohmann::ordered_json;
  json o;
  // v2: the case hash, and the liquid's "liquid" and "groups" objects.
  // v3: resolved_inputs and code_version; the hash is of the resolved inputs.
  // v4: run.final_state_hash (readers of v2-v3 files find it absent).
  o["format"] = "grainpack-dem-result v4";
  o["case_hash"] = case_hash_text(c);
  o["code_version"] = GRAINPACK_GIT_DESCRIBE;
  o["status"] = r.status;
  o["g_omega"] = r.region.g;
  o["g_omega_bootstrap_se"] = r.region.g_se;
  o["n_cells_omega"] = r.region.n_cells;
  o["omega_m"] = c.measurement.omega_m;
  o["chi"] = r.chi;
  o["psi"] = r.psi;
  o["d_env_m"] = r.d_env;
  o["v_env_m3"] = r.v_env;
  o["n_contact_spheres"] = r.n_spheres;
  if (c.grain.shape == Shape::dendrite) o["sphere_inset"] = r.sphere_inset;
  o["bed_height_m"] = r.bed_height;
  if (has_liquid(c)) {
    // The case in physical units and by its groups (St by Eq. 9 on the case's own grain and fluid).
    const Groups& gr = c.groups;
    o["liquid"] = {{"fluid", to_string(c.liquid.fluid)}, {"fluid_density_kg_m3", c.liquid.fluid_density_kg_m3}, {"fluid_viscosity_pa_s", c.liquid.fluid_viscosity_pa_s},
                   {"drag_law", to_string(c.liquid.drag_law)}, {"hindered", c.liquid.hindered}, {"lubrication", to_string(c.liquid.lubrication)},
                   {"added_mass_coefficient", c.liquid.added_mass_coefficient}, {"release", to_string(c.scene.release)}};
    o["groups"] = {{"stokes_number", gr.stokes}, {"density_ratio", gr.density_ratio}, {"v_sed_m_s", gr.v_sed}, {"reynolds", gr.re},
                   {"v_sed_from", gr.free_fall ? "free fall, Eq. A2" : "settling, Eq. A1"}, {"friction", c.contact.friction},
                   {"wall_friction", c.contact.wall_friction}, {"rolling_friction", c.contact.rolling_friction}, {"restitution_dry", c.contact.restitution},
                   {"chi", r.chi}};
    if (c.integration.inertia_scale != 1) {  // density scaling: the dynamics' own St
      o["groups"]["inertia_scale"] = c.integration.inertia_scale;
      o["groups"]["effective_stokes_number"] = gr.stokes * c.integration.inertia_scale;
    }
  }
  o["run"] = {{"steps", r.steps}, {"sim_time_s", r.sim_time}, {"wall_time_s", r.wall_time}, {"dt_s", r.dt},
              {"max_overlap_fraction", r.max_overlap_frac}, {"max_unbalanced_force_over_weight", r.max_unbalanced},
              {"mean_unbalanced_force_over_weight", r.mean_unbalanced}, {"awake_at_stop", r.awake_at_stop}, {"wakeups", r.wakeups},
              {"list_builds", r.list_builds}, {"overlapping_sphere_pairs_evaluated", r.contact_evals}, {"resumed", r.resumed},
              {"threaded_steps", r.threaded_steps},  // since the last resume
              {"threads", omp_get_max_threads()},
              {"final_state_hash", hash_text(r.final_state_hash)}};
  if (c.integration.free_flight_steps > 1) {
    o["run"]["free_flight_steps"] = c.integration.free_flight_steps;
    o["run"]["flights"] = r.flights;  // grain flights, since the last resume
    o["run"]["flights_cut_short"] = r.flights_cut_short;
    o["run"]["far_pairs_found_touching"] = r.far_pairs_found_touching;
  }
  json profile = json::array();
  for (const auto& p : r.profile) profile.push_back({{"z_lo", p.z_lo}, {"z_hi", p.z_hi}, {"g", p.g}, {"n", p.n_cells}});
  o["profile"] = profile;
  json given = json::object(), resolved = json::object();
  for (const auto& [k, v] : c.echo) given[k] = v;
  for (const auto& [k, v] : resolved_inputs(c)) resolved[k] = v;
  o["inputs"] = given;
  o["resolved_inputs"] = resolved;
  detail::write_file_atomic(path, o.dump(2) + "\n");
}

namespace {
// A result file's JSON; throws naming the file if it is not JSON.
nlohmann::json read_result_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open result file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": not a result file (" + e.what() + ")");
  }
}
}  // namespace

// g(t) trace: one line per trace_every_s of simulated time. On resume the lines written after the
// checkpoint are dropped, so a killed run ends with the same trace as an uninterrupted one.
class Trace {
 public:
  Trace(const Case& c, const System& sys, bool resumed) : c_(c), path_(c.measurement.output_prefix + ".trace.tsv") {
    if (c.measurement.trace_every_s <= 0) return;
    std::string kept = "# t_s step awake kinetic_energy_J g_omega g_omega_se n_cells z_top_m\n";
    if (resumed) {
      std::ifstream in(path_);
      std::ostringstream text;
      text << in.rdbuf();
      kept += trace_lines_to_step(text.str(), sys.stats().steps);
    }
    detail::write_file_atomic(path_, kept);
    next_ = (std::floor(sys.stats().time / c.measurement.trace_every_s + 1e-9) + 1) * c.measurement.trace_every_s;
    if (!resumed) write(sys);
  }
  void maybe_write(const System& sys) {
    if (c_.measurement.trace_every_s <= 0 || sys.stats().time + 1e-12 < next_) return;
    write(sys);
    next_ += c_.measurement.trace_every_s;
  }

 private:
  void write(const System& sys) {
    const auto centres = centres_of(sys);
    double z_top = 0;
    for (const auto& x : centres) z_top = std::max(z_top, x.z());
    const auto r = packing_in_box(centres, sys.grain().volume, c_.scene.domain_m, c_.measurement.omega_m, static_cast<unsigned>(c_.scene.seed),
                                  c_.scene.lateral == Lateral::periodic);
    char line[256];
    std::snprintf(line, sizeof line, "%.6f %lld %d %.6g %.6f %.6f %d %.6g\n", sys.stats().time, (long long)sys.stats().steps,
                  sys.n_awake(), sys.kinetic_energy(), r.g, r.g_se, r.n_cells, z_top);
    fileio::append_to_file<std::runtime_error>(path_, line);  // whole lines only, or an error
  }
  const Case& c_;
  std::string path_;
  double next_ = 0;
};

}  // namespace

std::vector<Eigen::Vector3d> centres_of(const System& sys) {
  std::vector<Eigen::Vector3d> c;
  c.reserve(sys.bodies().size());
  for (const auto& b : sys.bodies()) c.push_back(b.x);
  return c;
}

double stop_height(const Case& c) { return c.measurement.omega_m[5] + c.stopping.stop_margin_d * c.grain.d_env_m; }

// Nothing is still falling in (a slower grain could not wake a sleeper it hits); what goes on
// above is creep.
bool region_settled(const System& sys, double z_stop) {
  const double v2 = sys.config().stopping.wake_speed_m_s * sys.config().stopping.wake_speed_m_s;
  for (const Body& b : sys.bodies())
    if (!b.asleep && (b.x.z() < z_stop || b.v.squaredNorm() > v2)) return false;
  return true;
}

GrainTemplate make_template(const Case& c) {
  const double d = c.grain.d_env_m;
  if (c.grain.shape == Shape::dendrite) {
    const double theta = c.grain.theta_deg * std::numbers::pi / 180;
    return make_dendrite(theta, d, c.grain.n_spheres, c.grain.sphere_inset_volume ? matched_dendrite_inset(theta, c.grain.n_spheres) : c.grain.sphere_inset);
  }
  if (c.grain.shape == Shape::globular) return make_globular(c.grain.xi, d);
  if (c.grain.shape == Shape::sphere) return make_sphere(d);
  if (c.grain.shape == Shape::spheroid) return make_spheroid(c.grain.aspect, d, c.grain.n_spheres);
  return make_from_file(c.grain.sphere_file, d);
}

namespace {
// g, its error, chi and the status of a parsed result; false if it measured nothing.
bool result_g(const nlohmann::json& j, double& g, double& g_se, double& chi, std::string& status) {
  status = j.value("status", "");
  // A result whose region held no grain measured nothing (older files could say g = 0).
  if (j.value("n_cells_omega", 1) < 1) return false;
  // (a NaN is written as null)
  auto num = [&](const char* k) { return j.contains(k) && j[k].is_number() ? j[k].get<double>() : NAN; };
  g = num("g_omega");
  g_se = num("g_omega_bootstrap_se");
  chi = num("chi");
  return std::isfinite(g) && std::isfinite(chi);
}
}  // namespace

bool read_result_g(const std::string& path, double& g, double& g_se, double& chi, std::string& status, double* awake_fraction,
                   std::string* code_version, double* core_s) {
  if (!std::filesystem::exists(path)) return false;
  const nlohmann::json j = read_result_json(path);
  if (code_version) *code_version = j.value("code_version", "");
  if (core_s && j.contains("run")) *core_s = j["run"].value("wall_time_s", 0.0) * j["run"].value("threads", 1);
  if (awake_fraction) {
    // grains still moving at the stop over all grains (0 when the file does not say)
    const int awake = j.contains("run") ? j["run"].value("awake_at_stop", 0) : 0;
    const auto& in = j.contains("resolved_inputs") ? j["resolved_inputs"] : j.value("inputs", nlohmann::json::object());
    const std::string n = in.contains("n_grains") && in["n_grains"].is_string() ? in["n_grains"].get<std::string>() : "0";
    const double n_grains = std::atof(n.c_str());
    *awake_fraction = n_grains > 0 ? awake / n_grains : 0;
  }
  return result_g(j, g, g_se, chi, status);
}

namespace {

// A finished result, reused only for the case it was computed for (one read of the file: its
// case hash, "" if written before v2, then its numbers).
RunResult finished_result(const Case& c, const std::string& result_path, bool quiet) {
  RunResult r;
  const nlohmann::json j = read_result_json(result_path);
  const std::string want = case_hash_text(c), have = j.value("case_hash", "");
  if (have != want && have != hash_text(legacy_case_hash(c)))
    throw std::runtime_error(result_path + ": result of " +
                             (have.empty() ? std::string("an older gp_dem without a case hash") : "another case (hash " + have + ")") +
                             ", not of this case (hash " + want + "): delete it to rerun");
  std::string st;
  if (!result_g(j, r.region.g, r.region.g_se, r.chi, st)) throw std::runtime_error(result_path + ": unreadable result file (delete it to rerun)");
  r.status = st;
  // Same case, another build: chaotic runs need not agree bit for bit, so say which made it.
  const std::string made_by = j.value("code_version", "");
  if (made_by != GRAINPACK_GIT_DESCRIBE)
    std::fprintf(stderr, "%s: reused, made by code version %s, not by this build (%s); delete it to rerun with this one\n",
                 result_path.c_str(), made_by.empty() ? "(not recorded)" : made_by.c_str(), GRAINPACK_GIT_DESCRIBE);
  else if (!quiet) std::fprintf(stderr, "%s: already done (g = %.4f)\n", result_path.c_str(), r.region.g);
  return r;
}

// The equilibrium check on every grain in scope (stop_scope = omega: those below z_stop); wakes
// any that is not balanced. Returns how many were not.
int wake_unbalanced(System& sys, const Case& c, double z_stop, bool quiet) {
  const int n = c.scene.n_grains;
  const bool region_scope = c.stopping.stop_scope == StopScope::omega;
  const auto F = sys.unbalanced_forces();
  int woken = 0, woken_all = 0;
  std::vector<std::uint8_t> wake(n, 0);
  for (int g = 0; g < n; ++g)
    if ((!region_scope || sys.bodies()[g].x.z() < z_stop) && F[g].norm() > 2.0 * c.stopping.sleep_force_fraction * sys.buoyant_weight()) {
      wake[g] = 1;
      ++woken;
      // With friction a grain's load depends on how its neighbours came to rest: they settle
      // again together, else each pass rebalances one grain against frozen neighbours.
      if (c.contact.friction > 0)
        for (int b : sys.neighbours(g)) wake[b] = 1;
    }
  for (int g = 0; g < n; ++g)
    if (wake[g]) {
      sys.bodies()[g].asleep = 0;
      sys.bodies()[g].calm_steps = 0;
      ++woken_all;
    }
  if (woken > 0 && !quiet) std::fprintf(stderr, "equilibrium check: woke %d unbalanced grains (%d with their neighbours)\n", woken, woken_all);
  return woken;
}

void print_progress(const System& sys, double elapsed_s, double t_start) {
  // No time-left estimate: neither the share of grains asleep nor a fall time tracks what is
  // left (they read 52-117 s, then 6260 s, then 3 s in a 580 s run). The simulated-time rate
  // and the kinetic energy say how it goes.
  std::fprintf(stderr, "[%6.0f s] t_sim=%.3f s step=%lld awake=%d/%d KE=%.3g J overlap_max=%.2f%% rate=%.3g sim-s/wall-s\n", elapsed_s,
               sys.stats().time, (long long)sys.stats().steps, sys.n_awake(), static_cast<int>(sys.bodies().size()), sys.kinetic_energy(),
               100 * sys.stats().max_overlap_frac, elapsed_s > 0 ? (sys.stats().time - t_start) / elapsed_s : 0.0);
}

// Steps the system to rest (its status then "equilibrium" or "omega_equilibrium") or to the time
// limit ("time_limit"), with traces, checkpoints and progress lines on the way.
std::string settle(System& sys, const Case& c, Trace& trace, Clock::time_point t0, double wall_before, bool quiet) {
  const std::string ckpt = c.measurement.output_prefix + ".ckpt";
  auto last_ckpt = Clock::now(), last_progress = Clock::now();
  const double t_start = sys.stats().time;  // simulated time at this process's start (resumed runs)
  const bool region_scope = c.stopping.stop_scope == StopScope::omega;
  const double z_stop = stop_height(c);
  auto scope_at_rest = [&] { return region_scope ? region_settled(sys, z_stop) : sys.at_rest(); };
  // Without sleeping a failed check wakes no one, and the kinetic energy that passed it stays low:
  // the next check waits sleep_steps steps (checking every step costs a full list build each).
  std::int64_t next_check_step = 0;
  for (;;) {
    // Stop tests, checkpoints and traces only where every grain is at the same time (between
    // free flights' boundaries the fliers are ahead).
    const bool sync = sys.synchronous();
    if (sync && sys.stats().steps >= next_check_step && scope_at_rest()) {
      if (wake_unbalanced(sys, c, z_stop, quiet) == 0) return region_scope ? "omega_equilibrium" : "equilibrium";
      if (!c.stopping.sleep) next_check_step = sys.stats().steps + c.stopping.sleep_steps;
    }
    if (sync && sys.stats().time >= c.stopping.max_time_s) return "time_limit";
    sys.step();
    if (!sys.synchronous()) continue;
    trace.maybe_write(sys);
    if (seconds_since(last_ckpt) > c.measurement.checkpoint_wall_s) {
      sys.set_wall_time(wall_before + seconds_since(t0));
      sys.save(ckpt);
      last_ckpt = Clock::now();
    }
    if (!quiet && seconds_since(last_progress) > c.measurement.progress_wall_s) {
      print_progress(sys, seconds_since(t0), t_start);
      last_progress = Clock::now();
    }
  }
}

// The settled bed measured into r: g in Omega, the profile, the run's statistics.
void measure_run(System& sys, const Case& c, RunResult& r) {
  const auto F = sys.unbalanced_forces();
  const double weight = sys.buoyant_weight();
  double fmax = 0, fsum = 0;
  for (const auto& f : F) {
    fmax = std::max(fmax, f.norm() / weight);
    fsum += f.norm() / weight;
  }
  const GrainTemplate& t = sys.grain();
  const auto centres = centres_of(sys);
  double zmax = 0;
  for (const auto& x : centres) zmax = std::max(zmax, x.z());
  const bool periodic = c.scene.lateral == Lateral::periodic;
  r.region = packing_in_box(centres, t.volume, c.scene.domain_m, c.measurement.omega_m, static_cast<unsigned>(c.scene.seed), periodic);
  // The profile keeps 3 d from side walls; periodic, it spans the whole width.
  if (c.measurement.profile)
    r.profile = packing_profile(centres, t.volume, c.scene.domain_m, periodic ? 0.0 : 3 * c.grain.d_env_m, c.grain.d_env_m, zmax + c.grain.d_env_m, periodic);
  r.chi = t.chi, r.psi = t.psi, r.d_env = t.d_env, r.v_env = t.volume;
  r.n_spheres = static_cast<int>(t.spheres.size());
  r.sphere_inset = t.sphere_inset;
  const Stats& st = sys.stats();
  r.steps = st.steps, r.sim_time = st.time, r.dt = sys.dt(), r.max_overlap_frac = st.max_overlap_frac;
  r.max_unbalanced = fmax, r.mean_unbalanced = fsum / c.scene.n_grains;
  r.wakeups = st.wakeups, r.list_builds = st.list_builds, r.flights = st.flights, r.flights_cut_short = st.flights_cut_short;
  r.far_pairs_found_touching = st.far_pairs_found_touching, r.threaded_steps = st.threaded_steps, r.contact_evals = st.contact_evals;
  r.bed_height = zmax;
  r.awake_at_stop = sys.n_awake();
  r.final_state_hash = final_state_hash(sys.bodies());
}

}  // namespace

RunResult run_case(const Case& c, bool quiet) {
  const std::string result_path = c.measurement.output_prefix + ".result.json";
  const std::string ckpt = c.measurement.output_prefix + ".ckpt";
  if (std::filesystem::exists(result_path)) return finished_result(c, result_path, quiet);
  RunResult r;
  const auto t0 = Clock::now();
  System sys(c, make_template(c));
  if (std::filesystem::exists(ckpt)) {
    sys.load(ckpt);
    r.resumed = true;
    if (!quiet) std::fprintf(stderr, "resumed %s at step %lld (t = %.4f s)\n", ckpt.c_str(), (long long)sys.stats().steps, sys.stats().time);
  } else {
    sys.initialise();
  }
  const double wall_before = sys.stats().wall_s;  // of the processes before this one (resumed)
  Trace trace(c, sys, r.resumed);
  r.status = settle(sys, c, trace, t0, wall_before, quiet);
  measure_run(sys, c, r);
  r.wall_time = wall_before + seconds_since(t0);
  if (c.measurement.vtk) write_vtk(sys, c.measurement.output_prefix);
  // The final state, for measuring other regions later (gp_dem measure CASE PREFIX.final.ckpt).
  sys.set_wall_time(r.wall_time);
  sys.save(c.measurement.output_prefix + ".final.ckpt");
  if (r.region.n_cells == 0) {
    std::filesystem::remove(ckpt);
    throw std::runtime_error(c.measurement.output_prefix + ": Omega (z " + std::to_string(c.measurement.omega_m[4]) + " to " + std::to_string(c.measurement.omega_m[5]) +
                             " m) holds no grain centre at the end of the run (highest centre z = " + std::to_string(r.bed_height) +
                             " m): nothing measured, no result written; move omega or add grains (final state in " +
                             c.measurement.output_prefix + ".final.ckpt)");
  }
  write_result(c, r, result_path);
  std::filesystem::remove(ckpt);
  if (!quiet)
    std::fprintf(stderr, "%s: %s, g_omega = %.4f +- %.4f (%d cells), %lld steps, %.1f s wall\n", result_path.c_str(), r.status.c_str(),
                 r.region.g, r.region.g_se, r.region.n_cells, r.steps, r.wall_time);
  return r;
}

}  // namespace grainpack::dem
