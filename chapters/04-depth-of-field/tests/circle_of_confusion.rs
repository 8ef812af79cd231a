//! The circle of confusion, measured from images against its closed form.
//!
//! A point at depth `s`, with the focal plane at `s_f`, spreads over a disc of diameter
//! `2r·|s − s_f|/s` on the focal plane. Rendered through the thin lens, an emissive disc facing
//! the camera is its pinhole image convolved with that circle (a uniform disc of radius `ρ`), and
//! the second moments of a convolution add: the image's moment about its centre exceeds the
//! pinhole image's by `ρ²/2` (a uniform disc of radius `ρ` has `E[|x|²] = ρ²/2`). Measuring both
//! images the same way cancels what the pixels do to a sharp disc, so the diameter is
//! `2·√(2·(M_lens − M_pinhole))`.
//!
//! The images are 256 pixels wide (so a blur spans tens of pixels), of which the central 64 × 64
//! that hold the blur are rendered, at 64 samples per pixel. Over five seeds the measured
//! diameters scatter by about 0.35 % of their size and show no bias; the tolerance, 1.5 % plus
//! 0.15 px, is about four of those standard deviations. The depths lie in front of the focal
//! plane and behind it; on it the blur is zero at any aperture.

use ch03_antialiasing::film::FilteredFilm;
use ch03_antialiasing::filter::{AnyFilter, BoxFilter};
use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::pinhole::Pinhole;
use ch04_depth_of_field::lens::LensSampler;
use ch04_depth_of_field::thin_lens::ThinLens;
use drt_common::accel::GeometryBuilder;
use drt_common::cli::Progress;
use drt_common::integrator::Whitted;
use drt_common::light::{Background, PointLight};
use drt_common::material::{Emissive, WhittedMaterial};
use drt_common::output::LinearImage;
use drt_common::render::{Film, PixelRect, RenderSettings, render};
use drt_common::sampler::{Dimensions, Sampler};
use drt_common::shapes::Disc;
use drt_common::world::World;
use glam::{DVec2, UVec2, Vec3};

const SIZE: u32 = 256;
const FOV: f32 = 40.0;
const FOCUS: f32 = 4.0;
const SPP: u32 = 64;
/// The blur stays within the central `CROP × CROP` pixels, the only ones rendered.
const CROP: u32 = 64;

/// Pixels per unit length on the plane at depth `s`, for the pinhole of [`camera`].
fn pixels_per_unit(s: f32) -> f64 {
    f64::from(SIZE) / (2.0 * f64::from(s) * f64::from((FOV.to_radians() / 2.0).tan()))
}

fn camera(aperture: f32) -> ThinLens {
    let pinhole = Pinhole::new(
        Vec3::ZERO,
        Vec3::new(0.0, 0.0, -FOCUS),
        Vec3::Y,
        FOV,
        UVec2::splat(SIZE),
    )
    .expect("a valid pinhole");
    ThinLens::new(pinhole, aperture, LensSampler::Concentric).expect("a valid lens")
}

/// The image of an emissive disc of radius `radius` at depth `depth` on the axis, facing the
/// camera, through a lens of radius `aperture`.
fn image(depth: f32, radius: f32, aperture: f32) -> LinearImage {
    let mut builder = GeometryBuilder::new();
    let disc = Disc::new(Vec3::new(0.0, 0.0, -depth), Vec3::Z, radius).expect("a disc");
    builder.push(disc, 0);
    let lamp = Emissive::new(Vec3::ONE).expect("a lamp");
    let world = World::<(WhittedMaterial, PointLight)>::new(
        builder.build(),
        vec![lamp.into()],
        Vec::new(),
        Background::BLACK,
        0,
    )
    .expect("a world");
    let pattern = PatternName::Stratified.build(SPP, 1).expect("a square");
    let sampler = Sampler::new(pattern, Dimensions::Sobol).expect("a sampler");
    let mut film = FilteredFilm::new(UVec2::splat(SIZE), AnyFilter::Box(BoxFilter::default()));
    let corner = UVec2::splat((SIZE - CROP) / 2);
    let crop = PixelRect {
        min: corner,
        max: corner + CROP,
    };
    let settings = RenderSettings::new(11).with_crop(crop);
    render(
        &camera(aperture),
        &sampler,
        &mut film,
        &Whitted(&world),
        &settings,
        &Progress::hidden(),
    )
    .expect("valid settings");
    film.image()
}

/// The second moment `E[|x − μ|²]` of the image's intensity about its centroid, in px², with
/// pixels at their centres.
fn second_moment(image: &LinearImage) -> f64 {
    let mut weight = 0.0;
    let mut first = DVec2::ZERO;
    let mut second = 0.0;
    for y in 0..image.height() {
        for x in 0..image.width() {
            let w = f64::from(image.get(x, y).x);
            let centre = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
            weight += w;
            first += w * centre;
            second += w * centre.length_squared();
        }
    }
    let mean = first / weight;
    second / weight - mean.length_squared()
}

/// The measured and the predicted circle-of-confusion diameter in pixels, for an emitter whose
/// pinhole image has radius `image_radius` px, at `depth`, through `aperture`. The pinhole's
/// image of the same emitter, measured the same way, is the moment subtracted: what pixels do to
/// a sharp disc cancels.
fn diameters(depth: f32, aperture: f32, image_radius: f64) -> (f64, f64) {
    let radius = (image_radius / pixels_per_unit(depth)) as f32;
    let blurred = second_moment(&image(depth, radius, aperture));
    let sharp = second_moment(&image(depth, radius, 0.0));
    let measured = 2.0 * (2.0 * (blurred - sharp)).max(0.0).sqrt();
    let on_focal_plane = f64::from(aperture) * f64::from((depth - FOCUS).abs()) / f64::from(depth);
    (measured, 2.0 * on_focal_plane * pixels_per_unit(FOCUS))
}

#[test]
fn the_blur_of_an_emitter_off_focus_has_the_predicted_diameter() {
    let aperture = 0.2;
    for depth in [2.0, 3.0, 6.0, 12.0] {
        let (measured, predicted) = diameters(depth, aperture, 4.0);
        let tolerance = 0.015 * predicted + 0.15;
        assert!(
            (measured - predicted).abs() < tolerance,
            "depth {depth}: circle of confusion diameter: expected {predicted:.3} ± \
             {tolerance:.3} px, got {measured:.3} px"
        );
    }
}

#[test]
fn an_emitter_on_the_focal_plane_stays_sharp_at_any_aperture() {
    let pinhole = second_moment(&image(FOCUS, (2.0 / pixels_per_unit(FOCUS)) as f32, 0.0));
    for aperture in [0.05, 0.5, 2.0] {
        let (measured, predicted) = diameters(FOCUS, aperture, 2.0);
        assert_eq!(
            predicted, 0.0,
            "aperture {aperture}: predicted diameter on the focal plane"
        );
        assert!(
            measured < 0.15,
            "aperture {aperture}: blur diameter on the focal plane: expected below 0.15 px, \
             got {measured:.3} px"
        );
        let lens = second_moment(&image(
            FOCUS,
            (2.0 / pixels_per_unit(FOCUS)) as f32,
            aperture,
        ));
        assert!(
            (lens - pinhole).abs() < 0.02 * pinhole,
            "aperture {aperture}: second moment of the image: expected the pinhole's \
             {pinhole:.4} ± 2 % ({:.4}) px², got {lens:.4} px²",
            0.02 * pinhole
        );
    }
}
