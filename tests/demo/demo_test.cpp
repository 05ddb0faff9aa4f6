// SPDX-License-Identifier: BSD-3-Clause
// The demo column solver: the exact batch-settling solution, convergence of both schemes to it,
// conservation, bounds at the stability limit, the packed-bed rule, skipped work, and inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kynch.hpp"
#include "mushy1d.hpp"

namespace {

using namespace mushy;

struct BuiltinTable {
  gp_table* t = nullptr;
  BuiltinTable() { gp_table_open_builtin(GP_SCHEME_MONOTONE, GP_RANGE_CLAMP, &t); }
  ~BuiltinTable() { gp_table_close(t); }
};

const char* kVerification =
    "height_m = 0.2\ncells = 100\nt_end_s = 40\noutput_times_s = 40\ng_initial = 0.1\nd_initial_m = 300e-6\n"
    "packing = 0.5\nhindered_exponent = 1\nsolidification = false\nrho_s_kg_m3 = 7300\nrho_l_kg_m3 = 7000\n"
    "nu_l_m2_s = 1e-6\nplots = false\n";

const char* kIngot =
    "height_m = 0.5\ncells = 400\nt_end_s = 600\noutput_times_s = 300 600\nrho_s_kg_m3 = 7210\nrho_l_kg_m3 = 7000\n"
    "nu_l_m2_s = 1e-6\nhindered_exponent = 2\npacking = table\nchi_values = 0.6\nsolidification = true\n"
    "cooling_rate_k_s = 0.02\nundercooling_max_k = 4\nnuclei_per_m3 = 1e9\nnucleation_undercooling_k = 1.5\n"
    "nucleation_spread_k = 0.5\nnucleus_diameter_m = 20e-6\ngrowth_coefficient_m_s_k2 = 5e-8\nplots = false\n";

// Batch settling to t_end with m and scheme as given.
Config verification(int cells, double m = 1, const std::string& scheme = "muscl", double t_end = 40) {
  Config c = parse_config(kVerification, "verification");
  c.cells = cells;
  c.hindered_exponent = m;
  c.scheme = scheme;
  c.t_end_s = t_end;
  c.output_times_s = {t_end};
  return c;
}

Config ingot() { return parse_config(kIngot, "ingot"); }

Kynch exact_for(const Config& c, const BuiltinTable& t) {
  double v0, st;
  Column(c, t.t).settling(c.d_initial_m, v0, st);
  return Kynch{c.height_m, c.g_initial, c.packing_constant, v0, c.hindered_exponent};
}

double l1_of(const Config& c, const BuiltinTable& t) {
  const Summary s = Column(c, t.t).run();
  return exact_for(c, t).l1_error(s.snapshots.back().g, s.snapshots.back().t);
}

// --- the exact solution itself ---------------------------------------------------------------

TEST(ExactSolutionTest, ConservesMassForEveryExponent) {
  for (double m : {1.0, 2.0, 3.5})
    for (double g0 : {0.05, 0.1, 0.4}) {  // 0.4 > 2 g_p / (m + 1) for m >= 2: a pure fan
      const Kynch k{0.2, g0, 0.5, 2e-3, m};
      for (double t : {0.0, 10.0, 0.9 * k.meet_time(), 1.1 * k.meet_time(), 500.0, 5000.0}) {
        double mass = 0;
        for (int i = 0; i < 2000; ++i) mass += k.cell_average(i * 1e-4, (i + 1) * 1e-4, t) * 1e-4;
        EXPECT_NEAR(mass, 0.2 * g0, 1e-10 * 0.2 * g0) << "m " << m << " g0 " << g0 << " t " << t;
      }
    }
}

TEST(ExactSolutionTest, FanSatisfiesItsCharacteristicsAndIsContinuousAtTheMeeting) {
  const Kynch k{0.2, 0.1, 0.5, 2e-3, 2.0};
  const double gt = k.tangent_state();
  EXPECT_GT(gt, 2 * 0.5 / 3);  // in the convex part
  // Tangency: the chord from g0 to g_t has the slope f'(g_t) (the shock moves with the fan edge).
  EXPECT_NEAR((k.flux(gt) - k.flux(0.1)) / (gt - 0.1), k.flux_slope(gt), 1e-12);
  const double t = 0.5 * k.meet_time();
  for (double z : {1e-4, 0.3 * k.bed(t), 0.9 * k.bed(t)}) EXPECT_NEAR(-k.flux_slope(k.value(z, t)), z / t, 1e-12);
  const double tm = k.meet_time();
  EXPECT_NEAR(k.top(tm * (1 - 1e-9)), k.top(tm * (1 + 1e-9)), 1e-8);
  EXPECT_NEAR(k.bed(tm * (1 - 1e-9)), k.bed(tm * (1 + 1e-9)), 1e-8);
  // After the meeting the bed consolidates towards H g0 / gp from above.
  EXPECT_GT(k.top(10 * tm), 0.2 * 0.1 / 0.5);
  EXPECT_LT(k.top(10 * tm), k.top(2 * tm));
}

// --- the schemes against it ------------------------------------------------------------------

TEST(ConvergenceTest, BothSchemesConvergeForM1) {
  BuiltinTable t;
  // Shocks: L1 error O(dz) at best. Measured at 400 cells 1.2e-4 (godunov), 1.5e-5 (muscl).
  const double g100 = l1_of(verification(100, 1, "godunov"), t), g400 = l1_of(verification(400, 1, "godunov"), t);
  EXPECT_LT(g400, 2e-4);
  EXPECT_GT(std::log(g100 / g400) / std::log(4.0), 0.6);
  EXPECT_LT(l1_of(verification(400, 1, "muscl"), t), 3e-5);
}

TEST(ConvergenceTest, SecondOrderSchemeBeatsFirstOrderOnFourTimesTheCellsBeyondM1) {
  BuiltinTable t;
  // m = 2 and 3.5: a fan at the bed, a shock at the top. Measured (docs/benchmarks.md §3): muscl
  // at N cells is more accurate than godunov at 4N (2.8e-4 vs 3.1e-4 at N = 100, m = 2).
  for (double m : {2.0, 3.5}) {
    const double t_end = m == 2 ? 60 : 100;
    const double muscl = l1_of(verification(100, m, "muscl", t_end), t);
    const double godunov = l1_of(verification(400, m, "godunov", t_end), t);
    EXPECT_LT(muscl, godunov) << "m " << m;
    EXPECT_LT(l1_of(verification(400, m, "muscl", t_end), t), 0.5 * muscl) << "m " << m;
  }
}

// The smooth region: the interior of the rarefaction fan (0.2-0.7 of its height) for m = 2 and
// 3.5 (m = 1 has no fan; its smooth regions are constant states). With the floor's start-up on
// finer sub-columns the fan's error falls at second order (MC limiter, measured 2.29 and 2.02 over
// 200-1600 cells, docs/benchmarks.md); without it the O(dz) delay at the corner holds it to
// first order.
double fan_order(double m, bool startup, const BuiltinTable& t) {
  Config c = verification(200, m, "muscl", 60);
  c.height_m = 0.3;
  c.g_initial = 0.15;
  c.packing_constant = 0.6;
  c.d_initial_m = 400e-6;
  c.floor_startup = startup;
  std::vector<double> errors;
  for (int cells : {200, 400, 800, 1600}) {
    c.cells = cells;
    const Summary s = Column(c, t.t).run();
    const Kynch k = exact_for(c, t);
    const double top = k.bed(s.snapshots.back().t);
    errors.push_back(k.l1_error_between(s.snapshots.back().g, s.snapshots.back().t, 0.2 * top, 0.7 * top));
  }
  return std::log2(errors.front() / errors.back()) / 3;  // over three doublings
}

TEST(ConvergenceTest, FanInteriorIsSecondOrderWithTheFloorStartUp) {
  BuiltinTable t;
  for (double m : {2.0, 3.5}) {
    const double on = fan_order(m, true, t), off = fan_order(m, false, t);
    EXPECT_GT(on, 1.8) << "m = " << m;
    EXPECT_LT(off, 1.2) << "m = " << m;
  }
}

TEST(ConservationTest, SolidMassToRoundOff) {
  BuiltinTable t;
  for (const char* scheme : {"godunov", "muscl"}) {
    const Summary s = Column(verification(200, 2, scheme), t.t).run();
    EXPECT_LT(s.mass_error_rel, 1e-13) << scheme;
    EXPECT_EQ(s.mass_sources, 0.0);
  }
  const Summary s = Column(ingot(), t.t).run();
  EXPECT_GT(s.mass_sources, 0.0);
  EXPECT_LT(s.mass_error_rel, 1e-12);  // final - initial - integrated sources
  EXPECT_GE(s.min_g, -1e-14);
  EXPECT_LE(s.max_g_over_pack, 1.0 + 1e-9);
  EXPECT_GT(s.final_bed_height_m, 0.0);
}

// The work the ingot case takes, not its wall time (which depends on the machine's load; timed in
// docs/benchmarks.md §3, bar < 1 s): a change that doubles the steps or lookups fails here.
TEST(WorkTest, IngotStepsAndLookupsStayBounded) {
  BuiltinTable t;
  const Summary s = Column(ingot(), t.t).run();
  EXPECT_LT(s.steps, 2500);        // measured 1942
  EXPECT_LT(s.lookups, 1300000);   // measured 1 010 979
  EXPECT_LT(s.rhs_calls, 7500);    // measured 6028
}

// --- stability limits ------------------------------------------------------------------------

TEST(StressTest, BoundsHoldAtTheStableStepAndAreReportedBeyondIt) {
  BuiltinTable t;
  for (const char* scheme : {"godunov", "muscl"}) {
    // The forward-Euler TVD limits (1 and 1/2) hold with SSP-RK3: bounded there.
    Config c = verification(200, 2, scheme);
    c.cfl = std::string(scheme) == "muscl" ? 0.5 : 1.0;
    const Summary s = Column(c, t.t).run();
    EXPECT_LE(s.max_g_over_pack, 1 + 1e-9) << scheme;
    EXPECT_GE(s.min_g, -1e-12) << scheme;
    // Far beyond, the run stays bounded or stops with the bounds message, never NaN.
    c.cfl = 4.0;
    c.t_end_s = 400;
    c.output_times_s = {400};
    try {
      const Summary b = Column(c, t.t).run();
      for (double g : b.snapshots.back().g) EXPECT_TRUE(std::isfinite(g));
      EXPECT_LE(b.max_g_over_pack, 1 + 1e-9);
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("bounds violated"), std::string::npos) << e.what();
    }
  }
}

