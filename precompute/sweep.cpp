// SPDX-License-Identifier: BSD-3-Clause
// gp_sweep: run a sweep of DEM cases (shapes x Stokes numbers x replicas), spread over MPI
// ranks, resumable, and turn the results into a grainpack table (docs/dem_case_format.md).
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef GRAINPACK_HAVE_MPI
#include <mpi.h>
#endif

#include <CLI/CLI.hpp>
#include <charconv>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "git_version.h"
#include "keyvalue.hpp"
#include <nlohmann/json.hpp>

#include "dem/case_file.hpp"
#include "dem/liquid.hpp"
#include "dem/run.hpp"
#include "dem/run_rules.hpp"
#include "grainpack/version.h"
#include "sweep/plan.hpp"
#include "sweep/rules.hpp"
#include "table.hpp"

namespace fs = std::filesystem;
using namespace grainpack;

namespace {

// The file in a sweep's out_dir where gp_sweep build --refine writes the nodes it adds.
constexpr const char* kAddedNodes = "build_nodes.sweep";

struct Sweep {
  std::string path, base_text, out_dir, table_path;
  int replicas = 1;
  std::string family;                  // dendritic | globular, written to the table header
  std::string uncertainty;             // what the replica sd leaves out (systematic errors), for the header
  std::string partial;                 // set: a partial table of the finished nodes (what is left out)
  std::vector<std::pair<std::string, std::string>> build_meta;  // gp_sweep build: the target, its cost, the builds behind it
  std::vector<std::string> shapes;     // override lines "k=v k=v": the chi axis
  std::vector<double> drag_times;      // one St node per drag time (liquid-free model)
  std::vector<std::string> st_nodes;   // or one St node per override line (liquid model)
  bool node_rules = false;             // node_rules = table: each node's numerical inputs from sweep::node_rules
  double extent_lo = -3, extent_hi = 1;  // log10 St extent when there is one St node
};

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p + ": cannot open");
  std::ostringstream b;
  b << in.rdbuf();
  return b.str();
}

Sweep read_sweep(const std::string& path) {
  Sweep s;
  s.path = path;
  const fs::path dir = fs::path(path).parent_path();
  for (const kv::Field& f : kv::read_fields(slurp(path), path, {"vary", "st_node"})) {
    const std::string& k = f.key;
    const std::string& v = f.value;
    if (k == "base") s.base_text = slurp((dir / v).string());
    else if (k == "out_dir") s.out_dir = (dir / v).string();
    else if (k == "table") s.table_path = (dir / v).string();
    else if (k == "replicas") s.replicas = static_cast<int>(f.integer(1, 10000));
    else if (k == "vary") s.shapes.push_back(v);
    else if (k == "st_node") s.st_nodes.push_back(v);
    else if (k == "uncertainty") s.uncertainty = v;
    else if (k == "node_rules") {
      if (v != "table" && v != "none") f.fail("must be table (the builder's rules for each node, docs/table_builder.md) or none");
      s.node_rules = v == "table";
    }
    else if (k == "family") {
      if (v != "dendritic" && v != "globular") f.fail("must be dendritic or globular");
      s.family = v;
    } else if (k == "drag_times_s") {
      for (double d : f.list()) {
        if (!(d > 0)) f.fail("drag times must be > 0");
        s.drag_times.push_back(d);
      }
    } else if (k == "log10_st_extent") {
      const auto e = f.numbers<2>();
      if (e[0] > e[1]) f.fail("need 'lo hi' with lo <= hi");
      s.extent_lo = e[0];
      s.extent_hi = e[1];
    } else f.fail("unknown key (base, out_dir, table, family, uncertainty, replicas, node_rules, vary, st_node, drag_times_s, log10_st_extent)");
  }
  if (s.base_text.empty() || s.out_dir.empty() || s.shapes.empty()) throw std::runtime_error(path + ": needs base, out_dir and vary");
  if (!s.st_nodes.empty() && !s.drag_times.empty()) throw std::runtime_error(path + ": give the St axis by st_node or by drag_times_s, not both");
  if (s.st_nodes.empty() && s.drag_times.empty()) s.drag_times.push_back(-1);  // the base case's own drag time
  // The nodes gp_sweep build --refine added (its lines, after the sweep's own).
  const std::string added = (fs::path(s.out_dir) / kAddedNodes).string();
  if (fs::exists(added))
    for (const kv::Field& f : kv::read_fields(slurp(added), added, {"vary", "st_node"})) {
      if (f.key == "vary") s.shapes.push_back(f.value);
      else if (f.key == "st_node") s.st_nodes.push_back(f.value);
      else f.fail("holds only the vary and st_node lines gp_sweep build --refine added");
    }
  return s;
}

struct Job {
  std::string name, text;
  int shape, st, seed;
};

// Base text with some keys replaced (or appended).
std::string override_keys(std::string text, const std::map<std::string, std::string>& kv) {
  std::istringstream in(text);
  std::string line, out;
  std::map<std::string, std::string> left = kv;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos && line.find('#') > eq) {
      std::string k = line.substr(0, eq);
      k.erase(k.find_last_not_of(" \t") + 1);
      k.erase(0, k.find_first_not_of(" \t"));
      if (left.count(k)) {
        out += k + " = " + left[k] + "\n";
        left.erase(k);
        continue;
      }
    }
    out += line + "\n";
  }
  for (const auto& [k, v] : left) out += k + " = " + v + "\n";
  return out;
}

// "k=v k=v" override tokens; tag: the values joined by '_'.
std::map<std::string, std::string> overrides_of(const Sweep& s, const std::string& line, std::string* tag) {
  std::map<std::string, std::string> kv;
  std::istringstream vs(line);
  std::string tok, named;
  while (vs >> tok) {
    const auto eq = tok.find('=');
    if (eq == std::string::npos || eq == 0) throw std::runtime_error(s.path + ": vary and st_node need key=value tokens, got '" + tok + "'");
    const std::string k = tok.substr(0, eq);
    std::string v = tok.substr(eq + 1);
    if (k == "name") {  // the jobs' name part, not a case key
      if (v.empty() || v.find_first_of("/\\") != std::string::npos) throw std::runtime_error(s.path + ": bad name '" + v + "'");
      named = v;
      continue;
    }
    if (tag) *tag += (tag->empty() ? "" : "_") + v;
    std::replace(v.begin(), v.end(), ',', ' ');  // omega_d=2.5,7.5,... : a list value
    kv[k] = v;
  }
  if (tag && !named.empty()) *tag = named;
  return kv;
}

