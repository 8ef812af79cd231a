//! Speed against error of the two ways to spend a pixel's samples on the shutter, and the cost
//! of the two indexing structures as the motion grows.
//!
//! **The moving edge.** A white emitter whose left edge crosses the film at a known speed, in
//! front of black, rendered with box-filtered pixels and stratified pixel offsets: with a time
//! per ray (stratified too, shuffled per pixel), or strobed as `N` images of `spp/N` samples at
//! `N` instants, the lecture's random ones or the midpoints of the shutter's `N`ths. Its exact
//! pixel values are [`moving_edge_pixel`]; the error of a render is the RMSE over its pixels,
//! pooled over repetitions with different seeds. The notes add the error of the mean of several
//! independent renders, which falls for an unbiased strategy and stops at the bias of a biased
//! one.
//!
//! **The index.** Small spheres scattered in a unit cube, each moving by a multiple of its
//! diameter in a random direction: one tree over their swept boxes traced by rays at random
//! times, against one tree per image (8 instants), each traced by an eighth of the same rays at
//! its instant. Build and trace times both, best of three.
//!
//! **A static scene** (chapter 04's focus scene) rendered through chapter 04's and this
//! chapter's renderers, alternately, best of five each.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use ch03_antialiasing::pinhole::Pinhole;
use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::accel::{BvhLayout, GeometryBuilder, RayQueries};
use drt_common::cli::Progress;
use drt_common::experiment::Measurement;
use drt_common::geometry::Ray;
use drt_common::output::LinearImage;
use drt_common::rng::{StreamRng, UnitInterval, stream_rng};
use drt_common::sampler::Dimensions;
use drt_common::shapes::{Primitive, Sphere};
use glam::{UVec2, Vec2, Vec3};
use rand_core::Rng;

use crate::edge::{moving_edge_pixel, moving_edge_pixel_variance};
use crate::geometry::SweptGeometry;
use crate::moving::MovingPrimitive;
use ch04_depth_of_field::DepthOfField;
use ch04_depth_of_field::scene_file::SamplerDescription;
use drt_common::scene::{Scene, SceneFormat};

use crate::MotionBlur;
use crate::scene_file::ShutterDescription;
use crate::shutter::Shutter;
use crate::strobe::{StrobeInstants, superimpose};

/// What the experiment measures.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The seed of every render and scene.
    pub seed: u64,
    /// Renders per (strategy, spp), whose squared errors are pooled.
    pub repetitions: u64,
    /// The moving edge's image size.
    pub size: UVec2,
    /// Where the edge lies on the film, in pixels, when the shutter opens and closes.
    pub edge: (f64, f64),
    /// The samples per pixel, powers of 4 (squares, and divisible by every image count).
    pub spps: Vec<u32>,
    /// The strobed image counts.
    pub images: Vec<u32>,
    /// The samples per pixel of the renders whose mean the notes measure.
    pub averaged_spp: u32,
    /// How many independent renders the notes average, ascending, each dividing the largest.
    pub averaged_renders: Vec<u32>,
    /// The motions of the index measurement, in diameters of its spheres.
    pub motions: Vec<f32>,
}

impl Default for Plan {
    /// An edge crossing 13.3 of 32 pixels (so that no midpoint instant puts it on a pixel's
    /// centre, where the strobed sum happens to be exact), 4 renders at 4 to 1024 samples per
    /// pixel, strobed with 4, 16 and 64 images; the means of 1 to 64 renders at 64 samples per
    /// pixel; the index at motions of 0 to 16 diameters.
    fn default() -> Self {
        Self {
            seed: 7,
            repetitions: 4,
            size: UVec2::new(32, 2),
            edge: (8.0, 21.3),
            spps: vec![4, 16, 64, 256, 1024],
            images: vec![4, 16, 64],
            averaged_spp: 64,
            averaged_renders: vec![1, 4, 16, 64],
            motions: vec![0.0, 0.5, 1.0, 2.0, 4.0, 16.0],
        }
    }
}

