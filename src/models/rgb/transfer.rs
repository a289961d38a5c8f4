//! Transfer functions: the non-linear encodings between linear RGB and the
//! signal an image stores (colour-science's "CCTFs").
//!
//! Every function is applied per channel and keeps the sign of negative
//! input (mirrored about 0, colour-science's `spow`), so out-of-gamut
//! negatives survive an encode/decode round trip. The exceptions, where
//! colour-science does otherwise, are stated on the variant: plain
//! [`Transfer::Gamma`] mirrors too, where colour-science's default
//! `gamma_function` gives NaN for negatives.

use crate::error::{Error, Result};

/// A transfer function, with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Transfer {
    /// The identity (ACES2065-1, ACEScg, linear sRGB).
    Linear,
    /// IEC 61966-2-1:1999 sRGB, as colour-science's `eotf_inverse_sRGB` /
    /// `eotf_sRGB`: encoding 12.92 L up to L = 0.0031308, else
    /// 1.055 L^(1/2.4) − 0.055; decoding switches at the encoded value of
    /// 0.0031308 (0.040449936) so the two are exact inverses.
    Srgb,
    /// sRGB with the decoding threshold 0.04045 as printed in IEC
    /// 61966-2-1 (encoding as [`Transfer::Srgb`]). Between 0.0404499 and
    /// 0.04045 the two decodings differ by at most 1e-8.
    SrgbIec,
    /// A pure power law: decode V^γ, encode L^(1/γ) (γ = 2.2, 1.8, Adobe RGB's
    /// 563/256, DCI-P3's 2.6, NTSC's 2.8). Negatives mirrored (colour-science's
    /// `gamma_function` default gives NaN for them; its `"Mirror"` handling
    /// is this).
    Gamma(f64),
    /// ITU-R BT.1886 reference display EOTF, L = a·max(V + b, 0)^2.4, with
    /// black and white luminances `l_b`, `l_w` (0 and 1 by default);
    /// colour-science's `eotf_BT1886` / `eotf_inverse_BT1886`.
    Bt1886 {
        /// Screen luminance for black.
        l_b: f64,
        /// Screen luminance for white.
        l_w: f64,
    },
    /// ITU-R BT.709 (= BT.601) camera OETF: 4.5 L below 0.018, else
    /// 1.099 L^0.45 − 0.099; colour-science's `oetf_BT709` and its inverse.
    /// The published constants make the pieces meet with a small jump: at
    /// L = 0.018 the line gives 0.081 and the power law 0.0812427, so a
    /// signal between the two decodes (by the line, as colour-science) to
    /// a linear value above 0.018 that encodes back by the power law. The
    /// same holds for [`Transfer::Bt2020`].
    Bt709,
    /// ITU-R BT.2020 OETF: as BT.709 with α = 1.099, β = 0.018 (10-bit) or
    /// α = 1.0993, β = 0.0181 (12-bit); colour-science's `oetf_BT2020`.
    Bt2020 {
        /// The 12-bit system's constants.
        twelve_bit: bool,
    },
    /// ROMM RGB / ProPhoto: 16 L below 1/512, else L^(1/1.8); colour-science's
    /// `cctf_encoding_ROMMRGB` / `cctf_decoding_ROMMRGB` (float, any bit depth).
    ProPhoto,
    /// SMPTE ST 2084 (PQ) inverse EOTF; linear 1 is `peak` cd/m² in the
    /// encoding (colour-science's `eotf_inverse_ST2084(C, L_p)` with C in
    /// units where `peak` is the absolute peak; `peak` = 10000 makes the
    /// linear value cd/m²).
    St2084 {
        /// L_p, the luminance that linear value `peak` encodes to 1.
        peak: f64,
    },
    /// ITU-R BT.2100 hybrid log-gamma OETF on scene light E in [0, 1]:
    /// √(3E) up to 1/12, else a·ln(12E − b) + c; colour-science's
    /// `oetf_BT2100_HLG` and its inverse. (The HLG EOTF acts on whole pixels
    /// through the OOTF, not per channel, and is not this.)
    Hlg,
}

/// ST 2084 constants (SMPTE ST 2084:2014, §5.3).
const PQ_M1: f64 = 0.1593017578125;
const PQ_M2: f64 = 78.84375;
const PQ_C1: f64 = 0.8359375;
const PQ_C2: f64 = 18.8515625;
const PQ_C3: f64 = 18.6875;

/// BT.2100 HLG constants (ITU-R BT.2100-2, Table 5); c = 0.5 − a ln(4a).
const HLG_A: f64 = 0.17883277;
const HLG_B: f64 = 0.28466892;
const HLG_C: f64 = 0.559910729529562;

