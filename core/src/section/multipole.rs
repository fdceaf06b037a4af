//! Ursell–Tasai multipole solution of the 2-D radiation problems of a Lewis form in deep
//! water (hydrodynamics.md §2), in the 2-D section frame: x₂ across, y₂ down, fluid y₂ > 0, roll
//! positive from +x₂ towards +y₂, heave positive down.
//!
//! For each problem (symmetric: heave; antisymmetric: sway and roll about the waterline
//! centre O) the stream function on the right half contour is fitted in weighted least
//! squares at Gauss–Legendre nodes 0 < θ < π/2 (θ = 0 keel), with unknowns: the complex
//! wave amplitude c0, N complex multipole coefficients p_m and, for the antisymmetric
//! problem, a complex constant (hydrodynamics.md §2.3):
//!
//! ```text
//! ψ(θ) = c0 Ψ0(θ) + Σ_m p_m ψ_m(θ) [+ C] = ψ_body(θ)
//! heave ψ_body = −x₂,  sway ψ_body = y₂,  roll ψ_body = −(x₂² + y₂²)/2
//! ```
//!
//! The multipoles are linear in K = ω²/g, ψ_m = Im P_m + K Im Q_m (hydrodynamics.md §2.1), so the
//! Gram matrix of the least squares is `G0 + K G1 + K² G2` with frequency-independent
//! parts: [`SectionSolver`] computes them once per section, and each frequency then costs
//! one pass over the nodes for the wave terms (E1) plus an N×N Cholesky. The wave term is
//! eliminated by its Schur complement, so the only factorisation is of the real, symmetric
//! positive definite Gram matrix.

use super::lewis::LewisForm;
use crate::error::{Error, Result};
use crate::linalg::{cmath, C64};
use crate::special::e1::{exp_e1_given, exp_e1_lanes, Lanes, LANES};
use crate::special::{gauss, trig};
use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// Capacity: the largest number of multipoles per problem.
pub const MAX_MULTIPOLES: usize = 60;
/// Capacity: the largest number of quadrature nodes on the half contour, 2N + 16 at
/// N = [`MAX_MULTIPOLES`] (the default rule is 2N − 2; the rest is room for convergence
/// studies with more nodes).
pub const MAX_NODES: usize = 2 * MAX_MULTIPOLES + 16;
/// Fewest nodes used (the rule of [`SectionSolver::node_count`] at N = 30).
pub const MIN_NODES: usize = 58;
const MAX_COLS: usize = MAX_MULTIPOLES + 1;
const PACKED: usize = MAX_COLS * (MAX_COLS + 1) / 2;
const MAX_POWER: usize = 2 * MAX_MULTIPOLES + 4;

/// The symmetry class of a radiation problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Symmetry {
    /// Heave: φ even in x₂.
    Symmetric,
    /// Sway and roll: φ odd in x₂.
    Antisymmetric,
}

/// Geometry at one quadrature node of the right half contour.
#[derive(Debug, Clone, Copy, Default)]
struct Node {
    /// Quadrature weight in θ.
    w: f64,
    /// θ (0 keel … π/2 waterline).
    theta: f64,
    /// ζ⁻¹ = e^{−iα}, α = π/2 − θ (|ζ| = 1 on the contour).
    zeta_inv: C64,
    /// z₂ = x₂ + i y₂.
    z: C64,
    /// ln(i z₂), so that ln u = ln K + ln(i z₂) for u = iKz₂ (K > 0 keeps the branch).
    ln_iz: C64,
    /// 1/z₂ (the dipole's near field, the same at every frequency).
    z_inv: C64,
    /// Generalised normals × dθ: N2 = −y₂', N3 = x₂', N4 = x₂x₂' + y₂y₂'.
    n2: f64,
    n3: f64,
    n4: f64,
}

fn node(lewis: &LewisForm, theta: f64, w: f64) -> Node {
    let (x, y) = lewis.point(theta);
    let (dx, dy) = lewis.tangent(theta);
    let alpha = FRAC_PI_2 - theta;
    Node {
        w,
        theta,
        zeta_inv: C64::new(libm::cos(alpha), -libm::sin(alpha)),
        z: C64::new(x, y),
        ln_iz: cmath::ln(C64::new(-y, x)),
        z_inv: cmath::inv(C64::new(x, y)),
        n2: -dy,
        n3: dx,
        n4: x * dx + y * dy,
    }
}

/// Body stream functions per unit velocity (hydrodynamics.md §2.3): heave, sway, roll.
fn body_psi(z: C64) -> [f64; 3] {
    [-z.re, z.im, -0.5 * z.norm_sqr()]
}

/// The quadrature nodes of `nq` Gauss–Legendre points on 0 < θ < π/2.
struct NodeSet {
    nq: usize,
    nodes: [Node; MAX_NODES],
}

impl NodeSet {
    /// Refill with the nodes of `lewis` at the Gauss–Legendre rule `rule` (on [−1, 1]), in
    /// place: a new 12 kB node set on the stack would be most of a small thread's stack.
    fn fill(&mut self, lewis: &LewisForm, rule: &GaussRule) {
        for ((n, ti), wi) in self
            .nodes
            .iter_mut()
            .zip(rule.t.iter())
            .zip(rule.w.iter())
            .take(rule.n)
        {
            *n = node(lewis, FRAC_PI_4 * (ti + 1.0), FRAC_PI_4 * wi);
        }
        self.nq = rule.n;
    }

    fn iter(&self) -> impl Iterator<Item = &Node> {
        self.nodes.iter().take(self.nq)
    }
}

/// A Gauss–Legendre rule on [−1, 1], kept by the solver: every section of a hull uses the
/// same node count, and the Newton iteration for the roots costs more than the section.
struct GaussRule {
    /// Node count asked for (0: none yet).
    asked: usize,
    /// Nodes filled.
    n: usize,
    t: [f64; MAX_NODES],
    w: [f64; MAX_NODES],
}

impl GaussRule {
    const EMPTY: GaussRule = GaussRule {
        asked: 0,
        n: 0,
        t: [0.0; MAX_NODES],
        w: [0.0; MAX_NODES],
    };

    /// The rule of `nq` nodes, recomputed only when `nq` changes.
    fn ensure(&mut self, nq: usize) -> &GaussRule {
        if self.asked != nq || self.n == 0 {
            self.n = gauss::nodes_into(nq, &mut self.t, &mut self.w);
            self.asked = nq;
        }
        self
    }
}

/// Multipole basis values at a node for one problem: ψ and φ, split into the part
/// independent of K (a) and the part proportional to K (b). Column `n` of the
/// antisymmetric problem is the free constant of the stream function (ψ = 1, φ = 0).
#[derive(Clone, Copy)]
struct Rows {
    a_psi: [f64; MAX_COLS],
    b_psi: [f64; MAX_COLS],
    a_phi: [f64; MAX_COLS],
    b_phi: [f64; MAX_COLS],
}

const ROWS_ZERO: Rows = Rows {
    a_psi: [0.0; MAX_COLS],
    b_psi: [0.0; MAX_COLS],
    a_phi: [0.0; MAX_COLS],
    b_phi: [0.0; MAX_COLS],
};

/// Number of unknown real-coefficient columns of a problem with `n` multipoles.
fn columns(sym: Symmetry, n: usize) -> usize {
    match sym {
        Symmetry::Symmetric => n,
        Symmetry::Antisymmetric => n + 1,
    }
}

