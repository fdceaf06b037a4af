//! The strip integrals: added mass, damping and exciting forces of the hull about R, with
//! surge, over a frequency × heading grid, and the per-station record the loads and the time
//! domain reuse (hydrodynamics.md §4–5).

use super::*;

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

/// The largest ξ = ω²B/2g of a frequency grid on this hull: the range each section's solver
/// is prepared for.
pub(crate) fn xi_max(cond: &Condition, omegas: &[f64]) -> f64 {
    let omega_max = omegas.iter().copied().fold(0.0, f64::max);
    omega_max * omega_max * max_beam(cond) / (2.0 * cond.env.gravity_m_s2)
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
    let a11 = surge_added_mass(cond, hi.volume)?;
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
    let a11 = surge_added_mass(cond, hi.volume)?;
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

/// The surge added mass of the condition, kg (hydrodynamics.md §3): Söding's deep-water value
/// for the displaced `volume`, and in water of finite depth the increase the bottom causes
/// ([`crate::surge::shallow_water_increase`], §3.1), in the open water's depth but never less
/// than the deepest draft and the default smallest keel gap.
pub fn surge_added_mass(cond: &Condition, volume: f64) -> Result<f64> {
    let rho = cond.env.water_density_kg_m3;
    let deep = soding_added_mass(rho, volume, cond.hull.lpp())?;
    if cond.env.is_deep() {
        return Ok(deep);
    }
    let n = cond.hull.stations().len();
    let (mut xs, mut areas) = (
        [0.0; crate::hull::MAX_STATIONS],
        [0.0; crate::hull::MAX_STATIONS],
    );
    for (i, (x, a)) in xs.iter_mut().zip(areas.iter_mut()).enumerate().take(n) {
        let (xi, _, cut) = station(cond, i);
        (*x, *a) = (xi, cut.area);
    }
    let deepest = cond.draft_aft_m.max(cond.draft_fwd_m);
    let depth = cond
        .env
        .water_depth_m
        .max(deepest * (1.0 + crate::strips::DEFAULT_MIN_GAP));
    let ratio = deep / (rho * volume);
    let increase = crate::surge::shallow_water_increase(
        rho,
        xs.get(..n).unwrap_or(&[]),
        areas.get(..n).unwrap_or(&[]),
        depth,
        ratio,
    )?;
    Ok(deep + increase)
}
