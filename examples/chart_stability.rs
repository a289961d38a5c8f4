//! The stability sweeps: each method's error against the coordinate where it
//! grows, with the point past which the method should no longer be used.
//!
//! `cargo run --release --example chart_stability` writes, under
//! docs/charts/, `stability-*.csv` and `stability-*.svg` for each sweep and
//! `stability.md`, which says what each chart shows, what its "true" values
//! come from, and the cut-off points found. Deterministic (fixed grids, fixed
//! seeds).
//!
//! 1. CCT error against Duv, every method (truth: points placed at a known
//!    temperature along the exact Planckian locus's normal).
//! 2. McCamy 1992 and Robertson 1968 far from the locus: error against T at
//!    Duv 0, ±0.049 (same truth; just inside the |Duv| ≤ 0.05 the methods take).
//! 3. CIEDE2000 across a 180° hue difference (the discontinuity of the mean
//!    hue), beside ΔE*ab.
//! 4. GGX albedo error against α (at θo = 0° and 60°) and against θo (at
//!    α = 0.05), per integrator at 10⁵ evaluations (truth: the
//!    library's own `eval` integrated over the half-vector hemisphere with
//!    the lobe's width mapped out, Gauss–Legendre × trapezoid, checked by
//!    doubling both orders).
//! 5. Sprague, cubic spline and linear interpolation near the ends of the
//!    data (truth: the analytic function sampled).
//! 6. The solid angle of a tiny cap: naive 2π(1 − cos θ) against the
//!    library's 4π sin²(θ/2) (truth: the Taylor series, summed to
//!    convergence).

#[path = "support/svg.rs"]
mod svg;

use std::f64::consts::PI;
use std::fmt::Write as _;

use nalgebra::Vector3;
use svg::{Axis, Chart, Marker, PALETTE, Series};
use tristimulus::brdf::fresnel::Fresnel;
use tristimulus::brdf::microfacet::{Distribution, Microfacet, Smith};
use tristimulus::brdf::{Brdf, Integrator, albedo};
use tristimulus::difference::{Method, delta_e};
use tristimulus::models::lab::Lab;
use tristimulus::models::ucs::Uv1960;
use tristimulus::quadrature::gauss_legendre;
use tristimulus::radiometry::solid_angle;
use tristimulus::spectrum::{Interpolator, Spectrum};
use tristimulus::temperature::{
    PlanckianLocus, cie_d, hernandez1999, kang2002, krystek1985, mccamy1992, ohno2013,
    robertson1968,
};

const OUT: &str = "docs/charts";

/// A CCT method past which its error is too large: 1 K (a just-noticeable
/// CCT difference is several kelvin at 6500 K; 1 K keeps clear of it).
const CCT_LIMIT_K: f64 = 1.0;

/// An albedo error past which an integrator is not fit to use: 1e-3, a
/// tenth of a percent of a lobe that conserves energy.
const ALBEDO_LIMIT: f64 = 1e-3;

/// The naive cap form's limit: 1e-6 relative.
const CAP_LIMIT: f64 = 1e-6;

/// The albedo integrators' budget: evaluations per estimate.
const ALBEDO_BUDGET: usize = 100_000;

fn write(name: &str, csv: &str, chart: &Chart) {
    std::fs::create_dir_all(OUT).unwrap();
    std::fs::write(format!("{OUT}/{name}.csv"), csv).unwrap();
    std::fs::write(format!("{OUT}/{name}.svg"), chart.svg()).unwrap();
    eprintln!("wrote {OUT}/{name}.csv and .svg");
}

fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| (lo.ln() + (hi.ln() - lo.ln()) * i as f64 / (n - 1) as f64).exp())
        .collect()
}

/// `v` raised to `floor` for plotting on a log axis, with NaN (a refused
/// input) kept as NaN, a gap, not floored (`f64::max` would return the floor).
fn floor_keeping_nan(v: f64, floor: f64) -> f64 {
    if v.is_nan() { v } else { v.max(floor) }
}

/// The runs of consecutive points whose y is at most `limit`, as
/// "a–b, c–d" in x (formatted by `fmt`), or "none".
fn runs(points: &[(f64, f64)], limit: f64, fmt: impl Fn(f64) -> String) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut start: Option<f64> = None;
    let mut last = 0.0;
    for &(x, y) in points {
        if y <= limit {
            start.get_or_insert(x);
            last = x;
        } else if let Some(a) = start.take() {
            out.push(if a == last {
                fmt(a)
            } else {
                format!("{}–{}", fmt(a), fmt(last))
            });
        }
    }
    if let Some(a) = start {
        out.push(if a == last {
            fmt(a)
        } else {
            format!("{}–{}", fmt(a), fmt(last))
        });
    }
    if out.is_empty() {
        "none".into()
    } else {
        out.join(", ")
    }
}

