//! RGB colour spaces: primaries, white point, the matrices to and from XYZ,
//! and a transfer function; conversion between any two spaces, linear or
//! encoded, with chromatic adaptation where their whites differ.
//!
//! Each named space carries its matrices exactly as colour-science 0.4.7
//! defines them: the normalised primary matrix derived from the primaries
//! and white point, except where colour-science uses a standard's published
//! matrix (sRGB: IEC 61966-2-1's 4-decimal matrices; Adobe RGB (1998);
//! ProPhoto RGB: ROMM's 4-decimal matrices; ACES2065-1: SMPTE ST 2065-1's
//! 10-decimal matrices; CIE RGB: the CIE's normalised 1931 matrix, with its
//! inverse computed). For those five, [`RgbSpace::with_derived_matrices`]
//! gives the form derived from the primaries; published matrix and its
//! published inverse are not exact inverses of each other (sRGB's round trip
//! is off by up to 1.4e-4), and we keep both as published, as colour-science
//! does.
//!
//! XYZ here is relative to the space's own white (Y = 1 for RGB = 1, 1, 1).
//!
//! ```
//! use tristimulus::models::rgb::RgbSpace;
//!
//! let srgb = RgbSpace::srgb();
//! let xyz = srgb.rgb_to_xyz([1.0, 1.0, 1.0], true);   // encoded white
//! assert!((xyz.y - 1.0).abs() < 1e-12);
//! let p3 = srgb.convert_to(&RgbSpace::display_p3(), [1.0, 0.0, 0.0], None, true, true);
//! assert!(p3[0] < 1.0 && p3[1] > 0.0);                 // sRGB red inside P3
//! ```
//!
//! # References
//! - IEC 61966-2-1:1999 *Default RGB colour space – sRGB*.
//! - ITU-R BT.709-6 (2015); ITU-R BT.2020-2 (2015); ITU-R BT.2100-2 (2018).
//! - SMPTE RP 431-2:2011 (DCI-P3); SMPTE EG 432-1:2010 (Display P3 primaries).
//! - Adobe Systems (2005). *Adobe RGB (1998) Color Image Encoding*, v2005-05.
//! - ANSI/I3A IT10.7666:2003 / Spaulding, Woolfe & Giorgianni (2000), ROMM RGB.
//! - SMPTE ST 2065-1:2012 (ACES2065-1, AP0); Academy S-2014-004 (ACEScg, AP1).
//! - FCC (1953) NTSC primaries, 47 CFR §73.682; SMPTE RP 145 (SMPTE C).
//! - SMPTE RP 177-1993, *Derivation of Basic Television Color Equations*
//!   (the normalised primary matrix).

pub mod transfer;

use nalgebra::{Matrix3, Vector3};

use crate::adaptation::{Cat, dst_from_src, matrix};
use crate::error::{Error, Result};
use crate::xyz::{Xy, Xyz};

pub use transfer::Transfer;

/// The normalised primary matrix: XYZ (Y = 1 for the white) from linear RGB
/// for primaries `primaries` and white point `white` (SMPTE RP 177;
/// colour-science's `normalised_primary_matrix`).
///
/// Errors if a chromaticity has y = 0 or is not finite, or the primaries
/// are collinear.
pub fn xyz_from_rgb_primaries(primaries: [Xy; 3], white: Xy) -> Result<Matrix3<f64>> {
    let column = |p: Xy| -> Result<Vector3<f64>> {
        if p.y == 0.0 || !p.x.is_finite() || !p.y.is_finite() {
            return Err(Error::invalid(
                "primaries",
                format!("chromaticity ({}, {}) needs a finite, non-zero y", p.x, p.y),
            ));
        }
        Ok(Vector3::new(p.x / p.y, 1.0, (1.0 - p.x - p.y) / p.y))
    };
    let p = Matrix3::from_columns(&[
        column(primaries[0])?,
        column(primaries[1])?,
        column(primaries[2])?,
    ]);
    let w = column(white)?;
    // Collinear primaries make P singular; in floating point its determinant
    // is then rounding noise, far below the product of the columns' lengths.
    let volume = p.column(0).norm() * p.column(1).norm() * p.column(2).norm();
    let collinear = || Error::invalid("primaries", "collinear primaries span no gamut");
    if p.determinant().abs() <= 1e-12 * volume {
        return Err(collinear());
    }
    let inverse = p.try_inverse().ok_or_else(collinear)?;
    let s = inverse * w;
    Ok(p * Matrix3::from_diagonal(&s))
}

