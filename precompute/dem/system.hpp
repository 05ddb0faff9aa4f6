// SPDX-License-Identifier: BSD-3-Clause
// The DEM: rigid clumped-sphere grains settling onto a floor (docs/dem_design.md). System holds
// the bodies and their state and the order of a step; its parts do the rest: poses, neighbour
// lists, contact laws (contact/) and history, fluid coupling, flights, sleeping, threads, boundary.
#ifndef GRAINPACK_PRECOMPUTE_DEM_SYSTEM_HPP
#define GRAINPACK_PRECOMPUTE_DEM_SYSTEM_HPP

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "body.hpp"
#include "boundary.hpp"
#include "case.hpp"
#include "contact/model.hpp"
#include "contact/pass_records.hpp"
#include "flight.hpp"
#include "fluid.hpp"
#include "grain.hpp"
#include "neighbour_lists.hpp"
#include "poses.hpp"
#include "sleep.hpp"
#include "springs.hpp"
#include "stats.hpp"
#include "threads.hpp"

namespace grainpack::dem {

class System {
 public:
  System(const Case& c, GrainTemplate tmpl);
  void initialise();  // random sequential addition of positions and Shoemaker orientations (placement.cpp)
  void step();        // one time step; throws std::runtime_error on a blow-up or an overlap past the limit
  // Every grain asleep, or (sleeping off) a mean kinetic energy below 1e-9 m g d a grain.
  bool at_rest() const;
  // No free flight under way: checkpoints, stop tests and measurements are taken only then.
  bool synchronous() const { return flight_.synchronous(stats_.steps); }
  // Grain g flew through the current flight at its start and sits out the steps until it ends.
  bool flying(std::size_t g) const { return flight_.flying_at(g, stats_.steps); }
  // Resultant force (N) on each grain from all its contacts and its weight, every grain treated
  // as awake (the equilibrium check); torques: also the torques, N m. each_pair_once: as a step
  // evaluates pairs; false: each grain sums its own side of every pair (tests compare the two).
  std::vector<Eigen::Vector3d> unbalanced_forces(std::vector<Eigen::Vector3d>* torques = nullptr, bool each_pair_once = true);

