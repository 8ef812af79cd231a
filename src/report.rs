//! `drt report`: every chapter's speed-against-error experiment as CSV, plot and Markdown, and
//! `report.md`, the table of all chapters.

use std::fmt::Write as _;
use std::path::Path;

use drt_common::chapter::{Chapter, Experiment};
use drt_common::cli::{Progress, ensure_folder};
use drt_common::experiment::{
    efficiency_table, markdown_table, strategies, write_measurements_csv,
};
use drt_common::output::{LogLogPlot, write_text};

use crate::chapters::CHAPTERS;

/// Runs every chapter's experiment and writes `out/<crate>.csv`, `out/<crate>.svg`,
/// `out/<crate>.md` and `out/report.md`.
pub fn run(out: &Path, quiet: bool) -> anyhow::Result<()> {
    ensure_folder(out)?;
    let progress = Progress::new(0, "report", quiet);
    let mut report = String::from(
        "# Speed against error\n\nPer chapter and strategy, at the largest sample count: RMSE, \
         seconds per estimate, efficiency 1 / (MSE × seconds), efficiency relative to the \
         chapter's best strategy, and the slope of log RMSE against log n.\n",
    );
    for chapter in CHAPTERS {
        progress.label(chapter.crate_name());
        let experiment = chapter.experiment(&progress)?;
        write_chapter(out, *chapter, &experiment)?;
        let _ = write!(
            report,
            "\n## {} ({})\n\n{}\n\n{}",
            chapter.title(),
            chapter.crate_name(),
            experiment.description,
            efficiency_table(&experiment.measurements)
        );
    }
    progress.finish();
    write_text(&out.join("report.md"), &report)?;
    println!("wrote the report into {}", out.display());
    Ok(())
}

fn write_chapter(out: &Path, chapter: &dyn Chapter, experiment: &Experiment) -> anyhow::Result<()> {
    let name = chapter.crate_name();
    let rows = &experiment.measurements;
    write_measurements_csv(&out.join(format!("{name}.csv")), rows)?;

    let mut plot = LogLogPlot::new(
        &format!("{}: RMSE against time", chapter.title()),
        "seconds per estimate",
        "RMSE",
    );
    for s in strategies(rows) {
        let points = rows
            .iter()
            .filter(|m| m.strategy == s)
            .map(|m| (m.seconds, m.rmse))
            .collect();
        plot = plot.series(s, points);
    }
    plot.write_svg(&out.join(format!("{name}.svg")))?;

    let page = format!(
        "{}\n\n{}\n<details><summary>Every measurement</summary>\n\n{}\n</details>\n",
        experiment.description,
        efficiency_table(rows),
        markdown_table(rows)
    );
    write_text(&out.join(format!("{name}.md")), &page)?;
    Ok(())
}
