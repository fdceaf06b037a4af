//! Hull geometry and exact rigid-body hydrostatics by integrating the offsets
//! (statics.md §1; conventions.md §2 "Hull data").
//!
//! Stations at x (m, forward, from a datum the user names) carry offsets: half-breadth y
//! against height z above the baseline (keel), both piecewise linear between points. The
//! waterline at a station is given by its height above the baseline (the local draft); at the
//! hull level, by drafts at the aft and forward perpendiculars (straight waterline). Along x,
//! every sectional quantity is taken as linear between stations and its moments are
//! integrated exactly (the trapezoidal rule for the plain integrals): the one rule the strip
//! theory and the still-water loads use too, so that loads close (hydrodynamics.md §6.10).

use crate::environment::Environment;
use crate::error::{Error, Field, Result};
use crate::section::lewis::SectionShape;
use crate::units::{FOOT_M, INCH_M, LONG_TON_MASS_KG};

/// Capacity: stations per hull.
pub const MAX_STATIONS: usize = 64;
/// Capacity: offset points per station.
pub const MAX_OFFSETS: usize = 32;

/// A hull: stations with offsets, perpendiculars and depth. Plain data with fixed capacity
/// (≈ 33 kB), so a C program can keep it in static memory; `#[repr(C)]` with the layout of
/// the C ABI's `SsmlpHull`, so C hulls are used in place, not copied.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hull {
    /// Number of stations used.
    pub n_stations: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// Offset points used at each station.
    pub n_points: [u32; MAX_STATIONS],
    /// Station positions, m, strictly increasing.
    pub x: [f64; MAX_STATIONS],
    /// Heights above the baseline, m, strictly increasing within a station.
    pub z: [[f64; MAX_OFFSETS]; MAX_STATIONS],
    /// Half-breadths, m, ≥ 0.
    pub y: [[f64; MAX_OFFSETS]; MAX_STATIONS],
    /// Aft perpendicular, m (same datum as x).
    pub x_ap: f64,
    /// Forward perpendicular, m.
    pub x_fp: f64,
    /// Moulded depth, m.
    pub depth: f64,
}

/// One section cut at a waterline.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SectionCut {
    /// Waterline beam, m.
    pub beam: f64,
    /// Draft below the waterline to the lowest offset point, m (0 when dry).
    pub draft: f64,
    /// Immersed area, m².
    pub area: f64,
    /// Height of the area's centroid above the baseline, m.
    pub z_centroid: f64,
}

impl SectionCut {
    /// The shape the section hydrodynamics take.
    pub fn shape(&self) -> SectionShape {
        SectionShape {
            beam_m: self.beam,
            draft_m: self.draft,
            area_m2: self.area,
        }
    }
}

/// Hydrostatic particulars at a straight waterline.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Hydrostatics {
    /// Draft at the aft perpendicular, m.
    pub draft_aft: f64,
    /// Draft at the forward perpendicular, m.
    pub draft_fwd: f64,
    /// Displaced volume ∇, m³.
    pub volume: f64,
    /// Displacement (mass) ρ∇, kg.
    pub displacement: f64,
    /// Longitudinal centre of buoyancy, m (x datum).
    pub lcb: f64,
    /// Vertical centre of buoyancy above the baseline, m.
    pub vcb: f64,
    /// Waterplane area, m².
    pub waterplane_area: f64,
    /// Longitudinal centre of flotation, m.
    pub lcf: f64,
    /// Transverse second moment of the waterplane about the centre line, m⁴.
    pub i_t: f64,
    /// Longitudinal second moment of the waterplane about the LCF, m⁴.
    pub i_l: f64,
    /// Transverse metacentre above the baseline, m.
    pub km_t: f64,
    /// Longitudinal metacentre above the baseline, m.
    pub km_l: f64,
    /// Tons per inch immersion, LT/in: ρ A_w × 1 in / 1 LT.
    pub tpi_lt_per_in: f64,
    /// Moment to change trim one inch, LT·ft/in, from BM_L (KG-independent): Δ·BM_L/(12 L)
    /// with Δ in LT and L, BM_L in ft; `mt1_with_kg` corrects it for a KG.
    pub mt1_lt_ft_per_in: f64,
    /// Length between perpendiculars, m.
    pub lpp: f64,
}

