//! Property tests: what each interpolator reproduces exactly, what the
//! reshaping methods keep, Planck's law against Wien's displacement law, and
//! the CSV round trip.
//!
//! Tolerances are multiples of machine epsilon times the magnitude of the
//! numbers involved; each constant says why it is that size and what was
//! measured (20 000 random cases per property, release build).

use proptest::prelude::*;
use tristimulus::spectrum::blackbody::{
    PlanckConstants, blackbody, spectral_radiance, wien_peak_nm,
};
use tristimulus::spectrum::io::{parse_csv, write_csv};
use tristimulus::spectrum::{Extrapolator, Interpolator, MultiSpectrum, SpectralShape, Spectrum};

const EPS: f64 = f64::EPSILON;

/// Linear interpolation of a straight line `a + b·λ`: the slope and the
/// evaluation each round once or twice, so the error is a few ulps of the
/// largest term, `|a| + |b|·λ_max`. Measured: at most 1.8 ulps.
const LINEAR_ULPS: f64 = 4.0;

/// Sprague on a polynomial of degree ≤ 4 in `u ∈ [−1, 1]`: each of the five
/// coefficients a1..a5 is a six-term sum with weights up to 126/24, so the
/// rounding error is some tens of ulps of `Σ|c_k|` (which bounds the
/// samples). Measured: at most 7.9 ulps.
const SPRAGUE_ULPS: f64 = 32.0;

/// Not-a-knot spline on a cubic in `u ∈ [−1, 1]`: a tridiagonal solve whose
/// conditioning grows with the ratio of neighbouring gaps (up to 20 here).
/// Measured: at most 2.6 ulps of `Σ|c_k|` on regular knots, 11.5 on
/// irregular ones.
const SPLINE_ULPS: f64 = 64.0;

/// Sprague reproduces polynomials up to this degree on its interior
/// intervals. Determined by experiment: degrees 0–4 come back to roundoff
/// (≤ 8 ulps), degree 5 is off by about 6e-3 of `Σ|c_k|` (see
/// `sprague_does_not_reproduce_quintics`), as expected from its
/// five-point central-difference derivatives.
const SPRAGUE_EXACT_DEGREE: usize = 4;

/// 128 cases per property keeps the file well under a second in debug;
/// `PROPTEST_CASES=20000 cargo test --release --test properties` digs deeper.
fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(128);
    ProptestConfig {
        cases,
        ..ProptestConfig::default()
    }
}

/// Strictly increasing wavelengths from 100–900 nm with gaps of 0.01–50 nm.
fn irregular_wavelengths(n: std::ops::Range<usize>) -> impl Strategy<Value = Vec<f64>> {
    (100.0f64..900.0, prop::collection::vec(0.01f64..50.0, n)).prop_map(|(start, gaps)| {
        let mut w = vec![start];
        for g in gaps {
            let next = w[w.len() - 1] + g;
            w.push(next);
        }
        w
    })
}

/// Regular wavelengths whose differences are bit-for-bit equal (integer start,
/// binary-exact step), as Sprague requires.
fn regular_wavelengths(n: std::ops::Range<usize>) -> impl Strategy<Value = Vec<f64>> {
    (
        300u32..500,
        prop::sample::select(vec![0.5, 1.0, 2.0, 5.0, 10.0, 20.0]),
        n,
    )
        .prop_map(|(start, step, n)| (0..n).map(|i| f64::from(start) + i as f64 * step).collect())
}

/// A spectrum's wavelengths and as many values.
fn samples(
    wavelengths: impl Strategy<Value = Vec<f64>>,
) -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    wavelengths.prop_flat_map(|w| {
        let n = w.len();
        (Just(w), prop::collection::vec(-1e6f64..1e6, n))
    })
}

/// `Σ c_k u^k` with `u = (λ − mid)/half`, by Horner's rule.
fn polynomial(c: &[f64], mid: f64, half: f64, lambda: f64) -> f64 {
    let u = (lambda - mid) / half;
    c.iter().rev().fold(0.0, |acc, &ck| acc * u + ck)
}