/// cos kα and sin kα at a node for k = 0 … 2N+4, split by parity so that each problem's
/// loops run over contiguous memory: `ce[j] = cos 2jα`, `co[j] = cos (2j+1)α`, and the same
/// for sin.
#[derive(Clone, Copy)]
struct TrigRow {
    ce: [f64; TRIG],
    co: [f64; TRIG],
    se: [f64; TRIG],
    so: [f64; TRIG],
}

const TRIG: usize = MAX_MULTIPOLES + 3;
/// Indices of the four parity tables: cos even, cos odd, sin even, sin odd.
const CE: usize = 0;
const CO: usize = 1;
const SE: usize = 2;
const SO: usize = 3;
const TRIG_ZERO: TrigRow = TrigRow {
    ce: [0.0; TRIG],
    co: [0.0; TRIG],
    se: [0.0; TRIG],
    so: [0.0; TRIG],
};

/// The trigonometric row of a node with ζ⁻¹ = e^{−iα}, by repeated rotation
/// (ζ^{−k} = cos kα − i sin kα on |ζ| = 1).
fn trig_row(n: usize, zeta_inv: C64) -> TrigRow {
    let mut t = TRIG_ZERO;
    let kmax = (2 * n + 4).min(MAX_POWER);
    let mut p = C64::new(1.0, 0.0);
    // Power k = 2j goes to the even tables, 2j + 1 to the odd ones, in the order k rises (the
    // rows are walked, not indexed, so no bound check is left to prove on any target).
    let rows = t.ce.iter_mut().zip(t.se.iter_mut());
    let rows = rows.zip(t.co.iter_mut().zip(t.so.iter_mut()));
    for (j, ((ce, se), (co, so))) in rows.enumerate() {
        if j == 0 {
            *ce = 1.0;
        } else if 2 * j <= kmax {
            p *= zeta_inv;
            *ce = p.re;
            *se = -p.im;
        } else {
            break;
        }
        if 2 * j + 1 > kmax {
            break;
        }
        p *= zeta_inv;
        *co = p.re;
        *so = -p.im;
    }
    t
}

/// Tasai's multipoles (hydrodynamics.md §2.1) from a node's trigonometric row:
/// heave `W_m = ζ^{−2m} + iKM Σ_n (2n−1)/(2m+2n−1) a_{2n−1} ζ^{−(2m+2n−1)}`,
/// sway/roll `W_m = ζ^{−(2m+1)} + iKM Σ_n (2n−1)/(2m+2n) a_{2n−1} ζ^{−(2m+2n)}`,
/// a_{−1} = 1, n = 0, 1, 2. With ζ^{−k} = cos kα − i sin kα: Im P = −sin, Re P = cos,
/// Im Q = M Σ c cos, Re Q = M Σ c sin.
fn rows_from_trig(lewis: &LewisForm, n: usize, t: &TrigRow, sym: &mut Rows, anti: &mut Rows) {
    let (a1, a3, m_scale) = (lewis.a1, lewis.a3, lewis.m);
    for m in 1..=n.min(MAX_MULTIPOLES) {
        let col = m - 1;
        let (c1, c2, c3) = multipole_factors(Symmetry::Symmetric, m, a1, a3);
        sym.a_psi[col] = -t.se[m];
        sym.a_phi[col] = t.ce[m];
        sym.b_psi[col] = m_scale * (c1 * t.co[m - 1] + c2 * t.co[m] + c3 * t.co[m + 1]);
        sym.b_phi[col] = m_scale * (c1 * t.so[m - 1] + c2 * t.so[m] + c3 * t.so[m + 1]);
        let (c1, c2, c3) = multipole_factors(Symmetry::Antisymmetric, m, a1, a3);
        anti.a_psi[col] = -t.so[m];
        anti.a_phi[col] = t.co[m];
        anti.b_psi[col] = m_scale * (c1 * t.ce[m] + c2 * t.ce[m + 1] + c3 * t.ce[m + 2]);
        anti.b_phi[col] = m_scale * (c1 * t.se[m] + c2 * t.se[m + 1] + c3 * t.se[m + 2]);
    }
    if n < MAX_COLS {
        anti.a_psi[n] = 1.0;
        anti.b_psi[n] = 0.0;
        anti.a_phi[n] = 0.0;
        anti.b_phi[n] = 0.0;
    }
}

/// The three factors of the K-part of multipole m: heave (−1/(2m−1), a1/(2m+1),
/// 3a3/(2m+3)); sway/roll (−1/(2m), a1/(2m+2), 3a3/(2m+4)).
fn multipole_factors(sym: Symmetry, m: usize, a1: f64, a3: f64) -> (f64, f64, f64) {
    let mf = m as f64;
    match sym {
        Symmetry::Symmetric => (
            -1.0 / (2.0 * mf - 1.0),
            a1 / (2.0 * mf + 1.0),
            3.0 * a3 / (2.0 * mf + 3.0),
        ),
        Symmetry::Antisymmetric => (
            -1.0 / (2.0 * mf),
            a1 / (2.0 * mf + 2.0),
            3.0 * a3 / (2.0 * mf + 4.0),
        ),
    }
}

/// Rows of both problems at a node (one-shot path: the trigonometric row is not kept).
fn basis_rows(lewis: &LewisForm, n: usize, zeta_inv: C64, sym: &mut Rows, anti: &mut Rows) {
    rows_from_trig(lewis, n, &trig_row(n, zeta_inv), sym, anti);
}

/// The outgoing wave terms at a node (hydrodynamics.md §2.2), time-complex (e^{iωt}), far field
/// `e^{−Ky} e^{−iK|x|}`: potential and stream function of the heave source and the sway
/// dipole. `u = iKz`, `W_s = −e^u E1(u) − iπ e^u`, `W_r = e^u`,
/// `W_d = −iK e^u E1(u) + 1/z + πK e^u`, `W_ra = −i e^u`.
#[derive(Clone, Copy)]
struct Wave {
    phi_h: C64,
    psi_h: C64,
    phi_s: C64,
    psi_s: C64,
    /// |e^u| = e^{−K y₂}.
    decay: f64,
}

fn wave_terms(k: f64, ln_k: f64, nd: &Node) -> Wave {
    let (u, decay, eu) = wave_argument(k, nd);
    let ee = exp_e1_given(u, eu, || nd.ln_iz + ln_k);
    wave_from(k, nd, eu, decay, ee)
}

/// u = iKz₂ at a node, e^{Re u} = e^{−K y₂} and e^u = e^{Re u} (cos Im u, sin Im u),
/// keeping the modulus for the potentials.
fn wave_argument(k: f64, nd: &Node) -> (C64, f64, C64) {
    let (u, decay) = wave_exponent(k, nd);
    let (mut s, mut c) = ([0.0], [0.0]);
    trig::sincos_into(&[u.im], &mut s, &mut c);
    (u, decay, C64::new(decay * c[0], decay * s[0]))
}

/// u = iKz₂ and e^{Re u}; the phase Im u is left to the caller's sines and cosines (the
/// kernel of [`trig`], the same for one node or a chunk).
fn wave_exponent(k: f64, nd: &Node) -> (C64, f64) {
    let z = nd.z;
    let u = C64::new(-k * z.im, k * z.re);
    (u, libm::exp(u.re))
}

