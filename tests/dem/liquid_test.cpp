// SPDX-License-Identifier: BSD-3-Clause
// The liquid's forces, each against its analytic value: terminal speed (Appendix A), buoyant
// rest, the exact drag step at a relaxation time far below the step, the wet rebound law,
// hindered settling (Richardson-Zaki), and the dimensionless inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "case_file.hpp"
#include "resolve.hpp"
#include "drag.hpp"
#include "grain.hpp"
#include "hydro.hpp"
#include "liquid.hpp"
#include "lubrication.hpp"
#include "scenes.hpp"
#include "system.hpp"

namespace {

using namespace grainpack::dem;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// One free sphere of the experiments (5.92 mm, 1391 kg/m3) in a Table III fluid, far from walls.
Case sphere_in(const std::string& fluid) {
  Case c = test::free_space(1);
  c.grain.d_env_m = 5.92e-3;
  c.grain.density_kg_m3 = 1391;
  c.scene.domain_m = {0.1, 0.1, 10.0};
  c.integration.gravity_m_s2 = 9.81;
  c.liquid.fluid = test::named<Fluid>(fluid);
  c.liquid.hindered = false;
  resolve_liquid(c);
  return c;
}

TEST(LiquidTest, SingleGrainReachesTheLibrarysSettlingSpeed) {
  // Stokes regime (glycerol, Re 0.013) and the Mikhailov-Freire branch (glycerol-water, Re 6.3):
  // the DEM's drag and the library's Eq. A1 are one definition.
  for (const char* fluid : {"glycerol", "glycerol_water"}) {
    Case c = sphere_in(fluid);
    System s(c, make_sphere(c.grain.d_env_m));
    s.initialise();
    s.bodies()[0].x = Vector3d(0.05, 0.05, 9.0);
    s.bodies()[0].v.setZero();
    const auto ref = grainpack::detail::settling_velocity(c.grain.density_kg_m3, c.liquid.fluid_density_kg_m3, c.liquid.fluid_viscosity_pa_s,
                                                          c.grain.d_env_m, c.integration.gravity_m_s2);
    const double tau = s.liquid().translational_mass * ref.v / s.liquid().buoyant_weight;  // relaxation time
    const int steps = static_cast<int>(30 * tau / s.dt()) + 10;
    for (int k = 0; k < steps; ++k) s.step();
    EXPECT_NEAR(-s.bodies()[0].v.z() / ref.v, 1.0, 1e-6) << fluid;
  }
}

TEST(LiquidTest, DragStepIsExactAtAnyRelaxationTime) {
  // Stokes drag is linear: from rest, v(t) = v_t (1 - exp(-t / tau)) exactly, whether the step
  // is a tenth of tau or a thousand taus (St = 1e-3 and below). The error at the step's end is
  // rounding only.
  for (double ratio : {0.1, 10.0, 1000.0}) {
    Case c = sphere_in("glycerol");
    c.liquid.drag_law = DragLaw::stokes;
    const Liquid l = make_liquid(c, kPi / 6 * std::pow(c.grain.d_env_m, 3));
    const double beta = 3 * kPi * c.liquid.fluid_viscosity_pa_s * c.grain.d_env_m, tau = l.translational_mass / beta;
    c.integration.dt_s = ratio * tau;
    c.contact.kn_n_m = 1e-12;  // no contacts here: a soft spring keeps dt_s below half the contact time
    System s(c, make_sphere(c.grain.d_env_m));
    s.initialise();
    s.bodies()[0].x = Vector3d(0.05, 0.05, 9.0);
    s.bodies()[0].v.setZero();
    const double vt = l.buoyant_weight / beta;
    for (int k = 1; k <= 5; ++k) {
      s.step();
      EXPECT_NEAR(-s.bodies()[0].v.z(), vt * -std::expm1(-k * c.integration.dt_s / tau), 1e-12 * vt) << "dt/tau " << ratio;
    }
  }
}

TEST(LiquidTest, GrainRestsOnTheFloorUnderItsBuoyantWeight) {
  Case c = sphere_in("glycerol");
  c.scene.domain_m = {0.05, 0.05, 0.05};
  System s(c, make_sphere(c.grain.d_env_m));
  s.initialise();
  s.bodies()[0].x = Vector3d(0.025, 0.025, 0.5 * c.grain.d_env_m + 1e-4);
  for (int k = 0; k < 200000; ++k) s.step();
  const double kw = c.contact.wall_stiffness_ratio * c.contact.kn_n_m;
  const double w_buoyant = (c.grain.density_kg_m3 - c.liquid.fluid_density_kg_m3) * kPi / 6 * std::pow(c.grain.d_env_m, 3) * c.integration.gravity_m_s2;
  EXPECT_NEAR(0.5 * c.grain.d_env_m - s.bodies()[0].x.z(), w_buoyant / kw, 1e-3 * w_buoyant / kw);
  // The dry weight would press it 1 / (1 - rho_f / rho_s) = 10.8 times deeper.
  EXPECT_NEAR(s.mass() * c.integration.gravity_m_s2 / s.buoyant_weight(), 1 / (1 - 1262.0 / 1391.0), 1e-9);
}

// Density scaling (inertia_scale = s) multiplies what the forces accelerate, never the forces:
// the step grows by sqrt(s), the Stokes relaxation time by s, and the terminal speed and the
// static overlap of a resting grain stay those of the physical grain.
TEST(InertiaScaleTest, ScalesTheRelaxationTimeAndTheStepNotTheForces) {
  Case c = sphere_in("glycerol");
  c.liquid.drag_law = DragLaw::stokes;  // linear: the exact drag step gives v(t) in closed form
  const Liquid l = make_liquid(c, kPi / 6 * std::pow(c.grain.d_env_m, 3));
  const double beta = 3 * kPi * c.liquid.fluid_viscosity_pa_s * c.grain.d_env_m, tau = l.translational_mass / beta;
  const double vt = l.buoyant_weight / beta;
  System ref(c, make_sphere(c.grain.d_env_m));
  for (double scale : {10.0, 100.0}) {
    Case cs = c;
    cs.integration.inertia_scale = scale;
    System s(cs, make_sphere(cs.grain.d_env_m));
    EXPECT_NEAR(s.dt() / ref.dt(), std::sqrt(scale), 1e-12) << scale;
    EXPECT_NEAR(s.buoyant_weight() / ref.buoyant_weight(), 1.0, 1e-15) << scale;
    EXPECT_NEAR(s.mass() / ref.mass(), scale, 1e-12) << scale;
    s.initialise();
    s.bodies()[0].x = Vector3d(0.05, 0.05, 9.0);
    s.bodies()[0].v.setZero();
    for (int k = 1; k <= 5; ++k) {
      s.step();
      EXPECT_NEAR(-s.bodies()[0].v.z(), vt * -std::expm1(-k * s.dt() / (scale * tau)), 1e-12 * vt) << scale;
    }
  }
  // Resting on the floor: the buoyant weight's overlap, whatever the inertia.
  Case cf = sphere_in("glycerol");
  cf.scene.domain_m = {0.05, 0.05, 0.05};
  cf.integration.inertia_scale = 10;
  System s(cf, make_sphere(cf.grain.d_env_m));
  s.initialise();
  s.bodies()[0].x = Vector3d(0.025, 0.025, 0.5 * cf.grain.d_env_m + 1e-4);
  for (int k = 0; k < 100000; ++k) s.step();
  const double kw = cf.contact.wall_stiffness_ratio * cf.contact.kn_n_m;
  EXPECT_NEAR(0.5 * cf.grain.d_env_m - s.bodies()[0].x.z(), s.buoyant_weight() / kw, 1e-3 * s.buoyant_weight() / kw);
}

TEST(InertiaScaleTest, IsCheckedAndHashNeutralAtOne) {
  const std::string a = "shape = sphere\nn_grains = 2\ndomain_m = 0.1 0.1 0.1\n";
  EXPECT_EQ(case_hash(parse_case(a + "inertia_scale = 1\n", "a.case")), case_hash(parse_case(a, "b.case")));
  EXPECT_NE(case_hash(parse_case(a + "inertia_scale = 10\n", "a.case")), case_hash(parse_case(a, "b.case")));
  try {
    parse_case(a + "inertia_scale = 0.5\n", "s.case");
    FAIL() << "inertia_scale below 1 accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("inertia_scale"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.case"), std::string::npos) << e.what();
  }
}