type CctMethod<'a> = (
    &'static str,
    (f64, f64),
    Box<dyn Fn([f64; 2]) -> Option<f64> + 'a>,
);

fn cct_methods<'a>(locus: &'a PlanckianLocus, table: &'a [[f64; 3]]) -> Vec<CctMethod<'a>> {
    let xy = |uv: [f64; 2]| Uv1960 { u: uv[0], v: uv[1] }.to_xy();
    vec![
        (
            "exact (nearest locus point)",
            (1000.0, 100_000.0),
            Box::new(|uv| locus.nearest(uv).ok().map(|r| r.0)),
        ),
        (
            "Ohno 2013 (table)",
            (1000.0, 100_000.0),
            Box::new(move |uv| ohno2013::cct_duv(uv, table).ok().map(|r| r.0)),
        ),
        (
            "Robertson 1968",
            (1667.0, 100_000.0),
            Box::new(|uv| robertson1968::cct_duv(uv).ok().map(|r| r.0)),
        ),
        (
            "McCamy 1992",
            (1000.0, 100_000.0),
            Box::new(move |uv| mccamy1992::cct(xy(uv)).ok()),
        ),
        (
            "Hernández-Andrés 1999",
            (1000.0, 100_000.0),
            Box::new(move |uv| hernandez1999::cct(xy(uv)).ok()),
        ),
        (
            "Kang 2002",
            kang2002::DOMAIN_K,
            Box::new(move |uv| kang2002::cct(xy(uv)).ok()),
        ),
        (
            "Krystek 1985",
            krystek1985::DOMAIN_K,
            Box::new(|uv| krystek1985::cct(uv).ok()),
        ),
        (
            "CIE daylight",
            (4000.0, 25000.0),
            Box::new(move |uv| cie_d::cct(xy(uv)).ok()),
        ),
    ]
}

/// Chart 1: the largest |ΔT| over 2,000–20,000 K (within each method's
/// domain) against Duv.
fn cct_vs_duv(md: &mut String) {
    let locus = PlanckianLocus::cie1931_ohno();
    let table = ohno2013::table(&locus);
    let methods = cct_methods(&locus, &table);
    let temps = log_grid(2000.0, 20000.0, 41);
    let duvs: Vec<f64> = (-40..=40).map(|i| i as f64 * 0.0025).collect();
    let mut csv = String::from("method,duv,max_abs_error_k,points_answered\n");
    let mut series = Vec::new();
    let _ = writeln!(
        md,
        "## 1. CCT error against Duv: `stability-cct-duv.svg`\n\n\
         ![CCT error against Duv](stability-cct-duv.svg)\n\n\
         The largest |CCT − T| over 41 temperatures 2,000–20,000 K (log-spaced, within each \
         method's domain) at each Duv from −0.1 to 0.1. Truth: the points are placed at temperature \
         T and distance Duv along the normal of the exact Planckian locus \
         (`PlanckianLocus::uv_from`, CIE 1931 2°, c2 = 1.4388e-2 m·K), so their CCT is T by \
         construction. Gaps are inputs the method refuses. Limit: {CCT_LIMIT_K} K.\n\n\
         | method | largest error at Duv = 0 | Duv where under {CCT_LIMIT_K} K | \\|Duv\\| where the error passes twice its on-locus value |\n|---|---|---|---|"
    );
    for (i, (name, (lo, hi), f)) in methods.iter().enumerate() {
        let mut pts = Vec::new();
        let mut raw = Vec::new();
        for &d in &duvs {
            let mut worst = f64::NAN;
            let mut n = 0;
            for &t in temps.iter().filter(|&&t| t >= *lo && t <= *hi) {
                if let Some(c) = f(locus.uv_from(t, d)) {
                    let e = (c - t).abs();
                    worst = if worst.is_nan() { e } else { worst.max(e) };
                    n += 1;
                }
            }
            let _ = writeln!(csv, "{name},{d},{worst:e},{n}");
            pts.push((d, floor_keeping_nan(worst, 1e-7)));
            raw.push((d, worst));
        }
        let at0 = raw[40].1;
        let under = runs(&raw, CCT_LIMIT_K, |d| format!("{d}"));
        // The smallest |Duv| (either side) where the error passes 2 × at0.
        let doubled = (1..=40)
            .find(|&k| {
                let (a, b) = (raw[40 - k].1, raw[40 + k].1);
                // NaN (refused) counts as passing.
                a.is_nan() || b.is_nan() || a > 2.0 * at0 || b > 2.0 * at0
            })
            .map_or("beyond 0.1".to_string(), |k| {
                let refused = raw[40 - k].1.is_nan() || raw[40 + k].1.is_nan();
                format!(
                    "{}{}",
                    k as f64 * 0.0025,
                    if refused { " (refused from there)" } else { "" }
                )
            });
        let _ = writeln!(md, "| {name} | {at0:.3e} K | {under} | {doubled} |");
        series.push(Series {
            name: name.to_string(),
            colour: PALETTE[i].into(),
            points: pts,
            dashed: false,
        });
    }
    md.push('\n');
    let chart = Chart {
        title: "CCT methods: largest |CCT − T| over 2,000–20,000 K against Duv".into(),
        x: Axis {
            label: "Duv (distance from the Planckian locus in CIE 1960 uv)".into(),
            lo: -0.1,
            hi: 0.1,
            log: false,
        },
        y: Axis {
            label: "largest |CCT − T| (K)".into(),
            lo: 1e-7,
            hi: 1e5,
            log: true,
        },
        series,
        markers: vec![Marker {
            vertical: false,
            value: CCT_LIMIT_K,
            label: format!("{CCT_LIMIT_K} K"),
            colour: "#d62728".into(),
        }],
    };
    write("stability-cct-duv", &csv, &chart);
}

