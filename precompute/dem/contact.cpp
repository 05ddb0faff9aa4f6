// SPDX-License-Identifier: BSD-3-Clause
// DEM contact forces: normal spring-dashpot with impact damping, Coulomb friction, rolling resistance, semirigid walls, and the contact records.
#include "system.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <type_traits>


namespace grainpack::dem {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using contact::add_contact_damping;
using contact::ContactForce;
using contact::ContactModel;

}  // namespace

// Spheres are tested at their stored centres (a point grain's, or move_every_sphere), else placed
// from the poses: the numbers update_world stores (x + R p), placed where a listed pair needs
// them rather than every listed sphere of every grain each step.
[[gnu::always_inline]] inline bool System::spheres_stored() const { return point_grain_ || move_every_sphere_; }
[[gnu::always_inline]] inline Vector3d System::sphere_centre(std::size_t g, int i) const {
  return spheres_stored() ? poses_.spheres[g][i] : Vector3d(bodies_[g].x + poses_.rot[g] * tmpl_.spheres[i].pos);
}

// The touching sphere pairs of candidate k of grain a, into `touching` (their list entries, up
// to kMaxPairContacts; the count returned may exceed it). At a flight boundary it also marks the
// pair near (some sphere pair within the flight's reach) or far until the next boundary.
template <bool kEvaluateOnly>
[[gnu::always_inline]] inline int System::touching_sphere_pairs(std::size_t a, std::size_t k, int* touching) {
  const NeighbourList& nl = lists_[a];
  const std::size_t b = static_cast<std::size_t>(nl.b[k]);
  const Vector3d& sh = nl.shift[k];  // b's image nearest a (zero with walls)
  int n_touch = 0;
  // Between flight boundaries a pair found far at the last one cannot touch: nothing to test.
  if (!kEvaluateOnly && nl.ref[k].far_until > stats_.steps) return 0;
  // Sphere pair e within `grow` of touching (grow 0: touching; coincident centres are no contact).
  auto within = [&](int e, double grow) {
    const auto [i, j] = nl.ij[e];
    const double rr = tmpl_.spheres[i].radius + tmpl_.spheres[j].radius + grow,
                 d2 = (sphere_centre(b, j) + sh - sphere_centre(a, i)).squaredNorm();
    return d2 < rr * rr && d2 != 0;
  };
  auto overlaps = [&](int e) { return within(e, 0.0); };
  auto add = [&](int e) {
    if (n_touch < kMaxPairContacts) touching[n_touch] = e;
    ++n_touch;
  };
  // A flight boundary: also whether any sphere pair is within the reach of the coming flight.
  // (The scan is compiled twice: the test in the loop costs the hot ordinary step ~10 %.)
  const bool classify = !kEvaluateOnly && flight_.classify;
  bool near = false;
  auto scan = [&](auto at_boundary) {
    for (int e = nl.start[k]; e < nl.start[k + 1]; ++e) {
      if constexpr (decltype(at_boundary)::value)
        if (!near) near = within(e, flight_.reach);
      if (overlaps(e)) add(e);
    }
  };
  if (classify) {
    scan(std::true_type{});
  } else if (spheres_stored()) {
    scan(std::false_type{});
  } else {
    // The hot ordinary step: each listed pair is first tested in a's body frame, where a's
    // sphere sits at its template position and b's needs one rotation instead of two. The two
    // frames round differently, by ~1e-16 m on centres within metres of the origin, so the test
    // keeps a relative slack of 1e-9 on the squared distance (~1e-16 m of a 4e-4 m sphere pair
    // is 1e-12) and the world-frame test decides: the touching set, its order and so the
    // trajectory are those of the world-frame scan bit for bit.
    const Matrix3d& Ra = poses_.rot[a];
    const Matrix3d Rab = Ra.transpose() * poses_.rot[b];
    const Vector3d c = Ra.transpose() * (bodies_[b].x + sh - bodies_[a].x);
    for (int e = nl.start[k]; e < nl.start[k + 1]; ++e) {
      const auto [i, j] = nl.ij[e];
      const Sphere& si = tmpl_.spheres[i];
      const Sphere& sj = tmpl_.spheres[j];
      const double rr = si.radius + sj.radius;
      const double d2 = (c + Rab * sj.pos - si.pos).squaredNorm();
      if (d2 < rr * rr * (1 + 1e-9) && overlaps(e)) add(e);
    }
  }
  if (near) {
    std::atomic_ref<std::uint8_t>(flight_.near[a]).store(1, std::memory_order_relaxed);
    std::atomic_ref<std::uint8_t>(flight_.near[b]).store(1, std::memory_order_relaxed);
  } else if (classify && skip_far_pairs_ && !point_grain_) {
    lists_[a].ref[k].far_until = stats_.steps + flight_.span_steps;  // only a's thread writes a's list
  }
  return n_touch;
}