/// An RGB colour space.
#[derive(Debug, Clone, PartialEq)]
pub struct RgbSpace {
    name: String,
    primaries: [Xy; 3],
    white: Xy,
    white_name: String,
    transfer: Transfer,
    xyz_from_rgb: Matrix3<f64>,
    rgb_from_xyz: Matrix3<f64>,
}

/// The names [`RgbSpace::named`] knows, with the constructor each stands
/// for.
/// A constructor of a named space.
type Constructor = fn() -> RgbSpace;

const NAMED: &[(&str, Constructor)] = &[
    ("srgb", RgbSpace::srgb),
    ("rec709", RgbSpace::rec709),
    ("rec2020", RgbSpace::rec2020),
    ("display-p3", RgbSpace::display_p3),
    ("dci-p3", RgbSpace::dci_p3),
    ("adobe-rgb", RgbSpace::adobe_rgb),
    ("prophoto-rgb", RgbSpace::prophoto_rgb),
    ("aces2065-1", RgbSpace::aces2065_1),
    ("acescg", RgbSpace::acescg),
    ("cie-rgb", RgbSpace::cie_rgb),
    ("ntsc1953", RgbSpace::ntsc1953),
    ("smpte-c", RgbSpace::smpte_c),
];

const D65: Xy = Xy::new(0.3127, 0.329);
const SRGB_PRIMARIES: [Xy; 3] = [Xy::new(0.64, 0.33), Xy::new(0.3, 0.6), Xy::new(0.15, 0.06)];
const P3_PRIMARIES: [Xy; 3] = [
    Xy::new(0.68, 0.32),
    Xy::new(0.265, 0.69),
    Xy::new(0.15, 0.06),
];

impl RgbSpace {
    /// A space from its primaries and white point, with the derived
    /// (normalised primary) matrices.
    pub fn from_primaries(
        name: &str,
        primaries: [Xy; 3],
        white: Xy,
        white_name: &str,
        transfer: Transfer,
    ) -> Result<RgbSpace> {
        let xyz_from_rgb = xyz_from_rgb_primaries(primaries, white)?;
        let rgb_from_xyz = xyz_from_rgb
            .try_inverse()
            .ok_or_else(|| Error::invalid("primaries", "singular primary matrix"))?;
        Ok(RgbSpace {
            name: name.to_string(),
            primaries,
            white,
            white_name: white_name.to_string(),
            transfer,
            xyz_from_rgb,
            rgb_from_xyz,
        })
    }

    /// A named space from constants known to be valid.
    fn derived(
        name: &str,
        primaries: [Xy; 3],
        white: Xy,
        white_name: &str,
        transfer: Transfer,
    ) -> RgbSpace {
        RgbSpace::from_primaries(name, primaries, white, white_name, transfer)
            .expect("published primaries span a gamut")
    }

    fn published(mut self, xyz_from_rgb: [[f64; 3]; 3], rgb_from_xyz: [[f64; 3]; 3]) -> RgbSpace {
        self.xyz_from_rgb = matrix(xyz_from_rgb);
        self.rgb_from_xyz = matrix(rgb_from_xyz);
        self
    }

