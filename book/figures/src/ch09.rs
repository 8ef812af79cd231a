//! Chapter 09: the Cornell box path traced, with the depth cap and the estimator chosen.

use std::path::Path;

use ch09_path_tracing::estimator::Estimator;
use ch09_path_tracing::gallery::{capped_at, estimated_by};
use ch09_path_tracing::strategy::Strategy;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use glam::UVec2;

use crate::figure::{Control, Figure, Values};
use crate::scene_text::overrides;

/// The depth caps of the menu.
const DEPTHS: [u32; 7] = [0, 1, 2, 3, 4, 6, 8];

/// The samples per pixel.
const SPP: u32 = 4;

pub(crate) fn figure() -> Figure {
    Figure {
        id: "ch09-path",
        caption: "The Cornell box path traced. At depth 0 it is chapter 08's direct light; each \
                  bounce more carries the light one more reflection, most of it in the first \
                  two. The three estimators render the same box: the lobe's rays alone are noisy \
                  under the small light, light samples and MIS much less.",
        controls: vec![
            Control::choice("max_depth", &DEPTHS, 5),
            Control::choice("estimator", &Estimator::ALL.map(Estimator::name), 2),
        ],
        size: UVec2::new(192, 192),
        levels: 3,
        render,
    }
}

fn render(values: &Values, size: UVec2) -> anyhow::Result<LinearImage> {
    let shipped = Strategy::shipped().scene()?;
    let capped = capped_at(&shipped, DEPTHS[values.option(0)])?;
    let estimator = Estimator::ALL[values.option(1)];
    let scene = estimated_by(&capped, estimator, Path::new("cornell-box-path.toml"))?;
    scene.render(&overrides(SPP, size), &Progress::hidden())
}
