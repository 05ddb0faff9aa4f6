// SPDX-License-Identifier: BSD-3-Clause
// Lookup speed on the tables that ship (docs/benchmarks.md §1): the built-in dendritic and
// globular tables (neither axis uniform) and, for each, a uniform table of the same size and
// range; fresh random points (each pass reads points it has not read before) and a casting-like
// coherent sweep (chi and St varying slowly, so that neighbouring points share cells); single
// calls and batches, with and without both partials, both schemes; GSL's bicubic gsl_spline2d
// on the same nodes and points in the same run. ns a point, best of five passes.
//   lookup_shipped [POINTS]        (default 1000000; a smoke run: 1000)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "grainpack/grainpack.h"

namespace {

using namespace grainpack;
using Clock = std::chrono::steady_clock;

struct Points {
  std::vector<double> chi, st;
};

Points fresh(const detail::TableData& t, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uc(t.chi.front(), t.chi.back()), ul(t.log10_st.front(), t.log10_st.back());
  Points p;
  p.chi.resize(n);
  p.st.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p.chi[k] = uc(rng);
    p.st[k] = std::pow(10.0, ul(rng));
  }
  return p;
}

// A casting code's sweep: cells of a mushy zone visited in order, chi and St drifting slowly.
Points coherent(const detail::TableData& t, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> phase(0, 6.283);
  const double p1 = phase(rng), p2 = phase(rng);
  const double c0 = 0.5 * (t.chi.front() + t.chi.back()), ca = 0.45 * (t.chi.back() - t.chi.front());
  const double l0 = 0.5 * (t.log10_st.front() + t.log10_st.back()), la = 0.45 * (t.log10_st.back() - t.log10_st.front());
  Points p;
  p.chi.resize(n);
  p.st.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double s = double(k) / double(n);
    p.chi[k] = c0 + ca * std::sin(6.283 * 3 * s + p1);
    p.st[k] = std::pow(10.0, l0 + la * std::sin(6.283 * 5 * s + p2));
  }
  return p;
}

// The same size and range as t, nodes evenly spaced, values from the same smooth surface.
detail::TableData uniform_like(const detail::TableData& t) {
  detail::TableData u = t;
  const std::size_t nc = t.n_chi(), ns = t.n_st();
  for (std::size_t i = 0; i < nc; ++i) u.chi[i] = t.chi.front() + (t.chi.back() - t.chi.front()) * double(i) / double(nc - 1);
  for (std::size_t j = 0; j < ns; ++j)
    u.log10_st[j] = t.log10_st.front() + (t.log10_st.back() - t.log10_st.front()) * double(j) / double(ns - 1);
  for (std::size_t j = 0; j < ns; ++j)
    for (std::size_t i = 0; i < nc; ++i) u.g[u.index(i, j)] = bench::surface(u.chi[i], u.log10_st[j]);
  return u;
}

gp_table* open(const detail::TableData& t, gp_scheme s, const std::string& tag) {
  const std::string path = "/tmp/grainpack_lookup_shipped_" + tag + ".csv";
  detail::write_table_file(path, t);
  gp_table* h = nullptr;
  char msg[256];
  if (gp_table_open_file(path.c_str(), s, GP_RANGE_ERROR, &h, msg, sizeof msg) != GP_OK) {
    std::fprintf(stderr, "%s\n", msg);
    std::exit(1);
  }
  return h;
}

template <class F>
double best_ns(const std::vector<Points>& sets, F&& pass) {
  double best = 1e300;
  for (const Points& p : sets) {
    const auto t0 = Clock::now();
    pass(p);
    best = std::min(best, std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / double(p.chi.size()));
  }
  return best;
}

double sink = 0;

void row(const char* table, const char* points, const char* scheme, gp_table* h, const std::vector<Points>& sets) {
  const std::size_t n = sets.front().chi.size();
  std::vector<double> g(n), d1(n), d2(n);
  double r[4];
  int k = 0;
  for (bool derivs : {false, true}) {
    r[k++] = best_ns(sets, [&](const Points& p) {
      for (std::size_t i = 0; i < n; ++i)
        gp_packing_fraction(h, 1, &p.chi[i], &p.st[i], &g[i], derivs ? &d1[i] : nullptr, derivs ? &d2[i] : nullptr);
      sink += g[n / 2];
    });
    r[k++] = best_ns(sets, [&](const Points& p) {
      gp_packing_fraction(h, n, p.chi.data(), p.st.data(), g.data(), derivs ? d1.data() : nullptr, derivs ? d2.data() : nullptr);
      sink += g[n / 2];
    });
  }
  std::printf("| %s | %s | %s | %.1f | %.1f | %.1f | %.1f |\n", table, points, scheme, r[0], r[1], r[2], r[3]);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  std::printf("ns a point, best of 5 passes of %zu points each\n\n", n);
  std::printf("| table | points | scheme | single | batch | single, both partials | batch, both partials |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  struct Shipped {
    const char* name;
    gp_family family;
  };
  for (const Shipped s : {Shipped{"dendritic", GP_FAMILY_DENDRITIC}, Shipped{"globular", GP_FAMILY_GLOBULAR}}) {
    gp_table* b = nullptr;
    if (gp_table_open_builtin_family(s.family, GP_SCHEME_BILINEAR, GP_RANGE_ERROR, &b) != GP_OK) return 1;
    gp_table_close(b);
    const detail::TableData shipped = detail::read_table_file(s.family == GP_FAMILY_DENDRITIC ? GRAINPACK_BUILTIN_DENDRITIC : GRAINPACK_BUILTIN_GLOBULAR);
    const detail::TableData uniform = uniform_like(shipped);
    for (const char* kind : {"fresh random", "coherent sweep"}) {
      const bool random = kind[0] == 'f';
      std::vector<Points> sets, usets;
      for (unsigned seed = 1; seed <= 5; ++seed) {
        sets.push_back(random ? fresh(shipped, n, seed) : coherent(shipped, n, seed));
        usets.push_back(random ? fresh(uniform, n, seed) : coherent(uniform, n, seed));
      }
      for (gp_scheme scheme : {GP_SCHEME_BILINEAR, GP_SCHEME_MONOTONE}) {
        const char* sn = scheme == GP_SCHEME_BILINEAR ? "bilinear" : "monotone C1";
        gp_table* h = nullptr;
        if (gp_table_open_builtin_family(s.family, scheme, GP_RANGE_ERROR, &h) != GP_OK) return 1;
        row((std::string("built-in ") + s.name).c_str(), kind, sn, h, sets);
        gp_table_close(h);
        gp_table* u = open(uniform, scheme, std::string(s.name) + sn[0]);
        row((std::string("uniform, same size as ") + s.name).c_str(), kind, sn, u, usets);
        gp_table_close(u);
      }
      const bench::GslSpline gsl(shipped);
      const double ns = best_ns(sets, [&](const Points& p) {
        double acc = 0;
        for (std::size_t i = 0; i < n; ++i) acc += gsl.eval(p.chi[i], p.st[i]);
        sink += acc;
      });
      std::printf("| built-in %s | %s | GSL gsl_spline2d bicubic | %.1f | | | |\n", s.name, kind, ns);
    }
  }
  std::printf("\n(checksum %g)\n", sink);
  return 0;
}
