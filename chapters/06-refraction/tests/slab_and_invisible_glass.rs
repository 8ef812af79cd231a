//! Closed forms through whole paths: a lossless slab at normal incidence transmits
//! `2η/(η² + 1)` of the light behind it, summed over its internal reflections, however thin;
//! glass of index 1 is invisible; and radiance is not rescaled where it crosses a boundary.

use ch03_antialiasing::pinhole::Pinhole;
use ch06_refraction::choice::RayChoice;
use ch06_refraction::dielectric::{Dielectric, FresnelModel};
use ch06_refraction::integrator::{GlassIntegrator, Termination, Tracing};
use ch06_refraction::material::GlassMaterial;
use drt_common::accel::GeometryBuilder;
use drt_common::camera::{Camera, CameraSample};
use drt_common::geometry::Ray;
use drt_common::light::{Background, PointLight};
use drt_common::material::{Emissive, WhittedMaterial};
use drt_common::render::Integrator;
use drt_common::rng::stream_rng;
use drt_common::sampler::SampleStream;
use drt_common::shapes::{Parallelogram, Sphere};
use drt_common::world::World;
use glam::{UVec2, Vec2, Vec3};
use statrs::distribution::{Binomial, DiscreteCDF};

const ETA: f32 = 1.5;

/// A slab of glass `thickness` thick below `z = 0`, 40 wide, in front of an emitter of radiance 1
/// facing it at `z = −3`; black behind the camera.
fn slab(thickness: f32) -> World<(GlassMaterial, PointLight)> {
    let glass = Dielectric::new(ETA, FresnelModel::Exact).expect("glass");
    let light = WhittedMaterial::from(Emissive::new(Vec3::ONE).expect("an emitter"));
    let mut builder = GeometryBuilder::new();
    let corner = |z: f32| Vec3::new(-20.0, -20.0, z);
    // Front face: normal +z; back face: normal −z; both outward.
    let front = Parallelogram::new(
        corner(0.0),
        Vec3::new(20.0, -20.0, 0.0),
        Vec3::new(-20.0, 20.0, 0.0),
    );
    let z = -thickness;
    let back = Parallelogram::new(
        corner(z),
        Vec3::new(-20.0, 20.0, z),
        Vec3::new(20.0, -20.0, z),
    );
    builder.push(front.expect("front"), 0);
    builder.push(back.expect("back"), 0);
    let emitter = Parallelogram::new(
        corner(-3.0),
        Vec3::new(20.0, -20.0, -3.0),
        Vec3::new(-20.0, 20.0, -3.0),
    );
    builder.push(emitter.expect("emitter"), 1);
    let materials = vec![GlassMaterial::from(glass), GlassMaterial::from(light)];
    World::new(
        builder.build(),
        materials,
        Vec::new(),
        Background::BLACK,
        256,
    )
    .expect("a world")
}

/// `2η/(η² + 1)`: `T²/(1 − R²)` with `R = ((η − 1)/(η + 1))²`, `T = 1 − R`.
fn transmitted() -> f64 {
    let eta = f64::from(ETA);
    2.0 * eta / (eta * eta + 1.0)
}

#[test]
fn the_ray_tree_through_a_slab_sums_its_internal_reflections_exactly() {
    for thickness in [0.5, 1e-4] {
        let world = slab(thickness);
        let integrator = GlassIntegrator::new(&world, Tracing::Both, Termination::Depth);
        let ray = Ray::new(Vec3::new(0.3, -0.2, 5.0), -Vec3::Z);
        let mut rng = stream_rng(1, &[0]);
        let value = integrator
            .radiance(&ray, &mut SampleStream::independent(&mut rng))
            .x;
        assert!(
            (f64::from(value) - transmitted()).abs() < 1e-5,
            "thickness {thickness}: the ray tree's radiance through the slab: expected \
             2η/(η² + 1) = {:.6} ± 1e-5, got {value}",
            transmitted()
        );
    }
}

#[test]
fn the_fresnel_choice_through_a_slab_reaches_the_light_as_often_as_it_transmits() {
    // Each path ends on the emitter (1) or in the black (0): a binomial count, tested two-sided
    // at 0.001.
    for (seed, thickness) in [(2u64, 0.5f32), (3, 1e-4)] {
        let world = slab(thickness);
        let fresnel = Tracing::Choose(RayChoice::Fresnel);
        let integrator = GlassIntegrator::new(&world, fresnel, Termination::Roulette);
        let ray = Ray::new(Vec3::new(0.3, -0.2, 5.0), -Vec3::Z);
        let mut rng = stream_rng(seed, &[0]);
        let n = 20_000u64;
        let mut lit = 0;
        for _ in 0..n {
            let value = integrator
                .radiance(&ray, &mut SampleStream::independent(&mut rng))
                .x;
            assert!(
                value == 0.0 || value == 1.0,
                "thickness {thickness}: expected a path's radiance 0 or 1, got {value}"
            );
            lit += u64::from(value == 1.0);
        }
        let binomial = Binomial::new(transmitted(), n).expect("a binomial");
        let (below, above) = (binomial.cdf(lit), binomial.sf(lit.saturating_sub(1)));
        assert!(
            below > 5e-4 && above > 5e-4,
            "thickness {thickness}: paths reaching the light: expected both tails of \
             Binomial({n}, {:.5}) above 5e-4 (two-sided α = 0.001), got {lit} of {n}, \
             P(X ≤ {lit}) = {below:.2e}, P(X ≥ {lit}) = {above:.2e}",
            transmitted()
        );
    }
}

