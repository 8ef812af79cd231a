//! Rays spawned at a hit carry their camera ray's time: what a mirror shows and what a shadow
//! ray finds are where they are at that instant.
//!
//! Each scene is one pixel whose camera rays see something that a moving parallelogram affects
//! for exactly the first half of the shutter (its edge crosses the secondary rays' path at
//! `s = ½`, moving 200 units). With 1024 stratified times the pixel is within 2/1024 of half
//! its unaffected value; secondary rays at time 0 would give all of the effect, rays at a time
//! of their own none of its structure.

use ch05_motion_blur::MotionBlur;
use drt_common::scene::SceneFormat;
use std::path::Path;

use ch03_antialiasing::scene_file::RenderOverrides;

use drt_common::cli::Progress;

const FILM: &str = "[shutter]\nopen = 0.0\nclose = 1.0\n\n[film]\nwidth = 1\nheight = 1\nspp = 1024\n\
                    pattern = \"stratified\"\nfilter = \"box\"\n\n[sampler]\ndimensions = \"stratified\"\n\n";

fn pixel(text: &str) -> f32 {
    let scene = MotionBlur::parse(Path::new("pixel.toml"), text).unwrap_or_else(|e| panic!("{e}"));
    let image = scene
        .render(&RenderOverrides::default(), &Progress::hidden())
        .expect("renders");
    image.get(0, 0).x
}

#[test]
fn a_mirror_shows_a_moving_emitter_where_it_is_at_the_camera_rays_time() {
    // The camera looks at a mirror 2 ahead; the reflected rays return past the camera to an
    // emitter 3 behind it, which leaves their path half-way through the shutter.
    let text = format!(
        "[camera]\norigin = [0.0, 0.0, 0.0]\nfocal = [0.0, 0.0, -1.0]\nup = [0.0, 1.0, 0.0]\nfov = 1.0\n\n\
         {FILM}[materials.mirror]\ntype = \"mirror\"\nreflectance = [1.0, 1.0, 1.0]\n\n\
         [materials.light]\ntype = \"emissive\"\nradiance = [1.0, 1.0, 1.0]\n\n\
         [[shapes]]\ntype = \"parallelogram\"\np0 = [-5.0, -5.0, -2.0]\np1 = [5.0, -5.0, -2.0]\n\
         p2 = [-5.0, 5.0, -2.0]\nmaterial = \"mirror\"\n\n\
         [[moving]]\ntranslate = [200.0, 0.0, 0.0]\n[moving.shape]\ntype = \"parallelogram\"\n\
         p0 = [-100.0, -10.0, 3.0]\np1 = [-100.0, 10.0, 3.0]\np2 = [0.0, -10.0, 3.0]\n\
         material = \"light\"\n"
    );
    let value = pixel(&text);
    assert!(
        (value - 0.5).abs() <= 2.0 / 1024.0,
        "the mirrored emitter's pixel: expected 0.5 ± 2/1024, got {value}"
    );
}

#[test]
fn a_shadow_ray_meets_a_moving_occluder_where_it_is_at_the_camera_rays_time() {
    // The camera looks straight down at a white floor under a point light; an occluder between
    // the floor and the light (and above the camera) leaves the shadow ray's path half-way.
    let scene = |occluder: &str| {
        format!(
            "[camera]\norigin = [0.0, 1.0, 0.0]\nfocal = [0.0, -1.0, 0.0]\nup = [0.0, 0.0, -1.0]\n\
             fov = 1.0\n\n{FILM}[materials.white]\ntype = \"lambertian\"\nalbedo = [1.0, 1.0, 1.0]\n\n\
             [[shapes]]\ntype = \"plane\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 1.0, 0.0]\n\
             material = \"white\"\n\n{occluder}\
             [[lights]]\ntype = \"point\"\nposition = [0.0, 4.0, 0.0]\nintensity = [16.0, 16.0, 16.0]\n"
        )
    };
    let occluder = "[[moving]]\ntranslate = [200.0, 0.0, 0.0]\n[moving.shape]\ntype = \"parallelogram\"\n\
                    p0 = [-100.0, 2.0, -10.0]\np1 = [0.0, 2.0, -10.0]\np2 = [-100.0, 2.0, 10.0]\n\
                    material = \"white\"\n\n";
    let lit = pixel(&scene(""));
    assert!(
        (lit - std::f32::consts::FRAC_1_PI).abs() < 1e-3,
        "the unoccluded floor: expected 1/π ± 1e-3, got {lit}"
    );
    let value = pixel(&scene(occluder));
    assert!(
        (value / lit - 0.5).abs() <= 2.0 / 1024.0,
        "the shadowed floor over the unoccluded: expected 0.5 ± 2/1024, got {} ({value} of \
         {lit})",
        value / lit
    );
}
