// SPDX-License-Identifier: BSD-3-Clause
// grainpack: command-line access to shape parameters, Stokes numbers, lookups and tables.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <unistd.h>
#include <numbers>
#include <string>

#include <CLI/CLI.hpp>

#include "approach.hpp"
#include "errors.hpp"
#include "geometry.hpp"
#include "grainpack/grainpack.h"
#include "hydro.hpp"
#include "table.hpp"

namespace gd = grainpack::detail;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A command-line mistake: reported with a pointer to the command's --help, exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Every option's value; a number left NaN was not given.
struct Opts {
  std::string family, table, table_family = "any", scheme = "monotone", out, file;
  std::vector<std::string> files;
  double theta_deg = NAN, xi = NAN, aspect = NAN, chi = NAN, st = NAN, rho_s = NAN, rho_f = NAN, mu = NAN, d = NAN,
         g = 9.81, v = NAN, free_fall_height = NAN, gap = 0.01, start = 10, rtol = 1e-9, chi_min = 0.5, chi_max = 1,
         chi_step = 0.01, lst_lo = -3, lst_hi = 1;
  bool clamp = false, sweep = false;
  int digits = 6;  // significant digits of lookup's numbers (17: every bit)
};

// A given number, or the error that names the missing option.
double need(double v, const char* option) {
  if (std::isnan(v)) throw UsageError(std::string("missing required option ") + option);
  return v;
}

// Numbers must be finite: "nan" or "inf" given to an option is refused with the option's name.
const CLI::Validator kFinite = CLI::Validator(
    [](std::string& s) {
      double v = 0;
      const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return "'" + s + "' is not a finite number";
      return std::string();
    },
    "NUMBER");

void print_shape(const char* family, double param, const gd::ShapeParams& s) {
  std::printf("family=%s param=%.10g psi=%.10f chi=%.10f eta=%.10f\n", family, param, s.psi,
              s.chi, s.eta);
}

int cmd_shape(const Opts& o) {
  const std::string& fam = o.family;
  if (fam == "dendrite") {
    const double theta = need(o.theta_deg, "--theta-deg");
    print_shape("dendrite", theta, gd::dendrite_shape(theta * kDeg));
  } else if (fam == "globular") {
    const double xi = need(o.xi, "--xi");
    print_shape("globular", xi, gd::globular_shape(xi));
  } else if (fam == "spheroid") {
    const double aspect = need(o.aspect, "--aspect");
    print_shape("spheroid", aspect, gd::spheroid_shape(aspect));
  }
  else if (fam == "sphere") print_shape("sphere", 0, gd::globular_shape(0));
  else throw UsageError("unknown shape family '" + fam + "' (dendrite, globular, spheroid, sphere)");
  return 0;
}

int cmd_inverse(const Opts& o) {
  const std::string& fam = o.family;
  const double chi = need(o.chi, "--chi");
  if (fam == "dendrite") std::printf("theta_deg=%.10f\n", gd::dendrite_theta_from_chi(chi) / kDeg);
  else if (fam == "globular") std::printf("xi=%.10f\n", gd::globular_xi_from_chi(chi));
  else throw UsageError("unknown shape family '" + fam + "' (dendrite, globular)");
  return 0;
}

int cmd_stokes(const Opts& o) {
  const double rho_s = need(o.rho_s, "--rho-s"), mu = need(o.mu, "--mu"), d = need(o.d, "--d"), g = o.g;
  double v = 0, re = NAN;
  const char* how = "given";
  if (!std::isnan(o.v)) {
    v = o.v;
  } else if (!std::isnan(o.free_fall_height)) {
    v = gd::free_fall_velocity(g, o.free_fall_height);
    how = "free fall, Eq. (A2)";
  } else {
    const gd::Settling s = gd::settling_velocity(rho_s, need(o.rho_f, "--rho-f"), mu, d, g);
    v = s.v;
    re = s.re;
    how = s.re < gd::kReSwitch ? "terminal, Oseen drag" : "terminal, Mikhailov-Freire drag";
  }
  std::printf("v_sed_m_s=%.6g re=%.6g st=%.6g  (%s)\n", v, re, gd::stokes_number(rho_s, d, v, mu), how);
  return 0;
}

