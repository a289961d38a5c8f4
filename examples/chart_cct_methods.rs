//! Time per point against CCT error for every CCT method, over
//! 1,000–100,000 K with |Duv| ≤ 0.05, against the true CCT (the nearest
//! point of the Planckian locus of CIE 1931 2° over 360–780 nm, c2 =
//! 1.4388e-2 m·K, the locus colour-science's Ohno 2013 uses).
//!
//! `cargo run --release --example chart_cct_methods` writes
//! `docs/charts/cct-methods.csv` and `docs/charts/cct-methods.svg`; with
//! `--json` it prints the times per point only (python-check/speed.py sets
//! colour-science's beside them).
//!
//! The points are placed at a known temperature and Duv along the exact
//! locus normal, so their true CCT is known without a solver; the chart
//! reports each method's largest and median |ΔT|, over the whole range and
//! below 20,000 K, and how many points it answers (Kang 2002 stops at
//! 1,667–25,000 K, the CIE daylight relation at 4,000–25,000 K, Krystek 1985
//! at 1,000–15,000 K).

use std::fmt::Write as _;
use std::hint::black_box;

use tristimulus::chromaticity::SpectralLocus;
use tristimulus::colorimetry::Observer;
use tristimulus::models::ucs::Uv1960;
use tristimulus::temperature::{
    PlanckianLocus, cie_d, hernandez1999, kang2002, krystek1985, mccamy1992, ohno2013,
    robertson1968,
};
use tristimulus::xyz::Xy;

#[path = "support/mod.rs"]
mod support;
use support::best_ns_per_call;

type Method<'a> = (&'a str, Box<dyn Fn([f64; 2]) -> Option<f64> + 'a>);

struct Row {
    method: String,
    ns: f64,
    answered: usize,
    max_err: f64,
    median_err: f64,
    max_err_below_20000: f64,
}

fn main() {
    let json = std::env::args().any(|a| a == "--json");
    let locus = PlanckianLocus::cie1931_ohno();
    let table = ohno2013::table(&locus);
    // Points: log-uniform T, uniform Duv, from a fixed LCG.
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let points: Vec<(f64, f64, [f64; 2])> = (0..2000)
        .map(|_| {
            let t = (1000f64.ln() + next() * (100000f64.ln() - 1000f64.ln())).exp();
            let duv = (next() - 0.5) * 0.1;
            (t, duv, locus.uv_from(t, duv))
        })
        .collect();
    let xy = |uv: [f64; 2]| Uv1960 { u: uv[0], v: uv[1] }.to_xy();
    let methods: Vec<Method> = vec![
        (
            "Ohno 2013 refined (nearest locus point)",
            Box::new(|uv| locus.nearest(uv).ok().map(|r| r.0)),
        ),
        (
            "Ohno 2013 (colour-science's table)",
            Box::new(|uv| ohno2013::cct_duv(uv, &table).ok().map(|r| r.0)),
        ),
        (
            "Robertson 1968",
            Box::new(|uv| robertson1968::cct_duv(uv).ok().map(|r| r.0)),
        ),
        ("McCamy 1992", Box::new(|uv| mccamy1992::cct(xy(uv)).ok())),
        (
            "Hernández-Andrés 1999",
            Box::new(|uv| hernandez1999::cct(xy(uv)).ok()),
        ),
        ("Kang 2002", Box::new(|uv| kang2002::cct(xy(uv)).ok())),
        ("Krystek 1985", Box::new(|uv| krystek1985::cct(uv).ok())),
        ("CIE daylight", Box::new(|uv| cie_d::cct(xy(uv)).ok())),
    ];
    let mut rows = Vec::new();
    for (name, f) in &methods {
        let mut errs = Vec::new();
        let mut below = 0f64;
        for &(t, _, uv) in &points {
            // A method's domain: only its answers inside it count.
            let domain = match *name {
                "Kang 2002" => (1667.0..=25000.0).contains(&t),
                "Krystek 1985" => (1000.0..=15000.0).contains(&t),
                "CIE daylight" => (4000.0..=25000.0).contains(&t),
                _ => true,
            };
            if !domain {
                continue;
            }
            if let Some(c) = f(uv) {
                let e = (c - t).abs();
                errs.push(e);
                if t < 20000.0 {
                    below = below.max(e);
                }
            }
        }
        errs.sort_by(f64::total_cmp);
        let uv = points[7].2;
        let ns = best_ns_per_call(5, || {
            black_box(f(black_box(uv)));
        });
        rows.push(Row {
            method: name.to_string(),
            ns,
            answered: errs.len(),
            max_err: errs.last().copied().unwrap_or(f64::NAN),
            median_err: errs.get(errs.len() / 2).copied().unwrap_or(f64::NAN),
            max_err_below_20000: below,
        });
    }
    // Dominant wavelength, for the speed comparison.
    let spectral = SpectralLocus::new(&Observer::cie1931_2()).unwrap();
    let d65 = spectral.against(Xy::new(0.3127, 0.329)).unwrap();
    let dominant_ns = best_ns_per_call(5, || {
        black_box(d65.dominant(black_box(Xy::new(0.3, 0.5))).ok());
    });
    if json {
        let mut s = String::from("{");
        for r in &rows {
            write!(s, "\"{}\": {}, ", r.method, r.ns).unwrap();
        }
        write!(s, "\"dominant wavelength\": {dominant_ns}}}").unwrap();
        println!("{s}");
        return;
    }
    let mut csv = String::from(
        "method,ns_per_point,points_answered,max_abs_error_k,median_abs_error_k,max_abs_error_below_20000k\n",
    );
    for r in &rows {
        writeln!(
            csv,
            "{},{:.1},{},{:.3e},{:.3e},{:.3e}",
            r.method, r.ns, r.answered, r.max_err, r.median_err, r.max_err_below_20000
        )
        .unwrap();
    }
    writeln!(csv, "# dominant wavelength: {dominant_ns:.1} ns per point").unwrap();
    std::fs::create_dir_all("docs/charts").unwrap();
    std::fs::write("docs/charts/cct-methods.csv", &csv).unwrap();
    std::fs::write("docs/charts/cct-methods.svg", svg(&rows, points.len())).unwrap();
    print!("{csv}");
}

