//! The module's interface to the page: plain functions of numbers, found by their names.
//!
//! The page (a figure's Web Worker, `book/src/interactive/figures-worker.js`) writes a figure's
//! control values with `drt_set_value`, asks for a level with `drt_render`, and reads the
//! picture (or the error's message) from the module's memory at the pointer and length the
//! other functions return. Numbers alone cross the boundary, so the page needs no generated
//! glue. The state lives in one thread-local: each worker runs its own instance of the module,
//! on one thread.
#![allow(unsafe_code)] // `no_mangle` alone: the page calls these by name.

use std::cell::RefCell;

use crate::figure::{Figure, catalogue};
use crate::figures;

/// The most controls a figure has.
const MAX_CONTROLS: usize = 8;

struct State {
    figures: Vec<Figure>,
    catalogue: String,
    values: [f32; MAX_CONTROLS],
    picture: crate::Picture,
    message: String,
}

thread_local! {
    static STATE: RefCell<State> = RefCell::new({
        let figures = figures();
        State {
            catalogue: catalogue(&figures),
            figures,
            values: [0.0; MAX_CONTROLS],
            picture: crate::Picture { width: 0, height: 0, rgba: Vec::new() },
            message: String::new(),
        }
    });
}

/// Where the figures' JSON description starts in memory.
#[unsafe(no_mangle)]
pub extern "C" fn drt_catalogue_ptr() -> usize {
    STATE.with_borrow(|state| state.catalogue.as_ptr() as usize)
}

/// Its length in bytes.
#[unsafe(no_mangle)]
pub extern "C" fn drt_catalogue_len() -> usize {
    STATE.with_borrow(|state| state.catalogue.len())
}

/// Sets the value of control `index` for the next render; an index past the last is ignored.
#[unsafe(no_mangle)]
pub extern "C" fn drt_set_value(index: u32, value: f32) {
    STATE.with_borrow_mut(|state| {
        if let Some(slot) = state.values.get_mut(index as usize) {
            *slot = value;
        }
    });
}

/// Renders `figure` at `level` with the values set: 1 when its picture is ready, 0 when the
/// message says why not.
#[unsafe(no_mangle)]
pub extern "C" fn drt_render(figure: u32, level: u32) -> u32 {
    STATE.with_borrow_mut(|state| {
        let result = match state.figures.get(figure as usize) {
            Some(f) => f.picture(&state.values[..f.controls.len()], level),
            None => Err(crate::FigureError::NoFigure(figure as usize)),
        };
        match result {
            Ok(picture) => {
                state.picture = picture;
                state.message.clear();
                1
            }
            Err(error) => {
                state.message = format!("{error:#}");
                0
            }
        }
    })
}

/// Where the last picture's RGBA bytes start in memory.
#[unsafe(no_mangle)]
pub extern "C" fn drt_picture_ptr() -> usize {
    STATE.with_borrow(|state| state.picture.rgba.as_ptr() as usize)
}

/// The last picture's width.
#[unsafe(no_mangle)]
pub extern "C" fn drt_picture_width() -> u32 {
    STATE.with_borrow(|state| state.picture.width)
}

/// The last picture's height.
#[unsafe(no_mangle)]
pub extern "C" fn drt_picture_height() -> u32 {
    STATE.with_borrow(|state| state.picture.height)
}

/// Where the last error's message starts in memory.
#[unsafe(no_mangle)]
pub extern "C" fn drt_message_ptr() -> usize {
    STATE.with_borrow(|state| state.message.as_ptr() as usize)
}

/// Its length in bytes.
#[unsafe(no_mangle)]
pub extern "C" fn drt_message_len() -> usize {
    STATE.with_borrow(|state| state.message.len())
}
