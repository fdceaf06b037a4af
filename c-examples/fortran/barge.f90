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
  type(ssmlp_condition_t) :: cond
  type(ssmlp_wave_workspace_t), save, target :: ws
  type(ssmlp_hydrodynamics_t), target :: hydro(3)
  type(ssmlp_response_t), target :: resp(3)
  type(ssmlp_sectional_loads_t), save :: wl(3), wl_rec(3)
  type(ssmlp_strip_record_t), save, target :: strips(41 * 3)
  type(ssmlp_station_force_t), save, target :: forces(41 * 3)
  type(ssmlp_hydrodynamics_t), save, target :: hydro_rec(3)
  type(ssmlp_wave_grid_t) :: grid
  type(ssmlp_wave_record_t), target :: record
  type(ssmlp_wave_sweep_t) :: sweep
  integer(c_size_t) :: n_strips, n_forces
  real(c_double), target :: omegas(3), headings(1)
  integer :: i
  real(c_double) :: gyr(3), shear(SSMLP_MAX_STATIONS), moment(SSMLP_MAX_STATIONS)
  real(c_double), parameter :: ft = SSMLP_FOOT_M
  integer(c_size_t) :: n
  integer(c_int32_t) :: st

  st = ssmlp_environment_default(env, c_null_ptr)
  st = ssmlp_hull_box(177.15d0 * ft, 59.06d0 * ft, 13.153d0 * ft, 41_c_size_t, hull, c_null_ptr)
  call check(st, "hull")
  gyr = [0.35d0 * 59.06d0 * ft, 0.25d0 * 177.15d0 * ft, 0.25d0 * 177.15d0 * ft]
  st = ssmlp_loading_displacement(hull, env, 8.98d0 * ft, 8.98d0 * ft, 1, 6.58d0 * ft, gyr, loading, &
      c_null_ptr)
  call check(st, "loading")
  g = ssmlp_grounding_t(SSMLP_GROUNDING_SHELF, SSMLP_OBSERVED_DRAFTS, 78.575d0 * ft, 88.575d0 * ft, &
      0d0, 59.055d0 * ft, 0d0, 10.60d0 * ft, 5.70d0 * ft, 0d0, 0d0)
  st = ssmlp_ground_equilibrium(hull, loading, env, g, eq, c_loc(diag))
  call check(st, "equilibrium")
  st = ssmlp_still_water_loads(hull, loading, env, eq, shear, moment, int(SSMLP_MAX_STATIONS, c_size_t), &
      n, c_null_ptr, c_null_ptr)
  call check(st, "loads")
  write (*, '(a, es16.9, a, es16.9, a, es16.9, a, i0)') 'fortran reaction_lt=', &
      eq%reaction_n / SSMLP_LONG_TON_FORCE_N, ' centre_ft=', eq%reaction_x_m / ft, &
      ' midships_bm_lt_ft=', moment(21) / SSMLP_LONG_TON_FOOT_NM, ' stations=', n

  st = ssmlp_soil_preset(SSMLP_SOIL_CLAY, clay, c_null_ptr)
  patch = ssmlp_contact_patch_t(10d0 * ft, 59.06d0 * ft, 1d0 * ft, 0d0, 0d0, 0d0)
  st = ssmlp_soil_impedance(clay, patch, 1d0, k, c_null_ptr, c_null_ptr, c_null_ptr)
  call check(st, "soil")
  ! C m[2][2] (heave) is m(3, 3); C m[0][4] (surge-pitch) is m(5, 1).
  write (*, '(a, es16.9, a, es16.9, a, es16.9)') 'fortran k33_kip_ft=', &
      real(k%m(3, 3)) * ft / SSMLP_KIP_N, ' k33_im=', aimag(k%m(3, 3)) * ft / SSMLP_KIP_N, &
      ' k15_kip=', real(k%m(5, 1)) / SSMLP_KIP_N

  mid = ssmlp_section_shape_t(59.06d0 * ft, 8.98d0 * ft, 59.06d0 * 8.98d0 * ft * ft)
  st = ssmlp_section_coefficients(env, mid, 1d0, 0_c_size_t, c, c_null_ptr, c_null_ptr)
  call check(st, "section")
  write (*, '(a, es16.9, a, es16.9, a, i0)') 'fortran a33=', c%a33, ' b33=', c%b33, ' flags=', c%flags

  st = ssmlp_rule_bending(177.15d0 * ft, 59.06d0 * ft, 1d0, rule, c_null_ptr)
  write (*, '(a, es16.9, a, i0)') 'fortran wave_sag_lt_ft=', rule%wave_sag_lt_ft, ' rule_flags=', rule%flags

  ! The wave stage: grounded in clay, stern seas (heading 0), three frequencies; heave at R
  ! and the vertical bending moment at midships per unit wave amplitude.
  st = ssmlp_condition_grounded(hull, loading, env, eq, clay, cond, c_loc(diag))
  call check(st, "condition")
  cond%sections = SSMLP_SECTIONS_LEWIS  ! the paper's method, as its tables
  st = ssmlp_wave_workspace_init(SSMLP_ABI_VERSION_MAJOR, int(c_sizeof(ws), c_size_t), ws, &
      c_null_ptr)
  call check(st, "workspace")
  omegas = [0.5d0, 1.0d0, 1.5d0]
  headings = [0d0]
  grid = ssmlp_wave_grid_t(c_loc(omegas), 3_c_size_t, c_loc(headings), 1_c_size_t)
  st = ssmlp_wave_hydrodynamics(hull, cond, grid, ws, hydro, 3_c_size_t, n, c_null_ptr, c_loc(diag))
  call check(st, "hydrodynamics")
  st = ssmlp_wave_responses(hull, cond, grid, hydro, resp, 3_c_size_t, n, c_loc(diag))
  call check(st, "responses")
  sweep = ssmlp_wave_sweep_t(grid, c_loc(hydro), c_loc(resp), &
      ssmlp_wave_record_t(c_null_ptr, 0_c_size_t, c_null_ptr, 0_c_size_t))
  st = ssmlp_wave_loads(hull, loading, cond, sweep, 8.98d0 * ft, c_loc(ws), wl, 3_c_size_t, n, &
      c_loc(diag))
  call check(st, "wave loads")
  ! The same loads from a recorded sweep (no section solved twice, no workspace).
  st = ssmlp_wave_record_lengths(41_c_size_t, 3_c_size_t, 1_c_size_t, n_strips, n_forces, &
      c_null_ptr)
  call check(st, "record lengths")
  record = ssmlp_wave_record_t(c_loc(strips), n_strips, c_loc(forces), n_forces)
  st = ssmlp_wave_hydrodynamics(hull, cond, grid, ws, hydro_rec, 3_c_size_t, n, c_loc(record), &
      c_loc(diag))
  call check(st, "recorded hydrodynamics")
  sweep = ssmlp_wave_sweep_t(grid, c_loc(hydro_rec), c_loc(resp), record)
  st = ssmlp_wave_loads(hull, loading, cond, sweep, 8.98d0 * ft, c_null_ptr, wl_rec, 3_c_size_t, n, &
      c_loc(diag))
  call check(st, "recorded loads")
  do i = 1, 3
    write (*, '(a, f4.2, a, es16.9)') 'fortran recorded omega=', omegas(i), &
        ' bm_mid_nm=', abs(wl_rec(i)%vertical_moment(21))
  end do
  do i = 1, 3
    write (*, '(a, f4.2, a, es16.9, a, es16.9, a, es9.2)') 'fortran wave omega=', omegas(i), &
        ' heave=', abs(resp(i)%motion(3)), ' bm_mid_nm=', abs(wl(i)%vertical_moment(21)), &
        ' closure=', maxval(wl(i)%closure)
  end do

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