/// The wave terms from e^u and `ee` = e^u E1(u).
fn wave_from(k: f64, nd: &Node, eu: C64, decay: f64, ee: C64) -> Wave {
    // W_s = −Ee − iπ e^u
    let ws = C64::new(-ee.re + PI * eu.im, -ee.im - PI * eu.re);
    // W_d = −iK Ee + 1/z + πK e^u
    let zi = nd.z_inv;
    let wd = C64::new(
        k * ee.im + zi.re + PI * k * eu.re,
        -k * ee.re + zi.im + PI * k * eu.im,
    );
    let pk = PI * k;
    Wave {
        // Φ0 = Re W_r − (i/π) Re W_s ; Ψ0 = Im W_r − (i/π) Im W_s
        phi_h: C64::new(eu.re, -ws.re / PI),
        psi_h: C64::new(eu.im, -ws.im / PI),
        // Φ0 = Re W_d/(πK) − i Re W_ra ; Ψ0 = Im W_d/(πK) − i Im W_ra, W_ra = −i e^u
        phi_s: C64::new(wd.re / pk, -eu.im),
        psi_s: C64::new(wd.im / pk, eu.re),
        decay,
    }
}

/// The Gram matrices: packed symmetric positive definite, at most `MAX_COLS` columns.
type SpdMatrix = crate::linalg::packed::PackedSpd<MAX_COLS, PACKED>;

/// The error of a Gram matrix that is not positive definite at `column`.
fn not_positive(column: usize) -> Error {
    Error::NoConvergence {
        index: column as u32,
    }
}

/// The 2-D radiation integrals of one frequency, 2-D frame, per unit velocity:
/// `I_jk = 2 ∫_0^{π/2} φ^(k) N_j dθ` (hydrodynamics.md §2.4), and the far-field amplitudes c0.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Radiation2d {
    /// Heave force from heave motion.
    pub i33: C64,
    /// Sway force from sway motion.
    pub i22: C64,
    /// Roll moment from sway motion.
    pub i42: C64,
    /// Sway force from roll motion.
    pub i24: C64,
    /// Roll moment from roll motion.
    pub i44: C64,
    /// Far-field wave amplitude of the heave potential.
    pub c0_heave: C64,
    /// Far-field amplitude of the sway potential.
    pub c0_sway: C64,
    /// Far-field amplitude of the roll potential.
    pub c0_roll: C64,
}

/// The radiation potentials at the contour nodes (right half, 2-D frame, per unit velocity),
/// for the diffraction forces (hydrodynamics.md §5.2).
#[derive(Debug, Clone, Copy)]
pub struct Potentials {
    /// Number of nodes filled.
    pub len: usize,
    /// θ of each node (0 keel … π/2 waterline).
    pub theta: [f64; MAX_NODES],
    /// Quadrature weight of each node in θ.
    pub weight: [f64; MAX_NODES],
    /// Heave potential (2-D heave, positive down).
    pub heave: [C64; MAX_NODES],
    /// Sway potential.
    pub sway: [C64; MAX_NODES],
    /// Roll potential (2-D roll sense, about O).
    pub roll: [C64; MAX_NODES],
    /// Contour point x₂ of each node (the Lewis map at θ), m.
    pub x: [f64; MAX_NODES],
    /// Contour point y₂ (depth below the waterline, ≥ 0), m.
    pub y: [f64; MAX_NODES],
    /// dx₂/dθ.
    pub dx: [f64; MAX_NODES],
    /// dy₂/dθ.
    pub dy: [f64; MAX_NODES],
    /// e^{−k y₂} at the frequency the potentials are for (the incident wave's decay).
    pub decay: [f64; MAX_NODES],
}

impl Potentials {
    /// Empty (all zero).
    pub const EMPTY: Potentials = Potentials {
        len: 0,
        theta: [0.0; MAX_NODES],
        weight: [0.0; MAX_NODES],
        heave: [C64::new(0.0, 0.0); MAX_NODES],
        sway: [C64::new(0.0, 0.0); MAX_NODES],
        roll: [C64::new(0.0, 0.0); MAX_NODES],
        x: [0.0; MAX_NODES],
        y: [0.0; MAX_NODES],
        dx: [0.0; MAX_NODES],
        dy: [0.0; MAX_NODES],
        decay: [0.0; MAX_NODES],
    };
}

/// Frequency-independent parts of one problem's least squares.
#[derive(Clone, Copy)]
struct Problem {
    cols: usize,
    /// G0, G1, G2, packed lower triangles by columns.
    g: [[f64; PACKED]; 3],
    /// Projections of the body stream functions: [rhs][col] for the a and b parts.
    r0: [[f64; MAX_COLS]; 2],
    r1: [[f64; MAX_COLS]; 2],
    /// Force projections 2Σ w φ_m N_j: [normal][col], a and b parts.
    f0: [[f64; MAX_COLS]; 2],
    f1: [[f64; MAX_COLS]; 2],
    /// Infinite-frequency integrals I∞[normal][rhs] (real).
    inf: [[f64; 2]; 2],
}

const PROBLEM_ZERO: Problem = Problem {
    cols: 0,
    g: [[0.0; PACKED]; 3],
    r0: [[0.0; MAX_COLS]; 2],
    r1: [[0.0; MAX_COLS]; 2],
    f0: [[0.0; MAX_COLS]; 2],
    f1: [[0.0; MAX_COLS]; 2],
    inf: [[0.0; 2]; 2],
};

/// Per-frequency projections of one problem (the wave column and the assembled system).
struct Projections {
    /// v = ΦᵀWΨ0 (complex) per column.
    v: [C64; MAX_COLS],
    /// s = ΨᴴWΨ.
    s: f64,
    /// t = ΨᴴWψ_b per rhs.
    t: [C64; 2],
    /// 2Σ w Φ0 N_j per normal.
    fw: [C64; 2],
}

const PROJ_ZERO: Projections = Projections {
    v: [C64::new(0.0, 0.0); MAX_COLS],
    s: 0.0,
    t: [C64::new(0.0, 0.0); 2],
    fw: [C64::new(0.0, 0.0); 2],
};

/// The normals and right-hand sides of each problem: heave uses N3 and ψ_heave; the
/// antisymmetric problem N2, N4 and ψ_sway, ψ_roll.
fn normals(sym: Symmetry, nd: &Node) -> [f64; 2] {
    match sym {
        Symmetry::Symmetric => [nd.n3, 0.0],
        Symmetry::Antisymmetric => [nd.n2, nd.n4],
    }
}

fn rhs(sym: Symmetry, nd: &Node) -> [f64; 2] {
    let b = body_psi(nd.z);
    match sym {
        Symmetry::Symmetric => [b[0], 0.0],
        Symmetry::Antisymmetric => [b[1], b[2]],
    }
}

fn n_rhs(sym: Symmetry) -> usize {
    match sym {
        Symmetry::Symmetric => 1,
        Symmetry::Antisymmetric => 2,
    }
}

/// Result of solving one problem at one frequency.
struct Solved {
    /// c0 per rhs.
    c0: [C64; 2],
    /// I[normal][rhs].
    i: [[C64; 2]; 2],
    /// Multipole coefficients per rhs (for the potentials).
    p: [[C64; MAX_COLS]; 2],
}