// Rebound of a sphere hitting the floor at normal speed v through a liquid whose viscosity gives
// the impact Stokes number st; measured just after it leaves the floor.
double rebound(double st, double e_dry) {
  Case c = sphere_in("water");
  c.liquid.fluid = Fluid::custom;
  c.liquid.fluid_density_kg_m3 = 1000;
  const double v = 0.1, cm = 0.5;
  c.liquid.fluid_viscosity_pa_s = (c.grain.density_kg_m3 + cm * c.liquid.fluid_density_kg_m3) * c.grain.d_env_m * v / (9 * st);
  resolve_liquid(c);
  c.integration.gravity_m_s2 = 0;  // the impact alone
  c.contact.kn_n_m = 2e4;      // contact time << relaxation time: the drag takes < 0.1 % during contact at St >= 10
  c.contact.restitution = e_dry;
  c.scene.domain_m = {0.05, 0.05, 0.05};
  System s(c, make_sphere(c.grain.d_env_m));
  s.initialise();
  auto& b = s.bodies()[0];
  const double r = 0.5 * c.grain.d_env_m;
  b.x = Vector3d(0.025, 0.025, r + 1e-6);
  b.v = Vector3d(0, 0, -v);
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    s.step();
    if (b.x.z() < r) touched = true;
    if (touched && b.x.z() >= r) return b.v.z() / v;
  }
  return 0;  // never left the floor
}

