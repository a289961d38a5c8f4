//! Mean CIEDE2000 against render time for 1, 2, 4, 8 and 16
//! wavelengths per path (pbrt-v4's and Mitsuba 3's visible density), the
//! emission density at 4, the adaptive choice ([`Wavelengths::Adaptive`],
//! the rule in `render::plan`), and RGB rendering ([`Transport::Rgb`]: three
//! channels per path, spectra reduced to RGB at load), on a smooth scene (the Cornell box with RGB
//! materials and light, `python-check/scenes/cornell-box.xml`) and a spiky
//! one (its spectral variant lit by CIE FL11,
//! `python-check/scenes/cornell-box-spectral.xml`).
//!
//! `cargo run --release --example chart_render_spectra` renders and writes
//! `docs/charts/render-spectra.csv` and `docs/charts/render-spectra.svg`
//! (minutes); `cargo run --release --example chart_render_spectra --
//! --from-csv` redraws the SVG from the committed CSV without rendering.
//!
//! Both scenes render at 128 × 128 (their `resx`/`resy` parameters) at 4 to
//! 64 samples per pixel. The reference of each is our own render with 16
//! visible-density wavelengths at [`REFERENCE_SPP`] samples per pixel
//! (its own error against a second reference of another seed is printed
//! and written to the CSV, so the floor of the chart is known). The error
//! is the mean over pixels of CIEDE2000 between CIELAB values with the D65
//! white (Y = 1). Times are wall-clock on all cores, pilot render
//! included for the adaptive choice; the best of two runs.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use tristimulus::difference::ciede2000::delta_e_2000;
use tristimulus::models::lab::xyz_to_lab;
use tristimulus::render::mitsuba;
use tristimulus::render::path::{DensityChoice, RenderOptions, Transport, Wavelengths, World};
use tristimulus::xyz::Xyz;

/// Samples per pixel of the reference renders.
const REFERENCE_SPP: u32 = 1024;
/// Samples per pixel of the charted renders.
const SPPS: [u32; 5] = [4, 8, 16, 32, 64];
/// The image size.
const RES: &str = "128";

/// CIE D65 white, from its chromaticity (0.3127, 0.3290), Y = 1.
fn white() -> Xyz {
    let (x, y) = (0.3127, 0.3290);
    Xyz::new(x / y, 1.0, (1.0 - x - y) / y)
}

fn mean_de(a: &[Xyz], b: &[Xyz]) -> f64 {
    let w = white();
    a.iter()
        .zip(b)
        .map(|(p, q)| delta_e_2000(xyz_to_lab(*p, w), xyz_to_lab(*q, w)))
        .sum::<f64>()
        / a.len() as f64
}

struct Config {
    label: String,
    wavelengths: Wavelengths,
    transport: Transport,
}

fn configs() -> Vec<Config> {
    let mut c: Vec<Config> = [1, 2, 4, 8, 16]
        .iter()
        .map(|&n| Config {
            label: format!("{n} visible"),
            wavelengths: Wavelengths::Fixed {
                count: n,
                density: DensityChoice::Visible,
            },
            transport: Transport::Spectral,
        })
        .collect();
    c.push(Config {
        label: "4 emission".into(),
        wavelengths: Wavelengths::Fixed {
            count: 4,
            density: DensityChoice::Emission,
        },
        transport: Transport::Spectral,
    });
    c.push(Config {
        label: "adaptive".into(),
        wavelengths: Wavelengths::Adaptive,
        transport: Transport::Spectral,
    });
    c.push(Config {
        label: "RGB".into(),
        wavelengths: Wavelengths::Adaptive,
        transport: Transport::Rgb,
    });
    c
}

struct Point {
    scene: String,
    label: String,
    spp: u32,
    seconds: f64,
    de: f64,
    plan: String,
}

/// The CSV the chart is drawn from.
const CSV: &str = "docs/charts/render-spectra.csv";
/// The SVG.
const SVG: &str = "docs/charts/render-spectra.svg";

