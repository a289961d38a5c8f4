//! Golden values, each with its source, and the NaN/inf/zero inputs every
//! public function of `spectrum` must answer with an error, never a panic
//! and never a silent NaN.

use tristimulus::Error;
use tristimulus::datasets;
use tristimulus::spectrum::blackbody::{
    PlanckConstants, blackbody, planck_law, spectral_radiance, wien_peak_nm,
};
use tristimulus::spectrum::daylight::{
    d_series_from_cct, d_series_from_nominal_cct, d_series_from_xy, daylight_xy_from_cct,
};
use tristimulus::spectrum::{Extrapolator, Interpolator, MultiSpectrum, SpectralShape, Spectrum};
use tristimulus::xyz::Xy;

/// Half a unit in the fourth decimal: CIE 015:2018 publishes the CMFs to 4
/// decimals (more significant figures for small values), so a value read
/// back from the table lies within 5e-5 of the printed one.
const PUBLISHED_4DP: f64 = 5e-5;

/// The same algorithm in binary64 as the reference (colour-science): only
/// the order of a handful of roundings may differ.
const SAME_ALGORITHM_REL: f64 = 1e-12;

fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    let diff = (got - want).abs();
    assert!(
        diff <= tol,
        "{what}: got {got}, want {want}, |diff| {diff:e} > tol {tol:e}"
    );
}

fn cmfs_1931(label: &str) -> Spectrum {
    MultiSpectrum::named("cie1931-2")
        .unwrap()
        .column_by_label(label)
        .unwrap()
}

// Colour-matching functions and illuminants.

#[test]
fn cie1931_y_bar_is_one_at_555_nm() {
    // CIE 015:2018 Table 1 (CIE 1931 2°): ȳ(555) = 1.0000.
    assert_close(
        "ȳ(555)",
        cmfs_1931("y_bar").value_at(555.0).unwrap(),
        1.0,
        PUBLISHED_4DP,
    );
}

#[test]
fn cie1931_x_bar_at_600_nm_is_1_0622() {
    // CIE 015:2018 Table 1 (CIE 1931 2°): x̄(600) = 1.0622.
    assert_close(
        "x̄(600)",
        cmfs_1931("x_bar").value_at(600.0).unwrap(),
        1.0622,
        PUBLISHED_4DP,
    );
}

#[test]
fn d65_is_100_at_560_nm_and_0_0341_at_300_nm() {
    // CIE 015:2018 Table 5 (D65): S(560) = 100.000 (the normalisation point),
    // S(300) = 0.0341.
    let d65 = Spectrum::named("D65").unwrap();
    assert_eq!(d65.value_at(560.0).unwrap(), 100.0);
    assert_close(
        "D65(300)",
        d65.value_at(300.0).unwrap(),
        0.0341,
        PUBLISHED_4DP,
    );
    assert_eq!(d65.range(), (300.0, 780.0));
    assert_eq!(d65.len(), 97);
}

#[test]
fn illuminant_a_is_100_at_560_nm() {
    // CIE 015:2018 §4.1.1 and Table 4: illuminant A is normalised to 100 at 560 nm.
    assert_eq!(
        Spectrum::named("A").unwrap().value_at(560.0).unwrap(),
        100.0
    );
}

// Planck's law and Wien's displacement law.

#[test]
fn planck_law_at_555_nm_and_6500_k_matches_colour_science() {
    // colour-science 0.4.7: colour.colorimetry.planck_law(555e-9, 6500)
    // = 42703527303812.36 W·sr⁻¹·m⁻²·m⁻¹ (CIE 015 constants, n = 1).
    let want = 42703527303812.36;
    let got = planck_law(555e-9, 6500.0, &PlanckConstants::CIE_015).unwrap();
    assert_close("L(555 nm, 6500 K)", got / want, 1.0, SAME_ALGORITHM_REL);
    // The per-nanometre form is the same number times 1e-9.
    let per_nm = spectral_radiance(555.0, 6500.0).unwrap();
    assert_close(
        "L(555 nm, 6500 K) per nm",
        per_nm / (want * 1e-9),
        1.0,
        SAME_ALGORITHM_REL,
    );
}