/// One line on what the experiment measures, for the report.
#[must_use]
pub fn description(plan: &Plan) -> String {
    format!(
        "A white edge crossing {} of {} pixels during the shutter, box-filtered, stratified pixel \
         offsets: a time per ray (stratified, or Sobol′) against {} strobed images of spp/N \
         samples each, at the lecture's random instants (strobed-random) or at the midpoints of \
         the shutter's Nths (strobed-midpoint); RMSE over the pixels against the exact \
         time-averaged values, {} renders per row.",
        plan.edge.1 - plan.edge.0,
        plan.size.x,
        plan.images
            .iter()
            .map(|n| format!("N = {n}"))
            .collect::<Vec<_>>()
            .join(", "),
        plan.repetitions
    )
}

/// The camera of the edge scene, as its scene file writes it.
const EDGE_CAMERA: (Vec3, Vec3, Vec3, f32) = (Vec3::ZERO, Vec3::NEG_Z, Vec3::Y, 60.0);

/// The edge scene: a white parallelogram on the plane `z = −1` whose left edge lies on film
/// column `edge.0` at `t0` and `edge.1` at `t1`, strobed with `images` images when given.
///
/// # Errors
/// When the scene is refused (which would be a bug here).
pub fn edge_scene(plan: &Plan, images: Option<u32>) -> anyhow::Result<Scene<MotionBlur>> {
    let (origin, focal, up, fov) = EDGE_CAMERA;
    let pinhole = Pinhole::new(origin, focal, up, fov, plan.size)?;
    // The focal length is 1, so the film maps onto z = −1 by the (affine) direction itself.
    let world_x = |film: f64| f64::from(pinhole.direction(Vec2::new(film as f32, 0.0)).x);
    let (start, end) = (world_x(plan.edge.0), world_x(plan.edge.1));
    let strobe = images.map_or(String::new(), |n| format!("images = {n}\n"));
    // The file's own count must suit its images; every render overrides it.
    let spp = images.map_or(16, |n| n.max(16));
    let text = format!(
        "[camera]\norigin = [0.0, 0.0, 0.0]\nfocal = [0.0, 0.0, -1.0]\nup = [0.0, 1.0, 0.0]\n\
         fov = {fov}\n\n[shutter]\nopen = 0.0\nclose = 1.0\n{strobe}\n\
         [film]\nwidth = {}\nheight = {}\nspp = {spp}\npattern = \"stratified\"\nfilter = \"box\"\n\n\
         [sampler]\ndimensions = \"stratified\"\n\n\
         [materials.white]\ntype = \"emissive\"\nradiance = [1.0, 1.0, 1.0]\n\n\
         [[moving]]\ntranslate = [{}, 0.0, 0.0]\n[moving.shape]\ntype = \"parallelogram\"\n\
         p0 = [{start}, -10.0, -1.0]\np1 = [{}, -10.0, -1.0]\np2 = [{start}, 10.0, -1.0]\n\
         material = \"white\"\n",
        plan.size.x,
        plan.size.y,
        end - start,
        start + 100.0,
    );
    Ok(MotionBlur::parse(Path::new("edge.toml"), &text)?)
}

/// The exact image of the edge scene: every row the same.
#[must_use]
pub fn edge_reference(plan: &Plan) -> Vec<f64> {
    (0..plan.size.x)
        .map(|x| moving_edge_pixel(x, plan.edge.0, plan.edge.1))
        .collect()
}

/// The sum over pixels and channels (averaged) of the squared error of `image` against the exact
/// edge `reference`.
fn squared_error(image: &LinearImage, reference: &[f64]) -> f64 {
    let mut sum = 0.0;
    for y in 0..image.height() {
        for (x, &exact) in (0..image.width()).zip(reference) {
            let value = image.get(x, y).to_array().map(f64::from);
            sum += value.iter().map(|v| (v - exact).powi(2)).sum::<f64>() / 3.0;
        }
    }
    sum
}

/// The seed of render `repetition` of strategy `strategy` at `spp`.
fn render_seed(plan: &Plan, strategy: u32, spp: u32, repetition: u64) -> u64 {
    let key = [u64::from(strategy), u64::from(spp), repetition];
    stream_rng(plan.seed, &key).next_u64()
}

