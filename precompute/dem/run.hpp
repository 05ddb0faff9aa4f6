// SPDX-License-Identifier: BSD-3-Clause
// One DEM case from case file to result file: set-up or resume, settle, measure, write.
#ifndef GRAINPACK_PRECOMPUTE_DEM_RUN_HPP
#define GRAINPACK_PRECOMPUTE_DEM_RUN_HPP

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "case.hpp"
#include "grain.hpp"
#include "measure.hpp"

namespace grainpack::dem {

struct RunResult {
  std::string status;  // "equilibrium" | "omega_equilibrium" (stop_scope = omega) | "time_limit"
  RegionPacking region;  // g in the measured region Omega
  std::vector<ProfilePoint> profile;
  double chi = 0, psi = 0, d_env = 0, v_env = 0;
  int n_spheres = 0;
  double sphere_inset = 1;  // dendrites: the inset in use (resolved for sphere_inset = volume)
  long long steps = 0;
  double sim_time = 0, wall_time = 0, dt = 0, max_overlap_frac = 0, max_unbalanced = 0,
         mean_unbalanced = 0;
  long long wakeups = 0, contact_evals = 0, list_builds = 0;
  long long flights = 0, flights_cut_short = 0, far_pairs_found_touching = 0;  // free_flight_steps > 1; this process only
  long long threaded_steps = 0;  // steps whose loops ran on the OpenMP threads; this process only
  double bed_height = 0;
  int awake_at_stop = 0;  // grains still moving when the run stopped (stop_scope = omega, time limit)
  bool resumed = false;
  // FNV-1a over every body's position, velocity, angular momentum and orientation (the bytes of
  // the doubles) at the end: two runs ended in the same state bit for bit when it agrees.
  std::uint64_t final_state_hash = 0;
};

class System;

GrainTemplate make_template(const Case& c);
std::vector<Eigen::Vector3d> centres_of(const System& sys);  // grain centres, m
// stop_scope = omega: the run may stop once every grain with its centre below stop_height() sleeps
// and every other grain moves slower than wake_speed_m_s (region_settled), and the grains below
// are balanced.
double stop_height(const Case& c);
bool region_settled(const System& sys, double z_stop);
// Runs (or resumes from <prefix>.ckpt) and writes <prefix>.result.json and, if asked, VTK files.
// If the result file already exists it is read back instead of rerunning (resumable sweeps).
RunResult run_case(const Case& c, bool quiet = false);
// The data lines of a g(t) trace (PREFIX.trace.tsv) up to and including those of step `step`:
// what a run resumed from a checkpoint of that step keeps of its trace.
std::string trace_lines_to_step(const std::string& trace, std::int64_t step);
// Reads g and its standard error from a result file (used by the table maker).
// awake_fraction (if given): the grains still moving at the stop, over all grains;
// code_version (if given): the build that made it ("" before result format v3);
// core_s (if given): its cost, wall time x threads (threads 1 when the file does not say).
bool read_result_g(const std::string& path, double& g, double& g_se, double& chi, std::string& status,
                   double* awake_fraction = nullptr, std::string* code_version = nullptr, double* core_s = nullptr);

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_RUN_HPP
