// SPDX-License-Identifier: BSD-3-Clause
// The C API contract: argument checks, untouched outputs on error, derivatives, threads, FPE.
#include <fenv.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "grainpack/grainpack.h"
#include "grainpack/grainpack.hpp"
#include "synthetic_tables.hpp"

namespace {

using grainpack::test::make_table;
using grainpack::test::smooth_surface;
using grainpack::test::temp_path;

class TableHandleTest : public ::testing::TestWithParam<gp_scheme> {
 protected:
  void SetUp() override {
    path_ = temp_path("smooth_" + std::to_string(int(GetParam())) + ".csv");
    grainpack::detail::write_table_file(path_, make_table(11, 9, smooth_surface));
    char msg[256];
    ASSERT_EQ(gp_table_open_file(path_.c_str(), GetParam(), GP_RANGE_ERROR, &t_, msg, sizeof msg), GP_OK) << msg;
    ASSERT_EQ(gp_table_open_file(path_.c_str(), GetParam(), GP_RANGE_CLAMP, &clamp_, msg, sizeof msg), GP_OK) << msg;
  }
  void TearDown() override {
    gp_table_close(t_);
    gp_table_close(clamp_);
  }
  std::string path_;
  gp_table* t_ = nullptr;
  gp_table* clamp_ = nullptr;
};

TEST_P(TableHandleTest, NullArgumentsAreRejected) {
  double chi = 0.7, st = 0.1, g = -1;
  EXPECT_EQ(gp_packing_fraction(nullptr, 1, &chi, &st, &g, nullptr, nullptr), GP_ERR_NULL_ARG);
  EXPECT_EQ(gp_packing_fraction(t_, 1, nullptr, &st, &g, nullptr, nullptr), GP_ERR_NULL_ARG);
  EXPECT_EQ(gp_packing_fraction(t_, 1, &chi, nullptr, &g, nullptr, nullptr), GP_ERR_NULL_ARG);
  EXPECT_EQ(gp_packing_fraction(t_, 1, &chi, &st, nullptr, nullptr, nullptr), GP_ERR_NULL_ARG);
  EXPECT_EQ(gp_packing_fraction(t_, 0, nullptr, nullptr, nullptr, nullptr, nullptr), GP_OK);
  EXPECT_EQ(g, -1);
}

TEST_P(TableHandleTest, BadDomainLeavesWholeBatchUntouched) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (auto [c, s] : std::vector<std::pair<double, double>>{
           {nan, 0.1}, {0.7, nan}, {inf, 0.1}, {0.7, inf}, {0.7, 0.0}, {0.7, -1.0},
           {0.0, 0.1}, {1.01, 0.1}, {-0.5, 0.1}}) {
    const double chi[3] = {0.7, c, 0.8}, st[3] = {0.1, s, 0.2};
    double g[3] = {-7, -7, -7}, d1[3] = {-7, -7, -7}, d2[3] = {-7, -7, -7};
    for (gp_table* h : {t_, clamp_}) {
      EXPECT_EQ(gp_packing_fraction(h, 3, chi, st, g, d1, d2), GP_ERR_DOMAIN) << c << " " << s;
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(g[k] == -7 && d1[k] == -7 && d2[k] == -7);
      size_t bad = 99;
      EXPECT_EQ(gp_check_inputs(h, 3, chi, st, &bad), GP_ERR_DOMAIN);
      EXPECT_EQ(bad, 1u);
    }
  }
}

TEST_P(TableHandleTest, OutOfTableFollowsPolicy) {
  const double chi = 0.45, st = 100.0;  // physical, but outside chi >= 0.5 and St <= 10
  double g = -7, dchi = -7, dst = -7;
  EXPECT_EQ(gp_packing_fraction(t_, 1, &chi, &st, &g, &dchi, &dst), GP_ERR_DOMAIN);
  EXPECT_EQ(g, -7);
  EXPECT_EQ(gp_packing_fraction(clamp_, 1, &chi, &st, &g, &dchi, &dst), GP_WARN_CLAMPED);
  double edge_chi = 0.5, edge_st = 10.0, g_edge;
  EXPECT_EQ(gp_packing_fraction(clamp_, 1, &edge_chi, &edge_st, &g_edge, nullptr, nullptr), GP_OK);
  EXPECT_DOUBLE_EQ(g, g_edge);
  EXPECT_EQ(dchi, 0.0);  // flat along a clamped input
  EXPECT_EQ(dst, 0.0);
}

