// SPDX-License-Identifier: BSD-3-Clause
// Grain templates for the DEM.
#include "grain.hpp"

#include <omp.h>

#include <map>
#include <mutex>
#include <tuple>
#include <unordered_map>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "geometry.hpp"

namespace grainpack::dem {
namespace {

constexpr double kPi = std::numbers::pi;
using Eigen::Vector3d;

void finish(GrainTemplate& g) {
  g.bounding_radius = 0;
  g.max_sphere_radius = 0;
  for (const auto& s : g.spheres) {
    g.bounding_radius = std::max(g.bounding_radius, s.pos.norm() + s.radius);
    g.max_sphere_radius = std::max(g.max_sphere_radius, s.radius);
  }
  g.build_grid();
}

// Second moments of a star-shaped triangulated polyhedron about the origin, by tetrahedra
// (origin, a, b, c): covariance C = det/120 (sum_i v_i v_i^T + (sum v)(sum v)^T).
struct Moments {
  double volume = 0;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  void add_triangle(const Vector3d& a, const Vector3d& b, const Vector3d& c) {
    const double det = std::abs(a.dot(b.cross(c)));
    volume += det / 6.0;
    const Vector3d s = a + b + c;
    cov += det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  Vector3d principal_inertia() const {  // diagonal in the symmetric frames used here
    const Eigen::Matrix3d I = cov.trace() * Eigen::Matrix3d::Identity() - cov;
    return I.diagonal();
  }
};

}  // namespace

void GrainTemplate::build_grid() {
  // Clusters: spheres binned on a coarse grid of pitch ~ bounding radius / 2.5, reordered by bin.
  {
    const double pitch = std::max(bounding_radius / 2.5, 2.0 * max_sphere_radius);
    const int m = std::max(1, static_cast<int>(std::ceil(2.0 * bounding_radius / pitch)));
    auto bin = [&](const Vector3d& p) {
      auto c = [&](double v) { return std::clamp(static_cast<int>((v + bounding_radius) / pitch), 0, m - 1); };
      return (c(p.z()) * m + c(p.y())) * m + c(p.x());
    };
    std::stable_sort(spheres.begin(), spheres.end(),
                     [&](const Sphere& a, const Sphere& b) { return bin(a.pos) < bin(b.pos); });
    clusters.clear();
    for (std::size_t k = 0; k < spheres.size();) {
      std::size_t e = k;
      const int b = bin(spheres[k].pos);
      Vector3d c = Vector3d::Zero();
      while (e < spheres.size() && bin(spheres[e].pos) == b) c += spheres[e++].pos;
      c /= double(e - k);
      double r = 0;
      for (std::size_t j = k; j < e; ++j) r = std::max(r, (spheres[j].pos - c).norm() + spheres[j].radius);
      clusters.push_back({c, r, static_cast<int>(k), static_cast<int>(e)});
      k = e;
    }
  }
  cell = std::max(4.0 * max_sphere_radius, 1e-12);  // 2x the contact range: 2x2x2 cells cover it
  grid_lo = Vector3d::Constant(-bounding_radius);
  const int n = std::max(1, static_cast<int>(std::ceil(2.0 * bounding_radius / cell)));
  nx = ny = nz = n;
  std::vector<int> count(static_cast<std::size_t>(n) * n * n + 1, 0);
  auto cell_of = [&](const Vector3d& p) {
    auto clampi = [&](double v) { return std::clamp(static_cast<int>((v) / cell), 0, n - 1); };
    const Vector3d q = p - grid_lo;
    return (clampi(q.z()) * n + clampi(q.y())) * n + clampi(q.x());
  };
  for (const auto& s : spheres) ++count[cell_of(s.pos) + 1];
  cell_start.assign(count.size(), 0);
  for (std::size_t c = 1; c < count.size(); ++c) cell_start[c] = cell_start[c - 1] + count[c];
  cell_items.assign(spheres.size(), 0);
  std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
  for (std::size_t k = 0; k < spheres.size(); ++k) cell_items[fill[cell_of(spheres[k].pos)]++] = static_cast<int>(k);
}

GrainTemplate make_sphere(double d_env) {
  GrainTemplate g;
  g.description = "sphere";
  g.spheres = {{Vector3d::Zero(), 0.5 * d_env}};
  g.volume = kPi / 6.0 * d_env * d_env * d_env;
  g.d_env = g.l_env = d_env;
  g.chi = g.psi = 1.0;
  g.inertia_per_mass = Vector3d::Constant(0.1 * d_env * d_env);  // (2/5) R^2
  finish(g);
  return g;
}

GrainTemplate make_globular(double xi, double d_env) {
  const detail::ShapeParams p = detail::globular_shape(xi);  // d_mrk = 1
  const double scale = d_env / std::cbrt(6.0 * p.volume / kPi);  // d_mrk in metres
  GrainTemplate g;
  g.description = "globular xi=" + std::to_string(xi);
  const double r = std::numbers::sqrt2 / 2.0 * xi * scale;
  for (int axis = 0; axis < 3; ++axis)
    for (int sgn : {-1, 1}) {
      Vector3d c = Vector3d::Zero();
      c[axis] = sgn * r;
      g.spheres.push_back({c, 0.5 * scale});
      if (xi == 0) break;
    }
  if (xi == 0) g.spheres.resize(1);
  g.volume = p.volume * scale * scale * scale;
  g.d_env = d_env;
  g.l_env = p.l_env * scale;
  g.chi = p.chi;
  g.psi = p.psi;
  // Octahedral symmetry: isotropic inertia I = (2/3) int |x|^2 dm.
  g.inertia_per_mass = Vector3d::Constant(2.0 / 3.0 * p.r2_moment / p.volume * scale * scale);
  finish(g);
  return g;
}

GrainTemplate make_spheroid(double aspect, double d_env, int n_spheres) {
  if (n_spheres < 1) throw std::invalid_argument("spheroid needs n_spheres >= 1");
  const detail::ShapeParams p = detail::spheroid_shape(aspect);  // semi-axes (aspect, 1, 1)
  const double b = 0.5 * d_env / std::cbrt(aspect), a = aspect * b;
  GrainTemplate g;
  g.description = "spheroid aspect=" + std::to_string(aspect) + " clumped by " + std::to_string(n_spheres);
  // Inscribed sphere at axial x: radius b sqrt(1 - x^2/(a^2 - b^2)) while |x| <= a - b^2/a.
  const double xmax = a - b * b / a;
  for (int k = 0; k < n_spheres; ++k) {
    const double x = n_spheres == 1 ? 0.0 : -xmax + 2.0 * xmax * k / (n_spheres - 1);
    const double rad = aspect == 1.0 ? b : b * std::sqrt(std::max(0.0, 1.0 - x * x / (a * a - b * b)));
    g.spheres.push_back({Vector3d(x, 0, 0), rad});
  }
  g.volume = 4.0 / 3.0 * kPi * a * b * b;
  g.d_env = d_env;
  g.l_env = 2 * a;
  g.chi = p.chi;
  g.psi = p.psi;
  g.inertia_per_mass = Vector3d(0.4 * b * b, 0.2 * (a * a + b * b), 0.2 * (a * a + b * b));
  finish(g);
  return g;
}

namespace {

// Dendrite with cube half-side 1 (unit frame): the 24 triangular faces as (apex, b1, b2).
struct Face {
  Vector3d apex, b1, b2, normal;  // outward unit normal
  double offset;                  // plane n.x = offset
  int pyramid;
};

std::vector<Face> dendrite_faces(double h) {
  std::vector<Face> faces;
  int pyr = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int sgn : {-1, 1}) {
      Vector3d apex = Vector3d::Zero();
      apex[axis] = sgn * (1 + h);
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      const double cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Vector3d p = Vector3d::Zero(), q = Vector3d::Zero();
        p[axis] = q[axis] = sgn;
        p[a1] = cu[k];
        p[a2] = cv[k];
        q[a1] = cu[(k + 1) % 4];
        q[a2] = cv[(k + 1) % 4];
        Vector3d n = (p - apex).cross(q - apex).normalized();
        if (n.dot(apex) < 0) n = -n;
        faces.push_back({apex, p, q, n, n.dot(apex), pyr});
      }
      ++pyr;
    }
  return faces;
}

// Sphere centres for radius r (unit frame): a tip sphere at distance inset r from the four faces
// of each pyramid, then triangular-lattice points on each face moved inset r inward, kept if
// inset r inside all four planes of their pyramid and at least 2r from every centre already
// placed. inset = 1: internally tangent (the paper); inset = 0: centred on the surface.
std::vector<Vector3d> dendrite_centres(const std::vector<Face>& faces, double r, double inset) {
  std::vector<Vector3d> out;
  // The accepted centres hashed on a grid of cell 2r: a candidate closer than 2r to one of them
  // has it in its own cell or the 26 around (the same test as against every centre, faster).
  const double cell = 2 * r;
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  auto cell_key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    constexpr std::int64_t off = 1 << 20;
    return (static_cast<std::uint64_t>(x + off) << 42) | (static_cast<std::uint64_t>(y + off) << 21) | static_cast<std::uint64_t>(z + off);
  };
  auto cell_index = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell)); };
  auto accept = [&](const Vector3d& c) {
    grid[cell_key(cell_index(c.x()), cell_index(c.y()), cell_index(c.z()))].push_back(static_cast<int>(out.size()));
    out.push_back(c);
  };
  auto far_enough = [&](const Vector3d& c) {
    const std::int64_t ix = cell_index(c.x()), iy = cell_index(c.y()), iz = cell_index(c.z());
    for (std::int64_t x = ix - 1; x <= ix + 1; ++x)
      for (std::int64_t y = iy - 1; y <= iy + 1; ++y)
        for (std::int64_t z = iz - 1; z <= iz + 1; ++z) {
          const auto it = grid.find(cell_key(x, y, z));
          if (it == grid.end()) continue;
          for (int k : it->second)
            if ((out[k] - c).squaredNorm() < 4 * r * r * (1 - 1e-9)) return false;
        }
    return true;
  };
  auto inside_pyramid = [&](const Vector3d& c, int pyr) {
    for (const auto& f : faces)
      if (f.pyramid == pyr && f.normal.dot(c) > f.offset - r * (inset - 1e-9)) return false;
    return true;
  };
  for (int pyr = 0; pyr < 6; ++pyr) {
    const Face& f = faces[pyr * 4];
    const Vector3d axis = f.apex.normalized();
    // Tip sphere on the axis at distance inset r from the face planes.
    const double s = (f.offset - inset * r) / f.normal.dot(axis);
    if (s > 0) accept(s * axis);
  }
  std::vector<std::pair<double, Vector3d>> cand;
  for (const auto& f : faces) {
    const Vector3d e1 = (f.b1 - f.apex), e2 = (f.b2 - f.apex);
    const double len = std::max(e1.norm(), e2.norm());
    const int n = static_cast<int>(std::ceil(len / (2 * r))) + 1;
    // Points apex + u e1 + v e2 (u, v >= 0, u + v <= 1) on a lattice of spacing ~2r.
    const Vector3d ex = (f.b2 - f.b1).normalized();
    const Vector3d ey = f.normal.cross(ex).normalized();
    const Vector3d centre = (f.apex + f.b1 + f.b2) / 3.0;
    const int m = 2 * n + 2;
    for (int iy = -m; iy <= m; ++iy)
      for (int ix = -m; ix <= m; ++ix) {
        const Vector3d p = centre + (2 * r) * ((ix + 0.5 * (iy & 1)) * ex + (std::sqrt(3.0) * iy) * ey * 0.5);
        // Inside the triangle (barycentric)?
        const Vector3d w = p - f.apex;
        const double d00 = e1.dot(e1), d01 = e1.dot(e2), d11 = e2.dot(e2);
        const double d20 = w.dot(e1), d21 = w.dot(e2), den = d00 * d11 - d01 * d01;
        const double u = (d11 * d20 - d01 * d21) / den, v = (d00 * d21 - d01 * d20) / den;
        if (u < 0 || v < 0 || u + v > 1) continue;
        const Vector3d c = p - (inset * r) * f.normal;
        if (!inside_pyramid(c, f.pyramid)) continue;
        cand.push_back({(c - f.apex).norm(), c});
      }
  }
  std::stable_sort(cand.begin(), cand.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [d, c] : cand)
    if (far_enough(c)) accept(c);
  return out;
}

}  // namespace

