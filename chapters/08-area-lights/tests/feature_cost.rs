//! A feature costs nothing where a scene does not use it, and changes nothing either: the
//! capstone with its features switched off one after another renders through chapter 08 bit for
//! bit as through the earliest chapter that can render it.

use ch03_antialiasing::scene_file::RenderOverrides;
use ch08_area_lights::feature_cost::{render_through, variants};
use glam::UVec2;

#[test]
fn every_variant_renders_the_same_through_its_earliest_chapter() {
    let overrides = RenderOverrides {
        spp: Some(4),
        seed: Some(3),
        resolution: Some(UVec2::new(32, 18)),
        threads: Some(2),
    };
    let variants = variants().expect("the capstone's variants");
    assert_eq!(
        variants
            .iter()
            .map(|(_, chapter, _)| *chapter)
            .collect::<Vec<_>>(),
        [8, 7, 6, 5, 4, 3],
        "one variant per feature, newest first"
    );
    let mut previous: Option<Vec<[u32; 3]>> = None;
    for (name, chapter, description) in &variants {
        let newest = render_through(8, description, &overrides)
            .unwrap_or_else(|e| panic!("{name} through chapter 08: {e:#}"));
        let earliest = render_through(*chapter, description, &overrides)
            .unwrap_or_else(|e| panic!("{name} through chapter {chapter:02}: {e:#}"));
        assert_eq!(
            newest.bits(),
            earliest.bits(),
            "{name}: chapter 08's image (left) against chapter {chapter:02}'s (right)"
        );
        if *chapter < 8 {
            // An earlier chapter must refuse what it cannot render, so the variant really
            // switched the feature off rather than letting it be ignored.
            assert!(
                render_through(*chapter, &variants[0].2, &overrides).is_err(),
                "expected chapter {chapter:02} to refuse the full capstone, got an image"
            );
        }
        // Each variant switches something off that shows.
        let image = newest.bits();
        assert_ne!(
            previous.as_ref(),
            Some(&image),
            "{name} differs from the variant before it"
        );
        previous = Some(image);
    }
}
