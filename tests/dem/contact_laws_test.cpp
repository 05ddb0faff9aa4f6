// SPDX-License-Identifier: BSD-3-Clause
// The contact sub-models alone (precompute/dem/contact/): each law as a function of numbers, with
// no System: the restitution a dashpot gives, the Coulomb cap, rolling resistance that never
// reverses a rotation, the wet damping ratio, and the implicit damping matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact/implicit_damping.hpp"
#include "contact/model.hpp"

namespace {

using namespace grainpack::dem;
using namespace grainpack::dem::contact;
using Eigen::Vector3d;

// Two bodies of reduced mass m meeting head-on at 1 m/s under the normal law, integrated finely
// (symplectic Euler, 2000 steps a contact time): the rebound speed over the approach speed.
double rebound(double e, bool tension) {
  const double m = 1e-3, k = 1e3;
  const ContactDamping damping(e);
  const double dt = contact_time(m, k) / 2000;
  double x = 0, v = -1;  // overlap grows as -x; v the separating normal speed
  for (int i = 0; i < 100000; ++i) {
    const double overlap = -x;
    if (overlap < 0 && i > 0) break;
    const double g = normal_dashpot(1.0, damping.ratio(nullptr, v), k, 1.0 / m);
    v += normal_force(k, overlap, g, v, tension) / m * dt;
    x += v * dt;
  }
  return v;
}

TEST(ContactLawsTest, TheNormalDashpotGivesTheRestitutionItIsSetFor) {
  // Kelvin-Voigt: the rebound of the linear spring-dashpot is the restitution it is set for.
  for (double e : {0.9, 0.5, 0.2}) EXPECT_NEAR(rebound(e, true), e, 2e-3) << e;
  // Clamped (no pull): critical damping still rebounds a little, and less than any e > 0 does.
  const double critical = rebound(0.0, false);
  EXPECT_GT(critical, 0.0);
  EXPECT_LT(critical, rebound(0.2, false));
}

TEST(ContactLawsTest, NormalForceIsClampedAtZeroUnlessTensionIsAllowed) {
  // A fast separating contact: the dashpot outweighs the spring.
  EXPECT_LT(normal_force(100, 1e-4, 1.0, 1.0, true), 0.0);
  EXPECT_EQ(normal_force(100, 1e-4, 1.0, 1.0, false), 0.0);
  EXPECT_DOUBLE_EQ(normal_force(100, 1e-4, 1.0, 0.0, false), 1e-2);
}

TEST(ContactLawsTest, FaceContactsShareOneCriticalDamping) {
  // n sphere pairs of one grain pair: each dashpot 1/sqrt(n) of its own, so the pair's total
  // damping rate over its total stiffness is that of one contact.
  const double g1 = normal_dashpot(1.0, 1.0, 1e3, 1e3), g4 = normal_dashpot(0.5, 1.0, 1e3, 1e3);
  EXPECT_DOUBLE_EQ(4 * g4 / std::sqrt(4 * 1e3 / 1e-3), g1 / std::sqrt(1e3 / 1e-3));
}

TEST(ContactLawsTest, CoulombSpringSticksBelowTheCapAndSlidesAtIt) {
  Vector3d xi = Vector3d::Zero();
  bool sliding = false;
  // Small displacement: the spring holds it.
  Vector3d ft = coulomb_spring(xi, Vector3d(1e-3, 0, 0), 100, 0, 0.5, 10, 1e-3, true, sliding);
  EXPECT_FALSE(sliding);
  EXPECT_NEAR(ft.x(), 100 * 1e-6, 1e-15);
  // Far past the cap: the force is mu f_n along the motion, and the stored spring holds just it.
  xi = Vector3d(1, 0, 0);
  ft = coulomb_spring(xi, Vector3d(0, 0, 0), 100, 0, 0.5, 10, 1e-3, true, sliding);
  EXPECT_TRUE(sliding);
  EXPECT_NEAR(ft.norm(), 5.0, 1e-12);
  EXPECT_NEAR(xi.x(), 0.05, 1e-15);
  // Evaluating only leaves the spring unadvanced.
  Vector3d kept = Vector3d(1e-4, 0, 0);
  coulomb_spring(kept, Vector3d(1, 0, 0), 100, 0, 0.5, 10, 1e-3, false, sliding);
  EXPECT_EQ(kept.x(), 1e-4);
  // A pulling normal force gives no friction.
  xi = Vector3d(1e-4, 0, 0);
  EXPECT_EQ(coulomb_spring(xi, Vector3d::Zero(), 100, 0, 0.5, -1, 1e-3, true, sliding).norm(), 0.0);
}

TEST(ContactLawsTest, InTangentPlaneRemovesTheNormalPart) {
  const Vector3d n = Vector3d(1, 2, 2) / 3;
  const Vector3d t = in_tangent_plane(Vector3d(3, -1, 4), n);
  EXPECT_NEAR(t.dot(n), 0, 1e-15);
}

TEST(ContactLawsTest, RollingResistanceOpposesAndNeverReversesTheRotation) {
  const RollingResistance r{0.1, 1e-5, 1e-9};
  EXPECT_FALSE((RollingResistance{0, 1e-5, 1e-9}).on());
  const Vector3d w(0, 0, 50);
  const Vector3d t = r.torque(w, 1e-3, 1.0);
  EXPECT_LT(t.dot(w), 0);
  EXPECT_NEAR(t.norm(), 0.1 * 1e-3 * 1.0, 1e-15);  // mu_r r f_n at a fast rotation
  // Slow: viscous, so that one step of it takes at most a tenth of the rotation.
  const Vector3d slow(0, 0, 1e-3);
  EXPECT_LE(r.torque(slow, 1e-3, 1.0).norm() * 1e-5 / 1e-9, 0.1 * slow.norm() * (1 + 1e-12));
  EXPECT_EQ(r.torque(Vector3d::Zero(), 1e-3, 1.0).norm(), 0.0);
}

TEST(ContactLawsTest, DryAndWetDampingRatiosAreTheSameRule) {
  // e = exp(-pi): zeta = 1/sqrt(2) by either rounding of the rule.
  const double e = std::exp(-std::numbers::pi);
  EXPECT_NEAR(ContactDamping(e).dry_ratio, 1 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(damping_ratio_for_restitution(e), 1 / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(ContactDamping(0.0).dry_ratio, 1.0);
  // Wet: a slow impact (impact St << 35) is critically damped, a fast one nearly dry; a stored
  // contact keeps its impact's ratio.
  ContactDamping wet(0.9);
  wet.wet = true;
  wet.rho_s = 1484, wet.rho_f = 1262, wet.added_mass_coefficient = 0.5, wet.d = 7.7e-3, wet.mu = 1.18;
  EXPECT_EQ(wet.ratio(nullptr, -1e-3), 1.0);
  EXPECT_NEAR(wet.ratio(nullptr, -1e4), wet.dry_ratio, 1e-3);
  const double stored = 0.3;
  EXPECT_EQ(wet.ratio(&stored, -1e4), 0.3);
}

TEST(ContactLawsTest, ModelComposesTheLawsAsTheyAreAlone) {
  ContactModel m;
  m.k_n = 1e3, m.k_t = 2e2, m.friction = 0.3, m.tension = true, m.dt_s = 1e-5;
  m.damping = ContactDamping(0.5);
  Vector3d xi = Vector3d::Zero(), xi_alone = Vector3d::Zero();
  const Vector3d vt(0.01, 0, 0);
  const ContactForce c = m.evaluate(1e-5, -0.1, 1e3, 1.0, nullptr, xi, vt, true);
  const double g = normal_dashpot(1.0, m.damping.dry_ratio, 1e3, 1e3);
  EXPECT_EQ(c.dashpot, g);
  EXPECT_EQ(c.f_n, normal_force(1e3, 1e-5, g, -0.1, true));
  bool sliding;
  EXPECT_EQ(c.f_t, coulomb_spring(xi_alone, vt, 2e2, tangential_dashpot(g), 0.3, c.f_n, 1e-5, true, sliding));
  EXPECT_EQ(c.sliding, sliding);
  EXPECT_EQ(xi, xi_alone);
  // Frictionless: no tangential force, and the displacement untouched.
  m.friction = 0;
  Vector3d xi0 = Vector3d(1, 2, 3);
  EXPECT_EQ(m.evaluate(1e-5, -0.1, 1e3, 1.0, nullptr, xi0, vt, true).f_t.norm(), 0.0);
  EXPECT_EQ(xi0, Vector3d(1, 2, 3));
}

TEST(ContactLawsTest, ImplicitDampingMatrixIsTheDashpotsOnTheContactPointVelocity) {
  // C (v, w) . (v, w) = gn (u . n)^2 + gt |u_t|^2 for the contact point's velocity u = v + w x arm.
  const Vector3d arm(1e-3, -2e-3, 0.5e-3), n = Vector3d(0, 0.6, 0.8);
  const double gn = 2.0, gt = 0.7;
  Matrix6d C = Matrix6d::Zero();
  add_contact_damping(C, arm, n, gn, gt);
  Matrix6d full = C.selfadjointView<Eigen::Lower>();
  Eigen::Matrix<double, 6, 1> x;
  x << 0.1, -0.2, 0.05, 3, -1, 2;
  const Vector3d v = x.head<3>(), w = x.tail<3>();
  const Vector3d u = v + w.cross(arm);
  const double un = u.dot(n);
  const double want = gn * un * un + gt * (u - un * n).squaredNorm();
  EXPECT_NEAR(x.dot(full * x), want, 1e-12 * want);
}

}  // namespace
