//! The condition of a ship in waves: its rigid body, contacts and sections, the geometry
//! along the hull every integral shares, the mass matrix and the restoring about R
//! (hydrodynamics.md §4).

use super::*;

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

/// Terms of the equation of motion that the strips, the hydrostatics and the soil do not
/// give, about R in SI units, row-major `[j][k]` (the load in mode j per unit motion or
/// velocity in mode k): a towline's, a mooring's or a beach gear's stiffness, a damping
/// measured on the ship or estimated outside the program (hydrodynamics.md §4.1). They act on
/// the ship at R, and the sectional loads take them there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtraTerms {
    /// Damping `B_e` (N·s/m, N·s, N·m·s per unit velocity).
    pub damping: [[f64; 6]; 6],
    /// Stiffness `C_e` (N/m, N, N·m per unit displacement).
    pub stiffness: [[f64; 6]; 6],
}

impl ExtraTerms {
    /// None.
    pub const NONE: ExtraTerms = ExtraTerms {
        damping: [[0.0; 6]; 6],
        stiffness: [[0.0; 6]; 6],
    };

    /// True when every entry is 0.
    pub fn is_none(&self) -> bool {
        self.damping
            .iter()
            .chain(self.stiffness.iter())
            .flatten()
            .all(|&v| v == 0.0)
    }

    /// Every entry finite, naming the matrix and the entry `row * 6 + col`.
    pub fn validate(&self) -> Result<()> {
        for (m, field) in [
            (&self.damping, Field::ExtraDamping),
            (&self.stiffness, Field::ExtraStiffness),
        ] {
            for (k, &v) in m.iter().flatten().enumerate() {
                finite(field, v).map_err(|e| e.at_index(k))?;
            }
        }
        Ok(())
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
    /// Damping and stiffness from outside the model, added to the equation of motion.
    pub extra: ExtraTerms,
    /// How the 2-D sections are solved.
    pub sections: SectionMethod,
    /// The sea bed under the ship beyond `env.water_depth_m`: a shelf, the smallest keel gap.
    pub seabed: Seabed,
}

impl Condition<'_> {
    /// True when a load acts at R beyond the strips and the soil: extra damping or stiffness,
    /// or viscous roll damping (hydrodynamics.md §4.1).
    pub fn has_terms_at_r(&self) -> bool {
        !self.extra.is_none() || self.roll_damping_fraction != 0.0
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
    cond.extra.validate()?;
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
pub(crate) fn run_end(cond: &Condition, i: usize) -> usize {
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
