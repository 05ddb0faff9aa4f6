// SPDX-License-Identifier: BSD-3-Clause
// mushy1d: the demo column solver. Links libgrainpack through its installed public API only.
#include <CLI/CLI.hpp>
#include <grainpack/grainpack.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "file_io.hpp"
#include "kynch.hpp"
#include "mushy1d.hpp"

namespace fs = std::filesystem;
using namespace mushy;

namespace {

struct Table {
  gp_table* t = nullptr;
  explicit Table(const Config& c) {
    char msg[512] = {0};
    gp_family f = GP_FAMILY_ANY;
    gp_family_from_name(c.table_family.c_str(), &f);  // checked when the case was read
    const gp_status s = c.table_file.empty()
                            ? gp_table_open_builtin_family(f, GP_SCHEME_MONOTONE, GP_RANGE_CLAMP, &t)
                            : gp_table_open_file_family(c.table_file.c_str(), f, GP_SCHEME_MONOTONE, GP_RANGE_CLAMP, &t, msg, sizeof msg);
    if (s == GP_ERR_UNAVAILABLE)
      throw std::runtime_error("table_family = " + c.table_family + ": this libgrainpack has no built-in " + c.table_family +
                               " table (tables/README.md); give table_file, or table_family = any for the default");
    if (s < 0) throw std::runtime_error(msg[0] ? msg : gp_status_string(s));
  }
  ~Table() { gp_table_close(t); }
};

// Output times differ by at least 1 us (the parser checks): six decimals keep every name apart,
// and the zero padding keeps them in time order.
std::string profile_name(const Config& c, const std::string& tag, double t) {
  char name[64];
  std::snprintf(name, sizeof name, "profile_t%014.6f.csv", t);
  return c.output_dir + "/" + tag + name;
}

// The names of the files a run writes (outputs of one run in one folder); another run's are
// refused or, when asked, removed (prepare_output_dir).
bool is_run_output(const std::string& name) {
  static const std::regex ours(R"(^([A-Za-z0-9.]+_)?(profile_t[0-9.]+\.csv|bed\.csv|profiles\.png|bed\.png|comparison\.csv|comparison_bed\.png|verify\.csv|verify\.png)$)");
  return std::regex_match(name, ours);
}

// Before anything runs: the output folder exists (made if missing), is a folder, and holds no
// other run's outputs unless `replace` (then they are removed). Names gnuplot cannot take in a
// quoted string (control characters) are refused here, not after the run.
void prepare_output_dir(const Config& c, bool replace) {
  const std::string& dir = c.output_dir;
  for (unsigned char ch : dir)
    if (ch < 0x20 || ch == 0x7f) throw std::runtime_error("output folder '" + dir + "': a control character in its name (refused: the plots could not name it)");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": the output folder is a file");
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the output folder: " + ec.message());
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (is_run_output(e.path().filename().string())) old.push_back(e.path());
  if (ec) throw std::runtime_error(dir + ": cannot list the output folder: " + ec.message());
  if (old.empty()) return;
  if (!replace)
    throw std::runtime_error(dir + ": holds another run's outputs (" + old.front().filename().string() + (old.size() > 1 ? " and " + std::to_string(old.size() - 1) + " more" : "") +
                             "); give --replace to remove them, or another --out");
  for (const auto& p : old)
    if (!fs::remove(p, ec) || ec) throw std::runtime_error(p.string() + ": cannot remove the old output: " + ec.message());
}

void write_file(const std::string& path, const std::string& text) { grainpack::fileio::write_file_atomic<std::runtime_error>(path, text); }

void write_profiles(const Config& c, const Summary& s, const std::string& tag) {
  const double dz = c.height_m / c.cells;
  for (const auto& sn : s.snapshots) {
    std::ostringstream o;
    o.precision(10);
    o << "z_m,g,n_per_m3,d_m,g_pack,st,packed\n";
    for (int i = 0; i < c.cells; ++i)
      o << (i + 0.5) * dz << ',' << sn.g[i] << ',' << sn.n[i] << ',' << sn.d[i] << ',' << sn.g_pack[i] << ',' << sn.st[i] << ','
        << int(sn.packed[i]) << '\n';
    write_file(profile_name(c, tag, sn.t), o.str());
  }
  std::ostringstream b;
  b.precision(10);
  b << "t_s,bed_height_m,suspension_top_m\n";
  for (std::size_t k = 0; k < s.bed_t.size(); ++k) b << s.bed_t[k] << ',' << s.bed_h[k] << ',' << s.top_h[k] << '\n';
  write_file(c.output_dir + "/" + tag + "bed.csv", b.str());
}

