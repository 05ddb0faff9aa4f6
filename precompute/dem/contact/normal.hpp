// SPDX-License-Identifier: BSD-3-Clause
// Normal contact law: a linear spring-dashpot between two contact spheres, or a sphere and a wall.
// The dashpot is set from the mass the contact actually moves (translation and rotation of both
// bodies at the contact point), so that a restitution holds at every contact, tip contacts of a
// dendrite included. Two grains touching through n sphere pairs at once share one critical
// damping (each pair's dashpot gets 1/sqrt(n) of its own): the stiffness grows as n, the damping
// rate as n^(3/2), so without the share a face contact is n-fold overdamped and the explicit
// step oscillates.
#ifndef GRAINPACK_PRECOMPUTE_DEM_CONTACT_NORMAL_HPP
#define GRAINPACK_PRECOMPUTE_DEM_CONTACT_NORMAL_HPP

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grainpack::dem::contact {

// Dashpot coefficient, N s/m: share * damping_ratio * 2 sqrt(k m), m = 1 / inv_mass the mass
// the contact moves (kg), k its stiffness (N/m), share 1/sqrt(touching sphere pairs).
inline double normal_dashpot(double share, double damping_ratio, double k_n_m, double inv_mass) {
  return share * damping_ratio * 2.0 * std::sqrt(k_n_m / inv_mass);
}

// Normal force along the contact normal, N (> 0 pushes the bodies apart): k delta - g vn for
// overlap delta (m) and normal speed vn (m/s, > 0 separating). tension: classical Kelvin-Voigt
// (the dashpot may pull inside the overlap: zero restitution at critical damping); otherwise
// clamped at zero.
inline double normal_force(double k_n_m, double overlap_m, double dashpot, double vn, bool tension) {
  const double f_kv = k_n_m * overlap_m - dashpot * vn;
  return tension ? f_kv : std::max(0.0, f_kv);
}

// Contact duration of the undamped spring at mass m_eff and stiffness k (half period), s.
inline double contact_time(double m_eff, double k) { return std::numbers::pi * std::sqrt(m_eff / k); }

}  // namespace grainpack::dem::contact

#endif  // GRAINPACK_PRECOMPUTE_DEM_CONTACT_NORMAL_HPP
