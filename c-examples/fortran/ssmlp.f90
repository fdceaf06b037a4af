! ssmlp: Fortran 2008 interfaces to the C ABI (ISO_C_BINDING), for include/ssmlp.h.
!
! Conventions: every function returns an integer(c_int32_t) status (0 = SSMLP_STATUS_OK);
! Types are the C ones with _t (ssmlp_hull_t for SsmlpHull). Optional outputs (diagnostics,
! checks, closure ...) are type(c_ptr), value: pass c_null_ptr or
! c_loc(x) of a target. C's row-major SsmlpMat6 m[j][k] is m(k+1, j+1) here, and the hull's
! z_m[station][point] is z_m(point, station). The constants below must equal the header's:
! tests/fortran_examples.rs checks every one of them.
module ssmlp
  use, intrinsic :: iso_c_binding
  implicit none

  integer(c_int32_t), parameter :: SSMLP_MAX_MULTIPOLES = 60
  integer(c_int32_t), parameter :: SSMLP_DEFAULT_MULTIPOLES = 30
  integer(c_int32_t), parameter :: SSMLP_SECTION_FLAG_SIGMA_CLIPPED = 1
  integer(c_int32_t), parameter :: SSMLP_SECTION_FLAG_CONCAVE_BOTTOM = 2
  integer(c_int32_t), parameter :: SSMLP_SECTION_FLAG_TUMBLEHOME = 4
  integer(c_int32_t), parameter :: SSMLP_SECTION_FLAG_ASYMPTOTE = 8
  integer(c_int32_t), parameter :: SSMLP_SECTION_FLAG_NO_DRAFT = 16
  integer(c_int32_t), parameter :: SSMLP_SECTION_FLAG_POOR_CONVERGENCE = 32
  integer(c_int32_t), parameter :: SSMLP_SECTION_FLAG_MIN_GAP = 64
  integer(c_int32_t), parameter :: SSMLP_SOIL_CLAY = 0
  integer(c_int32_t), parameter :: SSMLP_SOIL_SAND = 1
  integer(c_int32_t), parameter :: SSMLP_SOIL_SOFT_ROCK = 2
  integer(c_int32_t), parameter :: SSMLP_SOIL_HARD_ROCK = 3
  integer(c_int32_t), parameter :: SSMLP_SOIL_FLAG_EMBEDMENT = 1
  integer(c_int32_t), parameter :: SSMLP_SOIL_FLAG_ASPECT = 2
  integer(c_int32_t), parameter :: SSMLP_SOIL_FLAG_FREQUENCY = 4
  integer(c_int32_t), parameter :: SSMLP_SOIL_FLAG_PSI_CAPPED = 8
  integer(c_int32_t), parameter :: SSMLP_MAX_STATIONS = 64
  integer(c_int32_t), parameter :: SSMLP_MAX_OFFSETS = 32
  integer(c_int32_t), parameter :: SSMLP_MAX_TIDE_LEVELS = 256
  integer(c_int32_t), parameter :: SSMLP_GROUNDING_PINNACLE = 0
  integer(c_int32_t), parameter :: SSMLP_GROUNDING_TWO_PINNACLES = 1
  integer(c_int32_t), parameter :: SSMLP_GROUNDING_SHELF = 2
  integer(c_int32_t), parameter :: SSMLP_GROUNDING_PENETRABLE = 3
  integer(c_int32_t), parameter :: SSMLP_OBSERVED_DRAFTS = 0
  integer(c_int32_t), parameter :: SSMLP_MAX_CONTACTS = 2
  integer(c_int32_t), parameter :: SSMLP_SECTIONS_CLOSE_FIT = 0
  integer(c_int32_t), parameter :: SSMLP_SECTIONS_LEWIS = 1
  integer(c_int32_t), parameter :: SSMLP_WAVE_WORKSPACE_WORDS = 443652
  integer(c_int32_t), parameter :: SSMLP_SECTION_WORKSPACE_WORDS = 387024
  integer(c_int32_t), parameter :: SSMLP_MAX_CUTS = 8
  integer(c_int32_t), parameter :: SSMLP_MAX_SEA_COMPONENTS = 256
  integer(c_int32_t), parameter :: SSMLP_MAX_POLES = 16
  integer(c_int32_t), parameter :: SSMLP_SIM_SEA_IRREGULAR = 0
  integer(c_int32_t), parameter :: SSMLP_SIM_SEA_REGULAR = 1
  integer(c_int32_t), parameter :: SSMLP_SIM_MODEL_WORDS = 35080
  integer(c_int32_t), parameter :: SSMLP_SIM_BUILD_WORDS = 385861
  integer(c_int32_t), parameter :: SSMLP_SIMULATION_WORDS = 2949
  integer(c_int32_t), parameter :: SSMLP_MAX_STATIONS_LOADS = 64
  integer(c_int32_t), parameter :: SSMLP_SPECTRUM_BRETSCHNEIDER = 0
  integer(c_int32_t), parameter :: SSMLP_SPECTRUM_BRETSCHNEIDER_TZ = 1
  integer(c_int32_t), parameter :: SSMLP_SPECTRUM_ITTC = 2
  integer(c_int32_t), parameter :: SSMLP_SPECTRUM_ONE_PARAMETER = 3
  integer(c_int32_t), parameter :: SSMLP_SPECTRUM_PIERSON_MOSKOWITZ = 4
  integer(c_int32_t), parameter :: SSMLP_SPECTRUM_JONSWAP = 5
  integer(c_int32_t), parameter :: SSMLP_SPECTRUM_TABULATED = 6
  integer(c_int32_t), parameter :: SSMLP_STATISTIC_SIGNIFICANT = 0
  integer(c_int32_t), parameter :: SSMLP_STATISTIC_MOST_PROBABLE_MAX = 1
  integer(c_int32_t), parameter :: SSMLP_STATISTIC_EXPECTED_MAX = 2
  integer(c_int32_t), parameter :: SSMLP_OBSERVED_DEPTHS = 1
  integer(c_int32_t), parameter :: SSMLP_RULE_FLAG_LENGTH_OUT_OF_RANGE = 1
  integer(c_int32_t), parameter :: SSMLP_BOTTOM_MUD_CLAY = 0
  integer(c_int32_t), parameter :: SSMLP_BOTTOM_SAND = 1
  integer(c_int32_t), parameter :: SSMLP_BOTTOM_GRAVEL = 2
  integer(c_int32_t), parameter :: SSMLP_BOTTOM_CORAL = 3
  integer(c_int32_t), parameter :: SSMLP_BOTTOM_ROCK = 4
  integer(c_int32_t), parameter :: SSMLP_ABI_VERSION_MAJOR = 2
  integer(c_int32_t), parameter :: SSMLP_ABI_VERSION_MINOR = 0
  real(c_double), parameter :: SSMLP_FOOT_M = 0.3048_c_double
  real(c_double), parameter :: SSMLP_KIP_N = 4448.2216152605_c_double
  real(c_double), parameter :: SSMLP_LONG_TON_FORCE_N = 9964.01641818352_c_double
  real(c_double), parameter :: SSMLP_LONG_TON_MASS_KG = 1016.0469088_c_double
  real(c_double), parameter :: SSMLP_SHORT_TON_FORCE_N = 8896.443230521_c_double
  real(c_double), parameter :: SSMLP_LONG_TON_FOOT_NM = 3037.0322042623375_c_double
  real(c_double), parameter :: SSMLP_STANDARD_GRAVITY_M_S2 = 9.80665_c_double
  ! SsmlpStatus
  integer(c_int32_t), parameter :: SSMLP_STATUS_OK = 0
  integer(c_int32_t), parameter :: SSMLP_STATUS_NULL_ARGUMENT = -1
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_ARGUMENT = -2
  integer(c_int32_t), parameter :: SSMLP_STATUS_BUFFER_TOO_SMALL = -3
  integer(c_int32_t), parameter :: SSMLP_STATUS_VERSION_MISMATCH = -4
  integer(c_int32_t), parameter :: SSMLP_STATUS_UNSUPPORTED = -5
  integer(c_int32_t), parameter :: SSMLP_STATUS_MISALIGNED_ARGUMENT = -6
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SHEAR_MODULUS = -10
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_POISSON_RATIO = -11
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SOIL_DENSITY = -12
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_HYSTERETIC_DAMPING = -13
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SOIL_KIND = -14
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_PATCH_LENGTH = -15
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_PATCH_BREADTH = -16
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_EMBEDMENT = -17
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_PATCH_POSITION = -18
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_FREQUENCY = -19
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_WATER_DENSITY = -20
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_GRAVITY = -21
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_WATER_DEPTH = -22
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_BEAM = -23
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SECTION_DRAFT = -24
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_AREA = -25
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_MULTIPOLE_COUNT = -26
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_MATRIX = -27
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_RIGHT_HAND_SIDE = -28
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_TRANSFER_POINT = -29
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_STATION_POSITION = -30
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_VOLUME = -31
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_LENGTH = -32
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_COUNT = -33
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_OFFSET_HEIGHT = -34
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_HALF_BREADTH = -35
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_PERPENDICULARS = -36
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_HULL_DRAFT = -37
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_MASS = -38
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_CENTRE_OF_GRAVITY = -39
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SCENARIO = -40
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_CONTACT_POSITION = -41
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_CONTACT_DEPTH = -42
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_FRICTION = -43
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_HEADING = -44
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_REFERENCE_POINT = -45
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_GROUND_REACTION = -46
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_WAVE_HEIGHT = -47
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_WAVE_PERIOD = -48
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_PEAK_ENHANCEMENT = -49
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_WIND_SPEED = -50
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SPECTRUM_TABLE = -51
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_DURATION = -52
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_ROLL_DAMPING = -53
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_RESPONSE_AMPLITUDE = -54
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_LOAD_AXIS = -55
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_REACTION_CENTRE = -56
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SECTION_COEFFICIENT = -57
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_BOTTOM_SLOPE = -58
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SHEAR_STRENGTH = -59
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_CONTACT_AREA = -60
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_BOTTOM_KIND = -61
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SPECTRUM_KIND = -62
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_STATISTIC_KIND = -63
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_STILL_WATER_VALUE = -64
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_DESIGN_VALUE = -65
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_MOTION = -66
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_MOTION_POINT = -67
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_SECTION_METHOD = -68
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_MIN_GAP = -69
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_EXTRA_DAMPING = -70
  integer(c_int32_t), parameter :: SSMLP_STATUS_INVALID_EXTRA_STIFFNESS = -71
  integer(c_int32_t), parameter :: SSMLP_STATUS_REACTION_OUTSIDE_CONTACT = 4
  integer(c_int32_t), parameter :: SSMLP_STATUS_NOT_AGROUND = 5
  integer(c_int32_t), parameter :: SSMLP_STATUS_NO_NEUTRAL_POINT = 6
  integer(c_int32_t), parameter :: SSMLP_STATUS_SECTION_UNRESOLVED = 7
  integer(c_int32_t), parameter :: SSMLP_STATUS_SINGULAR = 1
  integer(c_int32_t), parameter :: SSMLP_STATUS_NO_CONVERGENCE = 2
  integer(c_int32_t), parameter :: SSMLP_STATUS_OUT_OF_VALIDITY_RANGE = 3

  type, bind(c) :: ssmlp_diagnostics_t
    integer(c_int32_t) :: status
    integer(c_int32_t) :: arg_index
    integer(c_int32_t) :: index
    integer(c_int32_t) :: reserved   ! padding, written 0
    real(c_double) :: value
  end type

  type, bind(c) :: ssmlp_mat6_t
    complex(c_double_complex) :: m(6, 6)   ! m(k, j) = C m[j-1][k-1]
  end type

  type, bind(c) :: ssmlp_soil_t
    real(c_double) :: shear_modulus_pa, poisson_ratio, density_kg_m3, hysteretic_damping
  end type

  type, bind(c) :: ssmlp_contact_patch_t
    real(c_double) :: length_m, breadth_m, embedment_m, x_m, y_m, z_m
  end type

  type, bind(c) :: ssmlp_environment_t
    real(c_double) :: water_density_kg_m3, gravity_m_s2, water_depth_m
  end type

  type, bind(c) :: ssmlp_section_shape_t
    real(c_double) :: beam_m, draft_m, area_m2
  end type

  type, bind(c) :: ssmlp_section_coefficients_t
    real(c_double) :: a22, b22, a24, b24, a44, b44, a33, b33, sigma_used
    integer(c_int32_t) :: flags
    integer(c_int32_t) :: reserved   ! padding, written 0
    real(c_double) :: energy_residual
  end type

  type, bind(c) :: ssmlp_section_checks_t
    real(c_double) :: residual_heave, residual_sway, residual_roll, reciprocity_residual
    real(c_double) :: wave_ratio_heave, wave_ratio_sway, wave_ratio_roll, xi
    integer(c_int32_t) :: multipoles
    integer(c_int32_t) :: reserved   ! padding, written 0
  end type

  type, bind(c) :: ssmlp_hull_t
    integer(c_int32_t) :: n_stations
    integer(c_int32_t) :: reserved   ! padding, written 0
    integer(c_int32_t) :: n_points(SSMLP_MAX_STATIONS)
    real(c_double) :: x_m(SSMLP_MAX_STATIONS)
    real(c_double) :: z_m(SSMLP_MAX_OFFSETS, SSMLP_MAX_STATIONS)
    real(c_double) :: y_m(SSMLP_MAX_OFFSETS, SSMLP_MAX_STATIONS)
    real(c_double) :: x_ap_m, x_fp_m, depth_m
  end type

  type, bind(c) :: ssmlp_hydrostatics_t
    real(c_double) :: draft_aft_m, draft_fwd_m, volume_m3, displacement_kg, lcb_m, vcb_m
    real(c_double) :: waterplane_area_m2, lcf_m, i_t_m4, i_l_m4, km_t_m, km_l_m
    real(c_double) :: tpi_lt_per_in, mt1_lt_ft_per_in
  end type

  type, bind(c) :: ssmlp_loading_t
    real(c_double) :: mass_per_length_kg_m(SSMLP_MAX_STATIONS)
    real(c_double) :: kg_m, gyradius_roll_m, gyradius_pitch_m, gyradius_yaw_m
  end type

  type, bind(c) :: ssmlp_grounding_t
    integer(c_int32_t) :: scenario, observation
    real(c_double) :: x1_m, x2_m, contact_length_m, contact_breadth_m, embedment_m
    real(c_double) :: draft_aft_m, draft_fwd_m, depth1_m, depth2_m
  end type

  type, bind(c) :: ssmlp_equilibrium_t
    type(ssmlp_hydrostatics_t) :: hydro
    real(c_double) :: weight_n, lcg_m, reaction_n, reaction_x_m
    real(c_double) :: point_x_m(2), point_n(2)
    real(c_double) :: line_x0_m, line_x1_m, line_q0_n_m, line_q1_n_m
    real(c_double) :: patch_length_m, patch_breadth_m, patch_embedment_m, patch_x_m, patch_z_m
    integer(c_int32_t) :: iterations
    integer(c_int32_t) :: reserved   ! padding, written 0
    real(c_double) :: residual
  end type

  type, bind(c) :: ssmlp_rule_bending_t
    real(c_double) :: c1, wave_hog_nm, wave_sag_nm, still_water_hog_nm, still_water_sag_nm
    real(c_double) :: wave_hog_lt_ft, wave_sag_lt_ft, still_water_hog_lt_ft, still_water_sag_lt_ft
    integer(c_int32_t) :: flags
    integer(c_int32_t) :: reserved   ! padding, written 0
  end type

  type, bind(c) :: ssmlp_stability_aground_t
    real(c_double) :: kg_virtual_m, gm_virtual_m, gm_virtual_km_m, righting_per_rad_nm
  end type

  type, bind(c) :: ssmlp_freeing_force_t
    real(c_double) :: mu, friction_n, slope_n, adhesion_n, total_n, total_lt, total_short_tons
    real(c_double) :: total_kn
  end type

  type, bind(c) :: ssmlp_rigid_body_t
    real(c_double) :: mass_kg, cog_x_m, cog_z_m, gyradius_roll_m, gyradius_pitch_m, gyradius_yaw_m
  end type

  type, bind(c) :: ssmlp_contact_t
    type(ssmlp_soil_t) :: soil
    real(c_double) :: length_m, breadth_m, embedment_m, x_m, y_m, z_m, static_reaction_n, static_reaction_x_m
  end type

  type, bind(c) :: ssmlp_condition_t
    type(ssmlp_environment_t) :: env
    real(c_double) :: draft_aft_m, draft_fwd_m
    type(ssmlp_rigid_body_t) :: body
    integer(c_int32_t) :: n_contacts, n_multipoles, sections, reserved
    type(ssmlp_contact_t) :: contacts(SSMLP_MAX_CONTACTS)
    real(c_double) :: reference_x_m, reference_height_m, roll_damping_fraction
    real(c_double) :: min_gap_m, shelf_aft_x_m, shelf_fwd_x_m
    real(c_double) :: extra_damping(6, 6), extra_stiffness(6, 6)   ! (k, j) = C [j-1][k-1]
  end type

  type, bind(c) :: ssmlp_hydrodynamics_t
    real(c_double) :: added_mass(6, 6), damping(6, 6)   ! (k, j) = C [j-1][k-1]
    complex(c_double_complex) :: exciting(6)
  end type

  ! One station's strip coefficients at one frequency (a sweep's record).
  type, bind(c) :: ssmlp_strip_record_t
    real(c_double) :: a22, b22, a24, b24, a44, b44, a33, b33
    integer(c_int32_t) :: flags
    integer(c_int32_t) :: reserved   ! padding, written 0
  end type

  ! One station's wave force per unit length at one frequency and heading.
  type, bind(c) :: ssmlp_station_force_t
    complex(c_double_complex) :: surge, sway, heave, roll
  end type

  ! A sweep's frequencies and headings: c_loc of target arrays and their counts.
  type, bind(c) :: ssmlp_wave_grid_t
    type(c_ptr) :: omegas_rad_s
    integer(c_size_t) :: n_omegas
    type(c_ptr) :: headings_rad
    integer(c_size_t) :: n_headings
  end type

  ! A sweep's record: c_loc of ssmlp_strip_record_t and ssmlp_station_force_t arrays.
  type, bind(c) :: ssmlp_wave_record_t
    type(c_ptr) :: strips
    integer(c_size_t) :: n_strips
    type(c_ptr) :: forces
    integer(c_size_t) :: n_forces
  end type

  type, bind(c) :: ssmlp_response_t
    complex(c_double_complex) :: motion(6)
    complex(c_double_complex) :: contact_force(6, SSMLP_MAX_CONTACTS)
    integer(c_int32_t) :: n_contacts
    integer(c_int32_t) :: reserved   ! padding, written 0
    real(c_double) :: rcond
  end type

  ! A sweep as the loads take it: grid, c_loc of the hydrodynamics and responses, record
  ! (record%strips = c_null_ptr: none).
  type, bind(c) :: ssmlp_wave_sweep_t
    type(ssmlp_wave_grid_t) :: grid
    type(c_ptr) :: hydro, responses
    type(ssmlp_wave_record_t) :: record
  end type

  type, bind(c) :: ssmlp_sectional_loads_t
    integer(c_int32_t) :: n_stations
    integer(c_int32_t) :: reserved   ! padding, written 0
    complex(c_double_complex) :: vertical_shear(SSMLP_MAX_STATIONS_LOADS)
    complex(c_double_complex) :: vertical_moment(SSMLP_MAX_STATIONS_LOADS)
    complex(c_double_complex) :: horizontal_shear(SSMLP_MAX_STATIONS_LOADS)
    complex(c_double_complex) :: horizontal_moment(SSMLP_MAX_STATIONS_LOADS)
    complex(c_double_complex) :: torsion(SSMLP_MAX_STATIONS_LOADS)
    real(c_double) :: closure(5)
  end type

  type, bind(c) :: ssmlp_spectrum_t
    integer(c_int32_t) :: kind, reserved
    real(c_double) :: hs_m, period_s, gamma, wind_speed_m_s
  end type

  type, bind(c) :: ssmlp_statistics_t
    real(c_double) :: m0, m2, m4, rms, significant_amplitude, significant_double_amplitude
    real(c_double) :: zero_crossing_period_s, cycles, most_probable_maximum, expected_maximum
    real(c_double) :: bandwidth
  end type

  !> Caller-owned scratch of the wave stage (about 400 kB): give it the save attribute.
  type, bind(c) :: ssmlp_wave_workspace_t
    integer(c_int64_t) :: tag
    integer(c_int64_t) :: opaque(SSMLP_WAVE_WORKSPACE_WORDS)
  end type

  !> A section by its own offsets, cut at the draft (heights above the keel, keel first).
  type, bind(c) :: ssmlp_section_offsets_t
    real(c_double) :: draft_m
    integer(c_size_t) :: n_points
    real(c_double) :: y_m(SSMLP_MAX_OFFSETS), z_m(SSMLP_MAX_OFFSETS)
  end type

  !> Caller-owned memory of the close-fit section solver (about 2.2 MB): give it the save
  !> attribute.
  type, bind(c) :: ssmlp_section_workspace_t
    integer(c_int64_t) :: tag
    integer(c_int64_t) :: opaque(SSMLP_SECTION_WORKSPACE_WORDS)
  end type

  !> Caller-owned scratch of ssmlp_sim_model_build (about 3 MB): give it the save attribute.
  type, bind(c) :: ssmlp_sim_build_workspace_t
    integer(c_int64_t) :: tag
    integer(c_int64_t) :: opaque(SSMLP_SIM_BUILD_WORDS)
  end type

  !> A time-domain model (about 280 kB): give it the save attribute.
  type, bind(c) :: ssmlp_sim_model_t
    integer(c_int64_t) :: tag, stamp
    integer(c_int64_t) :: opaque(SSMLP_SIM_MODEL_WORDS)
  end type

  !> The state of one simulation (about 23 kB).
  type, bind(c) :: ssmlp_simulation_t
    integer(c_int64_t) :: tag, model_stamp
    integer(c_int64_t) :: opaque(SSMLP_SIMULATION_WORDS)
  end type

  type, bind(c) :: ssmlp_sim_sea_t
    integer(c_int32_t) :: kind, n_components
    integer(c_int64_t) :: seed
    type(ssmlp_spectrum_t) :: spectrum
    real(c_double) :: amplitude_m, omega_rad_s
  end type

  type, bind(c) :: ssmlp_sim_setup_t
    real(c_double) :: heading_rad, axis_z_m, friction, omega_design_rad_s, kernel_top_rad_s
    integer(c_int32_t) :: n_kernel, n_poles, n_cuts
    integer(c_int32_t) :: reserved   ! padding, 0
    integer(c_int32_t) :: cuts(SSMLP_MAX_CUTS)   ! 0-based station indices
  end type

  type, bind(c) :: ssmlp_sim_fit_t
    real(c_double) :: kernel_error, added_mass_error, damping_error
    integer(c_int32_t) :: worst_added_mass(2), worst_damping(2)
    real(c_double) :: tail(6), kernel_at_zero(6), passivity_dashpot(6)
    real(c_double) :: surge_dashpot
  end type

  type, bind(c) :: ssmlp_lift_off_prediction_t
    integer(c_int32_t) :: spring
    integer(c_int32_t) :: reserved   ! padding, 0
    real(c_double) :: rms_over_preload, expected_lift_offs, patch_rms_over_reaction, patch_expected
  end type

  type, bind(c) :: ssmlp_sim_model_info_t
    type(ssmlp_sim_fit_t) :: fit
    real(c_double) :: shortest_period_s, default_step_s
    real(c_double) :: band_rad_s(2)
    integer(c_int32_t) :: n_contacts, n_cuts, n_components, n_poles
    real(c_double) :: static_reaction_n(SSMLP_MAX_CONTACTS)
    type(ssmlp_lift_off_prediction_t) :: lift_off(SSMLP_MAX_CONTACTS)
    real(c_double) :: linear_elevation_rms_m
    real(c_double) :: linear_motion_rms(6)
    real(c_double) :: linear_contact_rms_n(SSMLP_MAX_CONTACTS)
    real(c_double) :: linear_cut_rms(2, SSMLP_MAX_CUTS)   ! (shear, moment) per cut
    real(c_double) :: cut_x_m(SSMLP_MAX_CUTS)
  end type

  type, bind(c) :: ssmlp_sim_sample_t
    real(c_double) :: time_s, elevation_m
    real(c_double) :: motion(6)
    real(c_double) :: contact_force_n(SSMLP_MAX_CONTACTS), contact_horizontal_n(SSMLP_MAX_CONTACTS)
    integer(c_int32_t) :: open_springs(SSMLP_MAX_CONTACTS)
    real(c_double) :: cut_loads(2, SSMLP_MAX_CUTS)   ! (shear, moment) per cut
  end type

  type, bind(c) :: ssmlp_channel_statistics_t
    integer(c_int64_t) :: n
    real(c_double) :: mean, std_dev, max, min
  end type

  type, bind(c) :: ssmlp_contact_events_t
    integer(c_int32_t) :: lift_offs, impacts
    real(c_double) :: open_time_s, longest_open_s, clear_time_s, peak_impact_force_n
    real(c_double) :: peak_impact_impulse_n_s, peak_force_n, least_force_n
  end type

  type, bind(c) :: ssmlp_sim_results_t
    real(c_double) :: time_s, step_s
    integer(c_int64_t) :: steps, unconverged_steps
    integer(c_int32_t) :: most_iterations, n_contacts, n_cuts
    integer(c_int32_t) :: reserved   ! padding, 0
    type(ssmlp_channel_statistics_t) :: elevation
    type(ssmlp_channel_statistics_t) :: motion(6)
    type(ssmlp_channel_statistics_t) :: contact_force(SSMLP_MAX_CONTACTS)
    type(ssmlp_channel_statistics_t) :: cut_loads(2, SSMLP_MAX_CUTS)
    type(ssmlp_contact_events_t) :: events(SSMLP_MAX_CONTACTS)
  end type

  interface
    integer(c_int32_t) function ssmlp_section_workspace_init(abi_major, size, ws, diag) &
        bind(c, name="ssmlp_section_workspace_init")
      import :: c_int32_t, c_size_t, c_ptr, ssmlp_section_workspace_t
      integer(c_int32_t), value :: abi_major
      integer(c_size_t), value :: size
      type(ssmlp_section_workspace_t), intent(inout) :: ws
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_section_close_fit(env, half, omega, ws, out, diag) &
        bind(c, name="ssmlp_section_close_fit")
      import :: c_int32_t, c_double, c_ptr, ssmlp_environment_t, ssmlp_section_offsets_t, &
          ssmlp_section_workspace_t, ssmlp_section_coefficients_t
      type(ssmlp_environment_t), intent(in) :: env
      type(ssmlp_section_offsets_t), intent(in) :: half
      real(c_double), value :: omega
      type(ssmlp_section_workspace_t), intent(inout) :: ws
      type(ssmlp_section_coefficients_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_abi_version() bind(c, name="ssmlp_abi_version")
      import :: c_int32_t
    end function
    type(c_ptr) function ssmlp_status_str(status) bind(c, name="ssmlp_status_str")
      import :: c_ptr, c_int32_t
      integer(c_int32_t), value :: status
    end function
    type(c_ptr) function ssmlp_status_name(status) bind(c, name="ssmlp_status_name")
      import :: c_ptr, c_int32_t
      integer(c_int32_t), value :: status
    end function
    integer(c_int32_t) function ssmlp_environment_default(out, diag) bind(c, name="ssmlp_environment_default")
      import :: c_ptr, c_int32_t, ssmlp_environment_t
      type(ssmlp_environment_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_soil_preset(kind, out, diag) bind(c, name="ssmlp_soil_preset")
      import :: c_ptr, c_int32_t, ssmlp_soil_t
      integer(c_int32_t), value :: kind
      type(ssmlp_soil_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_soil_impedance(soil, patch, omega, out, out_at_base, &
        out_flags, diag) bind(c, name="ssmlp_soil_impedance")
      import :: c_int32_t, c_double, c_ptr, ssmlp_soil_t, ssmlp_contact_patch_t, ssmlp_mat6_t
      type(ssmlp_soil_t), intent(in) :: soil
      type(ssmlp_contact_patch_t), intent(in) :: patch
      real(c_double), value :: omega
      type(ssmlp_mat6_t), intent(out) :: out
      type(c_ptr), value :: out_at_base, out_flags, diag
    end function
    integer(c_int32_t) function ssmlp_lu6_solve(a, b, n_rhs, x, rcond, diag) &
        bind(c, name="ssmlp_lu6_solve")
      import :: c_int32_t, c_double_complex, c_size_t, c_ptr, ssmlp_mat6_t
      type(ssmlp_mat6_t), intent(in) :: a
      complex(c_double_complex), intent(in) :: b(*)
      integer(c_size_t), value :: n_rhs
      complex(c_double_complex), intent(out) :: x(*)
      type(c_ptr), value :: rcond, diag
    end function
    integer(c_int32_t) function ssmlp_section_coefficients(env, shape, omega, n_multipoles, out, &
        out_checks, diag) bind(c, name="ssmlp_section_coefficients")
      import :: c_size_t, c_int32_t, c_double, c_ptr, ssmlp_environment_t, ssmlp_section_shape_t, &
          ssmlp_section_coefficients_t
      type(ssmlp_environment_t), intent(in) :: env
      type(ssmlp_section_shape_t), intent(in) :: shape
      real(c_double), value :: omega
      integer(c_size_t), value :: n_multipoles
      type(ssmlp_section_coefficients_t), intent(out) :: out
      type(c_ptr), value :: out_checks, diag
    end function
    integer(c_int32_t) function ssmlp_section_transfer_roll(input, z_m, out, diag) &
        bind(c, name="ssmlp_section_transfer_roll")
      import :: c_ptr, c_int32_t, c_double, ssmlp_section_coefficients_t
      type(ssmlp_section_coefficients_t), intent(in) :: input
      real(c_double), value :: z_m
      type(ssmlp_section_coefficients_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_surge_added_mass(rho, volume_m3, length_m, out_kg, diag) &
        bind(c, name="ssmlp_surge_added_mass")
      import :: c_ptr, c_int32_t, c_double
      real(c_double), value :: rho, volume_m3, length_m
      real(c_double), intent(out) :: out_kg
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_surge_excitation(env, x_m, shapes, n, omega, heading, out, diag) &
        bind(c, name="ssmlp_surge_excitation")
      import :: c_int32_t, c_double, c_size_t, c_double_complex, c_ptr, ssmlp_environment_t, &
          ssmlp_section_shape_t
      type(ssmlp_environment_t), intent(in) :: env
      real(c_double), intent(in) :: x_m(*)
      type(ssmlp_section_shape_t), intent(in) :: shapes(*)
      integer(c_size_t), value :: n
      real(c_double), value :: omega, heading
      complex(c_double_complex), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_surge_damping(env, x_m, shapes, n, omega, out_kg_s, diag) &
        bind(c, name="ssmlp_surge_damping")
      import :: c_int32_t, c_double, c_size_t, c_ptr, ssmlp_environment_t, ssmlp_section_shape_t
      type(ssmlp_environment_t), intent(in) :: env
      real(c_double), intent(in) :: x_m(*)
      type(ssmlp_section_shape_t), intent(in) :: shapes(*)
      integer(c_size_t), value :: n
      real(c_double), value :: omega
      real(c_double), intent(out) :: out_kg_s
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_hull_box(length_m, breadth_m, depth_m, n_stations, out, diag) &
        bind(c, name="ssmlp_hull_box")
      import :: c_size_t, c_ptr, c_int32_t, c_double, ssmlp_hull_t
      real(c_double), value :: length_m, breadth_m, depth_m
      integer(c_size_t), value :: n_stations
      type(ssmlp_hull_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_hull_from_arrays(x_m, n_points, n_stations, z_m, y_m, x_ap_m, &
        x_fp_m, depth_m, out, diag) bind(c, name="ssmlp_hull_from_arrays")
      import :: c_int32_t, c_double, c_size_t, c_ptr, ssmlp_hull_t
      real(c_double), intent(in) :: x_m(*)
      integer(c_size_t), intent(in) :: n_points(*)
      integer(c_size_t), value :: n_stations
      real(c_double), intent(in) :: z_m(*), y_m(*)
      real(c_double), value :: x_ap_m, x_fp_m, depth_m
      type(ssmlp_hull_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_hull_section(hull, station, waterline_m, out, diag) &
        bind(c, name="ssmlp_hull_section")
      import :: c_size_t, c_ptr, c_int32_t, c_double, ssmlp_hull_t, ssmlp_section_shape_t
      type(ssmlp_hull_t), intent(in) :: hull
      integer(c_size_t), value :: station
      real(c_double), value :: waterline_m
      type(ssmlp_section_shape_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_hydrostatics(hull, env, draft_aft_m, draft_fwd_m, out, diag) &
        bind(c, name="ssmlp_hydrostatics")
      import :: c_ptr, c_int32_t, c_double, ssmlp_hull_t, ssmlp_environment_t, ssmlp_hydrostatics_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_environment_t), intent(in) :: env
      real(c_double), value :: draft_aft_m, draft_fwd_m
      type(ssmlp_hydrostatics_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_loading_displacement(hull, env, draft_aft_m, draft_fwd_m, &
        uniform, kg_m, gyradius_m, out, diag) bind(c, name="ssmlp_loading_displacement")
      import :: c_ptr, c_int32_t, c_double, ssmlp_hull_t, ssmlp_environment_t, ssmlp_loading_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_environment_t), intent(in) :: env
      real(c_double), value :: draft_aft_m, draft_fwd_m
      integer(c_int32_t), value :: uniform
      real(c_double), value :: kg_m
      real(c_double), intent(in) :: gyradius_m(3)
      type(ssmlp_loading_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_loading_uniform(hull, mass_kg, kg_m, gyradius_m, out, diag) &
        bind(c, name="ssmlp_loading_uniform")
      import :: c_ptr, c_int32_t, c_double, ssmlp_hull_t, ssmlp_loading_t
      type(ssmlp_hull_t), intent(in) :: hull
      real(c_double), value :: mass_kg, kg_m
      real(c_double), intent(in) :: gyradius_m(3)
      type(ssmlp_loading_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_loading_add_item(hull, input, mass_kg, x_start_m, x_end_m, out, diag) &
        bind(c, name="ssmlp_loading_add_item")
      import :: c_ptr, c_int32_t, c_double, ssmlp_hull_t, ssmlp_loading_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: input
      real(c_double), value :: mass_kg, x_start_m, x_end_m
      type(ssmlp_loading_t), intent(inout) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_free_floating(hull, loading, env, draft_aft_m, draft_fwd_m, diag) &
        bind(c, name="ssmlp_free_floating")
      import :: c_ptr, c_int32_t, c_double, ssmlp_hull_t, ssmlp_loading_t, ssmlp_environment_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_environment_t), intent(in) :: env
      real(c_double), intent(out) :: draft_aft_m, draft_fwd_m
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_ground_equilibrium(hull, loading, env, grounding, out, diag) &
        bind(c, name="ssmlp_ground_equilibrium")
      import :: c_int32_t, c_ptr, ssmlp_hull_t, ssmlp_loading_t, ssmlp_environment_t, ssmlp_grounding_t, &
          ssmlp_equilibrium_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_environment_t), intent(in) :: env
      type(ssmlp_grounding_t), intent(in) :: grounding
      type(ssmlp_equilibrium_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_lost_buoyancy(hull, loading, env, draft_aft_m, draft_fwd_m, &
        reaction_n, centre_x_m, diag) bind(c, name="ssmlp_lost_buoyancy")
      import :: c_ptr, c_int32_t, c_double, ssmlp_hull_t, ssmlp_loading_t, ssmlp_environment_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_environment_t), intent(in) :: env
      real(c_double), value :: draft_aft_m, draft_fwd_m
      real(c_double), intent(out) :: reaction_n, centre_x_m
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_still_water_loads(hull, loading, env, equilibrium, shear_n, &
        moment_nm, capacity, out_len, closure, diag) bind(c, name="ssmlp_still_water_loads")
      import :: c_int32_t, c_double, c_size_t, c_ptr, ssmlp_hull_t, ssmlp_loading_t, ssmlp_environment_t, &
          ssmlp_equilibrium_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_environment_t), intent(in) :: env
      type(ssmlp_equilibrium_t), intent(in) :: equilibrium
      real(c_double), intent(out) :: shear_n(*), moment_nm(*)
      integer(c_size_t), value :: capacity
      integer(c_size_t), intent(out) :: out_len
      type(c_ptr), value :: closure
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_rule_bending(length_m, breadth_m, cb, out, diag) &
        bind(c, name="ssmlp_rule_bending")
      import :: c_ptr, c_int32_t, c_double, ssmlp_rule_bending_t
      real(c_double), value :: length_m, breadth_m, cb
      type(ssmlp_rule_bending_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_paik_pedersen(hull, env, draft_aft_m, draft_fwd_m, x_g_m, z_m, &
        moment_nm, capacity, out_len, reaction_n, diag) bind(c, name="ssmlp_paik_pedersen")
      import :: c_int32_t, c_double, c_size_t, c_ptr, ssmlp_hull_t, ssmlp_environment_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_environment_t), intent(in) :: env
      real(c_double), value :: draft_aft_m, draft_fwd_m, x_g_m, z_m
      real(c_double), intent(out) :: moment_nm(*)
      integer(c_size_t), value :: capacity
      integer(c_size_t), intent(out) :: out_len
      type(c_ptr), value :: reaction_n
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_tide_reaction(hull, loading, env, grounding, rise_m, n, &
        reaction_n, refloat_rise_m, diag) bind(c, name="ssmlp_tide_reaction")
      import :: c_int32_t, c_double, c_size_t, c_ptr, ssmlp_hull_t, ssmlp_loading_t, ssmlp_environment_t, &
          ssmlp_grounding_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_environment_t), intent(in) :: env
      type(ssmlp_grounding_t), intent(in) :: grounding
      real(c_double), intent(in) :: rise_m(*)
      integer(c_size_t), value :: n
      real(c_double), intent(out) :: reaction_n(*)
      type(c_ptr), value :: refloat_rise_m, diag
    end function
    integer(c_int32_t) function ssmlp_lightering_change(hull, loading, env, grounding, mass_kg, x_m, &
        delta_reaction_n, neutral_x_m, diag) bind(c, name="ssmlp_lightering_change")
      import :: c_int32_t, c_double, c_ptr, ssmlp_hull_t, ssmlp_loading_t, ssmlp_environment_t, &
          ssmlp_grounding_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_environment_t), intent(in) :: env
      type(ssmlp_grounding_t), intent(in) :: grounding
      real(c_double), value :: mass_kg, x_m
      real(c_double), intent(out) :: delta_reaction_n
      type(c_ptr), value :: neutral_x_m
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_stability_aground(equilibrium, kg_m, out, diag) &
        bind(c, name="ssmlp_stability_aground")
      import :: c_ptr, c_int32_t, c_double, ssmlp_equilibrium_t, ssmlp_stability_aground_t
      type(ssmlp_equilibrium_t), intent(in) :: equilibrium
      real(c_double), value :: kg_m
      type(ssmlp_stability_aground_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_freeing_force(reaction_n, bottom, mu, slope_rad, su_pa, area_m2, &
        out, diag) bind(c, name="ssmlp_freeing_force")
      import :: c_ptr, c_int32_t, c_double, ssmlp_freeing_force_t
      real(c_double), value :: reaction_n
      integer(c_int32_t), value :: bottom
      real(c_double), value :: mu, slope_rad, su_pa, area_m2
      type(ssmlp_freeing_force_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_hull_ship_form(length_m, breadth_m, depth_m, draft_m, cb, cw, cm, &
        n_stations, out, diag) bind(c, name="ssmlp_hull_ship_form")
      import :: c_size_t, c_ptr, c_int32_t, c_double, ssmlp_hull_t
      real(c_double), value :: length_m, breadth_m, depth_m, draft_m, cb, cw, cm
      integer(c_size_t), value :: n_stations
      type(ssmlp_hull_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_wave_workspace_init(abi_major, size, ws, diag) &
        bind(c, name="ssmlp_wave_workspace_init")
      import :: c_ptr, c_int32_t, c_size_t, ssmlp_wave_workspace_t
      integer(c_int32_t), value :: abi_major
      integer(c_size_t), value :: size
      type(ssmlp_wave_workspace_t), intent(inout) :: ws
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_condition_floating(hull, loading, env, draft_aft_m, draft_fwd_m, &
        out, diag) bind(c, name="ssmlp_condition_floating")
      import :: c_int32_t, c_double, c_ptr, ssmlp_hull_t, ssmlp_loading_t, ssmlp_environment_t, &
          ssmlp_condition_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_environment_t), intent(in) :: env
      real(c_double), value :: draft_aft_m, draft_fwd_m
      type(ssmlp_condition_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_condition_grounded(hull, loading, env, equilibrium, soil, out, &
        diag) bind(c, name="ssmlp_condition_grounded")
      import :: c_int32_t, c_ptr, ssmlp_hull_t, ssmlp_loading_t, ssmlp_environment_t, &
          ssmlp_equilibrium_t, ssmlp_soil_t, ssmlp_condition_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_environment_t), intent(in) :: env
      type(ssmlp_equilibrium_t), intent(in) :: equilibrium
      type(ssmlp_soil_t), intent(in) :: soil
      type(ssmlp_condition_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_wave_hydrodynamics(hull, cond, grid, ws, out, capacity, &
        out_len, record, diag) bind(c, name="ssmlp_wave_hydrodynamics")
      import :: c_int32_t, c_size_t, c_ptr, ssmlp_hull_t, ssmlp_condition_t, ssmlp_wave_grid_t, &
          ssmlp_wave_workspace_t, ssmlp_hydrodynamics_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_condition_t), intent(in) :: cond
      type(ssmlp_wave_grid_t), intent(in) :: grid
      type(ssmlp_wave_workspace_t), intent(inout) :: ws
      type(ssmlp_hydrodynamics_t), intent(out) :: out(*)
      integer(c_size_t), value :: capacity
      integer(c_size_t), intent(out) :: out_len
      type(c_ptr), value :: record   ! c_loc of an ssmlp_wave_record_t, or c_null_ptr
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_wave_responses(hull, cond, grid, hydro, out, capacity, &
        out_len, diag) bind(c, name="ssmlp_wave_responses")
      import :: c_int32_t, c_size_t, c_ptr, ssmlp_hull_t, ssmlp_condition_t, ssmlp_wave_grid_t, &
          ssmlp_hydrodynamics_t, ssmlp_response_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_condition_t), intent(in) :: cond
      type(ssmlp_wave_grid_t), intent(in) :: grid
      type(ssmlp_hydrodynamics_t), intent(in) :: hydro(*)
      type(ssmlp_response_t), intent(out) :: out(*)
      integer(c_size_t), value :: capacity
      integer(c_size_t), intent(out) :: out_len
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_wave_motion_at(hull, cond, resp, x_m, y_m, z_m, out, diag) &
        bind(c, name="ssmlp_wave_motion_at")
      import :: c_ptr, c_int32_t, c_double, c_double_complex, ssmlp_hull_t, ssmlp_condition_t, ssmlp_response_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_condition_t), intent(in) :: cond
      type(ssmlp_response_t), intent(in) :: resp
      real(c_double), value :: x_m, y_m, z_m
      complex(c_double_complex), intent(out) :: out(6)
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_wave_loads(hull, loading, cond, sweep, axis_z_m, ws, out, &
        capacity, out_len, diag) bind(c, name="ssmlp_wave_loads")
      import :: c_int32_t, c_double, c_size_t, c_ptr, ssmlp_hull_t, ssmlp_loading_t, ssmlp_condition_t, &
          ssmlp_wave_sweep_t, ssmlp_sectional_loads_t
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_condition_t), intent(in) :: cond
      type(ssmlp_wave_sweep_t), intent(in) :: sweep
      real(c_double), value :: axis_z_m
      type(c_ptr), value :: ws   ! c_loc of an ssmlp_wave_workspace_t; c_null_ptr with a record
      type(ssmlp_sectional_loads_t), intent(out) :: out(*)
      integer(c_size_t), value :: capacity
      integer(c_size_t), intent(out) :: out_len
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_wave_record_lengths(n_stations, n_omegas, n_headings, &
        strips_len, forces_len, diag) bind(c, name="ssmlp_wave_record_lengths")
      import :: c_ptr, c_int32_t, c_size_t
      integer(c_size_t), value :: n_stations, n_omegas, n_headings
      integer(c_size_t), intent(out) :: strips_len, forces_len
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_spectrum_density(spectrum, table_omega, table_density, &
        table_len, omega, gravity, out, diag) bind(c, name="ssmlp_spectrum_density")
      import :: c_int32_t, c_double, c_size_t, c_ptr, ssmlp_spectrum_t
      type(ssmlp_spectrum_t), intent(in) :: spectrum
      type(c_ptr), value :: table_omega, table_density
      integer(c_size_t), value :: table_len
      real(c_double), value :: omega, gravity
      real(c_double), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_response_statistics(omegas, rao, n, spectrum, table_omega, &
        table_density, table_len, gravity, duration_s, out, diag) &
        bind(c, name="ssmlp_response_statistics")
      import :: c_int32_t, c_double, c_size_t, c_ptr, ssmlp_spectrum_t, ssmlp_statistics_t
      real(c_double), intent(in) :: omegas(*), rao(*)
      integer(c_size_t), value :: n
      type(ssmlp_spectrum_t), intent(in) :: spectrum
      type(c_ptr), value :: table_omega, table_density
      integer(c_size_t), value :: table_len
      real(c_double), value :: gravity, duration_s
      type(ssmlp_statistics_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_hs_at_design(omegas, rao, n, spectrum, gravity, duration_s, &
        statistic, still_water, design, hs_max_m, hs_m, found, diag) bind(c, name="ssmlp_hs_at_design")
      import :: c_int32_t, c_double, c_size_t, c_ptr, ssmlp_spectrum_t
      real(c_double), intent(in) :: omegas(*), rao(*)
      integer(c_size_t), value :: n
      type(ssmlp_spectrum_t), intent(in) :: spectrum
      real(c_double), value :: gravity, duration_s
      integer(c_int32_t), value :: statistic
      real(c_double), value :: still_water, design, hs_max_m
      real(c_double), intent(out) :: hs_m
      integer(c_int32_t), intent(out) :: found
      type(c_ptr), value :: diag
    end function
    integer(c_size_t) function c_strlen(s) bind(c, name="strlen")
      import :: c_size_t, c_ptr
      type(c_ptr), value :: s
    end function
    integer(c_int32_t) function ssmlp_sim_build_workspace_init(abi_major, size, ws, diag) &
        bind(c, name="ssmlp_sim_build_workspace_init")
      import :: c_ptr, c_int32_t, c_size_t, ssmlp_sim_build_workspace_t
      integer(c_int32_t), value :: abi_major
      integer(c_size_t), value :: size
      type(ssmlp_sim_build_workspace_t), intent(inout) :: ws
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_sim_model_build(abi_major, size, hull, loading, cond, sea, &
        setup, wave_ws, build_ws, model, diag) bind(c, name="ssmlp_sim_model_build")
      import :: c_ptr, c_int32_t, c_size_t, ssmlp_hull_t, ssmlp_loading_t, ssmlp_condition_t, &
          ssmlp_sim_sea_t, ssmlp_sim_setup_t, ssmlp_wave_workspace_t, ssmlp_sim_build_workspace_t, &
          ssmlp_sim_model_t
      integer(c_int32_t), value :: abi_major
      integer(c_size_t), value :: size
      type(ssmlp_hull_t), intent(in) :: hull
      type(ssmlp_loading_t), intent(in) :: loading
      type(ssmlp_condition_t), intent(in) :: cond
      type(ssmlp_sim_sea_t), intent(in) :: sea
      type(ssmlp_sim_setup_t), intent(in) :: setup
      type(ssmlp_wave_workspace_t), intent(inout) :: wave_ws
      type(ssmlp_sim_build_workspace_t), intent(inout) :: build_ws
      type(ssmlp_sim_model_t), intent(inout) :: model
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_sim_model_info(model, duration_s, out, diag) &
        bind(c, name="ssmlp_sim_model_info")
      import :: c_ptr, c_int32_t, c_double, ssmlp_sim_model_t, ssmlp_sim_model_info_t
      type(ssmlp_sim_model_t), intent(in) :: model
      real(c_double), value :: duration_s
      type(ssmlp_sim_model_info_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_simulation_init(abi_major, size, model, step_s, ramp_s, &
        lift_off, sim, diag) bind(c, name="ssmlp_simulation_init")
      import :: c_ptr, c_int32_t, c_size_t, c_double, ssmlp_sim_model_t, ssmlp_simulation_t
      integer(c_int32_t), value :: abi_major
      integer(c_size_t), value :: size
      type(ssmlp_sim_model_t), intent(in) :: model
      real(c_double), value :: step_s, ramp_s
      integer(c_int32_t), value :: lift_off
      type(ssmlp_simulation_t), intent(inout) :: sim
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_simulation_step(model, sim, n_steps, sample, diag) &
        bind(c, name="ssmlp_simulation_step")
      import :: c_ptr, c_int32_t, c_size_t, ssmlp_sim_model_t, ssmlp_simulation_t
      type(ssmlp_sim_model_t), intent(in) :: model
      type(ssmlp_simulation_t), intent(inout) :: sim
      integer(c_size_t), value :: n_steps
      type(c_ptr), value :: sample   ! c_loc of an ssmlp_sim_sample_t, or c_null_ptr
      type(c_ptr), value :: diag
    end function
    integer(c_int32_t) function ssmlp_simulation_results(model, sim, out, diag) &
        bind(c, name="ssmlp_simulation_results")
      import :: c_ptr, c_int32_t, ssmlp_sim_model_t, ssmlp_simulation_t, ssmlp_sim_results_t
      type(ssmlp_sim_model_t), intent(in) :: model
      type(ssmlp_simulation_t), intent(inout) :: sim
      type(ssmlp_sim_results_t), intent(out) :: out
      type(c_ptr), value :: diag
    end function
  end interface

contains

  !> The static C string of a status as a Fortran string (ssmlp_status_str / _name).
  function ssmlp_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer(c_size_t) :: n, i
    n = c_strlen(p)
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function

end module ssmlp
