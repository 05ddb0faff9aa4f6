// SPDX-License-Identifier: BSD-3-Clause
// Exact solution of batch settling (Kynch theory) of a uniform suspension g0 in a closed column
// of height H, for the hindered flux f(g) = g v0 (1 - g/gp)^m with m >= 1 (docs/demo_solver.md):
//  m = 1: f is concave; the suspension top and the bed surface are two shocks that meet.
//  m > 1: f turns convex above g = 2 gp/(m+1); the top is a shock, the bed a rarefaction fan from
//         gp at the floor up to a tangent state g_t, attached to a shock g0 -> g_t (or a pure fan
//         when g0 >= 2 gp/(m+1)). Once the top meets the bed, the top shock runs down into the fan
//         and the bed consolidates towards H g0 / gp (reached only as t -> infinity).
#ifndef GRAINPACK_DEMO_KYNCH_HPP
#define GRAINPACK_DEMO_KYNCH_HPP

#include <vector>

namespace mushy {

struct Kynch {
  double height, g0, gp, v0;
  double m = 1;  // hindered exponent, >= 1

  // The tangent state and the meeting time, which every query needs, are solved for once here.
  Kynch(double height_m, double g0_, double gp_, double v0_m_s, double m_ = 1);

  double flux(double g) const;        // f(g), downward, m/s
  double flux_slope(double g) const;  // f'(g)
  // State below the rising shock (gp for m = 1; the fan's tangent state for m > 1).
  double tangent_state() const { return g_t_; }
  double top_speed() const { return flux(g0) / g0; }  // downward, m/s
  // Time at which the suspension top meets the bed (after it, no suspension at g0 is left).
  double meet_time() const { return t_meet_; }
  double top(double t) const;  // top of the suspension, m
  double bed(double t) const;  // top of the bed (rising shock or top of the fan), m
  // Height at which g first falls below `level` going up from the floor (level in (0, gp]).
  double height_of_level(double level, double t) const;
  double value(double z, double t) const;  // g(z, t)
  // Exact average of g over [z0, z1] at time t.
  double cell_average(double z0, double z1, double t) const;
  // L1 norm of (numerical - exact cell averages) over the column.
  double l1_error(const std::vector<double>& g, double t) const;
  // The same over the cells whose centres lie in [z_lo, z_hi] (a smooth region, for its order).
  double l1_error_between(const std::vector<double>& g, double t, double z_lo, double z_hi) const;

 private:
  double fan_state(double z, double t) const;  // g in the fan: -f'(g) = z / t
  double top_state(double t) const;            // phase 2: state just below the top shock
  double solve_tangent_state() const;
  double g_t_ = 0, t_meet_ = 0;
};

}  // namespace mushy

#endif  // GRAINPACK_DEMO_KYNCH_HPP
