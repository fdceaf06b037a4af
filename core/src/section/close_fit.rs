//! The close-fit section solver in water of finite depth and in deep water
//! (docs/finite-depth.md §2): the hybrid method of Bai & Yeung. The water near the section
//! is the inner region, bounded by the section's own contour, the free surface, the centre
//! line below the keel and, in finite depth, the sea bed and a vertical line y = y_m beside
//! the section, in deep water a quarter circle round the waterline centre. It is solved by
//! boundary elements with the plain log kernel on straight panels (integrals in closed form).
//! Outside, the potential is the depth's propagating and evanescent modes (finite depth) or
//! Ursell's wave term and wave-free multipoles (deep water), whose Dirichlet-to-Neumann map
//! closes the inner problem. No special Green function, no irregular frequencies, and the
//! water under the keel is part of the inner region, resolved by its own panels however thin
//! the gap.
//!
//! Coordinates: y to port, z up from the calm surface, the section symmetric about y = 0;
//! one half (y ≥ 0) is solved, heave with ∂φ/∂y = 0 on the centre line below the keel, sway
//! and roll with φ = 0 there. Roll is about the waterline point, positive starboard down
//! (n₄ = y n_z − z n_y), e^{iωt}.

use super::excitation::SectionalForce;
use crate::depth::{evanescent_number, Evanescent, Propagating, Vertical};
use crate::environment::Environment;
use crate::error::{positive, Error, Field, Result};
use crate::linalg::dense::{lu_factor, lu_solve};
use crate::linalg::C64;
use crate::special::e1::exp_e1;
use core::f64::consts::PI;

/// Capacity: panels on the whole inner boundary.
pub const MAX_PANELS: usize = 256;
/// Capacity: panels on the matching line (and so evanescent modes).
pub const MAX_MATCHING: usize = 48;
/// Capacity: points of a section's offsets.
pub const MAX_POINTS: usize = 32;
/// The section shapes the panels resolve: B/T from 0.1 to 200 (no half-breadth beyond 200 T).
pub const MIN_BEAM_TO_DRAFT: f64 = 0.1;
/// See [`MIN_BEAM_TO_DRAFT`].
pub const MAX_BEAM_TO_DRAFT: f64 = 200.0;
/// The thinnest keel gap solved, relative to the draft (the wave stage keeps 5 % by default;
/// below 0.1 % the film's panels would not fit the capacity).
pub const MIN_GAP_TO_DRAFT: f64 = 1e-3;
/// The largest difference between the damping from the pressure and from the radiated
/// waves' energy flux, relative to the larger of the mode's added mass and damping, that a
/// result may carry (resolved sections stay below 1 %: docs/finite-depth.md §4).
pub const MAX_ENERGY_RESIDUAL: f64 = 0.05;

/// The half-breadths `y[i]` of a section at heights `z[i]` above the keel, keel first,
/// the last point on the waterline (its height is the draft).
#[derive(Debug, Clone, Copy)]
pub struct Offsets<'a> {
    /// Half-breadths, m (≥ 0).
    pub y: &'a [f64],
    /// Heights above the keel, m (non-decreasing, the first 0).
    pub z: &'a [f64],
}

/// How finely the boundary is cut: the number of panels on the section's half contour
/// (the other boundaries follow from the panel size it gives and from the keel gap).
#[derive(Debug, Clone, Copy)]
pub struct Resolution {
    /// Panels on the half contour, before the gap refinement.
    pub body: usize,
}

impl Default for Resolution {
    /// About 150 panels in all: added mass and damping within about 0.6 % of their converged
    /// values (docs/finite-depth-convergence.md).
    fn default() -> Self {
        Resolution { body: 48 }
    }
}

/// The area of the half section below the waterline, m² (the trapezoids of its offsets).
pub fn half_area(o: &Offsets) -> f64 {
    o.y.windows(2)
        .zip(o.z.windows(2))
        .map(|(y, z)| 0.5 * (y[0] + y[1]) * (z[1] - z[0]))
        .sum()
}

/// A station's offsets cut at the draft `draft` (m above the keel): the points below it and
/// the half-breadth interpolated on the waterline, into `y`, `z` (capacity [`MAX_POINTS`]);
/// returns how many. `hy`, `hz`: half-breadths at heights above the keel, keel first, heights
/// non-decreasing.
pub fn cut_at_draft(
    hy: &[f64],
    hz: &[f64],
    draft: f64,
    y: &mut [f64; MAX_POINTS],
    z: &mut [f64; MAX_POINTS],
) -> Result<usize> {
    positive(Field::SectionDraft, draft)?;
    if hy.len() != hz.len() || hy.len() < 2 {
        return Err(Error::invalid(Field::Count, hy.len() as f64));
    }
    let too_many = Error::invalid(Field::Count, hy.len() as f64);
    let mut n = 0;
    // The last point kept below the waterline.
    let mut last: Option<(f64, f64)> = None;
    for (i, (&yi, &zi)) in hy.iter().zip(hz).enumerate() {
        if !(zi.is_finite() && yi.is_finite()) {
            let (field, v) = if zi.is_finite() {
                (Field::HalfBreadth, yi)
            } else {
                (Field::OffsetHeight, zi)
            };
            return Err(Error::invalid(field, v).at_index(i));
        }
        let (Some(ys), Some(zs)) = (y.get_mut(n), z.get_mut(n)) else {
            return Err(too_many);
        };
        if zi < draft {
            (*ys, *zs) = (yi, zi);
            last = Some((yi, zi));
            n += 1;
            continue;
        }
        // The waterline: interpolate between the last point below and this one.
        let (y0, z0) = last.unwrap_or((yi, zi));
        let yw = if zi > z0 {
            y0 + (yi - y0) * (draft - z0) / (zi - z0)
        } else {
            yi
        };
        (*ys, *zs) = (yw, draft);
        return Ok(n + 1);
    }
    // Offsets ending below the draft: the section is wall-sided above its last point.
    let (Some(ys), Some(zs), Some((yl, _))) = (y.get_mut(n), z.get_mut(n), last) else {
        return Err(too_many);
    };
    (*ys, *zs) = (yl, draft);
    Ok(n + 1)
}

/// Which boundary a panel lies on (`repr(u8)`, `Body` = 0: a zeroed workspace is valid).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
enum Part {
    Body,
    FreeSurface,
    Matching,
    Seabed,
    CentreLine,
}

/// A straight panel: its ends, midpoint, length and the normal pointing out of the fluid.
#[derive(Debug, Clone, Copy)]
struct Panel {
    a: (f64, f64),
    b: (f64, f64),
    mid: (f64, f64),
    len: f64,
    normal: (f64, f64),
    part: Part,
}

const NO_PANEL: Panel = Panel {
    a: (0.0, 0.0),
    b: (0.0, 0.0),
    mid: (0.0, 0.0),
    len: 0.0,
    normal: (0.0, 0.0),
    part: Part::Body,
};

impl Panel {
    fn new(a: (f64, f64), b: (f64, f64), part: Part) -> Panel {
        let (dy, dz) = (b.0 - a.0, b.1 - a.1);
        let len = libm::hypot(dy, dz);
        // The fluid lies to the left of the direction of travel: the outward normal is the
        // tangent turned to the right.
        let (ty, tz) = (dy / len, dz / len);
        Panel {
            a,
            b,
            mid: (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1)),
            len,
            normal: (tz, -ty),
            part,
        }
    }

    /// The normal out of the body into the fluid (body panels).
    fn body_normal(&self) -> (f64, f64) {
        (-self.normal.0, -self.normal.1)
    }

    /// ∫ ln r ds and ∫ ∂(ln r)/∂n ds over this panel for the field point `p` (closed form).
    fn influence(&self, p: (f64, f64)) -> (f64, f64) {
        let (ty, tz) = (
            (self.b.0 - self.a.0) / self.len,
            (self.b.1 - self.a.1) / self.len,
        );
        let (dy, dz) = (p.0 - self.a.0, p.1 - self.a.1);
        let xi = dy * ty + dz * tz;
        let eta = dy * self.normal.0 + dz * self.normal.1;
        let (u1, u2) = (-xi, self.len - xi);
        let tiny = 1e-12 * self.len;
        if eta.abs() <= tiny {
            let f = |u: f64| {
                if u == 0.0 {
                    0.0
                } else {
                    u * libm::log(u.abs()) - u
                }
            };
            (f(u2) - f(u1), 0.0)
        } else {
            let f = |u: f64| 0.5 * u * libm::log(u * u + eta * eta) - u + eta * libm::atan(u / eta);
            let h = -(libm::atan(u2 / eta) - libm::atan(u1 / eta));
            (f(u2) - f(u1), h)
        }
    }
}

/// The inner region's boundary: panels in order round the region, the fluid on their left.
#[derive(Debug, Clone, Copy)]
struct Mesh {
    panels: [Panel; MAX_PANELS],
    n: usize,
    depth: f64,
    y_m: f64,
}

/// How a segment's panels are spaced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Spacing {
    /// Equal panels.
    Even,
    /// Clustered towards both ends (cosine spacing).
    Ends,
    /// Clustered towards the first end (half-cosine).
    Start,
    /// Clustered towards the last end.
    End,
}

