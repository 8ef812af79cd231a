//! The closed furnace: the camera inside a sphere whose surface both emits `L_e` everywhere (on
//! its inside too) and reflects diffusely with albedo `a`. Every direction sees
//! `L = L_e + a·L`, so `L = L_e / (1 − a)`; with the depth cap at `d`, the paths counted are the
//! emission at vertices `0…d` and the light arriving straight from the sphere at vertex `d`:
//! `L_e·(1 − a^(d+2)) / (1 − a)`. The sphere is also an area light, so that all three estimators
//! are tested: the lobe's rays alone, light samples, and the two weighed.
//!
//! Without roulette, the lobe-only estimator's every path is exact (each diffuse bounce weighs
//! exactly `a`), up to rounding; the light-sampled estimators and roulette are random, and their
//! mean over `N` samples per direction is tested against the expectation with its standard error,
//! at α = 10⁻⁴ for each of the directions together (Šidák), within the rounding of a path's sum.
//!
//! The furnace's shading points lie on its light, so rays that graze the wall meet it again a
//! short way off, from an origin offset off the surface: the ray the lobe drew and the path a
//! light sample would draw differ there by the offset, and MIS weighs them slightly apart. The
//! light so lost was measured at 5·10⁻⁶ of the total (2·10⁶ draws of one bounce at albedo ½),
//! inside the rounding term; weighed with `y − x` instead of the ray's own direction, it was
//! 4·10⁻⁵, and the test failed.

use ch06_refraction::choice::RayChoice;
use ch06_refraction::surface::Onward;
use ch08_area_lights::area_light::{AreaLight, SphereSampling};
use ch08_area_lights::area_shape::AreaShape;
use ch08_area_lights::scene_light::SceneLight;
use ch09_path_tracing::estimator::Estimator;
use ch09_path_tracing::integrator::{PathIntegrator, PathSettings};
use ch09_path_tracing::lobes::{diffuse_density, sample_diffuse};
use ch09_path_tracing::scattering::{Lobe, LobeSample, Scattering};
use drt_common::accel::GeometryBuilder;
use drt_common::geometry::{Hit, Ray};
use drt_common::light::Background;
use drt_common::material::{Material, Scatter};
use drt_common::render::Integrator;
use drt_common::rng::{StreamRng, stream_rng};
use drt_common::sampler::SampleStream;
use drt_common::shapes::Sphere;
use drt_common::stats::sidak_alpha;
use drt_common::world::World;
use glam::Vec3;
use statrs::distribution::{ContinuousCDF, Normal};

/// The furnace's wall: it emits `radiance` on both sides and reflects with `albedo`; it is the
/// world's light number 0.
#[derive(Debug, Clone, Copy, PartialEq)]
struct GlowingWall {
    albedo: f32,
    radiance: Vec3,
}

impl Material for GlowingWall {
    fn emitted(&self, _hit: &Hit, _wo: Vec3) -> Vec3 {
        self.radiance
    }

    fn gathers_light(&self) -> bool {
        true
    }

    fn brdf(&self, _hit: &Hit, _wo: Vec3, _wi: Vec3) -> Vec3 {
        Vec3::splat(self.albedo * std::f32::consts::FRAC_1_PI)
    }

    fn scatter(&self, _hit: &Hit, _wo: Vec3, _rng: &mut StreamRng) -> Option<Scatter> {
        None
    }
}

impl Scattering for GlowingWall {
    fn lobe(&self) -> Lobe {
        Lobe::Smooth
    }

    fn light(&self) -> Option<usize> {
        Some(0)
    }

    fn reflectance(&self, hit: &Hit, wo: Vec3, wi: Vec3) -> Vec3 {
        self.brdf(hit, wo, wi)
    }

    fn lobe_density(&self, hit: &Hit, _wo: Vec3, wi: Vec3) -> f32 {
        diffuse_density(hit, wi)
    }

