//! Speed against accuracy of the ways to compute the XYZ of a reflectance,
//! for the 24 ColorChecker patches (N. Ohta) under D65 and under F11 (whose
//! narrow mercury and rare-earth lines punish coarse sampling).
//!
//! Reference: integration at 1 nm over 360–830 nm (the patches Sprague-
//! interpolated from their 5 nm data, the illuminant linearly). Each method's
//! error is ΔE₀₀ between its CIELAB and the reference's, each relative to the
//! perfect diffuser computed by that same method, and the relative error of
//! Y. Time is one library call per spectrum, the spectrum already in the
//! form the method takes (on its grid, or as a spectrum for Gauss), the
//! observer and illuminant tables prepared once; best of several batches.
//!
//! `cargo run --release --example chart_xyz_methods` measures and writes
//! `docs/charts/xyz-methods.csv` and `docs/charts/xyz-methods.svg` (about a
//! minute); `cargo run --release --example chart_xyz_methods -- --from-csv`
//! redraws the SVG from the committed CSV without measuring anything.

use std::fmt::Write as _;
use std::hint::black_box;

use tristimulus::colorimetry::gauss_legendre::sd_to_xyz_gauss_legendre;
use tristimulus::colorimetry::{Method, Normalisation, Observer, sd_to_xyz, wyman2013};
use tristimulus::difference::ciede2000::delta_e_2000;
use tristimulus::models::lab::xyz_to_lab;
use tristimulus::spectrum::{MultiSpectrum, SpectralShape, Spectrum};
use tristimulus::xyz::Xyz;

/// One way of computing XYZ: a name, and a function of (patch index) that
/// computes the XYZ of a patch or of the perfect diffuser (`None`).
struct Case {
    name: String,
    compute: Box<dyn Fn(Option<usize>) -> Xyz>,
}

#[path = "support/mod.rs"]
mod support;
#[path = "support/svg.rs"]
mod svg;

use svg::{Labels, Rect};

/// The CSV the chart is drawn from.
const CSV: &str = "docs/charts/xyz-methods.csv";
/// The SVG.
const SVG: &str = "docs/charts/xyz-methods.svg";

/// The method every other is measured against (the first case); the chart
/// names it in a note instead of drawing it at ΔE 0.
const REFERENCE: &str = "integration 1 nm";

/// Best-of-5 time per call, ns.
fn time_per_call(f: &dyn Fn()) -> f64 {
    support::best_ns_per_call(5, f)
}

fn grid(start: f64, end: f64, step: f64) -> SpectralShape {
    SpectralShape::new(start, end, step).expect("valid grid")
}

/// Each spectrum's values at `shape`'s wavelengths, through its own interpolator.
fn sampled(spectra: &[Spectrum], shape: SpectralShape) -> Vec<Spectrum> {
    let w = shape.wavelengths();
    spectra
        .iter()
        .map(|p| Spectrum::new(w.clone(), p.sample(&w).unwrap()).unwrap())
        .collect()
}

/// A case calling `sd_to_xyz` by `method` on the patches sampled on `shape`,
/// its white the perfect diffuser on the same grid.
fn sd_to_xyz_case(
    name: String,
    observer: Observer,
    illuminant: Spectrum,
    method: Method,
    patches: &[Spectrum],
    shape: SpectralShape,
) -> Case {
    let on_grid = sampled(patches, shape);
    let white = Spectrum::from_fn(shape, |_| 1.0).unwrap();
    Case {
        name,
        compute: Box::new(move |i| {
            let r = i.map_or(&white, |i| &on_grid[i]);
            sd_to_xyz(
                r,
                &observer,
                Some(&illuminant),
                method,
                Normalisation::PerfectDiffuser,
            )
            .unwrap()
        }),
    }
}

