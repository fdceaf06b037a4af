//! Grounded static equilibrium (statics.md §2.1–2.2; the paper's four scenarios).
//!
//! Observed drafts: lost buoyancy, `R = W − Δ(observed waterline)`, its centre by moment
//! balance `x_R = (W x_G − Δ x_B)/R`; the centre must lie within the contact (the paper's
//! rule), else [`Error::ReactionOutsideContact`]. Water depths at the contact points (the
//! keel on the ground there, `waterline height = depth + embedment`): two known points fix the
//! waterline; one (a pinnacle) fixes one height and the trim follows from moment balance
//! about the pinnacle, solved by Newton's method with its iterations and residual reported.

use super::distribution::Distribution;
use crate::environment::Environment;
use crate::error::{Error, Field, Result};
use crate::hull::{Hull, Hydrostatics};
use crate::loading::Loading;

/// The four grounding scenarios of the paper (x in the hull's datum, m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scenario {
    /// One pinnacle at x, touching the keel over `length` (m) along the ship.
    Pinnacle {
        /// Position of the pinnacle.
        x: f64,
        /// Contact length along the ship (for the soil patch and the contact check), > 0.
        length: f64,
    },
    /// Two pinnacles at x1 < x2.
    TwoPinnacles {
        /// Aft pinnacle.
        x1: f64,
        /// Forward pinnacle.
        x2: f64,
    },
    /// A hard shelf under the keel from x_start to x_end.
    Shelf {
        /// Aft end of the contact.
        x_start: f64,
        /// Forward end of the contact.
        x_end: f64,
    },
    /// A shelf the hull has penetrated by `embedment` (m).
    PenetrableShelf {
        /// Aft end of the contact.
        x_start: f64,
        /// Forward end of the contact.
        x_end: f64,
        /// Depth of embedment E, m.
        embedment: f64,
    },
}

/// What was observed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Observation {
    /// Drafts at the perpendiculars, m (the lost-buoyancy method).
    Drafts {
        /// Aft draft.
        aft: f64,
        /// Forward draft.
        fwd: f64,
    },
    /// Water depths at the contact points, m: the pinnacle (`second` unused); the two
    /// pinnacles; the two ends of the shelf.
    Depths {
        /// Depth at the (first / aft) contact point.
        first: f64,
        /// Depth at the second (forward) contact point.
        second: f64,
    },
}

impl Observation {
    /// The depths at the contact points of `scenario` when the keel has risen `rise` (m)
    /// above its free-floating height there (statics.md §2.2, "From a keel rise"): the
    /// loading's free-floating waterline less the rise, at the pinnacle (`second` 0), at the
    /// two pinnacles, or at the two ends of a shelf.
    pub fn from_keel_rise(
        hull: &Hull,
        loading: &Loading,
        env: &Environment,
        scenario: &Scenario,
        rise: f64,
    ) -> Result<Observation> {
        crate::error::finite(Field::ContactDepth, rise)?;
        let (ta, tf, _) = loading_afloat(hull, loading, env)?;
        let depth = |x: f64| hull.waterline_at(x, ta, tf) - rise;
        Ok(match *scenario {
            Scenario::Pinnacle { x, .. } => Observation::Depths {
                first: depth(x),
                second: 0.0,
            },
            _ => {
                let (a, b) = scenario.contact();
                Observation::Depths {
                    first: depth(a),
                    second: depth(b),
                }
            }
        })
    }
}

/// A grounding: scenario, observation and the contact breadth for the soil patch (0: the
/// hull's bottom breadth at the centre of the contact).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grounding {
    /// Scenario.
    pub scenario: Scenario,
    /// Observation.
    pub observation: Observation,
    /// Contact breadth across the ship, m (0: from the hull).
    pub contact_breadth: f64,
}

