// SPDX-License-Identifier: BSD-3-Clause
// DEM time step: forces, overlap guard, the dry or the liquid integrator, sleeping and waking.
#include "system.hpp"

#include "motion.hpp"

#include <omp.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace grainpack::dem {
namespace {

using Eigen::Vector3d;

}  // namespace


// The order of a step: flags, poses, lists, contact forces, the integration of every grain,
// then waking and the step's sums. Each phase is a loop over the threads' ranges (threads.hpp).
void System::step() {
  const std::int64_t n_moving = mark_idle();
  // A fork/join costs microseconds, and far more when cores are shared: below a few thousand
  // awake contact spheres the step runs on one thread.
  par_ = n_moving * static_cast<std::int64_t>(tmpl_.spheres.size()) >= kParallelSpheres;
  stats_.threaded_steps += par_;
  begin_flights();
  update_poses();
  refresh_lists(false, flight_.classify ? flight_.reach : 0.0);
  contact_forces();
  advance_grains();
  finish_step();
}

// Each grain's flags for the step (fliers sit it out; idle_: asleep or flying, read for every
// candidate of every grain) and the liquid's slab inputs (the positions and velocities at the
// step's start), written by the thread that owns the grain: read serially, every grain's state
// would cross to the main thread's core each step. This pass threads as the last step did.
// Returns the grains that move this step (awake, not flying).
std::int64_t System::mark_idle() {
  const bool hindered = fluid_.hindered;
  idle_.resize(bodies_.size());
  if (hindered) fluid_.prepare(bodies_.size());
  int n_flying = 0, n_awake = 0;
#pragma omp parallel reduction(+ : n_flying, n_awake) if (par_)
  {
    const auto [lo, hi] = threads_.owned_range();
    for (std::ptrdiff_t i = lo; i < hi; ++i) {
      const std::size_t g = static_cast<std::size_t>(threads_.grain(i));
      const Body& b = bodies_[g];
      flight_.flying[g] = flying(g);
      n_flying += flight_.flying[g];
      n_awake += !b.asleep;
      idle_[g] = b.asleep || flight_.flying[g];
      if (hindered) fluid_.record(g, b);
    }
  }
  return n_awake - n_flying;
}

// Every moving grain's pose at the step's start (and its spheres where they are stored).
void System::update_poses() {
#pragma omp parallel if (par_)
  {
    const auto [lo, hi] = threads_.owned_range();
    const double t0 = omp_get_wtime();
    for (std::ptrdiff_t i = lo; i < hi; ++i) {
      const std::ptrdiff_t g = threads_.grain(i);
      if (!bodies_[g].asleep && !flight_.flying[g]) {
        if (move_every_sphere_ || point_grain_) poses_.update_world(static_cast<std::size_t>(g), bodies_[g]);
        else poses_.update_pose(static_cast<std::size_t>(g), bodies_[g]);  // pair_force places the spheres it tests
      }
    }
    threads_.add_busy(t0);
  }
}

// Every awake grain's contact force and torque (and dashpot matrix), the contact history merged,
// and the overlap guard.
void System::contact_forces() {
  double max_overlap = stats_.max_overlap_frac;
  std::int64_t contacts = 0;
  if (implicit_) damp_.resize(bodies_.size());
  if (point_grain_) {
    // One sphere a grain: a pair is one distance, cheaper evaluated from both sides than shared.
#pragma omp parallel reduction(max : max_overlap) reduction(+ : contacts) if (par_)
    {
      const auto [lo, hi] = threads_.owned_range();
      const double t0 = omp_get_wtime();
      for (std::ptrdiff_t i = lo; i < hi; ++i) {
        const std::ptrdiff_t g = threads_.grain(i);
        if (!bodies_[g].asleep)
          forces_on<false>(static_cast<std::size_t>(g), force_[g], torque_[g], max_overlap, contacts, implicit_ ? &damp_[g] : nullptr);
      }
      threads_.add_busy(t0);
    }
  } else {
    step_forces<false>(force_, torque_, max_overlap, contacts);
  }
  stats_.max_overlap_frac = max_overlap;
  stats_.contact_evals += contacts;
  if (memory_) history_.merge(bodies_, threads_, par_);
  if (max_overlap > case_.integration.max_overlap_fraction)
    throw std::runtime_error("overlap reached " + std::to_string(max_overlap) + " of a sphere radius (limit " +
                             std::to_string(case_.integration.max_overlap_fraction) +
                             "): contacts too soft or time step too large; raise kn_n_m or lower dt_fraction");
}

