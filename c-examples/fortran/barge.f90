! The paper's box barge from Fortran through the ssmlp module: grounded on the 10 ft bow shelf
! with the Table 2 row 3 drafts (5.70 ft fwd, 10.60 ft aft), its clay soil impedance and the
! midsection's added mass and damping at 1 rad/s.
program barge
  use, intrinsic :: iso_c_binding
  use ssmlp
  implicit none
  type(ssmlp_hull_t), target :: hull
  type(ssmlp_loading_t) :: loading
  type(ssmlp_environment_t) :: env
  type(ssmlp_grounding_t) :: g
  type(ssmlp_equilibrium_t) :: eq
  type(ssmlp_soil_t) :: clay
  type(ssmlp_contact_patch_t) :: patch
  type(ssmlp_mat6_t) :: k
  type(ssmlp_section_shape_t) :: mid
  type(ssmlp_section_coefficients_t) :: c
  type(ssmlp_rule_bending_t) :: rule
  type(ssmlp_diagnostics_t), target :: diag
  real(c_double) :: gyr(3), shear(SSMLP_MAX_STATIONS), moment(SSMLP_MAX_STATIONS)
  real(c_double), parameter :: ft = SSMLP_FOOT_M
  integer(c_size_t) :: n
  integer(c_int32_t) :: st

  st = ssmlp_environment_default(env)
  st = ssmlp_hull_box(177.15d0 * ft, 59.06d0 * ft, 13.153d0 * ft, 41, hull)
  call check(st, "hull")
  gyr = [0.35d0 * 59.06d0 * ft, 0.25d0 * 177.15d0 * ft, 0.25d0 * 177.15d0 * ft]
  st = ssmlp_loading_displacement(hull, env, 8.98d0 * ft, 8.98d0 * ft, 1, 6.58d0 * ft, gyr, loading)
  call check(st, "loading")
  g = ssmlp_grounding_t(SSMLP_GROUNDING_SHELF, SSMLP_OBSERVED_DRAFTS, 78.575d0 * ft, 88.575d0 * ft, &
      0d0, 59.055d0 * ft, 0d0, 10.60d0 * ft, 5.70d0 * ft, 0d0, 0d0)
  st = ssmlp_ground_equilibrium(hull, loading, env, g, eq, c_loc(diag))
  call check(st, "equilibrium")
  st = ssmlp_still_water_loads(hull, loading, env, eq, shear, moment, int(SSMLP_MAX_STATIONS, c_size_t), &
      n, c_null_ptr)
  call check(st, "loads")
  write (*, '(a, es16.9, a, es16.9, a, es16.9, a, i0)') 'fortran reaction_lt=', &
      eq%reaction_n / SSMLP_LONG_TON_FORCE_N, ' centre_ft=', eq%reaction_x_m / ft, &
      ' midships_bm_lt_ft=', moment(21) / SSMLP_LONG_TON_FOOT_NM, ' stations=', n

  st = ssmlp_soil_preset(SSMLP_SOIL_CLAY, clay)
  patch = ssmlp_contact_patch_t(10d0 * ft, 59.06d0 * ft, 1d0 * ft, 0d0, 0d0, 0d0)
  st = ssmlp_soil_impedance(clay, patch, 1d0, k)
  call check(st, "soil")
  ! C m[2][2] (heave) is m(3, 3); C m[0][4] (surge-pitch) is m(5, 1).
  write (*, '(a, es16.9, a, es16.9, a, es16.9)') 'fortran k33_kip_ft=', &
      real(k%m(3, 3)) * ft / SSMLP_KIP_N, ' k33_im=', aimag(k%m(3, 3)) * ft / SSMLP_KIP_N, &
      ' k15_kip=', real(k%m(5, 1)) / SSMLP_KIP_N

  mid = ssmlp_section_shape_t(59.06d0 * ft, 8.98d0 * ft, 59.06d0 * 8.98d0 * ft * ft)
  st = ssmlp_section_coefficients(env, mid, 1d0, 0, c)
  call check(st, "section")
  write (*, '(a, es16.9, a, es16.9, a, i0)') 'fortran a33=', c%a33, ' b33=', c%b33, ' flags=', c%flags

  st = ssmlp_rule_bending(177.15d0 * ft, 59.06d0 * ft, 1d0, rule)
  write (*, '(a, es16.9, a, i0)') 'fortran wave_sag_lt_ft=', rule%wave_sag_lt_ft, ' rule_flags=', rule%flags

  ! A bad input: the status and its name come back as Fortran strings.
  g%x1_m = 500d0
  st = ssmlp_ground_equilibrium(hull, loading, env, g, eq, c_loc(diag))
  write (*, '(a, i0, a, a, a, i0)') 'fortran bad_status=', st, ' name=', &
      ssmlp_string(ssmlp_status_name(st)), ' arg_index=', diag%arg_index

contains

  subroutine check(st, what)
    integer(c_int32_t), intent(in) :: st
    character(len=*), intent(in) :: what
    if (st /= SSMLP_STATUS_OK) then
      write (*, '(a, a, a, a)') 'fortran error in ', what, ': ', ssmlp_string(ssmlp_status_str(st))
      stop 1
    end if
  end subroutine

end program barge
