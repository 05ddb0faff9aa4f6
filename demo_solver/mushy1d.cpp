// SPDX-License-Identifier: BSD-3-Clause
// The mushy-zone column: Godunov (demand/supply) settling flux, nucleation and growth,
// SUNDIALS time integration (ARKODE SSP-RK3).
#include "mushy1d.hpp"

#include "keyvalue.hpp"
#include "startup.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mushy {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

Config parse_config(const std::string& text, const std::string& name) {
  Config c;
  std::map<std::string, int> seen;  // key -> line, for the checks made after the whole file
  // The project's one key = value reader (comments, byte-order mark, duplicates, value checks).
  for (const grainpack::kv::Field& f : grainpack::kv::read_fields(text, name)) {
    seen.emplace(f.key, f.line);
    const std::string& key = f.key;
    const std::string& val = f.value;
    auto fail = [&](const std::string& why) { f.fail(why); };
    auto num = [&](const std::string& v) { return f.number(v); };
    auto pos = [&]() { return f.positive(); };
    auto nonneg = [&]() { return f.nonneg(); };
    auto list = [&]() { return f.list(); };
    auto boolean = [&]() { return f.boolean(); };
    if (key == "height_m") c.height_m = pos();
    else if (key == "cells") { const double v = num(val); if (v != std::floor(v) || v < 4 || v > 1e7) fail("must be an integer from 4 to 10000000"); c.cells = int(v); }
    else if (key == "t_end_s") c.t_end_s = pos();
    else if (key == "output_times_s") c.output_times_s = list();
    else if (key == "scheme") { if (val != "muscl" && val != "godunov") fail("must be muscl or godunov"); c.scheme = val; }
    else if (key == "limiter") { if (val != "vanleer" && val != "minmod" && val != "mc") fail("must be vanleer, minmod or mc"); c.limiter = val; }
    else if (key == "integrator") { if (val != "ssp3") fail("only ssp3 (explicit SSP-RK3): the CVODE option was removed, see docs/demo_solver.md"); }
    else if (key == "rtol" || key == "atol") fail("removed with integrator = cvode (the explicit step is set by cfl)");
    else if (key == "cfl") { c.cfl = pos(); }
    else if (key == "active_range") c.active_range = boolean();
    else if (key == "floor_startup") c.floor_startup = boolean();
    else if (key == "packed_tolerance") { c.packed_tolerance = nonneg(); if (c.packed_tolerance >= 0.05) fail("must be below 0.05 (the bed's own 5% criterion)"); }
    else if (key == "rho_s_kg_m3") c.rho_s = pos();
    else if (key == "rho_l_kg_m3") c.rho_l = pos();
    else if (key == "nu_l_m2_s") c.nu_l = pos();
    else if (key == "gravity_m_s2") c.gravity = pos();
    else if (key == "hindered_exponent") {
      c.hindered_exponent = num(val);
      // f'(g) ~ (1 - g/g_p)^(m-1) is unbounded at g_p for m < 1: no explicit step is stable.
      if (!(c.hindered_exponent >= 1)) fail("must be >= 1 (below 1 the flux slope is unbounded at the packing fraction, so no time step is stable)");
    } else if (key == "packing") {
      if (val == "table") c.packing = "table";
      else {
        c.packing = "constant";
        double v = 0;
        const auto [end, ec] = std::from_chars(val.data(), val.data() + val.size(), v);
        if (ec != std::errc() || end != val.data() + val.size() || !(v > 0 && v < 1))
          fail("must be 'table' (libgrainpack's g(chi, St)) or a constant packing fraction in (0, 1)");
        c.packing_constant = v;
      }
    } else if (key == "table_file") c.table_file = val;
    else if (key == "table_family") {
      gp_family f = GP_FAMILY_ANY;
      if (gp_family_from_name(val.c_str(), &f) != GP_OK) fail("must be any, dendritic or globular");
      c.table_family = val;
    }
    else if (key == "chi_times_s") c.chi_times_s = list();
    else if (key == "chi_values") { c.chi_values = list(); for (double x : c.chi_values) if (!(x > 0 && x <= 1)) fail("chi must be in (0, 1]"); }
    else if (key == "g_initial") { c.g_initial = nonneg(); if (c.g_initial >= 1) fail("must be < 1"); }
    else if (key == "d_initial_m") c.d_initial_m = nonneg();
    else if (key == "solidification") c.solidification = boolean();
    else if (key == "cooling_rate_k_s") c.cooling_rate_k_s = nonneg();
    else if (key == "undercooling_max_k") c.undercooling_max_k = nonneg();
    else if (key == "nuclei_per_m3") c.nuclei_per_m3 = nonneg();
    else if (key == "nucleation_undercooling_k") c.nucleation_undercooling_k = nonneg();
    else if (key == "nucleation_spread_k") {
      c.nucleation_spread_k = num(val);
      // Narrower pulses overflow the Gaussian's peak and need steps below a microsecond.
      if (!(c.nucleation_spread_k >= 1e-3)) fail("must be >= 0.001 K (a narrower nucleation pulse is not resolved)");
    } else if (key == "nucleus_diameter_m") c.nucleus_diameter_m = pos();
    else if (key == "growth_coefficient_m_s_k2") c.growth_coefficient = nonneg();
    else if (key == "output_dir") c.output_dir = val;
    else if (key == "plots") c.plots = boolean();
    else fail("unknown key");
  }
  auto at = [&](const std::string& key) { return name + ":" + std::to_string(seen[key]) + ": " + key + ": "; };
  std::vector<std::string> required = {"height_m", "cells", "t_end_s", "output_times_s", "rho_s_kg_m3", "rho_l_kg_m3",
                                       "nu_l_m2_s", "hindered_exponent", "packing", "solidification"};
  if (c.packing == "table") required.push_back("chi_values");
  if (c.solidification)
    for (const char* k : {"cooling_rate_k_s", "undercooling_max_k", "nuclei_per_m3", "nucleation_undercooling_k",
                          "nucleation_spread_k", "nucleus_diameter_m", "growth_coefficient_m_s_k2"})
      required.push_back(k);
  if (c.g_initial > 0) required.push_back("d_initial_m");
  std::string missing;
  for (const auto& k : required)
    if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + k;
  if (!missing.empty()) throw std::runtime_error(name + ": missing required key(s): " + missing + " (docs/demo_solver.md lists them)");
  if (c.rho_s <= c.rho_l) throw std::runtime_error(at("rho_s_kg_m3") + "must exceed rho_l_kg_m3 (grains sink)");
  if (seen.count("chi_values") && c.chi_values.size() > 1 && !seen.count("chi_times_s"))
    throw std::runtime_error(at("chi_values") + "several values need chi_times_s");
  if (c.packing == "table" && c.chi_times_s.size() != c.chi_values.size())
    throw std::runtime_error(at("chi_times_s") + "chi_times_s and chi_values differ in length");
  for (std::size_t k = 1; k < c.chi_times_s.size(); ++k)
    if (!(c.chi_times_s[k] > c.chi_times_s[k - 1])) throw std::runtime_error(at("chi_times_s") + "times must increase");
  if (c.packing == "constant" && c.g_initial >= c.packing_constant)
    throw std::runtime_error(at("g_initial") + "must be below the packing fraction " + std::to_string(c.packing_constant));
  if (c.g_initial == 0 && !c.solidification)
    throw std::runtime_error(name + ": no grains: set g_initial > 0 (with d_initial_m) or solidification = true");
  if (c.g_initial > 0 && !(c.d_initial_m > 0)) throw std::runtime_error(at("d_initial_m") + "must be > 0 with g_initial > 0");
  std::sort(c.output_times_s.begin(), c.output_times_s.end());
  for (std::size_t k = 0; k < c.output_times_s.size(); ++k) {
    const double t = c.output_times_s[k];
    if (!(t > 0 && t <= c.t_end_s))
      throw std::runtime_error(at("output_times_s") + std::to_string(t) + " s is outside (0, t_end_s = " + std::to_string(c.t_end_s) + " s]");
    if (k > 0 && t - c.output_times_s[k - 1] < 1e-6)
      throw std::runtime_error(at("output_times_s") + "two times closer than 1 us (" + std::to_string(t) + " s)");
  }
  if (c.output_dir.empty()) {
    // Default output folder: beside the working directory, named after the case.
    std::string stem = name.substr(name.find_last_of('/') + 1);
    if (const auto dot = stem.rfind('.'); dot != std::string::npos && dot > 0) stem.erase(dot);
    c.output_dir = stem + "_out";
  }
  return c;
}

