//! Starting secondary rays off a surface without hitting it again.
//!
//! Wächter & Binder, "A Fast and Robust Method for Avoiding Self-Intersection", Ray Tracing Gems
//! (2019), ch. 6. A fixed epsilon fails far from the origin, where the spacing of f32 grows past
//! it (about 0.001 near 1e4). Their offset moves each coordinate of the hit point by a number of
//! *units in the last place* proportional to the normal's component, so the step scales with the
//! coordinate; only near zero, where ulps are tiny and vary wildly, it adds a small fixed step.

use glam::Vec3;

use super::{Hit, Ray};

/// Below this magnitude a coordinate is offset by a float step instead of in ulps.
const ORIGIN: f32 = 1.0 / 32.0;
/// The float step near the origin, per unit of normal.
const FLOAT_SCALE: f32 = 1.0 / 65536.0;
/// The integer step elsewhere: ulps per unit of normal.
const INT_SCALE: f32 = 256.0;

/// How much shorter than the segment a ray from [`spawn_ray_to`] is, relative to its length, so
/// that it stops before the surface its target lies on.
pub const SHADOW_EPSILON: f32 = 1e-4;

/// The point `p` moved off its surface along `n`, robustly (Wächter & Binder 2019).
///
/// `n` must point to the side the new ray leaves on; it need not be of unit length but should be
/// (the step is proportional to it). `p` must be finite. Each coordinate moves by
/// `⌊256·n_i⌋` ulps in the direction of `n_i`, or by `n_i / 65536` when `|p_i| < 1/32`.
#[must_use]
pub fn offset_ray_origin(p: Vec3, n: Vec3) -> Vec3 {
    let step = |p: f32, n: f32| {
        if p.abs() < ORIGIN {
            p + FLOAT_SCALE * n
        } else {
            let ulps = (INT_SCALE * n) as i32;
            let ulps = if p < 0.0 { -ulps } else { ulps };
            f32::from_bits((p.to_bits() as i32).wrapping_add(ulps) as u32)
        }
    };
    Vec3::new(step(p.x, n.x), step(p.y, n.y), step(p.z, n.z))
}

/// The geometric normal of `hit` flipped to the side `direction` leaves on.
fn normal_on_side_of(hit: &Hit, direction: Vec3) -> Vec3 {
    if direction.dot(hit.geometric_normal) < 0.0 {
        -hit.geometric_normal
    } else {
        hit.geometric_normal
    }
}

/// A ray leaving `hit` in `direction`, its origin offset to the side of the geometric normal the
/// direction leaves on (a reflected ray on the near side, a refracted one on the far side).
///
/// The ray is unbounded and at time 0: give it the incoming ray's time with [`Ray::with_time`].
#[must_use]
pub fn spawn_ray(hit: &Hit, direction: Vec3) -> Ray {
    let origin = offset_ray_origin(hit.point, normal_on_side_of(hit, direction));
    Ray::new(origin, direction)
}

/// A ray from `hit` toward `target`, with `direction = target − origin` and
/// `t_max = 1 − SHADOW_EPSILON`, for the occlusion test of a shadow ray.
///
/// It stops just short of `target`, so the surface `target` lies on (a light) does not occlude
/// it; the origin is offset as in [`spawn_ray`].
#[must_use]
pub fn spawn_ray_to(hit: &Hit, target: Vec3) -> Ray {
    let origin = offset_ray_origin(hit.point, normal_on_side_of(hit, target - hit.point));
    Ray::new(origin, target - origin).with_t_max(1.0 - SHADOW_EPSILON)
}

