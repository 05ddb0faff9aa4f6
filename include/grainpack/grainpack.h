/* SPDX-License-Identifier: BSD-3-Clause */
/* libgrainpack public C API: packing fraction of sedimented equiaxed grains, g(chi, St). */
#ifndef GRAINPACK_GRAINPACK_H
#define GRAINPACK_GRAINPACK_H

#include <stddef.h>

#include "grainpack/export.h"
#include "grainpack/version.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Status of every fallible call.
 *  0 is success, > 0 a warning (outputs are valid), < 0 an error (outputs are untouched). */
typedef enum gp_status {
  GP_OK = 0,
  GP_WARN_CLAMPED = 1,    /**< some input lay outside the table and was clamped to its edge */
  GP_ERR_NULL_ARG = -1,   /**< a required pointer was NULL */
  GP_ERR_DOMAIN = -2,     /**< an input is NaN, infinite or outside its physical domain */
  GP_ERR_IO = -3,         /**< a file could not be opened, read or written */
  GP_ERR_FORMAT = -4,     /**< a table file is malformed (message names file, line, reason) */
  GP_ERR_VERSION = -5,    /**< a table file has an unsupported format version */
  GP_ERR_ALLOC = -6,      /**< out of memory */
  GP_ERR_NO_SOLUTION = -7,/**< an inverse or a nonlinear solve has no solution for the input */
  GP_ERR_UNAVAILABLE = -8,/**< this build has no built-in table of the family asked for */
  GP_ERR_FAMILY = -9,     /**< a table file is of another family than the one asked for */
  GP_ERR_INTERNAL = -99   /**< a bug: please report it */
} gp_status;

/** What a lookup does with chi or St outside the table's axes (but inside the physical domain). */
typedef enum gp_range_policy {
  GP_RANGE_ERROR = 0, /**< return GP_ERR_DOMAIN and leave outputs untouched */
  GP_RANGE_CLAMP = 1, /**< evaluate at the nearest table edge and return GP_WARN_CLAMPED */
  /* Not policies: they make every int a value of the type, so that a wrong integer passed from C
     or Fortran is checked and refused (GP_ERR_DOMAIN), not undefined behaviour in the library. */
  GP_RANGE_INT_MIN_ = -2147483647 - 1,
  GP_RANGE_INT_MAX_ = 2147483647
} gp_range_policy;

/** Interpolation scheme of a table handle. */
typedef enum gp_scheme {
  GP_SCHEME_BILINEAR = 0, /**< C0, piecewise bilinear in (chi, log10 St) */
  GP_SCHEME_MONOTONE = 1, /**< bicubic Hermite in (chi, log10 St) on corner partials chosen at
                               open (PCHIP along each axis, limited): C1 everywhere, never leaves
                               the range of the four cell corners, returns every node exactly */
  GP_SCHEME_INT_MIN_ = -2147483647 - 1, /* not schemes: see gp_range_policy */
  GP_SCHEME_INT_MAX_ = 2147483647
} gp_scheme;

/** The grain family a table is made for. Packings do not collapse on chi across families (at
 *  chi ~ 0.75 globular and dendritic grains differ by ~0.1), so a DEM table holds one family. */
typedef enum gp_family {
  GP_FAMILY_ANY = 0,       /**< not family-specific: a correlation, a v1 file; opening the built-in
                                table of "any" gives the default table (the dendritic DEM table
                                when this build has it), whose own family is dendritic */
  GP_FAMILY_DENDRITIC = 1, /**< dendritic envelopes (Sec. II A: cube and six pyramids), spheres at chi = 1 */
  GP_FAMILY_GLOBULAR = 2,  /**< globular envelopes (six spheres), spheres at chi = 1 */
  GP_FAMILY_INT_MIN_ = -2147483647 - 1, /* not families: see gp_range_policy */
  GP_FAMILY_INT_MAX_ = 2147483647
} gp_family;
/** Opaque table handle. Immutable after open: one handle may serve any number of threads. */
typedef struct gp_table gp_table;

