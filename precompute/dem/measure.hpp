// SPDX-License-Identifier: BSD-3-Clause
// Packing fraction by Voronoi tessellation (voro++), Eq. (10), in a region and as a profile.
#ifndef GRAINPACK_PRECOMPUTE_DEM_MEASURE_HPP
#define GRAINPACK_PRECOMPUTE_DEM_MEASURE_HPP

#include <Eigen/Dense>
#include <array>
#include <vector>

namespace grainpack::dem {

struct RegionPacking {
  double g = 0;          // sum V_env / sum V_cell over centres in the region
  double g_se = 0;       // bootstrap standard error over the cells (within-run sampling)
  int n_cells = 0;
  double volume_cells = 0;
};

struct ProfilePoint {
  double z_lo, z_hi, g;
  int n_cells;
};

// Voronoi cells only for the centres inside 'box' (x0 x1 y0 y1 z0 z1), walls = the domain
// (periodic_xy: x and y periodic, the centres wrapped into the box).
RegionPacking packing_in_box(const std::vector<Eigen::Vector3d>& centres, double v_env,
                             const std::array<double, 3>& domain, const std::array<double, 6>& box,
                             unsigned seed = 12345, bool periodic_xy = false);
// g(z) in slabs of thickness dz over the column x, y in [margin, L - margin].
std::vector<ProfilePoint> packing_profile(const std::vector<Eigen::Vector3d>& centres, double v_env,
                                          const std::array<double, 3>& domain, double margin,
                                          double dz, double z_top, bool periodic_xy = false);
// Sum of all cell volumes (equals the domain volume: a test of the tessellation set-up).
double total_cell_volume(const std::vector<Eigen::Vector3d>& centres, const std::array<double, 3>& domain,
                         bool periodic_xy = false);

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_MEASURE_HPP