// A path as a gnuplot string: single quotes, a quote inside doubled.
std::string quoted(const std::string& path) {
  std::string q = "'";
  for (char ch : path) q += ch == '\'' ? std::string("''") : std::string(1, ch);
  return q + "'";
}

void print_summary(const char* label, const Summary& s) {
  std::printf("%-14s bed=%.4f m  time_to_pack=%s  steps=%ld rhs=%ld lookups=%ld cell_visits=%ld  mass_err=%.2e  min_g=%.1e  max_g/g_pack=%.6f  wall=%.3f s\n",
              label, s.final_bed_height_m, s.time_to_pack_s < 0 ? "not packed" : (std::to_string(s.time_to_pack_s) + " s").c_str(),
              s.steps, s.rhs_evals, s.lookups, s.cell_visits, s.mass_error_rel, s.min_g, s.max_g_over_pack, s.wall_s);
}

void gnuplot(const std::string& script) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "gnuplot not found: plots skipped\n");
    return;
  }
  FILE* p = popen("gnuplot", "w");
  if (!p) throw std::runtime_error("cannot start gnuplot for the plots");
  std::fputs(script.c_str(), p);
  if (pclose(p) != 0) throw std::runtime_error("gnuplot failed drawing the plots (its message above); the CSV outputs are written");
}

void plot_run(const Config& c, const Summary& s, const std::string& tag, const std::string& title) {
  std::ostringstream g;
  g << "set terminal pngcairo size 900,600 noenhanced\nset datafile separator ','\nset key below\nset grid\n";
  g << "set output " << quoted(c.output_dir + "/" + tag + "profiles.png") << "\nset xlabel 'envelope fraction g'\nset ylabel 'height z (m)'\n";
  // Early profiles hold fractions of 1e-4 and less: a log axis shows them beside the bed.
  g << "set title '" << title << ": envelope fraction profiles'\nset logscale x\nset format x '%g'\nset xrange [1e-6:1]\nplot ";
  for (std::size_t k = 0; k < s.snapshots.size(); ++k)
    g << (k ? ", " : "") << quoted(profile_name(c, tag, s.snapshots[k].t)) << " skip 1 using ($2 > 0 ? $2 : 1e-30):1 with lines lw 2 title 't = "
      << s.snapshots[k].t << " s'";
  g << "\nunset logscale x\nset format x\nset xrange [*:*]";
  g << "\nset output " << quoted(c.output_dir + "/" + tag + "bed.png") << "\nset xlabel 'time t (s)'\nset ylabel 'height (m)'\n";
  g << "set title '" << title << ": bed surface and suspension top'\nplot " << quoted(c.output_dir + "/" + tag + "bed.csv") << " skip 1 using 1:2 with lines lw 2 title 'bed surface', '' skip 1 using 1:3 with lines lw 2 title 'suspension top'\n";
  gnuplot(g.str());
}

// Runs one column; on a failure writes what was computed up to it, then reports the failure.
Summary run_keeping_output(const Config& c, Column& col, const std::string& tag) {
  try {
    return col.run();
  } catch (const std::exception& e) {
    write_profiles(c, col.partial(), tag);
    const double t = col.partial().bed_t.empty() ? 0.0 : col.partial().bed_t.back();
    throw std::runtime_error(std::string(e.what()) + " [output up to t = " + std::to_string(t) + " s written to " + c.output_dir + "]");
  }
}

int cmd_run(const Config& c) {
  Table t(c);
  Column col(c, t.t);
  const Summary s = run_keeping_output(c, col, "");
  write_profiles(c, s, "");
  if (c.plots) plot_run(c, s, "", "mushy1d");
  print_summary("run", s);
  return 0;
}

