// SPDX-License-Identifier: BSD-3-Clause
// Fluid coupling: what the integrator needs of the liquid for one grain, in one call. The liquid
// (liquid.hpp: buoyancy, added mass), the drag law (drag.hpp) relative to the local mean liquid
// velocity, collective settling (collective.hpp: the slabs' voidage and liquid velocity) and the
// rotational Stokes drag; without a liquid, the paper's background drag of time drag_time_s.
// (Lubrication acts through the contacts' damping: contact/damping.hpp.)
#ifndef GRAINPACK_PRECOMPUTE_DEM_FLUID_HPP
#define GRAINPACK_PRECOMPUTE_DEM_FLUID_HPP

#include <Eigen/Dense>
#include <vector>

#include "body.hpp"
#include "collective.hpp"
#include "drag.hpp"
#include "liquid.hpp"

namespace grainpack::dem {

// A grain's fluid terms at the step's start: m dv/dt = F + beta (u - v), dL/dt = T - beta_r omega.
struct FluidTerms {
  double mass = 0;                               // kg: what the forces accelerate (added mass included)
  Eigen::Vector3d u = Eigen::Vector3d::Zero();   // local mean liquid velocity, m/s
  double beta = 0;                               // drag coefficient, N s/m
  double beta_r = 0;                             // rotational drag, N m s
};

class FluidCoupling {
 public:
  Liquid liquid;     // buoyancy, added mass (off: dry weight, grain mass)
  DragModel drag;
  SlabField slabs;   // collective settling: voidage and liquid velocity by height
  bool hindered = false;   // collective settling on (liquid.on and the case's hindered)
  double drag_time_s = 0;  // without a liquid: the background drag's time (0: none)
  double dry_mass = 0;     // kg, the grain's (scaled) mass without a liquid
  double mean_inertia = 0; // kg m^2
  // Slabs: the grain volume (m3), the box's floor area (m2) and the slab height (m).
  double grain_volume = 0, floor_area = 0, slab_height = 0;

  // The slabs' inputs: grain g's height and vertical velocity at the step's start.
  void prepare(std::size_t n_grains) {
    slab_z_.resize(n_grains);
    slab_vz_.resize(n_grains);
  }
  void record(std::size_t g, const Body& b) {
    slab_z_[g] = b.x.z();
    slab_vz_[g] = b.v.z();
  }
  // The liquid's voidage and velocity from the recorded positions and velocities.
  void build_slabs() { slabs.build(slab_z_, slab_vz_, grain_volume, floor_area, slab_height); }
  // Body b's fluid terms, the drag coefficient frozen at its slip now.
  FluidTerms terms(const Body& b) const {
    FluidTerms t;
    t.mass = dry_mass;
    if (liquid.on) {
      t.mass = liquid.translational_mass;
      double eps = 1;
      if (hindered) {
        eps = slabs.voidage(b.x.z());
        t.u.z() = slabs.liquid_velocity(b.x.z());
      }
      t.beta = drag.beta((t.u - b.v).norm(), eps);
      t.beta_r = liquid.rotational_drag;
    } else if (drag_time_s > 0) {
      t.beta = t.mass / drag_time_s;
      t.beta_r = mean_inertia / drag_time_s;
    }
    return t;
  }

 private:
  std::vector<double> slab_z_, slab_vz_;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_FLUID_HPP