fn cases(illuminant: &Spectrum, patches: &[Spectrum]) -> Vec<Case> {
    let full = Observer::cie1931_2();
    let mut out = Vec::new();
    // 360–830 nm does not divide into 20 nm steps; 370–830 nm does.
    for (step, start) in [(1.0, 360.0), (5.0, 360.0), (10.0, 360.0), (20.0, 370.0)] {
        let shape = grid(start, 830.0, step);
        let cmfs = MultiSpectrum::named("cie1931-2")
            .unwrap()
            .interpolate(shape, None)
            .unwrap();
        let observer = Observer::from_cmfs("cie1931-2", cmfs).unwrap();
        let s = sampled(std::slice::from_ref(illuminant), shape).remove(0);
        let name = format!("integration {step} nm");
        out.push(sd_to_xyz_case(
            name,
            observer,
            s,
            Method::Integration,
            patches,
            shape,
        ));
    }
    for step in [10.0, 20.0] {
        let shape = grid(380.0, 780.0, step);
        let (observer, s) = (full.clone(), illuminant.clone());
        let name = format!("ASTM E308 {step} nm");
        out.push(sd_to_xyz_case(
            name,
            observer,
            s,
            Method::AstmE308,
            patches,
            shape,
        ));
    }
    {
        let shape = grid(360.0, 830.0, 1.0);
        let observer = wyman2013::observer(shape).unwrap();
        let s = sampled(std::slice::from_ref(illuminant), shape).remove(0);
        let name = "Wyman 2013 fit at 1 nm".to_string();
        out.push(sd_to_xyz_case(
            name,
            observer,
            s,
            Method::Integration,
            patches,
            shape,
        ));
    }
    for n in [8usize, 16, 32, 64, 128] {
        let (observer, s) = (full.clone(), illuminant.clone());
        let patches = patches.to_vec();
        let white = Spectrum::from_fn(grid(360.0, 830.0, 5.0), |_| 1.0).unwrap();
        out.push(Case {
            name: format!("Gauss-Legendre {n}"),
            compute: Box::new(move |i| {
                let r = i.map_or(&white, |i| &patches[i]);
                sd_to_xyz_gauss_legendre(r, &observer, Some(&s), n, Normalisation::PerfectDiffuser)
                    .unwrap()
            }),
        });
    }
    out
}

struct Point {
    illuminant: String,
    method: String,
    ns: f64,
    mean_de: f64,
    max_de: f64,
    max_rel_y: f64,
}

fn main() {
    match std::env::args().nth(1).as_deref() {
        None => measure(),
        Some("--from-csv") => {
            let points = read_csv(CSV).unwrap_or_else(|e| {
                eprintln!("chart_xyz_methods: {CSV}: {e}");
                std::process::exit(1)
            });
            std::fs::write(SVG, svg(&points)).unwrap();
            eprintln!("wrote {SVG} from {CSV}");
        }
        Some(other) => {
            eprintln!(
                "chart_xyz_methods: unknown argument `{other}`; expected --from-csv or nothing"
            );
            std::process::exit(2)
        }
    }
}

/// Measures every case and writes the CSV and the chart.
fn measure() {
    let checker = MultiSpectrum::named("colorchecker-ohta").unwrap();
    let patches = checker.to_spectra();
    let mut points = Vec::new();
    for (name, key) in [("D65", "D65"), ("F11", "FL11")] {
        let illuminant = Spectrum::named(key).unwrap();
        let cases = cases(&illuminant, &patches);
        let reference = &cases[0];
        assert_eq!(reference.name, REFERENCE);
        let ref_white = (reference.compute)(None);
        let ref_lab: Vec<_> = (0..patches.len())
            .map(|i| xyz_to_lab((reference.compute)(Some(i)), ref_white))
            .collect();
        let ref_y: Vec<f64> = (0..patches.len())
            .map(|i| (reference.compute)(Some(i)).y)
            .collect();
        for case in cases.iter() {
            let white = (case.compute)(None);
            let mut des = Vec::new();
            let mut rel_y: f64 = 0.0;
            for i in 0..patches.len() {
                let xyz = (case.compute)(Some(i));
                des.push(delta_e_2000(xyz_to_lab(xyz, white), ref_lab[i]));
                rel_y = rel_y.max((xyz.y - ref_y[i]).abs() / ref_y[i]);
            }
            let ns = time_per_call(&|| {
                black_box((case.compute)(black_box(Some(7))));
            });
            points.push(Point {
                illuminant: name.to_string(),
                method: case.name.clone(),
                ns,
                mean_de: des.iter().sum::<f64>() / des.len() as f64,
                max_de: des.iter().copied().fold(0.0, f64::max),
                max_rel_y: rel_y,
            });
        }
    }
    std::fs::create_dir_all("docs/charts").unwrap();
    let mut csv = String::from(
        "illuminant,method,ns_per_spectrum,mean_delta_e00,max_delta_e00,max_rel_y_error\n",
    );
    for p in &points {
        writeln!(
            csv,
            "{},{},{:.1},{:.3e},{:.3e},{:.3e}",
            p.illuminant, p.method, p.ns, p.mean_de, p.max_de, p.max_rel_y
        )
        .unwrap();
    }
    std::fs::write(CSV, &csv).unwrap();
    std::fs::write(SVG, svg(&points)).unwrap();
    print!("{csv}");
}

