// SPDX-License-Identifier: BSD-3-Clause
// The DEM's smaller parts alone (docs/dem_design.md): the flight schedule, the sleep rule, the
// fluid coupling's terms and the grains' poses, each without a System.
#include <gtest/gtest.h>

#include <cmath>

#include "flight.hpp"
#include "fluid.hpp"
#include "grain.hpp"
#include "poses.hpp"
#include "sleep.hpp"

namespace {

using namespace grainpack::dem;
using Eigen::Vector3d;

TEST(FlightScheduleTest, BoundariesReachAndLanding) {
  FlightSchedule f;
  f.span_steps = 4;
  f.reset(3);
  EXPECT_TRUE(f.synchronous(8));
  EXPECT_FALSE(f.synchronous(9));
  EXPECT_TRUE(f.boundary(8));
  EXPECT_FALSE(f.boundary(9));
  // The reach: twice the bound on how far two spheres close in K dt, 2 (2 v K dt + a (K dt)^2).
  f.begin(0.1, 10.0, 1e-3, 1.0);
  EXPECT_DOUBLE_EQ(f.reach, 2 * (2 * 0.1 * 4e-3 + 10.0 * 4e-3 * 4e-3));
  EXPECT_TRUE(f.classify);
  f.begin(0.1, 10.0, 1e-3, 2 * f.reach - 1e-12);  // a reach beyond half the skin flies nothing
  EXPECT_FALSE(f.classify);
  // A grain that took off at step 8 flies until 12; one touched early lands at the next step.
  f.begin(0.1, 10.0, 1e-3, 1.0);
  f.land_step[0] = 12;
  f.land_step[1] = 12;
  f.cut_short[1] = 1;
  EXPECT_TRUE(f.flying_at(0, 9));
  std::int64_t flights = 0, cut = 0;
  f.end_step(8, flights, cut);
  EXPECT_EQ(flights, 2);
  EXPECT_EQ(cut, 1);
  EXPECT_EQ(f.land_step[1], 9);
  EXPECT_EQ(f.cut_short[1], 0);
  EXPECT_TRUE(f.flying_at(0, 11));
  EXPECT_FALSE(f.flying_at(0, 12));
}

TEST(SleepRuleTest, CalmForTheStepsInARowThenAsleep) {
  const SleepRule rule{true, 1e-3, 0.05, 3};
  Body b;
  const Vector3d still = Vector3d::Zero(), small_force(0, 0, 0.01);
  EXPECT_FALSE(rule.falls_asleep(b, still, 0.01, small_force, 1.0));
  EXPECT_FALSE(rule.falls_asleep(b, still, 0.01, small_force, 1.0));
  // A push (force above the fraction of the weight) starts the count again.
  EXPECT_FALSE(rule.falls_asleep(b, still, 0.01, Vector3d(0, 0, 0.1), 1.0));
  EXPECT_EQ(b.calm_steps, 0);
  // So does a rotation whose speed at the bounding radius exceeds the sleep speed.
  EXPECT_FALSE(rule.falls_asleep(b, Vector3d(0, 0, 0.2), 0.01, small_force, 1.0));
  EXPECT_EQ(b.calm_steps, 0);
  for (int k = 0; k < 2; ++k) EXPECT_FALSE(rule.falls_asleep(b, still, 0.01, small_force, 1.0));
  EXPECT_TRUE(rule.falls_asleep(b, still, 0.01, small_force, 1.0));
}

TEST(FluidCouplingTest, TermsOfTheLiquidAndOfTheDryBackgroundDrag) {
  FluidCoupling dry;
  dry.dry_mass = 2e-3;
  dry.mean_inertia = 1e-8;
  dry.drag_time_s = 0.01;
  Body b;
  b.v = Vector3d(0, 0, -0.05);
  FluidTerms t = dry.terms(b);
  EXPECT_EQ(t.mass, 2e-3);
  EXPECT_DOUBLE_EQ(t.beta, 2e-3 / 0.01);      // velocity relaxes as exp(-t / tau)
  EXPECT_DOUBLE_EQ(t.beta_r, 1e-8 / 0.01);
  EXPECT_EQ(t.u, Vector3d::Zero());
  dry.drag_time_s = 0;
  EXPECT_EQ(dry.terms(b).beta, 0.0);
  // In a Stokes liquid, no slabs: beta = 3 pi mu d, the mass with its added mass.
  FluidCoupling wet;
  wet.liquid.on = true;
  wet.liquid.translational_mass = 3e-3;
  wet.liquid.rotational_drag = 4e-7;
  wet.drag = DragModel{DragLaw::stokes, false, 1262, 1.18, 7e-3};
  t = wet.terms(b);
  EXPECT_EQ(t.mass, 3e-3);
  EXPECT_NEAR(t.beta, 3 * 3.14159265358979 * 1.18 * 7e-3, 1e-9);
  EXPECT_EQ(t.beta_r, 4e-7);
  // Hindered: the slabs' liquid velocity enters (a closed column: the liquid rises where grains fall).
  wet.hindered = true;
  wet.grain_volume = 1e-7, wet.floor_area = 1e-4, wet.slab_height = 7e-3;
  wet.prepare(2);
  Body falling;
  falling.x = Vector3d(0, 0, 0.01);
  falling.v = Vector3d(0, 0, -0.05);
  wet.record(0, falling);
  wet.record(1, falling);
  wet.build_slabs();
  EXPECT_GT(wet.terms(falling).u.z(), 0.0);
}

TEST(GrainPosesTest, PoseAndAngularVelocityFromTheBody) {
  const GrainTemplate sphere = make_sphere(7e-3);
  GrainPoses p;
  const Vector3d inertia(1e-8, 2e-8, 3e-8);
  p.configure(sphere, inertia, false, false);
  p.reset(1);
  Body b;
  b.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()));
  b.L = Vector3d(1e-9, -2e-9, 5e-10);
  const Eigen::Matrix3d& R = p.update_pose(0, b);
  EXPECT_TRUE(R.isApprox(b.q.toRotationMatrix(), 1e-15));
  // omega = R I^-1 R^T L, and the cached one is the one omega_of gives.
  const Vector3d want = R * (R.transpose() * b.L).cwiseQuotient(inertia);
  EXPECT_TRUE(p.omega[0].isApprox(want, 1e-14));
  EXPECT_TRUE(p.omega_of(b).isApprox(want, 1e-14));
  EXPECT_TRUE((p.inv_inertia[0] * b.L).isApprox(want, 1e-12));
  // The placed spheres sit at x + R p.
  b.x = Vector3d(0.01, 0.02, 0.03);
  p.update_world(0, b);
  ASSERT_EQ(p.spheres[0].size(), sphere.spheres.size());
  EXPECT_TRUE(p.spheres[0][0].isApprox(b.x + R * sphere.spheres[0].pos, 1e-15));
}

}  // namespace
