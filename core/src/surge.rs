//! Surge hydrodynamics of the whole hull (hydrodynamics.md §3, §5.3). The paper takes surge from
//! Journée's empirical "equivalent longitudinal section"; its factors could not be confirmed
//! (hydrodynamics.md §3), so ssmlp uses a public, standard pair:
//!
//! - added mass, Söding (1982): `A11 = 2.7 ρ ∇^{5/3} / L²`, frequency independent;
//! - damping, the Haskind relation on the Froude–Krylov surge force:
//!   `B11(ω) = k/(8πρg c_g) ∫_0^{2π} |X1(µ)|² dµ` (Newman 1962; ω³/(4πρg³) in deep water),
//!   consistent with the excitation, and → 0 as ω → 0 and ω → ∞;
//! - excitation `X1 = ik cos µ ∫_L ∫∫_{A(x)} p0 dA dx`, `p0 = ρgζa Z₀(z) e^{−ik(x cos µ + y sin µ)}`
//!   (hydrodynamics.md §5.3, Froude–Krylov only), Z₀ = e^{kz} in deep water and
//!   cosh k(z + h)/cosh kh in the environment's depth h (docs/finite-depth.md §3).
//!
//! For a grounded ship the soil dominates surge; these terms must only be positive and sane.

use crate::depth::Vertical;
use crate::environment::Environment;
use crate::error::{positive, Error, Field, Result};
use crate::hull::MAX_STATIONS;
use crate::linalg::C64;
use crate::section::lewis::{Angle, LewisForm, SectionShape};
use crate::special::gauss;
use core::f64::consts::{FRAC_PI_4, PI};

/// Söding's surge added mass `2.7 ρ ∇^{5/3} / L²`, kg.
pub fn soding_added_mass(water_density_kg_m3: f64, volume_m3: f64, length_m: f64) -> Result<f64> {
    positive(Field::WaterDensity, water_density_kg_m3)?;
    positive(Field::Volume, volume_m3)?;
    positive(Field::Length, length_m)?;
    let a11 = 2.7 * water_density_kg_m3 * libm::pow(volume_m3, 5.0 / 3.0) / (length_m * length_m);
    // Sizes whose product overflows (or underflows to a zero divisor) are refused, not
    // passed on as inf.
    crate::error::finite(Field::Volume, a11).map_err(|_| Error::invalid(Field::Volume, volume_m3))
}

/// The increase of the surge added mass over its deep-water value in water of depth
/// `depth_m`, by slender-body theory with the bottom's images (hydrodynamics.md §3.1):
///
/// `ΔA11 = (ρ/2π) (1 + α)² Σ_i Σ_j Q_i Q_j K(x_i − x_j)`,
/// `K(d) = 2 Σ_{n≥1} [1/√(d² + (2nh)²) − 1/(2nh)]`,
///
/// with `Q` the sources of the sectional area `areas` at the stations `xs` (its step at each
/// end, its change over each interval at the interval's middle) and `α` the deep-water ratio
/// A11/(ρ∇), which makes the far field the body's whole dipole. `depth_m` 0 is deep water
/// (no increase).
pub fn shallow_water_increase(
    water_density_kg_m3: f64,
    xs: &[f64],
    areas: &[f64],
    depth_m: f64,
    deep_ratio: f64,
) -> Result<f64> {
    positive(Field::WaterDensity, water_density_kg_m3)?;
    crate::error::finite(Field::WaterDepth, depth_m)?;
    if depth_m == 0.0 {
        return Ok(0.0);
    }
    positive(Field::WaterDepth, depth_m)?;
    let n = xs.len().min(areas.len()).min(MAX_STATIONS);
    if n < 2 {
        return Ok(0.0);
    }
    // The sources: +A at the aft end, the change over each interval at its middle, −A at
    // the forward end (they sum to zero: a closed body).
    let mut at = [0.0; MAX_STATIONS + 1];
    let mut q = [0.0; MAX_STATIONS + 1];
    let (Some(&a0), Some(&an), Some(&x0), Some(&xn)) =
        (areas.first(), areas.get(n - 1), xs.first(), xs.get(n - 1))
    else {
        return Ok(0.0);
    };
    (at[0], q[0]) = (x0, a0);
    for k in 0..n - 1 {
        if let (Some(o), Some(v), Some(w)) =
            (at.get_mut(k + 1), xs.get(k..k + 2), areas.get(k..k + 2))
        {
            *o = 0.5 * (v[0] + v[1]);
            q[k + 1] = w[1] - w[0];
        }
    }
    (at[n], q[n]) = (xn, -an);
    let mut sum = 0.0;
    for i in 0..=n {
        for j in 0..i {
            sum += 2.0 * q[i] * q[j] * image_kernel(at[i] - at[j], depth_m);
        }
    }
    let increase = water_density_kg_m3 / (2.0 * PI) * (1.0 + deep_ratio) * (1.0 + deep_ratio) * sum;
    crate::error::finite(Field::WaterDepth, increase)
}