impl Hydrostatics {
    /// MT1 with GM_L = KM_L − KG instead of BM_L, LT·ft/in.
    pub fn mt1_with_kg(&self, kg_m: f64) -> f64 {
        let bm = self.km_l - self.vcb;
        if bm == 0.0 {
            return 0.0;
        }
        self.mt1_lt_ft_per_in * (self.km_l - kg_m) / bm
    }
}

/// `∫ f dx`, `∫ x f dx`, `∫ x² f dx` over [x0, x1] for f linear from f0 to f1 (exact).
pub fn linear_moments(x0: f64, x1: f64, f0: f64, f1: f64) -> [f64; 3] {
    let h = x1 - x0;
    let m0 = 0.5 * h * (f0 + f1);
    let s1 = h * h * (f0 + 2.0 * f1) / 6.0;
    let s2 = h * h * h * (f0 + 3.0 * f1) / 12.0;
    [m0, x0 * m0 + s1, x0 * x0 * m0 + 2.0 * x0 * s1 + s2]
}

impl Hull {
    /// An empty hull (for static placement).
    pub const EMPTY: Hull = Hull {
        n_stations: 0,
        reserved: 0,
        n_points: [0; MAX_STATIONS],
        x: [0.0; MAX_STATIONS],
        z: [[0.0; MAX_OFFSETS]; MAX_STATIONS],
        y: [[0.0; MAX_OFFSETS]; MAX_STATIONS],
        x_ap: 0.0,
        x_fp: 0.0,
        depth: 0.0,
    };

    /// A box barge of length L, breadth B and depth D with `n_stations` equally spaced
    /// stations from x = −L/2 (AP) to +L/2 (FP), datum midships; two offset points per
    /// station (keel and deck).
    pub fn box_barge(length: f64, breadth: f64, depth: f64, n_stations: usize) -> Result<Hull> {
        let mut h = Hull::EMPTY;
        h.fill_box(length, breadth, depth, n_stations)?;
        Ok(h)
    }

    /// The argument checks of [`Hull::box_barge`], without building anything.
    pub fn box_barge_check(length: f64, breadth: f64, depth: f64, n_stations: usize) -> Result<()> {
        crate::error::positive(Field::Length, length)?;
        crate::error::positive(Field::SectionBeam, breadth)?;
        crate::error::positive(Field::Length, depth)?;
        if !(2..=MAX_STATIONS).contains(&n_stations) {
            return Err(Error::invalid(Field::Count, n_stations as f64));
        }
        Ok(())
    }

    /// [`Hull::box_barge`] written in place (the arguments are checked before anything is
    /// written, so `self` is unchanged on error).
    pub fn fill_box(
        &mut self,
        length: f64,
        breadth: f64,
        depth: f64,
        n_stations: usize,
    ) -> Result<()> {
        Hull::box_barge_check(length, breadth, depth, n_stations)?;
        let h = self;
        *h = Hull::EMPTY;
        h.n_stations = n_stations as u32;
        for i in 0..n_stations.min(MAX_STATIONS) {
            h.x[i] = -0.5 * length + length * i as f64 / (n_stations - 1) as f64;
            h.n_points[i] = 2;
            h.z[i][0] = 0.0;
            h.z[i][1] = depth;
            h.y[i][0] = 0.5 * breadth;
            h.y[i][1] = 0.5 * breadth;
        }
        h.x_ap = -0.5 * length;
        h.x_fp = 0.5 * length;
        h.depth = depth;
        h.validate()
    }

