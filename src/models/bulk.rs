//! Slices of pixels in single fused passes: decode, matrix, encode (or
//! Lab's f) per pixel with nothing stored in between, in blocks the compiler
//! vectorises, on all cores above [`PARALLEL_THRESHOLD`] pixels.
//!
//! - [`SrgbToLab`]: sRGB (u8, f32 or f64) → CIELAB, the image workhorse.
//! - [`XyzToLab`]: XYZ → CIELAB.
//! - [`RgbTransform`]: RGB ↔ RGB between spaces, RGB → XYZ and XYZ → RGB, each
//!   with optional decoding and encoding.
//! - [`rgb_to_hsv_f32`] / [`rgb_to_hsv_f64`].
//!
//! # Accuracy
//! The f64 paths agree with the per-colour reference functions
//! ([`crate::models::lab::xyz_to_lab`] and friends) to a few ulps: the only
//! difference is the cube root, computed here by a bit-level first guess and
//! three Halley steps (cubic convergence: 3.5e-2 → 4e-5 → 6e-14 → below
//! rounding) instead of libm's `cbrt`. The f32 paths compute in f32 after an
//! exact f64 decoding table for u8 input, and are within the
//! rounding of f32: f ≈ 1 carries an ulp of 1.2e-7, and
//! a* = 500 (f_x − f_y) multiplies it by 500, so a* and b* are off by up to
//! about 1.5e-4 (measured over all 2²⁴ 8-bit colours by
//! `examples/bulk_speed.rs`; the README quotes the figure) and L* by less.
//!
//! # Speed
//! The kernels are compiled twice, for AVX2 + FMA (chosen at run time when
//! the CPU has them) and for the baseline x86-64 (or any other target); both
//! give bit-identical results, since no operation is contracted into an FMA.

use rayon::prelude::*;

use crate::adaptation::Cat;
use crate::error::{Error, Result};
use crate::models::hsv::{Hsv, rgb_to_hsv};
use crate::models::lab::{EPSILON, KAPPA};
use crate::models::rgb::{RgbSpace, Transfer};
use crate::xyz::Xyz;

/// Slices at least this long are split across rayon's threads.
pub const PARALLEL_THRESHOLD: usize = 1 << 15;

/// Pixels per parallel task.
const TASK: usize = 1 << 13;

/// Pixels per vectorised block.
const BLOCK: usize = 16;

fn check_lengths(src: usize, dst: usize) -> Result<()> {
    if src != dst {
        return Err(Error::invalid(
            "pixels",
            format!("source has {src} pixels, destination {dst}"),
        ));
    }
    Ok(())
}

/// Run `kernel` over `src`/`dst` in tasks, in parallel above the threshold.
fn drive<S: Sync, D: Send>(src: &[S], dst: &mut [D], kernel: impl Fn(&[S], &mut [D]) + Sync) {
    if src.len() >= PARALLEL_THRESHOLD {
        src.par_chunks(TASK)
            .zip(dst.par_chunks_mut(TASK))
            .for_each(|(s, d)| kernel(s, d));
    } else {
        kernel(src, dst);
    }
}

/// The float lanes the kernels run on.
trait Lane:
    Copy
    + PartialOrd
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Div<Output = Self>
    + Default
    + Send
    + Sync
{
    fn of(v: f64) -> Self;
    /// The bit-level first guess of the cube root of a positive number.
    fn cbrt_seed(self) -> Self;
}

impl Lane for f32 {
    #[inline(always)]
    fn of(v: f64) -> Self {
        v as f32
    }
    #[inline(always)]
    fn cbrt_seed(self) -> Self {
        f32::from_bits(self.to_bits() / 3 + 709_921_077)
    }
}

