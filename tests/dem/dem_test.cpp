// SPDX-License-Identifier: BSD-3-Clause
// The DEM engine on scenes of a few grains: contact law, statics, contact geometry,
// conservation, set-up, tessellation, restart, sleeping and the stop rules.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>
#include <numbers>
#include <random>

#include "case_file.hpp"
#include "resolve.hpp"
#include "grain.hpp"
#include "measure.hpp"
#include "run.hpp"
#include "scenes.hpp"
#include "system.hpp"

namespace {

using namespace grainpack::dem;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

using test::free_space;

// Two spheres approaching head-on at v0 each: the restitution after they separate, and how long
// they overlapped.
struct Collision {
  double e, duration_s, dt_s, mass;
};
Collision collide_at(double e_set, double dt_fraction, bool tension = true) {
  Case c = free_space(2);
  c.contact.restitution = e_set;
  c.contact.dashpot_tension = tension;
  c.integration.dt_fraction = dt_fraction;
  System s(c, make_sphere(c.grain.d_env_m));
  s.initialise();
  auto& b = s.bodies();
  const double v0 = 0.05;
  b[0].x = Vector3d(0.025 - 0.006, 0.025, 0.025);
  b[1].x = Vector3d(0.025 + 0.006, 0.025, 0.025);
  b[0].v = Vector3d(v0, 0, 0);
  b[1].v = Vector3d(-v0, 0, 0);
  long touching = 0;
  const int steps = static_cast<int>(3000 * 0.05 / dt_fraction);
  for (int k = 0; k < steps; ++k) {
    s.step();
    touching += (b[1].x - b[0].x).norm() < c.grain.d_env_m;
  }
  return {(b[1].v.x() - b[0].v.x()) / (2 * v0), touching * s.dt(), s.dt(), s.mass()};
}
double collide(double e_set, bool tension = true) { return collide_at(e_set, 0.05, tension).e; }

TEST(ContactLawTest, RestitutionMatchesTheSetValue) {
  // Linear spring-dashpot (Kelvin-Voigt): e = exp(-pi zeta / sqrt(1 - zeta^2)) exactly, up to
  // the first-order time discretisation (~37 steps per contact here: 2% measured at e = 0.5).
  EXPECT_NEAR(collide(0.9), 0.9, 0.02);
  EXPECT_NEAR(collide(0.5), 0.5, 0.02);
  // Critical damping (the paper's protocol): the pair stops, nothing bounces back.
  EXPECT_LT(std::abs(collide(0.0)), 0.005);
  // Without the pull at separation the same dashpot rebounds (Schwager & Poschel,
  // Phys. Rev. E 75, 051304 (2007)): a reason the classical form is the default.
  EXPECT_GT(collide(0.0, false), 0.05);
}

// The step's error is first order: five times finer, five times closer (a loose tolerance alone
// could not tell a wrong law from a coarse step). And the contact lasts the half period of the
// damped oscillator, pi / omega_d with omega_d = omega_0 sqrt(1 - zeta^2), m_eff = m / 2.
TEST(ContactLawTest, RestitutionConvergesWithTheStepAndTheContactLastsHalfAPeriod) {
  for (const double e : {0.9, 0.5}) {
    const Collision coarse = collide_at(e, 0.05), fine = collide_at(e, 0.01);
    EXPECT_LT(std::abs(fine.e - e), 0.3 * std::abs(coarse.e - e) + 1e-4) << e;
    EXPECT_NEAR(fine.e, e, 0.005) << e;
    const double kn = Case{}.contact.kn_n_m, m_eff = 0.5 * fine.mass, le = std::log(e);
    const double zeta = -le / std::sqrt(le * le + kPi * kPi);
    const double t_c = kPi / (std::sqrt(kn / m_eff) * std::sqrt(1 - zeta * zeta));
    EXPECT_NEAR(fine.duration_s, t_c, 2 * fine.dt_s) << e;
  }
}

TEST(StaticsTest, SphereRestsAtTheSpringHeight) {
  Case c = free_space(1);
  c.integration.gravity_m_s2 = 9.81;
  c.integration.drag_time_s = 0.02;
  c.scene.domain_m = {0.05, 0.05, 0.05};
  System s(c, make_sphere(c.grain.d_env_m));
  s.initialise();
  s.bodies()[0].x = Vector3d(0.025, 0.025, 0.0040);
  for (int k = 0; k < 60000; ++k) s.step();
  const double R = 0.5 * c.grain.d_env_m, delta = s.mass() * c.integration.gravity_m_s2 / (c.contact.wall_stiffness_ratio * c.contact.kn_n_m);
  EXPECT_NEAR(s.bodies()[0].x.z(), R - delta, 1e-3 * delta);
}

TEST(InertiaTest, TemplatesMatchKnownShapes) {
  const double d = 0.007, R = d / 2;
  EXPECT_NEAR(make_sphere(d).inertia_per_mass.x(), 0.4 * R * R, 1e-18);
  // Globular xi = 1: six disjoint balls of radius r_m at distance sqrt(2) r_m: I/m = (2/3)(3/5 r^2 + c^2).
  const auto g = make_globular(1.0, d);
  const double rm = g.spheres[0].radius, cdist = g.spheres[0].pos.norm();
  EXPECT_NEAR(g.inertia_per_mass.x(), 2.0 / 3 * (0.6 * rm * rm + cdist * cdist), 1e-12 * rm * rm);
  const auto sp = make_spheroid(1.5625, d, 7);
  const double b = R / std::cbrt(1.5625), a = 1.5625 * b;
  EXPECT_NEAR(sp.inertia_per_mass.x(), 0.4 * b * b, 1e-15);
  EXPECT_NEAR(sp.inertia_per_mass.y(), 0.2 * (a * a + b * b), 1e-15);
}

TEST(InertiaTest, DendriteAgreesWithMonteCarloOfTheEnvelope) {
  const double theta = kPi / 4, h = 1 / std::tan(theta / 2);
  const auto t = make_dendrite(theta, 1.0, 100);
  // Unit frame: cube half-side 1, pyramids of height h; the template is scaled to d_env = 1.
  const double V1 = 8 * (1 + h), scale = 1.0 / std::cbrt(6 * V1 / kPi);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-(1 + h), 1 + h);
  double in = 0, r2 = 0;
  const int n = 1000000;
  for (int k = 0; k < n; ++k) {
    const Vector3d p(u(rng), u(rng), u(rng));
    if (inside_dendrite_envelope(p, h)) {
      in += 1;
      r2 += p.squaredNorm();
    }
  }
  const double I_over_m = 2.0 / 3.0 * r2 / in * scale * scale;  // isotropic (cubic symmetry)
  EXPECT_NEAR(t.inertia_per_mass.x(), I_over_m, 3e-3 * I_over_m);
  EXPECT_NEAR(t.inertia_per_mass.x(), t.inertia_per_mass.z(), 1e-12);
  EXPECT_NEAR(t.volume, V1 * scale * scale * scale, 1e-12);
}

