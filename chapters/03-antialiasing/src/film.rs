//! The lecture's weighted average as a film: `L = Σ f(ξ_i)·L(ξ_i) / Σ f(ξ_i)` per pixel, where
//! every sample contributes to every pixel whose centre lies within the filter's radius.
//!
//! A sample is *splatted*: added, with the weight `f(p − c)`, to each pixel centre `c` near its
//! film position `p`. pbrt-v4 instead draws the offsets from the filter (filter importance
//! sampling), so each sample lands in one pixel with weight `f/pdf`; that is cheaper per sample
//! and needs no margin between tiles, but it makes the pixel pattern depend on the filter, and the
//! lecture's comparison is of patterns under one filter. Splatting keeps the two independent.
//!
//! Filters with negative lobes (Mitchell, Lanczos) can make `Σ f` of a pixel almost 0 while its
//! `Σ |f|` is not, and then the quotient explodes. The resolve guards against it: when
//! `|Σ f| < GUARD · Σ |f|`, it returns the average with the weights `|f|` instead. For a filter
//! without negative lobes those sums are the plain ones, so the film adds them only for a filter
//! with negative lobes: half the additions per pixel for the box, tent and Gaussian.

use drt_common::output::LinearImage;
use drt_common::render::{Film, PixelRect};

use crate::filter::Separable;
use glam::{IVec2, UVec2, Vec2, Vec3, Vec4};

/// The widest filter the film takes, in pixels of radius.
pub const MAX_RADIUS: f32 = 16.0;

/// The most pixel centres a sample reaches along one axis: `2·MAX_RADIUS + 1`.
const MAX_TAPS: usize = 2 * MAX_RADIUS as usize + 1;

/// The fraction of `Σ |f|` below which `|Σ f|` is deemed too small to divide by (1/1000).
pub const GUARD: f32 = 1e-3;

/// What one pixel has received: `Σ f·L`, `Σ f`, and the same with `|f|` for the guard.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PixelSums {
    /// `Σ f·L`.
    pub weighted: Vec3,
    /// `Σ f`.
    pub weight: f32,
    /// `Σ |f|·L`.
    pub abs_weighted: Vec3,
    /// `Σ |f|`.
    pub abs_weight: f32,
}

impl PixelSums {
    /// Adds a sample of radiance `radiance` with weight `f`.
    #[inline]
    pub fn add(&mut self, f: f32, radiance: Vec3) {
        self.weighted += f * radiance;
        self.weight += f;
        self.abs_weighted += f.abs() * radiance;
        self.abs_weight += f.abs();
    }
}

// ANCHOR: resolve
/// The pixel's value `Σ f·L / Σ f`; with the guard, `Σ |f|·L / Σ |f|` when
/// `|Σ f| < GUARD · Σ |f|`; black for a pixel that no sample reached (`Σ |f| = 0`).
///
/// Always finite for finite sums.
#[must_use]
pub fn resolve(sums: &PixelSums) -> Vec3 {
    // SOLUTION: the lecture's weighted average Σ f·L / Σ f, guarded against a vanishing Σ f
    // Black when no weight arrived; when |Σ f| < 10⁻³·Σ |f| (negative lobes cancel), weight by |f|.
    // The tests cancel two weights exactly (Σ f = 0) and want the |f|-average, finite, never NaN.
    // DETAIL: black when sums.abs_weight is 0 (no weight at all); the plain quotient
    // weighted / weight when |weight| ≥ GUARD · abs_weight; otherwise the |f|-weighted average
    // abs_weighted / abs_weight. Never divide by a weight that the guard has not checked.
    if sums.abs_weight <= 0.0 {
        Vec3::ZERO
    } else if sums.weight.abs() >= GUARD * sums.abs_weight {
        sums.weighted / sums.weight
    } else {
        sums.abs_weighted / sums.abs_weight
    }
    // END SOLUTION
}
// ANCHOR_END: resolve

/// `⌈x⌉ as i32` per lane, from the truncation: x86-64's baseline has no rounding instruction,
/// so `f32::ceil` would call libm twice a sample. Equal to `x.ceil().as_ivec2()` for every `x`,
/// infinities and NaN included (tested).
#[inline]
fn ceil_to_int(x: Vec2) -> IVec2 {
    let lane = |x: f32| {
        let t = x as i32;
        if (t as f32) < x {
            t.saturating_add(1)
        } else {
            t
        }
    };
    IVec2::new(lane(x.x), lane(x.y))
}