fn assert_samples_reproduced(w: &[f64], v: &[f64], kind: Interpolator) {
    let s = Spectrum::new(w.to_vec(), v.to_vec())
        .unwrap()
        .with_interpolator(kind);
    let got = s.sample(w).unwrap();
    for (i, (g, e)) in got.iter().zip(v).enumerate() {
        assert_eq!(
            g.to_bits(),
            e.to_bits(),
            "{kind:?} at {} nm (sample {i}): {g} != {e}",
            w[i]
        );
    }
}

proptest! {
    #![proptest_config(config())]

    // (a) Every interpolator passes through its samples bit for bit.

    #[test]
    fn linear_passes_through_its_samples((w, v) in samples(irregular_wavelengths(1..40))) {
        assert_samples_reproduced(&w, &v, Interpolator::Linear);
    }

    #[test]
    fn sprague_passes_through_its_samples((w, v) in samples(regular_wavelengths(6..40))) {
        assert_samples_reproduced(&w, &v, Interpolator::Sprague);
    }

    #[test]
    fn cubic_spline_passes_through_its_samples((w, v) in samples(irregular_wavelengths(3..40))) {
        assert_samples_reproduced(&w, &v, Interpolator::CubicSpline);
    }

    #[test]
    fn cie167_passes_through_its_samples_regular_or_not(
        (w, v) in prop_oneof![
            samples(regular_wavelengths(1..40)),
            samples(irregular_wavelengths(0..40)),
        ]
    ) {
        assert_samples_reproduced(&w, &v, Interpolator::Cie167);
    }

    // (b) Linear interpolation is exact on straight lines.

    #[test]
    fn linear_is_exact_on_straight_lines(
        w in irregular_wavelengths(1..30),
        a in -1e3f64..1e3,
        b in -10.0f64..10.0,
        fractions in prop::collection::vec(0.0f64..=1.0, 8),
    ) {
        let line = |x: f64| a + b * x;
        let s = Spectrum::new(w.clone(), w.iter().map(|&x| line(x)).collect())
            .unwrap()
            .with_interpolator(Interpolator::Linear);
        let (first, last) = s.range();
        let scale = a.abs() + b.abs() * last;
        for f in fractions {
            let q = first + f * (last - first);
            let (got, want) = (s.value_at(q).unwrap(), line(q));
            let tol = LINEAR_ULPS * EPS * scale;
            let diff = (got - want).abs();
            prop_assert!(diff <= tol, "at {q} nm: {got} vs {want}, |diff| {diff:e} > tol {tol:e}");
        }
    }

    // (c) Sprague reproduces polynomials of degree ≤ 4 on the intervals with
    // at least two real samples on each side. The two intervals at each end
    // lean on CIE 167's padding values, which are not polynomial-exact
    // (a quadratic is off there by about 7 % of its size), so they are left out.

    #[test]
    fn sprague_reproduces_quartics_on_interior_intervals(
        w in regular_wavelengths(8..40),
        c in prop::collection::vec(-1.0f64..1.0, 1..=SPRAGUE_EXACT_DEGREE + 1),
        fractions in prop::collection::vec(0.0f64..1.0, 3),
    ) {
        let n = w.len();
        let (mid, half) = ((w[0] + w[n - 1]) / 2.0, (w[n - 1] - w[0]) / 2.0);
        let p = |x: f64| polynomial(&c, mid, half, x);
        let s = Spectrum::new(w.clone(), w.iter().map(|&x| p(x)).collect())
            .unwrap()
            .with_interpolator(Interpolator::Sprague);
        let tol = SPRAGUE_ULPS * EPS * c.iter().map(|v| v.abs()).sum::<f64>();
        // Interval j is [w[j], w[j+1]]; its stencil is w[j−2..=j+3].
        for j in 2..=n - 4 {
            for &f in &fractions {
                let q = w[j] + f * (w[j + 1] - w[j]);
                let (got, want) = (s.value_at(q).unwrap(), p(q));
                let diff = (got - want).abs();
                prop_assert!(
                    diff <= tol,
                    "degree {} at {q} nm (interval {j} of {}): {got} vs {want}, |diff| {diff:e} > tol {tol:e}",
                    c.len() - 1,
                    n - 1
                );
            }
        }
    }

    // (d) The not-a-knot cubic spline reproduces cubics everywhere.

    #[test]
    fn cubic_spline_reproduces_cubics_on_regular_knots(
        w in regular_wavelengths(4..40),
        c in prop::collection::vec(-1.0f64..1.0, 4),
        fractions in prop::collection::vec(0.0f64..=1.0, 8),
    ) {
        assert_spline_reproduces_cubic(&w, &c, &fractions)?;
    }

    #[test]
    fn cubic_spline_reproduces_cubics_on_irregular_knots(
        start in 300.0f64..500.0,
        base in 0.5f64..10.0,
        // Gaps of 0.1–2 times `base`: neighbouring gaps differ up to 20-fold.
        ratios in prop::collection::vec(0.1f64..2.0, 3..40),
        c in prop::collection::vec(-1.0f64..1.0, 4),
        fractions in prop::collection::vec(0.0f64..=1.0, 8),
    ) {
        let mut w = vec![start];
        for r in ratios {
            let next = w[w.len() - 1] + base * r;
            w.push(next);
        }
        assert_spline_reproduces_cubic(&w, &c, &fractions)?;
    }

    // (e) Reshaping: interpolate stays in range, trim only cuts, the constant
    // extrapolator repeats the end values.

    #[test]
    fn interpolate_never_leaves_the_datas_range(
        // At least 4 samples, which the cubic spline needs.
        (w, v) in samples(irregular_wavelengths(3..30)),
        kind in prop::sample::select(vec![
            Interpolator::Linear,
            Interpolator::CubicSpline,
            Interpolator::Cie167,
        ]),
        start in 50.0f64..1500.0,
        span in 0.0f64..1500.0,
        interval in 0.1f64..50.0,
    ) {
        let s = Spectrum::new(w, v).unwrap();
        let (first, last) = s.range();
        let shape = SpectralShape::new(start, start + span, interval).unwrap();
        match s.interpolate(shape, Some(kind)) {
            Ok(r) => {
                prop_assert_eq!(r.wavelengths()[0], start.max(first));
                for &x in r.wavelengths() {
                    prop_assert!((first..=last).contains(&x), "{x} nm outside {first}–{last} nm");
                }
                prop_assert!(r.values().iter().all(|v| v.is_finite()));
            }
            Err(_) => prop_assert!(
                start > last || start + span < first,
                "{shape} overlaps {first}–{last} nm"
            ),
        }
    }

    #[test]
    fn trim_keeps_exactly_the_samples_within_bounds(
        (w, v) in samples(irregular_wavelengths(0..30)),
        start in 50.0f64..1500.0,
        span in 0.0f64..1500.0,
    ) {
        let s = Spectrum::new(w.clone(), v.clone()).unwrap();
        let end = start + span;
        let shape = SpectralShape::new(start, end, 1.0).unwrap();
        let kept: Vec<(f64, f64)> = w.iter().copied().zip(v.iter().copied())
            .filter(|(x, _)| (start..=end).contains(x))
            .collect();
        match s.trim(shape) {
            Ok(t) => {
                let got: Vec<(f64, f64)> = t
                    .wavelengths()
                    .iter()
                    .copied()
                    .zip(t.values().iter().copied())
                    .collect();
                prop_assert_eq!(got, kept);
            }
            Err(_) => prop_assert!(
                kept.is_empty(),
                "trim failed though {} samples lie in {shape}",
                kept.len()
            ),
        }
    }

    #[test]
    fn constant_extrapolation_repeats_the_end_values(
        (w, v) in samples(irregular_wavelengths(0..20)),
        below in 0.0f64..100.0,
        above in 0.0f64..100.0,
    ) {
        let s = Spectrum::new(w.clone(), v.clone()).unwrap();
        let (first, last) = s.range();
        let shape = SpectralShape::new((first - below).max(1.0), last + above, 5.0).unwrap();
        let e = s.extrapolate(shape, Some(Extrapolator::Constant)).unwrap();
        let lo = e.wavelengths().partition_point(|&x| x < first);
        prop_assert_eq!(&e.wavelengths()[lo..lo + w.len()], &w[..]);
        prop_assert_eq!(&e.values()[lo..lo + v.len()], &v[..]);
        prop_assert!(e.values()[..lo].iter().all(|&x| x == v[0]));
        prop_assert!(e.values()[lo + v.len()..].iter().all(|&x| x == v[v.len() - 1]));
        // value_at beyond the ends gives the same.
        let s = s.with_extrapolator(Extrapolator::Constant);
        prop_assert_eq!(s.value_at(first - below - 1.0).unwrap(), v[0]);
        prop_assert_eq!(s.value_at(last + above + 1.0).unwrap(), v[v.len() - 1]);
    }

    // (f) Planck's law.

    #[test]
    fn blackbody_peak_is_within_one_grid_step_of_wien(
        t_k in 300.0f64..30000.0,
        steps in 50usize..400,
        constants in prop::sample::select(vec![
            PlanckConstants::CIE_015,
            PlanckConstants::CODATA_2018,
            PlanckConstants { n: 1.00028, ..PlanckConstants::CIE_015 },
        ]),
    ) {
        let peak = wien_peak_nm(t_k, &constants).unwrap();
        let step = 1.5 * peak / steps as f64;
        let shape = SpectralShape::new(0.5 * peak, 2.0 * peak, step).unwrap();
        let (at, _) = blackbody(t_k, shape, &constants).unwrap().peak();
        let grid_step = shape.effective_interval();
        prop_assert!(
            (at - peak).abs() <= grid_step,
            "{t_k} K: sampled peak {at} nm, Wien {peak} nm, step {grid_step} nm"
        );
    }

    #[test]
    fn radiance_increases_with_temperature_at_every_wavelength(
        lambda_nm in 100.0f64..20000.0,
        t_k in 300.0f64..50000.0,
        ratio in 1.001f64..2.0,
    ) {
        let cooler = spectral_radiance(lambda_nm, t_k).unwrap();
        let hotter = spectral_radiance(lambda_nm, t_k * ratio).unwrap();
        prop_assert!(
            cooler > 0.0 && hotter > cooler,
            "{lambda_nm} nm: {cooler} at {t_k} K, {hotter} at {} K",
            t_k * ratio
        );
    }

    #[test]
    fn blackbody_spectra_are_ordered_by_temperature(
        t_k in 1000.0f64..20000.0,
        ratio in 1.001f64..2.0,
    ) {
        let shape = SpectralShape::new(200.0, 3000.0, 10.0).unwrap();
        let cooler = Spectrum::blackbody(t_k, shape).unwrap();
        let hotter = Spectrum::blackbody(t_k * ratio, shape).unwrap();
        for ((w, c), h) in cooler.wavelengths().iter().zip(cooler.values()).zip(hotter.values()) {
            prop_assert!(h > c, "{w} nm: {h} at {} K not above {c} at {t_k} K", t_k * ratio);
        }
    }

    // (g) CSV write → parse is bit-exact.

    #[test]
    fn csv_round_trip_is_bit_exact(
        (w, columns) in csv_spectra(),
        labels_seed in prop::collection::vec("[A-Za-z][A-Za-z0-9_ ,\"]{0,6}[A-Za-z0-9]", 4),
    ) {
        // Distinct labels that need quoting when they hold `,` or `"`.
        let labels: Vec<String> = (0..columns.len())
            .map(|j| format!("{}{j}", labels_seed[j]))
            .collect();
        let written = MultiSpectrum::new(w, columns, labels).unwrap();
        let mut out = Vec::new();
        write_csv(&mut out, &written).unwrap();
        let text = String::from_utf8(out).unwrap();
        let read = parse_csv(&text, "round-trip.csv").unwrap();
        prop_assert_eq!(read.labels(), written.labels());
        prop_assert_eq!(bits(read.wavelengths()), bits(written.wavelengths()));
        for j in 0..written.n_columns() {
            prop_assert_eq!(
                bits(read.values(j).unwrap()),
                bits(written.values(j).unwrap()),
                "column {}:\n{}",
                j,
                text
            );
        }
    }
}

