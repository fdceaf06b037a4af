//! The units a case file is written in and its outputs are printed in: the
//! paper's US units (ft, LT, LT·ft) or SI (m, t, kN, MN·m). Everything inside is SI; these
//! are the conversions at the edge, built on the one set of constants in `ssmlp_core::units`.

use ssmlp_core::units::{FOOT_M, LONG_TON_FORCE_N, LONG_TON_MASS_KG, TONNE_KG};

/// A unit system of a case file and its outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitSystem {
    /// ft, long tons (mass and force), LT·ft, LT/ft² and LT/ft³.
    Us,
    /// m, tonnes, kN, MN·m (moments), kN/m² and t/m³.
    Si,
}

impl UnitSystem {
    /// The names a case file may give (`units.system`).
    pub const NAMES: &'static str = "\"us\" (ft, LT, LT·ft) or \"si\" (m, t, kN, MN·m)";

    /// From the case file's name.
    pub fn from_name(s: &str) -> Option<UnitSystem> {
        match s {
            "us" | "US" => Some(UnitSystem::Us),
            "si" | "SI" => Some(UnitSystem::Si),
            _ => None,
        }
    }

    /// The case-file name.
    pub fn name(self) -> &'static str {
        match self {
            UnitSystem::Us => "us",
            UnitSystem::Si => "si",
        }
    }

    /// Metres per length unit.
    pub fn length_m(self) -> f64 {
        match self {
            UnitSystem::Us => FOOT_M,
            UnitSystem::Si => 1.0,
        }
    }
    /// Kilograms per mass unit (LT or t).
    pub fn mass_kg(self) -> f64 {
        match self {
            UnitSystem::Us => LONG_TON_MASS_KG,
            UnitSystem::Si => TONNE_KG,
        }
    }
    /// Newtons per force unit (LT force or kN).
    pub fn force_n(self) -> f64 {
        match self {
            UnitSystem::Us => LONG_TON_FORCE_N,
            UnitSystem::Si => 1.0e3,
        }
    }
    /// N·m per bending-moment unit (LT·ft or MN·m).
    pub fn moment_nm(self) -> f64 {
        match self {
            UnitSystem::Us => LONG_TON_FORCE_N * FOOT_M,
            UnitSystem::Si => 1.0e6,
        }
    }
    /// Pa per stress unit (force unit per length unit squared).
    pub fn stress_pa(self) -> f64 {
        self.force_n() / (self.length_m() * self.length_m())
    }
    /// kg/m³ per density unit (mass unit per length unit cubed).
    pub fn density_kg_m3(self) -> f64 {
        self.mass_kg() / (self.length_m() * self.length_m() * self.length_m())
    }
    /// m/s² per acceleration unit.
    pub fn acceleration_m_s2(self) -> f64 {
        self.length_m()
    }

    /// Unit names.
    pub fn length(self) -> &'static str {
        match self {
            UnitSystem::Us => "ft",
            UnitSystem::Si => "m",
        }
    }
    /// Mass unit name.
    pub fn mass(self) -> &'static str {
        match self {
            UnitSystem::Us => "LT",
            UnitSystem::Si => "t",
        }
    }
    /// Force unit name.
    pub fn force(self) -> &'static str {
        match self {
            UnitSystem::Us => "LT",
            UnitSystem::Si => "kN",
        }
    }
    /// Moment unit name.
    pub fn moment(self) -> &'static str {
        match self {
            UnitSystem::Us => "LT·ft",
            UnitSystem::Si => "MN·m",
        }
    }
    /// Stress unit name.
    pub fn stress(self) -> &'static str {
        match self {
            UnitSystem::Us => "LT/ft²",
            UnitSystem::Si => "kN/m²",
        }
    }
    /// Density unit name.
    pub fn density(self) -> &'static str {
        match self {
            UnitSystem::Us => "LT/ft³",
            UnitSystem::Si => "t/m³",
        }
    }
    /// Acceleration unit name.
    pub fn acceleration(self) -> &'static str {
        match self {
            UnitSystem::Us => "ft/s²",
            UnitSystem::Si => "m/s²",
        }
    }

    /// SI length → this system.
    pub fn len(self, m: f64) -> f64 {
        m / self.length_m()
    }
    /// SI mass → this system.
    pub fn mass_of(self, kg: f64) -> f64 {
        kg / self.mass_kg()
    }
    /// SI force → this system.
    pub fn force_of(self, n: f64) -> f64 {
        n / self.force_n()
    }
    /// SI moment → this system.
    pub fn moment_of(self, nm: f64) -> f64 {
        nm / self.moment_nm()
    }
    /// A rotation per unit wave amplitude, rad/m → rad per length unit.
    pub fn per_length(self, per_m: f64) -> f64 {
        per_m * self.length_m()
    }
}

#[cfg(test)]
mod tests {
    use super::UnitSystem;

    #[test]
    fn us_units_are_the_paper_units() {
        // 1 LT = 2240 lb = 1016.047 kg; 1 LT·ft = 9964.016 N × 0.3048 m (exact definitions).
        let us = UnitSystem::Us;
        assert!((us.mass_kg() - 1_016.046_908_8).abs() < 1e-6);
        assert!((us.moment_nm() - 3_037.032_204_262).abs() < 1e-5);
        // Salt water 1025 kg/m³ is the Navy's 35 ft³ per long ton to 0.1 %.
        assert!((1.0 / (1025.0 / us.density_kg_m3()) - 35.0).abs() < 0.05);
        assert_eq!(UnitSystem::Si.moment_of(2.5e6), 2.5);
    }
}
