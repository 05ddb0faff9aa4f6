// SPDX-License-Identifier: BSD-3-Clause
// DEM neighbour search: cell list of grain centres, per-grain sphere-pair lists, and the spheres they make active.
#include "system.hpp"

#include <algorithm>
#include <cmath>

#include "template_grid.hpp"

namespace grainpack::dem {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

}  // namespace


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


void System::build_cells() {
  const auto& L = case_.domain_m;
  // Grains may protrude above the domain top while settling starts, so the top cell row is open.
  cx_ = std::max(1, int(L[0] / cell_));
  cy_ = std::max(1, int(L[1] / cell_));
  cz_ = std::max(1, int(L[2] / cell_));
  if (periodic_) {
    cx_ = static_cast<int>(std::lround(L[0] / cell_x_));
    cy_ = static_cast<int>(std::lround(L[1] / cell_y_));
  }
  const std::size_t nc = static_cast<std::size_t>(cx_) * cy_ * cz_;
  cell_start_.assign(nc + 1, 0);
  cell_items_.resize(bodies_.size());
  std::vector<int> idx(bodies_.size());
  for (std::size_t g = 0; g < bodies_.size(); ++g) {
    const Vector3d& p = bodies_[g].x;
    const int ix = cell_of(p.x(), cell_x_, cx_), iy = cell_of(p.y(), cell_y_, cy_), iz = std::clamp(int(p.z() / cell_), 0, cz_ - 1);
    idx[g] = (iz * cy_ + iy) * cx_ + ix;
    ++cell_start_[idx[g] + 1];
  }
  for (std::size_t c = 1; c <= nc; ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t g = 0; g < bodies_.size(); ++g) cell_items_[fill[idx[g]]++] = static_cast<int>(g);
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
  L.shift.clear();
  const int ix = cell_of(A.x.x(), cell_x_, cx_), iy = cell_of(A.x.y(), cell_y_, cy_), iz = std::clamp(int(A.x.z() / cell_), 0, cz_ - 1);
  // Lateral neighbour cells: clipped at walls, wrapped when periodic (then 3 distinct ones).
  auto lateral_range = [&](int i, int n, int& lo, int& hi) {
    lo = periodic_ ? i - 1 : std::max(0, i - 1);
    hi = periodic_ ? i + 1 : std::min(n - 1, i + 1);
  };
  int x0, x1, y0, y1;
  lateral_range(ix, cx_, x0, x1);
  lateral_range(iy, cy_, y0, y1);
  std::vector<int> nbrs;
  for (int z = std::max(0, iz - 1); z <= std::min(cz_ - 1, iz + 1); ++z)
    for (int yy = y0; yy <= y1; ++yy)
      for (int xx = x0; xx <= x1; ++xx) {
        const int x = (xx + cx_) % cx_, y = (yy + cy_) % cy_;
        const int c = (z * cy_ + y) * cx_ + x;
        for (int kb = cell_start_[c]; kb < cell_start_[c + 1]; ++kb) {
          const int b = cell_items_[kb];
          if (static_cast<std::size_t>(b) == a) continue;
          if ((bodies_[b].x + image_shift(A.x, bodies_[b].x) - A.x).squaredNorm() >= (2 * Rb + skin) * (2 * Rb + skin)) continue;
          nbrs.push_back(b);
        }
      }
  std::sort(nbrs.begin(), nbrs.end());
  const auto& ca_world = world_clusters_[a];
  for (int b : nbrs) {
    const Vector3d sh = image_shift(A.x, bodies_[b].x);
    const auto& pb = world_[b];
    const auto& cb = world_clusters_[b];
    const std::size_t first = L.ij.size();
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
          if ((pl - tmpl_.spheres[i].pos).squaredNorm() < rr * rr) L.ij.emplace_back(i, j);
        });
      }
    }
    if (L.ij.size() > first) {
      std::sort(L.ij.begin() + static_cast<std::ptrdiff_t>(first), L.ij.end());
      L.b.push_back(b);
      L.shift.push_back(sh);
      L.start.push_back(static_cast<int>(L.ij.size()));
    }
  }
  has_list_[a] = 1;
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
  if (point_grain_) {  // no rotation term: compare squared distances, one square root
    for (std::ptrdiff_t g = 0; g < n; ++g) worst = std::max(worst, (bodies_[g].x - x_ref_[g] - mean).squaredNorm());
    worst = std::sqrt(worst);
  } else {
    for (std::ptrdiff_t g = 0; g < n; ++g) {
      const double ang = bodies_[g].q.angularDistance(q_ref_[g]);
      worst = std::max(worst, (bodies_[g].x - x_ref_[g] - mean).norm() + ang * tmpl_.bounding_radius);
    }
  }
  // A grain that woke needs a list; building it alone would not bound its neighbours' motion
  // since their lists were built, so every awake grain is rebuilt.
  if (!(worst > 0.5 * skin_ || all || missing)) return;
  const bool par = par_ || all;
  // Lists are built from every sphere of every grain: bring the inactive ones up to date.
#pragma omp parallel for schedule(static) if (par)
  for (std::ptrdiff_t g = 0; g < n; ++g)
    if (!bodies_[g].asleep) {
      sphere_positions(static_cast<std::size_t>(g), world_[g]);
      update_clusters(static_cast<std::size_t>(g));
    }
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

}  // namespace grainpack::dem
