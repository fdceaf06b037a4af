//! The ship in regular waves: zero-speed strip-theory assembly about a reference point R,
//! wave excitation at any heading, and the 6×6 complex motion solve (hydrodynamics.md §4–5).
//!
//! Axes (hydrodynamics.md §0): x forward, y to port, z up, origin at R on the still waterline above
//! `reference_x_m`. Every integral along the hull uses the one rule the statics use, the
//! trapezoidal rule over the hull's stations, so the restoring matrix and the static
//! equilibrium it linearises are consistent.
//!
//! Equation of motion (hydrodynamics.md §4): `[−ω²(M + A) + iω B + C + Kd] x = F`, with Kd the soil
//! impedance of every contact patch moved to R by `Tᵀ K T` (kinematics.rs).
//!
//! Reuse: [`hydrodynamics_sweep`] prepares each section once for a whole
//! frequency × heading grid (and [`hydrodynamics_sweep_recorded`] keeps the per-station strips
//! for the sectional loads), and [`solve_with`] reuses one frequency's hydrodynamics across
//! soils, embedments and static reactions. Viscous roll damping is a fraction of critical
//! ([`Condition::roll_damping_fraction`]). The sectional loads are in [`crate::wave_loads`],
//! the irregular-sea statistics in [`crate::spectra`].

use crate::conventions::Vec3;
use crate::environment::Environment;
use crate::error::{all_finite, finite, positive, Error, Field, Result};
use crate::hull::Hull;
use crate::kinematics::{impedance_about, point_motion};
use crate::linalg::{check_solution, mat6_mul_vec, Lu6, Mat6, Vec6, C64, MAT6_ZERO, VEC6_ZERO};
use crate::section::transfer_roll;
use crate::soil::{impedance, ContactPatch, Soil};
use crate::strips::Strip;
pub use crate::strips::{LewisWorkspace, Seabed, SectionMethod, Workspace};
use crate::surge::{soding_added_mass, FittedStations, PressureRule, Station, Stations};

/// Most contact patches of one grounding (two pinnacles).
pub const MAX_CONTACTS: usize = 2;

/// The ship as a rigid body: mass, centre of gravity and radii of gyration about G.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Longitudinal centre of gravity, m, in the hull's x datum.
    pub cog_x_m: f64,
    /// Vertical centre of gravity above the baseline (KG), m.
    pub cog_z_m: f64,
    /// Roll radius of gyration about G, m.
    pub gyradius_roll_m: f64,
    /// Pitch radius of gyration about G, m.
    pub gyradius_pitch_m: f64,
    /// Yaw radius of gyration about G, m.
    pub gyradius_yaw_m: f64,
}

impl RigidBody {
    /// The rigid body of a loading: its total mass, LCG, KG and radii of gyration.
    pub fn from_loading(hull: &Hull, loading: &crate::loading::Loading) -> Result<RigidBody> {
        loading.validate(hull)?;
        let [roll, pitch, yaw] = loading.gyradius;
        Ok(RigidBody {
            mass_kg: loading.total_mass(hull),
            cog_x_m: loading.lcg(hull),
            cog_z_m: loading.kg,
            gyradius_roll_m: roll,
            gyradius_pitch_m: pitch,
            gyradius_yaw_m: yaw,
        })
    }
}

/// One contact with the ground: the soil, its patch (position in hull coordinates: x in the
/// hull's datum, y to port, z above the baseline, at the centre of the contact base) and the
/// static ground reaction it carries, with the centre where that reaction acts (the soil's
/// impedance acts at the patch centre; the still-water reaction at its own centre, which
/// for a shelf is where the equilibrium put it, docs/statics.md §2.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// The soil under the patch.
    pub soil: Soil,
    /// The patch; `position` in hull coordinates.
    pub patch: ContactPatch,
    /// Static ground reaction carried by this patch, N (upward on the ship, ≥ 0).
    pub static_reaction_n: f64,
    /// Centre of the static reaction along the ship (hull datum), m: within the patch's
    /// length; the patch spreads the reaction as the shelf rule does
    /// ([`crate::statics::distribution::Distribution::shelf`]).
    pub static_reaction_x_m: f64,
}

impl Contact {
    /// The patch's extent along the ship (hull datum), m: aft and forward ends.
    pub fn span(&self) -> (f64, f64) {
        let half = 0.5 * self.patch.length_m;
        (self.patch.position.x - half, self.patch.position.x + half)
    }

    /// The static reaction as the loads spread it along the patch (the shelf rule with
    /// the reaction's centre; a point when the patch has no length).
    pub fn static_distribution(&self) -> crate::statics::distribution::Distribution {
        let (lo, hi) = self.span();
        let (r, x) = (self.static_reaction_n, self.static_reaction_x_m);
        if hi > lo {
            crate::statics::distribution::Distribution::shelf(lo, hi, r, x)
        } else {
            crate::statics::distribution::Distribution::point(x, r)
        }
    }