/// Wien's displacement constant b = 2.897 771 955 × 10⁻³ m·K (CODATA 2018,
/// Tiesinga et al. 2021, doi:10.1103/RevModPhys.93.025010).
const WIEN_B_CODATA_2018: f64 = 2.897771955e-3;

/// b is published to 10 significant figures (relative rounding ≤ 1.7e-10)
/// and `PlanckConstants::CODATA_2018.c2` is truncated to 10 (relative
/// ≤ 3.5e-10 below the exact 1.438776877503...e-2 m·K); 1e-9 covers both.
/// Measured: 2.9e-10.
const WIEN_REL: f64 = 1e-9;

#[test]
fn wien_peak_of_the_sun_is_501_5_nm() {
    let t_k = 5778.0;
    let got = wien_peak_nm(t_k, &PlanckConstants::CODATA_2018).unwrap();
    let want = WIEN_B_CODATA_2018 / t_k * 1e9;
    assert_close("λ_max(5778 K) / (b/T)", got / want, 1.0, WIEN_REL);
    assert_close("λ_max(5778 K)", got, 501.5, 0.05);
}

// The D-series.

/// One unit in the last place the CIE D65 table prints `v` to: six
/// significant figures, at most four decimals (104.225, 11.7652, 0.0341).
fn d65_table_unit(v: f64) -> f64 {
    if v == 0.0 {
        return 1e-4;
    }
    10f64.powf(v.abs().log10().floor() - 5.0).max(1e-4)
}

/// Slack for decimal values that are not exact in binary (104.225 is not).
const DECIMAL_SLACK: f64 = 1e-6;

#[test]
fn d_series_at_nominal_6500_k_rebuilds_the_d65_table() {
    // CIE 015:2018 §4.1.2: D65 from T = 6500 × 1.4388/1.4380 K, M1 and M2
    // rounded to 3 decimals, tabulated at 10 nm and interpolated linearly to
    // 5 nm, each value rounded to the table's precision.
    //
    // So a 10 nm value is within half a unit of its last printed place, and
    // a 5 nm midpoint (the mean of two rounded values, rounded again) within
    // one unit. Measured against data/illuminant-d65.csv: at most 0.50 units
    // at the 10 nm points (500 and 530 nm) and 0.85 units overall (545 nm:
    // table 104.225, rebuilt 104.22585), i.e. 8.5e-4 absolute.
    let d65 = Spectrum::named("D65").unwrap();
    let rebuilt = d_series_from_nominal_cct(6500.0, true, None).unwrap();
    let values = rebuilt.sample(d65.wavelengths()).unwrap();
    for ((&w, &table), got) in d65.wavelengths().iter().zip(d65.values()).zip(values) {
        let places = if w % 10.0 == 0.0 { 0.5 } else { 1.0 };
        let tol = d65_table_unit(table) * (places + DECIMAL_SLACK);
        assert_close(&format!("D65({w})"), got, table, tol);
    }
}

// Datasets by name.

#[test]
fn f11_is_an_alias_of_fl11() {
    assert_eq!(datasets::find("F11").unwrap().name(), "FL11");
    assert_eq!(
        Spectrum::named("F11").unwrap(),
        Spectrum::named("FL11").unwrap()
    );
}

#[test]
fn colour_science_observer_key_is_an_alias_of_cie1931_2() {
    assert_eq!(
        datasets::find("CIE 1931 2 Degree Standard Observer")
            .unwrap()
            .name(),
        "cie1931-2"
    );
}

#[test]
fn names_ignore_case_and_separators() {
    // Spaces and underscores read as hyphens; they are not dropped.
    assert_eq!(datasets::find("CIE1931_2").unwrap().name(), "cie1931-2");
    assert_eq!(datasets::find("Cie1931 2").unwrap().name(), "cie1931-2");
    assert_eq!(datasets::find("d65").unwrap().name(), "D65");
    assert_eq!(datasets::find("  led b3 ").unwrap().name(), "LED-B3");
}

