// SPDX-License-Identifier: BSD-3-Clause
// The lookup loop behind gp_packing_fraction: four points per step in vector lanes, the same
// arithmetic for a single point, compiled for AVX2 and for baseline x86-64 (picked at load).
#ifndef GRAINPACK_SRC_LOOKUP_HPP
#define GRAINPACK_SRC_LOOKUP_HPP

#include <cstddef>

#include "fastmath.hpp"
#include "interp.hpp"

namespace grainpack::detail {

struct LookupPlan;
// The loop for a few points (a solver's single lookup), picked once per table.
using SinglePoint = void (*)(const LookupPlan&, std::size_t, const double*, const double*, double*, double*, double*);
SinglePoint single_point_function(bool monotone, bool has_st_axis, bool derivs);

struct LookupPlan {
  const Interpolator* ip;
  AxisView chi_axis, st_axis;
  double chi_lo, chi_hi, lst_lo, lst_hi, st_lo, st_hi;
  bool monotone, has_st_axis;
  double n_chi_cells, record_size;  // cells along chi; doubles per cell record
  SinglePoint few, few_with_derivs;
};

// Bit patterns of the table's bounds, for scan_inputs.
struct InputBounds {
  std::int64_t chi_lo_bits, chi_hi_bits, st_lo_bits, st_hi_bits;
};
// Whether any point is outside the physical domain (chi in (0, 1], St in (0, inf), not NaN) and
// whether any is outside the table, without a branch or a floating-point compare per point.
void scan_inputs(const InputBounds& b, std::size_t n, const double* chi, const double* st, bool& any_bad,
                 bool& any_out);
// The checks on the bit patterns c of chi and s of St: one point (int64, bool flags) or four
// (vector lanes, mask flags).
template <class I, class M>
inline void scan_bits(const InputBounds& b, I c, I s, M& bad, M& out) {
  bad |= (c <= 0) | (c > kBitsOne) | (s <= 0) | (s >= kBitsInf);
  out |= (c < b.chi_lo_bits) | (c > b.chi_hi_bits) | (s < b.st_lo_bits) | (s > b.st_hi_bits);
}
// One point, inline (a single lookup should not pay a call for it).
inline void scan_point(const InputBounds& b, double chi, double st, bool& any_bad, bool& any_out) {
  scan_bits(b, bits_of(chi), bits_of(st), any_bad, any_out);
}

// g (and, where the pointers are not null, dg/dchi and dg/dSt) at n points already checked by
// the caller. Outside the table the point is clamped and the clamped partial is 0.
void lookup(const LookupPlan& plan, std::size_t n, const double* chi, const double* st, double* g,
            double* dg_dchi, double* dg_dst);

}  // namespace grainpack::detail

#endif  // GRAINPACK_SRC_LOOKUP_HPP
