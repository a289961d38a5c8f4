//! Spectrum → XYZ: golden white points, the perfect diffuser, and the bad
//! input the colorimetry functions must refuse.

use tristimulus::colorimetry::photometry::{Vision, luminous_efficacy, luminous_flux};
use tristimulus::colorimetry::{K_M, Method, Normalisation, Observer, sd_to_xyz};
use tristimulus::spectrum::{SpectralShape, Spectrum};

/// CIE 015:2018 Table 3 publishes the illuminants' chromaticities to 5
/// decimals (±5e-6) without saying over which range and interval they were
/// summed. Computed here by 1 nm integration over 360–830 nm the largest
/// miss is 1.9e-5 (A's y: 0.407431 against 0.40745), with A's table ending
/// at 780 nm and held constant to 830 nm; 5 nm summation over 380–780 nm
/// lands within 1e-5 of all three. The test allows rounding plus that miss.
const PUBLISHED_5DP_ANY_METHOD: f64 = 2.5e-5;

/// The perfect diffuser, 1 at every 5 nm from 360 to 830 nm.
fn white(illuminant: &str, observer: &Observer, method: Method) -> tristimulus::xyz::Xyz {
    let one = Spectrum::from_fn(SpectralShape::new(360.0, 830.0, 5.0).unwrap(), |_| 1.0).unwrap();
    let s = Spectrum::named(illuminant).unwrap();
    sd_to_xyz(
        &one,
        observer,
        Some(&s),
        method,
        Normalisation::PerfectDiffuser,
    )
    .unwrap()
}

#[test]
fn a_long_pass_filter_is_accepted_although_sprague_overshoots_below_zero() {
    // 0 below 550 nm, 0.9 from 550 nm, at 5 nm: the data are non-negative,
    // but Sprague interpolation to 1 nm rings below zero just before the
    // step (-0.0216 at 541 nm). Only the data as given are checked.
    let filter = Spectrum::from_fn(SpectralShape::new(380.0, 780.0, 5.0).unwrap(), |w| {
        if w < 550.0 { 0.0 } else { 0.9 }
    })
    .unwrap();
    let observer = Observer::cie1931_2();
    for method in [Method::Integration, Method::AstmE308] {
        let xyz = sd_to_xyz(
            &filter,
            &observer,
            None,
            method,
            Normalisation::PerfectDiffuser,
        );
        assert!(xyz.is_ok(), "{method:?}: {xyz:?}");
    }
    // The same for an illuminant with lines (FL11) given a CIE 167
    // interpolator, which rings around its lines.
    let fl11 = Spectrum::named("FL11")
        .unwrap()
        .with_interpolator(tristimulus::spectrum::Interpolator::Cie167);
    for method in [Method::Integration, Method::AstmE308] {
        let xyz = sd_to_xyz(
            &filter,
            &observer,
            Some(&fl11),
            method,
            Normalisation::PerfectDiffuser,
        );
        assert!(xyz.is_ok(), "{method:?}: {xyz:?}");
    }
}

#[test]
fn astm_e308_with_one_sample_left_in_range_is_an_error_not_a_panic() {
    // 10 nm data from 780 nm: after trimming to 360–780 nm one sample is left.
    let tail = Spectrum::from_fn(SpectralShape::new(780.0, 800.0, 10.0).unwrap(), |_| 0.5).unwrap();
    let result = std::panic::catch_unwind(|| {
        sd_to_xyz(
            &tail,
            &Observer::cie1931_2(),
            None,
            Method::AstmE308,
            Normalisation::PerfectDiffuser,
        )
    });
    let err = result.expect("no panic").unwrap_err().to_string();
    assert!(err.contains("sample"), "{err}");
}

#[test]
fn white_points_match_cie_015_table_3() {
    // CIE 015:2018 Table 3, CIE 1931 2°: D65 (0.31272, 0.32903), A (0.44757,
    // 0.40745); CIE 1964 10°: D65 (0.31382, 0.33100). Computed here by 1 nm
    // integration over 360–830 nm.
    let cases = [
        ("D65", Observer::cie1931_2(), (0.31272, 0.32903)),
        ("A", Observer::cie1931_2(), (0.44757, 0.40745)),
        ("D65", Observer::cie1964_10(), (0.31382, 0.33100)),
    ];
    for (name, observer, (x, y)) in cases {
        let xy = white(name, &observer, Method::Integration)
            .try_xy()
            .unwrap();
        assert!(
            (xy.x - x).abs() <= PUBLISHED_5DP_ANY_METHOD,
            "{name} x = {}",
            xy.x
        );
        assert!(
            (xy.y - y).abs() <= PUBLISHED_5DP_ANY_METHOD,
            "{name} y = {}",
            xy.y
        );
    }
}