std::size_t n_st(const Sweep& s) { return s.st_nodes.empty() ? s.drag_times.size() : s.st_nodes.size(); }

// The sweep's lines parsed once: each shape's and each St node's overrides and name part.
struct NodeLines {
  std::vector<std::map<std::string, std::string>> shape_kv, st_kv;
  std::vector<std::string> shape_tag, st_tag;
  std::map<std::string, std::string> base_kv;  // the base case's keys (for the node rules)
};

NodeLines node_lines(const Sweep& s) {
  NodeLines L;
  for (const kv::Field& f : kv::read_fields(s.base_text, "base case", {})) L.base_kv[f.key] = f.value;
  for (const auto& line : s.shapes) {
    std::string tag;
    L.shape_kv.push_back(overrides_of(s, line, &tag));
    L.shape_tag.push_back(tag);
  }
  for (std::size_t b = 0; b < n_st(s); ++b) {
    std::string node;
    if (!s.st_nodes.empty()) L.st_kv.push_back(overrides_of(s, s.st_nodes[b], &node));
    else L.st_kv.push_back(s.drag_times[b] > 0 ? std::map<std::string, std::string>{{"drag_time_s", std::to_string(s.drag_times[b])}}
                                                : std::map<std::string, std::string>{});
    L.st_tag.push_back(s.st_nodes.empty() ? "tau" + std::to_string(b) : node);
  }
  return L;
}

// A key's value as node (a, b)'s lines give it, else the base case's ("" if neither sets it).
std::string line_or_base(const NodeLines& L, std::size_t a, std::size_t b, const std::string& key) {
  for (const auto* kv : {&L.st_kv[b], &L.shape_kv[a], &L.base_kv})
    if (kv->count(key)) return kv->at(key);
  return "";
}

// Node b's Stokes number as its lines give it (for the node rules).
double node_stokes(const Sweep& s, const NodeLines& L, std::size_t a, std::size_t b) {
  const std::string v = line_or_base(L, a, b, "stokes_number");
  if (v.empty()) throw std::runtime_error(s.path + ": node_rules = table needs each St node's stokes_number");
  return std::stod(v);
}

// One job: the base case, then the node rules (node_rules = table), the shape's line, the St
// node's line, the seed.
Job job_of(const Sweep& s, const NodeLines& L, std::size_t a, std::size_t b, int seed) {
  std::map<std::string, std::string> all;
  if (s.node_rules) {
    all = sweep::node_rules(node_stokes(s, L, a, b));
    const std::string shape = line_or_base(L, a, b, "shape"), scaling = line_or_base(L, a, b, "scaling");
    for (const auto& [k, v] : sweep::shape_rules(shape, scaling == "grain")) all[k] = v;
  }
  for (const auto* kv : {&L.shape_kv[a], &L.st_kv[b]})
    for (const auto& [k, v] : *kv) all[k] = v;
  all["seed"] = std::to_string(seed);
  all["vtk"] = "false";
  Job j;
  j.name = L.shape_tag[a] + "_" + L.st_tag[b] + "_s" + std::to_string(seed);
  j.text = override_keys(s.base_text, all);
  j.shape = static_cast<int>(a);
  j.st = static_cast<int>(b);
  j.seed = seed;
  return j;
}

std::vector<Job> jobs_of(const Sweep& s) {
  const NodeLines L = node_lines(s);
  std::vector<Job> jobs;
  // Replica-major order, so that a partial sweep already covers every node once; within a
  // replica, St node by St node in the sweep file's order.
  for (int r = 1; r <= s.replicas; ++r)
    for (std::size_t b = 0; b < n_st(s); ++b)
      for (std::size_t a = 0; a < L.shape_kv.size(); ++a) jobs.push_back(job_of(s, L, a, b, r));
  // Then the replicas gp_sweep build added beyond them (a result, a checkpoint or a lock on disk).
  for (std::size_t b = 0; b < n_st(s); ++b)
    for (std::size_t a = 0; a < L.shape_kv.size(); ++a)
      for (int r = s.replicas + 1;; ++r) {
        Job j = job_of(s, L, a, b, r);
        const std::string prefix = (fs::path(s.out_dir) / j.name).string();
        if (!fs::exists(prefix + ".result.json") && !fs::exists(prefix + ".ckpt") && !fs::exists(prefix + ".lock")) break;
        jobs.push_back(std::move(j));
      }
  return jobs;
}

dem::Case case_of(const Sweep& s, const Job& j) {
  dem::Case c = dem::parse_case(j.text, s.path + " [" + j.name + "]");
  c.measurement.output_prefix = (fs::path(s.out_dir) / j.name).string();
  return c;
}

// Stokes number of the DEM's liquid: Stokes drag with relaxation time tau gives v_sed = g tau
// and Eq. (9) St = rho_s d v / (9 mu) = 2 tau v / d = 2 g tau^2 / d.
// With a liquid, St is Eq. 9 on the case's own grain and fluid (the groups every result records),
// not the background drag's.
double st_of(const dem::Case& c) {
  if (dem::has_liquid(c)) return c.groups.stokes;
  return 2.0 * c.integration.gravity_m_s2 * c.integration.drag_time_s * c.integration.drag_time_s / c.grain.d_env_m;
}

using dem::RunState;

// The state of the run at prefix (dem/run_rules.hpp); for a result that does not count, why in `why`.
RunState run_state(const std::string& prefix, double& g, double& se, double& chi, std::string& status, std::string& why) {
  const dem::RunVerdict v = dem::judge_run(prefix);
  g = v.g, se = v.g_se, chi = v.chi, status = v.status, why = v.why;
  return v.state;
}