/// sign(x)·|x|^p (colour-science's `spow`).
fn spow(x: f64, p: f64) -> f64 {
    if x < 0.0 { -(-x).powf(p) } else { x.powf(p) }
}

fn srgb_encode(l: f64) -> f64 {
    if l <= 0.0031308 {
        l * 12.92
    } else {
        1.055 * spow(l, 1.0 / 2.4) - 0.055
    }
}

fn bt709_encode(l: f64) -> f64 {
    if l < 0.018 {
        l * 4.5
    } else {
        1.099 * spow(l, 0.45) - 0.099
    }
}

fn bt2020_constants(twelve_bit: bool) -> (f64, f64) {
    if twelve_bit {
        (1.0993, 0.0181)
    } else {
        (1.099, 0.018)
    }
}

fn bt2020_encode(e: f64, twelve_bit: bool) -> f64 {
    let (a, b) = bt2020_constants(twelve_bit);
    if b > e {
        e * 4.5
    } else {
        a * spow(e, 0.45) - (a - 1.0)
    }
}

fn hlg_encode(e: f64) -> f64 {
    let e = 12.0 * e;
    if e <= 1.0 {
        0.5 * spow(e, 0.5)
    } else {
        HLG_A * (e - HLG_B).ln() + HLG_C
    }
}

/// BT.1886's a and b from the black and white luminances.
fn bt1886_constants(l_b: f64, l_w: f64) -> (f64, f64) {
    let gamma_d = 1.0 / 2.4;
    let n = l_w.powf(gamma_d) - l_b.powf(gamma_d);
    (n.powf(2.4), l_b.powf(gamma_d) / n)
}

impl Transfer {
    /// Linear light → signal.
    pub fn encode(self, l: f64) -> f64 {
        match self {
            Transfer::Linear => l,
            Transfer::Srgb | Transfer::SrgbIec => srgb_encode(l),
            Transfer::Gamma(g) => spow(l, 1.0 / g),
            Transfer::Bt1886 { l_b, l_w } => {
                let (a, b) = bt1886_constants(l_b, l_w);
                spow(l / a, 1.0 / 2.4) - b
            }
            Transfer::Bt709 => bt709_encode(l),
            Transfer::Bt2020 { twelve_bit } => bt2020_encode(l, twelve_bit),
            Transfer::ProPhoto => {
                if l < 1.0 / 512.0 {
                    l * 16.0
                } else {
                    spow(l, 1.0 / 1.8)
                }
            }
            Transfer::St2084 { peak } => {
                let y = spow(l / peak, PQ_M1);
                spow((PQ_C1 + PQ_C2 * y) / (PQ_C3 * y + 1.0), PQ_M2)
            }
            Transfer::Hlg => hlg_encode(l),
        }
    }

    /// Signal → linear light, the inverse of [`Transfer::encode`].
    pub fn decode(self, v: f64) -> f64 {
        match self {
            Transfer::Linear => v,
            Transfer::Srgb => {
                if srgb_encode(0.0031308) >= v {
                    v / 12.92
                } else {
                    spow((v + 0.055) / 1.055, 2.4)
                }
            }
            Transfer::SrgbIec => {
                if v <= 0.04045 {
                    v / 12.92
                } else {
                    spow((v + 0.055) / 1.055, 2.4)
                }
            }
            Transfer::Gamma(g) => spow(v, g),
            Transfer::Bt1886 { l_b, l_w } => {
                let (a, b) = bt1886_constants(l_b, l_w);
                a * spow((v + b).max(0.0), 2.4)
            }
            Transfer::Bt709 => {
                if bt709_encode(0.018) > v {
                    v / 4.5
                } else {
                    spow((v + 0.099) / 1.099, 1.0 / 0.45)
                }
            }
            Transfer::Bt2020 { twelve_bit } => {
                let (a, b) = bt2020_constants(twelve_bit);
                if v < bt2020_encode(b, twelve_bit) {
                    v / 4.5
                } else {
                    spow((v + (a - 1.0)) / a, 1.0 / 0.45)
                }
            }
            Transfer::ProPhoto => {
                if v < 16.0 / 512.0 {
                    v / 16.0
                } else {
                    spow(v, 1.8)
                }
            }
            Transfer::St2084 { peak } => {
                let vp = spow(v, 1.0 / PQ_M2);
                let n = (vp - PQ_C1).max(0.0);
                peak * spow(n / (PQ_C2 - PQ_C3 * vp), 1.0 / PQ_M1)
            }
            Transfer::Hlg => {
                let e = if v <= hlg_encode(1.0 / 12.0) {
                    spow(v / 0.5, 2.0)
                } else {
                    ((v - HLG_C) / HLG_A).exp() + HLG_B
                };
                e / 12.0
            }
        }
    }

