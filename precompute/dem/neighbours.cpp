// SPDX-License-Identifier: BSD-3-Clause
// Neighbour lists (neighbour_lists.hpp): cell list of grain centres, per-grain sphere-pair lists, and their validity.
#include "neighbour_lists.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "template_grid.hpp"

namespace grainpack::dem {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

}  // namespace


void NeighbourLists::reset(std::size_t n) {
  lists_.assign(n, {});
  ++candidates_version_;
  x_ref_.assign(n, Vector3d::Zero());
  has_list_.assign(n, 0);
  need_world_.assign(n, 0);
  rebuilt_.assign(n, {});
  cell_start_.clear();  // no grain-level list yet
}

std::vector<int> NeighbourLists::neighbours(std::size_t g) const {
  const NeighbourList& nl = lists_[g];
  std::vector<int> out;
  for (std::size_t k = 0; k < nl.b.size(); ++k)
    if (nl.start[k + 1] > nl.start[k]) out.push_back(nl.b[k]);
  return out;
}


void NeighbourLists::build_cells(const ListScene& s) {
  const Boundary& boundary = s.boundary;
  const auto& bodies = s.bodies;
  // Grains may protrude above the domain top while settling starts, so the top cell row is open.
  cx_ = boundary.lateral_cells(0);
  cy_ = boundary.lateral_cells(1);
  cz_ = std::max(1, int(boundary.domain_height() / boundary.cell()));
  const std::size_t nc = static_cast<std::size_t>(cx_) * cy_ * cz_;
  cell_start_.assign(nc + 1, 0);
  cell_items_.resize(bodies.size());
  std::vector<int> idx(bodies.size());
  for (std::size_t g = 0; g < bodies.size(); ++g) {
    const Vector3d& p = bodies[g].x;
    const int ix = boundary.cell_of(p.x(), boundary.cell_x(), cx_), iy = boundary.cell_of(p.y(), boundary.cell_y(), cy_), iz = std::clamp(int(p.z() / boundary.cell()), 0, cz_ - 1);
    idx[g] = (iz * cy_ + iy) * cx_ + ix;
    ++cell_start_[idx[g] + 1];
  }
  for (std::size_t c = 1; c <= nc; ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t g = 0; g < bodies.size(); ++g) cell_items_[fill[idx[g]]++] = static_cast<int>(g);
}

// The candidate neighbours of grain a, sorted, from the cell list of the last grain-level build:
// grains whose centres were then within 2 bounding radii + skin (their sphere pairs unbuilt).
void NeighbourLists::find_candidates(const ListScene& s, std::size_t a, NeighbourList& out) const {
  const Boundary& boundary = s.boundary;
  const double r_bound = s.tmpl.bounding_radius, reach = 2 * r_bound + skin_;
  const Vector3d& xa = x_ref_[a];
  out.b.clear();
  const int ix = boundary.cell_of(xa.x(), boundary.cell_x(), cx_), iy = boundary.cell_of(xa.y(), boundary.cell_y(), cy_), iz = std::clamp(int(xa.z() / boundary.cell()), 0, cz_ - 1);
  int x0, x1, y0, y1;
  boundary.neighbour_cells(ix, cx_, x0, x1);
  boundary.neighbour_cells(iy, cy_, y0, y1);
  for (int z = std::max(0, iz - 1); z <= std::min(cz_ - 1, iz + 1); ++z)
    for (int yy = y0; yy <= y1; ++yy)
      for (int xx = x0; xx <= x1; ++xx) {
        const int x = (xx + cx_) % cx_, y = (yy + cy_) % cy_;
        const int c = (z * cy_ + y) * cx_ + x;
        for (int kb = cell_start_[c]; kb < cell_start_[c + 1]; ++kb) {
          const int b = cell_items_[kb];
          if (static_cast<std::size_t>(b) == a) continue;
          if ((x_ref_[b] + boundary.image_shift(xa, x_ref_[b]) - xa).squaredNorm() >= reach * reach) continue;
          out.b.push_back(b);
        }
      }
  std::sort(out.b.begin(), out.b.end());
  out.shift.resize(out.b.size());
  for (std::size_t k = 0; k < out.b.size(); ++k) out.shift[k] = boundary.image_shift(xa, x_ref_[out.b[k]]);
  out.ref.assign(out.b.size(), PairRef{});
  out.start.assign(out.b.size() + 1, 0);
  out.ij.clear();
}

