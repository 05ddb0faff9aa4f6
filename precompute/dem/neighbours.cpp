// SPDX-License-Identifier: BSD-3-Clause
// DEM neighbour search: cell list of grain centres, per-grain sphere-pair lists, and their validity.
#include "system.hpp"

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


std::vector<int> System::neighbours(std::size_t g) const {
  const NeighbourList& nl = lists_[g];
  std::vector<int> out;
  for (std::size_t k = 0; k < nl.b.size(); ++k)
    if (nl.start[k + 1] > nl.start[k]) out.push_back(nl.b[k]);
  return out;
}


void System::build_cells() {
  const auto& L = case_.domain_m;
  // Grains may protrude above the domain top while settling starts, so the top cell row is open.
  cx_ = boundary_.lateral_cells(0);
  cy_ = boundary_.lateral_cells(1);
  cz_ = std::max(1, int(L[2] / boundary_.cell()));
  const std::size_t nc = static_cast<std::size_t>(cx_) * cy_ * cz_;
  cell_start_.assign(nc + 1, 0);
  cell_items_.resize(bodies_.size());
  std::vector<int> idx(bodies_.size());
  for (std::size_t g = 0; g < bodies_.size(); ++g) {
    const Vector3d& p = bodies_[g].x;
    const int ix = boundary_.cell_of(p.x(), boundary_.cell_x(), cx_), iy = boundary_.cell_of(p.y(), boundary_.cell_y(), cy_), iz = std::clamp(int(p.z() / boundary_.cell()), 0, cz_ - 1);
    idx[g] = (iz * cy_ + iy) * cx_ + ix;
    ++cell_start_[idx[g] + 1];
  }
  for (std::size_t c = 1; c <= nc; ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t g = 0; g < bodies_.size(); ++g) cell_items_[fill[idx[g]]++] = static_cast<int>(g);
}

// The candidate neighbours of grain a, sorted, from the cell list of the last grain-level build:
// grains whose centres were then within 2 bounding radii + skin (their sphere pairs unbuilt).
void System::find_candidates(std::size_t a, NeighbourList& out) const {
  const double Rb = tmpl_.bounding_radius, reach = 2 * Rb + skin_;
  const Vector3d& xa = x_ref_[a];
  out.b.clear();
  const int ix = boundary_.cell_of(xa.x(), boundary_.cell_x(), cx_), iy = boundary_.cell_of(xa.y(), boundary_.cell_y(), cy_), iz = std::clamp(int(xa.z() / boundary_.cell()), 0, cz_ - 1);
  int x0, x1, y0, y1;
  boundary_.neighbour_cells(ix, cx_, x0, x1);
  boundary_.neighbour_cells(iy, cy_, y0, y1);
  for (int z = std::max(0, iz - 1); z <= std::min(cz_ - 1, iz + 1); ++z)
    for (int yy = y0; yy <= y1; ++yy)
      for (int xx = x0; xx <= x1; ++xx) {
        const int x = (xx + cx_) % cx_, y = (yy + cy_) % cy_;
        const int c = (z * cy_ + y) * cx_ + x;
        for (int kb = cell_start_[c]; kb < cell_start_[c + 1]; ++kb) {
          const int b = cell_items_[kb];
          if (static_cast<std::size_t>(b) == a) continue;
          if ((x_ref_[b] + boundary_.image_shift(xa, x_ref_[b]) - xa).squaredNorm() >= reach * reach) continue;
          out.b.push_back(b);
        }
      }
  std::sort(out.b.begin(), out.b.end());
  out.shift.resize(out.b.size());
  for (std::size_t k = 0; k < out.b.size(); ++k) out.shift[k] = boundary_.image_shift(xa, x_ref_[out.b[k]]);
  out.ref.assign(out.b.size(), PairRef{});
  out.start.assign(out.b.size() + 1, 0);
  out.ij.clear();
}

