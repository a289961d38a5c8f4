//! The film: CIE XYZ accumulated per pixel through a reconstruction filter,
//! as Mitsuba 3's `hdrfilm` does, developed to XYZ or linear Rec.709 RGB.
//!
//! A sample at continuous film position (x, y) (pixel (i, j) covers
//! [i, i + 1) × [j, j + 1), its centre at (i + ½, j + ½)) adds
//! w · (X, Y, Z) and w to every pixel whose centre lies within the filter's
//! radius, with w = filter(Δx) · filter(Δy); a pixel's value is Σ w·XYZ /
//! Σ w. Tiles render into [`FilmBlock`]s (their pixels plus a border of the
//! filter's radius), which [`Film::merge`] adds in a fixed order, so the
//! image does not depend on how many threads rendered it.
//!
//! A film made with [`Film::with_spectral`] also keeps, per pixel, a
//! spectrum in [`SpectralBins`] (equal bins over [start, end) nm), splatted
//! through the same filter weights as the XYZ: a sample whose wavelengths
//! λⱼ carry the shares vⱼ = L(λⱼ)/(N·p(λⱼ)) of the hero-wavelength
//! estimator adds w · Σ_{λⱼ ∈ bin b} vⱼ / Δλ to bin b, an unbiased estimate
//! of the mean spectral radiance over the bin (each λⱼ is drawn from p, so
//! E[[λⱼ ∈ b] L(λⱼ)/p(λⱼ)] = ∫_b L dλ), and [`Film::spectral`] develops it
//! as Σ w·bins / Σ w, as the XYZ is developed. Wavelengths outside
//! [start, end) are simply not binned: their energy is in the XYZ only.
//! pbrt-v4's `SpectralFilm` (`src/pbrt/film.cpp` in mmp/pbrt-v4) bins
//! samples the same way; here a bin is normalised by the pixel's total
//! filter weight Σw, the XYZ's normaliser, so that the bins and the XYZ are
//! one estimator seen two ways: Σ_b bin_b ∫_b x̄ dλ / ∫ȳ dλ tends to X as
//! the bins narrow.

use super::scene::Filter;
use crate::error::{Error, Result};
use crate::models::rgb::RgbSpace;
use crate::xyz::Xyz;

/// The most spectral values a film holds (pixels × bins): 2^28, 2 GiB of
/// f64.
const MAX_SPECTRAL_VALUES: usize = 1 << 28;

/// The most pixels a film holds: 2^28 (16384 × 16384), 8 GiB of
/// accumulators. A render's memory is further bounded by
/// [`DEFAULT_MEMORY_LIMIT`] (see [`render_bytes`]).
pub const MAX_PIXELS: usize = 1 << 28;

/// The bytes of one pixel's accumulator: X, Y, Z and Σw, four f64.
pub const PIXEL_BYTES: u64 = 32;

/// The bytes of one spectral bin of one pixel: an f64.
pub const BIN_BYTES: u64 = 8;

/// The bytes per pixel of the developed images the library makes from a
/// film: [`Film::rgb`] collects the XYZ (3 f64) and then the RGB (3 f64),
/// both alive at once in the worst case.
pub const DEVELOP_BYTES: u64 = 48;

/// The memory a render may use by default for its film, its tiles in
/// flight and its developed images ([`render_bytes`]): 4 GiB, a sixth of
/// the 24 GiB machine this was written on, so that a render leaves room
/// for everything else running (raise it with `RenderOptions::max_memory`
/// or `tristim render --max-film-memory`).
pub const DEFAULT_MEMORY_LIMIT: u64 = 4 << 30;

/// How many tiles a render keeps in flight per worker thread: tiles are
/// rendered in batches of this many per thread and merged in tile order
/// after each batch, so that the blocks held at once are bounded (and the
/// image does not depend on the number of threads).
pub const TILES_PER_THREAD: usize = 4;

/// The widest Gaussian filter a film takes, σ in pixels: 16 (a support of
/// 2·4σ + 1 = 129 pixels each way, 16,641 weights per sample; a wider one
/// makes tiles' blocks and every sample's splat grow without bound).
pub const MAX_FILTER_STDDEV: f64 = 16.0;

/// The side of a render's square tiles, pixels.
pub const TILE: usize = 16;

/// The bytes of one tile's block: (side + 2·border)² pixels of
/// [`PIXEL_BYTES`] and `bins` × [`BIN_BYTES`], where the border is the
/// filter's radius rounded up.
pub fn block_bytes(filter: Filter, bins: usize) -> u64 {
    let border = filter.radius().ceil() as u64;
    let side = TILE as u64 + 2 * border;
    side.saturating_mul(side)
        .saturating_mul(PIXEL_BYTES.saturating_add(BIN_BYTES.saturating_mul(bins as u64)))
}

/// The bytes of a `width` × `height` film's accumulators with `bins`
/// spectral bins: ([`PIXEL_BYTES`] + `bins` × [`BIN_BYTES`]) per pixel.
pub fn film_bytes(width: usize, height: usize, bins: usize) -> u64 {
    (width as u64)
        .saturating_mul(height as u64)
        .saturating_mul(PIXEL_BYTES.saturating_add(BIN_BYTES.saturating_mul(bins as u64)))
}