TEST(StressTest, StokesNumbersFrom1e4To1e3StayBoundedOrStopClearly) {
  BuiltinTable t;
  // St = rho_s d v / (9 mu): sweep viscosity and grain size.
  int ran = 0;
  for (double nu : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7})
    for (double d : {50e-6, 300e-6, 2e-3}) {
      Config c = verification(100);
      c.nu_l = nu;
      c.d_initial_m = d;
      c.packing = "table";
      c.chi_values = {0.6};
      c.t_end_s = 5;
      c.output_times_s = {5};
      try {
        const Summary s = Column(c, t.t).run();
        EXPECT_GE(s.min_g, -1e-14) << nu << " " << d;
        EXPECT_LE(s.max_g_over_pack, 1 + 1e-9);
        EXPECT_LT(s.mass_error_rel, 1e-12);
        for (double g : s.snapshots.back().g) EXPECT_TRUE(std::isfinite(g));
        ++ran;
      } catch (const std::runtime_error& e) {
        // Allowed only as a clear diagnostic (a grain beyond the library's drag law).
        EXPECT_NE(std::string(e.what()).find("drag law"), std::string::npos) << e.what();
      }
    }
  EXPECT_GE(ran, 10);
}

TEST(StressTest, FastGrowthRunsToTheEnd) {
  BuiltinTable t;
  Config c = ingot();
  c.growth_coefficient = 2e-6;  // 40x the ingot case (aborted at 560 s before the curve reached 10 cm)
  c.cells = 100;
  const Summary s = Column(c, t.t).run();
  EXPECT_LE(s.max_g_over_pack, 1 + 1e-9);
  EXPECT_GE(s.min_g, -1e-14);
  EXPECT_LT(s.mass_error_rel, 1e-12);
}

