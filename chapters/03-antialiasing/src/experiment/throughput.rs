//! Primary-ray throughput: the whole renderer (render loop, pinhole camera, centre pattern, box
//! film, a closest-hit integrator over the BVH geometry) against obvhs's raw traversal of the very
//! same rays ([`RawTraversal`]), on one and on two threads, in the same run; between the two, the
//! renderer's geometry query alone (`Geometry::intersect`, which adds the full hit record), so
//! the difference splits into the query's share and the render loop's; and the BVH's build
//! time. Each figure is the fastest of a few runs, the usual estimate of a throughput that noise
//! can only slow down.

use std::fmt::Write as _;
use std::time::Instant;

use drt_common::accel::{BvhLayout, Geometry};
use drt_common::camera::{Camera, CameraSample};
use drt_common::cli::Progress;
use drt_common::geometry::Ray;
use drt_common::output::LinearImage;
use drt_common::render::{Film, Integrator, PixelPattern, RenderSettings, render};
use drt_common::rng::stream_rng;
use drt_common::sampler::Sampler;
use glam::UVec2;
use rayon::prelude::*;

use super::raw_traversal::RawTraversal;
use super::terrain::{ClosestHit, Shading, terrain_camera, terrain_geometry, terrain_triangles};
use crate::film::FilteredFilm;
use crate::filter::{AnyFilter, BoxFilter};
use crate::pattern::{AnyPattern, PatternName};

/// How the throughput is measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ThroughputPlan {
    /// The terrain's cells per side: `2·cells²` triangles.
    pub cells: u32,
    /// The image's width and height.
    pub size: u32,
    /// Camera rays per pixel (all through the pixel centre).
    pub spp: u32,
    /// Runs of each measurement, of which the fastest counts.
    pub runs: u32,
}

impl Default for ThroughputPlan {
    /// 80 000 triangles (200 × 200 cells), 256 × 256 pixels × 4 rays, best of 3 runs.
    fn default() -> Self {
        Self {
            cells: 200,
            size: 256,
            spp: 4,
            runs: 3,
        }
    }
}

/// The thread counts measured.
pub const THREADS: [usize; 2] = [1, 2];

/// What [`measure`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct Throughput {
    /// The plan it followed.
    pub plan: ThroughputPlan,
    /// The scene's triangles.
    pub triangles: usize,
    /// The camera rays of one image.
    pub rays: u64,
    /// Of those, the rays that hit the terrain, as the renderer saw them.
    pub renderer_hits: u64,
    /// Of those, the rays that hit the terrain, as the raw traversal saw them.
    pub raw_hits: u64,
    /// Seconds to build the renderer's geometry (its CWBVH), fastest run.
    pub build_seconds: f64,
    /// Seconds per image of the renderer, per entry of [`THREADS`].
    pub renderer_seconds: [f64; 2],
    /// Seconds to query the renderer's geometry with the same rays, per entry of [`THREADS`].
    pub query_seconds: [f64; 2],
    /// Seconds to traverse the same rays raw, per entry of [`THREADS`].
    pub raw_seconds: [f64; 2],
}

/// The camera rays of every pixel of `resolution`, in the render loop's order and from its
/// streams: per pixel, `stream_rng(seed, [x, y])` feeds `pattern` sample by sample. The same
/// rays as the renderer's, provided the integrator draws no random numbers.
#[must_use]
pub fn primary_rays(
    camera: &impl Camera,
    pattern: &impl PixelPattern,
    resolution: UVec2,
    seed: u64,
) -> Vec<Ray> {
    let spp = pattern.samples_per_pixel();
    let mut rays = Vec::with_capacity((resolution.x * resolution.y * spp) as usize);
    for y in 0..resolution.y {
        for x in 0..resolution.x {
            let pixel = UVec2::new(x, y);
            let mut rng = stream_rng(seed, &[u64::from(x), u64::from(y)]);
            for index in 0..spp {
                let offset = pattern.offset(pixel, index, &mut rng);
                rays.push(camera.generate_ray(&CameraSample::at_film(pixel.as_vec2() + offset)));
            }
        }
    }
    rays
}

/// How many of `rays` hit, traversed raw on the current rayon pool.
#[must_use]
pub fn raw_hits(raw: &RawTraversal, rays: &[Ray]) -> u64 {
    rays.par_chunks(1024)
        .map(|chunk| chunk.iter().filter(|r| raw.closest(r).is_some()).count() as u64)
        .sum()
}

/// How many of `rays` hit `geometry`, queried on the current rayon pool.
#[must_use]
pub fn geometry_hits(geometry: &Geometry, rays: &[Ray]) -> u64 {
    rays.par_chunks(1024)
        .map(|chunk| {
            chunk
                .iter()
                .filter(|r| geometry.intersect(r).is_some())
                .count() as u64
        })
        .sum()
}

/// The fastest of `runs` runs of `run`, in seconds, and its last result.
fn fastest<T>(runs: u32, mut run: impl FnMut() -> anyhow::Result<T>) -> anyhow::Result<(f64, T)> {
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..runs.max(1) {
        let start = Instant::now();
        let result = run()?;
        best = best.min(start.elapsed().as_secs_f64());
        last = Some(result);
    }
    let last = last.ok_or_else(|| anyhow::anyhow!("no run"))?;
    Ok((best, last))
}

/// The seed of the renders (the centre pattern draws nothing, so any seed gives the same rays).
const SEED: u64 = 1;