/// Terms of the image sum taken one by one; the rest as its integral.
const IMAGE_TERMS: usize = 256;

/// `K(d) = 2 Σ_{n≥1} [1/√(d² + (2nh)²) − 1/(2nh)]`, the potential of the bottom's and the
/// lid's images of a unit source at the distance `d` along the ship, less a constant (which the
/// closed body's sources cancel). Past [`IMAGE_TERMS`] (or d/h, when more) terms the sum is its
/// integral from N + ½, `(1/2h) ln(2t / (t + √(t² + 1)))` with t = 2h(N + ½)/d.
fn image_kernel(d: f64, h: f64) -> f64 {
    let d = d.abs();
    if d == 0.0 {
        return 0.0;
    }
    let terms = IMAGE_TERMS
        .max(libm::ceil(4.0 * d / h) as usize)
        .min(1 << 16);
    let mut k = 0.0;
    for m in 1..=terms {
        let z = 2.0 * m as f64 * h;
        k += 1.0 / libm::sqrt(d * d + z * z) - 1.0 / z;
    }
    let t = 2.0 * h * (terms as f64 + 0.5) / d;
    let tail = libm::log(2.0 * t / (t + libm::sqrt(t * t + 1.0))) / (2.0 * h);
    2.0 * (k + tail)
}

/// Nodes of the contour quadrature of the section pressure integral.
const NODES: usize = 32;
/// Nodes of the pressure rule, for the callers that keep pressure weights.
pub const PRESSURE_NODES: usize = NODES;

/// The contour quadrature of [`section_pressure_integral`]: Gauss–Legendre nodes and weights
/// mapped to θ ∈ [0, π/2]. Computing the nodes costs more than one integral, so callers that
/// integrate many sections build it once.
#[derive(Debug, Clone, Copy)]
pub struct PressureRule {
    /// The Lewis map's sines and cosines at each node θ (the same for every section).
    angle: [Angle; NODES],
    weight: [f64; NODES],
    n: usize,
}

impl PressureRule {
    /// The rule (Newton iteration for the Legendre roots).
    pub fn new() -> PressureRule {
        let mut t = [0.0; NODES];
        let mut w = [0.0; NODES];
        let n = gauss::nodes_into(NODES, &mut t, &mut w);
        PressureRule {
            angle: t.map(|ti| Angle::new(FRAC_PI_4 * (ti + 1.0))),
            weight: w.map(|wi| FRAC_PI_4 * wi),
            n,
        }
    }
}

impl Default for PressureRule {
    fn default() -> Self {
        PressureRule::new()
    }
}

/// `∫∫_A e^{kz} cos(q y) dA` over a Lewis section (z up from the waterline), by Green's
/// theorem on the contour: with `F = (1 − e^{kz})/k · cos(q y)` (∂F/∂z = −e^{kz}cos qy, F = 0 on
/// the waterline), the area integral is `2 ∫_0^{π/2} F(x₂, −y₂) x₂'(θ) dθ`. Exact for any
/// admissible Lewis form, tumblehome included; `k → 0` is handled by expm1.
pub fn section_pressure_integral(lewis: &LewisForm, k: f64, q: f64) -> f64 {
    section_pressure_integral_with(&PressureRule::new(), lewis, k, q)
}

/// [`section_pressure_integral`] with a prepared rule.
pub fn section_pressure_integral_with(
    rule: &PressureRule,
    lewis: &LewisForm,
    k: f64,
    q: f64,
) -> f64 {
    let nodes = PressureNodes::new(rule, lewis);
    nodes.integral(&nodes.weights(k), q)
}

/// The nodes of the [`PressureRule`] on one Lewis section, evaluated once per section (the
/// map costs four trigonometric calls per node): abscissa x₂, depth y₂ and weight w·x₂'.
#[derive(Debug, Clone, Copy)]
pub struct PressureNodes {
    n: usize,
    x: [f64; NODES],
    y: [f64; NODES],
    wdx: [f64; NODES],
}

impl PressureNodes {
    /// The rule's nodes on `lewis`.
    pub fn new(rule: &PressureRule, lewis: &LewisForm) -> PressureNodes {
        let mut p = PressureNodes {
            n: rule.n.min(NODES),
            x: [0.0; NODES],
            y: [0.0; NODES],
            wdx: [0.0; NODES],
        };
        for (((angle, &w), (x, y)), wdx) in rule
            .angle
            .iter()
            .zip(rule.weight.iter())
            .zip(p.x.iter_mut().zip(p.y.iter_mut()))
            .zip(p.wdx.iter_mut())
            .take(rule.n)
        {
            let (x2, y2) = lewis.point_at(angle);
            (*x, *y) = (x2, y2);
            *wdx = w * lewis.tangent_at(angle).0;
        }
        p
    }

