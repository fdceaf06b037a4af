//! Errors: every bad input names its field, the index (station, patch, frequency…) and the
//! offending value (conventions.md §4). Nothing panics; callers get one of these instead.

/// The input field an [`Error::Invalid`] refers to. The C ABI gives each one its own status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// Soil shear modulus G, Pa: finite and > 0.
    SoilShearModulus,
    /// Soil Poisson ratio ν: −1 < ν < 0.5.
    SoilPoissonRatio,
    /// Soil density ρ, kg/m³: finite and > 0.
    SoilDensity,
    /// Soil hysteretic damping ratio β_s: finite, 0 ≤ β_s < 1.
    SoilHystereticDamping,
    /// Soil preset code: one of the four of the paper's Table 1.
    SoilKind,
    /// Contact-patch length along the ship, m: finite and > 0.
    PatchLength,
    /// Contact-patch breadth across the ship, m: finite and > 0.
    PatchBreadth,
    /// Embedment depth E, m: finite and ≥ 0.
    PatchEmbedment,
    /// Contact-patch centre position, m: finite.
    PatchPosition,
    /// Circular frequency ω, rad/s: finite and ≥ 0 (> 0 where the physics needs it).
    Frequency,
    /// Water density, kg/m³: finite and > 0.
    WaterDensity,
    /// Gravitational acceleration, m/s²: finite and > 0.
    Gravity,
    /// Water depth, m: 0 (deep) or finite and > 0.
    WaterDepth,
    /// Sectional waterline beam, m: finite and ≥ 0.
    SectionBeam,
    /// Sectional draft, m: finite and ≥ 0.
    SectionDraft,
    /// Sectional area, m²: finite and ≥ 0.
    SectionArea,
    /// Number of multipoles: 0 (default) or 1 ..= capacity.
    MultipoleCount,
    /// An entry of a matrix handed to the solver: finite.
    MatrixEntry,
    /// An entry of a right-hand side: finite.
    RightHandSide,
    /// A point (vertical position) for a coefficient transfer: finite.
    TransferPoint,
    /// A station position along the ship, m: finite and strictly increasing.
    StationPosition,
    /// A displaced volume, m³: finite and > 0.
    Volume,
    /// A length (of the ship, of a hull), m: finite and > 0.
    Length,
    /// A number of items (stations, right-hand sides…) or a buffer capacity.
    Count,
    /// An offset height, m: finite, strictly increasing within a station.
    OffsetHeight,
    /// An offset half-breadth, m: finite and ≥ 0.
    HalfBreadth,
    /// The perpendiculars: finite, forward after aft.
    Perpendiculars,
    /// A draft, m: finite.
    Draft,
    /// A mass, kg: finite and > 0 (or ≥ 0 where stated).
    Mass,
    /// A height of the centre of gravity or a radius of gyration, m: finite, > 0.
    CentreOfGravity,
    /// The grounding scenario or its observation kind.
    Scenario,
    /// A contact position, m: finite and on the hull.
    ContactPosition,
    /// A water depth at a contact point, m: finite and > 0.
    ContactDepth,
    /// A friction coefficient, slope or soil strength: finite and ≥ 0.
    Friction,
    /// A wave heading, rad: finite.
    Heading,
    /// The reference point's x, m: finite.
    ReferencePoint,
    /// A static ground reaction, N: finite and ≥ 0.
    GroundReaction,
    /// A significant wave height, m: finite and > 0.
    WaveHeight,
    /// A spectral period (Tp, Tz, T1), s: finite and > 0.
    WavePeriod,
    /// The JONSWAP peak enhancement γ: finite, 1 ≤ γ ≤ 20.
    PeakEnhancement,
    /// A wind speed at 19.5 m, m/s: finite and > 0.
    WindSpeed,
    /// A tabulated spectrum: frequencies strictly increasing and ≥ 0, densities finite and ≥ 0.
    SpectrumTable,
    /// A storm duration, s: finite and > 0.
    Duration,
    /// A viscous roll damping (fraction of critical, 0 ≤ ζ < 1, or the Ikeda inputs): finite.
    RollDamping,
    /// A response amplitude operator value: finite and ≥ 0.
    ResponseAmplitude,
    /// The height of the load axis above the baseline, m: finite.
    LoadAxis,
    /// The centre of a contact's static reaction along the ship, m: finite and within the
    /// contact's length.
    ReactionCentre,
    /// A 2-D section coefficient handed in (added mass, damping, their diagnostics): finite.
    SectionCoefficient,
    /// A bottom slope, rad: finite.
    BottomSlope,
    /// An undrained shear strength of the bottom, Pa: finite and ≥ 0.
    ShearStrength,
    /// A contact area, m²: finite and ≥ 0.
    ContactArea,
    /// A bottom type code: one of `SSMLP_BOTTOM_*`.
    BottomKind,
    /// A spectrum kind code: one of `SSMLP_SPECTRUM_*`.
    SpectrumKind,
    /// A statistic code: one of `SSMLP_STATISTIC_*`.
    StatisticKind,
    /// A still-water value of a response (a load) for a total: finite.
    StillWaterValue,
    /// A design value a total is compared with: finite and not 0.
    DesignValue,
    /// A motion amplitude, contact force or rcond handed in (a response): finite.
    Motion,
    /// A point whose motion is asked for, m: finite, near enough for its motion to be finite.
    MotionPoint,
    /// The section method of the wave stage: one of `SSMLP_SECTIONS_*`, Lewis only in deep
    /// water, close-fit only with its workspace.
    SectionMethod,
    /// The smallest keel gap of the wave stage, m: finite and ≥ 0.
    MinGap,
    /// An entry of the extra damping matrix of a condition: finite.
    ExtraDamping,
    /// An entry of the extra stiffness matrix of a condition: finite.
    ExtraStiffness,
}