// The paper's contact spheres touch the envelope from inside (inset 1): the tip sphere, tangent
// to the four faces of a pyramid, stops r / sin(theta/2) - r short of the tip. Inset 0 centres
// them on the surface, so the contact shape reaches one radius beyond it.
TEST(ContactGeometryTest, SphereInsetPlacesTheShell) {
  const double theta = kPi / 4, h = 1 / std::tan(theta / 2);
  const double scale = 1.0 / std::cbrt(6 * 8 * (1 + h) / kPi);  // unit frame -> d_env = 1
  for (const double inset : {1.0, 0.0}) {
    const auto t = make_dendrite(theta, 1.0, 300, inset);
    const double r = t.spheres[0].radius;
    EXPECT_NEAR(t.bounding_radius, t.l_env / 2 - inset * r / std::sin(theta / 2) + r, 1e-12) << inset;
    for (const auto& s : t.spheres) {
      const Vector3d c = s.pos / scale;
      if (inset == 1) {
        EXPECT_TRUE(inside_dendrite_envelope(c, h));
      } else {  // on the surface: just inside it, and outside once pushed out radially
        EXPECT_TRUE(inside_dendrite_envelope(c * (1 - 1e-9), h));
        EXPECT_FALSE(inside_dendrite_envelope(c * (1 + 1e-7), h));
      }
    }
  }
}

// The rhombic dodecahedron (theta = 90 deg) is convex, so its grown volume is Steiner's
// polynomial V + S r + M r^2 + 4/3 pi r^3, with M = sum over edges of length x (pi - dihedral) / 2:
// 24 edges of length sqrt(3) (unit frame) at a dihedral of 120 deg.
TEST(ContactGeometryTest, GrownVolumeOfTheRhombicDodecahedronIsSteiners) {
  const double scale = 1.0 / std::cbrt(6 * 16 / kPi);  // unit frame (V = 16) -> d_env = 1
  const auto t = make_dendrite(kPi / 2, 1.0, 100);
  const double S = kPi / t.psi, M = 24 * std::sqrt(3.0) * scale * (kPi / 6);
  for (const double r : {0.0, 0.02, 0.05}) {
    const double steiner = 1 + (S * r + M * r * r + 4.0 / 3 * kPi * r * r * r) / t.volume;
    const auto mc = dendrite_grown_volume(kPi / 2, r, 400000, 7);
    EXPECT_NEAR(mc.ratio, steiner, 4 * mc.se + 1e-12) << r;
    if (r > 0) {
      EXPECT_LT(mc.se, 0.003);
    }
  }
}

