//! The disc: the lecture's `p(u, v) = polar_to_cartesian(R·v, 2π·u)` sampled three ways.
//!
//! - [`sample_disk_naive`] takes the radius `R·ξ2` as the lecture first writes it. Rings of equal
//!   width get equal numbers of samples although the outer ones have more area: the area element
//!   `dA = r dr dφ` carries the Jacobian `r`, so the samples cluster at the centre.
//! - [`sample_uniform_disk_polar`] takes `R·√ξ2`, the inverse of the enclosed-area fraction
//!   `(r/R)²`, and is uniform in area.
//! - [`sample_uniform_disk_concentric`] (Shirley & Chiu 1997, "A Low Distortion Map Between Disk
//!   and Square") maps concentric squares to concentric circles: uniform too, and it keeps strata
//!   of the square compact on the disc.
//!
//! The samplers work on the unit disc; [`Disc`] places them at a centre and scales by a radius.

mod concentric;
mod naive;
mod polar;

pub use concentric::{invert_uniform_disk_concentric_sample, sample_uniform_disk_concentric};
pub use naive::{invert_disk_naive_sample, naive_disk_pdf, sample_disk_naive};
pub use polar::{invert_uniform_disk_polar_sample, sample_uniform_disk_polar, uniform_disk_pdf};

use std::f32::consts::PI;

use glam::Vec2;

use super::ShapeError;

/// A disc with a centre and a positive radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    centre: Vec2,
    radius: f32,
    area: f32,
}

impl Disc {
    /// The disc of `radius` around `centre`.
    ///
    /// # Errors
    /// [`ShapeError::NotFinite`] for a centre, radius or area that is not finite,
    /// [`ShapeError::NegativeRadius`] for a negative radius, [`ShapeError::Degenerate`] for a
    /// zero radius or one so small that the density `1/(πR²)` overflows.
    pub fn new(centre: Vec2, radius: f32) -> Result<Self, ShapeError> {
        if !centre.is_finite() {
            return Err(ShapeError::NotFinite { what: "centre" });
        }
        if !radius.is_finite() {
            return Err(ShapeError::NotFinite { what: "radius" });
        }
        if radius < 0.0 {
            return Err(ShapeError::NegativeRadius { radius });
        }
        let area = PI * radius * radius;
        if !area.is_finite() {
            return Err(ShapeError::NotFinite { what: "area" });
        }
        if !(1.0 / area).is_finite() {
            return Err(ShapeError::Degenerate { area });
        }
        Ok(Self {
            centre,
            radius,
            area,
        })
    }

    /// The unit disc around the origin.
    #[must_use]
    pub fn unit() -> Self {
        Self {
            centre: Vec2::ZERO,
            radius: 1.0,
            area: PI,
        }
    }

    /// The centre.
    #[must_use]
    pub fn centre(&self) -> Vec2 {
        self.centre
    }

    /// The radius, positive and finite.
    #[must_use]
    pub fn radius(&self) -> f32 {
        self.radius
    }

    /// The area `πR²`, positive and finite.
    #[must_use]
    pub fn area(&self) -> f32 {
        self.area
    }

    /// [`sample_disk_naive`] placed on this disc: radius `R·ξ2`, clustered at the centre.
    #[must_use]
    pub fn sample_naive(&self, u: Vec2) -> Vec2 {
        self.centre + self.radius * sample_disk_naive(u)
    }

    /// [`sample_uniform_disk_polar`] placed on this disc: radius `R·√ξ2`, uniform in area.
    #[must_use]
    pub fn sample_uniform(&self, u: Vec2) -> Vec2 {
        self.centre + self.radius * sample_uniform_disk_polar(u)
    }

    /// [`sample_uniform_disk_concentric`] placed on this disc: uniform in area.
    #[must_use]
    pub fn sample_concentric(&self, u: Vec2) -> Vec2 {
        self.centre + self.radius * sample_uniform_disk_concentric(u)
    }