int cmd_ingot(Config c) {
  Table t(c);
  struct Variant { std::string label, packing; double value; };
  const Variant variants[] = {{"table", "table", 0}, {"const_0.20", "constant", 0.20}, {"const_0.45", "constant", 0.45}, {"const_0.637", "constant", 0.637}};
  std::ostringstream cmp;
  cmp.precision(10);
  cmp << "packing,final_bed_height_m,time_to_pack_s,mass_error_rel,wall_s\n";
  std::printf("ingot sedimentation: H = %.3f m, %d cells, t_end = %.0f s, chi = %.3f\n", c.height_m, c.cells, c.t_end_s, c.chi_values.front());
  // The table's packing fraction at the case's own St (the first grains' size and settling speed),
  // to label its curve beside the constants from the literature: short in the key (gnuplot drops
  // a key wider than the plot), the St detail in the title's second line.
  gp_family fam = GP_FAMILY_ANY;
  gp_table_family(t.t, &fam);
  const std::string table_name = fam == GP_FAMILY_ANY ? "table" : std::string(gp_family_name(fam)) + " DEM table";
  std::string table_label = table_name, table_detail;
  {
    Column probe(c, t.t);
    double v0 = 0, st = 0, gp = 0;
    probe.settling(c.d_initial_m > 0 ? c.d_initial_m : c.nucleus_diameter_m, v0, st);  // the first grains: the nuclei, without a suspension
    const double chi0 = c.chi_values.front();
    double st_min = 0, st_max = 0;
    gp_table_range(t.t, nullptr, nullptr, &st_min, &st_max);
    if (gp_packing_fraction(t.t, 1, &chi0, &st, &gp, nullptr, nullptr) >= 0) {
      char b[200];
      std::snprintf(b, sizeof b, "the %s at each cell's St: chi = %.3f, St = %.2g at t = 0%s", table_name.c_str(), chi0, st,
                    st < st_min ? " (below the table: its lowest St)" : st > st_max ? " (above the table: its highest St)" : "");
      table_detail = b;
      std::snprintf(b, sizeof b, "%s: g_p = %.3f at t = 0", table_name.c_str(), gp);
      table_label = b;
      std::printf("%s; %s\n", table_label.c_str(), table_detail.c_str());
    }
  }
  std::ostringstream g;
  g << "set terminal pngcairo size 900,600 noenhanced\nset datafile separator ','\nset key below vertical maxcols 1\nset grid\n";
  g << "set output " << quoted(c.output_dir + "/comparison_bed.png") << "\nset xlabel 'time t (s)'\nset ylabel 'bed height (m)'\n";
  g << "set title \"Bed height for four packing-fraction choices"
    << (table_detail.empty() ? "" : "\\n" + table_detail) << "\"\nplot ";
  bool first = true;
  for (const auto& v : variants) {
    Config cv = c;
    cv.packing = v.packing;
    cv.packing_constant = v.value;
    Column col(cv, t.t);
    const Summary s = run_keeping_output(cv, col, v.label + "_");
    write_profiles(cv, s, v.label + "_");
    if (c.plots) plot_run(cv, s, v.label + "_", "packing " + v.label);
    print_summary(v.label.c_str(), s);
    cmp << v.label << ',' << s.final_bed_height_m << ',' << s.time_to_pack_s << ',' << s.mass_error_rel << ',' << s.wall_s << '\n';
    g << (first ? "" : ", ") << quoted(c.output_dir + "/" + v.label + "_bed.csv") << " skip 1 using 1:2 with lines lw 2 title '"
      << (v.packing == "table" ? table_label : "literature constant " + v.label.substr(6)) << "'";
    first = false;
  }
  g << "\n";
  write_file(c.output_dir + "/comparison.csv", cmp.str());
  if (c.plots) gnuplot(g.str());
  std::printf("outputs in %s (comparison.csv, comparison_bed.png, *_profiles.png, *_bed.png, CSV profiles)\n", c.output_dir.c_str());
  return 0;
}

