//! SVG plots with plotters: scatter plots of sample sets, log–log plots of error against time, and
//! line plots of a quantity against a parameter.
//!
//! A web page (the book's interactive figures, on `wasm32-unknown-unknown`) draws no plots, and
//! plotters would bring JavaScript glue there: on that target `write_svg` says so instead.

// There, what only the drawing reads is left unread.
#![cfg_attr(
    all(target_family = "wasm", target_os = "unknown"),
    allow(dead_code, unused_imports)
)]

use std::ops::Range;
use std::path::Path;

#[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
use plotters::coord::Shift;
#[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
use plotters::prelude::*;

use super::OutputError;
#[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
use super::write_text;

/// A named sequence of points, one line (or cloud) in a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend's label.
    pub name: String,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
}

/// One or more square scatter panels side by side, sharing their axis ranges.
#[derive(Debug, Clone)]
pub struct ScatterPlot {
    x_range: Range<f64>,
    y_range: Range<f64>,
    panels: Vec<Series>,
    panel_size: u32,
    dot_radius: u32,
}

/// A line plot on linear axes over given ranges, for a quantity against a parameter.
#[derive(Debug, Clone)]
pub struct LinePlot {
    title: String,
    x_label: String,
    y_label: String,
    x_range: Range<f64>,
    y_range: Range<f64>,
    series: Vec<Series>,
}

/// A log–log line plot, for error against time or sample count.
#[derive(Debug, Clone)]
pub struct LogLogPlot {
    title: String,
    x_label: String,
    y_label: String,
    series: Vec<Series>,
}

#[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
fn encode_error(path: &Path, e: impl std::fmt::Display) -> OutputError {
    OutputError::Encode {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

impl ScatterPlot {
    /// An empty plot over the given ranges.
    #[must_use]
    pub fn new(x_range: Range<f64>, y_range: Range<f64>) -> Self {
        Self {
            x_range,
            y_range,
            panels: Vec::new(),
            panel_size: 360,
            dot_radius: 1,
        }
    }

    /// Adds a panel titled `title` showing `points`.
    #[must_use]
    pub fn panel(mut self, title: &str, points: Vec<(f64, f64)>) -> Self {
        self.panels.push(Series {
            name: title.to_owned(),
            points,
        });
        self
    }

    /// Sets the side of each square panel in pixels (default 360).
    #[must_use]
    pub fn panel_size(mut self, pixels: u32) -> Self {
        self.panel_size = pixels;
        self
    }

    /// Writes the plot as SVG, atomically.
    ///
    /// # Errors
    /// When plotting or writing fails.
    #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
    pub fn write_svg(&self, path: &Path) -> Result<(), OutputError> {
        let mut svg = String::new();
        {
            let width = self.panel_size * self.panels.len().max(1) as u32;
            let root = SVGBackend::with_string(&mut svg, (width, self.panel_size + 30))
                .into_drawing_area();
            root.fill(&WHITE).map_err(|e| encode_error(path, e))?;
            let areas = root.split_evenly((1, self.panels.len().max(1)));
            for (area, panel) in areas.iter().zip(&self.panels) {
                self.draw_panel(area, panel)
                    .map_err(|e| encode_error(path, e))?;
            }
            root.present().map_err(|e| encode_error(path, e))?;
        }
        write_text(path, &svg)
    }

    #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
    fn draw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        panel: &Series,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.name, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(24)
            .y_label_area_size(32)
            .build_cartesian_2d(self.x_range.clone(), self.y_range.clone())?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(5)
            .y_labels(5)
            .draw()?;
        chart.draw_series(
            panel
                .points
                .iter()
                .map(|&p| Circle::new(p, self.dot_radius, BLUE.mix(0.6).filled())),
        )?;
        Ok(())
    }
}

impl LogLogPlot {
    /// An empty plot with a title and axis labels.
    #[must_use]
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Self {
            title: title.to_owned(),
            x_label: x_label.to_owned(),
            y_label: y_label.to_owned(),
            series: Vec::new(),
        }
    }

    /// Adds a line; points with a non-positive coordinate are left out (they have no logarithm).
    #[must_use]
    pub fn series(mut self, name: &str, points: Vec<(f64, f64)>) -> Self {
        let points = points
            .into_iter()
            .filter(|&(x, y)| x > 0.0 && y > 0.0 && x.is_finite() && y.is_finite())
            .collect();
        self.series.push(Series {
            name: name.to_owned(),
            points,
        });
        self
    }

    #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
    fn range(&self, axis: impl Fn(&(f64, f64)) -> f64) -> Range<f64> {
        let values = self.series.iter().flat_map(|s| s.points.iter().map(&axis));
        let (lo, hi) = values.fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        if lo.is_finite() && hi > lo {
            lo / 1.5..hi * 1.5
        } else if lo.is_finite() {
            lo / 2.0..lo * 2.0
        } else {
            1.0..10.0
        }
    }

    /// Writes the plot as SVG, atomically.
    ///
    /// # Errors
    /// When plotting or writing fails.
    #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
    pub fn write_svg(&self, path: &Path) -> Result<(), OutputError> {
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (720, 480)).into_drawing_area();
            self.draw(&root).map_err(|e| encode_error(path, e))?;
            root.present().map_err(|e| encode_error(path, e))?;
        }
        write_text(path, &svg)
    }

    #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(
                self.range(|p| p.0).log_scale(),
                self.range(|p| p.1).log_scale(),
            )?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&|v| format!("{v:.0e}"))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .draw()?;
        draw_lines(&mut chart, &self.series, SeriesLabelPosition::UpperRight)?;
        Ok(())
    }
}