#[test]
fn emissive_absolute_y_equals_luminous_flux_of_the_same_spectrum() {
    // Y with k = K_m and luminous flux are the same integral of ȳ = V(λ)
    // (CIE 1931 ȳ is V(λ)), one as a sum at 1 nm, the other by trapezoids:
    // on a smooth spectrum at 1 nm they agree to the trapezoid's end
    // corrections, far below 1e-6 relative.
    let sd = Spectrum::blackbody(5000.0, SpectralShape::CIE_FULL).unwrap();
    let y = sd_to_xyz(
        &sd,
        &Observer::cie1931_2(),
        None,
        Method::Integration,
        Normalisation::Absolute(K_M),
    )
    .unwrap()
    .y;
    let flux = luminous_flux(&sd, Vision::Photopic, K_M).unwrap();
    assert!((y / flux - 1.0).abs() < 1e-6, "Y {y} vs flux {flux}");
    // Luminous efficacy of radiation of a 5000 K blackbody over 360–830 nm
    // is K_m × the fraction of V-weighted power: between 0 and 683 lm/W.
    let k = luminous_efficacy(&sd, Vision::Photopic).unwrap();
    assert!(k > 0.0 && k < K_M, "{k}");
}

#[test]
fn a_spectrum_outside_the_observer_is_an_error() {
    let far = Spectrum::from_fn(SpectralShape::new(900.0, 1000.0, 10.0).unwrap(), |_| 1.0).unwrap();
    for method in [Method::Integration, Method::AstmE308] {
        let err = sd_to_xyz(
            &far,
            &Observer::cie1931_2(),
            None,
            method,
            Normalisation::PerfectDiffuser,
        )
        .unwrap_err();
        assert!(
            err.to_string().contains("does not overlap"),
            "{method:?}: {err}"
        );
    }
}

#[test]
fn an_illuminant_without_luminance_is_an_error() {
    // No power anywhere the observer sees: Σ ȳ S = 0, no white to scale to.
    let dark = Spectrum::new(vec![360.0, 830.0], vec![0.0, 0.0]).unwrap();
    let sample = Spectrum::new(vec![360.0, 830.0], vec![0.5, 0.5]).unwrap();
    let err = sd_to_xyz(
        &sample,
        &Observer::cie1931_2(),
        Some(&dark),
        Method::Integration,
        Normalisation::PerfectDiffuser,
    )
    .unwrap_err();
    assert!(err.to_string().contains("no luminance"), "{err}");
}

#[test]
fn astm_e308_refuses_data_not_at_1_5_10_or_20_nm() {
    let two_nm =
        Spectrum::from_fn(SpectralShape::new(380.0, 780.0, 2.0).unwrap(), |_| 0.5).unwrap();
    let err = sd_to_xyz(
        &two_nm,
        &Observer::cie1931_2(),
        None,
        Method::AstmE308,
        Normalisation::PerfectDiffuser,
    )
    .unwrap_err();
    assert!(err.to_string().contains("1, 5, 10 or 20 nm"), "{err}");
    // Integration takes any interval.
    assert!(
        sd_to_xyz(
            &two_nm,
            &Observer::cie1931_2(),
            None,
            Method::Integration,
            Normalisation::PerfectDiffuser
        )
        .is_ok()
    );
}

#[test]
fn nan_values_never_reach_the_integrals() {
    // A spectrum cannot hold NaN at all; the error comes at construction.
    assert!(Spectrum::new(vec![400.0, 500.0], vec![0.5, f64::NAN]).is_err());
    // An absolute normalisation with a NaN k is refused.
    let s = Spectrum::new(vec![400.0, 500.0], vec![0.5, 0.5]).unwrap();
    assert!(
        sd_to_xyz(
            &s,
            &Observer::cie1931_2(),
            None,
            Method::Integration,
            Normalisation::Absolute(f64::NAN)
        )
        .is_err()
    );
}

#[test]
fn observers_other_than_xyz_cmfs_are_refused() {
    assert!(Observer::named("D65").is_err());
    assert!(Observer::named("stiles-burch1959-10").is_err());
    assert!(Observer::named("cie2015-10").is_ok());
}