/// One way to spend a pixel's samples on the shutter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Strategy {
    /// A time per ray, drawn by `Dimensions`.
    PerRay(Dimensions),
    /// This many strobed images, at these instants.
    Strobed(u32, StrobeInstants),
}

impl Strategy {
    fn name(self) -> String {
        match self {
            Self::PerRay(Dimensions::Stratified) => "per-ray".to_owned(),
            Self::PerRay(dimensions) => format!("per-ray-{dimensions}"),
            Self::Strobed(images, instants) => format!("strobed-{}-{images}", instants.name()),
        }
    }

    /// The strobed image count, or `None` for a time per ray.
    fn images(self) -> Option<u32> {
        match self {
            Self::PerRay(_) => None,
            Self::Strobed(images, _) => Some(images),
        }
    }

    /// The edge scene of `plan` rendered this way.
    fn scene(self, plan: &Plan) -> anyhow::Result<Scene<MotionBlur>> {
        let mut description = edge_scene(plan, self.images())?.description;
        match self {
            Self::PerRay(dimensions) => description.tables.set(SamplerDescription { dimensions }),
            Self::Strobed(_, instants) => {
                let shutter = description.table::<ShutterDescription>().cloned();
                description.tables.set(ShutterDescription {
                    instants: Some(instants),
                    ..shutter.expect("the edge scene has a [shutter]")
                });
            }
        }
        Ok(Scene::build(description, Path::new("edge.toml"))?)
    }
}

/// Renders `scene`, the edge scene of strategy number `index`, at `spp` with the seed of its
/// render `repetition`.
fn render_edge(
    scene: &Scene<MotionBlur>,
    plan: &Plan,
    (index, spp, repetition): (u32, u32, u64),
) -> anyhow::Result<LinearImage> {
    let overrides = RenderOverrides {
        spp: Some(spp),
        seed: Some(render_seed(plan, index, spp, repetition)),
        resolution: None,
        threads: None,
    };
    scene.render(&overrides, &Progress::hidden())
}

/// The strategies of `plan`: a time per ray (stratified and Sobol′), then every strobed image
/// count at random instants, then at the midpoints.
fn strategies(plan: &Plan) -> Vec<Strategy> {
    let per_ray = [Dimensions::Stratified, Dimensions::Sobol].map(Strategy::PerRay);
    let strobed = StrobeInstants::ALL.into_iter().flat_map(|instants| {
        plan.images
            .iter()
            .map(move |&images| Strategy::Strobed(images, instants))
    });
    per_ray.into_iter().chain(strobed).collect()
}

/// Measures a time per ray (stratified and Sobol′) and every strobed image count, at random
/// instants and at the midpoints, at every spp of `plan` on the moving edge, stepping `progress`
/// once per row.
///
/// # Errors
/// When a render is refused.
pub fn measure(plan: &Plan, progress: &Progress) -> anyhow::Result<Vec<Measurement>> {
    let reference = edge_reference(plan);
    let pixels = f64::from(plan.size.x * plan.size.y);
    let strategies = strategies(plan);
    progress.extend((strategies.len() * plan.spps.len()) as u64);
    let mut rows = Vec::new();
    for (index, &strategy) in (0u32..).zip(&strategies) {
        let scene = strategy.scene(plan)?;
        for &spp in &plan.spps {
            if strategy.images().is_some_and(|n| n > spp) {
                progress.step();
                continue;
            }
            let (mut squared, mut seconds) = (0.0, 0.0);
            for repetition in 0..plan.repetitions {
                let start = Instant::now();
                let image = render_edge(&scene, plan, (index, spp, repetition))?;
                seconds += start.elapsed().as_secs_f64();
                squared += squared_error(&image, &reference);
            }
            let count = plan.repetitions as f64;
            rows.push(Measurement {
                strategy: strategy.name(),
                n: u64::from(spp),
                seconds: seconds / count,
                rmse: (squared / (count * pixels)).sqrt(),
            });
            progress.step();
        }
    }
    Ok(rows)
}

