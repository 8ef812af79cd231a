//! The Whitted integrator against closed forms: the inverse-square law on a Lambertian plane,
//! exact hard shadows, mirrors that pass on an emitter's radiance times their reflectance,
//! closed boxes of emitters, the depth limit, robustness far from the origin and at grazing
//! angles, lights that a shading normal and the geometric normal disagree about, light samples
//! weighted by their density, and constructors that refuse bad colours.
//!
//! Every expected value is exact up to f32 rounding; the tolerances say how much rounding the
//! computation can accumulate, not how far the tests were loosened.

use std::f32::consts::FRAC_1_PI;

use drt_common::accel::{Geometry, GeometryBuilder};
use drt_common::geometry::{Hit, Ray};
use drt_common::glam::{Vec3, Vec3Swizzles};
use drt_common::integrator::Whitted;
use drt_common::light::{Background, Light, LightSample, PointLight};
use drt_common::material::{
    Emissive, Lambertian, Material, Mirror, Scatter, WhittedMaterial, reflect,
};
use drt_common::render::Integrator;
use drt_common::rng::{StreamRng, UnitInterval, stream_rng};
use drt_common::sampler::SampleStream;
use drt_common::shapes::{Disc, Parallelogram, Plane, Sphere, Triangle};
use drt_common::world::World;

const SEED: u64 = 0x3417;
const RAYS: u64 = 2000;
/// About a hundred f32 ulps of relative error: what the dozen operations between a ray and its
/// radiance (intersection, re-projection, normalisation, `cos θ / r²`) may accumulate.
const F32_TOLERANCE: f32 = 1e-5;

const ALBEDO: Vec3 = Vec3::new(0.8, 0.5, 0.2);
const INTENSITY: Vec3 = Vec3::new(10.0, 20.0, 5.0);
const LIGHT_HEIGHT: f32 = 2.0;

fn lambertian(albedo: Vec3) -> WhittedMaterial {
    Lambertian::new(albedo).expect("a valid albedo").into()
}

fn emissive(radiance: Vec3) -> WhittedMaterial {
    Emissive::new(radiance).expect("a valid radiance").into()
}

fn mirror(reflectance: Vec3) -> WhittedMaterial {
    Mirror::new(reflectance)
        .expect("a valid reflectance")
        .into()
}

fn point_light(position: Vec3) -> PointLight {
    PointLight::new(position, INTENSITY).expect("a valid light")
}

fn plane(point: Vec3, normal: Vec3) -> Plane {
    Plane::new(point, normal).expect("a valid plane")
}

fn whitted<M: Material + Clone + std::fmt::Debug + 'static>(
    geometry: Geometry,
    materials: Vec<M>,
    lights: Vec<PointLight>,
    max_depth: u32,
) -> World<(M, PointLight)> {
    World::new(geometry, materials, lights, Background::BLACK, max_depth)
        .expect("every material index has a material")
}

