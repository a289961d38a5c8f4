//! Hostile input: brdf_albedo (issue 15, §3). Each test runs the command as
//! a user types it.

use super::*;

/// The albedo and error estimate of a `--with-error` line
/// (`albedo,error,evaluations,integrator`).
fn value_and_error(line: &str) -> (f64, f64, String) {
    let f: Vec<&str> = line.trim().split(',').collect();
    assert_eq!(f.len(), 4, "{line}");
    (
        f[0].parse().unwrap(),
        f[1].parse().unwrap(),
        f[3].to_string(),
    )
}

/// `--theta-deg 1,5` meant 1 (the second angle silently dropped): a list
/// is two angles, printed as a table.
#[test]
fn theta_deg_list_gives_every_angle() {
    let out = run(&[
        "brdf",
        "albedo",
        "--model",
        "lambert",
        "--reflectance",
        "0.5",
        "--theta-deg",
        "1,5",
        "--header",
    ]);
    assert_eq!(assert_success(&out), "theta_deg,albedo\n1,0.5\n5,0.5\n");
}

/// `--theta-deg 0:10:1e-300` overflowed the angle count (a panic in debug
/// builds, an empty table in release): a range is refused above 10,000
/// angles, naming the flag and the smallest step.
#[test]
fn theta_deg_range_is_count_limited() {
    // 10,001 angles are one too many.
    for range in ["0:10:1e-300", "0:10:0.001", "0:90:5e-324"] {
        let err = assert_usage_error(&run(&[
            "brdf",
            "albedo",
            "--model",
            "ggx",
            "--theta-deg",
            range,
        ]));
        assert!(
            err.contains("--theta-deg") && err.contains("more than 10000 angles"),
            "{range}: {err}"
        );
    }
    // 1,000 angles are a table of 1,000 lines (10,000 would take a minute
    // of the adaptive integrator's first grids), after the header.
    let out = run(&[
        "brdf",
        "albedo",
        "--model",
        "lambert",
        "--theta-deg",
        "0:9.99:0.01",
        "--header",
    ]);
    assert_eq!(assert_success(&out).lines().count(), 1_001);
}

/// Angles outside [0, 90] are refused naming the flag, in degrees, in a
/// single angle, a list or a range; a list cannot be mixed with a range.
#[test]
fn theta_deg_outside_the_hemisphere_is_refused_in_degrees() {
    for (arg, culprit) in [
        ("91", "91°"),
        ("-5", "-5°"),
        ("1,95", "95°"),
        ("0:100:10", "100°"),
        ("1e308", "1e308°"),
        ("90.000000000001", "90.000000000001°"),
    ] {
        let err = assert_usage_error(&run(&[
            "brdf",
            "albedo",
            "--model",
            "ggx",
            "--theta-deg",
            arg,
        ]));
        assert!(
            err.contains("--theta-deg") && err.contains(culprit) && err.contains("0–90°"),
            "{arg}: {err}"
        );
    }
    for arg in ["1,,5", "0,5:10:1", "nan", "inf", "0:10", "0:10:0", "10:0:1"] {
        let err = assert_usage_error(&run(&[
            "brdf",
            "albedo",
            "--model",
            "ggx",
            "--theta-deg",
            arg,
        ]));
        assert!(err.contains("--theta-deg"), "{arg}: {err}");
    }
}

/// `--samples 0` was silently raised to 16: refused, as are negative
/// counts and counts above 2^30.
#[test]
fn samples_zero_is_refused() {
    for n in ["0", "15", "-1", "2000000000"] {
        for integrator in ["adaptive", "brdf-sampling", "gauss-legendre"] {
            let err = assert_usage_error(&run(&[
                "brdf",
                "albedo",
                "--model",
                "ggx",
                "--theta-deg",
                "30",
                "--integrator",
                integrator,
                "--samples",
                n,
            ]));
            assert!(err.contains("--samples"), "{n} {integrator}: {err}");
        }
    }
}

/// `--alpha 0 --integrator gauss-legendre` returned 13.04 ± 12.98 for a
/// conserving model: refused as above --tolerance, with the advice to use
/// the adaptive integrator, which gets 1 (a mirror with F = 1).
#[test]
fn gauss_legendre_on_a_mirror_is_refused_not_13() {
    let err = assert_usage_error(&run(&[
        "brdf",
        "albedo",
        "--model",
        "ggx",
        "--alpha",
        "0",
        "--integrator",
        "gauss-legendre",
        "--theta-deg",
        "30",
    ]));
    assert!(
        err.contains("--integrator gauss-legendre") && err.contains("--integrator adaptive"),
        "{err}"
    );
    let out = run(&[
        "brdf",
        "albedo",
        "--model",
        "ggx",
        "--alpha",
        "0",
        "--theta-deg",
        "30",
        "--with-error",
    ]);
    let (value, error, integrator) = value_and_error(&assert_success(&out));
    assert_eq!(integrator, "adaptive");
    // α = 0 is α = 1e-4 (ALPHA_MIN), whose albedo is 1 − 8.3e-10.
    assert!(
        error <= 1e-6 && (value - 1.0).abs() < 1e-6,
        "{value} ± {error}"
    );
}

