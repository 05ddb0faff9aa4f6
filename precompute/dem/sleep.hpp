// SPDX-License-Identifier: BSD-3-Clause
// Sleeping: a grain that has been calm (slow, slowly turning and nearly balanced) for a number of
// steps in a row is frozen until a contact wakes it (contact.cpp: hit or rubbed faster than the
// wake speed). Off below St = 10, where it froze creeping grains (docs/validation.md).
#ifndef GRAINPACK_PRECOMPUTE_DEM_SLEEP_HPP
#define GRAINPACK_PRECOMPUTE_DEM_SLEEP_HPP

#include <Eigen/Dense>

#include "body.hpp"

namespace grainpack::dem {

struct SleepRule {
  bool on = true;
  double speed_m_s = 2e-4;      // below it: the centre's speed, and the rotation's at the bounding radius
  double force_fraction = 0.05; // the resultant force below this of the weight
  int steps = 400;              // calm steps in a row
  // After grain b's step with angular velocity w (bounding radius r_m, resultant force F, weight
  // N): counts its calm steps; true when it falls asleep now.
  bool falls_asleep(Body& b, const Eigen::Vector3d& w, double r_m, const Eigen::Vector3d& F, double weight) const {
    const bool calm = b.v.norm() < speed_m_s && w.norm() * r_m < speed_m_s && F.norm() < force_fraction * weight;
    b.calm_steps = calm ? b.calm_steps + 1 : 0;
    return b.calm_steps >= steps;
  }
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_SLEEP_HPP
