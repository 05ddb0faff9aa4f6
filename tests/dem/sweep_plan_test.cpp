// SPDX-License-Identifier: BSD-3-Clause
// The table builder's plan (precompute/sweep/plan.hpp) and node rules (rules.hpp), without runs:
// which node gets the next replica, when a node meets the target, what is left to pay.
#include <gtest/gtest.h>

#include <cmath>

#include "sweep/plan.hpp"
#include "sweep/rules.hpp"

namespace {

using namespace grainpack::sweep;

NodeRuns node(int shape, int st, std::vector<double> g, double cost_each) {
  NodeRuns n;
  n.shape = shape, n.st = st, n.g = g;
  n.cost_core_s.assign(g.size(), cost_each);
  return n;
}

PlanInputs target(double se) {
  PlanInputs in;
  in.target_se = se;
  return in;
}

TEST(SweepPlanTest, NodesWithoutRunsComeFirstCheapestFirst) {
  // St column 0 costs 100 core-s a run, column 1 costs 10: the empty node of the cheap column first.
  std::vector<NodeRuns> n = {node(0, 0, {0.40, 0.41, 0.42}, 100), node(1, 0, {}, 0), node(0, 1, {0.5, 0.5, 0.5}, 10), node(1, 1, {}, 0)};
  const Plan p = make_plan(n, target(0.004));
  EXPECT_EQ(p.next, 3);
  EXPECT_DOUBLE_EQ(p.nodes[1].cost_core_s, 100);  // from its St column
  EXPECT_DOUBLE_EQ(p.nodes[3].cost_core_s, 10);
  EXPECT_DOUBLE_EQ(p.core_s_spent, 330);
}

TEST(SweepPlanTest, RunsNeededFollowTheShrunkSd) {
  // Own sd 0.012 over 3 runs, pooled column sd the same: (0.012 / 0.004)^2 = 9 runs.
  std::vector<NodeRuns> n = {node(0, 0, {0.388, 0.400, 0.412}, 50)};
  const Plan p = make_plan(n, target(0.004));
  EXPECT_NEAR(p.nodes[0].sd_own, 0.012, 1e-12);
  EXPECT_NEAR(p.nodes[0].sd_planned, 0.012, 1e-12);
  EXPECT_EQ(p.nodes[0].runs_needed, 9);
  EXPECT_FALSE(p.nodes[0].met);
  EXPECT_EQ(p.next, 0);
  EXPECT_EQ(p.runs_left, 6);
  EXPECT_DOUBLE_EQ(p.core_s_left, 300);
  EXPECT_NEAR(p.se_max, 0.012 / std::sqrt(3.0), 1e-12);
}

TEST(SweepPlanTest, ALuckyLowSdIsShrunkTowardsItsColumn) {
  // Three equal replicas (sd 0) beside a noisy node of the same column: the plan does not trust
  // the zero, so the quiet node still needs more runs than its own se says.
  std::vector<NodeRuns> n = {node(0, 0, {0.40, 0.40, 0.40}, 10), node(1, 0, {0.38, 0.40, 0.42, 0.40, 0.38, 0.42}, 10)};
  const Plan p = make_plan(n, target(0.004));
  EXPECT_LT(p.nodes[0].sd_own, 1e-12);
  EXPECT_GT(p.nodes[0].sd_planned, 0.01);
  EXPECT_FALSE(p.nodes[0].met);
  EXPECT_GT(p.nodes[0].runs_needed, 3);
}

TEST(SweepPlanTest, MetNeedsMinRunsAndTheOwnSe) {
  std::vector<NodeRuns> n = {node(0, 0, {0.400, 0.401}, 10)};  // se 0.0005 but two runs
  EXPECT_FALSE(make_plan(n, target(0.004)).nodes[0].met);
  n[0].g.push_back(0.402), n[0].cost_core_s.push_back(10);
  PlanInputs in = target(0.004);
  in.prior_dof = 0;  // the own sd alone
  const Plan p = make_plan(n, in);
  EXPECT_TRUE(p.nodes[0].met);
  EXPECT_EQ(p.next, -1);
  EXPECT_EQ(p.nodes_met, 1);
  EXPECT_EQ(p.runs_left, 0);
}

TEST(SweepPlanTest, CheapestInformationFirst) {
  // Same sd, same runs; one node 10x dearer: the cheap node is run until its next run buys less
  // variance per core-s than the dear node's, sd^2/(k(k+1))/cost.
  std::vector<NodeRuns> n = {node(0, 0, {0.39, 0.40, 0.41}, 100), node(1, 1, {0.39, 0.40, 0.41}, 10)};
  EXPECT_EQ(make_plan(n, target(0.001)).next, 1);
  for (int k = 0; k < 8; ++k) n[1].g.push_back(k % 2 ? 0.39 : 0.41), n[1].cost_core_s.push_back(10);
  // Now k = 11 against 3: 1/(11*12*10) = 7.6e-4 against 1/(3*4*100) = 8.3e-4 (sd alike): the dear one.
  EXPECT_EQ(make_plan(n, target(0.001)).next, 0);
}

TEST(SweepPlanTest, PendingRunsCountTowardsTheTarget) {
  std::vector<NodeRuns> n = {node(0, 0, {0.388, 0.400, 0.412}, 50)};
  n[0].pending = 6;  // the other processes run the six it needs
  const Plan p = make_plan(n, target(0.004));
  EXPECT_EQ(p.next, -1);
  EXPECT_FALSE(p.nodes[0].met);
  EXPECT_EQ(p.runs_left, 0);
}

TEST(SweepRulesTest, TheNodeRulesByStokesNumber) {
  const auto plateau = node_rules(1e-3);
  EXPECT_EQ(plateau.at("inertia_scale"), "10");
  EXPECT_EQ(plateau.at("free_flight_steps"), "10");  // 32 / sqrt(10)
  EXPECT_EQ(plateau.at("sleep"), "false");
  EXPECT_EQ(plateau.at("stop_scope"), "all");
  EXPECT_EQ(plateau.at("implicit_dashpot"), "true");
  const auto viscous = node_rules(0.1);
  EXPECT_EQ(viscous.count("inertia_scale"), 0u);
  EXPECT_EQ(viscous.at("free_flight_steps"), "32");
  EXPECT_EQ(viscous.at("sleep"), "false");
  const auto inertial = node_rules(100);
  EXPECT_EQ(inertial.count("sleep"), 0u);  // the base case's sleeping
  EXPECT_EQ(inertial.count("stop_scope"), 0u);
  EXPECT_EQ(node_rules(kNoSleepStokes).count("sleep"), 0u);
  EXPECT_THROW(node_rules(0), std::invalid_argument);
  EXPECT_THROW(node_rules(NAN), std::invalid_argument);
}

}  // namespace

