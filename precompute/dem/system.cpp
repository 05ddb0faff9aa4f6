// SPDX-License-Identifier: BSD-3-Clause
// DEM time stepping, contact forces, sleeping and checkpoints.
#include "system.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <random>
#include <stdexcept>

#include "hydro.hpp"  // the library's settling speed and free fall, for the release
#include "lubrication.hpp"
#include "table.hpp"  // write_file_atomic

namespace grainpack::dem {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// Uniformly random rotation (Shoemaker, Graphics Gems III / ref. [37] of the paper).
Quaterniond shoemaker(std::mt19937_64& rng) {
  auto u = [&] { return (rng() >> 11) * (1.0 / 9007199254740992.0); };
  const double u1 = u(), u2 = u(), u3 = u();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Quaterniond(b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2),
                     a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3));
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * ((rng() >> 11) * (1.0 / 9007199254740992.0));
}

// Calls f(i) for the spheres of template t in the 2x2x2 block of cells nearest to body-frame point
// pl. The cell pitch is 4 r_max, twice the contact range, so the block holds every sphere that a
// sphere of radius <= r_max at pl can touch.
template <class F>
void for_near_spheres(const GrainTemplate& t, const Vector3d& pl, F&& f) {
  const Vector3d q = (pl - t.grid_lo) / t.cell;
  const int ix = static_cast<int>(std::floor(q.x() - 0.5)), iy = static_cast<int>(std::floor(q.y() - 0.5)),
            iz = static_cast<int>(std::floor(q.z() - 0.5));
  for (int z = std::max(0, iz); z <= std::min(t.nz - 1, iz + 1); ++z)
    for (int y = std::max(0, iy); y <= std::min(t.ny - 1, iy + 1); ++y)
      for (int x = std::max(0, ix); x <= std::min(t.nx - 1, ix + 1); ++x) {
        const int c = (z * t.ny + y) * t.nx + x;
        for (int k = t.cell_start[c]; k < t.cell_start[c + 1]; ++k) f(t.cell_items[k]);
      }
}

// The 3x3x3 block of cells around pl: every sphere within one pitch (4 r_max) of it.
template <class F>
void for_near_spheres_wide(const GrainTemplate& t, const Vector3d& pl, F&& f) {
  const Vector3d q = (pl - t.grid_lo) / t.cell;
  const int ix = static_cast<int>(std::floor(q.x())), iy = static_cast<int>(std::floor(q.y())),
            iz = static_cast<int>(std::floor(q.z()));
  for (int z = std::max(0, iz - 1); z <= std::min(t.nz - 1, iz + 1); ++z)
    for (int y = std::max(0, iy - 1); y <= std::min(t.ny - 1, iy + 1); ++y)
      for (int x = std::max(0, ix - 1); x <= std::min(t.nx - 1, ix + 1); ++x) {
        const int c = (z * t.ny + y) * t.nx + x;
        for (int k = t.cell_start[c]; k < t.cell_start[c + 1]; ++k) f(t.cell_items[k]);
      }
}

}  // namespace

double contact_time(double m_eff, double k) { return kPi * std::sqrt(m_eff / k); }

double dashpot_for_restitution(double e, double m_eff, double k) {
  if (e <= 0) return 2.0 * std::sqrt(k * m_eff);  // critical damping
  const double le = std::log(e);
  return -2.0 * le * std::sqrt(k * m_eff / (le * le + kPi * kPi));
}

System::System(const Case& c, GrainTemplate tmpl) : case_(c), tmpl_(std::move(tmpl)) {
  mass_ = case_.density_kg_m3 * tmpl_.volume;
  inertia_ = mass_ * tmpl_.inertia_per_mass;
  liquid_ = make_liquid(case_, tmpl_.volume);
  m_trans_ = liquid_.translational_mass;  // = mass_ without a liquid
  // A contact at lever arm R sees the mass 1 / (1/m + R^2/I): a tip contact of a dendrite sees
  // a fraction of the grain mass, so the step is set by it.
  const double lever = tmpl_.bounding_radius;
  const double m_contact = 1.0 / (1.0 / m_trans_ + lever * lever / inertia_.minCoeff());
  kn_ = case_.kn_n_m;
  kw_ = case_.wall_stiffness_ratio * kn_;
  // Damping ratio of the restitution (1 at e = 0); each contact's dashpot is then set from the
  // mass that contact moves (forces_on), so e holds at every contact.
  damping_ratio_ = 0.5 * dashpot_for_restitution(case_.restitution, 1.0, 1.0);
  const double tc = std::min({contact_time(0.5 * m_contact, kn_), contact_time(m_contact, kw_),
                              contact_time(m_trans_, 10.0 * kn_)});
  dt_ = case_.dt_s > 0 ? case_.dt_s : case_.dt_fraction * tc;
  kt_ = case_.tangential_stiffness_ratio * kn_;
  if (liquid_.on) {
    drag_ = DragModel{drag_law_from(case_.drag_law), case_.hindered, liquid_.rho_f, liquid_.mu, liquid_.d};
    lubrication_ = case_.lubrication == "legendre";
  }
  memory_ = case_.friction > 0 || case_.wall_friction > 0 || lubrication_;
  if (memory_ && (static_cast<std::uint64_t>(case_.n_grains) >= kWallBase || tmpl_.spheres.size() >= (1u << 12)))
    throw std::runtime_error("friction or lubrication: at most " + std::to_string(kWallBase - 1) +
                             " grains of 4095 contact spheres each (contact keys)");
  skin_ = case_.list_skin * tmpl_.max_sphere_radius;  // lists live while no grain moves skin/2
  cell_ = 2.0 * tmpl_.bounding_radius + skin_;
}