#[test]
fn glass_of_index_one_is_invisible() {
    // An emissive quad, lit by its own colour in stripes, seen through a sphere of η = 1 and
    // without it: the same image to within rounding of the straight-through directions.
    let render = |with_sphere: bool| {
        let mut builder = GeometryBuilder::new();
        let colours = [
            Vec3::new(1.0, 0.2, 0.1),
            Vec3::new(0.1, 0.8, 0.3),
            Vec3::new(0.2, 0.3, 1.0),
        ];
        let mut materials = Vec::new();
        for (i, colour) in colours.iter().enumerate() {
            let x = -1.5 + i as f32;
            let stripe = Parallelogram::new(
                Vec3::new(x, -1.5, -2.0),
                Vec3::new(x + 1.0, -1.5, -2.0),
                Vec3::new(x, 1.5, -2.0),
            );
            builder.push(stripe.expect("a stripe"), i as u32);
            materials.push(GlassMaterial::from(WhittedMaterial::from(
                Emissive::new(*colour).expect("emitter"),
            )));
        }
        materials.push(GlassMaterial::from(
            Dielectric::new(1.0, FresnelModel::Exact).expect("η = 1"),
        ));
        if with_sphere {
            builder.push(
                Sphere::new(Vec3::new(0.1, 0.0, 0.0), 0.9).expect("sphere"),
                3,
            );
        }
        let world: World<(GlassMaterial, PointLight)> = World::new(
            builder.build(),
            materials,
            Vec::new(),
            Background::BLACK,
            64,
        )
        .expect("a world");
        let fresnel = Tracing::Choose(RayChoice::Fresnel);
        let integrator = GlassIntegrator::new(&world, fresnel, Termination::Roulette);
        let camera = Pinhole::new(
            Vec3::new(0.0, 0.0, 4.0),
            -4.0 * Vec3::Z,
            Vec3::Y,
            30.0,
            UVec2::splat(16),
        )
        .expect("camera");
        let mut rng = stream_rng(5, &[0]);
        (0..16 * 16)
            .map(|i| {
                let film = Vec2::new((i % 16) as f32 + 0.5, (i / 16) as f32 + 0.5);
                let ray = camera.generate_ray(&CameraSample::at_film(film));
                integrator.radiance(&ray, &mut SampleStream::independent(&mut rng))
            })
            .collect::<Vec<_>>()
    };
    let (with, without) = (render(true), render(false));
    let differing = with
        .iter()
        .zip(&without)
        .filter(|(a, b)| (**a - **b).abs().max_element() > 1e-6)
        .count();
    assert_eq!(
        differing,
        0,
        "pixels of 256 that differ by more than 1e-6 with the η = 1 sphere and without it, the \
         first (with, without): {:?}",
        with.iter()
            .zip(&without)
            .find(|(a, b)| (**a - **b).abs().max_element() > 1e-6)
    );
}

#[test]
fn radiance_crossing_a_boundary_is_not_scaled_by_the_squared_ratio_of_indices() {
    // An emitter of radiance 1 inside a glass ball, seen straight through its centre: the ray
    // enters the glass (carrying T = 1 − R of what lies beyond) and meets the emitter. Without a
    // (η_t/η_i)² factor the pixel is T = 0.96 for η = 1.5; with one it would be 0.96·(1.5)² or
    // 0.96/(1.5)².
    let glass = Dielectric::new(ETA, FresnelModel::Exact).expect("glass");
    let light = WhittedMaterial::from(Emissive::new(Vec3::ONE).expect("an emitter"));
    let mut builder = GeometryBuilder::new();
    builder.push(Sphere::new(Vec3::ZERO, 1.0).expect("the ball"), 0);
    builder.push(Sphere::new(Vec3::ZERO, 0.3).expect("the emitter"), 1);
    let materials = vec![GlassMaterial::from(glass), GlassMaterial::from(light)];
    let world: World<(GlassMaterial, PointLight)> = World::new(
        builder.build(),
        materials,
        Vec::new(),
        Background::BLACK,
        16,
    )
    .expect("a world");
    let integrator = GlassIntegrator::new(&world, Tracing::Both, Termination::Depth);
    let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
    let mut rng = stream_rng(4, &[0]);
    let value = integrator
        .radiance(&ray, &mut SampleStream::independent(&mut rng))
        .x;
    assert!(
        (value - 0.96).abs() < 1e-6,
        "the emitter seen through the glass ball: expected T = 0.96 ± 1e-6, got {value}"
    );
}
