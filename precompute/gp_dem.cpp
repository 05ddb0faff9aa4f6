// SPDX-License-Identifier: BSD-3-Clause
// gp_dem: run one DEM packing case (docs/dem_case_format.md).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

#include "dem/case_file.hpp"
#include "dem/grain.hpp"
#include "dem/measure.hpp"
#include "dem/run.hpp"
#include "dem/system.hpp"

namespace {
const char* kHelp =
    "usage: gp_dem run CASE_FILE [--out PREFIX]    settle grains, measure g by Voronoi, write PREFIX.result.json\n"
    "       gp_dem shape CASE_FILE                 print the grain template (spheres, chi, inertia)\n"
    "       gp_dem lammps-data CASE_FILE OUT       the initial state as a LAMMPS data file (atom_style sphere,\n"
    "                                              with a Molecules column for clumps: shared/peers/lammps decks)\n"
    "       gp_dem measure CASE_FILE DUMP|CKPT [--omega-d X0 X1 Y0 Y1 Z0 Z1]\n"
    "                                              g in Omega of a LAMMPS dump (columns id mol|type ... x y z),\n"
    "                                              grain centres = molecule centroids; or of a run's checkpoint\n"
    "                                              (PREFIX.final.ckpt: the final state), in another Omega if given\n"
    "A killed run resumes from PREFIX.ckpt when started again with the same case.\n";
}

int main(int argc, char** argv) {
  if (argc < 3 || !std::strcmp(argv[1], "--help")) {
    std::fputs(kHelp, argc < 3 && !(argc == 2 && !std::strcmp(argv[1], "--help")) ? stderr : stdout);
    return argc < 3 && !(argc == 2 && !std::strcmp(argv[1], "--help")) ? 2 : 0;
  }
  try {
    const std::string cmd = argv[1];
    grainpack::dem::Case c = grainpack::dem::read_case(argv[2]);
    if (cmd == "lammps-data" || cmd == "measure") {
      // measure: Omega may be given anew (the stored state is kept; only the region changes).
      if (cmd == "measure" && argc == 11 && !std::strcmp(argv[4], "--omega-d")) {
        for (int k = 0; k < 6; ++k) {
          char* end = nullptr;
          c.omega_m[k] = std::strtod(argv[5 + k], &end) * c.d_env_m;
          if (end == argv[5 + k] || *end) throw std::runtime_error(std::string("--omega-d: not a number: ") + argv[5 + k]);
        }
        if (!(c.omega_m[0] < c.omega_m[1] && c.omega_m[2] < c.omega_m[3] && c.omega_m[4] < c.omega_m[5]))
          throw std::runtime_error("--omega-d: need x0 < x1, y0 < y1, z0 < z1");
      } else if (argc != 4) {
        throw std::runtime_error(cmd + " needs CASE_FILE and a file name (measure: then optionally --omega-d x0 x1 y0 y1 z0 z1)");
      }
      auto t = grainpack::dem::make_template(c);
      if (cmd == "lammps-data") {
        grainpack::dem::System sys(c, t);
        sys.initialise();
        std::ofstream o(argv[3]);
        if (!o) throw std::runtime_error(std::string(argv[3]) + ": cannot write");
        const std::size_t ns = t.spheres.size();
        const bool clump = ns > 1;
        o.precision(12);
        o << "LAMMPS data file from gp_dem lammps-data " << argv[2] << "\n\n" << sys.bodies().size() * ns << " atoms\n1 atom types\n\n";
        o << "0 " << c.domain_m[0] << " xlo xhi\n0 " << c.domain_m[1] << " ylo yhi\n0 " << c.domain_m[2] << " zlo zhi\n\nAtoms # sphere\n\n";
        std::vector<Eigen::Vector3d> p;
        // Sphere density such that each clump's sphere masses sum to the envelope mass (LAMMPS
        // rigid bodies take mass from their atoms; the inertia then differs from ours).
        double vs = 0;
        for (const auto& s : t.spheres) vs += 4.0 / 3.0 * 3.14159265358979 * s.radius * s.radius * s.radius;
        const double rho = c.density_kg_m3 * t.volume / vs;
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
        std::printf("wrote %s: %zu grains x %zu spheres\n", argv[3], sys.bodies().size(), ns);
        return 0;
      }
      std::ifstream in(argv[3]);
      if (!in) throw std::runtime_error(std::string(argv[3]) + ": cannot open");
      if (grainpack::dem::System::is_checkpoint(argv[3])) {
        // measure a checkpoint of a run of this case (a run still going, or stopped early)
        grainpack::dem::System sys(c, t);
        sys.load(argv[3]);
        const auto centres = grainpack::dem::centres_of(sys);
        const auto r = grainpack::dem::packing_in_box(centres, t.volume, c.domain_m, c.omega_m, static_cast<unsigned>(c.seed));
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
      if (cx < 0 || cy < 0 || cz < 0) throw std::runtime_error(std::string(argv[3]) + ": dump lacks x y z columns");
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
      const auto r = grainpack::dem::packing_in_box(centres, t.volume, c.domain_m, c.omega_m);
      std::printf("grains=%zu g_omega=%.4f se=%.4f cells=%d\n", centres.size(), r.g, r.g_se, r.n_cells);
      return 0;
    }
    for (int i = 3; i < argc; ++i) {
      if (!std::strcmp(argv[i], "--out") && i + 1 < argc) c.output_prefix = argv[++i];
      else throw std::runtime_error(std::string("unknown option ") + argv[i]);
    }
    if (cmd == "run") {
      grainpack::dem::run_case(c);
      return 0;
    }
    if (cmd == "shape") {
      const auto t = grainpack::dem::make_template(c);
      std::printf("%s\nspheres=%zu sphere_radius_max=%.6g m bounding_radius=%.6g m\nvolume=%.6g m3 d_env=%.6g m l_env=%.6g m chi=%.6f psi=%.6f\ninertia/mass=%.6g %.6g %.6g m2\n",
                  t.description.c_str(), t.spheres.size(), t.max_sphere_radius, t.bounding_radius, t.volume, t.d_env,
                  t.l_env, t.chi, t.psi, t.inertia_per_mass.x(), t.inertia_per_mass.y(), t.inertia_per_mass.z());
      if (c.shape == "dendrite") {
        // How far the contact shape differs from the envelope whose volume enters g (Eq. 10).
        const double theta = c.theta_deg * std::numbers::pi / 180;
        const double r = t.max_sphere_radius, protrusion = (1 - t.sphere_inset) * r;
        const auto gv = grainpack::dem::dendrite_grown_volume(theta, protrusion / t.d_env, 2000000);
        const auto cv = grainpack::dem::dendrite_contact_volume(theta, c.n_spheres, t.sphere_inset);
        std::printf("arm_reach=%.6g m (envelope %.6g m) sphere_inset=%.6f protrusion=%.6g m grown_volume/envelope=%.4f +- %.4f "
                    "contact_volume/envelope=%.4f +- %.4f\n",
                    t.bounding_radius, t.l_env / 2, t.sphere_inset, protrusion, gv.ratio, gv.se, cv.ratio, cv.se);
      }
      return 0;
    }
    throw std::runtime_error("unknown command '" + cmd + "' (run, shape)");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gp_dem: %s\n", e.what());
    return 1;
  }
}
