//! The fuzzy surfaces as a path meets them: with no fuzz they are chapter 03's mirror and chapter
//! 06's glass bit for bit, surface by surface and through the integrator; the lecture's loss of
//! perturbed rays below the surface is the closed-form circular segment; resampling never loses
//! one; perturbed rays keep their side of the surface, under total internal reflection too; the
//! hard cases stay finite; the GGX metal never reflects more than its reflectance; and splitting
//! a camera ray's first fuzzy hit is unbiased.
//!
//! Statistical tests use fixed seeds and a binomial or normal bound of 4 standard deviations
//! (two-sided, about 6·10⁻⁵ each); a probability of 0 requires a count of exactly 0.

use std::f64::consts::PI;

use ch03_antialiasing::pinhole::Pinhole;
use ch06_refraction::choice::{Branch, RayChoice, choose};
use ch06_refraction::dielectric::{Dielectric, FresnelModel};
use ch06_refraction::integrator::{GlassIntegrator, Termination, Tracing};
use ch06_refraction::interface::Interface;
use ch06_refraction::material::GlassMaterial;
use ch06_refraction::surface::{Onward, PathMaterial, Surface};
use ch07_fuzzy::furnace::kept_by_ignoring;
use ch07_fuzzy::fuzz::{Fuzz, MAX_FUZZ, WrongSide};
use ch07_fuzzy::fuzzy_glass::FuzzyGlass;
use ch07_fuzzy::fuzzy_mirror::FuzzyMirror;
use ch07_fuzzy::integrator::FuzzyIntegrator;
use ch07_fuzzy::material::FuzzyMaterial;
use ch07_fuzzy::microfacet::{Ggx, sample_reflection_about};
use ch07_fuzzy::perturbation::{on_its_side, perturb};
use ch07_fuzzy::rough_metal::RoughMetal;
use drt_common::accel::{Geometry, GeometryBuilder};
use drt_common::camera::{Camera, CameraSample};
use drt_common::geometry::{Hit, Ray};
use drt_common::light::{Background, PointLight};
use drt_common::material::{Lambertian, Material, Mirror, WhittedMaterial, reflect};
use drt_common::render::Integrator;
use drt_common::rng::{ONE_MINUS_EPSILON, StreamRng, UnitInterval, stream_rng};
use drt_common::sampler::SampleStream;
use drt_common::shapes::{Plane, Primitive, Sphere, Triangle};
use drt_common::world::World;
use glam::{UVec2, Vec2, Vec3};

const WRONG_SIDES: [WrongSide; 2] = [WrongSide::Ignore, WrongSide::Resample];
const CHOICES: [RayChoice; 2] = [RayChoice::Half, RayChoice::Fresnel];

fn fuzz(g: f32) -> Fuzz {
    Fuzz::new(g).expect("a valid fuzz")
}

fn glass() -> Dielectric {
    Dielectric::new(1.5, FresnelModel::Exact).expect("glass")
}

// ---------------------------------------------------------------------------------------------
// Hits and directions.

/// A uniform unit vector.
fn unit_vector(rng: &mut StreamRng) -> Vec3 {
    let z = 1.0 - 2.0 * rng.unit_f32();
    let phi = std::f32::consts::TAU * rng.unit_f32();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// The shapes random hits are taken on.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Shape {
    Sphere,
    Plane,
    /// A triangle with vertex normals tilted away from its geometric normal, so that the
    /// shading and geometric normals differ.
    SmoothTriangle,
}

const SHAPES: [Shape; 3] = [Shape::Sphere, Shape::Plane, Shape::SmoothTriangle];

/// A hit on a random `shape`, by a ray from outside (the side the normal points to) or from
/// inside, and the ray's unit direction. Every hit is a real intersection of a real ray.
fn random_hit(rng: &mut StreamRng, shape: Shape, outside: bool) -> (Hit, Vec3) {
    loop {
        let centre = Vec3::new(
            4.0 * rng.unit_f32() - 2.0,
            4.0 * rng.unit_f32() - 2.0,
            4.0 * rng.unit_f32() - 2.0,
        );
        let size = 0.2 + 1.8 * rng.unit_f32();
        let found = match shape {
            Shape::Sphere => {
                let sphere = Primitive::Sphere(Sphere::new(centre, size).expect("a sphere"));
                let ray = if outside {
                    let origin = centre + unit_vector(rng) * size * (1.5 + 3.0 * rng.unit_f32());
                    let target = centre + unit_vector(rng) * size * 0.95 * rng.unit_f32();
                    Ray::new(origin, target - origin)
                } else {
                    let origin = centre + unit_vector(rng) * size * 0.9 * rng.unit_f32();
                    Ray::new(origin, unit_vector(rng))
                };
                sphere.intersect_hit(&ray).map(|hit| (hit, ray))
            }
            Shape::Plane => {
                let plane = Plane::new(centre, unit_vector(rng)).expect("a plane");
                let side = if outside { 1.0 } else { -1.0 };
                let height = side * size * (0.05 + rng.unit_f32());
                let origin = centre + plane.normal() * height + 0.5 * unit_vector(rng);
                let ray = Ray::new(origin, unit_vector(rng));
                plane.intersect(&ray).map(|c| (plane.hit(&ray, c), ray))
            }
            Shape::SmoothTriangle => {
                let p0 = centre;
                let p1 = centre + size * unit_vector(rng);
                let p2 = centre + size * unit_vector(rng);
                let Ok(flat) = Triangle::new(p0, p1, p2) else {
                    continue;
                };
                let n = (p1 - p0).cross(p2 - p0).normalize();
                let tilt = |rng: &mut StreamRng| n + 0.6 * unit_vector(rng);
                let normals = [tilt(rng), tilt(rng), tilt(rng)];
                let Ok(smooth) = flat.with_normals(normals) else {
                    continue;
                };
                let (u, v) = (rng.unit_f32(), rng.unit_f32());
                let (u, v) = if u + v > 1.0 {
                    (1.0 - u, 1.0 - v)
                } else {
                    (u, v)
                };
                let target = p0 + u * (p1 - p0) + v * (p2 - p0);
                let side = if outside { 1.0 } else { -1.0 };
                let origin = target + side * size * n + 0.8 * size * unit_vector(rng);
                let ray = Ray::new(origin, target - origin);
                Primitive::Triangle(smooth)
                    .intersect_hit(&ray)
                    .map(|hit| (hit, ray))
            }
        };
        let Some((hit, ray)) = found else {
            continue;
        };
        let Some(direction) = ray.direction.try_normalize() else {
            continue;
        };
        // Keep only hits on the side asked for, and not so grazing that the side is in doubt.
        let cos = direction.dot(hit.geometric_normal);
        if (cos < 0.0) == outside && cos.abs() > 1e-4 {
            return (hit, direction);
        }
    }
}

/// A hit at the origin of the plane `z = 0`, its normal `+z`.
fn plane_hit() -> Hit {
    Hit {
        t: 1.0,
        point: Vec3::ZERO,
        geometric_normal: Vec3::Z,
        shading_normal: Vec3::Z,
        uv: Vec2::ZERO,
        primitive: 0,
        material: 0,
    }
}

/// The unit direction arriving at [`plane_hit`] at `cos_i` to its normal: from above (`+z`,
/// outside) or from below (inside), travelling toward `+x`.
fn arriving(cos_i: f32, from_above: bool) -> Vec3 {
    let sin_i = (1.0 - cos_i * cos_i).max(0.0).sqrt();
    Vec3::new(sin_i, 0.0, if from_above { -cos_i } else { cos_i })
}