/// The points as [`measure`] wrote them to `path`.
fn read_csv(path: &str) -> Result<Vec<Point>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let mut points = Vec::new();
    for (i, line) in text.lines().enumerate().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let num = |k: usize| -> Result<f64, String> {
            f.get(k)
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| format!("line {}: field {} is not a number", i + 1, k + 1))
        };
        if f.len() != 6 {
            return Err(format!("line {}: {} fields, expected 6", i + 1, f.len()));
        }
        points.push(Point {
            illuminant: f[0].to_string(),
            method: f[1].to_string(),
            ns: num(2)?,
            mean_de: num(3)?,
            max_de: num(4)?,
            max_rel_y: num(5)?,
        });
    }
    Ok(points)
}

/// A method's name as the chart shows it.
fn display(method: &str) -> String {
    method.replace("Gauss-Legendre", "Gauss–Legendre")
}

/// "12.1 µs" for 12141.8 ns.
fn duration(ns: f64) -> String {
    if ns >= 1e6 {
        format!("{:.1} ms", ns / 1e6)
    } else if ns >= 1e3 {
        format!("{:.1} µs", ns / 1e3)
    } else {
        format!("{ns:.0} ns")
    }
}

/// A log–log scatter, one panel per illuminant: time per spectrum against
/// mean ΔE₀₀, every method but the reference (named in a note below).
fn svg(points: &[Point]) -> String {
    let drawn: Vec<&Point> = points.iter().filter(|p| p.method != REFERENCE).collect();
    let (w, h) = (1060.0, 530.0);
    let (panel_w, panel_h, top, left) = (400.0, 360.0, 60.0, 80.0);
    let (x_lo, x_hi) = (1.0f64, 6.0f64); // log10 ns: 10 ns .. 1 ms
    // log10 ΔE: whole decades around the points, with room for a label
    // above the highest and below the lowest.
    let y_lo = drawn
        .iter()
        .map(|p| (p.mean_de.log10() - 0.15).floor())
        .fold(-1.0f64, f64::min);
    let y_hi = drawn
        .iter()
        .map(|p| (p.mean_de.log10() + 0.15).ceil())
        .fold(0.0f64, f64::max);
    let mut s = String::new();
    writeln!(s, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="Helvetica, Arial, sans-serif" font-size="12">"#).unwrap();
    writeln!(s, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##).unwrap();
    writeln!(s, r##"<text x="{}" y="28" font-size="16" text-anchor="middle" fill="#222">XYZ of the 24 ColorChecker patches: time per spectrum against mean ΔE00 from the reference</text>"##, w / 2.0).unwrap();
    let colour = |m: &str| {
        if m.starts_with("integration") {
            "#1f77b4"
        } else if m.starts_with("ASTM") {
            "#d62728"
        } else if m.starts_with("Wyman") {
            "#2ca02c"
        } else {
            "#9467bd"
        }
    };
    for (k, illuminant) in ["D65", "F11"].iter().enumerate() {
        let x0 = left + k as f64 * (panel_w + 130.0);
        let px = |ns: f64| x0 + (ns.log10() - x_lo) / (x_hi - x_lo) * panel_w;
        let py = |de: f64| top + (y_hi - de.log10()) / (y_hi - y_lo) * panel_h;
        writeln!(s, r##"<rect x="{x0}" y="{top}" width="{panel_w}" height="{panel_h}" fill="#fafafa" stroke="#999"/>"##).unwrap();
        writeln!(s, r##"<text x="{}" y="{}" font-size="14" text-anchor="middle" fill="#222">under {illuminant}</text>"##, x0 + panel_w / 2.0, top - 8.0).unwrap();
        for e in (x_lo as i32)..=(x_hi as i32) {
            let x = px(10f64.powi(e));
            writeln!(
                s,
                r##"<line x1="{x}" y1="{top}" x2="{x}" y2="{}" stroke="#ddd"/>"##,
                top + panel_h
            )
            .unwrap();
            let label = ["10 ns", "100 ns", "1 µs", "10 µs", "100 µs", "1 ms"][(e - 1) as usize];
            writeln!(
                s,
                r##"<text x="{x}" y="{}" text-anchor="middle" fill="#444">{label}</text>"##,
                top + panel_h + 16.0
            )
            .unwrap();
        }
        for e in (y_lo as i32)..=(y_hi as i32) {
            let y = py(10f64.powi(e));
            writeln!(
                s,
                r##"<line x1="{x0}" y1="{y}" x2="{}" y2="{y}" stroke="#ddd"/>"##,
                x0 + panel_w
            )
            .unwrap();
            writeln!(
                s,
                r##"<text x="{}" y="{}" text-anchor="end" fill="#444">1e{e}</text>"##,
                x0 - 6.0,
                y + 4.0
            )
            .unwrap();
        }
        writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="middle" fill="#222">time per spectrum</text>"##,
            x0 + panel_w / 2.0,
            top + panel_h + 34.0
        )
        .unwrap();
        writeln!(s, r##"<text transform="translate({},{}) rotate(-90)" text-anchor="middle" fill="#222">mean ΔE00</text>"##, x0 - 52.0, top + panel_h / 2.0).unwrap();
        let here: Vec<&&Point> = drawn
            .iter()
            .filter(|p| p.illuminant == *illuminant)
            .collect();
        let mut labels = Labels::new(Rect {
            x0: x0 + 2.0,
            y0: top + 2.0,
            x1: x0 + panel_w - 2.0,
            y1: top + panel_h - 2.0,
        });
        for p in &here {
            labels.add(px(p.ns), py(p.mean_de), 4.5, &display(&p.method), 10.0);
        }
        for (p, at) in here.iter().zip(labels.solve()) {
            let (x, y) = (px(p.ns), py(p.mean_de));
            let c = colour(&p.method);
            let name = display(&p.method);
            writeln!(s, r##"<circle cx="{x:.1}" cy="{y:.1}" r="4.5" fill="{c}" fill-opacity="0.85"><title>{name}: {:.0} ns, mean ΔE00 {:.2e}, max {:.2e}, max |ΔY|/Y {:.1e}</title></circle>"##, p.ns, p.mean_de, p.max_de, p.max_rel_y).unwrap();
            writeln!(s, r##"<text x="{:.1}" y="{:.1}" font-size="10" fill="{c}" text-anchor="{}">{name}</text>"##, at.x, at.y, at.anchor).unwrap();
        }
    }
    let legend = [
        ("integration", "#1f77b4"),
        ("ASTM E308", "#d62728"),
        ("Wyman 2013 fit", "#2ca02c"),
        ("Gauss–Legendre, N nodes", "#9467bd"),
    ];
    for (i, (label, c)) in legend.iter().enumerate() {
        let x = left + i as f64 * 200.0;
        writeln!(s, r##"<circle cx="{x}" cy="{}" r="5" fill="{c}"/><text x="{}" y="{}" fill="#222">{label}</text>"##, h - 52.0, x + 10.0, h - 48.0).unwrap();
    }
    let reference_times: Vec<String> = points
        .iter()
        .filter(|p| p.method == REFERENCE)
        .map(|p| format!("{} under {}", duration(p.ns), p.illuminant))
        .collect();
    writeln!(s, r##"<text x="{left}" y="{}" font-size="11" fill="#444">Reference (not drawn): integration at 1 nm over 360–830 nm, the patches Sprague-interpolated from their 5 nm data; {} per spectrum.</text>"##, h - 20.0, reference_times.join(", ")).unwrap();
    s.push_str("</svg>\n");
    s
}
