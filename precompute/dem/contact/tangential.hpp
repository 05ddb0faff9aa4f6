// SPDX-License-Identifier: BSD-3-Clause
// Tangential contact law: a spring-dashpot in the tangent plane capped by Coulomb's mu f_n
// (Cundall & Strack, Geotechnique 29, 47 (1979)). The spring's displacement is the contact's
// memory: stored between steps (springs.hpp), turned into the current tangent plane each step.
#ifndef GRAINPACK_PRECOMPUTE_DEM_CONTACT_TANGENTIAL_HPP
#define GRAINPACK_PRECOMPUTE_DEM_CONTACT_TANGENTIAL_HPP

#include <Eigen/Dense>
#include <algorithm>

namespace grainpack::dem::contact {

// xi with its component along the unit normal n removed (the stored displacement brought into
// the current tangent plane).
inline Eigen::Vector3d in_tangent_plane(const Eigen::Vector3d& xi, const Eigen::Vector3d& n) { return xi - xi.dot(n) * n; }

// The tangential force on this body, N. xi: the stored displacement, already in the tangent
// plane; vt: the partner's (or the wall's) tangential velocity relative to this body; kt, gt:
// spring (N/m) and dashpot (N s/m); friction: Coulomb's coefficient; f_n: the normal force. Leaves in xi
// the displacement to store (advanced by vt dt unless only evaluating). sliding: set where the
// force is capped (its dashpot then does not act).
inline Eigen::Vector3d coulomb_spring(Eigen::Vector3d& xi, const Eigen::Vector3d& vt, double kt, double gt, double friction, double f_n,
                                      double dt, bool advance, bool& sliding) {
  if (advance) xi += vt * dt;
  Eigen::Vector3d ft = kt * xi + gt * vt;
  const double cap = friction * std::max(0.0, f_n), ftn = ft.norm();
  sliding = ftn > cap;
  if (sliding) {  // sliding: the spring holds just the Coulomb force
    ft *= ftn > 0 ? cap / ftn : 0.0;
    xi = (ft - gt * vt) / kt;
  }
  return ft;
}

// The tangential dashpot of a contact whose normal dashpot is gn: half of it (the ratio the
// validated runs used), and none while the spring slides.
inline double tangential_dashpot(double gn) { return 0.5 * gn; }

}  // namespace grainpack::dem::contact

#endif  // GRAINPACK_PRECOMPUTE_DEM_CONTACT_TANGENTIAL_HPP
