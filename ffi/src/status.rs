//! Status codes (abi.md §1 "Status"): 0 success, negative caller errors, positive numerical
//! outcomes, as LAPACK's INFO. Values are append-only and never renumbered.

use core::ffi::c_char;
use ssmlp_core::{Error, Field};

/// All statuses, for lookups and tests.
const ALL: [SsmlpStatus; 72] = [
    SsmlpStatus::Ok,
    SsmlpStatus::NullArgument,
    SsmlpStatus::InvalidArgument,
    SsmlpStatus::BufferTooSmall,
    SsmlpStatus::VersionMismatch,
    SsmlpStatus::Unsupported,
    SsmlpStatus::MisalignedArgument,
    SsmlpStatus::InvalidShearModulus,
    SsmlpStatus::InvalidPoissonRatio,
    SsmlpStatus::InvalidSoilDensity,
    SsmlpStatus::InvalidHystereticDamping,
    SsmlpStatus::InvalidSoilKind,
    SsmlpStatus::InvalidPatchLength,
    SsmlpStatus::InvalidPatchBreadth,
    SsmlpStatus::InvalidEmbedment,
    SsmlpStatus::InvalidPatchPosition,
    SsmlpStatus::InvalidFrequency,
    SsmlpStatus::InvalidWaterDensity,
    SsmlpStatus::InvalidGravity,
    SsmlpStatus::InvalidWaterDepth,
    SsmlpStatus::InvalidBeam,
    SsmlpStatus::InvalidDraft,
    SsmlpStatus::InvalidArea,
    SsmlpStatus::InvalidMultipoleCount,
    SsmlpStatus::InvalidMatrix,
    SsmlpStatus::InvalidRightHandSide,
    SsmlpStatus::InvalidTransferPoint,
    SsmlpStatus::InvalidStationPosition,
    SsmlpStatus::InvalidVolume,
    SsmlpStatus::InvalidLength,
    SsmlpStatus::InvalidCount,
    SsmlpStatus::InvalidOffsetHeight,
    SsmlpStatus::InvalidHalfBreadth,
    SsmlpStatus::InvalidPerpendiculars,
    SsmlpStatus::InvalidDraftValue,
    SsmlpStatus::InvalidMass,
    SsmlpStatus::InvalidCentreOfGravity,
    SsmlpStatus::InvalidScenario,
    SsmlpStatus::InvalidContactPosition,
    SsmlpStatus::InvalidContactDepth,
    SsmlpStatus::InvalidFriction,
    SsmlpStatus::InvalidHeading,
    SsmlpStatus::InvalidReferencePoint,
    SsmlpStatus::InvalidGroundReaction,
    SsmlpStatus::InvalidWaveHeight,
    SsmlpStatus::InvalidWavePeriod,
    SsmlpStatus::InvalidPeakEnhancement,
    SsmlpStatus::InvalidWindSpeed,
    SsmlpStatus::InvalidSpectrumTable,
    SsmlpStatus::InvalidDuration,
    SsmlpStatus::InvalidRollDamping,
    SsmlpStatus::InvalidResponseAmplitude,
    SsmlpStatus::InvalidLoadAxis,
    SsmlpStatus::InvalidReactionCentre,
    SsmlpStatus::InvalidSectionCoefficient,
    SsmlpStatus::InvalidBottomSlope,
    SsmlpStatus::InvalidShearStrength,
    SsmlpStatus::InvalidContactArea,
    SsmlpStatus::InvalidBottomKind,
    SsmlpStatus::InvalidSpectrumKind,
    SsmlpStatus::InvalidStatisticKind,
    SsmlpStatus::InvalidStillWaterValue,
    SsmlpStatus::InvalidDesignValue,
    SsmlpStatus::InvalidMotion,
    SsmlpStatus::InvalidMotionPoint,
    SsmlpStatus::Singular,
    SsmlpStatus::NoConvergence,
    SsmlpStatus::OutOfValidityRange,
    SsmlpStatus::ReactionOutsideContact,
    SsmlpStatus::NotAground,
    SsmlpStatus::NoNeutralPoint,
    SsmlpStatus::SectionUnresolved,
];