    /// The contacts of a grounded equilibrium on `soil` (statics.md §2): one patch over the
    /// contact (pinnacle, shelf, penetrable shelf) carrying the whole reaction; for two
    /// pinnacles, one patch at each carrying its lever-rule share, each taken as square
    /// (length = the contact breadth: the paper gives a pinnacle no length). Returns the
    /// contacts and how many are filled.
    pub fn from_equilibrium(
        eq: &crate::statics::grounding::Equilibrium,
        soil: Soil,
    ) -> ([Contact; MAX_CONTACTS], usize) {
        let patch = |length_m: f64, x: f64| ContactPatch {
            length_m,
            breadth_m: eq.patch_breadth,
            embedment_m: eq.patch_embedment,
            position: Vec3 {
                x,
                y: 0.0,
                z: eq.patch_z,
            },
        };
        let [(x1, r1), (x2, r2)] = eq.distribution.points;
        if x2 > x1 && r1 > 0.0 && r2 > 0.0 {
            let one = |x: f64, r: f64| Contact {
                soil,
                patch: patch(eq.patch_breadth, x),
                static_reaction_n: r,
                static_reaction_x_m: x,
            };
            return ([one(x1, r1), one(x2, r2)], 2);
        }
        let c = Contact {
            soil,
            patch: patch(eq.patch_length, eq.patch_x),
            static_reaction_n: eq.reaction,
            static_reaction_x_m: eq.reaction_x,
        };
        ([c, c], 1)
    }
}

/// One loading condition of the ship in waves.
#[derive(Debug, Clone, Copy)]
pub struct Condition<'a> {
    /// The water.
    pub env: Environment,
    /// The hull.
    pub hull: &'a Hull,
    /// Draft at the aft perpendicular, m (grounded or floating).
    pub draft_aft_m: f64,
    /// Draft at the forward perpendicular, m.
    pub draft_fwd_m: f64,
    /// The ship's mass and inertia.
    pub body: RigidBody,
    /// The contacts (empty: free floating).
    pub contacts: &'a [Contact],
    /// x of the reference point R in the hull's datum, m; R lies on the waterline there.
    pub reference_x_m: f64,
    /// Height of R above the waterline there, m (0: on the waterline, the paper's choice;
    /// `KG − draft` puts R at the centre of gravity of an upright ship).
    pub reference_height_m: f64,
    /// Multipoles per section (0: the default).
    pub multipoles: u32,
    /// Linearised viscous roll damping as a fraction ζ of critical (0: off,
    /// the default, 0 ≤ ζ < 1): `B44_v = 2ζ √((M44 + A44(ω)) C44)` about R, with C44 the
    /// hydrostatic plus the soil's real roll stiffness at ω.
    pub roll_damping_fraction: f64,
    /// How the 2-D sections are solved.
    pub sections: SectionMethod,
    /// The sea bed under the ship beyond `env.water_depth_m`: a shelf, the smallest keel gap.
    pub seabed: Seabed,
}

/// Frequency-dependent hydrodynamic matrices and exciting force about R, per unit wave
/// amplitude (N/m, N·m/m). `repr(C)`: the C ABI passes arrays of it in place.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hydrodynamics {
    /// Added mass, kg, kg·m, kg·m².
    pub added_mass: [[f64; 6]; 6],
    /// Radiation damping.
    pub damping: [[f64; 6]; 6],
    /// Froude–Krylov plus diffraction exciting force and moment.
    pub exciting: Vec6,
}

/// Motions and contact forces at one frequency and heading, per unit wave amplitude.
/// `repr(C)`: the C ABI passes arrays of it in place.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// Complex motion amplitudes at R (m/m, rad/m), modes 1–6.
    pub motion: Vec6,
    /// Dynamic force and moment of each contact on the ship, about the centre of its base,
    /// ship axes (N/m, N·m/m): `−Kd x_patch`.
    pub contact_force: [Vec6; MAX_CONTACTS],
    /// Number of contacts filled.
    pub n_contacts: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// Reciprocal condition number of the 6×6 system (1-norm).
    pub rcond: f64,
}

impl Response {
    /// The motion of the point at hull coordinates (x, y, z above baseline) of `cond`.
    pub fn motion_at(&self, cond: &Condition, x_m: f64, y_m: f64, z_m: f64) -> Vec6 {
        point_motion(&self.motion, relative_to_r(cond, x_m, y_m, z_m))
    }
}

/// Height of the waterline at R above the baseline.
pub(crate) fn reference_z(cond: &Condition) -> f64 {
    cond.hull
        .waterline_at(cond.reference_x_m, cond.draft_aft_m, cond.draft_fwd_m)
        + cond.reference_height_m
}

/// A hull-coordinate point relative to R (ship axes).
pub(crate) fn relative_to_r(cond: &Condition, x_m: f64, y_m: f64, z_m: f64) -> Vec3 {
    Vec3 {
        x: x_m - cond.reference_x_m,
        y: y_m,
        z: z_m - reference_z(cond),
    }
}

/// Check every input of a condition, naming the field.
pub fn validate(cond: &Condition) -> Result<()> {
    cond.env.validate()?;
    cond.hull.validate()?;
    finite(Field::Draft, cond.draft_aft_m)?;
    finite(Field::Draft, cond.draft_fwd_m)?;
    finite(Field::ReferencePoint, cond.reference_x_m)?;
    finite(Field::ReferencePoint, cond.reference_height_m)?;
    let b = &cond.body;
    positive(Field::Mass, b.mass_kg)?;
    finite(Field::CentreOfGravity, b.cog_x_m)?;
    finite(Field::CentreOfGravity, b.cog_z_m)?;
    positive(Field::CentreOfGravity, b.gyradius_roll_m)?;
    positive(Field::CentreOfGravity, b.gyradius_pitch_m)?;
    positive(Field::CentreOfGravity, b.gyradius_yaw_m)?;
    let z = cond.roll_damping_fraction;
    if !(z.is_finite() && (0.0..1.0).contains(&z)) {
        return Err(Error::invalid(Field::RollDamping, z));
    }
    cond.seabed.validate()?;
    // The Lewis forms and their multipoles are a deep-water solution (hydrodynamics.md §2).
    if cond.sections == SectionMethod::Lewis && !cond.env.is_deep() {
        return Err(Error::invalid(Field::SectionMethod, cond.env.water_depth_m));
    }
    if cond.contacts.len() > MAX_CONTACTS {
        return Err(Error::invalid(Field::Count, cond.contacts.len() as f64));
    }
    for c in cond.contacts {
        c.soil.validate()?;
        c.patch.validate()?;
        let r = finite(Field::GroundReaction, c.static_reaction_n)?;
        if r < 0.0 {
            return Err(Error::invalid(Field::GroundReaction, r));
        }
        on_hull(cond.hull, &c.patch)?;
        let (lo, hi) = c.span();
        let x = c.static_reaction_x_m;
        let slack = 1e-9 * (1.0 + cond.hull.lpp());
        if !(x >= lo - slack && x <= hi + slack) {
            return Err(Error::invalid(Field::ReactionCentre, x));
        }
    }
    Ok(())
}