Config read_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open case file");
  std::ostringstream b;
  b << in.rdbuf();
  return parse_config(b.str(), path);
}

Column::Column(const Config& c, const gp_table* table) : cfg_(c), table_(table), cells_(c.cells), dz_(c.height_m / c.cells) {
  // Single-grain settling speed and St over grain sizes 1 um .. 10 cm, from the library once
  // (Appendix A's speed needs a nonlinear solve per call, too slow for every cell and stage),
  // up to the largest size the library answers for.
  const int n = 500;
  for (int k = 0; k < n; ++k) {
    const double ld = std::log(1e-6) + (std::log(1e-1) - std::log(1e-6)) * k / (n - 1);
    double st = 0, v = 0;
    const gp_status s = gp_stokes_number_settling(c.rho_s, c.rho_l, c.nu_l * c.rho_l, std::exp(ld), c.gravity, &st, &v);
    if (s < 0) {
      if (k == 0) throw std::runtime_error(std::string("settling speed of the smallest grain: ") + gp_status_string(s));
      break;  // beyond the drag correlation: the curve ends here
    }
    log_d_.push_back(ld);
    log_v_.push_back(std::log(v));
    log_st_.push_back(std::log(st));
  }
  if (log_d_.size() < 2) throw std::runtime_error("settling speed: the library's drag law holds below 1 um only for this melt");
  for (auto* v : {&d_, &v_, &gp_, &st_, &chi_in_, &st_in_, &g_out_, &demand_, &supply_, &g_bot_, &g_top_}) v->resize(cells_);
  flux_.resize(cells_ + 1);
  active_.reserve(cells_);
  is_active_.assign(cells_, 0);
  packed_.assign(cells_, 0);
  gp_peak_.assign(cells_, 0.0);
  hi_ = cells_;
  const double twice = 2 * c.hindered_exponent;
  if (twice == std::floor(twice) && twice <= 16) m_twice_ = static_cast<int>(twice);
}

