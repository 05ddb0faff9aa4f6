// SPDX-License-Identifier: BSD-3-Clause
// Shape parameters against independent evaluations of the same bodies.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "errors.hpp"
#include "geometry.hpp"
#include "grainpack/grainpack.h"

namespace {

using namespace grainpack::detail;
constexpr double kPi = std::numbers::pi;
using V3 = std::array<double, 3>;

V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The dendrite envelope built as a triangulated polyhedron: cube [-1,1]^3 and six pyramids
// of height h. Volume (divergence theorem), area, and the z = 0 section by the shoelace formula.
ShapeParams polyhedron(double theta) {
  const double h = 1.0 / std::tan(theta / 2);
  double vol = 0, area = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int sgn : {-1, 1}) {
      V3 apex{0, 0, 0};
      apex[axis] = sgn * (1 + h);
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      const double cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        V3 p{0, 0, 0}, q{0, 0, 0};
        p[axis] = q[axis] = sgn;
        p[a1] = cu[k];
        p[a2] = cv[k];
        q[a1] = cu[(k + 1) % 4];
        q[a2] = cv[(k + 1) % 4];
        const V3 n = cross(sub(p, apex), sub(q, apex));
        area += 0.5 * std::sqrt(dot(n, n));
        vol += std::abs(dot(apex, cross(p, q))) / 6.0;  // star-shaped about the origin
      }
    }
  const double l = 2 * (1 + h);
  std::vector<std::array<double, 2>> poly = {{1 + h, 0}, {1, 1}, {0, 1 + h}, {-1, 1},
                                             {-(1 + h), 0}, {-1, -1}, {0, -(1 + h)}, {1, -1}};
  double s2 = 0, per = 0;
  for (size_t k = 0; k < poly.size(); ++k) {
    const auto& a = poly[k];
    const auto& b = poly[(k + 1) % poly.size()];
    s2 += 0.5 * (a[0] * b[1] - b[0] * a[1]);
    per += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  ShapeParams s;
  const double d_eq = std::cbrt(6 * vol / kPi);
  s.psi = kPi * d_eq * d_eq / area;
  s.chi = d_eq / l;
  s.eta = std::sqrt(4 * kPi * s2 / (per * per));
  return s;
}

TEST(DendriteShapeTest, RhombicDodecahedronAt90Degrees) {
  // theta = 90 deg is the rhombic dodecahedron; sphericity 0.9047 (paper Sec. II A, Fig. 2a).
  const auto s = dendrite_shape(kPi / 2);
  EXPECT_NEAR(s.psi, 0.9047, 5e-5);
  // Rhombic dodecahedron of edge a: V = 16 sqrt(3)/9 a^3, S = 8 sqrt(2) a^2 (closed forms).
  const double a = std::sqrt(3.0);  // edge for cube half-side 1
  const double psi_exact = kPi * std::pow(6 * 16 * std::sqrt(3.0) / 9 * a * a * a / kPi, 2.0 / 3) / (8 * std::sqrt(2.0) * a * a);
  EXPECT_NEAR(s.psi, psi_exact, 1e-13);
}

TEST(DendriteShapeTest, EquationsMatchTheNumericalPolyhedron) {
  for (double deg = 10; deg < 180; deg += 7.5) {
    const auto eq = dendrite_shape(deg * kPi / 180), num = polyhedron(deg * kPi / 180);
    EXPECT_NEAR(eq.psi, num.psi, 1e-12) << deg;  // Eq. (1)
    EXPECT_NEAR(eq.chi, num.chi, 1e-12) << deg;  // Eq. (2)
    EXPECT_NEAR(eq.eta, num.eta, 1e-12) << deg;  // Eq. (4)
  }
}

TEST(DendriteShapeTest, InverseRoundTripsAndRejectsImpossibleChi) {
  for (double deg = 5; deg < 179; deg += 3.1) {
    const double chi = dendrite_shape(deg * kPi / 180).chi;
    EXPECT_NEAR(dendrite_theta_from_chi(chi) * 180 / kPi, deg, 1e-9);
  }
  EXPECT_THROW(dendrite_theta_from_chi(1.25), NoSolutionError);  // above the cube's 1.2407
  EXPECT_THROW(dendrite_theta_from_chi(0.0), DomainError);
  EXPECT_THROW(dendrite_shape(0.0), DomainError);
  EXPECT_THROW(dendrite_shape(kPi), DomainError);
  EXPECT_THROW(dendrite_shape(std::nan("")), DomainError);
}