/// Chart 2: McCamy and Robertson (and Ohno's table for contrast) against T
/// at Duv 0 and ±0.049 (just inside the |Duv| ≤ 0.05 the methods take, so
/// that rounding at the edge does not refuse the points).
fn cct_far(md: &mut String) {
    let locus = PlanckianLocus::cie1931_ohno();
    let table = ohno2013::table(&locus);
    let methods = cct_methods(&locus, &table);
    let temps = log_grid(1000.0, 100_000.0, 121);
    let mut csv = String::from("method,duv,t_k,abs_error_k\n");
    let mut series = Vec::new();
    let _ = writeln!(
        md,
        "## 2. McCamy 1992 and Robertson 1968 far from the locus: `stability-cct-far.svg`\n\n\
         ![McCamy and Robertson far from the locus](stability-cct-far.svg)\n\n\
         |CCT − T| against T at Duv = 0 (solid) and ±0.049 (dashed: dark +0.049, above the locus; light −0.049, below; \
         just inside the |Duv| ≤ 0.05 the methods take), \
         same truth as chart 1. Limit: {CCT_LIMIT_K} K.\n\n\
         | method | Duv | T where under {CCT_LIMIT_K} K |\n|---|---|---|"
    );
    let mut colour = 0;
    for (name, _, f) in methods
        .iter()
        .filter(|m| matches!(m.0, "McCamy 1992" | "Robertson 1968" | "Ohno 2013 (table)"))
    {
        for d in [0.0, 0.049, -0.049] {
            let pts: Vec<(f64, f64)> = temps
                .iter()
                .map(|&t| {
                    let e = f(locus.uv_from(t, d)).map_or(f64::NAN, |c| (c - t).abs());
                    let _ = writeln!(csv, "{name},{d},{t},{e:e}");
                    (t, floor_keeping_nan(e, 1e-7))
                })
                .collect();
            let n_ok = pts.iter().filter(|p| p.1 <= CCT_LIMIT_K).count();
            let range = format!(
                "{} ({n_ok} of {} points)",
                runs(&pts, CCT_LIMIT_K, |t| format!("{t:.0} K")),
                pts.len()
            );
            let _ = writeln!(md, "| {name} | {d} | {range} |");
            series.push(Series {
                name: format!("{name}, Duv {d}"),
                colour: PALETTE[colour].into(),
                points: pts,
                dashed: d != 0.0,
            });
            if d < 0.0 {
                colour += 1;
            }
        }
    }
    // Distinguish +0.049 and −0.049 by a lighter colour for −.
    for s in series.iter_mut().filter(|s| s.name.ends_with("-0.049")) {
        s.colour = match s.colour.as_str() {
            "#1f77b4" => "#9ecae1".into(),
            "#d62728" => "#fc9272".into(),
            _ => "#a1d99b".into(),
        };
    }
    md.push('\n');
    let chart = Chart {
        title: "McCamy 1992 and Robertson 1968 far from the locus: |CCT − T| against T".into(),
        x: Axis {
            label: "T (K)".into(),
            lo: 1000.0,
            hi: 100_000.0,
            log: true,
        },
        y: Axis {
            label: "|CCT − T| (K)".into(),
            lo: 1e-7,
            hi: 1e6,
            log: true,
        },
        series,
        markers: vec![Marker {
            vertical: false,
            value: CCT_LIMIT_K,
            label: format!("{CCT_LIMIT_K} K"),
            colour: "#d62728".into(),
        }],
    };
    write("stability-cct-far", &csv, &chart);
}