/// Append panels cutting the segment a → b into `m` pieces.
fn push_segment(
    mesh: &mut Mesh,
    a: (f64, f64),
    b: (f64, f64),
    m: usize,
    spacing: Spacing,
    part: Part,
) -> Result<()> {
    let m = m.max(1);
    let at = |i: usize| {
        let t = i as f64 / m as f64;
        let s = match spacing {
            Spacing::Even => t,
            Spacing::Ends => 0.5 * (1.0 - libm::cos(PI * t)),
            Spacing::Start => 1.0 - libm::cos(0.5 * PI * t),
            Spacing::End => libm::sin(0.5 * PI * t),
        };
        (a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1))
    };
    for i in 0..m {
        let Some(slot) = mesh.panels.get_mut(mesh.n) else {
            return Err(Error::invalid(Field::Count, (mesh.n + 1) as f64));
        };
        *slot = Panel::new(at(i), at(i + 1), part);
        mesh.n += 1;
    }
    Ok(())
}

/// Panels for a length at spacing `delta` (at least `min`).
fn count(len: f64, delta: f64, min: usize) -> usize {
    let n = libm::ceil(len / delta);
    if n.is_finite() && n > 0.0 {
        (n as usize).max(min)
    } else {
        min
    }
}

/// A half contour as the mesh is cut from it.
struct Contour {
    /// Its points (y, z), waterline first, z from the calm surface, closed on the centre line
    /// below the keel (hence one more than the offsets may have).
    points: heapless::Vec<(f64, f64), { MAX_POINTS + 1 }>,
    /// The half-beam at the waterline, m.
    half_beam: f64,
    /// The draft, m.
    draft: f64,
}

/// The smallest angle between a contour's two segments at a point: below it the contour
/// folds back on itself (a plate of no thickness the panels cannot resolve).
const MIN_INTERIOR_ANGLE_RAD: f64 = 5.0 * PI / 180.0;

/// Refuse a contour that folds back at a point or crosses itself (a re-entrant section).
fn folded_or_crossing(pts: &[(f64, f64)]) -> Result<()> {
    let sub = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0, a.1 - b.1);
    let cross = |a: (f64, f64), b: (f64, f64)| a.0 * b.1 - a.1 * b.0;
    let dot = |a: (f64, f64), b: (f64, f64)| a.0 * b.0 + a.1 * b.1;
    for (i, w) in pts.windows(3).enumerate() {
        let &[a, b, c] = w else { continue };
        let (u, v) = (sub(a, b), sub(c, b));
        let angle = libm::atan2(cross(u, v).abs(), dot(u, v));
        if angle < MIN_INTERIOR_ANGLE_RAD {
            return Err(Error::invalid(Field::HalfBreadth, b.0).at_index(i + 1));
        }
    }
    // Segments that are not neighbours must not meet.
    for (i, s1) in pts.windows(2).enumerate() {
        let &[a, b] = s1 else { continue };
        for (j, s2) in pts.windows(2).enumerate().skip(i + 2) {
            let &[c, d] = s2 else { continue };
            let (ab, cd) = (sub(b, a), sub(d, c));
            let d1 = cross(ab, sub(c, a));
            let d2 = cross(ab, sub(d, a));
            let d3 = cross(cd, sub(a, c));
            let d4 = cross(cd, sub(b, c));
            if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
                return Err(Error::invalid(Field::HalfBreadth, c.0).at_index(j));
            }
        }
    }
    Ok(())
}

/// The half contour of `o`.
fn contour(o: &Offsets) -> Result<Contour> {
    let n = o.y.len();
    if n != o.z.len() || !(2..=MAX_POINTS).contains(&n) {
        return Err(Error::invalid(Field::Count, n as f64));
    }
    let mut below = 0.0;
    for (i, (&y, &z)) in o.y.iter().zip(o.z).enumerate() {
        if !(y.is_finite() && y >= 0.0) {
            return Err(Error::invalid(Field::HalfBreadth, y).at_index(i));
        }
        if !z.is_finite() || (i == 0 && z != 0.0) || z < below {
            // A height going down again is a re-entrant contour.
            return Err(Error::invalid(Field::OffsetHeight, z).at_index(i));
        }
        below = z;
    }
    let (Some(&draft), Some(&half_beam)) = (o.z.last(), o.y.last()) else {
        return Err(Error::invalid(Field::Count, n as f64));
    };
    positive(Field::SectionDraft, draft)?;
    positive(Field::SectionBeam, half_beam)?;
    if 2.0 * half_beam < MIN_BEAM_TO_DRAFT * draft || 2.0 * half_beam > MAX_BEAM_TO_DRAFT * draft {
        // A plate, upright or lying flat, that the panels cannot resolve.
        return Err(Error::invalid(Field::SectionBeam, 2.0 * half_beam));
    }
    for (i, &yi) in o.y.iter().enumerate() {
        if yi > MAX_BEAM_TO_DRAFT * draft {
            return Err(Error::invalid(Field::HalfBreadth, yi).at_index(i));
        }
    }
    // Waterline first; repeated points dropped; closed on the centre line below the keel.
    // At most MAX_POINTS offsets and one closing point: the pushes cannot overflow, and would
    // be refused naming the count if they did.
    let full = || Error::invalid(Field::Count, n as f64);
    let mut points = heapless::Vec::new();
    for (&y, &z) in o.y.iter().zip(o.z).rev() {
        let p = (y, z - draft);
        let fresh = points
            .last()
            .is_none_or(|q: &(f64, f64)| libm::hypot(p.0 - q.0, p.1 - q.1) > 1e-9 * draft);
        if fresh {
            points.push(p).map_err(|_| full())?;
        }
    }
    if points.last().is_some_and(|q| q.0 > 0.0) {
        // A flat of keel: close the contour on the centre line.
        points.push((0.0, -draft)).map_err(|_| full())?;
    }
    folded_or_crossing(&points)?;
    Ok(Contour {
        points,
        half_beam,
        draft,
    })
}

/// The length of a polyline.
fn polyline_length(pts: &[(f64, f64)]) -> f64 {
    pts.windows(2)
        .map(|w| match *w {
            [a, b] => libm::hypot(b.0 - a.0, b.1 - a.1),
            _ => 0.0,
        })
        .sum()
}

impl Mesh {
    /// The inner boundary in deep water: centre line below the keel down to a quarter
    /// circle of radius R round the waterline centre, the circle, the free surface from R to
    /// the section, the section.
    fn try_build_deep(mesh: &mut Mesh, pts: &[(f64, f64)], b: f64, delta: f64) -> Result<()> {
        let r_max = pts.iter().fold(0.0f64, |m, p| m.max(libm::hypot(p.0, p.1)));
        // The exterior expansion converges like (r_max/R)^n on the circle; with about half
        // as many multipoles as the arc has panels, R = 1.25 r_max is converged (the results
        // move by less than the panels' own error between R = 1.25 and 2 r_max).
        let radius = 1.25 * r_max;
        (mesh.n, mesh.depth, mesh.y_m) = (0, 0.0, radius);
        let coarse = 2.0 * delta;
        let keel = pts.last().copied().unwrap_or((0.0, 0.0));
        push_segment(
            mesh,
            keel,
            (0.0, -radius),
            count(radius + keel.1, coarse, 2),
            Spacing::Ends,
            Part::CentreLine,
        )?;
        let n_arc = count(0.5 * PI * radius, 1.5 * delta, 16).min(32);
        for i in 0..n_arc {
            // Clustered towards the free surface, where the short waves live.
            let th = |i: usize| 0.5 * PI * libm::sin(0.5 * PI * i as f64 / n_arc as f64);
            let at = |a: f64| (radius * libm::sin(a), -radius * libm::cos(a));
            let Some(slot) = mesh.panels.get_mut(mesh.n) else {
                return Err(Error::invalid(Field::Count, (mesh.n + 1) as f64));
            };
            *slot = Panel::new(at(th(i)), at(th(i + 1)), Part::Matching);
            mesh.n += 1;
        }
        push_segment(
            mesh,
            (radius, 0.0),
            (b, 0.0),
            count(radius - b, 0.75 * coarse, 4),
            Spacing::Ends,
            Part::FreeSurface,
        )?;
        for w in pts.windows(2) {
            let &[a, b] = w else { continue };
            let len = libm::hypot(b.0 - a.0, b.1 - a.1);
            let n = count(len, delta, 1);
            let spacing = if n >= 3 { Spacing::Ends } else { Spacing::Even };
            push_segment(mesh, a, b, n, spacing, Part::Body)?;
        }
        Ok(())
    }

