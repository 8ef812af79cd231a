//! Every interactive figure draws at every level, changes when a control does, refuses what
//! its controls cannot take, and is placed on a page of the book.

use std::collections::BTreeSet;

use drt_figures::{ControlKind, Figure, FigureError, figures};

/// For each control in turn, a value other than its initial one: the far end of a slider, the
/// next option of a menu.
fn other_value(figure: &Figure, index: usize) -> Vec<f32> {
    let mut values = figure.initial_values();
    values[index] = match &figure.controls[index].kind {
        ControlKind::Range {
            min, max, initial, ..
        } => {
            if initial == max {
                *min
            } else {
                *max
            }
        }
        ControlKind::Choice { options, initial } => ((initial + 1) % options.len()) as f32,
    };
    values
}

#[test]
fn every_figure_draws_every_level_at_its_size_the_last_at_full_size() {
    for figure in figures() {
        let values = figure.initial_values();
        for level in 0..figure.levels {
            let picture = figure.picture(&values, level).unwrap();
            let size = figure.size_at(level).unwrap();
            assert_eq!(
                (picture.width, picture.height),
                (size.x, size.y),
                "{}",
                figure.id
            );
            assert_eq!(picture.rgba.len(), (size.x * size.y * 4) as usize);
        }
        assert_eq!(figure.size_at(figure.levels - 1).unwrap(), figure.size);
        if figure.levels > 1 {
            assert_eq!(figure.size_at(0).unwrap() * 2, figure.size_at(1).unwrap());
        }
    }
}

#[test]
fn every_control_changes_the_coarse_picture() {
    for figure in figures() {
        let initial = figure.picture(&figure.initial_values(), 0).unwrap();
        for index in 0..figure.controls.len() {
            let changed = figure.picture(&other_value(&figure, index), 0).unwrap();
            assert_ne!(
                initial.rgba, changed.rgba,
                "{}: {} changes nothing",
                figure.id, figure.controls[index].label
            );
        }
    }
}

#[test]
fn every_control_at_either_end_renders_finite_pixels() {
    // Zero apertures and shutters, η = 1, g = 0, the smallest light: the hard cases of the
    // chapters, reached by a reader's slider. `picture` refuses any pixel that is not finite.
    for figure in figures() {
        for (index, control) in figure.controls.iter().enumerate() {
            let ends = match &control.kind {
                ControlKind::Range { min, max, .. } => vec![*min, *max],
                ControlKind::Choice { options, .. } => {
                    (0..options.len()).map(|i| i as f32).collect()
                }
            };
            for end in ends {
                let mut values = figure.initial_values();
                values[index] = end;
                if let Err(error) = figure.picture(&values, 0) {
                    panic!("{} with {} = {end}: {error}", figure.id, control.label);
                }
            }
        }
    }
}

#[test]
fn values_a_control_cannot_take_are_refused() {
    for figure in figures() {
        let values = figure.initial_values();
        let fewer = &values[..values.len() - 1];
        assert!(matches!(
            figure.picture(fewer, 0),
            Err(FigureError::ValueCount { .. })
        ));
        assert!(matches!(
            figure.picture(&values, figure.levels),
            Err(FigureError::Level { .. })
        ));
        for (index, control) in figure.controls.iter().enumerate() {
            let refused: Vec<f32> = match &control.kind {
                ControlKind::Range { min, max, .. } => vec![min - 1.0, max + 1.0, f32::NAN],
                ControlKind::Choice { options, .. } => {
                    vec![-1.0, options.len() as f32, 0.5, f32::INFINITY]
                }
            };
            for value in refused {
                let mut values = values.clone();
                values[index] = value;
                assert!(
                    matches!(figure.picture(&values, 0), Err(FigureError::Value { .. })),
                    "{}: {} = {value} was taken",
                    figure.id,
                    control.label
                );
            }
        }
    }
}

#[test]
fn the_catalogue_is_the_figures_in_order() {
    let figures = figures();
    let catalogue: serde_json::Value =
        serde_json::from_str(&drt_figures::catalogue(&figures)).unwrap();
    let listed = catalogue.as_array().unwrap();
    assert_eq!(listed.len(), figures.len());
    for (entry, figure) in listed.iter().zip(&figures) {
        assert_eq!(entry["id"], figure.id);
        assert_eq!(entry["levels"], figure.levels);
        assert_eq!(entry["size"][0], figure.size.x);
        let controls = entry["controls"].as_array().unwrap();
        assert_eq!(controls.len(), figure.controls.len());
        assert!(
            controls
                .iter()
                .all(|c| c["kind"] == "range" || c["kind"] == "choice")
        );
    }
}

#[test]
fn every_figure_sits_on_one_page_and_every_page_names_a_figure_that_exists() {
    let ids: BTreeSet<&str> = figures().iter().map(|f| f.id).collect();
    assert_eq!(ids.len(), figures().len(), "two figures share an id");
    let pages = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../src");
    let mut placed = Vec::new();
    for entry in std::fs::read_dir(pages).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            let text = std::fs::read_to_string(&path).unwrap();
            // A holder as the page script finds it (the appendix names the form in prose).
            let holder = "<div class=\"drt-figure\" data-figure=\"";
            for (_, rest) in text
                .match_indices(holder)
                .map(|(i, _)| text.split_at(i + holder.len()))
            {
                let id = rest.split('"').next().unwrap().to_owned();
                assert!(
                    ids.contains(id.as_str()),
                    "{} names no figure {id}",
                    path.display()
                );
                placed.push(id);
            }
        }
    }
    placed.sort();
    let expected: Vec<String> = ids.iter().map(|id| (*id).to_owned()).collect();
    assert_eq!(placed, expected, "each figure is placed once");
}
