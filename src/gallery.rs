//! `drt gallery`: every chapter's figures, one sub-folder per chapter.

use std::path::Path;

use drt_common::cli::{Progress, ensure_folder};

use crate::chapters;

/// Writes the figures of each chapter that `names` choose (every chapter for none) into
/// `out/<chapter crate>/`.
pub fn run(out: &Path, quiet: bool, names: &[String]) -> anyhow::Result<()> {
    let chosen = chapters::select(names)?;
    let steps = chosen.iter().map(|c| c.gallery_steps()).sum();
    let progress = Progress::new(steps, "gallery", quiet);
    let mut written = 0;
    for chapter in &chosen {
        progress.label(chapter.crate_name());
        let dir = out.join(chapter.crate_name());
        ensure_folder(&dir)?;
        written += chapter.gallery(&dir, &progress)?.len();
    }
    progress.finish();
    println!("wrote {written} figures into {}", out.display());
    Ok(())
}