/// A contact patch on the hull: its centre between the end stations, within the hull's
/// breadth and between the keel and the deck; no wider than the hull, embedded no deeper
/// than the hull is deep (a slack of 1e-9 of the hull's size for round-off).
///
/// This runs for every motion solve, so the station nearest the patch is tried first: its
/// breadth is at most the hull's and its keel at least the hull's lowest, so a patch that
/// fits it fits the hull, and only a patch that does not is measured against the whole
/// hull (which gives the error).
fn on_hull(hull: &Hull, p: &crate::soil::ContactPatch) -> Result<()> {
    let xs = hull.stations();
    let (x0, x1) = (
        xs.first().copied().unwrap_or(0.0),
        xs.last().copied().unwrap_or(0.0),
    );
    let slack = 1e-9 * (1.0 + hull.lpp().abs() + hull.depth);
    let c = p.position;
    if !(c.x >= x0 - slack && c.x <= x1 + slack) {
        return Err(Error::invalid(Field::PatchPosition, c.x));
    }
    let within = |half: f64, keel: f64| -> Result<()> {
        if c.y.is_nan() || c.y.abs() > half + slack {
            return Err(Error::invalid(Field::PatchPosition, c.y));
        }
        if !(c.z >= keel - slack && c.z <= hull.depth + slack) {
            return Err(Error::invalid(Field::PatchPosition, c.z));
        }
        if p.breadth_m > 2.0 * half + slack {
            return Err(Error::invalid(Field::PatchBreadth, p.breadth_m));
        }
        if p.embedment_m > hull.depth + slack {
            return Err(Error::invalid(Field::PatchEmbedment, p.embedment_m));
        }
        Ok(())
    };
    let nearest = xs
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 - c.x).abs().total_cmp(&(b.1 - c.x).abs()))
        .map_or(0, |(i, _)| i);
    let (half_there, keel_there) = station_extent(hull, nearest);
    if within(half_there, keel_there).is_ok() {
        return Ok(());
    }
    let keel = (0..xs.len())
        .map(|i| station_extent(hull, i).1)
        .fold(f64::INFINITY, f64::min);
    within(0.5 * hull.max_breadth(), keel)
}

/// Station `i`'s widest half-breadth and its keel height (lowest offset), m.
fn station_extent(hull: &Hull, i: usize) -> (f64, f64) {
    let k = hull.n_points.get(i).copied().unwrap_or(0) as usize;
    let half = hull
        .y
        .get(i)
        .map_or(0.0, |y| y.iter().take(k).fold(0.0f64, |a, v| a.max(*v)));
    let keel = hull.z.get(i).map_or(f64::INFINITY, |z| z[0]);
    (half, keel)
}

/// Rigid-body mass matrix about R (hydrodynamics.md §4, "Mass matrix").
pub fn mass_matrix(cond: &Condition) -> [[f64; 6]; 6] {
    let b = &cond.body;
    let m = b.mass_kg;
    let g = relative_to_r(cond, b.cog_x_m, 0.0, b.cog_z_m);
    let mut mm = [[0.0; 6]; 6];
    mm[0][0] = m;
    mm[1][1] = m;
    mm[2][2] = m;
    // Parallel-axis terms: Ixx(R) = m(kxx² + z_G²), Iyy(R) = m(kyy² + x_G² + z_G²),
    // Izz(R) = m(kzz² + x_G²), Ixz(R) = m x_G z_G (principal axes at G).
    mm[3][3] = m * (b.gyradius_roll_m * b.gyradius_roll_m + g.z * g.z);
    mm[4][4] = m * (b.gyradius_pitch_m * b.gyradius_pitch_m + g.x * g.x + g.z * g.z);
    mm[5][5] = m * (b.gyradius_yaw_m * b.gyradius_yaw_m + g.x * g.x);
    let pairs = [
        (0, 4, m * g.z),        // M15 = m z_G
        (1, 3, -m * g.z),       // M24 = −m z_G
        (1, 5, m * g.x),        // M26 = m x_G
        (2, 4, -m * g.x),       // M35 = −m x_G
        (3, 5, -m * g.x * g.z), // M46 = −Ixz(R)
    ];
    for (i, j, v) in pairs {
        mm[i][j] = v;
        mm[j][i] = v;
    }
    mm
}

/// Per-station section of the condition, x relative to R, and its waterline height relative
/// to R (non-zero with trim).
pub(crate) fn station(cond: &Condition, i: usize) -> (f64, f64, crate::hull::SectionCut) {
    let h = cond.hull;
    let x = h.x.get(i).copied().unwrap_or(h.x_ap);
    let zw = h.waterline_at(x, cond.draft_aft_m, cond.draft_fwd_m);
    let cut = h.section(i, zw);
    (x - cond.reference_x_m, zw - reference_z(cond), cut)
}