// Whether the file at path holds text but for its producer and date lines (which say when and by
// which build it was written, not what it holds).
bool same_but_provenance(const std::string& path, const std::string& text) {
  std::ifstream in(path);
  if (!in) return false;
  std::ostringstream old;
  old << in.rdbuf();
  const auto strip = [](const std::string& all) {
    std::istringstream is(all);
    std::string line, kept;
    while (std::getline(is, line))
      if (line.rfind("# producer:", 0) != 0 && line.rfind("# date:", 0) != 0) kept += line + '\n';
    return kept;
  };
  return strip(old.str()) == strip(text);
}

// The runs that count, by node: each shape's chi, each St node's log10 St, the g of every replica.
struct NodeRuns {
  std::vector<double> chi, log10_st;
  std::vector<std::vector<double>> g;  // [shape * n_st + node]
  std::vector<std::string> fluid;      // each St node's fluid, as its runs resolved it
  bool liquid = false;
};

// What an St node's runs settled in: the groups' density ratio, the fluid, the release, and the
// density scaling where the node rules set one (the table's st_node_fluids header).
std::string fluid_of(const dem::Case& c) {
  if (!dem::has_liquid(c)) return "no liquid (background drag time " + std::to_string(c.integration.drag_time_s) + " s)";
  char b[256];
  std::snprintf(b, sizeof b, "density_ratio %.4g, fluid %s (%.4g kg/m3, %.4g Pa s), release %s", c.groups.density_ratio,
                dem::to_string(c.liquid.fluid).c_str(), c.liquid.fluid_density_kg_m3, c.liquid.fluid_viscosity_pa_s,
                dem::to_string(c.scene.release).c_str());
  std::string out = b;
  if (c.integration.inertia_scale != 1) out += ", inertia_scale " + std::to_string(c.integration.inertia_scale).substr(0, 6);
  return out;
}

NodeRuns collect_node_runs(const Sweep& s, const std::vector<Job>& jobs) {
  const std::size_t ns = n_st(s), na = s.shapes.size();
  NodeRuns r{std::vector<double>(na, -1), std::vector<double>(ns, NAN), std::vector<std::vector<double>>(na * ns),
             std::vector<std::string>(ns), false};
  for (const auto& j : jobs) {
    const dem::Case c = case_of(s, j);
    double g, se, chi;
    std::string status, why;
    const RunState state = run_state(c.measurement.output_prefix, g, se, chi, status, why);
    if (state != RunState::counts) {
      if (state == RunState::not_counted) std::fprintf(stderr, "skipping %s: %s\n", j.name.c_str(), why.c_str());
      continue;
    }
    r.liquid = dem::has_liquid(c);
    r.chi[j.shape] = chi;
    // log10 St to 1e-9: the groups' St comes back from a viscosity solve with rounding noise,
    // and a node given as stokes_number = 10 should read 1, not 0.9999999999999991.
    const double l = std::round(std::log10(st_of(c)) * 1e9) / 1e9;
    double& node = r.log10_st[j.st];
    if (std::isfinite(node) && std::abs(node - l) > 1e-6)
      throw std::runtime_error("St node " + std::to_string(j.st) + " has St = " + std::to_string(std::pow(10, node)) +
                               " for one shape and " + std::to_string(std::pow(10, l)) + " for '" + s.shapes[j.shape] +
                               "': a table node needs one St for every shape (give it by stokes_number)");
    node = l;
    if (r.fluid[j.st].empty()) r.fluid[j.st] = fluid_of(c);
    r.g[j.shape * n_st(s) + j.st].push_back(g);
  }
  return r;
}

// The nodes into a table: shapes by chi, St nodes by St, each node's replica mean, sd and count.
// st_order and shape_order: the nodes' places in the sweep file, in the table's order.
detail::TableData table_of(const Sweep& s, const NodeRuns& r, std::vector<std::size_t>& shape_order, std::vector<std::size_t>& st_order) {
  const std::size_t ns = n_st(s), na = s.shapes.size();
  st_order.resize(ns);
  for (std::size_t b = 0; b < ns; ++b) {
    st_order[b] = b;
    if (!std::isfinite(r.log10_st[b])) throw std::runtime_error("no finished result at St node " + std::to_string(b));
  }
  std::sort(st_order.begin(), st_order.end(), [&](auto x, auto y) { return r.log10_st[x] < r.log10_st[y]; });
  shape_order.resize(na);
  for (std::size_t a = 0; a < na; ++a) shape_order[a] = a;
  std::sort(shape_order.begin(), shape_order.end(), [&](auto x, auto y) { return r.chi[x] < r.chi[y]; });
  detail::TableData t;
  for (std::size_t a : shape_order) {
    if (r.chi[a] < 0) throw std::runtime_error("no finished result for '" + s.shapes[a] + "'");
    t.chi.push_back(r.chi[a]);
  }
  for (std::size_t b : st_order) t.log10_st.push_back(r.log10_st[b]);
  t.g.assign(na * ns, 0);
  t.g_std.assign(na * ns, 0);
  t.n_runs.assign(na * ns, 0);
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t b = 0; b < ns; ++b) {
      const auto& v = r.g[shape_order[i] * ns + st_order[b]];
      if (v.empty()) throw std::runtime_error("no finished result for '" + s.shapes[shape_order[i]] + "' at St node " + std::to_string(b));
      double m = 0, q = 0;
      for (double x : v) m += x;
      m /= v.size();
      for (double x : v) q += (x - m) * (x - m);
      const std::size_t k = t.index(i, b);
      t.g[k] = m;
      t.g_std[k] = v.size() > 1 ? std::sqrt(q / (v.size() - 1)) : 0;
      t.n_runs[k] = static_cast<int>(v.size());
    }
  t.log10_st_lo = ns == 1 ? s.extent_lo : t.log10_st.front();
  t.log10_st_hi = ns == 1 ? s.extent_hi : t.log10_st.back();
  return t;
}

