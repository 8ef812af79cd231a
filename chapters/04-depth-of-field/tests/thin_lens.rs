//! The thin lens as the lecture builds it: `r = 0` is the pinhole, bit for bit; every ray of one
//! film point meets the focal plane at the pinhole's `h`; lens points fill the aperture
//! uniformly (`E[ρ²] = r²/2`, which a disc sampler without its square root misses); the rim and
//! the centre of the disc, and apertures far larger than the focal length, give finite rays.

use ch03_antialiasing::pinhole::Pinhole;
use ch04_depth_of_field::lens::LensSampler;
use ch04_depth_of_field::thin_lens::{LensError, ThinLens};
use drt_common::camera::{Camera, CameraSample};
use drt_common::rng::{ONE_MINUS_EPSILON, UnitInterval, stream_rng};
use glam::{UVec2, Vec2, Vec3};

fn pinhole() -> Pinhole {
    Pinhole::new(
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::new(0.3, -0.2, -2.5),
        Vec3::Y,
        50.0,
        UVec2::new(64, 48),
    )
    .expect("a valid pinhole")
}

fn sample(film: Vec2, lens: Vec2) -> CameraSample {
    CameraSample {
        film,
        lens,
        time: 0.0,
    }
}

#[test]
fn a_closed_aperture_is_the_pinhole_bit_for_bit() {
    let lens = ThinLens::new(pinhole(), 0.0, LensSampler::Concentric).expect("a lens");
    assert!(
        !lens.dimensions().lens,
        "a closed aperture: expected no lens dimension, got one"
    );
    let mut rng = stream_rng(1, &[]);
    for _ in 0..1000 {
        let s = sample(rng.unit_pair() * Vec2::new(64.0, 48.0), rng.unit_pair());
        let (a, b) = (lens.generate_ray(&s), pinhole().generate_ray(&s));
        assert_eq!(
            (a.origin, a.direction),
            (b.origin, b.direction),
            "(origin, direction) of the closed lens (left) and the pinhole (right) at {s:?}"
        );
    }
}

#[test]
fn every_lens_sample_of_a_film_point_meets_the_focal_plane_at_its_focal_point() {
    let p = pinhole();
    let axis = p.focal().normalize();
    let plane_offset = (p.origin() + p.focal()).dot(axis);
    let mut rng = stream_rng(2, &[]);
    for aperture in [0.01, 0.5, 3.0] {
        for sampler in LensSampler::ALL {
            let lens = ThinLens::new(p, aperture, sampler).expect("a lens");
            assert!(
                lens.dimensions().lens,
                "{sampler}, aperture {aperture}: expected a lens dimension, got none"
            );
            for _ in 0..200 {
                let film = rng.unit_pair() * Vec2::new(64.0, 48.0);
                let h = lens.focal_point(film);
                assert!(
                    (h.dot(axis) - plane_offset).abs() < 1e-5,
                    "{sampler}, aperture {aperture}, film {film}: the focal point's offset along \
                     the axis: expected the focal plane's {plane_offset} ± 1e-5, got {} (h = {h})",
                    h.dot(axis)
                );
                for _ in 0..8 {
                    let ray = lens.generate_ray(&sample(film, rng.unit_pair()));
                    // Where the ray crosses the focal plane.
                    let t = (plane_offset - ray.origin.dot(axis)) / ray.direction.dot(axis);
                    let crossing = ray.at(t);
                    assert!(
                        (crossing - h).length() < 1e-5 * (1.0 + h.length()),
                        "{sampler}, aperture {aperture}, film {film}: where the ray crosses the \
                         focal plane: expected h = {h} within {:.2e}, got {crossing} ({:.2e} away)",
                        1e-5 * (1.0 + h.length()),
                        (crossing - h).length()
                    );
                }
            }
        }
    }
}

