// SPDX-License-Identifier: BSD-3-Clause
// The demo column against the exact batch-settling solution (docs/benchmarks.md, "Demo solver"):
// H 0.30 m, g0 0.15, g_pack 0.60, d 400 um at t = 60 s, for m = 1, 2 and 3.5: the whole-column L1
// error and the error in the fan's interior (0.2-0.7 of its height, the smooth region; m > 1),
// their orders, and the wall time of each run, for each scheme and limiter, with and without the
// floor's start-up.
//   demo_convergence [MAX_CELLS]      (default 3200; a smoke run: 200)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "kynch.hpp"
#include "mushy1d.hpp"

using namespace mushy;

int main(int argc, char** argv) {
  const int max_cells = argc > 1 ? std::atoi(argv[1]) : 3200;
  gp_table* table = nullptr;
  if (gp_table_open_builtin(GP_SCHEME_MONOTONE, GP_RANGE_CLAMP, &table) != GP_OK) return 1;
  struct Variant {
    const char* scheme;
    const char* limiter;
    bool startup;
  };
  const Variant variants[] = {{"muscl", "vanleer", true}, {"muscl", "vanleer", false}, {"muscl", "mc", true}, {"muscl", "minmod", true},
                              {"godunov", "vanleer", true}};
  std::printf("| m | scheme | limiter | start-up | cells | L1 | order | fan L1 | order | wall (s) | steps |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (double m : {1.0, 2.0, 3.5})
    for (const Variant& v : variants) {
      const std::string text = "height_m = 0.3\ncells = 100\nt_end_s = 60\noutput_times_s = 60\ng_initial = 0.15\nd_initial_m = 400e-6\n"
                               "packing = 0.6\nsolidification = false\nrho_s_kg_m3 = 7300\nrho_l_kg_m3 = 7000\nnu_l_m2_s = 1e-6\n"
                               "plots = false\nhindered_exponent = " + std::to_string(m) + "\nscheme = " + v.scheme + "\nlimiter = " + v.limiter +
                               "\nfloor_startup = " + (v.startup ? "true" : "false") + "\n";
      Config c = parse_config(text, "demo_convergence");
      double prev = 0, prev_fan = 0;
      for (int cells = 100; cells <= max_cells; cells *= 2) {
        c.cells = cells;
        Column col(c, table);
        double v0 = 0, st = 0;
        col.settling(c.d_initial_m, v0, st);
        const Kynch k{c.height_m, c.g_initial, c.packing_constant, v0, m};
        const Summary s = col.run();
        const auto& g = s.snapshots.back().g;
        const double t = s.snapshots.back().t, fan_top = k.bed(t);
        const double l1 = k.l1_error(g, t), fan = m > 1 ? k.l1_error_between(g, t, 0.2 * fan_top, 0.7 * fan_top) : NAN;
        auto order = [&](double a, double b) { return a > 0 ? std::log2(a / b) : NAN; };
        std::printf("| %g | %s | %s | %s | %d | %.3e | %.2f | %.3e | %.2f | %.4f | %ld |\n", m, v.scheme, v.limiter, v.startup ? "on" : "off",
                    cells, l1, order(prev, l1), fan, order(prev_fan, fan), s.wall_s, s.steps);
        prev = l1;
        prev_fan = fan;
      }
    }
  gp_table_close(table);
  return 0;
}