/// A ray from `hit` toward `target`, a point of a surface whose unit normal there is
/// `target_normal` (on either side), for the occlusion test of a shadow ray toward a light with
/// an area: both ends are offset (pbrt-v4's `SpawnRayTo` between two surface points), the target
/// toward the origin's side of its surface, and `t_max = 1 − SHADOW_EPSILON`.
///
/// Stopping short of the target alone does not keep a grazing ray off the target's own surface:
/// where the ray meets it at an angle `θ` from the tangent plane, the rounding of the target's
/// position across the surface moves the crossing along the ray by that rounding over `sin θ`,
/// past the margin of [`SHADOW_EPSILON`]. A target moved off the surface leaves no crossing.
#[must_use]
pub fn spawn_ray_to_surface(hit: &Hit, target: Vec3, target_normal: Vec3) -> Ray {
    let origin = offset_ray_origin(hit.point, normal_on_side_of(hit, target - hit.point));
    let toward_origin = if (origin - target).dot(target_normal) < 0.0 {
        -target_normal
    } else {
        target_normal
    };
    let end = offset_ray_origin(target, toward_origin);
    Ray::new(origin, end - origin).with_t_max(1.0 - SHADOW_EPSILON)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec2;

    #[test]
    fn far_coordinates_move_by_ulps_along_the_normal() {
        let p = Vec3::new(1e5, -1e5, 1e5);
        let o = offset_ray_origin(p, Vec3::new(1.0, 1.0, -1.0));
        // 256 ulps of 1e5 (ulp = 2^-7) in the direction of each normal component.
        let step = 256.0 * 2f32.powi(-7);
        assert_eq!(o, Vec3::new(1e5 + step, -1e5 + step, 1e5 - step));
    }

    #[test]
    fn coordinates_near_zero_move_by_a_float_step() {
        let o = offset_ray_origin(Vec3::ZERO, Vec3::new(0.0, 1.0, -1.0));
        assert_eq!(o, Vec3::new(0.0, FLOAT_SCALE, -FLOAT_SCALE));
    }

    #[test]
    fn spawned_rays_start_on_the_side_they_leave_on() {
        let hit = Hit {
            t: 1.0,
            point: Vec3::new(2.0, 3.0, 4.0),
            geometric_normal: Vec3::Z,
            shading_normal: Vec3::Z,
            uv: Vec2::ZERO,
            primitive: 0,
            material: 0,
        };
        assert!(spawn_ray(&hit, Vec3::new(1.0, 0.0, 1.0)).origin.z > 4.0);
        assert!(spawn_ray(&hit, Vec3::new(1.0, 0.0, -1.0)).origin.z < 4.0);
        let shadow = spawn_ray_to(&hit, Vec3::new(2.0, 3.0, 10.0));
        assert!(shadow.origin.z > 4.0);
        assert!((shadow.at(1.0) - Vec3::new(2.0, 3.0, 10.0)).length() < 1e-6);
        assert!(shadow.t_max < 1.0);
    }

    /// `p` moved by `ulps` units in the last place away from zero (toward it when negative).
    fn ulps_away(p: f32, ulps: i32) -> f32 {
        f32::from_bits((p.to_bits() as i32 + ulps) as u32)
    }

    #[test]
    fn the_float_step_near_zero_is_one_65536th_of_the_normal() {
        let o = offset_ray_origin(Vec3::ZERO, Vec3::new(1.0, 0.0, -0.5));
        assert_eq!(o, Vec3::new(2f32.powi(-16), 0.0, -(2f32.powi(-17))));
    }

    #[test]
    fn from_one_32nd_on_coordinates_move_by_ulps() {
        // 1/32 itself is no longer "near zero"; 0.04 and 3 are on either side of the range
        // [1/2, 1) where 256 ulps happen to equal the float step 1/65536.
        for p in [1.0 / 32.0, 0.04, 3.0, -3.0] {
            let o = offset_ray_origin(Vec3::splat(p), Vec3::X);
            let expected = if p < 0.0 {
                ulps_away(p, -256)
            } else {
                ulps_away(p, 256)
            };
            assert_eq!(o, Vec3::new(expected, p, p), "p = {p}");
        }
        // Just below 1/32 the float step applies.
        let below = (1.0f32 / 32.0).next_down();
        assert_eq!(
            offset_ray_origin(Vec3::splat(below), Vec3::Y).y,
            below + 2f32.powi(-16)
        );
    }

    #[test]
    fn a_unit_normal_off_the_axes_moves_each_coordinate_by_its_share_of_256_ulps() {
        // ⌊256 · 0.6⌋ = 153 and ⌊256 · 0.8⌋ = 204 ulps; a zero component does not move.
        let p = Vec3::new(1e5, -1e5, 1e5);
        let o = offset_ray_origin(p, Vec3::new(0.6, 0.0, -0.8));
        assert_eq!(
            o,
            Vec3::new(ulps_away(1e5, 153), -1e5, ulps_away(1e5, -204))
        );
    }

    #[test]
    fn a_shadow_ray_to_a_point_below_the_surface_starts_below_it() {
        let hit = Hit {
            t: 1.0,
            point: Vec3::new(2.0, 3.0, 4.0),
            geometric_normal: Vec3::Z,
            shading_normal: Vec3::Z,
            uv: Vec2::ZERO,
            primitive: 0,
            material: 0,
        };
        let target = Vec3::new(2.0, 3.0, 1.0);
        let shadow = spawn_ray_to(&hit, target);
        assert!(shadow.origin.z < 4.0, "{shadow:?}");
        assert!((shadow.at(1.0) - target).length() < 1e-6);
    }
}