// The table's header: what it holds, how it was made, by which build and command.
void describe_table(detail::TableData& t, const Sweep& s, const NodeRuns& runs, const std::vector<std::size_t>& shape_order,
                    const std::vector<std::size_t>& st_order, const std::string& command) {
  const bool liquid = runs.liquid;
  std::string shapes;
  for (std::size_t a : shape_order) shapes += (shapes.empty() ? "" : "; ") + s.shapes[a];
  std::string base;
  for (char ch : s.base_text) base += ch == '\n' ? std::string(" | ") : std::string(1, ch);
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  t.meta = {{"quantity", "g: envelope packing fraction of the sedimented bed [-], Voronoi, Eq. (10) in Omega"}};
  if (!s.family.empty()) t.meta.push_back({"family", s.family});
  if (!s.uncertainty.empty()) t.meta.push_back({"uncertainty", s.uncertainty});
  if (!s.partial.empty()) t.meta.push_back({"partial", s.partial});
  if (liquid) {
    t.meta.push_back({"axes", "chi = d_env/l_env (linear); log10_st = log10 of Eq. (9)'s St on each run's own grain and fluid (single-grain settling speed, or the free-fall speed with release = free_fall)"});
    t.meta.push_back({"source", "DEM: gp_dem (libgrainpack precompute), frictional clumped spheres settling in a liquid (buoyancy, added mass, Appendix A drag relative to the slab-mean liquid, hindered settling, wet restitution), friction and dry restitution calibrated on the sphere experiments of Olmedilla et al., PRE 97, 012910 (2018) (docs/validation.md sections 9-10)"});
  } else {
    t.meta.push_back({"axes", "chi = d_env/l_env (linear); log10_st = log10 of St = 2 g tau^2 / d_env of the DEM's Stokes drag"});
    t.meta.push_back({"source", "DEM: gp_dem (libgrainpack precompute), frictionless clumped spheres, Kelvin-Voigt contacts at critical damping, background Stokes drag; the paper's low-St protocol (Olmedilla et al., PRE 97, 012910, 2018)"});
  }
  t.meta.push_back({"g_std", "sample standard deviation over replicas (different seeds); n_runs = replica count; runs stopped at rest, or at their time limit with at most 5 % of the grains awake or with g_omega moved by less than its standard error over the last fifth of the run"});
  std::string nodes, fluids;
  for (std::size_t b : st_order) {
    nodes += (nodes.empty() ? "" : "; ") + (s.st_nodes.empty() ? std::string("base") : s.st_nodes[b]);
    char st[48];
    std::snprintf(st, sizeof st, "log10_st %.6g: ", runs.log10_st[b]);
    fluids += (fluids.empty() ? "" : "; ") + std::string(st) + runs.fluid[b];
  }
  const std::vector<std::pair<std::string, std::string>> rest = {
      {"shapes", shapes},
      {"st_nodes", nodes},
      {"st_node_fluids", fluids},
      {"seeds", s.build_meta.empty() ? "1.." + std::to_string(s.replicas) : "1..n_runs at each node"},
      {"dem_base_case", base},
      {"producer", std::string("gp_sweep, libgrainpack ") + GP_VERSION_STRING + " git " + GRAINPACK_GIT_DESCRIBE},
      {"command", command},
      {"date", date}};
  t.meta.insert(t.meta.end(), rest.begin(), rest.end());
  t.meta.insert(t.meta.end() - 3, s.build_meta.begin(), s.build_meta.end());  // before producer, command, date
  if (st_order.size() == 1) t.meta.push_back({"st_dependence", "one St node: the table is flat in St over log10_st_extent (the paper: weak St dependence at low St)"});
}

void make_table(const Sweep& s, const std::vector<Job>& jobs, const std::string& command) {
  const NodeRuns runs = collect_node_runs(s, jobs);
  std::vector<std::size_t> shape_order, st_order;
  detail::TableData t = table_of(s, runs, shape_order, st_order);
  describe_table(t, s, runs, shape_order, st_order, command);
  // A table whose data and header are those already on disk is left as it is: rerunning a finished
  // sweep (a resumed worker does) must not turn a shipped table's checksum over its date alone.
  const std::string text = detail::format_table(t);
  if (same_but_provenance(s.table_path, text)) {
    std::printf("%s: up to date (%zu chi x %zu St nodes), left as it is\n", s.table_path.c_str(), t.chi.size(), t.log10_st.size());
    return;
  }
  detail::write_file_atomic(s.table_path, text);
  std::printf("wrote %s: %zu chi x %zu St nodes\n", s.table_path.c_str(), t.chi.size(), t.log10_st.size());
}

// A table of the nodes finished so far, for inspection (leave-one-out, pictures) while a sweep
// runs: the shapes with a finished run, and the St nodes finished for every one of them. Not a
// table to ship (its header says what it leaves out).
void make_partial_table(const Sweep& s, const std::vector<Job>& jobs, const std::string& out, const std::string& command) {
  const std::size_t ns = n_st(s), na = s.shapes.size();
  std::vector<std::vector<int>> done(na, std::vector<int>(ns, 0));
  for (const auto& j : jobs) {
    double g_node, se, ch;
    std::string status, why;
    if (run_state(case_of(s, j).measurement.output_prefix, g_node, se, ch, status, why) == RunState::counts) done[j.shape][j.st] = 1;
  }
  std::vector<std::size_t> shapes, nodes;
  for (std::size_t a = 0; a < na; ++a)
    if (std::count(done[a].begin(), done[a].end(), 1) > 0) shapes.push_back(a);
  for (std::size_t b = 0; b < ns; ++b)
    if (!shapes.empty() && std::all_of(shapes.begin(), shapes.end(), [&](std::size_t a) { return done[a][b] == 1; })) nodes.push_back(b);
  if (shapes.size() < 2 || nodes.empty())
    throw std::runtime_error("no partial table: it needs two shapes finished at one St node or more");
  Sweep sub = s;
  sub.table_path = out;
  sub.shapes.clear();
  sub.st_nodes.clear();
  sub.drag_times.clear();
  for (std::size_t a : shapes) sub.shapes.push_back(s.shapes[a]);
  for (std::size_t b : nodes) (s.st_nodes.empty() ? sub.drag_times.push_back(s.drag_times[b]) : sub.st_nodes.push_back(s.st_nodes[b]));
  std::vector<Job> kept;
  for (const auto& j : jobs) {
    const auto ia = std::find(shapes.begin(), shapes.end(), static_cast<std::size_t>(j.shape));
    const auto ib = std::find(nodes.begin(), nodes.end(), static_cast<std::size_t>(j.st));
    if (ia == shapes.end() || ib == nodes.end()) continue;
    Job k = j;
    k.shape = static_cast<int>(ia - shapes.begin());
    k.st = static_cast<int>(ib - nodes.begin());
    kept.push_back(k);
  }
  sub.partial = "yes: " + std::to_string(shapes.size()) + " of " + std::to_string(na) + " shapes, " + std::to_string(nodes.size()) +
                " of " + std::to_string(ns) + " St nodes, the runs finished when it was written; not a table to ship";
  make_table(sub, kept, command);
}

