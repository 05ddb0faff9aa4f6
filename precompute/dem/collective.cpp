// SPDX-License-Identifier: BSD-3-Clause
#include "collective.hpp"

#include <algorithm>
#include <cmath>

namespace grainpack::dem {

void SlabField::weights(double z, int& k0, double& w1) const {
  const int n = static_cast<int>(eps_.size());
  const double s = std::clamp(z / h_ - 0.5, 0.0, static_cast<double>(n - 1));
  k0 = std::min(static_cast<int>(s), n - 1);
  w1 = s - k0;
  if (k0 == n - 1) w1 = 0;
}

void SlabField::build(const std::vector<double>& z, const std::vector<double>& vz, double grain_volume, double area,
                      double slab_height) {
  h_ = slab_height;
  double zmax = 0;
  for (double v : z) zmax = std::max(zmax, v);
  const int n = std::max(2, static_cast<int>(zmax / h_) + 2);
  std::vector<double> solid(n, 0.0), flux(n, 0.0);
  eps_.assign(n, 1.0);
  for (std::size_t g = 0; g < z.size(); ++g) {
    int k0;
    double w1;
    weights(z[g], k0, w1);
    solid[k0] += (1 - w1) * grain_volume;
    flux[k0] += (1 - w1) * grain_volume * vz[g];
    if (w1 > 0) {
      solid[k0 + 1] += w1 * grain_volume;
      flux[k0 + 1] += w1 * grain_volume * vz[g];
    }
  }
  const double slab_volume = area * h_;
  u_.assign(n, 0.0);
  for (int k = 0; k < n; ++k) {
    eps_[k] = std::max(kMinVoidage, 1.0 - solid[k] / slab_volume);
    u_[k] = -flux[k] / slab_volume / eps_[k];  // zero net volume flux
  }
}

double SlabField::voidage(double z) const {
  int k0;
  double w1;
  weights(z, k0, w1);
  return w1 > 0 ? (1 - w1) * eps_[k0] + w1 * eps_[k0 + 1] : eps_[k0];
}

double SlabField::liquid_velocity(double z) const {
  int k0;
  double w1;
  weights(z, k0, w1);
  return w1 > 0 ? (1 - w1) * u_[k0] + w1 * u_[k0 + 1] : u_[k0];
}

}  // namespace grainpack::dem