/// The end (exclusive) of the run of consecutive stations from `i` with the same section in
/// the same depth as station `i`: they share their 2-D coefficients, potentials and forces.
fn run_end(cond: &Condition, i: usize) -> usize {
    let n = cond.hull.stations().len();
    let cut = station(cond, i).2;
    let depth = crate::strips::station_depth(cond, i);
    let mut end = i + 1;
    while end < n && station(cond, end).2 == cut && crate::strips::station_depth(cond, end) == depth
    {
        end += 1;
    }
    end
}

/// Trapezoidal weights of the stations: `∫ f dx ≈ Σ w_i f_i`.
pub(crate) fn trapezoid_weight(hull: &Hull, i: usize) -> f64 {
    let x = hull.stations();
    let at = |j: usize| x.get(j).copied();
    let left = match (i.checked_sub(1).and_then(at), at(i)) {
        (Some(a), Some(b)) => b - a,
        _ => 0.0,
    };
    let right = match (at(i), at(i + 1)) {
        (Some(a), Some(b)) => b - a,
        _ => 0.0,
    };
    0.5 * (left + right)
}

/// Integrals over the stations of a condition (trapezoidal, x and z relative to R): the
/// waterplane and its moments, the displaced volume and its moments. One source for the
/// restoring matrix, the surge terms of the sweep and the sectional loads.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct HullIntegrals {
    /// ∫ b dx (waterplane area).
    pub waterplane: f64,
    /// ∫ x b dx.
    pub waterplane_x: f64,
    /// ∫ x² b dx.
    pub waterplane_xx: f64,
    /// ∫ b³/12 dx.
    pub transverse: f64,
    /// ∫ A dx (displaced volume).
    pub volume: f64,
    /// ∫ x A dx.
    pub volume_x: f64,
    /// ∫ z_c A dx, z_c the section centroid's height relative to R.
    pub volume_z: f64,
}

impl HullIntegrals {
    /// Height of the centre of buoyancy relative to R (0 with no volume).
    pub fn z_bar(&self) -> f64 {
        if self.volume > 0.0 {
            self.volume_z / self.volume
        } else {
            0.0
        }
    }
}

/// [`HullIntegrals`] of `cond`.
pub(crate) fn hull_integrals(cond: &Condition) -> HullIntegrals {
    let mut h = HullIntegrals::default();
    let z_r = reference_z(cond);
    for i in 0..cond.hull.stations().len() {
        let (x, _, cut) = station(cond, i);
        let w = trapezoid_weight(cond.hull, i);
        let b = cut.beam;
        h.waterplane += w * b;
        h.waterplane_x += w * x * b;
        h.waterplane_xx += w * x * x * b;
        h.transverse += w * b * b * b / 12.0;
        h.volume += w * cut.area;
        h.volume_x += w * x * cut.area;
        h.volume_z += w * (cut.z_centroid - z_r) * cut.area;
    }
    h
}

/// The largest ξ = ω²B/2g of a frequency grid on this hull: the range each section's solver
/// is prepared for.
pub(crate) fn xi_max(cond: &Condition, omegas: &[f64]) -> f64 {
    let omega_max = omegas.iter().copied().fold(0.0, f64::max);
    omega_max * omega_max * max_beam(cond) / (2.0 * cond.env.gravity_m_s2)
}

/// Hydrostatic and gravity restoring about R (hydrodynamics.md §4), including the static ground
/// reactions (the R_g z_g lost-buoyancy terms).
pub fn restoring(cond: &Condition) -> Result<[[f64; 6]; 6]> {
    validate(cond)?;
    let env = &cond.env;
    let rho_g = env.water_density_kg_m3 * env.gravity_m_s2;
    let HullIntegrals {
        waterplane: s0,
        waterplane_x: s1,
        waterplane_xx: s2,
        transverse: s3,
        volume_x: vol_x,
        volume_z: vol_z,
        ..
    } = hull_integrals(cond);
    let weight = cond.body.mass_kg * env.gravity_m_s2;
    let g = relative_to_r(cond, cond.body.cog_x_m, 0.0, cond.body.cog_z_m);
    let (mut rz, mut rx, mut ry) = (0.0, 0.0, 0.0);
    for c in cond.contacts {
        let p = relative_to_r(
            cond,
            c.patch.position.x,
            c.patch.position.y,
            c.patch.position.z,
        );
        rz += c.static_reaction_n * p.z;
        rx += c.static_reaction_n * (c.static_reaction_x_m - cond.reference_x_m);
        ry += c.static_reaction_n * p.y;
    }
    let mut k = [[0.0; 6]; 6];
    k[2][2] = rho_g * s0; // C33 = ρg∫b dx
    k[2][4] = -rho_g * s1; // C35 = −ρg∫x b dx
    k[4][2] = k[2][4];
    // C44, C55 = ρg[∫(b³/12 or x²b) dx + ∇z_B] − W z_G + Σ R_g z_g
    k[3][3] = rho_g * (s3 + vol_z) - weight * g.z + rz;
    k[4][4] = rho_g * (s2 + vol_z) - weight * g.z + rz;
    // C46 = −ρg∇x_B + W x_G − Σ R_g x_g (zero in static equilibrium about R)
    k[3][5] = -rho_g * vol_x + weight * g.x - rx;
    // C56 = −Σ R_g y_g: an off-centre static reaction's lever changes when the ship yaws
    // (ΔM_y = θ3 y R; buoyancy and weight act on the centre plane).
    k[4][5] = -ry;
    all_finite(k.iter().flatten().copied(), Field::Draft, cond.draft_aft_m)?;
    Ok(k)
}

