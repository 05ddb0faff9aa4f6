// SPDX-License-Identifier: BSD-3-Clause
// The box's lateral boundary as one policy: semirigid side walls (the paper's box) or x and y
// periodic (a bulk bed; the floor stays a wall). Everything that differs between the two lives
// here: the grain-level cell grid across the width, the neighbour cells of a cell, the minimum
// image of a partner, the wrapped lateral position, and the gaps to the walls.
#ifndef GRAINPACK_PRECOMPUTE_DEM_BOUNDARY_HPP
#define GRAINPACK_PRECOMPUTE_DEM_BOUNDARY_HPP

#include <Eigen/Dense>
#include <algorithm>
#include <array>

namespace grainpack::dem {

class Boundary {
 public:
  Boundary() = default;
  // cell_m: the grain-level cell (2 bounding radii + list skin). Periodic: the width over a
  // whole number of cells, at least 3 each way (so that the 3 x 3 neighbour cells are distinct
  // and a grain meets one image of each neighbour); throws otherwise.
  Boundary(bool periodic, const std::array<double, 3>& domain_m, double cell_m);

  bool periodic() const { return periodic_; }
  double cell() const { return cell_; }      // m, vertically (and laterally with walls)
  double cell_x() const { return cell_x_; }  // m, across the width
  double cell_y() const { return cell_y_; }
  double domain_height() const { return L_[2]; }  // m
  // Grain-level cells across the width along x (axis 0) or y (1).
  int lateral_cells(int axis) const;
  // The cell of lateral coordinate x among n of the given size: clamped with walls, wrapped when periodic.
  int cell_of(double x, double size, int n) const;
  // The neighbour cells lo..hi of cell i among n: clipped at walls; wrapped (three distinct
  // ones, indices taken modulo n by the caller) when periodic.
  void neighbour_cells(int i, int n, int& lo, int& hi) const {
    lo = periodic_ ? i - 1 : std::max(0, i - 1);
    hi = periodic_ ? i + 1 : std::min(n - 1, i + 1);
  }
  // The lattice vector (multiples of the box's x and y widths; zero with walls) that brings
  // `to` nearest `from`. Positions are never wrapped, so a list's images stay valid.
  Eigen::Vector3d image_shift(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  // x, wrapped into the box when periodic.
  double wrapped_x(const Eigen::Vector3d& p) const;
  // A side wall within r of point p (never, periodic).
  bool near_side_wall(const Eigen::Vector3d& p, double r) const {
    return !periodic_ && (p.x() < r || p.x() > L_[0] - r || p.y() < r || p.y() > L_[1] - r);
  }
  // Distances from p to the walls x = 0, x = Lx, y = 0, y = Ly and the floor (the side walls'
  // infinite when periodic).
  void wall_gaps(const Eigen::Vector3d& p, double gaps[5]) const;
  // How far from the side walls a grain's centre is placed: its bounding radius, none periodic.
  double placement_margin(double bounding_radius) const { return periodic_ ? 0.0 : bounding_radius; }

 private:
  bool periodic_ = false;
  std::array<double, 3> L_ = {0, 0, 0};
  double cell_ = 0, cell_x_ = 0, cell_y_ = 0;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_BOUNDARY_HPP
