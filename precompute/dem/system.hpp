// SPDX-License-Identifier: BSD-3-Clause
// The DEM: rigid clumped-sphere grains with linear spring-dashpot normal contacts, semirigid
// walls, background drag, sleeping grains, and checkpoint/restart.
#ifndef GRAINPACK_PRECOMPUTE_DEM_SYSTEM_HPP
#define GRAINPACK_PRECOMPUTE_DEM_SYSTEM_HPP

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "boundary.hpp"
#include "case_file.hpp"
#include "contact/implicit_damping.hpp"
#include "contact/model.hpp"
#include "collective.hpp"
#include "drag.hpp"
#include "grain.hpp"
#include "body.hpp"
#include "flight.hpp"
#include "fluid.hpp"
#include "liquid.hpp"
#include "motion.hpp"
#include "neighbour_lists.hpp"
#include "poses.hpp"
#include "springs.hpp"
#include "stats.hpp"
#include "threads.hpp"

namespace grainpack::dem {



class System {
 public:
  System(const Case& c, GrainTemplate tmpl);

  // Random sequential addition of positions and Shoemaker orientations; no overlaps.
  void initialise();
  // One time step. Throws std::runtime_error on a numerical blow-up.
  void step();
  // Stop criterion: every grain asleep, or (with sleeping off) kinetic energy and unbalanced force
  // below the case's thresholds.
  bool at_rest() const;
  // Every grain at the same simulated time: no free flight under way (always, with
  // free_flight_steps = 1). Checkpoints, stop tests and measurements are taken only then.
  bool synchronous() const { return flight_.synchronous(stats_.steps); }
  // Grain g is flying: it moved through the current flight at its start and sits out the
  // steps until the flight ends.
  bool flying(std::size_t g) const { return flight_.flying_at(g, stats_.steps); }

  // Resultant force on each grain from all its contacts plus gravity, with every grain treated as
  // awake (used for the final equilibrium check and by tests). Units N. torques: also the
  // resultant torques, N m. each_pair_once: each touching pair evaluated once and its reaction
  // given to the partner, as a step does; false: each grain sums its own side of every pair (the
  // two must agree to rounding: tests compare them).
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
  // The run's wall time so far (this process and those before it), recorded by save().
  void set_wall_time(double s) { stats_.wall_s = s; }
  int n_awake() const;
  // Grains with a sphere pair within the neighbour-list reach of grain g (valid after
  // unbalanced_forces()).
  std::vector<int> neighbours(std::size_t g) const { return lists_.neighbours(g); }
  double kinetic_energy() const;  // translational + rotational, J

  // Store every contact sphere's centre each step and test the stored centres, instead of placing
  // the tested spheres from the poses (the results must not change: tests compare the two).
  void move_every_sphere(bool on) { move_every_sphere_ = on; }
  // Skip, between flight boundaries, the sphere tests of grain pairs that nothing can bring into
  // touch before the next (on by default; the results must not change: tests compare the two).
  void skip_far_pairs(bool on) { skip_far_pairs_ = on; }
  // Merge the contact records on the threads where that applies (on by default; the results
  // must not change: tests compare the two), and how many steps did.
  void merge_springs_in_place(bool on) { history_.merge_in_place = on; }
  std::int64_t steps_merged_in_place() const { return history_.steps_merged_in_place(); }

  // World positions of grain g's contact spheres.
  void sphere_positions(std::size_t g, std::vector<Eigen::Vector3d>& out) const;

  // Binary checkpoint of the full state; load() throws on a mismatched case or a corrupt file.
  void save(const std::string& path) const;
  void load(const std::string& path);
  static bool is_checkpoint(const std::string& path);  // starts with the checkpoint magic

