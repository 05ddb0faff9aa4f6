// SPDX-License-Identifier: BSD-3-Clause
#include "poses.hpp"

namespace grainpack::dem {

using Eigen::Matrix3d;
using Eigen::Vector3d;

void GrainPoses::configure(const GrainTemplate& tmpl, const Vector3d& inertia, bool isotropic, bool point_grain) {
  sphere_pos_.clear();
  for (const auto& s : tmpl.spheres) sphere_pos_.push_back(s.pos);
  cluster_pos_.clear();
  for (const auto& c : tmpl.clusters) cluster_pos_.push_back(c.centre);
  inertia_ = inertia;
  isotropic_ = isotropic;
  point_grain_ = point_grain;
}

void GrainPoses::reset(std::size_t n) {
  spheres.assign(n, {});
  clusters.assign(n, {});
  inv_inertia.assign(n, isotropic_ ? Matrix3d(Matrix3d::Identity() / inertia_.x()) : Matrix3d::Zero());
  rot.assign(n, Matrix3d::Identity());
  omega.assign(n, Vector3d::Zero());
}

void GrainPoses::sphere_positions(const Body& b, std::vector<Vector3d>& out) const {
  if (point_grain_) {
    out.assign(1, b.x);
    return;
  }
  const Matrix3d R = b.q.toRotationMatrix();
  out.resize(sphere_pos_.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = b.x + R * sphere_pos_[k];
}

void GrainPoses::place_spheres(std::size_t g, const Body& b) {
  sphere_positions(b, spheres[g]);
  update_clusters(g, b);
}

void GrainPoses::update_world(std::size_t g, const Body& b) {
  const Matrix3d& R = update_pose(g, b);
  update_clusters(g, b);
  auto& w = spheres[g];
  if (w.size() != sphere_pos_.size()) w.resize(sphere_pos_.size());
  if (point_grain_) {
    w[0] = b.x;
    return;
  }
  for (std::size_t k = 0; k < w.size(); ++k) w[k] = b.x + R * sphere_pos_[k];
}

void GrainPoses::update_clusters(std::size_t g, const Body& b) {
  auto& wc = clusters[g];
  if (wc.size() != cluster_pos_.size()) wc.resize(cluster_pos_.size());
  if (point_grain_) {  // rot is the identity: the same sums without the product
    for (std::size_t k = 0; k < wc.size(); ++k) wc[k] = b.x + cluster_pos_[k];
    return;
  }
  const Matrix3d& R = rot[g];
  for (std::size_t k = 0; k < wc.size(); ++k) wc[k] = b.x + R * cluster_pos_[k];
}

const Matrix3d& GrainPoses::update_pose(std::size_t g, const Body& b) {
  if (point_grain_) {  // rot stays the identity: nothing depends on a sphere's orientation
    omega[g] = b.L / inertia_.x();
    return rot[g];
  }
  const Matrix3d R = b.q.toRotationMatrix();
  rot[g] = R;
  if (isotropic_) {  // inv_inertia is I^-1 1 for good (reset)
    omega[g] = b.L / inertia_.x();
  } else {
    inv_inertia[g] = R * inertia_.cwiseInverse().asDiagonal() * R.transpose();
    omega[g] = R * (R.transpose() * b.L).cwiseQuotient(inertia_);  // = omega_of(body), once per step
  }
  return rot[g];
}

Vector3d GrainPoses::omega_of(const Body& b) const {
  if (isotropic_) return b.L / inertia_.x();
  const Matrix3d R = b.q.toRotationMatrix();
  return R * (R.transpose() * b.L).cwiseQuotient(inertia_);
}

}  // namespace grainpack::dem
