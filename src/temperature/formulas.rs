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
