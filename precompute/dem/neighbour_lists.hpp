// SPDX-License-Identifier: BSD-3-Clause
// Neighbour lists, two levels. Per grain, its candidate neighbours: grains whose centres were
// within 2 bounding radii + skin at the last grain-level build (found through a cell list of the
// centres), valid while no centre has moved skin/2 relative to the mean. Per candidate pair, its
// sphere pairs closer than r_i + r_j + skin, valid while the pair's own relative motion since that
// pair was built (translation, and rotation times the rotation reach) stays under the skin: a
// pair at rest, or falling with its partner, keeps its list however far others move. The skin
// changes speed only: the trajectory is the same bit for bit (tested).
#ifndef GRAINPACK_PRECOMPUTE_DEM_NEIGHBOUR_LISTS_HPP
#define GRAINPACK_PRECOMPUTE_DEM_NEIGHBOUR_LISTS_HPP

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cstdint>
#include <utility>
#include <vector>

#include "body.hpp"
#include "boundary.hpp"
#include "grain.hpp"
#include "poses.hpp"
#include "threads.hpp"

namespace grainpack::dem {

// The poses of a grain pair when its sphere list was built.
struct PairRef {
  bool built = false;
  // Both centres when the sphere pairs were found (b unshifted), and both orientations.
  Eigen::Vector3d xa = Eigen::Vector3d::Zero(), xb = Eigen::Vector3d::Zero();
  Eigen::Quaterniond qa = Eigen::Quaterniond::Identity(), qb = Eigen::Quaterniond::Identity();
  // Multirate: no sphere pair of it can touch before this step (its evaluator found none within
  // the reach at the last flight boundary), so its sphere tests are skipped until then.
  std::int64_t far_until = 0;
};

// One grain's list: CSR by candidate (sorted by b), sphere pairs sorted (i, j) within each:
// forces are summed in an order that no list build changes (restarts stay bit-for-bit).
struct NeighbourList {
  std::vector<int> b, start;
  std::vector<std::pair<int, int>> ij;
  // Per candidate: the lattice vector that brings it to its image nearest grain a (zero with
  // walls). Positions are never wrapped, so a list's images stay valid.
  std::vector<Eigen::Vector3d> shift;
  std::vector<PairRef> ref;
};

// What the lists read of the system, and the threads they build on.
struct ListScene {
  const std::vector<Body>& bodies;
  GrainPoses& poses;  // the spheres a build reads are placed there
  const GrainTemplate& tmpl;
  const Boundary& boundary;
  ThreadPartition& threads;  // sorted by lateral position at each grain-level build
  const std::vector<std::uint8_t>& flying;
  std::int64_t step;
  bool point_grain;
  bool threaded;  // this step runs on the threads
};

class NeighbourLists {
 public:
  // skin_m: the list skin; rotation_reach_m: the largest sphere-centre distance from a grain's centre.
  void configure(double skin_m, double rotation_reach_m) { skin_ = skin_m, rotation_reach_ = rotation_reach_m; }
  void reset(std::size_t n_grains);  // no list yet: the next refresh builds all
  double skin() const { return skin_; }
  double rotation_reach() const { return rotation_reach_; }
  NeighbourList& operator[](std::size_t g) { return lists_[g]; }
  const NeighbourList& operator[](std::size_t g) const { return lists_[g]; }
  // Grains with a sphere pair listed with grain g.
  std::vector<int> neighbours(std::size_t g) const;
  // Brings every awake grain's lists up to date (all: every grain's, from scratch). margin: they
  // must also hold through that much more closing (a flight boundary's reach). Returns whether
  // it made a grain-level build.
  bool refresh(const ListScene& s, bool all, double margin = 0);
  // Per grain and candidate: the grain's index in the candidate's list (-1: not in it), rebuilt
  // where a candidate list changed since.
  void update_reverse_index(bool threaded);
  const std::vector<int>& reverse(std::size_t g) const { return reverse_[g]; }

 private:
  void build_cells(const ListScene& s);
  void find_candidates(const ListScene& s, std::size_t a, NeighbourList& out) const;
  void build_pair(const ListScene& s, std::size_t a, int b, const Eigen::Vector3d& shift, PairRef& ref,
                  std::vector<std::pair<int, int>>& ij) const;
  bool pair_valid(const ListScene& s, std::size_t a, int b, const PairRef& ref, double margin) const;
  void rebuild_pairs(const ListScene& s, std::size_t a, const std::vector<int>& which);
  void rebuild_grain_lists(const ListScene& s, bool all, double margin);
  void keep_or_build(const ListScene& s, std::size_t a, bool all, double margin);
  void mark_invalid_pairs(const ListScene& s, double margin, int& any, int& new_candidates);

  std::vector<NeighbourList> lists_;
  std::vector<Eigen::Vector3d> x_ref_;     // centres at the last grain-level build
  std::vector<std::uint8_t> has_list_;
  std::vector<std::uint8_t> need_world_;  // scratch: grains whose every sphere a pair build reads
  std::vector<std::vector<int>> rebuilt_;  // scratch: per grain, the candidates rebuilt this step
  std::vector<std::vector<int>> reverse_;
  // Every change of a candidate list bumps candidates_version_; reverse_ is of reverse_version_.
  std::uint64_t candidates_version_ = 0, reverse_version_ = ~std::uint64_t{0};
  double skin_ = 0, rotation_reach_ = 0;
  // Cell list of grain centres (cells: the boundary's).
  int cx_ = 0, cy_ = 0, cz_ = 0;
  std::vector<int> cell_start_, cell_items_;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_NEIGHBOUR_LISTS_HPP