/// A uniformly random unit vector.
fn uniform_direction(rng: &mut StreamRng) -> Vec3 {
    let z = 1.0 - 2.0 * rng.unit_f32();
    let phi = std::f32::consts::TAU * rng.unit_f32();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// A ray from a random point on the side `normal` points to toward `target` on a plane; its
/// direction is left unnormalised, as a camera may give it.
fn ray_from_above(target: Vec3, normal: Vec3, rng: &mut StreamRng) -> Ray {
    let mut up = uniform_direction(rng);
    if up.dot(normal) < 0.0 {
        up = -up;
    }
    if up.dot(normal) < 0.1 {
        up = (up + normal).normalize();
    }
    Ray::new(target + (1.0 + 3.0 * rng.unit_f32()) * up, -up)
}

/// `ρ/π · I·cos θ / r²`: the radiance of a Lambertian plane of normal `normal` at `target`,
/// lit by a point light at `light`.
fn inverse_square(target: Vec3, normal: Vec3, light: Vec3) -> Vec3 {
    let to_light = light - target;
    let r2 = to_light.length_squared();
    let cos_theta = to_light.dot(normal) / r2.sqrt();
    ALBEDO * FRAC_1_PI * INTENSITY * cos_theta / r2
}

fn relative_error(value: Vec3, expected: Vec3) -> f32 {
    ((value - expected).abs() / expected.abs()).max_element()
}

/// A tilted normal: hit points on its plane are not exactly representable, so they fall on
/// either side of it, as on any real surface.
fn tilted() -> Vec3 {
    Vec3::new(0.3, 1.0, -0.2).normalize()
}

/// The largest relative error against the inverse-square law at random points within `spread`
/// of `centre` on a tilted Lambertian plane with a point light `height` above `centre`, and how
/// many points came back black.
fn lit_plane_errors(centre: Vec3, height: f32, spread: f32, stream: u64) -> (f32, usize) {
    let normal = tilted();
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(centre, normal), 0);
    let light = centre + height * normal;
    let scene = whitted(
        builder.build(),
        vec![lambertian(ALBEDO)],
        vec![point_light(light)],
        4,
    );
    let (u, v) = normal.any_orthonormal_pair();
    let mut rng = stream_rng(SEED, &[stream]);
    let (mut worst, mut black) = (0.0f32, 0);
    for _ in 0..RAYS {
        let offset = spread * (2.0 * rng.unit_pair() - 1.0);
        let target = centre + offset.x * u + offset.y * v;
        let ray = ray_from_above(target, normal, &mut rng);
        let radiance = Whitted(&scene).radiance(&ray, &mut SampleStream::independent(&mut rng));
        if radiance == Vec3::ZERO {
            black += 1;
        }
        worst = worst.max(relative_error(
            radiance,
            inverse_square(target, normal, light),
        ));
    }
    (worst, black)
}

#[test]
fn a_lambertian_plane_under_a_point_light_follows_the_inverse_square_law() {
    let (worst, black) = lit_plane_errors(Vec3::ZERO, LIGHT_HEIGHT, 3.0, 0);
    assert_eq!(black, 0, "points of the lit plane came back black");
    assert!(worst < F32_TOLERANCE, "relative error {worst}");
}

#[test]
fn far_from_the_origin_the_lit_plane_has_no_shadow_acne() {
    // At 1e5 the f32 spacing is 2⁻⁷; the hit point is within a few spacings δ = 4·2⁻⁷ of the
    // target, and `h / r³` changes by at most 3δ/h relative for r ≥ h. Acne would be black.
    let (height, delta) = (50.0, 4.0 * 2f32.powi(-7));
    let (worst, black) = lit_plane_errors(Vec3::splat(1e5), height, height, 1);
    assert_eq!(black, 0, "self-shadowing: lit points came back black");
    assert!(worst < 3.0 * delta / height, "relative error {worst}");
}

#[test]
fn a_blocker_casts_an_exact_hard_shadow() {
    // A disc of radius R at half the light's height shadows the disc of radius 2R below it.
    let radius = 0.5;
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    let blocker = Disc::new(Vec3::new(0.0, LIGHT_HEIGHT / 2.0, 0.0), Vec3::Y, radius);
    builder.push(blocker.expect("a valid disc"), 0);
    let light = Vec3::new(0.0, LIGHT_HEIGHT, 0.0);
    let scene = whitted(
        builder.build(),
        vec![lambertian(ALBEDO)],
        vec![point_light(light)],
        4,
    );
    let mut rng = stream_rng(SEED, &[2]);
    let (mut shadowed, mut lit) = (0, 0);
    for _ in 0..RAYS {
        let offset = 4.0 * radius * (2.0 * rng.unit_pair() - 1.0);
        let target = Vec3::new(offset.x, 0.0, offset.y);
        // Straight down from below the blocker, so only the shadow ray can meet it.
        let ray = Ray::new(target + Vec3::new(0.0, 0.4, 0.0), -Vec3::Y);
        let radiance = Whitted(&scene).radiance(&ray, &mut SampleStream::independent(&mut rng));
        let distance = offset.length() / (2.0 * radius);
        if distance < 0.99 {
            shadowed += 1;
            assert_eq!(radiance, Vec3::ZERO, "lit inside the shadow at {target}");
        } else if distance > 1.01 {
            lit += 1;
            let error = relative_error(radiance, inverse_square(target, Vec3::Y, light));
            assert!(error < F32_TOLERANCE, "relative error {error} at {target}");
        }
    }
    assert!(shadowed > RAYS as usize / 10 && lit > RAYS as usize / 10);
}