namespace {

using namespace grainpack::sweep;

TEST(SweepRefineTest, AKinkIsFlaggedNoiseIsNot) {
  // Three shapes x four St nodes, g linear in both axes, se 0.002 everywhere.
  const std::vector<double> chi = {0.5, 0.6, 0.8}, st = {-2, -1, 0, 1};
  std::vector<double> g, se(12, 0.002);
  for (double c : chi)
    for (double l : st) g.push_back(0.3 + 0.2 * c + 0.01 * l);
  EXPECT_TRUE(refinements(chi, st, g, se, 0.01).empty());
  // The St = 1 node (index 2 of the St axis) 0.03 above the line in every row: its wider side
  // (log10 St -1..0 and 0..1 are equal: the lower) is named.
  for (std::size_t i = 0; i < chi.size(); ++i) g[i * 4 + 2] += 0.03;
  const auto r = refinements(chi, st, g, se, 0.01);
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r[0].axis, 1);
  EXPECT_EQ(r[0].node, 2);
  EXPECT_EQ(r[0].lo, 1);
  EXPECT_EQ(r[0].hi, 2);
  EXPECT_EQ(r[0].rows, 3);
  EXPECT_LT(r[0].p, 1e-6);
  // The same kink at one se: not resolved.
  for (std::size_t i = 0; i < chi.size(); ++i) g[i * 4 + 2] += 0.002 - 0.03;
  EXPECT_TRUE(refinements(chi, st, g, se, 0.01).empty());
}

TEST(SweepRefineTest, ChiSquareSurvival) {
  // Reference values: scipy.stats.chi2.sf.
  EXPECT_NEAR(chi2_survival(3.0, 1), 0.0832645166635504, 1e-12);
  EXPECT_NEAR(chi2_survival(3.0, 2), 0.22313016014842982, 1e-12);
  EXPECT_NEAR(chi2_survival(10.0, 5), 0.07523524614651217, 1e-12);
}

TEST(SweepRefineTest, TheLineBetweenTwoNodes) {
  std::string why;
  EXPECT_EQ(line_between("name=dendrite50 shape=dendrite theta_deg=50 n_spheres=1002", "name=dendrite60 shape=dendrite theta_deg=60 n_spheres=1002", why),
            "name=dendrite55 n_spheres=1002 shape=dendrite theta_deg=55");
  EXPECT_EQ(line_between("name=st1e0 stokes_number=1", "name=st1e1 stokes_number=10", why), "name=st3.16 stokes_number=3.16");
  EXPECT_EQ(line_between("name=st1e4 stokes_number=1e4", "name=st1e5 stokes_number=1e5 density_ratio=8.1e-4", why), "");
  EXPECT_NE(why.find("more than one"), std::string::npos);
  EXPECT_EQ(line_between("name=a shape=dendrite theta_deg=50", "name=b shape=globular xi=0.2", why), "");
}

}  // namespace

namespace {

TEST(SweepRulesTest, TheShapeRulesGiveTheTablesStiffness) {
  using grainpack::sweep::shape_rules;
  EXPECT_EQ(shape_rules("dendrite", false).at("kn_impact_n_m"), "400000");
  EXPECT_EQ(shape_rules("globular", false).at("kn_impact_n_m"), "100000");
  EXPECT_EQ(shape_rules("sphere", false).at("kn_impact_n_m"), "50000");
  // The same stiffness in the grain's units at the tables' grain: 4e5 / (1484 x 7.7e-3 x 3.13^2).
  EXPECT_NEAR(std::stod(shape_rules("dendrite", true).at("kn_impact_ratio")), 3573.11, 0.01);
  EXPECT_TRUE(shape_rules("spheroid", false).empty());
}

}  // namespace
