// SPDX-License-Identifier: BSD-3-Clause
// Multirate stepping (free_flight_steps): a flight is the exact free motion, a grain about to be
// touched does not fly, no flier is touched in a settling bed, and checkpoints and the case
// file treat it as a numerical input of its own.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "case_file.hpp"
#include "scenes.hpp"
#include "system.hpp"

namespace {

using namespace grainpack::dem;
using Eigen::Vector3d;

// A coarse dendrite falling from rest under gravity and the background drag, spinning: the dry
// model's free motion is m dv/dt = m g - m v / tau, dL/dt = -L / tau, solved here in closed form.
struct FreeDendrite {
  Case c;
  System s;
  explicit FreeDendrite(int flight_steps) : c(scene(flight_steps)), s(c, make_template(c)) {
    s.initialise();
    s.bodies()[0].x = Vector3d(0.5, 0.5, 9.0);
    s.bodies()[0].v.setZero();
    s.bodies()[0].L = Vector3d(1, 2, -1).normalized() * 3e-9;
    s.bodies()[0].q.setIdentity();
  }
  static Case scene(int flight_steps) {
    Case c = test::free_space(1);
    c.grain.shape = Shape::dendrite;
    c.grain.n_spheres = 20;
    c.scene.domain_m = {1.0, 1.0, 10.0};
    c.integration.gravity_m_s2 = 9.81;
    c.integration.drag_time_s = 0.005;  // terminal speed 5 cm/s: slow enough to fly at every boundary
    c.integration.free_flight_steps = flight_steps;
    return c;
  }
};

TEST(FreeFlightTest, FlightIsTheExactFreeMotion) {
  const int K = 16, flights = 200;
  FreeDendrite one(1), multi(K);
  const Vector3d L0 = one.s.bodies()[0].L;
  for (int k = 0; k < K * flights; ++k) {
    one.s.step();
    multi.s.step();
  }
  ASSERT_TRUE(multi.s.synchronous());
  EXPECT_EQ(multi.s.stats().flights, flights) << "far from everything, it flies at every boundary";
  EXPECT_EQ(multi.s.stats().flights_cut_short, 0);
  const double tau = 0.005, g = 9.81, t = K * flights * multi.s.dt(), decay = std::exp(-t / tau);
  const double v_exact = -g * tau * (1 - decay), z_exact = 9.0 - g * tau * (t - tau * (1 - decay));
  const auto& b = multi.s.bodies()[0];
  EXPECT_NEAR(b.v.z(), v_exact, 1e-12 * std::abs(v_exact));
  EXPECT_NEAR(b.x.z(), z_exact, 1e-12 * 9.0);
  EXPECT_NEAR((b.L - L0 * decay).norm(), 0, 1e-12 * L0.norm());
  // Rotation about the fixed axis of L, by the integral of omega: |omega_0| tau (1 - e^(-t/tau)).
  const double I = one.s.grain().inertia_per_mass.mean() * one.s.mass();
  const double angle_exact = L0.norm() / I * tau * (1 - decay);
  EXPECT_NEAR(b.q.angularDistance(Eigen::Quaterniond::Identity()), angle_exact, 1e-9 * angle_exact);
  // The single-rate step is first order in dt: it is further off than the flights.
  const auto& b1 = one.s.bodies()[0];
  EXPECT_GT(std::abs(b1.x.z() - z_exact), 1e3 * std::abs(b.x.z() - z_exact) + 1e-9);
  EXPECT_NEAR(b1.x.z(), z_exact, 1e-2 * std::abs(9.0 - z_exact));
}

// Two spheres closing head-on from far apart: they fly until the gap falls within the reach, then
// collide at the contact step. Had either flown into the other, the rebound and the deepest
// overlap would differ from the single-rate run's.
struct HeadOn {
  double v_after, max_overlap;
  std::int64_t flights, cut_short;
};
HeadOn head_on(int flight_steps) {
  Case c = test::free_space(2);
  c.contact.restitution = 0.5;
  c.integration.free_flight_steps = flight_steps;
  c.scene.domain_m = {0.2, 0.05, 0.05};
  System s(c, make_sphere(c.grain.d_env_m));
  s.initialise();
  auto& b = s.bodies();
  b[0].x = Vector3d(0.1 - 0.02, 0.025, 0.025);
  b[1].x = Vector3d(0.1 + 0.02, 0.025, 0.025);
  b[0].v = Vector3d(0.05, 0, 0);
  b[1].v = Vector3d(-0.05, 0, 0);
  for (int k = 0; k < 64 * 400; ++k) s.step();
  return {b[1].v.x(), s.stats().max_overlap_frac, s.stats().flights, s.stats().flights_cut_short};
}

TEST(FreeFlightTest, GrainAboutToBeTouchedDoesNotFly) {
  const HeadOn one = head_on(1), multi = head_on(64);
  EXPECT_GT(multi.flights, 20) << "the approach should be flown";
  EXPECT_EQ(multi.cut_short, 0);
  EXPECT_GT(one.v_after, 0.02) << "no rebound in the reference";
  EXPECT_NEAR(multi.v_after, one.v_after, 1e-9 * one.v_after);
  EXPECT_NEAR(multi.max_overlap, one.max_overlap, 1e-6 * one.max_overlap);
}

// A settling bed of dendrites with friction: grains fly while they fall, no flier is touched
// before it lands, and a run resumed from a checkpoint continues bit for bit.
TEST(FreeFlightTest, SettlingBedFliesAndResumesBitForBit) {
  Case c = test::small_dendrite_case();
  c.contact.friction = 0.3;
  c.integration.free_flight_steps = 16;
  System a(c, make_template(c));
  a.initialise();
  for (int k = 0; k < 8000; ++k) a.step();
  EXPECT_GT(a.stats().flights, 30 * 8000 / 16 / 10) << "too few flights while the grains fall";
  EXPECT_EQ(a.stats().flights_cut_short, 0);
  EXPECT_EQ(a.stats().far_pairs_found_touching, 0);
  const std::string ck = (std::filesystem::temp_directory_path() / "grainpack_free_flight.ckpt").string();
  a.step();
  EXPECT_FALSE(a.synchronous());
  EXPECT_THROW(a.save(ck), std::logic_error) << "a checkpoint inside a flight";
  while (!a.synchronous()) a.step();
  a.save(ck);
  for (int k = 0; k < 3000; ++k) a.step();
  System b(c, make_template(c));
  b.load(ck);
  for (int k = 0; k < 3000; ++k) b.step();
  test::expect_same_grains(a, b);
  std::filesystem::remove(ck);
  // The overlap stays that of the single-rate bed's order (flights do not collide).
  Case c1 = c;
  c1.integration.free_flight_steps = 1;
  System r(c1, make_template(c1));
  r.initialise();
  for (int k = 0; k < 11000; ++k) r.step();
  EXPECT_LT(a.stats().max_overlap_frac, 1.5 * r.stats().max_overlap_frac);
}

// Between boundaries the pairs found far at the last one are not tested: their force is zero, so
// the trajectory is the same bit for bit as with every pair tested at every step.
TEST(FreeFlightTest, SkippingFarPairsChangesNothing) {
  Case c = test::small_dendrite_case();
  c.contact.friction = 0.3;
  c.integration.free_flight_steps = 16;
  System a(c, make_template(c)), b(c, make_template(c));
  a.initialise();
  b.initialise();
  b.skip_far_pairs(false);
  for (int k = 0; k < 9600; ++k) {
    a.step();
    b.step();
  }
  test::expect_same_grains(a, b);
  EXPECT_EQ(a.stats().contact_evals, b.stats().contact_evals);
  EXPECT_EQ(a.stats().far_pairs_found_touching, 0);
}

TEST(FreeFlightTest, CaseKeyIsCheckedAndHashedOnlyWhenOn) {
  const std::string base = "shape = sphere\nn_grains = 10\ndomain_m = 0.05 0.05 0.1\n";
  const auto h = case_hash(parse_case(base, "a"));
  EXPECT_EQ(case_hash(parse_case(base + "free_flight_steps = 1\n", "b")), h) << "results made before the key still match";
  EXPECT_NE(case_hash(parse_case(base + "free_flight_steps = 8\n", "c")), h);
  for (const char* bad : {"0", "2.5", "5000", "many"}) {
    try {
      parse_case(base + "free_flight_steps = " + bad + "\n", "case.txt");
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("free_flight_steps"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("case.txt"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
