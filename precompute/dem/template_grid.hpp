// SPDX-License-Identifier: BSD-3-Clause
// Queries of a grain template's body-frame sphere grid, shared by placement and neighbour lists.
#ifndef GRAINPACK_PRECOMPUTE_DEM_TEMPLATE_GRID_HPP
#define GRAINPACK_PRECOMPUTE_DEM_TEMPLATE_GRID_HPP

#include <algorithm>
#include <cmath>

#include "grain.hpp"

namespace grainpack::dem::detail {

// Calls f(i) for the spheres of template t in the 2x2x2 block of cells nearest to body-frame point
// pl. The cell pitch is 4 r_max, twice the contact range, so the block holds every sphere that a
// sphere of radius <= r_max at pl can touch.
template <class F>
void for_near_spheres(const GrainTemplate& t, const Eigen::Vector3d& pl, F&& f) {
  const Eigen::Vector3d q = (pl - t.grid_lo) / t.cell;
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
void for_near_spheres_wide(const GrainTemplate& t, const Eigen::Vector3d& pl, F&& f) {
  const Eigen::Vector3d q = (pl - t.grid_lo) / t.cell;
  const int ix = static_cast<int>(std::floor(q.x())), iy = static_cast<int>(std::floor(q.y())),
            iz = static_cast<int>(std::floor(q.z()));
  for (int z = std::max(0, iz - 1); z <= std::min(t.nz - 1, iz + 1); ++z)
    for (int y = std::max(0, iy - 1); y <= std::min(t.ny - 1, iy + 1); ++y)
      for (int x = std::max(0, ix - 1); x <= std::min(t.nx - 1, ix + 1); ++x) {
        const int c = (z * t.ny + y) * t.nx + x;
        for (int k = t.cell_start[c]; k < t.cell_start[c + 1]; ++k) f(t.cell_items[k]);
      }
}


}  // namespace grainpack::dem::detail

#endif  // GRAINPACK_PRECOMPUTE_DEM_TEMPLATE_GRID_HPP
