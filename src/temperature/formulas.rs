//! Shared by the closed-form methods: inverting a temperature → chromaticity
//! formula by minimising the distance, as colour-science does with
//! Nelder–Mead (here golden-section search to the last digits).

/// The T in [`lo`, `hi`] minimising `f`, by golden-section search to a
/// bracket of 1e-12 relative (unimodal `f` assumed: the distance from a
/// point near a smooth curve to the curve).
pub(crate) fn minimise(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut a = hi - g * (hi - lo);
    let mut b = lo + g * (hi - lo);
    let (mut fa, mut fb) = (f(a), f(b));
    for _ in 0..200 {
        if hi - lo <= 1e-12 * hi.abs().max(1.0) {
            break;
        }
        if fa <= fb {
            hi = b;
            b = a;
            fb = fa;
            a = hi - g * (hi - lo);
            fa = f(a);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + g * (hi - lo);
            fb = f(b);
        }
    }
    if fa <= fb { a } else { b }
}

/// [`minimise`] over the method's domain, refusing an answer at either end
/// of it (the nearest point of the curve lies beyond the domain: the method
/// does not answer there, where colour-science's unbounded Nelder–Mead
/// extrapolates the formula).
/// The error names the input as `what` `shown` (e.g. `xy` `(0.7, 0.29)`).
pub(crate) fn minimise_in_domain(
    f: impl Fn(f64) -> f64,
    domain: (f64, f64),
    method: &'static str,
    what: &'static str,
    shown: &str,
) -> crate::Result<f64> {
    let t = minimise(f, domain.0, domain.1);
    let edge = 1e-9 * domain.1;
    if t - domain.0 < edge || domain.1 - t < edge {
        return Err(crate::Error::invalid(
            what,
            format!(
                "{shown} is outside the domain of {method} (CCT {}–{} K): the nearest point \
                 of its curve is at the end of that range, {t} K",
                domain.0, domain.1
            ),
        ));
    }
    Ok(t)
}

/// The largest |Duv| at which the approximate methods here answer: CIE
/// 015:2018 §9.5 and ANSI C78.377 give CCT meaning only within 0.05 of the
/// Planckian locus in CIE 1960 uv (Ohno 2014 states his method's domain
/// the same way), and the methods' own isotemperature constructions are
/// fitted only that close.
pub const MAX_ABS_DUV: f64 = 0.05;

/// The true CCT and Duv of `uv` (the nearest point of the CIE 1931 2°
/// Planckian locus, [`crate::temperature::PlanckianLocus::nearest`]) when
/// they lie in a method's domain: the CCT in `domain_k` (when given) and
/// |Duv| ≤ [`MAX_ABS_DUV`]. Otherwise an error naming the input (`shown`,
/// as the caller's coordinates), the method and its domain.
pub(crate) fn check_near_locus(
    uv: crate::temperature::planck::Uv,
    what: &'static str,
    shown: &str,
    method: &'static str,
    domain_k: Option<(f64, f64)>,
) -> crate::Result<(f64, f64)> {
    let domain = match domain_k {
        Some((lo, hi)) => format!("CCT {lo}–{hi} K within |Duv| ≤ {MAX_ABS_DUV}"),
        None => format!("|Duv| ≤ {MAX_ABS_DUV}"),
    };
    let refuse = |why: String| {
        crate::Error::invalid(
            what,
            format!(
                "{shown} is outside the domain of {method} ({domain} of the Planckian locus): {why}"
            ),
        )
    };
    let (t, duv) = crate::temperature::PlanckianLocus::cie1931_ohno()
        .nearest(uv)
        .map_err(|_| {
            refuse("it is more than 0.1 in uv from the locus, or beyond 500–1000000 K".into())
        })?;
    let outside_t = domain_k.is_some_and(|(lo, hi)| !(lo..=hi).contains(&t));
    if outside_t || duv.abs() > MAX_ABS_DUV {
        return Err(refuse(format!(
            "its nearest Planckian point is at {t} K, Duv {duv}"
        )));
    }
    Ok((t, duv))
}

/// `Err` naming `method` unless `value` is finite (a formula's answer).
pub(crate) fn finite_answer(value: f64, shown: &str, method: &'static str) -> crate::Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(crate::Error::invalid(
            "CCT",
            format!("{method} gives {value} K for {shown}; no finite answer there"),
        ))
    }
}

/// `(a, b)` with each number in shortest round-trip form (exponent notation
/// for the very large and very small), for error messages.
pub(crate) fn pair(a: f64, b: f64) -> String {
    use crate::spectrum::io::format_f64;
    format!("({}, {})", format_f64(a), format_f64(b))
}
