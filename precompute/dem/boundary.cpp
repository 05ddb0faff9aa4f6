// SPDX-License-Identifier: BSD-3-Clause
#include "boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace grainpack::dem {

Boundary::Boundary(bool periodic, const std::array<double, 3>& domain_m, double cell_m)
    : periodic_(periodic), L_(domain_m), cell_(cell_m), cell_x_(cell_m), cell_y_(cell_m) {
  if (!periodic_) return;
  const int nx = int(L_[0] / cell_), ny = int(L_[1] / cell_);
  if (nx < 3 || ny < 3)
    throw std::runtime_error("lateral = periodic needs domain_m x and y of at least 3 neighbour cells (" + std::to_string(3 * cell_) +
                             " m: 3 x (2 bounding radii + list skin)), so that a grain meets one image of each neighbour");
  cell_x_ = L_[0] / nx;
  cell_y_ = L_[1] / ny;
}

int Boundary::lateral_cells(int axis) const {
  if (periodic_) return static_cast<int>(std::lround(L_[axis] / (axis == 0 ? cell_x_ : cell_y_)));
  return std::max(1, int(L_[axis] / cell_));
}

int Boundary::cell_of(double x, double size, int n) const {
  if (!periodic_) return std::clamp(int(x / size), 0, n - 1);
  const int c = static_cast<int>(std::floor(x / size)) % n;
  return c < 0 ? c + n : c;
}

Eigen::Vector3d Boundary::image_shift(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  if (!periodic_) return Eigen::Vector3d::Zero();
  const double lx = L_[0], ly = L_[1];
  return Eigen::Vector3d(-lx * std::round((to.x() - from.x()) / lx), -ly * std::round((to.y() - from.y()) / ly), 0);
}

double Boundary::wrapped_x(const Eigen::Vector3d& p) const {
  const double lx = L_[0];
  return periodic_ ? p.x() - lx * std::floor(p.x() / lx) : p.x();
}

void Boundary::wall_gaps(const Eigen::Vector3d& p, double gaps[5]) const {
  const double inf = std::numeric_limits<double>::infinity();
  gaps[0] = periodic_ ? inf : p.x();
  gaps[1] = periodic_ ? inf : L_[0] - p.x();
  gaps[2] = periodic_ ? inf : p.y();
  gaps[3] = periodic_ ? inf : L_[1] - p.y();
  gaps[4] = p.z();
}

}  // namespace grainpack::dem