// One touching sphere pair e of candidate k of grain a: its forces added to `out` (on a, and the
// torques on both), its dashpots to `damp`, its record to a's springs.
template <bool kEvaluateOnly>
[[gnu::always_inline]] inline void System::sphere_pair_contact(std::size_t a, std::size_t k, int e, double share, PairForce& out,
                                                              PairDamp* damp, double& max_overlap, std::int64_t& n_contacts) {
  const NeighbourList& nl = lists_[a];
  const std::size_t b = static_cast<std::size_t>(nl.b[k]);
  const Vector3d& sh = nl.shift[k];
  const Body& A = bodies_[a];
  const Body& B = bodies_[b];
  const Vector3d wa = poses_.omega[a];
  const Vector3d wb = B.asleep ? Vector3d::Zero() : poses_.omega[b];
  const Vector3d xb = B.x + sh;
  const auto [i, j] = nl.ij[e];
  const double ri = tmpl_.spheres[i].radius, rj = tmpl_.spheres[j].radius;
  const Vector3d ca_i = sphere_centre(a, i);
  const Vector3d d = sphere_centre(b, j) + sh - ca_i;
  const double dist = d.norm(), delta = ri + rj - dist;
  const Vector3d n = d / dist;
  const Vector3d arm_a = (ca_i - A.x) + n * (ri - 0.5 * delta);
  const Vector3d cp = A.x + arm_a;
  const Vector3d va = A.v + wa.cross(arm_a), vb = B.v + wb.cross(cp - xb);
  const double vn = (vb - va).dot(n);  // > 0: separating
  // The mass this contact moves: translation and rotation of both grains (a sleeper's none).
  const Vector3d ca = arm_a.cross(n), cb = (cp - xb).cross(n);
  const Matrix3d& Ia = poses_.inv_inertia[a];
  double inv_m = 1.0 / m_trans_ + ca.dot(Ia * ca);
  if (!B.asleep) inv_m += 1.0 / m_trans_ + cb.dot(poses_.inv_inertia[b] * cb);
  // Contact memory: both grains of a pair read the same stored record; the lower index (or the
  // awake one of the two) stores the update.
  const bool a_lo = a < b;
  std::uint64_t key = 0;
  const Spring* stored = nullptr;
  if (memory_) {
    key = a_lo ? spring_key(a, b, i, j) : spring_key(b, a, j, i);
    stored = history_.find(key);
  }
  Vector3d xi = Vector3d::Zero(), vt = Vector3d::Zero();
  if (grain_contact_.frictional()) {
    if (stored) xi = a_lo ? stored->xi : Vector3d(-stored->xi);
    xi = contact::in_tangent_plane(xi, n);
    const Vector3d vrel = vb - va;
    vt = vrel - vrel.dot(n) * n;  // on a: dragged along by b
  }
  const ContactForce c = grain_contact_.evaluate(delta, vn, inv_m, share, stored ? &stored->zeta : nullptr, xi, vt, !kEvaluateOnly);
  const double f = c.f_n;
  const Vector3d arm_b = cp - xb;
  out.f -= f * n;
  out.t_a -= arm_a.cross(f * n);
  out.t_b += arm_b.cross(f * n);
  if (grain_contact_.frictional()) {
    out.f += c.f_t;
    out.t_a += arm_a.cross(c.f_t);
    out.t_b -= arm_b.cross(c.f_t);
  }
  if (damp) {
    const double gt = ContactModel::acting_tangential_dashpot(c);
    add_contact_damping(damp->a, arm_a, n, c.dashpot, gt);
    if (!B.asleep) add_contact_damping(damp->b, arm_b, n, c.dashpot, gt);
  }
  if (grain_contact_.rolling.on()) {
    const Vector3d tr = grain_contact_.rolling.torque(wa - wb, ri * rj / (ri + rj), std::max(0.0, f));
    out.t_a += tr;
    out.t_b -= tr;
  }
  if (memory_ && !kEvaluateOnly && (a_lo || B.asleep || flight_.flying[b])) history_.written(a).push_back({key, a_lo ? xi : Vector3d(-xi), c.damping_ratio});
  max_overlap = std::max(max_overlap, delta / std::min(ri, rj));
  ++n_contacts;
  // A sleeper wakes when hit, or with friction when rubbed, faster than wake_speed.
  if (!kEvaluateOnly && B.asleep && (grain_contact_.frictional() ? (vb - va).norm() : std::abs(vn)) > case_.stopping.wake_speed_m_s)
    std::atomic_ref<std::uint8_t>(wake_flag_[b]).store(1, std::memory_order_relaxed);
}

