// SPDX-License-Identifier: BSD-3-Clause
// DEM system: construction, cached poses, state queries. The rest of System lives by concern in
// placement.cpp, neighbours.cpp, contact.cpp, integrate.cpp, free_flight.cpp and checkpoint.cpp.
#include "system.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>


namespace grainpack::dem {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

}  // namespace

System::System(const Case& c, GrainTemplate tmpl) : case_(c), tmpl_(std::move(tmpl)) {
  mass_ = case_.grain.density_kg_m3 * tmpl_.volume;
  inertia_ = mass_ * tmpl_.inertia_per_mass;
  // Spheres, globular and dendritic envelopes have cubic symmetry: one moment of inertia, so
  // omega = L / I in any frame and the world inertia needs no rotation. A grain that is one
  // sphere at its centre needs no orientation at all.
  isotropic_ = inertia_.maxCoeff() - inertia_.minCoeff() <= 1e-9 * inertia_.maxCoeff();
  if (isotropic_) inertia_.setConstant(inertia_.mean());
  point_grain_ = tmpl_.spheres.size() == 1 && tmpl_.spheres[0].pos.squaredNorm() == 0 && tmpl_.clusters.size() == 1 &&
                 tmpl_.clusters[0].centre.squaredNorm() == 0;
  fluid_.liquid = make_liquid(case_, tmpl_.volume);
  // Density scaling: every inertia the forces accelerate, not the forces (weight and buoyancy
  // stay in fluid_.liquid.buoyant_weight, the drag and the impact Stokes number of the wet
  // restitution stay on the physical grain).
  mass_ *= case_.integration.inertia_scale;
  inertia_ *= case_.integration.inertia_scale;
  poses_.configure(tmpl_, inertia_, isotropic_, point_grain_);
  fluid_.liquid.translational_mass *= case_.integration.inertia_scale;
  m_trans_ = fluid_.liquid.translational_mass;  // = mass_ without a liquid
  // A contact at lever arm R sees the mass 1 / (1/m + R^2/I): a tip contact of a dendrite sees
  // a fraction of the grain mass, so the step is set by it.
  const double lever = tmpl_.bounding_radius;
  const double m_contact = 1.0 / (1.0 / m_trans_ + lever * lever / inertia_.minCoeff());
  kn_ = case_.contact.kn_n_m;
  kw_ = case_.contact.wall_stiffness_ratio * kn_;
  using contact::contact_time;
  const double tc = std::min({contact_time(0.5 * m_contact, kn_), contact_time(m_contact, kw_),
                              contact_time(m_trans_, 10.0 * kn_)});
  dt_ = case_.integration.dt_s > 0 ? case_.integration.dt_s : case_.integration.dt_fraction * tc;
  // The same bound as dt_fraction's: beyond half the shortest contact time the explicit step is
  // unstable, and a step longer than a contact makes grains pass through each other unseen.
  if (case_.integration.dt_s > 0.5 * tc)
    throw std::runtime_error("dt_s = " + std::to_string(case_.integration.dt_s) + " s exceeds half the shortest contact time (" +
                             std::to_string(tc) + " s): lower dt_s (at most " + std::to_string(0.5 * tc) +
                             " s) or use dt_fraction");
  flight_.span_steps = case_.integration.free_flight_steps;
  implicit_ = case_.contact.implicit_dashpot;
  sleep_ = {case_.stopping.sleep, case_.stopping.sleep_speed_m_s, case_.stopping.sleep_force_fraction, case_.stopping.sleep_steps};
  if (fluid_.liquid.on) fluid_.drag = DragModel{case_.liquid.drag_law, case_.liquid.hindered, fluid_.liquid.rho_f, fluid_.liquid.mu, fluid_.liquid.d};
  fluid_.hindered = fluid_.liquid.on && case_.liquid.hindered;
  fluid_.drag_time_s = case_.integration.drag_time_s;
  fluid_.dry_mass = mass_;
  fluid_.mean_inertia = inertia_.mean();
  fluid_.grain_volume = tmpl_.volume;
  fluid_.floor_area = case_.scene.domain_m[0] * case_.scene.domain_m[1];
  fluid_.slab_height = case_.liquid.slab_height_d * case_.grain.d_env_m;
  set_contact_laws();
  memory_ = case_.contact.friction > 0 || case_.contact.wall_friction > 0 || grain_contact_.damping.wet;
  if (memory_ && (static_cast<std::uint64_t>(case_.scene.n_grains) >= kWallBase || tmpl_.spheres.size() >= (1u << 12)))
    throw std::runtime_error("friction or lubrication: at most " + std::to_string(kWallBase - 1) +
                             " grains of 4095 contact spheres each (contact keys)");
  const double skin = case_.integration.list_skin * tmpl_.max_sphere_radius;  // lists live while no grain moves skin/2
  double rotation_reach = 0;
  for (const auto& sp : tmpl_.spheres) rotation_reach = std::max(rotation_reach, sp.pos.norm());
  lists_.configure(skin, rotation_reach);
  boundary_ = Boundary(case_.scene.lateral == Lateral::periodic, case_.scene.domain_m, 2.0 * tmpl_.bounding_radius + skin);
}

