// SPDX-License-Identifier: BSD-3-Clause
// The floor's start-up (docs/demo_solver.md, "Start-up at the floor"). A uniform suspension at
// rest on a closed floor at t = 0 starts a wave from the corner (z = 0, t = 0): for m > 1 a
// rarefaction fan with the shock attached to it, for m = 1 a shock. A fixed grid takes a few
// steps to fill its floor cell, and that delay of O(dz) shifts the wave for good: the fan's
// interior converges at first order however well the scheme resolves it later. Here the start
// runs on nested sub-columns over the floor, each kRatio times finer than the one above it, down
// to cells of dz^2 / height (so the shift is O(dz^2)); each runs until the disturbance spans kSpan
// cells of the column above it, then is averaged onto that column's bottom cells (conservatively:
// the sub-column's open top takes the same flux of the uniform suspension as the face above
// those cells). Only the first instants are computed finer: a handful of sub-columns of
// (kSpan + kMargin) kRatio cells each.
#ifndef GRAINPACK_DEMO_STARTUP_HPP
#define GRAINPACK_DEMO_STARTUP_HPP

#include <vector>

#include "mushy1d.hpp"

namespace mushy {

struct StartUp {
  double t = 0;           // time of the state returned (0: no start-up run)
  int levels = 0;         // nested sub-columns used
  long steps = 0;         // steps of the column itself (the sub-columns' are in the visits)
  long cell_visits = 0;   // cells worked on, over every level and stage
};

// Whether the case has the corner that the start-up resolves: a uniform suspension and nothing
// else (no growth, no nucleation), a column long against the sub-columns, floor_startup on.
bool startup_applies(const Config& c);

// Advances y, the column's initial state, to the time at which the wave from the floor spans
// kSpan cells, at most to t_max, with the start computed on the finer sub-columns.
StartUp start_up(const Config& c, const gp_table* table, double t_max, std::vector<double>& y);

}  // namespace mushy

#endif  // GRAINPACK_DEMO_STARTUP_HPP
