// SPDX-License-Identifier: BSD-3-Clause
// DEM set-up: random sequential addition of positions, Shoemaker orientations, release speed.
#include "system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "hydro.hpp"  // the library's settling speed and free fall, for the release
#include "template_grid.hpp"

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

}  // namespace


void System::initialise() {
  const std::size_t n = static_cast<std::size_t>(case_.scene.n_grains);
  bodies_.assign(n, Body{});
  reset_derived();
  std::mt19937_64 rng(case_.scene.seed);
  const double r_bound = tmpl_.bounding_radius;
  const auto& L = case_.scene.domain_m;
  const double top = case_.scene.fill_height_m > 0 ? std::min(case_.scene.fill_height_m, L[2]) : L[2];
  if (L[0] < 2 * r_bound || L[1] < 2 * r_bound || L[2] < 2 * r_bound)
    throw std::runtime_error("domain_m smaller than one grain (bounding diameter " + std::to_string(2 * r_bound) + " m)");
  if (top < 2 * r_bound)
    throw std::runtime_error("fill_height_m = " + std::to_string(top) + " m is below one grain's bounding diameter (" +
                             std::to_string(2 * r_bound) + " m): no grain fits the fill region");
  // Decide from volumes first (5000 grains that could not fit took 66 s to say so): random
  // sequential addition jams near 0.38 even for spheres (Talbot, Schaaf and Tarjus, Mol. Phys.
  // 72, 1397 (1991): 0.3841 in 3D); clumps of other shapes jam lower.
  const double region = L[0] * L[1] * top, fraction = double(n) * tmpl_.volume / region;
  if (fraction > 0.38)
    throw std::runtime_error("n_grains = " + std::to_string(n) + " fill " + std::to_string(fraction) +
                             " of the fill region (domain_m x fill_height_m): random sequential addition jams below 0.38; "
                             "raise fill_height_m or domain_m, or lower n_grains");
  // Placed grains in a coarse grid for the overlap test.
  const int gx = boundary_.lateral_cells(0), gy = boundary_.lateral_cells(1), gz = std::max(1, int(top / boundary_.cell()));
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(gx) * gy * gz);
  auto gidx = [&](const Vector3d& p) {
    return std::array<int, 3>{boundary_.cell_of(p.x(), boundary_.cell_x(), gx), boundary_.cell_of(p.y(), boundary_.cell_y(), gy), std::clamp(int(p.z() / boundary_.cell()), 0, gz - 1)};
  };
  // Periodic: centres anywhere across the width (no wall to keep clear of).
  const double margin_x = boundary_.placement_margin(r_bound);
  std::vector<Vector3d> cand;
  for (std::size_t g = 0; g < n; ++g) {
    bool placed = false;
    for (int attempt = 0; attempt < 200000 && !placed; ++attempt) {
      Body b;
      b.q = shoemaker(rng);
      b.x = Vector3d(uniform(rng, margin_x, L[0] - margin_x), uniform(rng, margin_x, L[1] - margin_x), uniform(rng, r_bound, top - r_bound));
      bodies_[g] = b;
      sphere_positions(g, cand);
      const auto c = gidx(b.x);
      int x0, x1, y0, y1;
      boundary_.neighbour_cells(c[0], gx, x0, x1);
      boundary_.neighbour_cells(c[1], gy, y0, y1);
      bool clash = false;
      for (int z = std::max(0, c[2] - 1); z <= std::min(gz - 1, c[2] + 1) && !clash; ++z)
        for (int yy = y0; yy <= y1 && !clash; ++yy)
          for (int xx = x0; xx <= x1 && !clash; ++xx)
            for (int o : grid[(static_cast<std::size_t>(z) * gy + (yy + gy) % gy) * gx + (xx + gx) % gx]) {
              const Vector3d xo = bodies_[o].x + boundary_.image_shift(b.x, bodies_[o].x);
              if ((xo - b.x).squaredNorm() >= 4 * r_bound * r_bound) continue;
              const Matrix3d Rt = bodies_[o].q.toRotationMatrix().transpose();
              for (std::size_t k = 0; k < cand.size() && !clash; ++k) {
                const Vector3d pl = Rt * (cand[k] - xo);
                const double rk = tmpl_.spheres[k].radius;
                detail::for_near_spheres(tmpl_, pl, [&](int j) {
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
  if (case_.integration.number_by_x)  // the threads' slabs' order (order_by_x), made the grains' own
    std::stable_sort(bodies_.begin(), bodies_.end(), [&](const Body& p, const Body& q) { return boundary_.wrapped_x(p.x) < boundary_.wrapped_x(q.x); });
  // Release speed: at rest, at the single-grain settling speed (the grains enter the region from
  // a column long enough to reach it), or after a free fall from release_drop_m (Eq. A2): the
  // part of the column they cross unhindered is skipped, not simulated.
  double v0 = 0;
  if (case_.scene.release == Release::free_fall) v0 = grainpack::detail::free_fall_velocity(case_.integration.gravity_m_s2, case_.scene.release_drop_m);
  if (case_.scene.release == Release::terminal) v0 = case_.groups.v_sed;
  for (auto& b : bodies_) b.v = Vector3d(0, 0, -v0);
  for (std::size_t g = 0; g < n; ++g) poses_.update_world(g, bodies_[g]);
  stats_ = Stats{};
}

}  // namespace grainpack::dem