    /// A parametric single-screw ship form for cases without offsets (conventions.md §5: "a
    /// documented Series-60-like hull with the same principal particulars"): `n_stations`
    /// equally spaced stations from x = −L/2 (AP) to +L/2 (FP), datum midships, wall-sided
    /// from the design draft `draft` up to the depth.
    ///
    /// - Waterline half-breadth `y_w(ξ) = B/2 (1 − |ξ|^n)`, ξ = 2x/L, so the waterplane
    ///   coefficient is `C_w = n/(n+1)`.
    /// - Sectional area coefficient `σ(ξ) = σ_m − Δ |ξ|^n` with `σ_m` the midship coefficient
    ///   and Δ chosen for the block coefficient:
    ///   `C_b = σ_m C_w − Δ (1/(n+1) − 1/(2n+1))`.
    /// - Section shape below the draft `y(z) = y_w (1 − (1 − z/T)^m)`, m = σ/(1 − σ), whose
    ///   area is σ B T: a sharp bilge amidships, V-shaped ends.
    ///
    /// Errors when the coefficients are outside (0, 1), the section coefficient at the ends
    /// would fall below 0.3, or the sizes are not positive; the arguments are checked
    /// ([`Hull::ship_form_check`]) before anything is written, so `self` is unchanged on
    /// error.
    #[allow(clippy::too_many_arguments)]
    pub fn fill_ship_form(
        &mut self,
        length: f64,
        breadth: f64,
        depth: f64,
        draft: f64,
        block_coefficient: f64,
        waterplane_coefficient: f64,
        midship_coefficient: f64,
        n_stations: usize,
    ) -> Result<()> {
        let (n, delta) = Hull::ship_form_check(
            length,
            breadth,
            depth,
            draft,
            block_coefficient,
            waterplane_coefficient,
            midship_coefficient,
            n_stations,
        )?;
        const BELOW: usize = MAX_OFFSETS - 2;
        let h = self;
        *h = Hull::EMPTY;
        h.n_stations = n_stations as u32;
        for i in 0..n_stations.min(MAX_STATIONS) {
            let xi = -1.0 + 2.0 * i as f64 / (n_stations - 1) as f64;
            let t = libm::pow(libm::fabs(xi), n);
            let yw = 0.5 * breadth * (1.0 - t).max(0.0);
            let sigma = midship_coefficient - delta * t;
            let m = sigma / (1.0 - sigma);
            h.x[i] = 0.5 * length * xi;
            // Heights clustered at the keel (u = (j/(BELOW−1))³) where the bilge turns.
            for j in 0..BELOW {
                let u = libm::pow(j as f64 / (BELOW - 1) as f64, 3.0);
                h.z[i][j] = u * draft;
                h.y[i][j] = yw * (1.0 - libm::pow(1.0 - u, m));
            }
            h.z[i][BELOW] = depth;
            h.y[i][BELOW] = yw;
            h.n_points[i] = BELOW as u32 + 1;
        }
        h.x_ap = -0.5 * length;
        h.x_fp = 0.5 * length;
        h.depth = depth;
        h.validate()
    }

    /// The argument checks of [`Hull::fill_ship_form`], without building anything: the
    /// waterline exponent n and the sectional-area fall Δ when they pass.
    #[allow(clippy::too_many_arguments)]
    pub fn ship_form_check(
        length: f64,
        breadth: f64,
        depth: f64,
        draft: f64,
        block_coefficient: f64,
        waterplane_coefficient: f64,
        midship_coefficient: f64,
        n_stations: usize,
    ) -> Result<(f64, f64)> {
        Hull::box_barge_check(length, breadth, depth, n_stations)?;
        crate::error::positive(Field::SectionDraft, draft)?;
        if draft >= depth {
            return Err(Error::invalid(Field::SectionDraft, draft));
        }
        let in_unit = |v: f64| v.is_finite() && v > 0.0 && v < 1.0;
        for v in [
            block_coefficient,
            waterplane_coefficient,
            midship_coefficient,
        ] {
            if !in_unit(v) {
                return Err(Error::invalid(Field::SectionArea, v));
            }
        }
        let n = waterplane_coefficient / (1.0 - waterplane_coefficient);
        let delta = (midship_coefficient * waterplane_coefficient - block_coefficient)
            / (1.0 / (n + 1.0) - 1.0 / (2.0 * n + 1.0));
        let sigma_end = midship_coefficient - delta;
        if !(delta >= 0.0 && sigma_end >= 0.3) {
            return Err(Error::invalid(Field::SectionArea, block_coefficient));
        }
        Ok((n, delta))
    }

