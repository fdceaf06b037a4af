//! Every (function, field) pair: each status-returning entry point is called once with valid
//! inputs, then once per input with that input spoiled, and the answer must be OK (the field
//! is not read, e.g. an unused array slot) or a negative status whose
//! `SsmlpDiagnostics.arg_index` is that input's 1-based position in the prototype. Never a
//! positive status (those are numerical outcomes, not caller errors) and never a crash.
//!
//! What "spoiled" means per input kind:
//! - a `double` argument: NaN (always read, so always refused at its position);
//! - an `int32_t` code (a kind, a flag): 12 345 (refused where it is a code);
//! - a `size_t` count: `SIZE_MAX` (refused at its position);
//! - a struct or array input: each 8-byte word in turn overwritten by NaN's bits (every
//!   word of small inputs; a spread sample of the large ones, the hull and the condition),
//!   and at least one word of each must be refused at its position.

// Every unsafe block passes pointers to live locals or boxes of the right sizes.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::{abi_barge, abi_env};
use ssmlp_ffi::*;
use std::collections::BTreeMap;

const FT: f64 = 0.3048;

/// What is spoiled in one call: nothing, or word `word` of the input at `position`.
#[derive(Clone, Copy, PartialEq)]
enum Target {
    None,
    At { position: u32, word: usize },
}

/// The inputs one call registered, by position: the number of words that can be spoiled
/// and whether it is a scalar (spoiled once, always read).
#[derive(Default)]
struct Seen {
    inputs: BTreeMap<u32, (usize, bool)>,
}

/// Hands each input to the call, spoiled when it is the target.
struct Spoiler {
    target: Target,
    seen: Seen,
}

impl Spoiler {
    fn hit(&mut self, position: u32, words: usize, scalar: bool) -> Option<usize> {
        self.seen.inputs.insert(position, (words, scalar));
        match self.target {
            Target::At { position: p, word } if p == position => Some(word),
            _ => None,
        }
    }

    /// A `double` argument.
    fn f(&mut self, position: u32, v: f64) -> f64 {
        self.hit(position, 1, true).map_or(v, |_| f64::NAN)
    }

    /// An `int32_t` code.
    fn code(&mut self, position: u32, v: i32) -> i32 {
        self.hit(position, 1, true).map_or(v, |_| 12_345)
    }

    /// A `uint32_t` value (a version).
    fn u(&mut self, position: u32, v: u32) -> u32 {
        self.hit(position, 1, true).map_or(v, |_| 12_345)
    }

    /// A `size_t` count.
    fn n(&mut self, position: u32, v: usize) -> usize {
        self.hit(position, 1, true).map_or(v, |_| usize::MAX)
    }

    /// A struct input (a copy, spoiled when targeted).
    fn s<T: Copy>(&mut self, position: u32, v: &T) -> Box<T> {
        let words = std::mem::size_of::<T>() / 8;
        let mut b = Box::new(*v);
        if let Some(w) = self.hit(position, words, false) {
            // SAFETY: `w` < words; every input struct is plain numbers (f64 and integers),
            // so any bit pattern is a valid value.
            unsafe {
                (&mut *b as *mut T)
                    .cast::<u64>()
                    .add(w)
                    .write(f64::NAN.to_bits())
            };
        }
        b
    }

    /// An array input of doubles.
    fn a(&mut self, position: u32, v: &[f64]) -> Vec<f64> {
        let mut out = v.to_vec();
        if let Some(w) = self.hit(position, v.len(), false) {
            out[w] = f64::NAN;
        }
        out
    }

    /// An array input of plain structs.
    fn sa<T: Copy>(&mut self, position: u32, v: &[T]) -> Vec<T> {
        let per = std::mem::size_of::<T>() / 8;
        let mut out = v.to_vec();
        if let Some(w) = self.hit(position, per * v.len(), false) {
            // SAFETY: `w` < per · len words of a plain-number array.
            unsafe {
                out.as_mut_ptr()
                    .cast::<u64>()
                    .add(w)
                    .write(f64::NAN.to_bits())
            };
        }
        out
    }
}

/// Overwrite word `w` of the plain-number array `v` with NaN's bits.
fn spoil_word<T: Copy>(v: &mut [T], w: usize) {
    assert!(w < std::mem::size_of_val(v) / 8);
    // SAFETY: `w` is inside the array; every such array is plain numbers.
    unsafe {
        v.as_mut_ptr()
            .cast::<u64>()
            .add(w)
            .write(f64::NAN.to_bits())
    };
}

/// Words of a plain-number array.
fn words_of<T>(v: &[T]) -> usize {
    std::mem::size_of_val(v) / 8
}

/// A grid's arrays and counts. Spoiled as one input: each element in turn, then each count
/// set to `SIZE_MAX` (the pointers themselves are never spoiled: no library can check a
/// pointer to nowhere).
struct GridIn {
    om: Vec<f64>,
    mu: Vec<f64>,
    n: [usize; 2],
}

impl GridIn {
    fn new(om: &[f64], mu: &[f64]) -> GridIn {
        GridIn {
            om: om.to_vec(),
            mu: mu.to_vec(),
            n: [om.len(), mu.len()],
        }
    }
    fn words(&self) -> usize {
        self.om.len() + self.mu.len() + 2
    }
    fn spoil(&mut self, w: usize) {
        let (no, nm) = (self.om.len(), self.mu.len());
        match w {
            w if w < no => self.om[w] = f64::NAN,
            w if w < no + nm => self.mu[w - no] = f64::NAN,
            w => self.n[w - no - nm] = usize::MAX,
        }
    }
    fn grid(&self) -> SsmlpWaveGrid {
        SsmlpWaveGrid {
            omegas_rad_s: self.om.as_ptr(),
            n_omegas: self.n[0],
            headings_rad: self.mu.as_ptr(),
            n_headings: self.n[1],
        }
    }
}