impl Field {
    /// The field's name as a user sees it (`struct.field`), for messages.
    pub const fn name(self) -> &'static str {
        match self {
            Field::SoilShearModulus => "soil.shear_modulus_pa",
            Field::SoilPoissonRatio => "soil.poisson_ratio",
            Field::SoilDensity => "soil.density_kg_m3",
            Field::SoilHystereticDamping => "soil.hysteretic_damping",
            Field::SoilKind => "soil_kind",
            Field::PatchLength => "patch.length_m",
            Field::PatchBreadth => "patch.breadth_m",
            Field::PatchEmbedment => "patch.embedment_m",
            Field::PatchPosition => "patch.x_m/y_m/z_m",
            Field::Frequency => "omega_rad_s",
            Field::WaterDensity => "env.water_density_kg_m3",
            Field::Gravity => "env.gravity_m_s2",
            Field::WaterDepth => "env.water_depth_m",
            Field::SectionBeam => "shape.beam_m",
            Field::SectionDraft => "shape.draft_m",
            Field::SectionArea => "shape.area_m2",
            Field::MultipoleCount => "n_multipoles",
            Field::MatrixEntry => "matrix entry",
            Field::RightHandSide => "right-hand side",
            Field::TransferPoint => "transfer point",
            Field::StationPosition => "x_m (station position)",
            Field::Volume => "volume_m3",
            Field::Length => "length_m",
            Field::Count => "count",
            Field::OffsetHeight => "z_m (offset height)",
            Field::HalfBreadth => "y_m (offset half-breadth)",
            Field::Perpendiculars => "x_ap_m/x_fp_m",
            Field::Draft => "draft_m",
            Field::Mass => "mass_kg",
            Field::CentreOfGravity => "kg_m/radius_m",
            Field::Scenario => "scenario",
            Field::ContactPosition => "contact x_m",
            Field::ContactDepth => "contact depth_m",
            Field::Friction => "friction/slope/strength",
            Field::Heading => "heading_rad",
            Field::ReferencePoint => "reference_x_m",
            Field::GroundReaction => "static_reaction_n",
            Field::WaveHeight => "sea.hs_m",
            Field::WavePeriod => "sea.period_s",
            Field::PeakEnhancement => "sea.gamma",
            Field::WindSpeed => "sea.wind_speed_m_s",
            Field::SpectrumTable => "sea.table",
            Field::Duration => "duration_s",
            Field::RollDamping => "roll_damping",
            Field::ResponseAmplitude => "rao",
            Field::LoadAxis => "axis_z_m",
            Field::ReactionCentre => "static_reaction_x_m",
            Field::SectionCoefficient => "input (section coefficients)",
            Field::BottomSlope => "slope_rad",
            Field::ShearStrength => "undrained_shear_strength_pa",
            Field::ContactArea => "contact_area_m2",
            Field::BottomKind => "bottom",
            Field::SpectrumKind => "spectrum.kind",
            Field::StatisticKind => "statistic_kind",
            Field::StillWaterValue => "still_water",
            Field::DesignValue => "design",
            Field::Motion => "resp (motions and contact forces)",
            Field::MotionPoint => "x_m/y_m/z_m (point)",
            Field::SectionMethod => "sections",
            Field::MinGap => "min_gap_m",
            Field::ExtraDamping => "extra_damping",
            Field::ExtraStiffness => "extra_stiffness",
        }
    }
}

