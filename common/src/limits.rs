//! What the renderer supports: the range of a scene's numbers and the limits on a render's work.
//!
//! Inside these bounds every sum, square and product the renderer forms stays finite and keeps
//! the precision its tests rely on; outside them a scene or a command is refused, with the limit
//! and the reason, before anything is built or allocated. The book's appendix on the scene format
//! states the same numbers.
//!
//! # The scene's range
//! - Every point of the scene lies in the cube `[−MAX_COORDINATE, MAX_COORDINATE]³`: the camera,
//!   the lights, every corner, centre and mesh vertex, and every shape's whole bounding box. The
//!   squares and cross products of the intersection tests then stay below about 1e13, far from
//!   f32's overflow at 3.4e38 (a sphere of radius 1e20 squares to infinity and vanishes, and box
//!   areas that overflow break the BVH builder's cost model).
//! - A radius, an area light's side and the focal length of a camera with an open lens are at
//!   least `MIN_RELATIVE_SIZE` times the larger of 1 and the largest coordinate of where they
//!   lie, that is at least about 840 float spacings there: the offset that keeps a ray from
//!   hitting its own surface again moves 256 spacings, and a sphere smaller than the spacing of
//!   its own coordinates has no well-defined surface points or normals. A pinhole's focal length
//!   is at least `MIN_RELATIVE_SIZE` wherever it stands.
//! - A triangle's or parallelogram's edge cross product must have a normal f32 square (area
//!   above about 1e-19), so that its normal can be computed at all.
//! - Directions (normals, up-vectors) may have any non-zero length: they are normalised as they
//!   are read.
//! - Colours are finite and non-negative; radiances and intensities at most [`MAX_RADIANCE`], so
//!   that sums of samples stay finite.
//!
//! # The limits on work
//! An image has at most [`MAX_PIXELS`] pixels (its accumulators then take up to about
//! `MAX_PIXELS × 48` bytes), at most [`MAX_SPP`] samples per pixel and at most
//! [`MAX_CAMERA_SAMPLES`] camera samples in all; a path takes at most [`MAX_DEPTH`] bounces.

use glam::{UVec2, Vec3};

// ANCHOR: limits
/// The largest magnitude of any coordinate of a scene.
pub const MAX_COORDINATE: f32 = 1.0e6;

/// The smallest radius relative to the larger of 1 and its centre's largest coordinate.
pub const MIN_RELATIVE_SIZE: f32 = 1.0e-4;

/// The largest radiance of an emitter or the background, and the largest intensity of a light.
pub const MAX_RADIANCE: f32 = 1.0e6;

/// The most pixels an image may have (8192 × 8192).
pub const MAX_PIXELS: u64 = 1 << 26;

/// The most samples per pixel.
pub const MAX_SPP: u32 = 1 << 16;

/// The most camera samples of one render (pixels × samples per pixel): hours, not years.
pub const MAX_CAMERA_SAMPLES: u64 = 1 << 36;

/// The most bounces a path may take after the camera ray's hit.
pub const MAX_DEPTH: u32 = 1024;

/// The largest magnitude of a shutter time: the spacing of f32 times there (1/16) still splits a
/// shutter of length 1 into 16 distinct instants.
pub const MAX_TIME: f32 = 1.0e6;
// ANCHOR_END: limits

/// Bytes of memory per pixel that a render may hold at once: the film's accumulators, the
/// linear image and the 8-bit image written out.
const BYTES_PER_PIXEL: u64 = 48;

