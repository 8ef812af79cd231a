//! The chapters, in lecture order: the one list that the whole-workspace jobs walk.

use anyhow::bail;
use drt_common::chapter::Chapter;

/// Every chapter of the workspace, in lecture order.
pub const CHAPTERS: &[&dyn Chapter] = &[
    &ch01_random::Random,
    &ch02_sampling::Sampling,
    &ch03_antialiasing::AntiAliasing,
    &ch04_depth_of_field::DepthOfField,
    &ch05_motion_blur::MotionBlur,
    &ch06_refraction::Refraction,
    &ch07_fuzzy::Fuzzy,
    &ch08_area_lights::AreaLights,
    &ch09_path_tracing::PathTracing,
];

/// The chapters that `names` choose, in lecture order: each name is a chapter's number (`01` or
/// `1`) or its crate name (`ch01-random`); no names choose every chapter.
///
/// # Errors
/// When a name chooses no chapter.
pub fn select(names: &[String]) -> anyhow::Result<Vec<&'static dyn Chapter>> {
    if names.is_empty() {
        return Ok(CHAPTERS.to_vec());
    }
    for name in names {
        if !CHAPTERS.iter().any(|c| chosen_by(*c, name)) {
            let known: Vec<&str> = CHAPTERS.iter().map(|c| c.crate_name()).collect();
            bail!(
                "--chapter {name:?} names no chapter: give a number such as 03 or a crate name, \
                 one of {}",
                known.join(", ")
            );
        }
    }
    Ok(CHAPTERS
        .iter()
        .copied()
        .filter(|c| names.iter().any(|name| chosen_by(*c, name)))
        .collect())
}

/// Whether `name` is the chapter's crate name or its number.
fn chosen_by(chapter: &dyn Chapter, name: &str) -> bool {
    let crate_name = chapter.crate_name();
    let number = crate_name
        .strip_prefix("ch")
        .and_then(|rest| rest.split('-').next())
        .and_then(|digits| digits.parse::<u32>().ok());
    crate_name == name || (number.is_some() && name.parse::<u32>().ok() == number)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(chosen: &[&dyn Chapter]) -> Vec<&'static str> {
        chosen.iter().map(|c| c.crate_name()).collect()
    }

    #[test]
    fn the_list_holds_every_chapter_folder_in_lecture_order() {
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/chapters");
        let mut folders: Vec<String> = std::fs::read_dir(root)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        folders.sort();
        let expected: Vec<String> = folders.iter().map(|f| format!("ch{f}")).collect();
        assert_eq!(names(CHAPTERS), expected);
    }

    #[test]
    fn chapters_are_chosen_by_number_or_crate_name_in_lecture_order() {
        // The last chapter by its crate name and the first by its number twice, out of order;
        // none is named, as a week's copy holds fewer.
        let (first, last) = (CHAPTERS[0], CHAPTERS[CHAPTERS.len() - 1]);
        let chosen = select(&[last.crate_name().into(), "1".into(), "01".into()]).unwrap();
        let mut expected = vec![first.crate_name(), last.crate_name()];
        expected.dedup();
        assert_eq!(names(&chosen), expected);
        assert_eq!(select(&[]).unwrap().len(), CHAPTERS.len());
    }

    #[test]
    fn a_name_that_chooses_nothing_is_refused_with_the_known_names() {
        // No later chapter is named: a week's copy leaves out every line of this file that does.
        for bad in ["10", "ch01", "antialiasing", ""] {
            let message = select(&[bad.into()]).err().unwrap().to_string();
            assert!(message.contains("ch01-random"), "{bad}: {message}");
        }
    }
}
