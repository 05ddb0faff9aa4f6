// SPDX-License-Identifier: BSD-3-Clause
// Grain templates: contact spheres in the body frame and mass properties of the true envelope.
#ifndef GRAINPACK_PRECOMPUTE_DEM_GRAIN_HPP
#define GRAINPACK_PRECOMPUTE_DEM_GRAIN_HPP

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

namespace grainpack::dem {

struct Sphere {
  Eigen::Vector3d pos;  // body frame, m
  double radius;        // m
};

// A rigid grain shape. Mass properties come from the envelope, not from the spheres, which
// only detect contacts (paper Sec. III A).
struct GrainTemplate {
  std::string description;
  std::vector<Sphere> spheres;
  double volume = 0;                  // envelope volume, m^3
  double d_env = 0;                   // equivalent diameter, m
  double l_env = 0;                   // widest length of the envelope, m
  double chi = 0, psi = 0;            // shape parameters of the envelope
  Eigen::Vector3d inertia_per_mass;   // principal moments / mass, body axes, m^2
  double bounding_radius = 0;         // max |pos| + radius over spheres, m
  double max_sphere_radius = 0;
  double sphere_inset = 1;            // dendrites: depth of the sphere centres, in radii
  // Body-frame hash of the spheres, for contact search against another grain's spheres.
  double cell = 0;
  Eigen::Vector3d grid_lo;
  int nx = 0, ny = 0, nz = 0;
  std::vector<int> cell_start, cell_items;  // CSR: spheres of cell c are items[start[c]..start[c+1])
  // Spatial clusters of spheres (spheres are stored cluster by cluster), so a pair test can skip
  // whole groups of spheres far from the other grain.
  struct Cluster {
    Eigen::Vector3d centre;  // body frame
    double radius;           // encloses the cluster's spheres
    int begin, end;          // sphere index range
  };
  std::vector<Cluster> clusters;
  void build_grid();
};

// Dendrite envelope of apex angle theta and equivalent diameter d_env, its surface lined with
// about n_target monodisperse spheres tangent to it from inside (the count is matched by
// bisection on the sphere radius; the achieved count is in spheres.size()). inset_fraction: how
// deep the sphere centres lie below the surface, in sphere radii (1: tangent from inside, as the
// paper; 0: centred on the surface, so the contact shape is the envelope grown by one radius).
GrainTemplate make_dendrite(double theta_rad, double d_env, int n_target, double inset_fraction = 1);
// Point p inside the dendrite envelope of the unit frame (cube half-side 1, pyramids of height h).
bool inside_dendrite_envelope(const Eigen::Vector3d& p, double h);
// Volume of the dendrite envelope grown by grow_fraction x d_env (every point within that
// distance of it), over the envelope's own volume: the shape the contact spheres present when they
// protrude beyond the surface (sphere_inset < 1). Monte Carlo over n_points in the bounding cube.
struct GrownVolume {
  double ratio, se;
};
GrownVolume dendrite_grown_volume(double theta_rad, double grow_fraction, long n_points, std::uint64_t seed = 1);
// Volume enclosed by the contact surface of the dendrite clump make_dendrite(theta, ., n_target,
// inset) over the envelope's volume: the points inside a contact sphere, or inside the envelope
// deeper than the sphere centres (behind the sphere layer). Stratified Monte Carlo over n^3
// points of the bounding cube; se bounds the sampling error.
GrownVolume dendrite_contact_volume(double theta_rad, int n_target, double inset, int n_per_axis = 160, std::uint64_t seed = 1);
// The inset at which that volume equals the envelope's (sphere_inset = volume): the packing
// fraction then counts the volume the grains present to each other (docs/validation.md §10).
double matched_dendrite_inset(double theta_rad, int n_target, int n_per_axis = 160);
// Globular envelope: the six spheres themselves (Eq. 5).
GrainTemplate make_globular(double xi, double d_env);
GrainTemplate make_sphere(double d_env);
// Prolate spheroid of axis ratio aspect (long axis along body x), clumped by n_spheres spheres
// on the axis, each the largest inscribed sphere at its position.
GrainTemplate make_spheroid(double aspect, double d_env, int n_spheres);
// Spheres read from a file: lines "x y z r" in units of d_env (comments '#'); the envelope is the
// union of the spheres, its volume and inertia estimated on a grid of grid_n^3 points.
GrainTemplate make_from_file(const std::string& path, double d_env, int grid_n = 160);

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_GRAIN_HPP