/// The error that `images` strobed images at the midpoints keep however many samples they take and
/// however many renders are averaged: the RMSE over the pixels of their expected value (the mean
/// of the edge's coverage at their instants) against the exact time average, their bias.
#[must_use]
pub fn midpoint_floor(plan: &Plan, images: u32) -> f64 {
    let (start, end) = plan.edge;
    let squared: f64 = (0..plan.size.x)
        .map(|x| {
            let instants = (0..images).map(|k| {
                let edge = start + (end - start) * (f64::from(k) + 0.5) / f64::from(images);
                moving_edge_pixel(x, edge, edge)
            });
            let expected = instants.sum::<f64>() / f64::from(images);
            (expected - moving_edge_pixel(x, start, end)).powi(2)
        })
        .sum();
    (squared / f64::from(plan.size.x)).sqrt()
}

/// The error that one render of `images` strobed images at random instants tends to as its
/// samples grow: no bias, but the spread of the mean of the edge's coverage at `images`
/// independent uniform instants, `√(mean over pixels of Var/N)`. The mean of `R` renders divides
/// it by `√R`.
#[must_use]
pub fn random_spread(plan: &Plan, images: u32) -> f64 {
    let (start, end) = plan.edge;
    let variance: f64 = (0..plan.size.x)
        .map(|x| moving_edge_pixel_variance(x, start, end))
        .sum();
    (variance / f64::from(plan.size.x * images)).sqrt()
}

/// The RMSE against the exact edge of the mean of `R` independent renders of every strategy at
/// `plan.averaged_spp`, for every `R` of `plan.averaged_renders`: one row per strategy that can
/// share that count, stepping `progress` once per strategy. The largest `R` renders are made
/// once; for each `R` their squared error is pooled over the means of their disjoint groups of
/// `R`.
///
/// # Errors
/// When a render is refused, or a count of renders does not divide the largest.
pub fn measure_averages(
    plan: &Plan,
    progress: &Progress,
) -> anyhow::Result<Vec<(String, Vec<f64>)>> {
    let reference = edge_reference(plan);
    let pixels = f64::from(plan.size.x * plan.size.y);
    let spp = plan.averaged_spp;
    let most = plan.averaged_renders.iter().copied().max().unwrap_or(0);
    anyhow::ensure!(
        plan.averaged_renders
            .iter()
            .all(|&r| r > 0 && most.is_multiple_of(r)),
        "every count of renders averaged must divide the largest, {most}"
    );
    let strategies = strategies(plan);
    progress.extend(strategies.len() as u64);
    let mut rows = Vec::new();
    for (index, &strategy) in (0u32..).zip(&strategies) {
        if strategy.images().is_some_and(|n| n > spp) {
            progress.step();
            continue;
        }
        let scene = strategy.scene(plan)?;
        let renders = (0..most)
            .map(|repetition| render_edge(&scene, plan, (index, spp, u64::from(repetition))))
            .collect::<anyhow::Result<Vec<_>>>()?;
        let errors = plan.averaged_renders.iter().map(|&count| {
            let groups = renders.chunks(count as usize);
            let squared: f64 = groups
                .map(|group| {
                    // The mean of renders is their superimposition, as a strobed render's of its
                    // images.
                    let mut mean = LinearImage::new(plan.size.x, plan.size.y);
                    for image in group {
                        superimpose(&mut mean, image, count);
                    }
                    squared_error(&mean, &reference)
                })
                .sum();
            (squared / (f64::from(most / count) * pixels)).sqrt()
        });
        rows.push((strategy.name(), errors.collect()));
        progress.step();
    }
    Ok(rows)
}

/// The means' errors as a Markdown table, a column per count of renders.
#[must_use]
pub fn averages_table(plan: &Plan, rows: &[(String, Vec<f64>)]) -> String {
    let counts: Vec<String> = plan
        .averaged_renders
        .iter()
        .map(|r| format!(" {r} |"))
        .collect();
    let mut table = format!(
        "| strategy, {} spp: RMSE of the mean of renders |{}\n|---|{}\n",
        plan.averaged_spp,
        counts.concat(),
        "---:|".repeat(counts.len())
    );
    for (name, errors) in rows {
        let cells: Vec<String> = errors.iter().map(|e| format!(" {e:.2e} |")).collect();
        let _ = writeln!(table, "| {name} |{}", cells.concat());
    }
    table
}

