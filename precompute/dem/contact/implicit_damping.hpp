// SPDX-License-Identifier: BSD-3-Clause
// A contact's dashpots as a damping matrix on a body's own (v, omega), for implicit_dashpot: the
// integrator then solves (M / phi + dt C) dV = dt G so that they act at the step's end velocity.
#ifndef GRAINPACK_PRECOMPUTE_DEM_CONTACT_IMPLICIT_DAMPING_HPP
#define GRAINPACK_PRECOMPUTE_DEM_CONTACT_IMPLICIT_DAMPING_HPP

#include <Eigen/Dense>

namespace grainpack::dem {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
// The lower triangle of a symmetric 6 x 6 matrix, packed by rows (21 numbers where Matrix6d holds
// 36): the per-pair damping records are written and read back every step.
struct Lower6 {
  double v[21];
  double& operator()(int r, int c) { return v[r * (r + 1) / 2 + c]; }
  double operator()(int r, int c) const { return v[r * (r + 1) / 2 + c]; }
  void setZero() {
    for (double& x : v) x = 0;
  }
};
// C's lower triangle += L.
inline void add_lower(Matrix6d& C, const Lower6& L) {
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c <= r; ++c) C(r, c) += L(r, c);
}

namespace contact {

// The damping matrix of a contact at lever arm `arm` and normal n: gn along n and gt across it
// (0 where the spring slides), on the contact point's velocity v + omega x arm = J (v, omega),
// J = [1, -[arm]x]: C += gn j j^T + gt (J^T J - j j^T), j = J^T n. Only the lower triangle is
// kept (C is symmetric; the solve reads no more).
template <class Lower>  // Matrix6d or Lower6
void add_contact_damping(Lower& C, const Eigen::Vector3d& arm, const Eigen::Vector3d& n, double gn, double gt) {
  double j[6];
  const Eigen::Vector3d an = arm.cross(n);
  for (int r = 0; r < 3; ++r) j[r] = n[r], j[r + 3] = an[r];
  const double g = gn - gt;
  for (int c = 0; c < 6; ++c)
    for (int r = c; r < 6; ++r) C(r, c) += g * j[r] * j[c];
  if (gt > 0) {  // gt J^T J = gt [[1, -S], [S, |arm|^2 1 - arm arm^T]], S = [arm]x
    const double a2 = arm.squaredNorm();
    for (int c = 0; c < 3; ++c) {
      C(c, c) += gt;
      for (int r = c; r < 3; ++r) C(r + 3, c + 3) += gt * ((r == c ? a2 : 0.0) - arm[r] * arm[c]);
    }
    // S's lower-left block: rows omega, columns v.
    C(3, 1) -= gt * arm.z(), C(3, 2) += gt * arm.y();
    C(4, 0) += gt * arm.z(), C(4, 2) -= gt * arm.x();
    C(5, 0) -= gt * arm.y(), C(5, 1) += gt * arm.x();
  }
}

}  // namespace contact
}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_CONTACT_IMPLICIT_DAMPING_HPP
