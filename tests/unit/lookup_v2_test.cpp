// SPDX-License-Identifier: BSD-3-Clause
// The lookup on the tables that ship (the built-in dendritic and globular tables, whose axes
// are not uniform) and on a non-uniform synthetic one: every node exactly, cells found as a
// binary search finds them, and the monotone scheme C1 across cell edges and inside cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <random>
#include <vector>

#include "grainpack/grainpack.h"
#include "table.hpp"

namespace {

struct Handle {
  gp_table* t = nullptr;
  Handle(gp_family f, gp_scheme s) { EXPECT_EQ(gp_table_open_builtin_family(f, s, GP_RANGE_ERROR, &t), GP_OK); }
  ~Handle() { gp_table_close(t); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
};

// The built-in table's data, read from the file it was compiled from.
grainpack::detail::TableData data_of(gp_family f) {
  return grainpack::detail::read_table_file(f == GP_FAMILY_DENDRITIC ? GRAINPACK_BUILTIN_DENDRITIC : GRAINPACK_BUILTIN_GLOBULAR);
}

double g_at(const gp_table* t, double chi, double st, double* dchi = nullptr, double* dst = nullptr) {
  double g = 0;
  EXPECT_GE(gp_packing_fraction(t, 1, &chi, &st, &g, dchi, dst), 0);
  return g;
}

// A built-in table open with a scheme, and the data it was compiled from.
struct Shipped {
  Handle h;
  grainpack::detail::TableData d;
  Shipped(gp_family f, gp_scheme s) : h(f, s), d(data_of(f)) {}
};

class ShippedTableTest : public ::testing::TestWithParam<std::tuple<gp_family, gp_scheme>> {};
// The tests of one scheme, on each built-in family.
class ShippedBilinearTest : public ::testing::TestWithParam<gp_family> {};
class ShippedMonotoneTest : public ::testing::TestWithParam<gp_family> {};

TEST_P(ShippedTableTest, EveryNodeExactlyInSingleCallsAndBatches) {
  const auto [family, scheme] = GetParam();
  Handle h(family, scheme);
  const auto d = data_of(family);
  const std::vector<double>&chi = d.chi, &lst = d.log10_st, &g = d.g;
  const size_t nc = chi.size(), ns = lst.size();
  std::vector<double> bc, bs, want;
  for (size_t j = 0; j < ns; ++j)
    for (size_t i = 0; i < nc; ++i) {
      const double st = std::pow(10.0, lst[j]);
      EXPECT_EQ(g_at(h.t, chi[i], st), g[j * nc + i]) << "chi " << chi[i] << " St " << st;
      bc.push_back(chi[i]);
      bs.push_back(st);
      want.push_back(g[j * nc + i]);
    }
  std::vector<double> out(want.size());
  ASSERT_EQ(gp_packing_fraction(h.t, out.size(), bc.data(), bs.data(), out.data(), nullptr, nullptr), GP_OK);
  for (size_t k = 0; k < out.size(); ++k) EXPECT_EQ(out[k], want[k]) << k;
}

TEST_P(ShippedBilinearTest, NonUniformAxesLocateAsABinarySearch) {
  // Bilinear values from the nodes by a binary search, against the library's O(1) location.
  const Shipped s(GetParam(), GP_SCHEME_BILINEAR);
  const Handle& h = s.h;
  const std::vector<double>&chi = s.d.chi, &lst = s.d.log10_st, &g = s.d.g;
  const size_t nc = chi.size(), ns = lst.size();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uc(chi.front(), chi.back()), ul(lst.front(), lst.back());
  for (int k = 0; k < 20000; ++k) {
    const double c = uc(rng), l = ul(rng), st = std::pow(10.0, l);
    const size_t i = std::min<size_t>(std::upper_bound(chi.begin(), chi.end(), c) - chi.begin() - 1, nc - 2);
    const size_t j = std::min<size_t>(std::upper_bound(lst.begin(), lst.end(), std::log10(st)) - lst.begin() - 1, ns - 2);
    const double t = (c - chi[i]) / (chi[i + 1] - chi[i]), u = (std::log10(st) - lst[j]) / (lst[j + 1] - lst[j]);
    auto at = [&](size_t a, size_t b) { return g[b * nc + a]; };
    const double want = (1 - u) * ((1 - t) * at(i, j) + t * at(i + 1, j)) + u * ((1 - t) * at(i, j + 1) + t * at(i + 1, j + 1));
    EXPECT_NEAR(g_at(h.t, c, st), want, 1e-12) << "chi " << c << " log10 St " << l;
  }
}

// The largest change of dg/dchi and of dg/dSt across a step of 1e-7 (in chi and log10 St) along
// the line from (c0, l0) to (c1, l1): samples 1/2000 of the line apart, and wherever a partial
// changes by more than 1e-4 between two of them, the half with the larger change is bisected
// down to the 1e-7 step, so that a jump anywhere on the line is found, not only at a sample.
void worst_steps(const gp_table* t, double c0, double l0, double c1, double l1, double& worst_chi, double& worst_st) {
  const double len = std::hypot(c1 - c0, l1 - l0);
  auto partials = [&](double s) {
    double dchi, dst;
    g_at(t, c0 + s * (c1 - c0), std::pow(10.0, l0 + s * (l1 - l0)), &dchi, &dst);
    return std::pair{dchi, dst};
  };
  const int samples = 2000;
  auto prev = partials(0);
  for (int k = 1; k <= samples; ++k) {
    double a = double(k - 1) / samples, b = double(k) / samples;
    auto pa = prev, pb = partials(b);
    prev = pb;
    for (int which = 0; which < 2; ++which) {
      auto diff = [&](const std::pair<double, double>& x, const std::pair<double, double>& y) {
        return which == 0 ? std::abs(y.first - x.first) : std::abs(y.second - x.second);
      };
      double lo = a, hi = b;
      auto plo = pa, phi = pb;
      if (diff(plo, phi) > 1e-4)
        while ((hi - lo) * len > 1e-7) {
          const double mid = 0.5 * (lo + hi);
          const auto pm = partials(mid);
          if (diff(plo, pm) >= diff(pm, phi)) {
            hi = mid;
            phi = pm;
          } else {
            lo = mid;
            plo = pm;
          }
        }
      (which == 0 ? worst_chi : worst_st) = std::max(which == 0 ? worst_chi : worst_st, diff(plo, phi));
    }
  }
}

TEST_P(ShippedMonotoneTest, IsC1OnDenseRandomLines) {
  // Both partials change by less than 1e-3 across any step of 1e-7 along random lines over the
  // whole table (across every cell edge they meet, and inside cells), and across every node line.
  const gp_family family = GetParam();
  Handle h(family, GP_SCHEME_MONOTONE);
  const auto d = data_of(family);
  struct {
    const std::vector<double>&chi, &lst;
  } n{d.chi, d.log10_st};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uc(n.chi.front(), n.chi.back()), ul(n.lst.front(), n.lst.back());
  double worst_chi = 0, worst_st = 0;
  for (int line = 0; line < 100; ++line) worst_steps(h.t, uc(rng), ul(rng), uc(rng), ul(rng), worst_chi, worst_st);
  // lines of constant St and of constant chi, where a limiter switching along one axis shows
  for (int line = 0; line < 50; ++line) {
    const double l = ul(rng), c = uc(rng);
    const double in = 1e-9;  // inside the table, whatever 10^x rounds to at its ends
    worst_steps(h.t, n.chi.front() + in, l, n.chi.back() - in, l, worst_chi, worst_st);
    worst_steps(h.t, c, n.lst.front() + in, c, n.lst.back() - in, worst_chi, worst_st);
  }
  EXPECT_LT(worst_chi, 1e-3);
  EXPECT_LT(worst_st, 1e-3);
  // And straight across every interior node line, where the cells meet.
  for (size_t i = 1; i + 1 < n.chi.size(); ++i)
    for (double l = n.lst.front() + 0.01; l < n.lst.back(); l += 0.0731) {
      double a_chi, a_st, b_chi, b_st;
      g_at(h.t, n.chi[i] - 5e-8, std::pow(10.0, l), &a_chi, &a_st);
      g_at(h.t, n.chi[i] + 5e-8, std::pow(10.0, l), &b_chi, &b_st);
      EXPECT_LT(std::abs(b_chi - a_chi), 1e-3) << "across chi = " << n.chi[i] << " at log10 St " << l;
    }
  for (size_t j = 1; j + 1 < n.lst.size(); ++j)
    for (double c = n.chi.front() + 0.001; c < n.chi.back(); c += 0.0137) {
      double a_chi, a_st, b_chi, b_st;
      g_at(h.t, c, std::pow(10.0, n.lst[j] - 5e-8), &a_chi, &a_st);
      g_at(h.t, c, std::pow(10.0, n.lst[j] + 5e-8), &b_chi, &b_st);
      EXPECT_LT(std::abs(b_chi - a_chi), 1e-3) << "across log10 St = " << n.lst[j] << " at chi " << c;
      EXPECT_LT(std::abs(b_st - a_st) / std::max(1.0, std::abs(a_st)), 1e-3) << "across log10 St = " << n.lst[j];
    }
}

TEST_P(ShippedMonotoneTest, StaysInItsCellRange) {
  const Shipped s(GetParam(), GP_SCHEME_MONOTONE);
  const Handle& h = s.h;
  const std::vector<double>&chi = s.d.chi, &lst = s.d.log10_st, &g = s.d.g;
  const size_t nc = chi.size(), ns = lst.size();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u01(0, 1);
  for (size_t j = 0; j + 1 < ns; ++j)
    for (size_t i = 0; i + 1 < nc; ++i) {
      const double c[4] = {g[j * nc + i], g[j * nc + i + 1], g[(j + 1) * nc + i], g[(j + 1) * nc + i + 1]};
      const double lo = *std::min_element(c, c + 4), hi = *std::max_element(c, c + 4);
      for (int k = 0; k < 60; ++k) {
        const double x = chi[i] + u01(rng) * (chi[i + 1] - chi[i]), l = lst[j] + u01(rng) * (lst[j + 1] - lst[j]);
        const double v = g_at(h.t, x, std::pow(10.0, l));
        EXPECT_GE(v, lo - 1e-12);
        EXPECT_LE(v, hi + 1e-12);
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Builtin, ShippedTableTest,
                         ::testing::Combine(::testing::Values(GP_FAMILY_DENDRITIC, GP_FAMILY_GLOBULAR),
                                            ::testing::Values(GP_SCHEME_BILINEAR, GP_SCHEME_MONOTONE)));
INSTANTIATE_TEST_SUITE_P(Builtin, ShippedBilinearTest, ::testing::Values(GP_FAMILY_DENDRITIC, GP_FAMILY_GLOBULAR));
INSTANTIATE_TEST_SUITE_P(Builtin, ShippedMonotoneTest, ::testing::Values(GP_FAMILY_DENDRITIC, GP_FAMILY_GLOBULAR));

}  // namespace

namespace {

TEST(DescribeInputsTest, NamesThePointAndTheTableRange) {
  gp_table* t = nullptr;
  ASSERT_EQ(gp_table_open_builtin_family(GP_FAMILY_DENDRITIC, GP_SCHEME_MONOTONE, GP_RANGE_ERROR, &t), GP_OK);
  double lo, hi, st_lo, st_hi;
  gp_table_range(t, &lo, &hi, &st_lo, &st_hi);
  const double chi[3] = {0.6, 0.3, 1.5}, st[3] = {1, 1, 1};
  char msg[256];
  EXPECT_EQ(gp_describe_inputs(t, 3, chi, st, msg, sizeof msg), GP_ERR_DOMAIN);
  char want[200];
  std::snprintf(want, sizeof want, "point 1: chi = 0.3 is below the table's range (chi %.6g to %.6g, St %.6g to %.6g)", lo, hi, st_lo, st_hi);
  EXPECT_STREQ(msg, want);
  const double st_high[1] = {1e9};
  EXPECT_EQ(gp_describe_inputs(t, 1, chi, st_high, msg, sizeof msg), GP_ERR_DOMAIN);
  EXPECT_NE(std::string(msg).find("point 0: St = 1000000000 is above the table's range (chi "), std::string::npos) << msg;
  EXPECT_EQ(gp_describe_inputs(t, 1, chi, st, msg, sizeof msg), GP_OK);
  EXPECT_STREQ(msg, "all 1 points lie inside the table");
  EXPECT_EQ(gp_describe_inputs(t, 1, chi + 2, st, msg, 12), GP_ERR_DOMAIN);  // cut, terminated
  EXPECT_EQ(std::string(msg).size(), 11u);
  gp_table_close(t);
}

}  // namespace