/// Eliminate the wave column and solve (hydrodynamics.md §2.3 least squares, normal equations with
/// the Schur complement of the wave unknown). `l` is the Cholesky factor of G(K); `r` the
/// K-combined rhs projections; `f` the K-combined force projections.
fn solve_problem(
    sym: Symmetry,
    cols: usize,
    l: &SpdMatrix,
    r: &[[f64; MAX_COLS]; 2],
    f: &[[f64; MAX_COLS]; 2],
    pr: &Projections,
) -> Solved {
    let cols = cols.min(MAX_COLS);
    // g = G⁻¹ v (real and imaginary parts) and h_k = G⁻¹ r_k, in one pass over L.
    let nr = n_rhs(sym);
    let mut rhs = [[0.0; MAX_COLS]; 4];
    for c in 0..cols {
        rhs[0][c] = pr.v[c].re;
        rhs[1][c] = pr.v[c].im;
        rhs[2][c] = r[0][c];
        rhs[3][c] = r[1][c];
    }
    l.solve_many(&mut rhs, 2 + nr);
    let [gre, gim, h0, h1] = rhs;
    // vᴴ g
    let mut vg = C64::new(0.0, 0.0);
    for c in 0..cols {
        vg += pr.v[c].conj() * C64::new(gre[c], gim[c]);
    }
    let denom = C64::new(pr.s, 0.0) - vg;
    let mut out = Solved {
        c0: [C64::new(0.0, 0.0); 2],
        i: [[C64::new(0.0, 0.0); 2]; 2],
        p: [[C64::new(0.0, 0.0); MAX_COLS]; 2],
    };
    for k in 0..nr {
        let h = if k == 0 { h0 } else { h1 };
        let mut vh = C64::new(0.0, 0.0);
        for c in 0..cols {
            vh += pr.v[c].conj() * h[c];
        }
        let c0 = (pr.t[k] - vh).fdiv(denom);
        out.c0[k] = c0;
        for c in 0..cols {
            out.p[k][c] = C64::new(h[c], 0.0) - c0 * C64::new(gre[c], gim[c]);
        }
        for j in 0..n_rhs(sym) {
            let mut s = c0 * pr.fw[j];
            for c in 0..cols {
                s += out.p[k][c] * f[j][c];
            }
            out.i[j][k] = s;
        }
    }
    out
}

/// Frequency-independent precomputation for one section, reused at every frequency: the
/// node geometry and, for both problems, the Gram parts G0, G1, G2, the right-hand-side and
/// force projections, and the infinite-frequency solution. About 110 kB: keep one per
/// thread in static or heap memory and refill it per section with [`SectionSolver::prepare`].
pub struct SectionSolver {
    lewis: LewisForm,
    n: usize,
    nodes: NodeSet,
    /// cos kα, sin kα at every node (k ≤ 2N+4), by parity and index, nodes contiguous
    /// (`table[CE][j][q] = cos 2jα_q`, …): the whole frequency dependence of the multipoles
    /// is then in K, and each frequency is a set of contiguous dot products over the nodes.
    table: [[[f64; MAX_NODES]; TRIG]; 4],
    problems: [Problem; 2],
    scratch: Scratch,
    gauss: GaussRule,
}

/// The Lewis form of an empty solver. Its own constant: reading `SectionSolver::EMPTY.lewis`
/// would put the whole 400 kB solver constant into the image's read-only data.
const EMPTY_LEWIS: LewisForm = LewisForm {
    a1: 0.0,
    a3: 0.0,
    m: 0.0,
    beam: 0.0,
    draft: 0.0,
    sigma_requested: 0.0,
    sigma_used: 0.0,
    sigma_range: (0.0, 0.0),
    area_error: 0.0,
    flags: 0,
};

/// Per-frequency scratch of [`SectionSolver::solve`], kept to avoid clearing it per call.
struct Scratch {
    /// Weighted wave stream functions by node: heave re, im; sway re, im.
    wpsi: [[f64; MAX_NODES]; 4],
    /// The wave potentials Φ0 of pass 1 by node (heave, sway), kept for the potentials so
    /// that each node's E1 is evaluated once per frequency.
    wphi: [[C64; MAX_NODES]; 2],
    /// e^{−K y₂} by node (the modulus of e^u in pass 1).
    decay: [f64; MAX_NODES],
    /// Potentials being summed, real and imaginary parts apart (heave, sway, roll), so that
    /// the sums over the multipoles are plain multiply-adds over contiguous nodes.
    pot_re: [[f64; MAX_NODES]; 3],
    pot_im: [[f64; MAX_NODES]; 3],
    /// The Gram matrix G(K), factored in place.
    gram: SpdMatrix,
    /// The infinite-frequency system of `prepare` (kept here, not on the stack).
    fixed: Fixed,
}

impl SectionSolver {
    /// An empty solver (for static placement); call [`SectionSolver::prepare`].
    pub const EMPTY: SectionSolver = SectionSolver {
        lewis: EMPTY_LEWIS,
        n: 0,
        nodes: NodeSet {
            nq: 0,
            nodes: [Node {
                w: 0.0,
                theta: 0.0,
                zeta_inv: C64::new(0.0, 0.0),
                z: C64::new(0.0, 0.0),
                ln_iz: C64::new(0.0, 0.0),
                z_inv: C64::new(0.0, 0.0),
                n2: 0.0,
                n3: 0.0,
                n4: 0.0,
            }; MAX_NODES],
        },
        table: [[[0.0; MAX_NODES]; TRIG]; 4],
        problems: [PROBLEM_ZERO; 2],
        scratch: Scratch {
            wpsi: [[0.0; MAX_NODES]; 4],
            wphi: [[C64::new(0.0, 0.0); MAX_NODES]; 2],
            decay: [0.0; MAX_NODES],
            pot_re: [[0.0; MAX_NODES]; 3],
            pot_im: [[0.0; MAX_NODES]; 3],
            gram: SpdMatrix::EMPTY,
            fixed: FIXED_ZERO,
        },
        gauss: GaussRule::EMPTY,
    };

    /// The number of nodes used with `n` multipoles: 2n − 2, at least [`MIN_NODES`], at
    /// most [`MAX_NODES`] (hydrodynamics.md §2.3). Against the generous max(4n, 96), the
    /// coefficients agree with those of 4n nodes (or the capacity) to 2.4e-9 relative at the
    /// default N = 30 and 6e-10 or better elsewhere (test
    /// `quadrature_oversampling_does_not_change_the_answer`, six shapes, ξ = 0.01–20, N =
    /// 10–60), five orders below the truncation error of N = 30 (hydrodynamics.md §2.6): 58 nodes at
    /// N = 30, under half the cost of 4n.
    pub fn node_count(n: usize) -> usize {
        (2 * n).saturating_sub(2).clamp(MIN_NODES, MAX_NODES)
    }

    /// [`SectionSolver::prepare`] with an explicit number of nodes (n+2 ..= [`MAX_NODES`]).
    pub fn prepare_with_nodes(&mut self, lewis: &LewisForm, n: usize, nq: usize) {
        let n = n.clamp(1, MAX_MULTIPOLES);
        self.prepare_nodes(lewis, n, nq.clamp(n + 2, MAX_NODES));
    }

