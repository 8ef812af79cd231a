//! The camera sample's lens point and time: drawn from the sampler only for a camera that says
//! it uses them, after the pixel offset and before the integrator's draws.

use drt_common::camera::{Camera, CameraDimensions, CameraSample};
use drt_common::cli::Progress;
use drt_common::geometry::Ray;
use drt_common::glam::Vec3;
use drt_common::render::{RenderSettings, render};
use drt_common::sampler::{Dimensions, Sampler};

use super::films::BoxFilm;
use super::scenes::{Orthographic, Roulette, UniformPattern};

/// The orthographic camera that says it uses `dimensions` and carries the lens point and time
/// in its ray: the origin's z is the lens x, the ray's time its time.
struct Recording {
    dimensions: CameraDimensions,
}

impl Camera for Recording {
    fn generate_ray(&self, sample: &CameraSample) -> Ray {
        Ray::new(sample.film.extend(sample.lens.x), Vec3::NEG_Z).with_time(sample.time)
    }

    fn dimensions(&self) -> CameraDimensions {
        self.dimensions
    }
}

fn image(camera: &impl Camera, sampler: &Sampler<UniformPattern>) -> Vec<Vec3> {
    let mut film = BoxFilm::new(6, 4);
    render(
        camera,
        sampler,
        &mut film,
        &Roulette,
        &RenderSettings::new(3),
        &Progress::hidden(),
    )
    .expect("valid settings");
    film.sums
}

#[test]
fn a_camera_that_uses_neither_draws_nothing_for_them() {
    let sampler =
        Sampler::new(UniformPattern { spp: 4 }, Dimensions::Stratified).expect("4 is a square");
    let pinhole = image(&Orthographic, &sampler);
    let unused = Recording {
        dimensions: CameraDimensions::default(),
    };
    assert_eq!(
        image(&unused, &sampler),
        pinhole,
        "nothing drawn: the same stream"
    );
    for dimensions in [
        CameraDimensions {
            lens: true,
            time: false,
        },
        CameraDimensions {
            lens: false,
            time: true,
        },
    ] {
        let used = image(&Recording { dimensions }, &sampler);
        assert_ne!(
            used, pinhole,
            "{dimensions:?}: drawn, so the integrator's numbers move on"
        );
    }
}