TEST(StressTest, AFailureKeepsWhatWasComputedAndNamesTimeAndCell) {
  BuiltinTable t;
  Config c = ingot();
  c.nu_l = 1e-8;             // a thin melt: the drag law ends at 12 mm
  c.cells = 50;
  c.nuclei_per_m3 = 1e4;     // few grains: room to grow to centimetres
  c.growth_coefficient = 2e-5;  // and they grow past 12 mm within the run
  c.output_times_s = {30, 600};
  Column col(c, t.t);
  try {
    col.run();
    FAIL() << "expected the settling curve to end";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("beyond the settling curve"), std::string::npos) << m;
    EXPECT_NE(m.find("between t = "), std::string::npos) << m;
    EXPECT_NE(m.find("cell "), std::string::npos) << m;
  }
  EXPECT_FALSE(col.partial().bed_t.empty());
  EXPECT_FALSE(col.partial().snapshots.empty());  // the 30 s profile was taken before
}

TEST(StressTest, NucleationPulseIsResolvedHoweverNarrow) {
  BuiltinTable t;
  for (double spread : {0.5, 0.01, 0.001}) {
    Config c = ingot();
    c.nucleation_spread_k = spread;
    c.growth_coefficient = 0;  // nothing grows, nothing takes the room: every nucleus counts
    c.t_end_s = 200;           // the undercooling stops at 4 K at 200 s, past the pulse at 1.5 K
    c.output_times_s = {200};
    const Summary s = Column(c, t.t).run();
    // The Gaussian's share between 0 and 4 K of undercooling.
    auto Phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
    const double share = Phi((4 - 1.5) / spread) - Phi(-1.5 / spread);
    const double want = share * c.nuclei_per_m3 * c.height_m;
    EXPECT_NEAR(s.nuclei_per_m2, want, 1e-5 * want) << "spread " << spread;
  }
}