    /// The inner boundary of `o` in depth `h`: centre line below the keel, sea bed, matching
    /// line, free surface, then the section from the waterline to the keel.
    fn build(mesh: &mut Mesh, o: &Offsets, h: f64, res: Resolution) -> Result<()> {
        let c = contour(o)?;
        let (pts, b, t) = (c.points.as_slice(), c.half_beam, c.draft);
        if h == 0.0 {
            let perimeter = polyline_length(pts);
            let mut delta = perimeter / res.body.max(4) as f64;
            loop {
                match Mesh::try_build_deep(mesh, pts, b, delta) {
                    Err(Error::Invalid {
                        field: Field::Count,
                        ..
                    }) if delta < perimeter => delta *= 1.25,
                    r => return r,
                }
            }
        }
        if !(h.is_finite() && h >= t * (1.0 + MIN_GAP_TO_DRAFT)) {
            return Err(Error::invalid(Field::WaterDepth, h));
        }
        let gap = h - t;
        let perimeter = polyline_length(pts);
        let mut delta = perimeter / res.body.max(4) as f64;
        // Panels no longer than twice the keel gap under the keel, so that the thin film is
        // resolved; coarsened if the whole boundary would not fit.
        let mut fine = delta.min(2.0 * gap);
        loop {
            match Mesh::try_build(mesh, pts, b, t, h, delta, fine) {
                Ok(()) => return Ok(()),
                Err(Error::Invalid {
                    field: Field::Count,
                    ..
                }) if fine < 1e3 * perimeter => {
                    fine *= 1.25;
                    delta = delta.max(fine);
                }
                Err(e) => return Err(e),
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn try_build(
        mesh: &mut Mesh,
        pts: &[(f64, f64)],
        b: f64,
        t: f64,
        h: f64,
        delta: f64,
        fine: f64,
    ) -> Result<()> {
        // The matching line close beside the section: the discrete free surface's own wave
        // error grows with its length, and the line's evanescent modes (as many as its panels)
        // carry the near field however deep the water.
        (mesh.n, mesh.depth, mesh.y_m) = (0, h, b + t.max(0.5 * b));
        let y_m = mesh.y_m;
        let gap = h - t;
        let keel = pts.last().copied().unwrap_or((0.0, 0.0));
        // The boundaries away from the section carry smooth potentials: twice the body's
        // spacing there, clustered towards the section and the keel.
        let coarse = 2.0 * delta;
        // Centre line from the keel down to the bed.
        // Far boundaries carry potentials smooth on the scale of the depth: their panels are
        // capped (cosine spacing keeps them fine where they meet the rest).
        const FAR: usize = 48;
        push_segment(
            mesh,
            keel,
            (0.0, -h),
            count(gap, 2.0 * fine, 2).min(FAR),
            Spacing::Start,
            Part::CentreLine,
        )?;
        // Sea bed under the section (as fine as the body's bottom) and out to the matching
        // line.
        let under = pts.iter().fold(0.0f64, |m, p| m.max(p.0));
        push_segment(
            mesh,
            (0.0, -h),
            (under, -h),
            count(under, fine, 4),
            Spacing::Ends,
            Part::Seabed,
        )?;
        push_segment(
            mesh,
            (under, -h),
            (y_m, -h),
            count(y_m - under, coarse, 2).min(FAR),
            Spacing::Ends,
            Part::Seabed,
        )?;
        let n_m = count(h, delta, 12).min(MAX_MATCHING);
        push_segment(
            mesh,
            (y_m, -h),
            (y_m, 0.0),
            n_m,
            Spacing::End,
            Part::Matching,
        )?;
        push_segment(
            mesh,
            (y_m, 0.0),
            (b, 0.0),
            count(y_m - b, 0.75 * coarse, 4),
            Spacing::Ends,
            Part::FreeSurface,
        )?;
        for w in pts.windows(2) {
            let &[a, b] = w else { continue };
            let len = libm::hypot(b.0 - a.0, b.1 - a.1);
            // Within two gaps of the keel the fine spacing applies.
            let low = a.1.min(b.1) < -t + 2.0 * gap;
            let d = if low { fine } else { delta };
            let n = count(len, d, 1);
            let spacing = if n >= 3 { Spacing::Ends } else { Spacing::Even };
            push_segment(mesh, a, b, n, spacing, Part::Body)?;
        }
        Ok(())
    }

    fn panels(&self) -> &[Panel] {
        self.panels.get(..self.n).unwrap_or(&[])
    }

    /// The matching boundary's panels (contiguous) and where they start.
    fn matching(&self) -> Result<(usize, &[Panel])> {
        let panels = self.panels();
        let first = panels
            .iter()
            .position(|p| p.part == Part::Matching)
            .unwrap_or(0);
        let nm = panels.iter().filter(|p| p.part == Part::Matching).count();
        match panels.get(first..first + nm) {
            Some(line) if nm > 0 => Ok((first, line)),
            _ => Err(Error::invalid(Field::Count, nm as f64)),
        }
    }
}

/// Deep water outside the circle r = R (docs/finite-depth.md §2): basis function `m` of the
/// symmetry `sym` and its gradient (∂/∂y, ∂/∂z) at (y, z), y > 0. m = 0 is the wave term
/// (Ursell's source for heave, its y-derivative over K for sway and roll), outgoing:
/// S = −Re[e^u E1(u)] + iπ e^{Kz} e^{−iKy}, u = K(z + iy), and A = (1/K) ∂S/∂y; m ≥ 1 the
/// wave-free multipoles scaled to 1 on the circle, with Z = (−z + iy)/R = (r/R) e^{iθ}:
/// heave Re Z^{−2m} + KR/(2m−1) Re Z^{−(2m−1)}, sway and roll −Im Z^{−(2m+1)} −
/// KR/(2m) Im Z^{−2m}.
fn deep_basis(sym: Symmetry, m: usize, big_k: f64, radius: f64, p: (f64, f64)) -> [C64; 3] {
    let (y, z) = p;
    if m == 0 {
        let u = C64::new(big_k * z, big_k * y);
        let eue1 = exp_e1(u);
        let inv = C64::new(1.0, 0.0) / u;
        let f = eue1 - inv;
        let g = f + inv * inv;
        let ez = libm::exp(big_k * z);
        let e = C64::new(ez * libm::cos(big_k * y), -ez * libm::sin(big_k * y));
        let i = C64::new(0.0, 1.0);
        let re = |c: C64| C64::new(c.re, 0.0);
        return match sym {
            Symmetry::Even => [
                re(-eue1) + i * PI * e,
                (re(-i * f) + PI * e) * big_k,
                (re(-f) + i * PI * e) * big_k,
            ],
            Symmetry::Odd => [
                re(-i * f) + PI * e,
                (re(g) - i * PI * e) * big_k,
                (re(-i * g) + PI * e) * big_k,
            ],
        };
    }
    let [a, b] = multipole_terms(sym, m, radius, p);
    let c2 = multipole_weight(sym, m, big_k, radius);
    [
        C64::new(a[0] + c2 * b[0], 0.0),
        C64::new(a[1] + c2 * b[1], 0.0),
        C64::new(a[2] + c2 * b[2], 0.0),
    ]
}

/// The weight KR/(2m − 1) (heave) or KR/(2m) (sway, roll) of the second term of the
/// wave-free multipole m ≥ 1 of [`deep_basis`]: its only dependence on the frequency.
fn multipole_weight(sym: Symmetry, m: usize, big_k: f64, radius: f64) -> f64 {
    match sym {
        Symmetry::Even => big_k * radius / (2 * m).saturating_sub(1).max(1) as f64,
        Symmetry::Odd => big_k * radius / (2 * m).max(1) as f64,
    }
}

/// The two frequency-independent terms (value, ∂/∂y, ∂/∂z) of the wave-free multipole
/// m ≥ 1 of [`deep_basis`] at (y, z): heave Re Z^{−2m} and Re Z^{−(2m−1)}, sway and roll
/// −Im Z^{−(2m+1)} and −Im Z^{−2m}.
fn multipole_terms(sym: Symmetry, m: usize, radius: f64, p: (f64, f64)) -> [[f64; 3]; 2] {
    let (y, z) = p;
    // Z^{−n} and Z^{−n−1} for the two orders of this multipole.
    let zs = C64::new(-z / radius, y / radius);
    let inv = C64::new(1.0, 0.0) / zs;
    let (n1, n2) = match sym {
        Symmetry::Even => (2 * m, (2 * m).saturating_sub(1)),
        Symmetry::Odd => (2 * m + 1, 2 * m),
    };
    let pow = |n: usize| {
        let mut v = C64::new(1.0, 0.0);
        for _ in 0..n {
            v *= inv;
        }
        v
    };
    // For F = Z^{−n}: U = Re F has ∂U/∂y = n Im Z^{−n−1} / R, ∂U/∂z = n Re Z^{−n−1} / R;
    // for −Im F: ∂/∂y = n Re Z^{−n−1} / R, ∂/∂z = −n Im Z^{−n−1} / R.
    let term = |n: usize| -> [f64; 3] {
        let (f, f1) = (pow(n), pow(n + 1));
        let nr = n as f64 / radius;
        match sym {
            Symmetry::Even => [f.re, nr * f1.im, nr * f1.re],
            Symmetry::Odd => [-f.im, nr * f1.re, -nr * f1.im],
        }
    };
    [term(n1), term(n2)]
}
/// Symmetric (heave) or antisymmetric (sway, roll) half problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Symmetry {
    Even,
    Odd,
}

/// What one frequency's solve gives: per unit length, SI, the section's whole breadth.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CloseFitCoefficients {
    /// Sway added mass a22, kg/m, and damping b22, kg/(m·s).
    pub a22: f64,
    /// Sway damping.
    pub b22: f64,
    /// Heave added mass a33.
    pub a33: f64,
    /// Heave damping b33.
    pub b33: f64,
    /// Roll added inertia about the waterline point a44, kg·m²/m.
    pub a44: f64,
    /// Roll damping b44.
    pub b44: f64,
    /// Sway force per unit roll acceleration a24, kg·m/m.
    pub a24: f64,
    /// Sway–roll damping coupling b24.
    pub b24: f64,
    /// Roll moment per unit sway acceleration a42 (equals a24: reciprocity).
    pub a42: f64,
    /// Roll moment per unit sway velocity b42 (equals b24).
    pub b42: f64,
    /// The same dampings from the radiated wave's energy flux: b22, b33, b44.
    pub far_field_damping: [f64; 3],
    /// Exciting force per unit wave amplitude of a beam sea travelling to +y (the crest at
    /// y = 0 at t = 0), from the diffraction solution: sway, heave, roll (N/m, N·m/m).
    pub exciting: [C64; 3],
    /// The same by the Haskind relation from the radiation potentials.
    pub exciting_haskind: [C64; 3],
    /// Propagating wave number k, rad/m.
    pub wave_number: f64,
    /// Panels used.
    pub panels: usize,
}

/// K y_m (y_m the inner region's half-width) of the free-surface constant that stands for
/// the infinite frequency in [`CloseFitWorkspace::solve_infinite_frequency`].
pub const INFINITE_K_Y_M: f64 = 1e9;

/// The added masses of a section at the infinite frequency, per unit length, the whole
/// breadth, roll about the waterline point (kg/m, kg·m/m, kg·m²/m).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InfiniteFrequency {
    /// Sway a22(∞).
    pub a22: f64,
    /// Heave a33(∞).
    pub a33: f64,
    /// Roll a44(∞).
    pub a44: f64,
    /// Sway force per unit roll acceleration a24(∞).
    pub a24: f64,
    /// Roll moment per unit sway acceleration a42(∞) (equals a24: reciprocity).
    pub a42: f64,
}

