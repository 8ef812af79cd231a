//! The penumbra of a known occluder: a long strip light of width `w` at height `H` over a floor,
//! and the straight edge of an opaque plate at height `h` below it. A floor point at `x` sees the
//! light's points `x_l ≥ −x·(H − h)/h` past the edge, so the penumbra spans
//! `|x| ≤ (w/2)·h/(H − h)`: its width is `w·h/(H − h)`, the umbra lies on one side of it and full
//! light on the other. With the light's points uniform by area, the fraction of shadow rays that
//! get through at `x` is the fraction of its width in view.

use ch08_area_lights::area_light::{AreaLight, SphereSampling};
use ch08_area_lights::area_shape::AreaShape;
use drt_common::accel::{Geometry, GeometryBuilder};
use drt_common::geometry::Hit;
use drt_common::light::Light;
use drt_common::rng::stream_rng;
use drt_common::sampler::SampleStream;
use drt_common::shapes::Parallelogram;
use glam::{Vec2, Vec3};

/// The light's width, its height, and the plate's height.
const W: f32 = 0.5;
const H: f32 = 2.0;
const PLATE: f32 = 1.0;
/// Shadow rays per floor point.
const N: u32 = 4000;

/// The strip light along z, facing down.
fn strip() -> AreaLight {
    let shape = Parallelogram::new(
        Vec3::new(-W / 2.0, H, -2.0),
        Vec3::new(W / 2.0, H, -2.0),
        Vec3::new(-W / 2.0, H, 2.0),
    )
    .expect("a strip");
    AreaLight::new(
        AreaShape::Parallelogram(shape),
        Vec3::ONE,
        false,
        1,
        SphereSampling::default(),
    )
    .expect("a light")
}

/// The plate covering `x < 0` at the plate's height, far wider than the light's reach.
fn plate() -> Geometry {
    let mut builder = GeometryBuilder::new();
    let shape = Parallelogram::new(
        Vec3::new(-20.0, PLATE, -20.0),
        Vec3::new(0.0, PLATE, -20.0),
        Vec3::new(-20.0, PLATE, 20.0),
    )
    .expect("a plate");
    builder.push(shape, 0);
    builder.build()
}

fn floor_hit(x: f32) -> Hit {
    Hit {
        t: 1.0,
        point: Vec3::new(x, 0.0, 0.0),
        geometric_normal: Vec3::Y,
        shading_normal: Vec3::Y,
        uv: Vec2::ZERO,
        primitive: 0,
        material: 0,
    }
}

/// How many of `N` shadow rays from the floor at `x` reach the light past the plate.
fn unblocked(x: f32, seed: u64) -> u32 {
    let (light, geometry, hit) = (strip(), plate(), floor_hit(x));
    let mut rng = stream_rng(seed, &[u64::from(x.to_bits())]);
    let mut samples = SampleStream::independent(&mut rng);
    let mut through = 0;
    for _ in 0..N {
        let sample = light
            .sample_incident(hit.point, &mut samples)
            .expect("the light faces the floor");
        if !geometry.occluded(&sample.shadow_ray(&hit)) {
            through += 1;
        }
    }
    through
}

/// Half the penumbra's width on the floor.
fn half_width() -> f32 {
    (W / 2.0) * PLATE / (H - PLATE)
}

#[test]
fn the_umbra_gets_no_light_and_the_far_side_all_of_it() {
    // 1 % of the penumbra's half-width outside it on each side: every ray is blocked, or none.
    let margin = 0.01 * half_width();
    assert_eq!(
        unblocked(-half_width() - margin, 1),
        0,
        "shadow rays through of {N}, in the umbra"
    );
    assert_eq!(
        unblocked(half_width() + margin, 2),
        N,
        "shadow rays through of {N}, in full light"
    );
}

#[test]
fn inside_the_penumbra_the_light_in_view_grows_linearly_with_x() {
    // The fraction in view at x is (w/2 + x·(H − h)/h)/w; the count of rays through is binomial,
    // and each of the 9 points must lie within a 4.4σ bound (Šidák over 9 at 1e-4 overall).
    let points = 9;
    for k in 1..=points {
        let x = -half_width() + 2.0 * half_width() * k as f32 / (points + 1) as f32;
        let p = f64::from((W / 2.0 + x * (H - PLATE) / PLATE) / W);
        let through = f64::from(unblocked(x, 3));
        let n = f64::from(N);
        let sigma = (n * p * (1.0 - p)).sqrt();
        assert!(
            (through - n * p).abs() <= 4.4 * sigma,
            "x = {x}: expected {:.1} of {n} rays through within 4.4 standard deviations \
             (± {:.1}), got {through}",
            n * p,
            4.4 * sigma
        );
    }
}
