//! Test films: one that keeps each sample in its pixel, one that spreads samples across tiles.

use drt_common::glam::{IVec2, UVec2, Vec2, Vec3};
use drt_common::output::LinearImage;
use drt_common::render::{Film, PixelRect};

/// Row-major index of `pixel` in `rect`.
fn index_in(rect: PixelRect, pixel: UVec2) -> usize {
    let local = pixel - rect.min;
    (local.y * rect.size().x + local.x) as usize
}

pub fn whole(size: UVec2) -> PixelRect {
    PixelRect {
        min: UVec2::ZERO,
        max: size,
    }
}

/// The box film over each pixel: the average of the samples that fall in it, and their count.
/// Each sample stays in its own pixel, so the film does not depend on the tiles.
pub struct BoxFilm {
    pub size: UVec2,
    pub sums: Vec<Vec3>,
    pub counts: Vec<u32>,
}

/// A tile of the box film.
pub struct BoxTile {
    pub rect: PixelRect,
    pub sums: Vec<Vec3>,
    pub counts: Vec<u32>,
}

impl BoxFilm {
    pub fn new(width: u32, height: u32) -> Self {
        let n = (width * height) as usize;
        Self {
            size: UVec2::new(width, height),
            sums: vec![Vec3::ZERO; n],
            counts: vec![0; n],
        }
    }

    pub fn count(&self, x: u32, y: u32) -> u32 {
        self.counts[index_in(whole(self.size), UVec2::new(x, y))]
    }
}

impl Film for BoxFilm {
    type Tile = BoxTile;

    fn resolution(&self) -> UVec2 {
        self.size
    }

    fn tile(&self, rect: PixelRect) -> BoxTile {
        let n = rect.area() as usize;
        BoxTile {
            rect,
            sums: vec![Vec3::ZERO; n],
            counts: vec![0; n],
        }
    }

    fn add_sample(&self, tile: &mut BoxTile, pixel: UVec2, film: Vec2, radiance: Vec3) {
        assert!(
            tile.rect.contains(pixel),
            "sample of {pixel} at {film} outside its tile {:?}",
            tile.rect
        );
        let i = index_in(tile.rect, pixel);
        tile.sums[i] += radiance;
        tile.counts[i] += 1;
    }

    fn merge(&mut self, tile: BoxTile) {
        for y in tile.rect.min.y..tile.rect.max.y {
            for x in tile.rect.min.x..tile.rect.max.x {
                let pixel = UVec2::new(x, y);
                let (from, to) = (
                    index_in(tile.rect, pixel),
                    index_in(whole(self.size), pixel),
                );
                self.sums[to] += tile.sums[from];
                self.counts[to] += tile.counts[from];
            }
        }
    }

    fn image(&self) -> LinearImage {
        let mut image = LinearImage::new(self.size.x, self.size.y);
        for y in 0..self.size.y {
            for x in 0..self.size.x {
                let i = index_in(whole(self.size), UVec2::new(x, y));
                if self.counts[i] > 0 {
                    image.set(x, y, self.sums[i] / self.counts[i] as f32);
                }
            }
        }
        image
    }
}

/// A film whose samples also land in the eight neighbouring pixels (weight 1/2), across tile
/// borders: a pixel on a tile corner sums contributions of four tiles, so the order of merging
/// shows in its rounding. It keeps every merged tile, in merge order.
pub struct SpreadFilm {
    pub size: UVec2,
    pub sums: Vec<Vec3>,
    pub weights: Vec<f32>,
    pub merged: Vec<SpreadTile>,
}

/// A tile of the spreading film: its pixels and the ring of pixels around them.
#[derive(Clone)]
pub struct SpreadTile {
    pub rect: PixelRect,
    pub reach: PixelRect,
    pub sums: Vec<Vec3>,
    pub weights: Vec<f32>,
}

impl SpreadFilm {
    pub fn new(width: u32, height: u32) -> Self {
        let n = (width * height) as usize;
        Self {
            size: UVec2::new(width, height),
            sums: vec![Vec3::ZERO; n],
            weights: vec![0.0; n],
            merged: Vec::new(),
        }
    }
}

impl Film for SpreadFilm {
    type Tile = SpreadTile;

    fn resolution(&self) -> UVec2 {
        self.size
    }

    fn tile(&self, rect: PixelRect) -> SpreadTile {
        let reach = PixelRect {
            min: rect.min.saturating_sub(UVec2::ONE),
            max: (rect.max + UVec2::ONE).min(self.size),
        };
        let n = reach.area() as usize;
        SpreadTile {
            rect,
            reach,
            sums: vec![Vec3::ZERO; n],
            weights: vec![0.0; n],
        }
    }

    fn add_sample(&self, tile: &mut SpreadTile, pixel: UVec2, _film: Vec2, radiance: Vec3) {
        let centre = pixel.as_ivec2();
        for dy in -1..=1 {
            for dx in -1..=1 {
                let pixel = centre + IVec2::new(dx, dy);
                if pixel.cmplt(IVec2::ZERO).any() {
                    continue;
                }
                let pixel = pixel.as_uvec2();
                if !tile.reach.contains(pixel) {
                    continue;
                }
                let weight = if dx == 0 && dy == 0 { 1.0 } else { 0.5 };
                let i = index_in(tile.reach, pixel);
                tile.sums[i] += weight * radiance;
                tile.weights[i] += weight;
            }
        }
    }

    fn merge(&mut self, tile: SpreadTile) {
        for y in tile.reach.min.y..tile.reach.max.y {
            for x in tile.reach.min.x..tile.reach.max.x {
                let pixel = UVec2::new(x, y);
                let (from, to) = (
                    index_in(tile.reach, pixel),
                    index_in(whole(self.size), pixel),
                );
                self.sums[to] += tile.sums[from];
                self.weights[to] += tile.weights[from];
            }
        }
        self.merged.push(tile);
    }

    fn image(&self) -> LinearImage {
        let mut image = LinearImage::new(self.size.x, self.size.y);
        for y in 0..self.size.y {
            for x in 0..self.size.x {
                let i = index_in(whole(self.size), UVec2::new(x, y));
                image.set(x, y, self.sums[i] / self.weights[i]);
            }
        }
        image
    }
}
