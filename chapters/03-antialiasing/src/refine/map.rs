//! Where the samples go: a factor per pixel, from two pilots' difference.

use drt_common::output::LinearImage;
use glam::UVec2;

/// How many times the base count each pixel takes: 1 or a power of four.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SampleMap {
    resolution: UVec2,
    factors: Vec<u32>,
}

impl SampleMap {
    /// Every pixel at the base count.
    #[must_use]
    pub fn uniform(resolution: UVec2) -> Self {
        Self {
            resolution,
            factors: vec![1; resolution.x as usize * resolution.y as usize],
        }
    }

    // ANCHOR: from_pilots
    /// The map from two independent pilots `a` and `b` of the same size.
    ///
    /// A pixel's variance is estimated as `|a − b|²/2` (per channel, averaged), then averaged over
    /// the pixels within `reach` of it: one pixel's estimate has three degrees of freedom and
    /// scatters widely, its neighbourhood's is steadier, and a sample of one pixel reaches that far
    /// through the filter anyway. The factor is the smallest power of four that brings this down
    /// to the mean over the image, at most `most`.
    ///
    /// # Panics
    /// When the pilots differ in size.
    #[must_use]
    pub fn from_pilots(a: &LinearImage, b: &LinearImage, reach: u32, most: u32) -> Self {
        assert_eq!(
            (a.width(), a.height()),
            (b.width(), b.height()),
            "pilots of one size"
        );
        let resolution = UVec2::new(a.width(), a.height());
        let variance: Vec<f64> = a
            .pixels()
            .iter()
            .zip(b.pixels())
            .map(|(a, b)| f64::from((*a - *b).length_squared()) / 6.0)
            .collect();
        let mean = variance.iter().sum::<f64>() / variance.len().max(1) as f64;
        let smoothed = box_mean(&variance, resolution, reach);
        let factors = smoothed
            .iter()
            .map(|&v| {
                let mut factor = 1;
                while factor < most && v > mean * f64::from(factor) {
                    factor *= 4;
                }
                factor
            })
            .collect();
        Self {
            resolution,
            factors,
        }
    }
    // ANCHOR_END: from_pilots

    /// The factor of `pixel`; 1 outside the map.
    #[must_use]
    pub fn factor(&self, pixel: UVec2) -> u32 {
        if pixel.cmplt(self.resolution).all() {
            self.factors[(pixel.y * self.resolution.x + pixel.x) as usize]
        } else {
            1
        }
    }

    /// The mean factor: the render's samples over those of a uniform one.
    #[must_use]
    pub fn mean_factor(&self) -> f64 {
        let sum: u64 = self.factors.iter().map(|&f| u64::from(f)).sum();
        sum as f64 / self.factors.len().max(1) as f64
    }
}

/// The mean of `values` over the square of pixels within `reach` of each, clipped to the image.
fn box_mean(values: &[f64], resolution: UVec2, reach: u32) -> Vec<f64> {
    let (w, h) = (resolution.x as usize, resolution.y as usize);
    let reach = reach as usize;
    let mut mean = Vec::with_capacity(values.len());
    for y in 0..h {
        let rows = y.saturating_sub(reach)..(y + reach + 1).min(h);
        for x in 0..w {
            let columns = x.saturating_sub(reach)..(x + reach + 1).min(w);
            let count = rows.len() * columns.len();
            let sum: f64 = rows
                .clone()
                .flat_map(|row| values[row * w + columns.start..row * w + columns.end].iter())
                .sum();
            mean.push(sum / count as f64);
        }
    }
    mean
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    fn image(width: u32, height: u32, value: impl Fn(u32, u32) -> Vec3) -> LinearImage {
        let mut image = LinearImage::new(width, height);
        for y in 0..height {
            for x in 0..width {
                image.set(x, y, value(x, y));
            }
        }
        image
    }

    #[test]
    fn equal_pilots_refine_nothing() {
        let a = image(8, 8, |x, y| Vec3::splat((x * y) as f32));
        assert_eq!(
            SampleMap::from_pilots(&a, &a, 2, 16),
            SampleMap::uniform(UVec2::splat(8)),
            "map of two equal pilots against the uniform map"
        );
    }

    #[test]
    fn equally_noisy_pixels_refine_nothing_at_the_edges_as_in_the_middle() {
        // Every variance is 1/2, exactly, so every window's mean is the image's: a window that
        // counted its pixels wrongly, or the image's edge that clips it, would move it off.
        let a = image(9, 7, |_, _| Vec3::ZERO);
        let b = image(9, 7, |_, _| Vec3::ONE);
        for reach in 0..4 {
            assert_eq!(
                SampleMap::from_pilots(&a, &b, reach, 16),
                SampleMap::uniform(UVec2::new(9, 7)),
                "map of equally noisy pilots at reach {reach} against the uniform map"
            );
        }
    }

    #[test]
    fn one_noisy_pixel_refines_its_neighbourhood_alone() {
        // Every pixel differs by 0.1 between the pilots, pixel (10, 10) by 10: its window's
        // mean variance is far above the image's, the rest are at or below it.
        let a = image(21, 21, |_, _| Vec3::ZERO);
        let b = image(21, 21, |x, y| {
            Vec3::splat(if (x, y) == (10, 10) { 10.0 } else { 0.1 })
        });
        let map = SampleMap::from_pilots(&a, &b, 1, 16);
        for y in 0..21_u32 {
            for x in 0..21_u32 {
                let near = x.abs_diff(10) <= 1 && y.abs_diff(10) <= 1;
                let factor = map.factor(UVec2::new(x, y));
                assert_eq!(
                    factor,
                    if near { 16 } else { 1 },
                    "factor of pixel ({x}, {y})"
                );
            }
        }
        assert!(
            (map.mean_factor() - (1.0 + 9.0 * 15.0 / 441.0)).abs() < 1e-12,
            "mean factor: expected 1 + 9 · 15/441 = {} ± 1e-12, got {}",
            1.0 + 9.0 * 15.0 / 441.0,
            map.mean_factor()
        );
    }

    #[test]
    fn the_factor_is_the_least_power_of_four_that_reaches_the_mean() {
        // A 1 × 4 image, reach 0: variances 0, 0, 3v, 13v (squared differences ×6), mean 4v.
        let a = image(4, 1, |_, _| Vec3::ZERO);
        let d = [0.0, 0.0, 3.0_f32.sqrt(), 13.0_f32.sqrt()];
        let b = image(4, 1, |x, _| Vec3::splat(d[x as usize]));
        let map = SampleMap::from_pilots(&a, &b, 0, 64);
        let factors: Vec<u32> = (0..4).map(|x| map.factor(UVec2::new(x, 0))).collect();
        // 3v ≤ 4v: 1; 13v > 4v and 13v ≤ 16v: 4.
        assert_eq!(factors, [1, 1, 1, 4], "factors of the 1 × 4 image");
        // At most `most`.
        let capped = SampleMap::from_pilots(&a, &b, 0, 1);
        assert_eq!(
            capped.factor(UVec2::new(3, 0)),
            1,
            "factor of pixel (3, 0) with at most 1"
        );
    }
}
