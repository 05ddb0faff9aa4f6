// SPDX-License-Identifier: BSD-3-Clause
// grainpack: command-line access to shape parameters, Stokes numbers, lookups and tables.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <unistd.h>
#include <numbers>
#include <string>

#include "approach.hpp"
#include "cli_args.hpp"
#include "errors.hpp"
#include "geometry.hpp"
#include "grainpack/grainpack.h"
#include "hydro.hpp"
#include "table.hpp"

namespace gd = grainpack::detail;
using grainpack::tools::Args;
using grainpack::tools::UsageError;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const char* kMainHelp = R"(usage: grainpack <command> [options]   (grainpack <command> --help for each)

commands:
  shape      shape parameters psi, chi, eta of dendrite, globular and spheroid envelopes
  inverse    apex angle or xi of the envelope with a given chi
  stokes     settling speed (Appendix A) and Stokes number (Eq. 9) from physical data
  table-ii   the paper's Table II recomputed from Table III and the Sec. IV B particle data
  approach   impact speed of a grain approaching a bed, Eq. (8) integrated with CVODE
  lookup     packing fraction g(chi, St) and its derivatives from a table
  table      info | validate | loo | correlation : inspect, check, leave-one-out test or write table files
  version    library version
)";

void print_shape(const char* family, double param, const gd::ShapeParams& s) {
  std::printf("family=%s param=%.10g psi=%.10f chi=%.10f eta=%.10f\n", family, param, s.psi,
              s.chi, s.eta);
}

int cmd_shape(int argc, char** argv) {
  Args a(argc, argv, 2, {"theta-deg", "xi", "aspect"});
  if (a.help() || a.positional().size() != 1) {
    std::cout << "usage: grainpack shape dendrite --theta-deg DEG\n"
                 "       grainpack shape globular --xi XI        (0 <= XI <= 1)\n"
                 "       grainpack shape spheroid --aspect A     (prolate, A = a/b >= 1)\n"
                 "       grainpack shape sphere\n";
    return a.help() ? 0 : 2;
  }
  const std::string fam = a.positional()[0];
  if (fam == "dendrite") print_shape("dendrite", a.num("theta-deg"), gd::dendrite_shape(a.num("theta-deg") * kDeg));
  else if (fam == "globular") print_shape("globular", a.num("xi"), gd::globular_shape(a.num("xi")));
  else if (fam == "spheroid") print_shape("spheroid", a.num("aspect"), gd::spheroid_shape(a.num("aspect")));
  else if (fam == "sphere") print_shape("sphere", 0, gd::globular_shape(0));
  else throw UsageError("unknown shape family '" + fam + "' (dendrite, globular, spheroid, sphere)");
  return 0;
}

int cmd_inverse(int argc, char** argv) {
  Args a(argc, argv, 2, {"chi"});
  if (a.help() || a.positional().size() != 1) {
    std::cout << "usage: grainpack inverse dendrite --chi CHI   (prints theta in degrees)\n"
                 "       grainpack inverse globular --chi CHI   (prints xi)\n";
    return a.help() ? 0 : 2;
  }
  const std::string fam = a.positional()[0];
  const double chi = a.num("chi");
  if (fam == "dendrite") std::printf("theta_deg=%.10f\n", gd::dendrite_theta_from_chi(chi) / kDeg);
  else if (fam == "globular") std::printf("xi=%.10f\n", gd::globular_xi_from_chi(chi));
  else throw UsageError("unknown shape family '" + fam + "' (dendrite, globular)");
  return 0;
}