fn main() -> tristimulus::Result<()> {
    match std::env::args().nth(1).as_deref() {
        None => measure(),
        Some("--from-csv") => {
            let (points, floors) = read_csv(CSV).unwrap_or_else(|e| {
                eprintln!("chart_render_spectra: {CSV}: {e}");
                std::process::exit(1)
            });
            write(SVG, &svg(&points, &floors))?;
            eprintln!("wrote {SVG} from {CSV}");
            Ok(())
        }
        Some(other) => {
            eprintln!(
                "chart_render_spectra: unknown argument `{other}`; expected --from-csv or nothing"
            );
            std::process::exit(2)
        }
    }
}

fn write(path: &str, text: &str) -> tristimulus::Result<()> {
    std::fs::write(path, text).map_err(|e| tristimulus::Error::Io {
        action: "write",
        path: path.into(),
        source: e,
    })
}

/// The points and each scene's reference floor as [`measure`] wrote them
/// to `path`.
#[allow(clippy::type_complexity)]
fn read_csv(path: &str) -> Result<(Vec<Point>, Vec<(String, f64)>), String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let (mut points, mut floors) = (Vec::new(), Vec::new());
    let mut header_seen = false;
    for (i, line) in text.lines().enumerate() {
        let at = |what: &str| format!("line {}: {what}", i + 1);
        if let Some(comment) = line.strip_prefix("# ") {
            // "# SCENE: reference N spp; ... differ by mean ΔE00 FLOOR"
            if let (Some((scene, _)), Some((_, floor))) = (
                comment.split_once(": reference "),
                comment.rsplit_once("ΔE00 "),
            ) {
                let floor = floor.parse().map_err(|_| at("floor is not a number"))?;
                floors.push((scene.to_string(), floor));
            }
            continue;
        }
        if !header_seen {
            header_seen = true;
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 6 {
            return Err(at(&format!("{} fields, expected 6", f.len())));
        }
        let num = |k: usize| -> Result<f64, String> {
            f[k].parse()
                .map_err(|_| at(&format!("field {} is not a number", k + 1)))
        };
        points.push(Point {
            scene: f[0].to_string(),
            label: f[1].to_string(),
            spp: num(2)? as u32,
            seconds: num(3)?,
            de: num(4)?,
            plan: f[5].to_string(),
        });
    }
    if floors.is_empty() || points.is_empty() {
        return Err("no scenes or no rows".into());
    }
    Ok((points, floors))
}

