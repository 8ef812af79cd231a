//! Markdown tables of measurements, for the report and the book.

use std::fmt::Write;

use super::{Measurement, convergence_slope, strategies};

/// Every measurement as a Markdown table: strategy, n, seconds, RMSE, efficiency.
#[must_use]
pub fn markdown_table(rows: &[Measurement]) -> String {
    let mut out =
        String::from("| strategy | n | seconds | RMSE | efficiency |\n|---|---:|---:|---:|---:|\n");
    for m in rows {
        let _ = writeln!(
            out,
            "| {} | {} | {:.3e} | {:.3e} | {:.3e} |",
            m.strategy,
            m.n,
            m.seconds,
            m.rmse,
            m.efficiency()
        );
    }
    out
}

/// One line per strategy, in the order they first appear: its RMSE, time and efficiency at its
/// largest sample count, its efficiency relative to the best strategy there, and the slope of
/// log RMSE against log n (−1/2 for an unbiased Monte Carlo estimator; near 0 once bias dominates).
#[must_use]
pub fn efficiency_table(rows: &[Measurement]) -> String {
    let strategies = strategies(rows);
    let last = |name: &str| {
        rows.iter()
            .filter(|m| m.strategy == name)
            .max_by_key(|m| m.n)
            .expect("every listed strategy has a row")
    };
    let best = strategies
        .iter()
        .map(|s| last(s).efficiency())
        .fold(0.0_f64, f64::max);
    let mut out = String::from(
        "| strategy | n | RMSE | seconds | efficiency | relative | slope |\n|---|---:|---:|---:|---:|---:|---:|\n",
    );
    for name in strategies {
        let m = last(name);
        let slope =
            convergence_slope(rows, name).map_or_else(|| "–".to_owned(), |s| format!("{s:.2}"));
        let relative = if best > 0.0 && best.is_finite() {
            format!("{:.3}", m.efficiency() / best)
        } else {
            "–".to_owned()
        };
        let _ = writeln!(
            out,
            "| {} | {} | {:.3e} | {:.3e} | {:.3e} | {} | {} |",
            name,
            m.n,
            m.rmse,
            m.seconds,
            m.efficiency(),
            relative,
            slope
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(strategy: &str, n: u64, seconds: f64, rmse: f64) -> Measurement {
        Measurement {
            strategy: strategy.to_owned(),
            n,
            seconds,
            rmse,
        }
    }

    #[test]
    fn efficiency_table_reports_slope_and_relative_efficiency() {
        let rows = [
            row("fast", 100, 1e-3, 0.1),
            row("fast", 10_000, 1e-1, 0.01),
            row("slow", 100, 2e-3, 0.1),
            row("slow", 10_000, 2e-1, 0.01),
        ];
        let table = efficiency_table(&rows);
        let fast = table.lines().find(|l| l.starts_with("| fast")).unwrap();
        let slow = table.lines().find(|l| l.starts_with("| slow")).unwrap();
        assert!(fast.contains("| 1.000 | -0.50 |"), "{fast}");
        assert!(slow.contains("| 0.500 | -0.50 |"), "{slow}");
    }
}
