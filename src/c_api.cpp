// SPDX-License-Identifier: BSD-3-Clause
// The C API: the only extern "C" code. No exception crosses this boundary.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <new>
#include <numbers>
#include <string>

#include "builtin_table.hpp"
#include "errors.hpp"
#include "fastmath.hpp"
#include "geometry.hpp"
#include "grainpack/grainpack.h"
#include "hydro.hpp"
#include "interp.hpp"
#include "lookup.hpp"
#include "table.hpp"

namespace gd = grainpack::detail;

struct gp_table {
  gp_table(gd::TableData d, gd::Interpolator::Scheme s, gp_range_policy p)
      : data(std::move(d)), interp(data, s), policy(p), provenance(data.provenance()) {
    chi_lo = data.chi.front();
    chi_hi = data.chi.back();
    lst_lo = data.log10_st_lo;
    lst_hi = data.log10_st_hi;
    st_lo = std::pow(10.0, lst_lo);
    st_hi = std::pow(10.0, lst_hi);
    bounds = {gd::bits_of(chi_lo), gd::bits_of(chi_hi), gd::bits_of(st_lo), gd::bits_of(st_hi)};
    plan = {&interp, interp.chi_view(), interp.st_view(), chi_lo, chi_hi, lst_lo, lst_hi, st_lo, st_hi,
            interp.scheme() == gd::Interpolator::Scheme::kMonotone, data.n_st() > 1,
            static_cast<double>(data.n_chi() - 1), static_cast<double>(interp.record_size()), nullptr, nullptr};
    plan.few = gd::single_point_function(plan.monotone, plan.has_st_axis, false);
    plan.few_with_derivs = gd::single_point_function(plan.monotone, plan.has_st_axis, true);
  }
  gd::TableData data;
  gd::Interpolator interp;
  gp_range_policy policy;
  std::string provenance;
  double chi_lo, chi_hi, lst_lo, lst_hi, st_lo, st_hi;
  gd::InputBounds bounds;
  gd::LookupPlan plan;
};

namespace {

gp_status status_from_current_exception() noexcept {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    return GP_ERR_ALLOC;
  } catch (const gd::DomainError&) {
    return GP_ERR_DOMAIN;
  } catch (const gd::NoSolutionError&) {
    return GP_ERR_NO_SOLUTION;
  } catch (const gd::VersionError&) {
    return GP_ERR_VERSION;
  } catch (const gd::FormatError&) {
    return GP_ERR_FORMAT;
  } catch (const gd::IoError&) {
    return GP_ERR_IO;
  } catch (...) {
    return GP_ERR_INTERNAL;
  }
}

void copy_message(char* dst, size_t len, const char* msg) {
  if (!dst || len == 0) return;
  std::strncpy(dst, msg, len - 1);
  dst[len - 1] = '\0';
}

// Checks a batch on the bit patterns (see fastmath.hpp): no branch per point and no FP compare.
// Physical domain: chi in (0, 1], St in (0, inf). Table: chi, St within the axes.
gp_status check_batch(const gp_table& t, size_t n, const double* chi, const double* st,
                      size_t* first_bad) {
  bool any_bad = false, any_out = false;
  if (n >= 8) gd::scan_inputs(t.bounds, n, chi, st, any_bad, any_out);
  else
    for (size_t k = 0; k < n; ++k) gd::scan_point(t.bounds, chi[k], st[k], any_bad, any_out);
  const bool error = any_bad || (any_out && t.policy == GP_RANGE_ERROR);
  if (first_bad) {  // slow path only when asked: find the first offending index
    *first_bad = n;
    if (any_bad || any_out)
      for (size_t k = 0; k < n; ++k) {
        bool bad = false, out = false;
        gd::scan_point(t.bounds, chi[k], st[k], bad, out);
        // The reason for the status: a bad point, else a point outside the table.
        if (bad || (out && (t.policy == GP_RANGE_ERROR || !error))) {
          *first_bad = k;
          break;
        }
      }
  }
  if (error) return GP_ERR_DOMAIN;
  return any_out ? GP_WARN_CLAMPED : GP_OK;
}

// The enums span every int (grainpack.h), so any integer a caller passes is a valid value to
// test here: the integer is checked before it is used as a scheme or policy.
bool scheme_from(gp_scheme s, gd::Interpolator::Scheme& out) {
  const int v = static_cast<int>(s);
  if (v == GP_SCHEME_BILINEAR) out = gd::Interpolator::Scheme::kBilinear;
  else if (v == GP_SCHEME_MONOTONE) out = gd::Interpolator::Scheme::kMonotone;
  else return false;
  return true;
}

