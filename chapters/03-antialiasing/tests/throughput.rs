//! The throughput comparison is of the same work: the renderer and the raw traversal find the
//! same triangle for every camera ray.

use ch03_antialiasing::experiment::raw_traversal::RawTraversal;
use ch03_antialiasing::experiment::terrain::{
    ClosestHit, Shading, terrain_camera, terrain_geometry, terrain_triangles,
};
use ch03_antialiasing::experiment::throughput::{
    ThroughputPlan, centre_pattern, measure, primary_rays, render_box_image, render_settings,
};
use drt_common::accel::BvhLayout;
use drt_common::cli::Progress;
use glam::UVec2;

#[test]
fn renderer_and_raw_traversal_see_the_same_triangle_for_every_ray() {
    let resolution = UVec2::new(96, 72);
    let plan = ThroughputPlan::default();
    let camera = terrain_camera(resolution).unwrap();
    let pattern = centre_pattern(1).unwrap();
    let triangles = terrain_triangles(plan.cells).unwrap();
    let integrator = ClosestHit {
        geometry: terrain_geometry(&triangles, BvhLayout::Cwbvh),
        shading: Shading::PrimitiveId,
    };
    let settings = render_settings(2);
    let image = render_box_image(&camera, &pattern, &integrator, &settings, resolution).unwrap();
    let raw = RawTraversal::build(&triangles);
    let rays = primary_rays(&camera, &pattern, resolution, settings.seed);
    let (mut hits, mut misses) = (0, 0);
    for (i, (pixel, ray)) in image.pixels().iter().zip(&rays).enumerate() {
        // One sample through the box filter: the pixel is the id + 1 itself, 0 for a miss.
        let rendered = (pixel.x > 0.0).then(|| pixel.x as u32 - 1);
        let traversed = raw.closest(ray);
        match (rendered, traversed) {
            (None, None) => misses += 1,
            (Some(a), Some((b, t))) => {
                hits += 1;
                // Two triangles sharing the edge a ray passes through are both hit at the same t;
                // any other disagreement is a different hit.
                let t_rendered = triangles[a as usize].intersect(ray).map(|c| c.t);
                assert!(
                    a == b || t_rendered == Some(t),
                    "pixel {i}: expected the same triangle from the renderer and the traversal (or \
                     one hit at the same t), got {a} (t = {t_rendered:?}) and {b} (t = {t})"
                );
            }
            _ => panic!("pixel {i}: the renderer saw {rendered:?}, the traversal {traversed:?}"),
        }
    }
    // The view holds both terrain and sky.
    assert!(
        hits > rays.len() / 2,
        "expected more than half of the {} rays to hit the terrain, got {hits}",
        rays.len()
    );
    assert!(
        misses > rays.len() / 20,
        "expected more than a twentieth of the {} rays to miss it, got {misses}",
        rays.len()
    );
}

#[test]
fn the_measurement_counts_the_same_hits_and_reports_both_throughputs() {
    let plan = ThroughputPlan {
        cells: 40,
        size: 32,
        spp: 2,
        runs: 1,
    };
    let found = measure(&plan, &Progress::hidden()).unwrap();
    assert_eq!(found.triangles, 2 * 40 * 40, "triangles of 40 × 40 cells");
    assert_eq!(found.rays, 32 * 32 * 2, "rays of 32 × 32 pixels at 2 spp");
    assert_eq!(
        found.renderer_hits, found.raw_hits,
        "hits of the renderer against those of the raw traversal"
    );
    assert!(
        found.renderer_hits > 0 && found.renderer_hits < found.rays,
        "expected some but not all of the {} rays to hit, got {}",
        found.rays,
        found.renderer_hits
    );
    let table = found.markdown();
    for row in [
        "| renderer, Mrays/s |",
        "| raw obvhs traversal, Mrays/s |",
        "| renderer / raw",
    ] {
        assert!(
            table.contains(row),
            "expected the table to have the row {row:?}, got: {table}"
        );
    }
}