// Several processes may share one sweep (one per core, or one started later beside a running
// one): each takes a job under an exclusive lock on its <prefix>.lock file, which the kernel
// drops when the process ends, however it ends (kill -9 included), so no lock outlives its run.
class JobLock {
 public:
  explicit JobLock(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot open the job's lock file: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err != EWOULDBLOCK) throw std::runtime_error(path + ": cannot lock the job: " + std::strerror(err));
    }
  }
  ~JobLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock; the empty file stays
  }
  JobLock(const JobLock&) = delete;
  JobLock& operator=(const JobLock&) = delete;
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Each job with its state: done (g and status; whether it counts), started (a checkpoint), or to do.
void list_jobs(const Sweep& s, const std::vector<Job>& jobs, bool json) {
  int done = 0;
  std::map<std::string, int> versions;
  for (const auto& j : jobs) {
    const dem::Case c = case_of(s, j);
    const dem::RunVerdict v = dem::judge_run(c.measurement.output_prefix);
    const char* state = v.state != RunState::none ? "done" : fs::exists(c.measurement.output_prefix + ".ckpt") ? "started" : "to_do";
    done += v.state != RunState::none;
    if (v.state != RunState::none) ++versions[v.code_version.empty() ? "(not recorded)" : v.code_version];
    if (json) {
      nlohmann::ordered_json o = {{"name", j.name}, {"state", state}, {"counts", v.state == RunState::counts}, {"prefix", c.measurement.output_prefix}};
      if (v.state != RunState::none) {
        o["g"] = v.g, o["g_se"] = v.g_se, o["chi"] = v.chi, o["status"] = v.status, o["code_version"] = v.code_version;
        if (!v.why.empty()) o["why"] = v.why;
      }
      std::printf("%s\n", o.dump().c_str());
    } else if (v.state != RunState::none) {
      std::printf("%-40s done  g = %.4f  %s%s\n", j.name.c_str(), v.g, v.status.c_str(),
                  v.state == RunState::counts ? "" : ("  NOT COUNTED: " + v.why + " (delete its result to rerun)").c_str());
    } else {
      std::printf("%-40s %s\n", j.name.c_str(), state[0] == 's' ? "started" : "to do");
    }
  }
  if (json) return;
  std::printf("%d of %zu jobs done\n", done, jobs.size());
  // Chaotic runs agree with another build's only statistically: say which builds the table rests on.
  std::string made_by;
  for (const auto& [v, n] : versions) made_by += (made_by.empty() ? "" : ", ") + v + " (" + std::to_string(n) + ")";
  if (!versions.empty()) std::printf("made by %zu code version%s: %s\n", versions.size(), versions.size() > 1 ? "s" : "", made_by.c_str());
}

// This rank's jobs (job k on rank k mod size), each under its lock. A job that stops on an error
// (a blow-up, a failed placement) is reported and skipped; the others still run. Returns the
// number that failed.
int run_jobs(const std::vector<Job>& jobs, const Sweep& s, int rank, int size) {
  int failed = 0;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (static_cast<int>(k % size) != rank) continue;
    const dem::Case c = case_of(s, jobs[k]);
    try {
      const std::string result = c.measurement.output_prefix + ".result.json";
      bool done_before = fs::exists(result);
      std::optional<JobLock> lock;  // a finished job is only read: no lock
      if (!done_before) {
        lock.emplace(c.measurement.output_prefix + ".lock");
        if (!lock->held()) {
          std::fprintf(stderr, "[rank %d] job %zu/%zu %s: running in another process, skipped\n", rank, k + 1, jobs.size(), jobs[k].name.c_str());
          continue;
        }
        done_before = fs::exists(result);  // finished by another process meanwhile
      }
      if (!done_before) std::fprintf(stderr, "[rank %d] job %zu/%zu %s\n", rank, k + 1, jobs.size(), jobs[k].name.c_str());
      const auto r = dem::run_case(c, true);
      std::fprintf(stderr, done_before ? "[rank %d] %s: done before (%s, g = %.4f)\n" : "[rank %d] %s: %s g = %.4f\n", rank,
                   jobs[k].name.c_str(), r.status.c_str(), r.region.g);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "[rank %d] %s: FAILED: %s\n", rank, jobs[k].name.c_str(), e.what());
      ++failed;
    }
  }
  if (failed > 0) std::fprintf(stderr, "[rank %d] %d job(s) failed; their checkpoints are kept\n", rank, failed);
  return failed;
}

// ---- gp_sweep build: replicas where a node's standard error is above the target, cheapest first ----

struct BuildOptions {
  sweep::PlanInputs plan;
  double budget_core_s = INFINITY;  // the table's whole cost, every finished run of the sweep counted
  int max_runs = 64;                // a node's cap (a node whose sd will not settle)
  bool plan_only = false;           // --plan: report the plan, run nothing
  int refine = 0;                   // --refine N: add up to N nodes where the leave-one-out misses
  bool table_only = false;          // --table-only: write the table from the runs on disk, run nothing
};

// Whether another process holds the job's lock (a run in progress there).
bool running_elsewhere(const std::string& prefix) {
  if (!fs::exists(prefix + ".lock")) return false;
  JobLock probe(prefix + ".lock");
  return !probe.held();
}