int cmd_stokes(int argc, char** argv) {
  Args a(argc, argv, 2, {"rho-s", "rho-f", "mu", "d", "g", "v", "free-fall-height"});
  if (a.help()) {
    std::cout << "usage: grainpack stokes --rho-s KG_M3 --rho-f KG_M3 --mu PA_S --d M [--g M_S2]\n"
                 "                        [--v M_S | --free-fall-height M]\n"
                 "Without --v the speed is the terminal speed of Eq. (A1) (Oseen drag below\n"
                 "Re = 5, Mikhailov-Freire above); --free-fall-height uses Eq. (A2).\n";
    return 0;
  }
  const double rho_s = a.num("rho-s"), mu = a.num("mu"), d = a.num("d"), g = a.num("g", 9.81);
  double v = 0, re = NAN;
  const char* how = "given";
  if (a.has("v")) {
    v = a.num("v");
  } else if (a.has("free-fall-height")) {
    v = gd::free_fall_velocity(g, a.num("free-fall-height"));
    how = "free fall, Eq. (A2)";
  } else {
    const gd::Settling s = gd::settling_velocity(rho_s, a.num("rho-f"), mu, d, g);
    v = s.v;
    re = s.re;
    how = s.re < gd::kReSwitch ? "terminal, Oseen drag" : "terminal, Mikhailov-Freire drag";
  }
  std::printf("v_sed_m_s=%.6g re=%.6g st=%.6g  (%s)\n", v, re, gd::stokes_number(rho_s, d, v, mu), how);
  return 0;
}

int cmd_table_ii(int argc, char** argv) {
  Args a(argc, argv, 2, {});
  if (a.help()) {
    std::cout << "usage: grainpack table-ii\nRecomputes Table II of the paper and prints it beside the published values.\n";
    return 0;
  }
  // Table III (fluids) and Sec. IV B (particles) of the paper.
  struct Fluid { const char* name; double rho, mu; double paper_sphere, paper_dendrite; };
  const Fluid fluids[] = {{"glycerol", 1262, 1.180, 1.2e-3, 5.0e-3},
                          {"glycerol+water", 1201, 50.4e-3, 0.5, 1.7},
                          {"water", 1000, 1.0e-3, 198, 368}};
  struct Particle { const char* name; double rho, d; };
  const Particle parts[] = {{"sphere", 1391, 5.92e-3}, {"dendrite", 1484, 7.70e-3}};
  std::printf("%-9s %-15s %10s %9s %10s %10s %7s\n", "particle", "fluid", "v_sed[m/s]", "Re", "St", "St_paper", "ratio");
  for (const auto& p : parts) {
    for (const auto& f : fluids) {
      const gd::Settling s = gd::settling_velocity(p.rho, f.rho, f.mu, p.d, 9.81);
      const double st = gd::stokes_number(p.rho, p.d, s.v, f.mu);
      const double paper = (&p == &parts[0]) ? f.paper_sphere : f.paper_dendrite;
      std::printf("%-9s %-15s %10.4g %9.4g %10.4g %10.4g %7.3f\n", p.name, f.name, s.v, s.re, st, paper, st / paper);
    }
    const double v = gd::free_fall_velocity(9.81, 0.5);
    std::printf("%-9s %-15s %10.4g %9s %10.4g %10s %7s\n", p.name, "air (h=0.5 m)", v, "-",
                gd::stokes_number(p.rho, p.d, v, 0.018e-3), "o(1e5)", "-");
  }
  return 0;
}

int cmd_approach(int argc, char** argv) {
  Args a(argc, argv, 2, {"st", "gap", "start", "rtol"}, {"sweep"});
  if (a.help()) {
    std::cout << "usage: grainpack approach --st ST [--gap Z] [--start Z0] [--rtol R]\n"
                 "       grainpack approach --sweep [--gap Z]\n"
                 "Impact speed (units of v_sed) at dimensionless gap Z (default 0.01) of a grain\n"
                 "released at Z0 (default 10) with its terminal speed; Eq. (8), CVODE BDF.\n";
    return 0;
  }
  const double gap = a.num("gap", 0.01), start = a.num("start", 10.0), rtol = a.num("rtol", 1e-9);
  std::printf("%12s %14s %14s %14s %8s\n", "St", "impact_speed", "low_St_limit", "high_St_limit", "steps");
  auto one = [&](double st) {
    const auto r = grainpack::tools::approach_impact(st, gap, start, rtol);
    std::printf("%12.4g %14.8f %14.8f %14.8f %8ld\n", st, r.impact_speed,
                grainpack::tools::approach_low_st_limit(gap),
                grainpack::tools::approach_high_st_limit(st, gap, start), r.steps);
  };
  if (a.has("sweep")) {
    for (double e = -4; e <= 4.001; e += 0.5) one(std::pow(10.0, e));
  } else {
    one(a.num("st"));
  }
  return 0;
}