void System::sphere_positions(std::size_t g, std::vector<Vector3d>& out) const {
  const Matrix3d R = bodies_[g].q.toRotationMatrix();
  out.resize(tmpl_.spheres.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = bodies_[g].x + R * tmpl_.spheres[k].pos;
}

void System::update_world(std::size_t g) {
  const Matrix3d& R = update_pose(g);
  auto& w = world_[g];
  w.resize(tmpl_.spheres.size());
  for (std::size_t k = 0; k < w.size(); ++k) w[k] = bodies_[g].x + R * tmpl_.spheres[k].pos;
}

void System::update_active(std::size_t g) {
  if (world_[g].size() != tmpl_.spheres.size()) return update_world(g);
  const Matrix3d& R = update_pose(g);
  auto& w = world_[g];
  for (const int k : active_[g]) w[k] = bodies_[g].x + R * tmpl_.spheres[k].pos;
}

const Matrix3d& System::update_pose(std::size_t g) {
  const Matrix3d R = bodies_[g].q.toRotationMatrix();
  rot_[g] = R;
  inv_inertia_world_[g] = R * inertia_.cwiseInverse().asDiagonal() * R.transpose();
  omega_[g] = R * (R.transpose() * bodies_[g].L).cwiseQuotient(inertia_);  // = omega(body), once per step
  auto& wc = world_clusters_[g];
  wc.resize(tmpl_.clusters.size());
  for (std::size_t k = 0; k < wc.size(); ++k) wc[k] = bodies_[g].x + R * tmpl_.clusters[k].centre;
  return rot_[g];
}

void System::collect_active() {
  const std::size_t n = bodies_.size(), ns = tmpl_.spheres.size();
  active_flag_.assign(n * ns, 0);
  for (std::size_t a = 0; a < n; ++a) {
    if (!has_list_[a]) continue;
    const NeighbourList& nl = lists_[a];
    for (std::size_t k = 0; k < nl.b.size(); ++k)
      for (int e = nl.start[k]; e < nl.start[k + 1]; ++e) {
        active_flag_[a * ns + nl.ij[e].first] = 1;
        active_flag_[static_cast<std::size_t>(nl.b[k]) * ns + nl.ij[e].second] = 1;
      }
  }
  for (std::size_t a = 0; a < n; ++a) {
    active_[a].clear();
    for (std::size_t k = 0; k < ns; ++k)
      if (active_flag_[a * ns + k]) active_[a].push_back(static_cast<int>(k));
  }
}

void System::initialise() {
  const std::size_t n = static_cast<std::size_t>(case_.n_grains);
  bodies_.assign(n, Body{});
  reset_derived();
  std::mt19937_64 rng(case_.seed);
  const double Rb = tmpl_.bounding_radius;
  const auto& L = case_.domain_m;
  const double top = case_.fill_height_m > 0 ? std::min(case_.fill_height_m, L[2]) : L[2];
  if (L[0] < 2 * Rb || L[1] < 2 * Rb || top < 2 * Rb)
    throw std::runtime_error("domain smaller than one grain (bounding diameter " + std::to_string(2 * Rb) + " m)");
  // Placed grains in a coarse grid for the overlap test.
  const int gx = std::max(1, int(L[0] / cell_)), gy = std::max(1, int(L[1] / cell_)), gz = std::max(1, int(top / cell_));
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(gx) * gy * gz);
  auto gidx = [&](const Vector3d& p) {
    const int ix = std::clamp(int(p.x() / cell_), 0, gx - 1), iy = std::clamp(int(p.y() / cell_), 0, gy - 1),
              iz = std::clamp(int(p.z() / cell_), 0, gz - 1);
    return std::array<int, 3>{ix, iy, iz};
  };
  std::vector<Vector3d> cand;
  for (std::size_t g = 0; g < n; ++g) {
    bool placed = false;
    for (int attempt = 0; attempt < 200000 && !placed; ++attempt) {
      Body b;
      b.q = shoemaker(rng);
      b.x = Vector3d(uniform(rng, Rb, L[0] - Rb), uniform(rng, Rb, L[1] - Rb), uniform(rng, Rb, top - Rb));
      bodies_[g] = b;
      sphere_positions(g, cand);
      const auto c = gidx(b.x);
      bool clash = false;
      for (int z = std::max(0, c[2] - 1); z <= std::min(gz - 1, c[2] + 1) && !clash; ++z)
        for (int y = std::max(0, c[1] - 1); y <= std::min(gy - 1, c[1] + 1) && !clash; ++y)
          for (int x = std::max(0, c[0] - 1); x <= std::min(gx - 1, c[0] + 1) && !clash; ++x)
            for (int o : grid[(static_cast<std::size_t>(z) * gy + y) * gx + x]) {
              if ((bodies_[o].x - b.x).squaredNorm() >= 4 * Rb * Rb) continue;
              const Matrix3d Rt = bodies_[o].q.toRotationMatrix().transpose();
              for (std::size_t k = 0; k < cand.size() && !clash; ++k) {
                const Vector3d pl = Rt * (cand[k] - bodies_[o].x);
                const double rk = tmpl_.spheres[k].radius;
                for_near_spheres(tmpl_, pl, [&](int j) {
                  const double rr = rk + tmpl_.spheres[j].radius;
                  if ((pl - tmpl_.spheres[j].pos).squaredNorm() < rr * rr) clash = true;
                });
              }
              if (clash) break;
            }
      if (clash) continue;
      grid[(static_cast<std::size_t>(c[2]) * gy + c[1]) * gx + c[0]].push_back(static_cast<int>(g));
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("random sequential addition placed only " + std::to_string(g) + " of " +
                               std::to_string(n) + " grains: enlarge domain_m or fill_height_m");
  }
  // Release speed: at rest, at the single-grain settling speed (the grains enter the region from
  // a column long enough to reach it), or after a free fall from release_drop_m (Eq. A2): the
  // part of the column they cross unhindered is skipped, not simulated.
  double v0 = 0;
  if (case_.release == "free_fall") v0 = grainpack::detail::free_fall_velocity(case_.gravity_m_s2, case_.release_drop_m);
  if (case_.release == "terminal") v0 = case_groups(case_).v_sed;
  for (auto& b : bodies_) b.v = Vector3d(0, 0, -v0);
  for (std::size_t g = 0; g < n; ++g) update_world(g);
  stats_ = Stats{};
}

void System::build_cells() {
  const auto& L = case_.domain_m;
  // Grains may protrude above the domain top while settling starts, so the top cell row is open.
  cx_ = std::max(1, int(L[0] / cell_));
  cy_ = std::max(1, int(L[1] / cell_));
  cz_ = std::max(1, int(L[2] / cell_));
  const std::size_t nc = static_cast<std::size_t>(cx_) * cy_ * cz_;
  cell_start_.assign(nc + 1, 0);
  cell_items_.resize(bodies_.size());
  std::vector<int> idx(bodies_.size());
  for (std::size_t g = 0; g < bodies_.size(); ++g) {
    const Vector3d& p = bodies_[g].x;
    const int ix = std::clamp(int(p.x() / cell_), 0, cx_ - 1), iy = std::clamp(int(p.y() / cell_), 0, cy_ - 1),
              iz = std::clamp(int(p.z() / cell_), 0, cz_ - 1);
    idx[g] = (iz * cy_ + iy) * cx_ + ix;
    ++cell_start_[idx[g] + 1];
  }
  for (std::size_t c = 1; c <= nc; ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t g = 0; g < bodies_.size(); ++g) cell_items_[fill[idx[g]]++] = static_cast<int>(g);
}

Vector3d System::omega(const Body& b) const {
  const Matrix3d R = b.q.toRotationMatrix();
  return R * (R.transpose() * b.L).cwiseQuotient(inertia_);
}

// Candidate sphere pairs of grain a with every grain within reach: sphere pairs closer than
// r_i + r_j + skin, sorted by (neighbour, i, j) so that forces are summed in an order that does not
// depend on when the list was built (restarts stay bit-for-bit).
void System::build_list(std::size_t a) {
  const Body& A = bodies_[a];
  const double Rb = tmpl_.bounding_radius, skin = skin_;
  const Matrix3d Rat = A.q.toRotationMatrix().transpose();
  NeighbourList& L = lists_[a];
  L.b.clear();
  L.start.assign(1, 0);
  L.ij.clear();
  const int ix = std::clamp(int(A.x.x() / cell_), 0, cx_ - 1), iy = std::clamp(int(A.x.y() / cell_), 0, cy_ - 1),
            iz = std::clamp(int(A.x.z() / cell_), 0, cz_ - 1);
  std::vector<int> nbrs;
  for (int z = std::max(0, iz - 1); z <= std::min(cz_ - 1, iz + 1); ++z)
    for (int y = std::max(0, iy - 1); y <= std::min(cy_ - 1, iy + 1); ++y)
      for (int x = std::max(0, ix - 1); x <= std::min(cx_ - 1, ix + 1); ++x) {
        const int c = (z * cy_ + y) * cx_ + x;
        for (int kb = cell_start_[c]; kb < cell_start_[c + 1]; ++kb) {
          const int b = cell_items_[kb];
          if (static_cast<std::size_t>(b) == a) continue;
          if ((bodies_[b].x - A.x).squaredNorm() >= (2 * Rb + skin) * (2 * Rb + skin)) continue;
          nbrs.push_back(b);
        }
      }
  std::sort(nbrs.begin(), nbrs.end());
  const auto& ca_world = world_clusters_[a];
  for (int b : nbrs) {
    const auto& pb = world_[b];
    const auto& cb = world_clusters_[b];
    const std::size_t first = L.ij.size();
    for (std::size_t kc = 0; kc < cb.size(); ++kc) {
      const auto& cl = tmpl_.clusters[kc];
      const double reach = Rb + cl.radius + skin;
      if ((cb[kc] - A.x).squaredNorm() > reach * reach) continue;
      bool near_a = false;  // is this cluster of B near any cluster of A?
      for (std::size_t ka = 0; ka < ca_world.size() && !near_a; ++ka) {
        const double rr = cl.radius + tmpl_.clusters[ka].radius + skin;
        near_a = (ca_world[ka] - cb[kc]).squaredNorm() < rr * rr;
      }
      if (!near_a) continue;
      for (int j = cl.begin; j < cl.end; ++j) {
        const double rj = tmpl_.spheres[j].radius;
        const Vector3d rel = pb[j] - A.x;
        if (rel.squaredNorm() > (Rb + rj + skin) * (Rb + rj + skin)) continue;
        const Vector3d pl = Rat * rel;
        // Reach r_i + r_j + skin <= 4 r_max (skin <= 2 r_max) exceeds the 2x2x2 query's
        // 2 r_max: use 3x3x3.
        for_near_spheres_wide(tmpl_, pl, [&](int i) {
          const double rr = tmpl_.spheres[i].radius + rj + skin;
          if ((pl - tmpl_.spheres[i].pos).squaredNorm() < rr * rr) L.ij.emplace_back(i, j);
        });
      }
    }
    if (L.ij.size() > first) {
      std::sort(L.ij.begin() + static_cast<std::ptrdiff_t>(first), L.ij.end());
      L.b.push_back(b);
      L.start.push_back(static_cast<int>(L.ij.size()));
    }
  }
  has_list_[a] = 1;
}

template <bool kAll>
void System::forces_on(std::size_t a, Vector3d& F, Vector3d& T, double& max_ovl, std::int64_t& n_contacts) {
  const Body& A = bodies_[a];
  const double Rb = tmpl_.bounding_radius;
  F = Vector3d(0, 0, -liquid_.buoyant_weight);
  T = Vector3d::Zero();
  const Vector3d wa = omega_[a];
  const NeighbourList& nl = lists_[a];
  const auto& pa = world_[a];
  for (std::size_t k = 0; k < nl.b.size(); ++k) {
    const std::size_t b = static_cast<std::size_t>(nl.b[k]);
    const Body& B = bodies_[b];
    const Vector3d wb = B.asleep ? Vector3d::Zero() : omega_[b];
    const auto& pb = world_[b];
    // The sphere pairs of this grain pair that touch now. Two grains meeting on a face touch
    // through many pairs at once: the pair's dashpots share one critical damping (each gets
    // 1/sqrt(n) of its own), else the contact is n-fold overdamped and the explicit step
    // oscillates (the stiffness grows only as n, the damping rate as n^(3/2)).
    int touching[kMaxPairContacts];
    int n_touch = 0;
    auto overlaps = [&](int e) {
      const auto [i, j] = nl.ij[e];
      const double rr = tmpl_.spheres[i].radius + tmpl_.spheres[j].radius, d2 = (pb[j] - pa[i]).squaredNorm();
      return d2 < rr * rr && d2 != 0;
    };
    for (int e = nl.start[k]; e < nl.start[k + 1]; ++e)
      if (overlaps(e)) {
        if (n_touch < kMaxPairContacts) touching[n_touch] = e;
        ++n_touch;
      }
    if (n_touch == 0) continue;
    const double share = 1.0 / std::sqrt(static_cast<double>(n_touch));
    auto contact = [&](int e) {
      const auto [i, j] = nl.ij[e];
      const double ri = tmpl_.spheres[i].radius, rj = tmpl_.spheres[j].radius;
      const Vector3d d = pb[j] - pa[i];
      const double dist = d.norm(), delta = ri + rj - dist;
      const Vector3d n = d / dist;
      const Vector3d arm_a = (pa[i] - A.x) + n * (ri - 0.5 * delta);
      const Vector3d cp = A.x + arm_a;
      const Vector3d va = A.v + wa.cross(arm_a), vb = B.v + wb.cross(cp - B.x);
      const double vn = (vb - va).dot(n);  // > 0: separating
      // Dashpot for the mass this contact actually moves (translation and rotation of both
      // grains): restitution holds at every contact, and the explicit step stays stable at tip
      // contacts that see a small fraction of the grain mass.
      const Vector3d ca = arm_a.cross(n), cb = (cp - B.x).cross(n);
      const Matrix3d& Ia = inv_inertia_world_[a];
      double inv_m = 1.0 / m_trans_ + ca.dot(Ia * ca);
      if (!B.asleep) inv_m += 1.0 / m_trans_ + cb.dot(inv_inertia_world_[b] * cb);
      // Contact memory: both grains of a pair read the same stored record; the lower index
      // (or the awake one of the two) stores the update.
      const bool a_lo = a < b;
      std::uint64_t key = 0;
      const Spring* stored = nullptr;
      if (memory_) {
        key = a_lo ? spring_key(a, b, i, j) : spring_key(b, a, j, i);
        stored = find_spring(key);
      }
      const double zeta = !lubrication_ ? damping_ratio_ : stored ? stored->zeta : impact_damping_ratio(-vn);
      const double f_kv = kn_ * delta - share * zeta * 2.0 * std::sqrt(kn_ / inv_m) * vn;
      const double f = case_.dashpot_tension ? f_kv : std::max(0.0, f_kv);
      F -= f * n;
      T -= arm_a.cross(f * n);
      Vector3d xi = Vector3d::Zero();
      if (case_.friction > 0) {
        // Tangential spring-dashpot capped by Coulomb's mu f_n (Cundall & Strack, Geotechnique
        // 29, 47 (1979)).
        if (stored) xi = a_lo ? stored->xi : Vector3d(-stored->xi);
        xi -= xi.dot(n) * n;  // keep it in the current tangent plane
        const Vector3d vrel = vb - va, vt = vrel - vrel.dot(n) * n;
        if (!kAll) xi += vt * dt_;
        const double gt = 0.5 * share * zeta * 2.0 * std::sqrt(kn_ / inv_m);
        Vector3d ft = kt_ * xi + gt * vt;  // on a: dragged along by b
        const double cap = case_.friction * std::max(0.0, f), ftn = ft.norm();
        if (ftn > cap) {  // sliding: the spring holds just the Coulomb force
          ft *= ftn > 0 ? cap / ftn : 0.0;
          xi = (ft - gt * vt) / kt_;
        }
        F += ft;
        T += arm_a.cross(ft);
      }
      if (case_.rolling_friction > 0) T += rolling_torque(wa - wb, ri * rj / (ri + rj), std::max(0.0, f));
      if (memory_ && !kAll && (a_lo || B.asleep)) springs_out_[a].push_back({key, a_lo ? xi : Vector3d(-xi), zeta});
      max_ovl = std::max(max_ovl, delta / std::min(ri, rj));
      ++n_contacts;
      // A sleeper wakes when hit, or with friction when rubbed, faster than wake_speed.
      if (!kAll && B.asleep && (case_.friction > 0 ? (vb - va).norm() : std::abs(vn)) > case_.wake_speed_m_s)
        std::atomic_ref<std::uint8_t>(wake_flag_[b]).store(1, std::memory_order_relaxed);
    };
    if (n_touch <= kMaxPairContacts)
      for (int q = 0; q < n_touch; ++q) contact(touching[q]);
    else  // more touching pairs than the buffer holds: test them again
      for (int e = nl.start[k]; e < nl.start[k + 1]; ++e)
        if (overlaps(e)) contact(e);
  }
  // Semirigid walls x = 0, Lx, y = 0, Ly and the floor z = 0, on the contact spheres; a stiff
  // penalty on the centre keeps it inside (the paper's walls let grains protrude, not escape).
  const auto& L = case_.domain_m;
  const bool near_wall = A.x.x() < Rb || A.x.x() > L[0] - Rb || A.x.y() < Rb || A.x.y() > L[1] - Rb || A.x.z() < Rb;
  if (near_wall) {
    const auto& ca = world_clusters_[a];
    static const Vector3d normals[5] = {Vector3d(1, 0, 0), Vector3d(-1, 0, 0), Vector3d(0, 1, 0),
                                        Vector3d(0, -1, 0), Vector3d(0, 0, 1)};
    // Each wall's touching spheres share one critical damping, as between grains (above).
    int n_wall[5] = {0, 0, 0, 0, 0};
    double share[5];
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t kc = 0; kc < ca.size(); ++kc) {
        const auto& cl = tmpl_.clusters[kc];
        const Vector3d& cc = ca[kc];
        if (cc.x() > cl.radius && cc.x() < L[0] - cl.radius && cc.y() > cl.radius && cc.y() < L[1] - cl.radius &&
            cc.z() > cl.radius)
          continue;
        for (int k = cl.begin; k < cl.end; ++k) {
          const double r = tmpl_.spheres[k].radius;
          const Vector3d p = A.x + rot_[a] * tmpl_.spheres[k].pos;  // wall spheres need not be active
          const double gaps[5] = {p.x(), L[0] - p.x(), p.y(), L[1] - p.y(), p.z()};
          for (int w = 0; w < 5; ++w) {
            const double delta = r - gaps[w];
            if (delta <= 0) continue;
            if (pass == 0) {
              ++n_wall[w];
              continue;
            }
            const Vector3d arm = p - normals[w] * (r - 0.5 * delta) - A.x;
            const Vector3d vc = A.v + wa.cross(arm);
            const double vn = vc.dot(normals[w]);  // > 0: leaving the wall
            const Vector3d cw = arm.cross(normals[w]);
            const double inv_m = 1.0 / m_trans_ + cw.dot(inv_inertia_world_[a] * cw);
            std::uint64_t key = 0;
            const Spring* stored = nullptr;
            if (memory_) {
              key = spring_key(a, kWallBase + w, k, 0);
              stored = find_spring(key);
            }
            const double zeta = !lubrication_ ? damping_ratio_ : stored ? stored->zeta : impact_damping_ratio(-vn);
            const double f_kv = kw_ * delta - share[w] * zeta * 2.0 * std::sqrt(kw_ / inv_m) * vn;
            const double f = case_.dashpot_tension ? f_kv : std::max(0.0, f_kv);
            F += f * normals[w];
            T += arm.cross(f * normals[w]);
            Vector3d xi = Vector3d::Zero();
            if (case_.wall_friction > 0) {
              // As between grains, the wall standing still: the grain's contact point slides.
              const Vector3d& nw = normals[w];
              if (stored) xi = stored->xi - stored->xi.dot(nw) * nw;
              const Vector3d vt = -(vc - vn * nw);  // the wall relative to the grain
              if (!kAll) xi += vt * dt_;
              const double ktw = case_.tangential_stiffness_ratio * kw_;
              const double gt = 0.5 * share[w] * zeta * 2.0 * std::sqrt(kw_ / inv_m);
              Vector3d ft = ktw * xi + gt * vt;
              const double cap = case_.wall_friction * std::max(0.0, f), ftn = ft.norm();
              if (ftn > cap) {
                ft *= ftn > 0 ? cap / ftn : 0.0;
                xi = (ft - gt * vt) / ktw;
              }
              F += ft;
              T += arm.cross(ft);
            }
            if (case_.rolling_friction > 0) T += rolling_torque(wa, r, std::max(0.0, f));
            if (memory_ && !kAll) springs_out_[a].push_back({key, xi, zeta});
            max_ovl = std::max(max_ovl, delta / r);
          }
        }
      }
      if (pass == 0) {
        if (n_wall[0] + n_wall[1] + n_wall[2] + n_wall[3] + n_wall[4] == 0) break;
        for (int w = 0; w < 5; ++w) share[w] = n_wall[w] > 0 ? 1.0 / std::sqrt(static_cast<double>(n_wall[w])) : 0.0;
      }
    }
    const double kc = 10.0 * kn_, gc = 2.0 * std::sqrt(kc * m_trans_);
    const double cg[5] = {A.x.x(), L[0] - A.x.x(), A.x.y(), L[1] - A.x.y(), A.x.z()};
    static const Vector3d cn[5] = {Vector3d(1, 0, 0), Vector3d(-1, 0, 0), Vector3d(0, 1, 0),
                                   Vector3d(0, -1, 0), Vector3d(0, 0, 1)};
    for (int w = 0; w < 5; ++w)
      if (cg[w] < 0) F += std::max(0.0, -kc * cg[w] - gc * A.v.dot(cn[w])) * cn[w];
  }
}