namespace {

// Sphere centres and radius (unit frame) for about n_target spheres: bisection on the radius for
// the count nearest the target.
struct Layout {
  std::vector<Vector3d> centres;
  double r;
};
Layout dendrite_layout(const std::vector<Face>& faces, int n_target, double inset) {
  double lo = 1e-3, hi = 1.0;
  Layout best{{}, hi};
  for (int it = 0; it < 40; ++it) {
    const double r = std::sqrt(lo * hi);
    auto c = dendrite_centres(faces, r, inset);
    if (best.centres.empty() || std::abs(int(c.size()) - n_target) < std::abs(int(best.centres.size()) - n_target)) best = {c, r};
    if (static_cast<int>(c.size()) == n_target) break;
    (static_cast<int>(c.size()) > n_target ? lo : hi) = r;
  }
  return best;
}

double surface_distance(const Vector3d& p, const std::vector<Face>& faces);

}  // namespace

GrownVolume dendrite_contact_volume(double theta_rad, int n_target, double inset, int n_per_axis, std::uint64_t seed) {
  const double h = 1.0 / std::tan(0.5 * theta_rad);
  const auto faces = dendrite_faces(h);
  const Layout lay = dendrite_layout(faces, n_target, inset);
  const double r = lay.r, depth = inset * r;
  // Uniform grid of the centres, cell 2r: a point's spheres are in its cell and the 26 around.
  const double L = 1 + h + r, cell = 2 * r;
  const int nc = static_cast<int>(std::ceil(2 * L / cell));
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(nc) * nc * nc);
  auto cell_of = [&](double x) { return std::clamp(static_cast<int>((x + L) / cell), 0, nc - 1); };
  for (std::size_t k = 0; k < lay.centres.size(); ++k) {
    const Vector3d& c = lay.centres[k];
    grid[(static_cast<std::size_t>(cell_of(c.z())) * nc + cell_of(c.y())) * nc + cell_of(c.x())].push_back(static_cast<int>(k));
  }
  auto in_sphere = [&](const Vector3d& p) {
    const int ix = cell_of(p.x()), iy = cell_of(p.y()), iz = cell_of(p.z());
    for (int z = std::max(0, iz - 1); z <= std::min(nc - 1, iz + 1); ++z)
      for (int y = std::max(0, iy - 1); y <= std::min(nc - 1, iy + 1); ++y)
        for (int x = std::max(0, ix - 1); x <= std::min(nc - 1, ix + 1); ++x)
          for (int k : grid[(static_cast<std::size_t>(z) * nc + y) * nc + x])
            if ((lay.centres[k] - p).squaredNorm() < r * r) return true;
    return false;
  };
  // Stratified sampling (one jittered point per cell of an n^3 grid over the bounding cube):
  // only points where the two shapes differ count, so the error is that of the shell.
  // The planes are shared out among the threads; each thread's generator skips to its first
  // plane's draws (one engine call a coordinate), so the points and the counts are those of the
  // serial loop whatever the number of threads.
  const double step = 2 * L / n_per_axis;
  long added = 0, removed = 0;
