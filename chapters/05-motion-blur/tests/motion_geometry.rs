//! The moving shapes and their indexes: where a shape is at every time, that its swept box holds
//! it, that both trees agree with brute force, and that a ray leaving a moving surface at its
//! own time does not hit it again.

use std::sync::Arc;

use ch05_motion_blur::geometry::SweptGeometry;
use ch05_motion_blur::moving::MovingPrimitive;
use ch05_motion_blur::shutter::{Shutter, ShutterError};
use drt_common::accel::{BvhLayout, Geometry, GeometryBuilder, RayQueries};
use drt_common::geometry::{Ray, spawn_ray};
use drt_common::rng::{StreamRng, UnitInterval, stream_rng};
use drt_common::shapes::{BoundedShape, Disc, Parallelogram, Plane, Primitive, Sphere, Triangle};
use glam::Vec3;

fn shutter() -> Shutter {
    Shutter::new(0.5, 2.5).expect("a shutter")
}

#[test]
fn the_time_of_a_ray_spans_the_shutter_linearly() {
    let s = shutter();
    assert_eq!(s.time(0.0), 0.5, "the time at u = 0 of [0.5, 2.5]");
    assert_eq!(s.time(0.25), 1.0, "the time at u = 0.25 of [0.5, 2.5]");
    assert_eq!(s.time(0.5), 1.5, "the time at u = 0.5 of [0.5, 2.5]");
    let last = s.time(drt_common::rng::ONE_MINUS_EPSILON);
    assert!(
        last <= 2.5 && last > 2.5 - 1e-6,
        "the time at u = 1 − 2⁻²⁴ of [0.5, 2.5]: expected in (2.5 − 1e-6, 2.5], got {last}"
    );
    assert!(
        s.is_open(),
        "a shutter over [0.5, 2.5]: expected it open, got not open"
    );
    let instant = Shutter::instant(3.0).expect("an instant");
    assert!(
        !instant.is_open(),
        "an instant shutter at 3: expected not open, got open"
    );
    assert_eq!(
        instant.time(0.7),
        3.0,
        "the time at u = 0.7 of an instant shutter at 3"
    );
}

#[test]
fn a_time_outside_the_shutter_is_its_nearer_end() {
    let s = shutter();
    assert_eq!(s.fraction(0.5), 0.0, "the fraction of [0.5, 2.5] at 0.5");
    assert_eq!(s.fraction(1.0), 0.25, "the fraction of [0.5, 2.5] at 1");
    assert_eq!(s.fraction(2.5), 1.0, "the fraction of [0.5, 2.5] at 2.5");
    assert_eq!(
        s.fraction(-100.0),
        0.0,
        "the fraction of [0.5, 2.5] at -100"
    );
    assert_eq!(s.fraction(100.0), 1.0, "the fraction of [0.5, 2.5] at 100");
    assert_eq!(
        Shutter::instant(1.0).expect("instant").fraction(1.0),
        0.0,
        "the fraction of an instant shutter at 1, at 1"
    );
    assert_eq!(
        Shutter::instant(1.0).expect("instant").fraction(5.0),
        0.0,
        "the fraction of an instant shutter at 1, at 5"
    );
}

#[test]
fn bad_shutters_are_refused() {
    assert!(
        matches!(Shutter::new(1.0, 0.5), Err(ShutterError::Reversed { .. })),
        "opening at 1, closing at 0.5: expected a reversed shutter error, got {:?}",
        Shutter::new(1.0, 0.5)
    );
    for (open, close) in [
        (f32::NAN, 1.0),
        (0.0, f32::NAN),
        (0.0, f32::INFINITY),
        (-2e6, 0.0),
    ] {
        assert!(
            matches!(Shutter::new(open, close), Err(ShutterError::Time(_))),
            "opening at {open}, closing at {close}: expected a time error, got {:?}",
            Shutter::new(open, close)
        );
    }
}