TEST(LubricationTest, WetReboundFollowsLegendresLaw) {
  // e / e_dry = exp(-35 / St) (Legendre et al., Chem. Eng. Sci. 61, 3543 (2006)).
  const double e_dry = 0.8;
  for (double st : {1.0, 10.0, 100.0, 1000.0}) {
    const double want = wet_restitution(e_dry, st);
    EXPECT_NEAR(rebound(st, e_dry), want, 0.005 + 0.01 * want) << "St " << st;
  }
  EXPECT_NEAR(wet_restitution(e_dry, 35.0), e_dry / std::exp(1.0), 1e-15);
  EXPECT_EQ(wet_restitution(e_dry, 0.0), 0.0);
  EXPECT_NEAR(damping_ratio_for_restitution(std::exp(-kPi)), 1 / std::sqrt(2.0), 1e-15);
}

// Mean settling speed of a simple-cubic suspension at solid fraction phi that fills the box,
// in its middle layers once the grains have relaxed and before the bed reaches them.
double suspension_speed(double phi, bool hindered) {
  const double d = 1e-3, a = d * std::cbrt(kPi / (6 * phi));
  const int nx = 8, nz = 40;
  Case c = test::free_space(nx * nx * nz);
  c.grain.d_env_m = d;
  c.grain.density_kg_m3 = 1391;
  c.integration.gravity_m_s2 = 9.81;
  c.liquid.fluid = Fluid::glycerol;
  c.liquid.hindered = hindered;
  c.liquid.slab_height_d = a / d;  // one layer per slab: the slabs see the mean fraction exactly
  c.scene.domain_m = {nx * a, nx * a, (nz + 20) * a};
  c.contact.kn_n_m = 1;
  resolve_liquid(c);
  System s(c, make_sphere(d));
  s.initialise();
  int g = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i) {
        s.bodies()[g].x = Vector3d((i + 0.5) * a, (j + 0.5) * a, (k + 10.5) * a);
        s.bodies()[g].v.setZero();
        s.bodies()[g++].L.setZero();
      }
  const double tau = s.liquid().translational_mass / (3 * kPi * c.liquid.fluid_viscosity_pa_s * d);
  const int steps = static_cast<int>(20 * tau / s.dt()) + 1;
  for (int k = 0; k < steps; ++k) s.step();
  double v = 0;
  int n = 0;
  for (const auto& b : s.bodies())
    if (b.x.z() > 20 * a && b.x.z() < 40 * a) {
      v += -b.v.z();
      ++n;
    }
  return v / n;
}