    /// A hull from plain arrays: `x[i]` station positions; station i has `n_points[i]` offset
    /// points stored consecutively in `z` and `y` (station 0's first, then station 1's, …).
    pub fn from_arrays(
        x: &[f64],
        n_points: &[usize],
        z: &[f64],
        y: &[f64],
        x_ap: f64,
        x_fp: f64,
        depth: f64,
    ) -> Result<Hull> {
        if x.len() < 2 || x.len() > MAX_STATIONS || n_points.len() != x.len() {
            return Err(Error::invalid(Field::Count, x.len() as f64));
        }
        let total: usize = n_points.iter().sum();
        if z.len() < total || y.len() < total {
            return Err(Error::invalid(Field::Count, total as f64));
        }
        let mut h = Hull::EMPTY;
        h.n_stations = x.len() as u32;
        let mut k = 0;
        for (i, (&xi, &np)) in x.iter().zip(n_points.iter()).enumerate() {
            if !(2..=MAX_OFFSETS).contains(&np) {
                return Err(Error::Invalid {
                    field: Field::Count,
                    index: i as u32,
                    value: np as f64,
                });
            }
            h.x[i] = xi;
            h.n_points[i] = np as u32;
            let (Some(zs), Some(ys)) = (z.get(k..k + np), y.get(k..k + np)) else {
                return Err(Error::invalid(Field::Count, total as f64));
            };
            for ((hz, hy), (zv, yv)) in h.z[i]
                .iter_mut()
                .zip(h.y[i].iter_mut())
                .zip(zs.iter().zip(ys))
            {
                *hz = *zv;
                *hy = *yv;
            }
            k += np;
        }
        h.x_ap = x_ap;
        h.x_fp = x_fp;
        h.depth = depth;
        h.validate()?;
        Ok(h)
    }

    /// Check capacities, order and signs; errors name the station (index) and value.
    pub fn validate(&self) -> Result<()> {
        let n = self.n_stations as usize;
        if !(2..=MAX_STATIONS).contains(&n) {
            return Err(Error::invalid(Field::Count, n as f64));
        }
        let mut prev = f64::NEG_INFINITY;
        for i in 0..n.min(MAX_STATIONS) {
            let x = self.x[i];
            if !x.is_finite() || x <= prev {
                return Err(Error::Invalid {
                    field: Field::StationPosition,
                    index: i as u32,
                    value: x,
                });
            }
            prev = x;
            let np = self.n_points[i] as usize;
            if !(2..=MAX_OFFSETS).contains(&np) {
                return Err(Error::Invalid {
                    field: Field::Count,
                    index: i as u32,
                    value: np as f64,
                });
            }
            let mut zprev = f64::NEG_INFINITY;
            for j in 0..np.min(MAX_OFFSETS) {
                let (z, y) = (self.z[i][j], self.y[i][j]);
                if !z.is_finite() || z <= zprev {
                    return Err(Error::Invalid {
                        field: Field::OffsetHeight,
                        index: (i * MAX_OFFSETS + j) as u32,
                        value: z,
                    });
                }
                zprev = z;
                if !(y.is_finite() && y >= 0.0) {
                    return Err(Error::Invalid {
                        field: Field::HalfBreadth,
                        index: (i * MAX_OFFSETS + j) as u32,
                        value: y,
                    });
                }
            }
        }
        if !(self.x_ap.is_finite() && self.x_fp.is_finite() && self.x_fp > self.x_ap) {
            return Err(Error::invalid(Field::Perpendiculars, self.x_fp - self.x_ap));
        }
        crate::error::positive(Field::Length, self.depth)?;
        Ok(())
    }

    /// The largest breadth of any station at any height, m (twice the largest offset).
    pub fn max_breadth(&self) -> f64 {
        let n = self.stations().len();
        let mut b = 0.0f64;
        for (i, y) in self.y.iter().enumerate().take(n) {
            let k = self.n_points.get(i).copied().unwrap_or(0) as usize;
            for v in y.iter().take(k) {
                b = b.max(2.0 * v);
            }
        }
        b
    }