#[test]
fn a_surface_is_lit_only_on_the_side_its_light_is() {
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    let light = point_light(Vec3::new(0.0, LIGHT_HEIGHT, 0.0));
    let scene = whitted(builder.build(), vec![lambertian(ALBEDO)], vec![light], 4);
    let mut rng = stream_rng(SEED, &[3]);
    let from_above = Ray::new(Vec3::new(0.5, 1.0, 0.0), -Vec3::Y);
    let from_below = Ray::new(Vec3::new(0.5, -1.0, 0.0), Vec3::Y);
    assert!(
        Whitted(&scene)
            .radiance(&from_above, &mut SampleStream::independent(&mut rng))
            .min_element()
            > 0.0
    );
    assert_eq!(
        Whitted(&scene).radiance(&from_below, &mut SampleStream::independent(&mut rng)),
        Vec3::ZERO
    );
}

/// A mirror `y = 0` below an emitting ceiling `y = 5`, with a point light between them that
/// neither may respond to.
fn mirror_under_emitter(
    reflectance: Vec3,
    emitted: Vec3,
    max_depth: u32,
) -> World<(WhittedMaterial, PointLight)> {
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    builder.push_plane(plane(Vec3::new(0.0, 5.0, 0.0), Vec3::Y), 1);
    let materials = vec![mirror(reflectance), emissive(emitted)];
    let lights = vec![point_light(Vec3::new(0.3, 2.0, -0.4))];
    whitted(builder.build(), materials, lights, max_depth)
}

#[test]
fn a_mirror_returns_the_emitters_radiance_times_its_reflectance() {
    let (reflectance, emitted) = (Vec3::new(0.9, 0.6, 0.3), Vec3::new(2.0, 3.0, 4.0));
    let scene = mirror_under_emitter(reflectance, emitted, 1);
    let mut rng = stream_rng(SEED, &[4]);
    for _ in 0..RAYS {
        let offset = 3.0 * (2.0 * rng.unit_pair() - 1.0);
        let ray = ray_from_above(Vec3::new(offset.x, 0.0, offset.y), Vec3::Y, &mut rng);
        let radiance = Whitted(&scene).radiance(&ray, &mut SampleStream::independent(&mut rng));
        let error = relative_error(radiance, reflectance * emitted);
        assert!(error < F32_TOLERANCE, "{ray:?} → {radiance}");
    }
}

#[test]
fn a_mirror_at_depth_zero_reflects_nothing() {
    let scene = mirror_under_emitter(Vec3::ONE, Vec3::ONE, 0);
    let ray = Ray::new(Vec3::new(0.0, 1.0, -1.0), Vec3::new(0.0, -1.0, 1.0));
    assert_eq!(
        Whitted(&scene).radiance(
            &ray,
            &mut SampleStream::independent(&mut stream_rng(SEED, &[5]))
        ),
        Vec3::ZERO
    );
}

#[test]
fn a_mirror_facing_nothing_reflects_the_background() {
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    let background = Vec3::new(0.25, 0.5, 1.0);
    let scene: World<(_, PointLight)> = World::new(
        builder.build(),
        vec![mirror(Vec3::splat(0.5))],
        Vec::new(),
        Background::constant(background).expect("a valid background"),
        3,
    )
    .expect("the plane's material exists");
    let ray = Ray::new(Vec3::new(0.0, 1.0, -1.0), Vec3::new(0.0, -1.0, 1.0));
    let radiance = Whitted(&scene).radiance(
        &ray,
        &mut SampleStream::independent(&mut stream_rng(SEED, &[6])),
    );
    assert_eq!(radiance, 0.5 * background);
    let missing = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::Y);
    assert_eq!(
        Whitted(&scene).radiance(
            &missing,
            &mut SampleStream::independent(&mut stream_rng(SEED, &[6]))
        ),
        background
    );
}