template <bool kEvaluateOnly>
[[gnu::always_inline]] inline void System::pair_force(std::size_t a, std::size_t k, PairForce& out, double& max_overlap, std::int64_t& n_contacts,
                                                     PairDamp* damp) {
  out.touch = false;
  // The sphere pairs of this grain pair that touch now; they share one critical damping
  // (contact/normal.hpp).
  int touching[kMaxPairContacts];
  const int n_touch = touching_sphere_pairs<kEvaluateOnly>(a, k, touching);
  if (n_touch == 0) return;
  const NeighbourList& nl = lists_[a];
  const std::size_t b = static_cast<std::size_t>(nl.b[k]);
  // A pair skipped through the flight that just ended touches already: the reach bound failed.
  if (!kEvaluateOnly && nl.ref[k].far_until == stats_.steps && stats_.steps > 0)
    std::atomic_ref<std::int64_t>(stats_.far_pairs_found_touching).fetch_add(1, std::memory_order_relaxed);
  // A flier touched before its flight ends: it lands at the next step (the reach bound failed).
  if (!kEvaluateOnly && flight_.flying[b]) std::atomic_ref<std::uint8_t>(flight_.cut_short[b]).store(1, std::memory_order_relaxed);
  out.touch = true;
  out.f.setZero();
  out.t_a.setZero();
  out.t_b.setZero();
  if (damp) {
    damp->a.setZero();
    damp->b.setZero();
  }
  const double share = 1.0 / std::sqrt(static_cast<double>(n_touch));
  if (n_touch <= kMaxPairContacts) {
    for (int q = 0; q < n_touch; ++q) sphere_pair_contact<kEvaluateOnly>(a, k, touching[q], share, out, damp, max_overlap, n_contacts);
    return;
  }
  // More touching pairs than the buffer holds: test them again.
  const Vector3d& sh = nl.shift[k];
  for (int e = nl.start[k]; e < nl.start[k + 1]; ++e) {
    const auto [i, j] = nl.ij[e];
    const double rr = tmpl_.spheres[i].radius + tmpl_.spheres[j].radius, d2 = (sphere_centre(b, j) + sh - sphere_centre(a, i)).squaredNorm();
    if (d2 < rr * rr && d2 != 0) sphere_pair_contact<kEvaluateOnly>(a, k, e, share, out, damp, max_overlap, n_contacts);
  }
}

template <bool kEvaluateOnly>
void System::forces_on(std::size_t a, Vector3d& F, Vector3d& T, double& max_overlap, std::int64_t& n_contacts, Matrix6d* damp) {
  F = Vector3d(0, 0, -fluid_.liquid.buoyant_weight);
  T = Vector3d::Zero();
  if (damp) damp->setZero();
  PairForce pf;
  PairDamp pd;
  for (std::size_t k = 0; k < lists_[a].b.size(); ++k) {
    pair_force<kEvaluateOnly>(a, k, pf, max_overlap, n_contacts, damp ? &pd : nullptr);
    if (!pf.touch) continue;
    F += pf.f;
    T += pf.t_a;
    if (damp) add_lower(*damp, pd.a);
  }
  wall_forces<kEvaluateOnly>(a, F, T, max_overlap, damp);
}