    /// Precompute for `lewis` with `n` multipoles (1 ..= [`MAX_MULTIPOLES`]).
    pub fn prepare(&mut self, lewis: &LewisForm, n: usize) {
        let n = n.clamp(1, MAX_MULTIPOLES);
        self.prepare_nodes(lewis, n, Self::node_count(n));
    }

    fn prepare_nodes(&mut self, lewis: &LewisForm, n: usize, nq: usize) {
        let n = n.clamp(1, MAX_MULTIPOLES);
        self.lewis = *lewis;
        self.n = n;
        self.gauss.ensure(nq);
        self.nodes.fill(lewis, &self.gauss);
        let mut rows = [ROWS_ZERO; 2];
        for (p, sym) in self
            .problems
            .iter_mut()
            .zip([Symmetry::Symmetric, Symmetry::Antisymmetric])
        {
            *p = PROBLEM_ZERO;
            p.cols = columns(sym, n);
        }
        for (q, nd) in self.nodes.nodes.iter().enumerate().take(self.nodes.nq) {
            let tr = trig_row(n, nd.zeta_inv);
            for j in 0..TRIG {
                self.table[CE][j][q] = tr.ce[j];
                self.table[CO][j][q] = tr.co[j];
                self.table[SE][j][q] = tr.se[j];
                self.table[SO][j][q] = tr.so[j];
            }
            let tr = &tr;
            let [rs, ra] = &mut rows;
            rows_from_trig(lewis, n, tr, rs, ra);
            for (k, sym) in [Symmetry::Symmetric, Symmetry::Antisymmetric]
                .into_iter()
                .enumerate()
            {
                let p = &mut self.problems[k];
                let rw = &rows[k];
                let cols = p.cols.min(MAX_COLS);
                let w = nd.w;
                // Column-packed lower triangle (the layout SpdMatrix factors in place).
                let mut e = 0;
                for j in 0..cols {
                    let (aj, bj) = (rw.a_psi[j] * w, rw.b_psi[j] * w);
                    for i in j..cols {
                        let (ai, bi) = (rw.a_psi[i], rw.b_psi[i]);
                        // e < cols(cols+1)/2 ≤ PACKED; `get_mut` states it without a panic path.
                        let [g0, g1, g2] = &mut p.g;
                        if let (Some(g0), Some(g1), Some(g2)) =
                            (g0.get_mut(e), g1.get_mut(e), g2.get_mut(e))
                        {
                            *g0 += ai * aj;
                            *g1 += ai * bj + bi * aj;
                            *g2 += bi * bj;
                        }
                        e += 1;
                    }
                }
                let b = rhs(sym, nd);
                let nn = normals(sym, nd);
                for q in 0..n_rhs(sym) {
                    for i in 0..cols {
                        p.r0[q][i] += w * rw.a_psi[i] * b[q];
                        p.r1[q][i] += w * rw.b_psi[i] * b[q];
                        p.f0[q][i] += 2.0 * w * rw.a_phi[i] * nn[q];
                        p.f1[q][i] += 2.0 * w * rw.b_phi[i] * nn[q];
                    }
                }
            }
        }
        for (k, sym) in [Symmetry::Symmetric, Symmetry::Antisymmetric]
            .into_iter()
            .enumerate()
        {
            self.problems[k].inf =
                infinite_frequency(sym, lewis, n, &self.nodes, &mut self.scratch.fixed);
        }
    }

    /// Mark the solver as holding a dry section (no draft): every coefficient is zero.
    pub fn prepare_dry(&mut self, shape: &super::lewis::SectionShape) {
        self.n = 0;
        self.nodes.nq = 0;
        self.lewis = EMPTY_LEWIS;
        self.lewis.beam = shape.beam_m;
        self.lewis.draft = shape.draft_m;
    }

    /// True when the prepared section is dry.
    pub fn is_dry(&self) -> bool {
        self.n == 0
    }

    /// The Lewis form prepared.
    pub fn lewis(&self) -> &LewisForm {
        &self.lewis
    }

    /// Multipoles per problem.
    pub fn multipoles(&self) -> usize {
        self.n
    }

    /// Solve both problems at wave number `k` = ω²/g (> 0); optionally fill the potentials.
    /// [`Error::NoConvergence`] (index: the Gram column) if the Gram matrix is not positive
    /// definite, which does not happen for admissible Lewis forms.
    pub fn solve(&mut self, k: f64, potentials: Option<&mut Potentials>) -> Result<Radiation2d> {
        let n = self.n;
        let nq = self.nodes.nq;
        let ln_k = libm::log(k);
        // Reused scratch (no per-call zeroing of the large buffers: only the used part is
        // written before it is read).
        let Scratch {
            wpsi,
            wphi,
            decay,
            gram,
            ..
        } = &mut self.scratch;
        // Pass 1: the wave terms (one E1 per node), weighted stream functions by node; the
        // potentials and the decay are kept for `fill_potentials`.
        let mut proj = [PROJ_ZERO, PROJ_ZERO];
        let nodes = self.nodes.nodes.get(..nq).unwrap_or(&[]);
        for (chunk, first) in nodes.chunks(LANES).zip((0..).step_by(LANES)) {
            // The E1 of LANES nodes together (a short last chunk repeats its first node).
            let (mut u, mut eu, mut ln_u) = (Lanes::default(), Lanes::default(), Lanes::default());
            let mut decay_l = [0.0; LANES];
            for l in 0..LANES {
                let Some(nd) = chunk.get(l).or(chunk.first()) else {
                    break;
                };
                let (ul, dl) = wave_exponent(k, nd);
                (u.re[l], u.im[l]) = (ul.re, ul.im);
                decay_l[l] = dl;
                let lu = nd.ln_iz + ln_k;
                (ln_u.re[l], ln_u.im[l]) = (lu.re, lu.im);
            }
            // e^u = e^{Re u} (cos Im u, sin Im u), the chunk's phases together.
            let (mut sin, mut cos) = ([0.0; LANES], [0.0; LANES]);
            trig::sincos_into(&u.im, &mut sin, &mut cos);
            for l in 0..LANES {
                (eu.re[l], eu.im[l]) = (decay_l[l] * cos[l], decay_l[l] * sin[l]);
            }
            let ee = exp_e1_lanes(&u, &eu, &ln_u);
            for (l, nd) in chunk.iter().enumerate() {
                let q = first + l;
                let wave = wave_from(
                    k,
                    nd,
                    C64::new(eu.re[l], eu.im[l]),
                    decay_l[l],
                    C64::new(ee.re[l], ee.im[l]),
                );
                pass_one(q, nd, &wave, wpsi, wphi, decay, &mut proj);
            }
        }
        // Pass 2: Σ_q w Ψ0 × (sin, cos) at the parities each problem uses.
        let mut sums = WaveSums::ZERO;
        sums.fill(&self.table, wpsi, n + 3, nq);
        sums.projections(&self.lewis, n, k, &mut proj);
        let mut solved = [None, None];
        for (q, sym) in [Symmetry::Symmetric, Symmetry::Antisymmetric]
            .into_iter()
            .enumerate()
        {
            let p = &self.problems[q];
            let cols = p.cols.min(MAX_COLS);
            let l = &mut *gram;
            l.n = cols;
            let np = cols * (cols + 1) / 2;
            for (((x, g0), g1), g2) in
                l.a.iter_mut()
                    .zip(&p.g[0])
                    .zip(&p.g[1])
                    .zip(&p.g[2])
                    .take(np)
            {
                *x = g0 + k * (g1 + k * g2);
            }
            l.factor().map_err(not_positive)?;
            let mut r = [[0.0; MAX_COLS]; 2];
            let mut f = [[0.0; MAX_COLS]; 2];
            for j in 0..2 {
                for c in 0..cols {
                    r[j][c] = p.r0[j][c] + k * p.r1[j][c];
                    f[j][c] = p.f0[j][c] + k * p.f1[j][c];
                }
            }
            solved[q] = Some(solve_problem(sym, cols, l, &r, &f, &proj[q]));
        }
        let (Some(h), Some(a)) = (solved[0].as_ref(), solved[1].as_ref()) else {
            return Err(Error::NoConvergence { index: 0 });
        };
        if let Some(pot) = potentials {
            self.fill_potentials(k, h, a, pot);
        }
        Ok(radiation(h, a))
    }