/// Every status an ssmlp function returns (`typedef int32_t SsmlpStatus` in C).
#[repr(i32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SsmlpStatus {
    /// Success.
    Ok = 0,
    /// A required pointer argument was NULL.
    NullArgument = -1,
    /// An argument is invalid in a way no more specific status names.
    InvalidArgument = -2,
    /// An output buffer is too small; the needed length was written to `*out_len`.
    BufferTooSmall = -3,
    /// The caller was compiled against an incompatible ABI version or struct size.
    VersionMismatch = -4,
    /// The input asks for something not implemented (e.g. finite water depth).
    Unsupported = -5,
    /// A pointer argument is not aligned for its type (`diag->value`: the address).
    MisalignedArgument = -6,
    /// Soil shear modulus not finite and > 0.
    InvalidShearModulus = -10,
    /// Soil Poisson ratio not in (−1, 0.5).
    InvalidPoissonRatio = -11,
    /// Soil density not finite and > 0.
    InvalidSoilDensity = -12,
    /// Soil hysteretic damping not in [0, 1).
    InvalidHystereticDamping = -13,
    /// Unknown soil preset code.
    InvalidSoilKind = -14,
    /// Contact-patch length not finite and > 0.
    InvalidPatchLength = -15,
    /// Contact-patch breadth not finite and > 0.
    InvalidPatchBreadth = -16,
    /// Embedment depth not finite and ≥ 0.
    InvalidEmbedment = -17,
    /// Contact-patch position not finite.
    InvalidPatchPosition = -18,
    /// Frequency not finite, or negative (or zero where the physics needs ω > 0).
    InvalidFrequency = -19,
    /// Water density not finite and > 0.
    InvalidWaterDensity = -20,
    /// Gravity not finite and > 0.
    InvalidGravity = -21,
    /// Water depth negative or not finite.
    InvalidWaterDepth = -22,
    /// Section beam negative or not finite.
    InvalidBeam = -23,
    /// Section draft negative or not finite.
    InvalidDraft = -24,
    /// Section area negative or not finite.
    InvalidArea = -25,
    /// Number of multipoles above the capacity.
    InvalidMultipoleCount = -26,
    /// A matrix entry is not finite.
    InvalidMatrix = -27,
    /// A right-hand-side entry is not finite.
    InvalidRightHandSide = -28,
    /// A transfer point is not finite.
    InvalidTransferPoint = -29,
    /// A station position is not finite or not strictly increasing.
    InvalidStationPosition = -30,
    /// A volume is not finite and > 0.
    InvalidVolume = -31,
    /// A length is not finite and > 0.
    InvalidLength = -32,
    /// A count or capacity is invalid (too large, or zero where items are needed).
    InvalidCount = -33,
    /// An offset height is not finite or not strictly increasing within its station.
    InvalidOffsetHeight = -34,
    /// An offset half-breadth is negative or not finite.
    InvalidHalfBreadth = -35,
    /// The perpendiculars are not finite or the forward one is not ahead of the aft one.
    InvalidPerpendiculars = -36,
    /// A draft is not finite.
    InvalidDraftValue = -37,
    /// A mass is not finite and > 0.
    InvalidMass = -38,
    /// A KG or radius of gyration is not finite and > 0.
    InvalidCentreOfGravity = -39,
    /// Unknown grounding scenario or observation kind.
    InvalidScenario = -40,
    /// A contact position is not finite or lies off the hull.
    InvalidContactPosition = -41,
    /// A water depth at a contact point is not finite and > 0.
    InvalidContactDepth = -42,
    /// A friction coefficient, slope or soil strength is invalid.
    InvalidFriction = -43,
    /// A wave heading is not finite.
    InvalidHeading = -44,
    /// The reference point's x is not finite.
    InvalidReferencePoint = -45,
    /// A static ground reaction is negative or not finite.
    InvalidGroundReaction = -46,
    /// A significant wave height, m: finite and > 0.
    InvalidWaveHeight = -47,
    /// A spectral period (Tp, Tz, T1), s: finite and > 0.
    InvalidWavePeriod = -48,
    /// The JONSWAP peak enhancement γ: finite, 1 ≤ γ ≤ 20.
    InvalidPeakEnhancement = -49,
    /// A wind speed at 19.5 m, m/s: finite and > 0.
    InvalidWindSpeed = -50,
    /// A tabulated spectrum: frequencies strictly increasing and ≥ 0, densities finite and ≥ 0.
    InvalidSpectrumTable = -51,
    /// A storm duration, s: finite and > 0.
    InvalidDuration = -52,
    /// A viscous roll damping (fraction of critical, 0 ≤ ζ < 1, or the Ikeda inputs): finite.
    InvalidRollDamping = -53,
    /// A response amplitude operator value: finite and ≥ 0.
    InvalidResponseAmplitude = -54,
    /// The height of the load axis above the baseline, m: finite.
    InvalidLoadAxis = -55,
    /// The centre of a contact's static reaction, m: finite and within the contact's length.
    InvalidReactionCentre = -56,
    /// A section coefficient handed in is not finite.
    InvalidSectionCoefficient = -57,
    /// A bottom slope, rad: finite.
    InvalidBottomSlope = -58,
    /// An undrained shear strength of the bottom, Pa: finite and ≥ 0.
    InvalidShearStrength = -59,
    /// A contact area, m²: finite and ≥ 0.
    InvalidContactArea = -60,
    /// A bottom type code: one of `SSMLP_BOTTOM_*`.
    InvalidBottomKind = -61,
    /// A spectrum kind code: one of `SSMLP_SPECTRUM_*`.
    InvalidSpectrumKind = -62,
    /// A statistic code: one of `SSMLP_STATISTIC_*`.
    InvalidStatisticKind = -63,
    /// A still-water value of a response (a load) for a total: finite.
    InvalidStillWaterValue = -64,
    /// A design value a total is compared with: finite and not 0.
    InvalidDesignValue = -65,
    /// A motion amplitude, contact force or rcond handed in (a response): finite.
    InvalidMotion = -66,
    /// A point whose motion is asked for, m: finite, near enough for its motion to be finite.
    InvalidMotionPoint = -67,
    /// The centre of ground reaction lies outside the contact (the observations are not
    /// consistent with the scenario: the paper's rule).
    ReactionOutsideContact = 4,
    /// The ship is not aground for these observations (the reaction would be negative).
    NotAground = 5,
    /// The contact is at the centre of flotation: there is no neutral loading point (the
    /// reaction change was written, the neutral point was not).
    NoNeutralPoint = 6,
    /// The section solver cannot resolve this section (a shape outside its range whose
    /// solution breaks the energy balance; `diag->value`: that residual). Nothing is written.
    SectionUnresolved = 7,
    /// The matrix is singular to working precision (diagnostics: pivot column).
    Singular = 1,
    /// An iteration did not converge.
    NoConvergence = 2,
    /// The input is outside the validity range of the method and was refused.
    OutOfValidityRange = 3,
}