#pragma omp parallel reduction(+ : added, removed)
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const int z0 = static_cast<int>(static_cast<long>(n_per_axis) * t / nt);
    const int z1 = static_cast<int>(static_cast<long>(n_per_axis) * (t + 1) / nt);
    std::mt19937_64 rng(seed);
    rng.discard(3ULL * static_cast<unsigned long long>(n_per_axis) * static_cast<unsigned long long>(n_per_axis) *
                static_cast<unsigned long long>(z0));
    std::uniform_real_distribution<double> u(0, 1);
    for (int iz = z0; iz < z1; ++iz)
      for (int iy = 0; iy < n_per_axis; ++iy)
        for (int ix = 0; ix < n_per_axis; ++ix) {
          const double jz = u(rng), jy = u(rng), jx = u(rng);  // the draw order of the runs of record
          const Vector3d p(-L + (ix + jx) * step, -L + (iy + jy) * step, -L + (iz + jz) * step);
          const bool env = inside_dendrite_envelope(p, h);
          // The contact shape: the spheres, and the envelope deeper than their centres (behind them).
          bool contact = in_sphere(p);
          if (!contact && env) contact = surface_distance(p, faces) > depth;
          added += contact && !env;
          removed += env && !contact;
        }
  }
  const double v_env = detail::dendrite_shape(theta_rad).volume, cellv = step * step * step;
  const double diff = double(added - removed) * cellv / v_env;
  // Bound of the stratified estimate: the Bernoulli error of the differing points.
  const double se = std::sqrt(double(added + removed)) * cellv / v_env;
  return {1 + diff, se};
}