double Column::hindered_power(double r) const {
  // (1 - g/g_p)^m by multiplication for the integer and half-integer m that cases use (pow was a
  // sixth of a run's instructions); std::pow for any other m.
  if (m_twice_ < 0) return std::pow(r, cfg_.hindered_exponent);
  double p = m_twice_ % 2 ? std::sqrt(r) : 1.0;
  for (int k = 0; k < m_twice_ / 2; ++k) p *= r;
  return p;
}

void Column::open_top(double g, double n) {
  double v = 0, st = 0;
  settling(std::cbrt(6.0 * g / (kPi * n)), v, st);
  inflow_ = Inflow{true, g, n / g, v, packing_of(st, chi_at(0))};
}

double Column::cfl() const { return cfg_.cfl > 0 ? cfg_.cfl : cfg_.scheme == "muscl" ? 0.45 : 0.9; }

double Column::largest_tabulated_diameter() const { return std::exp(log_d_.back()); }

void Column::settling(double d, double& v, double& st) const {
  if (!(d > 0) || !std::isfinite(d)) throw std::runtime_error("grain diameter " + std::to_string(d) + " m: not a positive size");
  const double ld = std::log(d);
  if (ld >= log_d_.back())
    throw std::runtime_error("grain diameter " + std::to_string(d) + " m beyond the settling curve (the library's drag law ends at " +
                             std::to_string(largest_tabulated_diameter()) + " m for this melt)");
  const double s = (ld - log_d_[0]) / (log_d_[1] - log_d_[0]);
  // Log-log interpolation: v ~ d^2 in Stokes flow, exact there. Below the curve's 1 um the first
  // interval, in Stokes flow, is extended (Stokes' law), not the 1 um value held.
  const std::size_t i = s <= 0 ? 0 : std::min<std::size_t>(static_cast<std::size_t>(s), log_d_.size() - 2);
  const double w = s - static_cast<double>(i);
  v = std::exp(log_v_[i] + w * (log_v_[i + 1] - log_v_[i]));
  st = std::exp(log_st_[i] + w * (log_st_[i + 1] - log_st_[i]));
}

double Column::chi_at(double t) const {
  const auto& T = cfg_.chi_times_s;
  const auto& X = cfg_.chi_values;
  if (X.empty()) return 1;  // constant packing: chi unused
  if (t <= T.front()) return X.front();
  if (t >= T.back()) return X.back();
  const std::size_t k = std::upper_bound(T.begin(), T.end(), t) - T.begin();
  const double w = (t - T[k - 1]) / (T[k] - T[k - 1]);
  return (1 - w) * X[k - 1] + w * X[k];
}

double Column::packing_of(double st, double chi) const {
  if (cfg_.packing == "constant") return cfg_.packing_constant;
  double g = 0;
  const gp_status s = gp_packing_fraction(table_, 1, &chi, &st, &g, nullptr, nullptr);
  if (s < 0) throw std::runtime_error(std::string("packing fraction lookup: ") + gp_status_string(s));
  return g;
}

std::vector<double> Column::initial_state() const {
  std::vector<double> y(n_unknowns(), 0.0);
  if (cfg_.g_initial > 0) {
    const double vol = kPi / 6 * std::pow(cfg_.d_initial_m, 3);
    for (int i = 0; i < cells_; ++i) {
      y[i] = cfg_.g_initial;
      y[cells_ + i] = cfg_.g_initial / vol;
    }
  }
  return y;
}