fn unit_sphere_at(centre: Vec3) -> Primitive {
    Primitive::Sphere(Sphere::new(centre, 1.0).expect("sphere"))
}

#[test]
fn a_moving_shape_is_at_its_keyframes_at_the_shutters_ends_and_beyond() {
    let start = unit_sphere_at(Vec3::new(-0.0, 1.0, 2.0));
    let moving = MovingPrimitive::new(start, Vec3::new(4.0, 0.0, 0.0), shutter());
    // At t0 the keyframe itself, bit for bit (its −0 stays −0).
    assert_eq!(
        format!("{:?}", moving.at(0.5)),
        format!("{start:?}"),
        "the shape at the opening (left) against its keyframe (right)"
    );
    assert_eq!(
        moving.at(-7.0),
        start,
        "the shape before the opening (left) against its keyframe (right)"
    );
    let end = start.translated(Vec3::new(4.0, 0.0, 0.0));
    assert_eq!(
        moving.at(2.5),
        end,
        "the shape at the closing (left) against its end (right)"
    );
    assert_eq!(
        moving.at(9.0),
        end,
        "the shape after the closing (left) against its end (right)"
    );
    assert_eq!(
        moving.at(1.5),
        start.translated(Vec3::new(2.0, 0.0, 0.0)),
        "the shape half-way through the shutter (left) against half-way along its motion (right)"
    );
}

/// A mix of moving shapes: spheres, triangles, parallelograms and discs, some moving far.
fn moving_shapes(rng: &mut StreamRng, count: usize) -> Vec<(MovingPrimitive, u32)> {
    let mut point = |scale: f32| {
        Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32()) * 2.0 * scale - scale
    };
    (0..count)
        .map(|i| {
            let centre = point(4.0);
            let (a, b) = (point(0.5), point(0.5));
            let shape: Primitive = match i % 4 {
                0 => Sphere::new(centre, 0.3).expect("sphere").into(),
                1 => Triangle::new(centre, centre + a, centre + b)
                    .expect("triangle")
                    .into(),
                2 => Parallelogram::new(centre, centre + a, centre + b)
                    .expect("quad")
                    .into(),
                _ => Disc::new(centre, a, 0.4).expect("disc").into(),
            };
            let motion = point(if i % 3 == 0 { 6.0 } else { 0.5 });
            (MovingPrimitive::new(shape, motion, shutter()), i as u32 % 3)
        })
        .collect()
}

#[test]
fn a_moving_shapes_swept_box_holds_it_at_every_time() {
    let mut rng = stream_rng(11, &[0]);
    for (moving, _) in moving_shapes(&mut rng, 64) {
        let swept = moving.bounds();
        for k in 0..=200 {
            let time = shutter().time(k as f32 / 200.0);
            let at = moving.at(time).bounds();
            assert!(
                swept.contains(at.min) && swept.contains(at.max),
                "time {time}: expected the swept box {swept:?} to hold the shape's box {at:?}, \
                 of {moving:?}"
            );
        }
    }
}

/// Static shapes for the moving ones to pass through: a plane, a sphere and a triangle.
fn fixed() -> Arc<Geometry> {
    let mut builder = GeometryBuilder::new();
    builder.push_plane(
        Plane::new(Vec3::new(0.0, -5.0, 0.0), Vec3::Y).expect("plane"),
        0,
    );
    builder.push(Sphere::new(Vec3::ZERO, 1.5).expect("sphere"), 1);
    let triangle = Triangle::new(
        Vec3::new(-3.0, -3.0, 1.0),
        Vec3::new(3.0, -3.0, 1.0),
        Vec3::Y,
    );
    builder.push(triangle.expect("triangle"), 2);
    Arc::new(builder.build())
}