    /// Stations used.
    pub fn stations(&self) -> &[f64] {
        &self.x[..(self.n_stations as usize).min(MAX_STATIONS)]
    }

    /// Length between perpendiculars, m.
    pub fn lpp(&self) -> f64 {
        self.x_fp - self.x_ap
    }

    /// Waterline height above the baseline at x for drafts `t_a`, `t_f` at the perpendiculars.
    pub fn waterline_at(&self, x: f64, t_a: f64, t_f: f64) -> f64 {
        t_a + (t_f - t_a) * (x - self.x_ap) / self.lpp()
    }

    /// Half-breadth of station `i` at height `z` (linear between offsets; wall-sided above the
    /// top point; 0 below the keel).
    pub fn half_breadth(&self, i: usize, z: f64) -> f64 {
        let (zs, ys) = self.offsets(i);
        let (Some(&z0), Some(&y_top)) = (zs.first(), ys.last()) else {
            return 0.0;
        };
        if z < z0 {
            return 0.0;
        }
        for (zw, yw) in zs.windows(2).zip(ys.windows(2)) {
            if z <= zw[1] {
                let t = (z - zw[0]) / (zw[1] - zw[0]);
                return yw[0] + t * (yw[1] - yw[0]);
            }
        }
        y_top
    }

    fn offsets(&self, i: usize) -> (&[f64], &[f64]) {
        let i = i.min(MAX_STATIONS - 1);
        let np = (self.n_points[i] as usize).min(MAX_OFFSETS);
        (&self.z[i][..np], &self.y[i][..np])
    }