/// The bytes a render of a `width` × `height` film with `bins` spectral
/// bins (0 for none) holds at its peak, counted from what it allocates:
/// the film's accumulators ([`PIXEL_BYTES`] + `bins` × [`BIN_BYTES`] per
/// pixel), plus the larger of the tiles in flight (`threads` ×
/// [`TILES_PER_THREAD`] blocks of [`block_bytes`]) and the developed
/// images ([`DEVELOP_BYTES`] per pixel, and `bins` f64 per pixel more for
/// [`Film::spectral`]). Saturates rather than overflows.
pub fn render_bytes(
    width: usize,
    height: usize,
    filter: Filter,
    bins: usize,
    threads: usize,
) -> u64 {
    let pixels = (width as u64).saturating_mul(height as u64);
    let bins = bins as u64;
    let film = film_bytes(width, height, bins as usize);
    let tiles = (width.div_ceil(TILE) as u64).saturating_mul(height.div_ceil(TILE) as u64);
    let in_flight = tiles.min((threads.max(1) as u64).saturating_mul(TILES_PER_THREAD as u64));
    let blocks = in_flight.saturating_mul(block_bytes(filter, bins as usize));
    let develop =
        pixels.saturating_mul(DEVELOP_BYTES.saturating_add(BIN_BYTES.saturating_mul(bins)));
    film.saturating_add(blocks.max(develop))
}

/// `bytes` in the largest binary unit that keeps it ≥ 1, to two
/// significant decimals (`9.1 GiB`, `512 MiB`, `100 B`).
pub fn format_bytes(bytes: u64) -> String {
    const UNITS: [&str; 6] = ["B", "KiB", "MiB", "GiB", "TiB", "PiB"];
    let mut v = bytes as f64;
    let mut unit = 0;
    while v >= 1024.0 && unit + 1 < UNITS.len() {
        v /= 1024.0;
        unit += 1;
    }
    if unit == 0 {
        format!("{bytes} B")
    } else if v >= 10.0 {
        format!("{} {}", v.round(), UNITS[unit])
    } else {
        format!("{} {}", (v * 10.0).round() / 10.0, UNITS[unit])
    }
}

/// `n` copies of `value`, or an error naming `what` and the bytes when the
/// allocation fails (never an abort).
fn filled<T: Clone>(n: usize, value: T, what: &str) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| {
        Error::invalid(
            "film",
            format!(
                "cannot allocate {} for {what}",
                format_bytes((n as u64).saturating_mul(std::mem::size_of::<T>() as u64))
            ),
        )
    })?;
    v.resize(n, value);
    Ok(v)
}

/// The most bins of a spectral film.
const MAX_BINS: usize = 100_000;

/// Equal wavelength bins [start, end) nm split into `count`: bin b covers
/// [start + b Δλ, start + (b + 1) Δλ), Δλ = (end − start)/count, and its
/// centre is start + (b + ½) Δλ.
///
/// The fields are public for reading and building; [`SpectralBins::new`]
/// and [`Film::with_spectral`] check them (0 < start < end, finite,
/// 1 ≤ count ≤ 100,000).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralBins {
    /// The first bin's lower edge, nm.
    pub start_nm: f64,
    /// The last bin's upper edge (excluded), nm.
    pub end_nm: f64,
    /// The number of bins.
    pub count: usize,
}

impl SpectralBins {
    /// `count` equal bins over [`start_nm`, `end_nm`); an error names the
    /// bad value unless 0 < start < end (both finite) and
    /// 1 ≤ count ≤ 100,000.
    pub fn new(start_nm: f64, end_nm: f64, count: usize) -> Result<Self> {
        let bins = SpectralBins {
            start_nm,
            end_nm,
            count,
        };
        bins.check()?;
        Ok(bins)
    }

    /// Checks the fields as [`SpectralBins::new`] does.
    pub fn check(&self) -> Result<()> {
        let (a, b) = (self.start_nm, self.end_nm);
        if !(a.is_finite() && b.is_finite() && a > 0.0 && b > a) {
            return Err(Error::invalid(
                "spectral bins",
                format!("{a}–{b} nm; expected 0 < start < end, both finite"),
            ));
        }
        if !(1..=MAX_BINS).contains(&self.count) {
            return Err(Error::invalid(
                "spectral bins",
                format!("{} bins; expected 1 to {MAX_BINS}", self.count),
            ));
        }
        Ok(())
    }

    /// The width Δλ of each bin, nm.
    pub fn width_nm(&self) -> f64 {
        (self.end_nm - self.start_nm) / self.count as f64
    }

    /// The centre of bin `b`, nm.
    pub fn centre_nm(&self, b: usize) -> f64 {
        self.start_nm + (b as f64 + 0.5) * self.width_nm()
    }

    /// The centres of all bins, nm, in order.
    pub fn centres_nm(&self) -> Vec<f64> {
        (0..self.count).map(|b| self.centre_nm(b)).collect()
    }

    /// The bin holding `lambda_nm`, or `None` outside [start, end) (and for
    /// NaN).
    pub fn bin_of(&self, lambda_nm: f64) -> Option<usize> {
        if !(lambda_nm >= self.start_nm && lambda_nm < self.end_nm) {
            return None;
        }
        let b = ((lambda_nm - self.start_nm) / self.width_nm()) as usize;
        // Rounding just below `end` may give `count`.
        Some(b.min(self.count - 1))
    }
}

/// A block's spectral accumulators: `count` values per pixel.
#[derive(Debug, Clone, PartialEq)]
struct SpectralAccumulator {
    bins: SpectralBins,
    /// Pixel-major: pixel p's bins are `values[p * count..(p + 1) * count]`.
    values: Vec<f64>,
}

/// The filter with its constants worked out once: [`Filter::eval`] with
/// one `exp` per weight instead of two.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Kernel {
    radius: f64,
    /// −1/(2σ²) and exp(−r²/(2σ²)) for a Gaussian; `None` for the box.
    gaussian: Option<(f64, f64)>,
}