/// Measures the throughput of `plan`; one progress step per thread count.
///
/// # Errors
/// When the image is empty, a thread pool cannot start or the renderer and the raw traversal
/// disagree on how many rays hit (the comparison would not be of the same work).
pub fn measure(plan: &ThroughputPlan, progress: &Progress) -> anyhow::Result<Throughput> {
    progress.extend(THREADS.len() as u64);
    let resolution = UVec2::splat(plan.size);
    let camera = terrain_camera(resolution)?;
    let pattern = centre_pattern(plan.spp)?;
    let triangles = terrain_triangles(plan.cells)?;
    let (build_seconds, geometry) = fastest(plan.runs, || {
        Ok(terrain_geometry(&triangles, BvhLayout::Cwbvh))
    })?;
    let integrator = ClosestHit {
        geometry,
        shading: Shading::Normal,
    };
    let raw = RawTraversal::build(&triangles);
    let rays = primary_rays(&camera, &pattern, resolution, SEED);
    let (mut renderer_seconds, mut query_seconds, mut raw_seconds) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    let (mut renderer_hits, mut query_hits, mut hits) = (0, 0, 0);
    for (k, &threads) in THREADS.iter().enumerate() {
        let settings = render_settings(threads);
        let (seconds, image) = fastest(plan.runs, || {
            render_box_image(&camera, &pattern, &integrator, &settings, resolution)
        })?;
        renderer_seconds[k] = seconds;
        // A miss is black, a hit (n + 1)/2 is not; each pixel's rays are one ray repeated.
        let lit = image
            .pixels()
            .iter()
            .filter(|p| p.max_element() > 0.0)
            .count();
        renderer_hits = lit as u64 * u64::from(plan.spp);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()?;
        let geometry = &integrator.geometry;
        let (seconds, found) = fastest(plan.runs, || {
            Ok(pool.install(|| geometry_hits(geometry, &rays)))
        })?;
        query_seconds[k] = seconds;
        query_hits = found;
        let (seconds, found) = fastest(plan.runs, || Ok(pool.install(|| raw_hits(&raw, &rays))))?;
        raw_seconds[k] = seconds;
        hits = found;
        progress.step();
    }
    anyhow::ensure!(
        renderer_hits == hits && query_hits == hits,
        "the renderer saw {renderer_hits} hits, its geometry {query_hits} and the raw traversal \
         {hits}: not the same rays"
    );
    Ok(Throughput {
        plan: *plan,
        triangles: triangles.len(),
        rays: rays.len() as u64,
        renderer_hits,
        raw_hits: hits,
        build_seconds,
        renderer_seconds,
        query_seconds,
        raw_seconds,
    })
}

impl Throughput {
    /// Millions of rays per second at `seconds` per image.
    #[must_use]
    fn mrays(&self, seconds: f64) -> f64 {
        self.rays as f64 / seconds / 1e6
    }

    /// The findings as a Markdown section: the scene, then rays per second of the renderer and
    /// the raw traversal on one and two threads, their ratio and the speed-up.
    #[must_use]
    pub fn markdown(&self) -> String {
        let p = &self.plan;
        let mut out = format!(
            "### Primary-ray throughput\n\nA height field of {tris} triangles, {s} × {s} pixels \
             × {spp} camera rays through each pixel centre ({rays} rays, {hits} of them hits), \
             box film, shading by the normal at the closest hit; obvhs's CWBVH (PLOC, \
             `medium_build`), built in {build:.1} ms. The raw traversal traces the same rays \
             through a CWBVH built the same way, with the same watertight triangle test; the \
             geometry query is the renderer's `Geometry::intersect` on those rays, which builds \
             the full hit record. Fastest of {runs} runs.\n\n\
             | | 1 thread | 2 threads | speed-up |\n|---|---:|---:|---:|\n",
            tris = self.triangles,
            s = p.size,
            spp = p.spp,
            rays = self.rays,
            hits = self.renderer_hits,
            build = self.build_seconds * 1e3,
            runs = p.runs,
        );
        let [r1, r2] = self.renderer_seconds.map(|s| self.mrays(s));
        let [q1, q2] = self.query_seconds.map(|s| self.mrays(s));
        let [t1, t2] = self.raw_seconds.map(|s| self.mrays(s));
        let _ = writeln!(
            out,
            "| renderer, Mrays/s | {r1:.2} | {r2:.2} | {:.2}× |",
            r2 / r1
        );
        let _ = writeln!(
            out,
            "| its geometry query alone, Mrays/s | {q1:.2} | {q2:.2} | {:.2}× |",
            q2 / q1
        );
        let _ = writeln!(
            out,
            "| raw obvhs traversal, Mrays/s | {t1:.2} | {t2:.2} | {:.2}× |",
            t2 / t1
        );
        let _ = writeln!(
            out,
            "| renderer / raw traversal | {:.2} | {:.2} | |",
            r1 / t1,
            r2 / t2
        );
        out
    }
}

/// The pattern of the throughput renders: `spp` rays through each pixel centre.
///
/// # Errors
/// When `spp` is 0.
pub fn centre_pattern(spp: u32) -> anyhow::Result<AnyPattern> {
    Ok(PatternName::Center.build(spp, SEED)?)
}

/// The settings of the throughput renders on `threads` threads.
#[must_use]
pub fn render_settings(threads: usize) -> RenderSettings {
    RenderSettings::new(SEED).with_threads(threads)
}

/// One throughput render: `camera`, `pattern` and `integrator` into a box film of `resolution`.
///
/// # Errors
/// When the settings are refused (an empty image, no threads).
pub fn render_box_image(
    camera: &impl Camera,
    pattern: &impl PixelPattern,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    resolution: UVec2,
) -> anyhow::Result<LinearImage> {
    let mut film = FilteredFilm::new(resolution, AnyFilter::Box(BoxFilter::default()));
    render(
        camera,
        &Sampler::independent(pattern),
        &mut film,
        integrator,
        settings,
        &Progress::hidden(),
    )?;
    Ok(film.image())
}