impl SsmlpStatus {
    /// The status for an invalid `field`.
    pub const fn for_field(field: Field) -> SsmlpStatus {
        match field {
            Field::SoilShearModulus => SsmlpStatus::InvalidShearModulus,
            Field::SoilPoissonRatio => SsmlpStatus::InvalidPoissonRatio,
            Field::SoilDensity => SsmlpStatus::InvalidSoilDensity,
            Field::SoilHystereticDamping => SsmlpStatus::InvalidHystereticDamping,
            Field::SoilKind => SsmlpStatus::InvalidSoilKind,
            Field::PatchLength => SsmlpStatus::InvalidPatchLength,
            Field::PatchBreadth => SsmlpStatus::InvalidPatchBreadth,
            Field::PatchEmbedment => SsmlpStatus::InvalidEmbedment,
            Field::PatchPosition => SsmlpStatus::InvalidPatchPosition,
            Field::Frequency => SsmlpStatus::InvalidFrequency,
            Field::WaterDensity => SsmlpStatus::InvalidWaterDensity,
            Field::Gravity => SsmlpStatus::InvalidGravity,
            Field::WaterDepth => SsmlpStatus::InvalidWaterDepth,
            Field::SectionBeam => SsmlpStatus::InvalidBeam,
            Field::SectionDraft => SsmlpStatus::InvalidDraft,
            Field::SectionArea => SsmlpStatus::InvalidArea,
            Field::MultipoleCount => SsmlpStatus::InvalidMultipoleCount,
            Field::MatrixEntry => SsmlpStatus::InvalidMatrix,
            Field::RightHandSide => SsmlpStatus::InvalidRightHandSide,
            Field::TransferPoint => SsmlpStatus::InvalidTransferPoint,
            Field::StationPosition => SsmlpStatus::InvalidStationPosition,
            Field::Volume => SsmlpStatus::InvalidVolume,
            Field::Length => SsmlpStatus::InvalidLength,
            Field::Count => SsmlpStatus::InvalidCount,
            Field::OffsetHeight => SsmlpStatus::InvalidOffsetHeight,
            Field::HalfBreadth => SsmlpStatus::InvalidHalfBreadth,
            Field::Perpendiculars => SsmlpStatus::InvalidPerpendiculars,
            Field::Draft => SsmlpStatus::InvalidDraftValue,
            Field::Mass => SsmlpStatus::InvalidMass,
            Field::CentreOfGravity => SsmlpStatus::InvalidCentreOfGravity,
            Field::Scenario => SsmlpStatus::InvalidScenario,
            Field::ContactPosition => SsmlpStatus::InvalidContactPosition,
            Field::ContactDepth => SsmlpStatus::InvalidContactDepth,
            Field::Friction => SsmlpStatus::InvalidFriction,
            Field::Heading => SsmlpStatus::InvalidHeading,
            Field::ReferencePoint => SsmlpStatus::InvalidReferencePoint,
            Field::GroundReaction => SsmlpStatus::InvalidGroundReaction,
            Field::WaveHeight => SsmlpStatus::InvalidWaveHeight,
            Field::WavePeriod => SsmlpStatus::InvalidWavePeriod,
            Field::PeakEnhancement => SsmlpStatus::InvalidPeakEnhancement,
            Field::WindSpeed => SsmlpStatus::InvalidWindSpeed,
            Field::SpectrumTable => SsmlpStatus::InvalidSpectrumTable,
            Field::Duration => SsmlpStatus::InvalidDuration,
            Field::RollDamping => SsmlpStatus::InvalidRollDamping,
            Field::ResponseAmplitude => SsmlpStatus::InvalidResponseAmplitude,
            Field::LoadAxis => SsmlpStatus::InvalidLoadAxis,
            Field::ReactionCentre => SsmlpStatus::InvalidReactionCentre,
            Field::SectionCoefficient => SsmlpStatus::InvalidSectionCoefficient,
            Field::BottomSlope => SsmlpStatus::InvalidBottomSlope,
            Field::ShearStrength => SsmlpStatus::InvalidShearStrength,
            Field::ContactArea => SsmlpStatus::InvalidContactArea,
            Field::BottomKind => SsmlpStatus::InvalidBottomKind,
            Field::SpectrumKind => SsmlpStatus::InvalidSpectrumKind,
            Field::StatisticKind => SsmlpStatus::InvalidStatisticKind,
            Field::StillWaterValue => SsmlpStatus::InvalidStillWaterValue,
            Field::DesignValue => SsmlpStatus::InvalidDesignValue,
            Field::Motion => SsmlpStatus::InvalidMotion,
            Field::MotionPoint => SsmlpStatus::InvalidMotionPoint,
        }
    }