TEST(CollectiveSettlingTest, SuspensionSettlesAtTheRichardsonZakiSpeed) {
  // Richardson & Zaki, Trans. Inst. Chem. Eng. 32, 35 (1954): v = v_t (1 - phi)^n, n = 4.65
  // for Re < 0.2 (here 1e-4).
  const double d = 1e-3, rho_s = 1391, rho_f = 1262, mu = 1.18;
  const double vt = (rho_s - rho_f) * 9.81 * d * d / (18 * mu) / (1 + 3.0 / 16 * 0);  // Stokes (Oseen term < 1e-4)
  for (double phi : {0.05, 0.1, 0.2, 0.3, 0.4}) {
    const double rz = vt * std::pow(1 - phi, 4.65);
    EXPECT_NEAR(suspension_speed(phi, true) / rz, 1.0, 0.10) << "phi " << phi;
  }
  // Without collective settling the suspension falls at the single-grain speed: the test fails.
  EXPECT_GT(suspension_speed(0.3, false) / (vt * std::pow(0.7, 4.65)), 4.0);
}

TEST(DragTest, DiFeliceExponent) {
  EXPECT_NEAR(di_felice_exponent(1e-6), 3.7, 1e-12);
  EXPECT_NEAR(di_felice_exponent(std::pow(10.0, 1.5)), 3.05, 1e-12);  // minimum at log10 Re = 1.5
  EXPECT_NEAR(di_felice_exponent(1e6), 3.7, 1e-3);
}

TEST(GroupsTest, ViscosityForAStokesNumberRoundTrips) {
  for (double st : {1e-3, 1e-1, 10.0, 1e3}) {
    const double mu = viscosity_for_stokes(st, 1484, 1262, 7.7e-3, 9.81);
    const double v = grainpack::detail::settling_velocity(1484, 1262, mu, 7.7e-3, 9.81).v;
    EXPECT_NEAR(grainpack::detail::stokes_number(1484, 7.7e-3, v, mu) / st, 1.0, 1e-9) << st;
  }
  EXPECT_THROW(viscosity_for_stokes(1e9, 1484, 1262, 7.7e-3, 9.81), std::invalid_argument);
}

TEST(GroupsTest, CaseByGroupsEqualsCaseInPhysicalUnits) {
  // Glycerol spheres given by Table III, then by their groups: the same fluid comes back.
  const Case phys = parse_case("shape = sphere\nn_grains = 10\ndomain_m = 0.1 0.1 0.1\nd_env_m = 5.92e-3\ndensity_kg_m3 = 1391\nfluid = glycerol\n", "p.case");
  const Groups gp = case_groups(phys);
  char groups[160];
  std::snprintf(groups, sizeof groups, "stokes_number = %.17g\ndensity_ratio = %.17g\n", gp.stokes, gp.density_ratio);
  const Case grp =
      parse_case(std::string("shape = sphere\nn_grains = 10\ndomain_m = 0.1 0.1 0.1\nd_env_m = 5.92e-3\ndensity_kg_m3 = 1391\nfluid = groups\n") + groups, "g.case");
  EXPECT_NEAR(grp.liquid.fluid_viscosity_pa_s / 1.180, 1.0, 1e-5);
  EXPECT_NEAR(grp.liquid.fluid_density_kg_m3 / 1262, 1.0, 1e-5);
}

TEST(GroupsTest, FreeFallCaseByGroupsEqualsAirCase) {
  // Air with a 0.5 m free fall: St is that of the impact speed (Eq. A2), so the groups give back
  // air's viscosity and density.
  const std::string grain = "shape = sphere\nn_grains = 10\ndomain_m = 0.1 0.1 0.1\nd_env_m = 5.92e-3\ndensity_kg_m3 = 1391\n"
                            "release = free_fall\nrelease_drop_m = 0.5\n";
  const Case phys = parse_case(grain + "fluid = air\n", "p.case");
  const Groups gp = case_groups(phys);
  ASSERT_TRUE(gp.free_fall);
  char groups[160];
  std::snprintf(groups, sizeof groups, "stokes_number = %.17g\ndensity_ratio = %.17g\n", gp.stokes, gp.density_ratio);
  const Case grp = parse_case(grain + "fluid = groups\n" + groups, "g.case");
  EXPECT_NEAR(grp.liquid.fluid_viscosity_pa_s / 0.018e-3, 1.0, 1e-9);
  EXPECT_NEAR(grp.liquid.fluid_density_kg_m3 / 1.2, 1.0, 1e-9);
  EXPECT_NEAR(case_groups(grp).stokes / gp.stokes, 1.0, 1e-12);
}