void System::step() {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(bodies_.size());
  // A fork/join costs microseconds, and far more when cores are shared: below a few thousand
  // awake contact spheres the step runs on one thread.
  par_ = static_cast<std::int64_t>(n_awake()) * static_cast<std::int64_t>(tmpl_.spheres.size()) >= kParallelSpheres;
#pragma omp parallel for schedule(static) if (par_)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (!bodies_[g].asleep) {
      if (move_every_sphere_) update_world(static_cast<std::size_t>(g));
      else update_active(static_cast<std::size_t>(g));
    }
  refresh_lists(false);
  double max_ovl = stats_.max_overlap_frac;
  std::int64_t contacts = 0;
#pragma omp parallel for schedule(dynamic, 16) reduction(max : max_ovl) reduction(+ : contacts) if (par_)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (!bodies_[g].asleep) forces_on<false>(static_cast<std::size_t>(g), force_[g], torque_[g], max_ovl, contacts);
  stats_.max_overlap_frac = max_ovl;
  stats_.contact_evals += contacts;
  if (memory_) merge_springs();
  if (max_ovl > case_.max_overlap_fraction)
    throw std::runtime_error("overlap reached " + std::to_string(max_ovl) + " of a sphere radius (limit " +
                             std::to_string(case_.max_overlap_fraction) +
                             "): contacts too soft or time step too large; raise kn_n_m or lower dt_fraction");
  const double decay = case_.drag_time_s > 0 ? std::exp(-dt_ / case_.drag_time_s) : 1.0;
  const double weight = liquid_.buoyant_weight;
  if (liquid_.on && case_.hindered) {
    // The liquid's voidage and velocity from this step's grain positions and velocities.
    slab_z_.resize(bodies_.size());
    slab_vz_.resize(bodies_.size());
    for (std::size_t g = 0; g < bodies_.size(); ++g) {
      slab_z_[g] = bodies_[g].x.z();
      slab_vz_[g] = bodies_[g].v.z();
    }
    slabs_.build(slab_z_, slab_vz_, tmpl_.volume, case_.domain_m[0] * case_.domain_m[1], case_.slab_height_d * case_.d_env_m);
  }
  const double Rb = tmpl_.bounding_radius;
  int bad = -1;
