// SPDX-License-Identifier: BSD-3-Clause
// The flight schedule of multirate stepping (free_flight_steps = K > 1): every K steps, at a
// flight boundary, a grain that nothing can touch within the coming K steps flies them in one
// exact step of its free motion and sits out the steps between (free_flight.cpp). This holds who
// is flying until when, and what the boundary step found.
#ifndef GRAINPACK_PRECOMPUTE_DEM_FLIGHT_HPP
#define GRAINPACK_PRECOMPUTE_DEM_FLIGHT_HPP

#include <cstdint>
#include <vector>

namespace grainpack::dem {

class FlightSchedule {
 public:
  int span_steps = 1;  // K (1: no flights)
  bool classify = false;  // this step is a flight boundary and flights are flown
  double reach = 0;       // m: the boundary step's reach (twice the bound on any closing)
  // Per grain: the step at which its flight ends (not flying when <= the step count); flying
  // this step; something can touch it within the coming flight (written by the boundary step's
  // force pass); a partner touched it before its flight ended.
  std::vector<std::int64_t> land_step;
  std::vector<std::uint8_t> flying, near, cut_short;

  void reset(std::size_t n) {
    land_step.assign(n, 0);
    flying.assign(n, 0);
    near.assign(n, 0);
    cut_short.assign(n, 0);
  }
  // Every grain at the same simulated time at step `step`: no flight under way.
  bool synchronous(std::int64_t step) const { return span_steps == 1 || step % span_steps == 0; }
  bool flying_at(std::size_t g, std::int64_t step) const { return land_step[g] > step; }
  // At step `step`: whether it is a boundary at which flights may be flown.
  bool boundary(std::int64_t step) const { return span_steps > 1 && step % span_steps == 0; }
  // The boundary's reach from the fastest grain's speed v_max (m/s, rotation included) and the
  // largest acceleration a_max (m/s2) over the span K dt: twice the bound on how far any two
  // spheres can close. Lists must hold through it too, so a reach beyond half the skin flies nothing.
  void begin(double v_max, double a_max, double dt, double skin) {
    const double span = span_steps * dt;
    reach = 2 * (2 * v_max * span + a_max * span * span);
    classify = reach < 0.5 * skin;
  }
  // After step `step`: counts the flights begun at it, lands the fliers cut short at the next step.
  void end_step(std::int64_t step, std::int64_t& flights, std::int64_t& flights_cut_short) {
    for (std::size_t g = 0; g < land_step.size(); ++g) {
      if (classify && land_step[g] > step) ++flights;
      near[g] = 0;
      if (cut_short[g]) {
        cut_short[g] = 0;
        land_step[g] = step + 1;
        ++flights_cut_short;
      }
    }
  }
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_FLIGHT_HPP
