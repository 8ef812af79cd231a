//! Multiple importance sampling needs each strategy's density of the other's samples, and weighs
//! a path right only if the two agree with the densities the samples were drawn with. For random
//! shading points and every kind of area light, a light sample's density as the light drew it
//! is the density a lobe's ray toward the same point is weighed with; a lobe's sample's density
//! is the lobe's density of its direction, and its weight `f·cos θ / p`; and the two power
//! heuristic weights of any direction sum to 1. None of it is NaN or infinite, at ξ = 0 and next
//! to 1 too.
//!
//! Tolerances are rounding: the two sides compute the same formulas in different orders, in f32
//! (ε = 1.2·10⁻⁷) with at most a few dozen operations on each side, so they agree to 64ε
//! relative — but for a cosine near 0 (a light seen nearly edge-on, a grazing reflection), whose
//! rounding of about ε is absolute and so ε/cos relative; and where a ray meets a curved light at
//! a grazing angle, its point errs along the ray by about ε/cos, which turns the sphere's normal
//! by as much: ε/cos² relative. In all, 64ε + 8ε/cos + 8ε/cos².

use ch07_fuzzy::microfacet::Ggx;
use ch07_fuzzy::rough_metal::RoughMetal;
use ch08_area_lights::area_light::{AreaLight, SphereSampling};
use ch08_area_lights::area_shape::{AreaShape, TriangleSet};
use ch09_path_tracing::light_density::LightDensity;
use ch09_path_tracing::lobes::{
    diffuse_density, glossy_density, glossy_reflectance, sample_diffuse, sample_glossy,
};
use ch09_path_tracing::mis::power_heuristic;
use ch09_path_tracing::scattering::LobeSample;
use drt_common::accel::{Geometry, GeometryBuilder};
use drt_common::geometry::{Hit, Ray};
use drt_common::light::Light;
use drt_common::material::Mirror;
use drt_common::rng::{ONE_MINUS_EPSILON, StreamRng, UnitInterval, stream_rng};
use drt_common::sampler::SampleStream;
use drt_common::shapes::{Disc, Parallelogram, Sphere, Triangle};
use glam::{Vec2, Vec3};

/// The relative rounding of two computations of one value that divides by a cosine `cos`.
fn tolerance(cos: f32) -> f32 {
    let cos = cos.abs();
    f32::EPSILON * (64.0 + 8.0 / cos + 8.0 / (cos * cos))
}

fn close(a: f32, b: f32, cos: f32) -> bool {
    (a - b).abs() <= tolerance(cos) * a.abs().max(b.abs())
}

