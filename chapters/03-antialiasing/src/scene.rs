//! The chapter's scenes: a textured plane seen straight on by the pinhole camera, and the
//! analytic integrator that intersects a ray with the plane and reads the texture there.
//!
//! Looking straight at a plane, the map from film to plane is affine (every ray has the same
//! depth along `f`), so a texture can be given in film coordinates, in pixels, and the plane
//! carries its affine image: the sharp edge (a half-plane, white on one side) whose box-filtered
//! pixel values are exactly the covered fractions, and the zone plate `L = (1 + cos(k·r²))/2`
//! whose rings grow finer with the radius until they alias.

use clap::ValueEnum;
use drt_common::camera::{Camera, CameraSample};
use drt_common::geometry::Ray;
use drt_common::render::Integrator;
use drt_common::sampler::SampleStream;
use glam::{DMat2, DVec2, UVec2, Vec2, Vec3};

use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::render::{Film, RenderSettings, render};
use drt_common::sampler::Sampler;

use crate::coverage::HalfPlane;
use crate::film::FilteredFilm;
use crate::filter::AnyFilter;
use crate::pattern::AnyPattern;
use crate::pinhole::{CameraError, Pinhole};

/// The horizontal field of view of the chapter's camera, in degrees.
pub const FIELD_OF_VIEW: f32 = 40.0;

/// The depth of the textured plane: `z = −PLANE_DISTANCE`, the camera at the origin looking down
/// −z with focal length 1 (so the plane lies beyond the focal plane; any depth would do).
pub const PLANE_DISTANCE: f32 = 4.0;

/// A scene, by its command-line name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, ValueEnum)]
pub enum SceneName {
    /// A sharp black/white edge at an angle through the image centre.
    Edge,
    /// The zone plate `(1 + cos(k·r²))/2`, reaching the Nyquist rate at 3/10 of the image.
    ZonePlate,
}

/// What the plane shows, in film coordinates (pixels).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Texture {
    /// 1 inside the half-plane, 0 outside.
    Edge(HalfPlane),
    /// `(1 + cos(k·|p − centre|²))/2`.
    ZonePlate {
        /// The plate's centre.
        centre: Vec2,
        /// Its chirp rate `k`, in radians per pixel².
        k: f32,
    },
}

impl Texture {
    /// The texture's value at film point `p`.
    #[must_use]
    pub fn value(&self, p: Vec2) -> f32 {
        match self {
            Self::Edge(h) => {
                let inside = h.normal.as_vec2().dot(p) <= h.offset as f32;
                if inside { 1.0 } else { 0.0 }
            }
            Self::ZonePlate { centre, k } => {
                (1.0 + (k * (p - *centre).length_squared()).cos()) / 2.0
            }
        }
    }
}

/// The edge of the chapter's edge scene, in film coordinates: through a point just off the image
/// centre (so that it crosses no pixel centre symmetrically), its normal 20° from the x-axis.
#[must_use]
pub fn edge_half_plane(resolution: UVec2) -> HalfPlane {
    let centre = resolution.as_dvec2() / 2.0 + DVec2::new(0.23, 0.11);
    HalfPlane::through(centre, DVec2::from_angle(20f64.to_radians()))
}

/// The zone plate's chirp rate for an image: the local frequency `2·k·r` reaches Nyquist (π per
/// pixel) at `r = 0.3·min(X, Y)`, so the outer part of the plate aliases.
#[must_use]
pub fn zone_plate_rate(resolution: UVec2) -> f32 {
    let size = resolution.x.min(resolution.y) as f32;
    std::f32::consts::PI / (0.6 * size)
}

impl SceneName {
    /// Every scene.
    pub const ALL: [Self; 2] = [Self::Edge, Self::ZonePlate];

    /// The name as the command line spells it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Edge => "edge",
            Self::ZonePlate => "zone-plate",
        }
    }

    /// The scene's texture for an image of `resolution` pixels.
    #[must_use]
    pub fn texture(self, resolution: UVec2) -> Texture {
        match self {
            Self::Edge => Texture::Edge(edge_half_plane(resolution)),
            Self::ZonePlate => Texture::ZonePlate {
                centre: resolution.as_vec2() / 2.0,
                k: zone_plate_rate(resolution),
            },
        }
    }

    /// The scene rendered at `resolution` with `pattern` and `filter`, stepping `progress` per
    /// tile.
    ///
    /// # Errors
    /// When the image is empty or the render loop refuses the settings.
    pub fn render(
        self,
        resolution: UVec2,
        pattern: &AnyPattern,
        filter: AnyFilter,
        seed: u64,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        let (camera, plane) = self.build(resolution)?;
        let mut film = FilteredFilm::new(resolution, filter);
        let settings = RenderSettings::new(seed);
        let sampler = Sampler::independent(pattern);
        render(&camera, &sampler, &mut film, &plane, &settings, progress)?;
        Ok(film.image())
    }

    /// The chapter's camera and the scene's plane for an image of `resolution` pixels.
    ///
    /// # Errors
    /// When the image is empty.
    pub fn build(self, resolution: UVec2) -> Result<(Pinhole, PlaneScene), CameraError> {
        let camera = Pinhole::new(Vec3::ZERO, Vec3::NEG_Z, Vec3::Y, FIELD_OF_VIEW, resolution)?;
        let scene = PlaneScene::new(&camera, self.texture(resolution));
        Ok((camera, scene))
    }
}

/// A plane `z = −PLANE_DISTANCE` facing the camera, carrying a texture given in film coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneScene {
    /// The plane point seen through film point 0, and the plane's change per film pixel, inverted:
    /// `film = to_film · (q − origin_on_plane)`.
    origin_on_plane: Vec2,
    to_film: glam::Mat2,
    texture: Texture,
}

impl PlaneScene {
    /// The plane as `camera` sees it, which must look straight at it (its focal vector along −z
    /// and its screen axes in the xy-plane, as [`SceneName::build`] makes it).
    #[must_use]
    pub fn new(camera: &Pinhole, texture: Texture) -> Self {
        let on_plane = |film: Vec2| {
            let ray = camera.generate_ray(&CameraSample::at_film(film));
            hit_plane(&ray).map_or(DVec2::ZERO, |q| q.as_dvec2())
        };
        let origin = on_plane(Vec2::ZERO);
        let along_x = on_plane(Vec2::X) - origin;
        let along_y = on_plane(Vec2::Y) - origin;
        let to_film = DMat2::from_cols(along_x, along_y).inverse();
        Self {
            origin_on_plane: origin.as_vec2(),
            to_film: to_film.as_mat2(),
            texture,
        }
    }

    /// The texture.
    #[must_use]
    pub fn texture(&self) -> Texture {
        self.texture
    }
}

/// Where `ray` meets the plane `z = −PLANE_DISTANCE`, as (x, y), if it does in front of it.
#[must_use]
fn hit_plane(ray: &Ray) -> Option<Vec2> {
    let t = (-PLANE_DISTANCE - ray.origin.z) / ray.direction.z;
    (t > 0.0 && t < ray.t_max && t.is_finite()).then(|| ray.at(t).truncate())
}

impl Integrator for PlaneScene {
    fn radiance(&self, ray: &Ray, _samples: &mut SampleStream<'_>) -> Vec3 {
        hit_plane(ray).map_or(Vec3::ZERO, |q| {
            let film = self.to_film * (q - self.origin_on_plane);
            Vec3::splat(self.texture.value(film))
        })
    }
}
