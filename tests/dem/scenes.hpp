// SPDX-License-Identifier: BSD-3-Clause
// Small DEM scenes shared by the tests in tests/dem/.
#ifndef GRAINPACK_TESTS_DEM_SCENES_HPP
#define GRAINPACK_TESTS_DEM_SCENES_HPP

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <cmath>

#include "case_file.hpp"
#include "resolve.hpp"
#include "grain.hpp"
#include "run.hpp"
#include "system.hpp"

namespace grainpack::dem::test {

// An enumerated case input by its name (throws on an unknown one: a test's typo fails loudly).
template <class E>
E named(const std::string& name) {
  E e{};
  if (!from_string(name, e)) throw std::invalid_argument("no such value: " + name);
  return e;
}

// n spheres in a 5 cm box without gravity, drag or sleeping.
inline Case free_space(int n) {
  Case c;
  c.grain.shape = Shape::sphere;
  c.scene.n_grains = n;
  c.scene.domain_m = {0.05, 0.05, 0.05};
  c.integration.gravity_m_s2 = 0;
  c.integration.drag_time_s = 0;
  c.stopping.sleep = false;
  return c;
}

// Sphere 0 asleep on the floor (hence fixed while it sleeps), sphere 1 high above it, free.
struct SphereOnSleeper {
  Case c;
  System s;
  SphereOnSleeper(double mu, double wake_speed) : c(scene(mu, wake_speed)), s(c, make_sphere(c.grain.d_env_m)) {
    s.initialise();
    auto& b = s.bodies();
    b[0].x = Eigen::Vector3d(0.025, 0.025, 0.0035);
    b[1].x = Eigen::Vector3d(0.025, 0.025, 0.15);  // falls later at ~0.2 m/s
    for (int k = 0; k < 20000 && !b[0].asleep; ++k) s.step();
  }
  static Case scene(double mu, double wake_speed) {
    Case c = free_space(2);
    c.integration.gravity_m_s2 = 9.81;
    c.integration.drag_time_s = 0.02;
    c.stopping.sleep = true;
    c.scene.domain_m = {0.05, 0.05, 0.2};
    c.stopping.wake_speed_m_s = wake_speed;
    c.contact.friction = mu;
    return c;
  }
  // Sphere 1 just touching sphere 0 at 'angle' from the vertical (in x), moving at v.
  void place(double angle, const Eigen::Vector3d& v) {
    auto& b = s.bodies();
    b[1].x = b[0].x + (c.grain.d_env_m - 2e-7) * Eigen::Vector3d(std::sin(angle), 0, std::cos(angle));
    b[1].v = v;
    b[1].L.setZero();
  }
};

// n dendrites of a few contact spheres, placed by random sequential addition in a box.
inline std::unique_ptr<System> placed_dendrites(Case c, int n, int n_spheres, std::array<double, 3> domain, double theta_deg = 45) {
  c.grain.shape = Shape::dendrite;
  c.grain.theta_deg = theta_deg;
  c.grain.n_spheres = n_spheres;
  c.scene.n_grains = n;
  c.scene.domain_m = domain;
  auto s = std::make_unique<System>(c, make_template(c));
  s->initialise();
  return s;
}

// Every grain feels its weight and nothing else: no two grains (or images) touch.
inline void expect_weight_only(System& s) {
  const auto F = s.unbalanced_forces();
  for (const auto& f : F) {
    EXPECT_NEAR(f.x(), 0, 1e-15);
    EXPECT_NEAR(f.y(), 0, 1e-15);
    EXPECT_NEAR(f.z(), -s.mass() * s.config().integration.gravity_m_s2, 1e-15);
  }
}

// Thirty coarse dendrites settling in a small box: enough contacts and list rebuilds for the
// bit-for-bit tests, in a few seconds.
inline Case small_dendrite_case() {
  Case c;
  c.grain.shape = Shape::dendrite;
  c.grain.n_spheres = 80;
  c.scene.n_grains = 30;
  c.scene.domain_m = {0.04, 0.04, 0.06};
  return c;
}

inline void expect_same_grains(const System& a, const System& b) {
  ASSERT_EQ(a.bodies().size(), b.bodies().size());
  for (std::size_t g = 0; g < a.bodies().size(); ++g) {
    EXPECT_EQ(a.bodies()[g].x, b.bodies()[g].x);  // bit for bit
    EXPECT_EQ(a.bodies()[g].q.coeffs(), b.bodies()[g].q.coeffs());
    EXPECT_EQ(a.bodies()[g].asleep, b.bodies()[g].asleep);
  }
}

}  // namespace grainpack::dem::test

#endif  // GRAINPACK_TESTS_DEM_SCENES_HPP
