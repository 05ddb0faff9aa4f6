// SPDX-License-Identifier: BSD-3-Clause
#include "kynch.hpp"

#include <algorithm>
#include <cmath>

namespace mushy {
namespace {

// Root of a function that changes sign on [a, b] (monotone here), to round-off.
template <class F>
double bisect(F fn, double a, double b) {
  double fa = fn(a);
  for (int it = 0; it < 200 && b - a > 1e-16 * std::max(1.0, std::abs(b)); ++it) {
    const double c = 0.5 * (a + b), fc = fn(c);
    if ((fc < 0) == (fa < 0)) {
      a = c;
      fa = fc;
    } else {
      b = c;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

double Kynch::flux(double g) const { return g >= gp ? 0.0 : g * v0 * std::pow(1 - g / gp, m); }

double Kynch::flux_slope(double g) const {
  const double x = std::min(g / gp, 1.0);
  return v0 * std::pow(1 - x, m - 1) * (1 - (m + 1) * x);
}

Kynch::Kynch(double height_m, double g0_, double gp_, double v0_m_s, double m_)
    : height(height_m), g0(g0_), gp(gp_), v0(v0_m_s), m(m_) {
  g_t_ = solve_tangent_state();
  const double rise = m == 1 ? flux(g0) / (gp - g0) : -flux_slope(g_t_);
  t_meet_ = height / (top_speed() + rise);
}

double Kynch::solve_tangent_state() const {
  if (m == 1) return gp;
  const double g_infl = 2 * gp / (m + 1);  // f'' = 0: concave below, convex above
  if (g0 >= g_infl) return g0;             // the fan starts at g0 itself
  // The chord from g0 touches f in its convex part: f'(u) (u - g0) = f(u) - f(g0).
  const double f0 = flux(g0);
  return bisect([&](double u) { return flux_slope(u) * (u - g0) - (flux(u) - f0); }, g_infl, gp);
}

double Kynch::fan_state(double z, double t) const {
  const double s = z / t;  // -f'(g) = s, -f' falls from its value at the fan top to 0 at gp
  const double lo = std::max(tangent_state(), 2 * gp / (m + 1));
  if (s >= -flux_slope(lo)) return lo;
  if (s <= 0) return gp;
  return bisect([&](double u) { return -flux_slope(u) - s; }, lo, gp);
}

double Kynch::top_state(double t) const {
  // Mass below the top shock, all in the fan: H g0 = t (f(g) - g f'(g)), decreasing in g.
  const double target = height * g0 / t;
  const double gt = tangent_state();
  auto q = [&](double u) { return flux(u) - u * flux_slope(u); };
  if (q(gt) <= target) return gt;
  return bisect([&](double u) { return q(u) - target; }, gt, gp);
}

double Kynch::top(double t) const {
  if (t < meet_time()) return height - top_speed() * t;
  if (m == 1) return height * g0 / gp;
  return -t * flux_slope(top_state(t));
}

double Kynch::bed(double t) const {
  if (m == 1) return t < meet_time() ? flux(g0) / (gp - g0) * t : height * g0 / gp;
  return t < meet_time() ? -flux_slope(tangent_state()) * t : top(t);
}

double Kynch::height_of_level(double level, double t) const {
  if (m == 1) return level > g0 ? bed(t) : top(t);
  const bool before = t < meet_time();
  const double fan_top = before ? tangent_state() : top_state(t);
  if (level > fan_top) return -t * flux_slope(level);
  return before && level <= g0 ? top(t) : bed(t);
}

double Kynch::value(double z, double t) const {
  if (z < 0 || z > height) return 0;
  if (m == 1) return z < bed(t) ? gp : z < top(t) ? g0 : 0.0;
  if (t <= 0) return g0;
  if (z < bed(t)) return fan_state(z, t);
  return z < top(t) ? g0 : 0.0;
}

double Kynch::cell_average(double z0, double z1, double t) const {
  const double b = bed(t), s = top(t);
  auto overlap = [&](double a, double c) { return std::max(0.0, std::min(z1, c) - std::max(z0, a)); };
  const double above = (t < meet_time() ? g0 : 0.0) * overlap(b, s);
  if (m == 1) return (gp * overlap(0, b) + above) / (z1 - z0);
  // The fan, exactly: z = -t f'(g) gives the integral of g dz = -t [g f'(g) - f(g)].
  double fan = 0;
  const double za = std::max(z0, 0.0), zb = std::min(z1, b);
  if (t > 0 && zb > za) {
    auto G = [&](double z) {
      const double g = fan_state(z, t);
      return -t * (g * flux_slope(g) - flux(g));
    };
    fan = G(zb) - G(za);
  }
  return (fan + above) / (z1 - z0);
}

double Kynch::l1_error(const std::vector<double>& g, double t) const {
  const double dz = height / g.size();
  double e = 0;
  for (std::size_t i = 0; i < g.size(); ++i) e += std::abs(g[i] - cell_average(i * dz, (i + 1) * dz, t)) * dz;
  return e;
}

double Kynch::l1_error_between(const std::vector<double>& g, double t, double z_lo, double z_hi) const {
  const double dz = height / g.size();
  double e = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double zc = (i + 0.5) * dz;
    if (zc >= z_lo && zc <= z_hi) e += std::abs(g[i] - cell_average(i * dz, (i + 1) * dz, t)) * dz;
  }
  return e;
}

}  // namespace mushy
