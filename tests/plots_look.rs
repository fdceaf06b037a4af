//! A look at the plots: each SVG of the built-in barge run is rendered to PNG
//! by `rsvg-convert` (Debian's librsvg2-bin, installed by `.ci/run`) and the pixels are
//! checked for what the plot should show: the dashed red design line across the chart, every
//! heading's curve, the curves crossing the design line where the report says the design
//! value is reached, the heave resonance of beam seas where the RAO table puts it, the
//! reaction and the freeing force falling to zero at the refloat level, the ship trimmed by
//! the stern on a soil patch at the bow, the loads beyond their allowables along the length,
//! and the ground force crossing its lift-off line.

mod common;

use std::path::Path;
use std::process::Command;

use plotters::style::RGBColor;
use ssmlp::case::Case;
use ssmlp::plots::{COLOURS, CONTACT, CONTACT_SHADE, DESIGN, SIZE, WATER};

struct Image {
    w: usize,
    h: usize,
    rgb: Vec<[u8; 3]>,
}

impl Image {
    /// Pixels within 40 (sum of channel differences) of `c`: antialiased edges are left out,
    /// the 2 px core of a line is kept.
    fn matches(&self, c: RGBColor) -> Vec<(usize, usize)> {
        let mut v = Vec::new();
        for y in 0..self.h {
            for x in 0..self.w {
                let p = self.rgb[y * self.w + x];
                let d = (p[0] as i32 - c.0 as i32).abs()
                    + (p[1] as i32 - c.1 as i32).abs()
                    + (p[2] as i32 - c.2 as i32).abs();
                if d < 40 {
                    v.push((x, y));
                }
            }
        }
        v
    }

    /// Rows where more than `fraction` of the width is colour `c`: horizontal lines.
    fn rows_of(&self, c: RGBColor, fraction: f64) -> Vec<usize> {
        let m = self.matches(c);
        let mut count = vec![0usize; self.h];
        for (_, y) in m {
            count[y] += 1;
        }
        (0..self.h)
            .filter(|&y| count[y] as f64 > fraction * self.w as f64)
            .collect()
    }
}

fn render(dir: &Path, name: &str, svg: &str) -> Image {
    let s = dir.join(name);
    let p = dir.join(name.replace(".svg", ".png"));
    std::fs::write(&s, svg).unwrap();
    let out = Command::new("rsvg-convert")
        .arg("-o")
        .arg(&p)
        .arg(&s)
        .output()
        .expect("rsvg-convert (Debian package librsvg2-bin) is needed to look at the plots");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let dec = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&p).unwrap()));
    let mut reader = dec.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let ch = match info.color_type {
        png::ColorType::Rgba => 4,
        png::ColorType::Rgb => 3,
        c => panic!("unexpected PNG colour type {c:?}"),
    };
    let (w, h) = (info.width as usize, info.height as usize);
    let rgb = buf[..info.buffer_size()]
        .chunks(ch)
        .map(|p| {
            // Over white where transparent.
            let a = if ch == 4 { p[3] as u32 } else { 255 };
            let mix = |v: u8| ((v as u32 * a + 255 * (255 - a)) / 255) as u8;
            [mix(p[0]), mix(p[1]), mix(p[2])]
        })
        .collect();
    Image { w, h, rgb }
}