double matched_dendrite_inset(double theta_rad, int n_target, int n_per_axis) {
  // A sweep runs many jobs of one shape in one process: each (theta, count, resolution) is solved
  // once (~10 s), the answer being a function of them alone.
  static std::mutex memo_mutex;
  static std::map<std::tuple<double, int, int>, double> memo;
  const auto key = std::make_tuple(theta_rad, n_target, n_per_axis);
  {
    std::lock_guard<std::mutex> lock(memo_mutex);
    if (const auto it = memo.find(key); it != memo.end()) return it->second;
  }
  // The contact shape's volume falls as the spheres sink in: bisection for the envelope's volume.
  // The layout jumps with the inset (count and radius), so the ratio does too: keep the inset
  // evaluated whose ratio came closest to 1.
  double lo = 0, hi = 1, best = 1, best_err = 1e300;
  for (int it = 0; it < 12; ++it) {
    const double mid = 0.5 * (lo + hi), ratio = dendrite_contact_volume(theta_rad, n_target, mid, n_per_axis).ratio;
    if (std::abs(ratio - 1) < best_err) {
      best_err = std::abs(ratio - 1);
      best = mid;
    }
    (ratio > 1 ? lo : hi) = mid;
  }
  std::lock_guard<std::mutex> lock(memo_mutex);
  memo[key] = best;
  return best;
}

