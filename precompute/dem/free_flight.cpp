// SPDX-License-Identifier: BSD-3-Clause
// Multirate stepping: a grain that nothing can touch for the next free_flight_steps steps flies
// them in one exact step of its free motion (weight, buoyancy, drag) and sits out the steps
// between. A settling suspension is mostly such grains; the contact step stays where contacts are.
#include "system.hpp"

#include "motion.hpp"

#include <algorithm>
#include <cmath>

namespace grainpack::dem {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// velocity_weight(z) = (1 - e^-z) / z and position_weight(z) = (z - 1 + e^-z) / z^2: the velocity and position weights of
// the exact solution of dv/dt = c - (z / span) v over span (the position weight's series where z - 1 + e^-z
// cancels).
const auto velocity_weight = relaxation_weight;
double position_weight(double z) { return z > 1e-4 ? (z + std::expm1(-z)) / (z * z) : 0.5 - z / 6 + z * z / 24; }

}  // namespace


// The reach: twice the bound on how far any two spheres can close within the flight, each grain
// moving at most v_max span + a_max span^2 / 2 (v_max: the fastest grain's speed plus its
// rotation's, a_max: the largest resultant force of the last step over the mass, at least the
// buoyant weight's). Lists must hold through the reach too (refresh_lists' margin), so a pair
// not in them cannot come within it either. A reach beyond half the skin flies nothing.
void System::begin_flights() {
  flight_.classify = false;
  if (!flight_.boundary(stats_.steps)) return;
  double v_max = 0, a_max = fluid_.liquid.buoyant_weight / m_trans_;
  for (std::size_t g = 0; g < bodies_.size(); ++g) {
    const Body& b = bodies_[g];
    if (b.asleep) continue;
    v_max = std::max(v_max, b.v.norm() + poses_.omega_of(b).norm() * lists_.rotation_reach());
    a_max = std::max(a_max, force_[g].norm() / m_trans_);
  }
  flight_.begin(v_max, a_max, dt_, lists_.skin());
}

bool System::near_walls(std::size_t g, double reach) const {
  const Body& A = bodies_[g];
  const double r_bound = tmpl_.bounding_radius + reach;
  if (A.x.z() >= r_bound && !boundary_.near_side_wall(A.x, r_bound)) return false;
  // A cluster's radius bounds its spheres' surfaces (wall_forces' test).
  const Matrix3d& R = poses_.rot[g];
  for (const auto& cl : tmpl_.clusters) {
    const Vector3d cc = A.x + R * cl.centre;
    const double r = cl.radius + reach;
    if (cc.z() < r || boundary_.near_side_wall(cc, r)) return true;
  }
  return false;
}

// m dv/dt = F + beta (u - v) with beta and u frozen at the flight's start, as liquid_step freezes
// them over one step, solved exactly for velocity and position; the dry model's background drag
// is the same equation with beta = m / drag_time_s. Torque-free rotation decays by the
// rotational drag about a fixed axis (exact for the isotropic inertia of spheres, globular and
// dendritic envelopes).
void System::fly(std::size_t g, const Vector3d& F, double span) {
  Body& b = bodies_[g];
  const double I = inertia_.mean();
  const FluidTerms t = fluid_.terms(b);
  const double m = t.mass, beta = t.beta, beta_r = t.beta_r;
  const Vector3d& u = t.u;
  const double z = beta * span / m, zr = beta_r * span / I;
  const Vector3d c = (F + beta * u) / m;
  b.x += b.v * (span * velocity_weight(z)) + c * (span * span * position_weight(z));
  b.v = b.v * std::exp(-z) + c * (span * velocity_weight(z));
  const Vector3d w = poses_.omega_of(b);
  if (!point_grain_) turn(b.q, w, w.norm() * span * velocity_weight(zr));
  b.L *= std::exp(-zr);
  // Its partners test their pairs against where it now is.
  if (point_grain_) poses_.update_world(g, bodies_[g]);
  else poses_.update_pose(g, bodies_[g]);
}

}  // namespace grainpack::dem