// --- the packed bed --------------------------------------------------------------------------

// A fall of chi from 0.9 to 0.5 (g_pack falls with it) in the ingot case, over 20 s starting at
// every 20 s of the run, under every scheme; and at 450 s at rates from 20 s down to a step. No
// cell may end above the highest g_pack it had in the interval, mass to round-off, to the end.
void expect_stable_through_a_fall(const std::string& scheme, const std::string& limiter, double start, double length,
                                  const BuiltinTable& t) {
  Config c = ingot();
  c.scheme = scheme;
  c.limiter = limiter;
  c.chi_times_s = {start, start + length};
  c.chi_values = {0.9, 0.5};
  Summary s;
  ASSERT_NO_THROW(s = Column(c, t.t).run()) << scheme << "/" << limiter << ": fall at " << start << " s over " << length << " s";
  EXPECT_LE(s.max_g_over_pack, 1 + 1e-9) << scheme << "/" << limiter << " at " << start;
  EXPECT_GE(s.min_g, -1e-12);
  EXPECT_LT(s.mass_error_rel, 1e-12);
  EXPECT_EQ(s.bed_t.back(), c.t_end_s);
}

TEST(StabilityTest, AFallOfThePackingFractionAtAnyTimeOfTheRun) {
  BuiltinTable t;
  for (double start = 0; start < 600; start += 20) expect_stable_through_a_fall("muscl", "vanleer", start, 20, t);
  for (double start = 0; start < 600; start += 60) {
    expect_stable_through_a_fall("muscl", "minmod", start, 20, t);
    expect_stable_through_a_fall("muscl", "mc", start, 20, t);
    expect_stable_through_a_fall("godunov", "vanleer", start, 20, t);
  }
}

TEST(StabilityTest, AFallOfThePackingFractionAtAnyRateDownToAStep) {
  BuiltinTable t;
  for (double length : {20.0, 2.0, 0.2, 0.02, 1e-6})
    for (const char* limiter : {"vanleer", "minmod", "mc"}) {
      expect_stable_through_a_fall("muscl", limiter, 450, length, t);
      expect_stable_through_a_fall("muscl", limiter, 300, length, t);
    }
  for (double length : {20.0, 1e-6}) expect_stable_through_a_fall("godunov", "vanleer", 450, length, t);
}

TEST(PackedBedTest, StaysPackedWhenThePackingFractionFalls) {
  BuiltinTable t;
  Config c = ingot();
  c.chi_times_s = {0, 600};
  c.chi_values = {0.9, 0.5};  // g_pack falls through the run (aborted before the rule)
  const Summary s = Column(c, t.t).run();
  EXPECT_LT(s.mass_error_rel, 1e-12);
  EXPECT_GT(s.final_bed_height_m, 0.0);
  // Cells packed early hold more than the final table's g_pack: grains do not un-pack.
  const Column probe(c, t.t);
  const auto& last = s.snapshots.back();
  int above = 0;
  for (std::size_t i = 0; i < last.g.size(); ++i) {
    if (!last.packed[i]) continue;
    if (last.g[i] > probe.packing_of(last.st[i], 0.5) * (1 + 1e-6)) ++above;
  }
  EXPECT_GT(above, 0);
}