namespace {

// Below kEmpty a cell neither sends grains nor costs a lookup (its mass stays put: still
// conserved); without the cut the explicit scheme's exponential tail keeps every cell active.
constexpr double kEmpty = 1e-12;
// Steps between the checks for packed cells and a settled column (Column::run).
constexpr int kChunk = 10;

enum class Limiter { vanleer, minmod, mc };

double limited_slope(double below, double above, Limiter limiter) {
  if (below * above <= 0) return 0;
  switch (limiter) {
    case Limiter::minmod: return std::abs(below) < std::abs(above) ? below : above;
    case Limiter::mc: {  // monotonised central: the central slope, within twice either side
      const double central = 0.5 * (below + above), cap = 2 * std::min(std::abs(below), std::abs(above));
      return std::copysign(std::min(std::abs(central), cap), central);
    }
    case Limiter::vanleer: break;
  }
  return 2 * below * above / (below + above);  // van Leer
}

}  // namespace

int Column::rhs(double t, const double* y, double* ydot) {
  const double* g = y;
  const double* n = y + cells_;
  double* dg = ydot;
  double* dn = ydot + cells_;
  const double m = cfg_.hindered_exponent;
  const double chi = chi_at(t);
  ++rhs_calls_;
  // Work only on [lo, hi): below lo the bed is packed for good (no flux, no growth), above hi
  // (without solidification) nothing is left to move. Their rates are zero.
  const int lo = cfg_.active_range ? lo_ : 0, hi = cfg_.active_range ? hi_ : cells_;
  std::fill(ydot, ydot + n_unknowns(), 0.0);
  visits_ += hi - lo;
  active_.clear();
  for (int i = lo; i < hi; ++i) {
    is_active_[i] = g[i] > kEmpty && n[i] > 0;
    if (is_active_[i]) active_.push_back(i);
  }
  double last_ratio = -1;  // g/n of the last cell computed: equal sizes share one settling call
  int last = -1;
  for (int i : active_) {
    const double ratio = g[i] / n[i];
    if (last >= 0 && std::abs(ratio - last_ratio) <= 1e-13 * last_ratio) {
      d_[i] = d_[last];
      v_[i] = v_[last];
      st_[i] = st_[last];
      continue;
    }
    last_ratio = ratio;
    last = i;
    d_[i] = std::cbrt(6.0 / kPi * ratio);
    try {
      settling(d_[i], v_[i], st_[i]);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string(e.what()) + ", cell " + std::to_string(i) + " (z = " + std::to_string((i + 0.5) * dz_) +
                               " m, g = " + std::to_string(g[i]) + ")");
    }
  }
  if (cfg_.packing == "constant") {
    for (int i : active_) gp_[i] = cfg_.packing_constant;
  } else {
    // One batch call per right-hand side over the active cells (gathered contiguously).
    const std::size_t na = active_.size();
    for (std::size_t k = 0; k < na; ++k) {
      chi_in_[k] = chi;
      st_in_[k] = st_[active_[k]];
    }
    const gp_status s = gp_packing_fraction(table_, na, chi_in_.data(), st_in_.data(), g_out_.data(), nullptr, nullptr);
    lookups_ += static_cast<long>(na);
    if (s < 0) return 1;  // recoverable: the caller reports it
    for (std::size_t k = 0; k < na; ++k) gp_[active_[k]] = g_out_[k];
  }
  for (int i : active_) gp_peak_[i] = std::max(gp_peak_[i], gp_[i]);
  // A cell at or above its packing fraction is bed: it neither sends nor takes grains, and a
  // cell once packed stays so (packed_) whatever g_pack does later.
  auto bed = [&](int i) { return packed_[i] || (is_active_[i] && g[i] >= gp_[i]); };
  // Face states: cell averages (godunov) or limited linear reconstructions (muscl), kept in
  // [0, g_pack] so that the flux below stays defined.
  const bool muscl = cfg_.scheme == "muscl";
  const Limiter minmod = cfg_.limiter == "minmod" ? Limiter::minmod : cfg_.limiter == "mc" ? Limiter::mc : Limiter::vanleer;
  for (int i = lo; i < hi; ++i) {
    double s = 0;
    if (muscl && is_active_[i] && i > 0 && i + 1 < cells_) s = limited_slope(g[i] - g[i - 1], g[i + 1] - g[i], minmod);
    else if (muscl && is_active_[i] && i == 0 && cells_ > 1) s = limited_slope(g[0] - gp_[0], g[1] - g[0], minmod);
    const double cap = is_active_[i] ? gp_[i] : 1.0;
    g_bot_[i] = std::clamp(g[i] - 0.5 * s, 0.0, cap);
    g_top_[i] = std::clamp(g[i] + 0.5 * s, 0.0, cap);
  }
  // Demand (what a cell can send down) and supply (what it can take) of the hindered flux
  // f(g) = g v (1 - g/g_p)^m, maximal at g* = g_p / (m + 1).
  auto f = [this](double gg, double v, double gp) { return gg >= gp ? 0.0 : gg * v * hindered_power(1.0 - gg / gp); };
  for (int i = lo; i < hi; ++i) {
    demand_[i] = 0;
    supply_[i] = -1;  // -1: empty cell, takes the donor's demand
    if (!is_active_[i]) continue;
    if (bed(i)) {
      supply_[i] = 0;
      continue;
    }
    const double gstar = gp_[i] / (m + 1);
    demand_[i] = f(std::min(g_bot_[i], gstar), v_[i], gp_[i]);
    supply_[i] = f(std::max(g_top_[i], gstar), v_[i], gp_[i]);
    // Within a forward-Euler stage of the known step, a cell takes no more than its room to its
    // packing fraction now: bounded whatever g_pack did since (a fall of chi, the grains' St),
    // where the reconstructed face state alone would overfill a cell whose g_pack just fell.
    if (step_s_ > 0) supply_[i] = std::min(supply_[i], (gp_[i] - g[i]) * dz_ / step_s_);
  }
  // Downward flux through the face below cell i (face i); faces 0 (floor) and N (top) are closed,
  // and so are faces lo (top of the bed for good) and hi (nothing above sends).
  std::fill(flux_.begin() + lo, flux_.begin() + hi + 1, 0.0);
  for (int i = std::max(lo + 1, 1); i < hi; ++i) {
    const double dem = demand_[i];  // donor: cell i (above face i), receiver: cell i-1
    if (dem == 0) continue;
    const double sup = supply_[i - 1];
    flux_[i] = sup < 0 ? dem : std::min(dem, sup);
  }
  // An open top: the uniform suspension above sends its demand, as far as the top cell takes it.
  if (inflow_.open && hi == cells_) {
    const double dem = f(std::min(inflow_.g, inflow_.gp / (m + 1)), inflow_.v, inflow_.gp), sup = supply_[cells_ - 1];
    flux_[cells_] = sup < 0 ? dem : std::min(dem, sup);
  }
  for (int i = lo; i < hi; ++i) {
    dg[i] = (flux_[i + 1] - flux_[i]) / dz_;
    // grains carried with the volume flux: number per envelope volume of the donor cell
    const double in = flux_[i + 1] > 0 ? flux_[i + 1] * (i + 1 < cells_ ? n[i + 1] / g[i + 1] : inflow_.n_over_g) : 0.0;
    const double out = flux_[i] > 0 ? flux_[i] * n[i] / g[i] : 0.0;
    dn[i] = (in - out) / dz_;
  }
  double source_total = 0;
  if (cfg_.solidification) {
    const double dT = std::min(cfg_.cooling_rate_k_s * t, cfg_.undercooling_max_k);
    const double dTdt = cfg_.cooling_rate_k_s * t < cfg_.undercooling_max_k ? cfg_.cooling_rate_k_s : 0.0;
    const double sig = cfg_.nucleation_spread_k;
    const double nuc = cfg_.nuclei_per_m3 / (std::sqrt(2 * kPi) * sig) *
                       std::exp(-0.5 * std::pow((dT - cfg_.nucleation_undercooling_k) / sig, 2)) * dTdt;
    const double v_tip = cfg_.growth_coefficient * dT * dT;
    const double v_nuc = kPi / 6 * std::pow(cfg_.nucleus_diameter_m, 3);
    for (int i = lo; i < hi; ++i) {
      // Growth and nucleation stop at the local packing fraction, and in the bed (solid growth
      // inside a packed bed is not tracked).
      const double room = !is_active_[i] ? 1.0 : bed(i) ? 0.0 : std::max(0.0, 1.0 - g[i] / gp_[i]);
      const double d = is_active_[i] ? d_[i] : cfg_.nucleus_diameter_m;
      double growth = n[i] * kPi * d * d * v_tip * room, nucleation = nuc * room;
      // nor more by growth and nucleation than the room the flux leaves it in the stage
      if (step_s_ > 0 && is_active_[i] && room > 0) {
        const double cap = std::max(0.0, (gp_[i] - g[i]) / step_s_ - dg[i]), want = growth + nucleation * v_nuc;
        if (want > cap) {
          growth *= cap / want;
          nucleation *= cap / want;
        }
      }
      dg[i] += growth + nucleation * v_nuc;
      dn[i] += nucleation;
      source_total += (growth + nucleation * v_nuc) * dz_;
    }
  }
  ydot[2 * cells_] = source_total;  // integrated solid source, for the mass balance check
  return 0;
}

