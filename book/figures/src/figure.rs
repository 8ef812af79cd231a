//! What every figure shares: its controls, their values, and its picture at each level.

use drt_common::output::LinearImage;
use glam::UVec2;
use serde::Serialize;

use crate::picture::Picture;

/// What a control of a figure lets the reader choose.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum ControlKind {
    /// A number from `min` to `max` in steps of `step` (a slider).
    Range {
        /// The smallest value.
        min: f32,
        /// The largest value.
        max: f32,
        /// The slider's step.
        step: f32,
        /// The value the figure opens with.
        initial: f32,
    },
    /// One of `options`, whose index is the value (a menu).
    Choice {
        /// The options' names, as the page shows them.
        options: Vec<String>,
        /// The index of the option the figure opens with.
        initial: usize,
    },
}

/// One control of a figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Control {
    /// Its label on the page.
    pub label: &'static str,
    /// What it chooses.
    #[serde(flatten)]
    pub kind: ControlKind,
}

impl Control {
    /// A slider from `min` to `max`.
    #[must_use]
    pub fn range(label: &'static str, min: f32, max: f32, step: f32, initial: f32) -> Self {
        let kind = ControlKind::Range {
            min,
            max,
            step,
            initial,
        };
        Self { label, kind }
    }

    /// A menu of `options`, opening on `initial`.
    #[must_use]
    pub fn choice<T: ToString>(label: &'static str, options: &[T], initial: usize) -> Self {
        let options = options.iter().map(ToString::to_string).collect();
        Self {
            label,
            kind: ControlKind::Choice { options, initial },
        }
    }

    /// The value the figure opens with.
    #[must_use]
    pub fn initial(&self) -> f32 {
        match self.kind {
            ControlKind::Range { initial, .. } => initial,
            ControlKind::Choice { initial, .. } => initial as f32,
        }
    }

    /// `value` if this control can take it.
    fn check(&self, value: f32) -> Result<f32, FigureError> {
        let refused = || FigureError::Value {
            label: self.label,
            value,
        };
        match &self.kind {
            ControlKind::Range { min, max, .. } if (*min..=*max).contains(&value) => Ok(value),
            ControlKind::Choice { options, .. }
                if value.fract() == 0.0 && (0.0..options.len() as f32).contains(&value) =>
            {
                Ok(value)
            }
            _ => Err(refused()),
        }
    }
}

/// The values of a figure's controls, checked against them, in the controls' order.
#[derive(Debug, Clone, PartialEq)]
pub struct Values(Vec<f32>);

impl Values {
    /// The number of control `index`.
    #[must_use]
    pub fn number(&self, index: usize) -> f32 {
        self.0[index]
    }

    /// The option index of control `index`, a menu.
    #[must_use]
    pub fn option(&self, index: usize) -> usize {
        self.0[index] as usize
    }
}

/// What a figure could not do.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// No figure has this number.
    #[error("there is no figure {0}")]
    NoFigure(usize),
    /// The figure has fewer or more controls than values were given.
    #[error("the figure has {expected} controls, and {given} values were given")]
    ValueCount {
        /// The figure's controls.
        expected: usize,
        /// The values given.
        given: usize,
    },
    /// A value its control cannot take.
    #[error("{label} cannot be {value}")]
    Value {
        /// The control's label.
        label: &'static str,
        /// The value refused.
        value: f32,
    },
    /// The level is past the figure's last.
    #[error("the figure has levels 0 to {last}, not {level}")]
    Level {
        /// The level asked for.
        level: u32,
        /// The figure's last level.
        last: u32,
    },
    /// The chapter's render refused the settings.
    #[error(transparent)]
    Render(#[from] anyhow::Error),
    /// A pixel came out NaN or infinite: a bug, never drawn.
    #[error("pixel ({x}, {y}) is not finite")]
    NotFinite {
        /// Its column.
        x: u32,
        /// Its row.
        y: u32,
    },
}

/// How a figure makes its image at a size.
pub type RenderFn = fn(&Values, UVec2) -> anyhow::Result<LinearImage>;

/// An interactive figure: a chapter's scene and the controls the reader turns.
#[derive(Debug, Clone, Serialize)]
pub struct Figure {
    /// Its name, as a page's `data-figure` names it.
    pub id: &'static str,
    /// What it shows, under the canvas.
    pub caption: &'static str,
    /// Its controls, in the order of their values.
    pub controls: Vec<Control>,
    /// Its size at the last level.
    #[serde(serialize_with = "size_as_array")]
    pub size: UVec2,
    /// How many levels it refines through; the last is at `size`.
    pub levels: u32,
    /// Its image at a size, from the values of its controls.
    #[serde(skip)]
    pub render: RenderFn,
}

fn size_as_array<S: serde::Serializer>(size: &UVec2, serializer: S) -> Result<S::Ok, S::Error> {
    size.to_array().serialize(serializer)
}

impl Figure {
    /// The values every control opens with.
    #[must_use]
    pub fn initial_values(&self) -> Vec<f32> {
        self.controls.iter().map(Control::initial).collect()
    }

    /// The size of level `level`: half of the next level's, the last at [`Self::size`].
    ///
    /// # Errors
    /// [`FigureError::Level`] past the last level.
    pub fn size_at(&self, level: u32) -> Result<UVec2, FigureError> {
        let last = self.levels - 1;
        if level > last {
            return Err(FigureError::Level { level, last });
        }
        Ok((self.size >> (last - level)).max(UVec2::ONE))
    }

    /// The picture at `level` for the controls' `values`, sRGB-encoded for a canvas.
    ///
    /// # Errors
    /// When a value is refused by its control, the level does not exist, the chapter refuses
    /// the render, or a pixel is not finite.
    pub fn picture(&self, values: &[f32], level: u32) -> Result<Picture, FigureError> {
        let values = self.check(values)?;
        let image = (self.render)(&values, self.size_at(level)?)?;
        if let Some(i) = image.pixels().iter().position(|p| !p.is_finite()) {
            let width = image.width() as usize;
            let (x, y) = ((i % width) as u32, (i / width) as u32);
            return Err(FigureError::NotFinite { x, y });
        }
        Ok(Picture::from_linear(&image))
    }

    fn check(&self, values: &[f32]) -> Result<Values, FigureError> {
        if values.len() != self.controls.len() {
            return Err(FigureError::ValueCount {
                expected: self.controls.len(),
                given: values.len(),
            });
        }
        let checked = self
            .controls
            .iter()
            .zip(values)
            .map(|(control, &value)| control.check(value))
            .collect::<Result<_, _>>()?;
        Ok(Values(checked))
    }
}

/// The figures as the page reads them: JSON, one object per figure, in order.
#[must_use]
pub fn catalogue(figures: &[Figure]) -> String {
    serde_json::to_string(figures).expect("figures are plain data")
}