TEST_P(TableHandleTest, ReproducesNodesExactly) {
  const auto t = make_table(11, 9, smooth_surface);
  for (size_t j = 0; j < t.n_st(); ++j)
    for (size_t i = 0; i < t.n_chi(); ++i) {
      const double chi = t.chi[i], st = std::pow(10.0, t.log10_st[j]);
      double g;
      ASSERT_GE(gp_packing_fraction(t_, 1, &chi, &st, &g, nullptr, nullptr), 0);
      EXPECT_NEAR(g, t.g[t.index(i, j)], 1e-12);  // 1e-12: log10(10^x) round-off only
    }
}

TEST_P(TableHandleTest, DerivativesMatchCentralDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uc(0.52, 0.98), ul(-2.9, 0.9);
  for (int k = 0; k < 200; ++k) {
    const double chi = uc(rng), st = std::pow(10.0, ul(rng));
    double g, dchi, dst;
    ASSERT_EQ(gp_packing_fraction(t_, 1, &chi, &st, &g, &dchi, &dst), GP_OK);
    const double h = 1e-6;
    auto at = [&](double c, double s) {
      double v;
      gp_packing_fraction(t_, 1, &c, &s, &v, nullptr, nullptr);
      return v;
    };
    // Tolerance 1e-5 absolute: O(h) truncation at kinks of the bilinear scheme is avoided by
    // skipping points within h of a node line; elsewhere both schemes are smooth.
    const double ci = (chi - 0.5) / 0.05, li = (std::log10(st) + 3) / 0.5;
    if (std::abs(ci - std::round(ci)) < 1e-3 || std::abs(li - std::round(li)) < 1e-3) continue;
    EXPECT_NEAR(dchi, (at(chi + h, st) - at(chi - h, st)) / (2 * h), 1e-5);
    EXPECT_NEAR(dst, (at(chi, st * (1 + h)) - at(chi, st * (1 - h))) / (2 * h * st),
                1e-5 * std::max(1.0, std::abs(dst)));
  }
}

TEST_P(TableHandleTest, BatchEqualsSingleCalls) {
  std::vector<double> chi, st;
  for (int k = 0; k < 100; ++k) {
    chi.push_back(0.5 + 0.005 * k);
    st.push_back(std::pow(10.0, -3 + 0.04 * k));
  }
  std::vector<double> g(100), d1(100), d2(100);
  ASSERT_EQ(gp_packing_fraction(t_, 100, chi.data(), st.data(), g.data(), d1.data(), d2.data()), GP_OK);
  for (int k = 0; k < 100; ++k) {
    double gs, a, b;
    gp_packing_fraction(t_, 1, &chi[k], &st[k], &gs, &a, &b);
    EXPECT_EQ(gs, g[k]);
    EXPECT_EQ(a, d1[k]);
    EXPECT_EQ(b, d2[k]);
  }
}

