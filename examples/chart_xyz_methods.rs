//! Chart one: speed against accuracy of the ways to compute the XYZ of a
//! reflectance, for the 24 ColorChecker patches (N. Ohta) under D65 and
//! under F11 (whose narrow mercury and rare-earth lines punish coarse
//! sampling).
//!
//! Reference: integration at 1 nm over 360–830 nm (the patches Sprague-
//! interpolated from their 5 nm data, the illuminant linearly). Each method's
//! error is ΔE₀₀ between its CIELAB and the reference's, each relative to the
//! perfect diffuser computed by that same method, and the relative error of
//! Y. Time is one library call per spectrum, the spectrum already in the
//! form the method takes (on its grid, or as a spectrum for Gauss), the
//! observer and illuminant tables prepared once; best of several batches.
//!
//! Writes `docs/charts/xyz-methods.csv` and `docs/charts/xyz-methods.svg`:
//! `cargo run --release --example chart_xyz_methods`.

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
    illuminant: &'static str,
    method: String,
    ns: f64,
    mean_de: f64,
    max_de: f64,
    max_rel_y: f64,
}

fn main() {
    let checker = MultiSpectrum::named("colorchecker-ohta").unwrap();
    let patches = checker.to_spectra();
    let mut points = Vec::new();
    for (name, key) in [("D65", "D65"), ("F11", "FL11")] {
        let illuminant = Spectrum::named(key).unwrap();
        let cases = cases(&illuminant, &patches);
        let reference = &cases[0];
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
                illuminant: name,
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
    std::fs::write("docs/charts/xyz-methods.csv", &csv).unwrap();
    std::fs::write("docs/charts/xyz-methods.svg", svg(&points)).unwrap();
    print!("{csv}");
}

/// A log–log scatter, one panel per illuminant: time per spectrum against
/// mean ΔE₀₀ (the reference, at ΔE 0, is drawn on the floor of the axis).
fn svg(points: &[Point]) -> String {
    let (w, h) = (1060.0, 470.0);
    let (panel_w, panel_h, top, left) = (400.0, 330.0, 60.0, 80.0);
    let (x_lo, x_hi) = (1.0f64, 6.0f64); // log10 ns: 10 ns .. 1 ms
    let (y_lo, y_hi) = (-6.0f64, 1.0f64); // log10 ΔE: 1e-6 .. 10
    let mut s = String::new();
    writeln!(s, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="Helvetica, Arial, sans-serif" font-size="12">"#).unwrap();
    writeln!(s, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##).unwrap();
    writeln!(s, r##"<text x="{}" y="28" font-size="16" text-anchor="middle" fill="#222">XYZ of the 24 ColorChecker patches: time per spectrum against error (ΔE00 vs 1 nm integration)</text>"##, w / 2.0).unwrap();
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
        let py = |de: f64| top + (y_hi - de.max(1e-6).log10()) / (y_hi - y_lo) * panel_h;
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
            let label = if e == y_lo as i32 {
                "≤1e-6".to_string()
            } else {
                format!("1e{e}")
            };
            writeln!(
                s,
                r##"<text x="{}" y="{}" text-anchor="end" fill="#444">{label}</text>"##,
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
        for p in points.iter().filter(|p| p.illuminant == *illuminant) {
            let (x, y) = (px(p.ns), py(p.mean_de));
            let c = colour(&p.method);
            writeln!(s, r##"<circle cx="{x:.1}" cy="{y:.1}" r="4.5" fill="{c}" fill-opacity="0.85"><title>{}: {:.0} ns, mean ΔE00 {:.2e}, max {:.2e}, max |ΔY|/Y {:.1e}</title></circle>"##, p.method, p.ns, p.mean_de, p.max_de, p.max_rel_y).unwrap();
            // Labels of points near the right edge go to their left.
            let (lx, anchor) = if x > x0 + panel_w - 75.0 {
                (x - 6.0, "end")
            } else {
                (x + 6.0, "start")
            };
            writeln!(s, r##"<text x="{lx:.1}" y="{:.1}" font-size="10" fill="{c}" text-anchor="{anchor}">{}</text>"##, y - 5.0, p.method).unwrap();
        }
    }
    let legend = [
        ("integration", "#1f77b4"),
        ("ASTM E308", "#d62728"),
        ("Wyman 2013 fit", "#2ca02c"),
        ("Gauss-Legendre N", "#9467bd"),
    ];
    for (i, (label, c)) in legend.iter().enumerate() {
        let x = left + i as f64 * 200.0;
        writeln!(s, r##"<circle cx="{x}" cy="{}" r="5" fill="{c}"/><text x="{}" y="{}" fill="#222">{label}</text>"##, h - 22.0, x + 10.0, h - 18.0).unwrap();
    }
    s.push_str("</svg>\n");
    s
}