// Every node's runs on disk: seeds 1, 2, ... up to the first one neither finished nor running
// (next_seed: the seed a new run of the node takes); done: the jobs with a result.
std::vector<sweep::NodeRuns> node_states(const Sweep& s, const NodeLines& L, int max_runs, std::vector<int>& next_seed,
                                         std::vector<Job>& done, std::map<std::string, int>& versions) {
  std::vector<sweep::NodeRuns> nodes;
  next_seed.clear(), done.clear(), versions.clear();
  for (std::size_t b = 0; b < n_st(s); ++b)
    for (std::size_t a = 0; a < L.shape_kv.size(); ++a) {
      sweep::NodeRuns n;
      n.shape = static_cast<int>(a), n.st = static_cast<int>(b);
      int seed = 1;
      for (;; ++seed) {
        const Job j = job_of(s, L, a, b, seed);
        const std::string prefix = (fs::path(s.out_dir) / j.name).string();
        const dem::RunVerdict v = dem::judge_run(prefix);
        if (v.state == RunState::none) {
          if (seed <= max_runs && running_elsewhere(prefix)) {
            ++n.pending;
            continue;
          }
          break;
        }
        done.push_back(j);
        ++versions[v.code_version.empty() ? "(not recorded)" : v.code_version];
        n.cost_core_s.push_back(v.core_s);
        if (v.state == RunState::counts) n.g.push_back(v.g);
        else ++n.not_counted, n.why_not = v.why;
      }
      next_seed.push_back(seed);
      nodes.push_back(n);
    }
  return nodes;
}

std::string node_name(const NodeLines& L, const sweep::NodeRuns& n) { return L.shape_tag[n.shape] + "_" + L.st_tag[n.st]; }

// One line of the build's progress: stdout, and appended to <out_dir>/<sweep>.progress.tsv (the
// cost against the table's error as the build goes).
void report_progress(const Sweep& s, const NodeLines& L, const std::vector<sweep::NodeRuns>& nodes, const sweep::Plan& p,
                     const BuildOptions& o, int rank) {
  int runs = 0;
  for (const auto& n : nodes) runs += static_cast<int>(n.cost_core_s.size());
  std::printf("[build %d] %d runs, %.3f core-h spent%s; se <= %.4f at %d of %zu nodes; se max %.4f (%s), rms %.4f; "
              "to go ~%d runs, ~%.2f core-h\n",
              rank, runs, p.core_s_spent / 3600,
              std::isfinite(o.budget_core_s) ? (" of " + std::to_string(o.budget_core_s / 3600).substr(0, 5)).c_str() : "", o.plan.target_se,
              p.nodes_met, nodes.size(), p.se_max, p.worst >= 0 ? node_name(L, nodes[p.worst]).c_str() : "-", p.se_rms, p.runs_left,
              p.core_s_left / 3600);
  std::fflush(stdout);
  if (o.plan_only) return;
  // One progress file a sweep (two families may share an out_dir and their sphere runs).
  const std::string path = (fs::path(s.out_dir) / (fs::path(s.path).stem().string() + ".progress.tsv")).string();
  const bool fresh = !fs::exists(path);
  std::ofstream log(path, std::ios::app);
  if (fresh) log << "# date\truns\tcore_h_spent\ttarget_se\tnodes_met\tnodes\tse_max\tse_rms\truns_to_go\tcore_h_to_go\n";
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  log << date << '\t' << runs << '\t' << p.core_s_spent / 3600 << '\t' << o.plan.target_se << '\t' << p.nodes_met << '\t'
      << nodes.size() << '\t' << p.se_max << '\t' << p.se_rms << '\t' << p.runs_left << '\t' << p.core_s_left / 3600 << '\n';
}

// Runs one job under its lock; false if another process took it first.
bool run_build_job(const Sweep& s, const Job& j, int rank) {
  const dem::Case c = case_of(s, j);
  JobLock lock(c.measurement.output_prefix + ".lock");
  if (!lock.held() || fs::exists(c.measurement.output_prefix + ".result.json")) return false;
  std::fprintf(stderr, "[build %d] %s\n", rank, j.name.c_str());
  try {
    const auto r = dem::run_case(c, true);
    std::fprintf(stderr, "[build %d] %s: %s g = %.4f\n", rank, j.name.c_str(), r.status.c_str(), r.region.g);
  } catch (const std::exception& e) {
    // A run that fails leaves no result: the node would pick it again, so the build stops here.
    throw std::runtime_error(j.name + ": FAILED: " + e.what() + " (its checkpoint is kept)");
  }
  return true;
}

// The build's loop: plan, run the node the plan names, again, until every node meets the target,
// the budget is spent or the rest is running elsewhere. Returns whether every node met it.
bool build_table(const Sweep& s, const BuildOptions& o, int rank, std::vector<Job>& done, std::map<std::string, int>& versions,
                 sweep::Plan& plan) {
  const NodeLines L = node_lines(s);
  for (;;) {
    std::vector<int> next_seed;
    const auto nodes = node_states(s, L, o.max_runs, next_seed, done, versions);
    plan = sweep::make_plan(nodes, o.plan);
    report_progress(s, L, nodes, plan, o, rank);
    if (o.plan_only) return plan.nodes_met == static_cast<int>(nodes.size());
    if (plan.next < 0) {
      // What is left runs elsewhere: wait for it, since a finished run may leave its node short.
      const bool pending = std::any_of(nodes.begin(), nodes.end(), [](const sweep::NodeRuns& n) { return n.pending > 0; });
      if (!pending) return plan.nodes_met == static_cast<int>(nodes.size());
      ::sleep(2);
      continue;
    }
    const auto& n = nodes[plan.next];
    // A node whose runs mostly do not count would take runs to the cap: its case needs fixing.
    if (n.not_counted >= 2 && n.not_counted > static_cast<int>(n.g.size()))
      throw std::runtime_error(node_name(L, n) + ": " + std::to_string(n.not_counted) + " of " + std::to_string(n.cost_core_s.size()) +
                               " runs do not count (the last: " + n.why_not + "); the build stops: fix the node's case (gp_sweep case)");
    if (next_seed[plan.next] > o.max_runs) {
      std::fprintf(stderr, "[build %d] %s: %d runs, the cap (--max-runs); stopping\n", rank, node_name(L, n).c_str(), o.max_runs);
      return false;
    }
    if (plan.core_s_spent + plan.nodes[plan.next].cost_core_s > o.budget_core_s) {
      std::fprintf(stderr, "[build %d] budget spent: %.3f core-h, the next run (%s) ~%.0f core-s\n", rank, plan.core_s_spent / 3600,
                   node_name(L, n).c_str(), plan.nodes[plan.next].cost_core_s);
      return false;
    }
    run_build_job(s, job_of(s, L, n.shape, n.st, next_seed[plan.next]), rank);
  }
}