bool policy_ok(gp_range_policy p) {
  const int v = static_cast<int>(p);
  return v == GP_RANGE_ERROR || v == GP_RANGE_CLAMP;
}

bool family_from(gp_family f, gd::Family& out) {
  const int v = static_cast<int>(f);
  if (v == GP_FAMILY_ANY) out = gd::Family::any;
  else if (v == GP_FAMILY_DENDRITIC) out = gd::Family::dendritic;
  else if (v == GP_FAMILY_GLOBULAR) out = gd::Family::globular;
  else return false;
  return true;
}

template <class F>
gp_status guarded(F&& f) noexcept {
  try {
    return f();
  } catch (...) {
    return status_from_current_exception();
  }
}

void put(double* p, double v) {
  if (p) *p = v;
}

void put_shape(const gd::ShapeParams& s, double* psi, double* chi, double* eta) {
  put(psi, s.psi);
  put(chi, s.chi);
  put(eta, s.eta);
}

}  // namespace

extern "C" {

const char* gp_status_string(gp_status s) {
  switch (s) {
    case GP_OK: return "success";
    case GP_WARN_CLAMPED: return "warning: input outside the table was clamped to its edge";
    case GP_ERR_NULL_ARG: return "error: a required pointer argument is NULL";
    case GP_ERR_DOMAIN: return "error: input is NaN, infinite or outside its valid domain";
    case GP_ERR_IO: return "error: file could not be read or written";
    case GP_ERR_FORMAT: return "error: malformed table file";
    case GP_ERR_VERSION: return "error: unsupported table format version";
    case GP_ERR_ALLOC: return "error: out of memory";
    case GP_ERR_NO_SOLUTION: return "error: no solution exists for this input";
    case GP_ERR_UNAVAILABLE: return "error: this build has no built-in table of that family";
    case GP_ERR_FAMILY: return "error: the table is of another grain family";
    case GP_ERR_INTERNAL: return "error: internal error (a bug in libgrainpack)";
  }
  return "error: unknown status code";
}

void gp_version(int* major, int* minor, int* patch) {
  if (major) *major = GP_VERSION_MAJOR;
  if (minor) *minor = GP_VERSION_MINOR;
  if (patch) *patch = GP_VERSION_PATCH;
}

gp_status gp_dendrite_shape(double theta_rad, double* psi, double* chi, double* eta) {
  return guarded([&] {
    put_shape(gd::dendrite_shape(theta_rad), psi, chi, eta);
    return GP_OK;
  });
}

gp_status gp_globular_shape(double xi, double* psi, double* chi, double* eta) {
  return guarded([&] {
    put_shape(gd::globular_shape(xi), psi, chi, eta);
    return GP_OK;
  });
}

gp_status gp_spheroid_shape(double aspect, double* psi, double* chi, double* eta) {
  return guarded([&] {
    put_shape(gd::spheroid_shape(aspect), psi, chi, eta);
    return GP_OK;
  });
}

gp_status gp_dendrite_theta_from_chi(double chi, double* theta_rad) {
  if (!theta_rad) return GP_ERR_NULL_ARG;
  return guarded([&] {
    *theta_rad = gd::dendrite_theta_from_chi(chi);
    return GP_OK;
  });
}

gp_status gp_globular_xi_from_chi(double chi, double* xi) {
  if (!xi) return GP_ERR_NULL_ARG;
  return guarded([&] {
    *xi = gd::globular_xi_from_chi(chi);
    return GP_OK;
  });
}

gp_status gp_stokes_number(double rho_s, double d, double v_sed, double mu, double* st) {
  if (!st) return GP_ERR_NULL_ARG;
  return guarded([&] {
    *st = gd::stokes_number(rho_s, d, v_sed, mu);
    return GP_OK;
  });
}

gp_status gp_drag_coefficient(double re, double* c_d) {
  if (!c_d) return GP_ERR_NULL_ARG;
  return guarded([&] {
    *c_d = gd::drag_coefficient(re);
    return GP_OK;
  });
}

gp_status gp_settling_velocity(double rho_s, double rho_f, double mu_f, double d, double g,
                               double* v_sed, double* re) {
  if (!v_sed) return GP_ERR_NULL_ARG;
  return guarded([&] {
    const gd::Settling s = gd::settling_velocity(rho_s, rho_f, mu_f, d, g);
    *v_sed = s.v;
    put(re, s.re);
    return GP_OK;
  });
}

gp_status gp_free_fall_velocity(double g, double h, double* v) {
  if (!v) return GP_ERR_NULL_ARG;
  return guarded([&] {
    *v = gd::free_fall_velocity(g, h);
    return GP_OK;
  });
}

gp_status gp_stokes_number_settling(double rho_s, double rho_l, double mu_l, double d, double g,
                                    double* st, double* v_sed) {
  if (!st) return GP_ERR_NULL_ARG;
  return guarded([&] {
    const gd::Settling s = gd::settling_velocity(rho_s, rho_l, mu_l, d, g);
    *st = gd::stokes_number(rho_s, d, s.v, mu_l);
    put(v_sed, s.v);
    return GP_OK;
  });
}

gp_status gp_correlation_eq11(double chi, double* g, double* dg_dchi) {
  // Eq. (11) is negative below chi = 0.3076; reject where it makes no physical sense.
  if (!std::isfinite(chi) || !(chi > 0.31) || chi > 1.0) return GP_ERR_DOMAIN;
  const double x = 1.0 - chi;
  put(g, 0.616 + 0.084 * x - 1.340 * x * x);
  put(dg_dchi, -0.084 + 2.0 * 1.340 * x);
  return GP_OK;
}

gp_status gp_table_open_builtin_family(gp_family family, gp_scheme scheme, gp_range_policy policy, gp_table** out) {
  if (!out) return GP_ERR_NULL_ARG;
  gd::Interpolator::Scheme s;
  gd::Family f;
  if (!scheme_from(scheme, s) || !policy_ok(policy) || !family_from(family, f)) return GP_ERR_DOMAIN;
  const std::string_view text = gd::builtin_table_text(f);
  if (text.empty()) return GP_ERR_UNAVAILABLE;
  return guarded([&] {
    auto data = gd::parse_table(text, std::string(gd::builtin_table_name(f)));
    *out = new gp_table(std::move(data), s, policy);
    return GP_OK;
  });
}

gp_status gp_table_open_builtin(gp_scheme scheme, gp_range_policy policy, gp_table** out) {
  return gp_table_open_builtin_family(GP_FAMILY_ANY, scheme, policy, out);
}

gp_status gp_table_open_file_family(const char* path, gp_family family, gp_scheme scheme, gp_range_policy policy,
                                    gp_table** out, char* errmsg, size_t errmsg_len) {
  if (!path || !out) {
    copy_message(errmsg, errmsg_len, "gp_table_open_file: path and out must not be NULL");
    return GP_ERR_NULL_ARG;
  }
  gd::Interpolator::Scheme s;
  gd::Family f;
  if (!scheme_from(scheme, s) || !policy_ok(policy) || !family_from(family, f)) {
    copy_message(errmsg, errmsg_len, "gp_table_open_file: unknown scheme, range policy or family");
    return GP_ERR_DOMAIN;
  }
  try {
    gd::TableData data = gd::read_table_file(path);
    if (f != gd::Family::any && data.family != f) {
      const std::string why = std::string(path) + ": table of family " + gd::family_name(data.family) + ", not " + gd::family_name(f);
      copy_message(errmsg, errmsg_len, why.c_str());
      return GP_ERR_FAMILY;
    }
    *out = new gp_table(std::move(data), s, policy);
    copy_message(errmsg, errmsg_len, "");
    return GP_OK;
  } catch (const std::exception& e) {
    copy_message(errmsg, errmsg_len, e.what());
    return status_from_current_exception();
  } catch (...) {
    return GP_ERR_INTERNAL;
  }
}

gp_status gp_table_open_file(const char* path, gp_scheme scheme, gp_range_policy policy, gp_table** out,
                             char* errmsg, size_t errmsg_len) {
  return gp_table_open_file_family(path, GP_FAMILY_ANY, scheme, policy, out, errmsg, errmsg_len);
}

const char* gp_family_name(gp_family family) {
  gd::Family f = gd::Family::any;
  return family_from(family, f) ? gd::family_name(f) : nullptr;
}

gp_status gp_family_from_name(const char* name, gp_family* family) {
  if (!name || !family) return GP_ERR_NULL_ARG;
  gd::Family f = gd::Family::any;
  if (!gd::family_from_name(name, f)) return GP_ERR_DOMAIN;
  *family = static_cast<gp_family>(static_cast<int>(f));
  return GP_OK;
}

gp_status gp_table_family(const gp_table* t, gp_family* family) {
  if (!t || !family) return GP_ERR_NULL_ARG;
  *family = static_cast<gp_family>(static_cast<int>(t->data.family));
  return GP_OK;
}

void gp_table_close(gp_table* t) { delete t; }

gp_status gp_check_inputs(const gp_table* t, size_t n, const double* chi, const double* st,
                          size_t* first_bad) {
  if (!t || (n > 0 && (!chi || !st))) return GP_ERR_NULL_ARG;
  return check_batch(*t, n, chi, st, first_bad);
}

gp_status gp_describe_inputs(const gp_table* t, size_t n, const double* chi, const double* st, char* msg,
                             size_t msg_len) {
  if (!t || (n > 0 && (!chi || !st)) || (!msg && msg_len > 0)) return GP_ERR_NULL_ARG;
  size_t k = n;
  const gp_status status = check_batch(*t, n, chi, st, &k);
  char out[400];
  const double c = k < n ? chi[k] : 0, s = k < n ? st[k] : 0;
  char range[160];
  std::snprintf(range, sizeof range, "the table's range (chi %.6g to %.6g, St %.6g to %.6g)", t->chi_lo, t->chi_hi, t->st_lo, t->st_hi);
  if (k >= n)
    std::snprintf(out, sizeof out, "all %zu points lie inside the table", n);
  else if (!(c > 0 && c <= 1))
    std::snprintf(out, sizeof out, "point %zu: chi = %.16g is outside the physical domain (0, 1]", k, c);
  else if (!(s > 0) || !std::isfinite(s))
    std::snprintf(out, sizeof out, "point %zu: St = %.16g is not a positive finite number", k, s);
  else if (c < t->chi_lo || c > t->chi_hi)
    std::snprintf(out, sizeof out, "point %zu: chi = %.16g is %s %s", k, c, c < t->chi_lo ? "below" : "above", range);
  else
    std::snprintf(out, sizeof out, "point %zu: St = %.16g is %s %s", k, s, s < t->st_lo ? "below" : "above", range);
  if (msg_len > 0) {
    std::strncpy(msg, out, msg_len - 1);
    msg[msg_len - 1] = '\0';
  }
  return status;
}

gp_status gp_packing_fraction(const gp_table* t, size_t n, const double* chi, const double* st,
                              double* g, double* dg_dchi, double* dg_dst) {
  if (!t || (n > 0 && (!chi || !st || !g))) return GP_ERR_NULL_ARG;
  const gp_status status = check_batch(*t, n, chi, st, nullptr);
  if (status < 0) return status;
  gd::lookup(t->plan, n, chi, st, g, dg_dchi, dg_dst);
  return status;
}

gp_status gp_packing_fraction_std(const gp_table* t, double chi, double st, double* g_std,
                                  int* min_runs) {
  if (!t || !g_std) return GP_ERR_NULL_ARG;
  const gp_status status = check_batch(*t, 1, &chi, &st, nullptr);
  if (status < 0) return status;
  const gd::TableData& d = t->data;
  std::size_t i, j = 0;
  double u = 0, w = 0;
  t->interp.chi_axis().locate(std::clamp(chi, t->chi_lo, t->chi_hi), i, u);
  const bool st_axis = d.n_st() > 1;
  if (st_axis) t->interp.st_axis().locate(std::clamp(std::log10(st), t->lst_lo, t->lst_hi), j, w);
  const std::size_t j1 = st_axis ? j + 1 : j;
  auto at = [&](std::size_t ii, std::size_t jj) { return d.g_std[d.index(ii, jj)]; };
  *g_std = (1 - w) * ((1 - u) * at(i, j) + u * at(i + 1, j)) +
           w * ((1 - u) * at(i, j1) + u * at(i + 1, j1));
  if (min_runs) {
    int m = d.n_runs[d.index(i, j)];
    for (auto k : {d.index(i + 1, j), d.index(i, j1), d.index(i + 1, j1)})
      m = std::min(m, d.n_runs[k]);
    *min_runs = m;
  }
  return status;
}

gp_status gp_table_range(const gp_table* t, double* chi_min, double* chi_max, double* st_min,
                         double* st_max) {
  if (!t) return GP_ERR_NULL_ARG;
  put(chi_min, t->chi_lo);
  put(chi_max, t->chi_hi);
  put(st_min, t->st_lo);
  put(st_max, t->st_hi);
  return GP_OK;
}

gp_status gp_table_size(const gp_table* t, size_t* n_chi, size_t* n_st) {
  if (!t) return GP_ERR_NULL_ARG;
  if (n_chi) *n_chi = t->data.n_chi();
  if (n_st) *n_st = t->data.n_st();
  return GP_OK;
}

const char* gp_table_provenance(const gp_table* t) { return t ? t->provenance.c_str() : nullptr; }

}  // extern "C"
