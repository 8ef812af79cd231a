//! Small renders at fixed seeds as quantised text: the mean of each 4 × 4 block of a 16 × 16
//! image to three decimals. A change of a filter, a pattern, the camera or the film shows here;
//! float noise between machines does not.

use std::fmt::Write;

use ch03_antialiasing::filter::{AnyFilter, BoxFilter, FilterName};
use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::scene::SceneName;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use glam::UVec2;

fn block_means(image: &LinearImage) -> String {
    let mut text = String::new();
    for by in 0..4 {
        let row: Vec<String> = (0..4)
            .map(|bx| {
                let sum: f32 = (0..16)
                    .map(|i| image.get(bx * 4 + i % 4, by * 4 + i / 4).x)
                    .sum();
                format!("{:6.3}", sum / 16.0)
            })
            .collect();
        let _ = writeln!(text, "  {}", row.join(" "));
    }
    text
}

#[test]
fn zone_plate_at_4_spp_under_every_filter() {
    let pattern = PatternName::Stratified.build(4, 3).unwrap();
    let mut text = String::new();
    for filter in FilterName::ALL {
        let image = SceneName::ZonePlate
            .render(
                UVec2::splat(16),
                &pattern,
                filter.build(),
                3,
                &Progress::hidden(),
            )
            .unwrap();
        let _ = writeln!(text, "{filter}:");
        text.push_str(&block_means(&image));
    }
    insta::assert_snapshot!(text);
}

#[test]
fn edge_at_4_spp_with_every_pattern() {
    let mut text = String::new();
    for pattern in PatternName::ALL {
        let built = pattern.build(4, 3).unwrap();
        let filter = AnyFilter::Box(BoxFilter::default());
        let image = SceneName::Edge
            .render(UVec2::splat(16), &built, filter, 3, &Progress::hidden())
            .unwrap();
        let _ = writeln!(text, "{pattern}:");
        text.push_str(&block_means(&image));
    }
    insta::assert_snapshot!(text);
}