TEST(GlobularShapeTest, SphereLimitAtXiZero) {
  const auto s0 = globular_shape(0.0), s = globular_shape(1e-7);
  EXPECT_EQ(s0.psi, 1.0);
  EXPECT_EQ(s0.chi, 1.0);
  EXPECT_NEAR(s0.eta, 1.0, 1e-15);
  EXPECT_NEAR(s.psi, 1.0, 1e-6);
  EXPECT_NEAR(s.chi, 1.0, 1e-6);
}

TEST(GlobularShapeTest, FirstOrderGrowthForSmallXi) {
  // Moving six unit-radius-R balls out by r << R grows the union by r R^2 int max_i(n.e_i) dOmega
  // = r R^2 * 6 * 4 * Q, Q the first-quadrant area of {2y^2 + z^2 <= 1, y^2 + 2z^2 <= 1}.
  const double zc = 1 / std::sqrt(3.0), zm = 1 / std::sqrt(2.0);
  double q = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {  // midpoint rule, ~1e-10 here
    const double z1 = (k + 0.5) * zc / n, z2 = zc + (k + 0.5) * (zm - zc) / n;
    q += std::sqrt((1 - z1 * z1) / 2) * zc / n + std::sqrt(std::max(0.0, 1 - 2 * z2 * z2)) * (zm - zc) / n;
  }
  const double xi = 1e-6, R = 0.5, r = std::sqrt(2.0) / 2 * xi;
  const double dv = globular_shape(xi).volume - kPi / 6;
  EXPECT_NEAR(dv, r * R * R * 24 * q, 1e-4 * dv);
}