/// A sweep's arrays (a grid, hydrodynamics, responses and perhaps a record), spoiled as one
/// input: the grid's words, the record's counts, then each array's words.
struct SweepIn {
    grid: GridIn,
    hydro: Vec<SsmlpHydrodynamics>,
    resp: Vec<SsmlpResponse>,
    strips: Vec<SsmlpStripRecord>,
    forces: Vec<SsmlpStationForce>,
    n: [usize; 2],
}

impl SweepIn {
    fn words(&self) -> usize {
        let recorded = if self.strips.is_empty() { 0 } else { 2 };
        self.grid.words()
            + words_of(&self.hydro)
            + words_of(&self.resp)
            + words_of(&self.strips)
            + words_of(&self.forces)
            + recorded
    }
    fn spoil(&mut self, mut w: usize) {
        if w < self.grid.words() {
            return self.grid.spoil(w);
        }
        w -= self.grid.words();
        // The record's counts next, so that a sample of a large sweep tries them.
        let counts = if self.strips.is_empty() { 0 } else { 2 };
        if w < counts {
            self.n[w] = usize::MAX;
            return;
        }
        w -= counts;
        if w < words_of(&self.hydro) {
            return spoil_word(&mut self.hydro, w);
        }
        w -= words_of(&self.hydro);
        if w < words_of(&self.resp) {
            return spoil_word(&mut self.resp, w);
        }
        w -= words_of(&self.resp);
        if w < words_of(&self.strips) {
            return spoil_word(&mut self.strips, w);
        }
        spoil_word(&mut self.forces, w - words_of(&self.strips));
    }
    fn sweep(&mut self) -> SsmlpWaveSweep {
        let record = if self.strips.is_empty() {
            SsmlpWaveRecord {
                strips: std::ptr::null_mut(),
                n_strips: 0,
                forces: std::ptr::null_mut(),
                n_forces: 0,
            }
        } else {
            SsmlpWaveRecord {
                strips: self.strips.as_mut_ptr(),
                n_strips: self.n[0],
                forces: self.forces.as_mut_ptr(),
                n_forces: self.n[1],
            }
        };
        SsmlpWaveSweep {
            grid: self.grid.grid(),
            hydro: self.hydro.as_ptr(),
            responses: self.resp.as_ptr(),
            record,
        }
    }
}

impl Spoiler {
    /// A grid input.
    fn grid(&mut self, position: u32, om: &[f64], mu: &[f64]) -> GridIn {
        let mut g = GridIn::new(om, mu);
        if let Some(w) = self.hit(position, g.words(), false) {
            g.spoil(w);
        }
        g
    }

    /// A sweep input; `record` the strips and forces of its record, or none.
    fn sweep(
        &mut self,
        position: u32,
        grid: GridIn,
        hydro: &[SsmlpHydrodynamics],
        resp: &[SsmlpResponse],
        record: Option<(&[SsmlpStripRecord], &[SsmlpStationForce])>,
    ) -> SweepIn {
        let (strips, forces) = record.map_or((vec![], vec![]), |(s, f)| (s.to_vec(), f.to_vec()));
        let n = [strips.len(), forces.len()];
        let mut s = SweepIn {
            grid,
            hydro: hydro.to_vec(),
            resp: resp.to_vec(),
            strips,
            forces,
            n,
        };
        if let Some(w) = self.hit(position, s.words(), false) {
            s.spoil(w);
        }
        s
    }

    /// A record's buffers for output: its two capacities are the input (each set to
    /// `SIZE_MAX` in turn).
    fn record_out(&mut self, position: u32, ls: usize, lf: usize) -> RecordOut {
        let mut r = RecordOut {
            strips: vec![SsmlpStripRecord::default(); ls],
            forces: vec![SsmlpStationForce::default(); lf],
            n: [ls, lf],
        };
        if let Some(w) = self.hit(position, 2, false) {
            r.n[w] = usize::MAX;
        }
        r
    }
}

/// Output buffers of a record and their capacities.
struct RecordOut {
    strips: Vec<SsmlpStripRecord>,
    forces: Vec<SsmlpStationForce>,
    n: [usize; 2],
}

impl RecordOut {
    fn record(&mut self) -> SsmlpWaveRecord {
        SsmlpWaveRecord {
            strips: self.strips.as_mut_ptr(),
            n_strips: self.n[0],
            forces: self.forces.as_mut_ptr(),
            n_forces: self.n[1],
        }
    }
}

/// One entry point: its name and its call with every input passed through the spoiler.
type Call<'a> = Box<dyn Fn(&mut Spoiler) -> (SsmlpStatus, SsmlpDiagnostics) + 'a>;

/// The words of an input of `words` words that one run spoils: all of a small input, a
/// spread sample of a large one.
fn words_to_try(words: usize) -> Vec<usize> {
    if words <= 64 {
        (0..words).collect()
    } else {
        let mut w: Vec<usize> = (0..32).collect();
        w.extend((32..words).step_by(41));
        w
    }
}

fn d() -> SsmlpDiagnostics {
    SsmlpDiagnostics::default()
}

