//! Bulk colour conversion: speed against palette in the same process, and
//! the f32 paths' accuracy against the f64 reference over every 8-bit sRGB
//! colour. `cargo run --release --example bulk_speed`
//!
//! Prints ns per pixel (best of several batches) on 1,000,000 pixels, one
//! thread and all threads, for tristimulus and palette, and the ratio; with
//! `--json`, one JSON object of the same figures (python-check/speed.py
//! reads it to set colour-science's times beside them). The criterion
//! version of the same cases is `cargo bench --bench models`.

use palette::color_difference::ImprovedCiede2000;
use palette::{FromColor, IntoColor, Lab as PLab, Srgb, white_point::D65};
use tristimulus::difference::{Method, delta_e_many};
use tristimulus::models::bulk::{SrgbToLab, XyzToLab};
use tristimulus::models::lab::{Lab, xyz_to_lab};
use tristimulus::models::rgb::RgbSpace;
use tristimulus::xyz::Xy;

#[path = "support/mod.rs"]
mod support;
use support::{best_ns_per_call, pixels_u8};

const N: usize = 1_000_000;

static JSON: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

fn one_thread<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(f)
}

fn report(name: &str, ours: f64, theirs: Option<f64>) {
    if JSON.load(std::sync::atomic::Ordering::Relaxed) {
        return;
    }
    match theirs {
        Some(t) => println!(
            "{name:<48} {ours:>8.2} ns   palette {t:>8.2} ns   {:>6.1}x",
            t / ours
        ),
        None => println!("{name:<48} {ours:>8.2} ns"),
    }
}

