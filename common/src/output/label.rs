//! Text drawn into an image: the names of a figure's panels, so that a figure stands alone.
//!
//! The glyphs are font8x8's public-domain 8 × 8 bitmaps (ASCII, Latin-1 and Greek), each glyph
//! pixel drawn as a square of whole pixels, so the text stays sharp at any scale.

use font8x8::{BASIC_FONTS, GREEK_FONTS, LATIN_FONTS, UnicodeFonts};
use glam::Vec3;

use super::LinearImage;

/// The edge of a glyph's cell, in pixels at scale 1.
pub const GLYPH_SIZE: u32 = 8;

/// The width of `text` drawn at `scale`.
#[must_use]
pub fn text_width(text: &str, scale: u32) -> u32 {
    text.chars().count() as u32 * GLYPH_SIZE * scale
}

/// The rows of `c`'s glyph, bit `x` of a row lit at column `x`; `?` for a character the font
/// lacks.
fn glyph(c: char) -> [u8; 8] {
    BASIC_FONTS
        .get(c)
        .or_else(|| LATIN_FONTS.get(c))
        .or_else(|| GREEK_FONTS.get(c))
        .or_else(|| BASIC_FONTS.get('?'))
        .unwrap_or_default()
}

impl LinearImage {
    /// Draws `text` in `colour` with its top left corner at column `x`, row `y`, each glyph
    /// pixel a `scale` × `scale` square. What falls outside the image is left out.
    pub fn draw_text(&mut self, x: u32, y: u32, text: &str, scale: u32, colour: Vec3) {
        for (k, c) in text.chars().enumerate() {
            let left = x + k as u32 * GLYPH_SIZE * scale;
            for (row, bits) in glyph(c).into_iter().enumerate() {
                for column in 0..GLYPH_SIZE {
                    if bits & (1 << column) == 0 {
                        continue;
                    }
                    for dy in 0..scale {
                        for dx in 0..scale {
                            let px = left + column * scale + dx;
                            let py = y + row as u32 * scale + dy;
                            if px < self.width() && py < self.height() {
                                self.set(px, py, colour);
                            }
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lit(image: &LinearImage) -> usize {
        image.pixels().iter().filter(|p| **p == Vec3::ONE).count()
    }

    #[test]
    fn a_glyph_is_drawn_where_its_bits_are_at_every_scale() {
        let bits: u32 = glyph('A').iter().map(|row| row.count_ones()).sum();
        assert!(bits > 0);
        for scale in [1, 3] {
            let mut image = LinearImage::new(40, 40);
            image.draw_text(2, 3, "A", scale, Vec3::ONE);
            assert_eq!(lit(&image), (bits * scale * scale) as usize);
            // Nothing left of the cell or above it.
            assert!(
                (0..40).all(|y| image.get(0, y) == Vec3::ZERO && image.get(1, y) == Vec3::ZERO)
            );
            assert!((0..40).all(|x| image.get(x, 2) == Vec3::ZERO));
        }
    }

    #[test]
    fn greek_letters_have_glyphs_and_an_unknown_character_is_a_question_mark() {
        assert_ne!(glyph('η'), glyph('?'));
        assert_ne!(glyph('ξ'), glyph('?'));
        assert_eq!(glyph('→'), glyph('?'));
    }

    #[test]
    fn text_past_the_edge_is_clipped_not_a_panic() {
        let mut image = LinearImage::new(10, 6);
        image.draw_text(4, 2, "WIDE TEXT", 2, Vec3::ONE);
        assert!(lit(&image) > 0);
        assert_eq!(text_width("WIDE TEXT", 2), 144);
    }
}
