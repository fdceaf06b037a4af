//! `ssmlp`: the command-line program. For now it runs the built-in case of the paper: the
//! box barge grounded at the bow on a 10 ft × 59.06 ft shelf, and prints the soil impedance
//! of its contact patch for each Table 1 soil and embedment 0–6 ft, in the paper's units
//! (kip, ft, rad) — the first stage of the stranded-ship analysis.

use ssmlp_core::conventions::Vec3;
use ssmlp_core::soil::{self, foundation, ContactPatch, Soil, SoilKind};
use ssmlp_core::units::{ft_to_m, FOOT_M, KIP_N};

const KIP_PER_FT: f64 = KIP_N / FOOT_M;
const KIP_FT: f64 = KIP_N * FOOT_M;

fn main() {
    println!(
        "ssmlp {} — paper box barge, bow on a shelf",
        env!("CARGO_PKG_VERSION")
    );
    println!("contact patch 10.0 ft along x 59.06 ft across; static stiffness and dashpots");
    println!("at the centre of the contact base (ship axes), and pitch K55 at the centre of");
    println!("gravity (83.5 ft aft of the patch, KG = 6.58 ft assumed: the paper gives none).");
    println!();
    println!(
        "{:<10} {:>4} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9} {:>9} {:>11}",
        "soil",
        "E ft",
        "K11 kip/ft",
        "K22 kip/ft",
        "K33 kip/ft",
        "K44 k·ft",
        "K55 k·ft",
        "K66 k·ft",
        "C33 k·s/ft",
        "a0 @2r/s",
        "K55 cog"
    );
    for kind in SoilKind::ALL {
        for e_ft in [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0] {
            let patch = ContactPatch {
                length_m: ft_to_m(10.0),
                breadth_m: ft_to_m(59.06),
                embedment_m: ft_to_m(e_ft),
                position: Vec3::new(ft_to_m(83.5), 0.0, -ft_to_m(6.58)),
            };
            let soil = Soil::preset(kind);
            let (k, kw) = match (
                soil::impedance(&soil, &patch, 0.0),
                soil::impedance(&soil, &patch, 2.0),
            ) {
                (Ok(k), Ok(kw)) => (k, kw),
                (Err(e), _) | (_, Err(e)) => {
                    eprintln!("error: {e:?}");
                    std::process::exit(2);
                }
            };
            let b = k.at_base;
            println!(
                "{:<10} {:>4.0} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>9.1} {:>9.4} {:>11.4e}",
                format!("{kind:?}"),
                e_ft,
                b[0][0].re / KIP_PER_FT,
                b[1][1].re / KIP_PER_FT,
                b[2][2].re / KIP_PER_FT,
                b[3][3].re / KIP_FT,
                b[4][4].re / KIP_FT,
                b[5][5].re / KIP_FT,
                k.foundation.dashpot[foundation::Z] / KIP_PER_FT,
                kw.foundation.a0,
                k.about_reference[4][4].re / KIP_FT,
            );
        }
    }
    println!();
    println!("flags: L/B = 5.9 is beyond the fitted aspect ratios (extrapolated); ψ capped at 2.5 for clay and sand.");
}
