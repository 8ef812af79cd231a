//! Secondary rays do not hit the surface they leave, at any distance from the origin, nor when
//! they graze it, and no intersection returns NaN or infinity.
//!
//! The scene (a sphere, a triangle, a parallelogram and a disc, each about 1 across) is moved to
//! distances 1e-4 … 1e5 from the origin. From hits of random primary rays, reflection-side rays in
//! random directions and shadow rays toward random points on the same side are spawned with
//! Wächter & Binder's offset and, for comparison, with a fixed epsilon of 1e-4 along the normal;
//! any hit on the primitive the ray left is a self-intersection.

use drt_common::geometry::{
    Hit, Ray, offset_ray_origin, spawn_ray, spawn_ray_to, spawn_ray_to_surface,
};
use drt_common::glam::{Vec2, Vec3};
use drt_common::rng::{StreamRng, UnitInterval, stream_rng};
use drt_common::shapes::{Disc, Parallelogram, Plane, Primitive, Sphere, Triangle};

const SEED: u64 = 0x5e1f;
const PRIMARY_RAYS: u64 = 300;
const SECONDARY_RAYS: u64 = 8;
const FIXED_EPSILON: f32 = 1e-4;
const DISTANCES: [f32; 10] = [1e-4, 1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4, 1e5];

fn uniform_direction(rng: &mut StreamRng) -> Vec3 {
    let z = 1.0 - 2.0 * rng.unit_f32();
    let phi = std::f32::consts::TAU * rng.unit_f32();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// A random unit direction in the hemisphere around `n`.
fn direction_around(rng: &mut StreamRng, n: Vec3) -> Vec3 {
    let d = uniform_direction(rng);
    if d.dot(n) < 0.0 { -d } else { d }
}

/// A random point 1 to 3 away from `p` on the side of `n`, as f32 computes it: far from the
/// origin, rounding `p + r·d` can carry a nearly tangent target across the tangent plane, and a
/// target on the wrong side is no test of the offset.
fn light_on_side(rng: &mut StreamRng, p: Vec3, n: Vec3) -> Vec3 {
    loop {
        let light = p + (1.0 + 2.0 * rng.unit_f32()) * direction_around(rng, n);
        if (light - p).dot(n) > 0.0 {
            return light;
        }
    }
}

/// The four shapes, around `centre`.
fn shapes(centre: Vec3) -> [Primitive; 4] {
    let c = |x: f32, y: f32, z: f32| centre + Vec3::new(x, y, z);
    [
        Sphere::new(c(0.0, 0.0, 0.0), 0.7).expect("sphere").into(),
        Triangle::new(c(-0.6, -0.5, 0.1), c(0.7, -0.4, -0.2), c(0.1, 0.8, 0.3))
            .expect("triangle")
            .into(),
        Parallelogram::new(c(-0.5, -0.5, 0.2), c(0.6, -0.3, -0.1), c(-0.4, 0.7, 0.1))
            .expect("parallelogram")
            .into(),
        Disc::new(c(0.0, 0.0, 0.0), Vec3::new(0.3, -0.5, 0.8), 0.6)
            .expect("disc")
            .into(),
    ]
}

/// Self-intersections of secondary rays (Wächter–Binder, fixed epsilon) from hits on the shapes
/// around `centre`.
fn self_intersections(centre: Vec3, scene: u64) -> (usize, usize, usize) {
    let (mut robust, mut fixed, mut rays) = (0, 0, 0);
    for (k, shape) in shapes(centre).iter().enumerate() {
        let mut rng = stream_rng(SEED, &[scene, k as u64]);
        for _ in 0..PRIMARY_RAYS {
            let origin = centre + 3.0 * uniform_direction(&mut rng);
            let target = centre + 0.5 * (Vec3::new(rng.unit_f32(), rng.unit_f32(), 0.5) - 0.5);
            let primary = Ray::new(origin, target - origin);
            let Some(hit) = shape.intersect_hit(&primary) else {
                continue;
            };
            let side = hit.oriented_towards(-primary.direction).geometric_normal;
            for _ in 0..SECONDARY_RAYS {
                let direction = direction_around(&mut rng, side);
                let light = light_on_side(&mut rng, hit.point, side);
                let rays_from_hit = [spawn_ray(&hit, direction), spawn_ray_to(&hit, light)];
                let fixed_origin = hit.point + FIXED_EPSILON * side;
                let fixed_rays = [
                    Ray::new(fixed_origin, direction),
                    Ray::new(fixed_origin, light - fixed_origin).with_t_max(1.0),
                ];
                robust += rays_from_hit
                    .iter()
                    .filter(|r| shape.intersect(r).is_some())
                    .count();
                fixed += fixed_rays
                    .iter()
                    .filter(|r| shape.intersect(r).is_some())
                    .count();
                rays += 2;
            }
        }
    }
    (robust, fixed, rays)
}

#[test]
fn wachter_binder_offsets_never_self_intersect_where_a_fixed_epsilon_does() {
    let axis = Vec3::new(1.0, -0.6, 0.8).normalize();
    eprintln!("distance  rays  self-hits(Wächter–Binder)  self-hits(ε = 1e-4)");
    let mut fixed_far = 0;
    for (i, &distance) in DISTANCES.iter().enumerate() {
        let (robust, fixed, rays) = self_intersections(distance * axis, i as u64);
        eprintln!("{distance:8.0e}  {rays}  {robust}  {fixed}");
        assert!(
            rays > 2_000,
            "too few primary hits at {distance}: {rays} secondary rays"
        );
        assert_eq!(
            robust, 0,
            "{robust} self-intersections at distance {distance}"
        );
        if distance >= 1e4 {
            fixed_far += fixed;
        }
    }
    // The test must be able to tell the two apart: ε = 1e-4 is below the float spacing far away.
    assert!(
        fixed_far > 0,
        "the fixed epsilon never self-intersected far from the origin"
    );
}

/// Whether a shape's answer is free of NaN and infinity.
fn finite(hit: Option<Hit>) -> bool {
    hit.is_none_or(|h| {
        h.t.is_finite()
            && h.point.is_finite()
            && h.geometric_normal.is_finite()
            && h.shading_normal.is_finite()
            && h.uv.is_finite()
    })
}

#[test]
fn grazing_parallel_and_inside_rays_give_no_nan() {
    let plane = Plane::new(Vec3::ZERO, Vec3::Z).expect("plane");
    let primitives = shapes(Vec3::ZERO);
    let all_finite = |ray: &Ray| {
        primitives.iter().all(|p| finite(p.intersect_hit(ray)))
            && finite(plane.intersect(ray).map(|c| plane.hit(ray, c)))
    };
    let mut rng = stream_rng(SEED, &[99]);
    let tilts = [0.0, f32::MIN_POSITIVE, 1e-30, 1e-20, 1e-7, 1e-3];
    let mut checked = 0;
    for _ in 0..2_000 {
        let origin = 0.8 * (Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32()) - 0.5);
        let along = uniform_direction(&mut rng);
        for tilt in tilts {
            for normal in [
                Vec3::Z,
                Vec3::new(0.3, -0.5, 0.8).normalize(),
                along.any_orthonormal_vector(),
            ] {
                let tangent = (along - normal * along.dot(normal)).normalize_or(Vec3::X);
                for scale in [1e-20, 1.0, 1e20] {
                    let ray = Ray::new(origin, scale * (tangent + tilt * normal));
                    assert!(all_finite(&ray), "{ray:?}");
                    checked += 1;
                }
            }
        }
    }
    assert_eq!(checked, 2_000 * 6 * 3 * 3);
}

