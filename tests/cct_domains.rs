//! Every CCT method answers only inside its stated domain (issue 15 §3):
//! beyond it each returns an error naming the input, the method and the
//! domain, where colour-science clamps or extrapolates; inside it the
//! answers are those of the published formulas.

use tristimulus::models::ucs::Uv1960;
use tristimulus::temperature::{
    MAX_ABS_DUV, PlanckianLocus, cie_d, hernandez1999, kang2002, krystek1985, mccamy1992, ohno2013,
    robertson1968,
};
use tristimulus::xyz::Xy;

fn uv_of(x: f64, y: f64) -> [f64; 2] {
    let uv = Uv1960::from_xy(Xy::new(x, y));
    [uv.u, uv.v]
}

/// Every method's answer for xy, `Ok` holding the CCT.
fn all_methods(x: f64, y: f64) -> Vec<(&'static str, tristimulus::Result<f64>)> {
    static ROWS: std::sync::OnceLock<Vec<[f64; 3]>> = std::sync::OnceLock::new();
    let locus = PlanckianLocus::cie1931_ohno();
    let rows = ROWS.get_or_init(|| ohno2013::table(&locus));
    let (xy, uv) = (Xy::new(x, y), uv_of(x, y));
    vec![
        ("ohno2013", locus.nearest(uv).map(|r| r.0)),
        ("ohno2013-table", ohno2013::cct_duv(uv, rows).map(|r| r.0)),
        ("robertson1968", robertson1968::cct_duv(uv).map(|r| r.0)),
        ("mccamy1992", mccamy1992::cct(xy)),
        ("hernandez1999", hernandez1999::cct(xy)),
        ("kang2002", kang2002::cct(xy)),
        ("krystek1985", krystek1985::cct(uv)),
        ("cie-d", cie_d::cct(xy)),
    ]
}

#[test]
fn every_method_refuses_what_the_default_refuses() {
    // The points the issue names, and a grid over the xy square: wherever
    // the default (the nearest Planckian point) has no answer, no other
    // method may give one.
    let mut points = vec![
        (0.45, 0.1),
        (1e154, 0.3),
        (0.15, 0.06),
        (1e308, 0.3),
        (0.0, 0.0),
        (-0.2, 0.5),
    ];
    for i in 0..=16 {
        for j in 0..=16 {
            points.push((i as f64 * 0.05, j as f64 * 0.05));
        }
    }
    let locus = PlanckianLocus::cie1931_ohno();
    let mut refused = 0;
    for (x, y) in points {
        if locus.nearest(uv_of(x, y)).is_ok() {
            continue;
        }
        refused += 1;
        for (method, r) in all_methods(x, y) {
            assert!(r.is_err(), "{method} answers {r:?} at ({x}, {y})");
        }
    }
    // The grid is mostly far from the locus (161 of these 295 points are
    // refused): the test checks many points.
    assert!(
        refused > 150,
        "only {refused} points refused by the default"
    );
}

#[test]
fn ohno2013_table_refuses_the_extrapolated_parabola() {
    let rows = ohno2013::table(&PlanckianLocus::cie1931_ohno());
    // colour-science: −2,803 K at Duv 0.054, and 147,335 K at Duv 2.2.
    let e = ohno2013::cct_duv(uv_of(0.45, 0.1), &rows).unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("Ohno (2013)") && text.contains("1000–100000 K") && text.contains("0.05"),
        "{text}"
    );
    assert!(
        text.contains("(0.5454545454545454, 0.18181818181818182)"),
        "{text}"
    );
    assert!(ohno2013::cct_duv(uv_of(1e154, 0.3), &rows).is_err());
    // Once Ok(NaN): every row is at infinite distance.
    assert!(ohno2013::cct_duv([1e308, 0.3], &rows).is_err());
}

#[test]
fn robertson1968_refuses_instead_of_clamping_to_100000_k() {
    let e = robertson1968::cct_duv(uv_of(0.15, 0.06)).unwrap_err();
    assert!(e.to_string().contains("Robertson (1968)"), "{e}");
    // Hotter than the 10-mired line, near the locus: 200,000 K.
    let locus = PlanckianLocus::cie1931_ohno();
    let hot = locus.uv_from(200_000.0, 0.0);
    assert!(
        robertson1968::cct_duv(hot)
            .unwrap_err()
            .to_string()
            .contains("above 100000 K")
    );
    // Cooler than the 600-mired line: 1,500 K.
    let cool = locus.uv_from(1500.0, 0.0);
    assert!(
        robertson1968::cct_duv(cool)
            .unwrap_err()
            .to_string()
            .contains("below")
    );
    // 0.06 below the locus at 5,000 K.
    assert!(robertson1968::cct_duv(locus.uv_from(5000.0, -0.06)).is_err());
}

#[test]
fn hernandez1999_refuses_a_point_whose_true_cct_is_1499_k() {
    // colour-science gives 590 K for it.
    let e = hernandez1999::cct(Xy::new(0.5857, 0.3931)).unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("Hernández-Andrés") && text.contains("3000–800000 K"),
        "{text}"
    );
}

#[test]
fn mccamy1992_refuses_beyond_2000_to_12500_k() {
    let locus = PlanckianLocus::cie1931_ohno();
    for t in [1500.0, 20000.0] {
        let xy = Uv1960 {
            u: locus.uv_from(t, 0.0)[0],
            v: locus.uv_from(t, 0.0)[1],
        }
        .to_xy();
        let e = mccamy1992::cct(xy).unwrap_err();
        assert!(e.to_string().contains("2000–12500 K"), "{t}: {e}");
    }
}