TEST(PackedBedTest, InitialFractionAtOrAbovePackingIsRefused) {
  BuiltinTable t;
  Config c = verification(100);
  c.g_initial = 0.4999;
  const Summary s = Column(c, t.t).run();
  EXPECT_LE(s.max_g_over_pack, 1 + 1e-9);
  EXPECT_LT(s.mass_error_rel, 1e-13);
  EXPECT_THROW(parse_config(std::string(kVerification) + "g_initial = 0.5\n", "x"), std::runtime_error);
  // With the table, the check is made on the table's value at the grains' St.
  c.packing = "table";
  c.chi_values = {0.6};
  c.g_initial = 0.95;
  try {
    Column(c, t.t).run();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("at or above the packing fraction"), std::string::npos) << e.what();
  }
}

// --- skipped work ----------------------------------------------------------------------------

TEST(ActiveRangeTest, SettledColumnCostsNoLookups) {
  BuiltinTable t;
  Config c = verification(200);
  c.packing = "table";
  c.chi_values = {0.8};
  c.floor_startup = false;  // the column alone
  c.t_end_s = 100;          // settled from ~105 s: up to then a bed growing below a falling top
  c.output_times_s = {100};
  const Summary on = Column(c, t.t).run();
  c.active_range = false;
  const Summary off = Column(c, t.t).run();
  // Same answer, a fraction of the work (measured: docs/benchmarks.md §3).
  double diff = 0;
  for (int i = 0; i < 200; ++i) diff = std::max(diff, std::abs(on.snapshots.back().g[i] - off.snapshots.back().g[i]));
  EXPECT_LT(diff, 1e-12);
  // Below the bed packed for good and above the suspension top nothing is computed.
  EXPECT_LT(on.lookups, off.lookups / 1.1);
  EXPECT_LT(on.cell_visits, off.cell_visits / 1.5);
  EXPECT_GT(on.lookups, 0);
  EXPECT_GE(off.lookups / off.rhs_calls, 20);  // without it, the bed's cells every call
}

TEST(SettledTest, CostIsIndependentOfTheEndTimeOnceNothingMoves) {
  // verify_kynch.case's column settles at about 105 s; run to 400 s and to 1e8 s.
  BuiltinTable t;
  Config c = verification(200);
  c.t_end_s = 400;
  c.output_times_s = {400};
  const Summary short_run = Column(c, t.t).run();
  c.t_end_s = 1e8;
  c.output_times_s = {1e8};
  const Summary long_run = Column(c, t.t).run();
  EXPECT_LT(long_run.steps, 1.2 * short_run.steps);
  EXPECT_LT(long_run.rhs_calls, 1.2 * short_run.rhs_calls + 1000);
  for (int i = 0; i < c.cells; ++i) EXPECT_NEAR(long_run.snapshots.back().g[i], short_run.snapshots.back().g[i], c.packed_tolerance * c.packing_constant) << "cell " << i;  // frozen within the packed tolerance
  EXPECT_EQ(long_run.bed_t.size(), 200u);  // the report grid is written whole
  EXPECT_NEAR(long_run.final_bed_height_m, short_run.final_bed_height_m, 1e-12);
}

TEST(SettledTest, TimeToPackIsThatOfTheStepAndConvergesToTheExactCompletion) {
  // m = 1: the suspension top meets the bed at Kynch's meeting time. The solver's criterion
  // (the two interfaces within two cells) is met within a few cells' travel of it, located to
  // the step whatever the report grid.
  BuiltinTable t;
  double previous_error = 1e9;
  for (int cells : {100, 200, 400, 800}) {
    Config c = verification(cells);
    c.t_end_s = 400;
    c.output_times_s = {400};
    const Summary coarse_grid = Column(c, t.t).run();
    c.t_end_s = 1e6;  // a report every 5000 s
    c.output_times_s = {1e6};
    const Summary sparse = Column(c, t.t).run();
    const Kynch k = exact_for(c, t);
    double v0, st;
    Column(c, t.t).settling(c.d_initial_m, v0, st);
    const double step = 0.45 * c.height_m / cells / v0, cell_time = c.height_m / cells / (k.top_speed() + k.flux(c.g_initial) / (c.packing_constant - c.g_initial));
    // Reports every 2 s or every 5000 s: the same time to a few steps (the steps before each
    // report are cut short, so the trajectories differ by that).
    EXPECT_NEAR(sparse.time_to_pack_s, coarse_grid.time_to_pack_s, 3 * step) << cells << " cells";
    // The criterion sits a fixed number of cells from the exact meeting (measured 7.3 cell
    // times at every resolution): first order.
    const double error = std::abs(coarse_grid.time_to_pack_s - k.meet_time());
    EXPECT_LT(error, 8 * cell_time) << cells << " cells: " << coarse_grid.time_to_pack_s << " s against " << k.meet_time() << " s";
    EXPECT_LT(error, 0.6 * previous_error) << cells << " cells";
    previous_error = error;
  }
}

