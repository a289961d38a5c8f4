//! Y′CbCr of digital video (ITU-R BT.601, BT.709, BT.2020), full or legal
//! (studio) range, as colour-science's `RGB_to_YCbCr` / `YCbCr_to_RGB` with
//! float (not integer) code values.
//!
//! ```text
//! Y′ = Kr R′ + (1 − Kr − Kb) G′ + Kb B′
//! Cb = (B′ − Y′) / (2 (1 − Kb)),  Cr = (R′ − Y′) / (2 (1 − Kr))
//! ```
//!
//! R′G′B′ are full-range signals in [0, 1]. Full-range output has Y′ in
//! [0, 1] and Cb, Cr in [−0.5, 0.5]. Legal-range output, for n bits, puts
//! Y′ in [16, 235]·2^(n−8) and Cb, Cr in [16, 240]·2^(n−8) (centred on
//! 128·2^(n−8)), divided by 2^n − 1: normalised code values, as colour-science
//! returns them with `out_int=False`.
//!
//! # References
//! - ITU-R BT.601-7 (2011), BT.709-6 (2015), BT.2020-2 (2015).

use crate::error::{Error, Result};

/// The luma weights Kr, Kb.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LumaWeights {
    /// Kr, red's weight.
    pub kr: f64,
    /// Kb, blue's weight.
    pub kb: f64,
}

impl LumaWeights {
    /// ITU-R BT.601: Kr = 0.299, Kb = 0.114.
    pub const BT601: LumaWeights = LumaWeights {
        kr: 0.299,
        kb: 0.114,
    };
    /// ITU-R BT.709: Kr = 0.2126, Kb = 0.0722.
    pub const BT709: LumaWeights = LumaWeights {
        kr: 0.2126,
        kb: 0.0722,
    };
    /// ITU-R BT.2020: Kr = 0.2627, Kb = 0.0593.
    pub const BT2020: LumaWeights = LumaWeights {
        kr: 0.2627,
        kb: 0.0593,
    };
    /// SMPTE 240M: Kr = 0.2122, Kb = 0.0865.
    pub const SMPTE240M: LumaWeights = LumaWeights {
        kr: 0.2122,
        kb: 0.0865,
    };

    /// `bt601`, `bt709`, `bt2020` or `smpte240m`.
    pub fn named(name: &str) -> Result<LumaWeights> {
        match name
            .trim()
            .to_ascii_lowercase()
            .replace(['-', '.', ' ', '_'], "")
            .as_str()
        {
            "bt601" | "iturbt601" | "rec601" => Ok(LumaWeights::BT601),
            "bt709" | "iturbt709" | "rec709" => Ok(LumaWeights::BT709),
            "bt2020" | "iturbt2020" | "rec2020" => Ok(LumaWeights::BT2020),
            "smpte240m" => Ok(LumaWeights::SMPTE240M),
            _ => Err(Error::invalid(
                "YCbCr weights",
                format!("unknown weights {name:?}; they are bt601, bt709, bt2020, smpte240m"),
            )),
        }
    }
}

/// Code-value range of the Y′CbCr signal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Range {
    /// Y′ in [0, 1], Cb, Cr in [−0.5, 0.5].
    Full,
    /// Studio range for `bits`-bit video (8 to 16), as normalised code values.
    Legal {
        /// The bit depth.
        bits: u32,
    },
}

impl Range {
    /// (Y min, Y max, C min, C max) as colour-science's `ranges_YCbCr(bits,
    /// is_legal, is_int=False)`.
    fn limits(self) -> Result<[f64; 4]> {
        match self {
            Range::Full => Ok([0.0, 1.0, -0.5, 0.5]),
            Range::Legal { bits } => {
                if !(8..=16).contains(&bits) {
                    return Err(Error::invalid(
                        "YCbCr range",
                        format!("legal range needs 8 to 16 bits, got {bits}"),
                    ));
                }
                let scale = f64::from(1u32 << (bits - 8));
                let max = f64::from((1u32 << bits) - 1);
                Ok([16.0, 235.0, 16.0, 240.0].map(|v| (v * scale).trunc() / max))
            }
        }
    }
}

/// Y′CbCr of the full-range signal `rgb`.
pub fn rgb_to_ycbcr(rgb: [f64; 3], k: LumaWeights, range: Range) -> Result<[f64; 3]> {
    let [y_min, y_max, c_min, c_max] = range.limits()?;
    let [r, g, b] = rgb;
    let y = k.kr * r + (1.0 - k.kr - k.kb) * g + k.kb * b;
    let cb = 0.5 * (b - y) / (1.0 - k.kb);
    let cr = 0.5 * (r - y) / (1.0 - k.kr);
    let c_mid = (c_max + c_min) / 2.0;
    Ok([
        y * (y_max - y_min) + y_min,
        cb * (c_max - c_min) + c_mid,
        cr * (c_max - c_min) + c_mid,
    ])
}

/// The full-range R′G′B′ of `ycbcr` (the inverse of [`rgb_to_ycbcr`]).
pub fn ycbcr_to_rgb(ycbcr: [f64; 3], k: LumaWeights, range: Range) -> Result<[f64; 3]> {
    let [y_min, y_max, c_min, c_max] = range.limits()?;
    let c_mid = (c_max + c_min) / 2.0;
    let y = (ycbcr[0] - y_min) * (1.0 / (y_max - y_min));
    let cb = (ycbcr[1] - c_mid) * (1.0 / (c_max - c_min));
    let cr = (ycbcr[2] - c_mid) * (1.0 / (c_max - c_min));
    let r = y + (2.0 - 2.0 * k.kr) * cr;
    let b = y + (2.0 - 2.0 * k.kb) * cb;
    let g = (y - k.kr * r - k.kb * b) / (1.0 - k.kr - k.kb);
    Ok([r, g, b])
}
