// SPDX-License-Identifier: BSD-3-Clause
// Built with -ffp-contract=off: the AVX2 and baseline clones round alike, so a result does not
// depend on the CPU that computed it, nor on whether it came from a batch or a single call.
#include "lookup.hpp"

#include <algorithm>
#include <cstdint>

namespace grainpack::detail {
namespace {

// A block of points goes through four passes. The first finds each point's log10 table entry,
// the second clamps every point (log10 St) and, on a non-uniform axis, writes its bin's record
// offset to memory, the third locates every point from those records and writes the cell record
// offsets, the fourth reads them back as plain loads and interpolates. Handing offsets over
// through memory instead of extracting them lane by lane from vector registers is what makes
// the table reads cheap.
constexpr std::size_t kBlock = 64;

template <std::size_t kSize>
struct Block {
  alignas(32) double t[kSize], u[kSize], chi[kSize], lst[kSize];
  alignas(32) std::int64_t rec[kSize], log_entry[kSize], bin_chi[kSize], bin_st[kSize];
};

// Pass 0: where each point's log10 table entry is.
template <class V, class B>
GP_LANE void find_log_entries(const double* st, B& b, std::size_t k) {
  Lanes<V>::store_i(b.log_entry + k, log10_index(Lanes<V>::load(st)));
}

// Pass 1: the inputs clamped to the table (log10 St), and their bins on non-uniform axes.
template <class V, bool kSt, class B>
GP_LANE void clamp_points(const LookupPlan& p, const double* chi, const double* st, B& b, std::size_t k) {
  using L = Lanes<V>;
  const V c_in = L::load(chi);
  V c = select(c_in < p.chi_lo, L::splat(p.chi_lo), c_in);
  c = select(c > p.chi_hi, L::splat(p.chi_hi), c);
  L::store(b.chi + k, c);
  if constexpr (L::kWidth > 1)  // (one lane finds its bin in locate())
    L::store_i(b.bin_chi + k, uses_bin_records<V>(p.chi_axis) ? bin_offset(p.chi_axis, c) : L::splat_i(0));
  if constexpr (kSt) {
    const V s_in = L::load(st);
    V inv_c, log10_c;
    L::gather2(log10_table().entry[0], b.log_entry + k, inv_c, log10_c);
    V lst = log10_finish(s_in, inv_c, log10_c);
    lst = select(lst < p.lst_lo, L::splat(p.lst_lo), lst);
    lst = select(lst > p.lst_hi, L::splat(p.lst_hi), lst);
    L::store(b.lst + k, lst);
    if constexpr (L::kWidth > 1)
      L::store_i(b.bin_st + k, uses_bin_records<V>(p.st_axis) ? bin_offset(p.st_axis, lst) : L::splat_i(0));
  }
}

// Pass 2: cells and local coordinates, and the cell record offsets.
template <class V, bool kSt, class B>
GP_LANE void locate_points(const LookupPlan& p, B& b, std::size_t k) {
  using L = Lanes<V>;
  const V c = L::load(b.chi + k);
  V i, t, j = c - c, u = j;
  locate(p.chi_axis, c, b.bin_chi + k, i, t);
  if constexpr (kSt) locate(p.st_axis, L::load(b.lst + k), b.bin_st + k, j, u);
  L::store(b.t + k, t);
  L::store(b.u + k, u);
  L::store_i(b.rec + k, L::index_of((j * p.n_chi_cells + i) * p.record_size));
}

template <class V, bool kMono, bool kSt, bool kDerivs, class B>
GP_LANE void interpolate_points(const LookupPlan& p, const double* chi, const double* st, const B& b,
                                std::size_t k, double* g, double* dg_dchi, double* dg_dst) {
  using L = Lanes<V>;
  const V t = L::load(b.t + k), u = L::load(b.u + k);
  const LaneEval<V> e = kMono ? bicubic<V, kSt, kDerivs>(p.ip->cells(), b.rec + k, t, u)
                               : bilinear<V, kSt, kDerivs>(p.ip->cells(), b.rec + k, t, u);
  L::store(g, e.g);
  if constexpr (kDerivs) {
    const V c_in = L::load(chi), zero = t - t;
    L::store(dg_dchi, select((c_in >= p.chi_lo) & (c_in <= p.chi_hi), e.dg_dchi, zero));
    if constexpr (kSt) {
      constexpr double kInvLn10 = 0.43429448190325182765;
      const V s_in = L::load(st), one = zero + 1.0;
      // Out of range the partial is 0; divide by 1 there, so that a subnormal St (whose
      // reciprocal overflows) raises no FE_OVERFLOW in the discarded lanes.
      const auto in = (s_in >= p.st_lo) & (s_in <= p.st_hi);
      L::store(dg_dst, select(in, e.dg_dlst * kInvLn10 / select(in, s_in, one), zero));
    } else {
      L::store(dg_dst, zero);
    }
  }
}

template <class V, bool kMono, bool kSt, bool kDerivs, std::size_t kSize = kBlock>
GP_LANE void run(const LookupPlan& p, std::size_t n, const double* chi, const double* st, double* g,
                 double* dg_dchi, double* dg_dst) {
  constexpr std::size_t w = Lanes<V>::kWidth;
  Block<kSize> b;
  double sink_chi[kSize], sink_st[kSize];  // where an unwanted partial goes
  for (std::size_t k0 = 0; k0 < n; k0 += kSize) {
    const std::size_t m = std::min(kSize, n - k0);
    if constexpr (kSt)
      for (std::size_t k = 0; k < m; k += w) find_log_entries<V>(st + k0 + k, b, k);
    for (std::size_t k = 0; k < m; k += w) clamp_points<V, kSt>(p, chi + k0 + k, st + k0 + k, b, k);
    for (std::size_t k = 0; k < m; k += w) locate_points<V, kSt>(p, b, k);
    for (std::size_t k = 0; k < m; k += w)
      interpolate_points<V, kMono, kSt, kDerivs>(p, chi + k0 + k, st + k0 + k, b, k, g + k0 + k,
                                                 dg_dchi ? dg_dchi + k0 + k : sink_chi + k,
                                                 dg_dst ? dg_dst + k0 + k : sink_st + k);
  }
}

// n multiple of four in vector lanes, the rest one point at a time.
template <bool kMono, bool kSt, bool kDerivs>
GP_LANE void loop(const LookupPlan& p, std::size_t n, const double* chi, const double* st, double* g,
                  double* dg_dchi, double* dg_dst) {
  const std::size_t n4 = n & ~std::size_t{3};
  run<v4d, kMono, kSt, kDerivs>(p, n4, chi, st, g, dg_dchi, dg_dst);
  if (n4 < n)
    run<double, kMono, kSt, kDerivs>(p, n - n4, chi + n4, st + n4, g + n4, dg_dchi ? dg_dchi + n4 : nullptr,
                                     dg_dst ? dg_dst + n4 : nullptr);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(GRAINPACK_NO_CPU_DISPATCH)
#define GRAINPACK_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define GRAINPACK_CLONES
#endif

// Which of the eight instantiations (scheme, St axis, partials) serves a call.
int variant(bool monotone, bool has_st_axis, bool derivs) {
  return (monotone ? 4 : 0) | (has_st_axis ? 2 : 0) | (derivs ? 1 : 0);
}

GRAINPACK_CLONES
void dispatch(const LookupPlan& p, std::size_t n, const double* chi, const double* st, double* g,
              double* dg_dchi, double* dg_dst) {
  switch (variant(p.monotone, p.has_st_axis, dg_dchi || dg_dst)) {
    case 0: return loop<false, false, false>(p, n, chi, st, g, dg_dchi, dg_dst);
    case 1: return loop<false, false, true>(p, n, chi, st, g, dg_dchi, dg_dst);
    case 2: return loop<false, true, false>(p, n, chi, st, g, dg_dchi, dg_dst);
    case 3: return loop<false, true, true>(p, n, chi, st, g, dg_dchi, dg_dst);
    case 4: return loop<true, false, false>(p, n, chi, st, g, dg_dchi, dg_dst);
    case 5: return loop<true, false, true>(p, n, chi, st, g, dg_dchi, dg_dst);
    case 6: return loop<true, true, false>(p, n, chi, st, g, dg_dchi, dg_dst);
    default: return loop<true, true, true>(p, n, chi, st, g, dg_dchi, dg_dst);
  }
}

// A few points (a solver's single lookup): one at a time, in a small function of its own.
template <bool kMono, bool kSt, bool kDerivs>
void few(const LookupPlan& p, std::size_t n, const double* chi, const double* st, double* g, double* dg_dchi,
         double* dg_dst) {
  run<double, kMono, kSt, kDerivs, 1>(p, n, chi, st, g, dg_dchi, dg_dst);
}

// Bit-pattern range checks (see fastmath.hpp), four points per step.
GRAINPACK_CLONES
void scan(const InputBounds& b, std::size_t n, const double* chi, const double* st, bool& any_bad, bool& any_out) {
  v4i bad = {0, 0, 0, 0}, out = bad;
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    scan_bits(b, Lanes<v4d>::bits(Lanes<v4d>::load(chi + k)), Lanes<v4d>::bits(Lanes<v4d>::load(st + k)), bad, out);
  }
  any_bad = (bad[0] | bad[1] | bad[2] | bad[3]) != 0;
  any_out = (out[0] | out[1] | out[2] | out[3]) != 0;
  for (; k < n; ++k) scan_point(b, chi[k], st[k], any_bad, any_out);
}

}  // namespace

void scan_inputs(const InputBounds& b, std::size_t n, const double* chi, const double* st, bool& any_bad,
                 bool& any_out) {
  scan(b, n, chi, st, any_bad, any_out);
}

SinglePoint single_point_function(bool monotone, bool has_st_axis, bool derivs) {
  static constexpr SinglePoint table[8] = {few<false, false, false>, few<false, false, true>, few<false, true, false>,
                                           few<false, true, true>,   few<true, false, false>,  few<true, false, true>,
                                           few<true, true, false>,   few<true, true, true>};
  return table[variant(monotone, has_st_axis, derivs)];
}

void lookup(const LookupPlan& plan, std::size_t n, const double* chi, const double* st, double* g,
            double* dg_dchi, double* dg_dst) {
  if (n >= 4) return dispatch(plan, n, chi, st, g, dg_dchi, dg_dst);
  (dg_dchi || dg_dst ? plan.few_with_derivs : plan.few)(plan, n, chi, st, g, dg_dchi, dg_dst);
}

}  // namespace grainpack::detail