#pragma omp parallel for schedule(static) if (par_)
  for (std::ptrdiff_t g = 0; g < n; ++g) {
    Body& b = bodies_[g];
    if (b.asleep) continue;
    if (liquid_.on) {
      liquid_step(static_cast<std::size_t>(g), force_[g], torque_[g]);
    } else {
      // Symplectic Euler, with the background drag applied as an exact exponential decay.
      b.v = (b.v + force_[g] * (dt_ / mass_)) * decay;
      b.x += b.v * dt_;
      b.L = (b.L + torque_[g] * dt_) * decay;
    }
    const Vector3d w = omega(b);
    const double angle = w.norm() * dt_;
    if (angle > 0) {
      const Quaterniond dq(Eigen::AngleAxisd(angle, w / w.norm()));
      b.q = (dq * b.q).normalized();
    }
    if (!b.x.allFinite() || !b.v.allFinite() || !b.L.allFinite()) {
#pragma omp critical
      bad = static_cast<int>(g);
    }
    if (case_.sleep) {
      const bool calm = b.v.norm() < case_.sleep_speed_m_s && w.norm() * Rb < case_.sleep_speed_m_s &&
                        force_[g].norm() < case_.sleep_force_fraction * weight;
      b.calm_steps = calm ? b.calm_steps + 1 : 0;
      if (b.calm_steps >= case_.sleep_steps) {
        b.asleep = 1;
        b.v.setZero();
        b.L.setZero();
        update_world(static_cast<std::size_t>(g));  // a sleeper's cached spheres are where it rests
      }
    }
  }
  if (bad >= 0)
    throw std::runtime_error("numerical blow-up: grain " + std::to_string(bad) + " has a non-finite state at step " +
                             std::to_string(stats_.steps));
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (wake_flag_[g]) {
      wake_flag_[g] = 0;
      if (bodies_[g].asleep) {
        bodies_[g].asleep = 0;
        bodies_[g].calm_steps = 0;
        ++stats_.wakeups;
      }
    }
  ++stats_.steps;
  stats_.time += dt_;
}

