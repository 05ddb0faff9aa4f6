// SPDX-License-Identifier: BSD-3-Clause
// What the force pass records per grain pair and per wall contact (contact.cpp), between its
// evaluation and the sums that read it.
#ifndef GRAINPACK_PRECOMPUTE_DEM_CONTACT_PASS_RECORDS_HPP
#define GRAINPACK_PRECOMPUTE_DEM_CONTACT_PASS_RECORDS_HPP

#include <Eigen/Dense>

#include "contact/implicit_damping.hpp"

namespace grainpack::dem {

// The contact forces of one candidate pair, seen from grain a: the force on a, the torques on a
// (about its centre) and on the partner (about its image's centre). touch: a sphere pair touches.
struct PairForce {
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), t_a = Eigen::Vector3d::Zero(), t_b = Eigen::Vector3d::Zero();
  bool touch = false;
};
// implicit_dashpot: the damping matrices of the pair's dashpots on each grain's own (v, omega).
struct PairDamp {
  Lower6 a, b;
};
// A contact sphere k touching wall w (0..4: x = 0, x = Lx, y = 0, y = Ly, floor) by delta at centre p.
struct WallHit {
  int k, w;
  double delta;
  Eigen::Vector3d p;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_CONTACT_PASS_RECORDS_HPP
