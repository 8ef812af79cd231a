//! The lecture's pinhole camera: origin `o`, focal vector `f` (the view direction, its length the
//! focal length), up-vector `u`, an image of `X × Y` pixels and the screen axes `s_x`, `s_y`:
//!
//! `p_x = 2·(x + 0.5)/X − 1`, `p_y = 2·(y + 0.5)/Y − 1`, `d = f + p_x·s_x + p_y·s_y`,
//!
//! and `h = o + d` lies on the focal plane, at distance `|f|` from `o` along `f`.
//!
//! Generalised to a continuous film position `(x + ξ1, y + ξ2)`: `p = 2·film/(X, Y) − 1`, so the
//! pixel centre `x + 0.5` gives back the lecture's formula. Conventions: the field of view spans
//! the image's width; pixels are square, so `|s_y| = |s_x|·Y/X`; the film's y runs *down* from the
//! top row (as images are stored), so `s_y` points opposite to the up-vector and the top row
//! sees up. `s_x` points right: `f × u`, normalised.

use drt_common::camera::{Camera, CameraSample};
use drt_common::geometry::Ray;
use glam::{UVec2, Vec2, Vec3};

/// Why a pinhole camera cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CameraError {
    /// An input is NaN or infinite.
    #[error("the camera's {what} is not finite")]
    NotFinite {
        /// Which input.
        what: &'static str,
    },
    /// The focal vector is zero.
    #[error("the focal vector is zero: it must give the view direction and the focal length")]
    ZeroFocal,
    /// The up-vector is zero or parallel to the focal vector.
    #[error("the up-vector is zero or parallel to the view direction: no screen axes follow")]
    UpParallel,
    /// The field of view is not in (0°, 180°).
    #[error("the field of view must lie strictly between 0° and 180°, not {degrees}°")]
    FieldOfView {
        /// The field of view asked for.
        degrees: f32,
    },
    /// The image has no pixels.
    #[error("the image must be at least 1 × 1 pixels, not {width} × {height}")]
    EmptyImage {
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
    },
}

/// A pinhole camera as the lecture defines it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pinhole {
    origin: Vec3,
    focal: Vec3,
    s_x: Vec3,
    s_y: Vec3,
    resolution: Vec2,
}

impl Pinhole {
    /// The camera at `origin` looking along `focal` (whose length is the focal length), with
    /// `up` giving the image's up, a horizontal field of view of `fov_degrees`, and an image of
    /// `resolution` pixels.
    ///
    /// # Errors
    /// [`CameraError`] for a non-finite input, a zero focal vector, an up-vector parallel to it
    /// (or zero), a field of view outside (0°, 180°), or an empty image.
    pub fn new(
        origin: Vec3,
        focal: Vec3,
        up: Vec3,
        fov_degrees: f32,
        resolution: UVec2,
    ) -> Result<Self, CameraError> {
        for (what, v) in [
            ("origin", origin),
            ("focal vector", focal),
            ("up-vector", up),
        ] {
            if !v.is_finite() {
                return Err(CameraError::NotFinite { what });
            }
        }
        if resolution.x == 0 || resolution.y == 0 {
            return Err(CameraError::EmptyImage {
                width: resolution.x,
                height: resolution.y,
            });
        }
        if fov_degrees.is_nan() || fov_degrees <= 0.0 || fov_degrees >= 180.0 {
            return Err(CameraError::FieldOfView {
                degrees: fov_degrees,
            });
        }
        let focal_length = focal.length();
        if focal_length == 0.0 || !(1.0 / focal_length).is_finite() {
            return Err(CameraError::ZeroFocal);
        }
        let right = focal.cross(up);
        // Parallel when the sine of the angle between them is negligible.
        if right.length() <= 1e-6 * focal_length * up.length() {
            return Err(CameraError::UpParallel);
        }
        let right = right.normalize();
        let image_up = right.cross(focal).normalize();
        let half_width = focal_length * (fov_degrees.to_radians() / 2.0).tan();
        let resolution = resolution.as_vec2();
        let half_height = half_width * resolution.y / resolution.x;
        Ok(Self {
            origin,
            focal,
            s_x: right * half_width,
            s_y: -image_up * half_height,
            resolution,
        })
    }

    /// The origin `o`.
    #[must_use]
    pub fn origin(&self) -> Vec3 {
        self.origin
    }

    /// The focal vector `f`.
    #[must_use]
    pub fn focal(&self) -> Vec3 {
        self.focal
    }

    /// The screen axis `s_x`: right, half the image's width on the focal plane.
    #[must_use]
    pub fn s_x(&self) -> Vec3 {
        self.s_x
    }

    /// The screen axis `s_y`: down the image, half its height on the focal plane.
    #[must_use]
    pub fn s_y(&self) -> Vec3 {
        self.s_y
    }

    /// The image's size in pixels.
    #[must_use]
    pub fn resolution(&self) -> UVec2 {
        self.resolution.as_uvec2()
    }

    // ANCHOR: direction
    /// The direction `d = f + p_x·s_x + p_y·s_y` through film point `film` (in pixels).
    #[must_use]
    pub fn direction(&self, film: Vec2) -> Vec3 {
        // SOLUTION: the lecture's pinhole ray: film point → screen coordinates → direction
        // p_x = 2x/X − 1, p_y = 2y/Y − 1 for any film point (x, y); d = f + p_x·s_x + p_y·s_y.
        // The tests: the centre looks along f, the edges span the field of view, film y runs down.
        // DETAIL: p = 2·film / self.resolution − 1 (the lecture's p_x, p_y with x + 0.5
        // generalised to any film point), then d = f + p.x·s_x + p.y·s_y.
        let p = 2.0 * film / self.resolution - Vec2::ONE;
        self.focal + p.x * self.s_x + p.y * self.s_y
        // END SOLUTION
    }
    // ANCHOR_END: direction
}

impl Camera for Pinhole {
    fn generate_ray(&self, sample: &CameraSample) -> Ray {
        Ray::new(self.origin, self.direction(sample.film))
    }
}