#[test]
fn every_ray_from_inside_a_sphere_hits_it_once_from_behind() {
    let sphere = Sphere::new(Vec3::new(1e3, 0.0, 0.0), 2.0).expect("sphere");
    let mut rng = stream_rng(SEED, &[7]);
    for _ in 0..10_000 {
        let origin = sphere.centre() + 1.9 * rng.unit_f32() * uniform_direction(&mut rng);
        let ray = Ray::new(origin, uniform_direction(&mut rng));
        let crossing = sphere
            .intersect(&ray)
            .expect("a ray from inside always leaves");
        let hit = sphere.hit(&ray, crossing);
        assert!(finite(Some(hit)) && !hit.faces(&ray), "{ray:?} → {hit:?}");
        // The ray leaves through the far side: beyond it, it meets the sphere no more.
        assert!(
            sphere.intersect(&spawn_ray(&hit, ray.direction)).is_none(),
            "{ray:?}"
        );
    }
}

/// Shadow rays between points of a sphere's inside, among them grazing ones (the two points
/// close together), and from points above a parallelogram to points on it at grazing angles:
/// how many the target's own surface occludes, with the target on it and with the target
/// offset off it.
fn grazing_shadow_rays_occluded(centre: Vec3) -> (usize, usize) {
    let sphere = Sphere::new(centre, 2.0).expect("sphere");
    let (e1, e2) = (Vec3::new(1.0, 0.3, 0.0), Vec3::new(0.0, 0.7, 1.0));
    let square = Parallelogram::new(centre, centre + e1, centre + e2).expect("square");
    let normal = e1.cross(e2).normalize();
    let (tangent, bitangent) = normal.any_orthonormal_pair();
    let mut rng = stream_rng(SEED, &[8, centre.x.to_bits().into()]);
    let (mut on, mut off) = (0, 0);
    let mut count = |occluded: [bool; 2]| {
        on += usize::from(occluded[0]);
        off += usize::from(occluded[1]);
    };
    for _ in 0..20_000 {
        // From the centre out to the sphere twice: the second point near the first.
        let d = uniform_direction(&mut rng);
        let near = (d + 0.02 * uniform_direction(&mut rng)).normalize();
        let from = Ray::new(centre, d);
        let hit = sphere.hit(&from, sphere.intersect(&from).expect("from inside"));
        let hit = hit.oriented_towards(-d);
        let to = Ray::new(centre, near);
        let target = sphere.hit(&to, sphere.intersect(&to).expect("from inside"));
        count([
            sphere
                .intersect(&spawn_ray_to(&hit, target.point))
                .is_some(),
            sphere
                .intersect(&spawn_ray_to_surface(
                    &hit,
                    target.point,
                    target.geometric_normal,
                ))
                .is_some(),
        ]);
        // A point of the tilted square seen from 1 to 3 away, 0.001° to 0.1° above its plane.
        let on_square = square.point_at(Vec2::new(rng.unit_f32(), rng.unit_f32()));
        let elevation = (0.001 + 0.099 * rng.unit_f32()).to_radians();
        let azimuth = std::f32::consts::TAU * rng.unit_f32();
        let along = azimuth.cos() * tangent + azimuth.sin() * bitangent;
        let away = elevation.cos() * along + elevation.sin() * normal;
        let origin = on_square + (1.0 + 2.0 * rng.unit_f32()) * away;
        let above = Hit {
            t: 1.0,
            point: origin,
            geometric_normal: -away,
            shading_normal: -away,
            uv: Default::default(),
            primitive: 0,
            material: 0,
        };
        count([
            square.intersect(&spawn_ray_to(&above, on_square)).is_some(),
            square
                .intersect(&spawn_ray_to_surface(&above, on_square, normal))
                .is_some(),
        ]);
    }
    (on, off)
}

