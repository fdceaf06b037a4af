//! Lewis forms (hydrodynamics.md §1): `z₂ = M (ζ + a1 ζ⁻¹ + a3 ζ⁻³)` with ζ = i e^{−iθ} on the
//! unit circle (θ = 0 keel, θ = π/2 waterline), in the 2-D section frame (x₂ across, y₂
//! down). Half-beam `B/2 = M(1 + a1 + a3)`, draft `T = M(1 − a1 + a3)`,
//! area `A = (π/2) M² (1 − a1² − 3a3²)`.

use super::{FLAG_CONCAVE_BOTTOM, FLAG_SIGMA_CLIPPED, FLAG_TUMBLEHOME};
use crate::error::{non_negative, Result};
use crate::Field;
use core::f64::consts::PI;
use libm::{cos, sin, sqrt};

/// How far inside the admissible σ range a clipped σ is put (absolute; hydrodynamics.md §1.3 and
/// reference/hydro.md: B/T = 2, σ = 0.2 → 0.29552 with the lower limit 0.29452).
pub const SIGMA_CLIP_MARGIN: f64 = 1e-3;

/// Draft below which (relative to the beam) a section counts as out of the water
/// (hydrodynamics.md §1.3).
pub const MIN_DRAFT_TO_BEAM: f64 = 1e-3;

/// A grounded section as the strip theory sees it: waterline beam, draft and area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionShape {
    /// Waterline beam B, m.
    pub beam_m: f64,
    /// Draft T, m.
    pub draft_m: f64,
    /// Immersed sectional area A, m².
    pub area_m2: f64,
}

impl SectionShape {
    /// Check every field (finite, ≥ 0).
    pub fn validate(&self) -> Result<()> {
        non_negative(Field::SectionBeam, self.beam_m)?;
        non_negative(Field::SectionDraft, self.draft_m)?;
        non_negative(Field::SectionArea, self.area_m2)?;
        Ok(())
    }

    /// True when the section is (practically) out of the water.
    pub fn is_dry(&self) -> bool {
        self.beam_m <= 0.0 || self.draft_m <= MIN_DRAFT_TO_BEAM * self.beam_m || self.area_m2 <= 0.0
    }
}

/// A fitted Lewis form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LewisForm {
    /// Map coefficient a1.
    pub a1: f64,
    /// Map coefficient a3.
    pub a3: f64,
    /// Scale M, m.
    pub m: f64,
    /// Waterline beam B, m.
    pub beam: f64,
    /// Draft T, m.
    pub draft: f64,
    /// Area coefficient σ = A/(BT) requested.
    pub sigma_requested: f64,
    /// Area coefficient actually fitted (σ clipped into the admissible range if needed).
    pub sigma_used: f64,
    /// Lower and upper admissible σ for this B/T (hydrodynamics.md §1.3).
    pub sigma_range: (f64, f64),
    /// Area error of the fitted form, m² (fitted − requested; 0 unless clipped).
    pub area_error: f64,
    /// `FLAG_SIGMA_CLIPPED`, `FLAG_CONCAVE_BOTTOM`, `FLAG_TUMBLEHOME`.
    pub flags: u32,
}

/// Admissible σ range for H0 = B/(2T) (hydrodynamics.md §1.3; Journée & Massie 2001), open interval.
pub fn sigma_range(h0: f64) -> (f64, f64) {
    let lower = if h0 >= 1.0 {
        3.0 * PI / 32.0 * (2.0 - 1.0 / h0)
    } else {
        3.0 * PI / 32.0 * (2.0 - h0)
    };
    let upper = PI / 32.0 * (10.0 + h0 + 1.0 / h0);
    (lower, upper)
}

/// Lewis coefficients (a1, a3, M) from B, T and σ (hydrodynamics.md §1.2, von Kerczek & Tuck 1969).
pub fn coefficients(beam: f64, draft: f64, sigma: f64) -> (f64, f64, f64) {
    let h0 = beam / (2.0 * draft);
    let r = (h0 - 1.0) / (h0 + 1.0);
    let c1 = (3.0 + 4.0 * sigma / PI) + (1.0 - 4.0 * sigma / PI) * r * r;
    // The + root: the − root gives a looped (non-conformal) contour.
    let a3 = (-c1 + 3.0 + sqrt(f64::max(9.0 - 2.0 * c1, 0.0))) / c1;
    let a1 = (1.0 + a3) * r;
    let m = beam / (2.0 * (1.0 + a1 + a3));
    (a1, a3, m)
}