/// The grounded equilibrium.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// Hydrostatics at the grounded waterline.
    pub hydro: Hydrostatics,
    /// Weight W = m g, N.
    pub weight: f64,
    /// Longitudinal centre of gravity, m.
    pub lcg: f64,
    /// Ground reaction R = W − ρg∇, N (upward on the hull).
    pub reaction: f64,
    /// Centre of the reaction, m.
    pub reaction_x: f64,
    /// How it is spread.
    pub distribution: Distribution,
    /// The contact patch for the soil model: length along x, breadth, embedment, and the
    /// centre of its base (x, and height above the baseline), m.
    pub patch_length: f64,
    /// Contact breadth, m.
    pub patch_breadth: f64,
    /// Embedment, m.
    pub patch_embedment: f64,
    /// Centre of the patch base along x, m.
    pub patch_x: f64,
    /// Height of the patch base above the baseline, m.
    pub patch_z: f64,
    /// Newton iterations used (0 when the waterline was given).
    pub iterations: u32,
    /// Final moment residual relative to W·Lpp (0 when the waterline was given).
    pub residual: f64,
}

impl Equilibrium {
    /// Check an equilibrium handed in from outside (the C ABI takes one as input): every
    /// number finite, the weight > 0 and the reaction ≥ 0 (0: afloat).
    pub fn validate(&self) -> Result<()> {
        let h = &self.hydro;
        crate::error::positive(Field::Mass, self.weight)?;
        crate::error::non_negative(Field::GroundReaction, self.reaction)?;
        let (x0, x1, q0, q1) = self.distribution.line;
        let [(p0, f0), (p1, f1)] = self.distribution.points;
        let drafts = [
            h.draft_aft,
            h.draft_fwd,
            h.volume,
            h.displacement,
            h.lcb,
            h.vcb,
        ];
        let plane = [
            h.waterplane_area,
            h.lcf,
            h.i_t,
            h.i_l,
            h.km_t,
            h.km_l,
            h.lpp,
        ];
        for v in drafts.into_iter().chain(plane) {
            crate::error::finite(Field::Draft, v)?;
        }
        let position = [
            self.lcg,
            self.reaction_x,
            x0,
            x1,
            p0,
            p1,
            self.patch_x,
            self.patch_z,
        ];
        for v in position {
            crate::error::finite(Field::ContactPosition, v)?;
        }
        for v in [q0, q1, f0, f1] {
            crate::error::finite(Field::GroundReaction, v)?;
        }
        crate::error::non_negative(Field::PatchLength, self.patch_length)?;
        crate::error::non_negative(Field::PatchBreadth, self.patch_breadth)?;
        crate::error::non_negative(Field::PatchEmbedment, self.patch_embedment)?;
        Ok(())
    }
}

/// Largest Newton iterations on trim.
pub const MAX_ITERATIONS: u32 = 50;
/// Moment residual tolerance, relative to W·Lpp.
pub const TOLERANCE: f64 = 1e-12;

impl Scenario {
    /// Aft and forward ends of the contact.
    pub fn contact(&self) -> (f64, f64) {
        match *self {
            Scenario::Pinnacle { x, length } => (x - 0.5 * length, x + 0.5 * length),
            Scenario::TwoPinnacles { x1, x2 } => (x1, x2),
            Scenario::Shelf { x_start, x_end }
            | Scenario::PenetrableShelf { x_start, x_end, .. } => (x_start, x_end),
        }
    }

    /// Embedment depth, m.
    pub fn embedment(&self) -> f64 {
        match *self {
            Scenario::PenetrableShelf { embedment, .. } => embedment,
            _ => 0.0,
        }
    }