/// The spheres of the index measurement.
pub const INDEX_SPHERES: usize = 4096;

/// Their radius: a diameter is 0.02 of the cube.
pub const INDEX_RADIUS: f32 = 0.01;

/// The rays traced per measurement.
pub const INDEX_RAYS: usize = 1 << 16;

/// The images of the per-frame index.
pub const INDEX_FRAMES: u32 = 8;

fn random_point(rng: &mut StreamRng) -> Vec3 {
    Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32())
}

/// [`INDEX_SPHERES`] spheres in the unit cube over the shutter `[0, 1]`, each moving by
/// `motion` diameters in a random direction.
#[must_use]
pub fn index_shapes(seed: u64, motion: f32) -> Vec<(MovingPrimitive, u32)> {
    let mut rng = stream_rng(seed, &[0]);
    let shutter = Shutter::new(0.0, 1.0).expect("the unit shutter");
    (0..INDEX_SPHERES)
        .map(|_| {
            let sphere = Sphere::new(random_point(&mut rng), INDEX_RADIUS).expect("a sphere");
            let direction = (random_point(&mut rng) - 0.5).normalize_or(Vec3::X);
            let translate = motion * 2.0 * INDEX_RADIUS * direction;
            (
                MovingPrimitive::new(Primitive::Sphere(sphere), translate, shutter),
                0,
            )
        })
        .collect()
}

/// [`INDEX_RAYS`] rays from a sphere around the cube into it, at random times.
#[must_use]
pub fn index_rays(seed: u64) -> Vec<Ray> {
    let mut rng = stream_rng(seed, &[1]);
    (0..INDEX_RAYS)
        .map(|_| {
            let origin =
                Vec3::splat(0.5) + 2.0 * (random_point(&mut rng) - 0.5).normalize_or(Vec3::X);
            let ray = Ray::new(origin, random_point(&mut rng) - origin);
            ray.with_time(rng.unit_f32())
        })
        .collect()
}

/// The instant of frame `k` of [`INDEX_FRAMES`].
#[must_use]
pub fn frame_time(k: u32) -> f32 {
    (k as f32 + 0.5) / INDEX_FRAMES as f32
}

/// One motion's costs, in seconds (builds) and nanoseconds per ray (traces).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IndexCost {
    /// The motion, in diameters.
    pub motion: f32,
    /// Building the swept tree, once.
    pub swept_build: f64,
    /// Tracing a ray at its own time through it.
    pub swept_trace: f64,
    /// Building all [`INDEX_FRAMES`] trees of the frames.
    pub frames_build: f64,
    /// Tracing a ray at its frame's instant through that frame's tree.
    pub frame_trace: f64,
}

