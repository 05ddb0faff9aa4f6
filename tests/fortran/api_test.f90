! SPDX-License-Identifier: BSD-3-Clause
! Every binding of the Fortran module, called as a casting code would, against what the C API
! promises (values cross-checked between functions, statuses, optional outputs left out).
program api_test
  use, intrinsic :: iso_c_binding
  use grainpack
  implicit none
  integer :: failures = 0
  integer(c_int) :: s, major, minor, patch, fam, runs
  real(c_double) :: psi, chi, eta, theta, xi, st, v, re, cd, g, sd, lo, hi, st_lo, st_hi
  real(c_double) :: chis(4), sts(4), gs(4), d1(4), d2(4), gs2(4)
  integer(c_size_t) :: nc, ns, bad
  type(c_ptr) :: t, f
  character(len=256) :: msg
  real(c_double), parameter :: pi = 3.141592653589793d0

  call gp_version(major, minor, patch)
  call check(major >= 0 .and. minor >= 0 .and. patch >= 0, "gp_version")
  ! shapes and their inverses
  s = gp_dendrite_shape(45d0 * pi / 180, psi, chi, eta)
  call check(s == GP_OK .and. chi > 0.5d0 .and. chi < 0.7d0, "gp_dendrite_shape")
  s = gp_dendrite_theta_from_chi(chi, theta)
  call check(s == GP_OK .and. abs(theta - 45d0 * pi / 180) < 1d-9, "gp_dendrite_theta_from_chi")
  s = gp_globular_shape(0.6d0, chi=chi)  ! psi and eta left out
  call check(s == GP_OK .and. chi > 0.8d0 .and. chi < 0.9d0, "gp_globular_shape, optional outputs")
  s = gp_globular_xi_from_chi(chi, xi)
  call check(s == GP_OK .and. abs(xi - 0.6d0) < 1d-9, "gp_globular_xi_from_chi")
  s = gp_globular_xi_from_chi(1.5d0, xi)
  call check(s < 0, "gp_globular_xi_from_chi refuses chi > 1")
  s = gp_spheroid_shape(1d0, psi, chi, eta)
  call check(s == GP_OK .and. abs(chi - 1) < 1d-12 .and. abs(psi - 1) < 1d-12, "gp_spheroid_shape")
  ! hydrodynamics: the settling St equals St from its own settling speed
  s = gp_settling_velocity(7210d0, 7000d0, 7d-3, 500d-6, 9.81d0, v, re)
  call check(s == GP_OK .and. v > 0 .and. re > 0, "gp_settling_velocity")
  s = gp_stokes_number_settling(7210d0, 7000d0, 7d-3, 500d-6, 9.81d0, st, v)
  call check(s == GP_OK .and. st > 0, "gp_stokes_number_settling")
  s = gp_stokes_number(7210d0, 500d-6, v, 7d-3, g)
  call check(s == GP_OK .and. abs(g - st) < 1d-12 * st, "gp_stokes_number agrees with it")
  s = gp_stokes_number_settling(7210d0, 7000d0, 7d-3, 500d-6, 9.81d0, g)  ! speed left out
  call check(s == GP_OK .and. g == st, "gp_stokes_number_settling without the speed")
  s = gp_drag_coefficient(1d-3, cd)
  call check(s == GP_OK .and. abs(cd * 1d-3 / 24 - 1) < 0.01d0, "gp_drag_coefficient (Stokes, 24/Re)")
  s = gp_free_fall_velocity(9.81d0, 0.5d0, v)
  call check(s == GP_OK .and. abs(v - sqrt(2 * 9.81d0 * 0.5d0)) < 1d-12, "gp_free_fall_velocity")
  s = gp_correlation_eq11(0.8d0, g)
  call check(s == GP_OK .and. g > 0 .and. g < 1, "gp_correlation_eq11 without its partial")
  ! tables
  s = gp_table_open_builtin(GP_SCHEME_MONOTONE, GP_RANGE_ERROR, t)
  call check(s == GP_OK .and. c_associated(t), "gp_table_open_builtin")
  s = gp_table_range(t, chi_min=lo, chi_max=hi, st_min=st_lo, st_max=st_hi)
  call check(s == GP_OK .and. lo < hi .and. st_lo < st_hi, "gp_table_range")
  s = gp_table_size(t, nc, ns)
  call check(s == GP_OK .and. nc >= 2 .and. ns >= 2, "gp_table_size")
  call check(len(gp_table_provenance_f(t)) > 0, "gp_table_provenance_f")
  s = gp_table_family(t, fam)
  call check(s == GP_OK .and. gp_family_name_f(fam) == "dendritic", "gp_table_family, gp_family_name_f")
  s = gp_family_from_name_f("globular", fam)
  call check(s == GP_OK .and. fam == GP_FAMILY_GLOBULAR, "gp_family_from_name_f")
  chis = [0.55d0, 0.6d0, 0.7d0, 0.75d0]
  sts = [1d-2, 1d0, 1d2, 1d4]
  s = gp_packing_fraction(t, 4_c_size_t, chis, sts, gs, d1, d2)
  call check(s == GP_OK .and. all(gs > 0.2d0) .and. all(gs < 0.7d0), "gp_packing_fraction with partials")
  s = gp_packing_fraction(t, 4_c_size_t, chis, sts, gs2)
  call check(s == GP_OK .and. all(gs2 == gs), "gp_packing_fraction without partials")
  s = gp_packing_fraction(t, 1_c_size_t, chis(2:2), sts(2:2), gs2, dg_dst=d2)  ! one partial
  call check(s == GP_OK .and. gs2(1) == gs(2), "gp_packing_fraction with one partial")
  s = gp_packing_fraction_std(t, 0.6d0, 1d0, sd, runs)
  call check(s == GP_OK .and. sd >= 0 .and. runs >= 1, "gp_packing_fraction_std")
  s = gp_packing_fraction_std(t, 0.6d0, 1d0, sd)
  call check(s == GP_OK, "gp_packing_fraction_std without the runs")
  chis(3) = 1.5d0
  s = gp_check_inputs(t, 4_c_size_t, chis, sts, bad)
  call check(s == GP_ERR_DOMAIN .and. bad == 2, "gp_check_inputs names the first bad point")
  call check(len(gp_status_message(s)) > 0, "gp_status_message")
  s = gp_describe_inputs_f(t, 4_c_size_t, chis, sts, msg)
  call check(s == GP_ERR_DOMAIN .and. index(msg, "point 2: chi = 1.5 is outside the physical domain") == 1, &
       "gp_describe_inputs_f")
  call gp_table_close(t)
  s = gp_table_open_builtin_family(GP_FAMILY_GLOBULAR, GP_SCHEME_BILINEAR, GP_RANGE_CLAMP, t)
  call check(s == GP_OK, "gp_table_open_builtin_family")
  call gp_table_close(t)
  s = gp_table_open_file_f("/nonexistent.csv", GP_SCHEME_MONOTONE, GP_RANGE_ERROR, f, msg)
  call check(s == GP_ERR_IO .and. index(msg, "/nonexistent.csv") > 0, "gp_table_open_file_f names the file")
  if (failures > 0) then
    print '(i0, a)', failures, " Fortran API check(s) failed"
    error stop 1
  end if
  print '(a)', "Fortran API: every binding checked"
contains
  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      print '(2a)', "FAILED: ", what
      failures = failures + 1
    end if
  end subroutine
end program
