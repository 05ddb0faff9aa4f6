// SPDX-License-Identifier: BSD-3-Clause
// gp_dem: run one DEM packing case (docs/dem_case_format.md). Command line by CLI11.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dem/case_file.hpp"
#include "dem/grain.hpp"
#include "dem/liquid.hpp"
#include "dem/measure.hpp"
#include "dem/run.hpp"
#include "dem/run_rules.hpp"
#include "dem/system.hpp"
#include "file_io.hpp"

namespace {

using grainpack::dem::Case;

void cmd_shape(const Case& c) {
  const auto t = grainpack::dem::make_template(c);
  std::printf("%s\nspheres=%zu sphere_radius_max=%.6g m bounding_radius=%.6g m\nvolume=%.6g m3 d_env=%.6g m l_env=%.6g m chi=%.6f psi=%.6f\ninertia/mass=%.6g %.6g %.6g m2\n",
              t.description.c_str(), t.spheres.size(), t.max_sphere_radius, t.bounding_radius, t.volume, t.d_env,
              t.l_env, t.chi, t.psi, t.inertia_per_mass.x(), t.inertia_per_mass.y(), t.inertia_per_mass.z());
  if (c.grain.shape == grainpack::dem::Shape::dendrite) {
    // How far the contact shape differs from the envelope whose volume enters g (Eq. 10).
    const double theta = c.grain.theta_deg * std::numbers::pi / 180;
    const double r = t.max_sphere_radius, protrusion = (1 - t.sphere_inset) * r;
    const auto g_node = grainpack::dem::dendrite_grown_volume(theta, protrusion / t.d_env, 2000000);
    const auto cv = grainpack::dem::dendrite_contact_volume(theta, c.grain.n_spheres, t.sphere_inset);
    std::printf("arm_reach=%.6g m (envelope %.6g m) sphere_inset=%.6f protrusion=%.6g m grown_volume/envelope=%.4f +- %.4f "
                "contact_volume/envelope=%.4f +- %.4f\n",
                t.bounding_radius, t.l_env / 2, t.sphere_inset, protrusion, g_node.ratio, g_node.se, cv.ratio, cv.se);
  }
}

// The case's dimensionless groups and the fluid they resolve to, as key = value lines (what a
// sweep generator needs to scale a case's numerical inputs to its Stokes number).
void cmd_groups(const Case& c) {
  if (!grainpack::dem::has_liquid(c)) throw std::runtime_error("the case has no liquid (fluid = none): no groups");
  const auto& gr = c.groups;
  const double volume = std::numbers::pi / 6 * c.grain.d_env_m * c.grain.d_env_m * c.grain.d_env_m;  // envelope, m3
  std::printf("stokes_number = %.10g\ndensity_ratio = %.10g\nreynolds = %.10g\nv_sed_m_s = %.10g\nv_sed_from = %s\n"
              "fluid_density_kg_m3 = %.10g\nfluid_viscosity_pa_s = %.10g\nbuoyant_weight_n = %.10g\n",
              gr.stokes, gr.density_ratio, gr.re, gr.v_sed, gr.free_fall ? "free_fall" : "settling", c.liquid.fluid_density_kg_m3,
              c.liquid.fluid_viscosity_pa_s, (c.grain.density_kg_m3 - c.liquid.fluid_density_kg_m3) * volume * c.integration.gravity_m_s2);
}

void cmd_lammps_data(const Case& c, const std::string& case_path, const std::string& out) {
  auto t = grainpack::dem::make_template(c);
  grainpack::dem::System sys(c, t);
  sys.initialise();
  std::ostringstream o;  // written whole at the end, or not at all
  const std::size_t ns = t.spheres.size();
  const bool clump = ns > 1;
  o.precision(12);
  o << "LAMMPS data file from gp_dem lammps-data " << case_path << "\n\n" << sys.bodies().size() * ns << " atoms\n1 atom types\n\n";
  o << "0 " << c.scene.domain_m[0] << " xlo xhi\n0 " << c.scene.domain_m[1] << " ylo yhi\n0 " << c.scene.domain_m[2] << " zlo zhi\n\nAtoms # sphere\n\n";
  std::vector<Eigen::Vector3d> p;
  // Sphere density such that each clump's sphere masses sum to the envelope mass (LAMMPS
  // rigid bodies take mass from their atoms; the inertia then differs from ours).
  double vs = 0;
  for (const auto& s : t.spheres) vs += 4.0 / 3.0 * 3.14159265358979 * s.radius * s.radius * s.radius;
  const double rho = c.grain.density_kg_m3 * t.volume / vs;
  long id = 1;
  for (std::size_t g = 0; g < sys.bodies().size(); ++g) {
    sys.sphere_positions(g, p);
    for (std::size_t k = 0; k < ns; ++k)
      o << id++ << " 1 " << 2 * t.spheres[k].radius << ' ' << rho << ' ' << p[k].x() << ' ' << p[k].y() << ' ' << p[k].z() << "\n";
  }
  if (clump) {
    o << "\nMolecules\n\n";
    id = 1;
    for (std::size_t g = 0; g < sys.bodies().size(); ++g)
      for (std::size_t k = 0; k < ns; ++k) o << id++ << ' ' << g + 1 << "\n";
  }
  grainpack::fileio::write_file_atomic<std::runtime_error>(out, o.str());
  std::printf("wrote %s: %zu grains x %zu spheres\n", out.c_str(), sys.bodies().size(), ns);
}

// g in Omega of a run's checkpoint, or of a LAMMPS dump (grain centres = molecule centroids).
int cmd_measure(Case c, const std::string& file, const std::vector<double>& omega_d) {
  if (!omega_d.empty()) {
    // Omega given anew: the stored state is kept, only the region changes.
    for (int k = 0; k < 6; ++k) c.measurement.omega_m[k] = omega_d[k] * c.grain.d_env_m;
    if (!(c.measurement.omega_m[0] < c.measurement.omega_m[1] && c.measurement.omega_m[2] < c.measurement.omega_m[3] && c.measurement.omega_m[4] < c.measurement.omega_m[5]))
      throw std::runtime_error("--omega-d: need x0 < x1, y0 < y1, z0 < z1");
  }
  auto t = grainpack::dem::make_template(c);
  std::ifstream in(file);
  if (!in) throw std::runtime_error(std::string(file) + ": cannot open");
  if (grainpack::dem::System::is_checkpoint(file)) {
    // measure a checkpoint of a run of this case (a run still going, or stopped early)
    grainpack::dem::System sys(c, t);
    sys.load(file);
    const auto centres = grainpack::dem::centres_of(sys);
    const auto r = grainpack::dem::packing_in_box(centres, t.volume, c.scene.domain_m, c.measurement.omega_m, static_cast<unsigned>(c.scene.seed),
                                                  c.scene.lateral == grainpack::dem::Lateral::periodic);
    std::printf("t_sim=%.4f s steps=%lld awake=%d/%zu KE=%.3g J g_omega=%.4f se=%.4f cells=%d\n", sys.stats().time,
                (long long)sys.stats().steps, sys.n_awake(), centres.size(), sys.kinetic_energy(), r.g, r.g_se, r.n_cells);
    return 0;
  }
  // measure: read "ITEM: ATOMS id mol|type radius x y z ..." dump, average per molecule
  std::string line;
  std::vector<std::string> cols;
  while (std::getline(in, line))
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream h(line.substr(11));
      std::string w;
      while (h >> w) cols.push_back(w);
      break;
    }
  auto col = [&](const std::string& n) {
    for (std::size_t k = 0; k < cols.size(); ++k) if (cols[k] == n) return static_cast<int>(k);
    return -1;
  };
  const int cx = col("x"), cy = col("y"), cz = col("z"), cm = col("mol") >= 0 ? col("mol") : col("id");
  if (cx < 0 || cy < 0 || cz < 0) throw std::runtime_error(std::string(file) + ": dump lacks x y z columns");
  std::map<long, std::pair<Eigen::Vector3d, int>> acc;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<double> v;
    double x;
    while (ls >> x) v.push_back(x);
    if (static_cast<int>(v.size()) < static_cast<int>(cols.size())) continue;
    auto& a = acc[static_cast<long>(v[cm])];
    if (a.second == 0) a.first.setZero();
    a.first += Eigen::Vector3d(v[cx], v[cy], v[cz]);
    ++a.second;
  }
  std::vector<Eigen::Vector3d> centres;
  for (auto& [k, a] : acc) centres.push_back(a.first / a.second);
  const auto r = grainpack::dem::packing_in_box(centres, t.volume, c.scene.domain_m, c.measurement.omega_m);
  std::printf("grains=%zu g_omega=%.4f se=%.4f cells=%d\n", centres.size(), r.g, r.g_se, r.n_cells);
  return 0;
}