// gp_sweep table (or the end of a run): the table once every job is done, or (--partial) the
// nodes finished so far; rank 0 writes it.
void write_table(const Sweep& s, const std::vector<Job>& all_jobs, const std::string& cmd, const std::string& sweep_path,
                 const std::string& partial_out, int rank) {
  if (rank != 0) return;
  if (cmd == "table" && !partial_out.empty()) {
    make_partial_table(s, all_jobs, partial_out, "gp_sweep table " + sweep_path + " --partial " + partial_out);
    return;
  }
  if (s.table_path.empty()) throw std::runtime_error(sweep_path + ": no table key: nothing to write");
  int left = 0;
  for (const auto& j : all_jobs) left += !fs::exists(case_of(s, j).measurement.output_prefix + ".result.json");
  if (cmd == "run" && left > 0)
    std::fprintf(stderr, "table not written: %d of %zu jobs of the sweep to do\n", left, all_jobs.size());
  else
    make_table(s, all_jobs, std::string("gp_sweep table ") + sweep_path);
}

// ---- gp_sweep build --refine: a node more where the leave-one-out misses by more than the noise ----

// After every node met the target: the intervals whose interior node the neighbours' straight
// line misses (sweep::refinements, p < 0.01), a node added in each (appended to
// OUT_DIR/build_nodes.sweep), at most `left` of them. Returns how many it added.
int refine_nodes(const Sweep& s, const std::vector<Job>& done, int left) {
  const NodeRuns runs = collect_node_runs(s, done);
  std::vector<std::size_t> shape_order, st_order;
  const detail::TableData t = table_of(s, runs, shape_order, st_order);
  std::vector<double> se(t.g.size());
  for (std::size_t k = 0; k < se.size(); ++k) se[k] = t.g_std[k] / std::sqrt(std::max(1, t.n_runs[k]));
  int added = 0;
  std::ofstream out((fs::path(s.out_dir) / kAddedNodes).string(), std::ios::app);
  for (const auto& f : sweep::refinements(t.chi, t.log10_st, t.g, se, 0.01)) {
    if (added >= left) break;
    const auto& order = f.axis == 0 ? shape_order : st_order;
    const auto& lines = f.axis == 0 ? s.shapes : s.st_nodes;
    std::string why;
    const std::string line = sweep::line_between(lines[order[f.lo]], lines[order[f.hi]], why);
    std::printf("[build] %s node %d misses the line between its neighbours (chi^2 %.1f over %d rows, p = %.2g): %s\n",
                f.axis == 0 ? "shape" : "St", f.node, f.chi2, f.rows, f.p, line.empty() ? ("no node added: " + why).c_str() : ("adding " + line).c_str());
    if (line.empty()) continue;
    out << (f.axis == 0 ? "vary = " : "st_node = ") << line << "\n";
    ++added;
  }
  return added;
}

// gp_sweep build's end: the table from every run so far, its header saying what the target was,
// whether each node met it, what the runs cost and which builds made them.
void write_built_table(Sweep s, const BuildOptions& o, const std::vector<Job>& done, const std::map<std::string, int>& versions,
                       const sweep::Plan& plan, const std::string& sweep_path) {
  if (s.table_path.empty()) throw std::runtime_error(sweep_path + ": no table key: nothing to write");
  for (const auto& e : plan.nodes)
    if (e.runs == 0) {
      std::fprintf(stderr, "table not written: a node has no run that counts yet\n");
      return;
    }
  std::string made_by;
  for (const auto& [v, n] : versions) made_by += (made_by.empty() ? "" : "; ") + v + " (" + std::to_string(n) + " runs)";
  char target[256];
  std::snprintf(target, sizeof target, "g_std/sqrt(n_runs) <= %g at %d of %zu nodes (largest %.4f); %.2f core-h over %zu runs", o.plan.target_se,
                plan.nodes_met, plan.nodes.size(), plan.se_max, plan.core_s_spent / 3600, done.size());
  s.build_meta = {{"target_se", target}, {"code_versions", made_by}};
  if (versions.size() > 1) std::fprintf(stderr, "warning: the table's runs were made by %zu code versions: %s\n", versions.size(), made_by.c_str());
  char cmd[160];
  std::snprintf(cmd, sizeof cmd, "gp_sweep build %s --target-se %g", sweep_path.c_str(), o.plan.target_se);
  make_table(s, done, cmd);
}

// The command line: what each subcommand reads.
struct Cli {
  std::string sweep_path, job_name, partial_out;
  std::vector<std::string> only;
  bool list_json = false;
  BuildOptions build;
  double budget_core_h = INFINITY;
};

void add_build_command(CLI::App& app, Cli& c) {
  auto* b = app.add_subcommand("build", "add replicas where a node's standard error of the mean is above --target-se, cheapest "
                                        "information first, until every node meets it or the budget is spent; resumes, shares "
                                        "the sweep with other processes or MPI ranks; then writes the table");
  b->add_option("sweep", c.sweep_path, "sweep file")->required()->check(CLI::ExistingFile);
  b->add_option("--target-se", c.build.plan.target_se, "target standard error of each node's mean g")->required()->check(CLI::Range(1e-6, 1.0));
  b->add_option("--budget-core-hours", c.budget_core_h, "the table's whole cost, every finished run counted (default: none)")
      ->check(CLI::PositiveNumber);
  b->add_option("--min-runs", c.build.plan.min_runs, "fewest runs a node may stop at [3]")->check(CLI::Range(2, 1000));
  b->add_option("--max-runs", c.build.max_runs, "most runs a node may take [64]")->check(CLI::Range(2, 10000));
  b->add_flag("--plan", c.build.plan_only, "report the plan (nodes meeting the target, runs and core-hours to go) and run nothing");
  b->add_flag("--table-only", c.build.table_only, "write the table from the runs on disk with the build's header, run nothing "
                                                 "(exit 4 if a node misses the target)");
  b->add_option("--refine", c.build.refine, "once every node meets the target, add up to N St or shape nodes (in all) where a node "
                                             "misses the line between its neighbours by more than the noise, then build them too [0]")
      ->check(CLI::Range(0, 100));
}