/// |p − f| relative to the larger of the two.
fn relative_difference(p: f64, f: f64) -> f64 {
    (p - f).abs() / p.abs().max(f.abs()).max(f64::MIN_POSITIVE)
}

impl CloseFitCoefficients {
    /// Per mode (sway, heave, roll), the relative difference between the damping from the
    /// pressure and from the radiated waves' energy flux.
    pub fn energy_residuals(&self) -> [f64; 3] {
        [
            relative_difference(self.b22, self.far_field_damping[0]),
            relative_difference(self.b33, self.far_field_damping[1]),
            relative_difference(self.b44, self.far_field_damping[2]),
        ]
    }

    /// The largest of [`CloseFitCoefficients::energy_residuals`].
    pub fn energy_residual(&self) -> f64 {
        self.energy_residuals().into_iter().fold(0.0f64, f64::max)
    }
}

impl From<&CloseFitCoefficients> for super::SectionCoefficients {
    /// The close-fit results in the shape the wave stage and the C ABI share: the
    /// coefficients, the energy residual (largest of the three modes, each also given) and
    /// the reciprocity residual of a24 and a42; no flags, no Lewis-only figures.
    fn from(c: &CloseFitCoefficients) -> Self {
        let [sway, heave, roll] = c.energy_residuals();
        super::SectionCoefficients {
            a22: c.a22,
            b22: c.b22,
            a24: c.a24,
            b24: c.b24,
            a44: c.a44,
            b44: c.b44,
            a33: c.a33,
            b33: c.b33,
            energy_residual: c.energy_residual(),
            residual_sway: sway,
            residual_heave: heave,
            residual_roll: roll,
            reciprocity_residual: relative_difference(c.a24, c.a42),
            ..Default::default()
        }
    }
}

/// A body panel's normal velocity in one mode of motion.
type NormalVelocity = fn(&Panel) -> f64;

/// The radiation modes: their symmetry and the body's normal velocity per unit velocity
/// (∂φ/∂n out of the fluid, −n of the body's outward normal component): heave −n_z, sway
/// −n_y, roll −(y n_z − z n_y).
const RADIATION: [(Symmetry, NormalVelocity); 3] = [
    (Symmetry::Even, |p| -p.body_normal().1),
    (Symmetry::Odd, |p| -p.body_normal().0),
    (Symmetry::Odd, |p| {
        let (ny, nz) = p.body_normal();
        -(p.mid.0 * nz - p.mid.1 * ny)
    }),
];

/// Capacity: the deep-water map's basis functions (the wave term and the multipoles).
const MAX_BASIS: usize = MAX_MATCHING / 2 + 1;

/// Capacity: the columns of the system that change with the frequency (the free surface's
/// and the matching line's panels).
pub const MAX_COUPLED: usize = 128;

/// The solver's caller-owned memory: the mesh, the frequency-independent influence matrices
/// of one section and, for each symmetry, the factored frequency-independent base system and
/// its solutions for the frequency-dependent columns (computed once by
/// [`CloseFitWorkspace::prepare`]); the small capacitance system of one frequency and the
/// right-hand sides (docs/finite-depth.md §4).
pub struct CloseFitWorkspace {
    mesh: Mesh,
    ln_r: [f64; MAX_PANELS * MAX_PANELS],
    dn_ln_r: [f64; MAX_PANELS * MAX_PANELS],
    /// The base matrix B of each symmetry (even, odd), LU-factored in place.
    base: [f64; 2 * MAX_PANELS * MAX_PANELS],
    base_pivots: [[usize; MAX_PANELS]; 2],
    /// The frequency-dependent columns: the free surface's (`n_surface` of them), then the
    /// matching line's.
    coupled: [usize; MAX_COUPLED],
    n_coupled: usize,
    n_surface: usize,
    /// B⁻¹ G[:, coupled] of each symmetry, row-major n × `n_coupled`.
    solved_columns: [f64; 2 * MAX_PANELS * MAX_COUPLED],
    /// B⁻¹b of the radiation modes of [`RADIATION`] (their right-hand sides do not change
    /// with the frequency).
    radiation_base: [[f64; MAX_PANELS]; 3],
    /// The free-surface constant the base matrix carries, rad/m (< 0: no sloshing mode).
    k_base: f64,
    /// Deep water: the multipoles' two terms on the arc's panels of each symmetry, value and
    /// normal derivative of each ([`multipole_terms`]).
    arc_terms: [[[[f64; 4]; MAX_BASIS]; MAX_MATCHING]; 2],
    /// The circle map's scratch: basis values and normal derivatives on the arc, and the
    /// least-squares normal matrix.
    fit_values: [[C64; MAX_BASIS]; MAX_MATCHING],
    fit_normals: [[C64; MAX_BASIS]; MAX_MATCHING],
    fit_normal_matrix: [C64; MAX_BASIS * MAX_BASIS],
    /// The capacitance matrix I + Pᵀ B⁻¹ G D(K) of the current frequency and symmetry,
    /// factored, and the current symmetry's index.
    capacitance: [C64; MAX_COUPLED * MAX_COUPLED],
    capacitance_pivots: [usize; MAX_COUPLED],
    rhs: [[C64; MAX_PANELS]; 3],
    dtn: [C64; MAX_MATCHING * MAX_MATCHING],
    far_row: [C64; MAX_MATCHING],
    /// The heave potential of the last solve (the odd problem reuses the right-hand sides).
    heave: [C64; MAX_PANELS],
    /// The last solve's frequency and vertical function (valid when `solved`).
    omega: f64,
    vertical: Vertical,
    solved: bool,
    prepared: bool,
    /// What the prepared mesh was cut from (so an identical request skips the work).
    key: ([f64; MAX_POINTS], [f64; MAX_POINTS], usize, f64, usize),
}

const C0: C64 = C64::new(0.0, 0.0);

impl CloseFitWorkspace {
    /// An empty workspace (prepare a section before solving).
    pub const EMPTY: CloseFitWorkspace = CloseFitWorkspace {
        mesh: Mesh {
            panels: [NO_PANEL; MAX_PANELS],
            n: 0,
            depth: 0.0,
            y_m: 0.0,
        },
        ln_r: [0.0; MAX_PANELS * MAX_PANELS],
        dn_ln_r: [0.0; MAX_PANELS * MAX_PANELS],
        base: [0.0; 2 * MAX_PANELS * MAX_PANELS],
        base_pivots: [[0; MAX_PANELS]; 2],
        coupled: [0; MAX_COUPLED],
        n_coupled: 0,
        n_surface: 0,
        solved_columns: [0.0; 2 * MAX_PANELS * MAX_COUPLED],
        radiation_base: [[0.0; MAX_PANELS]; 3],
        k_base: 0.0,
        arc_terms: [[[[0.0; 4]; MAX_BASIS]; MAX_MATCHING]; 2],
        fit_values: [[C0; MAX_BASIS]; MAX_MATCHING],
        fit_normals: [[C0; MAX_BASIS]; MAX_MATCHING],
        fit_normal_matrix: [C0; MAX_BASIS * MAX_BASIS],
        capacitance: [C0; MAX_COUPLED * MAX_COUPLED],
        capacitance_pivots: [0; MAX_COUPLED],
        rhs: [[C0; MAX_PANELS]; 3],
        dtn: [C0; MAX_MATCHING * MAX_MATCHING],
        far_row: [C0; MAX_MATCHING],
        heave: [C0; MAX_PANELS],
        omega: 0.0,
        vertical: Vertical::Deep(0.0),
        solved: false,
        prepared: false,
        key: ([0.0; MAX_POINTS], [0.0; MAX_POINTS], 0, 0.0, 0),
    };

    /// Cut the section `o` in depth `h` (m, > the draft; 0 = deep water) into panels and
    /// compute every influence coefficient: the work that does not depend on the frequency.
    pub fn prepare(&mut self, o: &Offsets, h: f64, res: Resolution) -> Result<()> {
        let mut key = ([0.0; MAX_POINTS], [0.0; MAX_POINTS], o.y.len(), h, res.body);
        for (k, v) in key.0.iter_mut().zip(o.y) {
            *k = *v;
        }
        for (k, v) in key.1.iter_mut().zip(o.z) {
            *k = *v;
        }
        let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        if self.prepared
            && key.2 == self.key.2
            && key.3.to_bits() == self.key.3.to_bits()
            && key.4 == self.key.4
            && same(&key.0, &self.key.0)
            && same(&key.1, &self.key.1)
        {
            return Ok(());
        }
        self.prepared = false;
        self.solved = false;
        Mesh::build(&mut self.mesh, o, h, res)?;
        let n = self.mesh.n;
        let panels = self.mesh.panels.get(..n).unwrap_or(&[]);
        let rows = self.ln_r.chunks_exact_mut(n.max(1));
        let drows = self.dn_ln_r.chunks_exact_mut(n.max(1));
        for ((pi, g_row), h_row) in panels.iter().zip(rows).zip(drows) {
            for ((pj, g), h) in panels.iter().zip(g_row.iter_mut()).zip(h_row.iter_mut()) {
                (*g, *h) = pj.influence(pi.mid);
            }
        }
        self.prepare_base()?;
        self.key = key;
        self.prepared = true;
        Ok(())
    }