    /// The name the CLI and [`Transfer::named`] use.
    pub fn name(self) -> String {
        match self {
            Transfer::Linear => "linear".into(),
            Transfer::Srgb => "srgb".into(),
            Transfer::SrgbIec => "srgb-iec".into(),
            Transfer::Gamma(g) => format!("gamma-{g}"),
            Transfer::Bt1886 { l_b, l_w } if l_b == 0.0 && l_w == 1.0 => "bt1886".into(),
            Transfer::Bt1886 { l_b, l_w } => format!("bt1886({l_b},{l_w})"),
            Transfer::Bt709 => "bt709".into(),
            Transfer::Bt2020 { twelve_bit: false } => "bt2020".into(),
            Transfer::Bt2020 { twelve_bit: true } => "bt2020-12".into(),
            Transfer::ProPhoto => "prophoto".into(),
            Transfer::St2084 { peak: 10000.0 } => "st2084".into(),
            Transfer::St2084 { peak } => format!("st2084({peak})"),
            Transfer::Hlg => "hlg".into(),
        }
    }

    /// The transfer function called `name`: `linear`, `srgb`, `srgb-iec`,
    /// `gamma-2.2` (any exponent), `gamma-1.8`, `bt1886`, `bt709`, `bt2020`,
    /// `bt2020-12`, `prophoto`, `st2084` (peak 10000 cd/m², so linear values
    /// are cd/m²), `hlg`.
    pub fn named(name: &str) -> Result<Transfer> {
        let n = name.trim().to_ascii_lowercase();
        let t = match n.as_str() {
            "linear" => Transfer::Linear,
            "srgb" => Transfer::Srgb,
            "srgb-iec" => Transfer::SrgbIec,
            "bt1886" => Transfer::Bt1886 { l_b: 0.0, l_w: 1.0 },
            "bt709" | "rec709" => Transfer::Bt709,
            "bt2020" | "rec2020" => Transfer::Bt2020 { twelve_bit: false },
            "bt2020-12" => Transfer::Bt2020 { twelve_bit: true },
            "prophoto" | "romm" => Transfer::ProPhoto,
            "st2084" | "pq" => Transfer::St2084 { peak: 10000.0 },
            "hlg" => Transfer::Hlg,
            _ => match n.strip_prefix("gamma-").map(str::parse::<f64>) {
                Some(Ok(g)) if g.is_finite() && g > 0.0 => Transfer::Gamma(g),
                _ => {
                    return Err(Error::invalid(
                        "transfer function",
                        format!(
                            "unknown transfer function {name:?}; the functions are linear, \
                             srgb, srgb-iec, gamma-G (G > 0, e.g. gamma-2.2), bt1886, bt709, \
                             bt2020, bt2020-12, prophoto, st2084, hlg"
                        ),
                    ));
                }
            },
        };
        Ok(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_round_trips_including_negatives() {
        let all = [
            Transfer::Linear,
            Transfer::Srgb,
            Transfer::SrgbIec,
            Transfer::Gamma(2.2),
            Transfer::Gamma(563.0 / 256.0),
            Transfer::Bt1886 { l_b: 0.0, l_w: 1.0 },
            Transfer::Bt709,
            Transfer::Bt2020 { twelve_bit: false },
            Transfer::Bt2020 { twelve_bit: true },
            Transfer::ProPhoto,
            Transfer::St2084 { peak: 10000.0 },
            Transfer::Hlg,
        ];
        for t in all {
            for &l in &[0.0, 1e-6, 0.001, 0.0031308, 0.018, 0.05, 0.18, 0.5, 1.0] {
                let back = t.decode(t.encode(l));
                assert!(
                    (back - l).abs() <= 1e-13 * l.max(1e-3),
                    "{t:?} at {l}: {back}"
                );
            }
            // BT.1886 clamps V + b at 0 and PQ's n at 0: no mirror there.
            if !matches!(t, Transfer::Bt1886 { .. } | Transfer::St2084 { .. }) {
                let back = t.decode(t.encode(-0.25));
                assert!((back + 0.25).abs() < 1e-13, "{t:?} at -0.25: {back}");
            }
        }
    }

    #[test]
    fn names_round_trip() {
        for name in ["srgb", "gamma-2.2", "bt1886", "bt2020-12", "st2084", "hlg"] {
            assert_eq!(Transfer::named(name).unwrap().name(), name);
        }
        assert!(Transfer::named("gamma-0").is_err());
        assert!(
            Transfer::named("log")
                .unwrap_err()
                .to_string()
                .contains("srgb")
        );
    }
}