void Column::update_range(const double* y) {
  // After rhs(t, y): is_active_ and gp_ hold this state's values over the range.
  const int lo = cfg_.active_range ? lo_ : 0, hi = cfg_.active_range ? hi_ : cells_;
  for (int i = lo; i < hi; ++i)
    if (is_active_[i] && y[i] >= gp_[i] * (1 - std::max(cfg_.packed_tolerance, 1e-9))) packed_[i] = 1;
  if (!cfg_.active_range) return;
  while (lo_ < cells_ && packed_[lo_]) ++lo_;
  if (!cfg_.solidification) {
    // Without sources grains only move down: nothing above the highest occupied cell moves.
    int top = lo_;
    for (int i = cells_ - 1; i >= lo_; --i)
      if (y[i] > kEmpty) {
        top = i + 1;
        break;
      }
    hi_ = std::max(top, lo_);
    for (int i = hi_; i < cells_; ++i) is_active_[i] = 0;  // stale beyond the range
  }
}

namespace {

struct Sundials {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  ~Sundials() {
    if (mem) ERKStepFree(&mem);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string(what) + " failed with SUNDIALS flag " + std::to_string(flag));
}

// ARKODE's own error print repeats what the failure message says (with less context).
void quiet_errors(int, const char*, const char*, char*, void*) {}

int rhs_adapter(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* col = static_cast<Column*>(user);
  try {
    if (col->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) != 0) {
      col->rhs_error = "packing fraction lookup failed";
      return -1;
    }
    return 0;
  } catch (const std::exception& e) {
    col->rhs_error = e.what();
    return -1;
  }
}

}  // namespace

