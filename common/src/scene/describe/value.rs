//! The numbers of a scene file, read exactly and checked against the supported range (see
//! [`crate::limits`]) as they are read, so that an error points at the value itself.

use std::fmt;

use glam::Vec3;
use serde::Deserialize;
use serde::de::{self, Deserializer, IgnoredAny, SeqAccess, Visitor};

use crate::geometry::unit_vector;
use crate::limits::{check_coordinates, check_radiance, vector};

/// Exactly three finite numbers, as a scene file writes a point, a vector or a colour:
/// `[x, y, z]` or `[r, g, b]`. Two or four numbers, or a fourth element of any kind, are an
/// error rather than silently cut or padded.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triple(pub [f32; 3]);

impl Triple {
    /// The three numbers as a vector.
    #[must_use]
    pub fn vec3(self) -> Vec3 {
        Vec3::from_array(self.0)
    }
}

/// Reads a sequence of exactly three numbers, each finite in f32.
struct ThreeNumbers;

impl<'de> Visitor<'de> for ThreeNumbers {
    type Value = Triple;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("three numbers, as [x, y, z] or [r, g, b]")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Triple, A::Error> {
        let mut numbers = [0.0f32; 3];
        for (i, slot) in numbers.iter_mut().enumerate() {
            let number: f64 = seq
                .next_element()?
                .ok_or_else(|| de::Error::invalid_length(i, &self))?;
            // Beyond f32's range the cast would give infinity: refuse what f32 cannot hold.
            *slot = number as f32;
            if !slot.is_finite() {
                return Err(de::Error::custom(format!(
                    "the number {number:e} is not a finite 32-bit float"
                )));
            }
        }
        let mut length = 3;
        while seq.next_element::<IgnoredAny>()?.is_some() {
            length += 1;
        }
        if length > 3 {
            return Err(de::Error::invalid_length(length, &self));
        }
        Ok(Triple(numbers))
    }
}

impl<'de> Deserialize<'de> for Triple {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_seq(ThreeNumbers)
    }
}

/// Three coordinates inside the supported cube `±MAX_COORDINATE`: a point, or a vector such as
/// the camera's focal vector.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "Triple")]
pub struct Coordinates(Vec3);

impl Coordinates {
    /// `value`, if every coordinate lies in the supported cube.
    ///
    /// # Errors
    /// A message naming the coordinate outside it.
    pub fn new(value: Vec3) -> Result<Self, String> {
        check_coordinates("the coordinate", value)
            .map(|()| Self(value))
            .map_err(|e| e.to_string())
    }

    /// The vector.
    #[must_use]
    pub fn vec3(self) -> Vec3 {
        self.0
    }
}

impl TryFrom<Triple> for Coordinates {
    type Error = String;

    fn try_from(triple: Triple) -> Result<Self, String> {
        Self::new(triple.vec3())
    }
}

/// A direction, written with any non-zero length and kept normalised.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "Triple")]
pub struct Direction(Vec3);

impl Direction {
    /// `value` normalised.
    ///
    /// # Errors
    /// A message when it is zero (or not finite).
    pub fn new(value: Vec3) -> Result<Self, String> {
        unit_vector(value).map(Self).ok_or_else(|| {
            format!(
                "the direction {} is zero: it has no direction",
                vector(value)
            )
        })
    }

    /// The unit vector.
    #[must_use]
    pub fn vec3(self) -> Vec3 {
        self.0
    }
}

impl TryFrom<Triple> for Direction {
    type Error = String;

    fn try_from(triple: Triple) -> Result<Self, String> {
        Self::new(triple.vec3())
    }
}

/// A colour: a reflectance, a radiance or an intensity per channel, each non-negative and at
/// most [`MAX_RADIANCE`](crate::limits::MAX_RADIANCE) (a material may ask for less, a reflectance at most 1).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "Triple")]
pub struct Colour(Vec3);

impl Colour {
    /// `value`, if every channel is non-negative and at most [`MAX_RADIANCE`](crate::limits::MAX_RADIANCE).
    ///
    /// # Errors
    /// A message naming the limit broken.
    pub fn new(value: Vec3) -> Result<Self, String> {
        if value.cmplt(Vec3::ZERO).any() {
            return Err(format!(
                "the colour {} has a negative channel",
                vector(value)
            ));
        }
        check_radiance("colour", value)
            .map(|()| Self(value))
            .map_err(|e| e.to_string())
    }

    /// The same in every channel.
    ///
    /// # Errors
    /// As [`Colour::new`].
    pub fn grey(value: f32) -> Result<Self, String> {
        Self::new(Vec3::splat(value))
    }

    /// The channels.
    #[must_use]
    pub fn vec3(self) -> Vec3 {
        self.0
    }
}

impl TryFrom<Triple> for Colour {
    type Error = String;

    fn try_from(triple: Triple) -> Result<Self, String> {
        Self::new(triple.vec3())
    }
}

/// A radius: a positive, finite number. (How small it may be depends on where the shape lies:
/// see [`crate::limits::min_radius`], checked when the shape is built.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Radius(f32);