impl Kernel {
    fn of(filter: Filter) -> Kernel {
        let radius = filter.radius();
        let gaussian = match filter {
            Filter::Box => None,
            Filter::Gaussian { stddev } => {
                let alpha = -1.0 / (2.0 * stddev * stddev);
                Some((alpha, (alpha * radius * radius).exp()))
            }
        };
        Kernel { radius, gaussian }
    }

    /// The same value as [`Filter::eval`], the same operations in the
    /// same order.
    #[inline]
    fn eval(&self, x: f64) -> f64 {
        match self.gaussian {
            None => {
                if x.abs() <= 0.5 {
                    1.0
                } else {
                    0.0
                }
            }
            Some((alpha, offset)) => ((alpha * x * x).exp() - offset).max(0.0),
        }
    }
}

/// A rectangle of accumulated pixels: (X, Y, Z, Σw) each, and a spectrum
/// per pixel when its film is spectral.
#[derive(Debug, Clone, PartialEq)]
pub struct FilmBlock {
    /// The block's first pixel column and row on the film (may be negative
    /// by the border).
    x0: i64,
    y0: i64,
    width: usize,
    height: usize,
    filter: Filter,
    kernel: Kernel,
    pixels: Vec<[f64; 4]>,
    spectral: Option<SpectralAccumulator>,
}

impl FilmBlock {
    /// A block for the film pixels [x0, x0 + width) × [y0, y0 + height),
    /// with room for the filter's spread around them.
    pub fn new(x0: i64, y0: i64, width: usize, height: usize, filter: Filter) -> Self {
        let border = filter.radius().ceil() as i64;
        let (w, h) = (width + 2 * border as usize, height + 2 * border as usize);
        FilmBlock {
            x0: x0 - border,
            y0: y0 - border,
            width: w,
            height: h,
            filter,
            kernel: Kernel::of(filter),
            pixels: vec![[0.0; 4]; w * h],
            spectral: None,
        }
    }

    /// The spectral bins the block accumulates (those of its film), if any.
    pub fn spectral_bins(&self) -> Option<SpectralBins> {
        self.spectral.as_ref().map(|s| s.bins)
    }

    /// Adds a sample of value `xyz` at film position `pos` (pixels). NaN
    /// or infinite values are dropped and counted by the caller's
    /// estimator, not here: this adds only finite samples and returns
    /// whether it did.
    pub fn add(&mut self, pos: [f64; 2], xyz: [f64; 3]) -> bool {
        self.splat(pos, xyz, &[])
    }

    /// Adds a sample as [`FilmBlock::add`] does and, on a spectral block,
    /// its spectrum: with the same filter weight w, each pixel's bin b gets
    /// w · Σ_{λⱼ ∈ b} `values[j]` / Δλ, where `values[j]` =
    /// L(λⱼ)/(N·p(λⱼ)) is wavelength j's share of the sample's estimator
    /// (0 for a wavelength of density 0), so that Σ w·bin / Σ w is an
    /// unbiased estimate of the mean spectral radiance over the bin.
    /// Wavelengths outside the bins' [start, end) (or NaN) are not binned.
    ///
    /// Returns false and adds nothing when `lambdas` and `values` differ in
    /// length or a position, XYZ or spectral value is not finite. On a
    /// block without bins this is [`FilmBlock::add`].
    pub fn add_spectral(
        &mut self,
        pos: [f64; 2],
        xyz: [f64; 3],
        lambdas: &[f64],
        values: &[f64],
    ) -> bool {
        if lambdas.len() != values.len() || !values.iter().all(|v| v.is_finite()) {
            return false;
        }
        let Some(bins) = self.spectral_bins() else {
            return self.add(pos, xyz);
        };
        // The sample's (bin, value / Δλ) pairs, on the stack for a usual
        // number of wavelengths per sample.
        let inv_width = 1.0 / bins.width_nm();
        let mut stack = [(0usize, 0.0f64); 16];
        let heap: Vec<(usize, f64)>;
        let binned = |(l, v): (&f64, &f64)| bins.bin_of(*l).map(|b| (b, v * inv_width));
        let pairs: &[(usize, f64)] = if lambdas.len() <= stack.len() {
            let mut n = 0;
            for p in lambdas.iter().zip(values).filter_map(binned) {
                stack[n] = p;
                n += 1;
            }
            &stack[..n]
        } else {
            heap = lambdas.iter().zip(values).filter_map(binned).collect();
            &heap
        };
        self.splat(pos, xyz, pairs)
    }