    /// The node weights w·(1 − e^{−k y₂})/k·x₂' at wavenumber `k` in deep water (→ w·y₂·x₂'
    /// as k → 0): everything of the integral but the heading.
    pub fn weights(&self, k: f64) -> [f64; NODES] {
        self.weights_in(&Vertical::Deep(k))
    }

    /// [`PressureNodes::weights`] for the wave whose vertical function is `v` (finite
    /// depth: w·∫₋y₂⁰ Z₀ dz·x₂', docs/finite-depth.md §3).
    pub fn weights_in(&self, v: &Vertical) -> [f64; NODES] {
        let mut out = [0.0; NODES];
        for ((o, &y), &wdx) in out
            .iter_mut()
            .zip(self.y.iter())
            .zip(self.wdx.iter())
            .take(self.n)
        {
            *o = wdx * v.integral_to_surface(y);
        }
        out
    }

    /// The section pressure integral (hydrodynamics.md §5.3) from `weights` (of
    /// [`PressureNodes::weights`]) at transverse wavenumber `q`: `2 Σ weight · cos(q x₂)`
    /// (no trigonometry when q = 0).
    pub fn integral(&self, weights: &[f64; NODES], q: f64) -> f64 {
        let terms = self.x.iter().zip(weights.iter()).take(self.n);
        let s: f64 = if q == 0.0 {
            terms.map(|(_, w)| w).sum()
        } else {
            // The phases of all nodes, then their cosines in one vectorised pass.
            let n = self.n.min(NODES);
            let mut phase = [0.0; NODES];
            for (p, &x) in phase.iter_mut().zip(self.x.iter()).take(n) {
                *p = q * x;
            }
            let mut cos = [0.0; NODES];
            crate::special::trig::cos_into(&phase[..n], &mut cos);
            terms.zip(cos.iter()).map(|((_, &w), &c)| w * c).sum()
        };
        2.0 * s
    }
}

/// One station of the hull for the surge integrals: position and the (grounded) section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    /// Position along the ship, m (x forward, any datum).
    pub x_m: f64,
    /// The section at that station.
    pub shape: SectionShape,
}

/// The stations of a hull, by index (so that callers with arrays of positions and shapes,
/// such as the C ABI, need not copy them).
pub trait Stations {
    /// Number of stations.
    fn len(&self) -> usize;
    /// True when there are none.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Station `i` (< len).
    fn station(&self, i: usize) -> Station;
}

impl Stations for [Station] {
    fn len(&self) -> usize {
        <[Station]>::len(self)
    }
    fn station(&self, i: usize) -> Station {
        self.get(i).copied().unwrap_or(Station {
            x_m: f64::NAN,
            shape: SectionShape {
                beam_m: 0.0,
                draft_m: 0.0,
                area_m2: 0.0,
            },
        })
    }
}

/// Fitted Lewis form of a wet station, or None for a dry one.
fn lewis_of(s: &Station, i: usize) -> Result<Option<LewisForm>> {
    s.shape.validate().map_err(|e| e.at_index(i))?;
    if s.shape.is_dry() {
        Ok(None)
    } else {
        LewisForm::fit(&s.shape)
            .map(Some)
            .map_err(|e| e.at_index(i))
    }
}

fn check_stations<S: Stations + ?Sized>(stations: &S) -> Result<()> {
    let mut prev = f64::NEG_INFINITY;
    for i in 0..stations.len() {
        let x = stations.station(i).x_m;
        if !(x.is_finite() && x > prev) {
            return Err(Error::Invalid {
                field: Field::StationPosition,
                index: i as u32,
                value: x,
            });
        }
        prev = x;
    }
    Ok(())
}

/// The Froude–Krylov surge exciting force per unit wave amplitude, N/m, at heading `mu_rad`
/// (hydrodynamics.md §5.3), phase relative to the crest at x = 0; trapezoidal rule over the
/// stations (the strip theory's rule). Stations strictly increasing in x.
pub fn surge_exciting_force<S: Stations + ?Sized>(
    env: &Environment,
    stations: &S,
    omega_rad_s: f64,
    mu_rad: f64,
) -> Result<C64> {
    surge_exciting_force_with(&PressureRule::new(), env, stations, omega_rad_s, mu_rad)
}