impl Lane for f64 {
    #[inline(always)]
    fn of(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn cbrt_seed(self) -> Self {
        f64::from_bits(self.to_bits() / 3 + 0x2a9f_7893_782d_a1ce)
    }
}

/// ∛t for t > 0 by Halley's iteration y ← y (y³ + 2t) / (2y³ + t): two steps
/// reach f32 precision from the seed, three f64's.
#[inline(always)]
fn cbrt_halley<T: Lane>(t: T, steps: usize) -> T {
    let two = T::of(2.0);
    let mut y = t.cbrt_seed();
    for _ in 0..steps {
        let y3 = y * y * y;
        y = y * (y3 + two * t) / (two * y3 + t);
    }
    y
}

/// CIELAB's f, branch-free so a block vectorises (both sides computed, one
/// selected).
#[inline(always)]
fn lab_f<T: Lane>(t: T, steps: usize) -> T {
    let positive = if t > T::of(0.0) { t } else { T::of(1.0) };
    let c = cbrt_halley(positive, steps);
    let line = (T::of(KAPPA) * t + T::of(16.0)) / T::of(116.0);
    if t > T::of(EPSILON) { c } else { line }
}

fn halley_steps<T: Lane>() -> usize {
    if std::mem::size_of::<T>() == 4 { 2 } else { 3 }
}

/// The Lab of a block of XYZ already divided by the white.
#[inline(always)]
fn lab_block<T: Lane>(t: &[[T; BLOCK]; 3], out: &mut [[T; 3]]) {
    let steps = halley_steps::<T>();
    let mut f = [[T::default(); BLOCK]; 3];
    for c in 0..3 {
        for i in 0..BLOCK {
            f[c][i] = lab_f(t[c][i], steps);
        }
    }
    for (i, o) in out.iter_mut().enumerate() {
        *o = [
            T::of(116.0) * f[1][i] - T::of(16.0),
            T::of(500.0) * (f[0][i] - f[1][i]),
            T::of(200.0) * (f[1][i] - f[2][i]),
        ];
    }
}

/// XYZ/white from linear RGB: the RGB → XYZ matrix with each row divided by
/// the white's component.
fn scaled_rows(space: &RgbSpace, white: Xyz) -> [[f64; 3]; 3] {
    let m = space.xyz_from_rgb();
    let w = [white.x, white.y, white.z];
    let mut rows = [[0.0; 3]; 3];
    for (r, row) in rows.iter_mut().enumerate() {
        for (c, v) in row.iter_mut().enumerate() {
            *v = m[(r, c)] / w[r];
        }
    }
    rows
}

/// sRGB → CIELAB in one pass: decode (a 256-entry table for u8), the
/// IEC 61966-2-1 matrix scaled by the white, Lab's f.
///
/// The white is the Lab reference white relative to sRGB's own D65 (no
/// adaptation is applied: for a Lab white other than D65, adapt first or
/// use [`crate::models::convert`]).
///
/// ```
/// use tristimulus::models::bulk::SrgbToLab;
/// use tristimulus::xyz::Xy;
///
/// let k = SrgbToLab::new(Xy::new(0.3127, 0.329).to_xyz());
/// let pixels = vec![[255u8, 0, 0]; 4];
/// let mut lab = vec![[0f32; 3]; 4];
/// k.u8_to_f32(&pixels, &mut lab)?;
/// assert!((lab[0][0] - 53.24).abs() < 0.01);
/// # Ok::<(), tristimulus::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct SrgbToLab {
    rows: [[f64; 3]; 3],
    rows32: [[f32; 3]; 3],
    lut: [f32; 256],
    transfer: Transfer,
}

impl SrgbToLab {
    /// The converter for the Lab reference white `white` (Y = 1).
    pub fn new(white: Xyz) -> SrgbToLab {
        SrgbToLab::with_space(&RgbSpace::srgb(), white)
    }

    /// The same for any RGB space (encoded values decoded by its transfer
    /// function); `white` is relative to the space's own white.
    pub fn with_space(space: &RgbSpace, white: Xyz) -> SrgbToLab {
        let rows = scaled_rows(space, white);
        let transfer = space.transfer();
        let mut lut = [0f32; 256];
        for (i, v) in lut.iter_mut().enumerate() {
            *v = transfer.decode(i as f64 / 255.0) as f32;
        }
        SrgbToLab {
            rows,
            rows32: rows.map(|r| r.map(|v| v as f32)),
            lut,
            transfer,
        }
    }

    /// 8-bit encoded pixels to Lab in f32. Errors if the lengths differ.
    pub fn u8_to_f32(&self, src: &[[u8; 3]], dst: &mut [[f32; 3]]) -> Result<()> {
        check_lengths(src.len(), dst.len())?;
        drive(src, dst, |s, d| self.u8_task(s, d));
        Ok(())
    }

