//! The commands every chapter has besides its own: its figures and its experiment.
//!
//! A chapter's clap `Command` enum flattens [`ChapterJob`] in
//! (`#[command(flatten)] Job(ChapterJob)`), so `ch01-random figures --out DIR` and
//! `drt sampling experiment --out DIR` work alike for every chapter and share one implementation.

use std::path::PathBuf;

use clap::Subcommand;

use super::{Progress, ensure_folder};
use crate::chapter::Chapter;
use crate::experiment::{efficiency_table, write_experiment_files};

/// A job that every chapter offers through [`Chapter`].
#[derive(Debug, Clone, PartialEq, Eq, Subcommand)]
pub enum ChapterJob {
    /// Write the chapter's figures (SVG or PNG) into a folder.
    Figures {
        /// The folder for the figures (created if needed).
        #[arg(long)]
        out: PathBuf,
        /// Show no progress bar.
        #[arg(long)]
        quiet: bool,
    },
    /// Run the speed-against-error experiment; write its CSV, plot and table into a folder.
    Experiment {
        /// The folder for `<chapter crate>.csv`, `.svg` and `.md` (created if needed).
        #[arg(long)]
        out: PathBuf,
        /// Show no progress bar.
        #[arg(long)]
        quiet: bool,
    },
}

impl ChapterJob {
    /// Runs the job for `chapter`.
    ///
    /// # Errors
    /// When the folder cannot be created or a file cannot be written.
    pub fn run(self, chapter: &dyn Chapter) -> anyhow::Result<()> {
        match self {
            Self::Figures { out, quiet } => {
                ensure_folder(&out)?;
                let label = format!("{} figures", chapter.crate_name());
                let progress = Progress::new(chapter.gallery_steps(), &label, quiet);
                let written = chapter.gallery(&out, &progress)?;
                progress.finish();
                println!("wrote {} figures into {}", written.len(), out.display());
            }
            Self::Experiment { out, quiet } => {
                ensure_folder(&out)?;
                let label = format!("{} experiment", chapter.crate_name());
                let progress = Progress::new(0, &label, quiet);
                let experiment = chapter.experiment(&progress)?;
                progress.finish();
                write_experiment_files(&out, chapter, &experiment)?;
                print!("{}", efficiency_table(&experiment.measurements));
            }
        }
        Ok(())
    }
}
