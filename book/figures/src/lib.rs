//! The book's interactive figures: each chapter's own code, compiled to WebAssembly
//! (`wasm32-unknown-unknown`), drawing into a canvas on the chapter's page.
//!
//! A figure is a sample set or a scene of its chapter and a few controls (the generator, the
//! sampler and n, the aperture and the focus, η, g, …). The page asks its figure's Web Worker,
//! which runs the module off the page's main thread, for the picture at increasing levels:
//! level 0 at a quarter of the size, at once; each further level at twice the size of the one
//! before, once that one is drawn, the last at the full size. Every level of a scene is
//! the chapter's own render of it at that size, so the last one is exactly the image the chapter
//! makes of it. A sample set is drawn whole at once (one level).
//!
//! The static figures of the gallery stay on the pages, for readers without WebAssembly.
//! `exports.rs` is the module's interface to the page; `figure.rs` what every figure shares;
//! one file per chapter holds its figure.

mod ch01;
mod ch02;
mod ch03;
mod ch04;
mod ch05;
mod ch06;
mod ch07;
mod ch08;
mod ch09;
mod exports;
mod figure;
mod picture;
mod scatter;
mod scene_text;

pub use figure::{Control, ControlKind, Figure, FigureError, Values, catalogue};
pub use picture::Picture;

/// Every interactive figure, in chapter order.
#[must_use]
pub fn figures() -> Vec<Figure> {
    vec![
        ch01::figure(),
        ch02::figure(),
        ch03::figure(),
        ch04::figure(),
        ch05::figure(),
        ch06::figure(),
        ch07::figure(),
        ch08::figure(),
        ch09::figure(),
    ]
}