/// [`arriving`] at the angle `theta` (degrees) to the normal.
fn arriving_at(degrees: f64, from_above: bool) -> Vec3 {
    let theta = degrees.to_radians();
    let (sin, cos) = (theta.sin() as f32, theta.cos() as f32);
    Vec3::new(sin, 0.0, if from_above { -cos } else { cos })
}

/// The first 1-D sample an independent stream of `rng` will hand out, without drawing it from
/// `rng`: the ξ a dielectric chooses its branch by.
fn peek(rng: &StreamRng) -> f32 {
    SampleStream::independent(&mut rng.clone()).next_1d()
}

fn onward_bits(onward: Option<Onward>) -> Option<[u32; 6]> {
    onward.map(|(d, w)| {
        let [a, b, c] = d.to_array().map(f32::to_bits);
        let [x, y, z] = w.to_array().map(f32::to_bits);
        [a, b, c, x, y, z]
    })
}

fn onward(surface: Surface<Option<Onward>>) -> Option<Onward> {
    match surface {
        Surface::Onward(onward) => onward,
        Surface::Shaded => {
            panic!("glass is never shaded: expected rays onward, got Surface::Shaded")
        }
    }
}

/// A direction that is finite and of unit length, and a weight that is finite and non-negative.
fn assert_sane((direction, weight): Onward, what: &str) {
    assert!(
        direction.is_finite() && (direction.length() - 1.0).abs() < 1e-5,
        "{what}: expected a finite unit direction (length 1 ± 1e-5), got {direction} of length {}",
        direction.length()
    );
    assert!(
        weight.is_finite() && weight.cmpge(Vec3::ZERO).all(),
        "{what}: expected a finite non-negative weight, got {weight}"
    );
}

// ---------------------------------------------------------------------------------------------
// The lecture's loss.

/// The fraction of the blur disc of radius `g` around an ideal direction at `theta` (radians)
/// to the surface's plane normal that falls on the wrong side: the disc's offset along the axis
/// in the plane of incidence is the x-coordinate of a uniform point of the unit disc, and the
/// ray crosses when it exceeds `d = cot θ / g`, the circular segment `(acos d − d√(1 − d²))/π`.
fn lost_fraction(g: f64, theta: f64) -> f64 {
    let d = theta.cos() / (theta.sin() * g);
    if d >= 1.0 {
        0.0
    } else {
        (d.acos() - d * (1.0 - d * d).sqrt()) / PI
    }
}

/// Asserts that `count` of `n` trials lies within 4 standard deviations of the binomial mean
/// `n·p`; for `p = 0` the count must be 0.
fn assert_binomial(count: u64, n: u64, p: f64, what: &str) {
    let mean = n as f64 * p;
    let sd = (mean * (1.0 - p)).sqrt();
    assert!(
        (count as f64 - mean).abs() <= 4.0 * sd,
        "{what}: expected {mean:.1} of {n} within 4 standard deviations (± {:.1}, p = {p:.5}), \
         got {count}",
        4.0 * sd
    );
}

/// The (g, θ in degrees) of the loss measurements.
const G: [f32; 4] = [0.25, 0.5, 1.0, 2.0];
const THETA: [f64; 4] = [0.0, 45.0, 80.0, 89.0];

#[test]
fn the_lectures_closed_form_has_the_values_it_should() {
    // The closed form itself: no loss inside the disc's reach, half the disc at grazing, and
    // the segment of a chord at distance ½ from the centre.
    assert_eq!(
        lost_fraction(1.0, 0.0),
        0.0,
        "lost fraction at g = 1, θ = 0°"
    );
    assert_eq!(
        lost_fraction(1.0, 45f64.to_radians() - 1e-9),
        0.0,
        "lost fraction at g = 1, just below θ = 45°"
    );
    assert!(
        (lost_fraction(1.0, (PI / 2.0) - 1e-12) - 0.5).abs() < 1e-9,
        "lost fraction at g = 1, grazing: expected 0.5 ± 1e-9, got {}",
        lost_fraction(1.0, (PI / 2.0) - 1e-12)
    );
    let half = lost_fraction(2.0, 45f64.to_radians());
    let segment = (1.0 / 3.0) - 3f64.sqrt() / (4.0 * PI);
    assert!(
        (half - segment).abs() < 1e-12,
        "lost fraction at g = 2, θ = 45°: expected the segment {segment} ± 1e-12, got {half}"
    );
    // The chapter's own formula, which its furnace figures plot, says the same.
    for g in [0.1, 0.25, 0.5, 1.0, 2.0, 10.0] {
        for degrees in [0.0, 10.0, 45.0, 60.0, 80.0, 89.0, 89.999] {
            let theta = f64::to_radians(degrees);
            let kept = kept_by_ignoring(g, theta);
            let lost = lost_fraction(g, theta);
            assert!(
                (kept + lost - 1.0).abs() < 1e-12,
                "g = {g}, θ = {degrees}°: expected kept + lost = 1 ± 1e-12, got {kept} + {lost} = \
                 {}",
                kept + lost
            );
        }
    }
}

#[test]
fn a_fuzzy_mirror_loses_the_closed_form_fraction_below_the_surface() {
    let n = 40_000u64;
    let mirror = Mirror::new(Vec3::splat(0.8)).expect("a mirror");
    for (i, &g) in G.iter().enumerate() {
        for (j, &theta) in THETA.iter().enumerate() {
            let surface = FuzzyMirror {
                mirror,
                fuzz: fuzz(g),
                wrong_side: WrongSide::Ignore,
            };
            let d = arriving_at(theta, true);
            let mut rng = stream_rng(10, &[i as u64, j as u64]);
            let mut lost = 0;
            for _ in 0..n {
                let xi = rng.clone().unit_pair();
                let mut stream = SampleStream::independent(&mut rng);
                let followed = surface.follow(&plane_hit(), d, &mut stream);
                assert_eq!(
                    stream.dimension(),
                    2,
                    "the stream's dimension: one disc sample, a dimension of its own"
                );
                // Lost exactly when the disc sample it drew sends the ideal below the plane.
                let ideal = reflect(d, Vec3::Z).normalize_or_zero();
                let perturbed = perturb(ideal, g, xi);
                assert_eq!(
                    followed.is_none(),
                    perturbed.z <= 0.0,
                    "g = {g}, θ = {theta}°: lost (left) exactly when the disc sends the ideal \
                     below the plane (right), to {perturbed}"
                );
                match followed {
                    Some((direction, weight)) => {
                        assert_eq!(
                            direction, perturbed,
                            "g = {g}, θ = {theta}°: the direction is the perturbed ideal"
                        );
                        assert_eq!(
                            weight,
                            Vec3::splat(0.8),
                            "g = {g}, θ = {theta}°: the weight is the reflectance"
                        );
                    }
                    None => lost += 1,
                }
            }
            let p = lost_fraction(f64::from(g), theta.to_radians());
            assert_binomial(lost, n, p, &format!("mirror g = {g}, θ = {theta}°"));
        }
    }
}

/// The glass cases of the loss measurements: (θ_i in degrees, from above), entering from
/// outside and leaving from inside below the critical angle (41.8° for η = 1.5).
const GLASS_CASES: [(f64, bool); 7] = [
    (0.0, true),
    (45.0, true),
    (80.0, true),
    (89.0, true),
    (0.0, false),
    (30.0, false),
    (40.0, false),
];