    /// sRGB (IEC 61966-2-1): Rec.709 primaries, D65, the standard's
    /// 4-decimal matrices, the sRGB transfer function (colour-science's
    /// `"sRGB"`).
    pub fn srgb() -> RgbSpace {
        RgbSpace::derived("srgb", SRGB_PRIMARIES, D65, "D65", Transfer::Srgb).published(
            [
                [0.4124, 0.3576, 0.1805],
                [0.2126, 0.7152, 0.0722],
                [0.0193, 0.1192, 0.9505],
            ],
            [
                [3.2406, -1.5372, -0.4986],
                [-0.9689, 1.8758, 0.0415],
                [0.0557, -0.204, 1.057],
            ],
        )
    }

    /// ITU-R BT.709: sRGB's primaries and white with derived matrices and the
    /// BT.709 camera OETF (colour-science's `"ITU-R BT.709"`).
    pub fn rec709() -> RgbSpace {
        RgbSpace::derived("rec709", SRGB_PRIMARIES, D65, "D65", Transfer::Bt709)
    }

    /// ITU-R BT.2020, D65, the BT.2020 (10-bit) OETF.
    pub fn rec2020() -> RgbSpace {
        RgbSpace::derived(
            "rec2020",
            [
                Xy::new(0.708, 0.292),
                Xy::new(0.17, 0.797),
                Xy::new(0.131, 0.046),
            ],
            D65,
            "D65",
            Transfer::Bt2020 { twelve_bit: false },
        )
    }

    /// Display P3: P3 primaries, D65, the sRGB transfer function.
    pub fn display_p3() -> RgbSpace {
        RgbSpace::derived("display-p3", P3_PRIMARIES, D65, "D65", Transfer::Srgb)
    }

    /// DCI-P3 (SMPTE RP 431-2): P3 primaries, the DCI white (0.314, 0.351),
    /// gamma 2.6.
    pub fn dci_p3() -> RgbSpace {
        RgbSpace::derived(
            "dci-p3",
            P3_PRIMARIES,
            Xy::new(0.314, 0.351),
            "DCI-P3",
            Transfer::Gamma(2.6),
        )
    }

    /// Adobe RGB (1998): D65, gamma 563/256 = 2.19921875, the published
    /// 5-decimal matrices.
    pub fn adobe_rgb() -> RgbSpace {
        RgbSpace::derived(
            "adobe-rgb",
            [
                Xy::new(0.64, 0.33),
                Xy::new(0.21, 0.71),
                Xy::new(0.15, 0.06),
            ],
            D65,
            "D65",
            Transfer::Gamma(563.0 / 256.0),
        )
        .published(
            [
                [0.57667, 0.18556, 0.18823],
                [0.29734, 0.62736, 0.07529],
                [0.02703, 0.07069, 0.99134],
            ],
            [
                [2.04159, -0.56501, -0.34473],
                [-0.96924, 1.87597, 0.04156],
                [0.01344, -0.11836, 1.01517],
            ],
        )
    }

    /// ProPhoto RGB (ROMM RGB): D50 (0.3457, 0.3585), the ROMM transfer
    /// function, the published 4-decimal matrices.
    pub fn prophoto_rgb() -> RgbSpace {
        RgbSpace::derived(
            "prophoto-rgb",
            [
                Xy::new(0.7347, 0.2653),
                Xy::new(0.1596, 0.8404),
                Xy::new(0.0366, 0.0001),
            ],
            Xy::new(0.3457, 0.3585),
            "D50",
            Transfer::ProPhoto,
        )
        .published(
            [
                [0.7977, 0.1352, 0.0313],
                [0.288, 0.7119, 0.0001],
                [0.0, 0.0, 0.8249],
            ],
            [
                [1.346, -0.2556, -0.0511],
                [-0.5446, 1.5082, 0.0205],
                [0.0, 0.0, 1.2123],
            ],
        )
    }