/// A log–log scatter: time per point against the largest |ΔT| (filled) and
/// the median (hollow) of each method.
fn svg(rows: &[Row], n: usize) -> String {
    let (w, h) = (1000.0, 520.0);
    let (pw, ph, top, left) = (560.0, 380.0, 60.0, 90.0);
    let (x_lo, x_hi) = (0.0f64, 6.0f64); // log10 ns
    let (y_lo, y_hi) = (-10.0f64, 5.0f64); // log10 K
    let px = |ns: f64| left + (ns.log10() - x_lo) / (x_hi - x_lo) * pw;
    let py = |k: f64| top + (y_hi - k.max(1e-10).log10()) / (y_hi - y_lo) * ph;
    let colours = [
        "#1f77b4", "#17becf", "#d62728", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2",
    ];
    let mut s = String::new();
    writeln!(s, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="Helvetica, Arial, sans-serif" font-size="12">"#).unwrap();
    writeln!(s, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##).unwrap();
    writeln!(s, r##"<text x="{}" y="28" font-size="16" text-anchor="middle" fill="#222">CCT methods: time per point against |ΔT| from the true CCT ({n} points, 1,000–100,000 K, |Duv| ≤ 0.05)</text>"##, w / 2.0).unwrap();
    writeln!(
        s,
        r##"<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="#fafafa" stroke="#999"/>"##
    )
    .unwrap();
    for e in (x_lo as i32)..=(x_hi as i32) {
        let x = px(10f64.powi(e));
        let label = ["1 ns", "10 ns", "100 ns", "1 µs", "10 µs", "100 µs", "1 ms"][e as usize];
        writeln!(s, r##"<line x1="{x}" y1="{top}" x2="{x}" y2="{}" stroke="#ddd"/><text x="{x}" y="{}" text-anchor="middle" fill="#444">{label}</text>"##, top + ph, top + ph + 16.0).unwrap();
    }
    for e in ((y_lo as i32)..=(y_hi as i32)).step_by(1) {
        let y = py(10f64.powi(e));
        writeln!(s, r##"<line x1="{left}" y1="{y}" x2="{}" y2="{y}" stroke="#eee"/><text x="{}" y="{}" text-anchor="end" fill="#444">1e{e} K</text>"##, left + pw, left - 6.0, y + 4.0).unwrap();
    }
    let y001 = py(0.01);
    writeln!(s, r##"<line x1="{left}" y1="{y001}" x2="{}" y2="{y001}" stroke="#d62728" stroke-dasharray="4 3"/><text x="{}" y="{}" fill="#d62728" font-size="10">0.01 K</text>"##, left + pw, left + pw - 40.0, y001 - 4.0).unwrap();
    writeln!(
        s,
        r##"<text x="{}" y="{}" text-anchor="middle" fill="#222">time per point</text>"##,
        left + pw / 2.0,
        top + ph + 34.0
    )
    .unwrap();
    writeln!(s, r##"<text transform="translate({},{}) rotate(-90)" text-anchor="middle" fill="#222">|CCT − true CCT| (filled: largest, hollow: median)</text>"##, left - 60.0, top + ph / 2.0).unwrap();
    for (i, r) in rows.iter().enumerate() {
        let c = colours[i % colours.len()];
        let x = px(r.ns);
        writeln!(s, r##"<circle cx="{x:.1}" cy="{:.1}" r="5" fill="{c}"><title>{}: {:.0} ns, max {:.3e} K, median {:.3e} K, {} points</title></circle>"##, py(r.max_err), r.method, r.ns, r.max_err, r.median_err, r.answered).unwrap();
        writeln!(s, r##"<circle cx="{x:.1}" cy="{:.1}" r="5" fill="none" stroke="{c}" stroke-width="1.5"/>"##, py(r.median_err)).unwrap();
        writeln!(s, r##"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{:.1}" stroke="{c}" stroke-opacity="0.5"/>"##, py(r.max_err), py(r.median_err)).unwrap();
        let ly = top + 20.0 + i as f64 * 18.0;
        writeln!(s, r##"<circle cx="{}" cy="{ly}" r="5" fill="{c}"/><text x="{}" y="{}" fill="#222">{}</text>"##, left + pw + 20.0, left + pw + 32.0, ly + 4.0, r.method).unwrap();
    }
    s.push_str("</svg>\n");
    s
}