/// The stations of a condition for the surge integrals (x relative to R).
struct SurgeStations<'c, 'a> {
    cond: &'c Condition<'a>,
}

impl Stations for SurgeStations<'_, '_> {
    fn len(&self) -> usize {
        self.cond.hull.stations().len()
    }
    fn station(&self, i: usize) -> Station {
        let (x, _, cut) = station(self.cond, i);
        Station {
            x_m: x,
            shape: cut.shape(),
        }
    }
}

/// Strip integrals of added mass and damping and the exciting force about R at `omega_rad_s`
/// and heading `heading_rad` (hydrodynamics.md §4, §5; surge §3 fallback and §5.3). The same code
/// path as [`hydrodynamics_sweep`] with one frequency and one heading.
pub fn hydrodynamics(
    cond: &Condition,
    omega_rad_s: f64,
    heading_rad: f64,
    ws: &mut Workspace,
) -> Result<Hydrodynamics> {
    let mut out = [Hydrodynamics::ZERO];
    hydrodynamics_sweep(cond, &[omega_rad_s], &[heading_rad], ws, &mut out)?;
    let [h] = out;
    Ok(h)
}

impl Hydrodynamics {
    /// All zero.
    pub const ZERO: Hydrodynamics = Hydrodynamics {
        added_mass: [[0.0; 6]; 6],
        damping: [[0.0; 6]; 6],
        exciting: VEC6_ZERO,
    };
}

/// The infinite-frequency added mass about R (docs/time-domain.md §2): the strip integrals
/// of hydrodynamics.md §4 over each station's infinite-frequency section (close-fit, φ = 0 on the
/// free surface) and Söding's surge added mass at z̄, as [`hydrodynamics_sweep`] assembles
/// them at a frequency. `strips`: filled per station with the coefficients it used (roll
/// about the level of R, damping zero; stations without a section zero), for the sectional
/// loads; its length must be the number of stations.
pub fn infinite_frequency_added_mass(
    cond: &Condition,
    ws: &mut Workspace,
    strips: &mut [StripRecord],
) -> Result<[[f64; 6]; 6]> {
    validate(cond)?;
    let n = cond.hull.stations().len();
    if strips.len() != n {
        return Err(Error::invalid(Field::Count, strips.len() as f64));
    }
    let rule = PressureRule::new();
    let mut h = Hydrodynamics::ZERO;
    let mut i = 0;
    while i < n {
        let (_, _, cut) = station(cond, i);
        if let Some(s) = strips.get_mut(i) {
            *s = StripRecord::default();
        }
        if cut.area <= 0.0 || cut.beam <= 0.0 {
            i += 1;
            continue;
        }
        let end = run_end(cond, i);
        let mut strip = Strip::prepare(cond, ws, i, 0.0, &rule).map_err(|e| e.at_index(i))?;
        let raw = strip.infinite_frequency(ws).map_err(|e| e.at_index(i))?;
        for j in i..end {
            let (x, zw, _) = station(cond, j);
            let c = transfer_roll(&raw, -zw).map_err(|e| e.at_index(j))?;
            if let Some(s) = strips.get_mut(j) {
                *s = StripRecord::from(&c);
            }
            add_strip(&mut h, trapezoid_weight(cond.hull, j), x, &c);
        }
        i = end;
    }
    let hi = hull_integrals(cond);
    let a11 = soding_added_mass(cond.env.water_density_kg_m3, hi.volume, cond.hull.lpp())?;
    let z_b = hi.z_bar();
    let m = &mut h.added_mass;
    for r in 0..6 {
        for c in 0..r {
            m[r][c] = m[c][r];
        }
    }
    m[0][0] = a11;
    m[0][4] = a11 * z_b;
    m[4][0] = a11 * z_b;
    m[4][4] += a11 * z_b * z_b;
    all_finite(m.iter().flatten().copied(), Field::Frequency, f64::INFINITY)?;
    Ok(h.added_mass)
}

/// The strip coefficients of one station at one frequency (roll about the level of R), as
/// a sweep records them for the sectional loads.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StripRecord {
    /// a22, kg/m.
    pub a22: f64,
    /// b22.
    pub b22: f64,
    /// a24.
    pub a24: f64,
    /// b24.
    pub b24: f64,
    /// a44.
    pub a44: f64,
    /// b44.
    pub b44: f64,
    /// a33.
    pub a33: f64,
    /// b33.
    pub b33: f64,
    /// The section's validity flags at this frequency (`section::FLAG_*`: σ clipped,
    /// concave bottom, tumblehome, asymptote, no draft, poor convergence).
    pub flags: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
}

impl StripRecord {
    /// Every coefficient finite (a record handed back in by a caller).
    pub fn validate(&self) -> Result<()> {
        let v = [
            self.a22, self.b22, self.a24, self.b24, self.a44, self.b44, self.a33, self.b33,
        ];
        match v.iter().position(|x| !x.is_finite()) {
            None => Ok(()),
            Some(i) => Err(Error::Invalid {
                field: Field::SectionCoefficient,
                index: i as u32,
                value: v[i],
            }),
        }
    }
}

impl From<&crate::section::SectionCoefficients> for StripRecord {
    fn from(c: &crate::section::SectionCoefficients) -> StripRecord {
        StripRecord {
            a22: c.a22,
            b22: c.b22,
            a24: c.a24,
            b24: c.b24,
            a44: c.a44,
            b44: c.b44,
            a33: c.a33,
            b33: c.b33,
            flags: c.flags,
            reserved: 0,
        }
    }
}

