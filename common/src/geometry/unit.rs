//! Normalising vectors of any finite length, however large or small.

use glam::Vec3;

/// `v` scaled to unit length, or `None` when it is zero or not finite.
///
/// Divides by the largest component first, so that the squared length can neither overflow (a
/// normal written `[0, 1e20, 0]`) nor underflow to zero (`[0, 1e-30, 0]`), as glam's
/// `normalize` would.
#[must_use]
pub fn unit_vector(v: Vec3) -> Option<Vec3> {
    let scale = v.abs().max_element();
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    (v / scale).try_normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_and_tiny_vectors_normalise_where_glam_fails() {
        for v in [
            Vec3::new(0.0, 1e20, 0.0),
            Vec3::new(0.0, 1e-30, 0.0),
            Vec3::new(0.0, f32::MAX, 0.0),
            Vec3::new(0.0, f32::from_bits(1), 0.0),
        ] {
            assert_eq!(unit_vector(v), Some(Vec3::Y), "{v}");
            assert!(!v.normalize().is_finite() || v.normalize() != Vec3::Y);
        }
        let v = Vec3::new(3e-39, -4e-39, 0.0);
        let unit = unit_vector(v).expect("a direction");
        assert!(
            (unit - Vec3::new(0.6, -0.8, 0.0)).abs().max_element() < 1e-6,
            "{unit}"
        );
    }

    #[test]
    fn zero_and_non_finite_vectors_have_no_direction() {
        for v in [
            Vec3::ZERO,
            -Vec3::ZERO,
            Vec3::new(f32::NAN, 0.0, 1.0),
            Vec3::new(f32::INFINITY, 0.0, 0.0),
        ] {
            assert_eq!(unit_vector(v), None, "{v}");
        }
    }
}