int cmd_lookup(int argc, char** argv) {
  Args a(argc, argv, 2, {"chi", "st", "table", "scheme"}, {"clamp"});
  if (a.help()) {
    std::cout << "usage: grainpack lookup --chi CHI --st ST [--table FILE] [--scheme monotone|bilinear] [--clamp]\n"
                 "Without --table the built-in table is used. Without --clamp a point outside the\n"
                 "table is an error.\n";
    return 0;
  }
  const std::string sch = a.str("scheme", "monotone");
  if (sch != "monotone" && sch != "bilinear") throw UsageError("--scheme must be monotone or bilinear, got '" + sch + "'");
  const gp_scheme scheme = sch == "monotone" ? GP_SCHEME_MONOTONE : GP_SCHEME_BILINEAR;
  const gp_range_policy policy = a.has("clamp") ? GP_RANGE_CLAMP : GP_RANGE_ERROR;
  gp_table* t = nullptr;
  gp_status s;
  char msg[512] = {0};
  if (a.has("table")) s = gp_table_open_file(a.str("table").c_str(), scheme, policy, &t, msg, sizeof msg);
  else s = gp_table_open_builtin(scheme, policy, &t);
  if (s < 0) throw std::runtime_error(msg[0] ? msg : gp_status_string(s));
  const double chi = a.num("chi"), st = a.num("st");
  double g, dchi, dst, gstd = 0;
  int runs = 0;
  s = gp_packing_fraction(t, 1, &chi, &st, &g, &dchi, &dst);
  if (s < 0) {
    double c0, c1, s0, s1;
    gp_table_range(t, &c0, &c1, &s0, &s1);
    gp_table_close(t);
    char buf[400];
    std::snprintf(buf, sizeof buf, "lookup at chi = %g, St = %g: %s (table covers chi in [%g, %g], St in [%g, %g]; --clamp to clamp)",
                  chi, st, gp_status_string(s), c0, c1, s0, s1);
    throw std::runtime_error(buf);
  }
  gp_packing_fraction_std(t, chi, st, &gstd, &runs);
  std::printf("g=%.6f dg_dchi=%.6f dg_dst=%.6g g_std=%.4g min_runs=%d%s\n", g, dchi, dst, gstd, runs,
              s == GP_WARN_CLAMPED ? "  (clamped to the table edge)" : "");
  gp_table_close(t);
  return 0;
}

// g at (chi, log10 St) from the table without chi row `drop_i` (or St column `drop_j`): written to
// a temporary file and opened by the library, so the check runs the code that users run.
double interpolate_without(const gd::TableData& t, std::size_t drop_i, std::size_t drop_j, double chi, double lst,
                           gp_scheme scheme, const std::string& tmp) {
  gd::TableData r = t;
  r.chi.clear();
  r.log10_st.clear();
  r.g.clear();
  r.g_std.clear();
  r.n_runs.clear();
  for (std::size_t i = 0; i < t.n_chi(); ++i)
    if (i != drop_i) r.chi.push_back(t.chi[i]);
  for (std::size_t j = 0; j < t.n_st(); ++j)
    if (j != drop_j) r.log10_st.push_back(t.log10_st[j]);
  for (std::size_t j = 0; j < t.n_st(); ++j)
    for (std::size_t i = 0; i < t.n_chi(); ++i) {
      if (i == drop_i || j == drop_j) continue;
      r.g.push_back(t.g[t.index(i, j)]);
      r.g_std.push_back(t.g_std[t.index(i, j)]);
      r.n_runs.push_back(t.n_runs[t.index(i, j)]);
    }
  r.log10_st_lo = r.log10_st.size() == 1 ? t.log10_st_lo : r.log10_st.front();
  r.log10_st_hi = r.log10_st.size() == 1 ? t.log10_st_hi : r.log10_st.back();
  gd::write_table_file(tmp, r);
  gp_table* h = nullptr;
  char msg[512];
  if (gp_table_open_file(tmp.c_str(), scheme, GP_RANGE_ERROR, &h, msg, sizeof msg) != GP_OK) throw std::runtime_error(msg);
  double g = 0;
  const double st = std::pow(10.0, lst);
  const gp_status s = gp_packing_fraction(h, 1, &chi, &st, &g, nullptr, nullptr);
  gp_table_close(h);
  if (s != GP_OK) throw std::runtime_error("leave-one-out lookup failed: " + std::string(gp_status_string(s)));
  return g;
}

