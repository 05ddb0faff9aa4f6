! SPDX-License-Identifier: BSD-3-Clause
! Fortran 2003 face of libgrainpack: ISO_C_BINDING interfaces to the C API.
module grainpack
  use, intrinsic :: iso_c_binding
  implicit none
  private

  ! gp_status
  integer(c_int), parameter, public :: GP_OK = 0, GP_WARN_CLAMPED = 1, GP_ERR_NULL_ARG = -1, &
       GP_ERR_DOMAIN = -2, GP_ERR_IO = -3, GP_ERR_FORMAT = -4, GP_ERR_VERSION = -5, &
       GP_ERR_ALLOC = -6, GP_ERR_NO_SOLUTION = -7, GP_ERR_UNAVAILABLE = -8, GP_ERR_FAMILY = -9, &
       GP_ERR_INTERNAL = -99
  ! gp_range_policy, gp_scheme
  integer(c_int), parameter, public :: GP_RANGE_ERROR = 0, GP_RANGE_CLAMP = 1
  integer(c_int), parameter, public :: GP_SCHEME_BILINEAR = 0, GP_SCHEME_MONOTONE = 1
  ! gp_family
  integer(c_int), parameter, public :: GP_FAMILY_ANY = 0, GP_FAMILY_DENDRITIC = 1, GP_FAMILY_GLOBULAR = 2

  public :: gp_version, gp_dendrite_shape, gp_globular_shape, gp_stokes_number, &
       gp_settling_velocity, gp_correlation_eq11, gp_table_open_builtin, gp_table_close, &
       gp_packing_fraction, gp_status_message, gp_table_open_file_f, gp_table_open_builtin_family, &
       gp_table_family, gp_packing_fraction_std

  interface
    subroutine gp_version(major, minor, patch) bind(C, name="gp_version")
      import :: c_int
      integer(c_int), intent(out) :: major, minor, patch
    end subroutine
    integer(c_int) function gp_dendrite_shape(theta_rad, psi, chi, eta) &
         bind(C, name="gp_dendrite_shape")
      import :: c_int, c_double
      real(c_double), value :: theta_rad
      real(c_double), intent(out) :: psi, chi, eta
    end function
    integer(c_int) function gp_globular_shape(xi, psi, chi, eta) bind(C, name="gp_globular_shape")
      import :: c_int, c_double
      real(c_double), value :: xi
      real(c_double), intent(out) :: psi, chi, eta
    end function
    integer(c_int) function gp_stokes_number(rho_s, d, v_sed, mu_l, st) &
         bind(C, name="gp_stokes_number")
      import :: c_int, c_double
      real(c_double), value :: rho_s, d, v_sed, mu_l
      real(c_double), intent(out) :: st
    end function
    integer(c_int) function gp_settling_velocity(rho_s, rho_f, mu_f, d, g, v_sed, re) &
         bind(C, name="gp_settling_velocity")
      import :: c_int, c_double
      real(c_double), value :: rho_s, rho_f, mu_f, d, g
      real(c_double), intent(out) :: v_sed, re
    end function
    integer(c_int) function gp_correlation_eq11(chi, g, dg_dchi) bind(C, name="gp_correlation_eq11")
      import :: c_int, c_double
      real(c_double), value :: chi
      real(c_double), intent(out) :: g, dg_dchi
    end function
    integer(c_int) function gp_table_open_builtin(scheme, policy, table) &
         bind(C, name="gp_table_open_builtin")
      import :: c_int, c_ptr
      integer(c_int), value :: scheme, policy
      type(c_ptr), intent(out) :: table
    end function
    integer(c_int) function gp_table_open_builtin_family(family, scheme, policy, table) &
         bind(C, name="gp_table_open_builtin_family")
      import :: c_int, c_ptr
      integer(c_int), value :: family, scheme, policy
      type(c_ptr), intent(out) :: table
    end function
    integer(c_int) function gp_table_family(table, family) bind(C, name="gp_table_family")
      import :: c_int, c_ptr
      type(c_ptr), value :: table
      integer(c_int), intent(out) :: family
    end function
    integer(c_int) function gp_packing_fraction_std(table, chi, st, g_std, min_runs) &
         bind(C, name="gp_packing_fraction_std")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: table
      real(c_double), value :: chi, st
      real(c_double), intent(out) :: g_std
      integer(c_int), intent(out) :: min_runs
    end function
    integer(c_int) function c_gp_table_open_file(path, family, scheme, policy, table, errmsg, errlen) &
         bind(C, name="gp_table_open_file_family")
      import :: c_int, c_ptr, c_char, c_size_t
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int), value :: family, scheme, policy
      type(c_ptr), intent(out) :: table
      character(kind=c_char), intent(out) :: errmsg(*)
      integer(c_size_t), value :: errlen
    end function
    subroutine gp_table_close(table) bind(C, name="gp_table_close")
      import :: c_ptr
      type(c_ptr), value :: table
    end subroutine
    !> Packing fraction at n points; pass c_null_ptr-free arrays (derivatives are required here).
    integer(c_int) function gp_packing_fraction(table, n, chi, st, g, dg_dchi, dg_dst) &
         bind(C, name="gp_packing_fraction")
      import :: c_int, c_ptr, c_size_t, c_double
      type(c_ptr), value :: table
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: chi(*), st(*)
      real(c_double), intent(out) :: g(*), dg_dchi(*), dg_dst(*)
    end function
    type(c_ptr) function c_gp_status_string(status) bind(C, name="gp_status_string")
      import :: c_ptr, c_int
      integer(c_int), value :: status
    end function
  end interface

contains

  !> Message text of a status code as a Fortran string.
  function gp_status_message(status) result(msg)
    integer(c_int), intent(in) :: status
    character(len=:), allocatable :: msg
    character(kind=c_char), pointer :: chars(:)
    integer :: n
    call c_f_pointer(c_gp_status_string(status), chars, [256])
    n = 0
    do while (n < 256)
      if (chars(n + 1) == c_null_char) exit
      n = n + 1
    end do
    allocate(character(len=n) :: msg)
    msg = transfer(chars(1:n), msg)
  end function

  !> Opens a table file; on error, errmsg holds the reader's message (file, line, reason).
  !> family (optional, default GP_FAMILY_ANY): a file of another family is GP_ERR_FAMILY.
  integer(c_int) function gp_table_open_file_f(path, scheme, policy, table, errmsg, family) result(status)
    character(len=*), intent(in) :: path
    integer(c_int), intent(in) :: scheme, policy
    type(c_ptr), intent(out) :: table
    character(len=*), intent(out) :: errmsg
    integer(c_int), intent(in), optional :: family
    character(kind=c_char) :: buf(512)
    integer(c_int) :: fam
    integer :: i
    fam = GP_FAMILY_ANY
    if (present(family)) fam = family
    status = c_gp_table_open_file(trim(path) // c_null_char, fam, scheme, policy, table, buf, &
         int(size(buf), c_size_t))
    errmsg = ''
    do i = 1, min(len(errmsg), size(buf))
      if (buf(i) == c_null_char) exit
      errmsg(i:i) = buf(i)
    end do
  end function

end module grainpack