    fn validate(&self, hull: &Hull) -> Result<()> {
        let xs = hull.stations();
        let (lo, hi) = (
            xs.first().copied().unwrap_or(0.0),
            xs.last().copied().unwrap_or(0.0),
        );
        let on_hull = |x: f64| x.is_finite() && x >= lo && x <= hi;
        let (a, b) = self.contact();
        let ok = match *self {
            Scenario::Pinnacle { x, length } => on_hull(x) && length.is_finite() && length > 0.0,
            _ => on_hull(a) && on_hull(b) && b > a,
        };
        if !ok {
            return Err(Error::invalid(
                Field::ContactPosition,
                if on_hull(a) { b } else { a },
            ));
        }
        let e = self.embedment();
        if !(e.is_finite() && e >= 0.0) {
            return Err(Error::invalid(Field::PatchEmbedment, e));
        }
        Ok(())
    }
}

/// `W − ρg∇` and the moment `W x_G − ρg∇ x_B` at drafts (t_a, t_f).
fn unbalance(
    hull: &Hull,
    env: &Environment,
    w: f64,
    x_g: f64,
    t_a: f64,
    t_f: f64,
) -> Result<(f64, f64, Hydrostatics)> {
    let h = hull.hydrostatics(env, t_a, t_f)?;
    let b = h.displacement * env.gravity_m_s2;
    Ok((w - b, w * x_g - b * h.lcb, h))
}

/// Drafts at the perpendiculars for a waterline through heights z1 at x1 and z2 at x2.
fn drafts_through(hull: &Hull, x1: f64, z1: f64, x2: f64, z2: f64) -> (f64, f64) {
    let slope = (z2 - z1) / (x2 - x1);
    (z1 + slope * (hull.x_ap - x1), z1 + slope * (hull.x_fp - x1))
}

/// Solve the trim for a waterline through height `z_p` at `x_p` such that the moments of W
/// and buoyancy balance about x_p (the reaction acts there). Returns drafts, iterations and
/// the residual.
pub fn pinned_trim(
    hull: &Hull,
    env: &Environment,
    w: f64,
    x_g: f64,
    x_p: f64,
    z_p: f64,
) -> Result<(f64, f64, u32, f64)> {
    let lpp = hull.lpp();
    let f = |slope: f64| -> Result<f64> {
        let (ta, tf) = (
            z_p + slope * (hull.x_ap - x_p),
            z_p + slope * (hull.x_fp - x_p),
        );
        let (_, m, h) = unbalance(hull, env, w, x_g, ta, tf)?;
        let b = w - (w - h.displacement * env.gravity_m_s2);
        // Moment about x_p: W (x_G − x_p) − B (x_B − x_p) = (W x_G − B x_B) − x_p (W − B).
        Ok(m - x_p * (w - b))
    };
    let scale = w * lpp;
    let (mut s0, mut s1) = (0.0, 1e-4);
    let (mut f0, mut f1) = (f(s0)?, f(s1)?);
    for it in 1..=MAX_ITERATIONS {
        if (f1 - f0).abs() < f64::MIN_POSITIVE {
            break;
        }
        let s2 = s1 - f1 * (s1 - s0) / (f1 - f0);
        s0 = s1;
        f0 = f1;
        s1 = s2;
        f1 = f(s1)?;
        let r = (f1 / scale).abs();
        if r <= TOLERANCE {
            let (ta, tf) = (z_p + s1 * (hull.x_ap - x_p), z_p + s1 * (hull.x_fp - x_p));
            return Ok((ta, tf, it, r));
        }
    }
    Err(Error::NoConvergence {
        index: MAX_ITERATIONS,
    })
}

/// The free-floating drafts of `loading` itself: [`free_floating`] for its weight and its
/// LCG (aft draft, forward draft, iterations).
pub fn loading_afloat(
    hull: &Hull,
    loading: &Loading,
    env: &Environment,
) -> Result<(f64, f64, u32)> {
    let w = loading.total_mass(hull) * env.gravity_m_s2;
    free_floating(hull, env, w, loading.lcg(hull))
}

