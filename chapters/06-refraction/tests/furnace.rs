//! The white furnace: lossless glass in a uniform environment of radiance 1 sends back exactly
//! the light it receives, so every pixel is 1 in expectation, whatever the glass's shape.
//!
//! Each camera ray's radiance is estimated by the integrator directly, through a pinhole that
//! sees the object fill most of a 12 × 12 image. With the Fresnel-weighted choice every path
//! carries weight 1 to the environment: the image is 1 exactly. With the lecture's `ξ < ½` the
//! estimate is 1 in expectation: the image mean lies within 4 standard errors of 1 (two-sided,
//! about 6·10⁻⁵), and every pixel's mean within its own 4.5 standard errors (Šidák over the 144
//! pixels: about 1·10⁻³ in all). Its weights multiply to rare large values (1.92 per refraction),
//! so each pixel takes 2048 samples for its mean to be near normal. The ray tree is deterministic: 1 up to what its depth cap cuts
//! off, and a small cap cuts off measurably much.

use ch03_antialiasing::pinhole::Pinhole;
use ch06_refraction::choice::RayChoice;
use ch06_refraction::dielectric::{Dielectric, FresnelModel};
use ch06_refraction::integrator::{GlassIntegrator, Termination, Tracing};
use ch06_refraction::material::GlassMaterial;
use drt_common::accel::GeometryBuilder;
use drt_common::camera::{Camera, CameraSample};
use drt_common::geometry::Ray;
use drt_common::light::{Background, PointLight};
use drt_common::render::Integrator;
use drt_common::rng::{UnitInterval, stream_rng};
use drt_common::sampler::SampleStream;
use drt_common::shapes::{Parallelogram, Primitive, Sphere};
use drt_common::world::World;
use glam::{UVec2, Vec2, Vec3};

const SIZE: u32 = 12;

/// The glass objects of the tests, each with the index of every part.
enum Object {
    Sphere,
    Cube,
    BubbleInGlass,
    /// Two glass spheres touching at one point.
    Touching,
    /// A glass sphere inside another (each boundary is glass against vacuum: objects do not
    /// nest, but the furnace holds for any lossless boundaries).
    Nested,
}

impl Object {
    /// Its name in the tests' printed means.
    fn name(&self) -> &'static str {
        match self {
            Self::Sphere => "glass sphere",
            Self::Cube => "glass cube",
            Self::BubbleInGlass => "air bubble in glass",
            Self::Touching => "touching spheres",
            Self::Nested => "nested spheres",
        }
    }
}

/// The six faces of the cube `centre ± half`, each with its normal outward.
fn cube(centre: Vec3, half: f32) -> Vec<Parallelogram> {
    let mut faces = Vec::new();
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let n = Vec3::from_array(std::array::from_fn(|i| if i == axis { sign } else { 0.0 }));
            let (u, v) = (n.any_orthonormal_pair().0, n.any_orthonormal_pair().1);
            let (u, v) = if u.cross(v).dot(n) > 0.0 {
                (u, v)
            } else {
                (v, u)
            };
            let p0 = centre + half * (n - u - v);
            let face = Parallelogram::new(p0, p0 + 2.0 * half * u, p0 + 2.0 * half * v);
            faces.push(face.expect("a face"));
        }
    }
    faces
}

/// The white furnace around `object`: a world of glass in a background of radiance 1.
fn furnace(object: &Object, max_depth: u32) -> World<(GlassMaterial, PointLight)> {
    let glass = Dielectric::new(1.5, FresnelModel::Exact).expect("glass");
    let air_in_glass = Dielectric::new(1.0 / 1.5, FresnelModel::Exact).expect("air in glass");
    let mut builder = GeometryBuilder::new();
    match object {
        Object::Sphere => {
            builder.push(Sphere::new(Vec3::ZERO, 1.0).expect("sphere"), 0);
        }
        Object::Cube => {
            for face in cube(Vec3::ZERO, 0.8) {
                builder.push(Primitive::Parallelogram(face), 0);
            }
        }
        Object::BubbleInGlass => {
            builder.push(Sphere::new(Vec3::ZERO, 1.0).expect("sphere"), 0);
            builder.push(
                Sphere::new(Vec3::new(0.2, 0.1, 0.0), 0.5).expect("bubble"),
                1,
            );
        }
        Object::Touching => {
            builder.push(
                Sphere::new(Vec3::new(-0.5, 0.0, 0.0), 0.5).expect("left"),
                0,
            );
            builder.push(
                Sphere::new(Vec3::new(0.5, 0.0, 0.0), 0.5).expect("right"),
                0,
            );
        }
        Object::Nested => {
            builder.push(Sphere::new(Vec3::ZERO, 1.0).expect("outer"), 0);
            builder.push(
                Sphere::new(Vec3::new(0.1, -0.2, 0.0), 0.6).expect("inner"),
                0,
            );
        }
    }
    let materials = vec![
        GlassMaterial::from(glass),
        GlassMaterial::from(air_in_glass),
    ];
    let background = Background::constant(Vec3::ONE).expect("a background");
    World::new(
        builder.build(),
        materials,
        Vec::new(),
        background,
        max_depth,
    )
    .expect("a world")
}

