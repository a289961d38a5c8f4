//! Hostile input: domains. Every method answers only inside its stated
//! domain and every quantity is refused where it has no physical meaning
//! (issue 15 §3, "silent wrong answers"); the commands as a user types them.

#[allow(unused_imports)]
use super::*;

/// `tristim cct --method METHOD` on one stdin line.
fn cct(method: &str, line: &str) -> Output {
    run_with_stdin(&["cct", "--method", method], &format!("{line}\n"))
}

#[test]
fn cct_ohno2013_table_refuses_the_points_it_once_answered_with_nonsense() {
    // Was −2803 K, then 147,335 K at Duv 2.2 (for 1e154, which the CLI
    // now refuses as beyond ±1e150 before any method sees it; 1e100 gives
    // the method the same far-off uv).
    for line in ["0.45,0.1", "1e100,0.3"] {
        let err = assert_clean_failure(&cct("ohno2013-table", line));
        assert!(
            err.contains("<stdin> line 1")
                && err.contains("Ohno (2013)")
                && err.contains("1000–100000 K")
                && err.contains("|Duv| ≤ 0.05"),
            "{line}: {err}"
        );
    }
    // The input is named in shortest form.
    let err = assert_data_error(&cct("ohno2013-table", "1e100,0.3"));
    assert!(err.contains("(-2, -8.999999999999998e-101)"), "{err}");
}

#[test]
fn cct_robertson1968_refuses_instead_of_clamping_to_100000_k() {
    let err = assert_clean_failure(&cct("robertson1968", "0.15,0.06"));
    assert!(
        err.contains("Robertson (1968)") && err.contains("100000 K"),
        "{err}"
    );
}

#[test]
fn cct_hernandez1999_refuses_a_1499_k_point_it_called_590_k() {
    let err = assert_clean_failure(&cct("hernandez1999", "0.5857,0.3931"));
    assert!(
        err.contains("Hernández-Andrés") && err.contains("3000–800000 K"),
        "{err}"
    );
    // The default answers it: 1,499.9 K.
    let out = assert_success(&cct("ohno2013", "0.5857,0.3931"));
    assert!(out.starts_with("1499.9"), "{out}");
}

#[test]
fn cct_every_method_refuses_the_points_the_default_refuses() {
    let methods = [
        "ohno2013",
        "ohno2013-table",
        "robertson1968",
        "mccamy1992",
        "hernandez1999",
        "kang2002",
        "krystek1985",
        "cie-d",
    ];
    for line in [
        "0.45,0.1",
        "1e154,0.3",
        "0.15,0.06",
        "0.2,0.2",
        "0.1,0.8",
        "0,0",
    ] {
        for m in methods {
            let err = assert_clean_failure(&cct(m, line));
            assert!(err.contains("<stdin> line 1"), "{m} {line}: {err}");
        }
    }
    // And all of them answer D65.
    for m in methods {
        let out = assert_success(&cct(m, "0.3127,0.329"));
        let t: f64 = out.split(',').next().unwrap().parse().unwrap();
        assert!((6300.0..6600.0).contains(&t), "{m}: {out}");
    }
}

#[test]
fn cct_mccamy1992_refuses_beyond_12500_k() {
    // 20,000 K on the locus: McCamy's cubic is fitted only up to 12,500 K.
    let err = assert_clean_failure(&cct("mccamy1992", "0.2637,0.2524"));
    assert!(
        err.contains("McCamy (1992)") && err.contains("2000–12500 K"),
        "{err}"
    );
}

/// `tristim radiometry ARGS...` split on spaces, as typed.
fn radiometry(args: &str) -> Output {
    let mut all = vec!["radiometry"];
    all.extend(args.split(' '));
    run(&all)
}

/// The number a successful `tristim radiometry` printed.
fn radiometry_value(args: &str) -> f64 {
    let out = assert_success(&radiometry(args));
    out.trim()
        .parse()
        .unwrap_or_else(|_| panic!("{args}: {out}"))
}

/// Two evaluations of one closed form that differ only in rounding.
const ROUNDING: f64 = 1e-15;

#[test]
fn radiometry_disk_of_huge_or_tiny_radius_is_not_nan() {
    // π L r²/(r² + d²): πL for r ≫ d, πL/2 at r = d (was NaN for both).
    let big = radiometry_value("disk --radiance 1 --radius 1e155 --distance 2");
    assert!((big - std::f64::consts::PI).abs() < 4.0 * ROUNDING, "{big}");
    let tiny = radiometry_value("disk --radiance 1 --radius 1e-300 --distance 1e-300");
    assert!(
        (tiny - std::f64::consts::FRAC_PI_2).abs() < 4.0 * ROUNDING,
        "{tiny}"
    );
}

