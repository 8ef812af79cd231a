//! The BVH finds what testing every primitive finds: on random scenes of spheres, triangles,
//! parallelograms, discs and planes, 10k random rays get the same primitive at the same `t`, and
//! the same answer to occlusion, for both of obvhs's layouts.

use drt_common::accel::{BvhLayout, Geometry, GeometryBuilder};
use drt_common::geometry::Ray;
use drt_common::glam::Vec3;
use drt_common::rng::{StreamRng, UnitInterval, stream_rng};
use drt_common::shapes::{Disc, Parallelogram, Plane, Sphere, Triangle};

const SEED: u64 = 0x0b1e;
const RAYS: u64 = 10_000;

fn point_in_cube(rng: &mut StreamRng, half: f32) -> Vec3 {
    half * (2.0 * Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32()) - 1.0)
}

/// `count` random shapes of every kind in a cube of half-size 10, and one floor plane.
fn random_scene(scene: u64, count: usize, layout: BvhLayout) -> Geometry {
    let mut rng = stream_rng(SEED, &[scene]);
    let mut builder = GeometryBuilder::new();
    builder.push_plane(
        Plane::new(Vec3::new(0.0, -10.0, 0.0), Vec3::Y).expect("plane"),
        0,
    );
    let mut material = 1;
    while builder.primitives_len() < count {
        let centre = point_in_cube(&mut rng, 10.0);
        let size = 0.05 + 0.5 * rng.unit_f32();
        let (a, b) = (point_in_cube(&mut rng, size), point_in_cube(&mut rng, size));
        let pushed = match builder.primitives_len() % 4 {
            0 => Sphere::new(centre, size).map(|s| builder.push(s, material)),
            1 => Triangle::new(centre, centre + a, centre + b).map(|s| builder.push(s, material)),
            2 => Parallelogram::new(centre, centre + a, centre + b)
                .map(|s| builder.push(s, material)),
            _ => Disc::new(centre, a, size).map(|s| builder.push(s, material)),
        };
        if pushed.is_ok() {
            material += 1;
        }
    }
    builder.build_with(layout)
}

/// A ray from a random point in the cube of half-size 12 toward another.
fn random_ray(rng: &mut StreamRng) -> Ray {
    let origin = point_in_cube(rng, 12.0);
    Ray::new(origin, point_in_cube(rng, 12.0) - origin)
}

#[test]
fn closest_hits_agree_with_brute_force() {
    for layout in [BvhLayout::Cwbvh, BvhLayout::Bvh2] {
        for (scene, count) in [(0, 1), (1, 7), (2, 2_000)] {
            let geometry = random_scene(scene, count, layout);
            let mut rng = stream_rng(SEED, &[scene, 1]);
            let mut hits = 0;
            for i in 0..RAYS {
                let ray = random_ray(&mut rng);
                let bvh = geometry.intersect(&ray);
                let brute = geometry.intersect_brute_force(&ray);
                let key = |h: Option<drt_common::geometry::Hit>| h.map(|h| (h.primitive, h.t));
                assert_eq!(
                    key(bvh),
                    key(brute),
                    "{layout:?}, scene {scene}, ray {i}: {ray:?}"
                );
                hits += usize::from(bvh.is_some());
            }
            // The comparison means something only if many rays hit and some miss.
            assert!(
                hits > 100 && hits < RAYS as usize,
                "{layout:?} scene {scene}: {hits} hits"
            );
        }
    }
}

#[test]
fn occlusion_agrees_with_brute_force_on_bounded_rays() {
    for layout in [BvhLayout::Cwbvh, BvhLayout::Bvh2] {
        let geometry = random_scene(3, 2_000, layout);
        let mut rng = stream_rng(SEED, &[3, 1]);
        let mut occluded = 0;
        for i in 0..RAYS {
            let ray = random_ray(&mut rng).with_t_max(rng.unit_f32());
            let bvh = geometry.occluded(&ray);
            assert_eq!(
                bvh,
                geometry.occluded_brute_force(&ray),
                "{layout:?}, ray {i}: {ray:?}"
            );
            occluded += usize::from(bvh);
        }
        assert!(
            occluded > 100 && occluded < RAYS as usize,
            "{layout:?}: {occluded} occluded"
        );
    }
}

/// Axis-parallel rays on a grid that includes the faces' edges, through a stack of axis-aligned
/// unit squares: the case where a ray runs along the faces of the primitives' boxes.
#[test]
fn axis_parallel_rays_along_box_faces_agree_with_brute_force() {
    for layout in [BvhLayout::Cwbvh, BvhLayout::Bvh2] {
        let mut builder = GeometryBuilder::new();
        for i in 0..4 {
            for j in 0..4 {
                let corner = Vec3::new(i as f32, j as f32, (i + j) as f32 * 0.5);
                let square = Parallelogram::new(corner, corner + Vec3::X, corner + Vec3::Y);
                builder.push(square.expect("square"), 0);
                let wall = Parallelogram::new(corner, corner + Vec3::Z, corner + Vec3::Y);
                builder.push(wall.expect("wall"), 0);
            }
        }
        let geometry = builder.build_with(layout);
        let mut hits = 0;
        for step in 0..=64 {
            for nudge in [-1e-7, 0.0, 1e-7] {
                let x = step as f32 / 16.0 + nudge;
                for (origin, direction) in [
                    (Vec3::new(x, 1.5, 20.0), -Vec3::Z),
                    (Vec3::new(x, x, -20.0), Vec3::Z),
                    (Vec3::new(-20.0, x, 1.25), Vec3::X),
                    (Vec3::new(20.0, 2.5, x), -Vec3::X),
                ] {
                    let ray = Ray::new(origin, direction);
                    let bvh = geometry.intersect(&ray);
                    let brute = geometry.intersect_brute_force(&ray);
                    assert_eq!(bvh.map(|h| h.t), brute.map(|h| h.t), "{ray:?}");
                    // A ray along a shared edge meets both faces at the same t: either will do.
                    if let Some(hit) = bvh {
                        let same = &geometry.primitives()[hit.primitive as usize];
                        assert_eq!(same.intersect(&ray).map(|c| c.t), Some(hit.t), "{ray:?}");
                    }
                    hits += usize::from(bvh.is_some());
                }
            }
        }
        assert!(hits > 300, "{layout:?}: {hits} hits");
    }
}