/// A number outside the supported range, or a render beyond the limits on work.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LimitError {
    /// A coordinate outside the cube.
    #[error(
        "{what} {} lies outside the supported range: every coordinate must lie within \
         ±{MAX_COORDINATE:e}", number(*value)
    )]
    Coordinate {
        /// Which number.
        what: &'static str,
        /// Its value.
        value: f32,
    },
    /// A size (a radius, a light's side, a focal length) too small for where it lies.
    #[error(
        "the {what} {} is too small for where it lies, {} from the origin (largest coordinate): \
         it must be at least {} ({MIN_RELATIVE_SIZE:e} × max(1, that coordinate)) so that the ray \
         offsets cannot jump across it",
        number(*size), number(*position), number(*minimum)
    )]
    TooSmall {
        /// What the size is: `radius`, `side`, `focal length`.
        what: &'static str,
        /// The size given.
        size: f32,
        /// The largest coordinate magnitude of where it lies.
        position: f32,
        /// The smallest size allowed there.
        minimum: f32,
    },
    /// A radiance or intensity above the maximum.
    #[error(
        "the {what} {} exceeds the supported maximum {MAX_RADIANCE:e} in some channel",
        vector(*value)
    )]
    Radiance {
        /// Which quantity.
        what: &'static str,
        /// The value given.
        value: Vec3,
    },
    /// An image too large for memory.
    #[error(
        "an image of {width} × {height} pixels is too large: at most {MAX_PIXELS} pixels \
         (8192 × 8192) are supported, as a render holds about {BYTES_PER_PIXEL} bytes per pixel \
         and this one would need {gib:.1} GiB"
    )]
    Pixels {
        /// The width asked for.
        width: u32,
        /// The height asked for.
        height: u32,
        /// The memory it would take.
        gib: f64,
    },
    /// Too many samples per pixel.
    #[error("{spp} samples per pixel are too many: at most {MAX_SPP} are supported")]
    SamplesPerPixel {
        /// The count asked for.
        spp: u32,
    },
    /// Too many camera samples in all.
    #[error(
        "{samples} camera samples ({pixels} pixels × {spp} per pixel) are too many for one \
         render: at most {MAX_CAMERA_SAMPLES} (about 2^36) are supported"
    )]
    CameraSamples {
        /// Pixels × samples per pixel.
        samples: u64,
        /// The pixels.
        pixels: u64,
        /// Samples per pixel.
        spp: u32,
    },
    /// Too deep a path.
    #[error("a depth of {depth} bounces is too deep: at most {MAX_DEPTH} are supported")]
    Depth {
        /// The depth asked for.
        depth: u32,
    },
    /// A time outside the supported range.
    #[error("{what} {} lies outside the supported range (a finite number within ±{})", number(*value), number(MAX_TIME))]
    Time {
        /// What the time is.
        what: &'static str,
        /// The time given.
        value: f32,
    },
}