// Every moving grain advanced over the step (or flown to the next flight boundary).
void System::advance_grains() {
  const double decay = case_.integration.drag_time_s > 0 ? std::exp(-dt_ / case_.integration.drag_time_s) : 1.0;
  // The liquid's voidage and velocity from this step's grain positions and velocities.
  if (fluid_.hindered) fluid_.build_slabs();
  int bad = -1;
  grain_ke_.resize(bodies_.size());
#pragma omp parallel if (par_)
  {
    const auto [lo, hi] = threads_.owned_range();
    const double t0 = omp_get_wtime();
    for (std::ptrdiff_t i = lo; i < hi; ++i) {
      const std::size_t g = static_cast<std::size_t>(threads_.grain(i));
      if (bodies_[g].asleep || flight_.flying[g]) {
        if (bodies_[g].asleep) grain_ke_[g] = 0;  // a sleeper holds none (the sum reads every grain)
        continue;
      }
      if (!advance_grain(g, decay)) {
#pragma omp critical
        bad = static_cast<int>(g);
      }
    }
    threads_.add_busy(t0);
  }
  if (bad >= 0)
    throw std::runtime_error("numerical blow-up: grain " + std::to_string(bad) + " has a non-finite state at step " +
                             std::to_string(stats_.steps));
}

// Grain g's step: flown, or integrated in the liquid or dry (decay: the dry background drag's
// factor over the step), then its kinetic energy and sleep. False where its state is not finite.
bool System::advance_grain(std::size_t g, double decay) {
  Body& b = bodies_[g];
  // Nothing can touch a free grain before the next boundary: it flies there in one step.
  const bool flies = flight_.classify && !flight_.near[g] && !near_walls(g, flight_.reach);
  if (flies) {
    fly(g, force_[g], flight_.span_steps * dt_);
    flight_.land_step[g] = stats_.steps + flight_.span_steps;
  } else if (fluid_.liquid.on) {
    liquid_step(g, force_[g], torque_[g]);
  } else if (damped(g)) {
    Vector3d dv, dL;
    implicit_damped_change(g, force_[g], torque_[g], mass_, 1.0, 1.0, dv, dL);
    b.v = (b.v + dv) * decay;
    b.x += b.v * dt_;
    b.L = (b.L + dL) * decay;
  } else {
    // Symplectic Euler, with the background drag applied as an exact exponential decay.
    b.v = (b.v + force_[g] * (dt_ / mass_)) * decay;
    b.x += b.v * dt_;
    b.L = (b.L + torque_[g] * dt_) * decay;
  }
  const Vector3d w = poses_.omega_of(b);
  // A sphere's orientation is never used; a flier turned in its flight.
  if (!flies && !point_grain_) turn(b.q, w, w.norm() * dt_);
  grain_ke_[g] = 0.5 * mass_ * b.v.squaredNorm() + 0.5 * b.L.dot(w);
  const bool finite = b.x.allFinite() && b.v.allFinite() && b.L.allFinite();
  if (flies) {
    b.calm_steps = 0;
  } else if (sleep_.on && sleep_.falls_asleep(b, w, tmpl_.bounding_radius, force_[g], fluid_.liquid.buoyant_weight)) {
    b.asleep = 1;
    b.v.setZero();
    b.L.setZero();
    grain_ke_[g] = 0;
    poses_.update_world(g, b);  // a sleeper's cached spheres are where it rests
  }
  return finite;
}

// Flights ended, sleepers hit in the step woken, the step's kinetic energy, the threads' balance.
void System::finish_step() {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(bodies_.size());
  if (flight_.span_steps > 1) flight_.end_step(stats_.steps, stats_.flights, stats_.flights_cut_short);
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (wake_flag_[g]) {
      wake_flag_[g] = 0;
      if (bodies_[g].asleep) {
        bodies_[g].asleep = 0;
        bodies_[g].calm_steps = 0;
        ++stats_.wakeups;
      }
    }
  // The kinetic energy after the step, summed in grain order (the stop test reads it; sleepers
  // hold none).
  step_ke_ = 0;
  for (std::ptrdiff_t g = 0; g < n; ++g) step_ke_ += grain_ke_[g];
  if (par_) threads_.balance();
  ++stats_.steps;
  stats_.time += dt_;
}