    /// The frequency-independent part of the system (docs/finite-depth.md §4). The system
    /// A(K) of a frequency differs from a base B only in the free surface's columns (by
    /// (K − K_b) G) and the matching line's (by G T(K), T the Dirichlet-to-Neumann map):
    /// A = B + U D(K) Pᵀ with U = G[:, J], J those columns. B takes the free-surface
    /// condition with K_b < 0, which has no sloshing mode (Green's identity gives
    /// ∫|∇φ|² = K_b ∫ φ² ≤ 0 on a closed tank), so it is regular for both symmetries; it is
    /// factored here once, with B⁻¹U, and each frequency solves only the small capacitance
    /// system I + Pᵀ B⁻¹ U D (Woodbury).
    fn prepare_base(&mut self) -> Result<()> {
        let n = self.mesh.n;
        let short = Error::invalid(Field::Count, n as f64);
        let (first_m, line) = self.mesh.matching()?;
        let nm = line.len();
        let panels = self.mesh.panels.get(..n).ok_or(short)?;
        let mut m = 0;
        for (j, p) in panels.iter().enumerate() {
            if p.part == Part::FreeSurface {
                *self
                    .coupled
                    .get_mut(m)
                    .ok_or(Error::invalid(Field::Count, (m + 1) as f64))? = j;
                m += 1;
            }
        }
        self.n_surface = m;
        for j in first_m..first_m + nm {
            *self
                .coupled
                .get_mut(m)
                .ok_or(Error::invalid(Field::Count, (m + 1) as f64))? = j;
            m += 1;
        }
        self.n_coupled = m;
        self.k_base = -1.0 / self.mesh.y_m.max(f64::MIN_POSITIVE);
        if self.mesh.depth == 0.0 {
            let radius = self.mesh.y_m;
            for (sym, terms) in [Symmetry::Even, Symmetry::Odd]
                .into_iter()
                .zip(self.arc_terms.iter_mut())
            {
                for (p, t_row) in line.iter().zip(terms.iter_mut()) {
                    for (mode, t) in t_row.iter_mut().enumerate().skip(1) {
                        let [a, b] = multipole_terms(sym, mode, radius, p.mid);
                        let dn = |v: [f64; 3]| v[1] * p.normal.0 + v[2] * p.normal.1;
                        *t = [a[0], dn(a), b[0], dn(b)];
                    }
                }
            }
        }
        let ln = self.ln_r.get(..n * n).ok_or(short)?;
        let dn = self.dn_ln_r.get(..n * n).ok_or(short)?;
        let (b_even, b_odd) = self
            .base
            .split_at_mut_checked(MAX_PANELS * MAX_PANELS)
            .ok_or(short)?;
        let (y_even, y_odd) = self
            .solved_columns
            .split_at_mut_checked(MAX_PANELS * MAX_COUPLED)
            .ok_or(short)?;
        // Chunk sizes are never 0 (a chunk size of 0 is a caller error in core).
        let (nc, mc) = (n.max(1), m.max(1));
        let [piv_even, piv_odd] = &mut self.base_pivots;
        for (sym, b, y, piv) in [
            (Symmetry::Even, b_even, y_even, piv_even),
            (Symmetry::Odd, b_odd, y_odd, piv_odd),
        ] {
            let b = b.get_mut(..n * n).ok_or(short)?;
            for (i, ((b_row, g_row), h_row)) in b
                .chunks_exact_mut(nc)
                .zip(ln.chunks_exact(nc))
                .zip(dn.chunks_exact(nc))
                .enumerate()
            {
                for (j, ((v, (&g, &dg)), pj)) in b_row
                    .iter_mut()
                    .zip(g_row.iter().zip(h_row))
                    .zip(panels)
                    .enumerate()
                {
                    let diag = if i == j { PI } else { 0.0 };
                    *v = match (pj.part, sym) {
                        (Part::CentreLine, Symmetry::Odd) => g,
                        (Part::FreeSurface, _) => diag - dg + self.k_base * g,
                        _ => diag - dg,
                    };
                }
            }
            lu_factor(b, n, piv)?;
            for (mode, x0) in RADIATION.iter().zip(self.radiation_base.iter_mut()) {
                if mode.0 != sym {
                    continue;
                }
                // b = −Σ_body G q with the mode's normal velocity q.
                x0.fill(0.0);
                for (j, pj) in panels.iter().enumerate() {
                    if pj.part == Part::Body {
                        let q = (mode.1)(pj);
                        for (v, g_row) in x0.iter_mut().zip(ln.chunks_exact(nc)) {
                            *v -= g_row.get(j).copied().unwrap_or(0.0) * q;
                        }
                    }
                }
                lu_solve(b, n, piv, x0);
            }
            let y = y.get_mut(..n * m).ok_or(short)?;
            for (c, &j) in self.coupled.iter().take(m).enumerate() {
                let mut col = [0.0; MAX_PANELS];
                for (v, g_row) in col.iter_mut().zip(ln.chunks_exact(nc)) {
                    *v = g_row.get(j).copied().unwrap_or(0.0);
                }
                lu_solve(b, n, piv, &mut col);
                for (row, v) in y.chunks_exact_mut(mc).zip(col) {
                    if let Some(t) = row.get_mut(c) {
                        *t = v;
                    }
                }
            }
        }
        Ok(())
    }

    /// Panels of the prepared section.
    pub fn panel_count(&self) -> usize {
        self.mesh.n
    }

    /// The Dirichlet-to-Neumann map of the matching line at this frequency: ∂φ/∂y on its
    /// panels from φ on them, through the propagating mode and as many evanescent modes as
    /// the line has panels (Galerkin projection on each mode).
    fn matching_map(&mut self, big_k: f64, k: f64) -> Result<(usize, usize)> {
        let (first, line) = self.mesh.matching()?;
        let nm = line.len();
        let h = self.mesh.depth;
        let prop = Propagating { k, h };
        let dtn = self
            .dtn
            .get_mut(..nm * nm)
            .ok_or(Error::invalid(Field::Count, nm as f64))?;
        dtn.fill(C0);
        for mode in 0..=nm / 2 {
            // This mode's λ (∂/∂y = λ·), its ∫ Z over each panel, and its norm ∫ Z².
            let kappa = if mode == 0 {
                k
            } else {
                evanescent_number(big_k, h, mode)?
            };
            let e = Evanescent { kappa, h };
            let (lambda, norm) = if mode == 0 {
                (C64::new(0.0, -k), prop.norm())
            } else {
                (C64::new(-kappa, 0.0), e.norm())
            };
            let mut ints = [0.0; MAX_MATCHING];
            for (v, p) in ints.iter_mut().zip(line) {
                *v = if mode == 0 {
                    prop.integral(p.a.1, p.b.1)
                } else {
                    e.integral(p.a.1, p.b.1)
                };
            }
            for (row, (ii, p)) in dtn.chunks_exact_mut(nm).zip(ints.iter().zip(line)) {
                // The panel average of the mode at this row.
                let avg = ii / p.len;
                for (d, ij) in row.iter_mut().zip(&ints) {
                    *d += lambda * (avg * ij / norm);
                }
            }
        }
        Ok((first, nm))
    }

    /// The matching line's map at the infinite frequency: φ = 0 on the free surface leaves
    /// no propagating mode, only the modes Z_n = cos κ_n(z + h) with κ_n h = (n − ½)π
    /// (docs/time-domain.md §2), as many as the line has panels over two, plus one.
    fn infinite_matching_map(&mut self) -> Result<(usize, usize)> {
        let (first, line) = self.mesh.matching()?;
        let nm = line.len();
        let h = self.mesh.depth;
        let dtn = self
            .dtn
            .get_mut(..nm * nm)
            .ok_or(Error::invalid(Field::Count, nm as f64))?;
        dtn.fill(C0);
        for mode in 1..=nm / 2 + 1 {
            let kappa = (mode as f64 - 0.5) * PI / h;
            let e = Evanescent { kappa, h };
            let norm = e.norm();
            let mut ints = [0.0; MAX_MATCHING];
            for (v, p) in ints.iter_mut().zip(line) {
                *v = e.integral(p.a.1, p.b.1);
            }
            for (row, (ii, p)) in dtn.chunks_exact_mut(nm.max(1)).zip(ints.iter().zip(line)) {
                let avg = ii / p.len;
                for (d, ij) in row.iter_mut().zip(&ints) {
                    *d += C64::new(-kappa * avg * ij / norm, 0.0);
                }
            }
        }
        Ok((first, nm))
    }

