// SPDX-License-Identifier: BSD-3-Clause
// Interpolation of g on the (chi, log10 St) grid: bilinear and monotone piecewise cubic.
#ifndef GRAINPACK_SRC_INTERP_HPP
#define GRAINPACK_SRC_INTERP_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lanes.hpp"
#include "table.hpp"

namespace grainpack::detail {

// One axis: its nodes, and for the lookup kernels an O(1) cell location on any node spacing:
// uniform axes by one multiply; others through a uniform grid of bins, each holding the cell
// its left edge lies in, narrow enough that the point's cell is the bin's or one of the next
// `corrections` (a fixed count per axis: one compare and select each, no data-dependent branch).
class Axis {
 public:
  Axis() = default;
  explicit Axis(const std::vector<double>& nodes);
  std::size_t size() const { return x_.size(); }
  double node(std::size_t i) const { return x_[i]; }
  double width(std::size_t i) const { return x_[i + 1] - x_[i]; }
  double inv_width(std::size_t i) const { return inv_w_[i]; }
  bool uniform() const { return uniform_; }
  const double* data() const { return x_.data(); }
  const std::vector<double>& bin_cells() const { return bin_cell_; }
  const std::vector<double>& bin_records() const { return bin_rec_; }
  double bin_inv_width() const { return bin_inv_w_; }
  int corrections() const { return corrections_; }
  // Cell index i in [0, n-2] and local coordinate t in [0, 1] with x = x_i + t h_i (scalar
  // code outside the kernels: the replica scatter).
  void locate(double x, std::size_t& i, double& t) const {
    const std::size_t last = x_.size() - 2;
    if (uniform_) {
      double s = (x - x_[0]) * inv_h_;
      s = std::clamp(s, 0.0, static_cast<double>(last + 1));
      i = std::min(static_cast<std::size_t>(s), last);
      t = s - static_cast<double>(i);
      return;
    }
    const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
    i = static_cast<std::size_t>(it - x_.begin()) - 1;
    t = std::clamp((x - x_[i]) * inv_w_[i], 0.0, 1.0);
  }

 private:
  std::vector<double> x_, inv_w_, bin_cell_, bin_rec_;
  double h0_ = 0, inv_h_ = 0, bin_inv_w_ = 0;
  int corrections_ = 0;
  bool uniform_ = false;
};

// Everything a lookup reads, as flat arrays of records: the kernels below load a record per
// point with contiguous reads and never branch on the table's layout.
struct AxisView {
  const double* x;          // nodes
  const double* inv_width;  // per cell
  std::int64_t n;           // nodes
  double x0, inv_h;
  bool uniform;
  const double* bin_cell;  // non-uniform axes: the cell at each bin's left edge (a whole number)
  double bin_inv_w;
  std::int64_t n_bins;
  int corrections;
  // With one node at most in a bin (bins no wider than the narrowest cell), a record of 4
  // doubles a bin: the cell coordinate S(x) = cell + t is a + b y + c max(0, y - k) there, with
  // y = x - x0 (one hinge at the node the bin holds; c = 0 where it holds none).
  const double* bin_records;
};

class Interpolator {
 public:
  enum class Scheme { kBilinear, kMonotone };
  Interpolator(const TableData& t, Scheme scheme);

  Scheme scheme() const { return scheme_; }
  const Axis& chi_axis() const { return chi_; }
  const Axis& st_axis() const { return st_; }
  std::size_t n_st() const { return ns_; }
  std::size_t n_chi() const { return nc_; }

  AxisView chi_view() const { return view(chi_, chi_iw_); }
  AxisView st_view() const { return view(st_, st_iw_); }
  // Doubles per cell record of the scheme (8 bilinear, 16 monotone).
  std::int64_t record_size() const { return scheme_ == Scheme::kMonotone ? 20 : 8; }
  // Per cell (St-major), bilinear: g00, g10, g01, g11, then the partials' pieces
  // (g10 - g00) / h_chi, twist / h_chi, (g01 - g00) / h_lst, twist / h_lst.
  // Monotone (bicubic Hermite): g00, g10, g01, g11; h_chi times dg/dchi at the four corners;
  // h_lst times dg/dlst at the four corners; h_chi h_lst times the cross partial at the four
  // corners; 1 / h_chi, 1 / h_lst, 0, 0.
  const double* cells() const { return cells_.data(); }
  // How many corners' partials the range and monotonicity limits scaled down at load.
  std::size_t limited_corners() const { return limited_corners_; }

