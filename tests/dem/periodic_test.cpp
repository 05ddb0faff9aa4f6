// SPDX-License-Identifier: BSD-3-Clause
// Lateral periodic boundaries: contacts across the box edge are the same as inside it, the set-up
// leaves no overlap with any image, the tessellation tiles the periodic box, and a resumed run
// crossing the edge equals an uninterrupted one.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "case_file.hpp"
#include "grain.hpp"
#include "measure.hpp"
#include "run.hpp"
#include "scenes.hpp"
#include "system.hpp"

namespace {

using namespace grainpack::dem;
using Eigen::Vector3d;

Case periodic_box(int n) {
  Case c = test::free_space(n);
  c.scene.lateral = Lateral::periodic;
  c.scene.domain_m = {0.035, 0.035, 0.05};  // 3 neighbour cells of 1.5 d for 7 mm spheres
  return c;
}

// Two spheres approaching head-on: once across the x edge of a periodic box, once in its middle.
// The collision must be the same to rounding.
TEST(PeriodicTest, ContactAcrossTheEdgeEqualsOneInside) {
  auto collide = [](double x_centre, const char* lateral) {
    Case c = periodic_box(2);
    c.scene.lateral = test::named<Lateral>(lateral);
    c.contact.restitution = 0.3;
    System s(c, make_sphere(c.grain.d_env_m));
    s.initialise();
    auto& b = s.bodies();
    const double L = c.scene.domain_m[0];
    auto wrap = [&](double x) { return x - L * std::floor(x / L); };
    b[0].x = Vector3d(wrap(x_centre - 0.005), 0.0175, 0.025);
    b[1].x = Vector3d(wrap(x_centre + 0.005), 0.0175, 0.025);
    b[0].v = Vector3d(0.05, 0, 0);
    b[1].v = Vector3d(-0.05, 0, 0);
    for (int k = 0; k < 4000; ++k) s.step();
    return std::pair<Vector3d, Vector3d>(b[0].v, b[1].v);
  };
  const auto inside = collide(0.0175, "periodic"), across = collide(0.0, "periodic");
  ASSERT_LT(inside.first.x(), -0.005) << "no rebound inside";  // rebounded at e = 0.3
  EXPECT_NEAR(across.first.x(), inside.first.x(), 1e-12);
  EXPECT_NEAR(across.second.x(), inside.second.x(), 1e-12);
  EXPECT_NEAR(inside.first.x(), -0.3 * 0.05, 0.002);
}

TEST(PeriodicTest, NarrowBoxIsRefusedWithTheWidthItNeeds) {
  Case c = periodic_box(2);
  c.scene.domain_m = {0.02, 0.03, 0.05};
  try {
    System s(c, make_sphere(c.grain.d_env_m));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 neighbour cells"), std::string::npos) << e.what();
  }
  // And the key itself is checked.
  EXPECT_THROW(parse_case("shape = sphere\nn_grains = 2\ndomain_m = 0.1 0.1 0.1\nlateral = torus\n", "x.case"), std::runtime_error);
}

TEST(PeriodicTest, SetupLeavesNoOverlapWithAnyImage) {
  Case c = periodic_box(60);
  c.integration.gravity_m_s2 = 9.81;
  const auto owned = test::placed_dendrites(c, 60, 60, {0.04, 0.04, 0.08}, 60);
  System& s = *owned;
  bool outside_margin = false;
  for (const auto& b : s.bodies()) outside_margin |= b.x.x() < s.grain().bounding_radius || b.x.x() > 0.04 - s.grain().bounding_radius;
  EXPECT_TRUE(outside_margin) << "periodic placement should use the whole width";
  test::expect_weight_only(s);
}

TEST(PeriodicTest, CellsTileThePeriodicBoxWithCentresOutsideIt) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.1);  // unwrapped: up to one box off
  std::uniform_real_distribution<double> z(0.001, 0.049);
  std::vector<Vector3d> c;
  for (int k = 0; k < 300; ++k) c.emplace_back(u(rng), u(rng), z(rng));
  const std::array<double, 3> L = {0.05, 0.05, 0.05};
  EXPECT_NEAR(total_cell_volume(c, L, true), 0.05 * 0.05 * 0.05, 1e-12);
  // Omega spanning the whole width holds every centre.
  const auto r = packing_in_box(c, 1e-7, L, {0, 0.05, 0, 0.05, 0, 0.05}, 1, true);
  EXPECT_EQ(r.n_cells, 300);
}

// A region a hair wider than the periodic box (omega_d = 14.1421 d in a 14.1421 d box: 1.7e-7 m
// over), and a centre in the overhang: every centre counted once, and no crash (voro++
// dereferenced a null image block here before the region was clipped to the box).
TEST(PeriodicTest, RegionPastThePeriodicWidthCountsEachCellOnce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 0.05);
  std::vector<Vector3d> c;
  for (int k = 0; k < 300; ++k) c.emplace_back(u(rng), u(rng), 0.001 + 0.048 * u(rng) / 0.05);
  c.emplace_back(1e-9, 0.02, 0.025);        // within the overhang of x = L, once wrapped
  c.emplace_back(0.03, 0.05 - 1e-9, 0.02);  // and below the overhang of y = 0
  const std::array<double, 3> L = {0.05, 0.05, 0.05};
  const auto whole = packing_in_box(c, 1e-7, L, {0, 0.05, 0, 0.05, 0, 0.05}, 1, true);
  const auto over = packing_in_box(c, 1e-7, L, {-1.7e-7, 0.05 + 1.7e-7, -1.7e-7, 0.05 + 1.7e-7, 0, 0.05}, 1, true);
  EXPECT_EQ(whole.n_cells, 302);
  EXPECT_EQ(over.n_cells, 302);
  EXPECT_EQ(over.g, whole.g);
}

TEST(PeriodicTest, ResumedRunAcrossTheEdgeEqualsUninterruptedRun) {
  Case c = periodic_box(30);
  c.integration.gravity_m_s2 = 9.81;
  c.integration.drag_time_s = 0.05;
  c.contact.friction = 0.3;
  c.scene.domain_m = {0.035, 0.035, 0.06};
  System a(c, make_sphere(c.grain.d_env_m));
  a.initialise();
  for (auto& b : a.bodies()) b.v.x() = 0.3;  // a drift that carries grains over the edge
  for (int k = 0; k < 3000; ++k) a.step();
  const std::string ck = (std::filesystem::temp_directory_path() / "grainpack_periodic.ckpt").string();
  a.save(ck);
  for (int k = 0; k < 3000; ++k) a.step();
  System b(c, make_sphere(c.grain.d_env_m));
  b.load(ck);
  for (int k = 0; k < 3000; ++k) b.step();
  bool crossed = false;
  for (std::size_t g = 0; g < a.bodies().size(); ++g) {
    EXPECT_EQ(a.bodies()[g].x, b.bodies()[g].x) << g;
    EXPECT_EQ(a.bodies()[g].v, b.bodies()[g].v) << g;
    crossed |= a.bodies()[g].x.x() > c.scene.domain_m[0];
  }
  EXPECT_TRUE(crossed) << "no grain crossed the edge: the test tests nothing";
}

}  // namespace