  const Case& config() const { return case_; }
  const GrainTemplate& grain() const { return tmpl_; }
  double mass() const { return mass_; }
  // Weight less buoyancy (the dry weight without a liquid), N: what a resting grain's contacts carry.
  double buoyant_weight() const { return fluid_.liquid.buoyant_weight; }
  const Liquid& liquid() const { return fluid_.liquid; }
  const SlabField& slabs() const { return fluid_.slabs; }
  double dt() const { return dt_; }
  std::vector<Body>& bodies() { return bodies_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Stats& stats() const { return stats_; }
  void set_wall_time(double s) { stats_.wall_s = s; }  // over restarts, recorded by save()
  int n_awake() const;
  // Grains with a sphere pair listed with grain g (valid after unbalanced_forces()).
  std::vector<int> neighbours(std::size_t g) const { return lists_.neighbours(g); }
  double kinetic_energy() const;  // translational + rotational, J
  void sphere_positions(std::size_t g, std::vector<Eigen::Vector3d>& out) const;  // grain g's contact spheres, m

  // Switches that must not change a result (tests compare both settings): store every sphere's
  // centre each step and test those; skip the sphere tests of pairs found far at a flight
  // boundary (on); merge the contact records on the threads where that applies (on).
  void move_every_sphere(bool on) { move_every_sphere_ = on; }
  void skip_far_pairs(bool on) { skip_far_pairs_ = on; }
  void merge_springs_in_place(bool on) { history_.merge_in_place = on; }
  std::int64_t steps_merged_in_place() const { return history_.steps_merged_in_place(); }

  // Binary checkpoint of the full state (checkpoint.cpp); load() throws on a mismatched case or a corrupt file.
  void save(const std::string& path) const;
  void load(const std::string& path);
  static bool is_checkpoint(const std::string& path);  // starts with the checkpoint magic

 private:
  void set_contact_laws();
  void reset_derived();  // everything computed from the bodies: rebuilt, never saved
  ListScene list_scene();
  void refresh_lists(bool all, double margin);  // NeighbourLists::refresh, counted in stats_
  // The step's phases (integrate.cpp).
  std::int64_t mark_idle();
  void update_poses(), contact_forces(), advance_grains(), finish_step();
  bool advance_grain(std::size_t g, double decay);
  void liquid_step(std::size_t g, const Eigen::Vector3d& F, const Eigen::Vector3d& T);
  void implicit_damped_change(std::size_t g, const Eigen::Vector3d& F, const Eigen::Vector3d& T, double m, double relax_t,
                              double relax_r, Eigen::Vector3d& dv, Eigen::Vector3d& dL) const;
  bool damped(std::size_t g) const { return implicit_ && damp_[g].trace() > 0; }  // its dashpots act implicitly this step
  // The force pass (contact.cpp). kEvaluateOnly: every grain, evaluate only (equilibrium checks);
  // otherwise the awake ones, advancing the contact history (a step).
  template <bool kEvaluateOnly>
  void step_forces(std::vector<Eigen::Vector3d>& F, std::vector<Eigen::Vector3d>& T, double& max_overlap, std::int64_t& n_contacts);
  template <bool kEvaluateOnly>
  void forces_on(std::size_t a, Eigen::Vector3d& F, Eigen::Vector3d& T, double& max_overlap, std::int64_t& n_contacts, Matrix6d* damp = nullptr);
  template <bool kEvaluateOnly>
  void pair_force(std::size_t a, std::size_t k, PairForce& out, double& max_overlap, std::int64_t& n_contacts, PairDamp* damp = nullptr);
  template <bool kEvaluateOnly>
  int touching_sphere_pairs(std::size_t a, std::size_t k, int* touching);
  template <bool kEvaluateOnly>
  void sphere_pair_contact(std::size_t a, std::size_t k, int e, double share, PairForce& out, PairDamp* damp, double& max_overlap,
                           std::int64_t& n_contacts);
  template <bool kEvaluateOnly>
  void wall_forces(std::size_t a, Eigen::Vector3d& F, Eigen::Vector3d& T, double& max_overlap, Matrix6d* damp = nullptr);
  void wall_hits(std::size_t a, bool side_wall, std::vector<WallHit>& hits, int n_wall[5]) const;
  template <bool kEvaluateOnly>
  void wall_contact(std::size_t a, const WallHit& h, int n_on_wall, Eigen::Vector3d& F, Eigen::Vector3d& T, double& max_overlap, Matrix6d* damp);
  bool spheres_stored() const;
  Eigen::Vector3d sphere_centre(std::size_t g, int i) const;
  void begin_flights();  // multirate (free_flight.cpp): the boundary's reach, a grain near a wall, its flight
  bool near_walls(std::size_t g, double reach) const;
  void fly(std::size_t g, const Eigen::Vector3d& F, double span_s);

  Case case_;
  GrainTemplate tmpl_;
  double mass_ = 0, m_trans_ = 0, dt_ = 0, kn_ = 0, kw_ = 0;  // kg, kg (added mass included), s, N/m, N/m
  Eigen::Vector3d inertia_;  // principal moments, kg m^2
  // isotropic_: one moment of inertia (omega = L / I); point_grain_: one sphere at the centre
  // (orientation never matters); memory_: a contact history (friction or lubrication).
  bool isotropic_ = false, point_grain_ = false, memory_ = false, implicit_ = false;
  bool par_ = true, move_every_sphere_ = false, skip_far_pairs_ = true;
  static constexpr std::int64_t kParallelSpheres = 2048;  // awake spheres that pay for threads
  static constexpr int kMaxPairContacts = 256;             // touching sphere pairs buffered per grain pair
  std::vector<Body> bodies_;
  Stats stats_;
  contact::ContactModel grain_contact_, wall_contact_;
  SleepRule sleep_;
  Boundary boundary_;
  GrainPoses poses_;
  NeighbourLists lists_;
  ContactHistory history_;
  FluidCoupling fluid_;
  FlightSchedule flight_;
  ThreadPartition threads_;
  // The step's scratch, per grain: forces and torques, dashpot matrices (implicit_), woken by a
  // hit, asleep or flying, kinetic energy; per grain and candidate, the pass's pair records.
  std::vector<Eigen::Vector3d> force_, torque_;
  std::vector<Matrix6d> damp_;
  std::vector<std::uint8_t> wake_flag_, idle_;
  std::vector<double> grain_ke_;
  double step_ke_ = -1;  // the last step's kinetic energy, J (< 0: no step yet)
  std::vector<std::vector<PairForce>> pair_out_;
  std::vector<std::vector<std::uint8_t>> touch_;
  std::vector<std::vector<PairDamp>> pair_damp_;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_SYSTEM_HPP
