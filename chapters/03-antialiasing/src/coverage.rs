//! Exact pixel coverage: the fraction of a square that a half-plane covers, by clipping the
//! square against the half-plane's line (one step of Sutherland & Hodgman 1974) and taking the
//! clipped polygon's area by the shoelace formula; and the fraction that a disc covers, by the
//! closed-form area of a disc within a rectangle.
//!
//! With the box filter over one pixel, a pixel's exact value is the fraction of it that a shape
//! covers; so these are the reference values of the chapter's edge experiment. Computed in f64.

use glam::DVec2;

/// The half-plane `{p : n·p ≤ c}`; `n` need not be of unit length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfPlane {
    /// The outward normal `n` of its boundary line.
    pub normal: DVec2,
    /// The offset `c`.
    pub offset: f64,
}

impl HalfPlane {
    /// The half-plane whose boundary passes through `point`, with outward normal `normal`.
    #[must_use]
    pub fn through(point: DVec2, normal: DVec2) -> Self {
        Self {
            normal,
            offset: normal.dot(point),
        }
    }

    /// The complementary half-plane `{p : n·p ≥ c}`, written as `{p : −n·p ≤ −c}`.
    #[must_use]
    pub fn complement(self) -> Self {
        Self {
            normal: -self.normal,
            offset: -self.offset,
        }
    }

    /// `n·p − c`: negative inside, zero on the line, positive outside.
    #[must_use]
    pub fn signed(&self, p: DVec2) -> f64 {
        self.normal.dot(p) - self.offset
    }

    /// Whether `p` lies in it (boundary included).
    #[must_use]
    pub fn contains(&self, p: DVec2) -> bool {
        self.signed(p) <= 0.0
    }
}

// ANCHOR: clip
/// The polygon `square ∩ half-plane`, at most five corners, in counter-clockwise order when the
/// square's are: each edge a→b keeps a if a is inside, and adds the crossing point
/// `a + (b − a)·s_a/(s_a − s_b)` where the signs `s` of a and b differ.
#[must_use]
pub fn clip_square(half_plane: &HalfPlane, min: DVec2, side: f64) -> Vec<DVec2> {
    let corners = [
        min,
        min + DVec2::new(side, 0.0),
        min + DVec2::new(side, side),
        min + DVec2::new(0.0, side),
    ];
    // SOLUTION: one Sutherland–Hodgman step: walk the square's edges, keep what is inside the line
    // Keep vertices of signed distance ≤ 0; an edge whose ends differ in sign adds its crossing,
    // which splits it in the ratio of the distances. The tests: a line through a vertex adds none.
    // DETAIL: for each edge (a, b) = (corners[i], corners[(i + 1) % 4]) with signed distances
    // sa = half_plane.signed(a), sb = …(b): push a when sa ≤ 0; when one is < 0 and the other
    // > 0 (strictly: a corner on the line adds no crossing), push a + (b − a)·sa/(sa − sb).
    let mut clipped = Vec::with_capacity(5);
    for i in 0..4 {
        let (a, b) = (corners[i], corners[(i + 1) % 4]);
        let (sa, sb) = (half_plane.signed(a), half_plane.signed(b));
        if sa <= 0.0 {
            clipped.push(a);
        }
        if (sa < 0.0 && sb > 0.0) || (sa > 0.0 && sb < 0.0) {
            clipped.push(a + (b - a) * (sa / (sa - sb)));
        }
    }
    clipped
    // END SOLUTION
}
// ANCHOR_END: clip

/// The area of a simple polygon by the shoelace formula, positive for counter-clockwise corners.
#[must_use]
pub fn polygon_area(corners: &[DVec2]) -> f64 {
    let n = corners.len();
    (0..n)
        .map(|i| corners[i].perp_dot(corners[(i + 1) % n]))
        .sum::<f64>()
        / 2.0
}

/// The fraction of the square `[min, min + side]²` that `half_plane` covers, in `[0, 1]`.
#[must_use]
pub fn square_coverage(half_plane: &HalfPlane, min: DVec2, side: f64) -> f64 {
    let area = polygon_area(&clip_square(half_plane, min, side));
    (area / (side * side)).clamp(0.0, 1.0)
}

/// The fraction of pixel `(x, y)`, the unit square at `(x, y)`, that `half_plane` covers.
#[must_use]
pub fn pixel_coverage(half_plane: &HalfPlane, x: u32, y: u32) -> f64 {
    square_coverage(half_plane, DVec2::new(f64::from(x), f64::from(y)), 1.0)
}

/// The area of the disc of radius `radius` about the origin within `[0, a] × [0, b]`, for
/// `a, b ≥ 0`: `a·b` when the corner lies inside, otherwise the rectangle up to where the circle
/// crosses `y = b`, plus the circular segment beyond, `∫ √(R² − t²) dt`.
#[must_use]
fn disc_quadrant_area(radius: f64, a: f64, b: f64) -> f64 {
    let (a, b) = (a.min(radius), b.min(radius));
    if a * a + b * b <= radius * radius {
        return a * b;
    }
    // ∫₀ᵗ √(R² − u²) du = (t·√(R² − t²) + R²·asin(t/R)) / 2.
    let chord_integral = |t: f64| {
        let t = t.min(radius);
        (t * (radius * radius - t * t).max(0.0).sqrt() + radius * radius * (t / radius).asin())
            / 2.0
    };
    let crossing = (radius * radius - b * b).max(0.0).sqrt();
    b * crossing + chord_integral(a) - chord_integral(crossing)
}

/// The signed area of the disc about the origin within the rectangle spanned by the origin and
/// `(x, y)`: negative when exactly one of them is; additive, so that rectangles follow by
/// inclusion and exclusion of their corners.
#[must_use]
fn signed_corner_area(radius: f64, x: f64, y: f64) -> f64 {
    (x.signum() * y.signum()) * disc_quadrant_area(radius, x.abs(), y.abs())
}

/// The fraction of the square `[min, min + side]²` that the disc of `radius` about `centre`
/// covers, exactly, in `[0, 1]`. A radius of 0 covers nothing.
#[must_use]
pub fn disc_square_coverage(centre: DVec2, radius: f64, min: DVec2, side: f64) -> f64 {
    if radius <= 0.0 {
        return 0.0;
    }
    let (lo, hi) = (min - centre, min + DVec2::splat(side) - centre);
    let area = signed_corner_area(radius, hi.x, hi.y)
        - signed_corner_area(radius, lo.x, hi.y)
        - signed_corner_area(radius, hi.x, lo.y)
        + signed_corner_area(radius, lo.x, lo.y);
    (area / (side * side)).clamp(0.0, 1.0)
}