const System::Spring* System::find_spring(std::uint64_t key) const {
  const auto it = std::lower_bound(springs_.begin(), springs_.end(), key,
                                   [](const Spring& s, std::uint64_t k) { return s.key < k; });
  return it != springs_.end() && it->key == key ? &*it : nullptr;
}

double System::impact_damping_ratio(double vn_approach) const {
  const double st = impact_stokes(liquid_.rho_s, liquid_.rho_f, liquid_.added_mass_coefficient, liquid_.d,
                                  std::max(0.0, vn_approach), liquid_.mu);
  return damping_ratio_for_restitution(wet_restitution(case_.restitution, st));
}

Vector3d System::rolling_torque(const Vector3d& w_rel, double r_eff, double f_n) const {
  // Constant resisting torque mu_r r_eff f_n against the relative rolling (Ai et al., Powder
  // Technol. 206, 269 (2011), model A), made viscous below the rate it would stop within ten
  // steps, so that it never reverses the rotation it resists.
  const double m_r = case_.rolling_friction * r_eff * f_n, w = w_rel.norm();
  if (m_r <= 0 || w == 0) return Vector3d::Zero();
  const double w_c = 10.0 * m_r * dt_ / inertia_.minCoeff();
  return -m_r / std::max(w, w_c) * w_rel;
}