/// The best of three runs of `run`, in seconds.
fn best_of_three(mut run: impl FnMut() -> usize) -> f64 {
    (0..3)
        .map(|_| {
            let start = Instant::now();
            std::hint::black_box(run());
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// The costs of both indexes at every motion of `plan`, stepping `progress` once per motion.
#[must_use]
pub fn measure_index(plan: &Plan, progress: &Progress) -> Vec<IndexCost> {
    let rays = index_rays(plan.seed);
    let fixed = Arc::new(GeometryBuilder::new().build());
    progress.extend(plan.motions.len() as u64);
    let per_frame = INDEX_RAYS / INDEX_FRAMES as usize;
    plan.motions
        .iter()
        .map(|&motion| {
            let shapes = index_shapes(plan.seed, motion);
            let build =
                || SweptGeometry::new(Arc::clone(&fixed), shapes.clone(), BvhLayout::default());
            let swept_build = best_of_three(|| build().shapes().len());
            let swept = build();
            let swept_trace =
                best_of_three(|| rays.iter().filter(|r| swept.intersect(r).is_some()).count());
            let frames = || -> Vec<_> {
                (0..INDEX_FRAMES)
                    .map(|k| swept.frame_at(frame_time(k), BvhLayout::default()))
                    .collect()
            };
            let frames_build = best_of_three(|| frames().len());
            let built = frames();
            let frame_trace = best_of_three(|| {
                let chunks = rays.chunks(per_frame).zip(&built).enumerate();
                chunks
                    .map(|(k, (chunk, frame))| {
                        let time = frame_time(k as u32);
                        chunk
                            .iter()
                            .filter(|r| frame.intersect(&r.with_time(time)).is_some())
                            .count()
                    })
                    .sum()
            });
            progress.step();
            IndexCost {
                motion,
                swept_build,
                swept_trace: swept_trace * 1e9 / INDEX_RAYS as f64,
                frames_build,
                frame_trace: frame_trace * 1e9 / INDEX_RAYS as f64,
            }
        })
        .collect()
}

/// The index costs as a Markdown table.
#[must_use]
pub fn index_table(costs: &[IndexCost]) -> String {
    let mut table = format!(
        "| motion (diameters) | swept: build (ms) | swept: ns per ray | {INDEX_FRAMES} frames: \
         build (ms) | per frame: ns per ray |\n|---:|---:|---:|---:|---:|\n"
    );
    for c in costs {
        let _ = writeln!(
            table,
            "| {} | {:.2} | {:.0} | {:.2} | {:.0} |",
            c.motion,
            c.swept_build * 1e3,
            c.swept_trace,
            c.frames_build * 1e3,
            c.frame_trace
        );
    }
    table
}

/// The seconds of the best of five renders of chapter 04's focus scene at 96 × 64 pixels and 16
/// samples per pixel, through chapter 04's renderer and through this chapter's, alternately.
///
/// # Errors
/// When a render is refused.
pub fn measure_static_overhead() -> anyhow::Result<(f64, f64)> {
    use ch04_depth_of_field::gallery::FOCUS_SCENE;
    let file = Path::new("scenes/focus.toml");
    let through04 = DepthOfField::parse(file, FOCUS_SCENE)?;
    let through05 = MotionBlur::parse(file, FOCUS_SCENE)?;
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: None,
        resolution: Some(UVec2::new(96, 64)),
        threads: None,
    };
    let (mut best04, mut best05) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..5 {
        let start = Instant::now();
        through04.render(&overrides, &Progress::hidden())?;
        best04 = best04.min(start.elapsed().as_secs_f64());
        let start = Instant::now();
        through05.render(&overrides, &Progress::hidden())?;
        best05 = best05.min(start.elapsed().as_secs_f64());
    }
    Ok((best04, best05))
}

/// The notes of the report: the floors of strobing, the means of renders, the index table and
/// the static scene's overhead.
///
/// # Errors
/// When a render is refused.
pub fn notes(plan: &Plan, progress: &Progress) -> anyhow::Result<String> {
    let each = |floor: fn(&Plan, u32) -> f64| -> String {
        let floors: Vec<String> = plan
            .images
            .iter()
            .map(|&n| format!("{:.2e} for {n} images", floor(plan, n)))
            .collect();
        floors.join(", ")
    };
    let averages = measure_averages(plan, progress)?;
    let costs = measure_index(plan, progress);
    let (seconds04, seconds05) = measure_static_overhead()?;
    Ok(format!(
        "The floor of strobing as the samples grow. At the midpoints, a bias, the RMSE of the \
         expected image, which no number of renders lowers: {}. At random instants, no bias: one \
         render's RMSE tends to the spread of its instants, {}, and the mean of R renders to \
         that over √R.\n\n\
         The mean of independent renders:\n\n{}\n\
         The index, {INDEX_SPHERES} spheres of radius {INDEX_RADIUS} in a unit cube, \
         {INDEX_RAYS} rays:\n\n{}\n\
         A static scene (chapter 04's focus scene, 96 × 64, 16 spp): {:.1} ms through chapter \
         04's renderer, {:.1} ms through chapter 05's, a ratio of {:.3}.\n",
        each(midpoint_floor),
        each(random_spread),
        averages_table(plan, &averages),
        index_table(&costs),
        seconds04 * 1e3,
        seconds05 * 1e3,
        seconds05 / seconds04
    ))
}