// Leave-one-out at every interior node: the node's chi row (then its St column) is removed, the
// rest interpolated at the node and compared with its DEM mean and replica scatter.
int table_leave_one_out(const std::string& path, gp_scheme scheme) {
  const gd::TableData t = gd::read_table_file(path);
  const std::size_t nc = t.n_chi(), ns = t.n_st(), none = static_cast<std::size_t>(-1);
  const std::string tmp = "/tmp/grainpack_loo_" + std::to_string(::getpid()) + ".csv";
  std::printf("| chi | log10 St | g (DEM) | g_std | n_runs | without chi row: error | without St column: error |\n|---|---|---|---|---|---|---|\n");
  int nodes = 0, over = 0, no_sd = 0;
  double worst = 0;
  for (std::size_t i = 0; i < nc; ++i)
    for (std::size_t j = 0; j < ns; ++j) {
      const bool in_chi = i > 0 && i + 1 < nc && nc > 2, in_st = j > 0 && j + 1 < ns && ns > 2;
      if (!in_chi && !in_st) continue;
      const std::size_t k = t.index(i, j);
      std::string cells[2] = {"–", "–"};
      for (int axis = 0; axis < 2; ++axis) {
        if (!(axis == 0 ? in_chi : in_st)) continue;
        const double e = interpolate_without(t, axis == 0 ? i : none, axis == 0 ? none : j, t.chi[i], t.log10_st[j], scheme, tmp) - t.g[k];
        char b[32];
        // One run (or a correlation): no replica sd to compare with.
        const bool has_sd = t.n_runs[k] >= 2;
        std::snprintf(b, sizeof b, "%+.4f%s", e, !has_sd ? " (no sd)" : std::abs(e) > t.g_std[k] ? " (> sd)" : "");
        cells[axis] = b;
        ++nodes;
        over += has_sd && std::abs(e) > t.g_std[k];
        no_sd += !has_sd;
        worst = std::max(worst, std::abs(e));
      }
      std::printf("| %.4f | %g | %.4f | %.4f | %d | %s | %s |\n", t.chi[i], t.log10_st[j], t.g[k], t.g_std[k], t.n_runs[k],
                  cells[0].c_str(), cells[1].c_str());
    }
  std::remove(tmp.c_str());
  std::printf("\n%d leave-one-out interpolations, %d above the node's replica sd, %d at nodes of one run (no sd), largest |error| %.4f\n",
              nodes, over, no_sd, worst);
  return 0;
}