int cmd_verify(Config c, const std::vector<int>& cells) {
  if (c.solidification || c.g_initial <= 0 || c.packing != "constant")
    throw std::runtime_error("verify needs solidification = false, g_initial > 0 and a constant packing");
  Table t(c);
  const bool plots = c.plots;
  c.plots = false;
  c.output_times_s = {c.t_end_s};
  std::printf("# scheme %s, cfl %.3g, hindered exponent %g\n", c.scheme.c_str(), Column(c, t.t).cfl(), c.hindered_exponent);
  std::printf("%8s %12s %8s %10s %10s %12s %12s\n", "cells", "L1_error", "order", "wall_s", "steps", "bed_err_m", "top_err_m");
  std::ostringstream csv;
  csv.precision(10);
  csv << "cells,l1_error,order,wall_s,steps,bed_error_m,top_error_m\n";
  double prev = -1;
  int prev_n = 0;
  for (int n : cells) {
    c.cells = n;
    Column col(c, t.t);
    double v0, st;
    col.settling(c.d_initial_m, v0, st);
    const Kynch k{c.height_m, c.g_initial, c.packing_constant, v0, c.hindered_exponent};
    const Summary s = col.run();
    const double e = k.l1_error(s.snapshots.back().g, s.snapshots.back().t);
    // interface errors at the last report time: the bed surface as the solver counts it (95% of
    // g_p) and the suspension top (1% of the suspended fraction)
    const double tb = s.bed_t.back();
    const double order = prev > 0 ? std::log(prev / e) / std::log(double(n) / prev_n) : NAN;
    const double bed_err = s.bed_h.back() - k.height_of_level(0.95 * c.packing_constant, tb), top_err = s.top_h.back() - k.top(tb);
    std::printf("%8d %12.4e %8.3f %10.4f %10ld %12.4e %12.4e\n", n, e, order, s.wall_s, s.steps, bed_err, top_err);
    csv << n << ',' << e << ',' << order << ',' << s.wall_s << ',' << s.steps << ',' << bed_err << ',' << top_err << '\n';
    prev = e;
    prev_n = n;
  }
  write_file(c.output_dir + "/verify.csv", csv.str());
  if (plots) {
    std::ostringstream g;
    g << "set terminal pngcairo size 900,600 noenhanced\nset datafile separator ','\nset grid\nset logscale xy\n";
    g << "set output " << quoted(c.output_dir + "/verify.png") << "\nset xlabel 'cells'\nset ylabel 'L1 error of g (m)'\n";
    g << "set title 'mushy1d verify: " << c.scheme << ", hindered exponent " << c.hindered_exponent << "'\n";
    g << "plot " << quoted(c.output_dir + "/verify.csv") << " skip 1 using 1:2 with linespoints lw 2 title 'L1 against the exact solution'\n";
    gnuplot(g.str());
  }
  std::printf("outputs in %s (verify.csv%s)\n", c.output_dir.c_str(), plots ? ", verify.png" : "");
  return 0;
}

// The case's grains must have a settling speed (the library's drag law covers them) and the
// table must open, before an output folder is made.
void check_runnable(const Config& c) {
  Table t(c);
  Column col(c, t.t);
  if (c.g_initial > 0) {
    double v = 0, st = 0;
    try {
      col.settling(c.d_initial_m, v, st);
    } catch (const std::exception& e) {
      throw std::runtime_error("d_initial_m = " + std::to_string(c.d_initial_m) + ": " + e.what());
    }
  }
}

// --cells: comma-separated cell counts, each an integer from 4 to 10^7; an empty item is refused.
std::vector<int> parse_cells(const std::string& text) {
  std::vector<int> cells;
  std::size_t start = 0;
  for (int item = 1;; ++item) {
    const std::size_t comma = text.find(',', start);
    const std::string tok = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    long v = 0;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (tok.empty()) throw std::runtime_error("--cells " + text + ": item " + std::to_string(item) + " is empty (expected cell counts, comma-separated)");
    if (ec != std::errc() || end != tok.data() + tok.size() || v < 4 || v > 10000000)
      throw std::runtime_error("--cells " + text + ": '" + tok.substr(0, 40) + "' is not an integer from 4 to 10000000");
    cells.push_back(static_cast<int>(v));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mushy1d: the demo settling-and-packing mushy-zone column on libgrainpack (case files: docs/demo_solver.md)"};
  app.require_subcommand(1);
  std::string case_path, out, cells_text = "50,100,200,400,800";
  bool replace = false;
  auto add_case = [&](CLI::App* sub) {
    sub->add_option("case", case_path, "case file")->required()->check(CLI::ExistingFile);
    sub->add_option("--out", out, "output folder (default: the case's output_dir)");
    sub->add_flag("--replace", replace, "remove another run's outputs from the output folder first (else such a folder is refused)");
  };
  auto* run = app.add_subcommand("run", "one column: CSV profiles, bed history, plots in output_dir");
  auto* ingot = app.add_subcommand("ingot", "the case with the table-driven packing fraction and with the constants 0.20, "
                                            "0.45, 0.637; comparison CSV and plots");
  auto* verify = app.add_subcommand("verify", "batch settling against the exact solution (any hindered exponent m >= 1): "
                                              "L1 error, observed order, wall time; verify.csv and verify.png in output_dir");
  for (auto* sub : {run, ingot, verify}) add_case(sub);
  verify->add_option("--cells", cells_text, "cell counts, comma-separated (default 50,100,200,400,800)");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::vector<int> cells = parse_cells(cells_text);
    Config c = read_config(case_path);
    if (!out.empty()) c.output_dir = out;
    check_runnable(c);  // what only the library can tell, before any output is made
    prepare_output_dir(c, replace);
    if (*run) return cmd_run(c);
    if (*ingot) return cmd_ingot(c);
    return cmd_verify(c, cells);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mushy1d: %s\n", e.what());
    return 1;
  }
}