// Appends to ij the sphere pairs of grain a with candidate b (at image shift) closer than
// r_i + r_j + skin now, sorted (i, j), from both grains' current sphere and cluster centres
// (every sphere, placed for the build), and records both poses in ref.
void NeighbourLists::build_pair(const ListScene& s, std::size_t a, int b, const Vector3d& sh, PairRef& ref,
                                std::vector<std::pair<int, int>>& ij) const {
  const GrainTemplate& tmpl = s.tmpl;
  const Body& A = s.bodies[a];
  ref = {true, A.x, s.bodies[b].x, A.q, s.bodies[b].q};
  if (s.point_grain) {
    // One sphere each: the candidate reach is the sphere reach, so the pair stays listed as long
    // as the candidates are valid (the grain-level criterion), wherever it is now.
    ij.emplace_back(0, 0);
    return;
  }
  const double r_bound = tmpl.bounding_radius, skin = skin_;
  const Matrix3d Rat = A.q.toRotationMatrix().transpose();
  const std::size_t first = ij.size();
  const auto& pb = s.poses.spheres[b];
  const auto& cb = s.poses.clusters[b];
  const auto& ca_world = s.poses.clusters[a];
  for (std::size_t kc = 0; kc < cb.size(); ++kc) {
    const auto& cl = tmpl.clusters[kc];
    const double reach = r_bound + cl.radius + skin;
    const Vector3d cbk = cb[kc] + sh;
    if ((cbk - A.x).squaredNorm() > reach * reach) continue;
    bool near_a = false;  // is this cluster of B near any cluster of A?
    for (std::size_t ka = 0; ka < ca_world.size() && !near_a; ++ka) {
      const double rr = cl.radius + tmpl.clusters[ka].radius + skin;
      near_a = (ca_world[ka] - cbk).squaredNorm() < rr * rr;
    }
    if (!near_a) continue;
    for (int j = cl.begin; j < cl.end; ++j) {
      const double rj = tmpl.spheres[j].radius;
      const Vector3d rel = pb[j] + sh - A.x;
      if (rel.squaredNorm() > (r_bound + rj + skin) * (r_bound + rj + skin)) continue;
      const Vector3d pl = Rat * rel;
      // Reach r_i + r_j + skin <= 4 r_max (skin <= 2 r_max) exceeds the 2x2x2 query's
      // 2 r_max: use 3x3x3.
      detail::for_near_spheres_wide(tmpl, pl, [&](int i) {
        const double rr = tmpl.spheres[i].radius + rj + skin;
        if ((pl - tmpl.spheres[i].pos).squaredNorm() < rr * rr) ij.emplace_back(i, j);
      });
    }
  }
  std::sort(ij.begin() + static_cast<std::ptrdiff_t>(first), ij.end());
}

// A pair's sphere list holds every pair that can touch while the two grains' relative motion
// since its build is under the skin: the translation of b relative to a, plus for each grain
// its rotation's largest sphere displacement, 2 sin(angle / 2) times the rotation reach.
bool NeighbourLists::pair_valid(const ListScene& s, std::size_t a, int b, const PairRef& ref, double margin) const {
  if (!ref.built) return false;
  if (s.point_grain) return true;  // valid with the candidates (build_pair)
  const Body &A = s.bodies[a], &B = s.bodies[static_cast<std::size_t>(b)];
  auto chord = [](const Eigen::Quaterniond& q, const Eigen::Quaterniond& q0) {
    const double c = std::min(1.0, std::abs(q.dot(q0)));  // cos(angle / 2)
    return 2.0 * std::sqrt(std::max(0.0, (1.0 - c) * (1.0 + c)));
  };
  const double closing = ((A.x - ref.xa) - (B.x - ref.xb)).norm() + (chord(A.q, ref.qa) + chord(B.q, ref.qb)) * rotation_reach_;
  return closing + margin < skin_;
}