/// The six faces of the cube `[−1, 1]³`, each a parallelogram with its normal outward.
fn cube_faces() -> Vec<Parallelogram> {
    let mut faces = Vec::new();
    for axis in [Vec3::X, Vec3::Y, Vec3::Z] {
        let (u, v) = (axis.yzx(), axis.zxy());
        for side in [1.0, -1.0] {
            let corner = side * axis - u - v;
            let (a, b) = if side > 0.0 { (v, u) } else { (u, v) };
            let face = Parallelogram::new(corner, corner + 2.0 * a, corner + 2.0 * b);
            faces.push(face.expect("a valid face"));
        }
    }
    faces
}

#[test]
fn a_closed_box_of_emitters_shows_their_radiance_from_inside_and_out() {
    let emitted = Vec3::new(0.7, 1.5, 3.0);
    let mut builder = GeometryBuilder::new();
    for face in cube_faces() {
        builder.push(face, 0);
    }
    let lights = vec![point_light(Vec3::new(0.2, -0.3, 0.1))];
    let scene = whitted(builder.build(), vec![emissive(emitted)], lights, 4);
    let mut rng = stream_rng(SEED, &[7]);
    for _ in 0..RAYS {
        let inside = 0.9 * (2.0 * Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32()) - 1.0);
        let direction = uniform_direction(&mut rng);
        let from_inside = Ray::new(inside, direction);
        assert_eq!(
            Whitted(&scene).radiance(&from_inside, &mut SampleStream::independent(&mut rng)),
            emitted,
            "{from_inside:?}"
        );
        let from_outside = Ray::new(inside - 4.0 * direction, direction);
        assert_eq!(
            Whitted(&scene).radiance(&from_outside, &mut SampleStream::independent(&mut rng)),
            emitted,
            "{from_outside:?}"
        );
    }
}

#[test]
fn perfect_mirrors_facing_each_other_stop_at_the_depth_limit() {
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    builder.push_plane(plane(Vec3::Y, Vec3::Y), 0);
    let lights = vec![point_light(Vec3::new(0.0, 0.5, 0.0))];
    let scene = whitted(builder.build(), vec![mirror(Vec3::ONE)], lights, 100_000);
    let mut rng = stream_rng(SEED, &[8]);
    for direction in [
        -Vec3::Y,
        Vec3::new(0.3, -1.0, 0.1),
        Vec3::new(1.0, 1e-3, 0.0),
    ] {
        let ray = Ray::new(Vec3::new(0.0, 0.5, 0.0), direction);
        assert_eq!(
            Whitted(&scene).radiance(&ray, &mut SampleStream::independent(&mut rng)),
            Vec3::ZERO,
            "{ray:?}"
        );
    }
}

/// A test material that emits 1 and mirrors half of what it receives: between two of them a ray
/// with `max_depth = d` sees `Σ_{k=0..d} 2⁻ᵏ = 2 − 2⁻ᵈ`, which counts the bounces.
#[derive(Debug, Clone)]
struct GlowingHalfMirror;

impl Material for GlowingHalfMirror {
    fn emitted(&self, _hit: &Hit, _wo: Vec3) -> Vec3 {
        Vec3::ONE
    }

    fn gathers_light(&self) -> bool {
        false
    }

    fn brdf(&self, _hit: &Hit, _wo: Vec3, _wi: Vec3) -> Vec3 {
        Vec3::ZERO
    }

    fn scatter(&self, hit: &Hit, wo: Vec3, _rng: &mut StreamRng) -> Option<Scatter> {
        Some(Scatter {
            direction: reflect(-wo, hit.shading_normal),
            weight: Vec3::splat(0.5),
        })
    }
}

#[test]
fn max_depth_counts_the_bounces_after_the_first_hit() {
    for depth in [0, 1, 2, 10] {
        let mut builder = GeometryBuilder::new();
        builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
        builder.push_plane(plane(Vec3::Y, -Vec3::Y), 0);
        let scene = whitted(builder.build(), vec![GlowingHalfMirror], Vec::new(), depth);
        let ray = Ray::new(Vec3::new(0.0, 0.5, 0.0), Vec3::new(0.2, -1.0, 0.0));
        let radiance = Whitted(&scene).radiance(
            &ray,
            &mut SampleStream::independent(&mut stream_rng(SEED, &[9])),
        );
        let expected = 2.0 - 0.5f32.powi(depth as i32);
        assert!((radiance - Vec3::splat(expected)).abs().max_element() < F32_TOLERANCE);
    }
}

