// SPDX-License-Identifier: BSD-3-Clause
// implicit_dashpot: each grain's dashpots act on its own velocity at the step's end. Proved here:
// it is the same contact law (it converges to the damped oscillator's exact motion as the explicit
// step does, and rests where the springs balance the weight), and it stays stable where the
// explicit dashpot does not (a frictional bed at 0.3 t_c).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "scenes.hpp"

namespace grainpack::dem {
namespace {

using Eigen::Vector3d;

// One sphere pressed into the floor by delta0, released from rest without gravity or drag,
// critically damped (e = 0): its overlap follows delta0 (1 + w t) e^(-w t) while it touches.
// Returns the largest error against that over the first `periods` 1/w, relative to delta0.
double floor_release_error(bool implicit, double dt_fraction, double periods) {
  Case c = test::free_space(1);
  c.contact.restitution = 0;
  c.contact.implicit_dashpot = implicit;
  c.integration.dt_fraction = dt_fraction;
  System s(c, make_sphere(c.grain.d_env_m));
  s.initialise();
  const double r = 0.5 * c.grain.d_env_m, delta0 = 1e-3 * r;
  auto& b = s.bodies()[0];
  b.x = Vector3d(0.025, 0.025, r - delta0);
  b.v.setZero();
  const double w = std::sqrt(c.contact.wall_stiffness_ratio * c.contact.kn_n_m / s.mass());
  double worst = 0;
  for (int k = 1; k * s.dt() * w < periods; ++k) {
    s.step();
    const double t = k * s.dt(), exact = delta0 * (1 + w * t) * std::exp(-w * t);
    worst = std::max(worst, std::abs((r - b.x.z()) - exact) / delta0);
  }
  return worst;
}

TEST(ImplicitDashpotTest, ConvergesToTheCriticallyDampedContactAsTheExplicitStepDoes) {
  // Both steps are first order: halving the step halves the error, and the implicit dashpot's
  // error is no larger than the explicit one's (it is the same law, integrated otherwise).
  const double e1 = floor_release_error(true, 0.04, 5), e2 = floor_release_error(true, 0.02, 5);
  const double x1 = floor_release_error(false, 0.04, 5), x2 = floor_release_error(false, 0.02, 5);
  EXPECT_LT(e1, 0.01);
  EXPECT_NEAR(e1 / e2, 2.0, 0.3);
  EXPECT_NEAR(x1 / x2, 2.0, 0.3);
  EXPECT_LT(e1, x1);
}

TEST(ImplicitDashpotTest, GrainRestsWhereItsSpringsCarryItsWeight) {
  // A frictional dendrite dropped on the floor: at rest, its contacts carry its weight.
  Case c = test::small_dendrite_case();
  c.scene.n_grains = 1;
  c.contact.implicit_dashpot = true;
  c.contact.friction = c.contact.wall_friction = 0.3;
  c.stopping.sleep = false;
  System s(c, make_template(c));
  s.initialise();
  auto& b = s.bodies()[0];
  b.x.z() = s.grain().bounding_radius + 1e-4;
  for (int k = 0; k < 60000; ++k) s.step();
  const auto F = s.unbalanced_forces();
  EXPECT_LT(F[0].norm(), 1e-6 * s.buoyant_weight());
  EXPECT_LT(b.v.norm(), 1e-9);
}

// Thirty frictional dendrites settling into a bed without a liquid, every contact critically
// damped, at dt = 0.3 t_c (six times the runs' step). In the bed a grain is held by several
// neighbours at once, whose dashpots add up past the explicit step's stability (ω Δt < 0.83 at
// critical damping for one contact, scripts/analysis/euler_damped_stability.py). Returns the largest
// unbalanced force over the buoyant weight after 4 s, or infinity if the step gave up (a
// non-finite state or the overlap guard).
double bed_unbalance(bool implicit) {
  Case c = test::small_dendrite_case();
  c.contact.friction = c.contact.wall_friction = 0.3;
  c.contact.restitution = 0;
  c.stopping.sleep = false;
  c.integration.dt_fraction = 0.3;
  c.integration.max_overlap_fraction = 0.95;
  c.contact.implicit_dashpot = implicit;
  System s(c, make_template(c));
  s.initialise();
  try {
    while (s.stats().time < 4.0) s.step();
  } catch (const std::runtime_error&) {
    return INFINITY;
  }
  double worst = 0;
  for (const auto& f : s.unbalanced_forces()) worst = std::max(worst, f.norm() / s.buoyant_weight());
  return worst;
}

TEST(ImplicitDashpotTest, BedComesToRestAtAStepWhereTheExplicitDashpotDoesNot) {
  // Measured (2026-12-22): the explicit step trips the overlap guard at 0.3 t_c, and at 0.2 t_c
  // its bed never rests (an unbalanced force of 6 weights after 4 s); the implicit one rests.
  EXPECT_LT(bed_unbalance(true), 1e-6);
  EXPECT_GT(bed_unbalance(false), 1.0);
}

}  // namespace
}  // namespace grainpack::dem