impl StripRecord {
    /// The recorded coefficients as section coefficients (diagnostics zero).
    pub fn coefficients(&self) -> crate::section::SectionCoefficients {
        crate::section::SectionCoefficients {
            a22: self.a22,
            b22: self.b22,
            a24: self.a24,
            b24: self.b24,
            a44: self.a44,
            b44: self.b44,
            a33: self.a33,
            b33: self.b33,
            flags: self.flags,
            ..Default::default()
        }
    }
}

/// Caller-owned record of a sweep, per station, so that [`crate::wave_loads`] can compute
/// the sectional loads without preparing and solving every section a second time:
/// `strips[i_station * n_omegas + i_omega]` and
/// `forces[(i_station * n_omegas + i_omega) * n_headings + i_heading]` (surge, sway, heave,
/// roll per unit length, phased to R).
pub struct SweepRecord<'a> {
    /// Strip coefficients, `n_stations · n_omegas`.
    pub strips: &'a mut [StripRecord],
    /// Wave forces, `n_stations · n_omegas · n_headings`.
    pub forces: &'a mut [[C64; 4]],
}

impl SweepRecord<'_> {
    /// The lengths `(strips, forces)` a record of this grid needs.
    pub fn lengths(n_stations: usize, n_omegas: usize, n_headings: usize) -> (usize, usize) {
        let s = n_stations.saturating_mul(n_omegas);
        (s, s.saturating_mul(n_headings))
    }
}

/// [`hydrodynamics`] for every frequency of `omegas` and heading of `headings` at once, into
/// `out[i_omega * headings.len() + i_heading]` (`out` must hold exactly that many). Each
/// section is prepared once (for the largest frequency's ξ when the multipole count is the
/// default) and then solved per frequency; its potentials serve every heading: the
/// per-section preparation dominates a single call.
pub fn hydrodynamics_sweep(
    cond: &Condition,
    omegas: &[f64],
    headings: &[f64],
    ws: &mut Workspace,
    out: &mut [Hydrodynamics],
) -> Result<()> {
    sweep(cond, omegas, headings, ws, out, None)
}

/// [`hydrodynamics_sweep`] that also fills `record` (lengths from [`SweepRecord::lengths`])
/// for [`crate::wave_loads::sectional_loads_recorded`]: the loads then cost a small
/// fraction of the sweep instead of a second one.
pub fn hydrodynamics_sweep_recorded(
    cond: &Condition,
    omegas: &[f64],
    headings: &[f64],
    ws: &mut Workspace,
    out: &mut [Hydrodynamics],
    record: &mut SweepRecord,
) -> Result<()> {
    let (ls, lf) = SweepRecord::lengths(cond.hull.stations().len(), omegas.len(), headings.len());
    if record.strips.len() != ls {
        return Err(Error::invalid(Field::Count, record.strips.len() as f64));
    }
    if record.forces.len() != lf {
        return Err(Error::invalid(Field::Count, record.forces.len() as f64));
    }
    sweep(cond, omegas, headings, ws, out, Some(record))
}

fn sweep(
    cond: &Condition,
    omegas: &[f64],
    headings: &[f64],
    ws: &mut Workspace,
    out: &mut [Hydrodynamics],
    record: Option<&mut SweepRecord>,
) -> Result<()> {
    validate(cond)?;
    for (i, &w) in omegas.iter().enumerate() {
        positive(Field::Frequency, w).map_err(|e| e.at_index(i))?;
    }
    for (i, &mu) in headings.iter().enumerate() {
        finite(Field::Heading, mu).map_err(|e| e.at_index(i))?;
    }
    let nh = headings.len();
    if omegas.len().checked_mul(nh) != Some(out.len()) {
        return Err(Error::invalid(Field::Count, out.len() as f64));
    }
    let xi_max = xi_max(cond, omegas);
    for h in out.iter_mut() {
        *h = Hydrodynamics::ZERO;
    }
    let rule = PressureRule::new();
    add_sections(cond, omegas, headings, xi_max, &rule, ws, out, record)?;
    add_surge(cond, omegas, nh, &hull_integrals(cond), &rule, out)
}

/// The station loop of [`hydrodynamics_sweep`]: strip integrals and sectional excitation.
/// Not inlined, so that its frame and the surge part's are not on the stack together.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn add_sections(
    cond: &Condition,
    omegas: &[f64],
    headings: &[f64],
    xi_max: f64,
    rule: &PressureRule,
    ws: &mut Workspace,
    out: &mut [Hydrodynamics],
    mut record: Option<&mut SweepRecord>,
) -> Result<()> {
    let env = &cond.env;
    let nh = headings.len();
    let n = cond.hull.stations().len();
    let mut i = 0;
    while i < n {
        let (_, _, cut) = station(cond, i);
        if cut.area <= 0.0 || cut.beam <= 0.0 {
            i += 1;
            continue;
        }
        // A run of consecutive stations with the same section (a box barge on an even keel,
        // a parallel midbody): the same inputs give the same 2-D coefficients, potentials and
        // sectional forces, so they are computed once per run and frequency. Each station
        // still adds its own strip in station order, so the sums are the ones a station-by-
        // station loop makes, bit for bit.
        let end = run_end(cond, i);
        let mut strip = Strip::prepare(cond, ws, i, xi_max, rule).map_err(|e| e.at_index(i))?;
        let n_omegas = omegas.len();
        for (io, (&omega, outs)) in omegas
            .iter()
            .zip(out.chunks_exact_mut(nh.max(1)))
            .enumerate()
        {
            let raw = strip.coefficients(ws, omega).map_err(|e| e.at_index(i))?;
            let mut cache = strip.cache(omega);
            for j in i..end {
                let (x, zw, cut_j) = station(cond, j);
                let w = trapezoid_weight(cond.hull, j);
                let z_c = cut_j.z_centroid - reference_z(cond);
                let c = transfer_roll(&raw, -zw).map_err(|e| e.at_index(j))?;
                let slot = j * n_omegas + io;
                if let Some(r) = record.as_deref_mut() {
                    if let Some(st) = r.strips.get_mut(slot) {
                        *st = StripRecord::from(&c);
                    }
                }
                for (ih, (&mu, h)) in headings.iter().zip(outs.iter_mut()).enumerate() {
                    add_strip(h, w, x, &c);
                    let s = cache.force(ws, &strip, env, omega, mu, x, zw);
                    if let Some(r) = record.as_deref_mut() {
                        if let Some(f) = r.forces.get_mut(slot * nh + ih) {
                            *f = [s.surge, s.sway, s.heave, s.roll];
                        }
                    }
                    let f = &mut h.exciting;
                    f[0] += s.surge * w; // F1^FK = ∫ f1 dx (hydrodynamics.md §5.3)
                    f[1] += s.sway * w;
                    f[2] += s.heave * w;
                    f[3] += s.roll * w;
                    f[4] += (s.surge * z_c - s.heave * x) * w; // F5 = ∫ (z_c f1 − x f3) dx
                    f[5] += s.sway * (w * x); // F6 = ∫ x f2 dx
                }
            }
        }
        i = end;
    }
    Ok(())
}