/// The sines and cosines of θ and 3θ that the Lewis map uses at a contour angle θ.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Angle {
    /// sin θ.
    pub sin1: f64,
    /// cos θ.
    pub cos1: f64,
    /// sin 3θ.
    pub sin3: f64,
    /// cos 3θ.
    pub cos3: f64,
}

impl Angle {
    /// The four values at θ.
    pub fn new(theta: f64) -> Angle {
        Angle {
            sin1: sin(theta),
            cos1: cos(theta),
            sin3: sin(3.0 * theta),
            cos3: cos(3.0 * theta),
        }
    }
}

impl LewisForm {
    /// Fit the Lewis form of a wet section (`shape.is_dry()` false), clipping σ to just
    /// inside the admissible range when needed.
    pub fn fit(shape: &SectionShape) -> Result<LewisForm> {
        shape.validate()?;
        let (b, t) = (shape.beam_m, shape.draft_m);
        let sigma = shape.area_m2 / (b * t);
        let h0 = b / (2.0 * t);
        let (lo, hi) = sigma_range(h0);
        let mut flags = 0;
        let sigma_used = if sigma <= lo {
            flags |= FLAG_SIGMA_CLIPPED;
            lo + SIGMA_CLIP_MARGIN
        } else if sigma >= hi {
            flags |= FLAG_SIGMA_CLIPPED;
            hi - SIGMA_CLIP_MARGIN
        } else {
            sigma
        };
        let (a1, a3, m) = coefficients(b, t, sigma_used);
        let mut form = LewisForm {
            a1,
            a3,
            m,
            beam: b,
            draft: t,
            sigma_requested: sigma,
            sigma_used,
            sigma_range: (lo, hi),
            area_error: (sigma_used - sigma) * b * t,
            flags,
        };
        form.flags |= form.shape_flags();
        Ok(form)
    }

    /// Point of the contour at θ (0 keel … π/2 waterline), 2-D frame (x₂, y₂ down), m.
    pub fn point(&self, theta: f64) -> (f64, f64) {
        self.point_at(&Angle::new(theta))
    }

    /// [`LewisForm::point`] at an angle whose sines and cosines are already known (a
    /// quadrature rule used on many sections).
    pub fn point_at(&self, t: &Angle) -> (f64, f64) {
        let (a1, a3, m) = (self.a1, self.a3, self.m);
        (
            m * ((1.0 + a1) * t.sin1 - a3 * t.sin3),
            m * ((1.0 - a1) * t.cos1 + a3 * t.cos3),
        )
    }

    /// dx₂/dθ and dy₂/dθ at θ.
    pub fn tangent(&self, theta: f64) -> (f64, f64) {
        self.tangent_at(&Angle::new(theta))
    }

    /// [`LewisForm::tangent`] at an angle whose sines and cosines are already known.
    pub fn tangent_at(&self, t: &Angle) -> (f64, f64) {
        let (a1, a3, m) = (self.a1, self.a3, self.m);
        (
            m * ((1.0 + a1) * t.cos1 - 3.0 * a3 * t.cos3),
            m * (-(1.0 - a1) * t.sin1 - 3.0 * a3 * t.sin3),
        )
    }

    /// Area of the fitted form, m².
    pub fn area(&self) -> f64 {
        0.5 * PI * self.m * self.m * (1.0 - self.a1 * self.a1 - 3.0 * self.a3 * self.a3)
    }

    /// Largest |ζ| of the zeros of dz/dζ: the map is conformal (no loop) when < 1.
    pub fn critical_radius(&self) -> f64 {
        // ζ² = (a1 ± sqrt(a1² + 12 a3)) / 2.
        let disc = self.a1 * self.a1 + 12.0 * self.a3;
        if disc >= 0.0 {
            let s = sqrt(disc);
            let r1 = ((self.a1 + s) * 0.5).abs();
            let r2 = ((self.a1 - s) * 0.5).abs();
            sqrt(f64::max(r1, r2))
        } else {
            // Complex pair: |ζ²| = sqrt(a1²/4 + (−disc)/4) = sqrt(−3 a3).
            sqrt(sqrt(-3.0 * self.a3))
        }
    }

