//! Ground (soil) reaction: Pais & Kausel (1988) impedance of a rigid rectangular contact
//! patch on or embedded in an elastic half-space, as cleaned up in soil.md (the paper's
//! Eqs. 1–24 and Table 1 with their corrections).
//!
//! - [`foundation`]: the formulas in the foundation frame (half-dimensions L ≥ B, X along L).
//! - [`patch`]: the ship's contact patch, the axis swap when the patch is wider than it is
//!   long (both of the paper's cases), and the full rigid-body transfer `Tᵀ K T`.

pub mod foundation;
pub mod patch;

pub use patch::{impedance, impedance_at_base, ContactPatch, SoilImpedance};

use crate::error::{positive, Error, Field, Result};
use crate::units::{ft_to_m, kip_s2_ft4_to_kg_m3, ksf_to_pa};

/// A homogeneous elastic (optionally hysteretic) half-space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Soil {
    /// Shear modulus G, Pa.
    pub shear_modulus_pa: f64,
    /// Poisson ratio ν, −1 < ν < 0.5.
    pub poisson_ratio: f64,
    /// Mass density ρ, kg/m³.
    pub density_kg_m3: f64,
    /// Hysteretic (material) damping ratio β_s, 0 for the paper's elastic soil (soil.md §3.5).
    pub hysteretic_damping: f64,
}

/// The four soils of the paper's Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(i32)]
pub enum SoilKind {
    /// Clay: Vs 625 ft/s, ν 0.499, ρ 4.04e-3 kip·s²/ft⁴, G 1580 ksf.
    Clay = 0,
    /// Sand: Vs 1250 ft/s, ν 0.45, ρ 4.35e-3, G 6790 ksf.
    Sand = 1,
    /// Soft rock: Vs 2500 ft/s, ν 0.35, ρ 4.66e-3, G 29.1e3 ksf.
    SoftRock = 2,
    /// Hard rock: Vs 5000 ft/s, ν 0.25, ρ 4.97e-3, G 124.2e3 ksf.
    HardRock = 3,
}

impl SoilKind {
    /// All four, in Table 1 order of the C constants.
    pub const ALL: [SoilKind; 4] = [
        SoilKind::Clay,
        SoilKind::Sand,
        SoilKind::SoftRock,
        SoilKind::HardRock,
    ];

    /// From the integer code used by the C ABI.
    pub fn from_code(code: i32) -> Result<SoilKind> {
        match code {
            0 => Ok(SoilKind::Clay),
            1 => Ok(SoilKind::Sand),
            2 => Ok(SoilKind::SoftRock),
            3 => Ok(SoilKind::HardRock),
            _ => Err(Error::invalid(Field::SoilKind, code as f64)),
        }
    }

    /// Table 1 row in the paper's units: (Vs ft/s, ν, ρ kip·s²/ft⁴, G ksf).
    pub const fn table1(self) -> (f64, f64, f64, f64) {
        match self {
            SoilKind::Sand => (1250.0, 0.45, 4.35e-3, 6.79e3),
            SoilKind::Clay => (625.0, 0.499, 4.04e-3, 1.58e3),
            SoilKind::SoftRock => (2500.0, 0.35, 4.66e-3, 29.1e3),
            SoilKind::HardRock => (5000.0, 0.25, 4.97e-3, 124.2e3),
        }
    }

    /// Table 1 shear-wave velocity, m/s (for reports; the model uses sqrt(G/ρ)).
    pub fn table1_shear_wave_velocity_m_s(self) -> f64 {
        ft_to_m(self.table1().0)
    }
}

impl Soil {
    /// The Table 1 soil in SI. G, ν and Vs are converted exactly; the density is
    /// ρ = G/Vs², so that the model's Vs = sqrt(G/ρ) is the table's Vs (soil.md §7: "use G
    /// for the stiffnesses and Vs for a0"). Table 1's own ρ agrees with G/Vs² within 0.12 %
    /// (its rounding); [`SoilKind::table1`] keeps the raw row.
    pub fn preset(kind: SoilKind) -> Soil {
        let (vs_ft_s, nu, _rho, g_ksf) = kind.table1();
        let g = ksf_to_pa(g_ksf);
        let vs = ft_to_m(vs_ft_s);
        Soil {
            shear_modulus_pa: g,
            poisson_ratio: nu,
            density_kg_m3: g / (vs * vs),
            hysteretic_damping: 0.0,
        }
    }

    /// Table 1's density of `kind`, converted to kg/m³ exactly (for reports and checks).
    pub fn table1_density_kg_m3(kind: SoilKind) -> f64 {
        kip_s2_ft4_to_kg_m3(kind.table1().2)
    }

    /// Check every field (soil.md §2; errors name the field and value).
    pub fn validate(&self) -> Result<()> {
        positive(Field::SoilShearModulus, self.shear_modulus_pa)?;
        let nu = self.poisson_ratio;
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(Error::invalid(Field::SoilPoissonRatio, nu));
        }
        positive(Field::SoilDensity, self.density_kg_m3)?;
        let b = self.hysteretic_damping;
        if !(b.is_finite() && (0.0..1.0).contains(&b)) {
            return Err(Error::invalid(Field::SoilHystereticDamping, b));
        }
        Ok(())
    }

    /// Shear-wave velocity Vs = sqrt(G/ρ), m/s.
    pub fn shear_wave_velocity_m_s(&self) -> f64 {
        libm::sqrt(self.shear_modulus_pa / self.density_kg_m3)
    }

    /// Vp/Vs = sqrt(2(1−ν)/(1−2ν)), uncapped (soil.md §2).
    pub fn wave_speed_ratio(&self) -> f64 {
        let nu = self.poisson_ratio;
        libm::sqrt(2.0 * (1.0 - nu) / (1.0 - 2.0 * nu))
    }
}

#[cfg(test)]
mod tests;
