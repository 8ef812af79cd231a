//! A shape that moves during the shutter: a static shape and its translation from the keyframe
//! at `t0` to the keyframe at `t1`, intersected where it is at the ray's time.

use drt_common::geometry::{Bounds3, Hit, Intersection, Ray};
use drt_common::shapes::{BoundedShape, Primitive};
use glam::Vec3;

use crate::shutter::Shutter;

/// A primitive that lies at `start` when the shutter opens and has moved by `motion` when it
/// closes, linearly in between; before `t0` it stays at `start` and after `t1` at
/// `start + motion` (see [`Shutter::fraction`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingPrimitive {
    start: Primitive,
    motion: Vec3,
    shutter: Shutter,
}

impl MovingPrimitive {
    /// `start` moving by `motion` over `shutter`.
    #[must_use]
    pub fn new(start: Primitive, motion: Vec3, shutter: Shutter) -> Self {
        Self {
            start,
            motion,
            shutter,
        }
    }

    /// The keyframe at `t0`.
    #[must_use]
    pub fn start(&self) -> &Primitive {
        &self.start
    }

    /// The translation from the keyframe at `t0` to the one at `t1`.
    #[must_use]
    pub fn motion(&self) -> Vec3 {
        self.motion
    }

    // ANCHOR: at_time
    /// The shape where it is at `time`.
    #[must_use]
    #[inline]
    pub fn at(&self, time: f32) -> Primitive {
        // SOLUTION: the shape at a time: the keyframe at t0 moved by its share of the motion
        // x(t) = x0 + λ·Δ with λ ∈ [0, 1] the shutter's fraction of t, clamped outside the shutter.
        // At λ = 0 the tests want the keyframe bit for bit: adding a zero offset turns −0 into +0.
        // DETAIL: s = self.shutter.fraction(time) ∈ [0, 1]; the keyframe at t0 moved by
        // s·motion. At s = 0 return the keyframe itself, so that t0 is the static shape bit for
        // bit (adding a zero offset would turn a −0 coordinate into +0).
        let s = self.shutter.fraction(time);
        if s == 0.0 {
            self.start
        } else {
            self.start.translated(s * self.motion)
        }
        // END SOLUTION
    }
    // ANCHOR_END: at_time
}

impl BoundedShape for MovingPrimitive {
    /// The swept box: the union of the boxes at the two keyframes, which holds every box in
    /// between, since a translation moves each corner along a straight line.
    fn bounds(&self) -> Bounds3 {
        let end = self.start.translated(self.motion);
        self.start.bounds().union(end.bounds())
    }

    // ANCHOR: moving_intersection
    /// The crossing of the shape where it is at the ray's time.
    #[inline]
    fn intersect(&self, ray: &Ray) -> Option<Intersection> {
        // SOLUTION: a moving shape's crossing: the static test, on the shape at the ray's time
        // The tests agree with brute force at random times and with a frame's frozen tree.
        // DETAIL: the static shape's own test, on the shape at the ray's time.
        self.at(ray.time).intersect(ray)
        // END SOLUTION
    }
    // ANCHOR_END: moving_intersection

    fn hit(&self, ray: &Ray, crossing: Intersection) -> Hit {
        self.at(ray.time).hit(ray, crossing)
    }
}