int cmd_table_ii() {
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

int cmd_approach(const Opts& o) {
  const double gap = o.gap, start = o.start, rtol = o.rtol;
  std::printf("%12s %14s %14s %14s %8s\n", "St", "impact_speed", "low_St_limit", "high_St_limit", "steps");
  auto one = [&](double st) {
    const auto r = grainpack::tools::approach_impact(st, gap, start, rtol);
    std::printf("%12.4g %14.8f %14.8f %14.8f %8ld\n", st, r.impact_speed,
                grainpack::tools::approach_low_st_limit(gap),
                grainpack::tools::approach_high_st_limit(st, gap, start), r.steps);
  };
  if (o.sweep) {
    for (double e = -4; e <= 4.001; e += 0.5) one(std::pow(10.0, e));
  } else {
    one(need(o.st, "--st"));
  }
  return 0;
}

int cmd_lookup(const Opts& o) {
  const gp_scheme scheme = o.scheme == "monotone" ? GP_SCHEME_MONOTONE : GP_SCHEME_BILINEAR;
  const gp_range_policy policy = o.clamp ? GP_RANGE_CLAMP : GP_RANGE_ERROR;
  gp_table* t = nullptr;
  gp_status s;
  char msg[512] = {0};
  gp_family fam = GP_FAMILY_ANY;
  gp_family_from_name(o.table_family.c_str(), &fam);  // CLI11 checked the name
  if (!o.table.empty()) s = gp_table_open_file_family(o.table.c_str(), fam, scheme, policy, &t, msg, sizeof msg);
  else s = gp_table_open_builtin_family(fam, scheme, policy, &t);
  if (s == GP_ERR_UNAVAILABLE)
    throw std::runtime_error("--family " + o.table_family + ": this libgrainpack has no built-in " + o.table_family +
                             " table (tables/README.md); give --table, or leave --family out for the default");
  if (s < 0) throw std::runtime_error(msg[0] ? msg : gp_status_string(s));
  const double chi = need(o.chi, "--chi"), st = need(o.st, "--st");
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
  const int p = o.digits;
  std::printf("g=%.*g dg_dchi=%.*g dg_dst=%.*g g_std=%.*g min_runs=%d%s\n", p, g, p, dchi, p, dst, p, gstd, runs,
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
// rest interpolated at the node and compared with its DEM mean and replica scatter. The error e
// carries the replicas' noise: the node's mean (s^2/n) and the interpolant's, sum_j w_j^2
// s_j^2/n_j with w_j the interpolant's sensitivity to node j (by perturbing it), s^2 the replica
// variance pooled over the node's St column (three replicas' own sd is too noisy to divide by).
// What exceeds that noise, sqrt(mean e^2 - mean noise^2), is the interpolation's own error.
int table_leave_one_out(const std::string& path, gp_scheme scheme) {
  const gd::TableData t = gd::read_table_file(path);
  const std::size_t nc = t.n_chi(), ns = t.n_st(), none = static_cast<std::size_t>(-1);
  const std::string tmp = "/tmp/grainpack_loo_" + std::to_string(::getpid()) + ".csv";
  std::vector<double> pooled(ns, 0.0);
  for (std::size_t j = 0; j < ns; ++j) {
    int m = 0;
    for (std::size_t i = 0; i < nc; ++i)
      if (t.n_runs[t.index(i, j)] >= 2) {
        pooled[j] += t.g_std[t.index(i, j)] * t.g_std[t.index(i, j)];
        ++m;
      }
    if (m) pooled[j] /= m;
  }
  auto mean_var = [&](std::size_t k) { return t.n_runs[k] >= 2 ? pooled[k / nc] / t.n_runs[k] : 0.0; };
  std::printf("| chi | log10 St | g (DEM) | g_std | n_runs | without chi row: error | without St column: error | noise sd of the error (chi, St) | z = error / noise sd (chi, St) |\n"
              "|---|---|---|---|---|---|---|---|---|\n");
  int nodes = 0, over = 0, no_sd = 0;
  double worst = 0;
  // Per axis: number of errors with a noise estimate, sum e^2, sum noise^2, sum z^2, sum sd^2.
  struct Sums { int n = 0; double e2 = 0, v = 0, z2 = 0, sd2 = 0; } sums[2];
  for (std::size_t i = 0; i < nc; ++i)
    for (std::size_t j = 0; j < ns; ++j) {
      const bool in_chi = i > 0 && i + 1 < nc && nc > 2, in_st = j > 0 && j + 1 < ns && ns > 2;
      if (!in_chi && !in_st) continue;
      const std::size_t k = t.index(i, j);
      std::string cells[2] = {"–", "–"}, noise[2] = {"–", "–"}, zs[2] = {"–", "–"};
      for (int axis = 0; axis < 2; ++axis) {
        if (!(axis == 0 ? in_chi : in_st)) continue;
        const std::size_t di = axis == 0 ? i : none, dj = axis == 0 ? none : j;
        const double ghat = interpolate_without(t, di, dj, t.chi[i], t.log10_st[j], scheme, tmp);
        const double e = ghat - t.g[k];
        char b[48];
        // One run (or a correlation): no replica sd to compare with.
        const bool has_sd = t.n_runs[k] >= 2;
        std::snprintf(b, sizeof b, "%+.4f%s", e, !has_sd ? " (no sd)" : std::abs(e) > t.g_std[k] ? " (> sd)" : "");
        cells[axis] = b;
        ++nodes;
        over += has_sd && std::abs(e) > t.g_std[k];
        no_sd += !has_sd;
        worst = std::max(worst, std::abs(e));
        if (!has_sd) continue;
        double var = mean_var(k);
        const double delta = 1e-5;
        gd::TableData p = t;  // each remaining node perturbed in turn, then restored
        for (std::size_t mj = 0; mj < ns; ++mj)
          for (std::size_t mi = 0; mi < nc; ++mi) {
            const std::size_t m = t.index(mi, mj);
            if (mi == di || mj == dj || mean_var(m) == 0) continue;
            p.g[m] += delta;
            const double w = (interpolate_without(p, di, dj, t.chi[i], t.log10_st[j], scheme, tmp) - ghat) / delta;
            p.g[m] = t.g[m];
            var += w * w * mean_var(m);
          }
        const double sd_e = std::sqrt(var);
        std::snprintf(b, sizeof b, "%.4f", sd_e);
        noise[axis] = b;
        std::snprintf(b, sizeof b, "%+.1f", sd_e > 0 ? e / sd_e : 0.0);
        zs[axis] = b;
        Sums& su = sums[axis];
        ++su.n;
        su.e2 += e * e;
        su.v += var;
        su.z2 += var > 0 ? e * e / var : 0;
        su.sd2 += t.g_std[k] * t.g_std[k];
      }
      std::printf("| %.4f | %g | %.4f | %.4f | %d | %s | %s | %s, %s | %s, %s |\n", t.chi[i], t.log10_st[j], t.g[k], t.g_std[k], t.n_runs[k],
                  cells[0].c_str(), cells[1].c_str(), noise[0].c_str(), noise[1].c_str(), zs[0].c_str(), zs[1].c_str());
    }
  std::remove(tmp.c_str());
  std::printf("\n%d leave-one-out interpolations, %d above the node's replica sd, %d at nodes of one run (no sd), largest |error| %.4f\n",
              nodes, over, no_sd, worst);
  for (int axis = 0; axis < 2; ++axis) {
    const Sums& su = sums[axis];
    if (su.n == 0) continue;
    const double rms_e = std::sqrt(su.e2 / su.n), rms_noise = std::sqrt(su.v / su.n), rms_sd = std::sqrt(su.sd2 / su.n);
    const double own = std::sqrt(std::max(0.0, rms_e * rms_e - rms_noise * rms_noise));
    std::printf("without the %s: %d errors, rms %.4f against a replica noise of rms %.4f (mean z^2 %.2f; 1 if the errors were noise only): "
                "the interpolation's own error ~%.4f, %s the rms replica sd %.4f\n",
                axis == 0 ? "chi row" : "St column", su.n, rms_e, rms_noise, su.z2 / su.n, own, own < rms_sd ? "under" : "NOT under", rms_sd);
  }
  return 0;
}

int cmd_table_info(const Opts& o) {
  const gd::TableData t = gd::read_table_file(o.file);
  std::cout << t.provenance();
  std::printf("grid: %zu chi nodes [%g, %g] x %zu St nodes, log10 St in [%g, %g]\n", t.n_chi(),
              t.chi.front(), t.chi.back(), t.n_st(), t.log10_st_lo, t.log10_st_hi);
  return 0;
}

int cmd_table_validate(const Opts& o) {
  int bad = 0;
  for (const auto& f : o.files) {
    try {
      const gd::TableData t = gd::read_table_file(f);
      std::printf("%s: ok (%zu x %zu nodes)\n", f.c_str(), t.n_chi(), t.n_st());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      ++bad;
    }
  }
  return bad ? 1 : 0;
}

int cmd_table_correlation(const Opts& o) {
  const double lo = o.chi_min, hi = o.chi_max, step = o.chi_step;
  if (!(lo > 0.31 && hi <= 1.0 && lo < hi && step > 0)) throw UsageError("need 0.31 < chi-min < chi-max <= 1 and chi-step > 0");
  const std::string& out = o.out;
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
  t.log10_st_lo = o.lst_lo;
  t.log10_st_hi = o.lst_hi;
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grainpack: shape parameters, Stokes numbers, packing-fraction lookups and tables (libgrainpack; "
               "docs/table_format.md, docs/validation.md)"};
  app.require_subcommand(1);
  Opts o;
  auto family = [&](CLI::App* c, const char* what) { c->add_option("family", o.family, what)->required(); };
  auto* shape = app.add_subcommand("shape", "shape parameters psi, chi, eta of dendrite, globular and spheroid envelopes");
  family(shape, "dendrite | globular | spheroid | sphere");
  shape->add_option("--theta-deg", o.theta_deg, "dendrite: apex angle, degrees")->check(kFinite);
  shape->add_option("--xi", o.xi, "globular: 0 <= XI <= 1")->check(kFinite);
  shape->add_option("--aspect", o.aspect, "spheroid: prolate, A = a/b >= 1")->check(kFinite);
  auto* inverse = app.add_subcommand("inverse", "apex angle (degrees) or xi of the envelope with a given chi");
  family(inverse, "dendrite | globular");
  inverse->add_option("--chi", o.chi, "shape parameter chi")->check(kFinite);
  auto* stokes = app.add_subcommand("stokes", "settling speed (Appendix A: Oseen drag below Re = 5, Mikhailov-Freire above) and Stokes number (Eq. 9)");
  stokes->add_option("--rho-s", o.rho_s, "grain density, kg/m3")->check(kFinite);
  stokes->add_option("--rho-f", o.rho_f, "fluid density, kg/m3 (for the terminal speed)")->check(kFinite);
  stokes->add_option("--mu", o.mu, "dynamic viscosity, Pa s")->check(kFinite);
  stokes->add_option("--d", o.d, "equivalent diameter, m")->check(kFinite);
  stokes->add_option("--g", o.g, "gravity, m/s2 [9.81]")->check(kFinite);
  auto* given_v = stokes->add_option("--v", o.v, "a given speed instead of the terminal one, m/s")->check(kFinite);
  stokes->add_option("--free-fall-height", o.free_fall_height, "the speed after a free fall of this height (Eq. A2), m")
      ->check(kFinite)->excludes(given_v);
  auto* table_ii = app.add_subcommand("table-ii", "the paper's Table II recomputed from Table III and the Sec. IV B particle data");
  auto* approach = app.add_subcommand("approach", "impact speed (units of v_sed) of a grain released at Z0 with its terminal speed, at gap Z; Eq. (8), CVODE BDF");
  approach->add_option("--st", o.st, "Stokes number")->check(kFinite);
  approach->add_option("--gap", o.gap, "dimensionless gap Z [0.01]")->check(kFinite);
  approach->add_option("--start", o.start, "release height Z0 [10]")->check(kFinite);
  approach->add_option("--rtol", o.rtol, "CVODE relative tolerance [1e-9]")->check(kFinite);
  approach->add_flag("--sweep", o.sweep, "St from 1e-4 to 1e4");
  auto* lookup = app.add_subcommand("lookup", "packing fraction g(chi, St), its derivatives and replica sd from a table (the built-in one without --table)");
  lookup->add_option("--chi", o.chi, "shape parameter chi")->check(kFinite);
  lookup->add_option("--st", o.st, "Stokes number")->check(kFinite);
  lookup->add_option("--table", o.table, "a table file");
  lookup->add_option("--family", o.table_family, "the built-in table of this family, or the family --table must be: any | dendritic | globular [any: the default table]")
      ->check(CLI::IsMember({"any", "dendritic", "globular"}));
  auto schemes = CLI::IsMember({"monotone", "bilinear"});
  lookup->add_option("--scheme", o.scheme, "monotone | bilinear [monotone]")->check(schemes);
  lookup->add_flag("--clamp", o.clamp, "evaluate a point outside the table at its edge (without: an error)");
  lookup->add_option("--digits", o.digits, "significant digits printed, 1 to 17 (17: the double exactly) [6]")->check(CLI::Range(1, 17));
  auto* table = app.add_subcommand("table", "inspect, check, leave-one-out test or write table files");
  table->require_subcommand(1);
  auto* info = table->add_subcommand("info", "the table's header and grid");
  info->add_option("file", o.file, "table file")->required();
  auto* validate = table->add_subcommand("validate", "read each file strictly; exit 1 if any is refused");
  validate->add_option("files", o.files, "table files")->required();
  auto* loo = table->add_subcommand("loo", "each interior node interpolated from the table without its chi row, then without its St column, against the node's value and replica sd");
  loo->add_option("file", o.file, "table file")->required();
  loo->add_option("--scheme", o.scheme, "monotone | bilinear [monotone]")->check(schemes);
  auto* correlation = table->add_subcommand("correlation", "Eq. (11) as a table with one St node (no St dependence) over the low-St extent the DEM protocol mimics");
  correlation->add_option("--o", o.out, "table file to write")->required();
  correlation->add_option("--chi-min", o.chi_min, "[0.5]")->check(kFinite);
  correlation->add_option("--chi-max", o.chi_max, "[1]")->check(kFinite);
  correlation->add_option("--chi-step", o.chi_step, "[0.01]")->check(kFinite);
  correlation->add_option("--log10-st-lo", o.lst_lo, "[-3]")->check(kFinite);
  correlation->add_option("--log10-st-hi", o.lst_hi, "[1]")->check(kFinite);
  auto* version = app.add_subcommand("version", "library version");
  CLI11_PARSE(app, argc, argv);
  const std::string cmd = app.get_subcommands().front()->get_name();
  try {
    if (*shape) return cmd_shape(o);
    if (*inverse) return cmd_inverse(o);
    if (*stokes) return cmd_stokes(o);
    if (*table_ii) return cmd_table_ii();
    if (*approach) return cmd_approach(o);
    if (*lookup) return cmd_lookup(o);
    if (*info) return cmd_table_info(o);
    if (*validate) return cmd_table_validate(o);
    if (*loo) return table_leave_one_out(o.file, o.scheme == "bilinear" ? GP_SCHEME_BILINEAR : GP_SCHEME_MONOTONE);
    if (*correlation) return cmd_table_correlation(o);
    if (*version) {
      int M, m, p;
      gp_version(&M, &m, &p);
      std::printf("%d.%d.%d\n", M, m, p);
    }
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "grainpack " << cmd << ": " << e.what() << " (see grainpack " << cmd << " --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "grainpack " << cmd << ": " << e.what() << "\n";
    return 1;
  }
}