void add_commands(CLI::App& app, Cli& c) {
  app.require_subcommand(1);
  for (const auto& [name, what] : {std::pair<const char*, const char*>{"run", "run the jobs not yet done, then write the table"},
                                   {"table", "write the table from the finished results"},
                                   {"list", "list the jobs and their state (done, started, to do)"}})
    app.add_subcommand(name, what)->add_option("sweep", c.sweep_path, "sweep file")->required()->check(CLI::ExistingFile);
  auto* case_cmd = app.add_subcommand("case", "print one job's case file (to inspect it, or to run it alone with gp_dem)");
  case_cmd->add_option("sweep", c.sweep_path, "sweep file")->required()->check(CLI::ExistingFile);
  case_cmd->add_option("job", c.job_name, "job name (gp_sweep list)")->required();
  add_build_command(app, c);
  app.get_subcommand("run")->add_option("--only", c.only, "run only the jobs whose name contains one of these (repeatable); "
                                                          "the table is written once every job is done");
  app.get_subcommand("list")->add_option("--only", c.only, "list only the jobs whose name contains one of these");
  app.get_subcommand("list")->add_flag("--json", c.list_json,
                                       "one JSON object a line per job: name, state (done | started | to_do), counts, g, g_se, chi, "
                                       "status, why (not counted), code_version, prefix; scripts read which runs count from it");
  app.get_subcommand("table")->add_option("--partial", c.partial_out,
                                          "write a table of the nodes finished so far to this file instead (for inspection)");
}

// gp_sweep build: the loop on every rank, then rank 0 writes the table from the final state.
int run_build(Sweep s, Cli c, int rank) {
  c.build.budget_core_s = c.budget_core_h * 3600;
  std::vector<Job> done;
  std::map<std::string, int> versions;
  sweep::Plan plan;
  if (c.build.table_only) c.build.plan_only = true;
  bool met = build_table(s, c.build, rank, done, versions, plan);
  if (c.build.table_only) {
    if (rank == 0) write_built_table(s, c.build, done, versions, plan, c.sweep_path);
    return met ? 0 : 4;
  }
  if (c.build.plan_only) return 0;
  // Refinement is rank 0's (one writer of the added lines); the others stop at the first table.
  for (int left = c.build.refine; met && left > 0 && rank == 0;) {
    const int added = refine_nodes(s, done, left);
    if (added == 0) break;
    left -= added;
    s = read_sweep(c.sweep_path);
    met = build_table(s, c.build, rank, done, versions, plan);
  }
#ifdef GRAINPACK_HAVE_MPI
  MPI_Barrier(MPI_COMM_WORLD);
  BuildOptions final_state = c.build;
  final_state.plan_only = true;
  if (rank == 0) build_table(s, final_state, rank, done, versions, plan);
#endif
  if (rank == 0) write_built_table(s, c.build, done, versions, plan, c.sweep_path);
  return met ? 0 : 4;
}

int run_command(const Cli& c, const std::string& cmd, int rank, int size) {
  int rc = 0;
  const Sweep s = read_sweep(c.sweep_path);
  const auto all_jobs = jobs_of(s);
  std::vector<Job> jobs;
  for (const auto& j : all_jobs)
    if (c.only.empty() || std::any_of(c.only.begin(), c.only.end(), [&](const std::string& o) { return j.name.find(o) != std::string::npos; }))
      jobs.push_back(j);
  if (std::error_code ec; fs::create_directories(s.out_dir, ec), ec)
    throw std::runtime_error(s.out_dir + ": cannot create the sweep's output folder (out_dir of " + c.sweep_path + "): " + ec.message());
  if (cmd == "case" && rank == 0) {
    const auto it = std::find_if(all_jobs.begin(), all_jobs.end(), [&](const Job& j) { return j.name == c.job_name; });
    if (it == all_jobs.end()) throw std::runtime_error(c.sweep_path + ": no job named '" + c.job_name + "' (gp_sweep list)");
    case_of(s, *it);  // the text parses
    std::printf("%s", it->text.c_str());
  }
  if (cmd == "list" && rank == 0) list_jobs(s, jobs, c.list_json);
  if (cmd == "run") {
    if (run_jobs(jobs, s, rank, size) > 0) rc = 3;
#ifdef GRAINPACK_HAVE_MPI
    MPI_Barrier(MPI_COMM_WORLD);
#endif
  }
  if (cmd == "build") rc = run_build(s, c, rank);
  if (cmd == "table" || (cmd == "run" && !s.table_path.empty())) write_table(s, all_jobs, cmd, c.sweep_path, c.partial_out, rank);
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  int rank = 0, size = 1;
#ifdef GRAINPACK_HAVE_MPI
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
#endif
  int rc = 0;
  CLI::App app{"gp_sweep: a sweep of DEM cases over shapes, Stokes numbers and replicas, resumable; "
               "mpirun -np N gp_sweep run ... spreads the jobs over ranks (docs/dem_case_format.md)"};
  Cli cli;
  add_commands(app, cli);
  try {
    app.parse(argc, argv);
    rc = run_command(cli, app.get_subcommands().front()->get_name(), rank, size);
  } catch (const CLI::ParseError& e) {
    rc = rank == 0 ? app.exit(e) : (e.get_exit_code() != 0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gp_sweep: %s\n", e.what());
    rc = 1;
  }
#ifdef GRAINPACK_HAVE_MPI
  MPI_Finalize();
#endif
  return rc;
}