    fn u8_task(&self, src: &[[u8; 3]], dst: &mut [[f32; 3]]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the CPU has just been found to support AVX2 and FMA.
            unsafe { u8_lab_avx2(self, src, dst) };
            return;
        }
        u8_lab_body(self, src, dst);
    }

    /// Encoded f32 pixels to Lab in f32 (decoding in f32).
    pub fn f32_to_f32(&self, src: &[[f32; 3]], dst: &mut [[f32; 3]]) -> Result<()> {
        check_lengths(src.len(), dst.len())?;
        let transfer = self.transfer;
        drive(src, dst, |s, d| {
            float_lab(s, d, &self.rows32, |v: f32| decode_f32(transfer, v))
        });
        Ok(())
    }

    /// Encoded f64 pixels to Lab in f64.
    pub fn f64_to_f64(&self, src: &[[f64; 3]], dst: &mut [[f64; 3]]) -> Result<()> {
        check_lengths(src.len(), dst.len())?;
        let transfer = self.transfer;
        drive(src, dst, |s, d| {
            float_lab(s, d, &self.rows, |v: f64| transfer.decode(v))
        });
        Ok(())
    }
}

/// Decoding in f32; sRGB's curve directly in f32 arithmetic, other transfer
/// functions through f64.
#[inline(always)]
fn decode_f32(transfer: Transfer, v: f32) -> f32 {
    match transfer {
        Transfer::Srgb => {
            let a = v.abs();
            let l = if a <= 0.040_449_936 {
                a / 12.92
            } else {
                ((a + 0.055) / 1.055).powf(2.4)
            };
            if v < 0.0 { -l } else { l }
        }
        t => t.decode(f64::from(v)) as f32,
    }
}

