// SPDX-License-Identifier: BSD-3-Clause
// Rigid-body motion helpers shared by the integrator and the free flight.
#ifndef GRAINPACK_PRECOMPUTE_DEM_MOTION_HPP
#define GRAINPACK_PRECOMPUTE_DEM_MOTION_HPP

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

namespace grainpack::dem {

// phi(z) = (1 - e^-z) / z: the weight of a relaxation over one step of z relaxation times (the
// exact drag step's, and a free flight's velocity).
inline double relaxation_weight(double z) { return z > 1e-8 ? -std::expm1(-z) / z : 1.0 - 0.5 * z; }
// q turned by `angle` about the direction of w (left as it is for angle 0).
inline void turn(Eigen::Quaterniond& q, const Eigen::Vector3d& w, double angle) {
  if (angle > 0) q = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / w.norm())) * q).normalized();
}

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_MOTION_HPP
