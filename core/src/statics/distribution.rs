//! Distribution of the ground reaction along the hull (statics.md §2.2, §2.6).

/// The reaction as up to two point loads and one linearly varying line load, N and N/m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Distribution {
    /// Point loads (x m, force N, upward on the hull); unused ones have force 0.
    pub points: [(f64, f64); 2],
    /// Line load from x0 to x1 (m) varying linearly from q0 to q1 (N/m); x1 = x0 for none.
    pub line: (f64, f64, f64, f64),
}

impl Distribution {
    /// A single point load.
    pub fn point(x: f64, r: f64) -> Distribution {
        Distribution {
            points: [(x, r), (x, 0.0)],
            line: (x, x, 0.0, 0.0),
        }
    }

    /// Two pinnacles: the lever rule (statics.md §2.2): R1 = R (x2 − x_R)/(x2 − x1).
    pub fn two_points(x1: f64, x2: f64, r: f64, x_r: f64) -> Distribution {
        let r1 = r * (x2 - x_r) / (x2 - x1);
        Distribution {
            points: [(x1, r1), (x2, r - r1)],
            line: (x1, x1, 0.0, 0.0),
        }
    }

    /// A shelf from xa to xb carrying R centred at x_r (statics.md §2.6): a trapezoid when
    /// x_r is in the middle third, else a right triangle with its right angle at the shelf end
    /// nearest x_r, base three times the distance from x_r to that end.
    pub fn shelf(xa: f64, xb: f64, r: f64, x_r: f64) -> Distribution {
        let l = xb - xa;
        let xc = 0.5 * (xa + xb);
        let e = x_r - xc;
        if e.abs() <= l / 6.0 {
            let k = 12.0 * e / (l * l);
            let q = |x: f64| r / l * (1.0 + k * (x - xc));
            return Distribution {
                points: [(xa, 0.0), (xb, 0.0)],
                line: (xa, xb, q(xa), q(xb)),
            };
        }
        if e > 0.0 {
            let b = 3.0 * (xb - x_r);
            Distribution {
                points: [(xb, 0.0), (xb, 0.0)],
                line: (xb - b, xb, 0.0, 2.0 * r / b),
            }
        } else {
            let b = 3.0 * (x_r - xa);
            Distribution {
                points: [(xa, 0.0), (xa, 0.0)],
                line: (xa, xa + b, 2.0 * r / b, 0.0),
            }
        }
    }

    /// Total force, N.
    pub fn total(&self) -> f64 {
        let (x0, x1, q0, q1) = self.line;
        self.points[0].1 + self.points[1].1 + 0.5 * (x1 - x0) * (q0 + q1)
    }

    /// Moment about x = 0 (Σ F x), N·m.
    pub fn moment(&self) -> f64 {
        let (x0, x1, q0, q1) = self.line;
        let m = crate::hull::linear_moments(x0, x1, q0, q1);
        self.points[0].0 * self.points[0].1 + self.points[1].0 * self.points[1].1 + m[1]
    }

    /// The part at or aft of `x`: its force (N) and its moment about x = 0 (Σ F x, N·m).
    /// Points at `x` count as aft of it.
    pub fn aft_of(&self, x: f64) -> (f64, f64) {
        let (mut f, mut m) = (0.0, 0.0);
        for &(xp, fp) in &self.points {
            if xp <= x {
                f += fp;
                m += fp * xp;
            }
        }
        let (x0, x1, q0, _) = self.line;
        if x1 > x0 && x > x0 {
            let end = x.min(x1);
            let [s0, s1, _] = crate::hull::linear_moments(x0, end, q0, self.q_at(end));
            f += s0;
            m += s1;
        }
        (f, m)
    }

    /// Line load value at x (0 outside the line).
    pub fn q_at(&self, x: f64) -> f64 {
        let (x0, x1, q0, q1) = self.line;
        if x1 <= x0 || x < x0 || x > x1 {
            0.0
        } else {
            q0 + (q1 - q0) * (x - x0) / (x1 - x0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shelf_examples_of_the_spec() {
        // statics.md §2.6: 10 ft shelf, R = 247 LT at mid-length → uniform 24.7 LT/ft; at 1/3
        // of the shelf from the FP → a full triangle, 49.4 LT/ft at the FP down to 0.
        let (xa, xb, r) = (0.0, 10.0, 247.0);
        let d = Distribution::shelf(xa, xb, r, 5.0);
        assert!((d.line.2 - 24.7).abs() < 1e-12 && (d.line.3 - 24.7).abs() < 1e-12);
        let d = Distribution::shelf(xa, xb, r, 10.0 - 10.0 / 3.0);
        // (At e = ℓ/6 exactly the trapezoid and the triangle coincide.)
        assert!((d.line.3 - 49.4).abs() < 1e-9 && d.line.2.abs() < 1e-12 && d.line.0.abs() < 1e-9);
        let d = Distribution::shelf(xa, xb, r, 8.0);
        assert!((d.line.0 - 4.0).abs() < 1e-12 && (d.line.3 - 2.0 * r / 6.0).abs() < 1e-12);
        // Any: total R and moment R x_R.
        for xr in [0.5, 2.0, 4.0, 5.0, 6.5, 9.9] {
            let d = Distribution::shelf(xa, xb, r, xr);
            assert!(
                (d.total() - r).abs() < 1e-9 && (d.moment() - r * xr).abs() < 1e-9,
                "x_R {xr}"
            );
            let (x0, x1, q0, q1) = d.line;
            assert!(q0 >= -1e-12 && q1 >= -1e-12 && x0 >= xa - 1e-12 && x1 <= xb + 1e-12);
        }
        let d = Distribution::two_points(2.0, 8.0, 100.0, 3.5);
        assert!((d.total() - 100.0).abs() < 1e-12 && (d.moment() - 350.0).abs() < 1e-9);
    }
}
