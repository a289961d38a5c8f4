//! Hexadecimal colour strings, `#rrggbb`, for 8-bit encoded RGB (usually
//! sRGB).
//!
//! Reading: `#rrggbb` or `rrggbb`, and the CSS short form `#rgb` (each digit
//! doubled, so `#fff` is white). colour-science's `HEX_to_RGB` reads a
//! 3-digit string as one digit per channel over 255 (`#fff` → 15/255), which
//! is not what CSS or a user means; 6-digit strings give the same numbers.
//!
//! Writing: each channel is clamped to [0, 1] and rounded to the nearest of
//! 0–255. colour-science's `RGB_to_HEX` truncates instead (0.999 → `fe`) and
//! rescales colours with a channel above 1 by their maximum; here values
//! above 1 are clipped, so every 8-bit colour round-trips exactly.

use crate::error::{Error, Result};

/// The RGB in [0, 1] of a hex string; errors naming the string when it is
/// not 3 or 6 hexadecimal digits after an optional `#`.
pub fn parse(text: &str) -> Result<[f64; 3]> {
    let digits = text.trim();
    let digits = digits.strip_prefix('#').unwrap_or(digits);
    let bad = || {
        Error::invalid(
            "hex colour",
            format!("{text:?} is not #rrggbb or #rgb (hexadecimal digits)"),
        )
    };
    if !digits.chars().all(|c| c.is_ascii_hexdigit()) {
        return Err(bad());
    }
    let byte = |s: &str| u8::from_str_radix(s, 16).map_err(|_| bad());
    let bytes = match digits.len() {
        6 => [
            byte(&digits[0..2])?,
            byte(&digits[2..4])?,
            byte(&digits[4..6])?,
        ],
        3 => {
            let d = |i: usize| byte(&digits[i..i + 1]).map(|v| v * 17);
            [d(0)?, d(1)?, d(2)?]
        }
        _ => return Err(bad()),
    };
    Ok(bytes.map(|b| f64::from(b) / 255.0))
}

/// `#rrggbb` of `rgb` (lowercase); NaN channels are an error.
pub fn format(rgb: [f64; 3]) -> Result<String> {
    if rgb.iter().any(|v| v.is_nan()) {
        return Err(Error::invalid(
            "hex colour",
            format!("cannot write {rgb:?} as hex: NaN channel"),
        ));
    }
    let b = rgb.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8);
    Ok(format!("#{:02x}{:02x}{:02x}", b[0], b[1], b[2]))
}