    /// The deep-water map of the circle for symmetry `sym`: φ on the arc's panels fitted in
    /// least squares (weighted by the panel lengths) by the wave term and about half as many
    /// wave-free multipoles as the arc has panels; ∂φ/∂n from the fit. Also keeps the fit's
    /// wave coefficient as a row on φ (the radiated wave's amplitude).
    /// `big_k` None: the infinite frequency, whose basis is the multipoles' second terms
    /// alone (Re Z^{−(2m−1)}, −Im Z^{−2m}: zero on the free surface), with no wave term.
    fn circle_map(&mut self, sym: Symmetry, big_k: Option<f64>) -> Result<(usize, usize)> {
        let CloseFitWorkspace {
            mesh,
            arc_terms,
            fit_values: psi,
            fit_normals: dpsi,
            fit_normal_matrix: normal,
            dtn,
            far_row,
            ..
        } = self;
        let (first, line) = mesh.matching()?;
        let nm = line.len();
        let nb = (nm / 2 + 1).min(MAX_BASIS);
        let radius = mesh.y_m;
        // Basis values and normal derivatives at the arc's panel midpoints.
        let terms = arc_terms
            .get(sym as usize)
            .ok_or(Error::invalid(Field::Count, 0.0))?;
        let Some(big_k) = big_k else {
            let nb = nb.saturating_sub(1).max(1);
            for ((v_row, d_row), t_row) in psi.iter_mut().zip(dpsi.iter_mut()).zip(terms).take(nm) {
                for ((v, d), t) in v_row
                    .iter_mut()
                    .zip(d_row.iter_mut())
                    .zip(t_row.iter().skip(1))
                {
                    (*v, *d) = (C64::new(t[2], 0.0), C64::new(t[3], 0.0));
                }
            }
            return Self::fit_map(psi, dpsi, normal, dtn, far_row, line, first, nb);
        };
        for (((v_row, d_row), p), t_row) in psi.iter_mut().zip(dpsi.iter_mut()).zip(line).zip(terms)
        {
            // The wave term depends on K throughout; a multipole only through its weight.
            let [value, gy, gz] = deep_basis(sym, 0, big_k, radius, p.mid);
            v_row[0] = value;
            d_row[0] = gy * p.normal.0 + gz * p.normal.1;
            for (m, ((v, d), t)) in v_row
                .iter_mut()
                .zip(d_row.iter_mut())
                .zip(t_row)
                .enumerate()
                .take(nb)
                .skip(1)
            {
                let c2 = multipole_weight(sym, m, big_k, radius);
                *v = C64::new(t[0] + c2 * t[2], 0.0);
                *d = C64::new(t[1] + c2 * t[3], 0.0);
            }
        }
        Self::fit_map(psi, dpsi, normal, dtn, far_row, line, first, nb)
    }

    /// The least-squares map of the arc from the basis values `psi` and normal derivatives
    /// `dpsi` of its first `nb` functions on the arc's panels `line` (the first at `first`).
    #[allow(clippy::too_many_arguments)]
    fn fit_map(
        psi: &[[C64; MAX_BASIS]; MAX_MATCHING],
        dpsi: &[[C64; MAX_BASIS]; MAX_MATCHING],
        normal: &mut [C64; MAX_BASIS * MAX_BASIS],
        dtn: &mut [C64; MAX_MATCHING * MAX_MATCHING],
        far_row: &mut [C64; MAX_MATCHING],
        line: &[Panel],
        first: usize,
        nb: usize,
    ) -> Result<(usize, usize)> {
        let nm = line.len();
        // Normal equations N c = Ψᴴ W φ: N = Ψᴴ W Ψ, and X = N⁻¹ Ψᴴ W column by column.
        for (a, n_row) in normal.chunks_exact_mut(nb.max(1)).take(nb).enumerate() {
            for (b, v) in n_row.iter_mut().enumerate() {
                *v = psi
                    .iter()
                    .zip(line)
                    .map(|(row, p)| {
                        let (ra, rb) = (row.get(a).copied(), row.get(b).copied());
                        ra.unwrap_or(C0).conj() * rb.unwrap_or(C0) * p.len
                    })
                    .sum();
            }
        }
        let mut piv = [0usize; MAX_BASIS];
        lu_factor(&mut normal[..], nb, &mut piv)?;
        let dtn = dtn
            .get_mut(..nm * nm)
            .ok_or(Error::invalid(Field::Count, nm as f64))?;
        dtn.fill(C0);
        for (j, ((psi_j, p), far)) in psi.iter().zip(line).zip(far_row.iter_mut()).enumerate() {
            let mut col = [C0; MAX_BASIS];
            for (c, v) in col.iter_mut().zip(psi_j).take(nb) {
                *c = v.conj() * p.len;
            }
            lu_solve(&normal[..], nb, &piv, &mut col);
            *far = col[0];
            for (row, d_row) in dtn.chunks_exact_mut(nm).zip(dpsi.iter()) {
                let v: C64 = d_row.iter().zip(&col).take(nb).map(|(d, c)| d * c).sum();
                if let Some(t) = row.get_mut(j) {
                    *t = v;
                }
            }
        }
        Ok((first, nm))
    }

    /// The base system's parts of symmetry `sym`: its LU factors, pivots and B⁻¹U.
    fn base_of(&self, sym: Symmetry) -> (&[f64], &[usize], &[f64]) {
        let s = match sym {
            Symmetry::Even => 0,
            Symmetry::Odd => 1,
        };
        let (n, m) = (self.mesh.n, self.n_coupled);
        let b = self
            .base
            .get(s * MAX_PANELS * MAX_PANELS..)
            .and_then(|b| b.get(..n * n))
            .unwrap_or(&[]);
        let y = self
            .solved_columns
            .get(s * MAX_PANELS * MAX_COUPLED..)
            .and_then(|y| y.get(..n * m))
            .unwrap_or(&[]);
        let piv = self.base_pivots.get(s).map_or(&[][..], |p| &p[..]);
        (b, piv, y)
    }

    /// D(K) applied to a vector of the coupled columns: (K − K_b) on the free surface's,
    /// the map T (`nm` × `nm`, row-major) on the matching line's.
    fn apply_d(&self, big_k: f64, v: &[C64; MAX_COUPLED], out: &mut [C64; MAX_COUPLED]) {
        let (m, nfs) = (self.n_coupled, self.n_surface);
        let nm = m - nfs.min(m);
        let dk = big_k - self.k_base;
        for (o, x) in out.iter_mut().zip(v).take(nfs) {
            *o = *x * dk;
        }
        let tail = v.get(nfs..m).unwrap_or(&[]);
        let rows = self.dtn.chunks_exact(nm.max(1)).take(nm);
        for (o, t_row) in out.iter_mut().skip(nfs).zip(rows) {
            *o = t_row.iter().zip(tail).map(|(t, x)| t * x).sum();
        }
    }

    /// Factor the capacitance system I + Pᵀ B⁻¹ U D(K) of symmetry `sym` at K = ω²/g, with
    /// the map of the matching line already in `dtn` (docs/finite-depth.md §4).
    fn factor(&mut self, sym: Symmetry, big_k: f64, nm: usize) -> Result<()> {
        let (m, nfs) = (self.n_coupled, self.n_surface);
        let short = Error::invalid(Field::Count, m as f64);
        if nm + nfs != m || m == 0 {
            return Err(short);
        }
        let sym_index = match sym {
            Symmetry::Even => 0,
            Symmetry::Odd => 1,
        };
        let n = self.mesh.n;
        let y = self
            .solved_columns
            .get(sym_index * MAX_PANELS * MAX_COUPLED..)
            .and_then(|y| y.get(..n * m))
            .ok_or(short)?;
        let dk = big_k - self.k_base;
        let dtn = self.dtn.get(..nm * nm).ok_or(short)?;
        let cap = self.capacitance.get_mut(..m * m).ok_or(short)?;
        for (a, row) in cap.chunks_exact_mut(m.max(1)).enumerate() {
            // Z[a][·] = (B⁻¹U)[J_a][·].
            let j = self.coupled.get(a).copied().ok_or(short)?;
            let z = y.get(j * m..(j + 1) * m).ok_or(short)?;
            let (z_fs, z_m) = z.split_at_checked(nfs).ok_or(short)?;
            let (row_fs, row_m) = row.split_at_mut_checked(nfs).ok_or(short)?;
            for (c, zv) in row_fs.iter_mut().zip(z_fs) {
                *c = C64::new(zv * dk, 0.0);
            }
            row_m.fill(C0);
            for (zl, t_row) in z_m.iter().zip(dtn.chunks_exact(nm.max(1))) {
                for (c, t) in row_m.iter_mut().zip(t_row) {
                    *c += t * *zl;
                }
            }
            if let Some(d) = row.get_mut(a) {
                *d += C64::new(1.0, 0.0);
            }
        }
        lu_factor(cap, m, &mut self.capacitance_pivots)
    }

    /// Solve the system of symmetry `sym` at K for right-hand side slot `r`, in place, with
    /// the capacitance system [`CloseFitWorkspace::factor`] left: x₀ = B⁻¹b, then
    /// x = x₀ − B⁻¹U D C⁻¹ Pᵀx₀.
    /// `radiation`: the slot is that radiation mode of [`RADIATION`], whose x₀ (real, the
    /// same at every frequency) [`CloseFitWorkspace::prepare`] kept; else x₀ is solved from
    /// the slot's right-hand side.
    fn apply(&mut self, sym: Symmetry, big_k: f64, r: usize, radiation: Option<usize>) {
        let (n, m) = (self.mesh.n, self.n_coupled);
        let (b, piv, y) = self.base_of(sym);
        let (mut re, mut im) = ([0.0; MAX_PANELS], [0.0; MAX_PANELS]);
        match radiation.and_then(|i| self.radiation_base.get(i)) {
            Some(x0) => re = *x0,
            None => {
                let Some(rhs) = self.rhs.get(r) else {
                    return;
                };
                for ((x, a), c) in rhs.iter().zip(re.iter_mut()).zip(im.iter_mut()).take(n) {
                    (*a, *c) = (x.re, x.im);
                }
                lu_solve(b, n, piv, &mut re);
                lu_solve(b, n, piv, &mut im);
            }
        }
        let mut w = [C0; MAX_COUPLED];
        for (v, &j) in w.iter_mut().zip(&self.coupled).take(m) {
            *v = C64::new(
                re.get(j).copied().unwrap_or(0.0),
                im.get(j).copied().unwrap_or(0.0),
            );
        }
        lu_solve(
            self.capacitance.get(..m * m).unwrap_or(&[]),
            m,
            &self.capacitance_pivots,
            &mut w,
        );
        let mut dw = [C0; MAX_COUPLED];
        self.apply_d(big_k, &w, &mut dw);
        let mut x = [C0; MAX_PANELS];
        for (((xi, &a), &c), y_row) in x
            .iter_mut()
            .zip(&re)
            .zip(&im)
            .zip(y.chunks_exact(m.max(1)))
            .take(n)
        {
            let s: C64 = y_row.iter().zip(&dw).map(|(yv, d)| d * *yv).sum();
            *xi = C64::new(a, c) - s;
        }
        if let Some(slot) = self.rhs.get_mut(r) {
            *slot = x;
        }
    }