fn random_rays(rng: &mut StreamRng, count: usize) -> Vec<Ray> {
    (0..count)
        .map(|_| {
            let mut point =
                || Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32()) * 12.0 - 6.0;
            let (origin, target) = (point() * 1.5, point());
            let time = shutter().time(rng.unit_f32());
            Ray::new(origin, target - origin).with_time(time)
        })
        .collect()
}

#[test]
fn the_swept_tree_agrees_with_brute_force_on_random_rays_at_random_times() {
    let mut rng = stream_rng(12, &[0]);
    let shapes = moving_shapes(&mut rng, 400);
    let rays = random_rays(&mut rng, 4000);
    for layout in [BvhLayout::Cwbvh, BvhLayout::Bvh2] {
        let geometry = SweptGeometry::new(fixed(), shapes.clone(), layout);
        let mut hits = [0, 0];
        for ray in &rays {
            let (tree, brute) = (geometry.intersect(ray), geometry.intersect_brute_force(ray));
            assert_eq!(
                tree, brute,
                "{layout:?}: the tree's hit (left) against brute force's (right) for {ray:?}"
            );
            assert_eq!(
                geometry.occluded(ray),
                brute.is_some(),
                "{layout:?}: occluded (left) against brute force's hit (right) for {ray:?}"
            );
            if let Some(hit) = tree {
                hits[usize::from(hit.primitive >= 3)] += 1;
            }
        }
        // Both kinds are met often enough for the agreement to mean something.
        assert!(
            hits[0] > 400 && hits[1] > 400,
            "{layout:?}: hits on [static, moving] shapes: expected more than 400 each, got {hits:?}"
        );
    }
}

#[test]
fn a_frames_tree_finds_what_the_swept_tree_finds_at_the_frames_instant() {
    let mut rng = stream_rng(13, &[0]);
    let geometry = SweptGeometry::new(fixed(), moving_shapes(&mut rng, 400), BvhLayout::default());
    for time in [0.5, 1.1, 2.5] {
        let frame = geometry.frame_at(time, BvhLayout::default());
        for ray in random_rays(&mut rng, 1000) {
            let ray = ray.with_time(time);
            assert_eq!(
                frame.intersect(&ray),
                geometry.intersect(&ray),
                "time {time}: the frame's hit (left) against the swept tree's (right) for {ray:?}"
            );
            // The frame's shapes are frozen: the ray's own time no longer matters to them.
            assert_eq!(
                frame.intersect(&ray.with_time(0.0)),
                frame.intersect(&ray),
                "time {time}: the frame's hit for the ray at time 0 (left) and at {time} (right), \
                 {ray:?}"
            );
        }
    }
}

#[test]
fn ids_and_materials_continue_the_static_ones() {
    let sphere = unit_sphere_at(Vec3::new(0.0, 0.0, -10.0));
    let moving = vec![(MovingPrimitive::new(sphere, Vec3::X, shutter()), 7)];
    let geometry = SweptGeometry::new(fixed(), moving, BvhLayout::default());
    assert_eq!(
        geometry.material_bound(),
        8,
        "the material bound with a moving shape of material 7"
    );
    let hit = geometry.intersect(&Ray::new(Vec3::new(0.5, 0.0, -20.0), Vec3::Z).with_time(2.5));
    assert_eq!(
        hit.map(|h| (h.primitive, h.material)),
        Some((3, 7)),
        "(primitive, material) of the moving sphere's hit after the 3 static shapes"
    );
    let untraceable = Ray::new(Vec3::NAN, Vec3::Z);
    assert!(
        geometry.intersect(&untraceable).is_none() && !geometry.occluded(&untraceable),
        "a ray from a NaN origin: expected no hit and no occlusion, got {:?} and occluded = {}",
        geometry.intersect(&untraceable),
        geometry.occluded(&untraceable)
    );
}

