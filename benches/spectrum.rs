//! Criterion benchmarks of the spectrum operations: resampling by each
//! interpolator, aligning an illuminant to the CIE 1931 observer's shape,
//! blackbody spectra, the D-series, and CSV parsing.
//!
//! `cargo bench --bench spectrum`. The same operations are timed against
//! colour-science in one script by `python3 python-check/speed.py`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use tristimulus::spectrum::io::{parse_csv, write_csv};
use tristimulus::spectrum::{Interpolator, MultiSpectrum, SpectralShape, Spectrum, daylight};
use tristimulus::xyz::Xy;

fn resampling(c: &mut Criterion) {
    let patch = Spectrum::named("colorchecker-ohta/dark skin").unwrap();
    let one_nm = SpectralShape::new(380.0, 780.0, 1.0).unwrap();
    let mut group = c.benchmark_group("interpolate 380–780 nm, 5 nm → 1 nm (401 points)");
    for kind in [
        Interpolator::Linear,
        Interpolator::Sprague,
        Interpolator::CubicSpline,
    ] {
        group.bench_function(kind.name(), |b| {
            b.iter(|| patch.interpolate(black_box(one_nm), Some(kind)).unwrap())
        });
    }
    group.finish();

    let d65 = Spectrum::named("D65").unwrap();
    let cie = SpectralShape::CIE_FULL;
    c.bench_function("align D65 to 360–830 nm at 1 nm", |b| {
        b.iter(|| d65.align(black_box(cie), None, None).unwrap())
    });
    let cmfs = MultiSpectrum::named("cie1931-2").unwrap();
    let five = SpectralShape::new(360.0, 830.0, 5.0).unwrap();
    c.bench_function("CIE 1931 CMFs 1 nm → 5 nm (Sprague, 3 columns)", |b| {
        b.iter(|| cmfs.interpolate(black_box(five), None).unwrap())
    });
    c.bench_function("value_at one wavelength (Sprague, 471 samples)", |b| {
        let ybar = cmfs.column(1).unwrap();
        b.iter(|| ybar.value_at(black_box(555.5)).unwrap())
    });
}

fn sources(c: &mut Criterion) {
    let cie = SpectralShape::CIE_FULL;
    c.bench_function("blackbody 6500 K, 471 wavelengths", |b| {
        b.iter(|| Spectrum::blackbody(black_box(6500.0), cie).unwrap())
    });
    c.bench_function("D-series from xy (107 wavelengths)", |b| {
        b.iter(|| {
            daylight::d_series_from_xy(black_box(Xy::new(0.3127, 0.329)), true, None).unwrap()
        })
    });
}

fn csv(c: &mut Criterion) {
    let cmfs = MultiSpectrum::named("cie1931-2").unwrap();
    let mut text = Vec::new();
    write_csv(&mut text, &cmfs).unwrap();
    let text = String::from_utf8(text).unwrap();
    c.bench_function("parse CSV, 471 rows × 3 spectra", |b| {
        b.iter(|| parse_csv(black_box(&text), "bench").unwrap())
    });
}

criterion_group!(benches, resampling, sources, csv);
criterion_main!(benches);
