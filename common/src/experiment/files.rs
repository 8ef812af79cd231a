//! The files of one chapter's experiment: CSV, log–log plot and Markdown tables.

use std::path::{Path, PathBuf};

use super::{efficiency_table, markdown_table, strategies, write_measurements_csv};
use crate::chapter::{Chapter, Experiment};
use crate::output::{LogLogPlot, OutputError, write_text};

/// Writes `<dir>/<crate>.csv` (every measurement), `<dir>/<crate>.svg` (RMSE against seconds per
/// estimate, one line per strategy, log–log) and `<dir>/<crate>.md` (the description, the
/// efficiency table, every measurement and the experiment's notes), and returns their paths.
///
/// # Errors
/// When a file cannot be written.
pub fn write_experiment_files(
    dir: &Path,
    chapter: &dyn Chapter,
    experiment: &Experiment,
) -> Result<Vec<PathBuf>, OutputError> {
    let name = chapter.crate_name();
    let rows = &experiment.measurements;
    let csv = dir.join(format!("{name}.csv"));
    write_measurements_csv(&csv, rows)?;

    let title = format!("{}: RMSE against time", chapter.title());
    let mut plot = LogLogPlot::new(&title, "seconds per estimate", "RMSE");
    for s in strategies(rows) {
        let points = rows
            .iter()
            .filter(|m| m.strategy == s)
            .map(|m| (m.seconds, m.rmse))
            .collect();
        plot = plot.series(s, points);
    }
    let svg = dir.join(format!("{name}.svg"));
    plot.write_svg(&svg)?;

    let mut page = format!(
        "{}\n\n{}\n<details><summary>Every measurement</summary>\n\n{}\n</details>\n",
        experiment.description,
        efficiency_table(rows),
        markdown_table(rows)
    );
    if !experiment.notes.is_empty() {
        page = format!("{page}\n{}\n", experiment.notes.trim_end());
    }
    let md = dir.join(format!("{name}.md"));
    write_text(&md, &page)?;
    Ok(vec![csv, svg, md])
}