int cmd_table(int argc, char** argv) {
  Args a(argc, argv, 2, {"o", "chi-min", "chi-max", "chi-step", "log10-st-lo", "log10-st-hi", "scheme"});
  const auto& pos = a.positional();
  if (a.help() || pos.empty()) {
    std::cout << "usage: grainpack table info FILE\n"
                 "       grainpack table validate FILE...\n"
                 "       grainpack table loo FILE [--scheme monotone|bilinear]\n"
                 "       grainpack table correlation --o FILE [--chi-min 0.5 --chi-max 1 --chi-step 0.01]\n"
                 "                                   [--log10-st-lo -3 --log10-st-hi 1]\n"
                 "'correlation' writes Eq. (11) as a table with one St node (no St dependence);\n"
                 "its St extent is the low-St regime the DEM protocol mimics (default 1e-3..10).\n"
                 "'loo' interpolates each interior node from the table without its chi row, then\n"
                 "without its St column, and compares with the node's value and replica sd.\n";
    return a.help() ? 0 : 2;
  }
  if (pos[0] == "info") {
    if (pos.size() != 2) throw UsageError("table info takes one FILE");
    const gd::TableData t = gd::read_table_file(pos[1]);
    std::cout << t.provenance();
    std::printf("grid: %zu chi nodes [%g, %g] x %zu St nodes, log10 St in [%g, %g]\n", t.n_chi(),
                t.chi.front(), t.chi.back(), t.n_st(), t.log10_st_lo, t.log10_st_hi);
    return 0;
  }
  if (pos[0] == "validate") {
    if (pos.size() < 2) throw UsageError("table validate takes at least one FILE");
    int bad = 0;
    for (std::size_t k = 1; k < pos.size(); ++k) {
      try {
        const gd::TableData t = gd::read_table_file(pos[k]);
        std::printf("%s: ok (%zu x %zu nodes)\n", pos[k].c_str(), t.n_chi(), t.n_st());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        ++bad;
      }
    }
    return bad ? 1 : 0;
  }
  if (pos[0] == "correlation") {
    const double lo = a.num("chi-min", 0.5), hi = a.num("chi-max", 1.0), step = a.num("chi-step", 0.01);
    if (!(lo > 0.31 && hi <= 1.0 && lo < hi && step > 0)) throw UsageError("need 0.31 < chi-min < chi-max <= 1 and chi-step > 0");
    const std::string out = a.str("o");
    if (out.empty()) throw UsageError("missing required option --o FILE");
    gd::TableData t;
    const long n = std::lround((hi - lo) / step);
    if (std::abs(lo + n * step - hi) > 1e-9) throw UsageError("chi-step must divide chi-max - chi-min");
    for (long i = 0; i <= n; ++i) {
      const double chi = std::round((lo + i * step) * 1e12) / 1e12;
      double g = 0;
      if (gp_correlation_eq11(chi, &g, nullptr) != GP_OK) throw UsageError("Eq. (11) undefined at chi = " + std::to_string(chi));
      t.chi.push_back(chi);
      t.g.push_back(std::round(g * 1e12) / 1e12);
      t.g_std.push_back(0);
      t.n_runs.push_back(0);
    }
    t.log10_st = {0.0};
    t.log10_st_lo = a.num("log10-st-lo", -3);
    t.log10_st_hi = a.num("log10-st-hi", 1);
    t.meta = {{"quantity", "g: envelope packing fraction of the sedimented bed [-]"},
              {"axes", "chi = d_env/l_env (linear); log10_st = log10 of the Stokes number"},
              {"source", "CORRELATION, not DEM data: Eq. (11) of Olmedilla et al., Phys. Rev. E 97, 012910 (2018), doi:10.1103/PhysRevE.97.012910, the paper's fit of its low-St DEM packings of hexapods"},
              {"st_dependence", "none: Eq. (11) has no St dependence; the single St node holds for the extent below, the low-St regime (St < ~10) that the paper's DEM protocol mimics"},
              {"uncertainty", "g_std = 0 and n_runs = 0: no replica statistics; the paper reports a 1.5% relative replica scatter for theta = 45 deg dendrites"},
              {"producer", std::string("grainpack table correlation, libgrainpack ") + GP_VERSION_STRING},
              {"command", "grainpack table correlation --o tables/eq11_correlation.v1.csv --chi-min " + std::to_string(lo) + " --chi-max " + std::to_string(hi) + " --chi-step " + std::to_string(step)}};
    gd::write_table_file(out, t);
    std::printf("wrote %s (%zu nodes)\n", out.c_str(), t.chi.size());
    return 0;
  }
  if (pos[0] == "loo") {
    if (pos.size() != 2) throw UsageError("table loo takes one FILE");
    return table_leave_one_out(pos[1], a.str("scheme") == "bilinear" ? GP_SCHEME_BILINEAR : GP_SCHEME_MONOTONE);
  }
  throw UsageError("unknown table subcommand '" + pos[0] + "' (info, validate, correlation, loo)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kMainHelp;
    return 2;
  }
  const std::string cmd = argv[1];
  try {
    if (cmd == "--help" || cmd == "-h" || cmd == "help") { std::cout << kMainHelp; return 0; }
    if (cmd == "shape") return cmd_shape(argc, argv);
    if (cmd == "inverse") return cmd_inverse(argc, argv);
    if (cmd == "stokes") return cmd_stokes(argc, argv);
    if (cmd == "table-ii") return cmd_table_ii(argc, argv);
    if (cmd == "approach") return cmd_approach(argc, argv);
    if (cmd == "lookup") return cmd_lookup(argc, argv);
    if (cmd == "table") return cmd_table(argc, argv);
    if (cmd == "version") { int M, m, p; gp_version(&M, &m, &p); std::printf("%d.%d.%d\n", M, m, p); return 0; }
    std::cerr << "grainpack: unknown command '" << cmd << "'\n" << kMainHelp;
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "grainpack " << cmd << ": " << e.what() << " (see grainpack " << cmd << " --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "grainpack " << cmd << ": " << e.what() << "\n";
    return 1;
  }
}