/// `x` as a message shows it: plainly in `[1e-4, 1e6)`, else in scientific notation (`3e38`, not
/// 39 digits).
#[must_use]
pub fn number(x: f32) -> String {
    if x == 0.0 || !x.is_finite() || (1e-4..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `v` as a message shows it: `[x, y, z]`, each as [`number`] shows it.
#[must_use]
pub fn vector(v: Vec3) -> String {
    let [x, y, z] = v.to_array().map(number);
    format!("[{x}, {y}, {z}]")
}

/// `Ok` when every component of `value` lies within `±MAX_COORDINATE` (NaN does not).
///
/// # Errors
/// [`LimitError::Coordinate`] naming the first component outside, as `what`.
pub fn check_coordinates(what: &'static str, value: Vec3) -> Result<(), LimitError> {
    match value
        .to_array()
        .into_iter()
        .find(|c| c.is_nan() || c.abs() > MAX_COORDINATE)
    {
        Some(value) => Err(LimitError::Coordinate { what, value }),
        None => Ok(()),
    }
}

/// The smallest radius supported for a shape centred at `centre`, and the smallest size of
/// anything that lies at `centre`: [`MIN_RELATIVE_SIZE`] × max(1, its largest coordinate).
#[must_use]
pub fn min_radius(centre: Vec3) -> f32 {
    MIN_RELATIVE_SIZE * centre.abs().max_element().max(1.0)
}

/// `Ok` when `radius` is at least [`min_radius`] of `centre`.
///
/// # Errors
/// [`LimitError::TooSmall`].
pub fn check_radius(centre: Vec3, radius: f32) -> Result<(), LimitError> {
    check_size("radius", centre, radius)
}

/// `Ok` when `size`, the `what` of something at `at` (a light's side, a camera's focal length),
/// is at least [`min_radius`] of `at`; NaN is refused.
///
/// # Errors
/// [`LimitError::TooSmall`].
pub fn check_size(what: &'static str, at: Vec3, size: f32) -> Result<(), LimitError> {
    let minimum = min_radius(at);
    if size >= minimum {
        Ok(())
    } else {
        Err(LimitError::TooSmall {
            what,
            size,
            position: at.abs().max_element(),
            minimum,
        })
    }
}

/// `Ok` when no channel of `value` exceeds [`MAX_RADIANCE`] (NaN does).
///
/// # Errors
/// [`LimitError::Radiance`], naming the quantity as `what`.
pub fn check_radiance(what: &'static str, value: Vec3) -> Result<(), LimitError> {
    if value.to_array().iter().all(|c| *c <= MAX_RADIANCE) {
        Ok(())
    } else {
        Err(LimitError::Radiance { what, value })
    }
}

/// `Ok` when an image of `resolution` has at most [`MAX_PIXELS`] pixels.
///
/// # Errors
/// [`LimitError::Pixels`], with the memory it would take.
pub fn check_resolution(resolution: UVec2) -> Result<(), LimitError> {
    let pixels = u64::from(resolution.x) * u64::from(resolution.y);
    if pixels <= MAX_PIXELS {
        Ok(())
    } else {
        Err(LimitError::Pixels {
            width: resolution.x,
            height: resolution.y,
            gib: pixels as f64 * BYTES_PER_PIXEL as f64 / f64::from(1u32 << 30),
        })
    }
}

/// `Ok` when `spp` samples per pixel over an image of `resolution` stay within [`MAX_SPP`] and
/// [`MAX_CAMERA_SAMPLES`].
///
/// # Errors
/// [`LimitError::SamplesPerPixel`] or [`LimitError::CameraSamples`].
pub fn check_samples(resolution: UVec2, spp: u32) -> Result<(), LimitError> {
    if spp > MAX_SPP {
        return Err(LimitError::SamplesPerPixel { spp });
    }
    let pixels = u64::from(resolution.x) * u64::from(resolution.y);
    let samples = pixels.saturating_mul(u64::from(spp));
    if samples > MAX_CAMERA_SAMPLES {
        return Err(LimitError::CameraSamples {
            samples,
            pixels,
            spp,
        });
    }
    Ok(())
}

/// `Ok` when `value` (a shutter time, named `what` in the error) is finite and within
/// [`MAX_TIME`].
///
/// # Errors
/// [`LimitError::Time`], for NaN too.
pub fn check_time(what: &'static str, value: f32) -> Result<(), LimitError> {
    if value.abs() <= MAX_TIME {
        Ok(())
    } else {
        Err(LimitError::Time { what, value })
    }
}

/// `Ok` when a path of `depth` bounces is within [`MAX_DEPTH`].
///
/// # Errors
/// [`LimitError::Depth`].
pub fn check_depth(depth: u32) -> Result<(), LimitError> {
    if depth <= MAX_DEPTH {
        Ok(())
    } else {
        Err(LimitError::Depth { depth })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_on_the_boundary_are_in_and_beyond_it_or_nan_are_out() {
        let edge = Vec3::new(MAX_COORDINATE, -MAX_COORDINATE, 0.0);
        assert_eq!(check_coordinates("the centre", edge), Ok(()));
        let beyond = f32::from_bits(MAX_COORDINATE.to_bits() + 1);
        let e = check_coordinates("the centre", Vec3::new(0.0, -beyond, 0.0)).unwrap_err();
        assert_eq!(
            e,
            LimitError::Coordinate {
                what: "the centre",
                value: -beyond
            }
        );
        assert!(e.to_string().contains("±1e6"), "{e}");
        assert!(check_coordinates("p", Vec3::new(f32::NAN, 0.0, 0.0)).is_err());
        assert!(check_coordinates("p", Vec3::splat(f32::INFINITY)).is_err());
    }

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(number(3e38), "3e38");
        assert_eq!(number(-1e20), "-1e20");
        assert_eq!(number(0.5), "0.5");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(1e-30), "1e-30");
        assert_eq!(vector(Vec3::new(3e38, 1.0, -2e-9)), "[3e38, 1, -2e-9]");
    }

    #[test]
    fn the_smallest_radius_grows_with_the_distance_from_the_origin() {
        assert_eq!(min_radius(Vec3::ZERO), MIN_RELATIVE_SIZE);
        assert_eq!(min_radius(Vec3::new(0.0, -0.5, 0.9)), MIN_RELATIVE_SIZE);
        assert_eq!(
            min_radius(Vec3::new(0.0, -5e5, 2.0)),
            5e5 * MIN_RELATIVE_SIZE
        );
        assert!(check_radius(Vec3::new(1e4, 0.0, 0.0), 1.0).is_ok());
        assert!(check_radius(Vec3::new(1e4, 0.0, 0.0), 0.99).is_err());
        assert!(check_radius(Vec3::ZERO, f32::NAN).is_err());
    }

    #[test]
    fn the_radiance_limit_is_inclusive_and_refuses_nan() {
        assert!(check_radiance("radiance", Vec3::splat(MAX_RADIANCE)).is_ok());
        assert!(check_radiance("radiance", Vec3::new(0.0, 2e6, 0.0)).is_err());
        assert!(check_radiance("radiance", Vec3::new(0.0, f32::NAN, 0.0)).is_err());
    }

    #[test]
    fn work_limits_are_inclusive_and_name_the_memory() {
        assert!(check_resolution(UVec2::new(8192, 8192)).is_ok());
        let e = check_resolution(UVec2::new(100_000, 100_000)).unwrap_err();
        assert!(e.to_string().contains("447.0 GiB"), "{e}");
        assert!(check_resolution(UVec2::new(u32::MAX, u32::MAX)).is_err());
        assert!(check_resolution(UVec2::new(u32::MAX, 1)).is_err());
        assert!(check_samples(UVec2::ONE, MAX_SPP).is_ok());
        assert!(check_samples(UVec2::ONE, MAX_SPP + 1).is_err());
        assert!(check_samples(UVec2::new(8192, 8192), 1024).is_ok());
        assert!(check_samples(UVec2::new(8192, 8192), 1025).is_err());
        assert!(check_depth(MAX_DEPTH).is_ok());
        assert!(check_depth(MAX_DEPTH + 1).is_err());
    }
}
