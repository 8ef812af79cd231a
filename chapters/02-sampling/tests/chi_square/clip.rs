//! The exact area of a convex polygon inside an axis-aligned rectangle (Sutherland–Hodgman
//! clipping, then the shoelace formula): the expected share of a uniform sampler in a histogram
//! cell, also for the cells that an edge of the shape cuts.

/// The part of the convex `polygon` on the side of the line where `inside` holds, with the
/// crossing points found by `cross` (the point on the segment where the line is met).
fn clip_half_plane(
    polygon: &[(f64, f64)],
    inside: impl Fn((f64, f64)) -> bool,
    cross: impl Fn((f64, f64), (f64, f64)) -> (f64, f64),
) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(polygon.len() + 2);
    for (i, &a) in polygon.iter().enumerate() {
        let b = polygon[(i + 1) % polygon.len()];
        match (inside(a), inside(b)) {
            (true, true) => out.push(b),
            (true, false) => out.push(cross(a, b)),
            (false, true) => {
                out.push(cross(a, b));
                out.push(b);
            }
            (false, false) => {}
        }
    }
    out
}

/// The shoelace area of a simple polygon.
fn area(polygon: &[(f64, f64)]) -> f64 {
    let n = polygon.len();
    let twice: f64 = (0..n)
        .map(|i| {
            let (a, b) = (polygon[i], polygon[(i + 1) % n]);
            a.0 * b.1 - b.0 * a.1
        })
        .sum();
    twice.abs() / 2.0
}

/// The area of the convex `polygon` inside the rectangle `[lo.0, hi.0] × [lo.1, hi.1]`.
pub fn clipped_area(polygon: &[(f64, f64)], lo: [f64; 2], hi: [f64; 2]) -> f64 {
    let at_x = |x: f64| {
        move |a: (f64, f64), b: (f64, f64)| {
            let t = (x - a.0) / (b.0 - a.0);
            (x, a.1 + t * (b.1 - a.1))
        }
    };
    let at_y = |y: f64| {
        move |a: (f64, f64), b: (f64, f64)| {
            let t = (y - a.1) / (b.1 - a.1);
            (a.0 + t * (b.0 - a.0), y)
        }
    };
    let mut p = polygon.to_vec();
    p = clip_half_plane(&p, |q| q.0 >= lo[0], at_x(lo[0]));
    p = clip_half_plane(&p, |q| q.0 <= hi[0], at_x(hi[0]));
    p = clip_half_plane(&p, |q| q.1 >= lo[1], at_y(lo[1]));
    p = clip_half_plane(&p, |q| q.1 <= hi[1], at_y(hi[1]));
    if p.len() < 3 { 0.0 } else { area(&p) }
}

#[test]
fn clipping_gives_exact_areas() {
    let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
    assert_eq!(
        clipped_area(&square, [0.5, -1.0], [2.0, 2.0]),
        0.5,
        "area of the unit square right of x = 0.5"
    );
    assert_eq!(
        clipped_area(&square, [2.0, 0.0], [3.0, 1.0]),
        0.0,
        "area of the unit square inside [2, 3] × [0, 1], beside it"
    );
    let triangle = [(0.0, 0.0), (2.0, 0.0), (1.0, 1.0)];
    // The unit square [0,1]² holds the part of the triangle left of x = 1: area 1/2.
    assert!(
        (clipped_area(&triangle, [0.0, 0.0], [1.0, 1.0]) - 0.5).abs() < 1e-15,
        "area of the triangle inside [0, 1]²: expected 0.5 ± 1e-15, got {}",
        clipped_area(&triangle, [0.0, 0.0], [1.0, 1.0])
    );
    // Below y = 1/2 the triangle keeps 1 − (1/2)² = 3/4 of its area.
    assert!(
        (clipped_area(&triangle, [-1.0, 0.0], [3.0, 0.5]) - 0.75).abs() < 1e-15,
        "area of the triangle below y = 0.5: expected 0.75 ± 1e-15, got {}",
        clipped_area(&triangle, [-1.0, 0.0], [3.0, 0.5])
    );
}
