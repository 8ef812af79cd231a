//! Rays aimed exactly at the shared edges and vertices of closed meshes never slip through:
//! an icosphere built here and the cube of `tests/data/cube.obj`, triangle by triangle and through
//! both BVH layouts (Woop, Benthin & Wald 2013).

use std::path::Path;

use drt_common::accel::{BvhLayout, GeometryBuilder};
use drt_common::geometry::Ray;
use drt_common::glam::Vec3;
use drt_common::rng::{UnitInterval, stream_rng};
use drt_common::shapes::{Primitive, TriangleMesh};

const SEED: u64 = 0x3a7e;
const RAYS_PER_TARGET: u64 = 24;

/// An icosahedron subdivided `levels` times, its vertices on the sphere of radius `radius`
/// around `centre`; shared vertices are stored once, so neighbouring triangles share them
/// bit for bit.
fn icosphere(levels: u32, centre: Vec3, radius: f32) -> TriangleMesh {
    let g = (1.0 + 5f32.sqrt()) / 2.0;
    let mut positions: Vec<Vec3> = [
        (-1.0, g, 0.0),
        (1.0, g, 0.0),
        (-1.0, -g, 0.0),
        (1.0, -g, 0.0),
        (0.0, -1.0, g),
        (0.0, 1.0, g),
        (0.0, -1.0, -g),
        (0.0, 1.0, -g),
        (g, 0.0, -1.0),
        (g, 0.0, 1.0),
        (-g, 0.0, -1.0),
        (-g, 0.0, 1.0),
    ]
    .map(|(x, y, z)| Vec3::new(x, y, z).normalize())
    .to_vec();
    let mut triangles = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels {
        let mut midpoints = std::collections::HashMap::new();
        let mut midpoint = |a: u32, b: u32, positions: &mut Vec<Vec3>| {
            *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let m = (positions[a as usize] + positions[b as usize]).normalize();
                positions.push(m);
                (positions.len() - 1) as u32
            })
        };
        triangles = triangles
            .iter()
            .flat_map(|&[a, b, c]| {
                let ab = midpoint(a, b, &mut positions);
                let bc = midpoint(b, c, &mut positions);
                let ca = midpoint(c, a, &mut positions);
                [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
            })
            .collect();
    }
    TriangleMesh {
        positions: positions.iter().map(|&p| centre + radius * p).collect(),
        triangles,
        ..TriangleMesh::default()
    }
}

/// Every vertex and, per edge, its two end points' midpoint and two points at thirds.
fn targets(mesh: &TriangleMesh) -> Vec<Vec3> {
    let mut targets = mesh.positions.clone();
    for &[a, b, c] in &mesh.triangles {
        for (i, j) in [(a, b), (b, c), (c, a)] {
            let (p, q) = (mesh.positions[i as usize], mesh.positions[j as usize]);
            targets.extend([0.5, 1.0 / 3.0, 2.0 / 3.0].map(|s| p + s * (q - p)));
        }
    }
    targets
}

/// Rays from outside (2 to 4 away, within 60° of the outward direction) aimed exactly at each
/// target, and how many of them miss `hits`.
fn misses(mesh: &TriangleMesh, centre: Vec3, hits: impl Fn(&Ray) -> bool) -> (usize, usize) {
    let (mut missed, mut rays) = (0, 0);
    for (k, &target) in targets(mesh).iter().enumerate() {
        let mut rng = stream_rng(SEED, &[k as u64]);
        let outward = (target - centre).normalize();
        for _ in 0..RAYS_PER_TARGET {
            let jitter = Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32()) - 0.5;
            let away = (outward + 1.2 * jitter).normalize_or(outward);
            let origin = target + (2.0 + 2.0 * rng.unit_f32()) * away;
            let ray = Ray::new(origin, target - origin);
            missed += usize::from(!hits(&ray));
            rays += 1;
        }
    }
    (missed, rays)
}

/// No ray misses the mesh, tested against every triangle and through both BVHs.
fn assert_watertight(name: &str, mesh: &TriangleMesh, centre: Vec3) {
    let triangles: Vec<Primitive> = mesh
        .shapes()
        .expect("valid triangles")
        .into_iter()
        .map(Primitive::from)
        .collect();
    let (missed, rays) = misses(mesh, centre, |ray| {
        triangles.iter().any(|t| t.intersect(ray).is_some())
    });
    assert_eq!(
        missed, 0,
        "{name}: {missed} of {rays} rays slipped through the triangles"
    );
    for layout in [BvhLayout::Cwbvh, BvhLayout::Bvh2] {
        let mut builder = GeometryBuilder::new();
        builder.push_mesh(mesh, 0).expect("valid mesh");
        let geometry = builder.build_with(layout);
        let (missed, rays) = misses(mesh, centre, |ray| geometry.intersect(ray).is_some());
        assert_eq!(
            missed, 0,
            "{name}, {layout:?}: {missed} of {rays} rays slipped through"
        );
    }
}

#[test]
fn rays_at_the_edges_and_vertices_of_an_icosphere_never_miss() {
    for centre in [Vec3::ZERO, Vec3::new(300.0, -200.0, 100.0)] {
        let mesh = icosphere(2, centre, 1.5);
        assert_eq!(mesh.triangles.len(), 320);
        assert_watertight("icosphere", &mesh, centre);
    }
}

#[test]
fn rays_at_the_edges_and_vertices_of_the_obj_cube_never_miss() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/cube.obj");
    let mesh = TriangleMesh::load_obj(&path).expect("the cube loads");
    assert_eq!((mesh.positions.len(), mesh.triangles.len()), (8, 12));
    assert_watertight("cube.obj", &mesh, Vec3::ZERO);
}