// One step of grain g in the liquid: the drag F_d = beta (u - v) relative to the local liquid
// velocity, with beta frozen at the step's start, integrated exactly with the other forces
// (exponential Euler): v' = v + (F + beta (u - v)) dt/m phi(beta dt/m), phi(a) = (1 - e^-a)/a.
// Stable and exact in the overdamped limit however short the relaxation time m/beta is, and the
// symplectic Euler of the dry model when beta -> 0. m includes the added mass.
void System::liquid_step(std::size_t g, const Vector3d& F, const Vector3d& T) {
  Body& b = bodies_[g];
  const double m = liquid_.translational_mass;
  Vector3d u = Vector3d::Zero();
  double eps = 1;
  if (case_.hindered) {
    eps = slabs_.voidage(b.x.z());
    u.z() = slabs_.liquid_velocity(b.x.z());
  }
  const Vector3d slip = u - b.v;
  const double beta = drag_.beta(slip.norm(), eps);
  auto phi = [](double a) { return a > 1e-8 ? -std::expm1(-a) / a : 1.0 - 0.5 * a; };
  b.v += (F + beta * slip) * (dt_ / m * phi(beta * dt_ / m));
  b.x += b.v * dt_;
  // Stokes torque -pi mu d^3 omega on the equivalent sphere, exact for the mean moment of inertia.
  const double I = inertia_.mean(), beta_r = liquid_.rotational_drag;
  b.L += (T - beta_r * omega_[g]) * (dt_ * phi(beta_r * dt_ / I));
}

