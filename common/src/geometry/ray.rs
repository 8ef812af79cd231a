//! A ray `o + t·d`, with the parametric range it may hit in and the time it is traced at.

use glam::Vec3;

/// A ray `origin + t·direction` for `0 < t < t_max`, traced at `time`.
///
/// The time field is there from the start: it is 0 and costs nothing until chapter 05 (motion
/// blur) gives each ray its own instant of the shutter interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Where the ray starts.
    pub origin: Vec3,
    /// Its direction; not necessarily of unit length (a camera may return `h − o`).
    pub direction: Vec3,
    /// The largest parameter a hit may have; `f32::INFINITY` for an unbounded ray.
    pub t_max: f32,
    /// The instant the ray is traced at, within the shutter interval.
    pub time: f32,
}

impl Ray {
    /// An unbounded ray at time 0.
    #[must_use]
    pub fn new(origin: Vec3, direction: Vec3) -> Self {
        Self {
            origin,
            direction,
            t_max: f32::INFINITY,
            time: 0.0,
        }
    }

    /// The same ray, bounded to `t < t_max` (a shadow ray stops at its light).
    #[must_use]
    pub fn with_t_max(self, t_max: f32) -> Self {
        Self { t_max, ..self }
    }

    /// The same ray at another instant.
    #[must_use]
    pub fn with_time(self, time: f32) -> Self {
        Self { time, ..self }
    }

    /// Whether a traversal can take the ray: finite origin and direction, a non-zero direction
    /// and a positive range. Anything else hits nothing.
    #[must_use]
    pub fn is_traceable(&self) -> bool {
        self.origin.is_finite()
            && self.direction.is_finite()
            && self.direction != Vec3::ZERO
            && self.t_max > 0.0
    }

    /// The point `origin + t·direction`.
    #[must_use]
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + t * self.direction
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_ray_is_unbounded_at_time_zero() {
        let r = Ray::new(Vec3::ZERO, Vec3::X);
        assert_eq!(r.t_max, f32::INFINITY);
        assert_eq!(r.time, 0.0);
        assert_eq!(r.at(2.0), Vec3::new(2.0, 0.0, 0.0));
        assert_eq!(r.with_t_max(1.0).with_time(0.5).t_max, 1.0);
    }

    #[test]
    fn with_time_sets_the_instant_and_keeps_the_rest() {
        let r = Ray::new(Vec3::ONE, Vec3::Y).with_t_max(3.0);
        let timed = r.with_time(0.25);
        assert_eq!(timed.time, 0.25);
        assert_eq!(
            (timed.origin, timed.direction, timed.t_max),
            (r.origin, r.direction, 3.0)
        );
    }
}