/// Per pixel, the radiance of `spp` camera rays at random film points, each with its own stream.
fn render(integrator: &impl Integrator, spp: u32, seed: u64) -> Vec<Vec<f64>> {
    let camera = Pinhole::new(
        Vec3::new(0.3, 0.4, 4.0),
        Vec3::new(-0.3, -0.4, -4.0),
        Vec3::Y,
        34.0,
        UVec2::splat(SIZE),
    )
    .expect("a camera");
    let mut pixels = Vec::new();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let mut rng = stream_rng(seed, &[u64::from(x), u64::from(y)]);
            let values = (0..spp)
                .map(|_| {
                    let film = Vec2::new(x as f32 + rng.unit_f32(), y as f32 + rng.unit_f32());
                    let ray = camera.generate_ray(&CameraSample::at_film(film));
                    let radiance =
                        integrator.radiance(&ray, &mut SampleStream::independent(&mut rng));
                    assert!(
                        radiance.is_finite(),
                        "pixel ({x}, {y}): expected a finite radiance, got {radiance}"
                    );
                    f64::from(radiance.x)
                })
                .collect();
            pixels.push(values);
        }
    }
    pixels
}

/// The film position of `pixel`, one of the `pixels` of [`render`], for a failure message.
fn position(pixels: &[Vec<f64>], pixel: &[f64]) -> String {
    match pixels.iter().position(|p| p.as_ptr() == pixel.as_ptr()) {
        Some(i) => format!("({}, {})", i % SIZE as usize, i / SIZE as usize),
        None => "(unknown)".to_owned(),
    }
}

fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

fn standard_error(values: &[f64]) -> f64 {
    let m = mean(values);
    let n = values.len() as f64;
    (values.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0) / n).sqrt()
}

/// The objects of the statistical and depth tests.
const OBJECTS: [Object; 3] = [Object::Sphere, Object::Cube, Object::BubbleInGlass];

/// Those and the hard cases, for the exact furnace: more boundaries along a path make the
/// lecture's weights heavier-tailed (2048 samples no longer make its pixel means normal) and the
/// tree's paths longer than a small cap.
const ALL_OBJECTS: [Object; 5] = [
    Object::Sphere,
    Object::Cube,
    Object::BubbleInGlass,
    Object::Touching,
    Object::Nested,
];

#[test]
fn the_fresnel_weighted_choice_renders_the_furnace_exactly_white() {
    for object in &ALL_OBJECTS {
        let world = furnace(object, 1024);
        let integrator = GlassIntegrator::new(
            &world,
            Tracing::Choose(RayChoice::Fresnel),
            Termination::Roulette,
        );
        for pixel in render(&integrator, 16, 1) {
            assert!(
                pixel.iter().all(|v| (v - 1.0).abs() < 1e-6),
                "{}: expected every sample of a pixel 1 ± 1e-6, got {pixel:?}",
                object.name()
            );
        }
    }
}

#[test]
fn the_lectures_choice_renders_the_furnace_white_in_expectation() {
    for (seed, object) in (2..).zip(&OBJECTS) {
        let world = furnace(object, 1024);
        let integrator = GlassIntegrator::new(
            &world,
            Tracing::Choose(RayChoice::Half),
            Termination::Roulette,
        );
        let pixels = render(&integrator, 2048, seed);
        let all: Vec<f64> = pixels.iter().flatten().copied().collect();
        let (m, se) = (mean(&all), standard_error(&all));
        println!("{}: ξ < ½, image mean {m:.5} ± {se:.5}", object.name());
        assert!(
            se > 0.0,
            "{}: the image's standard error: expected above 0, the lecture's weights vary, got \
             {se}",
            object.name()
        );
        assert!(
            (m - 1.0).abs() < 4.0 * se,
            "{}: image mean: expected 1 within 4 standard errors (± {:.5}), got {m:.5} \
             (standard error {se:.5})",
            object.name(),
            4.0 * se
        );
        for pixel in &pixels {
            let (m, se) = (mean(pixel), standard_error(pixel));
            assert!(
                (m - 1.0).abs() <= 4.5 * se + 1e-9,
                "{}, pixel {}: pixel mean: expected 1 within 4.5 standard errors (± {:.5}), got \
                 {m:.5} (standard error {se:.5})",
                object.name(),
                position(&pixels, pixel),
                4.5 * se + 1e-9
            );
        }
    }
}