    /// Exact infinite-frequency heave added mass per unit length / ρ (Lewis 1929, hydrodynamics.md
    /// §1.4): (π/2) M² [(1 + a1)² + 3 a3²].
    pub fn heave_added_mass_infinite(&self) -> f64 {
        0.5 * PI * self.m * self.m * ((1.0 + self.a1) * (1.0 + self.a1) + 3.0 * self.a3 * self.a3)
    }

    /// Exact zero-frequency (rigid-lid) sway added mass per unit length / ρ (hydrodynamics.md §1.4):
    /// (π/2) M² [(1 − a1)² + 3 a3²].
    pub fn sway_added_mass_zero(&self) -> f64 {
        0.5 * PI * self.m * self.m * ((1.0 - self.a1) * (1.0 - self.a1) + 3.0 * self.a3 * self.a3)
    }

    /// Concave bottom (deepest point off the centre line) and tumblehome (widest point below
    /// the waterline), by sampling the contour (hydrodynamics.md §6.5).
    fn shape_flags(&self) -> u32 {
        let mut flags = 0;
        let n = 64;
        for i in 1..n {
            let theta = 0.5 * PI * i as f64 / n as f64;
            let (x, y) = self.point(theta);
            if y > self.draft * (1.0 + 1e-9) {
                flags |= FLAG_CONCAVE_BOTTOM;
            }
            if x > 0.5 * self.beam * (1.0 + 1e-9) {
                flags |= FLAG_TUMBLEHOME;
            }
        }
        flags
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn semicircle_is_exact() {
        let r = 2.5;
        let f = LewisForm::fit(&SectionShape {
            beam_m: 2.0 * r,
            draft_m: r,
            area_m2: 0.5 * PI * r * r,
        })
        .unwrap();
        assert!(close(f.a1, 0.0, 1e-14) && close(f.a3, 0.0, 1e-14) && close(f.m, r, 1e-13));
        assert_eq!(f.flags, 0);
    }

    #[test]
    fn reproduces_beam_draft_and_area() {
        for (b, t, s) in [
            (2.0, 1.0, 0.9),
            (18.0, 2.737, 1.0),
            (10.0, 12.0, 0.7),
            (5.0, 0.8, 0.62),
        ] {
            let f = LewisForm::fit(&SectionShape {
                beam_m: b,
                draft_m: t,
                area_m2: s * b * t,
            })
            .unwrap();
            let (x_wl, y_wl) = f.point(0.5 * PI);
            let (x_k, y_k) = f.point(0.0);
            assert!(close(2.0 * x_wl, b, 1e-12 * b) && close(y_wl, 0.0, 1e-12 * b));
            assert!(close(x_k, 0.0, 1e-15) && close(y_k, t, 1e-12 * t));
            assert!(close(f.area(), s * b * t, 1e-11 * b * t));
            assert!(f.critical_radius() < 1.0);
        }
    }

    #[test]
    fn reference_lewis_b_over_t_2_sigma_0_9() {
        // reference/hydro.md: B = 2, T = 1, σ = 0.9 → a1 = 0, a3 = −0.073419, M = 1.079236.
        let f = LewisForm::fit(&SectionShape {
            beam_m: 2.0,
            draft_m: 1.0,
            area_m2: 1.8,
        })
        .unwrap();
        assert!(close(f.a1, 0.0, 5e-7));
        assert!(close(f.a3, -0.073419, 5e-7));
        assert!(close(f.m, 1.079236, 5e-7));
        // A33(∞)/(ρA) = A22(0)/(ρA) = 1.03287.
        assert!(close(f.heave_added_mass_infinite() / 1.8, 1.03287, 5e-6));
        assert!(close(f.sway_added_mass_zero() / 1.8, 1.03287, 5e-6));
    }

    #[test]
    fn reference_clipping_examples() {
        // B/T = 2, σ = 0.2 → σ used 0.29552 (range 0.29452..1.17810), a1 = 0, a3 = 0.33258.
        let f = LewisForm::fit(&SectionShape {
            beam_m: 2.0,
            draft_m: 1.0,
            area_m2: 0.4,
        })
        .unwrap();
        assert_ne!(f.flags & FLAG_SIGMA_CLIPPED, 0);
        assert!(close(f.sigma_used, 0.29552, 5e-6));
        assert!(close(f.sigma_range.0, 0.29452, 5e-6) && close(f.sigma_range.1, 1.17810, 5e-6));
        assert!(close(f.a1, 0.0, 5e-6) && close(f.a3, 0.33258, 5e-6));
        assert!(close(f.area_error, (0.29552 - 0.2) * 2.0, 1e-5));
        // σ = 1.3 → 1.17710, a3 = −0.32193.
        let f = LewisForm::fit(&SectionShape {
            beam_m: 2.0,
            draft_m: 1.0,
            area_m2: 2.6,
        })
        .unwrap();
        assert!(close(f.sigma_used, 1.17710, 5e-6) && close(f.a3, -0.32193, 5e-6));
        assert!(f.critical_radius() < 1.0);
    }

    #[test]
    fn reference_barge_midsection() {
        // B = 59.06 ft, T = 8.98 ft, σ = 1: range 0.4995..1.3344, a1 = 0.48085,
        // a3 = −0.09891, M = 21.3685 ft; critical |ζ| = 0.738; concave bottom, reaching
        // 1.073 T off the centre line (hydrodynamics.md §1.3); a33(∞)/(ρA) = 3.0053, a22(0)/(ρA) = 0.4042.
        let (b, t) = (59.06, 8.98);
        let f = LewisForm::fit(&SectionShape {
            beam_m: b,
            draft_m: t,
            area_m2: b * t,
        })
        .unwrap();
        assert!(close(f.sigma_range.0, 0.4995, 5e-5) && close(f.sigma_range.1, 1.3344, 5e-5));
        assert!(close(f.a1, 0.48085, 5e-6) && close(f.a3, -0.09891, 5e-6));
        assert!(close(f.m, 21.3685, 5e-5));
        assert!(close(f.critical_radius(), 0.738, 5e-4));
        assert_ne!(f.flags & FLAG_CONCAVE_BOTTOM, 0);
        assert_eq!(f.flags & (FLAG_SIGMA_CLIPPED | FLAG_TUMBLEHOME), 0);
        let deepest = (0..=2000)
            .map(|i| f.point(0.5 * PI * i as f64 / 2000.0).1)
            .fold(0.0, f64::max);
        assert!(close(deepest / t, 1.073, 5e-4));
        let a = b * t;
        assert!(close(f.heave_added_mass_infinite() / a, 3.0053, 5e-5));
        assert!(close(f.sway_added_mass_zero() / a, 0.4042, 5e-5));
    }

    #[test]
    fn at_the_limits_the_critical_radius_is_one() {
        for bt in [0.5, 1.0, 2.0, 6.0] {
            let (lo, hi) = sigma_range(bt / 2.0);
            for s in [lo, hi] {
                let (a1, a3, m) = coefficients(bt, 1.0, s);
                let f = LewisForm {
                    a1,
                    a3,
                    m,
                    beam: bt,
                    draft: 1.0,
                    sigma_requested: s,
                    sigma_used: s,
                    sigma_range: (lo, hi),
                    area_error: 0.0,
                    flags: 0,
                };
                assert!(
                    close(f.critical_radius(), 1.0, 1e-6),
                    "B/T {bt}, σ {s}: {}",
                    f.critical_radius()
                );
            }
        }
    }

    #[test]
    fn tumblehome_is_flagged() {
        // A full, deep section (σ near the upper limit, B/T = 1) bulges below the waterline.
        let f = LewisForm::fit(&SectionShape {
            beam_m: 1.0,
            draft_m: 1.0,
            area_m2: 1.1,
        })
        .unwrap();
        assert_ne!(f.flags & FLAG_TUMBLEHOME, 0);
    }
}