// --- inputs ----------------------------------------------------------------------------------

std::string message_of(const std::string& text) {
  try {
    parse_config(text, "d.case");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ConfigTest, BadValuesAreNamed) {
  const std::string base = kVerification;
  EXPECT_NE(message_of("cells = -3\n").find("d.case:1: cells = '-3'"), std::string::npos);
  EXPECT_NE(message_of("cells = 2e7\n").find("from 4 to 10000000"), std::string::npos);
  EXPECT_NE(message_of("packing = 1.5\n").find("in (0, 1)"), std::string::npos);
  EXPECT_NE(message_of("colour = red\n").find("unknown key"), std::string::npos);
  EXPECT_NE(message_of(base + "rho_l_kg_m3 = 8000\n").find("given twice"), std::string::npos);
  EXPECT_NE(message_of("chi_values = 1.2\n").find("chi must be in (0, 1]"), std::string::npos);
  EXPECT_NE(message_of("hindered_exponent = 0.8\n").find("must be >= 1"), std::string::npos);
  EXPECT_NE(message_of("nucleation_spread_k = 1e-300\n").find(">= 0.001 K"), std::string::npos);
  EXPECT_NE(message_of("integrator = cvode\n").find("removed"), std::string::npos);
  EXPECT_EQ(message_of("\xEF\xBB\xBF" + base), "accepted");  // a byte-order mark is not a key
}

TEST(ConfigTest, PackingNamesWhatItTakes) {
  const std::string base = kVerification;
  for (const char* bad : {"tabel", "1.5", "0", "nan"}) {
    std::string text = base;
    text.replace(text.find("packing = 0.5"), 13, std::string("packing = ") + bad);
    EXPECT_NE(message_of(text).find("packing = '" + std::string(bad) + "': must be 'table' (libgrainpack's g(chi, St)) or a constant packing fraction in (0, 1)"),
              std::string::npos) << message_of(text);
  }
}

TEST(SettlingTest, BelowOneMicrometreStokesLawNotTheOneMicrometreSpeed) {
  BuiltinTable t;
  const Column col(verification(100), t.t);
  double v1 = 0, v_small = 0, st = 0;
  col.settling(1e-6, v1, st);
  col.settling(1e-8, v_small, st);
  EXPECT_NEAR(v_small / v1, 1e-4, 1e-6);  // v ~ d^2 in Stokes flow
  EXPECT_THROW(col.settling(0, v1, st), std::runtime_error);
  EXPECT_THROW(col.settling(std::nan(""), v1, st), std::runtime_error);
}

TEST(ConfigTest, RequiredKeysAreRequired) {
  EXPECT_NE(message_of("").find("missing required key(s): height_m, cells"), std::string::npos) << message_of("");
  std::string no_chi = kIngot;
  no_chi.replace(no_chi.find("chi_values = 0.6\n"), 17, "");
  EXPECT_NE(message_of(no_chi).find("chi_values"), std::string::npos);
  std::string no_growth = kIngot;
  no_growth.replace(no_growth.find("growth_coefficient_m_s_k2"), 0, "# ");
  EXPECT_NE(message_of(no_growth).find("growth_coefficient_m_s_k2"), std::string::npos);
  // A default output folder is named after the case.
  EXPECT_EQ(parse_config(kVerification, "cases/verify.case").output_dir, "verify_out");
}

TEST(ConfigTest, OutputTimesOutsideTheRunOrTooCloseAreErrors) {
  const std::string base = kVerification;  // t_end_s = 40
  auto with_times = [&](const std::string& times) {
    std::string t = base;
    t.replace(t.find("output_times_s = 40"), 19, "output_times_s = " + times);
    return message_of(t);
  };
  EXPECT_NE(with_times("0 40").find("outside (0, t_end_s"), std::string::npos);
  EXPECT_NE(with_times("41").find("outside (0, t_end_s"), std::string::npos);
  EXPECT_NE(with_times("10 10.0000001").find("closer than 1 us"), std::string::npos);
  EXPECT_EQ(with_times("10 10.01 40"), "accepted");
}

}  // namespace