#[test]
fn the_ray_tree_is_white_to_its_depth_cap_and_a_small_cap_darkens_it() {
    for object in &OBJECTS {
        let world = furnace(object, 16);
        let deep = GlassIntegrator::new(&world, Tracing::Both, Termination::Depth);
        let deep = render(&deep, 4, 7);
        let deep_mean = mean(&deep.iter().flatten().copied().collect::<Vec<_>>());
        assert!(
            (deep_mean - 1.0).abs() < 2e-3,
            "{}: the ray tree's image mean to depth 16: expected 1 ± 2e-3, got {deep_mean}",
            object.name()
        );
        let world = furnace(object, 2);
        let shallow = GlassIntegrator::new(&world, Tracing::Both, Termination::Depth);
        let shallow = render(&shallow, 4, 7);
        let shallow_mean = mean(&shallow.iter().flatten().copied().collect::<Vec<_>>());
        println!(
            "{}: the ray tree, mean {deep_mean:.5} to depth 16, {shallow_mean:.5} to depth 2",
            object.name()
        );
        assert!(
            shallow_mean < deep_mean - 0.01,
            "{}: the ray tree's image mean to depth 2: expected below depth 16's \
             {deep_mean:.5} − 0.01, got {shallow_mean:.5}",
            object.name()
        );
    }
}

#[test]
fn a_small_depth_cap_biases_a_path_and_roulette_does_not() {
    // The Fresnel choice capped at 2 bounces loses every path that needs more; roulette keeps
    // them all (their throughput stays 1, so it never ends them).
    for object in &OBJECTS {
        let world = furnace(object, 2);
        let capped = GlassIntegrator::new(
            &world,
            Tracing::Choose(RayChoice::Fresnel),
            Termination::Depth,
        );
        let capped = render(&capped, 64, 8);
        let all: Vec<f64> = capped.iter().flatten().copied().collect();
        let (m, se) = (mean(&all), standard_error(&all));
        println!(
            "{}: Fresnel choice capped at 2, mean {m:.5} ± {se:.5}",
            object.name()
        );
        assert!(
            m < 1.0 - 6.0 * se && m < 0.99,
            "{}: the Fresnel choice capped at 2 bounces: expected an image mean below both 1 − 6 \
             standard errors ({:.5}) and 0.99, got {m:.5} (standard error {se:.5})",
            object.name(),
            1.0 - 6.0 * se
        );
    }
}

#[test]
fn rays_from_the_surface_and_grazing_rays_stay_white() {
    // A ray that starts on the sphere and heads in meets only the far side, and leaves there; a
    // ray tangent to it, or leaving from its surface outward, sees the environment. Each is 1.
    let world = furnace(&Object::Sphere, 1024);
    let integrator = GlassIntegrator::new(
        &world,
        Tracing::Choose(RayChoice::Fresnel),
        Termination::Roulette,
    );
    let rays = [
        Ray::new(Vec3::Z, -Vec3::Z),
        Ray::new(Vec3::new(0.6, 0.0, 0.8), Vec3::new(-0.3, 0.1, -1.0)),
        Ray::new(Vec3::Z, Vec3::Z),
        Ray::new(Vec3::new(1.0, 0.0, 5.0), -Vec3::Z),
        Ray::new(Vec3::new(1.0 - 1e-6, 0.0, 5.0), -Vec3::Z),
    ];
    let mut rng = stream_rng(9, &[0]);
    for ray in rays {
        for _ in 0..64 {
            let value = integrator.radiance(&ray, &mut SampleStream::independent(&mut rng));
            assert!(
                (value - Vec3::ONE).abs().max_element() < 1e-6,
                "{ray:?}: expected radiance 1 ± 1e-6 in every channel, got {value}"
            );
        }
    }
}

#[test]
fn the_cubes_faces_point_outward() {
    for face in cube(Vec3::ZERO, 0.8) {
        let ray = Ray::new(Vec3::ZERO, face.bounds().min + face.bounds().max);
        let hit = Primitive::Parallelogram(face)
            .intersect_hit(&ray)
            .expect("a face");
        assert!(
            hit.geometric_normal.dot(ray.direction) > 0.0,
            "a cube face seen from the centre: expected its normal outward (n·d above 0), got \
             n·d = {} at {hit:?}",
            hit.geometric_normal.dot(ray.direction)
        );
    }
}