/// Surge (hydrodynamics.md §3 fallback, §5.3) and the symmetric halves of the matrices, after the
/// station loop of [`hydrodynamics_sweep`].
#[inline(never)]
fn add_surge(
    cond: &Condition,
    omegas: &[f64],
    nh: usize,
    hi: &HullIntegrals,
    rule: &PressureRule,
    out: &mut [Hydrodynamics],
) -> Result<()> {
    let env = &cond.env;
    let stations = FittedStations::fit(&SurgeStations { cond })?;
    let a11 = soding_added_mass(env.water_density_kg_m3, hi.volume, cond.hull.lpp())?;
    let displaced = env.water_density_kg_m3 * hi.volume;
    let z_b = hi.z_bar();
    for (&omega, outs) in omegas.iter().zip(out.chunks_exact_mut(nh.max(1))) {
        // Surge: Söding added mass, Haskind damping (once per frequency) and the
        // Froude–Krylov force plus the Morison-type diffraction term A11·u̇* of hydrodynamics.md
        // §5.3, with u̇* the hull-averaged particle acceleration F1^FK/(ρ∇) (so a long wave
        // carries the free body with the water: x1 → the orbital displacement).
        let b11 = stations.haskind_damping(rule, env, omega)?;
        for h in outs.iter_mut() {
            for m in [&mut h.added_mass, &mut h.damping] {
                for i in 0..6 {
                    for j in 0..i {
                        m[i][j] = m[j][i];
                    }
                }
            }
            // Surge about R (hydrodynamics.md §4, A15 ≈ A11·z̄): the surge force acts at the height
            // z̄ of the centre of buoyancy, so A15 = A11 z̄ and A55 gains A11 z̄² (same
            // for B). Needed for results independent of the height of R.
            for (m, v) in [(&mut h.added_mass, a11), (&mut h.damping, b11)] {
                m[0][0] = v;
                m[0][4] = v * z_b;
                m[4][0] = v * z_b;
                m[4][4] += v * z_b * z_b;
            }
            // The Froude–Krylov part was summed station by station above (the trapezoidal
            // rule of `FittedStations::exciting_force`, on the same Lewis forms).
            let f1_fk = h.exciting[0];
            h.exciting[0] = if displaced > 0.0 {
                f1_fk * (1.0 + a11 / displaced)
            } else {
                f1_fk
            };
            // The diffraction part acts where A11 does, at z̄ (its pitch moment about R).
            h.exciting[4] += (h.exciting[0] - f1_fk) * z_b;
            all_finite(
                h.added_mass
                    .iter()
                    .chain(h.damping.iter())
                    .flatten()
                    .copied()
                    .chain(h.exciting.iter().flat_map(|z| [z.re, z.im])),
                Field::Frequency,
                omega,
            )?;
        }
    }
    Ok(())
}

/// hydrodynamics.md §4 strip integrals of one station (weight `w`, at `x` from R), upper triangle;
/// the same with b for damping.
fn add_strip(h: &mut Hydrodynamics, w: f64, x: f64, c: &crate::section::SectionCoefficients) {
    for (m, s) in [
        (&mut h.added_mass, [c.a22, c.a24, c.a44, c.a33]),
        (&mut h.damping, [c.b22, c.b24, c.b44, c.b33]),
    ] {
        let [s22, s24, s44, s33] = s;
        m[1][1] += w * s22;
        m[1][3] += w * s24;
        m[1][5] += w * x * s22;
        m[3][3] += w * s44;
        m[3][5] += w * x * s24;
        m[5][5] += w * x * x * s22;
        m[2][2] += w * s33;
        m[2][4] += -w * x * s33;
        m[4][4] += w * x * x * s33;
    }
}

pub(crate) fn max_beam(cond: &Condition) -> f64 {
    (0..cond.hull.stations().len())
        .map(|i| station(cond, i).2.beam)
        .fold(0.0, f64::max)
}