// The springs after a force pass: those written by it (touching pairs with an awake grain) and
// those of pairs whose grains both sleep (no force pass saw them), sorted by key.
void System::merge_springs() {
  std::vector<Spring>& next = springs_next_;  // reused: no allocation per step
  next.clear();
  for (const auto& s : springs_) {
    const std::uint64_t hi = (s.key >> 24) & 0xFFFFF;
    if (bodies_[s.key >> 44].asleep && (hi >= kWallBase || bodies_[hi].asleep)) next.push_back(s);
  }
  for (auto& out : springs_out_) {
    next.insert(next.end(), out.begin(), out.end());
    out.clear();
  }
  std::sort(next.begin(), next.end(), [](const Spring& x, const Spring& y) { return x.key < y.key; });
  springs_.swap(next);
}

int System::n_awake() const {
  int k = 0;
  for (const auto& b : bodies_) k += !b.asleep;
  return k;
}

double System::kinetic_energy() const {
  double e = 0;
  for (const auto& b : bodies_) e += 0.5 * mass_ * b.v.squaredNorm() + 0.5 * b.L.dot(omega(b));
  return e;
}

bool System::at_rest() const {
  if (case_.sleep) return n_awake() == 0;
  // Without sleeping: mean kinetic energy per grain below 1e-9 m g d.
  return kinetic_energy() / bodies_.size() < 1e-9 * mass_ * case_.gravity_m_s2 * case_.d_env_m && stats_.steps > 100;
}

void System::refresh_lists(bool all) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(bodies_.size());
  // Lists are valid while no two spheres have closed in by the skin since the last rebuild. With
  // D_g the displacement of grain g since then and any common vector c, two spheres closed in by
  // at most 2 max_g (|D_g - c| + angle_g R_bound): taking c as the mean displacement, a cloud
  // falling together keeps its lists. Sleepers count with D = 0.
  bool missing = false;
  Vector3d mean = Vector3d::Zero();
  for (std::ptrdiff_t g = 0; g < n; ++g) {
    if (!bodies_[g].asleep && !has_list_[g]) missing = true;
    mean += bodies_[g].x - x_ref_[g];
  }
  mean /= static_cast<double>(n);
  double worst = 0;
  for (std::ptrdiff_t g = 0; g < n; ++g) {
    const double ang = bodies_[g].q.angularDistance(q_ref_[g]);
    worst = std::max(worst, (bodies_[g].x - x_ref_[g] - mean).norm() + ang * tmpl_.bounding_radius);
  }
  // A grain that woke needs a list; building it alone would not bound its neighbours' motion
  // since their lists were built, so every awake grain is rebuilt.
  if (!(worst > 0.5 * skin_ || all || missing)) return;
  const bool par = par_ || all;
  // Lists are built from every sphere of every grain: bring the inactive ones up to date.
#pragma omp parallel for schedule(static) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (!bodies_[g].asleep) sphere_positions(static_cast<std::size_t>(g), world_[g]);
  build_cells();
#pragma omp parallel for schedule(dynamic, 8) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g) {
    if (bodies_[g].asleep && !all) {
      has_list_[g] = 0;
      continue;
    }
    build_list(static_cast<std::size_t>(g));
  }
  for (std::ptrdiff_t g = 0; g < n; ++g) {
    x_ref_[g] = bodies_[g].x;
    q_ref_[g] = bodies_[g].q;
  }
  ++stats_.list_builds;
  collect_active();
}

std::vector<Vector3d> System::unbalanced_forces() {
  for (std::size_t g = 0; g < bodies_.size(); ++g) update_world(g);
  refresh_lists(true);
  std::vector<Vector3d> out(bodies_.size());
  double ovl = 0;
  std::int64_t nc = 0;
  for (std::size_t g = 0; g < bodies_.size(); ++g) {
    Vector3d T;
    forces_on<true>(g, out[g], T, ovl, nc);
  }
  return out;
}