/// Renders every configuration and writes the CSV and the chart.
fn measure() -> tristimulus::Result<()> {
    let scenes = [
        (
            "smooth (RGB Cornell box)",
            "python-check/scenes/cornell-box.xml",
        ),
        (
            "spiky (FL11 Cornell box)",
            "python-check/scenes/cornell-box-spectral.xml",
        ),
    ];
    let params = vec![
        ("resx".to_string(), RES.to_string()),
        ("resy".to_string(), RES.to_string()),
    ];
    let mut points = Vec::new();
    let mut floors = Vec::new();
    for (name, path) in scenes {
        let (scene, _) = mitsuba::load_with_params(Path::new(path), &params)?;
        let world = World::new(&scene)?;
        let world_rgb = World::with_transport(&scene, Transport::Rgb)?;
        let reference = |seed| {
            world.render_with(&RenderOptions {
                spp: Some(REFERENCE_SPP),
                seed: Some(seed),
                wavelengths: Wavelengths::Fixed {
                    count: 16,
                    density: DensityChoice::Visible,
                },
                ..RenderOptions::default()
            })
        };
        let t = Instant::now();
        let r1 = reference(1_000_001)?.xyz();
        let r2 = reference(1_000_002)?.xyz();
        let floor = mean_de(&r1, &r2);
        eprintln!(
            "{name}: references in {:.1} s, their mean ΔE00 {floor:.4}",
            t.elapsed().as_secs_f64()
        );
        floors.push((name.to_string(), floor));
        for c in configs() {
            for &spp in &SPPS {
                let mut best = f64::INFINITY;
                let mut de = 0.0;
                let mut plan = String::new();
                for run in 0..2 {
                    let t = Instant::now();
                    let w = match c.transport {
                        Transport::Rgb => &world_rgb,
                        Transport::Spectral => &world,
                    };
                    let (film, p) = w.render_reported(&RenderOptions {
                        spp: Some(spp),
                        seed: Some(7 + run),
                        wavelengths: c.wavelengths,
                        ..RenderOptions::default()
                    })?;
                    let s = t.elapsed().as_secs_f64();
                    if run == 0 {
                        de = mean_de(&film.xyz(), &r1);
                        plan = format!("{} x{}", p.density_name, p.wavelengths);
                    }
                    best = best.min(s);
                }
                eprintln!(
                    "{name} {:>11} {spp:>3} spp: {best:.3} s, ΔE00 {de:.4} ({plan})",
                    c.label
                );
                points.push(Point {
                    scene: name.to_string(),
                    label: c.label.clone(),
                    spp,
                    seconds: best,
                    de,
                    plan,
                });
            }
        }
    }
    let mut csv = String::from(
        "# cargo run --release --example chart_render_spectra\n\
         # mean CIEDE2000 (D65 white, Y = 1) against our own reference of 16 visible wavelengths\n",
    );
    for (name, floor) in &floors {
        writeln!(csv, "# {name}: reference {REFERENCE_SPP} spp; two references of different seeds differ by mean ΔE00 {floor:.4}").unwrap();
    }
    csv.push_str("scene,config,spp,seconds,mean_de2000,plan\n");
    for p in &points {
        writeln!(
            csv,
            "{},{},{},{:.4},{:.5},{}",
            p.scene, p.label, p.spp, p.seconds, p.de, p.plan
        )
        .unwrap();
    }
    std::fs::create_dir_all("docs/charts").map_err(|e| tristimulus::Error::Io {
        action: "create",
        path: "docs/charts".into(),
        source: e,
    })?;
    write(CSV, &csv)?;
    write(SVG, &svg(&points, &floors))?;
    Ok(())
}

/// A configuration's name as the legend shows it.
fn display(label: &str) -> String {
    match label.split_once(' ') {
        Some((n, "visible")) => format!("{n} λ, visible density"),
        Some((n, "emission")) => format!("{n} λ, emission density"),
        _ if label == "adaptive" => "adaptive plan".into(),
        _ if label == "RGB" => "RGB transport".into(),
        _ => label.into(),
    }
}

