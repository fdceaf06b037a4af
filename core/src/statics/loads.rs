//! Still-water shear and bending along the hull (hydrodynamics.md §8, statics.md §2.6):
//! `q(x) = ρ g A(x) − g m(x) + r(x)` (positive up), `V(x0) = ∫_{x_a}^{x0} q dx` and
//! `M(x0) = ∫_{x_a}^{x0} (x − x0) q dx`: hogging positive, sagging negative (the rule
//! convention of statics.md §4). Every piece is integrated exactly: buoyancy linear between
//! stations, mass per interval constant, reaction as points and a linear line load.

use super::distribution::Distribution;
use super::grounding::Equilibrium;
use crate::environment::Environment;
use crate::error::Result;
use crate::hull::{linear_moments, Hull, MAX_STATIONS};
use crate::loading::Loading;

/// Shear force and bending moment at every station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StillWaterLoads {
    /// Stations used.
    pub n: usize,
    /// Shear force at each station, N.
    pub shear: [f64; MAX_STATIONS],
    /// Bending moment at each station, N·m (hogging positive).
    pub moment: [f64; MAX_STATIONS],
    /// Shear left at the forward end relative to the weight (should be ~0).
    pub closure_shear: f64,
    /// Moment left at the forward end relative to W·Lpp (should be ~0).
    pub closure_moment: f64,
    /// Station index of the largest |M|.
    pub max_index: usize,
}

impl StillWaterLoads {
    /// The largest |M| with its sign, N·m.
    pub fn max_moment(&self) -> f64 {
        self.moment[self.max_index.min(MAX_STATIONS - 1)]
    }
}

/// Integrate a load made of a per-station linear part `lin[i]` (N/m), a per-interval constant
/// part `con[i]` (N/m) and a reaction distribution, giving V and M at every station.
pub fn integrate(
    hull: &Hull,
    lin: &[f64; MAX_STATIONS],
    con: &[f64; MAX_STATIONS],
    reaction: &Distribution,
    scale_force: f64,
) -> StillWaterLoads {
    let xs = hull.stations();
    let n = xs.len();
    let mut out = StillWaterLoads {
        n,
        shear: [0.0; MAX_STATIONS],
        moment: [0.0; MAX_STATIONS],
        closure_shear: 0.0,
        closure_moment: 0.0,
        max_index: 0,
    };
    let (mut v, mut m) = (0.0, 0.0);
    // Points at the first station count in the first interval.
    for (k, x0, x1) in hull.intervals() {
        let (Some(&l0), Some(&l1), Some(&ck)) = (lin.get(k), lin.get(k + 1), con.get(k)) else {
            break;
        };
        let h = x1 - x0;
        let mut iv = 0.0; // ∫ q over the interval
        let mut im = 0.0; // ∫ (x − x1) q over the interval
        let lm = linear_moments(x0, x1, l0, l1);
        iv += lm[0];
        im += lm[1] - x1 * lm[0];
        iv += ck * h;
        im += -0.5 * ck * h * h;
        for &(xp, f) in reaction.points.iter() {
            let inside = if k == 0 {
                xp >= x0 && xp <= x1
            } else {
                xp > x0 && xp <= x1
            };
            if f != 0.0 && inside {
                iv += f;
                im += f * (xp - x1);
            }
        }
        let (a, b, _, _) = reaction.line;
        let (lo, hi) = (f64::max(a, x0), f64::min(b, x1));
        if hi > lo {
            let rm = linear_moments(lo, hi, reaction.q_at(lo), reaction.q_at(hi));
            iv += rm[0];
            im += rm[1] - x1 * rm[0];
        }
        // M(x1) = M(x0) − h V(x0) + ∫ (x − x1) q over the interval.
        m = m - h * v + im;
        v += iv;
        if let (Some(sv), Some(sm)) = (out.shear.get_mut(k + 1), out.moment.get_mut(k + 1)) {
            *sv = v;
            *sm = m;
        }
    }
    let lpp = hull.lpp();
    if scale_force != 0.0 {
        out.closure_shear = v / scale_force;
        out.closure_moment = m / (scale_force * lpp);
    }
    let mut best = 0.0f64;
    for (i, m) in out.moment.iter().take(n).enumerate() {
        if m.abs() > best {
            best = m.abs();
            out.max_index = i;
        }
    }
    out
}

/// Still-water loads of the grounded ship: buoyancy at the grounded waterline, the weight,
/// and the ground reaction as distributed by the equilibrium.
pub fn still_water_loads(
    hull: &Hull,
    loading: &Loading,
    env: &Environment,
    eq: &Equilibrium,
) -> Result<StillWaterLoads> {
    hull.validate()?;
    loading.validate(hull)?;
    env.validate()?;
    eq.validate()?;
    let rho_g = env.water_density_kg_m3 * env.gravity_m_s2;
    let mut lin = [0.0; MAX_STATIONS];
    let mut con = [0.0; MAX_STATIONS];
    let (ta, tf) = (eq.hydro.draft_aft, eq.hydro.draft_fwd);
    for (i, l) in lin.iter_mut().enumerate().take(hull.stations().len()) {
        *l = rho_g * hull.section_at(i, ta, tf).area;
    }
    for (c, w) in con.iter_mut().zip(loading.mass_per_length.iter()) {
        *c = -env.gravity_m_s2 * w;
    }
    let loads = integrate(hull, &lin, &con, &eq.distribution, eq.weight);
    crate::error::all_finite(
        loads
            .moment
            .iter()
            .chain(loads.shear.iter())
            .copied()
            .chain([loads.closure_shear, loads.closure_moment]),
        crate::Field::Mass,
        eq.weight,
    )?;
    Ok(loads)
}
