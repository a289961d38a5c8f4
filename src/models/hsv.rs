//! HSV and HSL, the cylindrical forms of an RGB signal (Smith 1978; Joblove &
//! Greenberg 1978), as colour-science computes them. Hue is in radians in
//! [0, 2π) here (colour-science gives it in [0, 1]; the CLI prints degrees);
//! greys and black have hue 0 and saturation 0.
//!
//! # References
//! - Smith, A. R. (1978). Color gamut transform pairs. *SIGGRAPH '78*,
//!   12–19. doi:10.1145/800248.807361
//! - Joblove, G. H. & Greenberg, D. (1978). Color spaces for computer
//!   graphics. *SIGGRAPH '78*, 20–25. doi:10.1145/800248.807362

use crate::models::ratio;
use std::f64::consts::TAU;

/// Hue (radians), saturation, value.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Hsv {
    /// Hue in radians, [0, 2π); 0 for greys.
    pub h: f64,
    /// Saturation (max − min)/max; 0 for greys and black.
    pub s: f64,
    /// Value, max(R, G, B).
    pub v: f64,
}

/// Hue (radians), saturation, lightness.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Hsl {
    /// Hue in radians, [0, 2π); 0 for greys.
    pub h: f64,
    /// Saturation; 0 for greys.
    pub s: f64,
    /// Lightness (max + min)/2.
    pub l: f64,
}

crate::impl_approx!(Hsv { h, s, v });
crate::impl_approx!(Hsl { h, s, l });

/// The hue in [0, 1] of colour-science's `RGB_to_HSV` / `RGB_to_HSL`.
fn hue_turns(rgb: [f64; 3], max: f64, delta: f64) -> f64 {
    if delta == 0.0 {
        return 0.0;
    }
    let [r, g, b] = rgb;
    let d = |c: f64| ((max - c) / 6.0 + delta / 2.0) / delta;
    let mut h = if max == b {
        2.0 / 3.0 + d(g) - d(r)
    } else if max == g {
        1.0 / 3.0 + d(r) - d(b)
    } else {
        d(b) - d(g)
    };
    if h < 0.0 {
        h += 1.0;
    }
    if h > 1.0 {
        h -= 1.0;
    }
    h
}

/// Hue in [0, 1] to radians in [0, 2π) (a hue of exactly one turn is 0).
fn turns_to_radians(h: f64) -> f64 {
    if h >= 1.0 { 0.0 } else { h * TAU }
}

/// HSV of `rgb`; colour-science's `RGB_to_HSV` with the hue in radians.
pub fn rgb_to_hsv(rgb: [f64; 3]) -> Hsv {
    let max = rgb[0].max(rgb[1]).max(rgb[2]);
    let min = rgb[0].min(rgb[1]).min(rgb[2]);
    let delta = max - min;
    Hsv {
        h: turns_to_radians(hue_turns(rgb, max, delta)),
        s: ratio(delta, max),
        v: max,
    }
}

/// RGB of `hsv`; colour-science's `HSV_to_RGB`. Any hue is accepted (taken
/// modulo 2π).
pub fn hsv_to_rgb(hsv: Hsv) -> [f64; 3] {
    let Hsv { s, v, .. } = hsv;
    let mut h = hsv.h.rem_euclid(TAU) / TAU * 6.0;
    if h >= 6.0 {
        h = 0.0;
    }
    let i = h.floor();
    let f = h - i;
    let j = v * (1.0 - s);
    let k = v * (1.0 - s * f);
    let l = v * (1.0 - s * (1.0 - f));
    match i as u8 {
        0 => [v, l, j],
        1 => [k, v, j],
        2 => [j, v, l],
        3 => [j, k, v],
        4 => [l, j, v],
        _ => [v, j, k],
    }
}

/// HSL of `rgb`; colour-science's `RGB_to_HSL` with the hue in radians.
pub fn rgb_to_hsl(rgb: [f64; 3]) -> Hsl {
    let max = rgb[0].max(rgb[1]).max(rgb[2]);
    let min = rgb[0].min(rgb[1]).min(rgb[2]);
    let delta = max - min;
    let l = (max + min) / 2.0;
    let s = if l < 0.5 {
        ratio(delta, max + min)
    } else {
        ratio(delta, 2.0 - max - min)
    };
    Hsl {
        h: turns_to_radians(hue_turns(rgb, max, delta)),
        s,
        l,
    }
}

/// RGB of `hsl`; colour-science's `HSL_to_RGB`. Any hue is accepted.
pub fn hsl_to_rgb(hsl: Hsl) -> [f64; 3] {
    let Hsl { s, l, .. } = hsl;
    if s == 0.0 {
        return [l, l, l];
    }
    let h = hsl.h.rem_euclid(TAU) / TAU;
    let j = if l < 0.5 {
        l * (1.0 + s)
    } else {
        l + s - s * l
    };
    let i = 2.0 * l - j;
    let channel = |mut vh: f64| {
        if vh < 0.0 {
            vh += 1.0;
        }
        if vh > 1.0 {
            vh -= 1.0;
        }
        if 6.0 * vh < 1.0 {
            i + (j - i) * 6.0 * vh
        } else if 2.0 * vh < 1.0 {
            j
        } else if 3.0 * vh < 2.0 {
            i + (j - i) * (2.0 / 3.0 - vh) * 6.0
        } else {
            i
        }
    };
    [channel(h + 1.0 / 3.0), channel(h), channel(h - 1.0 / 3.0)]
}
