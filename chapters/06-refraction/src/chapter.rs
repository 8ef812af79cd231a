//! The chapter as the whole-workspace jobs (`drt gallery`, `drt report`) see it.

use std::path::{Path, PathBuf};

use drt_common::chapter::{Chapter, Experiment};
use drt_common::cli::Progress;

use crate::experiment::{self, Plan};
use crate::gallery;

/// Chapter 06, reflection and refraction.
#[derive(Debug, Clone, Copy, Default)]
pub struct Refraction;

impl Chapter for Refraction {
    fn crate_name(&self) -> &'static str {
        "ch06-refraction"
    }

    fn title(&self) -> &'static str {
        "Reflection and refraction"
    }

    fn gallery_steps(&self) -> u64 {
        gallery::FIGURES.len() as u64
    }

    fn gallery(&self, dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
        gallery::write_figures(dir, progress)
    }

    fn experiment(&self, progress: &Progress) -> anyhow::Result<Experiment> {
        let plan = Plan::default();
        let (measurements, counts) = experiment::measure(&plan, progress)?;
        Ok(Experiment {
            description: experiment::description(&plan),
            measurements,
            notes: format!(
                "{}\n\n{}\n",
                experiment::rays_note(&counts),
                experiment::schlick_note()
            ),
        })
    }
}
