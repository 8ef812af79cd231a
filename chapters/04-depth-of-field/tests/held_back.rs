//! Tests the instructor keeps: hand-outs leave this module out, and the grader runs it.

use ch03_antialiasing::pinhole::Pinhole;
use ch04_depth_of_field::lens::LensSampler;
use ch04_depth_of_field::thin_lens::ThinLens;
use drt_common::camera::{Camera, CameraSample};
use glam::{UVec2, Vec2, Vec3};

/// A camera off the axes, with a wide image: no lens-plane axis is a world axis.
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

/// The lens samples of an 8 × 8 grid, off the cell centres.
fn lens_samples() -> impl Iterator<Item = Vec2> {
    (0..64).map(|k| Vec2::new((k % 8) as f32 + 0.25, (k / 8) as f32 + 0.75) / 8.0)
}

/// Rounding of `o + …` near `|o| ≈ 3.7`: a few ulps.
const TOLERANCE: f32 = 2e-6;

/// `ThinLens::lens_ray`. The plausible mistake: the ray's origin worked out again inside
/// `lens_ray` with the concentric map (`LensSampler::default()`, or chapter 02's
/// `sample_uniform_disk_concentric`) instead of by `lens_point`, which uses the lens's own
/// sampler. Every visible check of the polar and naive lenses calls `lens_point` itself, and the
/// renders (the focus scene's snapshot, the circle of confusion) use the concentric lens, so the
/// rays of a naive lens that start at concentric points pass them all; yet `sampler = "naive"`
/// in a scene file would then change nothing. Every ray must start at `lens_point` of its lens
/// sample, whatever the sampler and the film point.
#[test]
fn every_ray_starts_at_the_lens_point_of_its_own_sampler() {
    let p = pinhole();
    for sampler in LensSampler::ALL {
        let lens = ThinLens::new(p, 0.3, sampler).expect("a lens");
        for (k, u) in lens_samples().enumerate() {
            let film = Vec2::new((k * 7 % 64) as f32 + 0.5, (k * 5 % 48) as f32 + 0.5);
            let ray = lens.generate_ray(&CameraSample {
                film,
                lens: u,
                time: 0.0,
            });
            let want = lens.lens_point(u);
            assert!(
                (ray.origin - want).length() <= TOLERANCE,
                "{sampler} lens of radius 0.3, film point {film}, lens sample {u}: expected the \
                 ray to start at lens_point({u}) = {want} ± {TOLERANCE:e}, got {} ({:e} away)",
                ray.origin,
                (ray.origin - want).length()
            );
        }
    }
}

/// `ThinLens::lens_point`. The plausible mistake: ξ1 and ξ2 swapped on the way into the disc
/// map, `self.sampler.sample(Vec2::new(u.y, u.x))`. The polar and naive lenses then take the
/// radius from ξ1 and the angle from ξ2: the points stay in the lens plane and the aperture, the
/// polar lens stays uniform (`E[ρ²] = r²/2`) and the naive one clustered, and every ray still
/// meets its focal point, so only the focus scene's snapshot of block means can tell. The lens
/// point is exactly `o + r·(ζ1·s_x/|s_x| + ζ2·s_y/|s_y|)` for the sampler's own point
/// `ζ = sampler.sample(ξ1, ξ2)` of the unit disc.
#[test]
fn lens_points_are_the_samplers_disc_points_scaled_into_the_lens_plane() {
    let p = pinhole();
    let (right, down) = (p.s_x().normalize(), p.s_y().normalize());
    let radius = 0.3;
    for sampler in LensSampler::ALL {
        let lens = ThinLens::new(p, radius, sampler).expect("a lens");
        for u in lens_samples() {
            let zeta = sampler.sample(u);
            let want = p.origin() + radius * (zeta.x * right + zeta.y * down);
            let got = lens.lens_point(u);
            assert!(
                (got - want).length() <= TOLERANCE,
                "{sampler} lens of radius {radius}, lens sample {u} (ζ = {zeta}): expected \
                 o + r·(ζ1·s_x/|s_x| + ζ2·s_y/|s_y|) = {want} ± {TOLERANCE:e}, got {got} ({:e} \
                 away)",
                (got - want).length()
            );
        }
    }
}
