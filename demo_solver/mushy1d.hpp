// SPDX-License-Identifier: BSD-3-Clause
// 1D settling-and-packing mushy-zone column (docs/demo_solver.md): grains nucleate, grow, settle
// with the single-grain speed of libgrainpack times a hindered-settling factor, and pack at the
// local packing fraction g(chi, St) from libgrainpack.
#ifndef GRAINPACK_DEMO_MUSHY1D_HPP
#define GRAINPACK_DEMO_MUSHY1D_HPP

#include <grainpack/grainpack.h>

#include <string>
#include <vector>

namespace mushy {

// Every default below is listed in docs/demo_solver.md; keys without one are required.
struct Config {
  // column and numerics
  double height_m = 0;
  int cells = 0;
  double t_end_s = 0;
  std::vector<double> output_times_s;
  std::string scheme = "muscl";     // muscl: second-order TVD (van Leer); godunov: first order
  std::string limiter = "mc";       // muscl's slope limiter: mc (monotonised central) | vanleer | minmod
  double cfl = 0;                   // 0: the scheme's default (muscl 0.45, godunov 0.9)
  bool active_range = true;         // work only between the packed bed and the suspension top
  bool floor_startup = true;        // a suspension at rest on the floor: its start resolved finer (startup.hpp)
  // A cell within this fraction of its g_pack is packed for good (with m > 1 a bed approaches
  // g_pack only as t -> infinity; the flux it then still takes is ~ tolerance^m of the maximum).
  double packed_tolerance = 1e-6;
  // melt and grains (SI)
  double rho_s = 0, rho_l = 0, nu_l = 0, gravity = 9.81;
  double hindered_exponent = 0;  // u = v_sed (1 - g/g_pack)^m, m >= 1
  // packing fraction: "table" (libgrainpack) or a constant
  std::string packing;
  double packing_constant = 0;
  std::string table_file;  // empty: the library's built-in table
  std::string table_family = "any";  // the grains' family: the built-in table of it, or a file of it
  std::vector<double> chi_times_s = {0}, chi_values;  // chi(t), piecewise linear
  // initial state
  double g_initial = 0, d_initial_m = 0;  // uniform suspension (verification); 0 = none
  // solidification
  bool solidification = false;
  double cooling_rate_k_s = 0, undercooling_max_k = 0;
  double nuclei_per_m3 = 0, nucleation_undercooling_k = 0, nucleation_spread_k = 0;
  double nucleus_diameter_m = 0;
  double growth_coefficient = 0;  // tip speed v = A dT^2, m/(s K^2)
  // output
  std::string output_dir;  // default: <case file name without extension>_out
  bool plots = true;
};

Config read_config(const std::string& path);
// name: the file name used in messages (and for the default output_dir).
Config parse_config(const std::string& text, const std::string& name);

struct Snapshot {
  double t;
  std::vector<double> g, n, d, g_pack, st;
  std::vector<char> packed;
};

struct Summary {
  double final_bed_height_m = 0, time_to_pack_s = -1, mass_initial = 0, mass_final = 0,
         mass_sources = 0, mass_error_rel = 0, max_g_over_pack = 0, min_g = 0;
  long steps = 0, rhs_evals = 0, lookups = 0;
  long rhs_calls = 0;    // all right-hand-side evaluations, the integrator's and the bound checks'
  long cell_visits = 0;  // cells the right-hand sides worked on (the active range's measure)
  double nuclei_per_m2 = 0;  // grains nucleated per unit column cross-section
  int startup_levels = 0;    // finer sub-columns of the floor's start-up (startup.hpp)
  double wall_s = 0;
  std::vector<double> bed_t, bed_h, top_h;  // bed height and suspension top vs time
  std::vector<Snapshot> snapshots;
};

class Column {
 public:
  // The table handle is borrowed; it must outlive the column (and may be shared by threads).
  Column(const Config& c, const gp_table* table);
  // Runs to t_end. Throws std::runtime_error on a failure; partial() then holds what was
  // computed up to it (snapshots and bed history), for writing out.
  Summary run();
  const Summary& partial() const { return sum_; }
  // Right-hand side of the semi-discrete system; public for the tests. Returns 0, or 1 if a
  // library lookup failed recoverably.
  int rhs(double t, const double* y, double* ydot);
  int n_unknowns() const { return 2 * cells_ + 1; }
  double dz() const { return dz_; }
  // Settling speed and St of a grain of envelope diameter d (cached curve of the library's).
  void settling(double d, double& v, double& st) const;
  double largest_tabulated_diameter() const;
  double chi_at(double t) const;
  std::vector<double> initial_state() const;
  double packing_of(double st, double chi) const;
  double cfl() const;  // the Courant number in use
  // The fixed step the integrator takes (s; 0: unknown, as in a test's single call): the
  // right-hand side then keeps every forward-Euler stage within each cell's packing fraction.
  void set_step(double step_s) { step_s_ = step_s; }
  // Opens the top face to a uniform suspension (g, n) above it, which sends its flux down
  // (the floor's start-up sub-columns, startup.hpp). Closed by default.
  void open_top(double g, double n);

 private:
  void update_range(const double* y);  // the active range and the bed, at report times
  struct Interfaces {
    int top_bed = 0, top_suspension = 0;  // cells
  };
  // After rhs(t, y): the bed surface and the suspension top (docs/demo_solver.md).
  Interfaces interfaces(const double* y) const;
  bool is_packed(const Interfaces& at) const;
  bool is_settled(double t, const double* rates) const;  // rates: of rhs(t, y)
  // Appends the bed history's entry at t, and the snapshot when t is an output time.
  Interfaces record_report(double t, const double* y, const std::vector<double>& outs);
  Config cfg_;
  const gp_table* table_;
  int cells_;
  double dz_;
  std::vector<double> log_d_, log_v_, log_st_;  // the settling curve, log-log
  double step_s_ = 0;
  std::vector<double> gp_peak_;                  // each cell's highest g_pack since the last report
  int m_twice_ = -1;                             // 2 m when an integer up to 16, else -1
  double hindered_power(double r) const;         // r^m
  // scratch (one column per solver; not shared across threads)
  std::vector<double> d_, v_, gp_, st_, demand_, supply_, flux_, g_bot_, g_top_;
  std::vector<double> chi_in_, st_in_, g_out_;  // gathered lookup batch over the active cells
  std::vector<int> active_;
  std::vector<char> is_active_;
  // Packed cells are bed for good (docs/demo_solver.md): set at report times, never cleared.
  std::vector<char> packed_;
  int lo_ = 0, hi_ = 0;  // the right-hand side works on cells [lo_, hi_)
  struct Inflow {
    bool open = false;
    double g = 0, n_over_g = 0, v = 0, gp = 0;
  } inflow_;
  long lookups_ = 0, rhs_calls_ = 0, visits_ = 0;
  Summary sum_;

 public:
  std::string rhs_error;  // message of the last failed right-hand side, for the diagnostic
};

}  // namespace mushy

#endif  // GRAINPACK_DEMO_MUSHY1D_HPP