/// The free-floating waterline (no contact): Δ = m and LCB = LCG, by Newton's method on the
/// two drafts (finite-difference Jacobian).
pub fn free_floating(hull: &Hull, env: &Environment, w: f64, x_g: f64) -> Result<(f64, f64, u32)> {
    let h0 = hull.hydrostatics(env, 0.5 * hull.depth, 0.5 * hull.depth)?;
    let rho_g = env.water_density_kg_m3 * env.gravity_m_s2;
    // Start from the mean draft of a wall-sided hull.
    let mut t = 0.5 * hull.depth
        + (w - h0.displacement * env.gravity_m_s2) / (rho_g * h0.waterplane_area.max(1e-9));
    let (mut ta, mut tf) = (t, t);
    let lpp = hull.lpp();
    for it in 1..=MAX_ITERATIONS {
        let (f, m, _) = unbalance(hull, env, w, x_g, ta, tf)?;
        if (f / w).abs() < 1e-13 && (m / (w * lpp)).abs() < 1e-13 {
            return Ok((ta, tf, it));
        }
        let d = 1e-6 * hull.depth;
        let (fa, ma, _) = unbalance(hull, env, w, x_g, ta + d, tf)?;
        let (ff, mf, _) = unbalance(hull, env, w, x_g, ta, tf + d)?;
        let (j11, j12, j21, j22) = ((fa - f) / d, (ff - f) / d, (ma - m) / d, (mf - m) / d);
        let det = j11 * j22 - j12 * j21;
        if det == 0.0 || !det.is_finite() {
            break;
        }
        ta -= (f * j22 - j12 * m) / det;
        tf -= (j11 * m - j21 * f) / det;
        t = 0.5 * (ta + tf);
        if !t.is_finite() {
            break;
        }
    }
    Err(Error::NoConvergence {
        index: MAX_ITERATIONS,
    })
}

/// The lost-buoyancy reaction at observed drafts, before any check against a contact
/// (statics.md §2.1): `R = W − ρg∇` and `x_R = (W x_G − ρg∇ x_B)/R`, with the hydrostatics.
/// This is the salvor's first sum; [`equilibrium`] adds the scenario and its checks.
pub fn lost_buoyancy(
    hull: &Hull,
    loading: &Loading,
    env: &Environment,
    t_a: f64,
    t_f: f64,
) -> Result<(f64, f64, Hydrostatics)> {
    hull.validate()?;
    env.validate()?;
    loading.validate(hull)?;
    crate::error::finite(Field::Draft, t_a)?;
    crate::error::finite(Field::Draft, t_f)?;
    let w = loading.total_mass(hull) * env.gravity_m_s2;
    let x_g = loading.lcg(hull);
    let (r, m, h) = unbalance(hull, env, w, x_g, t_a, t_f)?;
    // No reaction, no centre: the LCG is reported (any point balances a zero force).
    let centre = if r != 0.0 { m / r } else { x_g };
    crate::error::all_finite([w, r, centre], Field::Mass, w)?;
    Ok((r, centre, h))
}

/// The grounded equilibrium of `hull` with `loading` for `grounding`.
pub fn equilibrium(
    hull: &Hull,
    loading: &Loading,
    env: &Environment,
    grounding: &Grounding,
) -> Result<Equilibrium> {
    hull.validate()?;
    env.validate()?;
    loading.validate(hull)?;
    let w = loading.total_mass(hull) * env.gravity_m_s2;
    equilibrium_for(hull, env, grounding, w, loading.lcg(hull))
}

