// SPDX-License-Identifier: BSD-3-Clause
// voro++ tessellation of grain centres inside the walled domain.
#include "measure.hpp"

#include <voro++/voro++.hh>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace grainpack::dem {
namespace {

// A container sized for ~5 particles per block (voro++'s advice), centres clamped into the box
// (a semirigid wall may leave a centre a hair outside).
// Periodic: centres wrapped into [0, L) in x and y (the DEM never wraps its positions).
std::unique_ptr<voro::container> fill(const std::vector<Eigen::Vector3d>& c, const std::array<double, 3>& L, bool periodic) {
  const double per = std::cbrt(L[0] * L[1] * L[2] / std::max<std::size_t>(1, c.size()) * 5.0);
  auto n = [&](double len) { return std::max(1, static_cast<int>(len / per)); };
  auto con = std::make_unique<voro::container>(0, L[0], 0, L[1], 0, L[2], n(L[0]), n(L[1]), n(L[2]), periodic,
                                               periodic, false, 8);
  const double eps = 1e-9 * std::max({L[0], L[1], L[2]});
  auto lateral = [&](double x, double len) {
    if (!periodic) return std::clamp(x, eps, len - eps);
    const double w = x - len * std::floor(x / len);
    return w >= len ? 0.0 : w;
  };
  for (std::size_t i = 0; i < c.size(); ++i)
    con->put(static_cast<int>(i), lateral(c[i].x(), L[0]), lateral(c[i].y(), L[1]), std::clamp(c[i].z(), eps, L[2] - eps));
  return con;
}

}  // namespace

RegionPacking packing_in_box(const std::vector<Eigen::Vector3d>& centres, double v_env,
                             const std::array<double, 3>& L, const std::array<double, 6>& box, unsigned seed,
                             bool periodic_xy) {
  auto con = fill(centres, L, periodic_xy);
  voro::c_loop_subset loop(*con);
  // A periodic direction holds the whole width once: a region reaching past [0, L] (an omega_d
  // of 14.1421 d is 1.7e-7 m wider than a 14.1421 d box) would loop over image blocks, where
  // voro++'s compute_cell dereferences a null block as soon as a centre sits in the overhang.
  std::array<double, 6> b = box;
  if (periodic_xy) {
    b[0] = std::max(b[0], 0.0), b[1] = std::min(b[1], L[0]);
    b[2] = std::max(b[2], 0.0), b[3] = std::min(b[3], L[1]);
  }
  loop.setup_box(b[0], b[1], b[2], b[3], b[4], b[5], true);
  voro::voronoicell cell;
  std::vector<double> vols;
  if (loop.start()) do {
      if (con->compute_cell(cell, loop)) vols.push_back(cell.volume());
    } while (loop.inc());
  RegionPacking r;
  r.n_cells = static_cast<int>(vols.size());
  if (vols.empty()) return r;
  double sum = 0;
  for (double v : vols) sum += v;
  r.volume_cells = sum;
  r.g = v_env * vols.size() / sum;
  // Bootstrap over cells: the sampling error of the ratio within this one packing.
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, vols.size() - 1);
  double s1 = 0, s2 = 0;
  const int reps = 400;
  for (int b = 0; b < reps; ++b) {
    double s = 0;
    for (std::size_t k = 0; k < vols.size(); ++k) s += vols[pick(rng)];
    const double g = v_env * vols.size() / s;
    s1 += g;
    s2 += g * g;
  }
  r.g_se = std::sqrt(std::max(0.0, s2 / reps - (s1 / reps) * (s1 / reps)));
  return r;
}

std::vector<ProfilePoint> packing_profile(const std::vector<Eigen::Vector3d>& centres, double v_env,
                                          const std::array<double, 3>& L, double margin, double dz, double z_top,
                                          bool periodic_xy) {
  auto con = fill(centres, L, periodic_xy);
  voro::c_loop_subset loop(*con);
  loop.setup_box(margin, L[0] - margin, margin, L[1] - margin, 0, std::min(z_top, L[2]), true);
  voro::voronoicell cell;
  const int nb = std::max(1, static_cast<int>(std::ceil(std::min(z_top, L[2]) / dz)));
  std::vector<double> vol(nb, 0);
  std::vector<int> cnt(nb, 0);
  double x, y, z;
  if (loop.start()) do {
      if (con->compute_cell(cell, loop)) {
        loop.pos(x, y, z);
        const int b = std::clamp(static_cast<int>(z / dz), 0, nb - 1);
        vol[b] += cell.volume();
        ++cnt[b];
      }
    } while (loop.inc());
  std::vector<ProfilePoint> out;
  for (int b = 0; b < nb; ++b)
    if (cnt[b] > 0) out.push_back({b * dz, (b + 1) * dz, v_env * cnt[b] / vol[b], cnt[b]});
  return out;
}

double total_cell_volume(const std::vector<Eigen::Vector3d>& centres, const std::array<double, 3>& L, bool periodic_xy) {
  auto con = fill(centres, L, periodic_xy);
  return con->sum_cell_volumes();
}

}  // namespace grainpack::dem