    /// The infinite-frequency integrals (φ = 0 on the free surface; real): heave I33, and
    /// sway/roll I22, I42, I24, I44.
    pub fn infinite_frequency(&self) -> Radiation2d {
        let h = &self.problems[0].inf;
        let a = &self.problems[1].inf;
        let c = |v: f64| C64::new(v, 0.0);
        Radiation2d {
            i33: c(h[0][0]),
            i22: c(a[0][0]),
            i42: c(a[1][0]),
            i24: c(a[0][1]),
            i44: c(a[1][1]),
            ..Radiation2d::default()
        }
    }

    fn fill_potentials(&mut self, k: f64, h: &Solved, a: &Solved, pot: &mut Potentials) {
        // φ = c0 Φ0 + Σ_j (β_j cos + γ_j sin) at the parities of each problem.
        let n = self.n.min(MAX_MULTIPOLES);
        let nt = n + 3;
        let (a1, a3, ms) = (self.lewis.a1, self.lewis.a3, self.lewis.m);
        let zero = C64::new(0.0, 0.0);
        // Heave: cos 2mα (even) and K M Σ c sin (odd); sway/roll: cos (2m+1)α (odd) and
        // K M Σ c sin (even).
        let mut heave_ce = [zero; TRIG];
        let mut heave_so = [zero; TRIG];
        let mut anti_co = [[zero; TRIG]; 2];
        let mut anti_se = [[zero; TRIG]; 2];
        for m in 1..=n {
            let pm = h.p[0][m - 1];
            let (c1, c2, c3) = multipole_factors(Symmetry::Symmetric, m, a1, a3);
            heave_ce[m] += pm;
            let kp = pm * (k * ms);
            heave_so[m - 1] += kp * c1;
            heave_so[m] += kp * c2;
            heave_so[m + 1] += kp * c3;
            let (c1, c2, c3) = multipole_factors(Symmetry::Antisymmetric, m, a1, a3);
            for r in 0..2 {
                let pm = a.p[r][m - 1];
                anti_co[r][m] += pm;
                let kp = pm * (k * ms);
                anti_se[r][m] += kp * c1;
                anti_se[r][m + 1] += kp * c2;
                anti_se[r][m + 2] += kp * c3;
            }
        }
        let nq = self.nodes.nq.min(MAX_NODES);
        let Scratch {
            wphi,
            decay,
            pot_re,
            pot_im,
            ..
        } = &mut self.scratch;
        pot.len = nq;
        let c0 = [h.c0[0], a.c0[0], a.c0[1]];
        for (q, nd) in self.nodes.iter().enumerate() {
            pot.theta[q] = nd.theta;
            pot.weight[q] = nd.w;
            // The node geometry, prepared once per section (node(): n3 = x₂', n2 = −y₂'),
            // so the exciting forces of every heading reuse it.
            pot.x[q] = nd.z.re;
            pot.y[q] = nd.z.im;
            pot.dx[q] = nd.n3;
            pot.dy[q] = -nd.n2;
            pot.decay[q] = decay[q];
            // The wave part c0 Φ0, with Φ0 of pass 1 (heave; sway and roll share Φ0).
            let start = [c0[0] * wphi[0][q], c0[1] * wphi[1][q], c0[2] * wphi[1][q]];
            for (r, v) in start.into_iter().enumerate() {
                pot_re[r][q] = v.re;
                pot_im[r][q] = v.im;
            }
        }
        // Each problem's sum, a block of nodes at a time (see `add_rows`).
        let nt = nt.min(TRIG);
        let [re_h, re_s, re_r] = pot_re;
        let [im_h, im_s, im_r] = pot_im;
        add_rows(
            re_h,
            im_h,
            nq,
            nt,
            (&heave_ce, &self.table[CE]),
            (&heave_so, &self.table[SO]),
        );
        for (re, im, r) in [(re_s, im_s, 0), (re_r, im_r, 1)] {
            add_rows(
                re,
                im,
                nq,
                nt,
                (&anti_co[r], &self.table[CO]),
                (&anti_se[r], &self.table[SE]),
            );
        }
        for q in 0..nq {
            pot.heave[q] = C64::new(pot_re[0][q], pot_im[0][q]);
            pot.sway[q] = C64::new(pot_re[1][q], pot_im[1][q]);
            pot.roll[q] = C64::new(pot_re[2][q], pot_im[2][q]);
        }
    }
}

/// Nodes per block of [`add_rows`] (the capacity is a multiple of it).
const BLOCK: usize = 8;
const _: () = assert!(MAX_NODES % BLOCK == 0);

/// `(re, im) += Σ_j (c1_j t1_j + c2_j t2_j)` over the first `nq` nodes, j = 0 … nt − 1 in
/// order and, for each j, the t1 row before the t2 row: each node gets the additions of a
/// row-by-row pass in the same order. The nodes go in blocks of [`BLOCK`] held in registers
/// for the whole sum (a row-by-row pass loads and stores the sums once per row); a block may
/// run past `nq` into the capacity, whose sums are never read.
fn add_rows(
    re: &mut [f64; MAX_NODES],
    im: &mut [f64; MAX_NODES],
    nq: usize,
    nt: usize,
    (c1, t1): (&[C64; TRIG], &[[f64; MAX_NODES]; TRIG]),
    (c2, t2): (&[C64; TRIG], &[[f64; MAX_NODES]; TRIG]),
) {
    let blocks = re
        .chunks_exact_mut(BLOCK)
        .zip(im.chunks_exact_mut(BLOCK))
        .take(nq.div_ceil(BLOCK));
    for (qb, (re_b, im_b)) in blocks.enumerate() {
        let q0 = qb * BLOCK;
        let (mut ar, mut ai) = ([0.0; BLOCK], [0.0; BLOCK]);
        ar.copy_from_slice(re_b);
        ai.copy_from_slice(im_b);
        let rows = c1
            .iter()
            .zip(c2.iter())
            .zip(t1.iter().zip(t2.iter()))
            .take(nt);
        for ((x, y), (ra, rb)) in rows {
            let (Some(a), Some(b)) = (ra.get(q0..q0 + BLOCK), rb.get(q0..q0 + BLOCK)) else {
                continue;
            };
            for l in 0..BLOCK {
                ar[l] = (ar[l] + x.re * a[l]) + y.re * b[l];
                ai[l] = (ai[l] + x.im * a[l]) + y.im * b[l];
            }
        }
        re_b.copy_from_slice(&ar);
        im_b.copy_from_slice(&ai);
    }
}

