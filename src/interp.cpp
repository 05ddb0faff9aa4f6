// SPDX-License-Identifier: BSD-3-Clause
// Set-up of the interpolators: the axes' bins and the cell records the lookup kernels read.
#include "interp.hpp"

#include <array>
#include <limits>

namespace grainpack::detail {

Axis::Axis(const std::vector<double>& nodes) : x_(nodes) {
  const std::size_t n = x_.size();
  for (std::size_t i = 0; i + 1 < n; ++i) inv_w_.push_back(1.0 / (x_[i + 1] - x_[i]));
  if (n < 2) return;
  h0_ = (x_.back() - x_.front()) / static_cast<double>(n - 1);
  inv_h_ = 1.0 / h0_;
  uniform_ = true;
  double min_width = x_[1] - x_[0];
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(x_[i] - (x_.front() + h0_ * static_cast<double>(i))) > 1e-12 * std::abs(h0_) * n) uniform_ = false;
    if (i + 1 < n) min_width = std::min(min_width, x_[i + 1] - x_[i]);
  }
  if (uniform_) return;
  // Bins no wider than the narrowest cell (at most 2^16 of them): a bin then holds at most one
  // node, so one correction finds the cell; for narrower cells, as many as a bin holds.
  const double range = x_.back() - x_.front();
  const std::size_t n_bins = std::min<std::size_t>(65536, static_cast<std::size_t>(std::ceil(range / min_width)) + 1);
  bin_inv_w_ = static_cast<double>(n_bins) / range;
  const std::size_t last = n - 2;
  bin_cell_.resize(n_bins);
  for (std::size_t b = 0; b < n_bins; ++b) {
    // The cell of the bin's left edge, one lower where the edge sits within rounding of a node
    // (the kernels' corrections only move up).
    const double edge = x_.front() + static_cast<double>(b) / bin_inv_w_;
    std::size_t c = static_cast<std::size_t>(std::upper_bound(x_.begin() + 1, x_.end() - 1, edge) - x_.begin()) - 1;
    if (c > 0 && edge - x_[c] <= 1e-9 * range) --c;
    bin_cell_[b] = static_cast<double>(std::min(c, last));
  }
  // Corrections: the most cells a point can lie above its bin's (every bin's right edge, padded
  // for rounding).
  for (std::size_t b = 0; b < n_bins; ++b) {
    const double right = x_.front() + static_cast<double>(b + 1) / bin_inv_w_ + 1e-9 * range;
    std::size_t c = static_cast<std::size_t>(bin_cell_[b]);
    int k = 0;
    while (c < last && x_[c + 1] <= right) {
      ++c;
      ++k;
    }
    corrections_ = std::max(corrections_, k);
  }
  if (corrections_ > 1) return;
  bin_rec_.resize(n_bins * 4);
  for (std::size_t b = 0; b < n_bins; ++b) {
    const std::size_t c = static_cast<std::size_t>(bin_cell_[b]);
    double* r = &bin_rec_[b * 4];
    // S = c + (y - y_c) / h_c below the next node, and its slope 1 / h_c+1 above it.
    const double yc = x_[c] - x_.front();
    r[1] = inv_w_[c];
    r[0] = static_cast<double>(c) - yc * r[1];
    r[2] = c < last ? inv_w_[c + 1] - inv_w_[c] : 0.0;
    r[3] = c < last ? x_[c + 1] - x_.front() : range;
  }
}

AxisView Interpolator::view(const Axis& a, const std::vector<double>& iw) {
  AxisView v{};
  v.x = a.data();
  v.n = static_cast<std::int64_t>(a.size());
  v.inv_width = iw.data();
  v.x0 = a.node(0);
  v.uniform = a.uniform();
  v.inv_h = a.uniform() && a.size() > 1 ? static_cast<double>(a.size() - 1) / (a.node(a.size() - 1) - a.node(0)) : 0.0;
  v.bin_cell = a.bin_cells().data();
  v.bin_inv_w = a.bin_inv_width();
  v.n_bins = static_cast<std::int64_t>(a.bin_cells().size());
  v.corrections = a.corrections();
  v.bin_records = a.bin_records().data();
  return v;
}

Interpolator::Interpolator(const TableData& t, Scheme scheme)
    : scheme_(scheme), chi_(t.chi), st_(t.log10_st), nc_(t.n_chi()), ns_(t.n_st()) {
  for (std::size_t i = 0; i + 1 < nc_; ++i) chi_iw_.push_back(chi_.inv_width(i));
  for (std::size_t j = 0; j + 1 < ns_; ++j) st_iw_.push_back(st_.inv_width(j));
  if (ns_ == 1) st_iw_ = {0.0};  // one St node: "cell 0" with no extent, never divided by
  if (scheme_ == Scheme::kMonotone)
    build_bicubic(t);
  else
    build_bilinear(t);
}