TEST_P(TableHandleTest, EightThreadsOnOneHandleAgree) {
  std::vector<double> chi(5000), st(5000), ref(5000);
  for (int k = 0; k < 5000; ++k) {
    chi[k] = 0.5 + 0.5 * (k % 97) / 96.0;
    st[k] = std::pow(10.0, -3 + 4 * (k % 89) / 88.0);
  }
  gp_packing_fraction(t_, 5000, chi.data(), st.data(), ref.data(), nullptr, nullptr);
  std::vector<int> mismatches(8, 0);
  std::vector<std::thread> pool;
  for (int th = 0; th < 8; ++th)
    pool.emplace_back([&, th] {
      std::vector<double> g(5000);
      for (int rep = 0; rep < 20; ++rep) {
        gp_packing_fraction(t_, 5000, chi.data(), st.data(), g.data(), nullptr, nullptr);
        for (int k = 0; k < 5000; ++k) mismatches[th] += g[k] != ref[k];
      }
    });
  for (auto& p : pool) p.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

TEST_P(TableHandleTest, NoFloatingPointExceptionOnAnyInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double vals[] = {nan, inf, -inf, 0.0, -0.0, 1e-310, 1e308, -1.0, 0.7, 1.0, 0.5, 10.0};
  feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
  for (double c : vals)
    for (double s : vals) {
      double g, d1, d2;
      gp_packing_fraction(t_, 1, &c, &s, &g, &d1, &d2);
      gp_packing_fraction(clamp_, 1, &c, &s, &g, &d1, &d2);
      double sd;
      int runs;
      gp_packing_fraction_std(clamp_, c, s, &sd, &runs);
    }
  fedisableexcept(FE_ALL_EXCEPT);
  SUCCEED();  // reaching here means no trap fired
}

// The vector path (batches of four and more) with traps armed: points at the first and last
// cells, where the kernels compute and discard the formula of the other case, and out of range.
TEST_P(TableHandleTest, NoFloatingPointExceptionInBatches) {
  std::vector<double> chi, st;
  for (double c : {0.5, 0.5000001, 0.77, 0.9999999, 1.0, 0.3})
    for (double s : {1e-3, 1.0000001e-3, 0.3, 9.999999, 10.0, 1e-6, 1e4, 4.9e-324, 1e-310, 0.0, 1e308}) {
      chi.push_back(c);
      st.push_back(s);
    }
  std::vector<double> g(chi.size()), d1(chi.size()), d2(chi.size());
  feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
  gp_packing_fraction(clamp_, chi.size(), chi.data(), st.data(), g.data(), d1.data(), d2.data());
  gp_packing_fraction(clamp_, chi.size(), chi.data(), st.data(), g.data(), nullptr, nullptr);
  fedisableexcept(FE_ALL_EXCEPT);
  for (double v : g) EXPECT_TRUE(std::isfinite(v));
}

// A subnormal St lies below the axis: its partial is 0, and the reciprocal 1/St that the vector
// lanes used to compute and discard raised FE_OVERFLOW (flags checked, not traps: a trap fired
// only on some builds).
TEST_P(TableHandleTest, SubnormalStInABatchWithPartialsRaisesNoOverflow) {
  const double chi[8] = {0.6, 0.6, 0.6, 0.6, 0.7, 0.7, 0.7, 0.7};
  const double st[8] = {4.9e-324, 4.9e-324, 1e-310, 0.3, 4.9e-324, 1e-320, 1e-300, 5e-324};
  double g[8], d1[8], d2[8];
  feclearexcept(FE_ALL_EXCEPT);
  EXPECT_EQ(gp_packing_fraction(clamp_, 8, chi, st, g, d1, d2), GP_WARN_CLAMPED);
  EXPECT_FALSE(fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO));
  EXPECT_EQ(d2[0], 0.0);
  EXPECT_GT(std::abs(d2[3]), 0.0);
}

TEST_P(TableHandleTest, StdAndRunsComeFromTheTable) {
  double sd = -1;
  int runs = -1;
  ASSERT_EQ(gp_packing_fraction_std(t_, 0.77, 0.3, &sd, &runs), GP_OK);
  EXPECT_NEAR(sd, 0.01, 1e-15);
  EXPECT_EQ(runs, 10);
}

INSTANTIATE_TEST_SUITE_P(Schemes, TableHandleTest,
                         ::testing::Values(GP_SCHEME_BILINEAR, GP_SCHEME_MONOTONE));

TEST(MonotoneSchemeTest, NeverLeavesTheCellCornerRange) {
  // Random, non-monotone data: the classical overshoot trap for cubic schemes.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    auto t = make_table(9, 7, [&](double, double) { return u01(rng); });
    const std::string p = temp_path("random.csv");
    grainpack::detail::write_table_file(p, t);
    gp_table* h = nullptr;
    ASSERT_EQ(gp_table_open_file(p.c_str(), GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &h, nullptr, 0), GP_OK);
    for (int k = 0; k < 20000; ++k) {
      const double chi = 0.5 + 0.5 * u01(rng), lst = -3 + 4 * u01(rng), st = std::pow(10.0, lst);
      double g;
      ASSERT_EQ(gp_packing_fraction(h, 1, &chi, &st, &g, nullptr, nullptr), GP_OK);
      const size_t i = std::min<size_t>(7, size_t((chi - 0.5) / 0.0625));
      const size_t j = std::min<size_t>(5, size_t((lst + 3) / (4.0 / 6)));
      const double c[4] = {t.g[t.index(i, j)], t.g[t.index(i + 1, j)], t.g[t.index(i, j + 1)],
                           t.g[t.index(i + 1, j + 1)]};
      EXPECT_GE(g, *std::min_element(c, c + 4) - 1e-12);
      EXPECT_LE(g, *std::max_element(c, c + 4) + 1e-12);
    }
    gp_table_close(h);
  }
}