// The volume behind a clump's contact surface: below the envelope's for inscribed spheres (the
// shell between them is lost), above it for surface-centred ones (though below the envelope
// grown by a radius: the bumps leave dimples), falling with the inset in between; the matched
// inset (sphere_inset = volume) brings it to the envelope's.
TEST(ContactGeometryTest, ContactVolumeFallsWithTheInsetAndCanBeMatched) {
  const double theta = kPi / 4;
  const auto t = make_dendrite(theta, 1.0, 300, 0.0);
  const double r = t.spheres[0].radius;  // d_env = 1
  double prev = 1e9;
  for (const double inset : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const auto v = dendrite_contact_volume(theta, 300, inset, 100);
    EXPECT_LT(v.ratio, prev) << inset;
    EXPECT_LT(v.se, 0.003);
    prev = v.ratio;
    if (inset == 0) {
      EXPECT_GT(v.ratio, 1.05);
      EXPECT_LT(v.ratio, dendrite_grown_volume(theta, r, 400000).ratio);
    }
    if (inset == 1) {
      EXPECT_LT(v.ratio, 0.9);
    }
  }
  const double matched = matched_dendrite_inset(theta, 300, 80);
  EXPECT_GT(matched, 0.25);
  EXPECT_LT(matched, 0.75);
  EXPECT_NEAR(dendrite_contact_volume(theta, 300, matched).ratio, 1.0, 0.01);
}

// The stratified estimate runs its planes on the threads, each skipping its generator to its
// first plane: the sampled points, and so the estimate, are the same on any number of threads.
TEST(ContactGeometryTest, ContactVolumeIsTheSameOnAnyNumberOfThreads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = dendrite_contact_volume(kPi / 4, 300, 0.5, 61);
  for (int threads : {2, 3}) {
    omp_set_num_threads(threads);
    const auto many = dendrite_contact_volume(kPi / 4, 300, 0.5, 61);
    EXPECT_EQ(many.ratio, one.ratio) << threads;
    EXPECT_EQ(many.se, one.se) << threads;
  }
  omp_set_num_threads(saved);
}

TEST(ConservationTest, MomentumWithoutWallsAndGravity) {
  for (const char* shape : {"sphere", "dendrite"}) {
    Case c = free_space(40);
    c.grain.shape = test::named<Shape>(shape);
    c.grain.n_spheres = 60;
    c.scene.domain_m = {0.06, 0.06, 0.06};
    c.contact.restitution = 0.3;
    System s(c, make_template(c));
    s.initialise();
    std::mt19937 rng(4);
    std::normal_distribution<double> nd(0, 0.05);
    for (auto& b : s.bodies()) b.v = Vector3d(nd(rng), nd(rng), nd(rng));
    auto momentum = [&] {
      Vector3d p = Vector3d::Zero();
      for (const auto& b : s.bodies()) p += s.mass() * b.v;
      return p;
    };
    // Keep the grains clear of the walls: run only while none is within reach of one.
    const Vector3d p0 = momentum();
    const double e0 = s.kinetic_energy();
    int steps = 0;
    for (; steps < 3000; ++steps) {
      bool near = false;
      for (const auto& b : s.bodies())
        for (int k = 0; k < 3; ++k)
          near |= b.x[k] < s.grain().bounding_radius || b.x[k] > 0.06 - s.grain().bounding_radius;
      if (near) break;
      s.step();
    }
    ASSERT_GT(steps, 100) << shape;
    EXPECT_LT((momentum() - p0).norm(), 1e-12 * s.mass() * 0.05 * 40) << shape;
    EXPECT_LE(s.kinetic_energy(), e0 * (1 + 1e-9)) << shape;  // dissipative contacts only
  }
}

TEST(SetupTest, RandomSequentialAdditionLeavesNoOverlap) {
  const auto owned = test::placed_dendrites(Case{}, 50, 120, {0.05, 0.05, 0.08});
  System& s = *owned;
  test::expect_weight_only(s);
}