/// Chart 3: ΔE2000 and ΔE*ab of two colours of chroma 20 at L* = 50 whose
/// hues differ by 170°–190°, for several reference hues.
fn de2000_hue(md: &mut String) {
    let lab = |h_deg: f64| {
        let h = h_deg.to_radians();
        Lab::new(50.0, 20.0 * h.cos(), 20.0 * h.sin())
    };
    let de2000 = Method::Ciede2000 {
        k_l: 1.0,
        k_c: 1.0,
        k_h: 1.0,
    };
    let dh: Vec<f64> = (0..=400).map(|i| 170.0 + i as f64 * 0.05).collect();
    let mut csv = String::from("reference_hue_deg,hue_difference_deg,de2000,de1976\n");
    let mut series = Vec::new();
    let _ = writeln!(
        md,
        "## 3. CIEDE2000 across a 180° hue difference: `stability-de2000-hue.svg`\n\n\
         ![CIEDE2000 near 180°](stability-de2000-hue.svg)\n\n\
         ΔE2000 (solid) and ΔE*ab (dashed, the same for every reference hue) between L* = 50, C* = 20 \
         colours at hue h and h + Δh. CIEDE2000's mean hue h̄ jumps by 180° where |Δh| passes 180° \
         (Sharma, Wu & Dalal 2005, note 2), so its weighting T(h̄) and the rotation term jump: the \
         formula is discontinuous there, not wrong, and a pair near 180° apart gets a ΔE that \
         depends on which side of 180° rounding puts it. There is no truth to compare with: the jump \
         is the finding. Do not rely on ΔE2000 to rank pairs whose hues are within a degree of \
         opposite (they are also far apart: ΔE2000 ≈ 29–49 here).\n\n\
         | reference hue | ΔE2000 at 179.95° | at 180.05° | jump |\n|---|---|---|---|"
    );
    for (i, h1) in [10.0, 100.0, 200.0, 300.0].into_iter().enumerate() {
        let pts: Vec<(f64, f64)> = dh
            .iter()
            .map(|&d| {
                let (a, b) = (lab(h1), lab(h1 + d));
                let e = delta_e(a, b, de2000);
                let _ = writeln!(csv, "{h1},{d},{e},{}", delta_e(a, b, Method::Cie1976));
                (d, e)
            })
            .collect();
        let below = delta_e(lab(h1), lab(h1 + 179.95), de2000);
        let above = delta_e(lab(h1), lab(h1 + 180.05), de2000);
        let _ = writeln!(
            md,
            "| {h1}° | {below:.4} | {above:.4} | {:.4} |",
            above - below
        );
        series.push(Series {
            name: format!("ΔE2000, h = {h1}°"),
            colour: PALETTE[i].into(),
            points: pts,
            dashed: false,
        });
    }
    series.push(Series {
        name: "ΔE*ab (any h)".into(),
        colour: "#444".into(),
        points: dh
            .iter()
            .map(|&d| (d, delta_e(lab(10.0), lab(10.0 + d), Method::Cie1976)))
            .collect(),
        dashed: true,
    });
    md.push('\n');
    let chart = Chart {
        title: "CIEDE2000 across a 180° hue difference (L* = 50, C* = 20)".into(),
        x: Axis {
            label: "hue difference Δh (degrees)".into(),
            lo: 170.0,
            hi: 190.0,
            log: false,
        },
        y: Axis {
            label: "ΔE".into(),
            lo: 20.0,
            hi: 50.0,
            log: false,
        },
        series,
        markers: vec![Marker {
            vertical: true,
            value: 180.0,
            label: "180°".into(),
            colour: "#d62728".into(),
        }],
    };
    write("stability-de2000-hue", &csv, &chart);
}

fn ggx(alpha: f64) -> Microfacet {
    Microfacet::isotropic(
        Distribution::Ggx,
        alpha,
        Smith::HeightCorrelated,
        Fresnel::None,
    )
    .unwrap()
}

