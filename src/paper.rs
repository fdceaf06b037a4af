//! The paper's two cases (conventions.md §5): the box barge of Figure 3 / Table 2 and the
//! Series 60 tanker of Table 3, as grounded conditions ready for the wave pipeline.
//!
//! Choices the paper leaves open, stated once here:
//! - Barge: weight = free-floating displacement at 8.98 ft, uniform; KG 6.58 ft; roll radius
//!   0.35 B; pitch and yaw radii those of the uniform mass itself (0.289 L, so the rigid body
//!   and the sectional loads agree; the paper's 0.25 L is used for the free-floating motion
//!   example). Grounding: Table 2 drafts on the 10 ft bow shelf, the embedment only deepening
//!   the soil patch (lost buoyancy fixes R from the drafts).
//! - Tanker: no offsets are at hand, so the documented parametric form
//!   `Hull::fill_ship_form` with L, B, D, T of Table 3, C_b = 0.8316 (49230 t at 10.36 m),
//!   C_m = 0.995 and C_w = 0.84: the lowest waterplane coefficient this wall-sided family
//!   allows with that C_b (the paper's 0.81 with C_b 0.83 needs flare or bulbs), so
//!   A_w = 4680 m² against 4521 m² (+3.5 %). Mass in proportion to the buoyancy (no
//!   still-water moment afloat), KG = 0.6 D, roll radius 0.35 B, pitch and yaw radii of the
//!   distribution. Grounding: bow on a pinnacle-type contact 19.05 m long, its centre 9.525 m
//!   from the FP, breadth 29.26 m, keel pinned there `rise_m` above its free-floating depth
//!   (the paper's "vertical displacement at the grounding point"); the embedment deepens the
//!   soil patch.

use ssmlp_core::dynamics::{Condition, Contact, RigidBody, Seabed, SectionMethod};
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::Hull;
use ssmlp_core::loading::Loading;
use ssmlp_core::soil::Soil;
use ssmlp_core::statics::grounding::{equilibrium, loading_afloat, Equilibrium};
use ssmlp_core::statics::{Grounding, Observation, Scenario};
use ssmlp_core::units::ft_to_m;
use ssmlp_core::Result;

/// A ship of the paper: hull, loading, water.
#[derive(Debug, Clone)]
pub struct Ship {
    /// The hull (boxed: 33 kB).
    pub hull: Box<Hull>,
    /// The loading.
    pub loading: Loading,
    /// The water.
    pub env: Environment,
}

/// A grounded condition's parts: the equilibrium and its contacts on a soil.
#[derive(Debug, Clone, Copy)]
pub struct Grounded {
    /// The static equilibrium.
    pub eq: Equilibrium,
    /// Contacts (see `n`).
    pub contacts: [Contact; 2],
    /// Contacts filled.
    pub n: usize,
}

impl Ship {
    /// The condition of `g` (R on the waterline above the centre of ground reaction, the
    /// paper's choice), or free floating at `g`'s drafts with no contact when `g.n == 0`.
    pub fn condition<'a>(&'a self, g: &'a Grounded) -> Result<Condition<'a>> {
        Ok(Condition {
            env: self.env,
            hull: &self.hull,
            draft_aft_m: g.eq.hydro.draft_aft,
            draft_fwd_m: g.eq.hydro.draft_fwd,
            body: RigidBody::from_loading(&self.hull, &self.loading)?,
            contacts: &g.contacts[..g.n],
            reference_x_m: if g.n > 0 {
                g.eq.reaction_x
            } else {
                self.loading.lcg(&self.hull)
            },
            reference_height_m: 0.0,
            multipoles: 0,
            roll_damping_fraction: 0.0,
            extra: ssmlp_core::dynamics::ExtraTerms::NONE,
            sections: SectionMethod::Lewis,
            seabed: Seabed::NONE,
        })
    }