// Each touching pair is evaluated once, by the grain that stores its contact memory (the lower
// index, or the awake one beside a sleeper); its partner takes the reaction. Each grain then sums
// its pairs in its own list's order, whatever the threads: the sums do not depend on them.
template <bool kEvaluateOnly>
void System::step_forces(std::vector<Vector3d>& F_out, std::vector<Vector3d>& T_out, double& max_overlap, std::int64_t& n_contacts) {
  pair_out_.resize(bodies_.size());
  const bool implicit = implicit_ && !kEvaluateOnly;  // damp_ is sized by step()
  if (implicit) pair_damp_.resize(bodies_.size());
  // A flier takes no part in the steps of its flight: its partners evaluate its pairs, as a
  // sleeper's (idle_, set by step() for its own force pass; nothing is idle in an evaluation).
  if (kEvaluateOnly) idle_.assign(bodies_.size(), 0);
  auto moves = [&](std::size_t a) { return !idle_[a]; };
  auto evaluates = [&](std::size_t a, std::size_t b) { return a < b || idle_[b]; };
  lists_.update_reverse_index(par_);
  touch_.resize(bodies_.size());
#pragma omp parallel reduction(max : max_overlap) reduction(+ : n_contacts) if (par_)
  {
    const auto [lo, hi] = threads_.owned_range();
    const double t0 = omp_get_wtime();
    for (std::ptrdiff_t i = lo; i < hi; ++i) {
      const std::size_t a = static_cast<std::size_t>(threads_.grain(i));
      if (!moves(a)) continue;
      const NeighbourList& nl = lists_[a];
      pair_out_[a].resize(nl.b.size());
      touch_[a].resize(nl.b.size());
      if (implicit) pair_damp_[a].resize(nl.b.size());
      for (std::size_t k = 0; k < nl.b.size(); ++k) {
        bool touch = false;
        if (evaluates(a, static_cast<std::size_t>(nl.b[k]))) {
          pair_force<kEvaluateOnly>(a, k, pair_out_[a][k], max_overlap, n_contacts, implicit ? &pair_damp_[a][k] : nullptr);
          touch = pair_out_[a][k].touch;
        }
        touch_[a][k] = touch;
      }
    }
    threads_.add_busy(t0);
  }
#pragma omp parallel reduction(max : max_overlap) if (par_)
  {
    const auto [lo, hi] = threads_.owned_range();
    const double t0 = omp_get_wtime();
    for (std::ptrdiff_t i = lo; i < hi; ++i) {
      const std::size_t a = static_cast<std::size_t>(threads_.grain(i));
      if (!moves(a)) continue;
      Vector3d& F = F_out[a];
      Vector3d& T = T_out[a];
      F = Vector3d(0, 0, -fluid_.liquid.buoyant_weight);
      T = Vector3d::Zero();
      Matrix6d* C = implicit ? &damp_[a] : nullptr;
      if (C) C->setZero();
      const NeighbourList& nl = lists_[a];
      const std::uint8_t* touch = touch_[a].data();
      const int* reverse = lists_.reverse(a).data();
      for (std::size_t k = 0; k < nl.b.size(); ++k) {
        const std::size_t b = static_cast<std::size_t>(nl.b[k]);
        if (evaluates(a, b)) {
          if (!touch[k]) continue;
          F += pair_out_[a][k].f;
          T += pair_out_[a][k].t_a;
          if (C) add_lower(*C, pair_damp_[a][k].a);
          continue;
        }
        // The partner evaluated it, if a is among its candidates (otherwise, both lists being
        // valid, nothing of the pair touches).
        const int kb = reverse[k];
        if (kb < 0 || !touch_[b][static_cast<std::size_t>(kb)]) continue;
        const PairForce& pf = pair_out_[b][static_cast<std::size_t>(kb)];
        F -= pf.f;
        T += pf.t_b;
        if (C) add_lower(*C, pair_damp_[b][static_cast<std::size_t>(kb)].b);
      }
      wall_forces<kEvaluateOnly>(a, F, T, max_overlap, C);
    }
    threads_.add_busy(t0);
  }
}

namespace {
// Unit normals of the walls x = 0, x = Lx, y = 0, y = Ly and the floor, pointing into the box.
const Vector3d kWallNormals[5] = {Vector3d(1, 0, 0), Vector3d(-1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, -1, 0), Vector3d(0, 0, 1)};
}  // namespace

// The contact spheres of grain a that touch a wall, and how many touch each wall (a wall's share
// of the critical damping, as between grains, needs their count).
void System::wall_hits(std::size_t a, bool side_wall, std::vector<WallHit>& hits, int n_wall[5]) const {
  const Body& A = bodies_[a];
  const Matrix3d& R = poses_.rot[a];
  const auto& L = case_.scene.domain_m;
  // Only the floor within reach (periodic, or far from the side walls): a sphere's height alone
  // decides, and only those within reach of it are moved.
  const bool floor_only = !side_wall;
  hits.clear();
  for (const auto& cl : tmpl_.clusters) {
    if (floor_only) {
      if (A.x.z() + R.row(2).dot(cl.centre) > cl.radius) continue;
    } else {
      const Vector3d cc = A.x + R * cl.centre;
      if (cc.z() > cl.radius && cc.x() > cl.radius && cc.x() < L[0] - cl.radius && cc.y() > cl.radius && cc.y() < L[1] - cl.radius)
        continue;
    }
    for (int k = cl.begin; k < cl.end; ++k) {
      const double r = tmpl_.spheres[k].radius;
      // A cheap bound on the height; the overlap itself from the sphere's position, below.
      if (floor_only && A.x.z() + R.row(2).dot(tmpl_.spheres[k].pos) > r * (1 + 1e-9)) continue;
      const Vector3d p = A.x + R * tmpl_.spheres[k].pos;
      double gaps[5];  // periodic: the floor is the only wall (the side walls' gaps are infinite)
      boundary_.wall_gaps(p, gaps);
      for (int w = 0; w < 5; ++w)
        if (r - gaps[w] > 0) {
          hits.push_back({k, w, r - gaps[w], p});
          ++n_wall[w];
        }
    }
  }
}