void Interpolator::build_bilinear(const TableData& t) {
  const std::vector<double>& g = t.g;
  const std::size_t ncell_st = ns_ > 1 ? ns_ - 1 : 1;
  cells_.resize(ncell_st * (nc_ - 1) * 8);
  for (std::size_t j = 0; j < ncell_st; ++j)
    for (std::size_t i = 0; i + 1 < nc_; ++i) {
      const double g00 = g[j * nc_ + i], g10 = g[j * nc_ + i + 1];
      const double g01 = ns_ > 1 ? g[(j + 1) * nc_ + i] : g00, g11 = ns_ > 1 ? g[(j + 1) * nc_ + i + 1] : g10;
      double* c = &cells_[(j * (nc_ - 1) + i) * 8];
      const double ihx = chi_iw_[i], ihs = st_iw_[j], twist = (g11 - g10) - (g01 - g00);
      c[0] = g00;
      c[1] = g10;
      c[2] = g01;
      c[3] = g11;
      c[4] = (g10 - g00) * ihx;
      c[5] = twist * ihx;
      c[6] = (g01 - g00) * ihs;
      c[7] = twist * ihs;
    }
}

namespace {

// Interior node between secants da (width ha) and db (width hb): the weighted harmonic mean
// (w1 + w2) da db / (w1 db + w2 da), zero where the secants differ in sign (a local extremum or
// a flat stretch: zero keeps the curve inside the data range).
double interior_slope(double ha, double hb, double da, double db) {
  const double w1 = 2 * hb + ha, w2 = hb + 2 * ha;
  if (!(da * db > 0.0)) return 0.0;
  return (w1 + w2) * da * db * (1.0 / (w1 * db + w2 * da));
}

// One-sided three-point end slope at the node before secant d0 (width h0), limited as in PCHIP.
double end_slope(double h0, double h1, double d0, double d1) {
  const double d = ((2 * h0 + h1) * d0 - h0 * d1) * (1.0 / (h0 + h1));
  if (d * d0 <= 0.0) return 0.0;
  return d0 * d1 <= 0.0 && std::abs(d) > 3 * std::abs(d0) ? 3 * d0 : d;
}

// PCHIP node slopes (Fritsch-Butland interior, limited three-point ends) of values v[k * stride],
// k < n, on nodes x.
std::vector<double> pchip_slopes(const double* v, std::size_t stride, const Axis& x, std::size_t n) {
  std::vector<double> m(n, 0.0), h(n - 1), d(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x.width(k);
    d[k] = (v[(k + 1) * stride] - v[k * stride]) / h[k];
  }
  if (n == 2) return {d[0], d[0]};
  for (std::size_t k = 1; k + 1 < n; ++k) m[k] = interior_slope(h[k - 1], h[k], d[k - 1], d[k]);
  m[0] = end_slope(h[0], h[1], d[0], d[1]);
  m[n - 1] = end_slope(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
  return m;
}

}  // namespace

void Interpolator::build_bicubic(const TableData& t) {
  const std::vector<double>& g = t.g;
  // Corner partials: PCHIP along each row (chi) and each column (log10 St), once.
  std::vector<double> gx(nc_ * ns_, 0.0), gy(nc_ * ns_, 0.0);
  for (std::size_t j = 0; j < ns_; ++j) {
    const auto m = pchip_slopes(&g[j * nc_], 1, chi_, nc_);
    for (std::size_t i = 0; i < nc_; ++i) gx[j * nc_ + i] = m[i];
  }
  if (ns_ > 1)
    for (std::size_t i = 0; i < nc_; ++i) {
      const auto m = pchip_slopes(&g[i], nc_, st_, ns_);
      for (std::size_t j = 0; j < ns_; ++j) gy[j * nc_ + i] = m[j];
    }
  // Cross partials: d/dlog10St of the chi slopes (central differences, one-sided at the ends):
  // a smooth surface's twist, which zero cross partials would flatten.
  std::vector<double> gxy(nc_ * ns_, 0.0);
  if (ns_ > 1)
    for (std::size_t j = 0; j < ns_; ++j) {
      const std::size_t ja = j > 0 ? j - 1 : j, jb = j + 1 < ns_ ? j + 1 : j;
      const double dl = st_.node(jb) - st_.node(ja);
      for (std::size_t i = 0; i < nc_; ++i) gxy[j * nc_ + i] = (gx[jb * nc_ + i] - gx[ja * nc_ + i]) / dl;
    }
  // Limit, node by node, so that every cell's Bernstein control net lies in that cell's corner
  // range (the surface lies in the net's hull). Each non-corner control point depends on one
  // corner's data only: next to a node along chi, p + s h gx / 3; along St, p + s k gy / 3; inside,
  // those plus s s' h k gxy / 9 (s, s' = +1 or -1 by the side of the cell the node is on). So
  // gx and gy are clamped into intervals that contain 0, scaled together where their joint
  // point leaves a cell's range, and gxy clamped into the intersection of its intervals (which
  // contains 0 then). Clamps and ratios: the surface depends continuously on the data.
  const std::size_t ncell_st = ns_ > 1 ? ns_ - 1 : 1;
  auto range_of = [&](std::size_t i, std::size_t j) {  // cell (i, j)'s corner range
    const std::size_t j1 = ns_ > 1 ? j + 1 : j;
    const double c[4] = {g[j * nc_ + i], g[j * nc_ + i + 1], g[j1 * nc_ + i], g[j1 * nc_ + i + 1]};
    return std::pair{std::min({c[0], c[1], c[2], c[3]}), std::max({c[0], c[1], c[2], c[3]})};
  };
  struct Side {
    std::size_t i, j;   // the cell
    double sa, sb;      // +1: the node is at the cell's low chi (St) side, -1: at its high side
  };
  std::size_t changed = 0;
  for (std::size_t j = 0; j < ns_; ++j)
    for (std::size_t i = 0; i < nc_; ++i) {
      const std::size_t q = j * nc_ + i;
      const double p = g[q], gx0 = gx[q], gy0 = gy[q], gxy0 = gxy[q];
      Side sides[4];
      int n = 0;
      for (int di : {0, 1})
        for (int dj : {0, 1}) {
          if ((di == 1 && i == 0) || (di == 0 && i + 1 == nc_)) continue;
          if (ns_ > 1 && ((dj == 1 && j == 0) || (dj == 0 && j + 1 == ns_))) continue;
          if (ns_ == 1 && dj == 1) continue;
          sides[n++] = Side{i - di, ns_ > 1 ? j - dj : 0, di ? -1.0 : 1.0, dj ? -1.0 : 1.0};
        }
      for (int k = 0; k < n; ++k) {  // gx and gy each into its interval (it holds 0)
        const auto [lo, hi] = range_of(sides[k].i, sides[k].j);
        const double h = chi_.width(sides[k].i), w = sides[k].sa * h / 3;
        gx[q] = std::clamp(gx[q], std::min((lo - p) / w, (hi - p) / w), std::max((lo - p) / w, (hi - p) / w));
        if (ns_ > 1) {
          const double kk = st_.width(sides[k].j), v = sides[k].sb * kk / 3;
          gy[q] = std::clamp(gy[q], std::min((lo - p) / v, (hi - p) / v), std::max((lo - p) / v, (hi - p) / v));
        }
      }
      if (ns_ > 1) {
        double mu = 1;  // gx and gy together, where their joint point leaves a range
        for (int k = 0; k < n; ++k) {
          const auto [lo, hi] = range_of(sides[k].i, sides[k].j);
          const double d = sides[k].sa * chi_.width(sides[k].i) * gx[q] / 3 + sides[k].sb * st_.width(sides[k].j) * gy[q] / 3;
          if (p + d > hi) mu = std::min(mu, (hi - p) / d);
          if (p + d < lo) mu = std::min(mu, (lo - p) / d);
        }
        gx[q] *= mu;
        gy[q] *= mu;
        double xlo = -std::numeric_limits<double>::infinity(), xhi = std::numeric_limits<double>::infinity();
        for (int k = 0; k < n; ++k) {
          const auto [lo, hi] = range_of(sides[k].i, sides[k].j);
          const double h = chi_.width(sides[k].i), kk = st_.width(sides[k].j);
          const double qq = p + sides[k].sa * h * gx[q] / 3 + sides[k].sb * kk * gy[q] / 3, w = sides[k].sa * sides[k].sb * h * kk / 9;
          xlo = std::max(xlo, std::min((lo - qq) / w, (hi - qq) / w));
          xhi = std::min(xhi, std::max((lo - qq) / w, (hi - qq) / w));
        }
        gxy[q] = xlo <= xhi ? std::clamp(gxy[q], xlo, xhi) : 0.0;
      }
      changed += gx[q] != gx0 || gy[q] != gy0 || gxy[q] != gxy0;
    }
  limited_corners_ = changed;
  auto corner = [&](std::size_t i, std::size_t j, int c) {  // index of corner c of cell (i, j)
    const std::size_t jj = ns_ > 1 ? j + (c >> 1) : j;
    return jj * nc_ + i + (c & 1);
  };
  auto cell_data = [&](std::size_t i, std::size_t j, double pv[4], double av[4], double bv[4], double xv[4]) {
    const double h = chi_.width(i), k = ns_ > 1 ? st_.width(j) : 0.0;
    for (int c = 0; c < 4; ++c) {
      const std::size_t q = corner(i, j, c);
      pv[c] = g[q];
      av[c] = h * gx[q];
      bv[c] = k * gy[q];
      xv[c] = h * k * gxy[q];
    }
  };
  cells_.resize(ncell_st * (nc_ - 1) * 20);
  for (std::size_t j = 0; j < ncell_st; ++j)
    for (std::size_t i = 0; i + 1 < nc_; ++i) {
      double* r = &cells_[(j * (nc_ - 1) + i) * 20];
      cell_data(i, j, r, r + 4, r + 8, r + 12);
      r[16] = chi_iw_[i];
      r[17] = st_iw_[ns_ > 1 ? j : 0];
      r[18] = r[19] = 0;
    }
}

}  // namespace grainpack::detail
