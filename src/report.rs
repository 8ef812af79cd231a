//! `drt report`: every chapter's speed-against-error experiment as CSV, plot and Markdown, and
//! `report.md`, the table of all chapters.

use std::fmt::Write as _;
use std::path::Path;

use drt_common::cli::{Progress, ensure_folder};
use drt_common::experiment::{efficiency_table, write_experiment_files};
use drt_common::output::write_text;

use crate::chapters;

/// Runs the experiment of each chapter that `names` choose (every chapter for none) and writes
/// `out/<crate>.csv`, `out/<crate>.svg`,
/// `out/<crate>.md` and `out/report.md`.
pub fn run(out: &Path, quiet: bool, names: &[String]) -> anyhow::Result<()> {
    let chosen = chapters::select(names)?;
    ensure_folder(out)?;
    let progress = Progress::new(0, "report", quiet);
    let mut report = String::from(
        "# Speed against error\n\nPer chapter and strategy, at the largest sample count: RMSE, \
         seconds per estimate, efficiency 1 / (MSE × seconds), efficiency relative to the \
         chapter's best strategy, and the slope of log RMSE against log n.\n",
    );
    for chapter in &chosen {
        progress.label(chapter.crate_name());
        let experiment = chapter.experiment(&progress)?;
        write_experiment_files(out, *chapter, &experiment)?;
        let _ = write!(
            report,
            "\n## {} ({})\n\n{}\n\n{}",
            chapter.title(),
            chapter.crate_name(),
            experiment.description,
            efficiency_table(&experiment.measurements)
        );
        if !experiment.notes.is_empty() {
            let _ = write!(report, "\n{}\n", experiment.notes.trim_end());
        }
    }
    progress.finish();
    write_text(&out.join("report.md"), &report)?;
    println!("wrote the report into {}", out.display());
    Ok(())
}
