// SPDX-License-Identifier: BSD-3-Clause
#include "rules.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <sstream>
#include <stdexcept>

namespace grainpack::sweep {

namespace {
std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
}  // namespace

std::map<std::string, std::string> node_rules(double st) {
  if (!(st > 0) || !std::isfinite(st)) throw std::invalid_argument("node rules need a Stokes number > 0, got " + number(st));
  // Implicit dashpots at 0.14 of the contact time: the same g as the explicit step at t_c/20
  // (docs/validation.md section 18) in a third of the steps.
  std::map<std::string, std::string> r = {{"implicit_dashpot", "true"}, {"dt_fraction", "0.14"}};
  // Below St = 10 sleeping freezes creeping grains (docs/validation.md section 13).
  if (st < kNoSleepStokes) r["sleep"] = "false", r["stop_scope"] = "all";
  // On the viscous plateau (St <= 0.01: no shape's g depends on St, docs/validation.md
  // sections 16-17 and 19) the inertia is scaled up to St = 0.01's, and the multirate span K
  // shrinks as 1/sqrt(s) to keep its span in time (docs/dem_case_format.md, inertia_scale).
  const double s = st < kPlateauStokes ? kPlateauStokes / st : 1;
  if (s > 1) r["inertia_scale"] = number(s);
  r["free_flight_steps"] = std::to_string(std::max(1L, std::lround(32 / std::sqrt(s))));
  return r;
}

// A sweep line's tokens, name included.
std::map<std::string, std::string> shape_rules(const std::string& shape, bool grain_scaling) {
  const double kn = shape == "sphere" ? 5e4 : shape == "globular" ? 1e5 : shape == "dendrite" ? 4e5 : 0;
  if (kn == 0) return {};
  if (!grain_scaling) return {{"kn_impact_n_m", number(kn)}};
  return {{"kn_impact_ratio", number(kn / (1484 * 7.7e-3 * 3.13 * 3.13))}};
}

namespace {

std::map<std::string, std::string> line_tokens(const std::string& line) {
  std::map<std::string, std::string> kv;
  std::istringstream in(line);
  for (std::string tok; in >> tok;)
    if (const auto eq = tok.find('='); eq != std::string::npos) kv[tok.substr(0, eq)] = tok.substr(eq + 1);
  return kv;
}

std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

}  // namespace

// The line halfway between two sweep lines that differ in one numeric key (geometric for
// stokes_number), named after them; "" and why if they differ otherwise.
std::string line_between(const std::string& a, const std::string& b, std::string& why) {
  auto ta = line_tokens(a), tb = line_tokens(b);
  const std::string name = ta.count("name") ? ta["name"] : "node";
  ta.erase("name"), tb.erase("name");
  std::string key;
  int differing = 0;
  for (const auto& [k, v] : ta)
    if (!tb.count(k) || tb[k] != v) key = k, ++differing;
  for (const auto& kv : tb) differing += ta.count(kv.first) == 0 ? 2 : 0;
  double va = 0, vb = 0;
  bool numeric = differing == 1;
  try {
    if (numeric) va = std::stod(ta[key]), vb = std::stod(tb[key]);
  } catch (const std::exception&) {
    numeric = false;
  }
  if (!numeric || (key == "stokes_number" && !(va > 0 && vb > 0))) {
    why = "the lines '" + a + "' and '" + b + "' differ in more than one numeric key (another fluid or shape family)";
    return "";
  }
  const double mid = key == "stokes_number" ? std::sqrt(va * vb) : 0.5 * (va + vb);
  // The name's stem: "dendrite50" -> "dendrite", "st1e-3" -> "st" (a number's exponent goes too).
  std::string prefix = name;
  auto numeric_tail = [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)) || ch == '-' || ch == '.'; };
  for (bool more = true; more;) {
    while (!prefix.empty() && numeric_tail(prefix.back())) prefix.pop_back();
    more = prefix.size() > 1 && prefix.back() == 'e' && std::isdigit(static_cast<unsigned char>(prefix[prefix.size() - 2]));
    if (more) prefix.pop_back();
  }
  if (prefix.empty()) prefix = key == "stokes_number" ? "st" : "shape";
  ta[key] = short_number(mid);
  std::string line = "name=";
  line += prefix;
  line += short_number(mid);
  for (const auto& [k, v] : ta) {
    line += ' ';
    line += k;
    line += '=';
    line += v;
  }
  return line;
}

}  // namespace grainpack::sweep
