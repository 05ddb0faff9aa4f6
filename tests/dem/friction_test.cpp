// SPDX-License-Identifier: BSD-3-Clause
// Coulomb friction between grains (tangential spring-dashpot capped at mu f_n): the impulse cap of
// a sliding impact, conservation, rolling versus slipping, waking (restart: dem_test.cpp).
#include <gtest/gtest.h>

#include "scenes.hpp"

namespace {

using namespace grainpack::dem;
using Eigen::Vector3d;

Case two_spheres(double mu) {
  Case c = test::free_space(2);
  c.contact.friction = mu;
  return c;
}

Vector3d angular_momentum_about_origin(const System& s) {
  Vector3d L = Vector3d::Zero();
  for (const auto& b : s.bodies()) L += s.mass() * b.x.cross(b.v) + b.L;
  return L;
}

// Head-on in x with a tangential relative speed of 0.2 m/s in y: the contact slides throughout
// (the tangential impulse takes out 0.05 of the 0.2 m/s), so the tangential impulse is exactly
// mu times the normal one, as long as the normal force never pulls (dashpot_tension = false).
TEST(FrictionTest, SlidingImpactTransfersMuTimesTheNormalImpulse) {
  for (const double mu : {0.0, 0.1, 0.3}) {
    Case c = two_spheres(mu);
    c.contact.restitution = 0.5;
    c.contact.dashpot_tension = false;
    System s(c, make_sphere(c.grain.d_env_m));
    s.initialise();
    auto& b = s.bodies();
    b[0].x = Vector3d(0.025 - 0.0035, 0.025, 0.025);  // touching
    b[1].x = Vector3d(0.025 + 0.0035, 0.025, 0.025);
    b[0].v = Vector3d(0.05, 0.1, 0);
    b[1].v = Vector3d(-0.05, -0.1, 0);
    const Vector3d L0 = angular_momentum_about_origin(s), p0 = s.mass() * (b[0].v + b[1].v);
    const double e0 = s.kinetic_energy();
    // Impulse on sphere 0 split on the normal at each step (the normal turns by ~1 degree while
    // the spheres slide past each other).
    double jn = 0;
    Vector3d jt = Vector3d::Zero();
    bool touched = false, apart = false;
    for (int k = 0; k < 4000 && !apart; ++k) {
      const Vector3d n = (b[1].x - b[0].x).normalized(), v_before = b[0].v;
      s.step();
      const Vector3d dp = s.mass() * (b[0].v - v_before);
      jn += dp.dot(n);
      jt += dp - dp.dot(n) * n;
      const double dist = (b[1].x - b[0].x).norm();
      touched |= dist < c.grain.d_env_m - 1e-6;
      apart = touched && dist > c.grain.d_env_m;
    }
    ASSERT_TRUE(apart);
    ASSERT_LT(jn, -0.05 * s.mass());  // the normal impulse happened
    EXPECT_NEAR(jt.norm() / std::abs(jn), mu, 1e-3 * mu + 1e-12) << "mu " << mu;
    if (mu == 0) EXPECT_LT(b[0].L.norm(), 1e-20);  // frictionless spheres do not spin
    else EXPECT_GT(b[0].L.norm(), 1e-12);
    EXPECT_LT((s.mass() * (b[0].v + b[1].v) - p0).norm(), 1e-15);
    EXPECT_LT((angular_momentum_about_origin(s) - L0).norm(), 1e-9 * L0.norm() + 1e-18) << "mu " << mu;
    EXPECT_LT(s.kinetic_energy(), e0);
  }
}

// Released on the flank of the sleeper (kept asleep by a high wake speed): with mu = 1 the
// sphere rolls off without slipping (a rolling ball needs tan(angle) < 7/2 mu), frictionless it
// slides without turning, and with mu = 0.02 it slips.
double slip_ratio_rolling_off(double mu) {
  test::SphereOnSleeper scene(mu, 10.0);
  EXPECT_TRUE(scene.s.bodies()[0].asleep);
  scene.place(0.17, Vector3d::Zero());  // 10 degrees from the top
  auto& b = scene.s.bodies();
  const double r = 0.5 * scene.c.grain.d_env_m;
  double ratio = -1;
  for (int k = 0; k < 200000; ++k) {
    scene.s.step();
    const Vector3d d = b[1].x - b[0].x;
    if (std::atan2(d.x(), d.z()) > 0.4) {  // 23 degrees: still in contact either way
      EXPECT_LT(d.norm(), 2 * r);
      const Vector3d n = d.normalized();
      const Vector3d w = b[1].L / (scene.s.mass() * scene.s.grain().inertia_per_mass.x());
      const Vector3d v_contact = b[1].v + w.cross(-r * n);
      ratio = v_contact.norm() / b[1].v.norm();
      break;
    }
  }
  EXPECT_TRUE(b[0].asleep) << "the resting sphere was woken";
  return ratio;
}

TEST(FrictionTest, SphereRollsOffARestingSphereWithFrictionAndSlidesWithout) {
  EXPECT_LT(slip_ratio_rolling_off(1.0), 0.05);
  EXPECT_GT(slip_ratio_rolling_off(0.02), 0.5);
  EXPECT_NEAR(slip_ratio_rolling_off(0.0), 1.0, 1e-12);
}

// Sliding over the sleeper at 5 mm/s while approaching it at only 0.7 mm/s (below the wake
// speed): with friction the sleeper is rubbed (a tangential load it would not feel asleep) and
// wakes; frictionless it sleeps on.
bool rubbed_sleeper_wakes(double mu) {
  test::SphereOnSleeper scene(mu, 2e-3);
  EXPECT_TRUE(scene.s.bodies()[0].asleep);
  const std::int64_t before = scene.s.stats().wakeups;
  scene.place(-0.14, Vector3d(0.005, 0, 0));
  for (int k = 0; k < 100; ++k) scene.s.step();
  return scene.s.stats().wakeups > before;
}

TEST(FrictionTest, RubbedSleeperWakes) {
  EXPECT_TRUE(rubbed_sleeper_wakes(0.5));
  EXPECT_FALSE(rubbed_sleeper_wakes(0.0));
}

}  // namespace
