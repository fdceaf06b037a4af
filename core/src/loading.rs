//! The ship's loading: mass along the hull, KG and radii of gyration (docs/statics.md §2).
//!
//! Mass is stored per interval between consecutive hull stations (kg/m, constant within an
//! interval): blocks of cargo, tanks and lightweight spread over intervals exactly, and the
//! still-water loads integrate it exactly alongside the piecewise-linear buoyancy.

use crate::environment::Environment;
use crate::error::{finite, positive, Error, Field, Result};
use crate::hull::{Hull, MAX_STATIONS};

/// Length from the first to the last station.
fn span(hull: &Hull) -> f64 {
    let xs = hull.stations();
    xs.last().copied().unwrap_or(0.0) - xs.first().copied().unwrap_or(0.0)
}

/// Mass distribution and inertia of the ship.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loading {
    /// Mass per unit length in interval i (between stations i and i+1), kg/m, ≥ 0.
    pub mass_per_length: [f64; MAX_STATIONS],
    /// Height of the centre of gravity above the baseline, m.
    pub kg: f64,
    /// Radii of gyration about the centre of gravity, m: roll, pitch, yaw.
    pub gyradius: [f64; 3],
}

impl Loading {
    /// No mass yet, KG and radii as given (then add items).
    pub fn empty(kg: f64, gyradius: [f64; 3]) -> Loading {
        Loading {
            mass_per_length: [0.0; MAX_STATIONS],
            kg,
            gyradius,
        }
    }

    /// `mass` spread uniformly from the first to the last station.
    pub fn uniform(hull: &Hull, mass: f64, kg: f64, gyradius: [f64; 3]) -> Result<Loading> {
        hull.validate()?;
        positive(Field::Mass, mass)?;
        let len = span(hull);
        let mut l = Loading::empty(kg, gyradius);
        for w in l
            .mass_per_length
            .iter_mut()
            .take(hull.stations().len().saturating_sub(1))
        {
            *w = mass / len;
        }
        l.validate(hull)?;
        Ok(l)
    }

    /// Weight equal to the free-floating displacement at drafts `t_a`, `t_f`, spread
    /// uniformly along the length (`uniform` true, the paper's barge) or in proportion to the
    /// buoyancy (interval mean of the sectional area; a ship in calm-water balance at those
    /// drafts up to the interval discretisation).
    pub fn displacement_at(
        hull: &Hull,
        env: &Environment,
        t_a: f64,
        t_f: f64,
        uniform: bool,
        kg: f64,
        gyradius: [f64; 3],
    ) -> Result<Loading> {
        let h = hull.hydrostatics(env, t_a, t_f)?;
        if uniform {
            return Loading::uniform(hull, h.displacement, kg, gyradius);
        }
        let mut l = Loading::empty(kg, gyradius);
        for ((i, _, _), w) in hull.intervals().zip(l.mass_per_length.iter_mut()) {
            let (a0, a1) = (
                hull.section_at(i, t_a, t_f).area,
                hull.section_at(i + 1, t_a, t_f).area,
            );
            *w = env.water_density_kg_m3 * 0.5 * (a0 + a1);
        }
        l.validate(hull)?;
        Ok(l)
    }

    /// Add `mass` (kg; negative removes) spread uniformly over [x_start, x_end] (m), split
    /// over the intervals it overlaps (exact mass; the moment is exact for items that span
    /// whole intervals).
    pub fn add_item(&mut self, hull: &Hull, mass: f64, x_start: f64, x_end: f64) -> Result<()> {
        hull.validate()?;
        self.validate_parts(hull)?;
        finite(Field::Mass, mass)?;
        let xs = hull.stations();
        let (lo, hi) = (
            xs.first().copied().unwrap_or(0.0),
            xs.last().copied().unwrap_or(0.0),
        );
        if !(x_start.is_finite() && x_end.is_finite() && x_end > x_start)
            || x_start < lo
            || x_end > hi
        {
            return Err(Error::invalid(Field::ContactPosition, x_start));
        }
        let q = mass / (x_end - x_start);
        let mut next = self.mass_per_length;
        for ((_, x0, x1), w) in hull.intervals().zip(next.iter_mut()) {
            let overlap = f64::min(x_end, x1) - f64::max(x_start, x0);
            if overlap > 0.0 {
                *w += q * overlap / (x1 - x0);
            }
        }
        // Only the hull's intervals carry mass; the slots beyond them are cleared.
        let n = hull.intervals().count();
        for w in next.iter_mut().skip(n) {
            *w = 0.0;
        }
        crate::error::all_finite(next.iter().copied(), Field::Mass, mass)?;
        self.mass_per_length = next;
        Ok(())
    }

    /// Check against the hull: finite, non-negative masses, some mass, KG and radii > 0.
    pub fn validate(&self, hull: &Hull) -> Result<()> {
        self.validate_parts(hull)?;
        positive(Field::Mass, self.total_mass(hull))?;
        Ok(())
    }

    /// [`Loading::validate`] without "some mass": an empty loading that items fill.
    fn validate_parts(&self, hull: &Hull) -> Result<()> {
        for (i, w) in self
            .mass_per_length
            .iter()
            .take(hull.stations().len().saturating_sub(1))
            .enumerate()
        {
            if !(w.is_finite() && *w >= 0.0) {
                return Err(Error::Invalid {
                    field: Field::Mass,
                    index: i as u32,
                    value: *w,
                });
            }
        }
        positive(Field::CentreOfGravity, self.kg)?;
        for r in self.gyradius {
            positive(Field::CentreOfGravity, r)?;
        }
        Ok(())
    }

    /// Total mass, kg.
    pub fn total_mass(&self, hull: &Hull) -> f64 {
        hull.intervals()
            .zip(self.mass_per_length.iter())
            .map(|((_, x0, x1), w)| w * (x1 - x0))
            .sum()
    }

    /// Longitudinal centre of gravity, m (x datum).
    pub fn lcg(&self, hull: &Hull) -> f64 {
        let m: f64 = self.total_mass(hull);
        if m <= 0.0 {
            return 0.0;
        }
        hull.intervals()
            .zip(self.mass_per_length.iter())
            .map(|((_, x0, x1), w)| w * (x1 - x0) * 0.5 * (x0 + x1))
            .sum::<f64>()
            / m
    }

    /// Radius of gyration about the longitudinal centre of gravity of the mass distribution
    /// itself, m: `sqrt(Σ m_j [h³/12 + h (x_j − x_G)²] / M)` over the intervals (exact for
    /// mass constant per interval). A pitch or yaw radius consistent with this loading, so
    /// that the rigid-body inertia and the sectional-load inertia agree (hydrodynamics.md §8 closure).
    pub fn longitudinal_gyradius(&self, hull: &Hull) -> f64 {
        let m = self.total_mass(hull);
        if m <= 0.0 {
            return 0.0;
        }
        let xg = self.lcg(hull);
        let i: f64 = hull
            .intervals()
            .zip(self.mass_per_length.iter())
            .map(|((_, x0, x1), w)| {
                let h = x1 - x0;
                let d = 0.5 * (x0 + x1) - xg;
                w * (h * h * h / 12.0 + h * d * d)
            })
            .sum();
        libm::sqrt(i / m)
    }
}