fn assert_spline_reproduces_cubic(
    w: &[f64],
    c: &[f64],
    fractions: &[f64],
) -> Result<(), TestCaseError> {
    let n = w.len();
    let (mid, half) = ((w[0] + w[n - 1]) / 2.0, (w[n - 1] - w[0]) / 2.0);
    let p = |x: f64| polynomial(c, mid, half, x);
    let s = Spectrum::new(w.to_vec(), w.iter().map(|&x| p(x)).collect())
        .unwrap()
        .with_interpolator(Interpolator::CubicSpline);
    let tol = SPLINE_ULPS * EPS * c.iter().map(|v| v.abs()).sum::<f64>();
    for &f in fractions {
        let q = w[0] + f * (w[n - 1] - w[0]);
        let (got, want) = (s.value_at(q).unwrap(), p(q));
        prop_assert!(
            (got - want).abs() <= tol,
            "{n} knots, at {q} nm: {got} vs {want}, |diff| {} > tol {tol}",
            (got - want).abs()
        );
    }
    Ok(())
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Any finite f64 with either sign, weighted towards the extremes the CSV
/// writer switches notation for: subnormals, tiny, huge, and the limits.
fn csv_value() -> impl Strategy<Value = f64> {
    use prop::num::f64 as f;
    prop_oneof![
        f::POSITIVE | f::NEGATIVE | f::NORMAL | f::SUBNORMAL | f::ZERO,
        -1e3f64..1e3,
        1e-310f64..1e-290,
        1e290f64..f64::MAX,
        prop::sample::select(vec![
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            f64::MIN,
            -0.0,
            1e-5,
            9.999999999999999e-6,
            1e16,
            9999999999999998.0,
            0.1,
        ]),
    ]
}

/// Strictly increasing positive wavelengths (tiny to huge) and 1–4 value
/// columns.
fn csv_spectra() -> impl Strategy<Value = (Vec<f64>, Vec<Vec<f64>>)> {
    use prop::num::f64 as f;
    let wavelength = prop_oneof![f::POSITIVE | f::NORMAL | f::SUBNORMAL, 100.0f64..1000.0,];
    (prop::collection::vec(wavelength, 1..12), 1usize..=4).prop_flat_map(|(mut w, k)| {
        w.sort_by(f64::total_cmp);
        w.dedup();
        let n = w.len();
        (
            Just(w),
            prop::collection::vec(prop::collection::vec(csv_value(), n), k),
        )
    })
}

#[test]
fn sprague_does_not_reproduce_quintics() {
    // Pins that degree 4 is the limit: u⁵ on 12 samples at 5 nm is off by far
    // more than roundoff on an interior interval.
    let w: Vec<f64> = (0..12).map(|i| 500.0 + 5.0 * f64::from(i)).collect();
    let (mid, half) = (527.5, 27.5);
    let c = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    let p = |x: f64| polynomial(&c, mid, half, x);
    let s = Spectrum::new(w.clone(), w.iter().map(|&x| p(x)).collect())
        .unwrap()
        .with_interpolator(Interpolator::Sprague);
    // Interior intervals 2..=8 of 11, at 1, 2, 3 and 4 nm into each.
    let mut worst: f64 = 0.0;
    for &left in &w[2..=8] {
        for k in 1..5 {
            let q = left + f64::from(k);
            worst = worst.max((s.value_at(q).unwrap() - p(q)).abs());
        }
    }
    assert!(worst > 1e-6, "quintic reproduced to {worst}");
}
