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

// PCHIP node slopes (Fritsch-Butland interior, limited three-point ends) of values v[k * stride],
// k < n, on nodes x.
std::vector<double> pchip_slopes(const double* v, std::size_t stride, const Axis& x, std::size_t n) {
  std::vector<double> m(n, 0.0), h(n - 1), d(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x.width(k);
    d[k] = (v[(k + 1) * stride] - v[k * stride]) / h[k];
  }
  if (n == 2) return {d[0], d[0]};
  for (std::size_t k = 1; k + 1 < n; ++k) m[k] = interior_slope(h[k - 1], h[k], d[k - 1], d[k]).d;
  m[0] = end_slope(h[0], h[1], d[0], d[1]).d;
  m[n - 1] = end_slope(h[n - 2], h[n - 3], d[n - 2], d[n - 3]).d;
  return m;
}

// The 4 x 4 Bernstein control net of a cell's bicubic Hermite surface (cross partials zero),
// net[k][l] with k along chi and l along log10 St: the surface lies in the net's hull, and is
// monotone in a direction where the net is.
using Net = std::array<std::array<double, 4>, 4>;
Net control_net(const double p[4], const double a[4], const double b[4]) {
  Net n{};
  for (int l : {0, 3}) {
    const int r = l == 0 ? 0 : 2;  // corner row: p00, p10 at u = 0; p01, p11 at u = 1
    n[0][l] = p[r];
    n[1][l] = p[r] + a[r] / 3;
    n[2][l] = p[r + 1] - a[r + 1] / 3;
    n[3][l] = p[r + 1];
  }
  const double s0[4] = {b[0], b[0], b[1], b[1]}, s1[4] = {b[2], b[2], b[3], b[3]};
  for (int k = 0; k < 4; ++k) {
    n[k][1] = n[k][0] + s0[k] / 3;
    n[k][2] = n[k][3] - s1[k] / 3;
  }
  return n;
}

// Whether the net keeps the surface within the corners' range, and monotone along each axis on
// which both edges of the cell are monotone the same way.
bool net_is_admissible(const Net& n, const double p[4]) {
  const double lo = std::min({p[0], p[1], p[2], p[3]}), hi = std::max({p[0], p[1], p[2], p[3]});
  const double tol = 1e-14 * std::max(1.0, std::abs(hi));
  for (const auto& row : n)
    for (double c : row)
      if (c < lo - tol || c > hi + tol) return false;
  auto direction = [](double a0, double a1, double b0, double b1) {  // +1, -1, or 0 (none)
    if (a1 >= a0 && b1 >= b0) return 1;
    if (a1 <= a0 && b1 <= b0) return -1;
    return 0;
  };
  const int along_chi = direction(p[0], p[1], p[2], p[3]), along_st = direction(p[0], p[2], p[1], p[3]);
  for (int k = 0; k < 4; ++k)
    for (int l = 0; l < 4; ++l) {
      if (along_chi && k < 3 && along_chi * (n[k + 1][l] - n[k][l]) < -tol) return false;
      if (along_st && l < 3 && along_st * (n[k][l + 1] - n[k][l]) < -tol) return false;
    }
  return true;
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
  // Limit: shrink the partials of every corner of a cell whose control net leaves its corner
  // range or its monotone directions, until none does (all partials zero always pass: the
  // surface is then a convex blend of the corners).
  const std::size_t ncell_st = ns_ > 1 ? ns_ - 1 : 1;
  std::vector<double> scale(nc_ * ns_, 1.0);
  auto corner = [&](std::size_t i, std::size_t j, int c) {  // index of corner c of cell (i, j)
    const std::size_t jj = ns_ > 1 ? j + (c >> 1) : j;
    return jj * nc_ + i + (c & 1);
  };
  auto cell_data = [&](std::size_t i, std::size_t j, double p[4], double a[4], double b[4]) {
    const double h = chi_.width(i), k = ns_ > 1 ? st_.width(j) : 0.0;
    for (int c = 0; c < 4; ++c) {
      const std::size_t q = corner(i, j, c);
      p[c] = g[q];
      a[c] = h * gx[q] * scale[q];
      b[c] = k * gy[q] * scale[q];
    }
  };
  for (int pass = 0; pass < 200; ++pass) {
    bool changed = false;
    for (std::size_t j = 0; j < ncell_st; ++j)
      for (std::size_t i = 0; i + 1 < nc_; ++i) {
        double p[4], a[4], b[4];
        cell_data(i, j, p, a, b);
        if (net_is_admissible(control_net(p, a, b), p)) continue;
        for (int c = 0; c < 4; ++c) scale[corner(i, j, c)] *= pass < 100 ? 0.8 : 0.0;
        changed = true;
      }
    if (!changed) break;
  }
  for (double s : scale) limited_corners_ += s < 1.0;
  cells_.resize(ncell_st * (nc_ - 1) * 16);
  for (std::size_t j = 0; j < ncell_st; ++j)
    for (std::size_t i = 0; i + 1 < nc_; ++i) {
      double* r = &cells_[(j * (nc_ - 1) + i) * 16];
      cell_data(i, j, r, r + 4, r + 8);
      r[12] = chi_iw_[i];
      r[13] = st_iw_[ns_ > 1 ? j : 0];
      r[14] = r[15] = 0;
    }
}

}  // namespace grainpack::detail
