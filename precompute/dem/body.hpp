// SPDX-License-Identifier: BSD-3-Clause
// A grain's rigid-body state: what a checkpoint saves of it.
#ifndef GRAINPACK_PRECOMPUTE_DEM_BODY_HPP
#define GRAINPACK_PRECOMPUTE_DEM_BODY_HPP

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cstdint>

namespace grainpack::dem {

struct Body {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // centre of mass, m
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d L = Eigen::Vector3d::Zero();  // angular momentum (world frame), kg m^2/s
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // body -> world
  std::int32_t asleep = 0;
  std::int32_t calm_steps = 0;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_BODY_HPP