TEST(MonotoneSchemeTest, PreservesMonotoneData) {
  // g increasing in both chi and St must stay increasing along every grid-aligned line.
  auto t = make_table(6, 5, [](double c, double l) { return 0.2 + 0.3 * c * c + 0.05 * (l > -1 ? 1 : 0) + 0.01 * l; });
  const std::string p = temp_path("mono.csv");
  grainpack::detail::write_table_file(p, t);
  gp_table* h = nullptr;
  ASSERT_EQ(gp_table_open_file(p.c_str(), GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &h, nullptr, 0), GP_OK);
  for (double chi = 0.5; chi <= 1.0; chi += 0.0371) {
    double prev = -1;
    for (double l = -3; l <= 1; l += 0.01) {
      double g, st = std::pow(10.0, l);
      gp_packing_fraction(h, 1, &chi, &st, &g, nullptr, nullptr);
      EXPECT_GE(g, prev - 1e-14);
      prev = g;
    }
  }
  gp_table_close(h);
}

TEST(BuiltinTableTest, OpensWithoutFilesAndSaysWhatItIs) {
  gp_table* t = nullptr;
  ASSERT_EQ(gp_table_open_builtin(GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t), GP_OK);
  const std::string prov = gp_table_provenance(t);
  EXPECT_NE(prov.find("source:"), std::string::npos);
  size_t nc = 0, ns = 0;
  gp_table_size(t, &nc, &ns);
  EXPECT_GE(nc, 2u);
  EXPECT_GE(ns, 1u);
  gp_table_close(t);
  EXPECT_EQ(gp_table_open_builtin(static_cast<gp_scheme>(7), GP_RANGE_ERROR, &t), GP_ERR_DOMAIN);
  EXPECT_EQ(gp_table_open_builtin(GP_SCHEME_MONOTONE, static_cast<gp_range_policy>(9), &t), GP_ERR_DOMAIN);
  // Negative integers from C (range policy -3, scheme -1): refused, and defined behaviour (the
  // enums span every int; before, -3 lay outside the enum's values: UBSan "load of value").
  EXPECT_EQ(gp_table_open_builtin(GP_SCHEME_MONOTONE, static_cast<gp_range_policy>(-3), &t), GP_ERR_DOMAIN);
  EXPECT_EQ(gp_table_open_builtin(static_cast<gp_scheme>(-1), GP_RANGE_ERROR, &t), GP_ERR_DOMAIN);
  EXPECT_EQ(gp_table_open_builtin(GP_SCHEME_MONOTONE, GP_RANGE_ERROR, nullptr), GP_ERR_NULL_ARG);
}