// Grain a's sphere lists anew for the candidates in `which` (sorted), the others' copied as they
// are: built in scratch, then copied into the list's own storage, so that lists keep their
// capacity and place and a step walks them in memory order (reallocating each build scatters
// them: 20 % slower).
void NeighbourLists::rebuild_pairs(const ListScene& s, std::size_t a, const std::vector<int>& which) {
  NeighbourList& L = lists_[a];
  static thread_local std::vector<std::pair<int, int>> ij;
  static thread_local std::vector<int> start;
  ij.clear();
  start.assign(1, 0);
  std::size_t r = 0;
  for (std::size_t k = 0; k < L.b.size(); ++k) {
    if (r < which.size() && which[r] == static_cast<int>(k)) {
      build_pair(s, a, L.b[k], L.shift[k], L.ref[k], ij);
      ++r;
    } else {
      ij.insert(ij.end(), L.ij.begin() + L.start[k], L.ij.begin() + L.start[k + 1]);
    }
    start.push_back(static_cast<int>(ij.size()));
  }
  L.ij.assign(ij.begin(), ij.end());
  L.start.assign(start.begin(), start.end());
}

// Grain-level build: cells and candidates anew; a pair already built keeps its sphere list while
// valid (all: every grain, sleepers too, every list from scratch).
void NeighbourLists::rebuild_grain_lists(const ListScene& s, bool all, double margin) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.bodies.size());
  const bool par = s.threaded || all;
  // Pair builds read every sphere of both grains: place them all.
#pragma omp parallel for schedule(static) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (!s.bodies[g].asleep) s.poses.place_spheres(static_cast<std::size_t>(g), s.bodies[g]);
  for (std::ptrdiff_t g = 0; g < n; ++g) x_ref_[g] = s.bodies[g].x;
  // The threads' order follows the lateral position (threads.hpp).
  std::vector<double> key(s.bodies.size());
  for (std::size_t g = 0; g < s.bodies.size(); ++g) key[g] = s.boundary.wrapped_x(s.bodies[g].x);
  s.threads.sort_by(key);
  build_cells(s);
#pragma omp parallel for schedule(dynamic, 8) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g) keep_or_build(s, static_cast<std::size_t>(g), all, margin);
  ++candidates_version_;
}

// Grain a's candidates anew; a candidate that was one before keeps its sphere list while valid,
// the others get theirs. A sleeper's list is dropped (all: kept and built like the others).
void NeighbourLists::keep_or_build(const ListScene& s, std::size_t a, bool all, double margin) {
  NeighbourList& L = lists_[a];
  if (s.bodies[a].asleep && !all) {
    has_list_[a] = 0;
    L.b.clear();
    L.start.assign(1, 0);
    L.ij.clear();
    L.shift.clear();
    L.ref.clear();
    return;
  }
  static thread_local NeighbourList fresh;
  find_candidates(s, a, fresh);
  const bool keep = has_list_[a] && !all;
  std::size_t ko = 0;
  for (std::size_t k = 0; k < fresh.b.size(); ++k) {
    if (keep) {
      while (ko < L.b.size() && L.b[ko] < fresh.b[k]) ++ko;
      if (ko < L.b.size() && L.b[ko] == fresh.b[k] && L.shift[ko] == fresh.shift[k] && pair_valid(s, a, L.b[ko], L.ref[ko], margin)) {
        fresh.ij.insert(fresh.ij.end(), L.ij.begin() + L.start[ko], L.ij.begin() + L.start[ko + 1]);
        fresh.ref[k] = L.ref[ko];
      }
    }
    if (!fresh.ref[k].built) build_pair(s, a, fresh.b[k], fresh.shift[k], fresh.ref[k], fresh.ij);
    fresh.start[k + 1] = static_cast<int>(fresh.ij.size());
  }
  L.b.assign(fresh.b.begin(), fresh.b.end());
  L.shift.assign(fresh.shift.begin(), fresh.shift.end());
  L.ref.assign(fresh.ref.begin(), fresh.ref.end());
  L.start.assign(fresh.start.begin(), fresh.start.end());
  L.ij.assign(fresh.ij.begin(), fresh.ij.end());
  has_list_[a] = 1;
}