 private:
  static AxisView view(const Axis& a, const std::vector<double>& iw);
  void build_bilinear(const TableData& t);
  void build_bicubic(const TableData& t);
  Scheme scheme_;
  Axis chi_, st_;
  std::size_t nc_, ns_;
  std::vector<double> chi_iw_, st_iw_;
  std::vector<double> cells_;
  std::size_t limited_corners_ = 0;
};

// The cell of x on an axis, as a whole number in [0, n-2] held in a double (cell indices are
// combined in double arithmetic, exact for any table that fits in memory), and the local
// coordinate t in [0, 1]. x is clamped to the axis. A t within kSnap of a node is put on it
// (the next cell's t = 0, or t = 1 at the last node): a St given as a node's value then meets
// the node exactly although log10 rounds, and so does a chi a multiply rounds off it.
constexpr double kSnap = 1e-12;

// The bin record offset of x on a non-uniform axis with one node at most a bin, for locate()
// to read in a later pass (an offset read back at once from a vector store stalls).
// x is already clamped to the axis (x >= x0, so the scaled coordinate is >= 0 exactly).
template <class V>
GP_LANE typename Lanes<V>::I bin_offset(const AxisView& a, V x) {
  using L = Lanes<V>;
  V b = floor_nonneg((x - a.x0) * a.bin_inv_w);
  b = select(b > static_cast<double>(a.n_bins - 1), L::splat(static_cast<double>(a.n_bins - 1)), b);
  return L::index_of(b * 4.0);
}

template <class V>
GP_LANE bool uses_bin_records(const AxisView& a) {
  return !a.uniform && a.corrections <= 1;
}

// bin_off: the offsets bin_offset() gave for these lanes, when uses_bin_records(a).
template <class V>
GP_LANE void locate(const AxisView& a, V x, const std::int64_t* bin_off, V& cell, V& t) {
  using L = Lanes<V>;
  const double last = static_cast<double>(a.n - 2);
  if (a.uniform) {
    V s = (x - a.x0) * a.inv_h;
    s = select(s < 0.0, L::splat(0.0), s);
    s = select(s > last + 1, L::splat(last + 1), s);
    cell = floor_nonneg(s);
    cell = select(cell > last, L::splat(last), cell);
    t = s - cell;
  } else if (a.corrections <= 1) {
    // One 32-byte record a bin: the cell coordinate is a hinge there.
    const V y = x - a.x0;
    std::int64_t own[1];  // one lane: the offset straight from x (a scalar store forwards)
    if constexpr (L::kWidth == 1) {
      own[0] = bin_offset(a, x);
      bin_off = own;
    }
    const auto r = L::gather4(a.bin_records, bin_off);
    const V hinge = y - r.x[3];
    V coord = r.x[0] + r.x[1] * y + r.x[2] * select(hinge > 0.0, hinge, L::splat(0.0));
    coord = select(coord < 0.0, L::splat(0.0), coord);  // round-off at the axis' start
    cell = floor_nonneg(coord);
    cell = select(cell > last, L::splat(last), cell);
    t = coord - cell;
  } else {
    V s = (x - a.x0) * a.bin_inv_w;
    s = select(s < 0.0, L::splat(0.0), s);
    V b = floor_nonneg(s);
    b = select(b > static_cast<double>(a.n_bins - 1), L::splat(static_cast<double>(a.n_bins - 1)), b);
    cell = L::gather(a.bin_cell, L::index_of(b));
    for (int k = 0; k < a.corrections; ++k) {
      const V next = L::gather(a.x, L::index_of(cell + 1.0));
      cell = select((x >= next) & (cell < last), cell + 1.0, cell);
    }
    const auto ic = L::index_of(cell);
    t = (x - L::gather(a.x, ic)) * L::gather(a.inv_width, ic);
    t = select(t < 0.0, L::splat(0.0), t);
    t = select(t > 1.0, L::splat(1.0), t);
  }
  const auto up = (t > 1.0 - kSnap) & (cell < last);
  cell = select(up, cell + 1.0, cell);
  t = select(up | (t < kSnap), L::splat(0.0), t);
  t = select(t > 1.0 - kSnap, L::splat(1.0), t);
}

template <class V>
struct LaneEval {
  V g, dg_dchi, dg_dlst;
};

// Bilinear, in the form that is exact at all four corners: g = (1-u) ((1-t) g00 + t g10) +
// u ((1-t) g01 + t g11).
template <class V, bool kStAxis, bool kDerivs>
GP_LANE LaneEval<V> bilinear(const double* cells, const std::int64_t* rec, V t, V u) {
  using L = Lanes<V>;
  const auto r = L::gather4(cells, rec);
  const V one = t - t + 1.0, t1 = one - t, u1 = one - u;
  LaneEval<V> e{};
  const V lo = t1 * r.x[0] + t * r.x[1];
  e.g = kStAxis ? u1 * lo + u * (t1 * r.x[2] + t * r.x[3]) : lo;
  if constexpr (kDerivs) {
    const auto p = L::gather4(cells + 4, rec);
    e.dg_dchi = kStAxis ? p.x[0] + u * p.x[1] : p.x[0];
    e.dg_dlst = kStAxis ? p.x[2] + t * p.x[3] : t - t;
  }
  return e;
}

// The cubic Hermite basis on [0, 1]: values (H0, H1) and unit slopes (G0, G1) at the ends, each
// exactly 0 or 1 at t = 0 and t = 1 (small-integer coefficients), so nodes come out exactly.
template <class V>
struct Hermite {
  V h0, h1, g0, g1;
};
template <class V>
GP_LANE Hermite<V> hermite(V t) {
  const V s = 1.0 - t, t2 = t * t, s2 = s * s;
  return {s2 * (1.0 + 2.0 * t), t2 * (3.0 - 2.0 * t), t * s2, t2 * (t - 1.0)};
}
template <class V>
GP_LANE Hermite<V> hermite_slope(V t) {  // d/dt of the basis
  const V s = 1.0 - t;
  return {6.0 * t * (t - 1.0), 6.0 * t * s, s * (1.0 - 3.0 * t), t * (3.0 * t - 2.0)};
}

// Monotone, C1: the bicubic Hermite surface on the cell's corner values and corner partials
// (chosen once at load: PCHIP slopes along each axis and cross partials from their differences,
// limited so that the surface stays within the corner range of every cell). The
// partials are shared by the cells around a node, so g and both partials are continuous
// everywhere.
template <class V, bool kStAxis, bool kDerivs>
GP_LANE LaneEval<V> bicubic(const double* cells, const std::int64_t* rec, V t, V u) {
  using L = Lanes<V>;
  const auto p = L::gather4(cells, rec), a = L::gather4(cells + 4, rec);
  const Hermite<V> ht = hermite(t);
  LaneEval<V> e{};
  const V row0 = ht.h0 * p.x[0] + ht.h1 * p.x[1] + ht.g0 * a.x[0] + ht.g1 * a.x[1];
  if constexpr (!kStAxis) {
    e.g = row0;
    if constexpr (kDerivs) {
      const auto w = L::gather4(cells + 16, rec);
      const Hermite<V> dt = hermite_slope(t);
      e.dg_dchi = (dt.h0 * p.x[0] + dt.h1 * p.x[1] + dt.g0 * a.x[0] + dt.g1 * a.x[1]) * w.x[0];
      e.dg_dlst = t - t;
    }
    return e;
  }
  const auto b = L::gather4(cells + 8, rec), x = L::gather4(cells + 12, rec);
  const Hermite<V> hu = hermite(u);
  const V row1 = ht.h0 * p.x[2] + ht.h1 * p.x[3] + ht.g0 * a.x[2] + ht.g1 * a.x[3];
  const V slope0 = ht.h0 * b.x[0] + ht.h1 * b.x[1] + ht.g0 * x.x[0] + ht.g1 * x.x[1];
  const V slope1 = ht.h0 * b.x[2] + ht.h1 * b.x[3] + ht.g0 * x.x[2] + ht.g1 * x.x[3];
  e.g = (hu.h0 * row0 + hu.h1 * row1) + (hu.g0 * slope0 + hu.g1 * slope1);
  if constexpr (kDerivs) {
    const auto w = L::gather4(cells + 16, rec);
    const Hermite<V> dt = hermite_slope(t), du = hermite_slope(u);
    const V drow0 = dt.h0 * p.x[0] + dt.h1 * p.x[1] + dt.g0 * a.x[0] + dt.g1 * a.x[1];
    const V drow1 = dt.h0 * p.x[2] + dt.h1 * p.x[3] + dt.g0 * a.x[2] + dt.g1 * a.x[3];
    const V dslope0 = dt.h0 * b.x[0] + dt.h1 * b.x[1] + dt.g0 * x.x[0] + dt.g1 * x.x[1];
    const V dslope1 = dt.h0 * b.x[2] + dt.h1 * b.x[3] + dt.g0 * x.x[2] + dt.g1 * x.x[3];
    e.dg_dchi = ((hu.h0 * drow0 + hu.h1 * drow1) + (hu.g0 * dslope0 + hu.g1 * dslope1)) * w.x[0];
    e.dg_dlst = ((du.h0 * row0 + du.h1 * row1) + (du.g0 * slope0 + du.g1 * slope1)) * w.x[1];
  }
  return e;
}

}  // namespace grainpack::detail

#endif  // GRAINPACK_SRC_INTERP_HPP