/// [`surge_exciting_force`] with a prepared contour rule.
fn surge_exciting_force_with<S: Stations + ?Sized>(
    rule: &PressureRule,
    env: &Environment,
    stations: &S,
    omega_rad_s: f64,
    mu_rad: f64,
) -> Result<C64> {
    env.validate()?;
    positive(Field::Frequency, omega_rad_s)?;
    check_stations(stations)?;
    let station = |i: usize| -> Result<(f64, Option<LewisForm>)> {
        let s = stations.station(i);
        Ok((s.x_m, lewis_of(&s, i)?))
    };
    force_over(rule, env, stations.len(), station, omega_rad_s, mu_rad)
}

/// The trapezoidal FK surge integral over `n` stations given as (x, fitted form or None).
fn force_over(
    rule: &PressureRule,
    env: &Environment,
    n: usize,
    station: impl Fn(usize) -> Result<(f64, Option<LewisForm>)>,
    omega_rad_s: f64,
    mu_rad: f64,
) -> Result<C64> {
    let v = Vertical::in_water(env, omega_rad_s)?;
    let k = v.k();
    let (kc, ks) = (k * libm::cos(mu_rad), k * libm::sin(mu_rad));
    let mut total = C64::new(0.0, 0.0);
    let mut prev: Option<(f64, C64)> = None;
    for i in 0..n {
        let (x, lewis) = station(i)?;
        let f = match lewis {
            Some(l) => {
                let nodes = PressureNodes::new(rule, &l);
                crate::linalg::cmath::polar(nodes.integral(&nodes.weights_in(&v), ks), -kc * x)
            }
            None => C64::new(0.0, 0.0),
        };
        if let Some((x0, f0)) = prev {
            total += (f0 + f) * (0.5 * (x - x0));
        }
        prev = Some((x, f));
    }
    let rho_g = env.water_density_kg_m3 * env.gravity_m_s2;
    let f = C64::new(0.0, kc * rho_g) * total;
    // Sections or stations so large that the integral overflows are refused, not passed on.
    crate::error::all_finite(
        [f.re, f.im],
        Field::SectionBeam,
        crate::linalg::cmath::abs(f),
    )?;
    Ok(f)
}

/// Stations with their Lewis forms fitted once, for the many surge integrals of a frequency
/// × heading sweep (the Haskind damping alone takes 37 headings per frequency).
#[derive(Debug, Clone, Copy)]
pub struct FittedStations {
    n: usize,
    x: [f64; MAX_STATIONS],
    lewis: [Option<LewisForm>; MAX_STATIONS],
}

impl FittedStations {
    /// Fit every station (at most `hull::MAX_STATIONS`), strictly increasing in x.
    pub fn fit<S: Stations + ?Sized>(stations: &S) -> Result<FittedStations> {
        check_stations(stations)?;
        if stations.len() > MAX_STATIONS {
            return Err(Error::invalid(Field::Count, stations.len() as f64));
        }
        let mut out = FittedStations {
            n: stations.len(),
            x: [0.0; MAX_STATIONS],
            lewis: [None; MAX_STATIONS],
        };
        let n = out.n;
        for ((i, x), l) in out
            .x
            .iter_mut()
            .enumerate()
            .zip(out.lewis.iter_mut())
            .take(n)
        {
            let s = stations.station(i);
            *x = s.x_m;
            *l = lewis_of(&s, i)?;
        }
        Ok(out)
    }

    fn at(&self, i: usize) -> Result<(f64, Option<LewisForm>)> {
        match (self.x.get(i), self.lewis.get(i)) {
            (Some(&x), Some(&l)) => Ok((x, l)),
            _ => Err(Error::invalid(Field::Count, i as f64)),
        }
    }

    /// [`surge_exciting_force`] on the fitted stations.
    pub fn exciting_force(
        &self,
        rule: &PressureRule,
        env: &Environment,
        omega_rad_s: f64,
        mu_rad: f64,
    ) -> Result<C64> {
        env.validate()?;
        positive(Field::Frequency, omega_rad_s)?;
        force_over(rule, env, self.n, |i| self.at(i), omega_rad_s, mu_rad)
    }