 private:
  ListScene list_scene();
  // lists_ up to date; all: every grain's, from scratch; margin: see NeighbourLists::refresh.
  void refresh_lists(bool all, double margin);
  void reset_derived();
  void set_contact_laws();
  // The contact forces of one candidate pair, seen from grain a: the force on a, the torques on
  // a (about its centre) and on the partner (about its image's centre). touch: a sphere pair
  // touches.
  struct PairForce {
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), t_a = Eigen::Vector3d::Zero(), t_b = Eigen::Vector3d::Zero();
    bool touch = false;
  };
  // kAll: evaluate only (equilibrium checks); otherwise advance and store the contact memory.
  // implicit_dashpot: the damping matrices of the pair's dashpots on each grain's own (v, omega),
  // C_a and C_b (PairDamp; damp null otherwise).
  struct PairDamp {
    Lower6 a, b;
  };
  template <bool kAll>
  void pair_force(std::size_t a, std::size_t k, PairForce& out, double& max_ovl, std::int64_t& n_contacts,
                  PairDamp* damp = nullptr);
  // The touching sphere pairs of candidate k of grain a (contact.cpp), and one of them evaluated.
  template <bool kAll>
  int touching_sphere_pairs(std::size_t a, std::size_t k, int* touching);
  template <bool kAll>
  void sphere_pair_contact(std::size_t a, std::size_t k, int e, double share, PairForce& out, PairDamp* damp, double& max_overlap,
                           std::int64_t& n_contacts);
  // Spheres are tested at their stored centres (a point grain's, or move_every_sphere), else placed from the poses.
  bool spheres_stored() const { return point_grain_ || move_every_sphere_; }
  // Centre of contact sphere i of grain g: the same numbers update_world stores (x + R p), placed
  // where a listed pair needs them rather than every listed sphere of every grain each step.
  Eigen::Vector3d sphere_centre(std::size_t g, int i) const {
    return spheres_stored() ? poses_.spheres[g][i] : Eigen::Vector3d(bodies_[g].x + poses_.rot[g] * tmpl_.spheres[i].pos);
  }
  // A contact sphere k touching wall w (0..4: x = 0, x = Lx, y = 0, y = Ly, floor) by delta at centre p.
  struct WallHit {
    int k, w;
    double delta;
    Eigen::Vector3d p;
  };
  void wall_hits(std::size_t a, bool side_wall, std::vector<WallHit>& hits, int n_wall[5]) const;
  template <bool kAll>
  void wall_contact(std::size_t a, const WallHit& h, int n_on_wall, Eigen::Vector3d& F, Eigen::Vector3d& T, double& max_ovl,
                    Matrix6d* damp);
  // damp: adds the walls' dashpots on a's own (v, omega) (implicit_dashpot).
  template <bool kAll>
  void wall_forces(std::size_t a, Eigen::Vector3d& F, Eigen::Vector3d& T, double& max_ovl, Matrix6d* damp = nullptr);
  // Every contact force on grain a, each pair from a's side (point grains' steps; a check).
  template <bool kAll>
  void forces_on(std::size_t a, Eigen::Vector3d& F, Eigen::Vector3d& T, double& max_ovl,
                 std::int64_t& n_contacts, Matrix6d* damp = nullptr);
  // Every grain's force and torque, each touching pair evaluated once. kAll: every grain, evaluate
  // only (equilibrium checks); otherwise the awake ones, advancing the contact memory (a step).
  template <bool kAll>
  void step_forces(std::vector<Eigen::Vector3d>& F, std::vector<Eigen::Vector3d>& T, double& max_ovl, std::int64_t& n_contacts);
  void liquid_step(std::size_t g, const Eigen::Vector3d& F, const Eigen::Vector3d& T);
  // implicit_dashpot: grain g's changes of velocity and of angular momentum over the step, from
  // the step's explicit force and torque (its dashpots at the step's start velocities) and the
  // drag's step weights phi_t, phi_r (1 without a liquid): solves (M / phi + dt C_g) dV = dt G,
  // M = diag(m, I_world), C_g its dashpots' matrix, so that they act at the step's end velocity.
  void implicit_damped_change(std::size_t g, const Eigen::Vector3d& F, const Eigen::Vector3d& T, double m,
                              double phi_t, double phi_r, Eigen::Vector3d& dv, Eigen::Vector3d& dL) const;
  // implicit_dashpot and some contact damps grain g this step (else its step is the explicit one).
  bool damped(std::size_t g) const { return implicit_ && damp_[g].trace() > 0; }
  // Multirate (free_flight.cpp). At a flight boundary: the reach within which a grain counts as
  // near something, and whether flights are flown at all this time.
  void begin_flights();
  bool near_walls(std::size_t g, double reach) const;
  // Grain g's free motion under force F (its weight) over span_s, exact for the step's drag.
  void fly(std::size_t g, const Eigen::Vector3d& F, double span_s);

  Case case_;
  GrainTemplate tmpl_;
  double mass_ = 0, m_trans_ = 0, dt_ = 0, kn_ = 0, kw_ = 0;
  contact::ContactModel grain_contact_, wall_contact_;  // the contact laws between grains, and on walls
  Eigen::Vector3d inertia_;  // principal moments, kg m^2
  bool isotropic_ = false;   // one moment of inertia (cubic symmetry): omega = L / I
  bool point_grain_ = false; // one sphere at the centre: orientation never matters
  std::vector<double> grain_ke_;  // per grain, after the last step (scratch)
  double step_ke_ = -1;           // the last step's kinetic energy, J (< 0: no step yet)
  FluidCoupling fluid_;  // liquid, drag, collective settling (fluid.hpp)
  // Per-contact memory (tangential spring, impact damping): friction, wall friction or lubrication.
  bool memory_ = false;
  std::vector<Body> bodies_;
  GrainPoses poses_;  // rotations, angular velocities, placed spheres (poses.hpp)
  std::vector<std::uint8_t> wake_flag_;
  std::vector<Eigen::Vector3d> force_, torque_;
  std::vector<std::vector<PairForce>> pair_out_;  // scratch: per grain and candidate, step_forces' pairs
  std::vector<std::vector<std::uint8_t>> touch_;  // scratch: as pair_out_, its touch flags, dense
  ThreadPartition threads_;  // which grains each thread steps (threads.hpp)
  std::vector<std::uint8_t> idle_;                // scratch: per grain, asleep or flying this step
  bool implicit_ = false;                          // implicit_dashpot
  std::vector<std::vector<PairDamp>> pair_damp_;   // scratch (implicit_): as pair_out_
  std::vector<Matrix6d> damp_;                     // scratch (implicit_): per grain, its dashpots' C
  NeighbourLists lists_;  // candidates and sphere pairs (neighbour_lists.hpp)
  static constexpr std::int64_t kParallelSpheres = 2048;  // awake spheres that pay for threads
  static constexpr int kMaxPairContacts = 256;             // touching sphere pairs buffered per grain pair
  bool par_ = true;
  bool move_every_sphere_ = false;
  bool skip_far_pairs_ = true;
  FlightSchedule flight_;  // multirate: who flies until when (flight.hpp)
  Boundary boundary_;  // walls or laterally periodic: cells, images, wall gaps
  Stats stats_;
  ContactHistory history_;  // contact memory (memory_): springs and impact damping (springs.hpp)
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_SYSTEM_HPP