TEST(SetupTest, OrientationsAreUniform) {
  Case c = free_space(3000);
  c.scene.domain_m = {0.5, 0.5, 0.5};
  System s(c, make_sphere(0.007));
  s.initialise();
  // Each body axis must be uniform on the sphere: <e> = 0 and <e_z^2> = 1/3 (sigma = 1/sqrt(45 N)).
  for (int axis = 0; axis < 3; ++axis) {
    Vector3d mean = Vector3d::Zero();
    double z2 = 0;
    for (const auto& b : s.bodies()) {
      const Vector3d e = b.q.toRotationMatrix().col(axis);
      mean += e;
      z2 += e.z() * e.z();
    }
    mean /= 3000;
    z2 /= 3000;
    const double sigma_mean = 1 / std::sqrt(3.0 * 3000), sigma_z2 = std::sqrt(4.0 / 45 / 3000);
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(mean[k]), 4 * sigma_mean);
    EXPECT_LT(std::abs(z2 - 1.0 / 3), 4 * sigma_z2);
  }
}

TEST(VoronoiTest, CellVolumesSumToTheDomain) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vector3d> pts;
  for (int k = 0; k < 500; ++k) pts.emplace_back(0.08 * u(rng), 0.05 * u(rng), 0.2 * u(rng));
  EXPECT_NEAR(total_cell_volume(pts, {0.08, 0.05, 0.2}), 0.08 * 0.05 * 0.2, 1e-12);
  // A cubic lattice with one point per cell of volume a^3: g = v / a^3 exactly.
  std::vector<Vector3d> lat;
  const double a = 0.01;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) lat.emplace_back((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
  const auto r = packing_in_box(lat, 0.3 * a * a * a, {0.06, 0.06, 0.06}, {0.012, 0.042, 0.012, 0.042, 0.012, 0.042});
  EXPECT_EQ(r.n_cells, 27);
  EXPECT_NEAR(r.g, 0.3, 1e-12);
}

using test::expect_same_grains;
using test::small_dendrite_case;

// With friction the checkpoint also holds the tangential springs of the touching pairs.
TEST(RestartTest, ResumedRunEqualsUninterruptedRun) {
  std::uintmax_t frictionless_size = 0;
  for (const double mu : {0.0, 0.5}) {
    Case c = small_dendrite_case();
    c.contact.friction = mu;
    System a(c, make_template(c));
    a.initialise();
    for (int k = 0; k < 8000; ++k) a.step();  // grains in contact by then
    const std::string ck = (std::filesystem::temp_directory_path() / "grainpack_restart.ckpt").string();
    a.set_wall_time(12.5);
    const auto builds = a.stats().list_builds;
    a.save(ck);
    if (mu == 0) frictionless_size = std::filesystem::file_size(ck);
    else EXPECT_GT(std::filesystem::file_size(ck), frictionless_size + 8 + 32) << "no spring in the checkpoint";
    for (int k = 0; k < 3000; ++k) a.step();
    System b(c, make_template(c));
    b.load(ck);
    // Wall time and list builds carry over, so that a resumed run's totals add up.
    EXPECT_EQ(b.stats().wall_s, 12.5);
    EXPECT_EQ(b.stats().list_builds, builds);
    for (int k = 0; k < 3000; ++k) b.step();
    expect_same_grains(a, b);
    EXPECT_EQ(a.stats().steps, b.stats().steps);
    for (std::size_t g = 0; g < a.bodies().size(); ++g) EXPECT_EQ(a.bodies()[g].L, b.bodies()[g].L) << "mu " << mu;
    // A checkpoint of another case is refused.
    Case other = c;
    other.scene.seed = 2;
    other.echo.push_back({"seed", "2"});
    System d(other, make_template(other));
    EXPECT_THROW(d.load(ck), std::runtime_error);
  }
}

// A step stores no sphere centre: the force pass places the spheres it tests from the grains'
// poses. Storing every sphere's centre each step, and testing those, must give the same
// trajectory, bit for bit.
TEST(ActiveSpheresTest, PlacingTestedSpheresFromThePosesChangesNothing) {
  const Case c = small_dendrite_case();
  System a(c, make_template(c)), b(c, make_template(c));
  a.initialise();
  b.initialise();
  b.move_every_sphere(true);
  for (int k = 0; k < 6000; ++k) {
    a.step();
    b.step();
  }
  EXPECT_GT(a.stats().contact_evals, 0);
  expect_same_grains(a, b);
}

// Runs case c with its list skin and with skin 2 for `steps` steps side by side: the same
// trajectories bit for bit, the same touching pairs, fewer grain-level builds with the thicker skin.
void expect_skin_changes_nothing(Case c, int steps) {
  Case wide = c;
  wide.integration.list_skin = 2;
  System a(c, make_template(c)), b(wide, make_template(wide));
  a.initialise();
  b.initialise();
  for (int k = 0; k < steps; ++k) {
    a.step();
    b.step();
  }
  EXPECT_GT(a.stats().contact_evals, 0);
  EXPECT_EQ(a.stats().contact_evals, b.stats().contact_evals);
  EXPECT_LT(b.stats().list_builds, a.stats().list_builds);
  expect_same_grains(a, b);
}

// The list skin decides how often lists are rebuilt and how many candidate pairs they hold, not
// which pairs touch: forces, summed in (neighbour, i, j) order, and trajectories are the same.
TEST(ActiveSpheresTest, ListSkinChangesNothingButTheRebuilds) { expect_skin_changes_nothing(small_dendrite_case(), 6000); }

// A grain pair rebuilds its sphere list when its own relative motion reaches the skin, not when
// any grain anywhere does: with friction, sleepers that wake and periodic images, a thin skin
// (many pair rebuilds between grain-level builds) and a thick one give the same bed, bit for bit.
TEST(ActiveSpheresTest, PairListRebuildsChangeNothingInAFrictionalPeriodicBed) {
  Case c = small_dendrite_case();
  c.contact.friction = 0.3;
  c.contact.wall_friction = 0.3;
  c.scene.lateral = Lateral::periodic;
  c.integration.list_skin = 0.25;
  expect_skin_changes_nothing(c, 9000);
}

// A step evaluates each touching pair once and gives the partner the reaction (force and the
// torque about its own centre, through its periodic image); summing each grain's own side of
// every pair must give the same forces and torques to rounding, in a frictional periodic bed.
TEST(ActiveSpheresTest, EachPairOnceEqualsBothSides) {
  Case c = small_dendrite_case();
  c.contact.friction = 0.3;
  c.contact.wall_friction = 0.3;
  c.contact.rolling_friction = 0.05;
  c.scene.lateral = Lateral::periodic;
  c.stopping.sleep = false;
  System s(c, make_template(c));
  s.initialise();
  for (int k = 0; k < 9000; ++k) s.step();
  std::vector<Vector3d> T_once, T_both;
  const auto F_once = s.unbalanced_forces(&T_once, true);
  const auto F_both = s.unbalanced_forces(&T_both, false);
  const double W = s.buoyant_weight(), d = c.grain.d_env_m;
  int loaded = 0;
  for (std::size_t g = 0; g < F_once.size(); ++g) {
    EXPECT_LT((F_once[g] - F_both[g]).norm(), 1e-9 * W) << "grain " << g;
    EXPECT_LT((T_once[g] - T_both[g]).norm(), 1e-9 * W * d) << "grain " << g;
    loaded += (F_both[g] - Vector3d(0, 0, -W)).norm() > 0.1 * W && T_both[g].norm() > 1e-3 * W * d;
  }
  EXPECT_GE(loaded, 10);  // the bed has formed: most grains carry contacts with torques
}

TEST(SleepTest, RestingGrainSleepsAndWakesWhenHit) {
  test::SphereOnSleeper scene(0.0, 2e-3);
  System& s = scene.s;
  auto& b = s.bodies();
  ASSERT_TRUE(b[0].asleep);
  const Vector3d rest = b[0].x;
  for (int k = 0; k < 200000 && s.stats().wakeups == 0; ++k) s.step();
  ASSERT_GE(s.stats().wakeups, 1);
  // Woken, it takes the blow: pushed into the floor (asleep it would not have moved at all).
  for (int k = 0; k < 200; ++k) s.step();
  EXPECT_LT(b[0].x.z(), rest.z() - 1e-7);
}

// stop_scope = omega: the region below Omega's top plus the margin counts as settled when its
// grains sleep and nothing else moves fast enough to wake one of them, i.e. nothing falls in.
TEST(StopScopeTest, RegionSettledOnlyWhenNothingFallsIn) {
  test::SphereOnSleeper scene(0.0, 2e-3);
  auto& b = scene.s.bodies();
  ASSERT_TRUE(b[0].asleep);
  const double z_stop = 0.02;
  ASSERT_LT(b[1].v.z(), -2e-3);  // sphere 1 is falling from above
  EXPECT_FALSE(region_settled(scene.s, z_stop));
  b[1].v = Vector3d(1e-3, 0, 0);  // creeping above the region
  EXPECT_TRUE(region_settled(scene.s, z_stop));
  b[1].x.z() = 0.015;  // awake inside the region
  EXPECT_FALSE(region_settled(scene.s, z_stop));
  b[1].x.z() = 0.05;
  b[0].asleep = 0;
  EXPECT_FALSE(region_settled(scene.s, z_stop));
}

// A narrow column of n spheres under background drag that comes to rest at once (no outputs but
// the result), measured in the lowest zmax_m of its middle.
Case quick_column(int n, double height_m, double zmax_m) {
  Case c;
  c.grain.shape = Shape::sphere;
  c.scene.n_grains = n;
  c.scene.domain_m = {0.035, 0.035, height_m};
  c.integration.drag_time_s = 0.01;
  c.measurement.omega_m = {0.007, 0.028, 0.007, 0.028, 0.0, zmax_m};
  c.measurement.vtk = false;
  c.measurement.profile = false;
  return c;
}

// A column that comes to rest at once: the omega scope stops no later than the full run, and
// the two measure the same packing.
TEST(StopScopeTest, OmegaScopeMeasuresLikeTheFullRun) {
  const auto dir = std::filesystem::temp_directory_path() / "grainpack_stop_scope";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Case c = quick_column(60, 0.4, 0.012);
  Case all = c, omega = c;
  all.measurement.output_prefix = (dir / "all").string();
  omega.measurement.output_prefix = (dir / "omega").string();
  omega.stopping.stop_scope = StopScope::omega;
  omega.stopping.stop_margin_d = 1;
  const RunResult ra = run_case(all, true), ro = run_case(omega, true);
  EXPECT_EQ(ra.status, "equilibrium");
  EXPECT_EQ(ro.status, "omega_equilibrium");
  EXPECT_LE(ro.steps, ra.steps);
  EXPECT_GT(ro.region.n_cells, 5);
  EXPECT_NEAR(ro.region.g, ra.region.g, 0.01);
  std::filesystem::remove_all(dir);
}

// Results carry their case's hash: a changed case is not answered with an old result, and an
// empty Omega is an error, not g = 0 (both were returned before, with exit 0).
TEST(ResultTest, ChangedCaseAndEmptyOmegaAreErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "grainpack_result_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Case c = quick_column(20, 0.2, 0.01);
  c.measurement.output_prefix = (dir / "r").string();
  c.echo = {{"shape", "sphere"}, {"n_grains", "20"}};
  const RunResult first = run_case(c, true);
  EXPECT_GT(first.region.n_cells, 0);
  EXPECT_NEAR(run_case(c, true).region.g, first.region.g, 1e-9);  // the same case: read back (10 digits)
  Case changed = c;
  changed.scene.seed = 2;
  changed.echo = {{"shape", "sphere"}, {"n_grains", "20"}, {"seed", "2"}};
  EXPECT_THROW(run_case(changed, true), std::runtime_error);
  Case empty = c;
  empty.measurement.output_prefix = (dir / "empty").string();
  empty.measurement.omega_m = {0.007, 0.028, 0.007, 0.028, 0.1, 0.15};  // far above a 20-grain bed
  try {
    run_case(empty, true);
    ADD_FAILURE() << "an empty Omega gave a result";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("holds no grain centre"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.result.json"));
  std::filesystem::remove_all(dir);
}

// Set-up errors name the input at fault (before: dt_s = 1 ran 20 steps and reported g = 0;
// fill_height_m = 0.001 blamed the domain).
TEST(SetupTest, StepAndFillErrorsNameTheirKey) {
  auto error_of = [](const Case& c) {
    try {
      System s(c, make_sphere(c.grain.d_env_m));
      s.initialise();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Case c = quick_column(20, 0.2, 0.01);
  c.integration.dt_s = 1;
  EXPECT_NE(error_of(c).find("dt_s = 1"), std::string::npos) << error_of(c);
  c.integration.dt_s = 0;
  c.scene.fill_height_m = 0.001;
  EXPECT_NE(error_of(c).find("fill_height_m"), std::string::npos) << error_of(c);
  c.scene.fill_height_m = 0;
  EXPECT_EQ(error_of(c), "");
  // Too many grains for the fill region: refused from the volumes at once, not after minutes of
  // failed placements.
  c.scene.n_grains = 5000;
  c.scene.fill_height_m = 0.05;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(error_of(c).find("jams below 0.38"), std::string::npos) << error_of(c);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
}

// The text with the required keys it lacks appended (so that line numbers stay).
std::string complete(std::string text) {
  auto has = [&](const std::string& k) { return text.rfind(k + " =", 0) == 0 || text.find("\n" + k + " =") != std::string::npos; };
  if (!has("shape")) text += "shape = sphere\n";
  if (!has("n_grains")) text += "n_grains = 5\n";
  if (!has("domain_m")) text += "domain_m = 0.1 0.1 0.1\n";
  if (text.find("shape = globular") != std::string::npos && !has("xi")) text += "xi = 1\n";
  if (text.find("shape = dendrite") != std::string::npos && !has("theta_deg")) text += "theta_deg = 45\n";
  return text;
}

std::string case_error(const std::string& text) {
  try {
    parse_case(text, "c.case");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CaseFileTest, ErrorsNameLineKeyAndValue) {
  auto msg = [](const std::string& text) { return case_error(complete(text)); };
  EXPECT_NE(msg("shape = cube\n").find("c.case:1: shape = 'cube': unknown shape"), std::string::npos);
  EXPECT_NE(msg("n_grains = 10\nkn_n_m = -5\n").find("c.case:2: kn_n_m = '-5': must be > 0"), std::string::npos);
  EXPECT_NE(msg("colour = red\n").find("unknown key"), std::string::npos);
  EXPECT_NE(msg("friction = -0.3\n").find("friction = '-0.3': must be >= 0"), std::string::npos);
  EXPECT_NE(msg("tangential_stiffness_ratio = 2\n").find("must be <= 1"), std::string::npos);
  EXPECT_NE(msg("domain_m = 1 2\n").find("expected 3 numbers"), std::string::npos);
  EXPECT_NE(msg("seed = 1\nseed = 2\n").find("given twice"), std::string::npos);
  EXPECT_NE(msg("sphere_inset = 1.5\n").find("must be in [0, 1]"), std::string::npos);
  EXPECT_NE(msg("shape = globular\nsphere_inset = 0\nseed = 2\n").find("c.case:2: sphere_inset = '0': applies to shape = dendrite only"), std::string::npos);
  EXPECT_NE(msg("stop_scope = bed\n").find("stop_scope = 'bed': must be all or omega"), std::string::npos);
  EXPECT_NE(msg("stop_scope = omega\nsleep = false\n").find("c.case:1: stop_scope = 'omega': needs sleep = true"), std::string::npos);
  EXPECT_EQ(msg("shape = sphere # comment\n\nn_grains = 5\n"), "accepted");
  // Found as a new user would (the issue "Hardening"): each names its key and the reason.
  EXPECT_NE(msg("shape = dendrite\nn_spheres = 1\n").find("c.case:2: n_spheres = '1': a dendrite needs at least 6"), std::string::npos)
      << msg("shape = dendrite\nn_spheres = 1\n");
  EXPECT_NE(msg("n_grains = 100000000\n").find("n_grains = '100000000': must be <= 1048567"), std::string::npos);
  EXPECT_NE(msg("shape = dendrite\ntheta_deg = 5\n").find("theta_deg = '5': must be >= 10"), std::string::npos);
  EXPECT_EQ(case_error("\xEF\xBB\xBF" + complete("shape = sphere\n")), "accepted");  // a byte-order mark is not part of a key
  // Omega reaching outside the domain laterally; the rounding of a width in diameters passes.
  EXPECT_NE(msg("omega_m = 0 0.2 0 0.1 0 0.05\n").find("c.case:1: omega_m = '': reaches outside the domain in x or y"), std::string::npos)
      << msg("omega_m = 0 0.2 0 0.1 0 0.05\n");
  EXPECT_EQ(msg("d_env_m = 7.7e-3\ndomain_m = 0.108894 0.108894 0.2\nlateral = periodic\nomega_d = 0 14.1421 0 14.1421 1.5 3.5\n"), "accepted");
}

TEST(CaseFileTest, RequiredKeysAreRequired) {
  EXPECT_NE(case_error("").find("missing required key(s): shape, n_grains, domain_m"), std::string::npos) << case_error("");
  EXPECT_NE(case_error("shape = dendrite\nn_grains = 5\ndomain_m = 1 1 1\n").find("theta_deg"), std::string::npos);
  EXPECT_NE(case_error("shape = globular\nn_grains = 5\ndomain_m = 1 1 1\n").find("xi"), std::string::npos);
}

// The hash is of the resolved case: the order of the keys and defaults written out do not change
// it (reordering used to invalidate a checkpoint), a changed value does; every key is in it.
TEST(CaseFileTest, HashIsOfTheResolvedCase) {
  const std::string a = "shape = dendrite\ntheta_deg = 60\nn_grains = 30\ndomain_m = 0.05 0.05 0.1\nfriction = 0.2\n";
  const std::string reordered = "friction = 0.2\ndomain_m = 0.05 0.05 0.1\nn_grains = 30\ntheta_deg = 60\nshape = dendrite\n";
  const std::string defaults = a + "seed = 1\nkn_n_m = 2000\nsleep = true\n";
  const std::uint64_t h = case_hash(parse_case(a, "a"));
  EXPECT_EQ(case_hash(parse_case(reordered, "b")), h);
  EXPECT_EQ(case_hash(parse_case(defaults, "c")), h);
  EXPECT_NE(case_hash(parse_case(a + "seed = 2\n", "d")), h);
  EXPECT_NE(case_hash(parse_case(a + "output_prefix = x\n", "e")), h - 1);  // output keys: any value
  EXPECT_EQ(case_hash(parse_case(a + "output_prefix = x\nvtk = false\n", "e")), h);
  // Every key of the file format is among the resolved inputs, but those that only say how to
  // compute one (omega_d is read into omega_m; fill_fraction into fill_height_m; the auto
  // stiffness's ratio and impact stiffness into kn_n_m; lengths in d into metres, a time limit in
  // settling times into seconds): the hash is of what they resolve to.
  const std::set<std::string> resolved_through = {"omega_d", "fill_fraction", "kn_static_ratio", "kn_impact_n_m", "kn_impact_ratio",
                                                  "domain_d", "release_drop_d", "max_time_tau"};
  std::set<std::string> resolved;
  for (const auto& [k, v] : resolved_inputs(parse_case(a, "a"))) resolved.insert(k);
  for (const auto& k : case_file_keys())
    if (!resolved_through.count(k)) {
      EXPECT_TRUE(resolved.count(k)) << k << " is not hashed";
    }
  // ... and the resolved inputs hold no other key but the groups as resolved (output only).
  std::size_t derived = 0;
  for (const auto& k : resolved) derived += k.rfind("groups_", 0) == 0;
  EXPECT_EQ(derived, 4u);
  EXPECT_EQ(resolved.size() - derived + resolved_through.size(), case_file_keys().size());
  // Given by its rule or by its value, the same stiffness is the same case.
  const std::string liquid = a + "fluid = glycerol\n";
  const Case by_rule = parse_case(liquid + "kn_n_m = auto\nkn_impact_n_m = 4e5\n", "f");
  char value[64];
  std::snprintf(value, sizeof value, "kn_n_m = %.17g\n", by_rule.contact.kn_n_m);
  EXPECT_EQ(case_hash(parse_case(liquid + value, "g")), case_hash(by_rule));
}

TEST(BlowUpTest, HugeOverlapStopsWithADiagnostic) {
  Case c = free_space(2);
  System s(c, make_sphere(c.grain.d_env_m));
  s.initialise();
  s.bodies()[0].x = Vector3d(0.025, 0.025, 0.025);
  s.bodies()[1].x = Vector3d(0.025 + 0.002, 0.025, 0.025);  // 70% overlap
  try {
    s.step();
    FAIL() << "no diagnostic";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("overlap reached"), std::string::npos);
  }
}

}  // namespace

namespace {

// A run resumed from a checkpoint keeps the trace lines of the steps up to the checkpoint's own:
// by step, since a line's time is printed rounded (a checkpoint at t = 0.30001497 s, its step's
// line reading 0.300015, lost the line when they were compared by time).
TEST(RestartTest, TraceKeptByStepNotByRoundedTime) {
  const std::string trace =
      "# t_s step awake kinetic_energy_J g_omega g_omega_se n_cells z_top_m\n"
      "0.250003 14192 19 6.6e-07 0.022168 0.005799 3 0.0095\n"
      "0.300015 17031 16 2.7e-06 0.022099 0.006862 3 0.0093\n"
      "0.350001 19870 16 2.0e-06 0.022000 0.006000 3 0.0093\n";
  const std::string kept = grainpack::dem::trace_lines_to_step(trace, 17031);
  EXPECT_NE(kept.find("0.300015 17031"), std::string::npos);
  EXPECT_EQ(kept.find("0.350001"), std::string::npos);
  EXPECT_EQ(kept.find('#'), std::string::npos);
  EXPECT_EQ(grainpack::dem::trace_lines_to_step(trace, 17030).find("0.300015"), std::string::npos);
}

}  // namespace
