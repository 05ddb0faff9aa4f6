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

double chi2_survival(double x, int k) {
  if (k % 2 == 0) {
    double term = 1, total = 1;
    for (int i = 1; i < k / 2; ++i) term *= (x / 2) / i, total += term;
    return std::exp(-x / 2) * total;
  }
  double q = std::erfc(std::sqrt(x / 2)), term = std::sqrt(2 * x / M_PI) * std::exp(-x / 2);
  for (int i = 1; i < (k + 1) / 2; ++i) q += term, term *= x / (2 * i + 1);
  return q;
}

namespace {

// The leave-one-out test of one axis: coordinate x (n_axis), rows n_rows, value at(row, k).
template <class At>
void refine_axis(int axis, const std::vector<double>& x, std::size_t n_rows, At at, double p_max, std::vector<Refinement>& out) {
  std::vector<Refinement> failing;
  for (std::size_t k = 1; k + 1 < x.size(); ++k) {
    const double w = (x[k + 1] - x[k]) / (x[k + 1] - x[k - 1]);  // weight of the lower neighbour
    double chi2 = 0;
    for (std::size_t r = 0; r < n_rows; ++r) {
      const auto [g0, s0] = at(r, k - 1);
      const auto [g1, s1] = at(r, k);
      const auto [g2, s2] = at(r, k + 1);
      const double e = g1 - (w * g0 + (1 - w) * g2);
      const double noise2 = s1 * s1 + w * w * s0 * s0 + (1 - w) * (1 - w) * s2 * s2;
      chi2 += e * e / std::max(noise2, 1e-30);
    }
    const double p = chi2_survival(chi2, static_cast<int>(n_rows));
    if (p >= p_max) continue;
    const bool lower = x[k] - x[k - 1] >= x[k + 1] - x[k];
    failing.push_back({axis, static_cast<int>(lower ? k - 1 : k), static_cast<int>(lower ? k : k + 1), static_cast<int>(k), chi2, p,
                       static_cast<int>(n_rows)});
  }
  // A node off the line pulls its neighbours' tests off too: the worst first, and no node beside
  // one already taken (its miss may be that node's).
  std::sort(failing.begin(), failing.end(), [](const Refinement& a, const Refinement& b) { return a.chi2 > b.chi2; });
  std::vector<int> taken;
  for (const auto& f : failing) {
    if (std::any_of(taken.begin(), taken.end(), [&](int t) { return std::abs(t - f.node) <= 1; })) continue;
    taken.push_back(f.node);
    out.push_back(f);
  }
}

}  // namespace

std::vector<Refinement> refinements(const std::vector<double>& chi, const std::vector<double>& log10_st, const std::vector<double>& g,
                                    const std::vector<double>& se, double p_max) {
  const std::size_t ns = log10_st.size();
  std::vector<Refinement> out;
  refine_axis(0, chi, ns, [&](std::size_t b, std::size_t i) { return std::pair{g[i * ns + b], se[i * ns + b]}; }, p_max, out);
  refine_axis(1, log10_st, chi.size(), [&](std::size_t i, std::size_t b) { return std::pair{g[i * ns + b], se[i * ns + b]}; }, p_max, out);
  return out;
}

}  // namespace grainpack::sweep