    /// Consecutive station pairs (x_i, x_{i+1}) with their index i.
    pub fn intervals(&self) -> impl Iterator<Item = (usize, f64, f64)> + '_ {
        self.stations()
            .windows(2)
            .enumerate()
            .map(|(i, w)| (i, w[0], w[1]))
    }

    /// Section `i` cut at waterline height `zw` above the baseline: beam, draft, area and the
    /// area's centroid, exact for the piecewise-linear offsets. A station wholly out of the
    /// water gives zeros; one partly out gives its immersed part.
    pub fn section(&self, i: usize, zw: f64) -> SectionCut {
        let (zs, ys) = self.offsets(i);
        let (Some(&z0), Some(&top), Some(&y_top)) = (zs.first(), zs.last(), ys.last()) else {
            return SectionCut::default();
        };
        if zw <= z0 {
            return SectionCut::default();
        }
        let (mut area, mut moment) = (0.0, 0.0);
        for (zp, yp) in zs.windows(2).zip(ys.windows(2)) {
            let (za, ya) = (zp[0], yp[0]);
            if za >= zw {
                break;
            }
            let (zb, yb) = if zp[1] <= zw {
                (zp[1], yp[1])
            } else {
                (zw, self.half_breadth(i, zw))
            };
            let dz = zb - za;
            // 2∫ y dz and 2∫ y z dz for linear y on [za, zb].
            area += dz * (ya + yb);
            moment += dz * (ya * (2.0 * za + zb) + yb * (za + 2.0 * zb)) / 3.0;
        }
        if zw > top {
            // Wall-sided above the last offset point.
            area += 2.0 * y_top * (zw - top);
            moment += y_top * (zw * zw - top * top);
        }
        SectionCut {
            beam: 2.0 * self.half_breadth(i, zw),
            draft: zw - z0,
            area,
            z_centroid: if area > 0.0 { moment / area } else { 0.0 },
        }
    }

    /// Section `i` at the straight waterline of drafts `t_a`, `t_f`.
    pub fn section_at(&self, i: usize, t_a: f64, t_f: f64) -> SectionCut {
        self.section(
            i,
            self.waterline_at(self.x[i.min(MAX_STATIONS - 1)], t_a, t_f),
        )
    }

    /// Hydrostatics at drafts `t_a`, `t_f` (m at the perpendiculars), by the trapezoidal rule
    /// over the stations.
    pub fn hydrostatics(&self, env: &Environment, t_a: f64, t_f: f64) -> Result<Hydrostatics> {
        self.validate()?;
        env.validate()?;
        crate::error::finite(Field::Draft, t_a)?;
        crate::error::finite(Field::Draft, t_f)?;
        let mut s = [0.0f64; 7]; // ∇, ∇x, ∇z, Aw, Aw x, ∫b³/12, ∫b x²
        for (i, x0, x1) in self.intervals() {
            let (c0, c1) = (
                self.section_at(i, t_a, t_f),
                self.section_at(i + 1, t_a, t_f),
            );
            let a = linear_moments(x0, x1, c0.area, c1.area);
            let b = linear_moments(x0, x1, c0.beam, c1.beam);
            s[0] += a[0];
            s[1] += a[1];
            s[2] += linear_moments(x0, x1, c0.area * c0.z_centroid, c1.area * c1.z_centroid)[0];
            s[3] += b[0];
            s[4] += b[1];
            s[5] +=
                (x1 - x0) * (c0.beam + c1.beam) * (c0.beam * c0.beam + c1.beam * c1.beam) / 48.0;
            s[6] += b[2];
        }
        let volume = s[0];
        let aw = s[3];
        let lcb = if volume > 0.0 { s[1] / volume } else { 0.0 };
        let vcb = if volume > 0.0 { s[2] / volume } else { 0.0 };
        let lcf = if aw > 0.0 { s[4] / aw } else { 0.0 };
        let i_t = s[5];
        let i_l = s[6] - aw * lcf * lcf;
        let rho = env.water_density_kg_m3;
        let displacement = rho * volume;
        let (km_t, km_l) = if volume > 0.0 {
            (vcb + i_t / volume, vcb + i_l / volume)
        } else {
            (0.0, 0.0)
        };
        let lpp = self.lpp();
        // MT1 = Δ BM_L / (12 L) in LT, ft: Δ[LT] · (I_L/∇)[ft] / (12 · L[ft]).
        let mt1 = if volume > 0.0 {
            (displacement / LONG_TON_MASS_KG) * (i_l / volume / FOOT_M) / (12.0 * lpp / FOOT_M)
        } else {
            0.0
        };
        crate::error::all_finite(
            [volume, aw, lcb, vcb, lcf, i_t, i_l, km_t, km_l, mt1],
            Field::Draft,
            t_a,
        )?;
        Ok(Hydrostatics {
            draft_aft: t_a,
            draft_fwd: t_f,
            volume,
            displacement,
            lcb,
            vcb,
            waterplane_area: aw,
            lcf,
            i_t,
            i_l,
            km_t,
            km_l,
            tpi_lt_per_in: rho * aw * INCH_M / LONG_TON_MASS_KG,
            mt1_lt_ft_per_in: mt1,
            lpp,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{ft_to_m, LONG_TON_MASS_KG};

    fn barge() -> Hull {
        Hull::box_barge(ft_to_m(177.15), ft_to_m(59.06), ft_to_m(13.153), 41).unwrap()
    }

    #[test]
    fn box_barge_hydrostatics() {
        // statics.md §5.1 / §7 items 1–2: 2684 LT at 8.98 ft (paper 2687), TPI 24.91 LT/in,
        // BM_L = L²/(12T) = 291.2 ft, MT1 ≈ 367.7 LT·ft/in.
        let env = Environment::default();
        let t = ft_to_m(8.98);
        let h = barge().hydrostatics(&env, t, t).unwrap();
        let lt = h.displacement / LONG_TON_MASS_KG;
        assert!((lt / 2684.0 - 1.0).abs() < 0.002, "{lt} LT");
        assert!(
            (h.tpi_lt_per_in - 24.91).abs() < 0.005,
            "TPI {}",
            h.tpi_lt_per_in
        );
        let bml_ft = (h.km_l - h.vcb) / FOOT_M;
        assert!((bml_ft - 291.2).abs() < 0.05, "BM_L {bml_ft}");
        assert!(
            (h.mt1_lt_ft_per_in - 367.7).abs() < 0.5,
            "MT1 {}",
            h.mt1_lt_ft_per_in
        );
        // Exact box values: LCB = LCF = 0, VCB = T/2, KM_T = T/2 + B²/(12T).
        let b = ft_to_m(59.06);
        assert!(h.lcb.abs() < 1e-9 && h.lcf.abs() < 1e-9);
        assert!((h.vcb - t / 2.0).abs() < 1e-12);
        assert!((h.km_t - (t / 2.0 + b * b / (12.0 * t))).abs() < 1e-9);
    }

    #[test]
    fn trimmed_box_is_exact() {
        // A box at drafts T_a, T_f: ∇ = L B (T_a+T_f)/2 and LCB from the trapezoid, exactly
        // (linear area in x is integrated exactly by the trapezoidal rule).
        let env = Environment::default();
        let hull = Hull::box_barge(50.0, 10.0, 6.0, 11).unwrap();
        let (ta, tf) = (3.0, 2.0);
        let h = hull.hydrostatics(&env, ta, tf).unwrap();
        assert!((h.volume - 50.0 * 10.0 * 2.5).abs() < 1e-9);
        // Centroid of a trapezoid of heights ta (x = −25) and tf (x = +25).
        let lcb = 50.0 / 6.0 * (tf - ta) / (tf + ta);
        assert!((h.lcb - lcb).abs() < 1e-9, "{} vs {lcb}", h.lcb);
    }

    #[test]
    fn sections_partly_or_wholly_out_of_the_water() {
        let hull = Hull::box_barge(50.0, 10.0, 6.0, 11).unwrap();
        assert_eq!(hull.section(0, -0.5), SectionCut::default());
        let c = hull.section(0, 2.0);
        assert_eq!(
            (c.beam, c.draft, c.area, c.z_centroid),
            (10.0, 2.0, 20.0, 1.0)
        );
        // Above the deck: wall-sided extension.
        assert_eq!(hull.section(0, 7.0).area, 70.0);
    }

    #[test]
    fn v_section_is_exact() {
        // A triangle: y = z from z = 0 to 2: area 4 at z = 2, centroid 4/3.
        let x = [0.0, 1.0];
        let np = [2, 2];
        let z = [0.0, 2.0, 0.0, 2.0];
        let y = [0.0, 2.0, 0.0, 2.0];
        let hull = Hull::from_arrays(&x, &np, &z, &y, 0.0, 1.0, 3.0).unwrap();
        let c = hull.section(0, 2.0);
        assert!((c.area - 4.0).abs() < 1e-14 && (c.z_centroid - 4.0 / 3.0).abs() < 1e-14);
        let c = hull.section(0, 1.0);
        assert!((c.area - 1.0).abs() < 1e-14 && (c.beam - 2.0).abs() < 1e-14);
    }

    #[test]
    fn bad_hulls_are_named() {
        let x = [0.0, 1.0, 1.0];
        let np = [2, 2, 2];
        let z = [0.0, 1.0, 0.0, 1.0, 0.0, 1.0];
        let y = [1.0; 6];
        assert!(matches!(
            Hull::from_arrays(&x, &np, &z, &y, 0.0, 1.0, 2.0),
            Err(Error::Invalid {
                field: Field::StationPosition,
                index: 2,
                ..
            })
        ));
        let x = [0.0, 1.0];
        let z = [0.0, 1.0, 1.0, 0.5];
        let y = [1.0; 4];
        assert!(matches!(
            Hull::from_arrays(&x, &[2, 2], &z, &y, 0.0, 1.0, 2.0),
            Err(Error::Invalid {
                field: Field::OffsetHeight,
                ..
            })
        ));
        let y = [1.0, -1.0, 1.0, 1.0];
        let z = [0.0, 1.0, 0.0, 1.0];
        assert!(matches!(
            Hull::from_arrays(&x, &[2, 2], &z, &y, 0.0, 1.0, 2.0),
            Err(Error::Invalid {
                field: Field::HalfBreadth,
                index: 1,
                ..
            })
        ));
        assert!(Hull::from_arrays(&x, &[2, 2], &z, &[1.0; 4], 1.0, 0.0, 2.0).is_err());
        assert!(Hull::box_barge(10.0, 2.0, 1.0, 1).is_err());
    }
}
