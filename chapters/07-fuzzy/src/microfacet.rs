//! What comes after the blur disc: a microfacet model of a rough metal. The surface is made of
//! tiny mirrors whose normals follow the GGX (Trowbridge–Reitz) distribution `D` of roughness
//! `α`; Smith's height-correlated masking-shadowing `G2` says how many of them are both seen from
//! `wo` and lit from `wi`; and the reflected direction is sampled by the distribution of *visible*
//! normals (VNDF), so that the weight of a sample is only `G2 / G1`, with no `D` left in it.
//!
//! With the Fresnel factor taken as 1 (the caller multiplies by the metal's reflectance `ρ`), the
//! BRDF times the cosine is `f·cos θ_i = D(h)·G2(wo, wi) / (4·cos θ_o)` for the half-vector
//! `h = normalise(wo + wi)`. Its integral over `wi`, the albedo, is below 1: light that would
//! bounce a second time between the microfacets is simply lost by the single-scattering model.
//! The loss grows with roughness (at normal incidence and `α = 1` the albedo is `1 − ln 2 ≈ 0.31`);
//! toward grazing it first grows for a smooth surface, but at the horizon the albedo returns to 1
//! at every roughness: only the highest microfacets are seen from there, and with the
//! height-correlated `G2` what they reflect escapes (the chapter's white-furnace measurement).
//!
//! Everything on [`Ggx`] works in the local frame where the surface normal is `+z`, with unit
//! directions; [`sample_reflection_about`] does the same about any normal in the world.
//!
//! The interface is `f32`, the arithmetic `f64`: `α²` underflows `f32` below `α ≈ 1e-19`, and at
//! grazing angles `1/cos²θ` overflows it below `cos θ ≈ 1e-19`, which would turn `D` and `Λ` into
//! `∞` and their products into NaN. In `f64` every `f32` input stays in range; a result beyond
//! `f32` (`D` of an almost perfect mirror, `Λ` at exactly grazing) saturates at `f32::MAX`.
//!
//! References: B. Walter, S. Marschner, H. Li and K. Torrance, "Microfacet Models for Refraction
//! through Rough Surfaces", EGSR 2007 (GGX); E. Heitz, "Understanding the Masking-Shadowing
//! Function in Microfacet-Based BRDFs", JCGT 3(2), 2014 (Smith's `Λ`, the height-correlated
//! `G2`, the visible normals); E. Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT
//! 7(4), 2018 (the sampler); M. Pharr, W. Jakob and G. Humphreys, *Physically Based Rendering*,
//! 4th edition (pbrt-v4), §9.6.

use std::f64::consts::{PI, SQRT_2, TAU};

use glam::{DVec3, Vec2, Vec3};

/// The isotropic GGX (Trowbridge–Reitz) distribution of microfacet normals of roughness `α`, with
/// Smith's height-correlated masking-shadowing.
///
/// `α` is the tangent of the median angle between a microfacet's normal and the surface normal
/// (weighted by projected area, `D(h)·cos θ_h`): small `α` is an almost perfect mirror, `α = 1`
/// a very rough surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ggx {
    alpha: f32,
}

impl Ggx {
    /// The distribution of roughness `alpha`; `None` unless `alpha` is finite and `> 0` (callers
    /// with `g = 0` use the perfect mirror instead: `α = 0` is a Dirac delta, not a function).
    #[must_use]
    pub fn new(alpha: f32) -> Option<Self> {
        (alpha.is_finite() && alpha > 0.0).then_some(Self { alpha })
    }

    /// The roughness `α`.
    #[must_use]
    pub fn alpha(&self) -> f32 {
        self.alpha
    }

    /// The roughness whose lobe is as wide as the lecture's blur disc of radius `g`, or `None`
    /// unless `g` is finite and `> 0` (or so small, below about `4e-45`, that `α` rounds to 0).
    ///
    /// The median angle between the perturbed and the ideal direction is `atan(g/√2)` for the
    /// disc (its points are uniform, so the median radius is `g/√2`); for GGX at normal incidence
    /// the reflected direction turns by twice the half-vector's angle, whose median has
    /// `tan θ_h = α`. Equal medians: `α = tan(½·atan(g/√2))`. It stays below 1 however large `g`.
    #[must_use]
    pub fn matched_to_disc(g: f32) -> Option<Self> {
        if !(g.is_finite() && g > 0.0) {
            return None;
        }
        let half_median = 0.5 * (f64::from(g) / SQRT_2).atan();
        Self::new(half_median.tan() as f32)
    }

    /// `D(h)`, the density of microfacet normals per solid angle, normalised so that
    /// `∫ D(h) cos θ_h dω_h = 1` over the hemisphere; 0 for `h` at or below the surface.
    #[must_use]
    pub fn distribution(&self, h: Vec3) -> f32 {
        saturate(self.distribution_f64(h.as_dvec3()))
    }