GrainTemplate make_dendrite(double theta_rad, double d_env, int n_target, double inset_fraction) {
  if (n_target < 6) throw std::invalid_argument("dendrite needs at least 6 contact spheres");
  const detail::ShapeParams p = detail::dendrite_shape(theta_rad);  // cube half-side 1
  const double h = 1.0 / std::tan(0.5 * theta_rad);
  const double scale = d_env / std::cbrt(6.0 * p.volume / kPi);  // metres per unit
  const auto faces = dendrite_faces(h);
  const Layout lay = dendrite_layout(faces, n_target, inset_fraction);
  const std::vector<Vector3d>& best = lay.centres;
  const double best_r = lay.r;
  GrainTemplate g;
  g.description = "dendrite theta=" + std::to_string(theta_rad * 180 / kPi) + "deg";
  g.sphere_inset = inset_fraction;
  for (const auto& c : best) g.spheres.push_back({c * scale, best_r * scale});
  Moments mo;
  for (const auto& f : faces) mo.add_triangle(f.apex, f.b1, f.b2);
  g.volume = mo.volume * scale * scale * scale;
  g.d_env = d_env;
  g.l_env = p.l_env * scale;
  g.chi = p.chi;
  g.psi = p.psi;
  g.inertia_per_mass = mo.principal_inertia() / mo.volume * scale * scale;
  finish(g);
  return g;
}

namespace {

double segment_distance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - a - t * ab).norm();
}

double triangle_distance(const Vector3d& p, const Face& f) {
  const double d = f.normal.dot(p - f.apex);
  const Vector3d q = p - d * f.normal;
  const Vector3d* v[3] = {&f.apex, &f.b1, &f.b2};
  int pos = 0, neg = 0;
  for (int k = 0; k < 3; ++k) {
    const double side = (*v[(k + 1) % 3] - *v[k]).cross(q - *v[k]).dot(f.normal);
    pos += side >= 0;
    neg += side <= 0;
  }
  if (pos == 3 || neg == 3) return std::abs(d);  // projects inside the face
  return std::min({segment_distance(p, f.apex, f.b1), segment_distance(p, f.b1, f.b2), segment_distance(p, f.b2, f.apex)});
}

double surface_distance(const Vector3d& p, const std::vector<Face>& faces) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& f : faces) d = std::min(d, triangle_distance(p, f));
  return d;
}

}  // namespace

bool inside_dendrite_envelope(const Vector3d& p, double h) {
  const Vector3d a = p.cwiseAbs();
  int ax;
  const double m = a.maxCoeff(&ax);
  // inside the cube, or inside the pyramid on the face of the largest coordinate
  const double lateral = std::max(a[(ax + 1) % 3], a[(ax + 2) % 3]);
  return m <= 1 || lateral <= (1 + h - m) / h;
}