fn main() {
    let json = std::env::args().any(|a| a == "--json");
    JSON.store(json, std::sync::atomic::Ordering::Relaxed);
    let mut figures: Vec<(&str, f64)> = Vec::new();
    let white = Xy::new(0.3127, 0.329).to_xyz();
    let src = pixels_u8(N);
    let k = SrgbToLab::new(white);
    let mut out32 = vec![[0f32; 3]; N];

    // Accuracy of the u8 → Lab f32 path over all 2^24 colours.
    let all: Vec<[u8; 3]> = (0..1u32 << 24)
        .map(|i| [(i >> 16) as u8, (i >> 8) as u8, i as u8])
        .collect();
    let mut lab_all = vec![[0f32; 3]; all.len()];
    k.u8_to_f32(&all, &mut lab_all).unwrap();
    let srgb = RgbSpace::srgb();
    let mut worst = [0f64; 3];
    for (p, l) in all.iter().zip(&lab_all) {
        let r = xyz_to_lab(
            srgb.rgb_to_xyz(p.map(|v| f64::from(v) / 255.0), true),
            white,
        );
        for (c, want) in [r.l, r.a, r.b].into_iter().enumerate() {
            worst[c] = worst[c].max((f64::from(l[c]) - want).abs());
        }
    }
    figures.extend([
        ("max_abs_dl_u8_f32", worst[0]),
        ("max_abs_da_u8_f32", worst[1]),
        ("max_abs_db_u8_f32", worst[2]),
    ]);
    if !json {
        println!(
            "sRGB u8 -> Lab f32 over all 16,777,216 colours: max |dL| {:.2e}, |da| {:.2e}, |db| {:.2e} against the f64 reference",
            worst[0], worst[1], worst[2]
        );
    }

    let ns = |f: &mut dyn FnMut()| best_ns_per_call(5, f) / N as f64;
    let ours1 = one_thread(|| ns(&mut || k.u8_to_f32(&src, &mut out32).unwrap()));
    let ours_all = ns(&mut || k.u8_to_f32(&src, &mut out32).unwrap());
    let theirs = ns(&mut || {
        for (p, o) in src.iter().zip(out32.iter_mut()) {
            let lab: PLab<D65, f32> = Srgb::new(p[0], p[1], p[2])
                .into_linear::<f32>()
                .into_color();
            *o = [lab.l, lab.a, lab.b];
        }
    });
    report("sRGB u8 -> Lab f32, one thread", ours1, Some(theirs));
    figures.extend([
        ("srgb8_lab_f32_1t", ours1),
        ("palette_srgb8_lab_table", theirs),
    ]);
    let theirs_format = ns(&mut || {
        for (p, o) in src.iter().zip(out32.iter_mut()) {
            let lab: PLab<D65, f32> = Srgb::new(p[0], p[1], p[2])
                .into_format::<f32>()
                .into_linear()
                .into_color();
            *o = [lab.l, lab.a, lab.b];
        }
    });
    report(
        "  against palette's into_format::<f32>() path",
        ours1,
        Some(theirs_format),
    );
    figures.push(("palette_srgb8_lab_into_format", theirs_format));
    report("sRGB u8 -> Lab f32, all threads", ours_all, Some(theirs));
    figures.push(("srgb8_lab_f32_all", ours_all));

    let src64: Vec<[f64; 3]> = src
        .iter()
        .map(|p| p.map(|v| f64::from(v) / 255.0))
        .collect();
    let mut out64 = vec![[0f64; 3]; N];
    let ours1 = one_thread(|| ns(&mut || k.f64_to_f64(&src64, &mut out64).unwrap()));
    let theirs = ns(&mut || {
        for (p, o) in src64.iter().zip(out64.iter_mut()) {
            let lab: PLab<D65, f64> = Srgb::new(p[0], p[1], p[2])
                .into_linear::<f64>()
                .into_color();
            *o = [lab.l, lab.a, lab.b];
        }
    });
    report("sRGB f64 -> Lab f64, one thread", ours1, Some(theirs));
    figures.extend([("srgb_f64_lab_1t", ours1), ("palette_srgb_f64_lab", theirs)]);
    let decode = tristimulus::models::bulk::RgbTransform::to_xyz(&srgb, true);
    let ours_decode = one_thread(|| ns(&mut || decode.f64_to_f64(&src64, &mut out64).unwrap()));
    report(
        "sRGB f64 -> XYZ f64 (decoding), one thread",
        ours_decode,
        None,
    );
    figures.push(("srgb_f64_xyz_1t", ours_decode));

    let xyz: Vec<[f64; 3]> = src64
        .iter()
        .map(|p| srgb.rgb_to_xyz(*p, true).to_array())
        .collect();
    let kx = XyzToLab::new(white);
    let ours1 = one_thread(|| ns(&mut || kx.f64_to_f64(&xyz, &mut out64).unwrap()));
    let theirs = ns(&mut || {
        for (p, o) in xyz.iter().zip(out64.iter_mut()) {
            let lab = PLab::<D65, f64>::from_color(palette::Xyz::<D65, f64>::new(p[0], p[1], p[2]));
            *o = [lab.l, lab.a, lab.b];
        }
    });
    report("XYZ f64 -> Lab f64, one thread", ours1, Some(theirs));
    figures.extend([("xyz_lab_f64_1t", ours1), ("palette_xyz_lab_f64", theirs)]);

    let labs: Vec<Lab> = out64.iter().map(|l| Lab::new(l[0], l[1], l[2])).collect();
    let mut others = labs.clone();
    others.rotate_left(1);
    let mut de = vec![0f64; N];
    let method = Method::Ciede2000 {
        k_l: 1.0,
        k_c: 1.0,
        k_h: 1.0,
    };
    let ours1 = one_thread(|| ns(&mut || delta_e_many(&labs, &others, method, &mut de).unwrap()));
    let ours_all = ns(&mut || delta_e_many(&labs, &others, method, &mut de).unwrap());
    let theirs = ns(&mut || {
        for ((a, b), d) in labs.iter().zip(&others).zip(de.iter_mut()) {
            let (p, q) = (
                PLab::<D65, f64>::new(a.l, a.a, a.b),
                PLab::<D65, f64>::new(b.l, b.a, b.b),
            );
            *d = p.improved_difference(q);
        }
    });
    report("CIEDE2000 per pair, one thread", ours1, Some(theirs));
    report("CIEDE2000 per pair, all threads", ours_all, Some(theirs));
    figures.extend([
        ("ciede2000_1t", ours1),
        ("ciede2000_all", ours_all),
        ("palette_ciede2000", theirs),
    ]);
    if json {
        let body: Vec<String> = figures
            .iter()
            .map(|(k, v)| format!("\"{k}\": {v}"))
            .collect();
        println!("{{{}}}", body.join(", "));
    }
}
