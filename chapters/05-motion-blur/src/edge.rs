//! The closed form the chapter measures against: a black/white edge translating across the film.
//!
//! A white region `u ≥ e` (film coordinate `u` in pixels) whose edge moves linearly from
//! `e(t0) = e0` to `e(t1) = e1` covers the fraction `c(s) = clamp(x + 1 − e(s), 0, 1)` of the
//! pixel `[x, x + 1]` at `s = (t − t0)/(t1 − t0)`, so the box-filtered, time-averaged pixel is
//! `∫₀¹ c(s) ds = (G(x + 1 − e0) − G(x + 1 − e1)) / (e1 − e0)` with `G` the integral of the
//! clamp: `G(a) = 0` for `a ≤ 0`, `a²/2` on `[0, 1]`, `a − ½` beyond (and `c` itself when the
//! edge does not move). A still image of the edge at one instant is a step of one pixel; the
//! moving one is a ramp `v·T` pixels wide.

// ANCHOR: closed_form
/// `G(a) = ∫_{−∞}^{a} clamp(v, 0, 1) dv`.
fn clamp_integral(a: f64) -> f64 {
    if a <= 0.0 {
        0.0
    } else if a < 1.0 {
        a * a / 2.0
    } else {
        a - 0.5
    }
}

/// The exact value of pixel column `x` (covering `[x, x + 1]`) under a white region whose edge
/// moves from film coordinate `start` to `end` during the shutter, averaged over the pixel and
/// the shutter.
#[must_use]
pub fn moving_edge_pixel(x: u32, start: f64, end: f64) -> f64 {
    let right = f64::from(x) + 1.0;
    if start == end {
        return (right - start).clamp(0.0, 1.0);
    }
    (clamp_integral(right - start) - clamp_integral(right - end)) / (end - start)
}
// ANCHOR_END: closed_form

/// `H(a) = ∫_{−∞}^{a} clamp(v, 0, 1)² dv`.
fn clamp_square_integral(a: f64) -> f64 {
    if a <= 0.0 {
        0.0
    } else if a < 1.0 {
        a * a * a / 3.0
    } else {
        a - 2.0 / 3.0
    }
}