/// `--integrator stratified` gave 0.18 ± 0.0115 where the truth is ≈ 1
/// (the error estimate 70× too small): refused. And a fixed integrator
/// whose error estimate meets a loose --tolerance but disagrees with the
/// adaptive integrator beyond it (stratified with 1,000 samples on the
/// mirror: 4.7e-5 ± 2.5e-5 against 1) is refused too, naming both.
#[test]
fn an_untrustworthy_fixed_integrator_is_refused() {
    let err = assert_usage_error(&run(&[
        "brdf",
        "albedo",
        "--model",
        "ggx",
        "--alpha",
        "0",
        "--integrator",
        "stratified",
        "--theta-deg",
        "30",
    ]));
    assert!(err.contains("--integrator stratified"), "{err}");
    let err = assert_usage_error(&run(&[
        "brdf",
        "albedo",
        "--model",
        "ggx",
        "--alpha",
        "0",
        "--integrator",
        "stratified",
        "--samples",
        "1000",
        "--theta-deg",
        "30",
        "--tolerance",
        "0.5",
    ]));
    assert!(
        err.contains("not to be trusted") && err.contains("adaptive integrator"),
        "{err}"
    );
    // Where a fixed integrator resolves the lobe it is accepted.
    let out = run(&[
        "brdf",
        "albedo",
        "--model",
        "ggx",
        "--alpha",
        "1",
        "--integrator",
        "brdf-sampling",
        "--theta-deg",
        "0",
        "--with-error",
    ]);
    let (value, error, integrator) = value_and_error(&assert_success(&out));
    assert_eq!(integrator, "brdf-sampling");
    assert!(
        (value - (1.0 - 2f64.ln())).abs() <= 5.0 * error,
        "{value} ± {error}"
    );
}

/// `--fresnel conductor --eta 1e308 --k 3` gave NaN: R → 1 as |η| → ∞, so
/// the albedo is that of F = 1.
#[test]
fn a_conductor_of_huge_index_is_a_perfect_reflector_not_nan() {
    let with = |extra: &[&str]| {
        let mut args = vec![
            "brdf",
            "albedo",
            "--model",
            "ggx",
            "--theta-deg",
            "30",
            "--with-error",
        ];
        args.extend_from_slice(extra);
        value_and_error(&assert_success(&run(&args)))
    };
    let (huge, e1, _) = with(&["--fresnel", "conductor", "--eta", "1e308", "--k", "3"]);
    let (none, e2, _) = with(&[]);
    assert!(
        huge.is_finite() && (huge - none).abs() <= e1 + e2,
        "{huge} vs {none}"
    );
}

/// The default integrator meets the default tolerance 1e-6 where 10⁶ BRDF
/// samples were 3e-4 off: GGX α = 1 at normal incidence, 1 − ln 2.
#[test]
fn the_default_meets_one_minus_ln_2_within_its_tolerance() {
    let out = run(&[
        "brdf",
        "albedo",
        "--model",
        "ggx",
        "--alpha",
        "1",
        "--theta-deg",
        "0",
        "--with-error",
    ]);
    let (value, error, integrator) = value_and_error(&assert_success(&out));
    assert_eq!(integrator, "adaptive");
    let exact = 1.0 - 2f64.ln();
    assert!(
        error <= 1e-6 && (value - exact).abs() <= error,
        "{value} ± {error}"
    );
}

/// When the tolerance cannot be met within the budget the command fails,
/// giving the best estimate and naming --tolerance and --samples; never a
/// silent miss. Phong's own lobe cut by the horizon (a jump) at 1e-9 in
/// the smallest budget that holds the first grid.
#[test]
fn a_tolerance_not_met_within_the_budget_is_an_error_with_the_best_estimate() {
    let err = assert_usage_error(&run(&[
        "brdf",
        "albedo",
        "--model",
        "phong-original",
        "--exponent",
        "1",
        "--theta-deg",
        "60",
        "--tolerance",
        "1e-9",
        "--samples",
        "500000",
    ]));
    assert!(
        err.contains("best estimate") && err.contains("--tolerance") && err.contains("--samples"),
        "{err}"
    );
    // A tolerance below rounding, or not a number, is refused.
    for t in ["0", "1e-13", "nan", "-1"] {
        let err = assert_usage_error(&run(&[
            "brdf",
            "albedo",
            "--model",
            "ggx",
            "--theta-deg",
            "0",
            "--tolerance",
            t,
        ]));
        assert!(err.contains("--tolerance"), "{t}: {err}");
    }
}
