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

  ! Every function of grainpack.h: the C names, with the C argument order; where C takes NULL
  ! for an output it does not want, the Fortran argument is optional (leave it out). Strings
  ! come back as Fortran strings (gp_status_message, gp_family_name_f, gp_table_provenance_f).
  public :: gp_version, gp_dendrite_shape, gp_globular_shape, gp_spheroid_shape, &
       gp_dendrite_theta_from_chi, gp_globular_xi_from_chi, gp_stokes_number, gp_drag_coefficient, &
       gp_settling_velocity, gp_free_fall_velocity, gp_stokes_number_settling, gp_correlation_eq11, &
       gp_table_open_builtin, gp_table_open_builtin_family, gp_table_open_file_f, gp_table_close, &
       gp_family_name_f, gp_family_from_name_f, gp_table_family, gp_packing_fraction, gp_check_inputs, &
       gp_packing_fraction_std, gp_table_range, gp_table_size, gp_table_provenance_f, gp_status_message, &
       gp_describe_inputs_f

  interface
    subroutine gp_version(major, minor, patch) bind(C, name="gp_version")
      import :: c_int
      integer(c_int), intent(out) :: major, minor, patch
    end subroutine
    integer(c_int) function gp_dendrite_shape(theta_rad, psi, chi, eta) &
         bind(C, name="gp_dendrite_shape")
      import :: c_int, c_double
      real(c_double), value :: theta_rad
      real(c_double), intent(out), optional :: psi, chi, eta
    end function
    integer(c_int) function gp_globular_shape(xi, psi, chi, eta) bind(C, name="gp_globular_shape")
      import :: c_int, c_double
      real(c_double), value :: xi
      real(c_double), intent(out), optional :: psi, chi, eta
    end function
    integer(c_int) function gp_spheroid_shape(aspect, psi, chi, eta) bind(C, name="gp_spheroid_shape")
      import :: c_int, c_double
      real(c_double), value :: aspect
      real(c_double), intent(out), optional :: psi, chi, eta
    end function
    integer(c_int) function gp_dendrite_theta_from_chi(chi, theta_rad) bind(C, name="gp_dendrite_theta_from_chi")
      import :: c_int, c_double
      real(c_double), value :: chi
      real(c_double), intent(out) :: theta_rad
    end function
    integer(c_int) function gp_globular_xi_from_chi(chi, xi) bind(C, name="gp_globular_xi_from_chi")
      import :: c_int, c_double
      real(c_double), value :: chi
      real(c_double), intent(out) :: xi
    end function
    integer(c_int) function gp_stokes_number(rho_s, d, v_sed, mu_l, st) &
         bind(C, name="gp_stokes_number")
      import :: c_int, c_double
      real(c_double), value :: rho_s, d, v_sed, mu_l
      real(c_double), intent(out) :: st
    end function
    integer(c_int) function gp_drag_coefficient(re, c_d) bind(C, name="gp_drag_coefficient")
      import :: c_int, c_double
      real(c_double), value :: re
      real(c_double), intent(out) :: c_d
    end function
    integer(c_int) function gp_settling_velocity(rho_s, rho_f, mu_f, d, g, v_sed, re) &
         bind(C, name="gp_settling_velocity")
      import :: c_int, c_double
      real(c_double), value :: rho_s, rho_f, mu_f, d, g
      real(c_double), intent(out) :: v_sed
      real(c_double), intent(out), optional :: re
    end function
    integer(c_int) function gp_free_fall_velocity(g, h, v) bind(C, name="gp_free_fall_velocity")
      import :: c_int, c_double
      real(c_double), value :: g, h
      real(c_double), intent(out) :: v
    end function
    !> St of a grain settling at its terminal speed (Eq. 9 with Appendix A), and that speed.
    integer(c_int) function gp_stokes_number_settling(rho_s, rho_l, mu_l, d, g, st, v_sed) &
         bind(C, name="gp_stokes_number_settling")
      import :: c_int, c_double
      real(c_double), value :: rho_s, rho_l, mu_l, d, g
      real(c_double), intent(out) :: st
      real(c_double), intent(out), optional :: v_sed
    end function
    integer(c_int) function gp_correlation_eq11(chi, g, dg_dchi) bind(C, name="gp_correlation_eq11")
      import :: c_int, c_double
      real(c_double), value :: chi
      real(c_double), intent(out) :: g
      real(c_double), intent(out), optional :: dg_dchi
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
      integer(c_int), intent(out), optional :: min_runs
    end function
    !> The table's range (St, not log10 St); any argument may be left out.
    integer(c_int) function gp_table_range(table, chi_min, chi_max, st_min, st_max) bind(C, name="gp_table_range")
      import :: c_int, c_ptr, c_double
      type(c_ptr), value :: table
      real(c_double), intent(out), optional :: chi_min, chi_max, st_min, st_max
    end function
    integer(c_int) function gp_table_size(table, n_chi, n_st) bind(C, name="gp_table_size")
      import :: c_int, c_ptr, c_size_t
      type(c_ptr), value :: table
      integer(c_size_t), intent(out), optional :: n_chi, n_st
    end function
    !> GP_OK, GP_WARN_CLAMPED or GP_ERR_DOMAIN for the batch, first_bad the 0-based index of
    !> the first point outside its domain (or the table, with the error policy).
    integer(c_int) function gp_check_inputs(table, n, chi, st, first_bad) bind(C, name="gp_check_inputs")
      import :: c_int, c_ptr, c_size_t, c_double
      type(c_ptr), value :: table
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: chi(*), st(*)
      integer(c_size_t), intent(out), optional :: first_bad
    end function
    integer(c_int) function c_gp_describe_inputs(table, n, chi, st, msg, msg_len) bind(C, name="gp_describe_inputs")
      import :: c_int, c_ptr, c_size_t, c_double, c_char
      type(c_ptr), value :: table
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: chi(*), st(*)
      character(kind=c_char), intent(out) :: msg(*)
      integer(c_size_t), value :: msg_len
    end function
    integer(c_int) function c_gp_family_from_name(name, family) bind(C, name="gp_family_from_name")
      import :: c_int, c_char
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int), intent(out) :: family
    end function
    type(c_ptr) function c_gp_family_name(family) bind(C, name="gp_family_name")
      import :: c_ptr, c_int
      integer(c_int), value :: family
    end function
    type(c_ptr) function c_gp_table_provenance(table) bind(C, name="gp_table_provenance")
      import :: c_ptr
      type(c_ptr), value :: table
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
    !> Packing fraction at n points, and its partials where dg_dchi, dg_dst are given.
    integer(c_int) function gp_packing_fraction(table, n, chi, st, g, dg_dchi, dg_dst) &
         bind(C, name="gp_packing_fraction")
      import :: c_int, c_ptr, c_size_t, c_double
      type(c_ptr), value :: table
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: chi(*), st(*)
      real(c_double), intent(out) :: g(*)
      real(c_double), intent(out), optional :: dg_dchi(*), dg_dst(*)
    end function
    type(c_ptr) function c_gp_status_string(status) bind(C, name="gp_status_string")
      import :: c_ptr, c_int
      integer(c_int), value :: status
    end function
  end interface