#[test]
fn grazing_and_degenerate_rays_give_finite_non_negative_radiance() {
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    builder.push(
        Sphere::new(Vec3::new(0.0, 1.0, 0.0), 0.5).expect("a valid sphere"),
        1,
    );
    // One light right on the plane, one on the sphere's surface, one above.
    let lights = [
        Vec3::new(2.0, 0.0, 0.0),
        Vec3::new(0.0, 1.5, 0.0),
        Vec3::new(0.0, 3.0, 0.0),
    ];
    let scene = whitted(
        builder.build(),
        vec![lambertian(ALBEDO), mirror(Vec3::ONE)],
        lights.iter().map(|&p| point_light(p)).collect(),
        8,
    );
    let mut rays = vec![
        // Onto the lights' own positions: r² = 0 there.
        Ray::new(Vec3::new(2.0, 1.0, 0.0), -Vec3::Y),
        Ray::new(Vec3::new(0.0, 2.5, 0.0), -Vec3::Y),
        // In the plane, and not traceable at all.
        Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X),
        Ray::new(Vec3::new(0.0, 2.0, 0.0), Vec3::ZERO),
        Ray::new(Vec3::NAN, Vec3::X),
        // A direction too short to normalise in f32.
        Ray::new(Vec3::new(0.5, 0.2, 0.0), Vec3::new(0.0, -1e-30, 0.0)),
    ];
    for tilt in [1e-30, 1e-12, 1e-7, 1e-4] {
        rays.push(Ray::new(
            Vec3::new(-5.0, 0.01, 0.0),
            Vec3::new(1.0, -tilt, 0.0),
        ));
        // Tangent to the sphere, just inside and outside its silhouette.
        for z in [0.5 - tilt, 0.5, 0.5 + tilt] {
            rays.push(Ray::new(Vec3::new(-3.0, 1.0, z), Vec3::X));
        }
    }
    let mut rng = stream_rng(SEED, &[10]);
    for ray in rays {
        let radiance = Whitted(&scene).radiance(&ray, &mut SampleStream::independent(&mut rng));
        assert!(
            radiance.is_finite() && radiance.min_element() >= 0.0,
            "{ray:?} → {radiance}"
        );
    }
}

#[test]
fn a_point_light_gives_the_inverse_square_and_draws_no_random_numbers() {
    let light = point_light(Vec3::new(1.0, 2.0, 2.0));
    let mut rng = stream_rng(SEED, &[11]);
    let before = rng.clone();
    let mut samples = SampleStream::independent(&mut rng);
    let sample = light
        .sample_incident(Vec3::ZERO, &mut samples)
        .expect("a sample");
    assert_eq!(samples.dimension(), 1, "the point light drew a dimension");
    assert_eq!(light.sample_count(), 1);
    assert_eq!(sample.point, light.position());
    assert!((sample.direction - Vec3::new(1.0, 2.0, 2.0) / 3.0).length() < F32_TOLERANCE);
    assert!(relative_error(sample.radiance, INTENSITY / 9.0) < F32_TOLERANCE);
    assert_eq!(sample.pdf, 1.0);
    assert_eq!(light.sample_incident(light.position(), &mut samples), None);
    assert_eq!(rng, before, "the point light drew random numbers");
}

/// A hit on the plane `y = 0` seen from above, with `shading_normal` as given.
fn hit_with_shading_normal(shading_normal: Vec3) -> Hit {
    Hit {
        t: 1.0,
        point: Vec3::ZERO,
        geometric_normal: Vec3::Y,
        shading_normal,
        uv: Default::default(),
        primitive: 0,
        material: 0,
    }
}

#[test]
fn a_mirror_reflects_about_the_shading_normal_but_never_through_its_surface() {
    let mirror = Mirror::new(Vec3::splat(0.5)).expect("a valid mirror");
    let mut rng = stream_rng(SEED, &[12]);
    let wo = Vec3::new(-0.6, 0.8, 0.0);
    let flat = mirror.scatter(&hit_with_shading_normal(Vec3::Y), wo, &mut rng);
    let flat = flat.expect("a reflection");
    assert!((flat.direction - Vec3::new(0.6, 0.8, 0.0)).length() < F32_TOLERANCE);
    assert_eq!(flat.weight, Vec3::splat(0.5));
    // A shading normal tilted away from a grazing viewer sends the reflection below the plane.
    let tilted = Vec3::new(0.5, 1.0, 0.0).normalize();
    let grazing = Vec3::new(-1.0, 0.05, 0.0).normalize();
    assert!(reflect(-grazing, tilted).y < 0.0);
    assert_eq!(
        mirror.scatter(&hit_with_shading_normal(tilted), grazing, &mut rng),
        None
    );
}

