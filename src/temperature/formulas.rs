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
pub(crate) fn minimise_in_domain(
    f: impl Fn(f64) -> f64,
    domain: (f64, f64),
    method: &'static str,
) -> crate::Result<f64> {
    let t = minimise(f, domain.0, domain.1);
    let edge = 1e-9 * domain.1;
    if t - domain.0 < edge || domain.1 - t < edge {
        return Err(crate::Error::OutOfDomain {
            what: "CCT (K) of the nearest point of the method's curve",
            value: t,
            min: domain.0,
            max: domain.1,
            method,
        });
    }
    Ok(t)
}