// A v2 table names its family; a file asked for as the other family is refused, naming both.
TEST(FamilyTest, FileFamilyIsReadCheckedAndNamed) {
  const std::string rows = "# log10_st_extent: -3 1\n# rows: 2\nchi,log10_st,g,g_std,n_runs\n0.5,0,0.3,0.01,3\n1,0,0.6,0.01,3\n";
  const std::string glob = temp_path("globular.csv"), v1 = temp_path("v1.csv"), nofam = temp_path("nofam.csv"),
                    badfam = temp_path("badfam.csv");
  grainpack::detail::write_file_atomic(glob, "# grainpack-table v2\n# family: globular\n" + rows);
  grainpack::detail::write_file_atomic(v1, "# grainpack-table v1\n" + rows);
  grainpack::detail::write_file_atomic(nofam, "# grainpack-table v2\n" + rows);
  grainpack::detail::write_file_atomic(badfam, "# grainpack-table v2\n# family: hexapod\n" + rows);
  gp_table* t = nullptr;
  char msg[512];
  gp_family f = GP_FAMILY_DENDRITIC;
  ASSERT_EQ(gp_table_open_file_family(glob.c_str(), GP_FAMILY_GLOBULAR, GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t, msg, sizeof msg), GP_OK) << msg;
  ASSERT_EQ(gp_table_family(t, &f), GP_OK);
  EXPECT_EQ(f, GP_FAMILY_GLOBULAR);
  gp_table_close(t);
  t = nullptr;
  EXPECT_EQ(gp_table_open_file_family(glob.c_str(), GP_FAMILY_DENDRITIC, GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t, msg, sizeof msg), GP_ERR_FAMILY);
  EXPECT_EQ(t, nullptr);
  EXPECT_NE(std::string(msg).find("family globular, not dendritic"), std::string::npos) << msg;
  // Any family accepts it; a v1 file is of family "any" and opens as any, not as dendritic.
  ASSERT_EQ(gp_table_open_file(glob.c_str(), GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t, msg, sizeof msg), GP_OK);
  gp_table_close(t);
  ASSERT_EQ(gp_table_open_file(v1.c_str(), GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t, msg, sizeof msg), GP_OK);
  ASSERT_EQ(gp_table_family(t, &f), GP_OK);
  EXPECT_EQ(f, GP_FAMILY_ANY);
  gp_table_close(t);
  EXPECT_EQ(gp_table_open_file_family(v1.c_str(), GP_FAMILY_DENDRITIC, GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t, msg, sizeof msg), GP_ERR_FAMILY);
  // v2 without a family, or with an unknown one: format errors that say so.
  EXPECT_EQ(gp_table_open_file(nofam.c_str(), GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t, msg, sizeof msg), GP_ERR_FORMAT);
  EXPECT_NE(std::string(msg).find("needs the header key 'family"), std::string::npos) << msg;
  EXPECT_EQ(gp_table_open_file(badfam.c_str(), GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t, msg, sizeof msg), GP_ERR_FORMAT);
  EXPECT_NE(std::string(msg).find("badfam.csv:2: family must be dendritic, globular or any, got 'hexapod'"), std::string::npos) << msg;
  EXPECT_EQ(gp_table_open_file_family(glob.c_str(), static_cast<gp_family>(5), GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t, msg, sizeof msg),
            GP_ERR_DOMAIN);
  EXPECT_EQ(gp_table_family(nullptr, &f), GP_ERR_NULL_ARG);
  // The C++ face: family() and the family check by from_file.
  EXPECT_EQ(grainpack::Table::from_file(glob).family(), GP_FAMILY_GLOBULAR);
  try {
    grainpack::Table::from_file(glob, GP_SCHEME_MONOTONE, GP_RANGE_ERROR, GP_FAMILY_DENDRITIC);
    FAIL() << "no exception";
  } catch (const grainpack::Error& e) {
    EXPECT_EQ(e.status(), GP_ERR_FAMILY);
  }
  EXPECT_DOUBLE_EQ(grainpack::Table::from_file(glob).packing_fraction_std(0.75, 1.0), 0.01);
}

// One spelling of the family names for the table files, the programs and the Python module.
TEST(FamilyTest, NamesAndFamiliesRoundTrip) {
  for (gp_family f : {GP_FAMILY_ANY, GP_FAMILY_DENDRITIC, GP_FAMILY_GLOBULAR}) {
    const char* name = gp_family_name(f);
    ASSERT_NE(name, nullptr);
    gp_family back = static_cast<gp_family>(7);
    EXPECT_EQ(gp_family_from_name(name, &back), GP_OK) << name;
    EXPECT_EQ(back, f) << name;
  }
  EXPECT_STREQ(gp_family_name(GP_FAMILY_DENDRITIC), "dendritic");
  EXPECT_STREQ(gp_family_name(GP_FAMILY_GLOBULAR), "globular");
  EXPECT_EQ(gp_family_name(static_cast<gp_family>(5)), nullptr);
  gp_family f = GP_FAMILY_ANY;
  EXPECT_EQ(gp_family_from_name("hexapod", &f), GP_ERR_DOMAIN);
  EXPECT_EQ(gp_family_from_name("Dendritic", &f), GP_ERR_DOMAIN);
  EXPECT_EQ(gp_family_from_name("", &f), GP_ERR_DOMAIN);
  EXPECT_EQ(gp_family_from_name(nullptr, &f), GP_ERR_NULL_ARG);
  EXPECT_EQ(gp_family_from_name("any", nullptr), GP_ERR_NULL_ARG);
}