/// The grounded equilibrium for a weight `w` (N) acting at `x_g` (m).
pub fn equilibrium_for(
    hull: &Hull,
    env: &Environment,
    grounding: &Grounding,
    w: f64,
    x_g: f64,
) -> Result<Equilibrium> {
    crate::error::positive(Field::Mass, w)?;
    crate::error::finite(Field::ContactPosition, x_g)?;
    grounding.scenario.validate(hull)?;
    // A contact is on the hull: no wider than the hull, no deeper into the ground than the
    // hull is deep.
    let b = grounding.contact_breadth;
    if !(b.is_finite() && b >= 0.0 && b <= hull.max_breadth() * (1.0 + 1e-9)) {
        return Err(Error::invalid(Field::PatchBreadth, b));
    }
    let e = grounding.scenario.embedment();
    if e > hull.depth {
        return Err(Error::invalid(Field::PatchEmbedment, e));
    }
    let scenario = grounding.scenario;
    let e = scenario.embedment();
    let (lo, hi) = scenario.contact();
    let (mut iterations, mut residual) = (0, 0.0);
    let (t_a, t_f) = match grounding.observation {
        Observation::Drafts { aft, fwd } => {
            crate::error::finite(Field::Draft, aft)?;
            crate::error::finite(Field::Draft, fwd)?;
            (aft, fwd)
        }
        Observation::Depths { first, second } => {
            let depth = |d: f64| -> Result<f64> { crate::error::positive(Field::ContactDepth, d) };
            match scenario {
                Scenario::Pinnacle { x, .. } => {
                    let (ta, tf, it, r) = pinned_trim(hull, env, w, x_g, x, depth(first)? + e)?;
                    iterations = it;
                    residual = r;
                    (ta, tf)
                }
                _ => drafts_through(hull, lo, depth(first)? + e, hi, depth(second)? + e),
            }
        }
    };
    let (r, m, hydro) = unbalance(hull, env, w, x_g, t_a, t_f)?;
    if r.is_nan() || r <= 0.0 {
        return Err(Error::NotAground { reaction: r });
    }
    let x_r = match (scenario, grounding.observation) {
        (Scenario::Pinnacle { x, .. }, Observation::Depths { .. }) => x,
        _ => m / r,
    };
    // The paper's rule: the centre of the reaction must lie within the contact.
    let slack = 1e-9 * hull.lpp();
    if x_r < lo - slack || x_r > hi + slack {
        return Err(Error::ReactionOutsideContact {
            x: x_r,
            start: lo,
            end: hi,
        });
    }
    let distribution = match scenario {
        Scenario::Pinnacle { .. } => Distribution::point(x_r, r),
        Scenario::TwoPinnacles { x1, x2 } => Distribution::two_points(x1, x2, r, x_r),
        Scenario::Shelf { x_start, x_end } | Scenario::PenetrableShelf { x_start, x_end, .. } => {
            Distribution::shelf(x_start, x_end, r, x_r)
        }
    };
    let patch_x = match scenario {
        Scenario::Pinnacle { x, .. } => x,
        _ => 0.5 * (lo + hi),
    };
    let (breadth, keel) = bottom_at(hull, patch_x);
    let (x0, x1, q0, q1) = distribution.line;
    crate::error::all_finite(
        [
            r,
            x_r,
            x0,
            x1,
            q0,
            q1,
            distribution.points[0].1,
            distribution.points[1].1,
        ],
        Field::Draft,
        t_a,
    )?;
    Ok(Equilibrium {
        hydro,
        weight: w,
        lcg: x_g,
        reaction: r,
        reaction_x: x_r,
        distribution,
        patch_length: hi - lo,
        patch_breadth: if grounding.contact_breadth > 0.0 {
            grounding.contact_breadth
        } else {
            breadth
        },
        patch_embedment: e,
        patch_x,
        patch_z: keel,
        iterations,
        residual,
    })
}

/// Breadth of the hull bottom and the keel height at x (nearest station).
fn bottom_at(hull: &Hull, x: f64) -> (f64, f64) {
    let mut best = (0, f64::INFINITY);
    for (i, xi) in hull.stations().iter().enumerate() {
        if (xi - x).abs() < best.1 {
            best = (i, (xi - x).abs());
        }
    }
    let i = best.0.min(crate::hull::MAX_STATIONS - 1);
    let z0 = hull.z[i][0];
    (2.0 * hull.y[i][0].max(hull.half_breadth(i, z0 + 1e-9)), z0)
}