/// What went wrong. `index` is the position of the offending item where the input is an
/// array (a matrix entry `row * 6 + col`, a station…), else 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Error {
    /// An input is outside its allowed range, or not finite.
    Invalid {
        /// Which input.
        field: Field,
        /// Index within an array input, else 0.
        index: u32,
        /// The offending value.
        value: f64,
    },
    /// The linear system is singular to working precision; `column` is the pivot column.
    Singular {
        /// Zero-based pivot column at which elimination broke down.
        column: u32,
        /// Magnitude of the best pivot found, relative to the matrix norm.
        relative_pivot: f64,
    },
    /// A numerical method did not converge or broke down (e.g. a least-squares Gram matrix
    /// that lost positive definiteness); `index` says where (a column, an iteration…).
    NoConvergence {
        /// Where it failed.
        index: u32,
    },
    /// The section solver cannot resolve this section: a shape outside its range (a Lewis
    /// form far too thin, a contour the panels cannot follow) whose solution breaks the energy
    /// balance. `residual`: the energy residual it came out with.
    SectionUnresolved {
        /// The relative energy residual of the failed solution.
        residual: f64,
    },
    /// The centre of ground reaction lies outside the contact (statics.md §2.1: the
    /// observations are not consistent with the scenario).
    ReactionOutsideContact {
        /// Centre of the reaction, m.
        x: f64,
        /// Aft end of the contact, m.
        start: f64,
        /// Forward end of the contact, m.
        end: f64,
    },
    /// Not aground: the reaction for these observations is not positive (N).
    NotAground {
        /// The reaction W − ρg∇ that came out, N.
        reaction: f64,
    },
    /// The inputs are finite but so extreme that the result is not (overflow): refused rather
    /// than returning infinities or NaN. `field` names the input judged responsible.
    OutOfRange {
        /// The input judged responsible.
        field: Field,
        /// Its value.
        value: f64,
    },
    /// The requested functionality is not implemented for this input (e.g. finite depth).
    Unsupported {
        /// Which input asked for it.
        field: Field,
        /// The offending value.
        value: f64,
    },
}

impl Error {
    /// Shorthand for an [`Error::Invalid`] at index 0.
    pub const fn invalid(field: Field, value: f64) -> Self {
        Error::Invalid {
            field,
            index: 0,
            value,
        }
    }

    /// The same error, an [`Error::Invalid`] now pointing at item `i` of an array input
    /// (a station, a frequency…); other errors unchanged.
    pub fn at_index(self, i: usize) -> Self {
        match self {
            Error::Invalid { field, value, .. } => Error::Invalid {
                field,
                index: i as u32,
                value,
            },
            other => other,
        }
    }

    /// The same error with its index moved on by `by` (an element of the `k`-th block of an
    /// array of blocks: `by` = k × the block length).
    pub fn at_index_offset(self, by: u32) -> Self {
        match self {
            Error::Invalid {
                field,
                index,
                value,
            } => Error::Invalid {
                field,
                index: index.saturating_add(by),
                value,
            },
            other => other,
        }
    }
}

/// Result type of the core.
pub type Result<T> = core::result::Result<T, Error>;

/// `Ok(v)` if `v` is finite and `v > 0`, else the error for `field`.
pub fn positive(field: Field, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::invalid(field, v))
    }
}

/// `Ok(v)` if `v` is finite and `v >= 0`, else the error for `field`.
pub fn non_negative(field: Field, v: f64) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::invalid(field, v))
    }
}

/// `Ok(())` when every value is finite, else [`Error::OutOfRange`] naming `field` and `value`.
pub fn all_finite(values: impl IntoIterator<Item = f64>, field: Field, value: f64) -> Result<()> {
    if values.into_iter().all(f64::is_finite) {
        Ok(())
    } else {
        Err(Error::OutOfRange { field, value })
    }
}

/// `Ok(v)` if `v` is finite, else the error for `field`.
pub fn finite(field: Field, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::invalid(field, v))
    }
}
