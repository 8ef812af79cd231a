//! Files the workspace writes: images, plots and tables, each written atomically (to a temporary
//! file beside the target, then renamed), so a failed run never leaves half a file behind.

mod atomic;
mod csv;
mod image;
mod label;
mod plot;

pub use atomic::{OutputError, check_writable, write_atomically, write_text};
pub use csv::CsvTable;
pub use image::{LinearImage, ReadImageError, linear_to_srgb};
pub use label::{GLYPH_SIZE, text_width};
pub use plot::{LinePlot, LogLogPlot, ScatterPlot, Series};