/// `⌊x⌋ as i32` per lane, as [`ceil_to_int`]; equal to `x.floor().as_ivec2()` for every `x`.
#[inline]
fn floor_to_int(x: Vec2) -> IVec2 {
    let lane = |x: f32| {
        let t = x as i32;
        if (t as f32) > x {
            t.saturating_sub(1)
        } else {
            t
        }
    };
    IVec2::new(lane(x.x), lane(x.y))
}

/// What a tile, and then the film, holds of one pixel: `(Σ f·L, Σ f)` and `(Σ |f|·L, Σ |f|)`,
/// each as one 4-vector, so that a sample is added to a pixel with one vector operation. Lane by
/// lane these are the operations of [`PixelSums::add`], so the sums are the same to the bit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Accumulated {
    plain: Vec4,
    abs: Vec4,
}

impl Accumulated {
    /// Adds `sample = (L, 1)` with weight `f`; the `|f|` sums too when `signed`.
    #[inline]
    fn add(&mut self, f: f32, sample: Vec4, signed: bool) {
        self.plain += f * sample;
        if signed {
            self.abs += f.abs() * sample;
        }
    }

    /// Adds another pixel's sums.
    #[inline]
    fn merge(&mut self, other: &Self) {
        self.plain += other.plain;
        self.abs += other.abs;
    }

    /// The sums as [`PixelSums`]; the `|f|` sums are the plain ones when no weight was signed.
    fn sums(&self, signed: bool) -> PixelSums {
        let abs = if signed { self.abs } else { self.plain };
        PixelSums {
            weighted: self.plain.truncate(),
            weight: self.plain.w,
            abs_weighted: abs.truncate(),
            abs_weight: abs.w,
        }
    }
}

/// The accumulator of one tile: the tile plus a margin of `⌈radius⌉` pixels (clipped to the
/// image), since the filter carries the tile's samples that far.
#[derive(Debug, Clone, PartialEq)]
pub struct FilmTile {
    rect: PixelRect,
    pixels: Vec<Accumulated>,
}

impl FilmTile {
    /// The pixels it covers, margin included.
    #[must_use]
    pub fn rect(&self) -> PixelRect {
        self.rect
    }
}

/// A film that resolves each pixel as the filter-weighted average of the samples around it.
#[derive(Debug, Clone, PartialEq)]
pub struct FilteredFilm<F: Separable> {
    filter: F,
    /// Whether the filter has negative lobes, so that the film keeps the `|f|` sums apart.
    signed: bool,
    resolution: UVec2,
    pixels: Vec<Accumulated>,
}

impl<F: Separable> FilteredFilm<F> {
    /// An empty film of `resolution` pixels weighting samples with `filter`.
    ///
    /// # Panics
    /// When the filter's radius exceeds [`MAX_RADIUS`] pixels (scene files allow at most 8).
    #[must_use]
    pub fn new(resolution: UVec2, filter: F) -> Self {
        assert!(
            filter.radius().max_element() <= MAX_RADIUS,
            "a filter radius of at most {MAX_RADIUS} pixels"
        );
        Self {
            signed: filter.has_negative_lobes(),
            filter,
            resolution,
            pixels: vec![Accumulated::default(); resolution.x as usize * resolution.y as usize],
        }
    }

    /// The sums of pixel `(x, y)`, which must lie in the image.
    #[must_use]
    pub fn sums(&self, x: u32, y: u32) -> PixelSums {
        self.pixels[y as usize * self.resolution.x as usize + x as usize].sums(self.signed)
    }

    /// The filter.
    #[must_use]
    pub fn filter(&self) -> &F {
        &self.filter
    }

    /// Adds a sample at `film` as [`Film::add_sample`] does, its weight `f` scaled by `scale`: the weight of a
    /// sample from a pixel that took `1/scale` times the samples of the others, so that every
    /// pixel's area still counts alike in the average (chapter 03's refinement).
    pub fn add_scaled_sample(&self, tile: &mut FilmTile, film: Vec2, radiance: Vec3, scale: f32) {
        self.splat(tile, film, radiance.extend(1.0) * scale);
    }