// The contact laws between grains and on walls (contact/): the same damping, each its own
// stiffness and friction. Each contact's dashpot is set from the mass that contact moves, so e
// holds at every contact.
void System::set_contact_laws() {
  contact::ContactDamping damping(case_.contact.restitution);
  if (fluid_.liquid.on && case_.liquid.lubrication == Lubrication::legendre) {
    damping.wet = true;
    damping.rho_s = fluid_.liquid.rho_s, damping.rho_f = fluid_.liquid.rho_f, damping.added_mass_coefficient = fluid_.liquid.added_mass_coefficient;
    damping.d = fluid_.liquid.d, damping.mu = fluid_.liquid.mu;
  }
  const contact::RollingResistance rolling{case_.contact.rolling_friction, dt_, inertia_.minCoeff()};
  grain_contact_ = {kn_, case_.contact.tangential_stiffness_ratio * kn_, case_.contact.friction, case_.contact.dashpot_tension, dt_, damping, rolling};
  wall_contact_ = {kw_, case_.contact.tangential_stiffness_ratio * kw_, case_.contact.wall_friction, case_.contact.dashpot_tension, dt_, damping, rolling};
}

void System::sphere_positions(std::size_t g, std::vector<Vector3d>& out) const { poses_.sphere_positions(bodies_[g], out); }

ListScene System::list_scene() {
  return {bodies_, poses_, tmpl_, boundary_, threads_, flight_.flying, stats_.steps, point_grain_, par_};
}

void System::refresh_lists(bool all, double margin) { stats_.list_builds += lists_.refresh(list_scene(), all, margin); }

int System::n_awake() const {
  int k = 0;
  for (const auto& b : bodies_) k += !b.asleep;
  return k;
}

double System::kinetic_energy() const {
  double e = 0;
  for (const auto& b : bodies_) e += 0.5 * mass_ * b.v.squaredNorm() + 0.5 * b.L.dot(poses_.omega_of(b));
  return e;
}

bool System::at_rest() const {
  if (case_.stopping.sleep) return n_awake() == 0;
  // Without sleeping: mean kinetic energy per grain below 1e-9 m g d.
  const double ke = step_ke_ >= 0 ? step_ke_ : kinetic_energy();  // the step's sum: no second pass per step
  return ke / bodies_.size() < 1e-9 * mass_ * case_.integration.gravity_m_s2 * case_.grain.d_env_m && stats_.steps > 100;
}

std::vector<Vector3d> System::unbalanced_forces(std::vector<Vector3d>* torques, bool each_pair_once) {
  for (std::size_t g = 0; g < bodies_.size(); ++g) poses_.update_world(g, bodies_[g]);
  refresh_lists(true, 0.0);
  std::vector<Vector3d> out(bodies_.size()), T(bodies_.size());
  double overlap = 0;
  std::int64_t nc = 0;
  if (each_pair_once) step_forces<true>(out, T, overlap, nc);
  else
    for (std::size_t g = 0; g < bodies_.size(); ++g) forces_on<true>(g, out[g], T[g], overlap, nc);
  if (torques) *torques = std::move(T);
  return out;
}

// Everything computed from the bodies (caches, lists, scratch): rebuilt, never saved.
void System::reset_derived() {
  const std::size_t n = bodies_.size();
  poses_.reset(n);
  wake_flag_.assign(n, 0);
  force_.assign(n, Vector3d::Zero());
  torque_.assign(n, Vector3d::Zero());
  lists_.reset(n);
  threads_.reset(n);
  history_.reset(n);
  flight_.reset(n);
}

}  // namespace grainpack::dem