/// Σ_q w Ψ0 × (trigonometric row) for the wave column of both problems: heave needs
/// sin at even k and cos at odd k of its Ψ0; sway/roll sin at odd and cos at even k.
struct WaveSums {
    h_se: [[f64; TRIG]; 2],
    h_co: [[f64; TRIG]; 2],
    a_so: [[f64; TRIG]; 2],
    a_ce: [[f64; TRIG]; 2],
}

impl WaveSums {
    const ZERO: WaveSums = WaveSums {
        h_se: [[0.0; TRIG]; 2],
        h_co: [[0.0; TRIG]; 2],
        a_so: [[0.0; TRIG]; 2],
        a_ce: [[0.0; TRIG]; 2],
    };

    /// All sums from the node tables: heave Ψ0 against sin-even and cos-odd, sway/roll Ψ0
    /// against sin-odd and cos-even; `nt` table rows, `nq` nodes.
    fn fill(
        &mut self,
        table: &[[[f64; MAX_NODES]; TRIG]; 4],
        wpsi: &[[f64; MAX_NODES]; 4],
        nt: usize,
        nq: usize,
    ) {
        let nt = nt.min(TRIG);
        let nq = nq.min(MAX_NODES);
        let (hr, hi) = (&wpsi[0][..nq], &wpsi[1][..nq]);
        let (ar, ai) = (&wpsi[2][..nq], &wpsi[3][..nq]);
        for j in 0..nt {
            (self.h_se[0][j], self.h_se[1][j]) = dot2(&table[SE][j][..nq], hr, hi);
            (self.h_co[0][j], self.h_co[1][j]) = dot2(&table[CO][j][..nq], hr, hi);
            (self.a_so[0][j], self.a_so[1][j]) = dot2(&table[SO][j][..nq], ar, ai);
            (self.a_ce[0][j], self.a_ce[1][j]) = dot2(&table[CE][j][..nq], ar, ai);
        }
    }

    /// v = ΦᵀWΨ0 of both problems from the sums (the multipoles' a and b parts, §2.1).
    fn projections(&self, lewis: &LewisForm, n: usize, k: f64, proj: &mut [Projections; 2]) {
        let c = |t: &[[f64; TRIG]; 2], j: usize| C64::new(t[0][j], t[1][j]);
        let km = k * lewis.m;
        let n = n.min(MAX_MULTIPOLES);
        for m in 1..=n {
            let (c1, c2, c3) = multipole_factors(Symmetry::Symmetric, m, lewis.a1, lewis.a3);
            proj[0].v[m - 1] = -c(&self.h_se, m)
                + (c(&self.h_co, m - 1) * c1 + c(&self.h_co, m) * c2 + c(&self.h_co, m + 1) * c3)
                    * km;
            let (c1, c2, c3) = multipole_factors(Symmetry::Antisymmetric, m, lewis.a1, lewis.a3);
            proj[1].v[m - 1] = -c(&self.a_so, m)
                + (c(&self.a_ce, m) * c1 + c(&self.a_ce, m + 1) * c2 + c(&self.a_ce, m + 2) * c3)
                    * km;
        }
        // The free constant of the antisymmetric stream function: ⟨1, Ψ0⟩ = Σ w Ψ0 cos 0.
        proj[1].v[n] = c(&self.a_ce, 0);
    }
}

/// (t·a, t·b) sharing the loads of t, with four partial sums each (independent add
/// chains, so the multiply-adds pipeline).
#[inline]
fn dot2(t: &[f64], a: &[f64], b: &[f64]) -> (f64, f64) {
    let n = t.len().min(a.len()).min(b.len());
    let (t, a, b) = (&t[..n], &a[..n], &b[..n]);
    let mut sa = [0.0; 4];
    let mut sb = [0.0; 4];
    let mut ct = t.chunks_exact(4);
    let mut ca = a.chunks_exact(4);
    let mut cb = b.chunks_exact(4);
    for ((x, y), z) in (&mut ct).zip(&mut ca).zip(&mut cb) {
        for i in 0..4 {
            sa[i] += x[i] * y[i];
            sb[i] += x[i] * z[i];
        }
    }
    let (mut ra, mut rb) = (
        (sa[0] + sa[1]) + (sa[2] + sa[3]),
        (sb[0] + sb[1]) + (sb[2] + sb[3]),
    );
    for ((x, y), z) in ct
        .remainder()
        .iter()
        .zip(ca.remainder())
        .zip(cb.remainder())
    {
        ra += x * y;
        rb += x * z;
    }
    (ra, rb)
}

/// Pass 1 of [`SectionSolver::solve`] at node `q`: keep Φ0 and the decay for the potentials,
/// the weighted Ψ0 for the wave sums, and add the node's scalar products.
fn pass_one(
    q: usize,
    nd: &Node,
    wave: &Wave,
    wpsi: &mut [[f64; MAX_NODES]; 4],
    wphi: &mut [[C64; MAX_NODES]; 2],
    decay: &mut [f64; MAX_NODES],
    proj: &mut [Projections; 2],
) {
    let [wh, ws] = wphi;
    let (Some(ph), Some(ps), Some(d)) = (wh.get_mut(q), ws.get_mut(q), decay.get_mut(q)) else {
        return;
    };
    (*ph, *ps, *d) = (wave.phi_h, wave.phi_s, wave.decay);
    for (row, v) in
        wpsi.iter_mut()
            .zip([wave.psi_h.re, wave.psi_h.im, wave.psi_s.re, wave.psi_s.im])
    {
        if let Some(x) = row.get_mut(q) {
            *x = v * nd.w;
        }
    }
    let [ph, pa] = proj;
    wave_scalars(ph, Symmetry::Symmetric, nd, wave.psi_h, wave.phi_h);
    wave_scalars(pa, Symmetry::Antisymmetric, nd, wave.psi_s, wave.phi_s);
}

/// The wave column's scalar products at one node: s, t and the wave force projections.
fn wave_scalars(pr: &mut Projections, sym: Symmetry, nd: &Node, psi0: C64, phi0: C64) {
    let w = nd.w;
    pr.s += w * psi0.norm_sqr();
    let b = rhs(sym, nd);
    let nn = normals(sym, nd);
    for q in 0..n_rhs(sym) {
        pr.t[q] += psi0.conj() * (w * b[q]);
        pr.fw[q] += phi0 * (2.0 * w * nn[q]);
    }
}

/// How the rows of the least squares are formed from the a (K-free) and b (∝ K) parts.
#[derive(Clone, Copy)]
enum Rows2 {
    /// Finite frequency: a + K b, with the wave column.
    Finite(f64),
    /// K → ∞: φ = 0 on the free surface; rows b (the constant column keeps a), no wave.
    Infinite,
}

/// A least-squares system assembled at one K (or at K → ∞) for one problem.
struct Fixed {
    cols: usize,
    /// The Gram matrix, column-packed, factored in place by `solve_fixed`.
    g: SpdMatrix,
    r: [[f64; MAX_COLS]; 2],
    f: [[f64; MAX_COLS]; 2],
    proj: Projections,
}