#[inline(always)]
fn u8_lab_body(k: &SrgbToLab, src: &[[u8; 3]], dst: &mut [[f32; 3]]) {
    let m = &k.rows32;
    for (s, d) in src.chunks(BLOCK).zip(dst.chunks_mut(BLOCK)) {
        let mut t = [[0f32; BLOCK]; 3];
        for (i, p) in s.iter().enumerate() {
            let (r, g, b) = (
                k.lut[p[0] as usize],
                k.lut[p[1] as usize],
                k.lut[p[2] as usize],
            );
            for c in 0..3 {
                t[c][i] = m[c][0] * r + m[c][1] * g + m[c][2] * b;
            }
        }
        lab_block(&t, d);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn u8_lab_avx2(k: &SrgbToLab, src: &[[u8; 3]], dst: &mut [[f32; 3]]) {
    u8_lab_body(k, src, dst)
}

#[inline(always)]
fn float_lab_body<T: Lane>(
    src: &[[T; 3]],
    dst: &mut [[T; 3]],
    rows: &[[T; 3]; 3],
    decode: &impl Fn(T) -> T,
) {
    for (s, d) in src.chunks(BLOCK).zip(dst.chunks_mut(BLOCK)) {
        let mut t = [[T::default(); BLOCK]; 3];
        for (i, p) in s.iter().enumerate() {
            let (r, g, b) = (decode(p[0]), decode(p[1]), decode(p[2]));
            for c in 0..3 {
                t[c][i] = rows[c][0] * r + rows[c][1] * g + rows[c][2] * b;
            }
        }
        lab_block(&t, d);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn float_lab_avx2<T: Lane>(
    src: &[[T; 3]],
    dst: &mut [[T; 3]],
    rows: &[[T; 3]; 3],
    decode: &impl Fn(T) -> T,
) {
    float_lab_body(src, dst, rows, decode)
}

fn float_lab<T: Lane, R: Copy + Into<f64>>(
    src: &[[T; 3]],
    dst: &mut [[T; 3]],
    rows: &[[R; 3]; 3],
    decode: impl Fn(T) -> T,
) {
    let rows = rows.map(|r| r.map(|v| T::of(v.into())));
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has just been found to support AVX2 and FMA.
        unsafe { float_lab_avx2(src, dst, &rows, &decode) };
        return;
    }
    float_lab_body(src, dst, &rows, &decode);
}

/// XYZ → CIELAB over slices.
#[derive(Debug, Clone)]
pub struct XyzToLab {
    inverse_white: [f64; 3],
}

impl XyzToLab {
    /// For the reference white `white`.
    pub fn new(white: Xyz) -> XyzToLab {
        XyzToLab {
            inverse_white: [1.0 / white.x, 1.0 / white.y, 1.0 / white.z],
        }
    }

    /// f64 XYZ to f64 Lab.
    pub fn f64_to_f64(&self, src: &[[f64; 3]], dst: &mut [[f64; 3]]) -> Result<()> {
        check_lengths(src.len(), dst.len())?;
        let w = self.inverse_white;
        let rows = [[w[0], 0.0, 0.0], [0.0, w[1], 0.0], [0.0, 0.0, w[2]]];
        drive(src, dst, |s, d| float_lab(s, d, &rows, |v: f64| v));
        Ok(())
    }

    /// f32 XYZ to f32 Lab.
    pub fn f32_to_f32(&self, src: &[[f32; 3]], dst: &mut [[f32; 3]]) -> Result<()> {
        check_lengths(src.len(), dst.len())?;
        let w = self.inverse_white;
        let rows = [[w[0], 0.0, 0.0], [0.0, w[1], 0.0], [0.0, 0.0, w[2]]];
        drive(src, dst, |s, d| float_lab(s, d, &rows, |v: f32| v));
        Ok(())
    }
}

/// A linear 3 × 3 transform between decode and encode steps: RGB → RGB
/// between spaces, RGB → XYZ or XYZ → RGB, in one pass.
#[derive(Debug, Clone)]
pub struct RgbTransform {
    rows: [[f64; 3]; 3],
    decode: Option<Transfer>,
    encode: Option<Transfer>,
}

impl RgbTransform {
    /// `src` → `dst` (colour-science's `RGB_to_RGB`), decoding the input if
    /// `decode` and encoding the output if `encode`, adapting the white with
    /// `cat` when the spaces' whites differ.
    pub fn between(
        src: &RgbSpace,
        dst: &RgbSpace,
        cat: Option<Cat>,
        decode: bool,
        encode: bool,
    ) -> RgbTransform {
        let m = src.matrix_to(dst, cat);
        RgbTransform {
            rows: std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)])),
            decode: decode.then(|| src.transfer()),
            encode: encode.then(|| dst.transfer()),
        }
    }

    /// RGB of `space` → XYZ relative to its white.
    pub fn to_xyz(space: &RgbSpace, decode: bool) -> RgbTransform {
        let m = space.xyz_from_rgb();
        RgbTransform {
            rows: std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)])),
            decode: decode.then(|| space.transfer()),
            encode: None,
        }
    }

    /// XYZ relative to `space`'s white → its RGB.
    pub fn from_xyz(space: &RgbSpace, encode: bool) -> RgbTransform {
        let m = space.rgb_from_xyz();
        RgbTransform {
            rows: std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)])),
            decode: None,
            encode: encode.then(|| space.transfer()),
        }
    }

    /// Apply to f64 pixels.
    pub fn f64_to_f64(&self, src: &[[f64; 3]], dst: &mut [[f64; 3]]) -> Result<()> {
        check_lengths(src.len(), dst.len())?;
        drive(src, dst, |s, d| {
            linear_pass(s, d, &self.rows, |v: f64| v, self.decode, self.encode)
        });
        Ok(())
    }

    /// Apply to f32 pixels (the matrix in f32; transfer functions through
    /// f64).
    pub fn f32_to_f32(&self, src: &[[f32; 3]], dst: &mut [[f32; 3]]) -> Result<()> {
        check_lengths(src.len(), dst.len())?;
        drive(src, dst, |s, d| {
            linear_pass(
                s,
                d,
                &self.rows,
                |v: f64| v as f32,
                self.decode,
                self.encode,
            )
        });
        Ok(())
    }
}

fn linear_pass<T: Lane + Into<f64>>(
    src: &[[T; 3]],
    dst: &mut [[T; 3]],
    rows: &[[f64; 3]; 3],
    of: impl Fn(f64) -> T,
    decode: Option<Transfer>,
    encode: Option<Transfer>,
) {
    let m = rows.map(|r| r.map(&of));
    let dec = |v: T| match decode {
        Some(t) => of(t.decode(v.into())),
        None => v,
    };
    let enc = |v: T| match encode {
        Some(t) => of(t.encode(v.into())),
        None => v,
    };
    for (s, d) in src.iter().zip(dst.iter_mut()) {
        let (r, g, b) = (dec(s[0]), dec(s[1]), dec(s[2]));
        *d = std::array::from_fn(|c| enc(m[c][0] * r + m[c][1] * g + m[c][2] * b));
    }
}