#[test]
fn cie_1931_matrix_follows_from_its_primaries_and_equal_energy_white() {
    use tristimulus::colorimetry::cie_rgb::{
        XYZ_FROM_CIE_RGB_1931, cie_rgb_primaries, xyz_from_rgb_primaries,
    };
    use tristimulus::xyz::Xy;
    // The published matrix has 5 decimals, and the XYZ table the primaries
    // are read from (at 700, 546.1 and 435.8 nm) was computed with it and
    // rounded; the construction returns the matrix to 2.0e-4 (measured,
    // entry [0][0]: 0.490196 against 0.49000).
    const ROUNDED_TWICE: f64 = 3e-4;
    let primaries = cie_rgb_primaries(&Observer::cie1931_2()).unwrap();
    let m = xyz_from_rgb_primaries(primaries, Xy::new(1.0 / 3.0, 1.0 / 3.0)).unwrap();
    for i in 0..3 {
        for j in 0..3 {
            let d = (m[(i, j)] - XYZ_FROM_CIE_RGB_1931[i][j]).abs();
            assert!(
                d <= ROUNDED_TWICE,
                "[{i}][{j}]: {} vs {}",
                m[(i, j)],
                XYZ_FROM_CIE_RGB_1931[i][j]
            );
        }
    }
    // Collinear primaries have no matrix.
    let line = [Xy::new(0.2, 0.2), Xy::new(0.3, 0.3), Xy::new(0.4, 0.4)];
    assert!(xyz_from_rgb_primaries(line, Xy::new(1.0 / 3.0, 1.0 / 3.0)).is_err());
}

#[test]
fn negative_values_in_sample_illuminant_or_batch_are_errors_naming_the_wavelength() {
    use tristimulus::colorimetry::integration::{Weights, rows_to_xyz};
    let observer = Observer::cie1931_2();
    let shape = SpectralShape::new(380.0, 780.0, 5.0).unwrap();
    let noisy = Spectrum::from_fn(shape, |w| if w == 500.0 { -0.01 } else { 0.5 }).unwrap();
    for method in [Method::Integration, Method::AstmE308] {
        let err = sd_to_xyz(
            &noisy,
            &observer,
            None,
            method,
            Normalisation::PerfectDiffuser,
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("-0.01 at 500 nm is negative"),
            "{method:?}: {err}"
        );
    }
    let clipped = noisy.map(|v| v.max(0.0)).unwrap();
    assert!(
        sd_to_xyz(
            &clipped,
            &observer,
            None,
            Method::Integration,
            Normalisation::PerfectDiffuser
        )
        .is_ok()
    );
    let bad_light = Spectrum::from_fn(shape, |w| if w == 600.0 { -1.0 } else { 100.0 }).unwrap();
    let err = sd_to_xyz(
        &clipped,
        &observer,
        Some(&bad_light),
        Method::Integration,
        Normalisation::PerfectDiffuser,
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("illuminant") && err.contains("negative"),
        "{err}"
    );
    // The batch finds the bad row in the same pass as the sums.
    let weights = Weights::new(&observer, None, Normalisation::PerfectDiffuser).unwrap();
    let good = vec![0.5; observer.wavelengths().len()];
    let mut bad = good.clone();
    bad[140] = -0.2; // 500 nm
    let err = rows_to_xyz(&weights, &[&good, &good, &bad])
        .unwrap_err()
        .to_string();
    assert!(err.contains("row 2") && err.contains("500 nm"), "{err}");
    let mut nan = good.clone();
    nan[3] = f64::NAN;
    let err = rows_to_xyz(&weights, &[&nan]).unwrap_err().to_string();
    assert!(err.contains("row 0") && err.contains("not finite"), "{err}");
}

/// Regression (found through the old `tristim eval` endpoint): extrapolating
/// a spectrum whose samples are one ulp apart to 100 000 nm stepped by that
/// interval and aborted with "capacity overflow"; it is an error now.
#[test]
fn extrapolate_with_a_one_ulp_data_interval_is_an_error_not_an_abort() {
    let s = Spectrum::new(vec![1.0, 1.0000000000000002], vec![1.0, 2.0]).unwrap();
    let shape = SpectralShape::new(1.0, 100_000.0, 1.0).unwrap();
    let err = s.extrapolate(shape, None).unwrap_err().to_string();
    assert!(err.contains("samples"), "{err}");
}