#[test]
fn unknown_dataset_is_an_error_with_a_suggestion() {
    let err = Spectrum::named("D66").unwrap_err();
    assert!(
        matches!(&err, Error::UnknownDataset { name, .. } if name == "D66"),
        "{err:?}"
    );
    let message = err.to_string();
    assert!(
        message.starts_with("unknown dataset \"D66\" (did you mean "),
        "{message}"
    );
    assert!(message.contains("D65"), "{message}");
    assert!(
        message.ends_with("; `tristim spectrum list` lists the names"),
        "{message}"
    );
}

#[test]
fn multi_column_dataset_is_not_a_single_spectrum() {
    let err = Spectrum::named("cie1931-2").unwrap_err();
    assert!(
        matches!(err, Error::DatasetShape { columns: 3, .. }),
        "{err:?}"
    );
}

// NaN, inf and zero inputs: Err, never a panic, never a NaN result.

fn shape() -> SpectralShape {
    SpectralShape::new(400.0, 700.0, 10.0).unwrap()
}

fn flat() -> Spectrum {
    Spectrum::new(vec![400.0, 500.0, 600.0, 700.0], vec![1.0, 2.0, 2.0, 1.0]).unwrap()
}

#[test]
fn spectrum_new_rejects_nan_inf_and_zero() {
    let w = || vec![400.0, 500.0];
    assert!(Spectrum::new(w(), vec![1.0, f64::NAN]).is_err());
    assert!(Spectrum::new(w(), vec![f64::INFINITY, 1.0]).is_err());
    assert!(Spectrum::new(vec![400.0, f64::NAN], vec![1.0, 1.0]).is_err());
    assert!(Spectrum::new(vec![400.0, f64::INFINITY], vec![1.0, 1.0]).is_err());
    assert!(Spectrum::new(vec![0.0, 400.0], vec![1.0, 1.0]).is_err());
    assert!(Spectrum::new(vec![-400.0, 400.0], vec![1.0, 1.0]).is_err());
    assert!(Spectrum::new(vec![], vec![]).is_err());
    assert!(Spectrum::new(w(), vec![1.0]).is_err());
    assert!(Spectrum::new(vec![500.0, 400.0], vec![1.0, 1.0]).is_err());
    assert!(Spectrum::new(vec![400.0, 400.0], vec![1.0, 1.0]).is_err());
}

#[test]
fn spectrum_from_shape_and_from_fn_reject_bad_values() {
    assert!(Spectrum::from_shape(shape(), vec![1.0; 3]).is_err());
    assert!(Spectrum::from_fn(shape(), |_| f64::NAN).is_err());
    assert!(Spectrum::from_fn(shape(), |w| 1.0 / (w - 500.0)).is_err());
}

#[test]
fn multi_spectrum_new_rejects_nan_and_missing_columns() {
    let w = || vec![400.0, 500.0];
    let label = || vec!["a".to_string()];
    assert!(MultiSpectrum::new(w(), vec![vec![1.0, f64::NAN]], label()).is_err());
    assert!(MultiSpectrum::new(vec![f64::NAN, 500.0], vec![vec![1.0, 1.0]], label()).is_err());
    assert!(MultiSpectrum::new(w(), vec![], vec![]).is_err());
    assert!(MultiSpectrum::new(w(), vec![vec![1.0, 1.0]], vec![]).is_err());
    assert!(MultiSpectrum::from_spectra(&[], vec![]).is_err());
    let m = MultiSpectrum::new(w(), vec![vec![1.0, 1.0]], label()).unwrap();
    assert!(m.column(1).is_err());
    assert!(m.column_by_label("b").is_err());
}

#[test]
fn value_at_nan_is_an_error() {
    for kind in [
        Interpolator::Linear,
        Interpolator::CubicSpline,
        Interpolator::Cie167,
    ] {
        let s = flat().with_interpolator(kind);
        assert!(s.value_at(f64::NAN).is_err(), "{kind:?}");
        assert!(s.sample(&[450.0, f64::NAN]).is_err(), "{kind:?}");
    }
}