#[test]
fn the_plots_show_what_they_should() {
    if !common::have_tool("rsvg-convert", "the look of the plots") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("ssmlp-look-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let case = Case::built_in().unwrap();
    let r = ssmlp::analysis::run(&case).unwrap();
    let plots = ssmlp::plots::plots(&case, &r).unwrap();
    let get = |n: &str| &plots.iter().find(|p| p.0 == n).unwrap().1;

    // BM against Hs: one dashed red design line across most of the chart …
    let img = render(&dir, "bm_vs_hs.svg", get("bm_vs_hs.svg"));
    assert_eq!((img.w, img.h), (SIZE.0 as usize, SIZE.1 as usize));
    let rows = img.rows_of(DESIGN, 0.4);
    assert!(!rows.is_empty(), "no design line");
    assert!(
        rows.iter().max().unwrap() - rows.iter().min().unwrap() <= 3,
        "{rows:?}"
    );
    let yd = rows[0];
    // … and every heading's curve on both sides of it: the design value is reached below
    // the table's largest Hs at every heading (report section 9).
    assert!(r
        .crossing
        .iter()
        .all(|c| c.is_some_and(|(_, hs)| hs < ssmlp_core::units::ft_to_m(7.0))));
    for ih in 0..case.waves.grid.headings.len() {
        let px = img.matches(COLOURS[ih]);
        assert!(px.len() > 200, "heading {ih}: curve missing");
        // Sagging totals grow downwards: small Hs above the line, large Hs below.
        assert!(
            px.iter().any(|p| p.1 + 5 < yd),
            "heading {ih}: nothing above the design line"
        );
        assert!(
            px.iter().any(|p| p.1 > yd + 5),
            "heading {ih}: nothing below the design line"
        );
    }

    // BM distribution of the worst case (90°, 5 ft): two design lines, the maximum curve
    // (colour 1) beyond both of them, the significant one (colour 0) within them near the ends;
    // the contact shaded at the bow.
    let img = render(&dir, "bm_distribution.svg", get("bm_distribution.svg"));
    let shade = img.matches(CONTACT_SHADE);
    // The band at the bow (the rest: the legend's swatch, antialiased orange edges).
    let at_bow = shade.iter().filter(|p| p.0 > img.w * 4 / 5).count();
    assert!(
        shade.len() > 500 && at_bow * 10 > shade.len() * 9,
        "{} shaded, {at_bow} at the bow",
        shade.len()
    );
    let rows = img.rows_of(DESIGN, 0.4);
    let (top, bottom) = (*rows.iter().min().unwrap(), *rows.iter().max().unwrap());
    assert!(bottom > top + 100, "two design lines apart: {rows:?}");
    let max = img.matches(COLOURS[1]);
    assert!(max.iter().any(|p| p.1 + 5 < top) && max.iter().any(|p| p.1 > bottom + 5));
    // Both ends of the ship: the moments vanish there, so the curves meet between the lines.
    let sig = img.matches(COLOURS[0]);
    assert!(sig.iter().any(|p| p.1 > top && p.1 < bottom));

    // RAOs: all four headings; the beam-seas heave peak where the RAO table puts it.
    let img = render(&dir, "raos.svg", get("raos.svg"));
    for ih in 0..case.waves.grid.headings.len() {
        assert!(img.matches(COLOURS[ih]).len() > 300, "heading {ih} missing");
    }
    let beam = img.matches(COLOURS[3]);
    let heave_panel: Vec<_> = beam.iter().filter(|p| p.1 < img.h / 3).collect();
    let &&(x_top, _) = heave_panel.iter().min_by_key(|p| p.1).unwrap();
    let peak = r.peaks[3][2].omega; // 1.64 rad/s in clay
    let (w0, w1) = (
        case.waves.grid.omegas[0],
        *case.waves.grid.omegas.last().unwrap(),
    );
    // The chart spans the plot area from about x = 70 px to the right margin: within 8 %.
    let frac = x_top as f64 / img.w as f64;
    let expect = (70.0 + (peak - w0) / (w1 - w0) * (img.w as f64 - 80.0)) / img.w as f64;
    assert!(
        (frac - expect).abs() < 0.08,
        "heave peak drawn at {frac:.3}, expected {expect:.3}"
    );

    // R against the tide: it falls as the water rises.
    let img = render(&dir, "r_vs_tide.svg", get("r_vs_tide.svg"));
    let c = img.matches(COLOURS[0]);
    let xs: Vec<usize> = c.iter().map(|p| p.0).collect();
    let (x0, x1) = (*xs.iter().min().unwrap(), *xs.iter().max().unwrap());
    let mean_y = |lo: usize, hi: usize| {
        let v: Vec<f64> = c
            .iter()
            .filter(|p| p.0 >= lo && p.0 <= hi)
            .map(|p| p.1 as f64)
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    let band = (x1 - x0) / 10;
    assert!(
        mean_y(x0, x0 + band) + 50.0 < mean_y(x1 - band, x1),
        "the reaction does not fall with the tide"
    );
    // The refloat level (+3.28 ft) lies within the −1 … +3.5 ft table: its dashed line is
    // drawn (and would not be for a level beyond the table).
    let refloat = r.statics.refloat_m.unwrap();
    let top = case.salvage.tides_m.last().copied().unwrap();
    let drawn = img.matches(COLOURS[2]).len() > 100;
    assert!(refloat <= top, "refloat {refloat} m, table to {top} m");
    assert!(drawn, "no refloat line");
    // … and the freeing force (colour 1) below the reaction, both reaching zero at the refloat
    // line (the lowest point of the reaction curve is at that line, within 6 px), and the
    // bollard pull's level line (colour 3) across the chart.
    let refloat_x =
        img.matches(COLOURS[2]).iter().map(|p| p.0).sum::<usize>() / img.matches(COLOURS[2]).len();
    // The afloat levels' dots sit on the zero line; the curve gets there at the refloat line.
    let zero_y = c.iter().map(|p| p.1).max().unwrap();
    // (Both curves meet there, the freeing force drawn over the reaction.)
    let free = img.matches(COLOURS[1]);
    let at_refloat = c
        .iter()
        .chain(&free)
        .filter(|p| p.0.abs_diff(refloat_x) <= 6)
        .map(|p| p.1)
        .max()
        .unwrap_or(0);
    // 6 px: the dots' radius and the line's width.
    assert!(
        at_refloat + 6 >= zero_y,
        "at the refloat line ({refloat_x} px) R is drawn down to y {at_refloat} px, zero is at {zero_y} px"
    );
    let before = c
        .iter()
        .filter(|p| p.0 + 12 < refloat_x)
        .map(|p| p.1)
        .max()
        .unwrap_or(0);
    assert!(
        before + 4 < zero_y,
        "R reaches zero before the refloat level"
    );
    assert!(free.len() > 200, "no freeing-force curve");
    assert!(
        !img.rows_of(COLOURS[3], 0.4).is_empty(),
        "no bollard-pull line"
    );

    // The ship as she lies: the waterline falls forward (trimmed by the stern, 10.6 ft aft
    // and 5.7 ft forward), and the soil patch is at the bow.
    let img = render(&dir, "hull.svg", get("hull.svg"));
    let profile_w = img.w * 2 / 3;
    let water: Vec<_> = img
        .matches(WATER)
        .into_iter()
        .filter(|p| p.0 < profile_w && p.1 < img.h / 2)
        .collect();
    let y_at = |lo: usize, hi: usize| {
        let v: Vec<usize> = water
            .iter()
            .filter(|p| p.0 >= lo && p.0 < hi)
            .map(|p| p.1)
            .collect();
        v.iter().sum::<usize>() as f64 / v.len().max(1) as f64
    };
    assert!(
        y_at(80, 140) + 20.0 < y_at(profile_w - 120, profile_w - 60),
        "the waterline does not fall towards the bow"
    );
    let soil = img.matches(CONTACT);
    assert!(soil.len() > 100, "no soil patch");
    // (The rest is the legend's swatch.)
    let at_bow = soil.iter().filter(|p| p.0 > profile_w * 3 / 4).count();
    assert!(
        at_bow * 10 > soil.len() * 8,
        "the soil patch is not at the bow"
    );

    // Strength along the length: the allowables (dashed red) in both panels, the contact
    // shaded at the bow, and the envelope (colour 1) beyond the allowables, as the report's
    // "break?" says (1942 % of the allowable near the bow).
    let img = render(&dir, "strength.svg", get("strength.svg"));
    let red = img.matches(DESIGN);
    let env = img.matches(COLOURS[1]);
    for (half, lo, hi) in [("moment", 0, img.h / 2), ("shear", img.h / 2, img.h)] {
        let r_top = red
            .iter()
            .filter(|p| p.1 >= lo && p.1 < hi)
            .map(|p| p.1)
            .min();
        let e_top = env
            .iter()
            .filter(|p| p.1 >= lo && p.1 < hi)
            .map(|p| p.1)
            .min();
        let (Some(r_top), Some(e_top)) = (r_top, e_top) else {
            panic!("{half}: no allowable or no envelope");
        };
        assert!(
            e_top + 10 < r_top,
            "{half}: the envelope stays within the allowables"
        );
        assert!(
            img.matches(CONTACT_SHADE)
                .iter()
                .any(|p| p.1 >= lo && p.1 < hi && p.0 > img.w * 9 / 10),
            "{half}: no contact band at the bow"
        );
    }
    assert!(r
        .seas
        .iter()
        .any(|s| s.checks[0].is_some_and(|c| c.ratio > 1.0)));

    // The dynamic ground force against Hs: the lift-off line, and every heading's curve on
    // both sides of it (each lifts off below the table's largest Hs, as the report says).
    let img = render(&dir, "ground_vs_hs.svg", get("ground_vs_hs.svg"));
    let rows = img.rows_of(DESIGN, 0.4);
    assert!(!rows.is_empty(), "no lift-off line");
    let yl = rows[0];
    for ih in 0..case.waves.grid.headings.len() {
        let hs = r.lift_off_hs[ih][0].expect("lifts off");
        assert!(hs < ssmlp_core::units::ft_to_m(7.0), "heading {ih}: {hs} m");
        let px = img.matches(COLOURS[ih]);
        assert!(
            px.iter().any(|p| p.1 + 5 < yl) && px.iter().any(|p| p.1 > yl + 5),
            "heading {ih}"
        );
    }

    // The ground-reaction RAOs: every heading in each of the three panels.
    let img = render(&dir, "ground_raos.svg", get("ground_raos.svg"));
    for ih in 0..case.waves.grid.headings.len() {
        let px = img.matches(COLOURS[ih]);
        // Following seas (0°) push nothing across: its Fy is a line on the axis.
        assert!(
            px.iter().filter(|p| p.1 > img.h * 2 / 3).count() > 100,
            "heading {ih}: Fz"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The tanker on its bow pinnacle (coarse grid): the RAO plot has five panels, sway and yaw
/// added, with the beam sea's curve in each; the sweep's summary has a panel per heading at
/// each tide, the afloat tide's drawn as a dotted black level, and the conditions that lift
/// off ringed.
#[test]
fn a_pinnacle_case_adds_sway_and_yaw_and_its_sweep_covers_every_tide() {
    if !common::have_tool("rsvg-convert", "the look of the plots") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("ssmlp-look-pin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let toml = std::fs::read_to_string(root.join("cases/tanker.toml"))
        .unwrap()
        .replace("omega_step = 0.02", "omega_step = 0.1")
        .replace("omega_count = 146", "omega_count = 30")
        .replace("tides = [0, 1.0]", "tides = [0, 1.5]");
    let case = Case::from_str(&toml, "tanker.toml", root).unwrap();
    let r = ssmlp::analysis::run(&case).unwrap();
    let (_, svg) = ssmlp::plots::raos(&case, &r).unwrap();
    let img = render(&dir, "raos.svg", &svg);
    assert_eq!(
        img.h,
        SIZE.1 as usize * 5 / 3,
        "five panels, each as tall as three's"
    );
    let beam = img.matches(COLOURS[1]);
    for panel in 0..5 {
        let (lo, hi) = (img.h * panel / 5, img.h * (panel + 1) / 5);
        assert!(
            beam.iter().filter(|p| p.1 >= lo && p.1 < hi).count() > 100,
            "panel {panel}: no beam-sea curve"
        );
    }

    let rows = ssmlp::sweep::run(&case, &|| {}).unwrap();
    let svg = ssmlp::sweep::summary_plot(&case, &rows).unwrap();
    let img = render(&dir, "sweep_summary.svg", &svg);
    let clay = img.matches(COLOURS[0]);
    let black = img.matches(RGBColor(0, 0, 0));
    let (top, bottom) = (img.h / 2, img.h);
    assert!(
        clay.iter().filter(|p| p.1 < top).count() > 200,
        "no clay line at tide 0"
    );
    // The bottom row is tide +1.5 m, afloat: no soil there, a dotted level across.
    assert!(clay.iter().filter(|p| p.1 > top + 40 && p.0 > 200).count() < 50);
    // A dotted level, unlike an axis, is many short runs of black along its row.
    let runs = |y: usize| {
        let mut xs: Vec<usize> = black.iter().filter(|p| p.1 == y).map(|p| p.0).collect();
        xs.sort_unstable();
        xs.windows(2).filter(|w| w[1] > w[0] + 1).count()
    };
    let dotted: Vec<usize> = (top..bottom).filter(|&y| runs(y) > 40).collect();
    assert!(!dotted.is_empty(), "no afloat level in the bottom row");
    let lifting = rows.iter().filter(|r| r.lifts_off).count();
    assert!(lifting > 0);
    assert_eq!(svg.matches("<circle").count(), lifting);
    let _ = std::fs::remove_dir_all(&dir);
}
