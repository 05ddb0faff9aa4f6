// SPDX-License-Identifier: BSD-3-Clause
// Header-only C++ face of libgrainpack: RAII table handle and exceptions. Adds no ABI.
#ifndef GRAINPACK_GRAINPACK_HPP
#define GRAINPACK_GRAINPACK_HPP

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "grainpack/grainpack.h"

namespace grainpack {

/** Error carrying the gp_status of the failed call (and, for files, the reader's message). */
class Error : public std::runtime_error {
 public:
  explicit Error(gp_status s, const std::string& what = {})
      : std::runtime_error(what.empty() ? gp_status_string(s) : what), status_(s) {}
  /** The status code of the failed call. */
  gp_status status() const noexcept { return status_; }

 private:
  gp_status status_;
};

/** Throws Error on an error status; returns warnings (GP_WARN_CLAMPED) to the caller. */
inline gp_status check(gp_status s) {
  if (s < 0) throw Error(s);
  return s;
}

/** Value and derivatives of g at one point. */
struct Packing {
  double g = 0, dg_dchi = 0, dg_dst = 0;
  bool clamped = false;  ///< an input lay outside the table and was clamped
};

/** An immutable packing-fraction table. Copies share one handle; safe to use from many threads. */
class Table {
 public:
  /** The table compiled into the library. */
  static Table builtin(gp_scheme scheme = GP_SCHEME_MONOTONE,
                       gp_range_policy policy = GP_RANGE_ERROR) {
    gp_table* t = nullptr;
    check(gp_table_open_builtin(scheme, policy, &t));
    return Table(t);
  }
  /** The built-in DEM table of a family (GP_FAMILY_ANY: the default); throws Error with
   *  GP_ERR_UNAVAILABLE when this build has none of that family. */
  static Table builtin(gp_family family, gp_scheme scheme = GP_SCHEME_MONOTONE,
                       gp_range_policy policy = GP_RANGE_ERROR) {
    gp_table* t = nullptr;
    check(gp_table_open_builtin_family(family, scheme, policy, &t));
    return Table(t);
  }
  /** A table file; throws Error with the reader's message (file, line, reason), and with
   *  GP_ERR_FAMILY when the file is of another family than the one asked for. */
  static Table from_file(const std::string& path, gp_scheme scheme = GP_SCHEME_MONOTONE,
                         gp_range_policy policy = GP_RANGE_ERROR, gp_family family = GP_FAMILY_ANY) {
    gp_table* t = nullptr;
    char msg[512] = {0};
    const gp_status s = gp_table_open_file_family(path.c_str(), family, scheme, policy, &t, msg, sizeof msg);
    if (s < 0) throw Error(s, msg);
    return Table(t);
  }
  /** The family the table was made for. */
  gp_family family() const {
    gp_family f = GP_FAMILY_ANY;
    check(gp_table_family(get(), &f));
    return f;
  }
  /** Replica standard deviation of g at (chi, St), interpolated bilinearly (0 where the table
   *  is not replica data). */
  double packing_fraction_std(double chi, double st) const {
    double s = 0;
    check(gp_packing_fraction_std(get(), chi, st, &s, nullptr));
    return s;
  }

  /** g(chi, St) with both derivatives. */
  Packing packing(double chi, double st) const {
    Packing p;
    p.clamped = check(gp_packing_fraction(get(), 1, &chi, &st, &p.g, &p.dg_dchi, &p.dg_dst)) ==
                GP_WARN_CLAMPED;
    return p;
  }
  /** g(chi, St) only. */
  double packing_fraction(double chi, double st) const {
    double g = 0;
    check(gp_packing_fraction(get(), 1, &chi, &st, &g, nullptr, nullptr));
    return g;
  }
  /** Batch form: g for each (chi[k], st[k]). Throws if the sizes differ. */
  std::vector<double> packing_fraction(const std::vector<double>& chi,
                                       const std::vector<double>& st) const {
    if (chi.size() != st.size()) throw Error(GP_ERR_DOMAIN, "chi and st sizes differ");
    std::vector<double> g(chi.size());
    check(gp_packing_fraction(get(), chi.size(), chi.data(), st.data(), g.data(), nullptr,
                              nullptr));
    return g;
  }
  /** Provenance header of the table. */
  std::string provenance() const { return gp_table_provenance(get()); }

  const gp_table* get() const noexcept { return handle_.get(); }

 private:
  explicit Table(gp_table* t) : handle_(t, &gp_table_close) {}
  std::shared_ptr<gp_table> handle_;
};

}  // namespace grainpack

#endif  // GRAINPACK_GRAINPACK_HPP
