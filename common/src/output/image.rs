//! Linear RGB images, written as EXR (linear, for numbers) or PNG (sRGB-encoded, for eyes).

use std::io::{Cursor, Write};
use std::path::Path;

use glam::Vec3;
use image::{ImageFormat, Rgb32FImage, RgbImage};

use super::{OutputError, check_writable, write_atomically};

/// An image that could not be read.
#[derive(Debug, thiserror::Error)]
#[error("cannot read the image {path}: {message}")]
pub struct ReadImageError {
    /// The file.
    pub path: std::path::PathBuf,
    /// What went wrong.
    pub message: String,
}

/// An image of linear RGB radiance, row by row from the top.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearImage {
    width: u32,
    height: u32,
    pixels: Vec<Vec3>,
}

/// The sRGB transfer function (IEC 61966-2-1) from linear `[0, 1]` to encoded `[0, 1]`:
/// linear below 0.003 130 8, a 1/2.4 power above.
#[must_use]
pub fn linear_to_srgb(linear: f32) -> f32 {
    let c = linear.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

impl LinearImage {
    /// A black image.
    #[must_use]
    pub fn new(width: u32, height: u32) -> Self {
        Self {
            width,
            height,
            pixels: vec![Vec3::ZERO; width as usize * height as usize],
        }
    }

    /// Width in pixels.
    #[must_use]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The pixel at column `x`, row `y` (row 0 at the top).
    #[must_use]
    pub fn get(&self, x: u32, y: u32) -> Vec3 {
        self.pixels[self.index(x, y)]
    }

    /// Sets the pixel at column `x`, row `y`.
    pub fn set(&mut self, x: u32, y: u32, value: Vec3) {
        let i = self.index(x, y);
        self.pixels[i] = value;
    }

    /// The mean colour of each 4 × 4 block of pixels, to three decimals: one line per row of
    /// blocks, blocks separated by ` | `. A summary of a small render for snapshot tests, which a
    /// change of the picture alters and float noise between machines does not.
    #[must_use]
    pub fn block_means(&self) -> String {
        let mut rows = Vec::new();
        for by in 0..self.height / 4 {
            let blocks: Vec<String> = (0..self.width / 4)
                .map(|bx| {
                    let sum: Vec3 = (0..16)
                        .map(|i| self.get(bx * 4 + i % 4, by * 4 + i / 4))
                        .sum();
                    let m = sum / 16.0;
                    format!("{:.3} {:.3} {:.3}", m.x, m.y, m.z)
                })
                .collect();
            rows.push(blocks.join(" | ") + "\n");
        }
        rows.concat()
    }

    /// All pixels, row by row.
    #[must_use]
    pub fn pixels(&self) -> &[Vec3] {
        &self.pixels
    }

    /// The pixels' bit patterns, row by row: equal exactly when two images are the same bit for
    /// bit (which `==` on floats is not, for NaN and signed zeros).
    #[must_use]
    pub fn bits(&self) -> Vec<[u32; 3]> {
        self.pixels
            .iter()
            .map(|p| p.to_array().map(f32::to_bits))
            .collect()
    }

    /// The sum over pixels of the squared difference from `reference`, averaged over the three
    /// channels: divided by the pixel count, the mean squared error of the image.
    #[must_use]
    pub fn squared_error(&self, reference: &Self) -> f64 {
        let pairs = self.pixels.iter().zip(&reference.pixels);
        pairs
            .map(|(a, b)| f64::from((*a - *b).length_squared()) / 3.0)
            .sum()
    }

    fn index(&self, x: u32, y: u32) -> usize {
        assert!(
            x < self.width && y < self.height,
            "pixel ({x}, {y}) outside the image"
        );
        y as usize * self.width as usize + x as usize
    }

    /// Checks, before the render that makes an image, that it could be written to `path`: a
    /// `.png` or `.exr` name, in a folder that exists and takes new files, not a folder itself.
    ///
    /// # Errors
    /// [`OutputError`] saying which.
    pub fn check_output(path: &Path) -> Result<(), OutputError> {
        check_writable(path)?;
        format_of(path).map(drop)
    }

    /// Writes the image as `.png` (sRGB-encoded, 8 bits) or `.exr` (linear, 32-bit float),
    /// chosen by the extension, atomically.
    ///
    /// # Errors
    /// When the extension is neither, a pixel is NaN or infinite (a bug upstream that must not
    /// be hidden by the encoder), or the file cannot be written.
    pub fn write(&self, path: &Path) -> Result<(), OutputError> {
        let format = format_of(path)?;
        if let Some(i) = self.pixels.iter().position(|p| !p.is_finite()) {
            return Err(OutputError::Encode {
                path: path.to_path_buf(),
                message: format!(
                    "pixel ({}, {}) is {} (not finite)",
                    i % self.width as usize,
                    i / self.width as usize,
                    self.pixels[i]
                ),
            });
        }
        let mut bytes = Cursor::new(Vec::new());
        let encoded = match format {
            ImageFormat::Png => self.to_srgb8().write_to(&mut bytes, format),
            _ => self.to_rgb32f().write_to(&mut bytes, format),
        };
        encoded.map_err(|e| OutputError::Encode {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        write_atomically(path, |w: &mut dyn Write| {
            w.write_all(bytes.get_ref())
                .map_err(|source| OutputError::Io {
                    path: path.to_path_buf(),
                    source,
                })
        })
    }

    /// Reads a linear `.exr` image, such as a converged reference written by [`Self::write`].
    ///
    /// # Errors
    /// [`ReadImageError`] when the file cannot be read or decoded, or a pixel is not finite.
    pub fn read_exr(path: &Path) -> Result<Self, ReadImageError> {
        let failed = |message: String| ReadImageError {
            path: path.to_path_buf(),
            message,
        };
        let decoded = image::ImageReader::open(path)
            .map_err(|e| failed(e.to_string()))?
            .with_guessed_format()
            .map_err(|e| failed(e.to_string()))?
            .decode()
            .map_err(|e| failed(e.to_string()))?
            .into_rgb32f();
        let mut read = Self::new(decoded.width(), decoded.height());
        for (x, y, p) in decoded.enumerate_pixels() {
            let value = Vec3::from(p.0);
            if !value.is_finite() {
                return Err(failed(format!("pixel ({x}, {y}) is {value} (not finite)")));
            }
            read.set(x, y, value);
        }
        Ok(read)
    }

    fn to_srgb8(&self) -> RgbImage {
        RgbImage::from_fn(self.width, self.height, |x, y| {
            let p = self.get(x, y);
            let encode = |c: f32| (linear_to_srgb(c) * 255.0).round() as u8;
            image::Rgb([encode(p.x), encode(p.y), encode(p.z)])
        })
    }

    fn to_rgb32f(&self) -> Rgb32FImage {
        Rgb32FImage::from_fn(self.width, self.height, |x, y| {
            let p = self.get(x, y);
            image::Rgb([p.x, p.y, p.z])
        })
    }
}

/// The format an image file's extension names: `.png` or `.exr`, in any case.
fn format_of(path: &Path) -> Result<ImageFormat, OutputError> {
    match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("png") => Ok(ImageFormat::Png),
        Some(e) if e.eq_ignore_ascii_case("exr") => Ok(ImageFormat::OpenExr),
        _ => Err(OutputError::UnknownFormat {
            path: path.to_path_buf(),
            expected: ".png or .exr",
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_transfer_matches_the_standard() {
        assert_eq!(linear_to_srgb(0.0), 0.0);
        assert!((linear_to_srgb(1.0) - 1.0).abs() < 1e-6);
        // 18 % grey encodes to about 0.461 (118 of 255).
        assert!((linear_to_srgb(0.18) - 0.4613).abs() < 1e-3);
        // The linear segment and the power segment meet at the threshold.
        assert!((linear_to_srgb(0.003_130_8) - 0.040_45).abs() < 1e-4);
    }

    #[test]
    fn png_and_exr_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let mut img = LinearImage::new(3, 2);
        img.set(1, 0, Vec3::new(0.18, 1.0, 0.0));
        let png = dir.path().join("a.png");
        let exr = dir.path().join("a.exr");
        img.write(&png).unwrap();
        img.write(&exr).unwrap();
        let back = image::open(&png).unwrap().to_rgb8();
        assert_eq!(back.get_pixel(1, 0).0, [118, 255, 0]);
        let back = image::open(&exr).unwrap().to_rgb32f();
        assert_eq!(back.get_pixel(1, 0).0, [0.18, 1.0, 0.0]);
        img.set(2, 1, Vec3::new(1e-7, 3.5e4, 0.123_456_79));
        img.write(&exr).unwrap();
        assert_eq!(LinearImage::read_exr(&exr).unwrap(), img, "bit for bit");
        let error = LinearImage::read_exr(&dir.path().join("missing.exr")).unwrap_err();
        assert!(error.to_string().contains("missing.exr"), "{error}");
    }

    #[test]
    fn non_finite_pixels_and_unknown_formats_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let mut img = LinearImage::new(2, 2);
        img.set(1, 1, Vec3::new(f32::NAN, 0.0, 0.0));
        let err = img.write(&dir.path().join("a.png")).unwrap_err();
        assert!(err.to_string().contains("pixel (1, 1)"), "{err}");
        let err = LinearImage::new(1, 1)
            .write(&dir.path().join("a.jpg"))
            .unwrap_err();
        assert!(matches!(err, OutputError::UnknownFormat { .. }));
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }
}