#[test]
fn value_at_infinite_wavelength_is_an_error() {
    // Infinite wavelengths are refused like NaN, whatever the extrapolator.
    for extrapolator in [
        Extrapolator::Constant,
        Extrapolator::Linear,
        Extrapolator::Fill {
            left: 0.0,
            right: 0.0,
        },
    ] {
        let s = flat().with_extrapolator(extrapolator);
        for w in [f64::INFINITY, f64::NEG_INFINITY] {
            let err = s.value_at(w).unwrap_err();
            assert!(
                err.to_string().contains("must be finite"),
                "{extrapolator:?} at {w}: {err}"
            );
        }
    }
    // A finite wavelength so far out that a linear extension overflows is
    // an error too, not ±inf.
    let steep = Spectrum::new(vec![400.0, 401.0], vec![0.0, 1e300])
        .unwrap()
        .with_extrapolator(Extrapolator::Linear);
    assert!(steep.value_at(1e300).is_err());
}

#[test]
fn unsuitable_interpolators_are_errors() {
    let irregular =
        Spectrum::new(vec![400.0, 410.0, 430.0, 440.0, 450.0, 470.0], vec![1.0; 6]).unwrap();
    let sprague = irregular.clone().with_interpolator(Interpolator::Sprague);
    assert!(matches!(
        sprague.value_at(415.0),
        Err(Error::UnsuitableData { .. })
    ));
    let five = Spectrum::new(vec![1.0, 2.0, 3.0, 4.0, 5.0], vec![1.0; 5])
        .unwrap()
        .with_interpolator(Interpolator::Sprague);
    assert!(five.value_at(2.5).is_err());
    let three = Spectrum::new(vec![1.0, 2.0, 3.0], vec![1.0; 3])
        .unwrap()
        .with_interpolator(Interpolator::CubicSpline);
    assert!(three.value_at(2.5).is_err());
    assert!(Interpolator::from_name("nan").is_err());
    assert!(Extrapolator::from_name("").is_err());
}

#[test]
fn spectral_shape_rejects_nan_zero_negative_and_inf() {
    for (s, e, i) in [
        (f64::NAN, 700.0, 1.0),
        (400.0, f64::NAN, 1.0),
        (400.0, 700.0, f64::NAN),
        (0.0, 700.0, 1.0),
        (400.0, 700.0, 0.0),
        (-400.0, 700.0, 1.0),
        (400.0, 700.0, -1.0),
        (400.0, f64::INFINITY, 1.0),
        (400.0, 700.0, f64::INFINITY),
        (700.0, 400.0, 1.0),
        (1.0, 1e9, 1e-3),
    ] {
        assert!(SpectralShape::new(s, e, i).is_err(), "({s}, {e}, {i})");
    }
}

#[test]
fn reshaping_outside_the_data_is_an_error() {
    let far = SpectralShape::new(800.0, 900.0, 10.0).unwrap();
    assert!(flat().interpolate(far, None).is_err());
    assert!(flat().trim(far).is_err());
    assert!(flat().align(far, None, None).is_err());
}

#[test]
fn extrapolate_with_nan_fill_is_an_error_not_nan_values() {
    // `Extrapolator::Fill` has public fields; a NaN or infinite fill must not
    // break the invariant that a `Spectrum`'s values are finite.
    let wider = SpectralShape::new(300.0, 800.0, 10.0).unwrap();
    let fill = Extrapolator::Fill {
        left: f64::NAN,
        right: f64::INFINITY,
    };
    let err = flat().extrapolate(wider, Some(fill)).unwrap_err();
    assert!(err.to_string().contains("not finite"), "{err}");
}

#[test]
fn extrapolate_with_a_tiny_data_interval_is_an_error_not_a_panic() {
    // The new wavelengths step by the data's least interval (here one ulp of
    // 1 nm), so reaching 100 000 nm would take ~4.5e20 of them; extrapolate
    // refuses more than ten million rather than trying to allocate them.
    let s = Spectrum::new(vec![1.0, 1.0 + f64::EPSILON], vec![1.0, 2.0]).unwrap();
    let shape = SpectralShape::new(1.0, 1e5, 1.0).unwrap();
    let result = std::panic::catch_unwind(|| s.extrapolate(shape, None).is_err());
    assert_eq!(result.ok(), Some(true), "extrapolate panicked or succeeded");
}