// Appends to ij the sphere pairs of grain a with candidate b (at image shift) closer than
// r_i + r_j + skin now, sorted (i, j), from both grains' current sphere and cluster centres
// (every sphere, placed for the build), and records both poses in ref.
void System::build_pair(std::size_t a, int b, const Vector3d& sh, PairRef& ref, std::vector<std::pair<int, int>>& ij) const {
  const Body& A = bodies_[a];
  ref = {true, A.x, bodies_[b].x, A.q, bodies_[b].q};
  if (point_grain_) {
    // One sphere each: the candidate reach is the sphere reach, so the pair stays listed as long
    // as the candidates are valid (the grain-level criterion), wherever it is now.
    ij.emplace_back(0, 0);
    return;
  }
  const double Rb = tmpl_.bounding_radius, skin = skin_;
  const Matrix3d Rat = A.q.toRotationMatrix().transpose();
  const std::size_t first = ij.size();
  const auto& pb = poses_.spheres[b];
  const auto& cb = poses_.clusters[b];
  const auto& ca_world = poses_.clusters[a];
  for (std::size_t kc = 0; kc < cb.size(); ++kc) {
    const auto& cl = tmpl_.clusters[kc];
    const double reach = Rb + cl.radius + skin;
    const Vector3d cbk = cb[kc] + sh;
    if ((cbk - A.x).squaredNorm() > reach * reach) continue;
    bool near_a = false;  // is this cluster of B near any cluster of A?
    for (std::size_t ka = 0; ka < ca_world.size() && !near_a; ++ka) {
      const double rr = cl.radius + tmpl_.clusters[ka].radius + skin;
      near_a = (ca_world[ka] - cbk).squaredNorm() < rr * rr;
    }
    if (!near_a) continue;
    for (int j = cl.begin; j < cl.end; ++j) {
      const double rj = tmpl_.spheres[j].radius;
      const Vector3d rel = pb[j] + sh - A.x;
      if (rel.squaredNorm() > (Rb + rj + skin) * (Rb + rj + skin)) continue;
      const Vector3d pl = Rat * rel;
      // Reach r_i + r_j + skin <= 4 r_max (skin <= 2 r_max) exceeds the 2x2x2 query's
      // 2 r_max: use 3x3x3.
      detail::for_near_spheres_wide(tmpl_, pl, [&](int i) {
        const double rr = tmpl_.spheres[i].radius + rj + skin;
        if ((pl - tmpl_.spheres[i].pos).squaredNorm() < rr * rr) ij.emplace_back(i, j);
      });
    }
  }
  std::sort(ij.begin() + static_cast<std::ptrdiff_t>(first), ij.end());
}