impl Radius {
    /// `value`, if positive and finite.
    ///
    /// # Errors
    /// A message saying which.
    pub fn new(value: f32) -> Result<Self, String> {
        if value > 0.0 && value.is_finite() {
            Ok(Self(value))
        } else {
            Err(format!("a radius must be positive and finite, not {value}"))
        }
    }

    /// The radius.
    #[must_use]
    pub fn get(self) -> f32 {
        self.0
    }
}

/// Reads a radius from a float or an integer.
struct RadiusVisitor;

impl Visitor<'_> for RadiusVisitor {
    type Value = Radius;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a radius (a positive number)")
    }

    fn visit_f64<E: de::Error>(self, value: f64) -> Result<Radius, E> {
        let single = value as f32;
        if value.is_finite() && !single.is_finite() {
            return Err(E::custom(format!(
                "the number {value:e} is not a finite 32-bit float"
            )));
        }
        Radius::new(single).map_err(E::custom)
    }

    fn visit_i64<E: de::Error>(self, value: i64) -> Result<Radius, E> {
        self.visit_f64(value as f64)
    }

    fn visit_u64<E: de::Error>(self, value: u64) -> Result<Radius, E> {
        self.visit_f64(value as f64)
    }
}

impl<'de> Deserialize<'de> for Radius {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_f64(RadiusVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    struct Item {
        value: Triple,
    }

    fn triple(text: &str) -> Result<Triple, String> {
        toml::from_str::<Item>(&format!("value = {text}"))
            .map(|item| item.value)
            .map_err(|e| e.message().to_owned())
    }

    #[test]
    fn exactly_three_finite_numbers_are_a_triple() {
        assert_eq!(triple("[1, -2.5, 3e3]"), Ok(Triple([1.0, -2.5, 3000.0])));
        for (text, expected) in [
            ("[1, 2]", "invalid length 2, expected three numbers"),
            (
                "[0.0, 1.0, 4.0, 5.0]",
                "invalid length 4, expected three numbers",
            ),
            (
                "[0.0, 1.0, 4.0, \"x\"]",
                "invalid length 4, expected three numbers",
            ),
            ("[0.0, \"x\", 4.0]", "invalid type: string \"x\""),
            (
                "[1e39, 0, 0]",
                "the number 1e39 is not a finite 32-bit float",
            ),
            ("[nan, 0, 0]", "the number NaN is not a finite 32-bit float"),
            (
                "[0, -inf, 0]",
                "the number -inf is not a finite 32-bit float",
            ),
            ("3", "invalid type: integer `3`, expected three numbers"),
        ] {
            let e = triple(text).expect_err(text);
            assert!(e.starts_with(expected), "{text}: {e}");
        }
    }

    #[test]
    fn coordinates_outside_the_cube_are_refused() {
        assert!(Coordinates::new(Vec3::new(1e6, -1e6, 0.0)).is_ok());
        let e = Coordinates::new(Vec3::new(3e38, 0.0, 0.0)).unwrap_err();
        assert!(e.contains("outside the supported range"), "{e}");
    }

    #[test]
    fn directions_of_any_length_are_normalised_and_zero_is_refused() {
        for length in [1e-30, 1e-3, 1.0, 1e20, f32::MAX] {
            let d = Direction::new(Vec3::new(0.0, length, 0.0)).expect("a direction");
            assert_eq!(d.vec3(), Vec3::Y, "{length}");
        }
        assert!(Direction::new(Vec3::ZERO).is_err());
    }

    #[test]
    fn colours_are_non_negative_and_bounded() {
        assert!(Colour::grey(0.0).is_ok());
        assert!(Colour::grey(crate::limits::MAX_RADIANCE).is_ok());
        assert!(Colour::new(Vec3::new(0.0, -0.1, 0.0)).is_err());
        let e = Colour::grey(3e38).unwrap_err();
        assert!(e.contains("exceeds the supported maximum 1e6"), "{e}");
    }

    #[derive(Debug, Deserialize)]
    struct Round {
        radius: Radius,
    }

    #[test]
    fn radii_are_positive_finite_f32() {
        let radius = |text: &str| {
            toml::from_str::<Round>(&format!("radius = {text}"))
                .map(|r| r.radius.get())
                .map_err(|e| e.message().to_owned())
        };
        assert_eq!(radius("0.5"), Ok(0.5));
        assert_eq!(radius("2"), Ok(2.0));
        for (text, expected) in [
            ("0", "a radius must be positive and finite, not 0"),
            ("-1.0", "a radius must be positive and finite, not -1"),
            ("nan", "a radius must be positive and finite, not NaN"),
            ("inf", "a radius must be positive and finite, not inf"),
            ("1e39", "the number 1e39 is not a finite 32-bit float"),
            (
                "[1.0]",
                "invalid type: sequence, expected a radius (a positive number)",
            ),
        ] {
            assert_eq!(radius(text), Err(expected.to_owned()), "{text}");
        }
    }
}