    /// The density of the uniform samplers with respect to area: `1/(πR²)` at every point of
    /// the disc.
    #[must_use]
    pub fn pdf(&self) -> f32 {
        1.0 / self.area
    }

    /// The density of [`Disc::sample_naive`] with respect to area at `p`: `1/(2πR·r)` with
    /// `r = |p − centre|`; infinite at the centre, zero outside the disc.
    #[must_use]
    pub fn naive_pdf(&self, p: Vec2) -> f32 {
        let r = (p - self.centre).length() / self.radius;
        naive_disk_pdf(r) / (self.radius * self.radius)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degenerate_discs_are_errors() {
        assert!(
            matches!(
                Disc::new(Vec2::ZERO, 0.0),
                Err(ShapeError::Degenerate { area: 0.0 })
            ),
            "radius 0: expected Err(Degenerate {{ area: 0.0 }}), got {:?}",
            Disc::new(Vec2::ZERO, 0.0)
        );
        assert!(
            matches!(
                Disc::new(Vec2::ZERO, 1e-30),
                Err(ShapeError::Degenerate { .. })
            ),
            "radius 1e-30: expected Err(Degenerate {{ .. }}), got {:?}",
            Disc::new(Vec2::ZERO, 1e-30)
        );
        assert_eq!(
            Disc::new(Vec2::ZERO, -1.0),
            Err(ShapeError::NegativeRadius { radius: -1.0 }),
            "radius −1"
        );
        assert_eq!(
            Disc::new(Vec2::ZERO, f32::NAN),
            Err(ShapeError::NotFinite { what: "radius" }),
            "radius NaN"
        );
        assert_eq!(
            Disc::new(Vec2::new(0.0, f32::INFINITY), 1.0),
            Err(ShapeError::NotFinite { what: "centre" }),
            "an infinite coordinate in the centre"
        );
        assert_eq!(
            Disc::new(Vec2::ZERO, 1e20),
            Err(ShapeError::NotFinite { what: "area" }),
            "radius 1e20, whose area overflows"
        );
    }

    #[test]
    fn unit_disc_is_the_checked_unit_disc() {
        assert_eq!(
            Disc::unit(),
            Disc::new(Vec2::ZERO, 1.0).unwrap(),
            "Disc::unit() against Disc::new(0, 1)"
        );
        assert_eq!(
            Disc::unit().pdf(),
            std::f32::consts::FRAC_1_PI,
            "pdf of the unit disc: 1/π"
        );
    }

    #[test]
    fn placed_samplers_scale_and_shift_the_unit_disc() {
        let d = Disc::new(Vec2::new(3.0, -1.0), 2.0).unwrap();
        let u = Vec2::new(0.3, 0.8);
        assert_eq!(
            d.sample_uniform(u),
            d.centre() + 2.0 * sample_uniform_disk_polar(u),
            "sample_uniform against centre + R · the unit polar sample"
        );
        assert_eq!(
            d.sample_naive(u),
            d.centre() + 2.0 * sample_disk_naive(u),
            "sample_naive against centre + R · the unit naive sample"
        );
        assert_eq!(
            d.sample_concentric(u),
            d.centre() + 2.0 * sample_uniform_disk_concentric(u),
            "sample_concentric against centre + R · the unit concentric sample"
        );
        // 1/(2πR·r) at r = 1 on a disc of radius 2: 1/(4π).
        let p = d.centre() + Vec2::new(0.0, 1.0);
        assert!(
            (d.naive_pdf(p) - 0.25 * std::f32::consts::FRAC_1_PI).abs() < 1e-7,
            "naive pdf at r = 1 on a disc of radius 2: expected 1/(4π) = {} ± 1e-7, got {}",
            0.25 * std::f32::consts::FRAC_1_PI,
            d.naive_pdf(p)
        );
        assert!(
            (d.pdf() - 0.25 * std::f32::consts::FRAC_1_PI).abs() < 1e-7,
            "uniform pdf on a disc of radius 2: expected 1/(4π) = {} ± 1e-7, got {}",
            0.25 * std::f32::consts::FRAC_1_PI,
            d.pdf()
        );
    }
}