/// McCamy's cubic is stated good to about 2 K from 2,856 to 6,504 K on the
/// locus (McCamy 1992, Table I); Hernández-Andrés's sums to about 1 %
/// over their range near the locus: a margin for either at 6,504 K.
const APPROXIMATE_METHOD_K: f64 = 10.0;

#[test]
fn in_domain_points_still_get_every_methods_answer() {
    // D65 (6,504 K, Duv 0.0032) is inside every domain.
    let truth = PlanckianLocus::cie1931_ohno()
        .nearest(uv_of(0.3127, 0.329))
        .unwrap()
        .0;
    for (method, r) in all_methods(0.3127, 0.329) {
        let t = r.unwrap_or_else(|e| panic!("{method}: {e}"));
        if method != "kang2002" && method != "cie-d" {
            assert!(
                (t - truth).abs() < APPROXIMATE_METHOD_K,
                "{method}: {t} K, true {truth} K"
            );
        }
    }
    // Near each domain's edges, on the locus.
    let locus = PlanckianLocus::cie1931_ohno();
    let at = |t: f64| {
        let uv = locus.uv_from(t, 0.0);
        (uv, Uv1960 { u: uv[0], v: uv[1] }.to_xy())
    };
    assert!(robertson1968::cct_duv(at(1700.0).0).is_ok());
    assert!(robertson1968::cct_duv(at(99_000.0).0).is_ok());
    assert!(mccamy1992::cct(at(2010.0).1).is_ok());
    assert!(mccamy1992::cct(at(12_400.0).1).is_ok());
    assert!(hernandez1999::cct(at(3010.0).1).is_ok());
    assert!(hernandez1999::cct(at(790_000.0).1).is_ok());
    let rows = ohno2013::table(&locus);
    for t in [1000.5, 99_000.0] {
        for duv in [-0.049, 0.0, 0.049] {
            let (tt, d) = ohno2013::cct_duv(locus.uv_from(t, duv), &rows).unwrap();
            assert!(
                (tt - t).abs() < 1.0 && (d - duv).abs() < 1e-4,
                "{t} {duv}: {tt} {d}"
            );
        }
    }
}

#[test]
fn the_inverses_refuse_outside_their_domains() {
    let locus = PlanckianLocus::cie1931_ohno();
    // Once Ok(NaN): Planck's law at 1 K is 0/0 in double precision.
    assert!(ohno2013::uv_from_cct_duv(1.0, 0.0, &locus).is_err());
    assert!(ohno2013::uv_from_cct_duv(1e7, 0.0, &locus).is_err());
    assert!(ohno2013::uv_from_cct_duv(6500.0, 0.06, &locus).is_err());
    assert!(ohno2013::uv_from_cct_duv(1000.0, -MAX_ABS_DUV, &locus).is_ok());
    assert!(ohno2013::uv_from_cct_duv(100_000.0, MAX_ABS_DUV, &locus).is_ok());
    // Robertson: down to the 600-mired line, up to infinity (0 mired).
    assert!(robertson1968::uv_from_cct_duv(1500.0, 0.0).is_err());
    assert!(robertson1968::uv_from_cct_duv(robertson1968::DOMAIN_K.0, 0.0).is_ok());
    assert!(robertson1968::uv_from_cct_duv(f64::INFINITY, 0.0).is_ok());
    assert!(robertson1968::uv_from_cct_duv(6500.0, -0.06).is_err());
    // Krystek: 1,000–15,000 K.
    assert!(krystek1985::uv(999.0).is_err() && krystek1985::uv(15_001.0).is_err());
    assert!(krystek1985::uv(1000.0).is_ok() && krystek1985::uv(15_000.0).is_ok());
    assert!(kang2002::xy(1666.0).is_err() && cie_d::xy(3999.0).is_err());
}

#[test]
fn cct_functions_give_err_or_a_finite_value_for_hostile_input() {
    let hostile = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        f64::MIN_POSITIVE / 2.0,
        1e308,
        -1e308,
        1e-308,
        -1e-308,
        -1.0,
        0.3,
    ];
    let locus = PlanckianLocus::cie1931_ohno();
    let rows = ohno2013::table(&locus);
    let finite = |what: &str, v: &[f64]| {
        assert!(v.iter().all(|x| x.is_finite()), "{what}: Ok({v:?})");
    };
    for &a in &hostile {
        for &b in &hostile {
            let at = format!("({a}, {b})");
            for (method, r) in all_methods(a, b) {
                if let Ok(t) = r {
                    finite(&format!("{method} {at}"), &[t]);
                }
            }
            if let Ok((t, d)) = ohno2013::cct_duv([a, b], &rows) {
                finite(&format!("ohno2013::cct_duv {at}"), &[t, d]);
            }
            if let Ok((t, d)) = robertson1968::cct_duv([a, b]) {
                finite(&format!("robertson1968::cct_duv {at}"), &[t, d]);
            }
            if let Ok(uv) = ohno2013::uv_from_cct_duv(a, b, &locus) {
                finite(&format!("ohno2013::uv_from_cct_duv {at}"), &uv);
            }
            if let Ok(uv) = robertson1968::uv_from_cct_duv(a, b) {
                finite(&format!("robertson1968::uv_from_cct_duv {at}"), &uv);
            }
        }
        for (what, r) in [
            ("krystek1985::uv", krystek1985::uv(a).map(|p| p.to_vec())),
            ("kang2002::xy", kang2002::xy(a).map(|p| vec![p.x, p.y])),
            ("cie_d::xy", cie_d::xy(a).map(|p| vec![p.x, p.y])),
        ] {
            if let Ok(v) = r {
                finite(&format!("{what} {a}"), &v);
            }
        }
    }
}