    /// Adds `xyz` and the spectral (bin, value) `pairs` through the filter.
    fn splat(&mut self, pos: [f64; 2], xyz: [f64; 3], pairs: &[(usize, f64)]) -> bool {
        if !xyz.iter().all(|v| v.is_finite()) || !pos.iter().all(|v| v.is_finite()) {
            return false;
        }
        let kernel = self.kernel;
        let r = kernel.radius;
        // Pixels whose centres c = i + ½ satisfy |pos − c| ≤ r.
        let (lo_x, hi_x) = (
            (pos[0] - r - 0.5).ceil() as i64,
            (pos[0] + r - 0.5).floor() as i64,
        );
        let (lo_y, hi_y) = (
            (pos[1] - r - 0.5).ceil() as i64,
            (pos[1] + r - 0.5).floor() as i64,
        );
        // Clip the footprint to the block once; pixels outside it are some
        // other block's.
        let (block_x0, block_x1) = (self.x0, self.x0 + self.width as i64);
        let (block_y0, block_y1) = (self.y0, self.y0 + self.height as i64);
        let (lo_x, hi_x) = (lo_x.max(block_x0), hi_x.min(block_x1 - 1));
        let (lo_y, hi_y) = (lo_y.max(block_y0), hi_y.min(block_y1 - 1));
        if lo_x > hi_x || lo_y > hi_y {
            return true;
        }
        // The separable weights along x, once per sample (2r + 1 of them:
        // on the stack for any usual filter, on the heap for a huge one).
        let columns = (hi_x - lo_x + 1) as usize;
        let weight = |k: usize| kernel.eval(pos[0] - ((lo_x + k as i64) as f64 + 0.5));
        let mut stack = [0.0f64; 64];
        let heap: Vec<f64>;
        let wx: &[f64] = if columns <= stack.len() {
            for (k, w) in stack.iter_mut().enumerate().take(columns) {
                *w = weight(k);
            }
            &stack[..columns]
        } else {
            heap = (0..columns).map(weight).collect();
            &heap
        };
        let first_column = (lo_x - block_x0) as usize;
        for j in lo_y..=hi_y {
            let wy = kernel.eval(pos[1] - (j as f64 + 0.5));
            if wy == 0.0 {
                continue;
            }
            let row = (j - block_y0) as usize * self.width + first_column;
            let pixels = &mut self.pixels[row..row + columns];
            for (p, &wxk) in pixels.iter_mut().zip(wx) {
                let w = wy * wxk;
                if w == 0.0 {
                    continue;
                }
                p[0] += w * xyz[0];
                p[1] += w * xyz[1];
                p[2] += w * xyz[2];
                p[3] += w;
            }
            if let Some(s) = &mut self.spectral {
                let n = s.bins.count;
                for (k, &wxk) in wx.iter().enumerate() {
                    let w = wy * wxk;
                    if w == 0.0 {
                        continue;
                    }
                    let index = row + k;
                    let values = &mut s.values[index * n..(index + 1) * n];
                    for &(b, v) in pairs {
                        values[b] += w * v;
                    }
                }
            }
        }
        true
    }
}

/// A developed spectral image: one plane per bin.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralImage {
    /// The bins.
    pub bins: SpectralBins,
    /// The bins' centres, nm.
    pub centres_nm: Vec<f64>,
    /// `planes[b][y * width + x]`: pixel (x, y)'s mean spectral radiance
    /// over bin b (Σ w·bin / Σ w; 0 where no sample reached), in the units
    /// of the scene's spectral radiance.
    pub planes: Vec<Vec<f64>>,
}

/// The whole image's accumulated pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct Film {
    width: usize,
    height: usize,
    filter: Filter,
    pixels: Vec<[f64; 4]>,
    spectral: Option<SpectralAccumulator>,
}

impl Film {
    /// An empty film of `width` × `height` pixels; an error when a side is
    /// 0, there are more than [`MAX_PIXELS`], a Gaussian filter's σ is not
    /// in (0, [`MAX_FILTER_STDDEV`]], or the memory cannot be had.
    pub fn new(width: usize, height: usize, filter: Filter) -> Result<Self> {
        if let Filter::Gaussian { stddev } = filter {
            if !(stddev > 0.0 && stddev <= MAX_FILTER_STDDEV) {
                return Err(Error::invalid(
                    "film",
                    format!(
                        "a Gaussian filter of stddev {stddev} pixels; expected 0 < stddev ≤ {MAX_FILTER_STDDEV}"
                    ),
                ));
            }
        }
        if width == 0 || height == 0 || width.saturating_mul(height) > MAX_PIXELS {
            return Err(Error::invalid(
                "film",
                format!("{width} × {height} pixels; each side ≥ 1 and at most 2^28 pixels"),
            ));
        }
        Ok(Film {
            width,
            height,
            filter,
            pixels: filled(width * height, [0.0; 4], "the film's pixels")?,
            spectral: None,
        })
    }

    /// The film, emptied of spectra, made to accumulate one spectrum in
    /// `bins` per pixel (see the module docs). Errors when the bins are
    /// invalid ([`SpectralBins::new`]) or pixels × bins exceeds 2^28.
    pub fn with_spectral(mut self, bins: SpectralBins) -> Result<Film> {
        bins.check()?;
        let n = self.pixels.len();
        match n.checked_mul(bins.count) {
            Some(total) if total <= MAX_SPECTRAL_VALUES => {
                self.spectral = Some(SpectralAccumulator {
                    bins,
                    values: filled(total, 0.0, "the film's spectral bins")?,
                });
                Ok(self)
            }
            _ => Err(Error::invalid(
                "spectral film",
                format!(
                    "{} × {} pixels × {} bins; at most 2^28 values",
                    self.width, self.height, bins.count
                ),
            )),
        }
    }

    /// The spectral bins, if the film is spectral.
    pub fn spectral_bins(&self) -> Option<SpectralBins> {
        self.spectral.as_ref().map(|s| s.bins)
    }

    /// (width, height).
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// An empty block for a tile of this film (spectral, with the film's
    /// bins, when the film is).
    pub fn block(&self, x0: usize, y0: usize, width: usize, height: usize) -> FilmBlock {
        let mut block = FilmBlock::new(x0 as i64, y0 as i64, width, height, self.filter);
        if let Some(bins) = self.spectral_bins() {
            block.spectral = Some(SpectralAccumulator {
                bins,
                values: vec![0.0; block.pixels.len() * bins.count],
            });
        }
        block
    }