#[test]
fn reflection_keeps_the_angle_and_ignores_the_normals_orientation() {
    let n = Vec3::new(0.0, 1.0, 0.0);
    let d = Vec3::new(0.6, -0.8, 0.0);
    assert_eq!(reflect(d, n), Vec3::new(0.6, 0.8, 0.0));
    assert_eq!(reflect(d, -n), reflect(d, n));
    assert_eq!(reflect(-n, n), n);
}

#[test]
fn bad_colours_and_positions_are_refused() {
    for bad in [
        Vec3::new(-0.1, 0.5, 0.5),
        Vec3::new(f32::NAN, 0.5, 0.5),
        Vec3::INFINITY,
    ] {
        assert!(Lambertian::new(bad).is_err());
        assert!(Mirror::new(bad).is_err());
        assert!(Emissive::new(bad).is_err());
        assert!(PointLight::new(Vec3::ZERO, bad).is_err());
        assert!(Background::constant(bad).is_err());
    }
    assert!(Lambertian::new(Vec3::new(1.1, 0.5, 0.5)).is_err());
    assert!(Mirror::new(Vec3::new(0.5, 1.1, 0.5)).is_err());
    assert!(Emissive::new(Vec3::splat(100.0)).is_ok());
    assert!(PointLight::new(Vec3::new(f32::NAN, 0.0, 0.0), Vec3::ONE).is_err());
    let message = Lambertian::new(Vec3::new(1.1, 0.5, 0.5))
        .expect_err("refused")
        .to_string();
    assert!(message.contains("albedo"), "{message}");
}

/// A small room with every material: a grey floor and back wall, a mirror ball, a red ball, an
/// emitting panel and two point lights.
fn room() -> World<(WhittedMaterial, PointLight)> {
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    builder.push_plane(plane(Vec3::new(0.0, 0.0, -3.0), Vec3::Z), 0);
    builder.push(
        Sphere::new(Vec3::new(-0.6, 0.5, -1.0), 0.5).expect("a sphere"),
        1,
    );
    builder.push(
        Sphere::new(Vec3::new(0.7, 0.4, -0.8), 0.4).expect("a sphere"),
        2,
    );
    let panel = Parallelogram::new(
        Vec3::new(-0.5, 1.2, -2.99),
        Vec3::new(0.5, 1.2, -2.99),
        Vec3::new(-0.5, 1.8, -2.99),
    );
    builder.push(panel.expect("a panel"), 3);
    let materials = vec![
        lambertian(Vec3::splat(0.6)),
        mirror(Vec3::splat(0.9)),
        lambertian(Vec3::new(0.8, 0.1, 0.1)),
        emissive(Vec3::splat(2.0)),
    ];
    let lights = vec![
        point_light(Vec3::new(0.0, 2.5, 0.5)),
        point_light(Vec3::new(-1.5, 1.0, 1.0)),
    ];
    let background = Background::constant(Vec3::new(0.1, 0.2, 0.3)).expect("a background");
    World::new(builder.build(), materials, lights, background, 4)
        .expect("every material index has a material")
}

#[test]
fn a_room_with_every_material_keeps_its_image() {
    let (width, height) = (16, 10);
    let scene = room();
    let origin = Vec3::new(0.0, 1.0, 3.0);
    let rows: Vec<String> = (0..height)
        .map(|y| {
            let row: Vec<String> = (0..width)
                .map(|x| {
                    let px = 2.0 * (x as f32 + 0.5) / width as f32 - 1.0;
                    let py = 1.0 - 2.0 * (y as f32 + 0.5) / height as f32;
                    let ray = Ray::new(origin, Vec3::new(0.6 * px, 0.4 * py - 0.1, -1.0));
                    let mut rng = stream_rng(SEED, &[13, x, y]);
                    let radiance =
                        Whitted(&scene).radiance(&ray, &mut SampleStream::independent(&mut rng));
                    format!("{:.3}", radiance.element_sum() / 3.0)
                })
                .collect();
            row.join(" ")
        })
        .collect();
    insta::assert_snapshot!(rows.join("\n"));
}

