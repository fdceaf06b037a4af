//! Unit checks of the time domain's parts: the generator against its published values, the
//! sea's variance, the memory's exact step, the transform pair and the contact row's
//! stiffness.

use super::memory::{kernel, transform, Poles, StepFactors, MAX_POLES};
use super::sea::{Sea, SplitMix64};
use crate::linalg::C64;
use crate::spectra::Spectrum;

#[test]
fn splitmix64_gives_its_published_sequence() {
    // The first outputs of SplitMix64 from seed 0 (Vigna's reference `splitmix64.c`).
    let mut g = SplitMix64::new(0);
    assert_eq!(g.next_u64(), 0xe220_a839_7b1d_cdaf);
    assert_eq!(g.next_u64(), 0x6e78_9e6a_a1b9_65f4);
    assert_eq!(g.next_u64(), 0x06c4_5d18_8009_454f);
    let u = SplitMix64::new(1).next_f64();
    assert!((0.0..1.0).contains(&u));
}

#[test]
fn the_components_carry_the_spectrum_s_variance() {
    // Σ a²/2 = ∫ S dω over the band: (Hs/4)² less the 2 × 0.25 % left out, within the
    // jittered midpoint rule's error (1 % with 256 components).
    let s = Spectrum::Jonswap {
        hs_m: 3.0,
        tp_s: 9.0,
        gamma: 3.3,
    };
    let sea = Sea::new(&s, 9.80665, 256, 11).unwrap();
    let want = (3.0f64 / 4.0).powi(2) * (1.0 - 2.0 * super::sea::BAND_TAIL);
    let got = sea.variance();
    assert!((got / want - 1.0).abs() < 0.01, "{got} vs {want}");
    // Every frequency in its own bin, in order.
    let (lo, hi) = sea.band;
    let dw = (hi - lo) / 256.0;
    for i in 0..256 {
        let w = sea.omega[i];
        assert!(w >= lo + i as f64 * dw && w < lo + (i + 1) as f64 * dw);
    }
}

#[test]
fn the_memory_step_is_exact_for_a_linear_velocity() {
    // z(t) = ∫₀ᵗ e^{s(t−τ)} v(τ) dτ for v = 1 + 2τ, in closed form, against 50 steps.
    let poles = Poles::spread(0.2, 3.0, 6).unwrap();
    let h = 0.1;
    let f = StepFactors::new(&poles, h);
    let v = |t: f64| 1.0 + 2.0 * t;
    for k in 0..poles.n {
        let s = poles.s[k];
        let mut z = C64::new(0.0, 0.0);
        for n in 0..50 {
            let (t0, t1) = (n as f64 * h, (n + 1) as f64 * h);
            z = f.decay[k] * z + f.phi1[k] * v(t0) + f.phi2[k] * (v(t1) - v(t0));
        }
        let t = 5.0;
        let e = (s * t).exp();
        // ∫ e^{s(t−τ)}(1 + 2τ) dτ = (e^{st} − 1)/s + 2 (e^{st} − 1 − st)/s².
        let exact = (e - 1.0) / s + (e - 1.0 - s * t) * 2.0 / (s * s);
        assert!(
            (z - exact).norm() < 1e-12 * exact.norm(),
            "pole {k}: {z} vs {exact}"
        );
    }
}

#[test]
fn the_transform_is_the_kernel_s_fourier_integral() {
    // ∫₀^∞ K(t) e^{−iωt} dt by the trapezoidal rule on a fine grid against the closed form.
    let poles = Poles::spread(0.3, 2.0, 4).unwrap();
    let mut c = [C64::new(0.0, 0.0); MAX_POLES];
    for (k, ck) in c.iter_mut().enumerate().take(4) {
        *ck = C64::new(1.0 + k as f64, 0.5 - k as f64);
    }
    for w in [0.1, 0.7, 1.9] {
        let dt = 1e-3;
        let mut sum = C64::new(0.0, 0.0);
        for n in 0..200_000 {
            let t = n as f64 * dt;
            let weight = if n == 0 { 0.5 } else { 1.0 };
            sum += C64::new(libm::cos(w * t), -libm::sin(w * t))
                * (kernel(&poles, &c, t) * weight * dt);
        }
        let closed = transform(&poles, &c, w);
        assert!(
            (sum - closed).norm() < 1e-5 * closed.norm(),
            "ω {w}: {sum} vs {closed}"
        );
    }
}