impl LinePlot {
    /// An empty plot with a title, axis labels and ranges.
    #[must_use]
    pub fn new(
        title: &str,
        (x_label, x_range): (&str, Range<f64>),
        (y_label, y_range): (&str, Range<f64>),
    ) -> Self {
        Self {
            title: title.to_owned(),
            x_label: x_label.to_owned(),
            y_label: y_label.to_owned(),
            x_range,
            y_range,
            series: Vec::new(),
        }
    }

    /// Adds a line.
    #[must_use]
    pub fn series(mut self, name: &str, points: Vec<(f64, f64)>) -> Self {
        self.series.push(Series {
            name: name.to_owned(),
            points,
        });
        self
    }

    /// Writes the plot as SVG, atomically.
    ///
    /// # Errors
    /// When plotting or writing fails.
    #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
    pub fn write_svg(&self, path: &Path) -> Result<(), OutputError> {
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (720, 480)).into_drawing_area();
            self.draw(&root).map_err(|e| encode_error(path, e))?;
            root.present().map_err(|e| encode_error(path, e))?;
        }
        write_text(path, &svg)
    }

    #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(self.x_range.clone(), self.y_range.clone())?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .draw()?;
        draw_lines(&mut chart, &self.series, SeriesLabelPosition::LowerLeft)
    }
}

/// Draws each of `series` as a line with dots, in its own colour, and their legend at `legend`.
#[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
fn draw_lines<'a, DB: DrawingBackend + 'a, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    series: &[Series],
    legend: SeriesLabelPosition,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    for (i, s) in series.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart
            .draw_series(LineSeries::new(
                s.points.iter().copied(),
                color.stroke_width(2),
            ))?
            .label(&s.name)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
            });
        chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(legend)
        .draw()?;
    Ok(())
}

#[cfg(all(target_family = "wasm", target_os = "unknown"))]
mod web {
    use std::path::Path;

    use super::{LinePlot, LogLogPlot, OutputError, ScatterPlot};

    fn no_plots_here(path: &Path) -> OutputError {
        OutputError::Encode {
            path: path.to_path_buf(),
            message: "a web page draws no plots".to_owned(),
        }
    }

    impl ScatterPlot {
        /// Refuses: a web page draws no plots.
        ///
        /// # Errors
        /// Always.
        pub fn write_svg(&self, path: &Path) -> Result<(), OutputError> {
            Err(no_plots_here(path))
        }
    }

    impl LogLogPlot {
        /// Refuses: a web page draws no plots.
        ///
        /// # Errors
        /// Always.
        pub fn write_svg(&self, path: &Path) -> Result<(), OutputError> {
            Err(no_plots_here(path))
        }
    }

    impl LinePlot {
        /// Refuses: a web page draws no plots.
        ///
        /// # Errors
        /// Always.
        pub fn write_svg(&self, path: &Path) -> Result<(), OutputError> {
            Err(no_plots_here(path))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plots_are_written_as_svg() {
        let dir = tempfile::tempdir().unwrap();
        let scatter = dir.path().join("s.svg");
        ScatterPlot::new(0.0..1.0, 0.0..1.0)
            .panel("a", vec![(0.5, 0.5)])
            .panel("b", vec![(0.25, 0.75)])
            .write_svg(&scatter)
            .unwrap();
        let text = std::fs::read_to_string(&scatter).unwrap();
        assert!(text.starts_with("<svg") && text.contains("<circle"));
        let line = dir.path().join("line.svg");
        LinePlot::new("t", ("angle", 0.0..90.0), ("energy", 0.0..1.0))
            .series("x", vec![(0.0, 1.0), (45.0, 0.9), (90.0, 0.5)])
            .write_svg(&line)
            .unwrap();
        assert!(
            std::fs::read_to_string(&line)
                .unwrap()
                .contains("<polyline")
        );
        let loglog = dir.path().join("l.svg");
        LogLogPlot::new("t", "seconds", "RMSE")
            .series("x", vec![(1e-3, 0.1), (1e-2, 0.03), (0.0, 1.0)])
            .write_svg(&loglog)
            .unwrap();
        assert!(
            std::fs::read_to_string(&loglog)
                .unwrap()
                .contains("seconds")
        );
    }
}