    /// Smith's `Λ(w) = (√(1 + α² tan²θ) − 1) / 2`, the masking auxiliary function: 0 at normal
    /// incidence, growing without bound toward grazing. At or below the surface (`z ≤ 0`), where
    /// a reflection never looks, it is the grazing limit `∞`, saturated to `f32::MAX`.
    #[must_use]
    pub fn lambda(&self, w: Vec3) -> f32 {
        saturate(self.lambda_f64(w.as_dvec3()))
    }

    /// Smith's masking `G1(w) = 1 / (1 + Λ(w))`: the fraction of the surface's projected area
    /// seen from `w` that is not hidden by other microfacets; 0 at or below the surface.
    #[must_use]
    pub fn masking(&self, w: Vec3) -> f32 {
        (1.0 / (1.0 + self.lambda_f64(w.as_dvec3()))) as f32
    }

    /// The height-correlated masking-shadowing `G2(wo, wi) = 1 / (1 + Λ(wo) + Λ(wi))`: a
    /// microfacet high on the surface is likely both seen and lit, so `G2 ≥ G1(wo)·G1(wi)`;
    /// 0 when either direction is at or below the surface.
    #[must_use]
    pub fn masking_shadowing(&self, wo: Vec3, wi: Vec3) -> f32 {
        self.masking_shadowing_f64(wo.as_dvec3(), wi.as_dvec3()) as f32
    }

    /// The BRDF times the cosine, `f·cos θ_i`, with the Fresnel factor 1:
    /// `D(h)·G2(wo, wi) / (4·cos θ_o)` for `h = normalise(wo + wi)`; 0 when either direction is at
    /// or below the surface (`z ≤ 0`). Reciprocal: `f` itself is symmetric in `wo` and `wi`.
    #[must_use]
    pub fn reflected_cosine(&self, wo: Vec3, wi: Vec3) -> f32 {
        let (wo, wi) = (wo.as_dvec3(), wi.as_dvec3());
        if !(above(wo.z) && above(wi.z)) {
            return 0.0;
        }
        // Both above the surface, so wo + wi has z > 0 and is never the zero vector.
        let h = (wo + wi).normalize();
        saturate(self.distribution_f64(h) * self.masking_shadowing_f64(wo, wi) / (4.0 * wo.z))
    }

    /// A normal visible from `wo` (`z > 0`), drawn from `xi ∈ [0, 1)²` with the density
    /// `G1(wo)·max(0, wo·h)·D(h) / cos θ_o`, by Heitz 2018's method: stretch the configuration so
    /// the microfacets form the unit hemisphere, sample the disc that hemisphere projects onto
    /// perpendicular to the stretched `wo`, lift the point onto the hemisphere and unstretch.
    ///
    /// Always finite, unit and with `z ≥ 0`, even for `wo` in the tangent plane; for `wo` below
    /// the surface it samples the normals visible from the mirrored `−wo`, as pbrt-v4 does.
    #[must_use]
    pub fn sample_visible_normal(&self, wo: Vec3, xi: Vec2) -> Vec3 {
        self.visible_normal_f64(wo.as_dvec3(), xi).as_vec3()
    }

    /// A reflected direction for `wo` and its weight, from `xi ∈ [0, 1)²`: `wi` is `wo` reflected
    /// about a visible normal, and the weight `G2(wo, wi) / G1(wo) ∈ [0, 1]` is `f·cos θ_i / pdf`
    /// with the Fresnel factor 1 (multiply by the reflectance).
    ///
    /// `None` when `wo` is at or below the surface, or when `wi` is (`z ≤ 0`): that sample
    /// carries nothing, and counting it as zero is what makes the weight's mean the albedo.
    #[must_use]
    pub fn sample_reflection(&self, wo: Vec3, xi: Vec2) -> Option<(Vec3, f32)> {
        let wo = wo.as_dvec3();
        if !above(wo.z) {
            return None;
        }
        let h = self.visible_normal_f64(wo, xi);
        let cos_oh = wo.dot(h);
        // A visible normal faces wo; one that does not (rounding at the edge of visibility) would
        // reflect wo through the microfacet.
        if !above(cos_oh) {
            return None;
        }
        let wi = (2.0 * cos_oh * h - wo).normalize();
        // Decide on the f32 direction the caller gets: an f64 z of 1e-50 is 0 in f32.
        let wi_out = wi.as_vec3();
        if !above(f64::from(wi_out.z)) {
            return None;
        }
        // G2 / G1 = (1 + Λo) / (1 + Λo + Λi): both Λ are finite here, and the ratio is in (0, 1].
        let (lambda_o, lambda_i) = (self.lambda_f64(wo), self.lambda_f64(wi));
        let weight = (1.0 + lambda_o) / (1.0 + lambda_o + lambda_i);
        Some((wi_out, weight as f32))
    }

    fn alpha_f64(self) -> f64 {
        f64::from(self.alpha)
    }