// The built-in family tables: present and fit to be the default (the tables issue's bar: at
// least 5 chi and 8 St nodes, 3 replicas at every node, and spheres at chi = 1), or absent
// from this build and said to be (GP_ERR_UNAVAILABLE), never something in between.
TEST(FamilyTest, BuiltinFamilyTableIsCompleteOrUnavailable) {
  for (gp_family fam : {GP_FAMILY_DENDRITIC, GP_FAMILY_GLOBULAR}) {
    gp_table* t = nullptr;
    const gp_status s = gp_table_open_builtin_family(fam, GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t);
    if (s == GP_ERR_UNAVAILABLE) {
      EXPECT_EQ(t, nullptr);
      continue;
    }
    ASSERT_EQ(s, GP_OK);
    gp_family f = GP_FAMILY_ANY;
    gp_table_family(t, &f);
    EXPECT_EQ(f, fam);
    size_t nc = 0, ns = 0;
    gp_table_size(t, &nc, &ns);
    EXPECT_GE(nc, 5u);
    EXPECT_GE(ns, 8u);
    double chi_max = 0, st_min = 0, st_max = 0;
    gp_table_range(t, nullptr, &chi_max, &st_min, &st_max);
    EXPECT_DOUBLE_EQ(chi_max, 1.0);
    EXPECT_LE(st_min, 1.0001e-3);
    EXPECT_GE(st_max, 0.9999e5);
    double sd = 0;
    int runs = 0;
    ASSERT_EQ(gp_packing_fraction_std(t, 0.9, 1.0, &sd, &runs), GP_OK);
    EXPECT_GE(runs, 3);
    gp_table_close(t);
  }
  gp_table* t = nullptr;
  ASSERT_EQ(gp_table_open_builtin_family(GP_FAMILY_ANY, GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t), GP_OK);
  gp_table_close(t);
  EXPECT_EQ(gp_table_open_builtin_family(static_cast<gp_family>(-4), GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t), GP_ERR_DOMAIN);
}

TEST(VersionTest, LibraryMatchesHeader) {
  int M = -1, m = -1, p = -1;
  gp_version(&M, &m, &p);
  EXPECT_EQ(M, GP_VERSION_MAJOR);
  EXPECT_EQ(m, GP_VERSION_MINOR);
  EXPECT_EQ(p, GP_VERSION_PATCH);
  gp_version(nullptr, nullptr, nullptr);
}

TEST(StatusStringTest, NeverNull) {
  for (int s = -100; s <= 2; ++s) EXPECT_NE(gp_status_string(static_cast<gp_status>(s)), nullptr);
}

TEST(CppWrapperTest, ThrowsWithReaderMessage) {
  const std::string p = temp_path("broken.csv");
  grainpack::detail::write_file_atomic(p, "# grainpack-table v1\n# rows: 1\nchi,log10_st,g,g_std,n_runs\n0.5,0,nan,0,0\n");
  try {
    grainpack::Table::from_file(p);
    FAIL() << "no exception";
  } catch (const grainpack::Error& e) {
    EXPECT_EQ(e.status(), GP_ERR_FORMAT);
    EXPECT_NE(std::string(e.what()).find("broken.csv:4"), std::string::npos) << e.what();
  }
  const auto t = grainpack::Table::builtin();
  EXPECT_GT(t.packing_fraction(0.8, 0.01), 0.3);
  EXPECT_THROW(t.packing_fraction(std::nan(""), 0.01), grainpack::Error);
  const auto copy = t;  // shares the handle
  EXPECT_EQ(copy.get(), t.get());
}

}  // namespace

// A subnormal St (4.9e-324) lies far below every table's St axis: out of range, never a
// number from a wrong cell (issue: such a lookup once returned a wrong g with status 0).
TEST(SubnormalStTest, IsOutOfRangeNotAWrongNumber) {
  for (gp_range_policy p : {GP_RANGE_ERROR, GP_RANGE_CLAMP}) {
    gp_table* t = nullptr;
    ASSERT_EQ(gp_table_open_builtin(GP_SCHEME_MONOTONE, p, &t), GP_OK);
    const double chi = 0.6, st = 4.9e-324, st_low = 1e-3;
    double g = -1, g_low = -1;
    const gp_status s = gp_packing_fraction(t, 1, &chi, &st, &g, nullptr, nullptr);
    ASSERT_GE(gp_packing_fraction(t, 1, &chi, &st_low, &g_low, nullptr, nullptr), 0);
    if (p == GP_RANGE_ERROR) {
      EXPECT_EQ(s, GP_ERR_DOMAIN);
      EXPECT_EQ(g, -1);  // untouched
    } else {
      EXPECT_EQ(s, GP_WARN_CLAMPED);
      EXPECT_EQ(g, g_low);  // the table's lowest-St edge
    }
    gp_table_close(t);
  }
}