fn shelf() -> SsmlpGrounding {
    SsmlpGrounding {
        scenario: SSMLP_GROUNDING_SHELF,
        observation: SSMLP_OBSERVED_DRAFTS,
        x1_m: 78.575 * FT,
        x2_m: 88.575 * FT,
        contact_length_m: 0.0,
        contact_breadth_m: 59.055 * FT,
        embedment_m: 0.0,
        draft_aft_m: 10.60 * FT,
        draft_fwd_m: 5.70 * FT,
        depth1_m: 0.0,
        depth2_m: 0.0,
    }
}

#[test]
fn every_input_is_refused_at_its_own_position() {
    // Unoptimised builds keep several hull and condition copies on the stack.
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(spoil_every_input)
        .unwrap()
        .join()
        .unwrap();
}

fn spoil_every_input() {
    let env = abi_env();
    let (hull, loading) = abi_barge(11);
    let g = shelf();
    let mut eq = SsmlpEquilibrium::default();
    let st = unsafe {
        ssmlp_ground_equilibrium(&*hull, &*loading, &env, &g, &mut eq, std::ptr::null_mut())
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let mut clay = unsafe { std::mem::zeroed::<SsmlpSoil>() };
    assert_eq!(
        unsafe { ssmlp_soil_preset(SSMLP_SOIL_CLAY, &mut clay, std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    let patch = SsmlpContactPatch {
        length_m: 10.0 * FT,
        breadth_m: 59.06 * FT,
        embedment_m: 1.0 * FT,
        x_m: 83.5 * FT,
        y_m: 0.0,
        z_m: -6.58 * FT,
    };
    let shape = SsmlpSectionShape {
        beam_m: 59.06 * FT,
        draft_m: 8.98 * FT,
        area_m2: 59.06 * 8.98 * FT * FT,
    };
    let mut coeffs = SsmlpSectionCoefficients::default();
    let st = unsafe {
        ssmlp_section_coefficients(
            &env,
            &shape,
            1.0,
            0,
            &mut coeffs,
            std::ptr::null_mut(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let mut cond: Box<SsmlpCondition> = Box::new(unsafe { std::mem::zeroed() });
    let st = unsafe {
        ssmlp_condition_grounded(
            &*hull,
            &*loading,
            &env,
            &eq,
            &clay,
            &mut *cond,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let mut ws: Box<SsmlpWaveWorkspace> = unsafe { common::heap_zeroed() };
    let size = std::mem::size_of::<SsmlpWaveWorkspace>();
    let st = unsafe {
        ssmlp_wave_workspace_init(
            SSMLP_ABI_VERSION_MAJOR,
            size,
            &mut *ws,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let ws = std::cell::RefCell::new(ws);
    let omegas = [0.6, 1.0];
    let headings = [std::f64::consts::PI];
    let nw = omegas.len() * headings.len();
    let grid_in = GridIn::new(&omegas, &headings);
    let grid0 = grid_in.grid();
    let mut hydro = vec![unsafe { std::mem::zeroed::<SsmlpHydrodynamics>() }; nw];
    let mut n = 0usize;
    let st = unsafe {
        ssmlp_wave_hydrodynamics(
            &*hull,
            &*cond,
            &grid0,
            &mut **ws.borrow_mut(),
            hydro.as_mut_ptr(),
            nw,
            &mut n,
            std::ptr::null(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let mut resp: Vec<SsmlpResponse> = vec![unsafe { std::mem::zeroed() }; nw];
    let st = unsafe {
        ssmlp_wave_responses(
            &*hull,
            &*cond,
            &grid0,
            hydro.as_ptr(),
            resp.as_mut_ptr(),
            nw,
            &mut n,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let (mut ls, mut lf) = (0usize, 0usize);
    let st = unsafe { ssmlp_wave_record_lengths(11, 2, 1, &mut ls, &mut lf, std::ptr::null_mut()) };
    assert_eq!(st, SsmlpStatus::Ok);
    let mut strips: Vec<SsmlpStripRecord> = vec![unsafe { std::mem::zeroed() }; ls];
    let mut forces: Vec<SsmlpStationForce> = vec![unsafe { std::mem::zeroed() }; lf];
    let mut hydro_rec = vec![unsafe { std::mem::zeroed::<SsmlpHydrodynamics>() }; nw];
    let st = unsafe {
        ssmlp_wave_hydrodynamics(
            &*hull,
            &*cond,
            &grid0,
            &mut **ws.borrow_mut(),
            hydro_rec.as_mut_ptr(),
            nw,
            &mut n,
            &SsmlpWaveRecord {
                strips: strips.as_mut_ptr(),
                n_strips: ls,
                forces: forces.as_mut_ptr(),
                n_forces: lf,
            },
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let sea = SsmlpSpectrum {
        kind: SSMLP_SPECTRUM_JONSWAP,
        reserved: 0,
        hs_m: 2.0,
        period_s: 8.0,
        gamma: 3.3,
        wind_speed_m_s: 0.0,
    };
    let grid: Vec<f64> = (1..=30).map(|i| 0.1 * f64::from(i)).collect();
    let rao: Vec<f64> = grid.iter().map(|w| 1e6 / (1.0 + w * w)).collect();
    let mat = {
        let mut m = SsmlpMat6::default();
        for (i, row) in m.m.iter_mut().enumerate() {
            row[i] = SsmlpComplex {
                re: 2.0 + i as f64,
                im: 0.1,
            };
        }
        m
    };
    let rhs = [SsmlpComplex { re: 1.0, im: -1.0 }; 6];
    let x_st: Vec<f64> = (0..11).map(|i| -27.0 + 5.4 * f64::from(i)).collect();
    let shapes = vec![shape; 11];
    let np = [2usize, 2, 2];
    let xs = [-10.0, 0.0, 10.0];
    let zs = [0.0, 5.0, 0.0, 5.0, 0.0, 5.0];
    let ys = [3.0, 3.0, 4.0, 4.0, 3.0, 3.0];

    let mut section_ws: Box<SsmlpSectionWorkspace> = unsafe { common::heap_zeroed() };
    let section_size = std::mem::size_of::<SsmlpSectionWorkspace>();
    let st = unsafe {
        ssmlp_section_workspace_init(
            SSMLP_ABI_VERSION_MAJOR,
            section_size,
            &mut *section_ws,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let section_ws = std::cell::RefCell::new(section_ws);
    let mut offsets = SsmlpSectionOffsets {
        draft_m: 2.0,
        n_points: 4,
        y_m: [0.0; SSMLP_MAX_OFFSETS],
        z_m: [0.0; SSMLP_MAX_OFFSETS],
    };
    offsets.y_m[..4].copy_from_slice(&[0.0, 4.0, 4.0, 4.0]);
    offsets.z_m[..4].copy_from_slice(&[0.0, 0.0, 2.0, 3.0]);
    // The time domain, on the 11-station barge with Lewis sections in one regular wave and the
    // smallest kernel grid (each valid call builds a model). The opaque model and simulation
    // are the library's own state, not fields: they are passed as built, never spoiled.
    let mut sim_cond = *cond;
    sim_cond.sections = SSMLP_SECTIONS_LEWIS;
    let sim_sea = SsmlpSimSea {
        kind: SSMLP_SIM_SEA_REGULAR,
        n_components: 0,
        seed: 0,
        spectrum: sea,
        amplitude_m: 0.5,
        omega_rad_s: 0.8,
    };
    let mut cuts = [0u32; SSMLP_MAX_CUTS];
    cuts[0] = 5;
    let sim_setup = SsmlpSimSetup {
        heading_rad: 1.5,
        axis_z_m: 2.7,
        friction: 0.3,
        omega_design_rad_s: 0.0,
        kernel_top_rad_s: 0.0,
        n_kernel: 8,
        n_poles: 0,
        n_cuts: 1,
        reserved: 0,
        cuts,
    };
    let build_ws =
        std::cell::RefCell::new(unsafe { common::heap_zeroed::<SsmlpSimBuildWorkspace>() });
    let build_size = std::mem::size_of::<SsmlpSimBuildWorkspace>();
    let st = unsafe {
        ssmlp_sim_build_workspace_init(
            SSMLP_ABI_VERSION_MAJOR,
            build_size,
            &mut **build_ws.borrow_mut(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let model_size = std::mem::size_of::<SsmlpSimModel>();
    let sim_size = std::mem::size_of::<SsmlpSimulation>();
    let mut model: Box<SsmlpSimModel> = unsafe { common::heap_zeroed() };
    let st = unsafe {
        ssmlp_sim_model_build(
            SSMLP_ABI_VERSION_MAJOR,
            model_size,
            &*hull,
            &*loading,
            &sim_cond,
            &sim_sea,
            &sim_setup,
            &mut **ws.borrow_mut(),
            &mut **build_ws.borrow_mut(),
            &mut *model,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let model = &*model;
    // A simulation ready to step: its count of steps is any `uint32_t` (none is invalid, so
    // it is passed as is).
    let started = || {
        let mut sim: Box<SsmlpSimulation> = unsafe { common::heap_zeroed() };
        let st = unsafe {
            ssmlp_simulation_init(
                SSMLP_ABI_VERSION_MAJOR,
                sim_size,
                model,
                0.0,
                0.2,
                1,
                &mut *sim,
                std::ptr::null_mut(),
            )
        };
        assert_eq!(st, SsmlpStatus::Ok);
        sim
    };
    let mut calls: Vec<(&str, Call)> = Vec::new();
    macro_rules! call {
        ($name:literal, |$p:ident, $d:ident| $body:expr) => {
            calls.push((
                $name,
                Box::new(|$p: &mut Spoiler| {
                    let mut $d = d();
                    let st = $body;
                    (st, $d)
                }),
            ))
        };
    }
    call!("section_coefficients", |p, dg| {
        let (e, s) = (p.s(1, &env), p.s(2, &shape));
        let mut out = SsmlpSectionCoefficients::default();
        unsafe {
            ssmlp_section_coefficients(
                &*e,
                &*s,
                p.f(3, 1.0),
                p.n(4, 0),
                &mut out,
                std::ptr::null_mut(),
                &mut dg,
            )
        }
    });
    call!("section_workspace_init", |p, dg| {
        let mut w: Box<SsmlpSectionWorkspace> = unsafe { common::heap_zeroed() };
        unsafe {
            ssmlp_section_workspace_init(
                p.u(1, SSMLP_ABI_VERSION_MAJOR),
                p.n(2, section_size),
                &mut *w,
                &mut dg,
            )
        }
    });
    call!("section_close_fit", |p, dg| {
        let (e, o) = (p.s(1, &env), p.s(2, &offsets));
        let mut out = SsmlpSectionCoefficients::default();
        unsafe {
            ssmlp_section_close_fit(
                &*e,
                &*o,
                p.f(3, 1.0),
                &mut **section_ws.borrow_mut(),
                &mut out,
                &mut dg,
            )
        }
    });
    call!("section_transfer_roll", |p, dg| {
        let c = p.s(1, &coeffs);
        let mut out = SsmlpSectionCoefficients::default();
        unsafe { ssmlp_section_transfer_roll(&*c, p.f(2, 1.0), &mut out, &mut dg) }
    });
    call!("surge_added_mass", |p, dg| {
        let mut out = 0.0;
        unsafe {
            ssmlp_surge_added_mass(
                p.f(1, 1025.0),
                p.f(2, 2000.0),
                p.f(3, 54.0),
                &mut out,
                &mut dg,
            )
        }
    });
    call!("surge_excitation", |p, dg| {
        let (e, x, s) = (p.s(1, &env), p.a(2, &x_st), p.sa(3, &shapes));
        let mut out = SsmlpComplex::default();
        unsafe {
            ssmlp_surge_excitation(
                &*e,
                x.as_ptr(),
                s.as_ptr(),
                p.n(4, 11),
                p.f(5, 0.8),
                p.f(6, 2.0),
                &mut out,
                &mut dg,
            )
        }
    });
    call!("surge_damping", |p, dg| {
        let (e, x, s) = (p.s(1, &env), p.a(2, &x_st), p.sa(3, &shapes));
        let mut out = 0.0;
        unsafe {
            ssmlp_surge_damping(
                &*e,
                x.as_ptr(),
                s.as_ptr(),
                p.n(4, 11),
                p.f(5, 0.8),
                &mut out,
                &mut dg,
            )
        }
    });
    call!("soil_preset", |p, dg| {
        let mut out = unsafe { std::mem::zeroed::<SsmlpSoil>() };
        unsafe { ssmlp_soil_preset(p.code(1, SSMLP_SOIL_SAND), &mut out, &mut dg) }
    });
    call!("soil_impedance", |p, dg| {
        let (s, pa) = (p.s(1, &clay), p.s(2, &patch));
        let mut out = SsmlpMat6::default();
        unsafe {
            ssmlp_soil_impedance(
                &*s,
                &*pa,
                p.f(3, 1.0),
                &mut out,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                &mut dg,
            )
        }
    });
    call!("lu6_solve", |p, dg| {
        let (a, b) = (p.s(1, &mat), p.s(2, &rhs));
        let mut x = [SsmlpComplex::default(); 6];
        unsafe {
            ssmlp_lu6_solve(
                &*a,
                b.as_ptr(),
                p.n(3, 1),
                x.as_mut_ptr(),
                std::ptr::null_mut(),
                &mut dg,
            )
        }
    });
    call!("hull_box", |p, dg| {
        let mut out: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
        unsafe {
            ssmlp_hull_box(
                p.f(1, 54.0),
                p.f(2, 18.0),
                p.f(3, 4.0),
                p.n(4, 11),
                &mut *out,
                &mut dg,
            )
        }
    });
    call!("hull_ship_form", |p, dg| {
        let mut out: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
        unsafe {
            ssmlp_hull_ship_form(
                p.f(1, 190.5),
                p.f(2, 29.26),
                p.f(3, 15.24),
                p.f(4, 10.36),
                p.f(5, 0.8316),
                p.f(6, 0.84),
                p.f(7, 0.995),
                p.n(8, 21),
                &mut *out,
                &mut dg,
            )
        }
    });
    call!("hull_from_arrays", |p, dg| {
        let x = p.a(1, &xs);
        let (z, y) = (p.a(4, &zs), p.a(5, &ys));
        let mut out: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
        unsafe {
            ssmlp_hull_from_arrays(
                x.as_ptr(),
                np.as_ptr(),
                p.n(3, 3),
                z.as_ptr(),
                y.as_ptr(),
                p.f(6, -10.0),
                p.f(7, 10.0),
                p.f(8, 6.0),
                &mut *out,
                &mut dg,
            )
        }
    });
    call!("hydrostatics", |p, dg| {
        let (h, e) = (p.s(1, &*hull), p.s(2, &env));
        let mut out = SsmlpHydrostatics::default();
        unsafe { ssmlp_hydrostatics(&*h, &*e, p.f(3, 2.7), p.f(4, 2.7), &mut out, &mut dg) }
    });
    call!("loading_displacement", |p, dg| {
        let (h, e, gy) = (p.s(1, &*hull), p.s(2, &env), p.a(7, &[6.3, 13.5, 13.5]));
        let mut out: Box<SsmlpLoading> = Box::new(unsafe { std::mem::zeroed() });
        unsafe {
            ssmlp_loading_displacement(
                &*h,
                &*e,
                p.f(3, 2.7),
                p.f(4, 2.7),
                1,
                p.f(6, 2.0),
                gy.as_ptr(),
                &mut *out,
                &mut dg,
            )
        }
    });
    call!("loading_uniform", |p, dg| {
        let (h, gy) = (p.s(1, &*hull), p.a(4, &[6.3, 13.5, 13.5]));
        let mut out: Box<SsmlpLoading> = Box::new(unsafe { std::mem::zeroed() });
        unsafe {
            ssmlp_loading_uniform(
                &*h,
                p.f(2, 2.0e6),
                p.f(3, 2.0),
                gy.as_ptr(),
                &mut *out,
                &mut dg,
            )
        }
    });
    call!("loading_add_item", |p, dg| {
        let (h, l) = (p.s(1, &*hull), p.s(2, &*loading));
        let mut out: Box<SsmlpLoading> = Box::new(unsafe { std::mem::zeroed() });
        unsafe {
            ssmlp_loading_add_item(
                &*h,
                &*l,
                p.f(3, 1.0e5),
                p.f(4, -5.0),
                p.f(5, 5.0),
                &mut *out,
                &mut dg,
            )
        }
    });
    call!("ground_equilibrium", |p, dg| {
        let (h, l, e, gr) = (p.s(1, &*hull), p.s(2, &*loading), p.s(3, &env), p.s(4, &g));
        let mut out = SsmlpEquilibrium::default();
        unsafe { ssmlp_ground_equilibrium(&*h, &*l, &*e, &*gr, &mut out, &mut dg) }
    });
    call!("lost_buoyancy", |p, dg| {
        let (h, l, e) = (p.s(1, &*hull), p.s(2, &*loading), p.s(3, &env));
        let (mut r, mut x) = (0.0, 0.0);
        unsafe {
            ssmlp_lost_buoyancy(
                &*h,
                &*l,
                &*e,
                p.f(4, 10.6 * FT),
                p.f(5, 5.7 * FT),
                &mut r,
                &mut x,
                &mut dg,
            )
        }
    });
    call!("still_water_loads", |p, dg| {
        let (h, l, e, q) = (p.s(1, &*hull), p.s(2, &*loading), p.s(3, &env), p.s(4, &eq));
        let (mut v, mut m) = ([0.0; 64], [0.0; 64]);
        let mut len = 0;
        unsafe {
            ssmlp_still_water_loads(
                &*h,
                &*l,
                &*e,
                &*q,
                v.as_mut_ptr(),
                m.as_mut_ptr(),
                p.n(7, 64),
                &mut len,
                std::ptr::null_mut(),
                &mut dg,
            )
        }
    });
    call!("rule_bending", |p, dg| {
        let mut out = SsmlpRuleBending::default();
        unsafe { ssmlp_rule_bending(p.f(1, 120.0), p.f(2, 18.0), p.f(3, 0.7), &mut out, &mut dg) }
    });
    call!("paik_pedersen", |p, dg| {
        let (h, e) = (p.s(1, &*hull), p.s(2, &env));
        let mut m = [0.0; 64];
        let mut len = 0;
        unsafe {
            ssmlp_paik_pedersen(
                &*h,
                &*e,
                p.f(3, 2.7),
                p.f(4, 2.7),
                p.f(5, 20.0),
                p.f(6, 0.1),
                m.as_mut_ptr(),
                p.n(8, 64),
                &mut len,
                std::ptr::null_mut(),
                &mut dg,
            )
        }
    });
    call!("tide_reaction", |p, dg| {
        let (h, l, e, gr) = (p.s(1, &*hull), p.s(2, &*loading), p.s(3, &env), p.s(4, &g));
        let rise = p.a(5, &[0.0, 0.3]);
        let mut r = [0.0; 2];
        unsafe {
            ssmlp_tide_reaction(
                &*h,
                &*l,
                &*e,
                &*gr,
                rise.as_ptr(),
                p.n(6, 2),
                r.as_mut_ptr(),
                std::ptr::null_mut(),
                &mut dg,
            )
        }
    });
    call!("lightering_change", |p, dg| {
        let (h, l, e, gr) = (p.s(1, &*hull), p.s(2, &*loading), p.s(3, &env), p.s(4, &g));
        let mut dr = 0.0;
        unsafe {
            ssmlp_lightering_change(
                &*h,
                &*l,
                &*e,
                &*gr,
                p.f(5, 1.0e5),
                p.f(6, 0.0),
                &mut dr,
                std::ptr::null_mut(),
                &mut dg,
            )
        }
    });
    call!("stability_aground", |p, dg| {
        let q = p.s(1, &eq);
        let mut out = SsmlpStabilityAground::default();
        unsafe { ssmlp_stability_aground(&*q, p.f(2, 6.58 * FT), &mut out, &mut dg) }
    });
    call!("freeing_force", |p, dg| {
        let mut out = SsmlpFreeingForce::default();
        unsafe {
            ssmlp_freeing_force(
                p.f(1, 1.0e6),
                p.code(2, SSMLP_BOTTOM_SAND),
                p.f(3, 0.0),
                p.f(4, 0.0),
                p.f(5, 0.0),
                p.f(6, 10.0),
                &mut out,
                &mut dg,
            )
        }
    });
    call!("hull_section", |p, dg| {
        let h = p.s(1, &*hull);
        let mut out = SsmlpSectionShape {
            beam_m: 0.0,
            draft_m: 0.0,
            area_m2: 0.0,
        };
        unsafe { ssmlp_hull_section(&*h, p.n(2, 3), p.f(3, 2.7), &mut out, &mut dg) }
    });
    call!("free_floating", |p, dg| {
        let (h, l, e) = (p.s(1, &*hull), p.s(2, &*loading), p.s(3, &env));
        let (mut a, mut f) = (0.0, 0.0);
        unsafe { ssmlp_free_floating(&*h, &*l, &*e, &mut a, &mut f, &mut dg) }
    });
    call!("condition_floating", |p, dg| {
        let (h, l, e) = (p.s(1, &*hull), p.s(2, &*loading), p.s(3, &env));
        let mut out: Box<SsmlpCondition> = Box::new(unsafe { std::mem::zeroed() });
        unsafe {
            ssmlp_condition_floating(
                &*h,
                &*l,
                &*e,
                p.f(4, 8.98 * FT),
                p.f(5, 8.98 * FT),
                &mut *out,
                &mut dg,
            )
        }
    });
    call!("condition_grounded", |p, dg| {
        let (h, l, e, q, s) = (
            p.s(1, &*hull),
            p.s(2, &*loading),
            p.s(3, &env),
            p.s(4, &eq),
            p.s(5, &clay),
        );
        let mut out: Box<SsmlpCondition> = Box::new(unsafe { std::mem::zeroed() });
        unsafe { ssmlp_condition_grounded(&*h, &*l, &*e, &*q, &*s, &mut *out, &mut dg) }
    });
    call!("wave_record_lengths", |p, dg| {
        let (mut a, mut b) = (0, 0);
        unsafe {
            ssmlp_wave_record_lengths(p.n(1, 11), p.n(2, 2), p.n(3, 1), &mut a, &mut b, &mut dg)
        }
    });
    call!("wave_hydrodynamics", |p, dg| {
        let (h, c) = (p.s(1, &*hull), p.s(2, &*cond));
        let g = p.grid(3, &omegas, &headings);
        let mut out = vec![unsafe { std::mem::zeroed::<SsmlpHydrodynamics>() }; nw];
        let mut len = 0;
        unsafe {
            ssmlp_wave_hydrodynamics(
                &*h,
                &*c,
                &g.grid(),
                &mut **ws.borrow_mut(),
                out.as_mut_ptr(),
                p.n(6, nw),
                &mut len,
                std::ptr::null(),
                &mut dg,
            )
        }
    });
    call!("wave_workspace_init", |p, dg| {
        let mut w: Box<SsmlpWaveWorkspace> = unsafe { common::heap_zeroed() };
        unsafe {
            ssmlp_wave_workspace_init(
                p.u(1, SSMLP_ABI_VERSION_MAJOR),
                p.n(2, size),
                &mut *w,
                &mut dg,
            )
        }
    });
    call!("wave_hydrodynamics recorded", |p, dg| {
        let (h, c) = (p.s(1, &*hull), p.s(2, &*cond));
        let g = p.grid(3, &omegas, &headings);
        let mut out = vec![unsafe { std::mem::zeroed::<SsmlpHydrodynamics>() }; nw];
        let mut rec = p.record_out(8, ls, lf);
        let mut len = 0;
        unsafe {
            ssmlp_wave_hydrodynamics(
                &*h,
                &*c,
                &g.grid(),
                &mut **ws.borrow_mut(),
                out.as_mut_ptr(),
                p.n(6, nw),
                &mut len,
                &rec.record(),
                &mut dg,
            )
        }
    });
    call!("wave_responses", |p, dg| {
        let (h, c) = (p.s(1, &*hull), p.s(2, &*cond));
        let g = p.grid(3, &omegas, &headings);
        let hy = p.sa(4, &hydro);
        let mut out: Vec<SsmlpResponse> = vec![unsafe { std::mem::zeroed() }; nw];
        let mut len = 0;
        unsafe {
            ssmlp_wave_responses(
                &*h,
                &*c,
                &g.grid(),
                hy.as_ptr(),
                out.as_mut_ptr(),
                p.n(6, nw),
                &mut len,
                &mut dg,
            )
        }
    });
    call!("wave_motion_at", |p, dg| {
        let (h, c, r) = (p.s(1, &*hull), p.s(2, &*cond), p.s(3, &resp[0]));
        let mut out = [SsmlpComplex::default(); 6];
        unsafe {
            ssmlp_wave_motion_at(
                &*h,
                &*c,
                &*r,
                p.f(4, 0.0),
                p.f(5, 0.0),
                p.f(6, 2.0),
                out.as_mut_ptr(),
                &mut dg,
            )
        }
    });
    call!("wave_loads", |p, dg| {
        let (h, l, c) = (p.s(1, &*hull), p.s(2, &*loading), p.s(3, &*cond));
        let g = GridIn::new(&omegas, &headings);
        let mut sw = p.sweep(4, g, &hydro, &resp, None);
        let mut out: Vec<SsmlpSectionalLoads> = vec![unsafe { std::mem::zeroed() }; nw];
        let mut len = 0;
        unsafe {
            ssmlp_wave_loads(
                &*h,
                &*l,
                &*c,
                &sw.sweep(),
                p.f(5, 2.7),
                &mut **ws.borrow_mut(),
                out.as_mut_ptr(),
                p.n(8, nw),
                &mut len,
                &mut dg,
            )
        }
    });
    call!("wave_loads recorded", |p, dg| {
        let (h, l, c) = (p.s(1, &*hull), p.s(2, &*loading), p.s(3, &*cond));
        let g = GridIn::new(&omegas, &headings);
        let mut sw = p.sweep(4, g, &hydro_rec, &resp, Some((&strips, &forces)));
        let mut out: Vec<SsmlpSectionalLoads> = vec![unsafe { std::mem::zeroed() }; nw];
        let mut len = 0;
        unsafe {
            ssmlp_wave_loads(
                &*h,
                &*l,
                &*c,
                &sw.sweep(),
                p.f(5, 2.7),
                std::ptr::null_mut(),
                out.as_mut_ptr(),
                p.n(8, nw),
                &mut len,
                &mut dg,
            )
        }
    });
    call!("spectrum_density", |p, dg| {
        let s = p.s(1, &sea);
        let mut out = 0.0;
        unsafe {
            ssmlp_spectrum_density(
                &*s,
                std::ptr::null(),
                std::ptr::null(),
                0,
                p.f(5, 0.8),
                p.f(6, 9.81),
                &mut out,
                &mut dg,
            )
        }
    });
    call!("response_statistics", |p, dg| {
        let (om, ra, s) = (p.a(1, &grid), p.a(2, &rao), p.s(4, &sea));
        let mut out = SsmlpStatistics::default();
        unsafe {
            ssmlp_response_statistics(
                om.as_ptr(),
                ra.as_ptr(),
                p.n(3, grid.len()),
                &*s,
                std::ptr::null(),
                std::ptr::null(),
                0,
                p.f(8, 9.81),
                p.f(9, 10800.0),
                &mut out,
                &mut dg,
            )
        }
    });
    call!("hs_at_design", |p, dg| {
        let (om, ra, s) = (p.a(1, &grid), p.a(2, &rao), p.s(4, &sea));
        let (mut hs, mut found) = (0.0, 0u32);
        unsafe {
            ssmlp_hs_at_design(
                om.as_ptr(),
                ra.as_ptr(),
                p.n(3, grid.len()),
                &*s,
                p.f(5, 9.81),
                p.f(6, 10800.0),
                p.code(7, SSMLP_STATISTIC_MOST_PROBABLE_MAX),
                p.f(8, 1.0e6),
                p.f(9, 5.0e6),
                p.f(10, 20.0),
                &mut hs,
                &mut found,
                &mut dg,
            )
        }
    });

    // The time domain's cases (set up above).
    call!("sim_build_workspace_init", |p, dg| {
        let mut w: Box<SsmlpSimBuildWorkspace> = unsafe { common::heap_zeroed() };
        unsafe {
            ssmlp_sim_build_workspace_init(
                p.u(1, SSMLP_ABI_VERSION_MAJOR),
                p.n(2, build_size),
                &mut *w,
                &mut dg,
            )
        }
    });
    call!("sim_model_build", |p, dg| {
        let (h, l, c) = (p.s(3, &*hull), p.s(4, &*loading), p.s(5, &sim_cond));
        let (sea, setup) = (p.s(6, &sim_sea), p.s(7, &sim_setup));
        let mut m: Box<SsmlpSimModel> = unsafe { common::heap_zeroed() };
        unsafe {
            ssmlp_sim_model_build(
                p.u(1, SSMLP_ABI_VERSION_MAJOR),
                p.n(2, model_size),
                &*h,
                &*l,
                &*c,
                &*sea,
                &*setup,
                &mut **ws.borrow_mut(),
                &mut **build_ws.borrow_mut(),
                &mut *m,
                &mut dg,
            )
        }
    });
    call!("sim_model_info", |p, dg| {
        let mut out = SsmlpSimModelInfo::default();
        unsafe { ssmlp_sim_model_info(model, p.f(2, 600.0), &mut out, &mut dg) }
    });
    call!("simulation_init", |p, dg| {
        let mut sim: Box<SsmlpSimulation> = unsafe { common::heap_zeroed() };
        unsafe {
            ssmlp_simulation_init(
                p.u(1, SSMLP_ABI_VERSION_MAJOR),
                p.n(2, sim_size),
                model,
                p.f(4, 0.0),
                p.f(5, 1.0),
                p.u(6, 1),
                &mut *sim,
                &mut dg,
            )
        }
    });
    call!("simulation_step", |_p, dg| {
        let mut sim = started();
        let mut sample = SsmlpSimSample::default();
        unsafe { ssmlp_simulation_step(model, &mut *sim, 50, &mut sample, &mut dg) }
    });
    call!("simulation_results", |_p, dg| {
        let mut sim = started();
        let mut out = SsmlpSimResults::default();
        unsafe { ssmlp_simulation_results(model, &mut *sim, &mut out, &mut dg) }
    });

    // Every status-returning prototype of the header is here, except the one without inputs.
    let header = std::fs::read_to_string(common::root().join("include/ssmlp.h")).unwrap();
    let names: Vec<&str> = calls.iter().map(|(n, _)| *n).collect();
    for line in header
        .lines()
        .filter_map(|l| l.strip_prefix("SsmlpStatus ssmlp_"))
    {
        let name = line.split('(').next().unwrap();
        assert!(
            names.contains(&name) || name == "environment_default",
            "ssmlp_{name} has no case here"
        );
    }
    let mut problems = Vec::new();
    let mut pairs = 0;
    let mut refused = 0;
    for (name, call) in &calls {
        let mut p = Spoiler {
            target: Target::None,
            seen: Seen::default(),
        };
        let (st, _) = call(&mut p);
        assert_eq!(st, SsmlpStatus::Ok, "{name}: the valid call");
        for (&position, &(words, scalar)) in &p.seen.inputs {
            let mut refused_here = 0;
            let tries = words_to_try(words);
            for &word in &tries {
                let mut q = Spoiler {
                    target: Target::At { position, word },
                    seen: Seen::default(),
                };
                let (st, dg) = call(&mut q);
                pairs += 1;
                let code = st as i32;
                if code < 0 {
                    refused_here += 1;
                    if dg.arg_index != position {
                        problems.push(format!(
                            "{name}: input {position} word {word}: {st:?} names argument {}",
                            dg.arg_index
                        ));
                    }
                } else if code > 0 {
                    problems.push(format!(
                        "{name}: input {position} word {word}: positive {st:?}"
                    ));
                } else if scalar {
                    problems.push(format!("{name}: input {position} spoiled but accepted"));
                }
            }
            if refused_here == 0 {
                problems.push(format!(
                    "{name}: no spoiled word of input {position} is refused"
                ));
            }
            refused += refused_here;
        }
    }
    eprintln!(
        "{} functions, {pairs} spoiled inputs, {refused} refused",
        calls.len()
    );
    assert!(
        problems.is_empty(),
        "{} problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
}
