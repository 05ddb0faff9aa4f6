// SPDX-License-Identifier: BSD-3-Clause
// Rolling resistance: a constant torque mu_r r_eff f_n against the relative rotation at a
// touching sphere pair (Ai et al., Powder Technol. 206, 269 (2011), model A), made viscous below
// the rate it would stop within ten steps, so that it never reverses the rotation it resists.
#ifndef GRAINPACK_PRECOMPUTE_DEM_CONTACT_ROLLING_HPP
#define GRAINPACK_PRECOMPUTE_DEM_CONTACT_ROLLING_HPP

#include <Eigen/Dense>
#include <algorithm>

namespace grainpack::dem::contact {

struct RollingResistance {
  double coefficient = 0;   // mu_r
  double dt_s = 0;          // the time step
  double min_inertia = 1;   // smallest principal moment of inertia of a grain, kg m^2
  bool on() const { return coefficient > 0; }
  // Torque on a body whose angular velocity relative to its partner is w_rel, at a contact of
  // effective radius r_eff (m) carrying normal force f_n (N), N m.
  Eigen::Vector3d torque(const Eigen::Vector3d& w_rel, double r_eff, double f_n) const {
    const double m_r = coefficient * r_eff * f_n, w = w_rel.norm();
    if (m_r <= 0 || w == 0) return Eigen::Vector3d::Zero();
    const double w_c = 10.0 * m_r * dt_s / min_inertia;
    return -m_r / std::max(w, w_c) * w_rel;
  }
};

}  // namespace grainpack::dem::contact

#endif  // GRAINPACK_PRECOMPUTE_DEM_CONTACT_ROLLING_HPP