    /// Adds a block's pixels (those on the film), and its spectra when the
    /// block and the film have the same bins (as a block from
    /// [`Film::block`] has; a block with other bins or none adds its XYZ
    /// only).
    pub fn merge(&mut self, block: &FilmBlock) {
        let spectra = match (&mut self.spectral, &block.spectral) {
            (Some(d), Some(s)) if d.bins == s.bins => Some((d, s)),
            _ => None,
        };
        if let Some((dst, src)) = spectra {
            let n = dst.bins.count;
            for by in 0..block.height {
                let y = block.y0 + by as i64;
                if y < 0 || y >= self.height as i64 {
                    continue;
                }
                for bx in 0..block.width {
                    let x = block.x0 + bx as i64;
                    if x < 0 || x >= self.width as i64 {
                        continue;
                    }
                    let (i, j) = (by * block.width + bx, y as usize * self.width + x as usize);
                    let from = &src.values[i * n..(i + 1) * n];
                    for (d, s) in dst.values[j * n..(j + 1) * n].iter_mut().zip(from) {
                        *d += s;
                    }
                }
            }
        }
        for by in 0..block.height {
            let y = block.y0 + by as i64;
            if y < 0 || y >= self.height as i64 {
                continue;
            }
            for bx in 0..block.width {
                let x = block.x0 + bx as i64;
                if x < 0 || x >= self.width as i64 {
                    continue;
                }
                let src = block.pixels[by * block.width + bx];
                let dst = &mut self.pixels[y as usize * self.width + x as usize];
                for k in 0..4 {
                    dst[k] += src[k];
                }
            }
        }
    }

    /// An error naming how many pixels hold a non-finite sum (X, Y, Z, Σw
    /// or a spectral bin): finite samples whose sum overflowed f64, which
    /// only an emitter far too bright for the pipeline (or a degenerate
    /// geometry concentrating light) produces. A render checks its film so.
    pub fn check_finite(&self) -> Result<()> {
        let bad = self.pixels_beyond(f64::MAX);
        if bad > 0 {
            return Err(Error::invalid(
                "render",
                format!(
                    "{bad} of {} pixels are not finite (their sums overflowed); \
                     the likely cause is an emitter far too bright (radiance or intensity \
                     near 1e300) or light concentrated by a degenerate shape",
                    self.pixels.len()
                ),
            ));
        }
        Ok(())
    }

    /// How many pixels have a developed value (X, Y, Z, a spectral bin's
    /// mean) that is not finite or exceeds `limit` in magnitude: with
    /// `f32::MAX as f64`, the pixels that a 32-bit float image cannot hold.
    pub fn pixels_beyond(&self, limit: f64) -> usize {
        self.beyond(limit).filter(|b| *b).count()
    }

    /// For each pixel, row by row, whether it is one of
    /// [`Film::pixels_beyond`]'s.
    pub fn beyond_mask(&self, limit: f64) -> Vec<bool> {
        self.beyond(limit).collect()
    }

