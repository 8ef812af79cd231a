//! Points drawn as dots: the pictures of the chapters whose figures are sample sets.

use drt_common::output::LinearImage;
use glam::{UVec2, Vec2, Vec3};

/// The ink of a dot.
const DOT: Vec3 = Vec3::new(0.05, 0.12, 0.35);

/// `points` as dots of 2 × 2 pixels on white, the square of the plane from `min` to
/// `min + extent` filling an image of `size` (y up). Points outside it are left out.
pub fn scatter(
    points: impl IntoIterator<Item = Vec2>,
    min: Vec2,
    extent: f32,
    size: UVec2,
) -> LinearImage {
    let mut image = LinearImage::new(size.x, size.y);
    for y in 0..size.y {
        for x in 0..size.x {
            image.set(x, y, Vec3::ONE);
        }
    }
    for point in points {
        let at = (point - min) / extent * size.as_vec2();
        let (px, py) = (
            at.x.floor() as i64,
            i64::from(size.y) - 1 - at.y.floor() as i64,
        );
        for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            let (x, y) = (px + dx, py + dy);
            if (0..i64::from(size.x)).contains(&x) && (0..i64::from(size.y)).contains(&y) {
                image.set(x as u32, y as u32, DOT);
            }
        }
    }
    image
}