    /// [`haskind_surge_damping`] on the fitted stations, stations outermost: each section's
    /// contour nodes are evaluated once per frequency and serve all the headings (only
    /// cos(q y) depends on the heading). Same rule, same result to round-off.
    pub fn haskind_damping(
        &self,
        rule: &PressureRule,
        env: &Environment,
        omega_rad_s: f64,
    ) -> Result<f64> {
        env.validate()?;
        positive(Field::Frequency, omega_rad_s)?;
        const H: usize = MAX_HEADINGS / 2 + 1;
        let v = Vertical::in_water(env, omega_rad_s)?;
        let k = v.k();
        let (length, beam) = self.extent();
        let m = haskind_headings(k, length, beam);
        let nh = m / 2 + 1;
        // k cos µ and k sin µ of the rule's headings 0..=π (the rest of the arrays unused).
        let (mut kc, mut ks) = ([0.0; H], [0.0; H]);
        for (i, (c, s)) in kc.iter_mut().zip(ks.iter_mut()).enumerate().take(nh) {
            let mu = haskind_heading(i, m);
            (*c, *s) = (k * libm::cos(mu), k * libm::sin(mu));
        }
        let zero = C64::new(0.0, 0.0);
        let mut total = [zero; H];
        let mut prev: Option<(f64, [C64; H])> = None;
        for i in 0..self.n {
            let (x, lewis) = self.at(i)?;
            let mut f = [zero; H];
            if let Some(l) = lewis {
                // The section's nodes and weights w·(1 − e^{−k y₂})/k·x₂', once per frequency.
                let nodes = PressureNodes::new(rule, &l);
                let weights = nodes.weights_in(&v);
                // The pressure integral depends on the heading through sin µ only, and
                // sin µ = sin(π − µ): compute it for 0 ≤ µ ≤ π/2 and mirror.
                let mut p = [0.0; H];
                for (h, &q) in ks.iter().enumerate().take(m / 4 + 1) {
                    let v = nodes.integral(&weights, q);
                    for j in [h, nh - 1 - h] {
                        if let Some(slot) = p.get_mut(j) {
                            *slot = v;
                        }
                    }
                }
                // p e^{−ikx cos µ} for every heading, the phases in one vectorised pass.
                let phase: [f64; H] = core::array::from_fn(|h| -kc[h] * x);
                let (mut sin, mut cos) = ([0.0; H], [0.0; H]);
                crate::special::trig::sincos_into(&phase[..nh], &mut sin, &mut cos);
                for (((fh, &ph), &s), &c) in f.iter_mut().zip(p.iter()).zip(&sin).zip(&cos).take(nh)
                {
                    *fh = C64::new(ph * c, ph * s);
                }
            }
            if let Some((x0, f0)) = prev {
                for ((t, a), b) in total.iter_mut().zip(f0.iter()).zip(f.iter()).take(nh) {
                    *t += (*a + *b) * (0.5 * (x - x0));
                }
            }
            prev = Some((x, f));
        }
        let rho_g = env.water_density_kg_m3 * env.gravity_m_s2;
        haskind_sum(env, omega_rad_s, m, |h, _| {
            match (total.get(h), kc.get(h)) {
                (Some(t), Some(c)) => Ok(C64::new(0.0, c * rho_g) * t),
                _ => Err(Error::invalid(Field::Count, h as f64)),
            }
        })
    }

    /// Length over the stations and the largest beam, m (the Haskind rule's scale).
    fn extent(&self) -> (f64, f64) {
        let xs = self.x.get(..self.n).unwrap_or(&[]);
        let length = match (xs.first(), xs.last()) {
            (Some(a), Some(b)) => b - a,
            _ => 0.0,
        };
        let beam = self
            .lewis
            .iter()
            .take(self.n)
            .flatten()
            .fold(0.0, |b: f64, l| b.max(l.beam));
        (length, beam)
    }
}

/// Most headings of the Haskind integral.
const MAX_HEADINGS: usize = 256;

/// Headings of the Haskind integral's trapezoidal rule at wave number `k` on a hull of
/// `length` and largest `beam` (m). The integrand |X1(µ)|² is periodic and, through the
/// phases k x cos µ and k y sin µ over the hull, band-limited to about k(L + B) Fourier
/// modes; the rule is exact for fewer modes than it has points. So k(L + B) + 32 (the
/// Bessel tails beyond the band), a multiple of 4 (0, π/2 and π are nodes, for the
/// symmetries), at least 16, at most [`MAX_HEADINGS`]: B11 agrees with twice the headings
/// to 1e-12 (test `haskind_heading_count_is_converged`, a 54 m barge and a 120 m hull up to
/// 4 rad/s), where a fixed 72 headings was 8 % off for the barge at 4 rad/s. Above the cap,
/// k(L + B) > 224 (a 120 m ship beyond about 4 rad/s, where surge radiates next to
/// nothing), the rule is the cap's and B11 is approximate.
fn haskind_headings(k: f64, length: f64, beam: f64) -> usize {
    let modes = k * (length.max(0.0) + beam.max(0.0)) + 32.0;
    if !modes.is_finite() || modes >= MAX_HEADINGS as f64 {
        return MAX_HEADINGS;
    }
    let m = libm::ceil(modes / 4.0) as usize * 4;
    m.clamp(16, MAX_HEADINGS)
}