bool NeighbourLists::refresh(const ListScene& s, bool all, double margin) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.bodies.size());
  // Candidates stay valid while no two centres have closed in by the skin since the grain-level
  // build: with D_g the displacement of grain g since then and any common vector c, two centres
  // closed in by at most 2 max_g |D_g - c|; taking c as the mean displacement, a cloud falling
  // together keeps its candidates. Sleepers count with D = 0. Orientation does not enter.
  if (all || cell_start_.empty()) {
    rebuild_grain_lists(s, true, 0.0);
    return true;
  }
  Vector3d mean = Vector3d::Zero();
  for (std::ptrdiff_t g = 0; g < n; ++g) mean += s.bodies[g].x - x_ref_[g];
  mean /= static_cast<double>(n);
  double worst = 0;
  for (std::ptrdiff_t g = 0; g < n; ++g) worst = std::max(worst, (s.bodies[g].x - x_ref_[g] - mean).squaredNorm());
  if (2 * std::sqrt(worst) + margin > skin_) {
    rebuild_grain_lists(s, false, margin);
    return true;
  }
  int any = 0, new_candidates = 0;
  mark_invalid_pairs(s, margin, any, new_candidates);
  if (new_candidates) ++candidates_version_;
  if (!any) return false;
  const bool par = s.threaded;
#pragma omp parallel for schedule(static) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (need_world_[g]) {
      need_world_[g] = 0;
      if (s.bodies[g].asleep) continue;  // a sleeper's cached spheres are where it rests
      s.poses.place_spheres(static_cast<std::size_t>(g), s.bodies[g]);
    }
#pragma omp parallel for schedule(dynamic, 8) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (!rebuilt_[g].empty()) rebuild_pairs(s, static_cast<std::size_t>(g), rebuilt_[g]);
  for (auto& r : rebuilt_) r.clear();
  return false;
}

// Between grain-level builds: a grain that woke gets its candidates, and each awake grain's
// pairs that moved by the skin are marked for new sphere lists (rebuilt_), with both grains'
// spheres to place (need_world_). A flier's own lists serve no one until it lands (its partners
// evaluate its pairs from their lists): checked then. Each grain checks its own pairs (in
// parallel: every pair of every awake grain, every step).
void NeighbourLists::mark_invalid_pairs(const ListScene& s, double margin, int& any, int& new_candidates) {
  const auto mark = [&](int g) { std::atomic_ref<std::uint8_t>(need_world_[static_cast<std::size_t>(g)]).store(1, std::memory_order_relaxed); };
#pragma omp parallel reduction(|| : any, new_candidates) if (s.threaded)
  {
    const auto [lo, hi] = s.threads.owned_range();
    const double t0 = omp_get_wtime();
    for (std::ptrdiff_t i = lo; i < hi; ++i) {
      const std::ptrdiff_t g = s.threads.grain(i);
      if (s.bodies[g].asleep || s.flying[g]) continue;
      NeighbourList& L = lists_[g];
      if (!has_list_[g]) {
        find_candidates(s, static_cast<std::size_t>(g), L);
        has_list_[g] = 1;
        new_candidates = 1;
      } else if (s.point_grain) {
        continue;  // its pairs live as long as its candidates
      }
      auto& re = rebuilt_[g];
      re.clear();
      for (std::size_t k = 0; k < L.b.size(); ++k) {
        // A pair skipped until the next flight boundary needs its list only then, and the boundary
        // checks it (with the reach as margin) before anything reads it.
        if (L.ref[k].far_until > s.step) continue;
        if (!pair_valid(s, static_cast<std::size_t>(g), L.b[k], L.ref[k], margin)) {
          re.push_back(static_cast<int>(k));
          mark(static_cast<int>(g));
          mark(L.b[k]);
          any = 1;
        }
      }
    }
    s.threads.add_busy(t0);
  }
}

void NeighbourLists::update_reverse_index(bool threaded) {
  if (reverse_version_ == candidates_version_) return;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(lists_.size());
  reverse_.resize(lists_.size());
#pragma omp parallel for schedule(dynamic, 16) if (threaded)
  for (std::ptrdiff_t g = 0; g < n; ++g) {
    const auto& la = lists_[g].b;
    reverse_[g].resize(la.size());
    for (std::size_t k = 0; k < la.size(); ++k) {
      const auto& lb = lists_[static_cast<std::size_t>(la[k])].b;
      const auto it = std::lower_bound(lb.begin(), lb.end(), static_cast<int>(g));
      reverse_[g][k] = it != lb.end() && *it == static_cast<int>(g) ? static_cast<int>(it - lb.begin()) : -1;
    }
  }
  reverse_version_ = candidates_version_;
}

}  // namespace grainpack::dem