    fn sample_lobe(
        &self,
        hit: &Hit,
        _wo: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> Option<LobeSample> {
        sample_diffuse(hit, Vec3::splat(self.albedo), samples.next_2d())
    }

    fn follow_singular(
        &self,
        _hit: &Hit,
        _direction: Vec3,
        _choice: RayChoice,
        _samples: &mut SampleStream<'_>,
    ) -> Option<Onward> {
        None
    }
}

const EMITTED: f32 = 0.75;
const MAX_DEPTH: u32 = 12;
const DIRECTIONS: u32 = 32;
const SAMPLES: u32 = 1000;

fn furnace(albedo: f32) -> World<(GlowingWall, SceneLight)> {
    let sphere = Sphere::new(Vec3::new(0.3, -0.2, 0.1), 2.0).expect("a sphere");
    let mut shapes = GeometryBuilder::new();
    shapes.push(sphere, 0);
    let light = AreaLight::new(
        AreaShape::Sphere(sphere),
        Vec3::splat(EMITTED),
        true,
        1,
        // By area: the shading points lie on the light's own sphere, where chapter 08's cone
        // (drawn from outside a sphere light, which reflects nothing) has no meaning.
        SphereSampling::Area,
    )
    .expect("a light");
    let wall = GlowingWall {
        albedo,
        radiance: Vec3::splat(EMITTED),
    };
    World::new(
        shapes.build(),
        vec![wall],
        vec![SceneLight::Area(light)],
        Background::BLACK,
        MAX_DEPTH,
    )
    .expect("a world")
}

/// The expected radiance of every direction: `L_e·(1 − a^(d+2)) / (1 − a)`.
fn expected(albedo: f32) -> f64 {
    let a = f64::from(albedo);
    let terms = MAX_DEPTH as i32 + 2;
    if a == 0.0 {
        f64::from(EMITTED)
    } else {
        f64::from(EMITTED) * (1.0 - a.powi(terms)) / (1.0 - a)
    }
}

/// For each of a spread of directions from the centre: the mean and the standard error of the
/// mean of its `SAMPLES` estimates (of the red channel; the three are equal).
fn estimates(albedo: f32, settings: PathSettings) -> Vec<(f64, f64)> {
    let world = furnace(albedo);
    let integrator = PathIntegrator::new(&world, settings);
    (0..DIRECTIONS)
        .map(|i| {
            // A Fibonacci spiral of directions over the sphere.
            let z = 1.0 - (2.0 * i as f32 + 1.0) / DIRECTIONS as f32;
            let phi = i as f32 * 2.399_963;
            let r = (1.0 - z * z).sqrt();
            let ray = Ray::new(Vec3::ZERO, Vec3::new(r * phi.cos(), r * phi.sin(), z));
            let mut rng = stream_rng(9, &[u64::from(i)]);
            let values: Vec<f64> = (0..SAMPLES)
                .map(|_| {
                    let mut samples = SampleStream::independent(&mut rng);
                    let radiance = integrator.radiance(&ray, &mut samples);
                    assert!(radiance.is_finite(), "a non-finite radiance {radiance}");
                    f64::from(radiance.x)
                })
                .collect();
            let n = f64::from(SAMPLES);
            let mean = values.iter().sum::<f64>() / n;
            let variance = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
            (mean, (variance / n).sqrt())
        })
        .collect()
}

/// Each direction's mean is within `z·SE` of the expectation, `z` the two-sided normal quantile
/// of α = 10⁻⁴ Šidák-corrected over the directions, plus the rounding of a path's sum: about
/// four roundings of relative size ε at each of its `d + 2` terms.
fn assert_furnace(albedo: f32, settings: PathSettings) {
    let expected = expected(albedo);
    let alpha = sidak_alpha(1e-4, DIRECTIONS);
    let z = Normal::standard().inverse_cdf(1.0 - alpha / 2.0);
    let rounding = 4.0 * f64::from(MAX_DEPTH + 2) * f64::from(f32::EPSILON) * expected;
    for (i, (mean, error)) in estimates(albedo, settings).into_iter().enumerate() {
        let bound = z * error + rounding;
        assert!(
            (mean - expected).abs() <= bound,
            "albedo {albedo}, {settings:?}, direction {i}: expected {expected:.6} ± {bound:.2e}, \
             got {mean:.6}"
        );
    }
}

fn settings(estimator: Estimator, roulette_depth: Option<u32>) -> PathSettings {
    PathSettings {
        estimator,
        choice: RayChoice::Fresnel,
        roulette_depth,
    }
}

#[test]
fn every_estimator_sees_the_furnace_as_emission_over_one_minus_albedo() {
    for estimator in Estimator::ALL {
        for albedo in [0.0, 0.5, 0.8] {
            assert_furnace(albedo, settings(estimator, None));
        }
    }
}

#[test]
fn roulette_keeps_the_furnace_unbiased() {
    for estimator in Estimator::ALL {
        assert_furnace(0.8, settings(estimator, Some(0)));
        assert_furnace(0.8, settings(estimator, Some(3)));
    }
}

#[test]
fn the_lobe_alone_sees_the_furnace_exactly_without_roulette() {
    // Every diffuse bounce weighs exactly a: no path differs from another but by rounding.
    for albedo in [0.0, 0.5, 0.8] {
        for (mean, error) in estimates(albedo, settings(Estimator::Bsdf, None)) {
            let relative = (mean - expected(albedo)).abs() / expected(albedo);
            let rounding = 4.0 * f64::from(MAX_DEPTH + 2) * f64::from(f32::EPSILON);
            assert!(
                relative <= rounding && error <= rounding * expected(albedo),
                "albedo {albedo}: expected {} exactly (relative {rounding:.1e}), got {mean} ± \
                 {error:.1e}",
                expected(albedo)
            );
        }
    }
}
