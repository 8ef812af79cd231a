//! Axis-aligned bounding boxes: what the BVH builder sees of a shape.

use glam::Vec3;

/// An axis-aligned box `[min, max]`, closed on both sides.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds3 {
    /// The smallest corner.
    pub min: Vec3,
    /// The largest corner.
    pub max: Vec3,
}

impl Bounds3 {
    /// The smallest box holding every point of `points`.
    ///
    /// An empty iterator gives the inverted box (`min = +∞`, `max = −∞`) that contains nothing
    /// and is the identity of [`Bounds3::union`].
    #[must_use]
    pub fn from_points(points: impl IntoIterator<Item = Vec3>) -> Self {
        points.into_iter().fold(
            Self {
                min: Vec3::INFINITY,
                max: Vec3::NEG_INFINITY,
            },
            |b, p| Self {
                min: b.min.min(p),
                max: b.max.max(p),
            },
        )
    }

    /// The smallest box holding both boxes.
    #[must_use]
    pub fn union(self, other: Self) -> Self {
        Self {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// Whether `p` lies in the box, boundary included.
    #[must_use]
    pub fn contains(&self, p: Vec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// The box grown on every side by a few float spacings of its largest coordinate.
    ///
    /// Boxes computed in f32 (`centre ± radius`, a vertex's coordinate) and the BVH's slab test
    /// both round; growing the box by a relative margin keeps the box test conservative, so a ray
    /// that hits the shape (say at a shared edge that lies on the box's face) never misses its box.
    #[must_use]
    pub fn padded(self) -> Self {
        let scale = self.min.abs().max(self.max.abs()).max_element();
        let margin = 8.0 * f32::EPSILON * scale + f32::MIN_POSITIVE;
        Self {
            min: self.min - Vec3::splat(margin),
            max: self.max + Vec3::splat(margin),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_box_of_points_holds_them_and_padding_grows_it() {
        let points = [Vec3::new(1.0, -2.0, 3.0), Vec3::new(-1.0, 5.0, 0.0)];
        let b = Bounds3::from_points(points);
        assert_eq!(b.min, Vec3::new(-1.0, -2.0, 0.0));
        assert_eq!(b.max, Vec3::new(1.0, 5.0, 3.0));
        assert!(points.iter().all(|&p| b.contains(p)));
        let p = b.padded();
        assert!(p.min.cmplt(b.min).all() && p.max.cmpgt(b.max).all());
        assert!(!b.contains(Vec3::new(1.5, 0.0, 0.0)));
    }

    #[test]
    fn the_empty_box_is_the_identity_of_union() {
        let empty = Bounds3::from_points([]);
        let b = Bounds3::from_points([Vec3::ONE, Vec3::ZERO]);
        assert_eq!(empty.union(b), b);
        assert!(!empty.contains(Vec3::ZERO));
    }

    #[test]
    fn a_point_box_at_the_origin_still_grows() {
        // The largest coordinate is 0, so only the `f32::MIN_POSITIVE` term of the margin is left.
        let p = Bounds3::from_points([Vec3::ZERO]).padded();
        assert!(p.min.cmplt(Vec3::ZERO).all() && p.max.cmpgt(Vec3::ZERO).all());
        assert!(p.contains(Vec3::ZERO));
    }

    #[test]
    fn padding_is_a_few_float_spacings_of_the_largest_coordinate() {
        // Far from the origin a box must grow by at least one spacing there, or rounding could
        // shrink it, and by no more than a few, or it would stop being tight.
        let largest: f32 = 1e4;
        let spacing = largest.next_up() - largest;
        let b = Bounds3::from_points([Vec3::new(-largest, 2.0, 3.0), Vec3::new(5.0, 6.0, 7.0)]);
        let p = b.padded();
        let grown = (b.min.x - p.min.x, p.max.z - b.max.z);
        for margin in [grown.0, grown.1] {
            assert!(
                (spacing..=16.0 * spacing).contains(&margin),
                "margin {margin} against spacing {spacing}"
            );
        }
    }
}