/// The angle of refraction, in radians, at `theta_i` degrees into (entering) or out of glass.
fn refraction_angle(theta_i: f64, entering: bool) -> f64 {
    let ratio = if entering { 1.0 / 1.5 } else { 1.5 };
    (ratio * theta_i.to_radians().sin()).asin()
}

#[test]
fn frosted_glass_loses_the_closed_form_fraction_on_each_branch() {
    // The lecture's choice draws ξ < ½ for the reflection: each draw's branch is known from the
    // stream's next 1-D sample, and each branch loses the segment of its own angle — θ_i for the
    // reflection, θ_t for the refraction.
    let n = 40_000u64;
    for (i, &g) in G.iter().enumerate() {
        for (j, &(theta, from_above)) in GLASS_CASES.iter().enumerate() {
            let surface = FuzzyGlass {
                glass: glass(),
                fuzz: fuzz(g),
                wrong_side: WrongSide::Ignore,
            };
            let d = arriving_at(theta, from_above);
            let interface = Interface::at(&plane_hit(), d, 1.5);
            let split = glass().split(&plane_hit(), d);
            assert!(
                split.refracted.is_some(),
                "θ_i = {theta}°, from above {from_above}: expected a refracted ray below the \
                 critical angle, got none"
            );
            let mut rng = stream_rng(11, &[i as u64, j as u64]);
            let (mut reflections, mut refractions) = ([0u64; 2], [0u64; 2]);
            for _ in 0..n {
                let xi = peek(&rng);
                let (branch, _) = choose(RayChoice::Half, split.reflectance, xi);
                let mut stream = SampleStream::independent(&mut rng);
                let followed = surface.follow(&plane_hit(), d, RayChoice::Half, &mut stream);
                let count = match branch {
                    Branch::Reflect => &mut reflections,
                    Branch::Refract => &mut refractions,
                };
                count[0] += 1;
                match followed {
                    None => count[1] += 1,
                    Some((direction, _)) => {
                        let cos = direction.dot(interface.normal);
                        match branch {
                            Branch::Reflect => assert!(
                                cos > 0.0,
                                "g = {g}, θ_i = {theta}°: expected the reflection above the \
                                 surface (cos > 0), got {direction}, cos {cos}"
                            ),
                            Branch::Refract => assert!(
                                cos < 0.0,
                                "g = {g}, θ_i = {theta}°: expected the refraction below the \
                                 surface (cos < 0), got {direction}, cos {cos}"
                            ),
                        }
                    }
                }
            }
            let what = |b| format!("glass {b} g = {g}, θ_i = {theta}°, from above {from_above}");
            let theta_t = refraction_angle(theta, from_above);
            let reflected = lost_fraction(f64::from(g), theta.to_radians());
            let refracted = lost_fraction(f64::from(g), theta_t);
            assert_binomial(reflections[0], n, 0.5, &what("draws of the reflection"));
            assert_binomial(
                reflections[1],
                reflections[0],
                reflected,
                &what("reflection"),
            );
            assert_binomial(
                refractions[1],
                refractions[0],
                refracted,
                &what("refraction"),
            );
        }
    }
}