    /// A static, NUL-terminated description naming the field and what is allowed.
    pub const fn message(self) -> &'static core::ffi::CStr {
        match self {
            SsmlpStatus::Ok => c"ok",
            SsmlpStatus::NullArgument => c"a required pointer argument is NULL",
            SsmlpStatus::InvalidArgument => c"invalid argument",
            SsmlpStatus::BufferTooSmall => c"output buffer too small (needed length in *out_len)",
            SsmlpStatus::VersionMismatch => c"ABI version or struct size mismatch",
            SsmlpStatus::Unsupported => {
                c"unsupported input (e.g. finite water depth: deep water only)"
            }
            SsmlpStatus::MisalignedArgument => {
                c"a pointer argument is not aligned for its type (see the header's alignment)"
            }
            SsmlpStatus::InvalidShearModulus => c"soil.shear_modulus_pa must be finite and > 0",
            SsmlpStatus::InvalidPoissonRatio => {
                c"soil.poisson_ratio must be finite, > -1 and < 0.5"
            }
            SsmlpStatus::InvalidSoilDensity => c"soil.density_kg_m3 must be finite and > 0",
            SsmlpStatus::InvalidHystereticDamping => {
                c"soil.hysteretic_damping must be finite, >= 0 and < 1"
            }
            SsmlpStatus::InvalidSoilKind => {
                c"soil_kind must be SSMLP_SOIL_CLAY, _SAND, _SOFT_ROCK or _HARD_ROCK"
            }
            SsmlpStatus::InvalidPatchLength => c"patch.length_m must be finite and > 0",
            SsmlpStatus::InvalidPatchBreadth => c"patch.breadth_m must be finite and > 0",
            SsmlpStatus::InvalidEmbedment => c"patch.embedment_m must be finite and >= 0",
            SsmlpStatus::InvalidPatchPosition => c"patch.x_m, y_m and z_m must be finite",
            SsmlpStatus::InvalidFrequency => {
                c"omega_rad_s must be finite and >= 0 (> 0 for hydrodynamics)"
            }
            SsmlpStatus::InvalidWaterDensity => c"env.water_density_kg_m3 must be finite and > 0",
            SsmlpStatus::InvalidGravity => c"env.gravity_m_s2 must be finite and > 0",
            SsmlpStatus::InvalidWaterDepth => {
                c"env.water_depth_m must be 0 (deep) or finite and > 0"
            }
            SsmlpStatus::InvalidBeam => c"shape.beam_m must be finite and >= 0",
            SsmlpStatus::InvalidDraft => c"shape.draft_m must be finite and >= 0",
            SsmlpStatus::InvalidArea => c"shape.area_m2 must be finite and >= 0",
            SsmlpStatus::InvalidMultipoleCount => {
                c"n_multipoles must be 0 (default) or 1..SSMLP_MAX_MULTIPOLES"
            }
            SsmlpStatus::InvalidMatrix => {
                c"matrix entries must be finite (diagnostics: index row*6+col)"
            }
            SsmlpStatus::InvalidRightHandSide => {
                c"right-hand-side entries must be finite (diagnostics: index)"
            }
            SsmlpStatus::InvalidTransferPoint => c"transfer point must be finite",
            SsmlpStatus::InvalidStationPosition => {
                c"x_m: station positions must be finite and strictly increasing (diagnostics: index)"
            }
            SsmlpStatus::InvalidVolume => c"volume_m3 must be finite and > 0",
            SsmlpStatus::InvalidLength => c"length_m must be finite and > 0",
            SsmlpStatus::InvalidCount => c"count or capacity out of range",
            SsmlpStatus::InvalidOffsetHeight => {
                c"hull z_m: offset heights must be finite and strictly increasing per station"
            }
            SsmlpStatus::InvalidHalfBreadth => c"hull y_m: offset half-breadths must be finite and >= 0",
            SsmlpStatus::InvalidPerpendiculars => c"hull x_ap_m/x_fp_m: finite, with x_fp_m > x_ap_m",
            SsmlpStatus::InvalidDraftValue => c"draft_m must be finite",
            SsmlpStatus::InvalidMass => c"mass_kg must be finite and > 0",
            SsmlpStatus::InvalidCentreOfGravity => c"kg_m and radii of gyration must be finite and > 0",
            SsmlpStatus::InvalidScenario => c"unknown grounding scenario or observation kind",
            SsmlpStatus::InvalidContactPosition => c"contact x_m must be finite and on the hull",
            SsmlpStatus::InvalidContactDepth => c"contact depth_m must be finite and > 0",
            SsmlpStatus::InvalidFriction => c"friction, slope and soil strength must be finite and >= 0",
            SsmlpStatus::InvalidHeading => c"heading_rad must be finite",
            SsmlpStatus::InvalidReferencePoint => c"reference_x_m must be finite",
            SsmlpStatus::InvalidGroundReaction => c"static_reaction_n must be finite and >= 0",
            SsmlpStatus::InvalidWaveHeight => c"hs_m must be finite and > 0",
            SsmlpStatus::InvalidWavePeriod => c"spectral period must be finite and > 0",
            SsmlpStatus::InvalidPeakEnhancement => c"JONSWAP gamma must be finite, 1 <= gamma <= 20",
            SsmlpStatus::InvalidWindSpeed => c"wind_speed_m_s must be finite and > 0",
            SsmlpStatus::InvalidSpectrumTable => c"tabulated spectrum: omega strictly increasing, density finite and >= 0",
            SsmlpStatus::InvalidDuration => c"duration_s must be finite and > 0",
            SsmlpStatus::InvalidRollDamping => c"roll damping: fraction of critical 0 <= zeta < 1, Ikeda inputs finite and >= 0",
            SsmlpStatus::InvalidResponseAmplitude => c"RAO values must be finite and >= 0",
            SsmlpStatus::InvalidLoadAxis => c"axis_z_m must be finite",
            SsmlpStatus::InvalidReactionCentre => {
                c"static_reaction_x_m must be finite and within the contact's length"
            }
            SsmlpStatus::InvalidSectionCoefficient => {
                c"every section coefficient handed in must be finite"
            }
            SsmlpStatus::InvalidBottomSlope => c"slope_rad must be finite",
            SsmlpStatus::InvalidShearStrength => c"undrained_shear_strength_pa must be finite and >= 0",
            SsmlpStatus::InvalidContactArea => c"contact_area_m2 must be finite and >= 0",
            SsmlpStatus::InvalidBottomKind => c"bottom must be one of the SSMLP_BOTTOM_* codes",
            SsmlpStatus::InvalidSpectrumKind => c"spectrum.kind must be one of the SSMLP_SPECTRUM_* codes",
            SsmlpStatus::InvalidStatisticKind => c"statistic_kind must be one of the SSMLP_STATISTIC_* codes",
            SsmlpStatus::InvalidStillWaterValue => c"still_water must be finite",
            SsmlpStatus::InvalidDesignValue => c"design must be finite and not 0",
            SsmlpStatus::InvalidMotion => c"every motion and contact force of a response handed in must be finite",
            SsmlpStatus::InvalidMotionPoint => c"the point x_m, y_m, z_m must be finite and near enough for a finite motion",
            SsmlpStatus::ReactionOutsideContact => {
                c"centre of ground reaction outside the contact: observations inconsistent with the scenario"
            }
            SsmlpStatus::NotAground => c"not aground: the ground reaction would be negative",
            SsmlpStatus::NoNeutralPoint => {
                c"no neutral loading point: the contact is at the centre of flotation"
            }
            SsmlpStatus::SectionUnresolved => {
                c"the section solver cannot resolve this section (too thin or folded)"
            }
            SsmlpStatus::Singular => {
                c"matrix singular to working precision (diagnostics: pivot column)"
            }
            SsmlpStatus::NoConvergence => c"iteration did not converge",
            SsmlpStatus::OutOfValidityRange => c"input outside the validity range of the method",
        }
    }

    /// Every status, in declaration order.
    pub fn all() -> &'static [SsmlpStatus] {
        &ALL
    }

    /// The C name of the status (`SSMLP_STATUS_…`), as in the header.
    pub const fn name(self) -> &'static core::ffi::CStr {
        match self {
            SsmlpStatus::Ok => c"SSMLP_STATUS_OK",
            SsmlpStatus::NullArgument => c"SSMLP_STATUS_NULL_ARGUMENT",
            SsmlpStatus::InvalidArgument => c"SSMLP_STATUS_INVALID_ARGUMENT",
            SsmlpStatus::BufferTooSmall => c"SSMLP_STATUS_BUFFER_TOO_SMALL",
            SsmlpStatus::VersionMismatch => c"SSMLP_STATUS_VERSION_MISMATCH",
            SsmlpStatus::Unsupported => c"SSMLP_STATUS_UNSUPPORTED",
            SsmlpStatus::MisalignedArgument => c"SSMLP_STATUS_MISALIGNED_ARGUMENT",
            SsmlpStatus::InvalidShearModulus => c"SSMLP_STATUS_INVALID_SHEAR_MODULUS",
            SsmlpStatus::InvalidPoissonRatio => c"SSMLP_STATUS_INVALID_POISSON_RATIO",
            SsmlpStatus::InvalidSoilDensity => c"SSMLP_STATUS_INVALID_SOIL_DENSITY",
            SsmlpStatus::InvalidHystereticDamping => c"SSMLP_STATUS_INVALID_HYSTERETIC_DAMPING",
            SsmlpStatus::InvalidSoilKind => c"SSMLP_STATUS_INVALID_SOIL_KIND",
            SsmlpStatus::InvalidPatchLength => c"SSMLP_STATUS_INVALID_PATCH_LENGTH",
            SsmlpStatus::InvalidPatchBreadth => c"SSMLP_STATUS_INVALID_PATCH_BREADTH",
            SsmlpStatus::InvalidEmbedment => c"SSMLP_STATUS_INVALID_EMBEDMENT",
            SsmlpStatus::InvalidPatchPosition => c"SSMLP_STATUS_INVALID_PATCH_POSITION",
            SsmlpStatus::InvalidFrequency => c"SSMLP_STATUS_INVALID_FREQUENCY",
            SsmlpStatus::InvalidWaterDensity => c"SSMLP_STATUS_INVALID_WATER_DENSITY",
            SsmlpStatus::InvalidGravity => c"SSMLP_STATUS_INVALID_GRAVITY",
            SsmlpStatus::InvalidWaterDepth => c"SSMLP_STATUS_INVALID_WATER_DEPTH",
            SsmlpStatus::InvalidBeam => c"SSMLP_STATUS_INVALID_BEAM",
            SsmlpStatus::InvalidDraft => c"SSMLP_STATUS_INVALID_DRAFT",
            SsmlpStatus::InvalidArea => c"SSMLP_STATUS_INVALID_AREA",
            SsmlpStatus::InvalidMultipoleCount => c"SSMLP_STATUS_INVALID_MULTIPOLE_COUNT",
            SsmlpStatus::InvalidMatrix => c"SSMLP_STATUS_INVALID_MATRIX",
            SsmlpStatus::InvalidRightHandSide => c"SSMLP_STATUS_INVALID_RIGHT_HAND_SIDE",
            SsmlpStatus::InvalidTransferPoint => c"SSMLP_STATUS_INVALID_TRANSFER_POINT",
            SsmlpStatus::InvalidStationPosition => c"SSMLP_STATUS_INVALID_STATION_POSITION",
            SsmlpStatus::InvalidVolume => c"SSMLP_STATUS_INVALID_VOLUME",
            SsmlpStatus::InvalidLength => c"SSMLP_STATUS_INVALID_LENGTH",
            SsmlpStatus::InvalidCount => c"SSMLP_STATUS_INVALID_COUNT",
            SsmlpStatus::InvalidOffsetHeight => c"SSMLP_STATUS_INVALID_OFFSET_HEIGHT",
            SsmlpStatus::InvalidHalfBreadth => c"SSMLP_STATUS_INVALID_HALF_BREADTH",
            SsmlpStatus::InvalidPerpendiculars => c"SSMLP_STATUS_INVALID_PERPENDICULARS",
            SsmlpStatus::InvalidDraftValue => c"SSMLP_STATUS_INVALID_DRAFT_VALUE",
            SsmlpStatus::InvalidMass => c"SSMLP_STATUS_INVALID_MASS",
            SsmlpStatus::InvalidCentreOfGravity => c"SSMLP_STATUS_INVALID_CENTRE_OF_GRAVITY",
            SsmlpStatus::InvalidScenario => c"SSMLP_STATUS_INVALID_SCENARIO",
            SsmlpStatus::InvalidContactPosition => c"SSMLP_STATUS_INVALID_CONTACT_POSITION",
            SsmlpStatus::InvalidContactDepth => c"SSMLP_STATUS_INVALID_CONTACT_DEPTH",
            SsmlpStatus::InvalidFriction => c"SSMLP_STATUS_INVALID_FRICTION",
            SsmlpStatus::InvalidHeading => c"SSMLP_STATUS_INVALID_HEADING",
            SsmlpStatus::InvalidReferencePoint => c"SSMLP_STATUS_INVALID_REFERENCE_POINT",
            SsmlpStatus::InvalidGroundReaction => c"SSMLP_STATUS_INVALID_GROUND_REACTION",
            SsmlpStatus::InvalidWaveHeight => c"SSMLP_STATUS_INVALID_WAVE_HEIGHT",
            SsmlpStatus::InvalidWavePeriod => c"SSMLP_STATUS_INVALID_WAVE_PERIOD",
            SsmlpStatus::InvalidPeakEnhancement => c"SSMLP_STATUS_INVALID_PEAK_ENHANCEMENT",
            SsmlpStatus::InvalidWindSpeed => c"SSMLP_STATUS_INVALID_WIND_SPEED",
            SsmlpStatus::InvalidSpectrumTable => c"SSMLP_STATUS_INVALID_SPECTRUM_TABLE",
            SsmlpStatus::InvalidDuration => c"SSMLP_STATUS_INVALID_DURATION",
            SsmlpStatus::InvalidRollDamping => c"SSMLP_STATUS_INVALID_ROLL_DAMPING",
            SsmlpStatus::InvalidResponseAmplitude => c"SSMLP_STATUS_INVALID_RESPONSE_AMPLITUDE",
            SsmlpStatus::InvalidLoadAxis => c"SSMLP_STATUS_INVALID_LOAD_AXIS",
            SsmlpStatus::InvalidReactionCentre => c"SSMLP_STATUS_INVALID_REACTION_CENTRE",
            SsmlpStatus::InvalidSectionCoefficient => c"SSMLP_STATUS_INVALID_SECTION_COEFFICIENT",
            SsmlpStatus::InvalidBottomSlope => c"SSMLP_STATUS_INVALID_BOTTOM_SLOPE",
            SsmlpStatus::InvalidShearStrength => c"SSMLP_STATUS_INVALID_SHEAR_STRENGTH",
            SsmlpStatus::InvalidContactArea => c"SSMLP_STATUS_INVALID_CONTACT_AREA",
            SsmlpStatus::InvalidBottomKind => c"SSMLP_STATUS_INVALID_BOTTOM_KIND",
            SsmlpStatus::InvalidSpectrumKind => c"SSMLP_STATUS_INVALID_SPECTRUM_KIND",
            SsmlpStatus::InvalidStatisticKind => c"SSMLP_STATUS_INVALID_STATISTIC_KIND",
            SsmlpStatus::InvalidStillWaterValue => c"SSMLP_STATUS_INVALID_STILL_WATER_VALUE",
            SsmlpStatus::InvalidDesignValue => c"SSMLP_STATUS_INVALID_DESIGN_VALUE",
            SsmlpStatus::InvalidMotion => c"SSMLP_STATUS_INVALID_MOTION",
            SsmlpStatus::InvalidMotionPoint => c"SSMLP_STATUS_INVALID_MOTION_POINT",
            SsmlpStatus::Singular => c"SSMLP_STATUS_SINGULAR",
            SsmlpStatus::NoConvergence => c"SSMLP_STATUS_NO_CONVERGENCE",
            SsmlpStatus::OutOfValidityRange => c"SSMLP_STATUS_OUT_OF_VALIDITY_RANGE",
            SsmlpStatus::ReactionOutsideContact => c"SSMLP_STATUS_REACTION_OUTSIDE_CONTACT",
            SsmlpStatus::NotAground => c"SSMLP_STATUS_NOT_AGROUND",
            SsmlpStatus::NoNeutralPoint => c"SSMLP_STATUS_NO_NEUTRAL_POINT",
            SsmlpStatus::SectionUnresolved => c"SSMLP_STATUS_SECTION_UNRESOLVED",
        }
    }

    /// The status with this code, if any (C hands us integers, never Rust enums).
    pub fn from_code(code: i32) -> Option<SsmlpStatus> {
        ALL.iter().copied().find(|s| *s as i32 == code)
    }
}