/// RGB → HSV over f64 slices, hue in radians ([`rgb_to_hsv`] per pixel).
pub fn rgb_to_hsv_f64(src: &[[f64; 3]], dst: &mut [Hsv]) -> Result<()> {
    check_lengths(src.len(), dst.len())?;
    drive(src, dst, |s, d| {
        for (p, o) in s.iter().zip(d.iter_mut()) {
            *o = rgb_to_hsv(*p);
        }
    });
    Ok(())
}

/// RGB → HSV over f32 slices: `[h (radians), s, v]` per pixel.
pub fn rgb_to_hsv_f32(src: &[[f32; 3]], dst: &mut [[f32; 3]]) -> Result<()> {
    check_lengths(src.len(), dst.len())?;
    drive(src, dst, |s, d| {
        for (p, o) in s.iter().zip(d.iter_mut()) {
            let h = rgb_to_hsv(p.map(f64::from));
            *o = [h.h as f32, h.s as f32, h.v as f32];
        }
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::lab::xyz_to_lab;
    use crate::xyz::Xy;

    fn reference(rgb: [f64; 3], white: Xyz) -> [f64; 3] {
        let l = xyz_to_lab(RgbSpace::srgb().rgb_to_xyz(rgb, true), white);
        [l.l, l.a, l.b]
    }

    /// Four ulps of f32 at 1.0, times a*'s factor 500.
    const F32_LAB_BOUND: f64 = 500.0 * 4.0 * f32::EPSILON as f64;

    #[test]
    fn u8_path_is_within_f32_rounding_of_the_f64_reference() {
        let white = Xy::new(0.3127, 0.329).to_xyz();
        let k = SrgbToLab::new(white);
        let mut src = Vec::new();
        for r in (0..=255u8).step_by(5) {
            for g in (0..=255u8).step_by(5) {
                for b in (0..=255u8).step_by(5) {
                    src.push([r, g, b]);
                }
            }
        }
        src.extend((0..=255u8).map(|v| [v, v, v]));
        let mut dst = vec![[0f32; 3]; src.len()];
        k.u8_to_f32(&src, &mut dst).unwrap();
        let mut worst = 0f64;
        for (p, lab) in src.iter().zip(&dst) {
            let r = reference(p.map(|v| f64::from(v) / 255.0), white);
            for c in 0..3 {
                worst = worst.max((f64::from(lab[c]) - r[c]).abs());
            }
        }
        // a* = 500 (f_x − f_y) with f ≈ 1 held in f32: one ulp of 1.0 is
        // 1.2e-7, so each ulp in f_x or f_y is 6e-5 in a*. Two ulps each way
        // (the matrix sum, then the cube root) bound a* by 2.4e-4.
        assert!(worst < F32_LAB_BOUND, "max |ΔLab| {worst}");
    }

    #[test]
    fn f64_path_matches_the_reference_to_ulps() {
        let white = Xy::new(0.3127, 0.329).to_xyz();
        let k = SrgbToLab::new(white);
        let src: Vec<[f64; 3]> = (0..4000)
            .map(|i| {
                let t = i as f64 / 3999.0;
                [t, (t * 7.3).fract(), (t * 13.1).fract() * 1.2 - 0.1]
            })
            .collect();
        let mut dst = vec![[0f64; 3]; src.len()];
        k.f64_to_f64(&src, &mut dst).unwrap();
        for (p, lab) in src.iter().zip(&dst) {
            let r = reference(*p, white);
            for c in 0..3 {
                assert!((lab[c] - r[c]).abs() < 1e-12, "{p:?}: {lab:?} vs {r:?}");
            }
        }
    }

    #[test]
    fn parallel_and_serial_agree_bit_for_bit() {
        let white = Xy::new(0.3127, 0.329).to_xyz();
        let k = SrgbToLab::new(white);
        let src: Vec<[u8; 3]> = (0..PARALLEL_THRESHOLD * 2 + 7)
            .map(|i| [(i % 256) as u8, (i / 256 % 256) as u8, (i * 7 % 256) as u8])
            .collect();
        let mut parallel = vec![[0f32; 3]; src.len()];
        k.u8_to_f32(&src, &mut parallel).unwrap();
        let mut serial = vec![[0f32; 3]; src.len()];
        u8_lab_body(&k, &src, &mut serial);
        assert_eq!(parallel, serial);
    }

    #[test]
    fn length_mismatch_is_an_error() {
        let k = SrgbToLab::new(Xy::new(0.3127, 0.329).to_xyz());
        assert!(k.u8_to_f32(&[[0; 3]; 3], &mut [[0.0; 3]; 2]).is_err());
    }
}
