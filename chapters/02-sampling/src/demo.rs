//! The shapes that the command line, the figures and the experiment sample: the lecture's
//! triangle and parallelogram on the corners `p0 = (0, 0)`, `p1 = (2, 0)`, `p2 = (1, 1)`, and the
//! unit disc around the origin.

use glam::{Vec2, Vec3};

use crate::ShapeName;
use crate::shapes::{
    Disc, Parallelogram, Triangle, sample_cosine_hemisphere, sample_uniform_hemisphere,
    sample_uniform_sphere,
};

/// The corners `p0`, `p1`, `p2` of the demonstration parallelogram and triangle.
pub const DEMO_CORNERS: [Vec2; 3] = [Vec2::ZERO, Vec2::new(2.0, 0.0), Vec2::new(1.0, 1.0)];

/// A sample of one of the chapter's samplers: a point of the plane or a direction in space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DemoPoint {
    /// A point of the plane (parallelogram, triangle, discs).
    Plane(Vec2),
    /// A unit direction (sphere, hemispheres).
    Direction(Vec3),
}

impl DemoPoint {
    /// The point in space, with `z = 0` for points of the plane.
    #[must_use]
    pub fn to_vec3(self) -> Vec3 {
        match self {
            Self::Plane(p) => p.extend(0.0),
            Self::Direction(w) => w,
        }
    }
}

/// The demonstration shapes, built once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DemoShapes {
    /// The parallelogram spanned by [`DEMO_CORNERS`], area 2.
    pub parallelogram: Parallelogram,
    /// The triangle on [`DEMO_CORNERS`], area 1.
    pub triangle: Triangle,
    /// The unit disc around the origin.
    pub disc: Disc,
}

impl Default for DemoShapes {
    fn default() -> Self {
        Self::new()
    }
}

impl DemoShapes {
    /// The demonstration shapes.
    #[must_use]
    pub fn new() -> Self {
        let [p0, p1, p2] = DEMO_CORNERS;
        Self {
            parallelogram: Parallelogram::new(p0, p1, p2).expect("the demo corners span area 2"),
            triangle: Triangle::new(p0, p1, p2).expect("the demo corners span area 1"),
            disc: Disc::unit(),
        }
    }

    /// The sample of sampler `shape` for `u ∈ [0, 1)²`.
    #[must_use]
    pub fn sample(&self, shape: ShapeName, u: Vec2) -> DemoPoint {
        match shape {
            ShapeName::Parallelogram => DemoPoint::Plane(self.parallelogram.sample(u)),
            ShapeName::Triangle => DemoPoint::Plane(self.triangle.sample(u)),
            ShapeName::DiscNaive => DemoPoint::Plane(self.disc.sample_naive(u)),
            ShapeName::DiscUniform => DemoPoint::Plane(self.disc.sample_uniform(u)),
            ShapeName::DiscConcentric => DemoPoint::Plane(self.disc.sample_concentric(u)),
            ShapeName::Sphere => DemoPoint::Direction(sample_uniform_sphere(u)),
            ShapeName::Hemisphere => DemoPoint::Direction(sample_uniform_hemisphere(u)),
            ShapeName::HemisphereCosine => DemoPoint::Direction(sample_cosine_hemisphere(u)),
        }
    }
}