// A pair's sphere list holds every pair that can touch while the two grains' relative motion
// since its build is under the skin: the translation of b relative to a, plus for each grain
// its rotation's largest sphere displacement, 2 sin(angle / 2) times the rotation reach.
bool System::pair_valid(std::size_t a, int b, const PairRef& ref, double margin) const {
  if (!ref.built) return false;
  if (point_grain_) return true;  // valid with the candidates (build_pair)
  const Body &A = bodies_[a], &B = bodies_[static_cast<std::size_t>(b)];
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
void System::rebuild_pairs(std::size_t a, const std::vector<int>& which) {
  NeighbourList& L = lists_[a];
  static thread_local std::vector<std::pair<int, int>> ij;
  static thread_local std::vector<int> start;
  ij.clear();
  start.assign(1, 0);
  std::size_t r = 0;
  for (std::size_t k = 0; k < L.b.size(); ++k) {
    if (r < which.size() && which[r] == static_cast<int>(k)) {
      build_pair(a, L.b[k], L.shift[k], L.ref[k], ij);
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
void System::rebuild_grain_lists(bool all, double margin) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(bodies_.size());
  const bool par = par_ || all;
  // Pair builds read every sphere of both grains: place them all.
#pragma omp parallel for schedule(static) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (!bodies_[g].asleep) {
      poses_.place_spheres(static_cast<std::size_t>(g), bodies_[g]);
    }
  for (std::ptrdiff_t g = 0; g < n; ++g) x_ref_[g] = bodies_[g].x;
  order_by_x();
  build_cells();
#pragma omp parallel for schedule(dynamic, 8) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g) {
    const std::size_t a = static_cast<std::size_t>(g);
    NeighbourList& L = lists_[a];
    if (bodies_[g].asleep && !all) {
      has_list_[a] = 0;
      L.b.clear();
      L.start.assign(1, 0);
      L.ij.clear();
      L.shift.clear();
      L.ref.clear();
      continue;
    }
    static thread_local NeighbourList fresh;
    find_candidates(a, fresh);
    // A candidate that was one before keeps its sphere list while valid; the others get theirs.
    const bool keep = has_list_[a] && !all;
    std::size_t ko = 0;
    for (std::size_t k = 0; k < fresh.b.size(); ++k) {
      if (keep) {
        while (ko < L.b.size() && L.b[ko] < fresh.b[k]) ++ko;
        if (ko < L.b.size() && L.b[ko] == fresh.b[k] && L.shift[ko] == fresh.shift[k] && pair_valid(a, L.b[ko], L.ref[ko], margin)) {
          fresh.ij.insert(fresh.ij.end(), L.ij.begin() + L.start[ko], L.ij.begin() + L.start[ko + 1]);
          fresh.ref[k] = L.ref[ko];
        }
      }
      if (!fresh.ref[k].built) build_pair(a, fresh.b[k], fresh.shift[k], fresh.ref[k], fresh.ij);
      fresh.start[k + 1] = static_cast<int>(fresh.ij.size());
    }
    L.b.assign(fresh.b.begin(), fresh.b.end());
    L.shift.assign(fresh.shift.begin(), fresh.shift.end());
    L.ref.assign(fresh.ref.begin(), fresh.ref.end());
    L.start.assign(fresh.start.begin(), fresh.start.end());
    L.ij.assign(fresh.ij.begin(), fresh.ij.end());
    has_list_[a] = 1;
  }
  ++stats_.list_builds;
  ++candidates_version_;
}

void System::refresh_lists(bool all, double margin) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(bodies_.size());
  // Candidates stay valid while no two centres have closed in by the skin since the grain-level
  // build: with D_g the displacement of grain g since then and any common vector c, two centres
  // closed in by at most 2 max_g |D_g - c|; taking c as the mean displacement, a cloud falling
  // together keeps its candidates. Sleepers count with D = 0. Orientation does not enter.
  if (all || cell_start_.empty()) return rebuild_grain_lists(true);
  Vector3d mean = Vector3d::Zero();
  for (std::ptrdiff_t g = 0; g < n; ++g) mean += bodies_[g].x - x_ref_[g];
  mean /= static_cast<double>(n);
  double worst = 0;
  for (std::ptrdiff_t g = 0; g < n; ++g) worst = std::max(worst, (bodies_[g].x - x_ref_[g] - mean).squaredNorm());
  if (2 * std::sqrt(worst) + margin > skin_) return rebuild_grain_lists(false, margin);
  // Between grain-level builds: a grain that woke gets its candidates, and each awake grain's
  // pairs that moved by the skin get their sphere lists anew, alone. A flier's own lists serve
  // no one until it lands (its partners evaluate its pairs from their lists): checked then.
  // Each grain checks its own pairs (in parallel: every pair of every awake grain, every step).
  int any = 0, new_candidates = 0;
  const auto mark = [&](int g) { std::atomic_ref<std::uint8_t>(need_world_[static_cast<std::size_t>(g)]).store(1, std::memory_order_relaxed); };
#pragma omp parallel reduction(|| : any, new_candidates) if (par_)
  {
    const auto [lo, hi] = threads_.owned_range();
    const double t0 = omp_get_wtime();
    for (std::ptrdiff_t i = lo; i < hi; ++i) {
      const std::ptrdiff_t g = threads_.grain(i);
      if (bodies_[g].asleep || flying_[g]) continue;
      NeighbourList& L = lists_[g];
      if (!has_list_[g]) {
        find_candidates(static_cast<std::size_t>(g), L);
        has_list_[g] = 1;
        new_candidates = 1;
      } else if (point_grain_) {
        continue;  // its pairs live as long as its candidates
      }
      auto& re = rebuilt_[g];
      re.clear();
      for (std::size_t k = 0; k < L.b.size(); ++k) {
        // A pair skipped until the next flight boundary needs its list only then, and the boundary
        // checks it (with the reach as margin) before anything reads it.
        if (L.ref[k].far_until > stats_.steps) continue;
        if (!pair_valid(static_cast<std::size_t>(g), L.b[k], L.ref[k], margin)) {
          re.push_back(static_cast<int>(k));
          mark(static_cast<int>(g));
          mark(L.b[k]);
          any = 1;
        }
      }
    }
    threads_.add_busy(t0);
  }
  if (new_candidates) ++candidates_version_;
  if (!any) return;
  const bool par = par_;
#pragma omp parallel for schedule(static) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (need_world_[g]) {
      need_world_[g] = 0;
      if (bodies_[g].asleep) continue;  // a sleeper's cached spheres are where it rests
      poses_.place_spheres(static_cast<std::size_t>(g), bodies_[g]);
    }
#pragma omp parallel for schedule(dynamic, 8) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (!rebuilt_[g].empty()) rebuild_pairs(static_cast<std::size_t>(g), rebuilt_[g]);
  for (auto& r : rebuilt_) r.clear();
}

}  // namespace grainpack::dem
