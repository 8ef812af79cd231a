//! The lecture's blur disc: the ideal direction moved within a disc of radius `g` perpendicular
//! to it, and the test that rejects a perturbed ray on the wrong side of the surface.
//!
//! For the unit ideal direction `r` and an orthonormal pair `(s, t)` perpendicular to it, a point
//! `(ζ1, ζ2)` of the unit disc (chapter 02's concentric map of the sample `ξ`) gives the perturbed
//! direction `r' = normalise(r + g·(ζ1·s + ζ2·t))`. `g = 0` is the ideal direction itself; `g` is
//! the tangent of the largest angle the disc allows, so `g ≥ 1` reaches 45° and beyond.

use ch02_sampling::shapes::sample_uniform_disk_concentric;
use glam::{Vec2, Vec3};

// ANCHOR: perturb
/// The direction `ideal` (any non-zero length; only its direction matters) perturbed within the
/// blur disc of radius `0 ≤ g ≤` [`MAX_FUZZ`](crate::fuzz::MAX_FUZZ) by the disc sample `xi ∈ [0, 1)²`, of unit length; with `g = 0`,
/// `ideal` itself, bit for bit (the perfect mirror and glass of chapter 06).
#[must_use]
pub fn perturb(ideal: Vec3, g: f32, xi: Vec2) -> Vec3 {
    // SOLUTION: the lecture's blur disc: move the ideal direction within a disc of radius g
    // Normalise the unit ideal plus g times a uniform disc point (ζ1, ζ2) in the plane across it.
    // The tests: g = 0 gives the input bit for bit; else its length is irrelevant, angles ≤ atan g.
    // DETAIL: with g = 0 return ideal untouched. Otherwise r = ideal normalised, (s, t) =
    // r.any_orthonormal_pair(), ζ = sample_uniform_disk_concentric(xi), and the result is
    // r + g·(ζ.x·s + ζ.y·t), normalised.
    if g == 0.0 {
        return ideal;
    }
    let r = ideal.normalize();
    let (s, t) = r.any_orthonormal_pair();
    let zeta = sample_uniform_disk_concentric(xi);
    (r + g * (zeta.x * s + zeta.y * t)).normalize()
    // END SOLUTION
}
// ANCHOR_END: perturb

// ANCHOR: side
/// Whether the perturbed `direction` leaves on the side of the surface the ideal one leaves on:
/// the side `normal` points to for a reflection (`toward_normal`), the other for a refraction.
/// A direction in the tangent plane is on neither side.
#[must_use]
pub fn on_its_side(direction: Vec3, normal: Vec3, toward_normal: bool) -> bool {
    // SOLUTION: the lecture's side check: the sign of the cosine between direction and normal
    // Reflections leave on the normal's side, refractions on the other; tangent is neither.
    // The tests put a direction exactly in the tangent plane and want it rejected either way.
    // DETAIL: the sign of direction · normal: positive for the normal's side, negative for the
    // other; zero is neither.
    let cos = direction.dot(normal);
    if toward_normal { cos > 0.0 } else { cos < 0.0 }
    // END SOLUTION
}
// ANCHOR_END: side

/// The offset of `perturbed` from the unit `ideal` in the blur disc's own coordinates, divided by
/// `g`: the disc point `(ζ1, ζ2)` that produced it (the inverse of [`perturb`], for tests and
/// figures).
#[must_use]
pub fn disc_point(ideal: Vec3, perturbed: Vec3, g: f32) -> Vec2 {
    let r = ideal.normalize();
    let (s, t) = r.any_orthonormal_pair();
    // perturbed ∝ r + g·(ζ1 s + ζ2 t): scale it back to unit length along r.
    let along = perturbed.dot(r);
    let point = perturbed / along - r;
    Vec2::new(point.dot(s), point.dot(t)) / g
}