Column::Interfaces Column::interfaces(const double* y) const {
  // Bed: from the floor, the packed cells and those within 5% of their packing fraction (with
  // a hindered exponent m > 1 the last few percent are approached slowly: consolidation).
  Interfaces at;
  while (at.top_bed < cells_ && (packed_[at.top_bed] || (is_active_[at.top_bed] && y[at.top_bed] >= 0.95 * gp_[at.top_bed])))
    ++at.top_bed;
  // Suspension top: the highest cell holding 1% of the largest suspended fraction.
  double g_susp = 0;
  for (int i = at.top_bed; i < cells_; ++i) g_susp = std::max(g_susp, y[i]);
  at.top_suspension = at.top_bed;
  if (g_susp > kEmpty) {
    at.top_suspension = cells_;
    while (at.top_suspension > at.top_bed && y[at.top_suspension - 1] < 0.01 * g_susp) --at.top_suspension;
  }
  return at;
}

// Packed: no suspension left above the bed (its top within two cells of the bed surface).
bool Column::is_packed(const Interfaces& at) const { return at.top_bed > 0 && at.top_suspension - at.top_bed <= 2; }

bool Column::is_settled(double t, const double* rates) const {
  // Nothing moves: after rhs(t, y) every rate is exactly zero (grains left above a bed packed for
  // good cannot move either), and no grain can nucleate or grow later (the cooling has stopped;
  // before the nucleation pulse its rate underflows to zero too).
  if (cfg_.solidification && cfg_.cooling_rate_k_s * t < cfg_.undercooling_max_k) return false;
  for (int k = 0; k < 2 * cells_; ++k)
    if (rates[k] != 0) return false;
  return true;
}

Column::Interfaces Column::record_report(double t, const double* y, const std::vector<double>& outs) {
  const Interfaces at = interfaces(y);
  sum_.bed_t.push_back(t);
  sum_.bed_h.push_back(at.top_bed * dz_);
  sum_.top_h.push_back(at.top_suspension * dz_);
  if (std::find(outs.begin(), outs.end(), t) != outs.end()) {
    Snapshot sn;
    sn.t = t;
    for (int i = 0; i < cells_; ++i) {
      sn.g.push_back(y[i]);
      sn.n.push_back(y[cells_ + i]);
      const bool act = is_active_[i];  // in the bed for good: its values when it packed
      sn.d.push_back(act ? d_[i] : 0.0);
      sn.g_pack.push_back(act ? gp_[i] : 0.0);
      sn.st.push_back(act ? st_[i] : 0.0);
      sn.packed.push_back(packed_[i]);
    }
    sum_.snapshots.push_back(std::move(sn));
  }
  return at;
}