#[test]
fn a_shape_without_its_material_is_refused_at_construction() {
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    builder.push_plane(plane(Vec3::Y, Vec3::Y), 2);
    let materials = vec![lambertian(Vec3::splat(0.5)), lambertian(Vec3::splat(0.5))];
    let refused =
        World::<(_, PointLight)>::new(builder.build(), materials, Vec::new(), Background::BLACK, 1)
            .unwrap_err();
    assert_eq!(refused.needed, 2);
    assert_eq!(refused.available, 2);
    assert!(refused.to_string().contains("2 materials"), "{refused}");
}

#[test]
fn the_accessors_give_what_the_integrator_was_built_with() {
    let lights = vec![
        point_light(Vec3::new(0.0, 2.0, 0.0)),
        point_light(Vec3::new(1.0, 3.0, -1.0)),
    ];
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    let scene = whitted(builder.build(), vec![lambertian(ALBEDO)], lights.clone(), 7);
    assert_eq!(scene.lights(), lights.as_slice());
    assert_eq!(scene.max_depth(), 7);
    assert_eq!(scene.geometry().planes().len(), 1);
}

/// A large Lambertian triangle in the plane `y = 0`, geometric normal +y, whose vertex normals
/// all lean 45° toward +x, seen straight from above at the origin.
fn leaning_shading_normal(light: Vec3) -> (Vec3, Vec3) {
    let triangle = Triangle::new(
        Vec3::new(-10.0, 0.0, 10.0),
        Vec3::new(10.0, 0.0, 10.0),
        Vec3::new(0.0, 0.0, -10.0),
    )
    .expect("a valid triangle");
    let shading_normal = Vec3::new(1.0, 1.0, 0.0).normalize();
    let triangle = triangle
        .with_normals([shading_normal; 3])
        .expect("valid normals");
    let mut builder = GeometryBuilder::new();
    builder.push(triangle, 0);
    let scene = whitted(
        builder.build(),
        vec![lambertian(ALBEDO)],
        vec![point_light(light)],
        4,
    );
    let ray = Ray::new(Vec3::Y, -Vec3::Y);
    (
        Whitted(&scene).radiance(
            &ray,
            &mut SampleStream::independent(&mut stream_rng(SEED, &[14])),
        ),
        shading_normal,
    )
}

#[test]
fn a_light_behind_either_normal_sends_nothing() {
    // In front of the surface but behind the shading normal, and behind the surface but in
    // front of the shading normal: both are dark.
    for light in [Vec3::new(-2.0, 1.0, 0.0), Vec3::new(2.0, -0.4, 0.0)] {
        let (radiance, _) = leaning_shading_normal(light);
        assert_eq!(radiance, Vec3::ZERO, "light at {light}");
    }
    // In front of both, cos θ is the shading normal's.
    let light = Vec3::new(1.0, 2.0, 0.0);
    let (radiance, shading_normal) = leaning_shading_normal(light);
    let r2 = light.length_squared();
    let expected = ALBEDO * FRAC_1_PI * INTENSITY * light.normalize().dot(shading_normal) / r2;
    assert!(
        relative_error(radiance, expected) < F32_TOLERANCE,
        "{radiance} against {expected}"
    );
}

/// Two point lights, sampled one at a time with probability 1/2 each, as a renderer picks one
/// light of several: each sample's density is 1/2.
#[derive(Debug, Clone)]
struct OneOfTwo([PointLight; 2]);

impl Light for OneOfTwo {
    fn sample_count(&self) -> u32 {
        1
    }

    fn sample_incident(&self, point: Vec3, samples: &mut SampleStream<'_>) -> Option<LightSample> {
        let light = &self.0[usize::from(samples.next_1d() >= 0.5)];
        let sample = light.sample_incident(point, samples)?;
        Some(LightSample { pdf: 0.5, ..sample })
    }
}