#[test]
fn resampling_never_loses_a_ray_and_keeps_the_first_draw_when_it_was_on_its_side() {
    let n = 10_000u64;
    let mirror = Mirror::new(Vec3::splat(0.8)).expect("a mirror");
    for (i, &g) in G.iter().enumerate() {
        for (j, &theta) in THETA.iter().enumerate() {
            let d = arriving_at(theta, true);
            let [ignore, resample] = WRONG_SIDES.map(|wrong_side| FuzzyMirror {
                mirror,
                fuzz: fuzz(g),
                wrong_side,
            });
            let mut rng = stream_rng(12, &[i as u64, j as u64]);
            for _ in 0..n {
                let mut copy = rng.clone();
                let first =
                    ignore.follow(&plane_hit(), d, &mut SampleStream::independent(&mut copy));
                let mut stream = SampleStream::independent(&mut rng);
                let (direction, _) = resample
                    .follow(&plane_hit(), d, &mut stream)
                    .unwrap_or_else(|| {
                        panic!("mirror g = {g}, θ = {theta}°: expected a resampled ray, got none")
                    });
                assert_eq!(
                    stream.dimension(),
                    2,
                    "the stream's dimension: resampled draws are not dimensions"
                );
                assert!(
                    direction.z > 0.0 && direction.is_finite(),
                    "mirror g = {g}, θ = {theta}°: expected a finite direction above the surface, \
                     got {direction}"
                );
                if let Some((kept, _)) = first {
                    assert_eq!(
                        direction, kept,
                        "mirror g = {g}, θ = {theta}°: resampling keeps a first draw on its side"
                    );
                }
            }
        }
        for (j, &(theta, from_above)) in GLASS_CASES.iter().enumerate() {
            let d = arriving_at(theta, from_above);
            let interface = Interface::at(&plane_hit(), d, 1.5);
            let surface = FuzzyGlass {
                glass: glass(),
                fuzz: fuzz(g),
                wrong_side: WrongSide::Resample,
            };
            let mut rng = stream_rng(13, &[i as u64, j as u64]);
            let split = glass().split(&plane_hit(), d);
            for _ in 0..n {
                let xi = peek(&rng);
                let (branch, _) = choose(RayChoice::Half, split.reflectance, xi);
                let mut stream = SampleStream::independent(&mut rng);
                let (direction, _) = surface
                    .follow(&plane_hit(), d, RayChoice::Half, &mut stream)
                    .unwrap_or_else(|| {
                        panic!("glass g = {g}, θ = {theta}°: expected a resampled ray, got none")
                    });
                let cos = direction.dot(interface.normal);
                match branch {
                    Branch::Reflect => assert!(
                        cos > 0.0,
                        "glass g = {g}, θ = {theta}°: expected the reflection above the surface \
                         (cos > 0), got {direction}, cos {cos}"
                    ),
                    Branch::Refract => assert!(
                        cos < 0.0,
                        "glass g = {g}, θ = {theta}°: expected the refraction below the surface \
                         (cos < 0), got {direction}, cos {cos}"
                    ),
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// No fuzz: chapter 03 and chapter 06, bit for bit.

#[test]
fn a_fuzzy_mirror_of_no_fuzz_is_chapter_03s_mirror_bit_for_bit() {
    let mirror = Mirror::new(Vec3::new(0.9, 0.5, 0.2)).expect("a mirror");
    let mut rng = stream_rng(1, &[0]);
    let (mut followed, mut ended) = (0, 0);
    for i in 0..6000u64 {
        let shape = SHAPES[i as usize % 3];
        let (hit, d) = random_hit(&mut rng, shape, i % 2 == 0);
        for (wrong_side, g) in WRONG_SIDES.iter().zip([0.0, -0.0]) {
            let surface = FuzzyMirror {
                mirror,
                fuzz: fuzz(g),
                wrong_side: *wrong_side,
            };
            let fresh = stream_rng(2, &[i]);
            let mut used = fresh.clone();
            let mut stream = SampleStream::independent(&mut used);
            let got = surface.follow(&hit, d, &mut stream);
            assert_eq!(
                stream.dimension(),
                1,
                "the stream's dimension: no fuzz draws no dimension"
            );
            let mut scatter_rng = fresh.clone();
            let want = mirror
                .scatter(&hit.oriented_towards(-d), -d, &mut scatter_rng)
                .map(|s| (s.direction, s.weight));
            assert_eq!(
                onward_bits(got),
                onward_bits(want),
                "{shape:?}, {wrong_side:?}: the fuzzy mirror's bits (left) against chapter 03's \
                 (right), at {hit:?} from {d}"
            );
            assert!(
                used == fresh && scatter_rng == fresh,
                "expected nothing drawn, got draws by the fuzzy mirror: {}, by chapter 03's: {}",
                used != fresh,
                scatter_rng != fresh
            );
            if got.is_some() {
                followed += 1;
            } else {
                ended += 1;
            }
        }
    }
    assert!(
        followed > 10_000,
        "rays followed: expected more than 10000 of 12000, got {followed}"
    );
    assert!(
        ended > 10,
        "rays ended: expected more than 10 (interpolated normals send some below the surface), \
         got {ended}"
    );
}

#[test]
fn frosted_glass_of_no_fuzz_is_chapter_06s_dielectric_bit_for_bit() {
    let glasses = [
        glass(),
        Dielectric::new(1.33, FresnelModel::Schlick).expect("water"),
        Dielectric::new(1.0 / 1.5, FresnelModel::Exact).expect("a bubble"),
    ];
    let mut rng = stream_rng(3, &[0]);
    let mut reflected_totally = 0;
    for i in 0..6000u64 {
        let shape = SHAPES[i as usize % 3];
        let (hit, d) = random_hit(&mut rng, shape, i % 2 == 0);
        let dielectric = glasses[(i / 2) as usize % 3];
        reflected_totally += u64::from(dielectric.split(&hit, d).refracted.is_none());
        for wrong_side in WRONG_SIDES {
            let surface = FuzzyGlass {
                glass: dielectric,
                fuzz: fuzz(0.0),
                wrong_side,
            };
            for choice in CHOICES {
                let fresh = stream_rng(4, &[i]);
                let xi = peek(&fresh);
                let (mut a, mut b) = (fresh.clone(), fresh.clone());
                let mut stream = SampleStream::independent(&mut a);
                let got = surface.follow(&hit, d, choice, &mut stream);
                let got_dimension = stream.dimension();
                let mut stream = SampleStream::independent(&mut b);
                let smooth = GlassMaterial::from(dielectric);
                let want = onward(smooth.follow(&hit, d, choice, &mut stream));
                let want_dimension = stream.dimension();
                let sampled = dielectric
                    .sample(&hit, d, choice, xi)
                    .map(|(direction, w)| (direction, Vec3::splat(w)));
                assert_eq!(
                    onward_bits(got),
                    onward_bits(sampled),
                    "{shape:?} {choice:?} {wrong_side:?}: frosted glass's bits (left) against the \
                     dielectric's sample (right)"
                );
                assert_eq!(
                    onward_bits(got),
                    onward_bits(want),
                    "{shape:?} {choice:?} {wrong_side:?}: frosted glass's bits (left) against \
                     chapter 06's glass (right)"
                );
                assert_eq!(
                    (got_dimension, want_dimension),
                    (2, 2),
                    "the stream's dimensions, frosted glass and chapter 06's: the choice's ξ alone"
                );
                assert!(
                    a == b,
                    "{shape:?} {choice:?} {wrong_side:?}: expected frosted glass to draw what \
                     chapter 06's glass draws, got other draws"
                );
            }
            // The ray tree's two branches too, with nothing drawn.
            let fresh = stream_rng(5, &[i]);
            let (mut a, mut b) = (fresh.clone(), fresh.clone());
            let mut stream = SampleStream::independent(&mut a);
            let got = surface.branches(&hit, d, &mut stream);
            assert_eq!(
                stream.dimension(),
                1,
                "the ray tree's stream dimension: nothing drawn"
            );
            let Surface::Onward(want) = GlassMaterial::from(dielectric).branches(
                &hit,
                d,
                &mut SampleStream::independent(&mut b),
            ) else {
                panic!("glass is never shaded: expected rays onward, got Surface::Shaded");
            };
            assert_eq!(
                got.map(onward_bits),
                want.map(onward_bits),
                "{shape:?} {wrong_side:?}: the ray tree's branches, frosted glass (left) against \
                 chapter 06's (right)"
            );
            assert!(
                a == fresh && b == fresh,
                "the ray tree: expected nothing drawn, got draws by frosted glass: {}, by chapter \
                 06's glass: {}",
                a != fresh,
                b != fresh
            );
        }
    }
    assert!(
        reflected_totally > 100,
        "hits reflected totally: expected more than 100 of 6000, got {reflected_totally}"
    );
}

/// Two balls, one a mirror (material 0) and one glass (1), on a Lambertian plane (2), lit by a
/// point light in front of a coloured background.
fn two_balls() -> Geometry {
    let mut builder = GeometryBuilder::new();
    let mirror = Sphere::new(Vec3::new(-0.6, 0.5, 0.0), 0.5).expect("a sphere");
    let glass = Sphere::new(Vec3::new(0.6, 0.5, 0.4), 0.5).expect("a sphere");
    builder.push(mirror, 0);
    builder.push(glass, 1);
    builder.push_plane(Plane::new(Vec3::ZERO, Vec3::Y).expect("a plane"), 2);
    builder.build()
}

fn two_balls_world<M>(materials: Vec<M>) -> World<(M, PointLight)>
where
    M: Material + Clone + std::fmt::Debug + 'static,
{
    let light = PointLight::new(Vec3::new(2.0, 4.0, 3.0), Vec3::splat(20.0)).expect("a light");
    let background = Background::constant(Vec3::new(0.3, 0.4, 0.6)).expect("a background");
    World::new(two_balls(), materials, vec![light], background, 16).expect("a world")
}

/// The radiance of 384 camera rays (two per pixel of a 16 × 12 pinhole), each with its own
/// stream, and how many of them hit each material first.
fn camera_rays(integrator: &impl Integrator, world_geometry: &Geometry) -> (Vec<Vec3>, [u32; 3]) {
    let camera = Pinhole::new(
        Vec3::new(0.0, 1.0, 3.5),
        Vec3::new(0.0, -0.25, -1.0),
        Vec3::Y,
        45.0,
        UVec2::new(16, 12),
    )
    .expect("a camera");
    let mut seen = [0; 3];
    let mut values = Vec::new();
    for y in 0..12u64 {
        for x in 0..16u64 {
            for s in 0..2u64 {
                let mut rng = stream_rng(6, &[x, y, s]);
                let film = Vec2::new(x as f32 + rng.unit_f32(), y as f32 + rng.unit_f32());
                let ray = camera.generate_ray(&CameraSample::at_film(film));
                if let Some(hit) = world_geometry.intersect(&ray) {
                    seen[hit.material as usize] += 1;
                }
                values.push(integrator.radiance(&ray, &mut SampleStream::independent(&mut rng)));
            }
        }
    }
    (values, seen)
}

fn radiance_bits(values: &[Vec3]) -> Vec<[u32; 3]> {
    values
        .iter()
        .map(|v| v.to_array().map(f32::to_bits))
        .collect()
}

#[test]
fn a_world_of_no_fuzz_renders_as_chapter_06_bit_for_bit() {
    let mirror = Mirror::new(Vec3::new(0.9, 0.8, 0.7)).expect("a mirror");
    let lambertian = Lambertian::new(Vec3::new(0.7, 0.6, 0.5)).expect("a Lambertian");
    let smooth: Vec<GlassMaterial> = vec![
        WhittedMaterial::from(mirror).into(),
        glass().into(),
        WhittedMaterial::from(lambertian).into(),
    ];
    let world06 = two_balls_world(smooth.clone());
    for wrong_side in WRONG_SIDES {
        let fuzzy = vec![
            FuzzyMaterial::FuzzyMirror(FuzzyMirror {
                mirror,
                fuzz: fuzz(0.0),
                wrong_side,
            }),
            FuzzyMaterial::FuzzyGlass(FuzzyGlass {
                glass: glass(),
                fuzz: fuzz(0.0),
                wrong_side,
            }),
            FuzzyMaterial::from(smooth[2]),
        ];
        let world07 = two_balls_world(fuzzy);
        let tracings = [
            Tracing::Both,
            Tracing::Choose(RayChoice::Half),
            Tracing::Choose(RayChoice::Fresnel),
        ];
        for tracing in tracings {
            for termination in [Termination::Depth, Termination::Roulette] {
                let chapter06 = GlassIntegrator::new(&world06, tracing, termination);
                let (want, seen) = camera_rays(&chapter06, world06.geometry());
                assert!(
                    seen.iter().all(|&n| n > 20),
                    "camera rays per material: expected more than 20 each, got {seen:?}"
                );
                assert!(
                    want.iter().all(|v| v.is_finite()),
                    "chapter 06's radiance: expected finite values, got {} that are not",
                    want.iter().filter(|v| !v.is_finite()).count()
                );
                let chapter07 = GlassIntegrator::new(&world07, tracing, termination);
                let (got, _) = camera_rays(&chapter07, world07.geometry());
                let what = format!("{wrong_side:?} {tracing:?} {termination:?}");
                assert_eq!(
                    radiance_bits(&got),
                    radiance_bits(&want),
                    "{what}: chapter 07's radiance bits (left) against chapter 06's (right)"
                );
                let plain = FuzzyIntegrator::new(chapter07);
                let (got, _) = camera_rays(&plain, world07.geometry());
                assert_eq!(
                    radiance_bits(&got),
                    radiance_bits(&want),
                    "{what}: the fuzzy integrator's radiance bits (left) against chapter 06's \
                     (right)"
                );
                if let Tracing::Choose(choice) = tracing {
                    let one = FuzzyIntegrator::splitting(chapter07, choice, 1);
                    let (got, _) = camera_rays(&one, world07.geometry());
                    assert_eq!(
                        radiance_bits(&got),
                        radiance_bits(&want),
                        "{what}: split into 1, radiance bits (left) against chapter 06's (right)"
                    );
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Sides.

#[test]
fn a_perturbed_refraction_never_leaves_on_the_reflection_side_nor_a_reflection_cross() {
    let mut rng = stream_rng(20, &[0]);
    let mirror = Mirror::new(Vec3::splat(0.9)).expect("a mirror");
    let (mut reflections, mut refractions) = (0, 0);
    for i in 0..20_000u64 {
        let shape = SHAPES[i as usize % 3];
        let (hit, d) = random_hit(&mut rng, shape, i % 2 == 0);
        let g = 2.0 * rng.unit_f32();
        let wrong_side = WRONG_SIDES[(i / 2) as usize % 2];
        let choice = CHOICES[(i / 4) as usize % 2];
        // Glass: the branch of each draw is known from the stream's next 1-D sample.
        let surface = FuzzyGlass {
            glass: glass(),
            fuzz: fuzz(g),
            wrong_side,
        };
        let normal = Interface::at(&hit, d, 1.5).normal;
        let split = glass().split(&hit, d);
        let xi = peek(&rng);
        let (branch, _) = choose(choice, split.reflectance, xi);
        let followed = surface.follow(&hit, d, choice, &mut SampleStream::independent(&mut rng));
        if let Some(onward) = followed {
            assert_sane(onward, "glass");
            let cos = onward.0.dot(normal);
            match branch {
                Branch::Reflect => assert!(
                    cos > 0.0,
                    "g = {g}: expected the reflection above the surface (cos > 0), got cos {cos}: \
                     {hit:?} {d}"
                ),
                Branch::Refract => assert!(
                    cos < 0.0,
                    "g = {g}: expected the refraction below the surface (cos < 0), got cos {cos}: \
                     {hit:?} {d}"
                ),
            }
            match branch {
                Branch::Reflect => reflections += 1,
                Branch::Refract => refractions += 1,
            }
        }
        // The ray tree's two rays, each on its own side.
        let [reflected, refracted] =
            surface.branches(&hit, d, &mut SampleStream::independent(&mut rng));
        if let Some(onward) = reflected {
            assert_sane(onward, "glass tree");
            assert!(
                onward.0.dot(normal) > 0.0,
                "g = {g}: expected the tree's reflection above the surface (cos > 0), got cos {}: \
                 {hit:?} {d}",
                onward.0.dot(normal)
            );
        }
        if let Some(onward) = refracted {
            assert_sane(onward, "glass tree");
            assert!(
                onward.0.dot(normal) < 0.0,
                "g = {g}: expected the tree's refraction below the surface (cos < 0), got cos {}: \
                 {hit:?} {d}",
                onward.0.dot(normal)
            );
        }
        // The mirror: above the geometric surface on the side the ray came from.
        let surface = FuzzyMirror {
            mirror,
            fuzz: fuzz(g),
            wrong_side,
        };
        let above = hit.oriented_towards(-d).geometric_normal;
        if let Some(onward) = surface.follow(&hit, d, &mut SampleStream::independent(&mut rng)) {
            assert_sane(onward, "mirror");
            assert!(
                onward.0.dot(above) > 0.0,
                "g = {g}: expected the mirror's direction above the surface (cos > 0), got cos {}: \
                 {hit:?} {d}",
                onward.0.dot(above)
            );
        }
    }
    assert!(
        reflections > 1000 && refractions > 1000,
        "expected more than 1000 reflections and 1000 refractions, got {reflections} and \
         {refractions}"
    );
}

#[test]
fn frosted_glass_past_the_critical_angle_always_reflects_perturbed_on_the_inside() {
    // Leaving glass at 60° from inside, past the critical 41.8°: R = 1, no refracted ray.
    let d = arriving_at(60.0, false);
    let split = glass().split(&plane_hit(), d);
    assert_eq!(
        (split.refracted, split.reflectance),
        (None, 1.0),
        "(refracted ray, reflectance) leaving glass at 60°"
    );
    let n = 20_000u64;
    for (i, &g) in [0.1f32, 0.5, 1.0, 2.0].iter().enumerate() {
        for wrong_side in WRONG_SIDES {
            let surface = FuzzyGlass {
                glass: glass(),
                fuzz: fuzz(g),
                wrong_side,
            };
            let mut rng = stream_rng(21, &[i as u64, wrong_side as u64]);
            let (mut lost, mut moved) = (0u64, 0u64);
            for _ in 0..n {
                let stream = &mut SampleStream::independent(&mut rng);
                match surface.follow(&plane_hit(), d, RayChoice::Fresnel, stream) {
                    None => lost += 1,
                    Some((direction, weight)) => {
                        assert_sane((direction, weight), "total internal reflection");
                        assert_eq!(
                            weight,
                            Vec3::ONE,
                            "the Fresnel choice's weight: R = 1, chosen with probability 1"
                        );
                        assert!(
                            direction.z < 0.0,
                            "expected the reflection on the inside (z < 0), got {direction}"
                        );
                        moved += u64::from((direction - split.reflected).length() > 1e-6);
                    }
                }
                // The lecture's choice: the reflection with weight 2R = 2, or nothing.
                let xi = peek(&rng);
                let stream = &mut SampleStream::independent(&mut rng);
                match surface.follow(&plane_hit(), d, RayChoice::Half, stream) {
                    None => {}
                    Some((direction, weight)) => {
                        assert!(
                            xi < 0.5,
                            "expected light only for ξ < 0.5, the reflection, got ξ = {xi} with \
                             weight {weight}"
                        );
                        assert_eq!(
                            weight,
                            Vec3::splat(2.0),
                            "the lecture's choice weighs the reflection 2R"
                        );
                        assert!(
                            direction.z < 0.0 && direction.is_finite(),
                            "the lecture's choice: expected a finite reflection on the inside \
                             (z < 0), got {direction}"
                        );
                    }
                }
                // The tree: the reflection alone, with all the light.
                let stream = &mut SampleStream::independent(&mut rng);
                let [reflected, refracted] = surface.branches(&plane_hit(), d, stream);
                assert_eq!(
                    refracted, None,
                    "the ray tree's refraction past the critical angle"
                );
                if let Some((direction, weight)) = reflected {
                    assert_eq!(
                        weight,
                        Vec3::ONE,
                        "the ray tree's reflection carries all the light"
                    );
                    assert!(
                        direction.z < 0.0 && direction.is_finite(),
                        "the ray tree: expected a finite reflection on the inside (z < 0), got \
                         {direction}"
                    );
                } else {
                    assert_eq!(
                        wrong_side,
                        WrongSide::Ignore,
                        "the rule that lost the tree's reflection: resampling loses nothing"
                    );
                }
            }
            let kept = n - lost;
            assert!(
                moved == kept,
                "g = {g}, {wrong_side:?}: expected all {kept} reflections kept perturbed, got \
                 {moved}"
            );
            let p = match wrong_side {
                WrongSide::Ignore => lost_fraction(f64::from(g), 60f64.to_radians()),
                WrongSide::Resample => 0.0,
            };
            let what = format!("total internal reflection g = {g} {wrong_side:?}");
            assert_binomial(lost, n, p, &what);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Hard cases.

#[test]
fn a_fuzz_must_be_finite_non_negative_and_at_most_the_largest() {
    for g in [
        -0.1,
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        -f32::MIN_POSITIVE,
        MAX_FUZZ * 1.001,
        1e20,
        f32::MAX,
    ] {
        let error = Fuzz::new(g).expect_err("refused");
        assert!(
            error.g.to_bits() == g.to_bits(),
            "the refused g: expected {g} (bits {:#010x}), got {} (bits {:#010x})",
            g.to_bits(),
            error.g,
            error.g.to_bits()
        );
        assert!(
            error
                .to_string()
                .contains("finite, non-negative and at most"),
            "g = {g}: expected \"finite, non-negative and at most\" in the error, got \"{error}\""
        );
    }
    assert_eq!(fuzz(0.0).g(), 0.0, "the g of a fuzz of 0");
    assert_eq!(fuzz(10.0).g(), 10.0, "the g of a fuzz of 10");
    assert_eq!(fuzz(MAX_FUZZ).g(), MAX_FUZZ, "the g of the largest fuzz");
    assert_eq!(
        Fuzz::new(-0.1).expect_err("refused").to_string(),
        "the fuzz g must be finite, non-negative and at most 1000, not -0.1"
    );
}

#[test]
fn the_largest_fuzz_still_perturbs_to_unit_directions() {
    // r + g·ζ stays far from overflow at g = MAX_FUZZ: every direction is of unit length, also at
    // the disc's centre (ζ = 0) and rim.
    let ideal = Vec3::new(0.3, 0.8, -0.5);
    let mut rng = stream_rng(31, &[0]);
    let corners = [Vec2::ZERO, Vec2::splat(0.5), Vec2::splat(ONE_MINUS_EPSILON)];
    let draws = (0..1000).map(|_| rng.unit_pair()).collect::<Vec<_>>();
    for xi in corners.into_iter().chain(draws) {
        let d = perturb(ideal, MAX_FUZZ, xi);
        assert!(
            (d.length() - 1.0).abs() < 1e-5,
            "ξ = {xi}: expected a unit direction (length 1 ± 1e-5), got {d} of length {}",
            d.length()
        );
    }
}

#[test]
fn large_fuzz_and_grazing_rays_give_finite_unit_directions_or_none() {
    let mirror = Mirror::new(Vec3::new(0.9, 0.6, 0.3)).expect("a mirror");
    let mut rng = stream_rng(30, &[0]);
    for g in [1.0f32, 3.0, 10.0] {
        let ggx = Ggx::matched_to_disc(g).expect("a roughness");
        for cos_i in [1.0f32, 0.5, 1e-3, 1e-6, 0.0] {
            for from_above in [true, false] {
                let d = arriving(cos_i, from_above);
                let what = format!("g = {g}, cos θ = {cos_i}, from above {from_above}");
                let above = plane_hit().oriented_towards(-d).geometric_normal;
                let normal = Interface::at(&plane_hit(), d, 1.5).normal;
                let reflectance = glass().split(&plane_hit(), d).reflectance;
                for wrong_side in WRONG_SIDES {
                    let fuzzy_mirror = FuzzyMirror {
                        mirror,
                        fuzz: fuzz(g),
                        wrong_side,
                    };
                    let frosted = FuzzyGlass {
                        glass: glass(),
                        fuzz: fuzz(g),
                        wrong_side,
                    };
                    for _ in 0..256 {
                        let stream = &mut SampleStream::independent(&mut rng);
                        if let Some(onward) = fuzzy_mirror.follow(&plane_hit(), d, stream) {
                            assert_sane(onward, &what);
                            assert!(
                                onward.0.dot(above) > 0.0,
                                "{what}: expected the fuzzy mirror's direction above the surface \
                                 (cos > 0), got {onward:?}, cos {}",
                                onward.0.dot(above)
                            );
                        }
                        for choice in CHOICES {
                            let (branch, _) = choose(choice, reflectance, peek(&rng));
                            let stream = &mut SampleStream::independent(&mut rng);
                            if let Some(onward) = frosted.follow(&plane_hit(), d, choice, stream) {
                                assert_sane(onward, &what);
                                let cos = onward.0.dot(normal);
                                match branch {
                                    Branch::Reflect => assert!(
                                        cos > 0.0,
                                        "{what}, {choice:?}: expected the reflection above the \
                                         surface (cos > 0), got {onward:?}, cos {cos}"
                                    ),
                                    Branch::Refract => assert!(
                                        cos < 0.0,
                                        "{what}, {choice:?}: expected the refraction below the \
                                         surface (cos < 0), got {onward:?}, cos {cos}"
                                    ),
                                }
                            }
                        }
                        let stream = &mut SampleStream::independent(&mut rng);
                        let [reflected, refracted] = frosted.branches(&plane_hit(), d, stream);
                        if let Some(onward) = reflected {
                            assert_sane(onward, &what);
                            assert!(
                                onward.0.dot(normal) > 0.0,
                                "{what}: expected the tree's reflection above the surface \
                                 (cos > 0), got {onward:?}, cos {}",
                                onward.0.dot(normal)
                            );
                        }
                        if let Some(onward) = refracted {
                            assert_sane(onward, &what);
                            assert!(
                                onward.0.dot(normal) < 0.0,
                                "{what}: expected the tree's refraction below the surface \
                                 (cos < 0), got {onward:?}, cos {}",
                                onward.0.dot(normal)
                            );
                        }
                    }
                }
                let metal = RoughMetal { mirror, ggx };
                for _ in 0..256 {
                    let stream = &mut SampleStream::independent(&mut rng);
                    if let Some(onward) = metal.follow(&plane_hit(), d, stream) {
                        assert_sane(onward, &what);
                        assert!(
                            onward.0.dot(above) > 0.0,
                            "{what}: expected the rough metal's direction above the surface \
                             (cos > 0), got {onward:?}, cos {}",
                            onward.0.dot(above)
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn exactly_tangent_rays_are_handled_by_the_conventions_of_chapter_06() {
    // A ray in the tangent plane: the mirror's ideal direction is the ray itself, on neither
    // side, so with no fuzz it ends there as chapter 03's does; frosted glass sees it leaving
    // (as Interface says) past the critical angle and reflects it into the glass.
    let d = Vec3::X;
    let mirror = Mirror::new(Vec3::splat(0.9)).expect("a mirror");
    let mut rng = stream_rng(31, &[0]);
    let smooth = FuzzyMirror {
        mirror,
        fuzz: fuzz(0.0),
        wrong_side: WrongSide::Resample,
    };
    let stream = &mut SampleStream::independent(&mut rng);
    assert_eq!(
        smooth.follow(&plane_hit(), d, stream),
        None,
        "a tangent ray on a mirror of no fuzz ends there"
    );
    for g in [0.5f32, 1.0, 10.0] {
        let resampled = FuzzyMirror {
            mirror,
            fuzz: fuzz(g),
            wrong_side: WrongSide::Resample,
        };
        let frosted = FuzzyGlass {
            glass: glass(),
            fuzz: fuzz(g),
            wrong_side: WrongSide::Resample,
        };
        for _ in 0..1000 {
            let stream = &mut SampleStream::independent(&mut rng);
            let (direction, _) = resampled.follow(&plane_hit(), d, stream).expect("kept");
            assert!(
                direction.z > 0.0 && direction.is_finite(),
                "g = {g}: expected the resampled mirror's direction finite and above the plane \
                 (z > 0), got {direction}"
            );
            let stream = &mut SampleStream::independent(&mut rng);
            let followed = frosted.follow(&plane_hit(), d, RayChoice::Fresnel, stream);
            let (direction, weight) = followed.expect("reflected");
            assert_eq!(
                weight,
                Vec3::ONE,
                "g = {g}: frosted glass reflects the tangent ray with R = 1"
            );
            assert!(
                direction.z < 0.0 && direction.is_finite(),
                "g = {g}: expected frosted glass to reflect the tangent ray finite into the glass \
                 (z < 0), got {direction}"
            );
        }
    }
}

#[test]
fn samples_at_the_corners_of_the_unit_square_stay_finite() {
    // The streams cannot be made to hand out ξ = 0 or 1 − 2⁻²⁴, so the pieces a fuzzy surface is
    // made of are called with them directly: the choice, the blur disc and its side test, and
    // the GGX sampler.
    let corners = [0.0, 0.5, ONE_MINUS_EPSILON];
    let squares: Vec<Vec2> = corners
        .iter()
        .flat_map(|&x| corners.iter().map(move |&y| Vec2::new(x, y)))
        .collect();
    for cos_i in [1.0f32, 0.5, 1e-6, 0.0] {
        for from_above in [true, false] {
            let d = arriving(cos_i, from_above);
            for choice in CHOICES {
                for xi in corners {
                    if let Some((direction, weight)) = glass().sample(&plane_hit(), d, choice, xi) {
                        assert!(
                            direction.is_finite() && weight.is_finite(),
                            "{choice:?} from {d}, ξ = {xi}: expected a finite direction and \
                             weight, got {direction} and {weight}"
                        );
                        for g in [1.0f32, 3.0, 10.0] {
                            for &square in &squares {
                                let perturbed = perturb(direction, g, square);
                                assert!(
                                    perturbed.is_finite(),
                                    "g = {g}, ξ = {square}: expected a finite perturbation of \
                                     {direction}, got {perturbed}"
                                );
                                assert!(
                                    (perturbed.length() - 1.0).abs() < 1e-5,
                                    "g = {g}, ξ = {square}: expected a unit perturbation of \
                                     {direction} (length 1 ± 1e-5), got length {}",
                                    perturbed.length()
                                );
                                let _ = on_its_side(perturbed, Vec3::Z, true);
                            }
                        }
                    }
                }
            }
            let wo = -d;
            for g in [1.0f32, 3.0, 10.0] {
                let ggx = Ggx::matched_to_disc(g).expect("a roughness");
                for &square in &squares {
                    if let Some((wi, w)) = sample_reflection_about(&ggx, Vec3::Z, wo, square) {
                        assert!(
                            wi.is_finite() && (wi.length() - 1.0).abs() < 1e-5,
                            "GGX g = {g}, ξ = {square}: expected a finite unit direction (length \
                             1 ± 1e-5), got {wi} of length {}",
                            wi.length()
                        );
                        assert!(
                            wi.z > 0.0 && (0.0..=1.0).contains(&w),
                            "GGX g = {g}, ξ = {square}: expected a direction above the surface \
                             and a weight in [0, 1], got {wi} and {w}"
                        );
                    }
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// GGX.

#[test]
fn the_ggx_metal_weighs_at_most_its_reflectance_and_reflects_above_the_surface() {
    let reflectance = Vec3::new(0.95, 0.6, 0.25);
    let mirror = Mirror::new(reflectance).expect("a metal");
    let mut ggxs: Vec<Ggx> = [0.05f32, 0.3, 1.0, 3.0, 10.0]
        .map(|g| Ggx::matched_to_disc(g).expect("a roughness"))
        .to_vec();
    ggxs.extend([1e-4f32, 1.0].map(|alpha| Ggx::new(alpha).expect("a roughness")));
    let mut rng = stream_rng(40, &[0]);
    let mut kept = 0;
    for i in 0..21_000u64 {
        let shape = SHAPES[i as usize % 3];
        let (hit, d) = random_hit(&mut rng, shape, i % 2 == 0);
        let metal = RoughMetal {
            mirror,
            ggx: ggxs[(i / 2) as usize % ggxs.len()],
        };
        let above = hit.oriented_towards(-d).geometric_normal;
        let mut stream = SampleStream::independent(&mut rng);
        let followed = metal.follow(&hit, d, &mut stream);
        assert_eq!(
            stream.dimension(),
            2,
            "the stream's dimension: one 2-D sample"
        );
        if let Some((direction, weight)) = followed {
            assert_sane((direction, weight), "rough metal");
            assert!(
                direction.dot(above) > 0.0,
                "expected a reflection above the surface (cos > 0), got {direction}, cos {}: \
                 {hit:?} {d}",
                direction.dot(above)
            );
            assert!(
                weight.cmple(reflectance).all(),
                "expected a weight of at most the reflectance {reflectance}, got {weight}"
            );
            kept += 1;
        }
    }
    assert!(
        kept > 15_000,
        "rays reflected: expected more than 15000 of 21000, got {kept}"
    );
    // Grazing, from either side: finite, or nothing.
    for cos_i in [1e-3f32, 1e-6, 0.0] {
        for from_above in [true, false] {
            let d = arriving(cos_i, from_above);
            let above = plane_hit().oriented_towards(-d).geometric_normal;
            for &ggx in &ggxs {
                let metal = RoughMetal { mirror, ggx };
                for _ in 0..200 {
                    let stream = &mut SampleStream::independent(&mut rng);
                    if let Some((direction, weight)) = metal.follow(&plane_hit(), d, stream) {
                        assert_sane((direction, weight), "grazing rough metal");
                        assert!(
                            direction.dot(above) > 0.0,
                            "cos θ = {cos_i}, from above {from_above}: expected a reflection \
                             above the surface (cos > 0), got {direction}, cos {}",
                            direction.dot(above)
                        );
                        assert!(
                            weight.cmple(reflectance).all(),
                            "cos θ = {cos_i}, from above {from_above}: expected a weight of at \
                             most the reflectance {reflectance}, got {weight}"
                        );
                    }
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Splitting.

/// A fuzzy mirror of reflectance ½ filling the view below a pinhole, under a uniform sky of
/// radiance 1, nothing else.
fn fuzzy_floor(g: f32, wrong_side: WrongSide) -> World<(FuzzyMaterial, PointLight)> {
    let mut builder = GeometryBuilder::new();
    builder.push_plane(Plane::new(Vec3::ZERO, Vec3::Y).expect("a plane"), 0);
    let floor = FuzzyMaterial::FuzzyMirror(FuzzyMirror {
        mirror: Mirror::new(Vec3::splat(0.5)).expect("a mirror"),
        fuzz: fuzz(g),
        wrong_side,
    });
    let sky = Background::constant(Vec3::ONE).expect("a sky");
    World::new(builder.build(), vec![floor], Vec::new(), sky, 8).expect("a world")
}

/// 40 × 30 pixels of 16 jittered camera rays each, looking down at the floor of
/// [`fuzzy_floor`]: every ray, with the cosine of its incidence on the floor.
fn floor_rays(seed: u64) -> Vec<(Ray, f32, StreamRng)> {
    let camera = Pinhole::new(
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(0.0, -0.5, -1.0),
        Vec3::Y,
        40.0,
        UVec2::new(40, 30),
    )
    .expect("a camera");
    let mut rays = Vec::new();
    for y in 0..30u64 {
        for x in 0..40u64 {
            for s in 0..16u64 {
                let mut rng = stream_rng(seed, &[x, y, s]);
                let film = Vec2::new(x as f32 + rng.unit_f32(), y as f32 + rng.unit_f32());
                let ray = camera.generate_ray(&CameraSample::at_film(film));
                let cos = -ray.direction.normalize().y;
                assert!(
                    cos > 0.0,
                    "expected every camera ray to head down to the floor (cos > 0), got cos \
                     {cos} for {ray:?}"
                );
                rays.push((ray, cos, rng));
            }
        }
    }
    rays
}

fn mean_and_standard_error(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let variance = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (variance / n).sqrt())
}

#[test]
fn splitting_with_resampling_sees_exactly_half_of_the_sky_on_every_ray() {
    // Every perturbed ray is kept, carries R = ½ and escapes to the sky of 1: each of the n
    // paths brings back ½, and so does their mean, exactly. (Unsplit, roulette at the first
    // bounce would make it 0 or 1; with the depth cap alone it is ½ too.)
    let world = fuzzy_floor(0.5, WrongSide::Resample);
    let rays = floor_rays(50);
    for termination in [Termination::Depth, Termination::Roulette] {
        let fresnel = Tracing::Choose(RayChoice::Fresnel);
        let glass = GlassIntegrator::new(&world, fresnel, termination);
        for n in [2u32, 3, 8, 64] {
            let split = FuzzyIntegrator::splitting(glass, RayChoice::Fresnel, n);
            for (ray, _, rng) in &rays {
                let mut rng = rng.clone();
                let value = split.radiance(ray, &mut SampleStream::independent(&mut rng));
                assert_eq!(
                    value,
                    Vec3::splat(0.5),
                    "the radiance split {n} ways with {termination:?}, for {ray:?}"
                );
            }
        }
    }
    let capped = GlassIntegrator::new(
        &world,
        Tracing::Choose(RayChoice::Fresnel),
        Termination::Depth,
    );
    for (ray, _, rng) in &rays {
        let mut rng = rng.clone();
        let value = capped.radiance(ray, &mut SampleStream::independent(&mut rng));
        assert_eq!(
            value,
            Vec3::splat(0.5),
            "the radiance unsplit with the depth cap, for {ray:?}"
        );
    }
}

#[test]
fn splitting_with_the_lectures_rule_is_unbiased() {
    // Ignored rays bring back nothing, so a ray at incidence θ brings back ½·(1 − lost(g, θ))
    // in expectation, whatever the number of perturbations: each estimator's mean over the
    // 19 200 rays lies within 4 standard errors of the closed form's mean over the same rays,
    // and the split estimators within 4 standard errors of their difference from the unsplit
    // one (each from streams of its own seed). Splitting at the first hit pays the camera ray
    // once for n estimates of the blur: the standard error drops well below half.
    let g = 1.0;
    let world = fuzzy_floor(g, WrongSide::Ignore);
    let fresnel = Tracing::Choose(RayChoice::Fresnel);
    let glass = GlassIntegrator::new(&world, fresnel, Termination::Roulette);
    let mut results = Vec::new();
    for (seed, n) in [(60u64, 1u32), (61, 2), (62, 8)] {
        let rays = floor_rays(seed);
        let split = FuzzyIntegrator::splitting(glass, RayChoice::Fresnel, n);
        let mut values = Vec::new();
        let mut expected = 0.0;
        for (ray, cos, rng) in &rays {
            let mut rng = rng.clone();
            let value = split.radiance(ray, &mut SampleStream::independent(&mut rng));
            assert!(
                value.x == value.y && value.y == value.z && value.is_finite(),
                "n = {n}: expected a finite grey radiance, got {value}"
            );
            values.push(f64::from(value.x));
            let theta = f64::from(*cos).clamp(0.0, 1.0).acos();
            expected += 0.5 * (1.0 - lost_fraction(f64::from(g), theta));
        }
        let expected = expected / rays.len() as f64;
        let (mean, se) = mean_and_standard_error(&values);
        assert!(
            (mean - expected).abs() <= 4.0 * se,
            "n = {n}: expected the closed form's mean {expected:.5} within 4 standard errors \
             (± {:.5}), got {mean:.5} (standard error {se:.5})",
            4.0 * se
        );
        assert!(
            expected < 0.45,
            "the closed form's mean: expected below 0.45 (the floor loses light), got {expected}"
        );
        results.push((n, mean, se));
    }
    let (_, unsplit, unsplit_se) = results[0];
    for &(n, mean, se) in &results[1..] {
        let bound = 4.0 * (se * se + unsplit_se * unsplit_se).sqrt();
        assert!(
            (mean - unsplit).abs() <= bound,
            "n = {n}: expected the unsplit mean {unsplit:.5} within 4 combined standard errors \
             (± {bound:.5}), got {mean:.5}"
        );
    }
    let (_, _, split8_se) = results[2];
    assert!(
        split8_se < 0.5 * unsplit_se,
        "standard error split 8 ways: expected below half the unsplit {unsplit_se:.2e} \
         ({:.2e}), got {split8_se:.2e}",
        0.5 * unsplit_se
    );
}