// One contact sphere of grain a on a wall: its force and torque added to F, T, its dashpots to
// damp, its record to a's springs.
template <bool kEvaluateOnly>
void System::wall_contact(std::size_t a, const WallHit& h, int n_on_wall, Vector3d& F, Vector3d& T, double& max_overlap, Matrix6d* damp) {
  const Body& A = bodies_[a];
  const Vector3d wa = poses_.omega[a];
  const int k = h.k, w = h.w;
  const Vector3d& nw = kWallNormals[w];
  const double r = tmpl_.spheres[k].radius, delta = h.delta;
  const double share = 1.0 / std::sqrt(static_cast<double>(n_on_wall));
  const Vector3d arm = h.p - nw * (r - 0.5 * delta) - A.x;
  const Vector3d vc = A.v + wa.cross(arm);
  const double vn = vc.dot(nw);  // > 0: leaving the wall
  const Vector3d cw = arm.cross(nw);
  const double inv_m = 1.0 / m_trans_ + cw.dot(poses_.inv_inertia[a] * cw);
  std::uint64_t key = 0;
  const Spring* stored = nullptr;
  if (memory_) {
    key = spring_key(a, kWallBase + w, k, 0);
    stored = history_.find(key);
  }
  Vector3d xi = Vector3d::Zero(), vt = Vector3d::Zero();
  if (wall_contact_.frictional()) {
    // As between grains, the wall standing still: the grain's contact point slides.
    if (stored) xi = contact::in_tangent_plane(stored->xi, nw);
    vt = -(vc - vn * nw);  // the wall relative to the grain
  }
  const ContactForce c = wall_contact_.evaluate(delta, vn, inv_m, share, stored ? &stored->zeta : nullptr, xi, vt, !kEvaluateOnly);
  const double f = c.f_n;
  F += f * nw;
  T += arm.cross(f * nw);
  if (wall_contact_.frictional()) {
    F += c.f_t;
    T += arm.cross(c.f_t);
  }
  if (damp) add_contact_damping(*damp, arm, nw, c.dashpot, ContactModel::acting_tangential_dashpot(c));
  if (wall_contact_.rolling.on()) T += wall_contact_.rolling.torque(wa, r, std::max(0.0, f));
  if (memory_ && !kEvaluateOnly) history_.written(a).push_back({key, xi, c.damping_ratio});
  max_overlap = std::max(max_overlap, delta / r);
}

// Semirigid walls x = 0, Lx, y = 0, Ly and the floor z = 0, on the contact spheres; a stiff
// penalty on the centre keeps it inside (the paper's walls let grains protrude, not escape).
template <bool kEvaluateOnly>
void System::wall_forces(std::size_t a, Vector3d& F, Vector3d& T, double& max_overlap, Matrix6d* damp) {
  const Body& A = bodies_[a];
  const bool side_wall = boundary_.near_side_wall(A.x, tmpl_.bounding_radius);
  if (!(A.x.z() < tmpl_.bounding_radius || side_wall)) return;
  thread_local std::vector<WallHit> hits;
  int n_wall[5] = {0, 0, 0, 0, 0};
  wall_hits(a, side_wall, hits, n_wall);
  for (const WallHit& h : hits) wall_contact<kEvaluateOnly>(a, h, n_wall[h.w], F, T, max_overlap, damp);
  const double kc = 10.0 * kn_, gc = 2.0 * std::sqrt(kc * m_trans_);
  double cg[5];
  boundary_.wall_gaps(A.x, cg);
  for (int w = 0; w < 5; ++w)
    if (cg[w] < 0) F += std::max(0.0, -kc * cg[w] - gc * A.v.dot(kWallNormals[w])) * kWallNormals[w];
}

template void System::forces_on<true>(std::size_t, Vector3d&, Vector3d&, double&, std::int64_t&, Matrix6d*);
template void System::forces_on<false>(std::size_t, Vector3d&, Vector3d&, double&, std::int64_t&, Matrix6d*);
template void System::step_forces<true>(std::vector<Vector3d>&, std::vector<Vector3d>&, double&, std::int64_t&);
template void System::step_forces<false>(std::vector<Vector3d>&, std::vector<Vector3d>&, double&, std::int64_t&);


}  // namespace grainpack::dem
