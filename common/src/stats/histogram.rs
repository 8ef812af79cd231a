//! Counting samples in the cells of a rectangle.

/// Counts of 2-D samples in a `columns × rows` grid over `[x0, x1) × [y0, y1)`.
///
/// Samples outside the rectangle are counted apart, so that a test can demand there are none.
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram2d {
    columns: usize,
    rows: usize,
    min: [f64; 2],
    max: [f64; 2],
    counts: Vec<u64>,
    outside: u64,
}

impl Histogram2d {
    /// An empty histogram over `[min.x, max.x) × [min.y, max.y)`.
    ///
    /// # Panics
    /// If a dimension is zero or the rectangle is empty (a test's own set-up error).
    #[must_use]
    pub fn new(columns: usize, rows: usize, min: [f64; 2], max: [f64; 2]) -> Self {
        assert!(columns > 0 && rows > 0, "a histogram needs cells");
        assert!(
            min[0] < max[0] && min[1] < max[1],
            "empty histogram rectangle"
        );
        Self {
            columns,
            rows,
            min,
            max,
            counts: vec![0; columns * rows],
            outside: 0,
        }
    }

    /// Counts one sample.
    pub fn add(&mut self, x: f64, y: f64) {
        let fx = (x - self.min[0]) / (self.max[0] - self.min[0]);
        let fy = (y - self.min[1]) / (self.max[1] - self.min[1]);
        if !(0.0..1.0).contains(&fx) || !(0.0..1.0).contains(&fy) {
            self.outside += 1;
            return;
        }
        let c = ((fx * self.columns as f64) as usize).min(self.columns - 1);
        let r = ((fy * self.rows as f64) as usize).min(self.rows - 1);
        self.counts[r * self.columns + c] += 1;
    }

    /// The counts, row by row (row 0 at `min.y`).
    #[must_use]
    pub fn counts(&self) -> &[u64] {
        &self.counts
    }

    /// How many samples fell outside the rectangle (or were NaN).
    #[must_use]
    pub fn outside(&self) -> u64 {
        self.outside
    }

    /// The rectangle `[x0, x1) × [y0, y1)` of cell `(column, row)`.
    #[must_use]
    pub fn cell_bounds(&self, column: usize, row: usize) -> ([f64; 2], [f64; 2]) {
        let w = (self.max[0] - self.min[0]) / self.columns as f64;
        let h = (self.max[1] - self.min[1]) / self.rows as f64;
        let x0 = self.min[0] + column as f64 * w;
        let y0 = self.min[1] + row as f64 * h;
        ([x0, y0], [x0 + w, y0 + h])
    }

    /// The number of columns and rows.
    #[must_use]
    pub fn shape(&self) -> (usize, usize) {
        (self.columns, self.rows)
    }

    /// The expected count of every cell for `samples` samples of the density `pdf(x, y)`, by the
    /// midpoint rule on a `k × k` grid inside each cell.
    #[must_use]
    pub fn expected_counts(
        &self,
        samples: u64,
        k: usize,
        pdf: impl Fn(f64, f64) -> f64,
    ) -> Vec<f64> {
        let mut expected = Vec::with_capacity(self.counts.len());
        for r in 0..self.rows {
            for c in 0..self.columns {
                let (lo, hi) = self.cell_bounds(c, r);
                let (w, h) = ((hi[0] - lo[0]) / k as f64, (hi[1] - lo[1]) / k as f64);
                let mut integral = 0.0;
                for j in 0..k {
                    for i in 0..k {
                        let x = lo[0] + (i as f64 + 0.5) * w;
                        let y = lo[1] + (j as f64 + 0.5) * h;
                        integral += pdf(x, y) * w * h;
                    }
                }
                expected.push(integral * samples as f64);
            }
        }
        expected
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_land_in_their_cells_and_outside_is_counted() {
        let mut h = Histogram2d::new(2, 2, [0.0, 0.0], [1.0, 1.0]);
        h.add(0.25, 0.25);
        h.add(0.75, 0.25);
        h.add(0.75, 0.75);
        h.add(1.0, 0.5);
        h.add(f64::NAN, 0.5);
        assert_eq!(h.counts(), &[1, 1, 0, 1]);
        assert_eq!(h.outside(), 2);
    }

    #[test]
    fn expected_counts_of_a_uniform_density_are_equal() {
        let h = Histogram2d::new(4, 2, [0.0, 0.0], [2.0, 1.0]);
        let e = h.expected_counts(800, 3, |_, _| 0.5);
        assert!(e.iter().all(|&c| (c - 100.0).abs() < 1e-9), "{e:?}");
    }
}