// One JSON object a line per result: whether its run counts (dem/run_rules.hpp), and its numbers.
int cmd_judge(const std::vector<std::string>& results) {
  for (const auto& path : results) {
    const std::string suffix = ".result.json";
    const bool is_result = path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
    const std::string prefix = is_result ? path.substr(0, path.size() - suffix.size()) : path;
    const grainpack::dem::RunVerdict v = grainpack::dem::judge_run(prefix);
    if (v.state == grainpack::dem::RunState::none) throw std::runtime_error(path + ": no result file with a measured g");
    nlohmann::ordered_json o = {{"result", prefix + suffix}, {"counts", v.state == grainpack::dem::RunState::counts},
                                {"g", v.g}, {"g_se", v.g_se}, {"chi", v.chi}, {"status", v.status}, {"code_version", v.code_version}};
    if (!v.why.empty()) o["why"] = v.why;
    std::printf("%s\n", o.dump().c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gp_dem: rigid clumped-sphere grains settling and packing in a box; packing fraction by Voronoi "
               "tessellation (docs/dem_case_format.md). A killed run resumes from PREFIX.ckpt when started again "
               "with the same case."};
  app.require_subcommand(1);
  std::string case_path, out, file;
  std::vector<double> omega_d;
  auto* run = app.add_subcommand("run", "settle the grains, measure g in Omega, write PREFIX.result.json");
  run->add_option("case", case_path, "case file")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out, "output prefix (default: the case file without its extension)");
  auto* shape = app.add_subcommand("shape", "print the grain template (spheres, chi, inertia, contact volume)");
  shape->add_option("case", case_path, "case file")->required()->check(CLI::ExistingFile);
  auto* groups = app.add_subcommand("groups", "print the case's groups (St by Eq. 9, density ratio, Re, settling "
                                             "speed) and the fluid they resolve to");
  groups->add_option("case", case_path, "case file")->required()->check(CLI::ExistingFile);
  auto* lammps = app.add_subcommand("lammps-data", "the initial state as a LAMMPS data file (atom_style sphere, a "
                                                   "Molecules column for clumps: shared/peers/lammps decks)");
  lammps->add_option("case", case_path, "case file")->required()->check(CLI::ExistingFile);
  lammps->add_option("out", out, "data file to write")->required();
  auto* measure = app.add_subcommand("measure", "g in Omega of a run's checkpoint (PREFIX.ckpt, PREFIX.final.ckpt) or "
                                                "of a LAMMPS dump (columns id mol|type ... x y z)");
  measure->add_option("case", case_path, "case file")->required()->check(CLI::ExistingFile);
  measure->add_option("file", file, "checkpoint or dump")->required()->check(CLI::ExistingFile);
  measure->add_option("--omega-d", omega_d, "another Omega, in d_env: X0 X1 Y0 Y1 Z0 Z1")->expected(6);
  std::vector<std::string> results;
  auto* judge = app.add_subcommand("judge", "whether finished runs count (at rest, or at the time limit with at most 5 % "
                                            "of the grains awake or on a plateau): a JSON line per result; the rule "
                                            "gp_sweep applies, for scripts");
  judge->add_option("results", results, "PREFIX.result.json files (or their prefixes)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    if (*judge) return cmd_judge(results);
    Case c = grainpack::dem::read_case(case_path);
    if (*run) {
      if (!out.empty()) c.measurement.output_prefix = out;
      grainpack::dem::run_case(c);
    } else if (*shape) {
      cmd_shape(c);
    } else if (*groups) {
      cmd_groups(c);
    } else if (*lammps) {
      cmd_lammps_data(c, case_path, out);
    } else {
      return cmd_measure(c, file, omega_d);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gp_dem: %s\n", e.what());
    return 1;
  }
}