    /// The grounded parts of an equilibrium on `soil` with the soil patch `embedment_m` deep.
    pub fn grounded(&self, mut eq: Equilibrium, soil: Soil, embedment_m: f64) -> Grounded {
        eq.patch_embedment = embedment_m;
        let (contacts, n) = Contact::from_equilibrium(&eq, soil);
        Grounded { eq, contacts, n }
    }
}

/// Barge length, breadth, depth and level draft, m.
pub fn barge_dimensions() -> (f64, f64, f64, f64) {
    (
        ft_to_m(177.15),
        ft_to_m(59.06),
        ft_to_m(13.153),
        ft_to_m(8.98),
    )
}

/// The paper's box barge (41 stations).
pub fn barge() -> Result<Ship> {
    let env = Environment::default();
    let (l, b, d, t) = barge_dimensions();
    let hull = Box::new(Hull::box_barge(l, b, d, 41)?);
    let mut loading =
        Loading::displacement_at(&hull, &env, t, t, true, ft_to_m(6.58), [0.35 * b, 1.0, 1.0])?;
    let k = loading.longitudinal_gyradius(&hull);
    loading.gyradius = [0.35 * b, k, k];
    Ok(Ship { hull, loading, env })
}

/// Table 2 drafts (fwd, aft), ft, rows 1–3 (32, 162, 247 LT).
pub const BARGE_TABLE2_DRAFTS_FT: [(f64, f64); 3] = [(8.45, 9.29), (6.80, 10.06), (5.70, 10.60)];

/// The barge's equilibrium on the 10 ft bow shelf at Table 2 row `row` (1–3).
pub fn barge_equilibrium(ship: &Ship, row: usize) -> Result<Equilibrium> {
    let (tf, ta) = BARGE_TABLE2_DRAFTS_FT[row.clamp(1, 3) - 1];
    let g = Grounding {
        scenario: Scenario::Shelf {
            x_start: ft_to_m(88.575 - 10.0),
            x_end: ft_to_m(88.575),
        },
        observation: Observation::Drafts {
            aft: ft_to_m(ta),
            fwd: ft_to_m(tf),
        },
        contact_breadth: ft_to_m(59.055),
    };
    equilibrium(&ship.hull, &ship.loading, &ship.env, &g)
}

/// Tanker principal particulars of Table 3: L, B, D, T, m.
pub const TANKER_DIMENSIONS: (f64, f64, f64, f64) = (190.5, 29.26, 15.24, 10.36);

/// The Series-60-like tanker (41 stations; see the module docs).
pub fn tanker() -> Result<Ship> {
    let env = Environment::default();
    let (l, b, d, t) = TANKER_DIMENSIONS;
    let mut hull = Box::new(Hull::EMPTY);
    hull.fill_ship_form(l, b, d, t, 0.8316, 0.84, 0.995, 41)?;
    let mut loading =
        Loading::displacement_at(&hull, &env, t, t, false, 0.6 * d, [0.35 * b, 1.0, 1.0])?;
    let k = loading.longitudinal_gyradius(&hull);
    loading.gyradius = [0.35 * b, k, k];
    Ok(Ship { hull, loading, env })
}

/// The tanker's bow grounding with the keel at the contact raised `rise_m` above its
/// free-floating depth there.
pub fn tanker_equilibrium(ship: &Ship, rise_m: f64) -> Result<Equilibrium> {
    let (l, b, _, _) = TANKER_DIMENSIONS;
    let (ta, tf, _) = loading_afloat(&ship.hull, &ship.loading, &ship.env)?;
    let x = 0.5 * l - 9.525;
    let depth = ship.hull.waterline_at(x, ta, tf) - rise_m;
    let g = Grounding {
        scenario: Scenario::Pinnacle { x, length: 19.05 },
        observation: Observation::Depths {
            first: depth,
            second: 0.0,
        },
        contact_breadth: b,
    };
    equilibrium(&ship.hull, &ship.loading, &ship.env, &g)
}
