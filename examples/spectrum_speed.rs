//! Times the spectrum operations that `python-check/speed.py` also times in
//! colour-science, on the same inputs, and prints one JSON object of
//! nanoseconds per call (the best of several repeats).
//!
//! Run through the script, which puts the two side by side:
//! `python3 python-check/speed.py`. Alone: `cargo run --release --example spectrum_speed`.

use std::hint::black_box;

use tristimulus::colorimetry::integration::{Weights, rows_to_xyz};
use tristimulus::colorimetry::{Method, Normalisation, Observer, sd_to_xyz};
use tristimulus::spectrum::{Interpolator, SpectralShape, Spectrum, blackbody, daylight};
use tristimulus::xyz::Xy;

#[path = "support/mod.rs"]
mod support;

/// Nanoseconds per call of `f`: the best of 7 batches of about 20 ms.
fn time(f: impl FnMut()) -> f64 {
    support::best_ns_per_call(7, f)
}

fn main() -> tristimulus::Result<()> {
    let patch = Spectrum::named("colorchecker-ohta/dark skin")?;
    let d65 = Spectrum::named("D65")?;
    let one_nm = SpectralShape::new(380.0, 780.0, 1.0)?;
    let full = SpectralShape::new(360.0, 830.0, 1.0)?;
    // The same irregular spectrum speed.py builds: 60 samples, 380–780 nm.
    let irregular_w: Vec<f64> = (0..60)
        .map(|i| 380.0 + 400.0 * (i as f64 / 59.0).powf(1.3))
        .collect();
    let irregular_v: Vec<f64> = irregular_w
        .iter()
        .map(|w| 0.5 + 0.4 * ((w - 380.0) / 50.0).sin())
        .collect();
    let irregular = Spectrum::new(irregular_w, irregular_v)?;

    // Spectrum → XYZ: one reflectance on the observer's 471 wavelengths under
    // the D65 table (aligned to the observer inside every call, as
    // colour-science with caching off does), and 10,000 of them at once.
    let observer = Observer::cie1931_2();
    let on_grid = patch.align(full, None, None)?;
    let batch = support::reflectances(10_000, 471);
    let rows: Vec<&[f64]> = batch.iter().map(Vec::as_slice).collect();
    let sd_to_xyz_ns = time(|| {
        black_box(
            sd_to_xyz(
                black_box(&on_grid),
                &observer,
                Some(&d65),
                Method::Integration,
                Normalisation::PerfectDiffuser,
            )
            .unwrap(),
        );
    });
    let batch_ns = time(|| {
        let weights = Weights::new(&observer, Some(&d65), Normalisation::PerfectDiffuser).unwrap();
        black_box(rows_to_xyz(&weights, black_box(&rows)).unwrap());
    }) / 10_000.0;

    let results = [
        ("sd_to_xyz_integration_471", sd_to_xyz_ns),
        ("msds_to_xyz_10000x471_per_spectrum", batch_ns),
        (
            "sprague_5nm_to_1nm",
            time(|| {
                black_box(patch.interpolate(black_box(one_nm), None).unwrap());
            }),
        ),
        (
            "cubic_irregular60_to_1nm",
            time(|| {
                black_box(
                    irregular
                        .interpolate(black_box(one_nm), Some(Interpolator::CubicSpline))
                        .unwrap(),
                );
            }),
        ),
        (
            "linear_align_d65_360_830",
            time(|| {
                black_box(d65.align(black_box(full), None, None).unwrap());
            }),
        ),
        (
            "blackbody_6500k_360_830",
            time(|| {
                black_box(Spectrum::blackbody(black_box(6500.0), full).unwrap());
            }),
        ),
        (
            "d_series_from_xy",
            time(|| {
                black_box(
                    daylight::d_series_from_xy(black_box(Xy::new(0.3127, 0.329)), true, None)
                        .unwrap(),
                );
            }),
        ),
        (
            "planck_law_one_value",
            time(|| {
                black_box(
                    blackbody::planck_law(
                        black_box(555e-9),
                        6500.0,
                        &blackbody::PlanckConstants::CIE_015,
                    )
                    .unwrap(),
                );
            }),
        ),
    ];
    let body: Vec<String> = results
        .iter()
        .map(|(name, ns)| format!("\"{name}\": {ns:.1}"))
        .collect();
    println!("{{{}}}", body.join(", "));
    Ok(())
}