#[test]
fn lens_points_fill_the_aperture_uniformly_and_the_naive_disc_does_not() {
    let p = pinhole();
    let radius = 0.25;
    let n = 100_000;
    // ρ²/r² of a uniform point of the disc has mean 1/2 and variance 1/3 − 1/4 = 1/12, so the
    // mean of n has standard deviation √(1/(12n)) ≈ 9.1e-4; 4 of them is a two-sided 6e-5 test.
    let bound = 4.0 * (1.0 / (12.0 * n as f64)).sqrt();
    for sampler in LensSampler::ALL {
        let lens = ThinLens::new(p, radius, sampler).expect("a lens");
        let mut rng = stream_rng(3, &[sampler as u64]);
        let mut sum = 0.0f64;
        for _ in 0..n {
            let offset = lens.lens_point(rng.unit_pair()) - p.origin();
            assert!(
                offset.length() <= radius * (1.0 + 1e-5),
                "{sampler}: distance of the lens point from the centre: expected at most the \
                 radius {radius} (+ 1e-5 relative), got {} (offset {offset})",
                offset.length()
            );
            assert!(
                offset.dot(p.focal()).abs() < 1e-5,
                "{sampler}: the lens point's offset · focal: expected 0 ± 1e-5, \
                 got {} (offset {offset})",
                offset.dot(p.focal())
            );
            sum += f64::from(offset.length_squared() / (radius * radius));
        }
        let mean = sum / f64::from(n);
        let uniform = (mean - 0.5).abs() < bound;
        assert_eq!(
            uniform,
            sampler != LensSampler::Naive,
            "{sampler}: E[ρ²]/r²: expected {} 0.5 ± {bound:.1e}, got {mean:.5}",
            if sampler == LensSampler::Naive {
                "outside"
            } else {
                "within"
            }
        );
    }
}

#[test]
fn the_centre_and_the_rim_of_the_disc_and_huge_apertures_give_finite_rays() {
    let p = pinhole();
    let edges = [0.0, 0.5, ONE_MINUS_EPSILON];
    for aperture in [1e-6, 1.0, 100.0 * p.focal().length()] {
        for sampler in LensSampler::ALL {
            let lens = ThinLens::new(p, aperture, sampler).expect("a lens");
            for (&x, &y) in edges.iter().flat_map(|x| edges.iter().map(move |y| (x, y))) {
                let ray = lens.generate_ray(&sample(Vec2::new(32.0, 24.0), Vec2::new(x, y)));
                assert!(
                    ray.origin.is_finite() && ray.direction.is_finite(),
                    "{sampler} ({x}, {y}), aperture {aperture}: expected a finite ray, got {ray:?}"
                );
                assert!(
                    ray.direction != Vec3::ZERO,
                    "{sampler} ({x}, {y}), aperture {aperture}: expected a non-zero direction, \
                     got {ray:?}"
                );
                // Within the aperture, give or take the rounding of o' = o + … near |o|.
                let offset = (ray.origin - p.origin()).length();
                let rounding = 4.0 * f32::EPSILON * p.origin().abs().max_element();
                let bound = aperture * (1.0 + 1e-5) + rounding;
                assert!(
                    offset <= bound,
                    "{sampler} ({x}, {y}), aperture {aperture}: distance of the ray's origin from \
                     the lens centre: expected at most {bound}, got {offset}"
                );
            }
        }
    }
    let centre = ThinLens::new(p, 1.0, LensSampler::Concentric).expect("a lens");
    let ray = centre.generate_ray(&sample(Vec2::new(32.0, 24.0), Vec2::splat(0.5)));
    assert_eq!(
        ray.origin,
        p.origin(),
        "the concentric map sends (½, ½) to the centre"
    );
}

#[test]
fn a_negative_or_non_finite_aperture_is_refused() {
    for radius in [-1e-9, -1.0, f32::NAN, f32::INFINITY] {
        let e = ThinLens::new(pinhole(), radius, LensSampler::Concentric).unwrap_err();
        assert!(
            matches!(e, LensError::Aperture { .. }),
            "radius {radius}: expected an aperture error, got {e:?}"
        );
        assert!(
            e.to_string().contains("at least 0"),
            "radius {radius}: expected the error to say \"at least 0\", got \"{e}\""
        );
    }
}
