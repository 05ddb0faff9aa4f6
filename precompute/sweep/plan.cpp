// SPDX-License-Identifier: BSD-3-Clause
#include "plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace grainpack::sweep {

namespace {

double mean(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x;
  return v.empty() ? 0 : m / v.size();
}

// Sum of squared deviations from the mean.
double squares(const std::vector<double>& v) {
  const double m = mean(v);
  double q = 0;
  for (double x : v) q += (x - m) * (x - m);
  return q;
}

struct Column {
  double squares = 0, dof = 0, cost = 0;
  int costed = 0;
};

// Pooled variance and mean run cost by St column, and the mean cost over every run.
std::map<int, Column> columns_of(const std::vector<NodeRuns>& nodes, double& cost_all, double& spent) {
  std::map<int, Column> col;
  int n_costed = 0;
  cost_all = spent = 0;
  for (const auto& n : nodes) {
    Column& c = col[n.st];
    if (n.g.size() > 1) c.squares += squares(n.g), c.dof += n.g.size() - 1;
    for (double s : n.cost_core_s) c.cost += s, ++c.costed, spent += s, ++n_costed;
  }
  cost_all = n_costed > 0 ? spent / n_costed : 1;
  return col;
}

NodeEstimate estimate(const NodeRuns& n, const Column& c, double cost_all, const PlanInputs& in) {
  NodeEstimate e;
  e.runs = static_cast<int>(n.g.size());
  const double own_dof = e.runs > 1 ? e.runs - 1 : 0;
  e.sd_own = own_dof > 0 ? std::sqrt(squares(n.g) / own_dof) : 0;
  const double prior_var = c.dof > 0 ? c.squares / c.dof : in.default_sd * in.default_sd;
  e.sd_planned = own_dof + in.prior_dof > 0
                     ? std::sqrt((own_dof * e.sd_own * e.sd_own + in.prior_dof * prior_var) / (own_dof + in.prior_dof))
                     : std::sqrt(prior_var);
  e.se_own = e.runs > 0 ? e.sd_own / std::sqrt(e.runs) : std::numeric_limits<double>::infinity();
  e.se_planned = e.runs + n.pending > 0 ? e.sd_planned / std::sqrt(e.runs + n.pending) : std::numeric_limits<double>::infinity();
  e.cost_core_s = !n.cost_core_s.empty() ? mean(n.cost_core_s) : c.costed > 0 ? c.cost / c.costed : cost_all;
  const double se_now = e.runs > 0 ? e.sd_planned / std::sqrt(e.runs) : std::numeric_limits<double>::infinity();
  e.met = e.runs >= in.min_runs && e.se_own <= in.target_se && se_now <= in.target_se;
  const int by_sd = static_cast<int>(std::ceil(e.sd_planned * e.sd_planned / (in.target_se * in.target_se) - 1e-9));
  e.runs_needed = std::max({in.min_runs, by_sd, e.runs});
  if (!e.met && e.runs_needed <= e.runs) e.runs_needed = e.runs + 1;  // its own sd still reads above the target
  return e;
}

}  // namespace

Plan make_plan(const std::vector<NodeRuns>& nodes, const PlanInputs& in) {
  Plan p;
  double cost_all = 1;
  const auto col = columns_of(nodes, cost_all, p.core_s_spent);
  double best = -1, se2 = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const NodeEstimate e = estimate(nodes[i], col.at(nodes[i].st), cost_all, in);
    p.nodes.push_back(e);
    p.nodes_met += e.met;
    const double se = e.runs > 1 ? e.se_own : e.se_planned;
    if (std::isfinite(se)) se2 += se * se;
    if (se > p.se_max || p.worst < 0) p.se_max = se, p.worst = static_cast<int>(i);
    const int left = e.runs_needed - e.runs - nodes[i].pending;
    if (e.met || left <= 0) continue;
    p.runs_left += left;
    p.core_s_left += left * e.cost_core_s;
    const int k = e.runs + nodes[i].pending;
    // A node with no run comes first (cheapest first among those); then variance bought per core-s.
    const double gain = k == 0 ? 1e30 / e.cost_core_s : e.sd_planned * e.sd_planned / (k * (k + 1.0)) / e.cost_core_s;
    if (gain > best) best = gain, p.next = static_cast<int>(i);
  }
  p.se_rms = nodes.empty() ? 0 : std::sqrt(se2 / nodes.size());
  return p;
}

}  // namespace grainpack::sweep
