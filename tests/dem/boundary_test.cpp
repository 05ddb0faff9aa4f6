// SPDX-License-Identifier: BSD-3-Clause
// The lateral boundary policy alone (precompute/dem/boundary.hpp): walls against periodic.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "boundary.hpp"

namespace {

using grainpack::dem::Boundary;
using Eigen::Vector3d;

TEST(BoundaryTest, WallsClampAndPeriodicWraps) {
  const Boundary walls(false, {0.1, 0.1, 0.3}, 0.03), periodic(true, {0.1, 0.1, 0.3}, 0.03);
  EXPECT_EQ(walls.lateral_cells(0), 3);
  EXPECT_EQ(periodic.lateral_cells(0), 3);
  EXPECT_DOUBLE_EQ(periodic.cell_x(), 0.1 / 3);  // the width over a whole number of cells
  EXPECT_EQ(walls.cell_of(-0.01, 0.03, 3), 0);
  EXPECT_EQ(walls.cell_of(0.2, 0.03, 3), 2);
  EXPECT_EQ(periodic.cell_of(-0.01, periodic.cell_x(), 3), 2);
  EXPECT_EQ(periodic.cell_of(0.11, periodic.cell_x(), 3), 0);
  int lo, hi;
  walls.neighbour_cells(0, 3, lo, hi);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 1);
  periodic.neighbour_cells(0, 3, lo, hi);
  EXPECT_EQ(lo, -1);
  EXPECT_EQ(hi, 1);
}

TEST(BoundaryTest, MinimumImageAndWrappedPosition) {
  const Boundary walls(false, {0.1, 0.1, 0.3}, 0.03), periodic(true, {0.1, 0.1, 0.3}, 0.03);
  const Vector3d a(0.005, 0.05, 0.01), b(0.095, 0.05, 0.01);
  EXPECT_EQ(walls.image_shift(a, b), Vector3d::Zero());
  EXPECT_NEAR((b + periodic.image_shift(a, b) - a).norm(), 0.01, 1e-15);
  EXPECT_NEAR(periodic.wrapped_x(Vector3d(0.13, 0, 0)), 0.03, 1e-15);
  EXPECT_EQ(walls.wrapped_x(Vector3d(0.13, 0, 0)), 0.13);
}

TEST(BoundaryTest, SideWallsExistOnlyWithWalls) {
  const Boundary walls(false, {0.1, 0.1, 0.3}, 0.03), periodic(true, {0.1, 0.1, 0.3}, 0.03);
  const Vector3d p(0.002, 0.05, 0.04);
  EXPECT_TRUE(walls.near_side_wall(p, 0.003));
  EXPECT_FALSE(periodic.near_side_wall(p, 0.003));
  double g[5];
  walls.wall_gaps(p, g);
  EXPECT_DOUBLE_EQ(g[0], 0.002);
  EXPECT_DOUBLE_EQ(g[1], 0.098);
  EXPECT_DOUBLE_EQ(g[4], 0.04);
  periodic.wall_gaps(p, g);
  for (int w = 0; w < 4; ++w) EXPECT_TRUE(std::isinf(g[w]));
  EXPECT_DOUBLE_EQ(g[4], 0.04);
  EXPECT_EQ(walls.placement_margin(0.004), 0.004);
  EXPECT_EQ(periodic.placement_margin(0.004), 0.0);
}

TEST(BoundaryTest, PeriodicNeedsThreeCellsAcross) {
  EXPECT_THROW(Boundary(true, {0.05, 0.1, 0.3}, 0.03), std::runtime_error);
  EXPECT_NO_THROW(Boundary(false, {0.05, 0.1, 0.3}, 0.03));
}

}  // namespace