/// Surge radiation damping by the Haskind relation, kg/s:
/// `B11 = k/(8πρg c_g) ∫_0^{2π} |X1(µ)|² dµ` in the environment's depth.
pub fn haskind_surge_damping<S: Stations + ?Sized>(
    env: &Environment,
    stations: &S,
    omega_rad_s: f64,
) -> Result<f64> {
    env.validate()?;
    positive(Field::Frequency, omega_rad_s)?;
    let rule = PressureRule::new();
    check_stations(stations)?;
    let n = stations.len();
    let length = if n > 0 {
        stations.station(n - 1).x_m - stations.station(0).x_m
    } else {
        0.0
    };
    let beam = (0..n).fold(0.0, |b: f64, i| b.max(stations.station(i).shape.beam_m));
    let m = haskind_headings(Vertical::in_water(env, omega_rad_s)?.k(), length, beam);
    haskind_sum(env, omega_rad_s, m, |_, mu| {
        surge_exciting_force_with(&rule, env, stations, omega_rad_s, mu)
    })
}

/// Heading `i` of the Haskind rule of `m` headings, rad.
fn haskind_heading(i: usize, m: usize) -> f64 {
    2.0 * PI * i as f64 / m as f64
}

/// `ω³/(4πρg³) ∫_0^{2π} |X1(µ)|² dµ` by the trapezoidal rule on `m` headings (even), with
/// `force(i, µ_i)` the surge force at heading `i`.
fn haskind_sum(
    env: &Environment,
    omega_rad_s: f64,
    m: usize,
    force: impl Fn(usize, f64) -> Result<C64>,
) -> Result<f64> {
    // Lewis sections are port–starboard symmetric, so |X1(µ)| = |X1(2π − µ)|: sum the
    // headings 0..=π and count the interior ones twice (halves the work, same rule).
    let mut sum = 0.0;
    for i in 0..=m / 2 {
        let twice = if i == 0 || i == m / 2 { 1.0 } else { 2.0 };
        sum += twice * force(i, haskind_heading(i, m))?.norm_sqr();
    }
    let integral = sum * 2.0 * PI / m as f64;
    let (rho, g) = (env.water_density_kg_m3, env.gravity_m_s2);
    // Newman's relation B = k/(8πρg c_g) ∫|X|² dµ (docs/finite-depth.md §3); in deep water
    // k = ω²/g, c_g = g/2ω give ω³/(4πρg³).
    let v = Vertical::in_water(env, omega_rad_s)?;
    let b11 = v.k() / (8.0 * PI * rho * g * v.group_velocity(omega_rad_s)) * integral;
    crate::error::finite(Field::SectionBeam, b11)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn semicircle(r: f64) -> SectionShape {
        SectionShape {
            beam_m: 2.0 * r,
            draft_m: r,
            area_m2: 0.5 * PI * r * r,
        }
    }

    /// Independent oracle: ∫∫ e^{kz} cos(qy) dA over the half disc as an area integral in
    /// polar coordinates (80 × 80 Gauss points; not the contour route of the code).
    fn half_disc_integral(r: f64, k: f64, q: f64) -> f64 {
        let mut t = [0.0; 80];
        let mut w = [0.0; 80];
        let n = gauss::nodes_into(80, &mut t, &mut w);
        let mut s = 0.0;
        for i in 0..n {
            let rho = 0.5 * r * (t[i] + 1.0);
            for j in 0..n {
                let phi = PI + 0.5 * PI * (t[j] + 1.0); // lower half plane
                let (y, z) = (rho * libm::cos(phi), rho * libm::sin(phi));
                s += w[i] * w[j] * libm::exp(k * z) * libm::cos(q * y) * rho;
            }
        }
        s * (0.5 * r) * (0.5 * PI)
    }

    #[test]
    fn fitted_stations_give_the_same_surge_integrals() {
        // The station-outer Haskind loop and the fitted excitation are rearrangements of the
        // same sums: equal to round-off (1e-12 relative).
        let env = Environment::default();
        let st: [Station; 9] = core::array::from_fn(|i| Station {
            x_m: 6.0 * i as f64,
            shape: SectionShape {
                beam_m: 10.0 + i as f64,
                draft_m: 3.0 + 0.2 * i as f64,
                area_m2: (10.0 + i as f64) * (3.0 + 0.2 * i as f64) * 0.85,
            },
        });
        let fitted = FittedStations::fit(&st[..]).unwrap();
        let rule = PressureRule::new();
        for w in [0.2, 0.9, 2.3] {
            let a = haskind_surge_damping(&env, &st[..], w).unwrap();
            let b = fitted.haskind_damping(&rule, &env, w).unwrap();
            assert!((a - b).abs() <= 1e-12 * a.abs(), "{a} {b}");
            for mu in [0.0, 0.8, 2.9] {
                let a = surge_exciting_force(&env, &st[..], w, mu).unwrap();
                let b = fitted.exciting_force(&rule, &env, w, mu).unwrap();
                assert!((a - b).norm() <= 1e-12 * a.norm().max(1e-300));
            }
        }
    }

    /// A box's stations and areas: 41 stations over L, area B·T.
    fn box_areas(l: f64, b: f64, t: f64) -> ([f64; 41], [f64; 41]) {
        let xs = core::array::from_fn(|i| -0.5 * l + l * i as f64 / 40.0);
        (xs, [b * t; 41])
    }

    #[test]
    fn the_image_kernel_is_its_sum() {
        // The kernel's tail is the sum's integral from N + 1/2: against 2^20 terms summed
        // one by one, 1e-9 of the kernel (the midpoint rule's error is O(f''(N))).
        for (d, h) in [(0.5, 3.0), (54.0, 3.3), (54.0, 30.0), (10.0, 0.5)] {
            let mut brute = 0.0;
            for m in (1..=(1u32 << 20)).rev() {
                let z = 2.0 * f64::from(m) * h;
                brute += 1.0 / (d * d + z * z).sqrt() - 1.0 / z;
            }
            // The terms past 2^20 are −d²/(16 h³ n³) to first order.
            let rest = -d * d / (16.0 * h * h * h) / (2.0 * (f64::from(1u32 << 20)).powi(2));
            let brute = 2.0 * (brute + rest);
            let k = image_kernel(d, h);
            assert!(
                (k - brute).abs() <= 1e-9 * brute.abs(),
                "d {d} h {h}: {k} vs {brute}"
            );
        }
    }

    #[test]
    fn shallow_water_surge_added_mass_has_its_limits() {
        // hydrodynamics.md §3.1 on the paper's barge (54 × 18 × 2.74 m): none in deep water;
        // deep finite water is the far field of the body's dipole and its images,
        // ρ (1 + α)² ζ(3) ∇² / (8π h³), within 1 % at h = 20 L (the next term is O((L/h)²));
        // positive and growing as the water shoals.
        let (l, b, t) = (54.0, 18.0, 2.74);
        let (xs, areas) = box_areas(l, b, t);
        let rho = 1025.0;
        let volume = l * b * t;
        let alpha = soding_added_mass(rho, volume, l).unwrap() / (rho * volume);
        assert_eq!(
            shallow_water_increase(rho, &xs, &areas, 0.0, alpha).unwrap(),
            0.0
        );
        let zeta3 = 1.202_056_903_159_594_3;
        let h = 20.0 * l;
        let far = rho * (1.0 + alpha).powi(2) * zeta3 * volume * volume / (8.0 * PI * h.powi(3));
        let got = shallow_water_increase(rho, &xs, &areas, h, alpha).unwrap();
        assert!((got / far - 1.0).abs() < 0.01, "{got} vs {far}");
        let mut last = 0.0;
        for ratio in [10.0, 5.0, 2.0, 1.5, 1.2, 1.05] {
            let da = shallow_water_increase(rho, &xs, &areas, ratio * t, alpha).unwrap();
            assert!(da > last, "h/T {ratio}: {da} after {last}");
            last = da;
        }
        assert!(shallow_water_increase(rho, &xs, &areas, -1.0, alpha).is_err());
    }

    #[test]
    fn pressure_integral_of_a_semicircle_matches_direct_quadrature() {
        let r = 3.0;
        let lewis = LewisForm::fit(&semicircle(r)).unwrap();
        for (k, q) in [(0.0, 0.0), (0.05, 0.0), (0.3, 0.2), (1.0, 0.7), (2.0, 2.0)] {
            let got = section_pressure_integral(&lewis, k, q);
            let want = half_disc_integral(r, k, q);
            // Both are Gauss rules on smooth integrands: agreement to 1e-11.
            assert!(
                (got - want).abs() <= 1e-11 * want.abs().max(1e-3),
                "k {k} q {q}: {got} vs {want}"
            );
        }
        // k → 0, q = 0: the area.
        assert!((section_pressure_integral(&lewis, 0.0, 0.0) - 0.5 * PI * r * r).abs() < 1e-12);
    }

    fn box_hull(l: f64, b: f64, t: f64, n: usize) -> heapless_stations::Stations {
        heapless_stations::Stations::new(l, b, t, n)
    }

    /// A fixed-size station list for the tests (no allocation in the core).
    mod heapless_stations {
        use super::*;
        pub struct Stations {
            pub s: [Station; 41],
            pub n: usize,
        }
        impl Stations {
            pub fn new(l: f64, b: f64, t: f64, n: usize) -> Stations {
                let shape = SectionShape {
                    beam_m: b,
                    draft_m: t,
                    area_m2: b * t,
                };
                let mut s = [Station { x_m: 0.0, shape }; 41];
                for (i, st) in s.iter_mut().enumerate().take(n) {
                    st.x_m = -0.5 * l + l * i as f64 / (n - 1) as f64;
                }
                Stations { s, n }
            }
            pub fn slice(&self) -> &[Station] {
                &self.s[..self.n]
            }
        }
    }

    #[test]
    fn low_frequency_surge_force_is_the_pressure_gradient_on_the_volume() {
        // k → 0: X1 → ik cos µ ρ g ∇ (the FK force of a uniform horizontal pressure gradient).
        let env = Environment::default();
        let h = box_hull(54.0, 18.0, 2.737, 41);
        let omega = 0.02;
        let k = env.deep_water_wave_number(omega);
        let x = surge_exciting_force(&env, h.slice(), omega, 0.0).unwrap();
        let volume = 54.0 * 18.0 * 2.737;
        let want = k * env.water_density_kg_m3 * env.gravity_m_s2 * volume;
        assert!((x.im / want - 1.0).abs() < 1e-3 && x.re.abs() < 1e-3 * want);
        // Beam seas: no surge force.
        let xb = surge_exciting_force(&env, h.slice(), 0.7, core::f64::consts::FRAC_PI_2).unwrap();
        assert!(xb.norm() <= 1e-9 * want.max(1.0) * 1e3);
    }

    #[test]
    fn haskind_damping_vanishes_at_both_ends_and_is_positive() {
        let env = Environment::default();
        let h = box_hull(54.0, 18.0, 2.737, 41);
        let mut prev = 0.0;
        let mut peak = 0.0f64;
        for omega in [0.05, 0.2, 0.5, 0.8, 1.2, 2.0, 3.0, 5.0] {
            let b = haskind_surge_damping(&env, h.slice(), omega).unwrap();
            assert!(b >= 0.0);
            peak = peak.max(b);
            prev = b;
        }
        let low = haskind_surge_damping(&env, h.slice(), 0.05).unwrap();
        assert!(
            low < 1e-3 * peak && prev < 1e-2 * peak,
            "low {low:e} high {prev:e} peak {peak:e}"
        );
    }

    #[test]
    fn soding_formula() {
        let a = soding_added_mass(1025.0, 2663.0, 54.0).unwrap();
        let want = 2.7 * 1025.0 * libm::pow(2663.0, 5.0 / 3.0) / (54.0 * 54.0);
        assert!((a - want).abs() <= 1e-12 * want);
        assert!(soding_added_mass(1025.0, -1.0, 54.0).is_err());
    }

    #[test]
    fn stations_must_increase() {
        let env = Environment::default();
        let mut h = box_hull(54.0, 18.0, 2.737, 5);
        h.s[3].x_m = h.s[1].x_m;
        assert!(matches!(
            surge_exciting_force(&env, h.slice(), 1.0, 0.0),
            Err(Error::Invalid { index: 3, .. })
        ));
    }

    #[test]
    fn haskind_heading_count_is_converged() {
        // The adaptive rule against twice as many headings (the band-limit argument of
        // haskind_headings), on the box barge and a long slender hull, ω = 0.5–4 rad/s (the
        // long hull at 4 rad/s is at the cap, k(L + B) = 222); and the fitted-stations path
        // equals the generic one.
        let env = Environment::default();
        let rule = PressureRule::new();
        for h in [
            box_hull(54.0, 18.0, 2.737, 41),
            box_hull(120.0, 16.0, 6.5, 41),
        ] {
            let (length, beam) = (h.s[h.n - 1].x_m - h.s[0].x_m, h.s[0].shape.beam_m);
            let fitted = FittedStations::fit(h.slice()).unwrap();
            for omega in [0.5, 1.0, 2.0, 3.0, 3.5, 4.0] {
                let k = env.deep_water_wave_number(omega);
                let m = haskind_headings(k, length, beam);
                let b = haskind_surge_damping(&env, h.slice(), omega).unwrap();
                let fine = haskind_sum(&env, omega, (2 * m).min(2 * MAX_HEADINGS), |_, mu| {
                    surge_exciting_force_with(&rule, &env, h.slice(), omega, mu)
                })
                .unwrap();
                assert!(
                    (b - fine).abs() <= 1e-12 * fine.abs(),
                    "ω {omega}: {b} vs {fine}"
                );
                let bf = fitted.haskind_damping(&rule, &env, omega).unwrap();
                assert!((bf - b).abs() <= 1e-12 * b.abs(), "ω {omega}: {bf} vs {b}");
            }
        }
    }
}