// One step of grain g in the liquid: the drag F_d = beta (u - v) relative to the local liquid
// velocity, with beta frozen at the step's start, integrated exactly with the other forces
// (exponential Euler): v' = v + (F + beta (u - v)) dt/m relax(beta dt/m), relax(a) = (1 - e^-a)/a.
// Stable and exact in the overdamped limit however short the relaxation time m/beta is, and the
// symplectic Euler of the dry model when beta -> 0. m includes the added mass.
void System::liquid_step(std::size_t g, const Vector3d& F, const Vector3d& T) {
  Body& b = bodies_[g];
  const FluidTerms t = fluid_.terms(b);
  const double m = t.mass, beta = t.beta;
  const Vector3d slip = t.u - b.v;
  const auto relax = relaxation_weight;
  // Stokes torque -pi mu d^3 omega on the equivalent sphere, exact for the mean moment of inertia.
  const double I = inertia_.mean(), beta_r = t.beta_r;
  if (damped(g)) {
    Vector3d dv, dL;
    implicit_damped_change(g, F + beta * slip, T - beta_r * poses_.omega[g], m, relax(beta * dt_ / m), relax(beta_r * dt_ / I), dv, dL);
    b.v += dv;
    b.x += b.v * dt_;
    b.L += dL;
    return;
  }
  b.v += (F + beta * slip) * (dt_ / m * relax(beta * dt_ / m));
  b.x += b.v * dt_;
  b.L += (T - beta_r * poses_.omega[g]) * (dt_ * relax(beta_r * dt_ / I));
}

namespace {
// Solves A x = b for a symmetric positive definite 6 x 6 A given by its lower triangle
// (Cholesky, A overwritten; b becomes x). Fixed sizes: the compiler unrolls it.
void solve_spd6(Matrix6d& A, double b[6]) {
  for (int c = 0; c < 6; ++c) {
    double d = A(c, c);
    for (int k = 0; k < c; ++k) d -= A(c, k) * A(c, k);
    d = std::sqrt(d);
    A(c, c) = d;
    for (int r = c + 1; r < 6; ++r) {
      double v = A(r, c);
      for (int k = 0; k < c; ++k) v -= A(r, k) * A(c, k);
      A(r, c) = v / d;
    }
  }
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < r; ++k) b[r] -= A(r, k) * b[k];
    b[r] /= A(r, r);
  }
  for (int r = 5; r >= 0; --r) {
    for (int k = r + 1; k < 6; ++k) b[r] -= A(k, r) * b[k];
    b[r] /= A(r, r);
  }
}
}  // namespace

// With relax = 1 and C = 0 this is the explicit step: dv = F dt / m, dL = T dt. The partners'
// dashpots stay at their step-start velocities (each grain solves alone): for two grains in
// contact their relative velocity then decays by (1 - a) / (1 + a) a step, a = dt g_n / m_eff,
// stable at any damping, where the explicit dashpot's 1 - 2a is not beyond a = 1.
void System::implicit_damped_change(std::size_t g, const Vector3d& F, const Vector3d& T, double m, double relax_t,
                                    double relax_r, Vector3d& dv, Vector3d& dL) const {
  const Eigen::Matrix3d I_world = isotropic_ ? Eigen::Matrix3d(Eigen::Matrix3d::Identity() * inertia_.x())
                                             : Eigen::Matrix3d(poses_.inv_inertia[g].inverse());
  Matrix6d A = dt_ * damp_[g];  // lower triangle
  A.topLeftCorner<3, 3>().diagonal().array() += m / relax_t;
  A.bottomRightCorner<3, 3>() += I_world / relax_r;
  double x[6] = {F.x() * dt_, F.y() * dt_, F.z() * dt_, T.x() * dt_, T.y() * dt_, T.z() * dt_};
  solve_spd6(A, x);
  dv = Vector3d(x[0], x[1], x[2]);
  dL = I_world * Vector3d(x[3], x[4], x[5]);
}

}  // namespace grainpack::dem
