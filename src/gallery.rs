//! `drt gallery`: every chapter's figures, one sub-folder per chapter.

use std::path::Path;

use drt_common::cli::{Progress, ensure_folder};

use crate::chapters::CHAPTERS;

/// Writes each chapter's figures into `out/<chapter crate>/`.
pub fn run(out: &Path, quiet: bool) -> anyhow::Result<()> {
    let steps = CHAPTERS.iter().map(|c| c.gallery_steps()).sum();
    let progress = Progress::new(steps, "gallery", quiet);
    let mut written = 0;
    for chapter in CHAPTERS {
        progress.label(chapter.crate_name());
        let dir = out.join(chapter.crate_name());
        ensure_folder(&dir)?;
        written += chapter.gallery(&dir, &progress)?.len();
    }
    progress.finish();
    println!("wrote {written} figures into {}", out.display());
    Ok(())
}