#[test]
fn normalise_of_an_all_zero_or_negative_spectrum_is_an_error() {
    let zero = Spectrum::new(vec![400.0, 500.0], vec![0.0, 0.0]).unwrap();
    assert!(zero.normalise(1.0).is_err());
    let negative = Spectrum::new(vec![400.0, 500.0], vec![-1.0, -2.0]).unwrap();
    assert!(negative.normalise(1.0).is_err());
    assert!(flat().normalise(f64::NAN).is_err());
    assert!(flat().normalise(f64::INFINITY).is_err());
    let m = MultiSpectrum::new(
        vec![400.0, 500.0],
        vec![vec![1.0, 2.0], vec![0.0, 0.0]],
        vec!["a".into(), "zero".into()],
    )
    .unwrap();
    assert!(m.normalise(1.0).is_err());
}

#[test]
fn map_scaled_and_arithmetic_reject_non_finite_results() {
    assert!(flat().scaled(f64::NAN).is_err());
    assert!(flat().scaled(f64::INFINITY).is_err());
    assert!(flat().map(|v| v / 0.0).is_err());
    let with_zero = Spectrum::new(vec![400.0, 700.0], vec![0.0, 1.0]).unwrap();
    assert!(flat().try_div(&with_zero).is_err());
    let far = Spectrum::new(vec![800.0, 900.0], vec![1.0, 1.0]).unwrap();
    assert!(flat().try_mul(&far).is_err());
}

#[test]
fn blackbody_rejects_zero_nan_negative_and_infinite_temperature() {
    for t in [0.0, f64::NAN, -6500.0, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(Spectrum::blackbody(t, shape()).is_err(), "{t} K");
        assert!(
            blackbody(t, shape(), &PlanckConstants::CIE_015).is_err(),
            "{t} K"
        );
        assert!(wien_peak_nm(t, &PlanckConstants::CIE_015).is_err(), "{t} K");
        assert!(
            planck_law(555e-9, t, &PlanckConstants::CIE_015).is_err(),
            "{t} K"
        );
    }
    let bad = PlanckConstants {
        n: f64::NAN,
        ..PlanckConstants::CIE_015
    };
    assert!(blackbody(6500.0, shape(), &bad).is_err());
    let zero_c2 = PlanckConstants {
        c2: 0.0,
        ..PlanckConstants::CIE_015
    };
    assert!(planck_law(555e-9, 6500.0, &zero_c2).is_err());
}

#[test]
fn planck_law_rejects_zero_nan_negative_and_infinite_wavelength() {
    for l in [0.0, f64::NAN, -555e-9, f64::INFINITY] {
        assert!(
            planck_law(l, 6500.0, &PlanckConstants::CIE_015).is_err(),
            "{l} m"
        );
        assert!(spectral_radiance(l, 6500.0).is_err(), "{l} nm");
    }
}

#[test]
fn planck_law_is_finite_for_extreme_but_valid_inputs() {
    // Positive finite inputs give a finite radiance, never NaN. At λ = 1e-300
    // m, λ⁻⁵ overflows while 1/(exp(c2/λT) − 1) underflows: the Wien tail,
    // exactly 0. At λ = 1e300 m and T = 1e10 K, c2/(λT) underflows to 0: the
    // Rayleigh–Jeans limit c1·T/(π c2 λ⁴), which underflows to 0 as well.
    let c = PlanckConstants::CIE_015;
    assert_eq!(planck_law(1e-300, 6500.0, &c).unwrap(), 0.0);
    assert_eq!(planck_law(1e300, 1e10, &c).unwrap(), 0.0);
    // Deep in the Rayleigh–Jeans regime but representable: λ = 1 m, T = 1e6 K
    // (c2/λT = 1.4e-8), where Planck equals c1·T/(π c2 λ⁴) to ~c2/(2λT).
    let rj = c.c1 * 1e6 / (std::f64::consts::PI * c.c2);
    let got = planck_law(1.0, 1e6, &c).unwrap();
    assert!(
        (got / rj - 1.0).abs() < 1e-7,
        "{got} vs Rayleigh–Jeans {rj}"
    );
    // Where the radiance itself exceeds f64 it is an error, not inf.
    assert!(planck_law(1e-70, 1e70, &c).is_err());
}