#[test]
fn radiometry_solid_angle_of_a_huge_rectangle_is_not_zero() {
    // 4 arcsin(1/√5) = 4 atan(1/2) = 1.8546 (was 0).
    let o = radiometry_value("solid-angle rectangle --width 1e155 --height 1 --distance 1");
    assert!((o - 4.0 * 0.5f64.atan()).abs() < 8.0 * ROUNDING, "{o}");
}

#[test]
fn radiometry_illuminance_that_overflows_is_an_error_not_inf() {
    let err = assert_usage_error(&radiometry("illuminance --intensity 100 --distance 1e-155"));
    assert!(
        err.contains("--distance") && err.contains("overflows"),
        "{err}"
    );
}

#[test]
fn radiometry_refuses_negative_intensity_power_and_radiance() {
    for (args, flag) in [
        ("illuminance --intensity=-1 --distance 1", "--intensity -1"),
        ("monochromatic --power=-1 --wavelength 555", "--power -1"),
        (
            "disk --radiance=-1 --radius 1 --distance 1",
            "--radiance -1",
        ),
        (
            "sphere --radiance=-1 --radius 1 --distance 2",
            "--radiance -1",
        ),
        ("exitance --radiance=-1", "--radiance -1"),
    ] {
        let err = assert_usage_error(&radiometry(args));
        assert!(
            err.contains(flag) && err.contains("non-negative"),
            "{args}: {err}"
        );
    }
}

#[test]
fn radiometry_incidence_of_1000_degrees_is_refused_not_wrapped() {
    let err = assert_usage_error(&radiometry(
        "illuminance --intensity 1 --distance 1 --incidence-deg 1000",
    ));
    assert!(
        err.contains("--incidence-deg 1000") && err.contains("[0, 180] degrees"),
        "{err}"
    );
    let err = assert_usage_error(&radiometry("solid-angle cone --half-angle-deg 200"));
    assert!(
        err.contains("--half-angle-deg 200") && err.contains("degrees"),
        "{err}"
    );
    // 60°: cos = 1/2.
    let e = radiometry_value("illuminance --intensity 100 --distance 2 --incidence-deg 60");
    assert!((e - 12.5).abs() < 8.0 * ROUNDING * 12.5, "{e}");
}

#[test]
fn radiometry_exitance_that_overflows_is_an_error_not_inf() {
    let err = assert_usage_error(&radiometry("exitance --radiance 1e308"));
    assert!(
        err.contains("--radiance 1e308") && err.contains("overflows"),
        "{err}"
    );
}

#[test]
fn convert_refuses_a_white_outside_the_spectral_locus() {
    // Was L* = −1,357,347 and b* = 3.6e12. Whites without positive X, Y
    // and Z are refused by the flag's own check; the others inside that
    // triangle but outside the locus by the library's.
    for (white, why) in [
        ("1e-9,1e-9", "inside the spectral locus"),
        ("0.6,0.1", "inside the spectral locus"),
        ("0.73469,0.26531", "x + y"),
        ("0,0.33", "x > 0"),
    ] {
        let err = assert_usage_error(&run(&[
            "convert",
            "--from",
            "srgb",
            "--to",
            "lab",
            "--illuminant",
            white,
            "0.5",
            "0.2",
            "0.1",
        ]));
        assert!(
            err.contains("--illuminant") && err.contains(why),
            "{white}: {err}"
        );
    }
}

#[test]
fn spectrum_daylight_refuses_xy_whose_spectrum_is_negative() {
    let err = assert_clean_failure(&run(&["spectrum", "daylight", "--xy", "0.31,0"]));
    assert!(
        err.contains("(0.31, 0)") && err.contains("negative"),
        "{err}"
    );
    let err = assert_clean_failure(&run(&["spectrum", "daylight", "--xy", "0.2,0.3"]));
    assert!(err.contains("4000–25000 K"), "{err}");
    // Off the locus but a real daylight-like spectrum: still answered.
    assert_success(&run(&["spectrum", "daylight", "--xy", "0.3,0.3"]));
}

#[test]
fn photometry_and_luminous_refuse_what_spectrum_xyz_refuses() {
    let dir = TempDir::new("domains-photometry");
    let negative = dir.file("neg.csv", "500,1\n550,-80\n600,1\n");
    let metres = dir.file("m.csv", "4e-7,1\n5e-7,1\n6e-7,1\n");
    let huge = dir.file("big.csv", "500,1e308\n550,1e308\n600,1e308\n");
    for (file, why) in [
        (&negative, "negative"),
        (&metres, "nanometres"),
        (&huge, "overflow"),
    ] {
        let f = file.to_str().unwrap();
        for args in [
            vec!["spectrum", "photometry", f],
            vec!["radiometry", "luminous", f],
        ] {
            let err = assert_data_error(&run(&args));
            assert!(
                err.contains(f) && err.contains("spectrum 1") && err.contains(why),
                "{args:?}: {err}"
            );
        }
        // spectrum xyz refuses it too.
        assert_clean_failure(&run(&["spectrum", "xyz", f]));
    }
}