/** Static English text for a status code; never NULL. Thread-safe. */
GP_EXPORT const char* gp_status_string(gp_status status);

/** Version of the library that is linked (compare with GP_VERSION_* of the header).
 *  \param[out] major  may be NULL
 *  \param[out] minor  may be NULL
 *  \param[out] patch  may be NULL */
GP_EXPORT void gp_version(int* major, int* minor, int* patch);

/* ------------------------------------------------------------------------------------------ */
/* Shape parameters (paper Sec. II A). All lengths are ratios: results do not depend on size.  */
/* psi: sphericity, chi: d_env / l_env, eta: principal-section equivalent diameter / perimeter */
/* ------------------------------------------------------------------------------------------ */

/** Dendrite envelope: central cube plus six square pyramids of apex angle theta, Eqs. (1),(2),(4).
 *  \param[in]  theta_rad  apex angle in radians, 0 < theta_rad < pi
 *  \param[out] psi  sphericity, or NULL
 *  \param[out] chi  d_env / l_env, or NULL
 *  \param[out] eta  principal-section equivalent diameter / perimeter, or NULL
 *  \return GP_OK | GP_ERR_DOMAIN */
GP_EXPORT gp_status gp_dendrite_shape(double theta_rad, double* psi, double* chi, double* eta);

/** Globular envelope: union of six spheres at distance (sqrt 2 / 2) xi d from the centre, Eq. (5).
 *  psi and chi from the exact union (quadrature, relative error < 1e-9), eta from Eq. (6).
 *  \param[in] xi  eccentricity parameter, 0 <= xi <= 1 (0 is a sphere)
 *  \return GP_OK | GP_ERR_DOMAIN */
GP_EXPORT gp_status gp_globular_shape(double xi, double* psi, double* chi, double* eta);

/** Prolate spheroid of axis ratio aspect = a / b >= 1 (long semi-axis a). eta is taken on the
 *  section through the long axis (an ellipse). \return GP_OK | GP_ERR_DOMAIN */
GP_EXPORT gp_status gp_spheroid_shape(double aspect, double* psi, double* chi, double* eta);

/** Inverse of gp_dendrite_shape: apex angle (radians) whose chi equals the input.
 *  \param[in] chi  0 < chi < (6/pi)^(1/3) (the cube limit)
 *  \return GP_OK | GP_ERR_DOMAIN | GP_ERR_NO_SOLUTION */
GP_EXPORT gp_status gp_dendrite_theta_from_chi(double chi, double* theta_rad);

/** Inverse of gp_globular_shape: xi in [0, 1] whose chi equals the input.
 *  \return GP_OK | GP_ERR_DOMAIN (chi NaN or outside (0, 1]) | GP_ERR_NO_SOLUTION (chi in
 *          (0, chi(xi = 1)): no globular envelope is that elongated) */
GP_EXPORT gp_status gp_globular_xi_from_chi(double chi, double* xi);

/* ------------------------------------------------------------------------------------------ */
/* Hydrodynamics (paper Sec. II B and Appendix A). SI units throughout.                        */
/* ------------------------------------------------------------------------------------------ */

/** Stokes number, Eq. (9): St = rho_s d v_sed / (9 mu_l).
 *  \param[in] rho_s_kg_m3 grain (envelope) density > 0, d_m equivalent diameter > 0,
 *             v_sed_m_s settling speed >= 0, mu_l_pa_s dynamic viscosity > 0 */
GP_EXPORT gp_status gp_stokes_number(double rho_s_kg_m3, double d_m, double v_sed_m_s,
                                     double mu_l_pa_s, double* st);

/** Drag coefficient of a sphere as used in Appendix A: Oseen-corrected Stokes drag,
 *  C_D = 24/Re (1 + 3 Re / 16), for Re < 5; Mikhailov and Silva Freire (2013) for 5 <= Re <= 1.18e5.
 *  \return GP_OK | GP_ERR_DOMAIN (Re <= 0 or above the correlation's range) */
GP_EXPORT gp_status gp_drag_coefficient(double re, double* c_d);