#[test]
fn daylight_locus_rejects_cct_outside_4000_to_25000_k_and_nan() {
    for t in [3999.0, 25001.0, 0.0, -6500.0, f64::NAN, f64::INFINITY] {
        let err = daylight_xy_from_cct(t).unwrap_err();
        assert!(matches!(err, Error::OutOfDomain { .. }), "{t} K: {err:?}");
        assert!(d_series_from_cct(t, true, None).is_err(), "{t} K");
    }
    assert!(daylight_xy_from_cct(4000.0).is_ok());
    assert!(daylight_xy_from_cct(25000.0).is_ok());
    assert!(d_series_from_nominal_cct(f64::NAN, true, None).is_err());
}

#[test]
fn d_series_rejects_nan_and_degenerate_chromaticities() {
    for xy in [
        Xy::new(f64::NAN, 0.33),
        Xy::new(0.31, f64::NAN),
        Xy::new(f64::INFINITY, 0.33),
        // M = 0.0241 + 0.2562 x − 0.7341 y vanishes here.
        Xy::new(0.0, 0.0241 / 0.7341),
        // M1 and M2 overflow.
        Xy::new(1e308, 1e308),
    ] {
        assert!(d_series_from_xy(xy, true, None).is_err(), "{xy:?}");
        assert!(d_series_from_xy(xy, false, None).is_err(), "{xy:?}");
        assert!(Spectrum::cie_daylight(xy).is_err(), "{xy:?}");
    }
}

// Deserialising goes through the same checks as the constructors.

#[cfg(feature = "cli")]
#[test]
fn deserialising_an_invalid_spectrum_is_an_error_not_a_broken_value() {
    let ragged = r#"{"wavelengths": [400, 410, 420, 430, 440, 450], "values": [1.0]}"#;
    let err = serde_json::from_str::<Spectrum>(ragged).unwrap_err();
    assert!(
        err.to_string().contains("1 values for 6 wavelengths"),
        "{err}"
    );
    let decreasing = r#"{"wavelengths": [410, 400], "values": [1.0, 2.0]}"#;
    assert!(serde_json::from_str::<Spectrum>(decreasing).is_err());
    let zero_interval = r#"{"start": 400, "end": 700, "interval": 0}"#;
    assert!(serde_json::from_str::<SpectralShape>(zero_interval).is_err());
    let labels = r#"{"wavelengths": [400, 410], "columns": [[1, 2]], "labels": []}"#;
    assert!(serde_json::from_str::<MultiSpectrum>(labels).is_err());
    // A valid one round-trips.
    let d65 = Spectrum::named("D65").unwrap();
    let back: Spectrum = serde_json::from_str(&serde_json::to_string(&d65).unwrap()).unwrap();
    assert_eq!(back, d65);
}

#[test]
fn dataset_values_of_a_missing_column_is_none() {
    let d65 = datasets::find("D65").unwrap();
    assert!(d65.values(0).is_some());
    assert!(d65.values(1).is_none());
    assert!(datasets::find("cie1931-2").unwrap().values(3).is_none());
}

// Edge shapes. colour-science cannot express these (its SpectralShape needs
// end > start, and its interpolators need 4 or 6 samples); tristimulus
// defines them as below.