/// Soil impedance of each contact about R at `omega_rad_s`, and each about its own base.
fn soil_impedances(cond: &Condition, omega_rad_s: f64) -> Result<(Mat6, [Mat6; MAX_CONTACTS])> {
    let mut total = MAT6_ZERO;
    let mut each = [MAT6_ZERO; MAX_CONTACTS];
    for (c, e) in cond.contacts.iter().zip(each.iter_mut()) {
        let mut patch = c.patch;
        patch.position = relative_to_r(cond, patch.position.x, patch.position.y, patch.position.z);
        let imp = impedance(&c.soil, &patch, omega_rad_s)?;
        *e = imp.at_base;
        let about_r = impedance_about(&imp.at_base, patch.position);
        for (t, k) in total.iter_mut().flatten().zip(about_r.iter().flatten()) {
            *t += *k;
        }
    }
    Ok((total, each))
}

/// Motion RAOs at R and the contact forces at `omega_rad_s` and `heading_rad` (hydrodynamics.md §4:
/// `[−ω²(M + A) + iωB + C + Kd] x = F`, solved by the 6×6 complex LU).
pub fn solve_motions(
    cond: &Condition,
    omega_rad_s: f64,
    heading_rad: f64,
    ws: &mut Workspace,
) -> Result<Response> {
    let h = hydrodynamics(cond, omega_rad_s, heading_rad, ws)?;
    solve_with(cond, omega_rad_s, &h)
}

/// The motion solve at `omega_rad_s` with hydrodynamics already computed for it (by
/// [`hydrodynamics`] or [`hydrodynamics_sweep`]): the soils, embedments and static reactions
/// of `cond` may differ from those the hydrodynamics were computed with, as long as the hull,
/// drafts, reference point and frequency are the same (reuse across soils).
pub fn solve_with(cond: &Condition, omega_rad_s: f64, h: &Hydrodynamics) -> Result<Response> {
    MotionSystem::new(cond, omega_rad_s, h)?.response(cond, &h.exciting)
}

/// [`solve_with`] for the headings of one frequency: `hydro` holds their hydrodynamics, which
/// share the added mass and damping (they do not depend on the heading, hydrodynamics.md §4), so the
/// 6×6 system, the soil impedances and the LU factors are made once and solved for each
/// heading's exciting force; the results are those of [`solve_with`] per heading, bit for
/// bit. Hydrodynamics whose matrices differ from the first's are solved on their own.
/// `out` must be as long as `hydro`.
pub fn solve_headings(
    cond: &Condition,
    omega_rad_s: f64,
    hydro: &[Hydrodynamics],
    out: &mut [Response],
) -> Result<()> {
    if out.len() != hydro.len() {
        return Err(Error::invalid(Field::Count, out.len() as f64));
    }
    let Some(first) = hydro.first() else {
        return Ok(());
    };
    let system = MotionSystem::new(cond, omega_rad_s, first)?;
    for (h, o) in hydro.iter().zip(out.iter_mut()) {
        *o = if h.added_mass == first.added_mass && h.damping == first.damping {
            system.response(cond, &h.exciting)?
        } else {
            solve_with(cond, omega_rad_s, h)?
        };
    }
    Ok(())
}

/// The factored motion system of one frequency: `[−ω²(M + A) + iωB + C + Kd]` (hydrodynamics.md §4)
/// with its LU factors, and each contact's impedance for the contact forces.
struct MotionSystem {
    lu: Lu6,
    rcond: f64,
    each: [Mat6; MAX_CONTACTS],
}

impl MotionSystem {
    fn new(cond: &Condition, omega_rad_s: f64, h: &Hydrodynamics) -> Result<MotionSystem> {
        let c = restoring(cond)?; // validates `cond`
        positive(Field::Frequency, omega_rad_s)?;
        let m = mass_matrix(cond);
        let (kd, each) = soil_impedances(cond, omega_rad_s)?;
        let w2 = omega_rad_s * omega_rad_s;
        let mut z = MAT6_ZERO;
        for i in 0..6 {
            for j in 0..6 {
                z[i][j] = C64::new(
                    -w2 * (m[i][j] + h.added_mass[i][j]) + c[i][j],
                    omega_rad_s * h.damping[i][j],
                ) + kd[i][j];
            }
        }
        // Viscous roll damping: a fraction of critical on the roll diagonal.
        let zeta = cond.roll_damping_fraction;
        if zeta > 0.0 {
            let stiffness = c[3][3] + kd[3][3].re;
            let inertia = m[3][3] + h.added_mass[3][3];
            if !(stiffness > 0.0 && inertia > 0.0) {
                return Err(Error::invalid(Field::RollDamping, stiffness));
            }
            z[3][3] += C64::new(
                0.0,
                omega_rad_s * 2.0 * zeta * libm::sqrt(inertia * stiffness),
            );
        }
        let lu = Lu6::factor(&z)?;
        let rcond = lu.rcond();
        Ok(MotionSystem { lu, rcond, each })
    }

    /// Motions and contact forces for the exciting force `f`.
    fn response(&self, cond: &Condition, f: &Vec6) -> Result<Response> {
        let x = self.lu.solve(f);
        check_solution(&x)?;
        let mut out = Response {
            motion: x,
            contact_force: [VEC6_ZERO; MAX_CONTACTS],
            n_contacts: cond.contacts.len() as u32,
            reserved: 0,
            rcond: self.rcond,
        };
        for ((cf, k), c) in out
            .contact_force
            .iter_mut()
            .zip(self.each.iter())
            .zip(cond.contacts)
        {
            let p = c.patch.position;
            let xp = point_motion(&x, relative_to_r(cond, p.x, p.y, p.z));
            let kx = mat6_mul_vec(k, &xp);
            for (o, v) in cf.iter_mut().zip(kx.iter()) {
                *o = -*v;
            }
        }
        Ok(out)
    }
}
