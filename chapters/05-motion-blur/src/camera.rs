//! The camera with a shutter: chapter 04's thin lens (or any camera), each of its rays given a
//! time of the shutter interval.

use drt_common::camera::{Camera, CameraDimensions, CameraSample};
use drt_common::geometry::Ray;

use crate::shutter::Shutter;

/// `camera` behind `shutter`: the ray of a camera sample is the camera's, at the time
/// `t0 + (t1 − t0)·ξ` of the sample's time dimension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShutterCamera<C> {
    camera: C,
    shutter: Shutter,
}

impl<C: Camera> ShutterCamera<C> {
    /// `camera` exposed over `shutter`.
    #[must_use]
    pub fn new(camera: C, shutter: Shutter) -> Self {
        Self { camera, shutter }
    }
}

impl<C: Camera> Camera for ShutterCamera<C> {
    fn generate_ray(&self, sample: &CameraSample) -> Ray {
        let ray = self.camera.generate_ray(sample);
        ray.with_time(self.shutter.time(sample.time))
    }

    /// The camera's own dimensions, and the time while the shutter is open for a while (an
    /// instant's shutter draws none: every ray is at `t0`).
    fn dimensions(&self) -> CameraDimensions {
        CameraDimensions {
            time: self.shutter.is_open(),
            ..self.camera.dimensions()
        }
    }
}