    /// Right-hand side for the body flux `q(panel)` (∂φ/∂n out of the fluid) into slot `r`.
    fn rhs_from(&mut self, r: usize, q: impl Fn(&Panel) -> C64) {
        let n = self.mesh.n;
        let mut b = [C0; MAX_PANELS];
        let ln = self.ln_r.get(..n * n).unwrap_or(&[]);
        for (j, pj) in self.mesh.panels().iter().enumerate() {
            if pj.part == Part::Body {
                let qj = q(pj);
                for (bi, g_row) in b.iter_mut().zip(ln.chunks_exact(n.max(1))) {
                    if let Some(g) = g_row.get(j) {
                        *bi -= g * qj;
                    }
                }
            }
        }
        if let Some(slot) = self.rhs.get_mut(r) {
            *slot = b;
        }
    }

    /// Solve the section at `omega` (rad/s) for the radiation and diffraction potentials and
    /// integrate them: added mass, damping (from the pressure and from the far field) and the
    /// exciting forces (directly and by Haskind).
    pub fn solve(&mut self, env: &Environment, omega: f64) -> Result<CloseFitCoefficients> {
        if !self.prepared {
            return Err(Error::invalid(Field::Count, 0.0));
        }
        self.solved = false;
        env.validate()?;
        positive(Field::Frequency, omega)?;
        let (rho, grav) = (env.water_density_kg_m3, env.gravity_m_s2);
        let big_k = omega * omega / grav;
        let h = self.mesh.depth;
        let deep = h == 0.0;
        let vertical = Vertical::new(big_k, h)?;
        let k = vertical.k();
        // The matching line's map is the same for both symmetries; the circle's is not.
        let (first_m, nm) = if deep {
            self.circle_map(Symmetry::Even, Some(big_k))?
        } else {
            self.matching_map(big_k, k)?
        };
        let incident = Incident {
            c: grav / omega,
            k,
            vertical: &vertical,
        };
        let mut out = CloseFitCoefficients {
            wave_number: k,
            panels: self.mesh.n,
            ..CloseFitCoefficients::default()
        };
        let f = Frequency {
            rho,
            grav,
            omega,
            big_k,
            cg: vertical.group_velocity(omega),
            vertical: &vertical,
            first_m,
            nm,
        };
        self.solve_even(&f, &incident, &mut out)?;
        if deep {
            self.circle_map(Symmetry::Odd, Some(big_k))?;
        }
        self.solve_odd(&f, &incident, &mut out)?;
        check_resolved(&out, omega)?;
        (self.omega, self.vertical, self.solved) = (omega, vertical, true);
        Ok(out)
    }

    /// The even problem: heave radiation (slot 0) and the even diffraction (slot 1), and
    /// their integrals into `out` (a33, b33, the heave exciting force directly and by
    /// Haskind, the far-field heave damping).
    fn solve_even(
        &mut self,
        f: &Frequency,
        incident: &Incident,
        out: &mut CloseFitCoefficients,
    ) -> Result<()> {
        let big_k = f.big_k;
        self.factor(Symmetry::Even, big_k, f.nm)?;
        self.rhs_from(1, |p| {
            let (_, gy, gz) = incident.at(p.mid, Symmetry::Even);
            -(gy * p.normal.0 + gz * p.normal.1)
        });
        self.apply(Symmetry::Even, big_k, 0, Some(0));
        self.apply(Symmetry::Even, big_k, 1, None);
        self.heave = self.rhs[0];
        let (mut i33, mut fk, mut fd, mut hk) = (C0, C0, C0, C0);
        let [heave, diffraction, _] = &self.rhs;
        for (p, (&phi3, &phi_d)) in self
            .mesh
            .panels()
            .iter()
            .zip(heave.iter().zip(diffraction.iter()))
        {
            if p.part != Part::Body {
                continue;
            }
            let nz = p.body_normal().1;
            let (phi_i, gy, gz) = incident.at(p.mid, Symmetry::Even);
            let dphi_i = gy * p.body_normal().0 + gz * nz;
            i33 += phi3 * (nz * p.len);
            fk += phi_i * (nz * p.len);
            fd += phi_d * (nz * p.len);
            hk += (phi_i * nz - phi3 * dphi_i) * p.len;
        }
        out.a33 = -2.0 * f.rho * i33.re;
        out.b33 = 2.0 * f.rho * f.omega * i33.im;
        let iw = C64::new(0.0, f.omega * f.rho * 2.0);
        out.exciting[1] = iw * (fk + fd);
        out.exciting_haskind[1] = iw * hk;
        let a0 = self.far_amplitude(f.vertical, 0, f.first_m, f.nm);
        out.far_field_damping[1] = 2.0 * f.rho * f.omega * f.omega * f.cg * a0.norm_sqr() / f.grav;
        Ok(())
    }

    /// The odd problem: sway (slot 0), roll (slot 1) and the odd diffraction (slot 2), and
    /// their integrals into `out` (the sway–roll added mass and damping, the sway force and
    /// roll moment directly and by Haskind, the far-field sway and roll dampings).
    fn solve_odd(
        &mut self,
        f: &Frequency,
        incident: &Incident,
        out: &mut CloseFitCoefficients,
    ) -> Result<()> {
        let big_k = f.big_k;
        self.factor(Symmetry::Odd, big_k, f.nm)?;
        self.rhs_from(2, |p| {
            let (_, gy, gz) = incident.at(p.mid, Symmetry::Odd);
            -(gy * p.normal.0 + gz * p.normal.1)
        });
        self.apply(Symmetry::Odd, big_k, 0, Some(1));
        self.apply(Symmetry::Odd, big_k, 1, Some(2));
        self.apply(Symmetry::Odd, big_k, 2, None);
        let mut ints = [[C0; 2]; 2];
        let (mut fk, mut fd, mut hk) = ([C0; 2], [C0; 2], [C0; 2]);
        let [sway, roll, diffraction] = &self.rhs;
        let potentials = sway.iter().zip(roll.iter()).zip(diffraction.iter());
        for (p, ((&phi2, &phi4), &phi_d)) in self.mesh.panels().iter().zip(potentials) {
            if p.part != Part::Body {
                continue;
            }
            let (ny, nz) = p.body_normal();
            let n4 = p.mid.0 * nz - p.mid.1 * ny;
            let (phi_i, gy, gz) = incident.at(p.mid, Symmetry::Odd);
            let dphi_i = gy * ny + gz * nz;
            let radiation = [phi2, phi4];
            for (((na, row), (fk, fd)), (hk, phi_a)) in [ny, n4]
                .iter()
                .zip(ints.iter_mut())
                .zip(fk.iter_mut().zip(fd.iter_mut()))
                .zip(hk.iter_mut().zip(radiation))
            {
                for (v, phi_m) in row.iter_mut().zip(radiation) {
                    // ∫ φ_mode n_a ds: force a per unit velocity of the mode.
                    *v += phi_m * (na * p.len);
                }
                *fk += phi_i * (na * p.len);
                *fd += phi_d * (na * p.len);
                *hk += (phi_i * *na - phi_a * dphi_i) * p.len;
            }
        }
        let am = |v: C64| -2.0 * f.rho * v.re;
        let bm = |v: C64| 2.0 * f.rho * f.omega * v.im;
        out.a22 = am(ints[0][0]);
        out.b22 = bm(ints[0][0]);
        out.a44 = am(ints[1][1]);
        out.b44 = bm(ints[1][1]);
        out.a24 = am(ints[0][1]);
        out.b24 = bm(ints[0][1]);
        out.a42 = am(ints[1][0]);
        out.b42 = bm(ints[1][0]);
        let iw = C64::new(0.0, f.omega * f.rho * 2.0);
        out.exciting[0] = iw * (fk[0] + fd[0]);
        out.exciting[2] = iw * (fk[1] + fd[1]);
        out.exciting_haskind[0] = iw * hk[0];
        out.exciting_haskind[2] = iw * hk[1];
        for (slot, r) in [(0, 0), (2, 1)] {
            let a0 = self.far_amplitude(f.vertical, r, f.first_m, f.nm);
            out.far_field_damping[slot] =
                2.0 * f.rho * f.omega * f.omega * f.cg * a0.norm_sqr() / f.grav;
        }
        Ok(())
    }