Summary Column::run() {
  const auto wall0 = std::chrono::steady_clock::now();
  sum_ = Summary{};
  Summary& sum = sum_;
  lookups_ = rhs_calls_ = visits_ = 0;
  std::fill(packed_.begin(), packed_.end(), 0);
  lo_ = 0;
  hi_ = cells_;
  Sundials s;
  check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
  const int N = n_unknowns();
  s.y = N_VNew_Serial(N, s.ctx);
  std::vector<double> y0 = initial_state();
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(s.y));
  std::vector<double> ydot(N), g_prev(y0.begin(), y0.begin() + cells_);
  std::fill(gp_peak_.begin(), gp_peak_.end(), 0.0);
  rhs(0, y0.data(), ydot.data());
  for (int i = 0; i < cells_; ++i)
    if (is_active_[i] && y0[i] >= gp_[i])
      throw std::runtime_error("g_initial = " + std::to_string(cfg_.g_initial) + " is at or above the packing fraction " +
                               std::to_string(gp_[i]) + " of its grains (St " + std::to_string(st_[i]) + ", chi " +
                               std::to_string(chi_at(0)) + "): a suspension starts below it");
  update_range(y0.data());
  // Step for the next report interval: the CFL step of the largest grain speed (|f'| <= v for
  // m >= 1), that grain being the largest present plus what it can grow (tip speed A dT_max^2)
  // in the interval; and while the nucleation pulse passes, a tenth of its width in time.
  const double v_tip_max = cfg_.solidification ? cfg_.growth_coefficient * std::pow(cfg_.undercooling_max_k, 2) : 0.0;
  auto step_for = [&](const double* y, double t0, double interval) {
    double d_big = std::max(cfg_.d_initial_m, cfg_.nucleus_diameter_m);
    for (int i = 0; i < cells_; ++i)
      if (y[i] > kEmpty && y[cells_ + i] > 0) d_big = std::max(d_big, std::cbrt(6.0 * y[i] / (kPi * y[cells_ + i])));
    d_big = std::min(d_big + 2.0 * v_tip_max * interval, 0.999 * largest_tabulated_diameter());
    double v_max = 0, st_dummy = 0;
    settling(d_big, v_max, st_dummy);
    double h = cfl() * dz_ / v_max;
    if (cfg_.solidification && cfg_.cooling_rate_k_s > 0) {
      const double rate = cfg_.cooling_rate_k_s, sig = cfg_.nucleation_spread_k;
      const double t_nuc = cfg_.nucleation_undercooling_k / rate, width = 8 * sig / rate;
      const bool pulse = t0 < t_nuc + width && t0 + interval > t_nuc - width && t_nuc - width < cfg_.undercooling_max_k / rate;
      if (pulse) h = std::min(h, 0.1 * sig / rate);
    }
    return std::min(h, interval);
  };
  // SSP-RK3 (Shu-Osher): three forward-Euler stages in convex combination, so the bounds of the
  // forward-Euler step (0 <= g <= g_pack at the scheme's CFL limit) hold for the whole step.
  // The floor's start-up on finer sub-columns (startup.hpp), up to the first report at most.
  auto mass = [&](const double* y) {
    double m = 0;
    for (int i = 0; i < cells_; ++i) m += y[i] * dz_;
    return m;
  };
  sum.mass_initial = mass(y0.data());
  StartUp su;
  if (startup_applies(cfg_)) {
    // At most to half the first output time; the bed history starts where it ends.
    su = start_up(cfg_, table_, 0.5 * (cfg_.output_times_s.empty() ? cfg_.t_end_s : cfg_.output_times_s.front()), y0);
    std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(s.y));
    visits_ += su.cell_visits;
  }
  s.mem = ERKStepCreate(rhs_adapter, su.t, s.y, s.ctx);
  const double c[3] = {0, 1, 0.5}, A[9] = {0, 0, 0, 1, 0, 0, 0.25, 0.25, 0}, b[3] = {1.0 / 6, 1.0 / 6, 2.0 / 3};
  ARKodeButcherTable B = ARKodeButcherTable_Create(3, 3, 0, const_cast<double*>(c), const_cast<double*>(A), const_cast<double*>(b), nullptr);
  check(ERKStepSetTable(s.mem, B), "ERKStepSetTable");
  ARKodeButcherTable_Free(B);
  check(ERKStepSetUserData(s.mem, this), "ERKStepSetUserData");
  check(ERKStepSetErrHandlerFn(s.mem, quiet_errors, nullptr), "ERKStepSetErrHandlerFn");
  check(ERKStepSetMaxNumSteps(s.mem, 100000000), "ERKStepSetMaxNumSteps");
  const std::vector<double>& outs = cfg_.output_times_s;  // in (0, t_end], checked by the parser
  // Bed tracking on a fixed grid of 200 report times plus the outputs.
  std::vector<double> times;
  for (int k = 1; k <= 200; ++k) times.push_back(cfg_.t_end_s * k / 200);
  times.insert(times.end(), outs.begin(), outs.end());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  double t = su.t;
  bool settled = false;  // nothing moves any more: the remaining reports repeat the state
  int gap = cells_;      // cells between the bed and the suspension top at the last report
  for (double tout : times) {
    if (tout <= t) continue;  // within the start-up
    if (settled) {
      record_report(tout, N_VGetArrayPointer(s.y), outs);
      continue;
    }
    const double h = step_for(N_VGetArrayPointer(s.y), t, tout - t);
    check(ERKStepSetFixedStep(s.mem, h), "ERKStepSetFixedStep");
    set_step(h);
    const double t_before = t;
    auto fail = [&](int flag) {
      throw std::runtime_error("time integration failed between t = " + std::to_string(t_before) + " and " + std::to_string(tout) +
                               " s (SUNDIALS flag " + std::to_string(flag) + ")" + (rhs_error.empty() ? "" : ": " + rhs_error));
    };
    // Close to packed, one step at a time, so that the time to pack is that of its step; else
    // in chunks of kChunk steps (the interfaces cross at most a CFL number of cells a step, so
    // not into that zone unseen), after each of which the bed packed for good and the active
    // range are updated and a column that has settled stops stepping (is_settled): the same
    // cadence whatever the report grid, so that t_end changes neither the answer nor the work.
    while (t < tout * (1 - 1e-15)) {
      const bool near = sum.time_to_pack_s < 0 && gap <= 12;
      const double t_stop = near ? tout : std::min(tout, t + kChunk * h);
      check(ERKStepSetStopTime(s.mem, t_stop), "ERKStepSetStopTime");
      if (const int flag = ERKStepEvolve(s.mem, t_stop, s.y, &t, near ? ARK_ONE_STEP : ARK_NORMAL); flag < 0) fail(flag);
      double* y = N_VGetArrayPointer(s.y);
      rhs(t, y, ydot.data());
      if (near) {
        const Interfaces at = interfaces(y);
        gap = at.top_suspension - at.top_bed;
        if (is_packed(at)) sum.time_to_pack_s = t;
        continue;
      }
      if (t_stop >= tout) break;
      update_range(y);
      rhs(t, y, ydot.data());  // the rates after the range moved
      if (is_settled(t, ydot.data())) break;  // the state at tout is this one
      const Interfaces at = interfaces(y);
      gap = at.top_suspension - at.top_bed;
    }
    t = tout;
    const double* y = N_VGetArrayPointer(s.y);
    // Bounds: never negative, never above the local packing fraction, except in the bed when
    // g_pack fell below what it holds; no NaN.
    rhs(t, y, ydot.data());  // refreshes the cell sizes and packing fractions
    double gmin = 0, over = 0;
    int worst = -1;
    for (int i = 0; i < cells_; ++i) {
      if (!std::isfinite(y[i]) || !std::isfinite(y[cells_ + i]))
        throw std::runtime_error("non-finite state in cell " + std::to_string(i) + " at t = " + std::to_string(t) + " s");
      gmin = std::min(gmin, y[i]);
      if (is_active_[i] && !packed_[i] && i >= lo_ && i < hi_) {
        // A cell fills up to its g_pack, which may have been higher earlier in the interval
        // (the highest any stage saw), or holds what it held (a bed whose g_pack fell).
        const double r = y[i] / std::max(gp_peak_[i], g_prev[i]);
        if (r > over) {
          over = r;
          worst = i;
        }
      }
    }
    sum.min_g = std::min(sum.min_g, gmin);
    sum.max_g_over_pack = std::max(sum.max_g_over_pack, over);
    if (gmin < -1e-12 || over > 1 + 1e-9)
      throw std::runtime_error("bounds violated at t = " + std::to_string(t) + " s: min g = " + std::to_string(gmin) +
                               ", max g/g_pack = " + std::to_string(over) + (worst >= 0 ? " in cell " + std::to_string(worst) : "") +
                               (cfg_.cfl > (cfg_.scheme == "muscl" ? 0.5 : 1.0)
                                    ? " (cfl " + std::to_string(cfl()) + " is above the scheme's stable limit " + (cfg_.scheme == "muscl" ? "0.5" : "1") + ")"
                                    : std::string(" (the scheme's bounds failed: an error of mushy1d; please report it with the case file)")));
    update_range(y);
    std::copy(y, y + cells_, g_prev.begin());
    for (int i = 0; i < cells_; ++i) gp_peak_[i] = is_active_[i] ? gp_[i] : 0.0;
    const Interfaces at = record_report(t, y, outs);
    gap = at.top_suspension - at.top_bed;
    if (sum.time_to_pack_s < 0 && is_packed(at)) sum.time_to_pack_s = t;  // packed within the first interval
    rhs(t, y, ydot.data());
    settled = is_settled(t, ydot.data());
  }
  const double* y = N_VGetArrayPointer(s.y);
  sum.mass_final = mass(y);
  sum.mass_sources = y[2 * cells_];
  const double ref = std::max(sum.mass_initial + sum.mass_sources, 1e-300);
  sum.mass_error_rel = std::abs(sum.mass_final - sum.mass_initial - sum.mass_sources) / ref;
  sum.final_bed_height_m = sum.bed_h.empty() ? 0 : sum.bed_h.back();
  for (int i = 0; i < cells_; ++i) sum.nuclei_per_m2 += y[cells_ + i] * dz_;
  ERKStepGetNumSteps(s.mem, &sum.steps);
  sum.steps += su.steps;
  sum.startup_levels = su.levels;
  ERKStepGetNumRhsEvals(s.mem, &sum.rhs_evals);
  sum.lookups = lookups_;
  sum.rhs_calls = rhs_calls_;
  sum.cell_visits = visits_;
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return sum;
}

}  // namespace mushy