    // ANCHOR: splat_taps
    /// Adds `f·sample` to each pixel centre within the filter's radius of `film`, where
    /// `sample = w·(L, 1)` carries the radiance and the weight `w` of one sample.
    #[inline]
    fn splat(&self, tile: &mut FilmTile, film: Vec2, sample: Vec4) {
        // Pixel centres (i + 1/2, j + 1/2) within the radius r of p: i from ⌈p − 1/2 − r⌉ to
        // ⌊p − 1/2 + r⌋, clipped to the tile's accumulator.
        let r = self.filter.radius();
        let lo = ceil_to_int(film - 0.5 - r).max(tile.rect.min.as_ivec2());
        let hi = floor_to_int(film - 0.5 + r).min(tile.rect.max.as_ivec2() - 1);
        if hi.cmplt(lo).any() {
            return;
        }
        // The filter is separable: its factor along x for each column and along y for each row,
        // the k-th of both from one call, then f = f₁(x)·f₁(y) per pixel.
        let count = (hi - lo + 1).as_uvec2();
        let mut weights = [Vec2::ZERO; MAX_TAPS];
        for (k, w) in weights
            .iter_mut()
            .enumerate()
            .take(count.max_element() as usize)
        {
            let centre = (lo + k as i32).as_vec2() + 0.5;
            *w = self.filter.axis_weights(film - centre);
        }
        let width = tile.rect.size().x as usize;
        let origin = lo - tile.rect.min.as_ivec2();
        for (j, wy) in weights[..count.y as usize].iter().enumerate() {
            let row = (origin.y as usize + j) * width + origin.x as usize;
            let pixels = &mut tile.pixels[row..row + count.x as usize];
            for (pixel, wx) in pixels.iter_mut().zip(&weights[..count.x as usize]) {
                pixel.add(wx.x * wy.y, sample, self.signed);
            }
        }
    }
    // ANCHOR_END: splat_taps
}

impl<F: Separable> Film for FilteredFilm<F> {
    type Tile = FilmTile;

    fn resolution(&self) -> UVec2 {
        self.resolution
    }

    fn tile(&self, rect: PixelRect) -> FilmTile {
        let margin = self.filter.radius().ceil().as_uvec2();
        let rect = PixelRect {
            min: rect.min.saturating_sub(margin),
            max: (rect.max + margin).min(self.resolution),
        };
        FilmTile {
            rect,
            pixels: vec![Accumulated::default(); rect.area() as usize],
        }
    }

    // ANCHOR: splat
    fn add_sample(&self, tile: &mut FilmTile, _pixel: UVec2, film: Vec2, radiance: Vec3) {
        self.splat(tile, film, radiance.extend(1.0)); // (L, 1): f·L and f in one product
    }
    // ANCHOR_END: splat

    fn merge(&mut self, tile: FilmTile) {
        let size = tile.rect.size();
        for row in 0..size.y {
            let y = tile.rect.min.y + row;
            let start = y as usize * self.resolution.x as usize + tile.rect.min.x as usize;
            let from = &tile.pixels[(row * size.x) as usize..((row + 1) * size.x) as usize];
            for (to, from) in self.pixels[start..start + size.x as usize]
                .iter_mut()
                .zip(from)
            {
                to.merge(from);
            }
        }
    }

    fn image(&self) -> LinearImage {
        let mut image = LinearImage::new(self.resolution.x, self.resolution.y);
        for y in 0..self.resolution.y {
            for x in 0..self.resolution.x {
                image.set(x, y, resolve(&self.sums(x, y)));
            }
        }
        image
    }
}

#[cfg(test)]
mod tests {
    use super::{ceil_to_int, floor_to_int};
    use glam::Vec2;

    #[test]
    fn integer_rounding_equals_the_float_rounding_then_the_cast() {
        let mut values = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            f32::EPSILON,
            -f32::EPSILON,
            1.0 - f32::EPSILON,
            16_777_216.0,
            16_777_217.5,
            2_147_483_520.0,
            2_147_483_648.0,
            -2_147_483_648.0,
            -2_147_483_904.0,
            3e9,
            -3e9,
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        // Every 1/64 across the film coordinates a filter reaches, and their neighbours.
        for k in -40_000..40_000 {
            let x = k as f32 / 64.0;
            values.extend([x, x.next_up(), x.next_down()]);
        }
        for x in values {
            let v = Vec2::new(x, -x);
            assert_eq!(
                ceil_to_int(v),
                v.ceil().as_ivec2(),
                "ceil_to_int({v}) against ⌈{v}⌉ cast to integers"
            );
            assert_eq!(
                floor_to_int(v),
                v.floor().as_ivec2(),
                "floor_to_int({v}) against ⌊{v}⌋ cast to integers"
            );
        }
    }
}