#[test]
fn a_single_sample_spectrum_is_constant_everywhere() {
    let s = Spectrum::new(vec![500.0], vec![2.0]).unwrap();
    for w in [300.0, 500.0, 900.0] {
        assert_eq!(s.value_at(w).unwrap(), 2.0, "at {w} nm");
    }
    let shape = SpectralShape::new(400.0, 600.0, 1.0).unwrap();
    // interpolate keeps the data's range: the one sample.
    let i = s.interpolate(shape, None).unwrap();
    assert_eq!(i.wavelengths(), [500.0]);
    // align then steps outwards by the shape's interval, there being no
    // interval of the data's own: 400..=600 every 1 nm.
    let a = s.align(shape, None, None).unwrap();
    assert_eq!(a.len(), 201);
    assert_eq!((a.range().0, a.range().1), (400.0, 600.0));
    assert!(a.values().iter().all(|&v| v == 2.0));
    assert!(s.bounding_shape().is_none());
}

#[test]
fn a_shape_meeting_the_data_at_one_wavelength_extends_that_sample() {
    // D65 ends at 780 nm; 780–790 nm shares only 780 nm with it.
    let d65 = Spectrum::named("D65").unwrap();
    let shape = SpectralShape::new(780.0, 790.0, 1.0).unwrap();
    let a = d65.align(shape, None, None).unwrap();
    assert_eq!(a.wavelengths().len(), 11);
    assert!(a.values().iter().all(|&v| v == d65.values()[96]));
    // No overlap at all is an error.
    let beyond = SpectralShape::new(781.0, 790.0, 1.0).unwrap();
    assert!(d65.interpolate(beyond, None).is_err());
}

/// Sharma, Wu & Dalal (2005), Table 1: the 34 CIEDE2000 test pairs (L*, a*,
/// b* of each colour and ΔE₀₀ to 4 decimals). Color Research & Application
/// 30(1), 21–30, doi:10.1002/col.20070.
const SHARMA_2005: &[(u32, [f64; 3], [f64; 3], f64)] = &[
    (
        1,
        [50.0000, 2.6772, -79.7751],
        [50.0000, 0.0000, -82.7485],
        2.0425,
    ),
    (
        2,
        [50.0000, 3.1571, -77.2803],
        [50.0000, 0.0000, -82.7485],
        2.8615,
    ),
    (
        3,
        [50.0000, 2.8361, -74.0200],
        [50.0000, 0.0000, -82.7485],
        3.4412,
    ),
    (
        4,
        [50.0000, -1.3802, -84.2814],
        [50.0000, 0.0000, -82.7485],
        1.0000,
    ),
    (
        5,
        [50.0000, -1.1848, -84.8006],
        [50.0000, 0.0000, -82.7485],
        1.0000,
    ),
    (
        6,
        [50.0000, -0.9009, -85.5211],
        [50.0000, 0.0000, -82.7485],
        1.0000,
    ),
    (
        7,
        [50.0000, 0.0000, 0.0000],
        [50.0000, -1.0000, 2.0000],
        2.3669,
    ),
    (
        8,
        [50.0000, -1.0000, 2.0000],
        [50.0000, 0.0000, 0.0000],
        2.3669,
    ),
    (
        9,
        [50.0000, 2.4900, -0.0010],
        [50.0000, -2.4900, 0.0009],
        7.1792,
    ),
    (
        10,
        [50.0000, 2.4900, -0.0010],
        [50.0000, -2.4900, 0.0010],
        7.1792,
    ),
    (
        11,
        [50.0000, 2.4900, -0.0010],
        [50.0000, -2.4900, 0.0011],
        7.2195,
    ),
    (
        12,
        [50.0000, 2.4900, -0.0010],
        [50.0000, -2.4900, 0.0012],
        7.2195,
    ),
    (
        13,
        [50.0000, -0.0010, 2.4900],
        [50.0000, 0.0009, -2.4900],
        4.8045,
    ),
    (
        14,
        [50.0000, -0.0010, 2.4900],
        [50.0000, 0.0010, -2.4900],
        4.8045,
    ),
    (
        15,
        [50.0000, -0.0010, 2.4900],
        [50.0000, 0.0011, -2.4900],
        4.7461,
    ),
    (
        16,
        [50.0000, 2.5000, 0.0000],
        [50.0000, 0.0000, -2.5000],
        4.3065,
    ),
    (
        17,
        [50.0000, 2.5000, 0.0000],
        [73.0000, 25.0000, -18.0000],
        27.1492,
    ),
    (
        18,
        [50.0000, 2.5000, 0.0000],
        [61.0000, -5.0000, 29.0000],
        22.8977,
    ),
    (
        19,
        [50.0000, 2.5000, 0.0000],
        [56.0000, -27.0000, -3.0000],
        31.9030,
    ),
    (
        20,
        [50.0000, 2.5000, 0.0000],
        [58.0000, 24.0000, 15.0000],
        19.4535,
    ),
    (
        21,
        [50.0000, 2.5000, 0.0000],
        [50.0000, 3.1736, 0.5854],
        1.0000,
    ),
    (
        22,
        [50.0000, 2.5000, 0.0000],
        [50.0000, 3.2972, 0.0000],
        1.0000,
    ),
    (
        23,
        [50.0000, 2.5000, 0.0000],
        [50.0000, 1.8634, 0.5757],
        1.0000,
    ),
    (
        24,
        [50.0000, 2.5000, 0.0000],
        [50.0000, 3.2592, 0.3350],
        1.0000,
    ),
    (
        25,
        [60.2574, -34.0099, 36.2677],
        [60.4626, -34.1751, 39.4387],
        1.2644,
    ),
    (
        26,
        [63.0109, -31.0961, -5.8663],
        [62.8187, -29.7946, -4.0864],
        1.2630,
    ),
    (
        27,
        [61.2901, 3.7196, -5.3901],
        [61.4292, 2.2480, -4.9620],
        1.8731,
    ),
    (
        28,
        [35.0831, -44.1164, 3.7933],
        [35.0232, -40.0716, 1.5901],
        1.8645,
    ),
    (
        29,
        [22.7233, 20.0904, -46.6940],
        [23.0331, 14.9730, -42.5619],
        2.0373,
    ),
    (
        30,
        [36.4612, 47.8580, 18.3852],
        [36.2715, 50.5065, 21.2231],
        1.4146,
    ),
    (
        31,
        [90.8027, -2.0831, 1.4410],
        [91.1528, -1.6435, 0.0447],
        1.4441,
    ),
    (
        32,
        [90.9257, -0.5406, -0.9208],
        [88.6381, -0.8985, -0.7239],
        1.5381,
    ),
    (
        33,
        [6.7747, -0.2908, -2.4247],
        [5.8714, -0.0985, -2.2286],
        0.6377,
    ),
    (
        34,
        [2.0776, 0.0795, -1.1350],
        [0.9033, -0.0636, -0.5514],
        0.9082,
    ),
];

