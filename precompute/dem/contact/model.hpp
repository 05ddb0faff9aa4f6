// SPDX-License-Identifier: BSD-3-Clause
// One kind of contact (grain-grain, or grain-wall) as the composition of the sub-models: normal
// spring-dashpot (normal.hpp), its damping ratio (damping.hpp), the Coulomb tangential spring
// (tangential.hpp) and rolling resistance (rolling.hpp), in the manner of LAMMPS's granular
// sub-models. The caller supplies the geometry (overlap, normal speed, the mass the contact
// moves, the tangential velocity) and sums the forces where they act.
#ifndef GRAINPACK_PRECOMPUTE_DEM_CONTACT_MODEL_HPP
#define GRAINPACK_PRECOMPUTE_DEM_CONTACT_MODEL_HPP

#include <Eigen/Dense>

#include "contact/damping.hpp"
#include "contact/normal.hpp"
#include "contact/rolling.hpp"
#include "contact/tangential.hpp"

namespace grainpack::dem::contact {

// What one touching sphere pair (or sphere and wall) exerts.
struct ContactForce {
  double damping_ratio = 1;  // fixed at the impact with lubrication: stored with the record
  double dashpot = 0;        // normal dashpot, N s/m
  double f_n = 0;            // normal force, N (> 0 repulsive)
  Eigen::Vector3d f_t = Eigen::Vector3d::Zero();  // tangential force on this body, N
  bool sliding = true;       // the tangential spring is capped (or absent): no tangential dashpot
};

struct ContactModel {
  double k_n = 0;         // normal stiffness, N/m
  double k_t = 0;         // tangential stiffness, N/m
  double friction = 0;    // Coulomb coefficient (0: no tangential spring)
  bool tension = true;    // Kelvin-Voigt: the dashpot may pull
  double dt_s = 0;
  ContactDamping damping;
  RollingResistance rolling;

  bool frictional() const { return friction > 0; }
  // overlap (m) and normal speed vn (m/s, > 0 separating) of a contact that moves the mass
  // 1 / inv_mass and shares the pair's damping by `share`; stored_ratio: its record's damping
  // ratio (null: a new contact). Frictional: xi (the stored displacement in the tangent plane)
  // becomes the one to store, advanced unless only evaluating (advance false), under the
  // tangential velocity vt of the partner relative to this body.
  ContactForce evaluate(double overlap, double vn, double inv_mass, double share, const double* stored_ratio, Eigen::Vector3d& xi,
                        const Eigen::Vector3d& vt, bool advance) const {
    ContactForce out;
    out.damping_ratio = damping.ratio(stored_ratio, vn);
    out.dashpot = normal_dashpot(share, out.damping_ratio, k_n, inv_mass);
    out.f_n = normal_force(k_n, overlap, out.dashpot, vn, tension);
    if (frictional()) out.f_t = coulomb_spring(xi, vt, k_t, tangential_dashpot(out.dashpot), friction, out.f_n, dt_s, advance, out.sliding);
    return out;
  }
  // The tangential dashpot that acts (none while sliding), for the implicit damping matrix.
  static double acting_tangential_dashpot(const ContactForce& c) { return c.sliding ? 0.0 : tangential_dashpot(c.dashpot); }
};

}  // namespace grainpack::dem::contact

#endif  // GRAINPACK_PRECOMPUTE_DEM_CONTACT_MODEL_HPP
