// SPDX-License-Identifier: BSD-3-Clause
// DEM checkpoints: the full state in a checksummed binary file, written atomically.
#include "system.hpp"

#include "resolve.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "table.hpp"  // write_file_atomic

namespace grainpack::dem {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
// K3: the wall time and list builds of the run so far, so that they add up over restarts.
// K2: contact records carry their impact damping ratio. K1: friction springs only. All read.
constexpr char kMagic[8] = {'G', 'P', 'D', 'E', 'M', 'C', 'K', '3'};
constexpr char kMagicV2[8] = {'G', 'P', 'D', 'E', 'M', 'C', 'K', '2'};
constexpr char kMagicV1[8] = {'G', 'P', 'D', 'E', 'M', 'C', 'K', '1'};
template <class T>
void put(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void get(const std::string& s, std::size_t& pos, T& v, const std::string& path) {
  if (pos + sizeof v > s.size()) throw std::runtime_error(path + ": checkpoint truncated");
  std::memcpy(&v, s.data() + pos, sizeof v);
  pos += sizeof v;
}
}  // namespace

void System::save(const std::string& path) const {
  // Between flight boundaries the fliers are ahead of the others in time: no state to save.
  if (!synchronous())
    throw std::logic_error("checkpoint requested at step " + std::to_string(stats_.steps) +
                           ", inside a free flight (save at a multiple of free_flight_steps)");
  std::string s(kMagic, 8);
  put(s, case_hash(case_));
  put(s, static_cast<std::uint64_t>(bodies_.size()));
  put(s, stats_.steps);
  put(s, stats_.time);
  put(s, stats_.max_overlap_frac);
  put(s, stats_.wakeups);
  put(s, stats_.contact_evals);
  put(s, stats_.wall_s);
  put(s, stats_.list_builds);
  for (const auto& b : bodies_) {
    for (int k = 0; k < 3; ++k) put(s, b.x[k]);
    for (int k = 0; k < 3; ++k) put(s, b.v[k]);
    for (int k = 0; k < 3; ++k) put(s, b.L[k]);
    put(s, b.q.w());
    put(s, b.q.x());
    put(s, b.q.y());
    put(s, b.q.z());
    put(s, b.asleep);
    put(s, b.calm_steps);
  }
  if (memory_) {  // (checkpoints without contact memory keep the earlier layout)
    put(s, static_cast<std::uint64_t>(history_.records().size()));
    for (const auto& sp : history_.records()) {
      put(s, sp.key);
      for (int k = 0; k < 3; ++k) put(s, sp.xi[k]);
      put(s, sp.zeta);
    }
  }
  std::uint64_t sum = 1469598103934665603ULL;
  for (char ch : s) sum = (sum ^ static_cast<unsigned char>(ch)) * 1099511628211ULL;
  put(s, sum);
  detail::write_file_atomic(path, s);
}

bool System::is_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, 8);
  return in.gcount() == 8 &&
         (std::memcmp(head, kMagic, 8) == 0 || std::memcmp(head, kMagicV2, 8) == 0 || std::memcmp(head, kMagicV1, 8) == 0);
}

void System::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open checkpoint");
  const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const bool v1 = s.size() >= 16 && std::memcmp(s.data(), kMagicV1, 8) == 0;
  const bool v2 = s.size() >= 16 && std::memcmp(s.data(), kMagicV2, 8) == 0;
  if (s.size() < 16 || (std::memcmp(s.data(), kMagic, 8) != 0 && !v1 && !v2))
    throw std::runtime_error(path + ": not a grainpack DEM checkpoint");
  std::uint64_t sum = 1469598103934665603ULL;
  for (std::size_t k = 0; k + 8 < s.size() + 0 && k < s.size() - 8; ++k) sum = (sum ^ static_cast<unsigned char>(s[k])) * 1099511628211ULL;
  std::uint64_t stored;
  std::memcpy(&stored, s.data() + s.size() - 8, 8);
  if (sum != stored) throw std::runtime_error(path + ": checkpoint checksum mismatch (corrupt file)");
  std::size_t pos = 8;
  std::uint64_t hash, n;
  get(s, pos, hash, path);
  // The hash of the resolved case, or of the case text as versions before 0.3 wrote it.
  if (hash != case_hash(case_) && hash != legacy_case_hash(case_))
    throw std::runtime_error(path + ": checkpoint belongs to a different case");
  get(s, pos, n, path);
  if (n != static_cast<std::uint64_t>(case_.scene.n_grains)) throw std::runtime_error(path + ": grain count differs");
  get(s, pos, stats_.steps, path);
  get(s, pos, stats_.time, path);
  get(s, pos, stats_.max_overlap_frac, path);
  get(s, pos, stats_.wakeups, path);
  get(s, pos, stats_.contact_evals, path);
  stats_.wall_s = 0;
  stats_.list_builds = 0;
  if (!v1 && !v2) {
    get(s, pos, stats_.wall_s, path);
    get(s, pos, stats_.list_builds, path);
  }
  bodies_.assign(n, Body{});
  for (auto& b : bodies_) {
    for (int k = 0; k < 3; ++k) get(s, pos, b.x[k], path);
    for (int k = 0; k < 3; ++k) get(s, pos, b.v[k], path);
    for (int k = 0; k < 3; ++k) get(s, pos, b.L[k], path);
    double w, x, y, z;
    get(s, pos, w, path);
    get(s, pos, x, path);
    get(s, pos, y, path);
    get(s, pos, z, path);
    b.q = Quaterniond(w, x, y, z);
    get(s, pos, b.asleep, path);
    get(s, pos, b.calm_steps, path);
  }
  reset_derived();
  if (memory_) {
    std::uint64_t ns;
    get(s, pos, ns, path);
    const std::size_t record = v1 ? 32 : 40;
    if (ns > (s.size() - pos) / record) throw std::runtime_error(path + ": checkpoint truncated (springs)");
    history_.records().resize(ns);
    for (auto& sp : history_.records()) {
      get(s, pos, sp.key, path);
      for (int k = 0; k < 3; ++k) get(s, pos, sp.xi[k], path);
      sp.zeta = grain_contact_.damping.dry_ratio;
      if (!v1) get(s, pos, sp.zeta, path);
    }
  }
  history_.index();
  for (std::size_t g = 0; g < n; ++g) poses_.update_world(g, bodies_[g]);
}
}  // namespace grainpack::dem