/// Half a unit in the 4th decimal, the table's precision.
const PUBLISHED_4_DECIMALS: f64 = 5e-5;

#[test]
fn ciede2000_reproduces_all_34_sharma_pairs_including_pair_14() {
    use tristimulus::difference::ciede2000::delta_e_2000;
    use tristimulus::models::lab::Lab;
    for &(n, p, q, expected) in SHARMA_2005 {
        let (a, b) = (Lab::new(p[0], p[1], p[2]), Lab::new(q[0], q[1], q[2]));
        for (d, order) in [
            (delta_e_2000(a, b), "as listed"),
            (delta_e_2000(b, a), "swapped"),
        ] {
            assert!(
                (d - expected).abs() <= PUBLISHED_4_DECIMALS,
                "pair {n} ({order}): {d} vs published {expected}"
            );
        }
    }
}

#[test]
fn ciede2000_pair_14_takes_the_plain_mean_hue_at_exactly_180_degrees() {
    use tristimulus::difference::ciede2000::delta_e_2000;
    use tristimulus::models::lab::Lab;
    // (a', b) exactly opposite: the other branch (mean hue shifted by 180°)
    // would give 4.7461 (pair 15's value), not 4.8045.
    let d = delta_e_2000(Lab::new(50.0, -0.001, 2.49), Lab::new(50.0, 0.001, -2.49));
    assert!((d - 4.8045245082117685).abs() < 1e-12, "{d}");
}
