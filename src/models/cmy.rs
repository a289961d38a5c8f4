//! CMY and CMYK, the subtractive complements of RGB (on whatever RGB signal
//! they are given, usually encoded sRGB), as colour-science defines them.
//!
//! CMY = 1 − RGB. CMYK takes K = min(C, M, Y) (capped at 1) and scales what
//! is left, (C − K)/(1 − K); pure black (K = 1) has C = M = Y = 0.
//!
//! CMYK is meaningful for CMY in [0, 1] (RGB in [0, 1]). For an RGB below 0
//! in every channel (CMY all above 1), K saturates at 1 and the colour
//! becomes black, as in colour-science: the CMYK → CMY trip cannot recover
//! such a colour. CMY itself round-trips any value.

/// CMY of `rgb`: 1 − each channel.
pub fn rgb_to_cmy(rgb: [f64; 3]) -> [f64; 3] {
    rgb.map(|v| 1.0 - v)
}

/// RGB of `cmy`: 1 − each channel.
pub fn cmy_to_rgb(cmy: [f64; 3]) -> [f64; 3] {
    cmy.map(|v| 1.0 - v)
}

/// CMYK of `cmy`; colour-science's `CMY_to_CMYK`.
pub fn cmy_to_cmyk(cmy: [f64; 3]) -> [f64; 4] {
    let [c, m, y] = cmy;
    let k = c.min(1.0).min(m).min(y);
    if k == 1.0 {
        return [0.0, 0.0, 0.0, 1.0];
    }
    let s = |v: f64| (v - k) / (1.0 - k);
    [s(c), s(m), s(y), k]
}

/// CMY of `cmyk`: each of C, M, Y times (1 − K) plus K; colour-science's
/// `CMYK_to_CMY`.
pub fn cmyk_to_cmy(cmyk: [f64; 4]) -> [f64; 3] {
    let [c, m, y, k] = cmyk;
    [c * (1.0 - k) + k, m * (1.0 - k) + k, y * (1.0 - k) + k]
}