#[test]
fn a_shadow_ray_ending_off_the_lights_surface_is_never_occluded_by_it() {
    let mut on = Vec::new();
    for distance in DISTANCES {
        let (target_on, target_off) = grazing_shadow_rays_occluded(Vec3::new(distance, 0.0, 0.0));
        assert_eq!(
            target_off, 0,
            "at {distance}: shadow rays to an offset target occluded by its own surface"
        );
        on.push(target_on);
    }
    // The margin of SHADOW_EPSILON alone does not do: grazing rays cross the target's surface
    // before it. (That the test can fail.)
    assert!(
        on.iter().sum::<usize>() > 0,
        "expected the un-offset targets' surfaces to occlude some grazing rays, got {on:?}"
    );
}

#[test]
fn offsets_near_zero_and_far_away_leave_the_surface_on_the_normals_side() {
    for p in [
        Vec3::ZERO,
        Vec3::splat(1e-30),
        Vec3::new(-1e5, 3e4, 0.01),
        Vec3::splat(-7.0),
    ] {
        for n in [Vec3::X, -Vec3::Y, Vec3::new(0.6, 0.0, -0.8)] {
            let o = offset_ray_origin(p, n);
            assert!((o - p).dot(n) > 0.0, "{p} along {n} → {o}");
        }
    }
}

#[test]
fn a_grazing_reflection_off_a_sphere_leaves_it() {
    // A reflection exactly in the tangent plane (d · n = 0 in f32) is still a reflected ray: it
    // starts on the near side, outside the sphere, and never meets it again. Started inside, it
    // would cut a chord through the surface it left.
    let sphere = Sphere::new(Vec3::ZERO, 2.0).expect("sphere");
    let primary = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
    let crossing = sphere.intersect(&primary).expect("a hit");
    let hit = sphere
        .hit(&primary, crossing)
        .oriented_towards(-primary.direction);
    assert_eq!(hit.geometric_normal, Vec3::Z);
    for direction in [Vec3::X, -Vec3::Y, Vec3::new(0.6, -0.8, 0.0)] {
        let ray = spawn_ray(&hit, direction);
        assert!(ray.origin.z > hit.point.z, "{ray:?}");
        assert!(sphere.intersect(&ray).is_none(), "{ray:?}");
    }
}