contains

  ! A C string (NULL: empty) as a Fortran string.
  function from_c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: n
    if (.not. c_associated(p)) then
      s = ''
      return
    end if
    call c_f_pointer(p, chars, [huge(0)])
    n = 0
    do while (chars(n + 1) /= c_null_char)
      n = n + 1
    end do
    allocate(character(len=n) :: s)
    s = transfer(chars(1:n), s)
  end function

  ! A NUL-terminated C buffer into a Fortran string (blank-padded, cut to its length).
  subroutine from_c_buffer(buf, out)
    character(kind=c_char), intent(in) :: buf(:)
    character(len=*), intent(out) :: out
    integer :: i
    out = ''
    do i = 1, min(len(out), size(buf))
      if (buf(i) == c_null_char) exit
      out(i:i) = buf(i)
    end do
  end subroutine

  !> Message text of a status code as a Fortran string.
  function gp_status_message(status) result(msg)
    integer(c_int), intent(in) :: status
    character(len=:), allocatable :: msg
    msg = from_c_string(c_gp_status_string(status))
  end function

  !> "any", "dendritic" or "globular".
  function gp_family_name_f(family) result(name)
    integer(c_int), intent(in) :: family
    character(len=:), allocatable :: name
    name = from_c_string(c_gp_family_name(family))
  end function

  integer(c_int) function gp_family_from_name_f(name, family) result(status)
    character(len=*), intent(in) :: name
    integer(c_int), intent(out) :: family
    status = c_gp_family_from_name(trim(name) // c_null_char, family)
  end function

  !> What is wrong with the first point gp_packing_fraction would refuse or clamp (its index
  !> counts from 0, its value, the bound it breaks with the table's range), as a message.
  integer(c_int) function gp_describe_inputs_f(table, n, chi, st, msg) result(status)
    type(c_ptr), intent(in) :: table
    integer(c_size_t), intent(in) :: n
    real(c_double), intent(in) :: chi(*), st(*)
    character(len=*), intent(out) :: msg
    character(kind=c_char) :: buf(400)
    status = c_gp_describe_inputs(table, n, chi, st, buf, int(size(buf), c_size_t))
    call from_c_buffer(buf, msg)
  end function

  !> The table's provenance lines.
  function gp_table_provenance_f(table) result(text)
    type(c_ptr), intent(in) :: table
    character(len=:), allocatable :: text
    text = from_c_string(c_gp_table_provenance(table))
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
    fam = GP_FAMILY_ANY
    if (present(family)) fam = family
    status = c_gp_table_open_file(trim(path) // c_null_char, fam, scheme, policy, table, buf, &
         int(size(buf), c_size_t))
    call from_c_buffer(buf, errmsg)
  end function

end module grainpack
