// SPDX-License-Identifier: BSD-3-Clause
// The table builder's plan (gp_sweep build): which node gets the next replica so that every node's
// standard error of the mean reaches a target at the least cost, and what is left to pay. Pure
// arithmetic on the runs so far; docs/table_builder.md gives the rules and their reasons.
#ifndef GRAINPACK_PRECOMPUTE_SWEEP_PLAN_HPP
#define GRAINPACK_PRECOMPUTE_SWEEP_PLAN_HPP

#include <cstddef>
#include <string>
#include <vector>

namespace grainpack::sweep {

// One (shape, St node) of the table and its runs.
struct NodeRuns {
  int shape = 0, st = 0;            // the node's places in the sweep file
  std::vector<double> g;            // the g of each run that counts
  std::vector<double> cost_core_s;  // core-seconds of each finished run (counted or not)
  int pending = 0;                  // runs of it in progress in other processes
  int not_counted = 0;              // finished runs that do not count (dem/run_rules.hpp)
  std::string why_not;              // the last one's reason
};

struct PlanInputs {
  double target_se = 0.004;  // the bar: g_std / sqrt(n_runs) <= target_se at every node
  int min_runs = 3;          // below it a node's own sd says too little to stop on
  // A node's sd is its own sample variance shrunk towards its St column's pooled one, as if the
  // column lent prior_dof degrees of freedom: three replicas' sd is too noisy to plan on alone.
  double prior_dof = 3;
  double default_sd = 0.01;  // before any column has two runs
};

// What the plan says of one node.
struct NodeEstimate {
  double sd_own = 0;      // sample sd of its runs (0 below two runs)
  double sd_planned = 0;  // the shrunk sd the plan uses
  double se_own = 0;      // sd_own / sqrt(n): what the table's bar reads
  double se_planned = 0;  // sd_planned / sqrt(n + pending)
  double cost_core_s = 0; // expected cost of its next run
  int runs = 0;
  int runs_needed = 0;    // the plan's count to meet the target (at least runs)
  bool met = false;
};

struct Plan {
  std::vector<NodeEstimate> nodes;  // in the order of the NodeRuns given
  int next = -1;                    // the node to run next (-1: every node meets the target)
  int nodes_met = 0;
  double se_max = 0, se_rms = 0;    // over the nodes, of the own se (planned where n < 2)
  int worst = -1;                   // the node of se_max
  int runs_left = 0;                // the plan's estimate of the runs still to make
  double core_s_left = 0;           // and of their cost
  double core_s_spent = 0;          // every finished run of the sweep
};

// The plan for the nodes as they stand. The next node is the one not meeting the target whose
// next run buys the most variance of its mean per core-second, sd^2 / (n (n + 1)) / cost:
// cheapest information first, so that a build stopped by its budget has reduced the table's
// error the most it could.
Plan make_plan(const std::vector<NodeRuns>& nodes, const PlanInputs& in);

}  // namespace grainpack::sweep

#endif  // GRAINPACK_PRECOMPUTE_SWEEP_PLAN_HPP