    fn distribution_f64(self, h: DVec3) -> f64 {
        if !above(h.z) {
            return 0.0;
        }
        let alpha2 = self.alpha_f64() * self.alpha_f64();
        // 1 / (π α² cos⁴θ (1 + tan²θ/α²)²), with cos⁴θ (1 + tan²θ/α²)² = (cos²θ + sin²θ/α²)²:
        // no tangent, so nothing to divide by cos θ at grazing.
        let t = h.z * h.z + (h.x * h.x + h.y * h.y) / alpha2;
        1.0 / (PI * alpha2 * t * t)
    }

    fn lambda_f64(self, w: DVec3) -> f64 {
        if !above(w.z) {
            return f64::INFINITY;
        }
        let alpha2_sin2 = self.alpha_f64() * self.alpha_f64() * (w.x * w.x + w.y * w.y);
        // (√(1 + α² tan²θ) − 1) / 2 = α² sin²θ / (2 cos θ (cos θ + √(cos²θ + α² sin²θ))):
        // no cancellation near normal incidence, no tan θ to overflow at grazing.
        alpha2_sin2 / (2.0 * w.z * (w.z + (w.z * w.z + alpha2_sin2).sqrt()))
    }

    fn masking_shadowing_f64(self, wo: DVec3, wi: DVec3) -> f64 {
        // An infinite Λ (below the surface) gives 1/∞ = 0, never NaN.
        1.0 / (1.0 + self.lambda_f64(wo) + self.lambda_f64(wi))
    }

    fn visible_normal_f64(self, wo: DVec3, xi: Vec2) -> DVec3 {
        let alpha = self.alpha_f64();
        // Stretch: the ellipsoid of GGX normals becomes the unit hemisphere.
        let stretched = DVec3::new(alpha * wo.x, alpha * wo.y, wo.z);
        let length = stretched.length();
        let mut v = if length > 0.0 && length.is_finite() {
            stretched / length
        } else {
            DVec3::Z
        };
        if v.z < 0.0 {
            v = -v;
        }
        // An orthonormal basis (t1, t2, v); at normal incidence any t1 in the plane will do.
        let radial2 = v.x * v.x + v.y * v.y;
        let t1 = if radial2 > 0.0 {
            DVec3::new(-v.y, v.x, 0.0) / radial2.sqrt()
        } else {
            DVec3::X
        };
        let t2 = v.cross(t1);
        // A uniform point of the unit disc perpendicular to v ...
        let r = f64::from(xi.x).sqrt();
        let (sin_phi, cos_phi) = (TAU * f64::from(xi.y)).sin_cos();
        let p1 = r * cos_phi;
        let p2 = r * sin_phi;
        // ... squeezed, along t2, into the part of it the hemisphere projects onto: a half-disc
        // behind the full one, whose share grows as v tilts away from +z.
        let s = 0.5 * (1.0 + v.z);
        let rim = (1.0 - p1 * p1).max(0.0).sqrt();
        let p2 = (1.0 - s) * rim + s * p2;
        // Lift it onto the hemisphere, then unstretch (normals transform by the inverse).
        let lift = (1.0 - p1 * p1 - p2 * p2).max(0.0).sqrt();
        let n_h = p1 * t1 + p2 * t2 + lift * v;
        let n_e = DVec3::new(alpha * n_h.x, alpha * n_h.y, n_h.z.max(0.0));
        // n_h is unit, so n_e is zero only if n_h were; guard anyway rather than divide by 0.
        let length = n_e.length();
        if length > 0.0 && length.is_finite() {
            n_e / length
        } else {
            DVec3::Z
        }
    }
}

/// [`Ggx::sample_reflection`] about the unit `normal` in the world, for the unit `wo` toward the
/// viewer on `normal`'s side: the local frame is `(s, t, normal)` with
/// `(s, t) = normal.any_orthonormal_pair()` (glam's). Returns the world direction and the weight,
/// or `None` when `wo` is not on `normal`'s side or the sampled direction leaves below the surface.
#[must_use]
pub fn sample_reflection_about(ggx: &Ggx, normal: Vec3, wo: Vec3, xi: Vec2) -> Option<(Vec3, f32)> {
    let (s, t) = normal.any_orthonormal_pair();
    let local = Vec3::new(wo.dot(s), wo.dot(t), wo.dot(normal));
    let (wi, weight) = ggx.sample_reflection(local, xi)?;
    let world = wi.x * s + wi.y * t + wi.z * normal;
    // Rounding in the rotation must not put a barely grazing direction below the surface.
    (world.dot(normal) > 0.0).then_some((world, weight))
}

/// An f64 result as f32, saturating at `f32::MAX` where the f32 conversion would give `∞`.
fn saturate(x: f64) -> f32 {
    (x as f32).min(f32::MAX)
}

/// Whether `x > 0`: false for NaN too, so that a NaN counts as below the surface and yields 0 or
/// `None` instead of spreading.
fn above(x: f64) -> bool {
    x > 0.0
}
