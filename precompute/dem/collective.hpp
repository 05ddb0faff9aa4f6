// SPDX-License-Identifier: BSD-3-Clause
// Collective settling in a closed column: the mean liquid velocity and the voidage in horizontal
// slabs. The column is closed at the floor, so the net volume flux through every horizontal
// plane is zero: eps u_liquid + phi <v_grain> = 0 in each slab (the liquid the grains displace
// flows up). Grain volumes and fluxes go to the two nearest slab centres with linear weights, and
// are read back with the same weights, so the field is continuous in z.
#ifndef GRAINPACK_PRECOMPUTE_DEM_COLLECTIVE_HPP
#define GRAINPACK_PRECOMPUTE_DEM_COLLECTIVE_HPP

#include <vector>

namespace grainpack::dem {

class SlabField {
 public:
  // slab_height and area in m, m2; the grain centres z (m) and vertical velocities (m/s).
  void build(const std::vector<double>& z, const std::vector<double>& vz, double grain_volume, double area,
             double slab_height);
  double voidage(double z) const;        // 1 - solid fraction
  double liquid_velocity(double z) const;  // vertical, m/s
  int n_slabs() const { return static_cast<int>(eps_.size()); }
  double slab_height() const { return h_; }
  // Voidages below this are treated as this: a slab that takes the centres of a packed layer
  // can count more than the space holds.
  static constexpr double kMinVoidage = 0.25;

 private:
  void weights(double z, int& k0, double& w1) const;
  double h_ = 1;
  std::vector<double> eps_, u_;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_COLLECTIVE_HPP