TEST(GroupsTest, AutoNumericsReproduceTheValidatedGlycerolCase) {
  // The glycerol dendrite case of docs/validation.md section 9 set its numerics by hand
  // (make_case.sh): kn = 5000 W'/d = 338 N/m, sleep 2e-5 and wake 1e-4 m/s, 300 s. The auto rules
  // give the same stiffness exactly and speeds and time limit within a factor 1.3 of those.
  const std::string grain = "shape = dendrite\ntheta_deg = 45\nn_spheres = 60\nn_grains = 500\nd_env_m = 7.7e-3\n"
                            "density_kg_m3 = 1484\ndomain_m = 0.077 0.077 0.3\nfluid = glycerol\n";
  const Case c = parse_case(grain + "fill_fraction = 0.12\nkn_n_m = auto\nkn_impact_n_m = 4e5\nsleep_speed_m_s = auto\n"
                                    "wake_speed_m_s = auto\nmax_time_s = auto\ntrace_every_s = auto\n", "a.case");
  const double w = (1484 - 1262) * std::numbers::pi / 6 * std::pow(7.7e-3, 3) * 9.81;
  EXPECT_NEAR(c.contact.kn_n_m, 5000 * w / 7.7e-3, 1e-9 * c.contact.kn_n_m);
  EXPECT_NEAR(c.scene.fill_height_m, 500 * std::numbers::pi / 6 * std::pow(7.7e-3, 3) / (0.077 * 0.077 * 0.12), 1e-12);
  EXPECT_GT(c.stopping.sleep_speed_m_s, 2e-5 / 1.3);
  EXPECT_LT(c.stopping.sleep_speed_m_s, 2e-5 * 1.3);
  EXPECT_GT(c.stopping.wake_speed_m_s, 1e-4 / 1.3);
  EXPECT_LT(c.stopping.wake_speed_m_s, 1e-4 * 1.3);
  // The run ended at 60 s simulated: the limit must leave room, and not be a waste of 10x.
  EXPECT_GT(c.stopping.max_time_s, 80);
  EXPECT_LT(c.stopping.max_time_s, 300);
  EXPECT_DOUBLE_EQ(c.measurement.trace_every_s, c.stopping.max_time_s / 100);
  // In air after a 0.5 m fall, the impact criterion sets kn: 4e5 N/m at 3.13 m/s.
  const Case air = parse_case("shape = dendrite\ntheta_deg = 45\nn_spheres = 60\nn_grains = 500\nd_env_m = 7.7e-3\n"
                              "density_kg_m3 = 1484\ndomain_m = 0.077 0.077 0.3\nfluid = air\nrelease = free_fall\n"
                              "release_drop_m = 0.5\nkn_n_m = auto\nkn_impact_n_m = 4e5\n", "b.case");
  EXPECT_NEAR(air.contact.kn_n_m, 4e5, 2e3);
  // What auto needs is named.
  auto error_of = [&](const std::string& text) {
    try {
      parse_case(text, "x.case");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(grain + "kn_n_m = auto\n").find("kn_impact_n_m"), std::string::npos);
  EXPECT_NE(error_of("shape = sphere\nn_grains = 10\ndomain_m = 0.1 0.1 0.1\nmax_time_s = auto\n").find("x.case:4: max_time_s"),
            std::string::npos);
  EXPECT_NE(error_of(grain + "fill_fraction = 0.12\nfill_height_m = 0.1\n").find("not both"), std::string::npos);
  EXPECT_NE(error_of(grain + "fill_fraction = 0.001\n").find("above the domain's height"), std::string::npos);
  EXPECT_NE(error_of(grain + "trace_every_s = auto\n").find("needs max_time_s = auto"), std::string::npos);
}

TEST(GroupsTest, LiquidKeysAreCheckedAgainstTheFluid) {
  auto error_of = [](const std::string& text) {
    try {
      parse_case(text + "shape = sphere\nn_grains = 10\ndomain_m = 0.1 0.1 0.1\n", "x.case");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("fluid = custom\nfluid_density_kg_m3 = 1000\n").find("fluid_viscosity_pa_s"), std::string::npos);
  EXPECT_NE(error_of("fluid = glycerol\ndrag_time_s = 0.01\n").find("x.case:2: drag_time_s"), std::string::npos);
  EXPECT_NE(error_of("hindered = false\n").find("applies only with a liquid"), std::string::npos);
  EXPECT_NE(error_of("density_kg_m3 = 1000\nfluid = glycerol\n").find("denser than the grains"), std::string::npos);
  EXPECT_NE(error_of("fluid = groups\nstokes_number = 1e12\ndensity_ratio = 0.9\n").find("stokes_number"), std::string::npos);
  EXPECT_NE(error_of("release = terminal\n").find("needs a liquid"), std::string::npos);
}

}  // namespace

namespace {

// A sphere set sliding on the floor at v0 without spin, dry, wall friction mu.
struct SlidingSphere {
  Case c;
  System s;
  explicit SlidingSphere(double mu, double mu_r = 0) : c(scene(mu, mu_r)), s(c, make_sphere(c.grain.d_env_m)) {
    s.initialise();
    auto& b = s.bodies()[0];
    b.x = Vector3d(0.05, 0.5, 0.5 * c.grain.d_env_m - 9.81 * s.mass() / (c.contact.wall_stiffness_ratio * c.contact.kn_n_m));  // at rest depth
    b.v.setZero();
    b.L.setZero();
  }
  static Case scene(double mu, double mu_r) {
    Case c = test::free_space(1);
    c.integration.gravity_m_s2 = 9.81;
    c.scene.domain_m = {2.0, 1.0, 0.05};
    c.contact.wall_friction = mu;
    c.contact.rolling_friction = mu_r;
    c.contact.kn_n_m = 2e4;
    return c;
  }
};

TEST(WallFrictionTest, SlidingSphereRollsAtFiveSevenths) {
  // A sphere launched sliding on a plane slips for t = 2 v0 / (7 mu g) and then rolls at 5/7 v0
  // whatever mu (rigid-body mechanics; no rolling resistance).
  const double v0 = 0.2;
  for (double mu : {0.1, 0.4}) {
    SlidingSphere t(mu);
    auto& b = t.s.bodies()[0];
    b.v = Vector3d(v0, 0, 0);
    const double r = 0.5 * t.c.grain.d_env_m, t_slip = 2 * v0 / (7 * mu * 9.81);
    double t_rolling = -1;
    for (int k = 0; k < 200000 && t.s.stats().time < 2 * t_slip; ++k) {
      t.s.step();
      const double w = (b.L.y() / (t.s.mass() * t.s.grain().inertia_per_mass.y()));  // omega_y
      if (t_rolling < 0 && std::abs(b.v.x() - w * r) < 0.01 * v0) t_rolling = t.s.stats().time;
    }
    EXPECT_NEAR(b.v.x() / v0, 5.0 / 7.0, 0.01) << "mu " << mu;
    EXPECT_NEAR(t_rolling / t_slip, 1.0, 0.05) << "mu " << mu;
  }
  // Without wall friction it slides on at v0.
  SlidingSphere t(0);
  t.s.bodies()[0].v = Vector3d(v0, 0, 0);
  for (int k = 0; k < 20000; ++k) t.s.step();
  EXPECT_NEAR(t.s.bodies()[0].v.x(), v0, 1e-9);
}

TEST(RollingResistanceTest, RollingSphereStopsWhereTheTorqueSays) {
  // Rolling without slip against a resisting torque mu_r R m g: deceleration 5 mu_r g / 7, so a
  // sphere rolling at v0 stops after v0^2 / (2 a).
  const double v0 = 0.05, mu_r = 0.05;
  SlidingSphere t(0.5, mu_r);
  auto& b = t.s.bodies()[0];
  const double r = 0.5 * t.c.grain.d_env_m, I = t.s.mass() * t.s.grain().inertia_per_mass.y();
  b.v = Vector3d(v0, 0, 0);
  b.L = Vector3d(0, I * v0 / r, 0);  // rolling
  const double x0 = b.x.x(), a = 5 * mu_r * 9.81 / 7;
  for (int k = 0; k < 400000 && t.s.stats().time < 2 * v0 / a; ++k) t.s.step();
  EXPECT_LT(std::abs(b.v.x()), 0.01 * v0);
  EXPECT_NEAR((b.x.x() - x0) / (v0 * v0 / (2 * a)), 1.0, 0.03);
}

}  // namespace