    /// ACES2065-1 (AP0 primaries, the ACES white (0.32168, 0.33767), linear),
    /// with SMPTE ST 2065-1's published matrices.
    pub fn aces2065_1() -> RgbSpace {
        RgbSpace::derived(
            "aces2065-1",
            [
                Xy::new(0.7347, 0.2653),
                Xy::new(0.0, 1.0),
                Xy::new(0.0001, -0.077),
            ],
            Xy::new(0.32168, 0.33767),
            "ACES",
            Transfer::Linear,
        )
        .published(
            [
                [0.9525523959, 0.0, 0.0000936786],
                [0.3439664498, 0.7281660966, -0.0721325464],
                [0.0, 0.0, 1.0088251844],
            ],
            [
                [1.0498110175, 0.0, -0.0000974845],
                [-0.4959030231, 1.3733130458, 0.0982400361],
                [0.0, 0.0, 0.9912520182],
            ],
        )
    }

    /// ACEScg (AP1 primaries, ACES white, linear), derived matrices.
    pub fn acescg() -> RgbSpace {
        RgbSpace::derived(
            "acescg",
            [
                Xy::new(0.713, 0.293),
                Xy::new(0.165, 0.83),
                Xy::new(0.128, 0.044),
            ],
            Xy::new(0.32168, 0.33767),
            "ACES",
            Transfer::Linear,
        )
    }

    /// CIE RGB (1931; primaries 700, 546.1, 435.8 nm as colour-science
    /// gives their chromaticities, white E, gamma 2.2), with the CIE's
    /// published 4-decimal matrix, rows normalised to sum to 1 (CIE 1931;
    /// colour-science's `MATRIX_CIE_RGB_TO_XYZ`), and its computed inverse
    /// (colour-science's is numpy's inverse of it). The matrix derived from
    /// these primaries differs from it by 1.3e-15.
    pub fn cie_rgb() -> RgbSpace {
        let forward = [
            [0.49, 0.31, 0.2],
            [0.1769, 0.8124, 0.0107],
            [0.0, 0.0099, 0.9901],
        ];
        let inverse = matrix(forward)
            .try_inverse()
            .expect("the CIE RGB matrix is invertible");
        RgbSpace::derived(
            "cie-rgb",
            [
                Xy::new(0.734742840005998, 0.265257159994002),
                Xy::new(0.273779033824958, 0.717477700256116),
                Xy::new(0.16655562958028, 0.008910726182545),
            ],
            Xy::new(1.0 / 3.0, 1.0 / 3.0),
            "E",
            Transfer::Gamma(2.2),
        )
        .published(
            forward,
            std::array::from_fn(|r| std::array::from_fn(|c| inverse[(r, c)])),
        )
    }

    /// NTSC (1953): FCC primaries, illuminant C (0.31006, 0.31616), gamma 2.8.
    pub fn ntsc1953() -> RgbSpace {
        RgbSpace::derived(
            "ntsc1953",
            [
                Xy::new(0.67, 0.33),
                Xy::new(0.21, 0.71),
                Xy::new(0.14, 0.08),
            ],
            Xy::new(0.31006, 0.31616),
            "C",
            Transfer::Gamma(2.8),
        )
    }

    /// SMPTE C (SMPTE RP 145): D65, gamma 2.2 (colour-science's `"SMPTE C"`).
    pub fn smpte_c() -> RgbSpace {
        RgbSpace::derived(
            "smpte-c",
            [
                Xy::new(0.63, 0.34),
                Xy::new(0.31, 0.595),
                Xy::new(0.155, 0.07),
            ],
            D65,
            "D65",
            Transfer::Gamma(2.2),
        )
    }