/** Terminal settling speed of a single sphere, Eq. (A1), solved for v with the drag above.
 *  \param[in] rho_s_kg_m3 > rho_f_kg_m3 > 0, mu_f_pa_s > 0, d_m > 0, g_m_s2 > 0
 *  \param[out] v_sed_m_s settling speed; re Reynolds number rho_f d v / mu (may be NULL)
 *  \return GP_OK | GP_ERR_DOMAIN | GP_ERR_NO_SOLUTION (Re beyond the drag correlation) */
GP_EXPORT gp_status gp_settling_velocity(double rho_s_kg_m3, double rho_f_kg_m3, double mu_f_pa_s,
                                         double d_m, double g_m_s2, double* v_sed_m_s, double* re);

/** Free-fall speed after a drop of height h with no drag, Eq. (A2): v = sqrt(2 g h). */
GP_EXPORT gp_status gp_free_fall_velocity(double g_m_s2, double h_m, double* v_m_s);

/** Stokes number of a grain settling in a melt, from physical data (Appendix A then Eq. 9).
 *  Convenience for casting codes: gp_settling_velocity followed by gp_stokes_number. */
GP_EXPORT gp_status gp_stokes_number_settling(double rho_s_kg_m3, double rho_l_kg_m3,
                                              double mu_l_pa_s, double d_m, double g_m_s2,
                                              double* st, double* v_sed_m_s);

/* ------------------------------------------------------------------------------------------ */
/* Packing fraction                                                                            */
/* ------------------------------------------------------------------------------------------ */

/** The paper's empirical fit, Eq. (11): g = 0.616 + 0.084 (1 - chi) - 1.340 (1 - chi)^2.
 *  A correlation of low-St DEM data for hexapods, not a table lookup; no St dependence.
 *  \param[in]  chi      in (0, 1]
 *  \param[out] g        may be NULL
 *  \param[out] dg_dchi  may be NULL
 *  \return GP_OK | GP_ERR_DOMAIN (also where the fit turns negative, chi < 0.31) */
GP_EXPORT gp_status gp_correlation_eq11(double chi, double* g, double* dg_dchi);

/** Open the table compiled into the library (see gp_table_provenance for what it holds).
 *  \param[out] out  new handle, to be released with gp_table_close
 *  \return GP_OK | GP_ERR_NULL_ARG | GP_ERR_DOMAIN (bad enum) | GP_ERR_ALLOC */
GP_EXPORT gp_status gp_table_open_builtin(gp_scheme scheme, gp_range_policy policy,
                                          gp_table** out);

/** Open the built-in table of a family: GP_FAMILY_ANY gives the default (as gp_table_open_builtin);
 *  GP_FAMILY_DENDRITIC or GP_FAMILY_GLOBULAR that family's DEM table (tables/README.md).
 *  \return GP_OK | GP_ERR_NULL_ARG | GP_ERR_DOMAIN (bad enum) | GP_ERR_UNAVAILABLE (this build
 *          has no DEM table of that family) | GP_ERR_ALLOC */
GP_EXPORT gp_status gp_table_open_builtin_family(gp_family family, gp_scheme scheme,
                                                 gp_range_policy policy, gp_table** out);
/** Open a table file (format: docs/table_format.md).
 *  \param[out] errmsg  if not NULL, receives a NUL-terminated message naming file, line and reason
 *  \return GP_OK | GP_ERR_NULL_ARG | GP_ERR_IO | GP_ERR_FORMAT | GP_ERR_VERSION | GP_ERR_ALLOC */
GP_EXPORT gp_status gp_table_open_file(const char* path, gp_scheme scheme, gp_range_policy policy,
                                       gp_table** out, char* errmsg, size_t errmsg_len);

/** Open a table file and check its family: a file whose 'family' header names another family
 *  is refused with GP_ERR_FAMILY (the message says which). GP_FAMILY_ANY accepts any file.
 *  \return as gp_table_open_file, and GP_ERR_FAMILY | GP_ERR_DOMAIN (bad enum) */
