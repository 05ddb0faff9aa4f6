// SPDX-License-Identifier: BSD-3-Clause
// Shape parameters of dendrite, globular and spheroidal envelopes.
#include "geometry.hpp"

#include <cmath>
#include <algorithm>
#include <numbers>
#include <string>

#include "errors.hpp"
#include "quadrature.hpp"

namespace grainpack::detail {
namespace {

constexpr double kPi = std::numbers::pi;

void require(bool ok, const std::string& what) {
  if (!ok) throw DomainError(what);
}

// Fills psi and chi from volume, area and widest length.
void finish(ShapeParams& s) {
  const double d_eq = std::cbrt(6.0 * s.volume / kPi);
  s.psi = kPi * d_eq * d_eq / s.area;
  s.chi = d_eq / s.l_env;
}

// --- globular envelope: exact union of six equal spheres -------------------------------------
// For equal radii the union splits into each ball clipped to the Voronoi cell of its centre
// (a point of the union lies in the ball of its nearest centre). The cell of the +x centre is
// {x >= |y|, x >= |z|}. From the ball centre c = (r,0,0), along u = (cos a, sin a cos b,
// sin a sin b) with 0 <= b <= pi/4 (1/8 of the directions by symmetry), only the plane x = y can
// cut the ray, at rho = r / D with D = sin a cos b - cos a = A sin(a - delta). The cut is active
// for a in [a1, a2]; area and volume reduce to a 1D integral over b of a closed form plus one
// smooth inner integral over a.
struct BetaSplit {
  bool binds = false;
  double a1 = 0, a2 = 0, A = 0, delta = 0;
};

BetaSplit split_for(double k, double b) {
  BetaSplit s;
  s.A = std::sqrt(std::cos(b) * std::cos(b) + 1.0);
  s.delta = std::atan2(1.0, std::cos(b));
  if (k >= s.A) return s;
  const double asn = std::asin(k / s.A);
  s.binds = true;
  s.a1 = s.delta + asn;
  s.a2 = std::min(kPi, s.delta + kPi - asn);
  return s;
}

// Integrates f(b) over [0, pi/4], split at b* where the cut starts (a square-root edge).
template <class F>
double integrate_beta(F&& f, double k, double tol) {
  const double c2 = k * k - 1.0;  // cos^2 b* where A(b*) = k
  double bstar = kPi / 4;
  if (c2 >= 1.0) bstar = 0;
  else if (c2 > 0.5) bstar = std::acos(std::sqrt(c2));
  double total = 0;
  if (bstar > 0) total += integrate(f, 0.0, bstar, tol);
  if (bstar < kPi / 4) total += integrate(f, bstar, kPi / 4, tol);
  return 8.0 * total;
}

}  // namespace

ShapeParams dendrite_shape(double theta_rad) {
  require(std::isfinite(theta_rad) && theta_rad > 0 && theta_rad < kPi,
          "dendrite apex angle must be in (0, pi) rad, got " + std::to_string(theta_rad));
  const double half = 0.5 * theta_rad;
  const double s = std::sin(half), c = std::cos(half), cot = c / s;
  ShapeParams p;
  // Cube of half-side 1: pyramid height h = cot(theta/2), slant height 1/sin(theta/2).
  p.volume = 8.0 * (1.0 + cot);
  p.area = 24.0 / s;
  p.l_env = 2.0 * (1.0 + cot);
  finish(p);
  p.eta = std::sqrt(kPi / 4.0 * s * (s + c));  // Eq. (4)
  return p;
}

double dendrite_chi_limit() { return std::cbrt(6.0 / kPi); }

double dendrite_theta_from_chi(double chi) {
  require(std::isfinite(chi) && chi > 0, "chi must be > 0, got " + std::to_string(chi));
  if (chi >= dendrite_chi_limit())
    throw NoSolutionError("no dendrite envelope has chi = " + std::to_string(chi) +
                          " (the cube limit is " + std::to_string(dendrite_chi_limit()) + ")");
  // Eq. (2) inverted in closed form: chi = (6/pi)^(1/3) (1 + cot(theta/2))^(-2/3).
  const double one_plus_cot = std::sqrt(6.0 / kPi) * std::pow(chi, -1.5);
  return 2.0 * std::atan(1.0 / (one_plus_cot - 1.0));
}

ShapeParams globular_shape(double xi) {
  require(std::isfinite(xi) && xi >= 0 && xi <= 1,
          "globular xi must be in [0, 1], got " + std::to_string(xi));
  ShapeParams p;
  const double radius = 0.5;
  const double r = std::numbers::sqrt2 / 2.0 * xi;  // Eq. (5), d_mrk = 1
  p.l_env = 2.0 * (r + radius);
  if (xi == 0) {
    p.volume = kPi / 6.0;
    p.area = kPi;
    p.r2_moment = 4.0 * kPi * std::pow(radius, 5) / 5.0;
  } else {
    const double k = r / radius;
    auto area_b = [&](double b) {
      const BetaSplit s = split_for(k, b);
      return radius * radius * (s.binds ? 2.0 - (std::cos(s.a1) - std::cos(s.a2)) : 2.0);
    };
    // Integrand over the direction sphere of int_0^rho f(rho') d rho' for f = rho^2 (volume) or
    // |c + rho u|^2 rho^2 (second moment about the grain centre).
    auto radial = [&](double rho, double cos_a, bool moment) {
      const double r3 = rho * rho * rho;
      if (!moment) return r3 / 3.0;
      return r * r * r3 / 3.0 + 0.5 * r * cos_a * r3 * rho + r3 * rho * rho / 5.0;
    };
    // Uncut directions in closed form: int sin(a) [r^2 R^3/3 + r R^4 cos(a)/2 + R^5/5] da.
    auto full = [&](double a0, double a1, bool moment) {
      const double R3 = radius * radius * radius, dc = std::cos(a0) - std::cos(a1);
      if (!moment) return R3 / 3.0 * dc;
      const double ds2 = 0.5 * (std::sin(a1) * std::sin(a1) - std::sin(a0) * std::sin(a0));
      return (r * r * R3 / 3.0 + R3 * radius * radius / 5.0) * dc + 0.5 * r * R3 * radius * ds2;
    };
    auto solid_b = [&](double b, bool moment) {
      const BetaSplit s = split_for(k, b);
      if (!s.binds) return full(0.0, kPi, moment);
      // With x = a - delta the cut integrand falls off as 1/sin(x)^3 from x1 = asin(k/A), a
      // peak of width ~k that adaptive rules miss for small xi; x = x1 e^tau spreads it out.
      const double x1 = s.a1 - s.delta, x2 = s.a2 - s.delta;
      auto cut = [&](double tau) {
        const double x = x1 * std::exp(tau), a = s.delta + x;
        const double rho = r / (s.A * std::sin(x));
        return radial(rho, std::cos(a), moment) * std::sin(a) * x;
      };
      const double scale = full(0.0, kPi, moment);
      return full(0.0, s.a1, moment) + full(s.a2, kPi, moment) +
             integrate(cut, 0.0, std::log(x2 / x1), 1e-14 * scale);
    };
    p.area = 6.0 * integrate_beta(area_b, k, 1e-13);
    p.volume = 6.0 * integrate_beta([&](double b) { return solid_b(b, false); }, k, 1e-13);
    p.r2_moment = 6.0 * integrate_beta([&](double b) { return solid_b(b, true); }, k, 1e-13);
  }
  finish(p);
  // Eq. (6)
  const double as = std::asin(xi);
  const double num = 4.0 * kPi * (xi * xi + xi * std::cos(as) + as + kPi / 4.0);
  const double den = (kPi + 4.0 * as) * (kPi + 4.0 * as);
  p.eta = std::sqrt(num / den);
  return p;
}

double globular_xi_from_chi(double chi) {
  require(std::isfinite(chi) && chi > 0 && chi <= 1,
          "chi must be in (0, 1], got " + std::to_string(chi));
  const double chi_min = globular_shape(1.0).chi;
  // The ends are roots too (chi = 1: the sphere, xi = 0; chi_min: xi = 1), and a chi printed to
  // ten digits must still find them: within kEndTolerance of an end, that end is the answer.
  constexpr double kEndTolerance = 1e-9;
  if (chi >= 1.0 - kEndTolerance) return 0.0;
  if (std::abs(chi - chi_min) <= kEndTolerance) return 1.0;
  if (chi < chi_min)
    throw NoSolutionError("no globular envelope has chi = " + std::to_string(chi) +
                          " (xi = 1 gives the smallest, " + std::to_string(chi_min) + ")");
  // chi(xi) decreases monotonically on [0, 1] (checked in tests): bisection is robust, and the
  // secant steps of regula falsi (Illinois) make it converge in ~15 evaluations.
  double lo = 0.0, hi = 1.0, f_lo = 1.0 - chi, f_hi = chi_min - chi;
  int side = 0;
  double xi = 0.5;
  for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
    xi = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(xi > lo && xi < hi)) xi = 0.5 * (lo + hi);
    const double f = globular_shape(xi).chi - chi;
    if (f == 0) return xi;
    if ((f > 0) == (f_lo > 0)) {
      lo = xi;
      f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = xi;
      f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
    if (std::abs(f) < 1e-15) break;
  }
  return xi;
}

ShapeParams spheroid_shape(double aspect) {
  require(std::isfinite(aspect) && aspect >= 1.0,
          "spheroid aspect ratio a/b must be >= 1 (prolate), got " + std::to_string(aspect));
  ShapeParams p;
  const double a = aspect, b = 1.0;
  p.volume = 4.0 / 3.0 * kPi * a * b * b;
  p.l_env = 2.0 * a;
  if (aspect == 1.0) {
    p.area = 4.0 * kPi;
    p.eta = 1.0;
  } else {
    const double e = std::sqrt(1.0 - (b * b) / (a * a));
    p.area = 2.0 * kPi * b * b * (1.0 + a / (b * e) * std::asin(e));
    // Section through the long axis: ellipse of area pi a b, perimeter 4 a E(e).
    const double ecomp = integrate(
        [e](double t) { return std::sqrt(1.0 - e * e * std::sin(t) * std::sin(t)); }, 0.0,
        kPi / 2, 1e-15);
    const double perim = 4.0 * a * ecomp;
    p.eta = std::sqrt(4.0 * kPi * kPi * a * b / (perim * perim));
  }
  finish(p);
  return p;
}

}  // namespace grainpack::detail