// ---- checkpoint ------------------------------------------------------------------------------
namespace {
// K2: contact records carry their impact damping ratio (K1: friction springs only; still read).
constexpr char kMagic[8] = {'G', 'P', 'D', 'E', 'M', 'C', 'K', '2'};
constexpr char kMagicV1[8] = {'G', 'P', 'D', 'E', 'M', 'C', 'K', '1'};
template <class T>
void put(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void get(const std::string& s, std::size_t& pos, T& v, const std::string& path) {
  if (pos + sizeof v > s.size()) throw std::runtime_error(path + ": checkpoint truncated");
  std::memcpy(&v, s.data() + pos, sizeof v);
  pos += sizeof v;
}
}  // namespace

void System::save(const std::string& path) const {
  std::string s(kMagic, 8);
  put(s, case_hash(case_));
  put(s, static_cast<std::uint64_t>(bodies_.size()));
  put(s, stats_.steps);
  put(s, stats_.time);
  put(s, stats_.max_overlap_frac);
  put(s, stats_.wakeups);
  put(s, stats_.contact_evals);
  for (const auto& b : bodies_) {
    for (int k = 0; k < 3; ++k) put(s, b.x[k]);
    for (int k = 0; k < 3; ++k) put(s, b.v[k]);
    for (int k = 0; k < 3; ++k) put(s, b.L[k]);
    put(s, b.q.w());
    put(s, b.q.x());
    put(s, b.q.y());
    put(s, b.q.z());
    put(s, b.asleep);
    put(s, b.calm_steps);
  }
  if (memory_) {  // (checkpoints without contact memory keep the earlier layout)
    put(s, static_cast<std::uint64_t>(springs_.size()));
    for (const auto& sp : springs_) {
      put(s, sp.key);
      for (int k = 0; k < 3; ++k) put(s, sp.xi[k]);
      put(s, sp.zeta);
    }
  }
  std::uint64_t sum = 1469598103934665603ULL;
  for (char ch : s) sum = (sum ^ static_cast<unsigned char>(ch)) * 1099511628211ULL;
  put(s, sum);
  detail::write_file_atomic(path, s);
}

bool System::is_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, 8);
  return in.gcount() == 8 && (std::memcmp(head, kMagic, 8) == 0 || std::memcmp(head, kMagicV1, 8) == 0);
}

void System::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open checkpoint");
  const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const bool v1 = s.size() >= 16 && std::memcmp(s.data(), kMagicV1, 8) == 0;
  if (s.size() < 16 || (std::memcmp(s.data(), kMagic, 8) != 0 && !v1)) throw std::runtime_error(path + ": not a grainpack DEM checkpoint");
  std::uint64_t sum = 1469598103934665603ULL;
  for (std::size_t k = 0; k + 8 < s.size() + 0 && k < s.size() - 8; ++k) sum = (sum ^ static_cast<unsigned char>(s[k])) * 1099511628211ULL;
  std::uint64_t stored;
  std::memcpy(&stored, s.data() + s.size() - 8, 8);
  if (sum != stored) throw std::runtime_error(path + ": checkpoint checksum mismatch (corrupt file)");
  std::size_t pos = 8;
  std::uint64_t hash, n;
  get(s, pos, hash, path);
  if (hash != case_hash(case_)) throw std::runtime_error(path + ": checkpoint belongs to a different case");
  get(s, pos, n, path);
  if (n != static_cast<std::uint64_t>(case_.n_grains)) throw std::runtime_error(path + ": grain count differs");
  get(s, pos, stats_.steps, path);
  get(s, pos, stats_.time, path);
  get(s, pos, stats_.max_overlap_frac, path);
  get(s, pos, stats_.wakeups, path);
  get(s, pos, stats_.contact_evals, path);
  bodies_.assign(n, Body{});
  for (auto& b : bodies_) {
    for (int k = 0; k < 3; ++k) get(s, pos, b.x[k], path);
    for (int k = 0; k < 3; ++k) get(s, pos, b.v[k], path);
    for (int k = 0; k < 3; ++k) get(s, pos, b.L[k], path);
    double w, x, y, z;
    get(s, pos, w, path);
    get(s, pos, x, path);
    get(s, pos, y, path);
    get(s, pos, z, path);
    b.q = Quaterniond(w, x, y, z);
    get(s, pos, b.asleep, path);
    get(s, pos, b.calm_steps, path);
  }
  reset_derived();
  if (memory_) {
    std::uint64_t ns;
    get(s, pos, ns, path);
    const std::size_t record = v1 ? 32 : 40;
    if (ns > (s.size() - pos) / record) throw std::runtime_error(path + ": checkpoint truncated (springs)");
    springs_.resize(ns);
    for (auto& sp : springs_) {
      get(s, pos, sp.key, path);
      for (int k = 0; k < 3; ++k) get(s, pos, sp.xi[k], path);
      sp.zeta = damping_ratio_;
      if (!v1) get(s, pos, sp.zeta, path);
    }
  }
  for (std::size_t g = 0; g < n; ++g) update_world(g);
}

// Everything computed from the bodies (caches, lists, scratch): rebuilt, never saved.
void System::reset_derived() {
  const std::size_t n = bodies_.size();
  world_.assign(n, {});
  world_clusters_.assign(n, {});
  inv_inertia_world_.assign(n, Matrix3d::Zero());
  rot_.assign(n, Matrix3d::Identity());
  omega_.assign(n, Vector3d::Zero());
  active_.assign(n, {});
  wake_flag_.assign(n, 0);
  force_.assign(n, Vector3d::Zero());
  torque_.assign(n, Vector3d::Zero());
  lists_.assign(n, {});
  x_ref_.assign(n, Vector3d::Zero());
  q_ref_.assign(n, Quaterniond::Identity());
  has_list_.assign(n, 0);
  springs_.clear();
  springs_out_.assign(n, {});
}

}  // namespace grainpack::dem