TEST(GlobularShapeTest, PointContactsAtXiOne) {
  // xi = 1: six disjoint unit-diameter spheres touching at points. V = pi, S = 6 pi.
  const auto s = globular_shape(1.0);
  EXPECT_NEAR(s.volume, kPi, 1e-12 * kPi);
  EXPECT_NEAR(s.area, 6 * kPi, 1e-12 * kPi);
  EXPECT_NEAR(s.chi, std::cbrt(6.0) / (1 + std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(s.psi, std::cbrt(1.0 / 6.0), 1e-12);
  // Disjoint balls: int |x|^2 dV = 6 V_ball (3/5 R^2 + r^2).
  const double R = 0.5, r = std::sqrt(2.0) / 2;
  EXPECT_NEAR(s.r2_moment, 6 * (kPi / 6) * (0.6 * R * R + r * r), 1e-12);
  EXPECT_NEAR(globular_shape(0).r2_moment, 4 * kPi * std::pow(R, 5) / 5, 1e-15);
}

TEST(GlobularShapeTest, MatchesInclusionExclusionWherePairsOnlyOverlap) {
  // For sqrt(3)/2 < xi <= 1 only the 12 neighbour pairs overlap (no triple points, opposite
  // spheres apart), so V = 6 V_s - 12 V_lens and S = 6 S_s - 24 A_cap exactly.
  for (double xi = 0.87; xi <= 1.0; xi += 0.01) {
    const double R = 0.5, s = xi;  // neighbour centre distance sqrt(2) * (sqrt(2)/2) xi
    const double lens = kPi * (4 * R + s) * (2 * R - s) * (2 * R - s) / 12;
    const double cap = 2 * kPi * R * (R - s / 2);
    const auto g = globular_shape(xi);
    EXPECT_NEAR(g.volume, 6 * kPi / 6 - 12 * lens, 1e-11) << xi;
    EXPECT_NEAR(g.area, 6 * kPi - 24 * cap, 1e-11) << xi;
  }
}

TEST(GlobularShapeTest, AreaIsTheRadiusDerivativeOfVolume) {
  // For a union of balls dV/dR at fixed centres is the boundary area: an independent check of
  // the area integral against the volume integral, at xi where triple overlaps exist.
  for (double xi : {0.1, 0.3, 0.5, 0.65, 0.75, 0.85}) {
    const double R = 0.5, eps = 1e-5;
    auto vol_at = [&](double Rn) {  // same centres, radius Rn
      return std::pow(Rn / R, 3) * globular_shape(xi * R / Rn).volume;
    };
    const double dVdR = (vol_at(R + eps) - vol_at(R - eps)) / (2 * eps);
    EXPECT_NEAR(globular_shape(xi).area, dVdR, 1e-6 * dVdR) << xi;
  }
}

TEST(GlobularShapeTest, VolumeAgreesWithMonteCarlo) {
  std::mt19937_64 rng(3);
  const double xi = 0.5, R = 0.5, r = std::sqrt(2.0) / 2 * xi, L = r + R;
  std::uniform_real_distribution<double> u(-L, L);
  const int n = 2000000;
  int inside = 0;
  for (int k = 0; k < n; ++k) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const double c[6][3] = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
    for (const auto& cc : c)
      if ((x - cc[0]) * (x - cc[0]) + (y - cc[1]) * (y - cc[1]) + (z - cc[2]) * (z - cc[2]) <= R * R) {
        ++inside;
        break;
      }
  }
  const double p = double(inside) / n, v_mc = p * 8 * L * L * L;
  const double sigma = 8 * L * L * L * std::sqrt(p * (1 - p) / n);
  EXPECT_NEAR(globular_shape(xi).volume, v_mc, 4 * sigma);  // 4 sigma of the MC estimate
}

TEST(GlobularShapeTest, EtaIsEquationSixAndChiDecreases) {
  double prev = 1.0 + 1e-12;
  for (double xi = 0.0; xi <= 1.0; xi += 0.05) {
    const auto s = globular_shape(xi);
    EXPECT_LT(s.chi, prev);
    prev = s.chi;
    const double as = std::asin(xi);
    EXPECT_NEAR(s.eta, std::sqrt(4 * kPi * (xi * xi + xi * std::cos(as) + as + kPi / 4) / std::pow(kPi + 4 * as, 2)), 1e-15);
  }
}

TEST(GlobularShapeTest, InverseRoundTrips) {
  for (double xi = 0.05; xi <= 1.0; xi += 0.095)
    EXPECT_NEAR(globular_xi_from_chi(globular_shape(xi).chi), xi, 1e-9) << xi;
  EXPECT_THROW(globular_xi_from_chi(0.7), NoSolutionError);  // below chi(xi = 1) = 0.7527
  // The ends of the interval are roots: chi = 1 is the sphere (xi = 0), and chi(xi = 1) as the
  // CLI prints it (ten digits) is xi = 1 (both failed before: 1 and an error were returned).
  EXPECT_EQ(globular_xi_from_chi(1.0), 0.0);
  EXPECT_EQ(globular_xi_from_chi(0.7526759940), 1.0);
  EXPECT_NEAR(globular_xi_from_chi(globular_shape(1e-6).chi), 1e-6, 1e-7);
  EXPECT_THROW(globular_shape(1.01), DomainError);
}

TEST(SpheroidShapeTest, ClosedFormsAndSphereLimit) {
  const auto s1 = spheroid_shape(1.0);
  EXPECT_DOUBLE_EQ(s1.psi, 1.0);
  EXPECT_DOUBLE_EQ(s1.chi, 1.0);
  const auto s = spheroid_shape(1.25 / 0.8);  // Table I: axis ratio 1.25:0.8:0.8
  EXPECT_NEAR(s.chi, std::pow(0.8 / 1.25, 2.0 / 3.0), 1e-14);
  // Ellipse perimeter check by Ramanujan's second approximation (error ~1e-10 at this ratio).
  const double a = 1.5625, b = 1.0, hh = std::pow((a - b) / (a + b), 2);
  const double per = kPi * (a + b) * (1 + 3 * hh / (10 + std::sqrt(4 - 3 * hh)));
  EXPECT_NEAR(s.eta, std::sqrt(4 * kPi * kPi * a * b / (per * per)), 1e-9);
  EXPECT_GT(s.psi, 0.95);
  EXPECT_LT(s.psi, 1.0);
  EXPECT_THROW(spheroid_shape(0.5), DomainError);
}

TEST(ShapeCApiTest, ReturnsCodesNotExceptions) {
  double psi, chi, eta;
  EXPECT_EQ(gp_dendrite_shape(kPi / 4, &psi, &chi, &eta), GP_OK);
  EXPECT_NEAR(chi, 0.547192, 1e-6);
  EXPECT_EQ(gp_dendrite_shape(-1, &psi, &chi, &eta), GP_ERR_DOMAIN);
  EXPECT_EQ(gp_globular_shape(2, &psi, nullptr, nullptr), GP_ERR_DOMAIN);
  double th;
  EXPECT_EQ(gp_dendrite_theta_from_chi(1.3, &th), GP_ERR_NO_SOLUTION);
  EXPECT_EQ(gp_dendrite_theta_from_chi(0.5, nullptr), GP_ERR_NULL_ARG);
}

}  // namespace