fn dir(theta: f64, phi: f64) -> Vector3<f64> {
    Vector3::new(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

/// The albedo ∫ f_r cos θi dωi of `brdf` at `wo`, over the half-vector
/// hemisphere: ωi = reflect(ωo about h), dωi = 4 (ωo·h) dωh. For each φh
/// (trapezoid rule: the integrand is periodic in φ) θh runs from 0 to where
/// ωi leaves the hemisphere (found by bisection, so the integrand is smooth
/// on the interval) and is mapped by θh = atan(α tan s), which spreads a
/// lobe of width α over s (Gauss–Legendre in s).
fn albedo_reference(b: &Microfacet, alpha: f64, wo: Vector3<f64>, n_s: usize, n_phi: usize) -> f64 {
    let gl = gauss_legendre(n_s);
    let wi_of = |h: Vector3<f64>| 2.0 * wo.dot(&h) * h - wo;
    let ok = |th: f64, ph: f64| {
        let h = dir(th, ph);
        wi_of(h).z > 0.0 && wo.dot(&h) > 0.0
    };
    let mut total = 0.0;
    for j in 0..n_phi {
        let ph = 2.0 * PI * (j as f64 + 0.5) / n_phi as f64;
        // The largest θh with ωi above the horizon.
        let (mut lo, mut hi) = (0.0, PI / 2.0);
        if ok(hi, ph) {
            lo = hi;
        } else {
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                if ok(mid, ph) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
        }
        let s_max = (lo.tan() / alpha).atan();
        let mut inner = 0.0;
        for &(x, w) in &gl {
            let s = 0.5 * s_max * (x + 1.0);
            let t = s.tan();
            let th = (alpha * t).atan();
            // dθh/ds = α sec²s / (1 + α² tan²s)
            let jac = alpha / (s.cos().powi(2) * (1.0 + alpha * alpha * t * t));
            let h = dir(th, ph);
            let wi = wi_of(h);
            if wi.z <= 0.0 {
                continue;
            }
            let f = b.eval(wo, wi) * wi.z * 4.0 * wo.dot(&h);
            inner += 0.5 * s_max * w * f * th.sin() * jac;
        }
        total += inner * 2.0 * PI / n_phi as f64;
    }
    total
}

/// The reference and its own error estimate (the change on doubling both
/// orders).
fn albedo_truth(alpha: f64, theta_o: f64) -> (f64, f64) {
    let b = ggx(alpha);
    let wo = dir(theta_o, 0.0);
    let coarse = albedo_reference(&b, alpha, wo, 96, 192);
    let fine = albedo_reference(&b, alpha, wo, 192, 384);
    (fine, (fine - coarse).abs())
}

const INTEGRATORS: [&str; 5] = [
    "gauss-legendre",
    "stratified",
    "halton",
    "cosine",
    "brdf-sampling",
];

fn albedo_error(alpha: f64, theta_o: f64, truth: f64, integrator: &str) -> f64 {
    let i = Integrator::with_budget(integrator, ALBEDO_BUDGET).unwrap();
    albedo(&ggx(alpha), dir(theta_o, 0.0), i, 1).map_or(f64::NAN, |e| (e.value - truth).abs())
}

/// Chart 4: GGX albedo error against α (θo = 0°, 60°) and θo (α = 0.05).
fn ggx_albedo(md: &mut String) {
    let alphas = log_grid(1e-3, 1.0, 25);
    let header = "sweep,integrator,alpha,theta_o_deg,truth,truth_error,abs_error\n";
    let mut csv = String::from(header);
    let mut csv_theta = String::from(header);
    let _ = writeln!(
        md,
        "## 4. GGX albedo error against α and θo: `stability-ggx-alpha.svg`, `stability-ggx-theta.svg`\n\n\
         ![GGX albedo error against α](stability-ggx-alpha.svg)\n\n\
         ![GGX albedo error against θo](stability-ggx-theta.svg)\n\n\
         |estimate − truth| of the albedo of GGX (height-correlated Smith, no Fresnel) by each \
         integrator of `brdf::albedo` at {ALBEDO_BUDGET} evaluations (`Integrator::with_budget`, seed \
         1). Truth: the library's own `eval` integrated over the half-vector hemisphere, the lobe \
         mapped by θh = atan(α tan s) and the domain cut where ωi leaves the hemisphere \
         (Gauss–Legendre 192 in s × trapezoid 384 in φ); its own error, the change from \
         96 × 192, is at most the figure below. Limit: {ALBEDO_LIMIT}.\n"
    );
    let mut worst_truth_err = 0f64;
    let mut alpha_series = Vec::new();
    let mut usable_rows = String::new();
    for (k, theta_deg) in [0.0f64, 60.0].into_iter().enumerate() {
        let truths: Vec<(f64, f64)> = alphas
            .iter()
            .map(|&a| albedo_truth(a, theta_deg.to_radians()))
            .collect();
        for (i, name) in INTEGRATORS.iter().enumerate() {
            let pts: Vec<(f64, f64)> = alphas
                .iter()
                .zip(&truths)
                .map(|(&a, &(t, te))| {
                    worst_truth_err = worst_truth_err.max(te);
                    let e = albedo_error(a, theta_deg.to_radians(), t, name);
                    let _ = writeln!(csv, "alpha,{name},{a},{theta_deg},{t},{te:e},{e:e}");
                    (a, floor_keeping_nan(e, 1e-16))
                })
                .collect();
            let _ = writeln!(
                usable_rows,
                "| {name} | θo = {theta_deg}°, α in 0.001–1 | α = {} |",
                runs(&pts, ALBEDO_LIMIT, |a| format!("{a:.3}"))
            );
            alpha_series.push(Series {
                name: format!("{}, θo = {theta_deg}°", svg::integrator_label(name)),
                colour: PALETTE[i].into(),
                points: pts,
                dashed: k == 1,
            });
        }
    }
    let thetas: Vec<f64> = (0..=30).map(|i| i as f64 * 89.0 / 30.0).collect();
    let alpha = 0.05;
    let truths: Vec<(f64, f64)> = thetas
        .iter()
        .map(|&t| albedo_truth(alpha, t.to_radians()))
        .collect();
    let mut theta_series = Vec::new();
    for (i, name) in INTEGRATORS.iter().enumerate() {
        let pts: Vec<(f64, f64)> = thetas
            .iter()
            .zip(&truths)
            .map(|(&th, &(t, te))| {
                worst_truth_err = worst_truth_err.max(te);
                let e = albedo_error(alpha, th.to_radians(), t, name);
                let _ = writeln!(csv_theta, "theta,{name},{alpha},{th},{t},{te:e},{e:e}");
                (th, floor_keeping_nan(e, 1e-16))
            })
            .collect();
        let _ = writeln!(
            usable_rows,
            "| {name} | α = {alpha}, θo in 0–89° | θo = {} |",
            runs(&pts, ALBEDO_LIMIT, |t| format!("{t:.1}°"))
        );
        theta_series.push(Series {
            name: svg::integrator_label(name).to_string(),
            colour: PALETTE[i].into(),
            points: pts,
            dashed: false,
        });
    }
    let _ = writeln!(
        md,
        "Largest error of the truth itself: {worst_truth_err:.1e}.\n\n\
         | integrator | sweep | where the error is under {ALBEDO_LIMIT} |\n|---|---|---|\n{usable_rows}\n\
         The Monte Carlo integrators' errors at 10⁵ evaluations are noise (seed 1), so single points \
         dip under the limit by chance; Gauss–Legendre's are not, and it fails where the lobe \
         (width α) is narrower than its node spacing at the lobe (grazing θo, small α off normal \
         incidence).\n"
    );
    let limit = || Marker {
        vertical: false,
        value: ALBEDO_LIMIT,
        label: format!("{ALBEDO_LIMIT}"),
        colour: "#d62728".into(),
    };
    write(
        "stability-ggx-alpha",
        &csv,
        &Chart {
            title: format!(
                "GGX albedo: |estimate − truth| against α, {ALBEDO_BUDGET} evaluations (solid θo = 0°, dashed 60°)"
            ),
            x: Axis {
                label: "α".into(),
                lo: 1e-3,
                hi: 1.0,
                log: true,
            },
            y: Axis {
                label: "|albedo − truth|".into(),
                lo: 1e-16,
                hi: 10.0,
                log: true,
            },
            series: alpha_series,
            markers: vec![limit()],
        },
    );
    write(
        "stability-ggx-theta",
        &csv_theta,
        &Chart {
            title: format!(
                "GGX albedo at α = {alpha}: |estimate − truth| against θo, {ALBEDO_BUDGET} evaluations"
            ),
            x: Axis {
                label: "θo (degrees)".into(),
                lo: 0.0,
                hi: 90.0,
                log: false,
            },
            y: Axis {
                label: "|albedo − truth|".into(),
                lo: 1e-16,
                hi: 10.0,
                log: true,
            },
            series: theta_series,
            markers: vec![limit()],
        },
    );
}

/// Chart 5: interpolation error near the ends of 10 nm data.
fn sprague_ends(md: &mut String) {
    let f = |l: f64| (-((l - 550.0) / 60.0).powi(2)).exp() + 0.3 * (l / 23.0).sin();
    let wl: Vec<f64> = (0..=30).map(|i| 400.0 + 10.0 * i as f64).collect();
    let values: Vec<f64> = wl.iter().map(|&l| f(l)).collect();
    let at: Vec<f64> = (0..=600).map(|i| 400.0 + 0.5 * i as f64).collect();
    let mut csv = String::from("interpolator,wavelength_nm,abs_error\n");
    let mut series = Vec::new();
    let _ = writeln!(
        md,
        "## 5. Interpolation near the ends of the data: `stability-sprague-ends.svg`\n\n\
         ![Sprague near the ends](stability-sprague-ends.svg)\n\n\
         |interpolated − f(λ)| for f(λ) = exp(−((λ − 550)/60)²) + 0.3 sin(λ/23) sampled at 10 nm \
         over 400–700 nm, evaluated every 0.5 nm. Truth: f itself. Sprague (1880) extends the data by \
         two extrapolated samples each side (CIE 167's boundary coefficients), so its first and last \
         two intervals carry that extrapolation's error; the not-a-knot spline's end intervals \
         likewise. Cut-off: where the error passes 10 × the method's largest error over the interior \
         (420–680 nm).\n\n\
         | interpolator | interior max (420–680 nm) | max in 400–420 nm | max in 680–700 nm | worse than 10 × interior |\n|---|---|---|---|---|"
    );
    for (i, (name, kind)) in [
        ("Sprague", Interpolator::Sprague),
        ("cubic spline", Interpolator::CubicSpline),
        ("linear", Interpolator::Linear),
    ]
    .into_iter()
    .enumerate()
    {
        let s = Spectrum::new(wl.clone(), values.clone())
            .unwrap()
            .with_interpolator(kind);
        let got = s.sample(&at).unwrap();
        let pts: Vec<(f64, f64)> = at
            .iter()
            .zip(&got)
            .map(|(&l, &g)| {
                let e = (g - f(l)).abs();
                let _ = writeln!(csv, "{name},{l},{e:e}");
                (l, floor_keeping_nan(e, 1e-12))
            })
            .collect();
        let max_in = |lo: f64, hi: f64| {
            pts.iter()
                .filter(|p| p.0 >= lo && p.0 <= hi)
                .map(|p| p.1)
                .fold(0.0, f64::max)
        };
        let interior = max_in(420.0, 680.0);
        let bad: Vec<f64> = pts
            .iter()
            .filter(|p| p.1 > 10.0 * interior)
            .map(|p| p.0)
            .collect();
        let bad_text = if bad.is_empty() {
            "nowhere".into()
        } else {
            let lo: Vec<&f64> = bad.iter().filter(|&&l| l < 550.0).collect();
            let hi: Vec<&f64> = bad.iter().filter(|&&l| l >= 550.0).collect();
            let span = |v: &[&f64]| match (v.first(), v.last()) {
                (Some(a), Some(b)) => format!("{a}–{b} nm"),
                _ => "—".into(),
            };
            format!("{}, {}", span(&lo), span(&hi))
        };
        let _ = writeln!(
            md,
            "| {name} | {interior:.2e} | {:.2e} | {:.2e} | {bad_text} |",
            max_in(400.0, 420.0),
            max_in(680.0, 700.0)
        );
        series.push(Series {
            name: name.into(),
            colour: PALETTE[i].into(),
            points: pts,
            dashed: false,
        });
    }
    md.push('\n');
    write(
        "stability-sprague-ends",
        &csv,
        &Chart {
            title: "Interpolating 10 nm data: |error| against wavelength".into(),
            x: Axis {
                label: "wavelength (nm); data 400–700 nm at 10 nm".into(),
                lo: 400.0,
                hi: 700.0,
                log: false,
            },
            y: Axis {
                label: "|interpolated − f(λ)|".into(),
                lo: 1e-12,
                hi: 1.0,
                log: true,
            },
            series,
            markers: vec![
                Marker {
                    vertical: true,
                    value: 420.0,
                    label: "420 nm".into(),
                    colour: "#d62728".into(),
                },
                Marker {
                    vertical: true,
                    value: 680.0,
                    label: "680 nm".into(),
                    colour: "#d62728".into(),
                },
            ],
        },
    );
}

/// 2π(1 − cos θ) by its Taylor series 2π Σ (−1)^(k+1) θ^(2k) / (2k)!,
/// summed until the terms no longer change the sum (θ ≤ 1: the terms fall
/// by θ²/12 or faster, so no cancellation beyond the first term's rounding).
fn cap_series(theta: f64) -> f64 {
    let t2 = theta * theta;
    let mut term = t2 / 2.0;
    let mut sum = 0.0;
    let mut k = 1.0;
    loop {
        let next = sum + term;
        if next == sum {
            break;
        }
        sum = next;
        term *= -t2 / ((2.0 * k + 1.0) * (2.0 * k + 2.0));
        k += 1.0;
    }
    2.0 * PI * sum
}

/// Chart 6: the solid angle of a cap of half-angle θ.
fn tiny_caps(md: &mut String) {
    let thetas = log_grid(1e-12, 1.0, 241);
    let mut csv = String::from("theta_rad,truth_sr,naive_rel_error,library_rel_error,library_sr\n");
    let mut naive = Vec::new();
    let mut lib = Vec::new();
    let mut naive_bad_below = 0.0;
    let mut naive_zero_below = 0.0;
    let mut lib_worst = 0f64;
    for &t in &thetas {
        let truth = cap_series(t);
        let n = 2.0 * PI * (1.0 - t.cos());
        let l = solid_angle::cone(t).unwrap().value();
        let (en, el) = (((n - truth) / truth).abs(), ((l - truth) / truth).abs());
        let _ = writeln!(csv, "{t:e},{truth:e},{en:e},{el:e},{l:e}");
        if en > CAP_LIMIT {
            naive_bad_below = t;
        }
        if n == 0.0 {
            naive_zero_below = t;
        }
        lib_worst = lib_worst.max(el);
        naive.push((t, floor_keeping_nan(en, 1e-18)));
        lib.push((t, floor_keeping_nan(el, 1e-18)));
    }
    let _ = writeln!(
        md,
        "## 6. The solid angle of a tiny cap: `stability-cap.svg`\n\n\
         ![Solid angle of a tiny cap](stability-cap.svg)\n\n\
         Relative error of 2π(1 − cos θ) (naive) and of `radiometry::solid_angle::cone(θ)` = \
         4π sin²(θ/2) against θ. Truth: the Taylor series 2π(θ²/2 − θ⁴/24 + …) summed to \
         convergence in f64 (about 1 ulp for θ ≤ 1). The naive form loses all digits as \
         cos θ → 1: its error passes {CAP_LIMIT:e} below θ ≈ {naive_bad_below:.1e} rad and it \
         returns 0 below θ ≈ {naive_zero_below:.1e} rad; the library's form stays within \
         {lib_worst:.1e} over 1e-12–1 rad. Use the sin² form (as the library does) for any cap.\n"
    );
    write(
        "stability-cap",
        &csv,
        &Chart {
            title: "Solid angle of a cap: relative error against the half-angle θ".into(),
            x: Axis {
                label: "θ (rad)".into(),
                lo: 1e-12,
                hi: 1.0,
                log: true,
            },
            y: Axis {
                label: "relative error".into(),
                lo: 1e-18,
                hi: 10.0,
                log: true,
            },
            series: vec![
                Series {
                    name: "2π(1 − cos θ)".into(),
                    colour: PALETTE[1].into(),
                    points: naive,
                    dashed: false,
                },
                Series {
                    name: "cone(θ) = 4π sin²(θ/2)".into(),
                    colour: PALETTE[0].into(),
                    points: lib,
                    dashed: false,
                },
            ],
            markers: vec![
                Marker {
                    vertical: false,
                    value: CAP_LIMIT,
                    label: format!("{CAP_LIMIT:e}"),
                    colour: "#d62728".into(),
                },
                Marker {
                    vertical: true,
                    value: naive_bad_below,
                    label: format!("naive unusable below {naive_bad_below:.1e}"),
                    colour: "#d62728".into(),
                },
            ],
        },
    );
}

fn main() {
    let mut md = String::from(
        "# Stability sweeps\n\n\
         <!-- Generated by `cargo run --release --example chart_stability`; do not edit. -->\n\n\
         Each chart sweeps a method over the coordinate where its error grows and marks where it \
         should no longer be used; the CSV beside each SVG holds the numbers. The at-risk inputs \
         themselves are in [the stability map](../stability.md).\n\n",
    );
    cct_vs_duv(&mut md);
    cct_far(&mut md);
    de2000_hue(&mut md);
    ggx_albedo(&mut md);
    sprague_ends(&mut md);
    tiny_caps(&mut md);
    std::fs::write(format!("{OUT}/stability.md"), &md).unwrap();
    eprintln!("wrote {OUT}/stability.md");
}
