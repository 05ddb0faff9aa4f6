! Fortran consumer on ISO_C_BINDING.
program consumer
  use grainpack
  use, intrinsic :: iso_c_binding
  implicit none
  type(c_ptr) :: t
  integer(c_int) :: s
  real(c_double) :: chi(2), st(2), g(2), dchi(2), dst(2), psi, c, eta
  character(len=256) :: msg
  integer(c_int) :: fam, runs
  real(c_double) :: sd
  s = gp_table_open_builtin(GP_SCHEME_MONOTONE, GP_RANGE_ERROR, t)
  if (s /= GP_OK) stop 1
  chi = [0.6_c_double, 0.95_c_double]
  st = [0.01_c_double, 0.1_c_double]
  s = gp_packing_fraction(t, 2_c_size_t, chi, st, g, dchi, dst)
  if (s < 0) then
    print *, gp_status_message(s)
    stop 1
  end if
  s = gp_dendrite_shape(acos(-1.0_c_double) / 4, psi, c, eta)
  print '(a,2f8.4,a,f8.4)', 'fortran: g =', g, '  chi(45 deg) =', c
  chi(1) = 1.5_c_double
  s = gp_packing_fraction(t, 1_c_size_t, chi, st, g, dchi, dst)
  if (s /= GP_ERR_DOMAIN) stop 2
  print *, 'fortran: error text: ', gp_status_message(s)
  call gp_table_close(t)
  s = gp_table_open_file_f('/nonexistent.csv', GP_SCHEME_MONOTONE, GP_RANGE_ERROR, t, msg)
  if (s /= GP_ERR_IO) stop 3
  print *, 'fortran: ', trim(msg)
  ! Family: the default is Eq. (11), of family "any" and no replicas, until the dendritic DEM
  ! table is built in, then that table (3 replicas or more); a family's table is built in, or unavailable.
  s = gp_table_open_builtin(GP_SCHEME_MONOTONE, GP_RANGE_ERROR, t)
  s = gp_table_family(t, fam)
  if (s /= GP_OK .or. (fam /= GP_FAMILY_ANY .and. fam /= GP_FAMILY_DENDRITIC)) stop 4
  s = gp_packing_fraction_std(t, 0.8_c_double, 0.01_c_double, sd, runs)
  if (s /= GP_OK) stop 5
  if (fam == GP_FAMILY_ANY .and. runs /= 0) stop 5
  if (fam == GP_FAMILY_DENDRITIC .and. runs < 3) stop 5
  call gp_table_close(t)
  s = gp_table_open_builtin_family(GP_FAMILY_DENDRITIC, GP_SCHEME_MONOTONE, GP_RANGE_ERROR, t)
  if (s == GP_OK) then
    call gp_table_close(t)
  else if (s /= GP_ERR_UNAVAILABLE) then
    stop 6
  end if
  s = gp_table_open_file_f('/nonexistent.csv', GP_SCHEME_MONOTONE, GP_RANGE_ERROR, t, msg, GP_FAMILY_GLOBULAR)
  if (s /= GP_ERR_IO) stop 7
end program consumer
