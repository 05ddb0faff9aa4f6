// SPDX-License-Identifier: BSD-3-Clause
// The smooth reference surface and grids shared by the lookup benchmark and the error study.
#ifndef GRAINPACK_BENCH_BENCH_COMMON_HPP
#define GRAINPACK_BENCH_BENCH_COMMON_HPP

#include <gsl/gsl_interp2d.h>
#include <gsl/gsl_spline2d.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "table.hpp"
#include "synthetic_tables.hpp"

namespace grainpack::bench {

// Smooth, curved in both directions, range like real packing fractions.
inline double surface(double chi, double lst) {
  const double x = 1 - chi;
  return 0.616 + 0.084 * x - 1.340 * x * x + 0.03 * std::tanh(0.6 * (lst + 1.0)) +
         0.01 * chi * std::sin(1.3 * lst);
}

// The surface on a uniform nc x ns grid over chi in [0.5, 1], log10 St in [-3, 1].
inline detail::TableData grid(std::size_t nc, std::size_t ns) { return test::make_table(nc, ns, surface); }

// GSL bicubic spline on the same grid (x = chi, y = log10 St), as a reference competitor.
struct GslSpline {
  gsl_spline2d* s = nullptr;
  gsl_interp_accel* xa = gsl_interp_accel_alloc();
  gsl_interp_accel* ya = gsl_interp_accel_alloc();
  explicit GslSpline(const detail::TableData& t) {
    s = gsl_spline2d_alloc(gsl_interp2d_bicubic, t.n_chi(), t.n_st());
    std::vector<double> z(t.n_chi() * t.n_st());
    for (std::size_t j = 0; j < t.n_st(); ++j)
      for (std::size_t i = 0; i < t.n_chi(); ++i) z[j * t.n_chi() + i] = t.g[t.index(i, j)];
    gsl_spline2d_init(s, t.chi.data(), t.log10_st.data(), z.data(), t.n_chi(), t.n_st());
  }
  ~GslSpline() {
    gsl_spline2d_free(s);
    gsl_interp_accel_free(xa);
    gsl_interp_accel_free(ya);
  }
  GslSpline(const GslSpline&) = delete;
  GslSpline& operator=(const GslSpline&) = delete;
  // GSL takes log10 St; the library takes St, so GSL is charged one log10 per call too.
  double eval(double chi, double st) const {
    return gsl_spline2d_eval(s, chi, std::log10(st), xa, ya);
  }
};

struct Points {
  std::vector<double> chi, st;
};
inline Points random_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uc(0.5, 1.0), ul(-3.0, 1.0);
  Points p;
  for (std::size_t k = 0; k < n; ++k) {
    p.chi.push_back(uc(rng));
    p.st.push_back(std::pow(10.0, ul(rng)));
  }
  return p;
}

}  // namespace grainpack::bench

#endif  // GRAINPACK_BENCH_BENCH_COMMON_HPP
