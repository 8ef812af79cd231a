//! The render loop's promises: every pixel gets exactly its samples, from its own stream; the
//! image does not depend on the thread count; non-finite radiance never reaches the film; bad
//! settings are refused with a sentence; a camera's lens and time are drawn only when it uses
//! them.

mod coverage;
mod determinism;
mod dimensions;
mod films;
mod non_finite;
mod scenes;
mod settings;