    fn beyond(&self, limit: f64) -> impl Iterator<Item = bool> + '_ {
        let n = self.spectral.as_ref().map_or(0, |s| s.bins.count);
        let out = move |v: f64| v.is_nan() || v.abs() > limit;
        self.pixels.iter().enumerate().map(move |(p, px)| {
            if px.iter().any(|v| !v.is_finite()) {
                return true;
            }
            if px[3] <= 0.0 {
                return false;
            }
            px[..3].iter().any(|v| out(v / px[3]))
                || self
                    .spectral
                    .as_ref()
                    .is_some_and(|s| s.values[p * n..(p + 1) * n].iter().any(|v| out(v / px[3])))
        })
    }

    /// The developed XYZ of every pixel, row by row from the top (black
    /// where no sample reached).
    pub fn xyz(&self) -> Vec<Xyz> {
        self.pixels
            .iter()
            .map(|p| {
                if p[3] > 0.0 {
                    Xyz::new(p[0] / p[3], p[1] / p[3], p[2] / p[3])
                } else {
                    Xyz::new(0.0, 0.0, 0.0)
                }
            })
            .collect()
    }

    /// The developed spectra, one plane per bin, normalised by each pixel's
    /// Σw as [`Film::xyz`] is; `None` unless the film is spectral.
    pub fn spectral(&self) -> Option<SpectralImage> {
        let s = self.spectral.as_ref()?;
        let n = s.bins.count;
        let planes = (0..n)
            .map(|b| {
                self.pixels
                    .iter()
                    .enumerate()
                    .map(|(p, px)| {
                        if px[3] > 0.0 {
                            s.values[p * n + b] / px[3]
                        } else {
                            0.0
                        }
                    })
                    .collect()
            })
            .collect();
        Some(SpectralImage {
            bins: s.bins,
            centres_nm: s.bins.centres_nm(),
            planes,
        })
    }

    /// The developed image as linear RGB of `space` (Rec.709 / linear sRGB
    /// for Mitsuba's `rgb` pixel format), with the space's own matrix.
    pub fn rgb(&self, space: &RgbSpace) -> Vec<[f64; 3]> {
        self.xyz()
            .into_iter()
            .map(|x| space.xyz_to_rgb(x, false))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The block's precomputed kernel gives exactly the filter's values.
    #[test]
    fn the_kernel_is_the_filter_bit_for_bit() {
        for filter in [
            Filter::Box,
            Filter::Gaussian { stddev: 0.5 },
            Filter::Gaussian { stddev: 3.7 },
        ] {
            let k = Kernel::of(filter);
            for i in -4000..=4000 {
                let x = i as f64 * 0.00537;
                assert_eq!(
                    k.eval(x).to_bits(),
                    filter.eval(x).to_bits(),
                    "{filter:?} at {x}"
                );
            }
        }
    }

    /// The bytes are counted from what is stored: 2^28 pixels of 32 B of
    /// accumulators and 48 B developed are 20 GiB; bins add 8 + 8 B each.
    #[test]
    fn render_bytes_count_the_film_the_tiles_and_the_developed_images() {
        let g = Filter::default();
        assert_eq!(render_bytes(16384, 16384, g, 0, 2), 80 << 28);
        assert_eq!(format_bytes(80 << 28), "20 GiB");
        assert_eq!(
            render_bytes(100, 100, g, 47, 1),
            10_000 * (32 + 47 * 8 + 48 + 47 * 8)
        );
        // A one-pixel film on many threads: the tiles in flight dominate,
        // bounded by the one tile there is: (16 + 2·2)² pixels of 32 B.
        assert_eq!(render_bytes(1, 1, g, 0, 1000), 32 + 400 * 32);
        assert_eq!(block_bytes(Filter::Box, 1), 18 * 18 * 40);
        // Saturates instead of wrapping.
        assert_eq!(
            render_bytes(usize::MAX, usize::MAX, g, usize::MAX, 1),
            u64::MAX
        );
        assert_eq!(format_bytes(100), "100 B");
        assert_eq!(format_bytes(9_771_221_811), "9.1 GiB");
    }

    #[test]
    fn short_numbers_take_an_exponent_only_where_digits_would_run_on() {
        use crate::spectrum::io::format_f64 as short;
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(-25.0), "-25");
        assert_eq!(short(0.5), "0.5");
        assert_eq!(short(1e-300), "1e-300");
        assert_eq!(short(0.0), "0");
    }

    /// Finite samples whose sum overflows make a film that is an error,
    /// not an image of infinities; values a 32-bit float cannot hold are
    /// counted.
    #[test]
    fn overflowing_sums_are_an_error_and_f32_overflow_is_counted() {
        let mut film = Film::new(2, 1, Filter::Box).unwrap();
        let mut b = film.block(0, 0, 2, 1);
        assert!(b.add([0.5, 0.5], [1e39, 1.0, 1.0]));
        film.merge(&b);
        assert!(film.check_finite().is_ok());
        assert_eq!(film.pixels_beyond(f32::MAX as f64), 1);
        assert_eq!(film.beyond_mask(f32::MAX as f64), vec![true, false]);
        let mut b = film.block(0, 0, 2, 1);
        assert!(b.add([1.5, 0.5], [1e308, 1.0, 1.0]));
        assert!(b.add([1.5, 0.5], [1e308, 1.0, 1.0]));
        film.merge(&b);
        let e = film.check_finite().unwrap_err().to_string();
        assert!(e.contains("1 of 2 pixels are not finite"), "{e}");
    }

    #[test]
    fn gaussian_filters_wider_than_the_limit_are_refused() {
        for stddev in [0.0, -1.0, f64::NAN, MAX_FILTER_STDDEV * 1.01, 1e6] {
            let e = Film::new(2, 2, Filter::Gaussian { stddev }).unwrap_err();
            assert!(e.to_string().contains("stddev"), "{e}");
        }
        assert!(
            Film::new(
                2,
                2,
                Filter::Gaussian {
                    stddev: MAX_FILTER_STDDEV
                }
            )
            .is_ok()
        );
        assert!(Film::new(1 << 15, 1 << 14, Filter::Box).is_err());
    }

    #[test]
    fn a_box_filter_keeps_samples_in_their_pixel() {
        let mut film = Film::new(4, 3, Filter::Box).unwrap();
        let mut b = film.block(0, 0, 4, 3);
        assert!(b.add([1.3, 2.7], [1.0, 2.0, 3.0]));
        assert!(b.add([1.9, 2.1], [3.0, 2.0, 1.0]));
        assert!(!b.add([1.5, 1.5], [f64::NAN, 0.0, 0.0]));
        film.merge(&b);
        let xyz = film.xyz();
        let p = xyz[2 * 4 + 1];
        assert_eq!((p.x, p.y, p.z), (2.0, 2.0, 2.0));
        assert_eq!(xyz[0].y, 0.0);
    }

    #[test]
    fn gaussian_splats_are_normalised_and_tiles_merge_exactly() {
        // A constant image stays constant through the Gaussian, and tiles
        // rendered apart merge to the same film as one block.
        let filter = Filter::Gaussian { stddev: 0.5 };
        let mut whole = Film::new(8, 8, filter).unwrap();
        let mut tiled = Film::new(8, 8, filter).unwrap();
        let mut one = whole.block(0, 0, 8, 8);
        let mut tiles: Vec<FilmBlock> = (0..4)
            .map(|t| tiled.block((t % 2) * 4, (t / 2) * 4, 4, 4))
            .collect();
        for j in 0..32 {
            for i in 0..32 {
                let pos = [(i as f64 + 0.5) / 4.0, (j as f64 + 0.5) / 4.0];
                one.add(pos, [0.5, 1.0, 2.0]);
                let t = (pos[0] >= 4.0) as usize + 2 * (pos[1] >= 4.0) as usize;
                tiles[t].add(pos, [0.5, 1.0, 2.0]);
            }
        }
        whole.merge(&one);
        for t in &tiles {
            tiled.merge(t);
        }
        for (a, b) in whole.xyz().iter().zip(tiled.xyz()) {
            assert!((a.y - 1.0).abs() < 1e-14 && (a.z - 2.0).abs() < 1e-14);
            assert!((a.y - b.y).abs() < 1e-14);
        }
    }

    #[test]
    fn a_wide_filter_reaches_every_pixel_of_its_support() {
        // σ = 16 pixels (the widest allowed): a 129-pixel support, beyond
        // the stack buffer; the centres 36.5 to 163.5 lie within 4σ = 64 of
        // the sample at 100.
        let filter = Filter::Gaussian {
            stddev: MAX_FILTER_STDDEV,
        };
        let mut film = Film::new(200, 1, filter).unwrap();
        let mut b = film.block(0, 0, 200, 1);
        b.add([100.0, 0.5], [1.0; 3]);
        film.merge(&b);
        let lit = film.xyz().iter().filter(|p| p.y > 0.0).count();
        assert_eq!(lit, 128);
    }

    #[test]
    fn rgb_development_uses_the_space() {
        let mut film = Film::new(1, 1, Filter::Box).unwrap();
        let mut b = film.block(0, 0, 1, 1);
        // The derived matrices are each other's inverses (sRGB's published
        // 4-decimal pair is off by 5e-5).
        let srgb = RgbSpace::srgb().with_derived_matrices();
        let white = srgb.rgb_to_xyz([1.0; 3], false);
        b.add([0.5, 0.5], [white.x, white.y, white.z]);
        film.merge(&b);
        let rgb = film.rgb(&srgb)[0];
        for c in rgb {
            assert!((c - 1.0).abs() < 1e-12, "{rgb:?}");
        }
        assert!(Film::new(0, 5, Filter::Box).is_err());
    }

    use crate::radiometry::hemisphere::SplitMix64;
    use crate::spectrum::sampling::{SampledWavelengths, WavelengthDensity};

    /// The shares L(λⱼ)/(N·p(λⱼ)) of a hero sample, 0 where p = 0.
    fn shares<const N: usize>(wl: &SampledWavelengths<N>, l: impl Fn(f64) -> f64) -> [f64; N] {
        std::array::from_fn(|j| {
            let p = wl.pdf()[j];
            if p > 0.0 {
                l(wl.lambda()[j]) / (N as f64 * p)
            } else {
                0.0
            }
        })
    }

    #[test]
    fn spectral_bins_are_checked_not_trusted() {
        assert!(SpectralBins::new(360.0, 830.0, 47).is_ok());
        for (a, b, n) in [
            (500.0, 400.0, 10),
            (400.0, 400.0, 10),
            (-1.0, 400.0, 10),
            (f64::NAN, 400.0, 10),
            (400.0, f64::INFINITY, 10),
            (400.0, 700.0, 0),
            (400.0, 700.0, MAX_BINS + 1),
        ] {
            assert!(SpectralBins::new(a, b, n).is_err(), "{a} {b} {n}");
            let film = Film::new(2, 2, Filter::Box).unwrap();
            let bad = SpectralBins {
                start_nm: a,
                end_nm: b,
                count: n,
            };
            assert!(film.with_spectral(bad).is_err(), "{a} {b} {n}");
        }
        // 2^16 pixels × 2^13 bins is past the 2^28 values a film may hold.
        let big = Film::new(256, 256, Filter::Box).unwrap();
        let bins = SpectralBins::new(300.0, 1000.0, 8192).unwrap();
        assert!(big.with_spectral(bins).is_err());
        let bins = SpectralBins::new(400.0, 700.0, 30).unwrap();
        assert_eq!(bins.width_nm(), 10.0);
        assert_eq!(bins.centre_nm(0), 405.0);
        assert_eq!(bins.bin_of(400.0), Some(0));
        assert_eq!(bins.bin_of(699.999_999), Some(29));
        assert_eq!(bins.bin_of(700.0), None);
        assert_eq!(bins.bin_of(399.9), None);
        assert_eq!(bins.bin_of(f64::NAN), None);
        // A film without bins has no spectra.
        assert!(Film::new(1, 1, Filter::Box).unwrap().spectral().is_none());
    }

    /// A constant spectral radiance c sampled at 4 hero wavelengths from
    /// pbrt's visible density: every 10 nm bin of 360–830 nm estimates c.
    /// 16 pixels × 4,000 samples each; the pixels' spread gives each bin's
    /// standard error of the mean, and each bin is held to 5 of them (a
    /// false alarm somewhere among 47 bins has probability < 3e-5 for a
    /// normal mean; the seed is fixed).
    #[test]
    fn a_constant_spectrum_fills_every_bin_with_that_constant() {
        let c = 2.5;
        let bins = SpectralBins::new(360.0, 830.0, 47).unwrap();
        let (w, spp) = (16usize, 4000);
        let mut film = Film::new(w, 1, Filter::Box)
            .unwrap()
            .with_spectral(bins)
            .unwrap();
        let mut block = film.block(0, 0, w, 1);
        let density = WavelengthDensity::visible();
        let mut rng = SplitMix64::new(17);
        for x in 0..w {
            for _ in 0..spp {
                let wl = SampledWavelengths::<4>::sample(&density, rng.next_f64());
                let v = shares(&wl, |_| c);
                let pos = [x as f64 + rng.next_f64(), rng.next_f64()];
                assert!(block.add_spectral(pos, [0.0, c, 0.0], wl.lambda(), &v));
            }
        }
        film.merge(&block);
        let image = film.spectral().unwrap();
        assert_eq!(image.centres_nm.len(), 47);
        assert_eq!(image.centres_nm[0], 365.0);
        assert_eq!(image.centres_nm[46], 825.0);
        for (b, plane) in image.planes.iter().enumerate() {
            let n = plane.len() as f64;
            let mean = plane.iter().sum::<f64>() / n;
            let sd = (plane.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
            let se = sd / n.sqrt();
            assert!(
                (mean - c).abs() <= 5.0 * se,
                "bin {b} ({} nm): {mean} ± {se} vs {c}",
                image.centres_nm[b]
            );
            // The test has teeth: the error bar is a few per cent at most.
            assert!(se < 0.05 * c, "bin {b}: standard error {se}");
        }
    }

    #[test]
    fn the_bins_get_the_same_filter_weights_as_the_xyz() {
        // Each sample's one wavelength falls in bin 3 of 1 nm bins with the
        // share v (so v/Δλ = v exactly) and its Y is v: through a wide
        // Gaussian the bin's plane must be the Y plane bit for bit.
        let bins = SpectralBins::new(500.0, 510.0, 10).unwrap();
        let filter = Filter::Gaussian { stddev: 0.8 };
        let mut film = Film::new(9, 7, filter)
            .unwrap()
            .with_spectral(bins)
            .unwrap();
        let mut block = film.block(0, 0, 9, 7);
        let mut rng = SplitMix64::new(5);
        for _ in 0..500 {
            let pos = [rng.next_f64() * 9.0, rng.next_f64() * 7.0];
            let v = rng.next_f64() * 3.0;
            // A second wavelength outside the bins is not binned.
            assert!(block.add_spectral(pos, [0.0, v, 0.0], &[503.5, 620.0], &[v, 7.0]));
        }
        film.merge(&block);
        let image = film.spectral().unwrap();
        for (p, xyz) in film.xyz().iter().enumerate() {
            assert_eq!(image.planes[3][p], xyz.y, "pixel {p}");
            for (b, plane) in image.planes.iter().enumerate() {
                if b != 3 {
                    assert_eq!(plane[p], 0.0);
                }
            }
        }
    }

    #[test]
    fn spectral_tiles_merge_to_the_same_image_in_any_order() {
        let bins = SpectralBins::new(400.0, 700.0, 6).unwrap();
        let filter = Filter::Gaussian { stddev: 0.5 };
        let new = || {
            Film::new(8, 8, filter)
                .unwrap()
                .with_spectral(bins)
                .unwrap()
        };
        let (mut whole, mut forward, mut backward) = (new(), new(), new());
        let mut one = whole.block(0, 0, 8, 8);
        let mut tiles: Vec<FilmBlock> = (0..4)
            .map(|t| forward.block((t % 2) * 4, (t / 2) * 4, 4, 4))
            .collect();
        let mut rng = SplitMix64::new(9);
        for _ in 0..2000 {
            let pos = [rng.next_f64() * 8.0, rng.next_f64() * 8.0];
            let lambdas = [
                400.0 + 300.0 * rng.next_f64(),
                400.0 + 300.0 * rng.next_f64(),
            ];
            let values = [rng.next_f64(), rng.next_f64()];
            let xyz = [values[0], values[1], 0.5];
            one.add_spectral(pos, xyz, &lambdas, &values);
            let t = (pos[0] >= 4.0) as usize + 2 * (pos[1] >= 4.0) as usize;
            tiles[t].add_spectral(pos, xyz, &lambdas, &values);
        }
        whole.merge(&one);
        for t in &tiles {
            forward.merge(t);
        }
        for t in tiles.iter().rev() {
            backward.merge(t);
        }
        let (a, b, c) = (
            whole.spectral().unwrap(),
            forward.spectral().unwrap(),
            backward.spectral().unwrap(),
        );
        // A border pixel sums up to four tiles' terms: the order changes
        // only the last bits (2 ulp of the sum of a few terms ≤ 1e-13).
        for ((pa, pb), pc) in a.planes.iter().zip(&b.planes).zip(&c.planes) {
            for ((x, y), z) in pa.iter().zip(pb).zip(pc) {
                assert!((x - y).abs() <= 1e-13 * x.abs().max(1.0), "{x} {y}");
                assert!((y - z).abs() <= 1e-13 * y.abs().max(1.0), "{y} {z}");
            }
        }
        assert!(a.planes.iter().flatten().any(|v| *v > 0.0));
    }

    #[test]
    fn bad_spectral_samples_are_dropped_whole() {
        let bins = SpectralBins::new(400.0, 700.0, 3).unwrap();
        let mut film = Film::new(1, 1, Filter::Box)
            .unwrap()
            .with_spectral(bins)
            .unwrap();
        let mut b = film.block(0, 0, 1, 1);
        // Lengths differ; a value is NaN; the XYZ is infinite.
        assert!(!b.add_spectral([0.5, 0.5], [1.0; 3], &[450.0], &[1.0, 2.0]));
        assert!(!b.add_spectral([0.5, 0.5], [1.0; 3], &[450.0], &[f64::NAN]));
        assert!(!b.add_spectral([0.5, 0.5], [f64::INFINITY, 1.0, 1.0], &[450.0], &[1.0]));
        // A NaN wavelength is only not binned.
        assert!(b.add_spectral([0.5, 0.5], [1.0; 3], &[f64::NAN, 650.0], &[5.0, 100.0]));
        film.merge(&b);
        let image = film.spectral().unwrap();
        assert_eq!(image.planes[0][0], 0.0);
        assert_eq!(image.planes[2][0], 1.0);
        assert_eq!(film.xyz()[0].y, 1.0);
        // A plain block takes add_spectral as add.
        let mut plain = Film::new(1, 1, Filter::Box).unwrap();
        let mut pb = plain.block(0, 0, 1, 1);
        assert!(pb.spectral_bins().is_none());
        assert!(pb.add_spectral([0.5, 0.5], [2.0; 3], &[450.0], &[1.0]));
        plain.merge(&pb);
        assert_eq!(plain.xyz()[0].y, 2.0);
    }
}