GrownVolume dendrite_grown_volume(double theta_rad, double grow_fraction, long n_points, std::uint64_t seed) {
  const double h = 1.0 / std::tan(0.5 * theta_rad);
  const double grow = grow_fraction * std::cbrt(6.0 * detail::dendrite_shape(theta_rad).volume / kPi);  // d_env -> unit frame
  const auto faces = dendrite_faces(h);
  std::mt19937_64 rng(seed);
  const double L = 1 + h + grow;
  std::uniform_real_distribution<double> u(-L, L);
  long in = 0, grown = 0;
  for (long k = 0; k < n_points; ++k) {
    const Vector3d p(u(rng), u(rng), u(rng));
    if (inside_dendrite_envelope(p, h)) {
      ++in;
      ++grown;
      continue;
    }
    double d = std::numeric_limits<double>::infinity();
    for (const auto& f : faces) d = std::min(d, triangle_distance(p, f));
    grown += d <= grow;
  }
  // R = 1 + S / I with multinomial counts S (shell) and I (inside); delta-method error.
  const double S = double(grown - in), I = double(in), n = double(n_points);
  const double q = S / I;
  return {1 + q, q * std::sqrt((1 - S / n) / std::max(S, 1.0) + (1 - I / n) / I + 2 / n)};
}

GrainTemplate make_from_file(const std::string& path, double d_env, int grid_n) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open sphere file");
  GrainTemplate g;
  g.description = "spheres from " + path;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    double x, y, z, r;
    if (!(ls >> x)) continue;
    std::string extra;
    if (!(ls >> y >> z >> r) || (ls >> extra) || !std::isfinite(x + y + z + r) || r <= 0)
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected 'x y z r' with r > 0, got '" + line + "'");
    g.spheres.push_back({Vector3d(x, y, z) * d_env, r * d_env});
  }
  if (g.spheres.empty()) throw std::runtime_error(path + ": no spheres");
  // Envelope = union of the spheres: volume, centroid and inertia on a grid of cell centres.
  Vector3d lo = Vector3d::Constant(1e300), hi = Vector3d::Constant(-1e300);
  for (const auto& s : g.spheres) {
    lo = lo.cwiseMin(s.pos - Vector3d::Constant(s.radius));
    hi = hi.cwiseMax(s.pos + Vector3d::Constant(s.radius));
  }
  const Vector3d step = (hi - lo) / grid_n;
  double n_in = 0;
  Vector3d sum = Vector3d::Zero();
  Eigen::Matrix3d sum2 = Eigen::Matrix3d::Zero();
  for (int k = 0; k < grid_n; ++k)
    for (int j = 0; j < grid_n; ++j)
      for (int i = 0; i < grid_n; ++i) {
        const Vector3d q = lo + Vector3d((i + 0.5) * step.x(), (j + 0.5) * step.y(), (k + 0.5) * step.z());
        for (const auto& s : g.spheres)
          if ((q - s.pos).squaredNorm() <= s.radius * s.radius) {
            n_in += 1;
            sum += q;
            sum2 += q * q.transpose();
            break;
          }
      }
  const double dv = step.prod();
  g.volume = n_in * dv;
  const Vector3d centroid = sum / n_in;
  for (auto& s : g.spheres) s.pos -= centroid;  // body origin at the centre of mass
  const Eigen::Matrix3d cov = sum2 / n_in - centroid * centroid.transpose();
  const Eigen::Matrix3d I = cov.trace() * Eigen::Matrix3d::Identity() - cov;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Matrix3d R = eig.eigenvectors();
  for (auto& s : g.spheres) s.pos = R.transpose() * s.pos;  // principal axes as body axes
  g.inertia_per_mass = eig.eigenvalues();
  g.d_env = std::cbrt(6.0 * g.volume / kPi);
  double l = 0;
  for (const auto& s : g.spheres) l = std::max(l, 2 * (s.pos.norm() + s.radius));
  g.l_env = l;
  g.chi = g.d_env / g.l_env;
  g.psi = 0;  // not computed for an arbitrary union
  (void)d_env;
  finish(g);
  return g;
}

}  // namespace grainpack::dem