#[test]
fn a_light_sample_is_weighted_by_the_inverse_of_its_density() {
    // With both lights at the same place every sample brings one light's I/r² at density 1/2:
    // the estimate is exactly the inverse-square law of the pair, of intensity 2·I.
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    let light = Vec3::new(0.3, LIGHT_HEIGHT, -0.2);
    let pair = OneOfTwo([point_light(light); 2]);
    let scene: World<(WhittedMaterial, OneOfTwo)> = World::new(
        builder.build(),
        vec![lambertian(ALBEDO)],
        vec![pair],
        Background::BLACK,
        4,
    )
    .expect("the plane's material exists");
    let mut rng = stream_rng(SEED, &[15]);
    for _ in 0..100 {
        let offset = 3.0 * (2.0 * rng.unit_pair() - 1.0);
        let target = Vec3::new(offset.x, 0.0, offset.y);
        let ray = ray_from_above(target, Vec3::Y, &mut rng);
        let radiance = Whitted(&scene).radiance(&ray, &mut SampleStream::independent(&mut rng));
        let expected = 2.0 * inverse_square(target, Vec3::Y, light);
        assert!(
            relative_error(radiance, expected) < F32_TOLERANCE,
            "{radiance} at {target}"
        );
    }
}

/// A light of `count` samples per shading point whose `k`-th sample, drawn from the sample's
/// next dimension ξ, brings radiance ξ from straight above; it counts the samples it is asked for.
#[derive(Debug)]
struct CountingLight {
    count: u32,
    asked: std::sync::atomic::AtomicU32,
}

impl Clone for CountingLight {
    fn clone(&self) -> Self {
        let asked = self.asked.load(std::sync::atomic::Ordering::Relaxed);
        Self {
            count: self.count,
            asked: asked.into(),
        }
    }
}

impl Light for CountingLight {
    fn sample_count(&self) -> u32 {
        self.count
    }

    fn sample_incident(&self, point: Vec3, samples: &mut SampleStream<'_>) -> Option<LightSample> {
        self.asked
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let xi = samples.next_1d();
        Some(LightSample {
            point: point + Vec3::Y * LIGHT_HEIGHT,
            direction: Vec3::Y,
            radiance: Vec3::splat(xi),
            pdf: 1.0,
            normal: None,
        })
    }
}

#[test]
fn a_light_of_several_samples_is_their_mean_and_a_mirror_draws_none() {
    let light = CountingLight {
        count: 4,
        asked: 0.into(),
    };
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    let diffuse = World::new(
        builder.build(),
        vec![lambertian(Vec3::ONE)],
        vec![light],
        Background::BLACK,
        0,
    )
    .expect("a scene");
    let ray = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.1, -1.0, 0.0));
    let mut rng = stream_rng(SEED, &[13]);
    let mut expected_rng = rng.clone();
    let radiance = Whitted(&diffuse).radiance(&ray, &mut SampleStream::independent(&mut rng));
    let xis: Vec<f32> = (0..4).map(|_| expected_rng.unit_f32()).collect();
    let mean = xis.iter().sum::<f32>() / 4.0;
    assert!(
        (radiance.x - FRAC_1_PI * mean).abs() < F32_TOLERANCE,
        "{radiance} against the mean of {xis:?}"
    );
    let asked = |scene: &World<(WhittedMaterial, CountingLight)>| {
        scene.lights()[0]
            .asked
            .load(std::sync::atomic::Ordering::Relaxed)
    };
    assert_eq!(asked(&diffuse), 4);
    // A mirror over the same plane: the light is never asked, at the mirror or anywhere.
    let mut builder = GeometryBuilder::new();
    builder.push_plane(plane(Vec3::ZERO, Vec3::Y), 0);
    let mirror = World::new(
        builder.build(),
        vec![Mirror::new(Vec3::ONE).expect("a mirror").into()],
        vec![CountingLight {
            count: 4,
            asked: 0.into(),
        }],
        Background::BLACK,
        3,
    )
    .expect("a scene");
    let mut rng = stream_rng(SEED, &[14]);
    let _ = Whitted(&mirror).radiance(&ray, &mut SampleStream::independent(&mut rng));
    assert_eq!(asked(&mirror), 0, "a mirror drew light samples");
}
