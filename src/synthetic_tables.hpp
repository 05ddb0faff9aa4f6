// SPDX-License-Identifier: BSD-3-Clause
// Synthetic tables for the tests and the benchmarks (internal: not installed), written with the
// library's own writer.
#ifndef GRAINPACK_SRC_SYNTHETIC_TABLES_HPP
#define GRAINPACK_SRC_SYNTHETIC_TABLES_HPP

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "table.hpp"

namespace grainpack::test {

inline std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "grainpack_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// A table on chi in [0.5, 1] (nc nodes) and log10 St in [-3, 1] (ns nodes) filled from f.
inline detail::TableData make_table(std::size_t nc, std::size_t ns,
                                    const std::function<double(double, double)>& f) {
  detail::TableData t;
  for (std::size_t i = 0; i < nc; ++i) t.chi.push_back(0.5 + 0.5 * double(i) / double(nc - 1));
  for (std::size_t j = 0; j < ns; ++j)
    t.log10_st.push_back(ns == 1 ? 0.0 : -3.0 + 4.0 * double(j) / double(ns - 1));
  t.log10_st_lo = -3;
  t.log10_st_hi = 1;
  for (std::size_t j = 0; j < ns; ++j)
    for (std::size_t i = 0; i < nc; ++i) {
      t.g.push_back(f(t.chi[i], t.log10_st[j]));
      t.g_std.push_back(0.01);
      t.n_runs.push_back(10);
    }
  t.meta = {{"source", "synthetic test table"}};
  return t;
}

// A smooth, monotone surface resembling DEM data: Eq. (11) plus a weak St rise.
inline double smooth_surface(double chi, double lst) {
  const double x = 1 - chi;
  return 0.616 + 0.084 * x - 1.340 * x * x + 0.03 * std::tanh(0.5 * (lst + 1.0));
}

}  // namespace grainpack::test

#endif  // GRAINPACK_SRC_SYNTHETIC_TABLES_HPP
