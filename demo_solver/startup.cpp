// SPDX-License-Identifier: BSD-3-Clause
#include "startup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mushy {
namespace {

constexpr int kSpan = 8;    // fewest cells of a column that the wave spans at its hand-over
constexpr int kMargin = 6;  // cells above it, still the uniform suspension
constexpr int kRatio = 4;   // refinement from one level to the next
// The top column takes the wave over once it spans height / kSpanFraction: a fixed height, so
// that the shift its own coarse cells add after the hand-over (about dz^2 over that height) is
// second order. Each finer level hands over at kRatio times fewer of its own cells.
constexpr int kSpanFraction = 25;

// The SSP-RK3 step (Shu-Osher) that run() takes through ARKODE, on the column's rates.
struct Stepper {
  Column& col;
  std::vector<double> y1, y2, rate;
  long steps = 0, visits = 0;

  explicit Stepper(Column& c) : col(c), y1(c.n_unknowns()), y2(c.n_unknowns()), rate(c.n_unknowns()) {}

  void rates(double t, const std::vector<double>& y) {
    if (col.rhs(t, y.data(), rate.data()) != 0) throw std::runtime_error("floor start-up: packing fraction lookup failed");
    visits += col.n_unknowns() / 2;
  }
  void step(double t, double h, std::vector<double>& y) {
    const std::size_t n = y.size();
    col.set_step(h);
    rates(t, y);
    for (std::size_t j = 0; j < n; ++j) y1[j] = y[j] + h * rate[j];
    rates(t + h, y1);
    for (std::size_t j = 0; j < n; ++j) y2[j] = 0.75 * y[j] + 0.25 * (y1[j] + h * rate[j]);
    rates(t + 0.5 * h, y2);
    for (std::size_t j = 0; j < n; ++j) y[j] = y[j] / 3 + 2.0 / 3 * (y2[j] + h * rate[j]);
    ++steps;
  }
};

double cfl_step(const Config& c, const Column& col) {
  double v = 0, st = 0;
  col.settling(c.d_initial_m, v, st);
  return col.cfl() * col.dz() / v;
}

// Highest cell, plus one, whose envelope fraction differs from the suspension's (the wave's top).
int wave_top(const std::vector<double>& y, int cells, double g0) {
  for (int i = cells - 1; i >= 0; --i)
    if (std::abs(y[i] - g0) > 1e-6 * g0) return i + 1;
  return 0;
}

struct Level {
  double t = 0;
  int levels = 0;
  long steps = 0, visits = 0;
};

// Runs column c (open at its top when `open`) from its initial state until the wave from its
// floor reaches `until_height` (0: only to the hand-over time of its own start-up) or t_max; the
// start on a finer sub-column while its cells are coarser than finest_dz.
Level run_level(const Config& c, const gp_table* table, double finest_dz, int span, double until_height, double t_max,
                bool open, std::vector<double>& y) {
  Column col(c, table);
  y = col.initial_state();
  const int cells = c.cells;
  if (open) col.open_top(y[0], y[cells]);
  Stepper st(col);
  Level out;
  const double h = cfl_step(c, col);
  if (col.dz() > finest_dz * (1 + 1e-9)) {
    Config fine = c;
    const int cover = span + kMargin, fine_cells = cover * kRatio;
    fine.cells = fine_cells;
    fine.height_m = cover * col.dz();
    std::vector<double> yf;
    const Level sub = run_level(fine, table, finest_dz, std::max(kSpan, span / kRatio), span * col.dz(), t_max, true, yf);
    // This column to the same time, then its bottom cells from the sub-column's averages.
    for (double t = 0; t < sub.t;) {
      const double hh = std::min(h, sub.t - t);
      st.step(t, hh, y);
      t = t + hh >= sub.t * (1 - 1e-14) ? sub.t : t + hh;
    }
    for (int i = 0; i < cover; ++i) {
      double g = 0, n = 0;
      for (int k = 0; k < kRatio; ++k) {
        g += yf[i * kRatio + k];
        n += yf[fine_cells + i * kRatio + k];
      }
      y[i] = g / kRatio;
      y[cells + i] = n / kRatio;
    }
    out = Level{sub.t, sub.levels + 1, 0, sub.visits};
  }
  if (until_height > 0) {
    const int target = static_cast<int>(std::lround(until_height / col.dz()));
    const double g0 = c.g_initial;
    while (wave_top(y, cells, g0) < target && out.t < t_max) {
      const double hh = std::min(h, t_max - out.t);
      st.step(out.t, hh, y);
      out.t += hh;
      if (wave_top(y, cells, g0) >= cells - kMargin / 2)
        throw std::logic_error("floor start-up: the wave reached the sub-column's top");
    }
  }
  out.steps += st.steps;
  out.visits += st.visits;
  return out;
}

}  // namespace

bool startup_applies(const Config& c) {
  return c.floor_startup && c.g_initial > 0 && !c.solidification && c.cells >= 4 * (kSpan + kMargin) &&
         c.cells / kSpanFraction + kMargin <= c.cells / 4;
}

StartUp start_up(const Config& c, const gp_table* table, double t_max, std::vector<double>& y) {
  const double dz = c.height_m / c.cells;
  // Sub-columns down to dz^2 / height (so the start's shift is second order), at least one level.
  const double finest = std::min(dz / kRatio, dz * dz / c.height_m * 16);
  const Level top = run_level(c, table, finest, std::max(kSpan, c.cells / kSpanFraction), 0, t_max, false, y);
  return StartUp{top.t, top.levels, top.steps, top.visits};
}

}  // namespace mushy
