// SPDX-License-Identifier: BSD-3-Clause
// Drag of the liquid on a grain's equivalent sphere, relative to the local mean liquid velocity.
//   single grain: F = 3 pi mu d U f(Re),  f = C_D Re / 24 with C_D of Appendix A (Oseen below
//     Re = 5, Mikhailov & Freire above), from the library's own drag_coefficient;
//   in a suspension (Di Felice, Int. J. Multiphase Flow 20, 153 (1994)): the interstitial slip U,
//     Re_p = rho_f d eps |U| / mu and the voidage function eps^(-chi), chi = 3.7 - 0.65
//     exp(-(1.5 - log10 Re_p)^2 / 2); the force on the grain is that drag over eps (the fluid's
//     own pressure gradient pushing on the grain, "model B" of Zhou et al., J. Fluid Mech. 661,
//     482 (2010)), which makes a closed column settle as eps^(chi + 1) ~ eps^4.7 at low Re, the
//     Richardson-Zaki exponent.
#ifndef GRAINPACK_PRECOMPUTE_DEM_DRAG_HPP
#define GRAINPACK_PRECOMPUTE_DEM_DRAG_HPP

#include <string>

namespace grainpack::dem {

enum class DragLaw { none, stokes, appendix_a };
DragLaw drag_law_from(const std::string& name);  // "none" | "stokes" | "appendix_a"

// Di Felice's exponent chi(Re_p); 3.7 in the Stokes limit.
double di_felice_exponent(double re_p);

struct DragModel {
  DragLaw law = DragLaw::none;
  bool voidage = false;  // Di Felice correction on
  double rho_f = 0, mu = 0, d = 0;
  // beta (N s/m) with F = beta (u_liquid - v) at slip speed |U| (m/s) and voidage eps in (0, 1].
  double beta(double slip_speed, double eps) const;
};

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_DRAG_HPP
