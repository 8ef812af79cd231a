//! A figure's picture as a canvas takes it: 8-bit sRGB with alpha, row by row.

use drt_common::output::{LinearImage, linear_to_srgb};

/// RGBA bytes, four per pixel, row by row from the top: what `ImageData` holds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Picture {
    /// Its width in pixels.
    pub width: u32,
    /// Its height in pixels.
    pub height: u32,
    /// Its bytes.
    pub rgba: Vec<u8>,
}

impl Picture {
    /// `image` encoded as the PNG figures are (sRGB, 8 bits), opaque.
    #[must_use]
    pub fn from_linear(image: &LinearImage) -> Self {
        let encode = |c: f32| (linear_to_srgb(c) * 255.0).round() as u8;
        let rgba = image
            .pixels()
            .iter()
            .flat_map(|p| [encode(p.x), encode(p.y), encode(p.z), u8::MAX])
            .collect();
        Self {
            width: image.width(),
            height: image.height(),
            rgba,
        }
    }
}
