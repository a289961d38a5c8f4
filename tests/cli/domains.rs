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
    // Was −2803 K, then 147,335 K at Duv 2.2.
    for line in ["0.45,0.1", "1e154,0.3"] {
        let err = assert_clean_failure(&cct("ohno2013-table", line));
        assert!(
            err.contains("stdin line 1")
                && err.contains("Ohno (2013)")
                && err.contains("1000–100000 K")
                && err.contains("|Duv| ≤ 0.05"),
            "{line}: {err}"
        );
    }
    // The input is named in shortest form.
    let err = assert_clean_failure(&cct("ohno2013-table", "1e154,0.3"));
    assert!(err.contains("(-2, -8.999999999999999e-155)"), "{err}");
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
            assert!(err.contains("stdin line 1"), "{m} {line}: {err}");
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