/// Assemble one problem's normal equations over the nodes at one K (or K → ∞) directly,
/// without the G0/G1/G2 split: the allocation-light path of one-shot calls (about 16 kB).
fn assemble_fixed(
    sym: Symmetry,
    lewis: &LewisForm,
    n: usize,
    nodes: impl Iterator<Item = Node>,
    mode: Rows2,
) -> Fixed {
    let mut fx = FIXED_ZERO;
    assemble_fixed_into(&mut fx, sym, lewis, n, nodes, mode);
    fx
}

const FIXED_ZERO: Fixed = Fixed {
    cols: 0,
    g: SpdMatrix::EMPTY,
    r: [[0.0; MAX_COLS]; 2],
    f: [[0.0; MAX_COLS]; 2],
    proj: PROJ_ZERO,
};

/// [`assemble_fixed`] into `fx` (reset first), so that a caller with scratch memory keeps the
/// 19 kB system off the stack.
fn assemble_fixed_into(
    fx: &mut Fixed,
    sym: Symmetry,
    lewis: &LewisForm,
    n: usize,
    nodes: impl Iterator<Item = Node>,
    mode: Rows2,
) {
    let n = n.min(MAX_MULTIPOLES);
    let cols = columns(sym, n).min(MAX_COLS);
    fx.cols = cols;
    fx.g.n = cols;
    fx.g.a.fill(0.0);
    fx.r = [[0.0; MAX_COLS]; 2];
    fx.f = [[0.0; MAX_COLS]; 2];
    fx.proj = PROJ_ZERO;
    let mut rows = [ROWS_ZERO; 2];
    let q = match sym {
        Symmetry::Symmetric => 0,
        Symmetry::Antisymmetric => 1,
    };
    for nd in nodes {
        let nd = &nd;
        let [rs, ra] = &mut rows;
        basis_rows(lewis, n, nd.zeta_inv, rs, ra);
        let rw = &rows[q];
        let mut psi = [0.0; MAX_COLS];
        let mut phi = [0.0; MAX_COLS];
        for c in 0..cols {
            (psi[c], phi[c]) = match mode {
                Rows2::Finite(k) => (rw.a_psi[c] + k * rw.b_psi[c], rw.a_phi[c] + k * rw.b_phi[c]),
                Rows2::Infinite if sym == Symmetry::Antisymmetric && c == n => (rw.a_psi[c], 0.0),
                Rows2::Infinite => (rw.b_psi[c], rw.b_phi[c]),
            };
        }
        let w = nd.w;
        // Column-packed lower triangle, walked in order (no index arithmetic to check).
        let mut g = fx.g.a.iter_mut();
        for j in 0..cols {
            let wj = w * psi[j];
            // psi first: zip stops on it without taking an extra element from g.
            for (pi, x) in psi[j..cols].iter().zip(&mut g) {
                *x += wj * pi;
            }
        }
        let b = rhs(sym, nd);
        let nn = normals(sym, nd);
        for k in 0..n_rhs(sym) {
            for c in 0..cols {
                fx.r[k][c] += w * psi[c] * b[k];
                fx.f[k][c] += 2.0 * w * phi[c] * nn[k];
            }
        }
        if let Rows2::Finite(k) = mode {
            let wave = wave_terms(k, libm::log(k), nd);
            let (psi0, phi0) = match sym {
                Symmetry::Symmetric => (wave.psi_h, wave.phi_h),
                Symmetry::Antisymmetric => (wave.psi_s, wave.phi_s),
            };
            let wpsi = psi0 * w;
            for c in 0..cols {
                fx.proj.v[c] += wpsi * psi[c];
            }
            fx.proj.s += w * psi0.norm_sqr();
            for k in 0..n_rhs(sym) {
                fx.proj.t[k] += psi0.conj() * (w * b[k]);
                fx.proj.fw[k] += phi0 * (2.0 * w * nn[k]);
            }
        }
    }
}

/// Solve an assembled system. Without the wave column (K → ∞) the multipole solve alone.
fn solve_fixed(sym: Symmetry, fx: &mut Fixed, with_wave: bool) -> Result<Solved> {
    fx.g.factor().map_err(not_positive)?;
    let l = &fx.g;
    if with_wave {
        return Ok(solve_problem(sym, fx.cols, l, &fx.r, &fx.f, &fx.proj));
    }
    let mut out = Solved {
        c0: [C64::new(0.0, 0.0); 2],
        i: [[C64::new(0.0, 0.0); 2]; 2],
        p: [[C64::new(0.0, 0.0); MAX_COLS]; 2],
    };
    let cols = fx.cols.min(MAX_COLS);
    for k in 0..n_rhs(sym) {
        let mut h = fx.r[k];
        l.solve(&mut h[..cols]);
        for j in 0..n_rhs(sym) {
            out.i[j][k] = C64::new((0..cols).map(|c| h[c] * fx.f[j][c]).sum(), 0.0);
        }
        for c in 0..cols {
            out.p[k][c] = C64::new(h[c], 0.0);
        }
    }
    Ok(out)
}

/// The K → ∞ integrals of one problem: [normal][rhs].
fn infinite_frequency(
    sym: Symmetry,
    lewis: &LewisForm,
    n: usize,
    nodes: &NodeSet,
    scratch: &mut Fixed,
) -> [[f64; 2]; 2] {
    let nodes = nodes.iter().copied();
    let mut out = [[0.0; 2]; 2];
    assemble_fixed_into(scratch, sym, lewis, n, nodes, Rows2::Infinite);
    if let Ok(s) = solve_fixed(sym, scratch, false) {
        for j in 0..2 {
            for k in 0..2 {
                out[j][k] = s.i[j][k].re;
            }
        }
    }
    out
}

fn radiation(h: &Solved, a: &Solved) -> Radiation2d {
    Radiation2d {
        i33: h.i[0][0],
        i22: a.i[0][0],
        i42: a.i[1][0],
        i24: a.i[0][1],
        i44: a.i[1][1],
        c0_heave: h.c0[0],
        c0_sway: a.c0[0],
        c0_roll: a.c0[1],
    }
}

/// One-shot solve of both problems at `k` (no precomputation kept; modest stack): the path
/// of single calls such as `ssmlp_section_coefficients`. `k = None` gives K → ∞.
pub fn solve_once(lewis: &LewisForm, n: usize, k: Option<f64>) -> Result<Radiation2d> {
    let n = n.clamp(1, MAX_MULTIPOLES);
    // The nodes are generated on the fly from the Gauss rule (2 kB) rather than stored (12 kB).
    let mut t = [0.0; MAX_NODES];
    let mut w = [0.0; MAX_NODES];
    let nq = gauss::nodes_into(SectionSolver::node_count(n), &mut t, &mut w);
    let nodes = || {
        t.iter()
            .zip(w.iter())
            .take(nq)
            .map(|(ti, wi)| node(lewis, FRAC_PI_4 * (ti + 1.0), FRAC_PI_4 * wi))
    };
    let mode = match k {
        Some(k) => Rows2::Finite(k),
        None => Rows2::Infinite,
    };
    let h = solve_fixed(
        Symmetry::Symmetric,
        &mut assemble_fixed(Symmetry::Symmetric, lewis, n, nodes(), mode),
        k.is_some(),
    )?;
    let a = solve_fixed(
        Symmetry::Antisymmetric,
        &mut assemble_fixed(Symmetry::Antisymmetric, lewis, n, nodes(), mode),
        k.is_some(),
    )?;
    Ok(radiation(&h, &a))
}

#[cfg(test)]
mod tests;