fn uniform_direction(rng: &mut StreamRng) -> Vec3 {
    let z = 1.0 - 2.0 * rng.unit_f32();
    let phi = std::f32::consts::TAU * rng.unit_f32();
    let r = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// Every shape an area light may have, about the origin, each with the geometry that a path's
/// rays meet it in.
fn lights() -> Vec<(&'static str, AreaLight, Geometry)> {
    let a = Vec3::new(-0.5, 0.2, -0.4);
    let triangle = Triangle::new(
        a,
        a + Vec3::new(1.0, 0.1, 0.0),
        a + Vec3::new(0.2, 0.0, 0.9),
    )
    .expect("a triangle");
    let second = Triangle::new(
        Vec3::new(0.3, -0.6, 0.2),
        Vec3::new(0.9, -0.4, 0.1),
        Vec3::new(0.5, -0.5, 0.8),
    )
    .expect("a triangle");
    let parallelogram =
        Parallelogram::new(a, a + Vec3::X, a + Vec3::new(0.0, 0.3, 1.0)).expect("a parallelogram");
    let disc = Disc::new(Vec3::new(0.1, 0.0, 0.2), Vec3::new(0.3, 1.0, -0.2), 0.7).expect("a disc");
    let sphere = Sphere::new(Vec3::new(0.2, -0.1, 0.0), 0.6).expect("a sphere");
    let mut made = Vec::new();
    let mut add =
        |name, shape: AreaShape, two_sided, sampling, parts: Vec<drt_common::shapes::Primitive>| {
            let mut builder = GeometryBuilder::new();
            for part in parts {
                builder.push(part, 0);
            }
            let light = AreaLight::new(shape, Vec3::ONE, two_sided, 3, sampling).expect("a light");
            made.push((name, light, builder.build()));
        };
    add(
        "parallelogram",
        AreaShape::Parallelogram(parallelogram),
        false,
        SphereSampling::Area,
        vec![parallelogram.into()],
    );
    add(
        "two-sided triangle",
        AreaShape::Triangle(triangle),
        true,
        SphereSampling::Area,
        vec![triangle.into()],
    );
    add(
        "disc",
        AreaShape::Disc(disc),
        false,
        SphereSampling::Area,
        vec![disc.into()],
    );
    add(
        "sphere by its cone",
        AreaShape::Sphere(sphere),
        false,
        SphereSampling::Cone,
        vec![sphere.into()],
    );
    add(
        "sphere by area",
        AreaShape::Sphere(sphere),
        false,
        SphereSampling::Area,
        vec![sphere.into()],
    );
    let mesh = TriangleSet::new(vec![triangle, second]).expect("triangles");
    add(
        "mesh",
        AreaShape::Mesh(mesh),
        true,
        SphereSampling::Area,
        vec![triangle.into(), second.into()],
    );
    made
}

#[test]
fn a_light_samples_density_is_the_density_its_point_is_weighed_with_when_a_ray_finds_it() {
    let mut rng = stream_rng(31, &[]);
    for (name, light, geometry) in lights() {
        let mut compared = 0;
        for _ in 0..4000 {
            // Shading points 0.1 to 3 from the light's middle, on every side of it.
            let x = (0.1 + 2.9 * rng.unit_f32()) * uniform_direction(&mut rng);
            let mut samples = SampleStream::independent(&mut rng);
            let Some(sample) = light.sample_incident(x, &mut samples) else {
                continue;
            };
            assert!(
                sample.pdf.is_finite() && sample.pdf > 0.0,
                "{name}: {sample:?}"
            );
            let Some(hit) = geometry.intersect(&Ray::new(x, sample.direction)) else {
                continue;
            };
            // A point behind another part of the light is not what the ray finds.
            if (hit.point - sample.point).length() > 1e-4 {
                continue;
            }
            let density =
                light.density_toward(x, sample.direction, hit.point, hit.geometric_normal);
            let cos = sample.direction.dot(hit.geometric_normal);
            assert!(
                close(density, sample.pdf, cos),
                "{name} from {x}: a ray toward the light sample's point is weighed with density \
                 {density}, expected the sample's {} (relative {:.1e})",
                sample.pdf,
                tolerance(cos)
            );
            let (w_light, w_lobe) = weights(light.sample_count(), sample.pdf, density, &mut rng);
            assert!(
                (w_light + w_lobe - 1.0).abs() <= tolerance(cos),
                "{name}: the weights of one direction sum to {}, expected 1",
                w_light + w_lobe
            );
            compared += 1;
        }
        assert!(
            compared > 1000,
            "{name}: only {compared} light samples seen by a ray"
        );
    }
}

/// The power heuristic's two weights of one direction that the light drew with `light_pdf` and a
/// ray found with the light's `density`, against a lobe density drawn at random.
fn weights(count: u32, light_pdf: f32, density: f32, rng: &mut StreamRng) -> (f32, f32) {
    let lobe = 10.0_f32.powf(4.0 * rng.unit_f32() - 2.0);
    (
        power_heuristic(count, light_pdf, 1, lobe),
        power_heuristic(1, lobe, count, density),
    )
}

/// A hit at the origin whose normals are `normal`, with its shading normal tilted by `tilt`.
fn hit_with(normal: Vec3, tilt: Vec3) -> Hit {
    Hit {
        t: 1.0,
        point: Vec3::ZERO,
        geometric_normal: normal,
        shading_normal: (normal + tilt).normalize(),
        uv: Vec2::ZERO,
        primitive: 0,
        material: 0,
    }
}

fn check_lobe_sample(what: &str, sample: LobeSample, hit: &Hit, density: f32, f: Vec3) {
    let cos = sample.direction.dot(hit.shading_normal);
    assert!(
        sample.direction.is_finite() && sample.weight.is_finite() && sample.density > 0.0,
        "{what}: {sample:?}"
    );
    assert!(
        sample.direction.dot(hit.geometric_normal) > 0.0 && cos > 0.0,
        "{what}: {sample:?} leaves below the surface"
    );
    assert!(
        close(sample.density, density, cos),
        "{what}: drawn with density {}, expected the lobe's density of its direction {density}",
        sample.density
    );
    let expected = f * cos / density;
    for c in 0..3 {
        assert!(
            close(sample.weight[c], expected[c], cos),
            "{what}: weight {}, expected f·cos θ / p = {expected}",
            sample.weight
        );
    }
}

#[test]
fn a_lobe_samples_density_and_weight_are_the_lobes_own_for_its_direction() {
    let mut rng = stream_rng(32, &[]);
    let albedo = Vec3::new(0.8, 0.5, 0.2);
    let metal = RoughMetal {
        mirror: Mirror::new(Vec3::new(0.9, 0.7, 0.4)).expect("a reflectance"),
        ggx: Ggx::new(0.3).expect("a roughness"),
    };
    let mut drawn = [0; 2];
    for _ in 0..20_000 {
        let normal = uniform_direction(&mut rng);
        let hit = hit_with(normal, 0.1 * uniform_direction(&mut rng));
        let wo = uniform_direction(&mut rng);
        let wo = if wo.dot(normal) < 0.0 { -wo } else { wo };
        let u = Vec2::new(rng.unit_f32(), rng.unit_f32());
        if let Some(sample) = sample_diffuse(&hit, albedo, u) {
            let f = albedo * std::f32::consts::FRAC_1_PI;
            check_lobe_sample(
                "diffuse",
                sample,
                &hit,
                diffuse_density(&hit, sample.direction),
                f,
            );
            drawn[0] += 1;
        }
        if wo.dot(hit.shading_normal) > 0.0
            && let Some(sample) = sample_glossy(&metal, &hit, wo, u)
        {
            let f = glossy_reflectance(&metal, &hit, wo, sample.direction);
            let density = glossy_density(&metal, &hit, wo, sample.direction);
            check_lobe_sample("glossy", sample, &hit, density, f);
            drawn[1] += 1;
        }
    }
    assert!(
        drawn.iter().all(|&n| n > 15_000),
        "samples drawn: {drawn:?}"
    );
}

#[test]
fn lobes_at_the_ends_of_the_unit_square_and_at_grazing_angles_stay_finite() {
    let metal = RoughMetal {
        mirror: Mirror::new(Vec3::ONE).expect("a reflectance"),
        ggx: Ggx::new(1e-3).expect("a roughness"),
    };
    let ends = [0.0, 0.5, ONE_MINUS_EPSILON];
    let normal = Vec3::new(0.0, 0.0, 1.0);
    for tilt in [Vec3::ZERO, Vec3::new(0.3, 0.0, 0.0)] {
        let hit = hit_with(normal, tilt);
        for wo in [
            normal,
            Vec3::new(1.0, 0.0, 1e-7).normalize(),
            Vec3::new(-1.0, 0.0, 1e-3).normalize(),
        ] {
            for x in ends {
                for y in ends {
                    let u = Vec2::new(x, y);
                    for sample in [
                        sample_diffuse(&hit, Vec3::ONE, u),
                        sample_glossy(&metal, &hit, wo, u),
                    ]
                    .into_iter()
                    .flatten()
                    {
                        assert!(
                            sample.direction.is_finite()
                                && sample.weight.is_finite()
                                && sample.density.is_finite()
                                && sample.density > 0.0,
                            "u = {u}, wo = {wo}: {sample:?}"
                        );
                    }
                    let d = wo;
                    for value in [
                        diffuse_density(&hit, d),
                        glossy_density(&metal, &hit, wo, d),
                        glossy_reflectance(&metal, &hit, wo, d).max_element(),
                    ] {
                        assert!(value.is_finite() && value >= 0.0, "wo = {wo}: {value}");
                    }
                }
            }
        }
    }
}

#[test]
fn a_light_seen_edge_on_or_from_its_back_is_never_weighed_with_a_non_finite_density() {
    for (name, light, _) in lights() {
        for (x, direction, y, normal) in [
            // Edge-on: the direction in the light's plane.
            (
                Vec3::new(-2.0, 0.0, 0.0),
                Vec3::X,
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::Y,
            ),
            // From behind a one-sided light.
            (Vec3::new(0.0, -1.0, 0.0), Vec3::Y, Vec3::ZERO, Vec3::Y),
            // The shading point on the light itself.
            (Vec3::ZERO, Vec3::Y, Vec3::ZERO, Vec3::Y),
        ] {
            let density = light.density_toward(x, direction, y, normal);
            assert!(density.is_finite() && density >= 0.0, "{name}: {density}");
        }
    }
}