#[test]
fn rays_leaving_a_moving_surface_at_their_own_time_never_hit_it_again() {
    // Near the origin and 1e4 away, moving slowly and by 1e3: every ray that hits a moving shape
    // is sent on from the hit at the same time, in the surface's outward and inward hemispheres;
    // none may hit the same primitive at t ≈ 0 (a sphere's far side is a real hit, farther on).
    let mut rng = stream_rng(14, &[0]);
    let mut checked = 0;
    for (offset, motion_scale) in [(Vec3::ZERO, 1.0), (Vec3::splat(1e4), 1e3)] {
        let shapes: Vec<_> = moving_shapes(&mut rng, 200)
            .into_iter()
            .map(|(m, material)| {
                let start = m.start().translated(offset);
                (
                    MovingPrimitive::new(start, m.motion() * motion_scale, shutter()),
                    material,
                )
            })
            .collect();
        let empty = Arc::new(GeometryBuilder::new().build());
        let geometry = SweptGeometry::new(empty, shapes, BvhLayout::default());
        for ray in random_rays(&mut rng, 20_000) {
            let ray =
                Ray::new(ray.origin * motion_scale + offset, ray.direction).with_time(ray.time);
            let Some(hit) = geometry.intersect(&ray) else {
                continue;
            };
            for side in [1.0, -1.0] {
                let n = side * hit.geometric_normal;
                let direction = (n + 0.7 * ray.direction.normalize().cross(n)).normalize();
                let next = spawn_ray(&hit, direction).with_time(ray.time);
                if let Some(again) = geometry.intersect(&next) {
                    let scale = hit.point.abs().max_element().max(1.0);
                    assert!(
                        again.primitive != hit.primitive
                            || again.t * direction.length() > 1e-4 * scale,
                        "self-hit: a ray leaving primitive {} meets it again at distance {:.2e}: \
                         expected another primitive or a distance above {:.2e}, from {hit:?}",
                        hit.primitive,
                        again.t * direction.length(),
                        1e-4 * scale
                    );
                }
                checked += 1;
            }
        }
    }
    assert!(
        checked > 8000,
        "rays spawned: expected more than 8000, got {checked}"
    );
}

#[test]
fn a_shape_moving_through_another_is_seen_only_while_it_sticks_out_in_front() {
    // A sphere of radius 1 centred at z = 2.5 moves along x from −6 at t0 to 6 at t1, through a
    // static sphere of radius 2 at the origin. A ray down the z axis meets the static sphere's
    // near side at z = 2 (t = 8), unless the moving one covers the axis: then its surface at
    // z = 2.5 + √(1 − x²), in front.
    let mut builder = GeometryBuilder::new();
    builder.push(Sphere::new(Vec3::ZERO, 2.0).expect("sphere"), 0);
    let fixed = Arc::new(builder.build());
    let start = unit_sphere_at(Vec3::new(-6.0, 0.0, 2.5));
    let moving = vec![(
        MovingPrimitive::new(start, Vec3::new(12.0, 0.0, 0.0), shutter()),
        1,
    )];
    let geometry = SweptGeometry::new(fixed, moving, BvhLayout::default());
    let ray = Ray::new(Vec3::new(0.0, 0.0, 10.0), -Vec3::Z);
    for (fraction, material, t) in [(0.0, 0, 8.0), (0.45, 1, 6.7), (0.5, 1, 6.5), (0.6, 0, 8.0)] {
        let hit = geometry.intersect(&ray.with_time(shutter().time(fraction)));
        let hit = hit.expect("a hit");
        assert_eq!(
            hit.material, material,
            "shutter fraction {fraction}: the material of the hit"
        );
        assert!(
            (hit.t - t).abs() < 1e-4,
            "shutter fraction {fraction}: expected a hit at t = {t} ± 1e-4, got {}",
            hit.t
        );
        assert_eq!(
            Some(hit),
            geometry.intersect_brute_force(&ray.with_time(shutter().time(fraction))),
            "shutter fraction {fraction}: the tree's hit (left) against brute force's (right)"
        );
    }
}