    /// The added masses of the prepared section at the infinite frequency, where the free
    /// surface is a node of the potential (φ = 0 on z = 0, the limit K → ∞ of
    /// φ_z = Kφ: docs/time-domain.md §2). The free surface's condition is taken with
    /// K = [`INFINITE_K_Y_M`]/y_m in the same Woodbury solve as a frequency, whose
    /// difference from φ = 0 is of order 1/(K y_m); the outer region's map is that of φ = 0
    /// on the surface (the modes Z_n = cos κ_n(z + h), κ_n h = (n − ½)π, or in deep water the
    /// multipoles' second terms alone). The damping is zero. Leaves no potentials for
    /// [`CloseFitWorkspace::exciting_at_sine`].
    pub fn solve_infinite_frequency(&mut self, env: &Environment) -> Result<InfiniteFrequency> {
        if !self.prepared {
            return Err(Error::invalid(Field::Count, 0.0));
        }
        self.solved = false;
        env.validate()?;
        let rho = env.water_density_kg_m3;
        let big_k = INFINITE_K_Y_M / self.mesh.y_m.max(f64::MIN_POSITIVE);
        let deep = self.mesh.depth == 0.0;
        let (_, nm) = if deep {
            self.circle_map(Symmetry::Even, None)?
        } else {
            self.infinite_matching_map()?
        };
        self.factor(Symmetry::Even, big_k, nm)?;
        self.apply(Symmetry::Even, big_k, 0, Some(0));
        if deep {
            self.circle_map(Symmetry::Odd, None)?;
        }
        self.factor(Symmetry::Odd, big_k, nm)?;
        self.apply(Symmetry::Odd, big_k, 1, Some(1));
        self.apply(Symmetry::Odd, big_k, 2, Some(2));
        let (mut i33, mut ints) = (0.0, [[0.0; 2]; 2]);
        let [heave, sway, roll] = &self.rhs;
        for (p, ((h3, s2), r4)) in self
            .mesh
            .panels()
            .iter()
            .zip(heave.iter().zip(sway).zip(roll))
        {
            if p.part != Part::Body {
                continue;
            }
            let (ny, nz) = p.body_normal();
            let n4 = p.mid.0 * nz - p.mid.1 * ny;
            i33 += h3.re * nz * p.len;
            for (row, na) in ints.iter_mut().zip([ny, n4]) {
                for (v, phi) in row.iter_mut().zip([s2.re, r4.re]) {
                    *v += phi * na * p.len;
                }
            }
        }
        let out = InfiniteFrequency {
            a22: -2.0 * rho * ints[0][0],
            a33: -2.0 * rho * i33,
            a44: -2.0 * rho * ints[1][1],
            a24: -2.0 * rho * ints[0][1],
            a42: -2.0 * rho * ints[1][0],
        };
        let all = [out.a22, out.a33, out.a44, out.a24, out.a42];
        crate::error::all_finite(all, Field::SectionCoefficient, f64::INFINITY)?;
        Ok(out)
    }

    /// The exciting force of a wave of unit amplitude at heading µ (its sine `sin_mu`) on the
    /// section of the last [`CloseFitWorkspace::solve`], at that frequency, per unit length,
    /// ship axes, roll about the waterline point (docs/finite-depth.md §3): the incident wave
    /// φ_I = (ig/ω) Z₀(z) e^{−iky sin µ} of the section's depth, and the 2-D Haskind form of
    /// strip theory, F_j = iωρ ∮ (φ_I n_j − φ_j ∂φ_I/∂n) ds with the radiation potentials φ_j.
    /// At sin µ = 1 it is the beam-sea force of the solve's `exciting_haskind`; zero before a
    /// solve.
    pub fn exciting_at_sine(&self, env: &Environment, sin_mu: f64) -> SectionalForce {
        if !self.solved {
            return SectionalForce::default();
        }
        let (omega, v) = (self.omega, self.vertical);
        let c = env.gravity_m_s2 / omega;
        let ks = v.k() * sin_mu;
        // Sums over the right half of the two halves' integrands (heave even, sway and roll
        // odd; the incident wave's transverse phase mirrors): heave 2ic[Z₀n_z cos −
        // φ3(Z₀'n_z cos − ks Z₀ n_y sin)], sway and roll 2c[Z₀ n_j sin − φ_j(ks Z₀ n_y cos +
        // Z₀' n_z sin)], with cos, sin of ks·y.
        let (mut f3, mut f2, mut f4) = (C0, C0, C0);
        let [sway, roll, _] = &self.rhs;
        for (p, ((&phi3, &phi2), &phi4)) in self
            .mesh
            .panels()
            .iter()
            .zip(self.heave.iter().zip(sway.iter()).zip(roll.iter()))
        {
            if p.part != Part::Body {
                continue;
            }
            let (ny, nz) = p.body_normal();
            let (y, z) = p.mid;
            let n4 = y * nz - z * ny;
            let (z0, dz0) = (v.z0(z), v.dz0(z));
            let (sn, cs) = (libm::sin(ks * y), libm::cos(ks * y));
            let even = C64::new(0.0, z0 * nz * cs)
                - phi3 * C64::new(0.0, dz0 * nz * cs - ks * z0 * ny * sn);
            let odd_normal = ks * z0 * ny * cs + dz0 * nz * sn;
            f3 += even * p.len;
            f2 += (C64::new(z0 * ny * sn, 0.0) - phi2 * odd_normal) * p.len;
            f4 += (C64::new(z0 * n4 * sn, 0.0) - phi4 * odd_normal) * p.len;
        }
        let iw = C64::new(0.0, 2.0 * omega * env.water_density_kg_m3 * c);
        SectionalForce {
            f2: iw * f2,
            f3: iw * f3,
            f4: iw * f4,
        }
    }

    /// `∫∫_A Z₀(z) cos(q y) dA` over the whole section prepared, with the vertical function
    /// of the last solve (the surge Froude–Krylov pressure integral, hydrodynamics.md §5.3, in the
    /// section's depth): `2 Σ Z₀(z) sin(q y)/q Δz` over the body panels (midpoints; → y Δz as
    /// q → 0). Zero before a solve.
    pub fn pressure_integral(&self, q: f64) -> f64 {
        if !self.solved {
            return 0.0;
        }
        let v = self.vertical;
        let s: f64 = self
            .mesh
            .panels()
            .iter()
            .filter(|p| p.part == Part::Body)
            .map(|p| {
                let (y, z) = p.mid;
                let strip = if q == 0.0 { y } else { libm::sin(q * y) / q };
                // Body panels run from the waterline down: Δz upward is a.z − b.z.
                v.z0(z) * strip * (p.a.1 - p.b.1)
            })
            .sum();
        2.0 * s
    }

    /// The radiated wave's amplitude (the coefficient of Z₀(z) e^{−ik|y|} far away) for the
    /// solution in slot `r`: the projection on the propagating mode in finite depth, π times
    /// the fit's wave coefficient in deep water.
    fn far_amplitude(&self, vertical: &Vertical, r: usize, first: usize, nm: usize) -> C64 {
        let phi = self
            .rhs
            .get(r)
            .and_then(|x| x.get(first..first + nm))
            .unwrap_or(&[]);
        let line = self.mesh.panels.get(first..first + nm).unwrap_or(&[]);
        match vertical {
            Vertical::Finite(prop) => {
                let s: C64 = phi
                    .iter()
                    .zip(line)
                    .map(|(f, p)| f * prop.integral(p.a.1, p.b.1))
                    .sum();
                s / prop.norm()
            }
            Vertical::Deep(_) => {
                let s: C64 = phi.iter().zip(&self.far_row).map(|(f, w)| f * w).sum();
                s * PI
            }
        }
    }
}

#[cfg(test)]
mod tests;

/// What the even and odd problems of one frequency share.
struct Frequency<'v> {
    rho: f64,
    grav: f64,
    omega: f64,
    /// K = ω²/g.
    big_k: f64,
    /// The group velocity of the waves at this depth.
    cg: f64,
    vertical: &'v Vertical,
    /// The outer region's first mode and its number of modes.
    first_m: usize,
    nm: usize,
}

/// The incident beam sea to +y, φ_I = (ig/ω) Z₀(z) e^{−iky}, split into its even and odd
/// parts in y.
struct Incident<'v> {
    /// g/ω.
    c: f64,
    /// The wave number.
    k: f64,
    vertical: &'v Vertical,
}

impl Incident<'_> {
    /// (φ_I, ∂φ_I/∂y, ∂φ_I/∂z) of the part of symmetry `sym` at the point `p` = (y, z).
    fn at(&self, p: (f64, f64), sym: Symmetry) -> (C64, C64, C64) {
        let (c, k) = (self.c, self.k);
        let (y, z) = p;
        let (s, co) = (libm::sin(k * y), libm::cos(k * y));
        let (z0, dz0) = (self.vertical.z0(z), self.vertical.dz0(z));
        match sym {
            Symmetry::Even => (
                C64::new(0.0, c * z0 * co),
                C64::new(0.0, -c * k * z0 * s),
                C64::new(0.0, c * dz0 * co),
            ),
            Symmetry::Odd => (
                C64::new(c * z0 * s, 0.0),
                C64::new(c * k * z0 * co, 0.0),
                C64::new(c * dz0 * s, 0.0),
            ),
        }
    }
}

/// Refuse a solution the panels did not resolve: every coefficient finite, and each damping
/// positive and equal to the energy flux of its waves.
fn check_resolved(out: &CloseFitCoefficients, omega: f64) -> Result<()> {
    let all = [
        out.a22, out.b22, out.a33, out.b33, out.a44, out.b44, out.a24, out.b24,
    ];
    crate::error::all_finite(all, Field::SectionCoefficient, omega)?;
    // A section radiates energy: its dampings are positive and equal the energy flux of
    // its waves. A solution that breaks either is one the panels did not resolve.
    let pairs = [
        (out.b22, out.far_field_damping[0], out.a22),
        (out.b33, out.far_field_damping[1], out.a33),
        (out.b44, out.far_field_damping[2], out.a44),
    ];
    for (b, flux, a) in pairs {
        let scale = b.abs().max(flux.abs()).max(a.abs());
        // Near a zero of a damping (roll of a wide section, say) both estimates scatter
        // about 0 by the panels' error: that is relative to the mode's added mass too.
        if b < -1e-3 * scale || (b - flux).abs() > MAX_ENERGY_RESIDUAL * scale {
            return Err(Error::SectionUnresolved {
                residual: (b - flux).abs() / scale.max(f64::MIN_POSITIVE),
            });
        }
    }
    Ok(())
}