/// A static, NUL-terminated description of `status`; never NULL; unknown codes give
/// "unknown status".
#[no_mangle]
pub extern "C" fn ssmlp_status_str(status: i32) -> *const c_char {
    match SsmlpStatus::from_code(status) {
        Some(s) => s.message().as_ptr(),
        None => c"unknown status".as_ptr(),
    }
}

/// The C name of a status (`"SSMLP_STATUS_OK"`, …), static and never NULL; unknown codes
/// give "SSMLP_STATUS_UNKNOWN".
#[no_mangle]
pub extern "C" fn ssmlp_status_name(status: i32) -> *const c_char {
    match SsmlpStatus::from_code(status) {
        Some(s) => s.name().as_ptr(),
        None => c"SSMLP_STATUS_UNKNOWN".as_ptr(),
    }
}

/// The first argument whose own check fails, with its error: each struct argument is
/// checked on its own, in the order of the parameters (`(1-based position, check)`), so an
/// error raised while checking argument k names k, whatever its field.
pub(crate) fn first_invalid(
    checks: impl IntoIterator<Item = (u32, ssmlp_core::Result<()>)>,
) -> Option<(u32, Error)> {
    checks
        .into_iter()
        .find_map(|(k, r)| r.err().map(|e| (k, e)))
}