/// The variance of the fraction of pixel column `x` that the edge of [`moving_edge_pixel`]
/// covers at one instant drawn uniformly from the shutter: `∫₀¹ c(s)² ds − (∫₀¹ c(s) ds)²`, the
/// spread that one strobed image's random instant adds to the pixel (whose mean is
/// [`moving_edge_pixel`]).
#[must_use]
pub fn moving_edge_pixel_variance(x: u32, start: f64, end: f64) -> f64 {
    let right = f64::from(x) + 1.0;
    let mean = moving_edge_pixel(x, start, end);
    let square = if start == end {
        mean * mean
    } else {
        (clamp_square_integral(right - start) - clamp_square_integral(right - end)) / (end - start)
    };
    (square - mean * mean).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The variance over a fine grid of times of the coverage at each (exact for a still edge).
    fn variance_numerically(x: u32, start: f64, end: f64) -> f64 {
        let n = 100_000;
        let (mut sum, mut squares) = (0.0, 0.0);
        for i in 0..n {
            let edge = start + (end - start) * (f64::from(i) + 0.5) / f64::from(n);
            let coverage = moving_edge_pixel(x, edge, edge);
            sum += coverage;
            squares += coverage * coverage;
        }
        let mean = sum / f64::from(n);
        squares / f64::from(n) - mean * mean
    }

    /// The same average by the midpoint rule over a fine grid of times and film points.
    fn numerically(x: u32, start: f64, end: f64) -> f64 {
        let n = 2000;
        let mut covered = 0u64;
        for i in 0..n {
            let edge = start + (end - start) * (f64::from(i) + 0.5) / f64::from(n);
            for j in 0..n {
                let u = f64::from(x) + (f64::from(j) + 0.5) / f64::from(n);
                covered += u64::from(u >= edge);
            }
        }
        covered as f64 / f64::from(n * n)
    }

    /// Pixels and the edge's path from `start` to `end`: crossing the pixel, backwards, within
    /// it, ahead of it, behind it, and a long path.
    const CROSSINGS: [(u32, f64, f64); 7] = [
        (3, 2.0, 6.0),
        (4, 2.0, 6.0),
        (5, 6.0, 2.0),
        (2, 2.3, 2.8),
        (7, 2.0, 6.0),
        (1, 2.0, 6.0),
        (10, 0.0, 100.0),
    ];

    #[test]
    fn the_closed_form_is_the_average_over_pixel_and_shutter() {
        // The grid's error is at most about 2/n per dimension: 1e-3 over both.
        for (x, start, end) in CROSSINGS {
            let exact = moving_edge_pixel(x, start, end);
            let grid = numerically(x, start, end);
            assert!(
                (exact - grid).abs() < 1e-3,
                "pixel {x}, edge {start} → {end}: expected the grid's {grid:.6} ± 1e-3, got the \
                 closed form's {exact:.6}"
            );
        }
    }

    #[test]
    fn the_variance_over_the_shutter_is_the_grids() {
        // A grid of n times errs by about 1/n on each moment: 1e-4 at n = 10⁵, with room.
        // And an edge that stands still inside the pixel.
        for (x, start, end) in CROSSINGS.into_iter().chain([(3, 3.25, 3.25)]) {
            let exact = moving_edge_pixel_variance(x, start, end);
            let grid = variance_numerically(x, start, end);
            assert!(
                (exact - grid).abs() < 1e-4,
                "pixel {x}, edge {start} → {end}: variance: expected the grid's {grid:.6} ± 1e-4, \
                 got the closed form's {exact:.6}"
            );
        }
        // The pixel the edge leaves first (white a quarter of the time, rising): E[c²] = 1/12.
        let leaving = moving_edge_pixel_variance(2, 2.0, 6.0);
        assert!(
            (leaving - (1.0 / 12.0 - 1.0 / 64.0)).abs() < 1e-12,
            "variance of pixel 2, edge 2 → 6: expected 1/12 − 1/64 ± 1e-12, got {leaving}"
        );
        // A still edge has no spread, nor a pixel the edge never reaches.
        assert_eq!(
            moving_edge_pixel_variance(3, 3.25, 3.25),
            0.0,
            "variance of pixel 3 under a still edge at 3.25"
        );
        assert!(
            moving_edge_pixel_variance(9, 2.0, 6.0) < 1e-12,
            "variance of pixel 9, which the edge 2 → 6 never reaches: expected below 1e-12, \
             got {}",
            moving_edge_pixel_variance(9, 2.0, 6.0)
        );
    }

    #[test]
    fn a_still_edge_is_a_one_pixel_step_and_a_moving_one_a_ramp() {
        assert_eq!(
            moving_edge_pixel(3, 3.25, 3.25),
            0.75,
            "pixel 3 under a still edge at 3.25"
        );
        assert_eq!(
            moving_edge_pixel(1, 3.25, 3.25),
            0.0,
            "pixel 1 under a still edge at 3.25"
        );
        assert_eq!(
            moving_edge_pixel(5, 3.25, 3.25),
            1.0,
            "pixel 5 under a still edge at 3.25"
        );
        // Moving right by 4 pixels: the pixel the edge leaves first is white for its first
        // quarter of the shutter, half covered on average then (1/8); the columns after it rise
        // in steps of a quarter.
        let ramp: Vec<f64> = (2..6).map(|x| moving_edge_pixel(x, 2.0, 6.0)).collect();
        assert_eq!(
            ramp,
            [0.125, 0.375, 0.625, 0.875],
            "pixels 2 to 5 under an edge moving 2 → 6"
        );
    }
}