GP_EXPORT gp_status gp_table_open_file_family(const char* path, gp_family family, gp_scheme scheme,
                                              gp_range_policy policy, gp_table** out, char* errmsg,
                                              size_t errmsg_len);
/** A family's name, as table files and the programs spell it: "any", "dendritic", "globular";
 *  NULL for a value that is not a family. */
GP_EXPORT const char* gp_family_name(gp_family family);
/** The family of a name ("any", "dendritic" or "globular").
 *  \return GP_OK | GP_ERR_NULL_ARG | GP_ERR_DOMAIN (no family has that name) */
GP_EXPORT gp_status gp_family_from_name(const char* name, gp_family* family);
/** The family a table was made for (GP_FAMILY_ANY for a v1 file or a correlation). */
GP_EXPORT gp_status gp_table_family(const gp_table* table, gp_family* family);
/** Release a handle; NULL is a no-op. Not to be called while other threads use the handle. */
GP_EXPORT void gp_table_close(gp_table* table);

/** Packing fraction g(chi, St) at n points, with optional derivatives.
 *  \param[in]  chi  n shape parameters, each in (0, 1]
 *  \param[in]  st   n Stokes numbers, each finite and > 0
 *  \param[out] g    n envelope packing fractions [-]
 *  \param[out] dg_dchi  n derivatives along chi, or NULL when not wanted
 *  \param[out] dg_dst   n derivatives along St, or NULL. Where an input was clamped the
 *              derivative along it is 0 (the clamped function is flat there).
 *  \return GP_OK | GP_WARN_CLAMPED | GP_ERR_NULL_ARG | GP_ERR_DOMAIN. The whole batch is checked
 *          before anything is written: on error no output is touched.
 *  \note Thread-safe on a shared handle; does not allocate, print, throw or raise FP exceptions. */
GP_EXPORT gp_status gp_packing_fraction(const gp_table* table, size_t n, const double* chi,
                                        const double* st, double* g, double* dg_dchi,
                                        double* dg_dst);

/** Index of the first input that gp_packing_fraction would reject or clamp, for error messages.
 *  \param[out] first_bad  index of that point, or n if all are inside the table
 *  \return the status gp_packing_fraction would return for the batch */
GP_EXPORT gp_status gp_check_inputs(const gp_table* table, size_t n, const double* chi,
                                    const double* st, size_t* first_bad);

/** Replica standard deviation of g at (chi, St), interpolated bilinearly from the table, and the
 *  smallest replica count of the cell's corners (0 where the table is not replica data). */
/** What is wrong with the first point that gp_packing_fraction would reject or clamp, as a
 *  sentence for an error message: its index, its values, and which bound it breaks (the
 *  physical domain, or the table's range, named with its numbers), e.g.
 *  "point 2: chi = 0.45 is below the table's range (chi 0.514 to 1, St 0.001 to 3.16e+05)".
 *  All points fine: "all 4 points lie inside the table". NUL-terminated, cut to msg_len.
 *  \return the status gp_packing_fraction would return for the batch */
GP_EXPORT gp_status gp_describe_inputs(const gp_table* table, size_t n, const double* chi,
                                       const double* st, char* msg, size_t msg_len);

GP_EXPORT gp_status gp_packing_fraction_std(const gp_table* table, double chi, double st,
                                            double* g_std, int* min_runs);

/** Axis ranges of the table: chi in [chi_min, chi_max], St in [st_min, st_max]. Any may be NULL. */
GP_EXPORT gp_status gp_table_range(const gp_table* table, double* chi_min, double* chi_max,
                                   double* st_min, double* st_max);

/** Node counts of the table axes. Either may be NULL. */
GP_EXPORT gp_status gp_table_size(const gp_table* table, size_t* n_chi, size_t* n_st);

/** Provenance text of the table (its '#' header lines joined by newlines). Owned by the handle,
 *  valid until gp_table_close; NULL only if table is NULL. */
GP_EXPORT const char* gp_table_provenance(const gp_table* table);

#ifdef __cplusplus
}
#endif

#endif /* GRAINPACK_GRAINPACK_H */
