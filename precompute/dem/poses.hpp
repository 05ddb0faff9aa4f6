// SPDX-License-Identifier: BSD-3-Clause
// The grains' poses as the contact code reads them: per grain its rotation matrix, world inverse
// inertia and angular velocity (refreshed once a step for every awake grain), and its contact
// spheres' and clusters' centres (placed when a list build reads them, and when a grain falls
// asleep; the force pass places the spheres it tests from the poses instead).
#ifndef GRAINPACK_PRECOMPUTE_DEM_POSES_HPP
#define GRAINPACK_PRECOMPUTE_DEM_POSES_HPP

#include <Eigen/Dense>
#include <vector>

#include "body.hpp"
#include "grain.hpp"

namespace grainpack::dem {

class GrainPoses {
 public:
  // Grains of template tmpl (its sphere and cluster centres are copied) with principal moments
  // of inertia `inertia`, kg m^2. isotropic: one moment (cubic symmetry), so omega = L / I in any
  // frame; point_grain: one sphere at the centre, whose orientation never matters.
  void configure(const GrainTemplate& tmpl, const Eigen::Vector3d& inertia, bool isotropic, bool point_grain);
  void reset(std::size_t n_grains);  // every grain unplaced
  // Rotation, world inverse inertia and angular velocity of grain g from its body b.
  const Eigen::Matrix3d& update_pose(std::size_t g, const Body& b);
  // Cluster centres from the pose: they serve the list builds and a sleeper's neighbours only,
  // refreshed at each list build and when a grain's spheres are all placed, not every step.
  void update_clusters(std::size_t g, const Body& b);
  // The pose, the clusters and every contact sphere of g.
  void update_world(std::size_t g, const Body& b);
  // Every contact sphere and cluster of g placed from its body, the pose left as it is.
  void place_spheres(std::size_t g, const Body& b);
  // World positions of a body's contact spheres.
  void sphere_positions(const Body& b, std::vector<Eigen::Vector3d>& out) const;
  // Angular velocity of a body, rad/s.
  Eigen::Vector3d omega_of(const Body& b) const;

  std::vector<std::vector<Eigen::Vector3d>> spheres;   // contact-sphere centres, as last placed
  std::vector<std::vector<Eigen::Vector3d>> clusters;  // cluster centres, as last placed
  std::vector<Eigen::Matrix3d> rot;                    // body -> world
  std::vector<Eigen::Matrix3d> inv_inertia;            // R I^-1 R^T
  std::vector<Eigen::Vector3d> omega;                  // angular velocity at the step's start

 private:
  std::vector<Eigen::Vector3d> sphere_pos_, cluster_pos_;  // the template's, in the body frame
  Eigen::Vector3d inertia_ = Eigen::Vector3d::Ones();
  bool isotropic_ = false, point_grain_ = false;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_POSES_HPP
