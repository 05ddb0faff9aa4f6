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

// Where the table needs a node more: an interval of one axis between adjacent nodes (their places
// in that axis' sorted order) whose interior node the straight line between its neighbours misses
// by more than the noise, over all rows of the other axis: chi^2 = sum of z^2, z the leave-one-out
// error over sqrt(se_k^2 + w^2 se_lo^2 + (1 - w)^2 se_hi^2), with p below p_max. Of the two
// intervals beside such a node the wider one is named (the lower one at a tie), each once.
struct Refinement {
  int axis = 0;        // 0: chi (shapes), 1: log10 St
  int lo = 0, hi = 0;  // the interval's ends, in the axis' sorted order
  int node = 0;        // the interior node that failed
  double chi2 = 0, p = 1;
  int rows = 0;
};

// Means and standard errors on the grid [i * n_st + b], the axes sorted ascending.
std::vector<Refinement> refinements(const std::vector<double>& chi, const std::vector<double>& log10_st, const std::vector<double>& g,
                                    const std::vector<double>& se, double p_max);

// P(chi^2_k > x) for an integer k >= 1.
double chi2_survival(double x, int k);

}  // namespace grainpack::sweep

#endif  // GRAINPACK_PRECOMPUTE_SWEEP_PLAN_HPP