    /// The names of the built-in spaces.
    pub fn names() -> Vec<&'static str> {
        NAMED.iter().map(|(n, _)| *n).collect()
    }

    /// The built-in space called `name` (case and `_`/space/`-` ignored;
    /// `bt709`, `bt2020`, `p3`, `adobe-rgb-1998`, `prophoto`, `romm-rgb`,
    /// `aces`, `ap0`, `ap1` are also accepted). The error lists the names.
    pub fn named(name: &str) -> Result<RgbSpace> {
        let key: String = name
            .trim()
            .chars()
            .filter(|c| !matches!(c, ' ' | '-' | '_' | '.' | '(' | ')'))
            .flat_map(char::to_lowercase)
            .collect();
        let canonical = match key.as_str() {
            "bt709" | "itubt709" | "iturbt709" => "rec709",
            "bt2020" | "iturbt2020" => "rec2020",
            "p3" | "displayp3" => "display-p3",
            "adobergb1998" | "adobergb" => "adobe-rgb",
            "prophoto" | "prophotorgb" | "rommrgb" => "prophoto-rgb",
            "aces" | "ap0" | "aces20651" => "aces2065-1",
            "ap1" => "acescg",
            "ntsc" | "ntsc1953" => "ntsc1953",
            "smptec" | "smptecrgb" => "smpte-c",
            other => other,
        };
        NAMED
            .iter()
            .find(|(n, _)| n.replace('-', "") == canonical.replace('-', ""))
            .map(|(_, make)| make())
            .ok_or_else(|| {
                Error::invalid(
                    "RGB colour space",
                    format!(
                        "unknown RGB space {name:?}; the spaces are {}",
                        RgbSpace::names().join(", ")
                    ),
                )
            })
    }

    /// The space with its matrices derived from its primaries and white
    /// (for sRGB, Adobe RGB, ProPhoto RGB and ACES2065-1 these differ from
    /// the published ones in the 4th to 5th decimal).
    pub fn with_derived_matrices(&self) -> RgbSpace {
        RgbSpace::derived(
            &self.name,
            self.primaries,
            self.white,
            &self.white_name,
            self.transfer,
        )
    }

    /// The space with another transfer function (`srgb` with
    /// [`Transfer::SrgbIec`], a gamma-2.2 sRGB, a PQ Rec.2020).
    pub fn with_transfer(&self, transfer: Transfer) -> RgbSpace {
        RgbSpace {
            transfer,
            ..self.clone()
        }
    }

    /// The space's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The red, green and blue primaries' chromaticities.
    pub fn primaries(&self) -> [Xy; 3] {
        self.primaries
    }

    /// The white point's chromaticity.
    pub fn white(&self) -> Xy {
        self.white
    }

    /// The white point's name (`D65`, `D50`, `ACES`, `DCI-P3`, `C`, `E`).
    pub fn white_name(&self) -> &str {
        &self.white_name
    }

    /// The transfer function.
    pub fn transfer(&self) -> Transfer {
        self.transfer
    }

    /// XYZ (relative to the space's white) from linear RGB.
    pub fn xyz_from_rgb(&self) -> Matrix3<f64> {
        self.xyz_from_rgb
    }

    /// Linear RGB from XYZ (relative to the space's white).
    pub fn rgb_from_xyz(&self) -> Matrix3<f64> {
        self.rgb_from_xyz
    }

    /// Decode each channel (signal → linear).
    pub fn decode(&self, rgb: [f64; 3]) -> [f64; 3] {
        rgb.map(|v| self.transfer.decode(v))
    }

    /// Encode each channel (linear → signal).
    pub fn encode(&self, rgb: [f64; 3]) -> [f64; 3] {
        rgb.map(|v| self.transfer.encode(v))
    }

    /// XYZ relative to this space's white; `encoded` says whether `rgb` is
    /// the encoded signal (decoded first) or linear. colour-science's
    /// `RGB_to_XYZ(RGB, space, apply_cctf_decoding=encoded)`.
    pub fn rgb_to_xyz(&self, rgb: [f64; 3], encoded: bool) -> Xyz {
        let rgb = if encoded { self.decode(rgb) } else { rgb };
        let v = self.xyz_from_rgb * Vector3::from(rgb);
        Xyz::new(v.x, v.y, v.z)
    }

    /// RGB of `xyz` (relative to this space's white), encoded if `encode`.
    /// colour-science's `XYZ_to_RGB(XYZ, space, apply_cctf_encoding=encode)`.
    pub fn xyz_to_rgb(&self, xyz: Xyz, encode: bool) -> [f64; 3] {
        let v = self.rgb_from_xyz * Vector3::new(xyz.x, xyz.y, xyz.z);
        let rgb = [v.x, v.y, v.z];
        if encode { self.encode(rgb) } else { rgb }
    }

    /// XYZ relative to `white` from this space's linear RGB: the space's
    /// matrix, then the adaptation from its white to `white` by `cat` (none
    /// when `cat` is `None` or the whites are equal); colour-science's
    /// `RGB_to_XYZ(RGB, space, illuminant=white, chromatic_adaptation_transform=cat)`.
    pub fn xyz_from_rgb_under(&self, white: Xy, cat: Option<Cat>) -> Matrix3<f64> {
        match cat {
            Some(cat) if self.white != white => {
                dst_from_src(self.white.to_xyz(), white.to_xyz(), cat) * self.xyz_from_rgb
            }
            _ => self.xyz_from_rgb,
        }
    }

    /// This space's linear RGB from XYZ relative to `white` (the inverse
    /// direction of [`RgbSpace::xyz_from_rgb_under`]); colour-science's
    /// `XYZ_to_RGB(XYZ, space, illuminant=white, ...)`.
    pub fn rgb_from_xyz_under(&self, white: Xy, cat: Option<Cat>) -> Matrix3<f64> {
        match cat {
            Some(cat) if self.white != white => {
                self.rgb_from_xyz * dst_from_src(white.to_xyz(), self.white.to_xyz(), cat)
            }
            _ => self.rgb_from_xyz,
        }
    }

    /// The linear matrix from this space's RGB to `dst`'s: dst.rgb_from_xyz ·
    /// A · self.xyz_from_rgb, with A the adaptation from this white to
    /// `dst`'s by `cat` (none when `cat` is `None`, or the whites are
    /// equal). colour-science's `matrix_RGB_to_RGB`.
    pub fn matrix_to(&self, dst: &RgbSpace, cat: Option<Cat>) -> Matrix3<f64> {
        dst.rgb_from_xyz * self.xyz_from_rgb_under(dst.white, cat)
    }

    /// `rgb` in this space to `dst`, decoding first if `decode` and
    /// encoding the result if `encode`; colour-science's `RGB_to_RGB`. A
    /// caller converting many colours builds [`RgbSpace::matrix_to`] once.
    pub fn convert_to(
        &self,
        dst: &RgbSpace,
        rgb: [f64; 3],
        cat: Option<Cat>,
        decode: bool,
        encode: bool,
    ) -> [f64; 3] {
        let rgb = if decode { self.decode(rgb) } else { rgb };
        let v = self.matrix_to(dst, cat) * Vector3::from(rgb);
        let out = [v.x, v.y, v.z];
        if encode { dst.encode(out) } else { out }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_named_space_maps_white_to_its_white() {
        for name in RgbSpace::names() {
            let s = RgbSpace::named(name).unwrap();
            let xyz = s.rgb_to_xyz([1.0, 1.0, 1.0], false);
            let xy = xyz.try_xy().unwrap();
            // Published matrices are rounded to 4–5 decimals.
            assert!((xy.x - s.white().x).abs() < 2e-4, "{name}: {xy:?}");
            assert!((xy.y - s.white().y).abs() < 2e-4, "{name}: {xy:?}");
            assert!((xyz.y - 1.0).abs() < 2e-4, "{name}: Y {}", xyz.y);
        }
    }

    #[test]
    fn unknown_space_lists_the_names() {
        let err = RgbSpace::named("srbg").unwrap_err().to_string();
        assert!(
            err.contains("display-p3") && err.contains("acescg"),
            "{err}"
        );
        assert_eq!(RgbSpace::named("ITU-R BT.2020").unwrap().name(), "rec2020");
        assert_eq!(
            RgbSpace::named("Adobe RGB (1998)").unwrap().name(),
            "adobe-rgb"
        );
    }
}
