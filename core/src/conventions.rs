//! Axes, degrees of freedom, time factor and heading: the one source every module uses
//! (conventions.md §2).
//!
//! - Ship frame: x forward, y to port, z up (right-handed).
//! - DOF order: surge, sway, heave, roll, pitch, yaw; rotations by the right-hand rule
//!   (positive roll: starboard down; positive pitch: bow down; positive yaw: bow to port).
//! - Time factor e^{+iωt}: x(t) = Re{x̂ e^{iωt}}; damping enters impedances as +iωB.
//! - Heading µ: angle from the ship's +x axis to the direction the waves travel,
//!   counter-clockwise from above. 180° head seas, 0° following, 90° travelling to port.

/// Number of rigid-body degrees of freedom.
pub const N_DOF: usize = 6;

/// Index of surge in 6-vectors and 6×6 matrices.
pub const SURGE: usize = 0;
/// Index of sway.
pub const SWAY: usize = 1;
/// Index of heave.
pub const HEAVE: usize = 2;
/// Index of roll (rotation about x).
pub const ROLL: usize = 3;
/// Index of pitch (rotation about y).
pub const PITCH: usize = 4;
/// Index of yaw (rotation about z).
pub const YAW: usize = 5;

/// A point or vector in ship axes, m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Vec3 {
    /// Forward.
    pub x: f64,
    /// To port.
    pub y: f64,
    /// Up.
    pub z: f64,
}

impl Vec3 {
    /// Construct from components.
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Vec3 { x, y, z }
    }
    /// True when all three components are finite.
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }
}

/// Wave heading in radians from degrees (µ of the paper; see the module doc).
pub fn heading_rad(mu_deg: f64) -> f64 {
    mu_deg.to_radians()
}
