//! The water: density, gravity and depth (conventions.md §2; defaults: sea water).

use crate::error::{finite, positive, Error, Field, Result};
use crate::units::STANDARD_GRAVITY_M_S2;

/// Default sea-water density, kg/m³ (conventions.md §2).
pub const SEA_WATER_DENSITY_KG_M3: f64 = 1025.0;

/// The fluid the ship floats in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Environment {
    /// Water density ρ, kg/m³.
    pub water_density_kg_m3: f64,
    /// Gravitational acceleration g, m/s².
    pub gravity_m_s2: f64,
    /// Water depth, m; 0 means deep water (the only case the hydrodynamics support).
    pub water_depth_m: f64,
}

impl Default for Environment {
    fn default() -> Self {
        Environment {
            water_density_kg_m3: SEA_WATER_DENSITY_KG_M3,
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
            water_depth_m: 0.0,
        }
    }
}

impl Environment {
    /// Check every field; depth must be 0 (deep) or positive.
    pub fn validate(&self) -> Result<()> {
        positive(Field::WaterDensity, self.water_density_kg_m3)?;
        positive(Field::Gravity, self.gravity_m_s2)?;
        let d = finite(Field::WaterDepth, self.water_depth_m)?;
        if d < 0.0 {
            return Err(Error::invalid(Field::WaterDepth, d));
        }
        Ok(())
    }

    /// True for deep water (depth 0 by convention).
    pub fn is_deep(&self) -> bool {
        self.water_depth_m == 0.0
    }

    /// Wave number k for frequency ω, deep water: k = ω²/g (conventions.md §2).
    pub fn deep_water_wave_number(&self, omega_rad_s: f64) -> f64 {
        omega_rad_s * omega_rad_s / self.gravity_m_s2
    }
}