fn svg(points: &[Point], floors: &[(String, f64)]) -> String {
    let (pw, ph, left, top, gap) = (380.0, 300.0, 70.0, 80.0, 90.0);
    let w = left + 2.0 * pw + gap + 190.0;
    let h = top + ph + 60.0;
    let x_lo = points
        .iter()
        .map(|p| p.seconds.log10().floor())
        .fold(f64::INFINITY, f64::min);
    let x_hi = points
        .iter()
        .map(|p| p.seconds.log10().ceil())
        .fold(f64::NEG_INFINITY, f64::max);
    let y_lo = points
        .iter()
        .map(|p| p.de.log10().floor())
        .fold(f64::INFINITY, f64::min)
        .min(-1.0);
    let y_hi = points
        .iter()
        .map(|p| p.de.log10().ceil())
        .fold(f64::NEG_INFINITY, f64::max);
    let colours = [
        "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#000000", "#e377c2",
    ];
    let labels: Vec<String> = configs().into_iter().map(|c| c.label).collect();
    let mut s = String::new();
    writeln!(s, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="Helvetica, Arial, sans-serif" font-size="11">"#).unwrap();
    writeln!(s, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##).unwrap();
    writeln!(s, r##"<text x="{}" y="24" font-size="15" text-anchor="middle" fill="#222">Wavelengths per path: mean CIEDE2000 against render time, 128 × 128, 4–64 spp</text>"##, w / 2.0).unwrap();
    writeln!(s, r##"<text x="{}" y="42" text-anchor="middle" fill="#444">Reference: 16 visible-density wavelengths at {REFERENCE_SPP} spp (dashed: two such references' own difference). Both axes logarithmic.</text>"##, w / 2.0).unwrap();
    for (k, (scene, floor)) in floors.iter().enumerate() {
        let x0 = left + k as f64 * (pw + gap);
        let px = |t: f64| x0 + (t.log10() - x_lo) / (x_hi - x_lo) * pw;
        let py = |e: f64| top + (y_hi - e.log10()) / (y_hi - y_lo) * ph;
        writeln!(s, r##"<text x="{}" y="{}" text-anchor="middle" font-size="13" fill="#222">{scene}</text>"##, x0 + pw / 2.0, top - 10.0).unwrap();
        writeln!(
            s,
            r##"<rect x="{x0}" y="{top}" width="{pw}" height="{ph}" fill="none" stroke="#888"/>"##
        )
        .unwrap();
        for e in (x_lo as i32)..=(x_hi as i32) {
            let x = px(10f64.powi(e));
            writeln!(s, r##"<line x1="{x}" y1="{top}" x2="{x}" y2="{}" stroke="#eee"/><text x="{x}" y="{}" text-anchor="middle" fill="#444">{} s</text>"##, top + ph, top + ph + 16.0, 10f64.powi(e)).unwrap();
        }
        for e in (y_lo as i32)..=(y_hi as i32) {
            let y = py(10f64.powi(e));
            writeln!(s, r##"<line x1="{x0}" y1="{y}" x2="{}" y2="{y}" stroke="#eee"/><text x="{}" y="{}" text-anchor="end" fill="#444">{}</text>"##, x0 + pw, x0 - 6.0, y + 4.0, 10f64.powi(e)).unwrap();
        }
        if *floor > 10f64.powf(y_lo) {
            let y = py(*floor);
            writeln!(s, r##"<line x1="{x0}" y1="{y}" x2="{}" y2="{y}" stroke="#999" stroke-dasharray="5,4"/>"##, x0 + pw).unwrap();
        }
        writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="middle" fill="#222">seconds (2 threads)</text>"##,
            x0 + pw / 2.0,
            top + ph + 34.0
        )
        .unwrap();
        if k == 0 {
            writeln!(s, r##"<text x="{}" y="{}" text-anchor="middle" fill="#222" transform="rotate(-90 {} {})">mean ΔE00</text>"##, x0 - 48.0, top + ph / 2.0, x0 - 48.0, top + ph / 2.0).unwrap();
        }
        for (i, label) in labels.iter().enumerate() {
            let pts: Vec<&Point> = points
                .iter()
                .filter(|p| p.scene == *scene && &p.label == label)
                .collect();
            let path: Vec<String> = pts
                .iter()
                .map(|p| format!("{:.1},{:.1}", px(p.seconds), py(p.de)))
                .collect();
            let width = if label == "adaptive" { 2.5 } else { 1.5 };
            let dash = if label == "RGB" {
                r#" stroke-dasharray="6,3""#
            } else {
                ""
            };
            writeln!(
                s,
                r##"<polyline points="{}" fill="none" stroke="{}" stroke-width="{width}"{dash}/>"##,
                path.join(" "),
                colours[i % colours.len()]
            )
            .unwrap();
            for p in pts {
                writeln!(s, r##"<circle cx="{:.1}" cy="{:.1}" r="2.5" fill="{}"><title>{} {} spp: {:.3} s, ΔE00 {:.4} ({})</title></circle>"##, px(p.seconds), py(p.de), colours[i % colours.len()], display(label), p.spp, p.seconds, p.de, p.plan).unwrap();
            }
        }
    }
    let lx = left + 2.0 * pw + gap + 20.0;
    for (i, label) in labels.iter().enumerate() {
        let y = top + 20.0 + 18.0 * i as f64;
        let width = if label == "adaptive" { 2.5 } else { 2.0 };
        let dash = if label == "RGB" {
            r#" stroke-dasharray="6,3""#
        } else {
            ""
        };
        writeln!(s, r##"<line x1="{lx}" y1="{y}" x2="{}" y2="{y}" stroke="{}" stroke-width="{width}"{dash}/><text x="{}" y="{}" fill="#222">{}</text>"##, lx + 22.0, colours[i % colours.len()], lx + 28.0, y + 4.0, display(label)).unwrap();
    }
    s.push_str("</svg>\n");
    s
}
