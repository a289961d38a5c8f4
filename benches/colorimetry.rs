//! Criterion benchmarks of spectrum → XYZ: one spectrum (the whole call, and
//! the weighted sum alone), and a batch of 10,000 reflectances on 471
//! wavelengths. `cargo bench --bench colorimetry`; the same inputs against
//! colour-science: `python3 python-check/speed.py`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use tristimulus::colorimetry::integration::{Weights, rows_to_xyz};
use tristimulus::colorimetry::{Method, Normalisation, Observer, sd_to_xyz};
use tristimulus::spectrum::{SpectralShape, Spectrum};

#[path = "../examples/support/mod.rs"]
mod support;
use support::reflectances;

fn one_spectrum(c: &mut Criterion) {
    let observer = Observer::cie1931_2();
    let d65 = Spectrum::named("D65").unwrap();
    let patch = Spectrum::named("colorchecker-ohta/dark skin").unwrap();
    let on_grid = patch.align(SpectralShape::CIE_FULL, None, None).unwrap();
    let mut group = c.benchmark_group("sd_to_xyz, CIE 1931 2°, D65");
    group.bench_function("integration, 471 samples (weights each call)", |b| {
        b.iter(|| {
            sd_to_xyz(
                black_box(&on_grid),
                &observer,
                Some(&d65),
                Method::Integration,
                Normalisation::PerfectDiffuser,
            )
            .unwrap()
        })
    });
    group.bench_function("integration, 5 nm patch aligned each call", |b| {
        b.iter(|| {
            sd_to_xyz(
                black_box(&patch),
                &observer,
                Some(&d65),
                Method::Integration,
                Normalisation::PerfectDiffuser,
            )
            .unwrap()
        })
    });
    group.bench_function("ASTM E308, 5 nm patch", |b| {
        b.iter(|| {
            sd_to_xyz(
                black_box(&patch),
                &observer,
                Some(&d65),
                Method::AstmE308,
                Normalisation::PerfectDiffuser,
            )
            .unwrap()
        })
    });
    let weights = Weights::new(&observer, Some(&d65), Normalisation::PerfectDiffuser).unwrap();
    group.bench_function("weighted sum alone, 471 samples", |b| {
        b.iter(|| weights.apply(black_box(on_grid.values())))
    });
    group.finish();
}

fn batch(c: &mut Criterion) {
    let observer = Observer::cie1931_2();
    let d65 = Spectrum::named("D65").unwrap();
    let weights = Weights::new(&observer, Some(&d65), Normalisation::PerfectDiffuser).unwrap();
    let data = reflectances(10_000, 471);
    let rows: Vec<&[f64]> = data.iter().map(Vec::as_slice).collect();
    let mut group = c.benchmark_group("batch 10,000 × 471");
    group.throughput(Throughput::Elements(10_000));
    group.sample_size(20);
    group.bench_function("rows_to_xyz (checks, rayon)", |b| {
        b.iter(|| rows_to_xyz(&weights, black_box(&rows)).unwrap())
    });
    group.bench_function("Weights::apply, one thread", |b| {
        b.iter(|| rows.iter().map(|r| weights.apply(r)).collect::<Vec<_>>())
    });
    group.finish();
    // The same work on 100 spectra (377 KB, inside the 2 MB L2 per core):
    // the gap to the 10,000 (38 MB, from L3) is the cost of bringing the
    // data in.
    let mut group = c.benchmark_group("batch 100 × 471 (in L2)");
    group.throughput(Throughput::Elements(100));
    group.bench_function("Weights::apply, one thread", |b| {
        b.iter(|| {
            rows[..100]
                .iter()
                .map(|r| weights.apply(r))
                .collect::<Vec<_>>()
        })
    });
    group.finish();
}

criterion_group!(benches, one_spectrum, batch);
criterion_main!(benches);
