//! Area lights against closed forms.
//!
//! The irradiance at a point `x` with unit normal `n` from an area light is estimated, one
//! sample at a time, by `L · cos θ_x / p`: `cos θ_x = n · ω` (0 at or below the horizon), `p`
//! the sample's density per unit solid angle, and 0 for no sample. The mean of `N` such values is
//! checked against what is known exactly: Lambert's formula for a polygon, the on-axis disc, the
//! sphere above the horizon, the solid angle (the mean of `1/p`), the point light that a small
//! light becomes, the mirror image of a two-sided light, the cosine-weighted hemisphere, and a
//! mesh's triangles in proportion to their areas.
//!
//! **Thresholds.** A sample mean must lie within `k` standard errors (estimated from the same
//! samples) of the closed form, plus an allowance for rounding:
//!
//! - `k = 4` for a single comparison (two-sided, a false alarm with probability 6.3·10⁻⁵). A test
//!   that makes `m` comparisons widens `k` by Šidák's correction to keep the same family-wise
//!   probability: `k = Φ⁻¹(1 − α_m/2)` with `α_m = 1 − (1 − 6.3·10⁻⁵)^(1/m)`, about 4.9 for
//!   `m = 80` ([`sigmas`]). The seeds are fixed, so a run is reproducible.
//! - The light computes each sample in f32. Its point `y` is placed to within a few `u·|y|` of the
//!   exact surface (`u = 2⁻²⁴`, `|y| ≤ 3` here), which tilts the direction `ω` by at most
//!   `u·|y|/|x − y| ≤ 30u` at the distances of these tests (`≥ 0.1`); a cosine of unit vectors
//!   accurate to a few `u` is accurate to a few `u` absolutely. One sample's value
//!   `L·cos θ_x·cos θ_y·A/|x − y|²` is thus off by at most about `35u/cos θ_x + 35u/cos θ_y +
//!   10u` relative, and the mean, whatever the signs of the errors, by at most as much: the
//!   allowance is `128u / cos_min` of the closed form ([`f32_allowance`]), `cos_min` the smallest
//!   cosine at either end over the light (at a vertex, for a polygon wholly above both horizons:
//!   a cosine is concave along an arc where it is positive). Where a cosine goes to 0 on the light
//!   (a sphere's rim) the same argument bounds the error absolutely instead. The f64 closed forms
//!   are accurate to about 10⁻¹³ relative; 10⁻¹² is added.
//!
//! Every comparison also asserts that it has power: `k·se` is at most a stated fraction of the
//! closed form (10 % in most, 1 to 2 % where the variance is small, 30 % for the disc seen from a
//! hundredth of its radius, whose variance grows as 1/h²), so an estimator off by more fails.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use ch02_sampling::shapes::sample_cosine_hemisphere;
use ch08_area_lights::area_light::{AreaLight, AreaLightError, SphereSampling};
use ch08_area_lights::area_shape::{AreaShape, NoTriangles, TriangleSet};
use drt_common::geometry::Ray;
use drt_common::light::{Light, LightSample};
use drt_common::rng::{StreamRng, UnitInterval, stream_rng};
use drt_common::sampler::SampleStream;
use drt_common::shapes::{Disc, Parallelogram, Sphere, Triangle};
use drt_common::stats::{ChiSquare, chi_square_test, sidak_alpha};
use glam::{DVec3, Vec2, Vec3};
use statrs::distribution::{ContinuousCDF, Normal};

/// The radiance of every light, the same in the three channels.
const L: f32 = 2.5;
/// The seed of every stream; each test and point takes its own stream of it.
const SEED: u64 = 0x0008_a4ea_11f7;
/// The unit roundoff of f32, `2⁻²⁴`.
const U: f64 = f32::EPSILON as f64 / 2.0;
/// Samples per shading point in the Lambert tests.
const SAMPLES: usize = 20_000;

// ---------------------------------------------------------------------------------------------
// Statistics.

/// The number of standard errors that keeps the family-wise false-alarm probability of `tests`
/// comparisons at that of one 4σ comparison (Šidák).
fn sigmas(tests: usize) -> f64 {
    let normal = Normal::standard();
    let single = 2.0 * normal.sf(4.0);
    let each = sidak_alpha(single, u32::try_from(tests).expect("a count"));
    normal.inverse_cdf(1.0 - each / 2.0)
}

/// What a χ² test at significance `alpha` expected and got: the statistic, the critical value it
/// must stay below, and the p-value.
fn chi_square_message(test: &ChiSquare, alpha: f64) -> String {
    use statrs::distribution::ChiSquared;
    let critical = ChiSquared::new(test.degrees_of_freedom as f64)
        .map_or(f64::NAN, |d| d.inverse_cdf(1.0 - alpha));
    format!(
        "χ² = {:.2} over {} degrees of freedom: expected below {critical:.2} (α = {alpha:.2e}), \
         got p = {:.2e} ({} cells pooled)",
        test.statistic, test.degrees_of_freedom, test.p_value, test.pooled_cells
    )
}

/// The mean of a set of values, its standard error, the sample variance and the standard error
/// of that variance, `√((m₄ − m₂²)/N)`, valid for any distribution with four moments.
#[derive(Debug, Clone, Copy)]
struct Estimate {
    mean: f64,
    se: f64,
    variance: f64,
    variance_se: f64,
}

fn estimate(values: &[f64]) -> Estimate {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let m2 = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let m4 = values.iter().map(|v| (v - mean).powi(4)).sum::<f64>() / n;
    let variance = m2 * n / (n - 1.0);
    Estimate {
        mean,
        se: (variance / n).sqrt(),
        variance,
        variance_se: ((m4 - m2 * m2).max(0.0) / n).sqrt(),
    }
}

/// The allowance for the f32 arithmetic of the light's samples, relative to the closed form, for
/// the smallest cosine `cos_min` at either end (see the module's documentation).
fn f32_allowance(cos_min: f64) -> f64 {
    assert!(
        cos_min > 0.0,
        "the light must be above both horizons: expected the smallest cosine above 0, got \
         {cos_min}"
    );
    128.0 * U / cos_min + 1e-12
}

/// Asserts `|mean − exact| ≤ k·se + allowance` and that the test has power: `k·se` is at most
/// `power` of the closed form.
fn assert_estimate(what: &str, est: &Estimate, exact: f64, k: f64, allowance: f64, power: f64) {
    let error = est.mean - exact;
    let bound = k * est.se + allowance;
    println!(
        "{what}: {:.6e} ± {:.2e} against {exact:.6e} ({:+.2} se; bound {bound:.2e})",
        est.mean,
        est.se,
        error / est.se
    );
    assert!(
        error.abs() <= bound,
        "{what}: expected {exact:.6e} within {k:.2} standard errors plus the f32 allowance \
         (± {bound:.2e}, allowance {allowance:.1e}), got {:.6e} (standard error {:.2e}, off by \
         {error:+.2e})",
        est.mean,
        est.se
    );
    assert!(
        k * est.se <= power * exact.abs(),
        "{what}: the test has no power: expected {k:.2} standard errors at most {power} of \
         {exact:.6e} ({:.2e}), got {:.2e}",
        power * exact.abs(),
        k * est.se
    );
}

// ---------------------------------------------------------------------------------------------
// Lights and their samples.

fn light(shape: AreaShape, two_sided: bool, sampling: SphereSampling) -> AreaLight {
    AreaLight::new(shape, Vec3::splat(L), two_sided, 1, sampling).expect("a valid light")
}

fn one_sided(shape: AreaShape) -> AreaLight {
    light(shape, false, SphereSampling::Cone)
}

/// What every sample must be: a positive finite density, a finite point, a unit direction, the
/// light's radiance.
fn check_sample(s: &LightSample, light: &AreaLight) {
    assert!(
        s.pdf.is_finite() && s.pdf > 0.0,
        "expected a positive finite density, got {} in {s:?}",
        s.pdf
    );
    assert!(
        s.point.is_finite() && s.direction.is_finite(),
        "expected a finite point and direction, got {s:?}"
    );
    // Normalising in f32 leaves the length within a few u of 1.
    assert!(
        (s.direction.length() - 1.0).abs() < 1e-5,
        "expected a unit direction (length 1 ± 1e-5), got length {} in {s:?}",
        s.direction.length()
    );
    assert_eq!(
        s.radiance,
        light.radiance(),
        "the sample's radiance (left) against the light's (right)"
    );
}

/// `count` samples of `light` toward `x`, each checked, from the stream `ids`.
fn draw(
    light: &AreaLight,
    x: Vec3,
    count: usize,
    ids: [u64; 3],
) -> impl Iterator<Item = Option<LightSample>> + '_ {
    let mut rng = stream_rng(SEED, &ids);
    (0..count).map(move |_| {
        let sample = light.sample_incident(x, &mut SampleStream::independent(&mut rng));
        if let Some(s) = &sample {
            check_sample(s, light);
        }
        sample
    })
}

/// The one-sample irradiance estimate `L · max(n·ω, 0) / p`, 0 for no sample.
fn irradiance_value(sample: Option<LightSample>, n: DVec3) -> f64 {
    sample.map_or(0.0, |s| {
        f64::from(s.radiance.x) * n.dot(s.direction.as_dvec3()).max(0.0) / f64::from(s.pdf)
    })
}

fn irradiance(light: &AreaLight, x: Vec3, n: DVec3, count: usize, ids: [u64; 3]) -> Estimate {
    let values: Vec<f64> = draw(light, x, count, ids)
        .map(|s| irradiance_value(s, n))
        .collect();
    estimate(&values)
}

// ---------------------------------------------------------------------------------------------
// Closed forms, in f64.

/// Lambert's formula for a polygon of radiance `radiance` seen from `x` with normal `n`, the
/// polygon's vertices in the order that makes `(v1 − v0) × (v2 − v0)` its front normal, facing
/// `x` and wholly above its horizon: `E = (L/2) Σ Θ_i (n · Γ̂_i)`, `Θ_i` the angle between
/// `a_i = v_i − x` and `a_{i+1}`, and `Γ̂_i` the unit normal of their plane oriented so that E > 0:
/// `a_{i+1} × a_i` for this order of the vertices.
fn lambert(vertices: &[DVec3], x: DVec3, n: DVec3, radiance: f64) -> f64 {
    let a: Vec<DVec3> = vertices.iter().map(|v| *v - x).collect();
    let sum: f64 = (0..a.len())
        .map(|i| {
            let (ai, aj) = (a[i], a[(i + 1) % a.len()]);
            let cross = aj.cross(ai);
            let theta = cross.length().atan2(ai.dot(aj));
            theta * n.dot(cross.normalize())
        })
        .sum();
    0.5 * radiance * sum
}

/// The solid angle of the triangle `a, b, c` (vectors from the viewpoint), by Van Oosterom and
/// Strackee: `tan(Ω/2) = |a·(b×c)| / (abc + (a·b)c + (a·c)b + (b·c)a)`.
fn solid_angle(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let numerator = a.dot(b.cross(c)).abs();
    let denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    2.0 * numerator.atan2(denominator)
}

/// A convex planar light as f64 vertices (taken from the light's own f32 corners).
#[derive(Debug, Clone)]
struct Polygon {
    vertices: Vec<DVec3>,
    normal: DVec3,
    centroid: DVec3,
    e1: DVec3,
    e2: DVec3,
    /// √area.
    size: f64,
    /// The largest distance from the centroid to a vertex.
    circumradius: f64,
}

impl Polygon {
    fn new(vertices: Vec<DVec3>) -> Self {
        let normal = (vertices[1] - vertices[0])
            .cross(vertices[2] - vertices[0])
            .normalize();
        let centroid = vertices.iter().sum::<DVec3>() / vertices.len() as f64;
        let e1 = (vertices[1] - vertices[0]).normalize();
        let e2 = normal.cross(e1);
        let area = 0.5
            * (0..vertices.len())
                .map(|i| vertices[i].cross(vertices[(i + 1) % vertices.len()]))
                .sum::<DVec3>()
                .length();
        let circumradius = vertices
            .iter()
            .map(|v| (*v - centroid).length())
            .fold(0.0, f64::max);
        Self {
            vertices,
            normal,
            centroid,
            e1,
            e2,
            size: area.sqrt(),
            circumradius,
        }
    }

    fn of_parallelogram(p: &Parallelogram) -> Self {
        let [p0, p1, p2] = p.corners().map(|v| v.as_dvec3());
        Self::new(vec![p0, p1, p1 + p2 - p0, p2])
    }

    fn of_triangle(t: &Triangle) -> Self {
        Self::new(t.vertices().map(|v| v.as_dvec3()).to_vec())
    }

    fn area(&self) -> f64 {
        self.size * self.size
    }

    fn lambert(&self, x: DVec3, n: DVec3) -> f64 {
        lambert(&self.vertices, x, n, f64::from(L))
    }

    fn height(&self, x: DVec3) -> f64 {
        self.normal.dot(x - self.vertices[0])
    }

    fn directions(&self, x: DVec3) -> Vec<DVec3> {
        self.vertices.iter().map(|v| (*v - x).normalize()).collect()
    }

    /// The smallest cosine at the receiver (`n · ω`) and at the light (`−N · ω`) over the light.
    fn cos_min(&self, x: DVec3, n: DVec3) -> f64 {
        self.directions(x)
            .iter()
            .map(|d| n.dot(*d).min(-self.normal.dot(*d)))
            .fold(f64::INFINITY, f64::min)
    }

    /// The smallest cosine at the light over the light.
    fn cos_light_min(&self, x: DVec3) -> f64 {
        self.directions(x)
            .iter()
            .map(|d| -self.normal.dot(*d))
            .fold(f64::INFINITY, f64::min)
    }

    /// The same polygon with its back as its front.
    fn reversed(&self) -> Self {
        Self::new(self.vertices.iter().rev().copied().collect())
    }
}

// ---------------------------------------------------------------------------------------------
// Geometry of the tests.

fn unit_vector(rng: &mut StreamRng) -> DVec3 {
    let z = 1.0 - 2.0 * rng.unit_f64();
    let phi = TAU * rng.unit_f64();
    let r = (1.0 - z * z).max(0.0).sqrt();
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// A unit vector perpendicular to `w`, uniform around it.
fn perpendicular(rng: &mut StreamRng, w: DVec3) -> DVec3 {
    let (s, t) = w.any_orthonormal_pair();
    let phi = TAU * rng.unit_f64();
    phi.cos() * s + phi.sin() * t
}

/// A receiver normal, uniform among those that see every one of `directions` above the horizon.
fn receiver_seeing(rng: &mut StreamRng, directions: &[DVec3]) -> DVec3 {
    for _ in 0..100_000 {
        let n = unit_vector(rng);
        if directions.iter().all(|d| n.dot(*d) > 0.0) {
            return n;
        }
    }
    panic!("no receiver sees {directions:?}");
}

/// A grazing receiver normal: one that sees every one of `directions`, the lowest at
/// `cos θ_x = delta` above its horizon (found by tilting a receiver that sees them all, until
/// the lowest sinks to `delta`).
fn grazing_receiver(rng: &mut StreamRng, directions: &[DVec3], delta: f64) -> DVec3 {
    let n0 = receiver_seeing(rng, directions);
    let t = perpendicular(rng, n0);
    let tilted = |beta: f64| n0 * beta.cos() + t * beta.sin();
    let lowest = |beta: f64| {
        directions
            .iter()
            .map(|d| tilted(beta).dot(*d))
            .fold(f64::INFINITY, f64::min)
    };
    if lowest(0.0) <= delta {
        return n0;
    }
    // lowest(π) = −max(n0 · d) < 0 < delta.
    let (mut lo, mut hi) = (0.0, PI);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if lowest(mid) > delta {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    tilted(lo)
}

/// The kinds of shading points of the Lambert tests.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Anywhere in front, up to 1.5 sizes above the light and beside it; any receiver that sees
    /// the whole light.
    General,
    /// One to 2.5 sizes above; the receiver tilted until the lowest corner of the light is 0.2°
    /// to 2° above its horizon.
    Grazing,
    /// Two to five thousandths of a size above the light's plane, off to the side by 0.1 to 0.8
    /// of a size beyond its farthest corner.
    NearPlane,
}

/// Shading points in front of `polygon` with their receivers, `counts` of each kind.
fn points_in_front(
    polygon: &Polygon,
    rng: &mut StreamRng,
    counts: [usize; 3],
) -> Vec<(Vec3, DVec3, Kind)> {
    let s = polygon.size;
    let mut points = Vec::new();
    let kinds = [Kind::General, Kind::Grazing, Kind::NearPlane];
    for (kind, count) in kinds.into_iter().zip(counts) {
        for _ in 0..count {
            let mut uniform = |lo: f64, hi: f64| lo + (hi - lo) * rng.unit_f64();
            let xd = match kind {
                Kind::General => {
                    polygon.centroid
                        + uniform(0.1, 1.5) * s * polygon.normal
                        + uniform(-1.5, 1.5) * s * polygon.e1
                        + uniform(-1.5, 1.5) * s * polygon.e2
                }
                Kind::Grazing => {
                    polygon.centroid
                        + uniform(1.0, 2.5) * s * polygon.normal
                        + uniform(-1.0, 1.0) * s * polygon.e1
                        + uniform(-1.0, 1.0) * s * polygon.e2
                }
                Kind::NearPlane => {
                    let phi = uniform(0.0, TAU);
                    let r = polygon.circumradius + uniform(0.1, 0.8) * s;
                    polygon.centroid
                        + r * (phi.cos() * polygon.e1 + phi.sin() * polygon.e2)
                        + uniform(2e-3, 5e-3) * s * polygon.normal
                }
            };
            let x = xd.as_vec3();
            let xd = x.as_dvec3();
            assert!(
                polygon.height(xd) > 1e-3 * s,
                "expected {x} in front of the light, more than {:.1e} above its plane, got a \
                 height of {:.1e}",
                1e-3 * s,
                polygon.height(xd)
            );
            let directions = polygon.directions(xd);
            let n = if kind == Kind::Grazing {
                let delta = 0.003 * 10f64.powf(rng.unit_f64());
                grazing_receiver(rng, &directions, delta)
            } else {
                receiver_seeing(rng, &directions)
            };
            points.push((x, n, kind));
        }
    }
    points
}

/// A parallelogram in no axis plane, with unequal, non-perpendicular sides.
fn tilted_parallelogram() -> Parallelogram {
    Parallelogram::new(
        Vec3::new(0.2, -0.4, 1.1),
        Vec3::new(1.4, -0.1, 0.9),
        Vec3::new(0.5, 0.5, 1.6),
    )
    .expect("a valid parallelogram")
}

/// A triangle in no axis plane.
fn tilted_triangle() -> Triangle {
    Triangle::new(
        Vec3::new(-0.7, 0.3, -0.5),
        Vec3::new(0.6, -0.2, -0.9),
        Vec3::new(-0.1, 1.2, 0.1),
    )
    .expect("a valid triangle")
}

/// The square [0.5, 1.5] × [1.5, 2.5] of the plane z = 0, facing +z: its points and normal are
/// exact in f32 (z stays 0, the normal is (0, 0, 1)).
fn axis_square() -> Parallelogram {
    Parallelogram::new(
        Vec3::new(0.5, 1.5, 0.0),
        Vec3::new(1.5, 1.5, 0.0),
        Vec3::new(0.5, 2.5, 0.0),
    )
    .expect("a valid square")
}

// ---------------------------------------------------------------------------------------------
// The closed forms themselves.

/// The irradiance from a rectangle `a × b` seen from a height `c` above one of its corners, by a
/// receiver facing it (Hottel's form factor times π·L).
fn corner_rectangle(a: f64, b: f64, c: f64, radiance: f64) -> f64 {
    let (a, b) = (a / c, b / c);
    let (ra, rb) = ((1.0 + a * a).sqrt(), (1.0 + b * b).sqrt());
    0.5 * radiance * (a / ra * (b / ra).atan() + b / rb * (a / rb).atan())
}

#[test]
fn lamberts_formula_and_the_solid_angle_as_implemented_here_reproduce_known_values() {
    let radiance = f64::from(L);
    // Above the corner of rectangles, at several heights, facing them.
    for (a, b, c) in [(1.0, 2.0, 0.5), (0.3, 0.3, 3.0), (5.0, 0.1, 0.01)] {
        let vertices = [
            DVec3::ZERO,
            DVec3::new(a, 0.0, 0.0),
            DVec3::new(a, b, 0.0),
            DVec3::new(0.0, b, 0.0),
        ];
        let e = lambert(&vertices, DVec3::new(0.0, 0.0, c), -DVec3::Z, radiance);
        let exact = corner_rectangle(a, b, c, radiance);
        assert!(
            e > 0.0,
            "rectangle {a} × {b} at height {c}: expected a positive irradiance, got {e}"
        );
        assert!(
            (e - exact).abs() <= 1e-12 * exact,
            "rectangle {a} × {b} at height {c}: expected Hottel's {exact} ± {:.1e} (relative \
             1e-12), got {e}",
            1e-12 * exact
        );
    }
    // The on-axis disc lies between the regular polygons inscribed in and circumscribed about it.
    for h in [0.1, 1.0, 3.0] {
        let sides = 1024;
        let polygon = |scale: f64| -> Vec<DVec3> {
            (0..sides)
                .map(|i| {
                    let phi = TAU * f64::from(i) / f64::from(sides);
                    DVec3::new(scale * phi.cos(), scale * phi.sin(), 0.0)
                })
                .collect()
        };
        let x = DVec3::new(0.0, 0.0, h);
        let inner = lambert(&polygon(1.0), x, -DVec3::Z, radiance);
        let outer = lambert(
            &polygon(1.0 / (PI / f64::from(sides)).cos()),
            x,
            -DVec3::Z,
            radiance,
        );
        let disc = PI * radiance / (1.0 + h * h);
        assert!(
            inner < disc && disc < outer,
            "h = {h}: expected the disc's {disc} between the inscribed polygon's {inner} and the \
             circumscribed one's {outer}"
        );
        assert!(
            outer - inner < 1e-4 * disc,
            "h = {h}: expected the polygons less than {:.1e} (1e-4 of the disc's) apart, got \
             {inner} and {outer}, {:.1e} apart",
            1e-4 * disc,
            outer - inner
        );
    }
    // An octant's triangle fills an eighth of the sphere; a cube's face, seen from its centre, a
    // sixth.
    let octant = solid_angle(DVec3::X, DVec3::Y, DVec3::Z);
    assert!(
        (octant - PI / 2.0).abs() < 1e-14,
        "an octant's solid angle: expected π/2 ± 1e-14, got {octant}"
    );
    let corners = [
        DVec3::new(-1.0, -1.0, 1.0),
        DVec3::new(1.0, -1.0, 1.0),
        DVec3::new(1.0, 1.0, 1.0),
        DVec3::new(-1.0, 1.0, 1.0),
    ];
    let face = solid_angle(corners[0], corners[1], corners[2])
        + solid_angle(corners[0], corners[2], corners[3]);
    assert!(
        (face - 2.0 * PI / 3.0).abs() < 1e-14,
        "a cube's face from its centre: expected 2π/3 ± 1e-14, got {face}"
    );
}

// ---------------------------------------------------------------------------------------------
// 1. Lambert's formula.

#[test]
fn polygon_lights_match_lamberts_formula_at_general_grazing_and_near_plane_points() {
    let parallelogram = tilted_parallelogram();
    let triangle = tilted_triangle();
    let lights = [
        (
            "parallelogram",
            AreaShape::Parallelogram(parallelogram),
            Polygon::of_parallelogram(&parallelogram),
        ),
        (
            "triangle",
            AreaShape::Triangle(triangle),
            Polygon::of_triangle(&triangle),
        ),
    ];
    let counts = [20, 10, 10];
    let k = sigmas(lights.len() * counts.iter().sum::<usize>());
    for (index, (name, shape, polygon)) in lights.into_iter().enumerate() {
        let light = one_sided(shape);
        let mut rng = stream_rng(SEED, &[1, index as u64]);
        for (j, (x, n, kind)) in points_in_front(&polygon, &mut rng, counts)
            .into_iter()
            .enumerate()
        {
            let xd = x.as_dvec3();
            let exact = polygon.lambert(xd, n);
            assert!(
                exact > 0.0,
                "{name} at {x}: expected a positive closed form, got {exact}"
            );
            // Near the plane cos θ_y = h/|x − y| spreads the values over an order of magnitude
            // or more: four times the samples keep the test's power.
            let count = if kind == Kind::NearPlane {
                4 * SAMPLES
            } else {
                SAMPLES
            };
            let values: Vec<f64> = draw(&light, x, count, [1, index as u64, j as u64])
                .map(|s| {
                    let s = s.expect("a point in front of the light gets a sample");
                    // The direction points at the sample's point (to the f32 placement of both,
                    // 30u/0.1 at most, and a few u of normalisation).
                    let toward = (s.point.as_dvec3() - xd).normalize();
                    assert!(
                        (s.direction.as_dvec3() - toward).length() < 1e-5,
                        "expected the direction toward the sample's point, {toward} ± 1e-5, got \
                         {} in {s:?}",
                        s.direction
                    );
                    irradiance_value(Some(s), n)
                })
                .collect();
            let cos_min = polygon.cos_min(xd, n);
            assert_estimate(
                &format!("{name}, {kind:?} point {j} (cos_min {cos_min:.1e})"),
                &estimate(&values),
                exact,
                k,
                exact * f32_allowance(cos_min),
                0.1,
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 2. The on-axis disc.

#[test]
fn on_axis_disc_irradiance_is_pi_l_r2_over_r2_plus_h2_from_a_hundredth_to_ten_radii() {
    let radius = 0.8;
    let disc = Disc::new(Vec3::new(0.3, -0.2, 0.7), Vec3::new(0.2, 0.4, -0.9), radius)
        .expect("a valid disc");
    let light = one_sided(AreaShape::Disc(disc));
    let (centre, normal) = (
        disc.centre().as_dvec3(),
        disc.normal().as_dvec3().normalize(),
    );
    let r = f64::from(radius);
    let heights = [0.01, 0.5, 1.0, 10.0];
    let k = sigmas(heights.len());
    for (i, ratio) in heights.into_iter().enumerate() {
        let x = (centre + ratio * r * normal).as_vec3();
        // The height of the f32 point; its distance off the axis changes E only to second order.
        let h = normal.dot(x.as_dvec3() - centre);
        let exact = PI * f64::from(L) * r * r / (r * r + h * h);
        // At h = r/100 the estimate's variance is πA/(3h²)·L²: a million samples put some 900
        // of them within 3h of the centre, where 90 % of the irradiance comes from.
        // The power there is what a million samples give: 4σ is about a quarter of E.
        let (count, power) = if ratio < 0.1 {
            (1_000_000, 0.3)
        } else {
            (200_000, 0.02)
        };
        let est = irradiance(&light, x, -normal, count, [2, i as u64, 0]);
        let cos_min = h / (h * h + r * r).sqrt();
        assert_estimate(
            &format!("disc at h = {ratio} r"),
            &est,
            exact,
            k,
            exact * f32_allowance(cos_min),
            power,
        );
    }
}

// ---------------------------------------------------------------------------------------------
// 3. The sphere above the horizon, and 4. (for the sphere) its solid angle.

/// A shading point at `ratio` radii from the centre of `sphere` and a receiver at `ω` from the
/// direction of the centre: `j = 0` facing it, `j = 1` at a random `ω`, `j = 2` at 90 % of
/// `90° − α`, the sphere just above the horizon.
fn sphere_point(sphere: &Sphere, ratio: f64, j: usize, rng: &mut StreamRng) -> SpherePoint {
    let centre = sphere.centre().as_dvec3();
    let r = f64::from(sphere.radius());
    let x = (centre + ratio * r * unit_vector(rng)).as_vec3();
    let to_centre = centre - x.as_dvec3();
    let d = to_centre.length();
    let w = to_centre / d;
    let sin_alpha = r / d;
    let alpha = sin_alpha.asin();
    let omega = match j {
        0 => 0.0,
        1 => 0.9 * (FRAC_PI_2 - alpha) * rng.unit_f64(),
        _ => 0.9 * (FRAC_PI_2 - alpha),
    };
    let n = omega.cos() * w + omega.sin() * perpendicular(rng, w);
    SpherePoint {
        x,
        n,
        d,
        r,
        sin_alpha,
        cos_alpha: (1.0 - sin_alpha * sin_alpha).sqrt(),
        omega,
        alpha,
    }
}

struct SpherePoint {
    x: Vec3,
    n: DVec3,
    d: f64,
    r: f64,
    sin_alpha: f64,
    cos_alpha: f64,
    omega: f64,
    alpha: f64,
}

impl SpherePoint {
    /// `1 − cos α`, without cancellation.
    fn one_minus_cos_alpha(&self) -> f64 {
        self.sin_alpha * self.sin_alpha / (1.0 + self.cos_alpha)
    }

    fn solid_angle(&self) -> f64 {
        TAU * self.one_minus_cos_alpha()
    }

    /// The absolute f32 allowance for area sampling, of a value `scale · cos θ_x · cos θ_y ·
    /// A/|x − y|²`: each cosine off by ≤ 35u absolutely, the rest by 10u, `|x − y| ≥ d − r`.
    fn area_allowance(&self, scale: f64) -> f64 {
        128.0 * U * scale * 4.0 * PI * self.r * self.r / (self.d - self.r).powi(2)
    }
}

/// A sample of a sphere light seen from `x` outside it lies on the sphere (to the f32 placement
/// of `x + t·ω`, a few u of `|x| + t`) and on the side that faces `x`.
fn assert_on_sphere(sphere: &Sphere, x: Vec3, s: &LightSample) {
    let (c, y, xd) = (sphere.centre().as_dvec3(), s.point.as_dvec3(), x.as_dvec3());
    let r = f64::from(sphere.radius());
    let tolerance = 16.0 * U * (xd.length() + (y - xd).length() + c.length() + r);
    assert!(
        ((y - c).length() - r).abs() <= tolerance,
        "expected a point on the sphere, {r} ± {tolerance:.1e} from the centre, got {} in {s:?}",
        (y - c).length()
    );
    assert!(
        (y - c).dot(xd - y) >= -tolerance * (xd - y).length(),
        "expected a point on the side facing {x}, got {s:?} on the far side"
    );
}

fn sphere() -> Sphere {
    Sphere::new(Vec3::new(0.4, -0.3, 1.2), 0.6).expect("a valid sphere")
}

#[test]
fn sphere_irradiance_is_pi_l_sin2_alpha_cos_omega_for_area_and_cone_sampling() {
    let sphere = sphere();
    let ratios = [1.2, 2.0, 5.0, 50.0];
    let k = sigmas(ratios.len() * 3 * 2);
    let mut rng = stream_rng(SEED, &[3]);
    for (i, ratio) in ratios.into_iter().enumerate() {
        for j in 0..3 {
            let p = sphere_point(&sphere, ratio, j, &mut rng);
            let exact = PI * f64::from(L) * p.sin_alpha * p.sin_alpha * p.omega.cos();
            let mut variances = Vec::new();
            for sampling in [SphereSampling::Area, SphereSampling::Cone] {
                let light = light(AreaShape::Sphere(sphere), false, sampling);
                let ids = [3, i as u64, j as u64];
                // Area sampling's variance is a thousand times cone sampling's near the sphere.
                let (count, power) = match sampling {
                    SphereSampling::Area => (300_000, 0.1),
                    SphereSampling::Cone => (100_000, 0.01),
                };
                let values: Vec<f64> = draw(&light, p.x, count, ids)
                    .map(|s| {
                        if let Some(s) = &s {
                            assert_on_sphere(&sphere, p.x, s);
                        }
                        irradiance_value(s, p.n)
                    })
                    .collect();
                let allowance = match sampling {
                    SphereSampling::Area => p.area_allowance(f64::from(L)),
                    // L·cos θ_x·2π(1 − cos α): the density to 64u (see below), cos θ_x to 35u
                    // absolutely.
                    SphereSampling::Cone => 128.0 * U * f64::from(L) * p.solid_angle(),
                };
                let est = estimate(&values);
                assert_estimate(
                    &format!(
                        "sphere {sampling:?} at d = {ratio} r, ω = {:.1}° (α = {:.1}°)",
                        p.omega.to_degrees(),
                        p.alpha.to_degrees()
                    ),
                    &est,
                    exact,
                    k,
                    allowance,
                    power,
                );
                variances.push(est);
            }
            if ratio < 1.5 {
                let (area, cone) = (variances[0], variances[1]);
                let bound = k * area.variance_se.hypot(cone.variance_se);
                println!(
                    "  variances at d = {ratio} r: area {:.4e} ± {:.1e}, cone {:.4e} ± {:.1e}",
                    area.variance, area.variance_se, cone.variance, cone.variance_se
                );
                assert!(
                    area.variance - cone.variance > bound,
                    "at d = {ratio} r: expected cone sampling's variance {:.4e} below area \
                     sampling's {:.4e} by more than {k:.2} combined standard errors \
                     ({bound:.2e}), got a difference of {:.2e}",
                    cone.variance,
                    area.variance,
                    area.variance - cone.variance
                );
            }
        }
    }
}

#[test]
fn cone_sampling_draws_every_direction_with_the_density_one_over_the_cones_solid_angle() {
    let sphere = sphere();
    let light = light(AreaShape::Sphere(sphere), false, SphereSampling::Cone);
    let mut rng = stream_rng(SEED, &[31]);
    for (i, ratio) in [1.001, 1.2, 2.0, 50.0, 1000.0].into_iter().enumerate() {
        let p = sphere_point(&sphere, ratio, 0, &mut rng);
        let exact = 1.0 / p.solid_angle();
        let pdfs: Vec<f32> = draw(&light, p.x, 10_000, [31, i as u64, 0])
            .map(|s| {
                let s = s.expect("a point outside the sphere gets a sample");
                assert_on_sphere(&sphere, p.x, &s);
                // Within the cone: at most α from the direction of the centre (to the f32
                // placement of the point, as above, over the distance to it).
                let axis = (sphere.centre().as_dvec3() - p.x.as_dvec3()).normalize();
                let angle = axis.dot(s.direction.as_dvec3()).clamp(-1.0, 1.0).acos();
                assert!(
                    angle <= p.alpha + 1e-4,
                    "at d = {ratio} r: expected a direction within α = {} (+ 1e-4) of the \
                     centre's, got {angle}",
                    p.alpha
                );
                s.pdf
            })
            .collect();
        // The density depends on x alone: every sample has the same.
        assert!(
            pdfs.iter().all(|&q| q == pdfs[0]),
            "at d = {ratio} r: expected every density equal to the first, {}, got {} that differ",
            pdfs[0],
            pdfs.iter().filter(|&&q| q != pdfs[0]).count()
        );
        // Computed in f32 with about a dozen roundings of at most u, d² − r² amplifying those of
        // d² by d²/(d² − r²) ≤ 3.3 (from 1.2 r) but entering only through 1 + cos α: 64u.
        // From 1.001 r, d² − r² is 2·10⁻³ d²: the amplification is 500 and the allowance
        // 64u·500·cos α/(1 + cos α) ≈ 1.2·10⁻⁵ covers it.
        let amplification = (p.d * p.d / (p.d * p.d - p.r * p.r)).max(1.0);
        let allowance = 64.0 * U * amplification;
        let error = (f64::from(pdfs[0]) - exact) / exact;
        println!(
            "cone density at d = {ratio} r: {} against {exact:.7e} (relative {error:+.1e})",
            pdfs[0]
        );
        assert!(
            error.abs() <= allowance,
            "at d = {ratio} r: expected the density {exact:.7e} ± {:.1e} (relative \
             {allowance:.1e}), got {} (relative error {error:+.1e})",
            allowance * exact,
            pdfs[0]
        );
    }
}

// ---------------------------------------------------------------------------------------------
// 4. The mean of 1/p is the solid angle.

#[test]
fn mean_inverse_density_is_the_solid_angle_of_a_triangle_and_of_a_sphere() {
    let triangle = tilted_triangle();
    let polygon = Polygon::of_triangle(&triangle);
    let light = one_sided(AreaShape::Triangle(triangle));
    let mut rng = stream_rng(SEED, &[4]);
    let points = points_in_front(&polygon, &mut rng, [8, 0, 6]);
    let sphere_ratios = [1.2, 2.0, 5.0, 50.0];
    let k = sigmas(points.len() + sphere_ratios.len());
    let inverse = |s: Option<LightSample>| s.map_or(0.0, |s| 1.0 / f64::from(s.pdf));
    for (j, (x, _, kind)) in points.into_iter().enumerate() {
        let xd = x.as_dvec3();
        let [a, b, c] = triangle.vertices().map(|v| v.as_dvec3() - xd);
        let exact = solid_angle(a, b, c);
        let values: Vec<f64> = draw(&light, x, SAMPLES, [4, 0, j as u64])
            .map(inverse)
            .collect();
        // 1/p = A·cos θ_y/|x − y|²: only the light's cosine.
        let allowance = exact * f32_allowance(polygon.cos_light_min(xd));
        assert_estimate(
            &format!("triangle's solid angle, {kind:?} point {j}"),
            &estimate(&values),
            exact,
            k,
            allowance,
            0.1,
        );
    }
    let sphere = sphere();
    let area = light_of_sphere(&sphere, SphereSampling::Area);
    let cone = light_of_sphere(&sphere, SphereSampling::Cone);
    for (i, ratio) in sphere_ratios.into_iter().enumerate() {
        let p = sphere_point(&sphere, ratio, 0, &mut rng);
        let exact = p.solid_angle();
        let values: Vec<f64> = draw(&area, p.x, 300_000, [4, 1, i as u64])
            .map(inverse)
            .collect();
        assert_estimate(
            &format!("sphere's solid angle by area at d = {ratio} r"),
            &estimate(&values),
            exact,
            k,
            p.area_allowance(1.0),
            0.1,
        );
        // Cone sampling's 1/p is the solid angle itself (to the 64u of its density).
        for s in draw(&cone, p.x, 100, [4, 2, i as u64]) {
            let value = inverse(s);
            assert!(
                (value - exact).abs() <= 64.0 * U * exact,
                "cone sampling at d = {ratio} r: expected 1/p = the solid angle {exact} ± {:.1e} \
                 (relative 64u), got {value}",
                64.0 * U * exact
            );
        }
    }
}

fn light_of_sphere(sphere: &Sphere, sampling: SphereSampling) -> AreaLight {
    light(AreaShape::Sphere(*sphere), false, sampling)
}

// ---------------------------------------------------------------------------------------------
// 5. A small light is a point light.

/// Bounds on `g(q) = (1 + n·q/c_x) / |w − q|⁴`, the ratio of one sample's value to the point
/// light's `I·cos θ_x/d²` for the light point `y = centre + d·q` (`|q| ≤ a < 1`), with `w` the
/// unit vector from the centre to `x` and `c_x = −n·w`.
///
/// - Each value lies in `[(1 − a/c_x)/(1 + a)⁴, (1 + a/c_x)/(1 − a)⁴]`: first order in `a`.
/// - The mean: a parallelogram is symmetric about its centre, so `⟨g⟩ − 1` is the mean of
///   `(g(q) + g(−q))/2 − g(0) = (φ(1) + φ(−1))/2 − φ(0)` for `φ(t) = g(t·q)`, at most
///   `½ max |φ''|` by Taylor's theorem. With `h₁ = 1 + t·n·q/c_x` and `h₂ = ψ⁻²`,
///   `ψ = |w − t·q|² ≥ (1 − a)²`, `|ψ'| ≤ 2a(1 + a)`, `ψ'' = 2|q|²`: `φ'' = 2h₁'h₂' + h₁h₂''`
///   and `|φ''| ≤ |q|²·K(a)`, `K(a) = 8(1 + a)/(c_x(1 − a)⁶) + (1 + a/c_x)(24(1 + a)²/(1 − a)⁸ +
///   4/(1 − a)⁶)`. So `|E/E_point − 1| ≤ ½·K(a)·⟨|q|²⟩`, second order in `s/d`
///   (`⟨|q|²⟩ = (|e₁|² + |e₂|²)/(12 d²)` for the sides `e₁`, `e₂`).
struct PointLimit {
    a: f64,
    c_x: f64,
    mean_q2: f64,
}

impl PointLimit {
    fn k(&self) -> f64 {
        let (a, c) = (self.a, self.c_x);
        8.0 * (1.0 + a) / (c * (1.0 - a).powi(6))
            + (1.0 + a / c)
                * (24.0 * (1.0 + a).powi(2) / (1.0 - a).powi(8) + 4.0 / (1.0 - a).powi(6))
    }

    fn mean_bound(&self) -> f64 {
        0.5 * self.k() * self.mean_q2
    }

    fn value_range(&self) -> (f64, f64) {
        let (a, c) = (self.a, self.c_x);
        (
            (1.0 - a / c) / (1.0 + a).powi(4),
            (1.0 + a / c) / (1.0 - a).powi(4),
        )
    }
}

#[test]
fn a_shrinking_square_converges_to_the_point_light_of_the_same_intensity() {
    let radiance = f64::from(L);
    let x = Vec3::new(0.1, 0.2, -0.3);
    let xd = x.as_dvec3();
    let normal = DVec3::new(0.3, -0.5, 0.8).normalize();
    let (t1, t2) = normal.any_orthonormal_pair();
    let (theta_y, theta_x) = (60f64.to_radians(), 45f64.to_radians());
    // From the light's centre toward x, at θ_y from its normal, at d = 1.
    let w = theta_y.cos() * normal + theta_y.sin() * t1;
    let centre = xd - w;
    // The receiver at θ_x from the direction of the light, tilted partly out of the plane of
    // incidence.
    let b = 0.7f64.cos() * t2 + 0.7f64.sin() * w.cross(t2);
    let n = theta_x.cos() * -w + theta_x.sin() * b;
    // The square's sides, turned in its plane.
    let (e1, e2) = (
        0.3f64.cos() * t1 + 0.3f64.sin() * t2,
        -(0.3f64.sin()) * t1 + 0.3f64.cos() * t2,
    );
    let sizes = [0.1, 0.01, 0.001];
    let k = sigmas(2 * sizes.len());
    let (mut lambert_differences, mut sample_differences, mut spreads) =
        (Vec::new(), Vec::new(), Vec::new());
    for s in sizes {
        let p0 = centre - 0.5 * s * (e1 + e2);
        let square = Parallelogram::new(
            p0.as_vec3(),
            (p0 + s * e1).as_vec3(),
            (p0 + s * e2).as_vec3(),
        )
        .expect("a valid square");
        let polygon = Polygon::of_parallelogram(&square);
        // The point light of the f32 square: its area, its centre, its normal.
        let [q0, q1, q2] = square.corners().map(|v| v.as_dvec3());
        let (side1, side2) = (q1 - q0, q2 - q0);
        let middle = 0.5 * (q1 + q2);
        let to_x = xd - middle;
        let d = to_x.length();
        let w = to_x / d;
        let (c_y, c_x) = (polygon.normal.dot(w), -n.dot(w));
        let intensity = radiance * polygon.area() * c_y;
        let point = intensity * c_x / (d * d);
        // The leading term of E/E_point − 1: ⟨4(n·q)(w·q)/c_x − 2|q|² + 12(w·q)²⟩ over the
        // parallelogram, ⟨q qᵀ⟩ = (e₁e₁ᵀ + e₂e₂ᵀ)/(12 d²); for a square of side s it is
        // (s/d)²·(−1/3 + sin²θ_y + n_t·w_t/(3c_x)).
        let leading: f64 = [side1, side2]
            .iter()
            .map(|e| {
                4.0 * n.dot(*e) * w.dot(*e) / c_x - 2.0 * e.length_squared()
                    + 12.0 * w.dot(*e).powi(2)
            })
            .sum::<f64>()
            / (12.0 * d * d);
        let limit = PointLimit {
            a: polygon
                .vertices
                .iter()
                .map(|v| (*v - middle).length() / d)
                .fold(0.0, f64::max),
            c_x,
            mean_q2: (side1.length_squared() + side2.length_squared()) / (12.0 * d * d),
        };
        // The closed form: E from Lambert's formula, to ~10⁻¹³ relative.
        let exact = polygon.lambert(xd, n);
        let r = exact / point - 1.0;
        println!(
            "s = {s}: Lambert E/E_point − 1 = {r:.6e}, leading term {leading:.6e}, bound {:.3e}",
            limit.mean_bound()
        );
        assert!(
            r.abs() <= limit.mean_bound(),
            "s = {s}: expected Lambert's E/E_point − 1 within ± {:.3e}, got {r:.6e}",
            limit.mean_bound()
        );
        lambert_differences.push((r, leading));
        // The samples: the same stream for every size, so that the three estimates share their
        // noise, which scales with s.
        let light = one_sided(AreaShape::Parallelogram(square));
        let allowance = f32_allowance(polygon.cos_min(xd, n));
        let (lo, hi) = limit.value_range();
        let mut spread: f64 = 0.0;
        let values: Vec<f64> = draw(&light, x, SAMPLES, [5, 0, 0])
            .map(|sample| {
                let value = irradiance_value(sample, n);
                let ratio = value / point;
                assert!(
                    ratio >= lo - allowance * hi && ratio <= hi + allowance * hi,
                    "s = {s}: expected a sample between {} and {} times the point light's \
                     ([{lo}, {hi}] widened by the f32 allowance), got {ratio}",
                    lo - allowance * hi,
                    hi + allowance * hi
                );
                spread = spread.max((ratio - 1.0).abs());
                value
            })
            .collect();
        let est = estimate(&values);
        assert_estimate(
            &format!("square of side {s} against Lambert"),
            &est,
            exact,
            k,
            exact * allowance,
            0.01,
        );
        let difference = est.mean / point - 1.0;
        let bound = limit.mean_bound() + (k * est.se) / point + allowance;
        println!(
            "  sampled E/E_point − 1 = {difference:.3e} ± {:.1e} (bound {bound:.2e}); largest \
             sample deviation {spread:.3e} within [{:.3e}, {:.3e}]",
            est.se / point,
            lo - 1.0,
            hi - 1.0
        );
        assert!(
            difference.abs() <= bound,
            "s = {s}: expected the sampled E/E_point − 1 within ± {bound:.2e}, got \
             {difference:.3e}"
        );
        sample_differences.push(difference.abs());
        spreads.push(spread);
    }
    for pair in lambert_differences.windows(2) {
        assert!(
            pair[1].0.abs() < pair[0].0.abs(),
            "expected Lambert's |E/E_point − 1| to shrink with the square, sides {sizes:?}, got \
             (difference, leading term) {lambert_differences:?}"
        );
    }
    for pair in sample_differences.windows(2) {
        assert!(
            pair[1] < pair[0],
            "expected the sampled |E/E_point − 1| to shrink with the square, sides {sizes:?}, got \
             {sample_differences:?}"
        );
    }
    for pair in spreads.windows(2) {
        assert!(
            pair[1] < pair[0],
            "expected the largest sample deviation to shrink with the square, sides {sizes:?}, \
             got {spreads:?}"
        );
    }
    // The leading term is the difference's: at s/d = 10⁻³ the next, O((s/d)⁴), is a 10⁻⁶ part of
    // it times a coefficient ratio; 1 % allows that ratio to be 10⁴. Lambert's f64 value is good
    // to 10⁻¹³, 10⁻⁷ of the difference there.
    let (r, leading) = lambert_differences[2];
    assert!(
        (r / leading - 1.0).abs() < 0.01,
        "s = 0.001: expected E/E_point − 1 within 1 % of the leading term {leading:.6e}, got \
         {r:.6e} ({:+.2e} of it)",
        r / leading - 1.0
    );
}

// ---------------------------------------------------------------------------------------------
// 6. One-sided emission.

#[test]
fn a_one_sided_light_sends_nothing_behind_it_and_a_two_sided_one_what_its_mirror_image_gets() {
    let parallelogram = tilted_parallelogram();
    let polygon = Polygon::of_parallelogram(&parallelogram);
    let front_only = one_sided(AreaShape::Parallelogram(parallelogram));
    let both = light(
        AreaShape::Parallelogram(parallelogram),
        true,
        SphereSampling::Cone,
    );
    let back = polygon.reversed();
    let mut rng = stream_rng(SEED, &[6]);
    let mirror_points = 6;
    let disc_heights = [0.5, 2.0];
    let k = sigmas(3 * mirror_points + disc_heights.len());
    let s = polygon.size;
    for j in 0..10 {
        let mut uniform = |lo: f64, hi: f64| lo + (hi - lo) * rng.unit_f64();
        let xd = polygon.centroid - uniform(0.05, 1.5) * s * polygon.normal
            + uniform(-1.5, 1.5) * s * polygon.e1
            + uniform(-1.5, 1.5) * s * polygon.e2;
        let x = xd.as_vec3();
        let xd = x.as_dvec3();
        assert!(
            polygon.height(xd) < 0.0,
            "point {j}: expected a point behind the light, got a height of {}",
            polygon.height(xd)
        );
        // Behind a one-sided light: never a sample.
        assert!(
            draw(&front_only, x, 5_000, [6, 0, j]).all(|s| s.is_none()),
            "at {x}: expected no sample behind the one-sided light, got one"
        );
        if j >= mirror_points as u64 {
            continue;
        }
        // Behind a two-sided light: Lambert's formula for its back, and the irradiance of the
        // mirror image in front.
        let n = receiver_seeing(&mut rng, &back.directions(xd));
        let exact = back.lambert(xd, n);
        let behind = irradiance(&both, x, n, SAMPLES, [6, 1, j]);
        let allowance = exact * f32_allowance(back.cos_min(xd, n));
        assert_estimate(
            &format!("two-sided, behind, point {j}"),
            &behind,
            exact,
            k,
            allowance,
            0.1,
        );
        let height = polygon.height(xd);
        let mirror = (xd - 2.0 * height * polygon.normal).as_vec3();
        let mirror_d = mirror.as_dvec3();
        let mirror_n = n - 2.0 * n.dot(polygon.normal) * polygon.normal;
        let mirror_exact = polygon.lambert(mirror_d, mirror_n);
        let front = irradiance(&both, mirror, mirror_n, SAMPLES, [6, 2, j]);
        assert_estimate(
            &format!("two-sided, mirror image in front, point {j}"),
            &front,
            mirror_exact,
            k,
            allowance,
            0.1,
        );
        // The two estimates agree within their combined standard error, the allowances of both,
        // and the difference the f32 rounding of the mirror point makes to the closed form.
        let combined =
            k * behind.se.hypot(front.se) + 2.0 * allowance + (exact - mirror_exact).abs();
        assert!(
            (behind.mean - front.mean).abs() <= combined,
            "point {j}: expected the irradiance behind, {:.6e}, within ± {combined:.2e} of its \
             mirror image's, {:.6e}, got a difference of {:.2e}",
            behind.mean,
            front.mean,
            behind.mean - front.mean
        );
        // In front, the two-sided light is the one-sided light, sample for sample.
        assert!(
            draw(&both, mirror, 2_000, [6, 3, j]).eq(draw(&front_only, mirror, 2_000, [6, 3, j])),
            "at {mirror}: expected the two-sided light's samples in front to be the one-sided \
             light's, got others"
        );
    }
    // The disc on its axis, behind.
    let radius = 0.8;
    let disc = Disc::new(Vec3::new(0.3, -0.2, 0.7), Vec3::new(0.2, 0.4, -0.9), radius)
        .expect("a valid disc");
    let (centre, normal) = (
        disc.centre().as_dvec3(),
        disc.normal().as_dvec3().normalize(),
    );
    let front_only = one_sided(AreaShape::Disc(disc));
    let both = light(AreaShape::Disc(disc), true, SphereSampling::Cone);
    let r = f64::from(radius);
    for (i, ratio) in disc_heights.into_iter().enumerate() {
        let x = (centre - ratio * r * normal).as_vec3();
        let h = -normal.dot(x.as_dvec3() - centre);
        assert!(
            draw(&front_only, x, 5_000, [6, 4, i as u64]).all(|s| s.is_none()),
            "the disc at h = {ratio} r: expected no sample behind the one-sided disc, got one"
        );
        let exact = PI * f64::from(L) * r * r / (r * r + h * h);
        let est = irradiance(&both, x, normal, 100_000, [6, 5, i as u64]);
        let cos_min = h / (h * h + r * r).sqrt();
        assert_estimate(
            &format!("two-sided disc, behind at h = {ratio} r"),
            &est,
            exact,
            k,
            exact * f32_allowance(cos_min),
            0.05,
        );
    }
}

// ---------------------------------------------------------------------------------------------
// 7. Hard cases.

#[test]
fn shading_points_on_a_light_or_in_its_plane_get_no_sample_or_a_finite_one() {
    let parallelogram = tilted_parallelogram();
    let [p0, p1, p2] = parallelogram.corners();
    let triangle = tilted_triangle();
    let [t0, t1, t2] = triangle.vertices();
    let disc =
        Disc::new(Vec3::new(0.3, -0.2, 0.7), Vec3::new(0.2, 0.4, -0.9), 0.8).expect("a valid disc");
    let (s, _) = disc.normal().any_orthonormal_pair();
    let sphere = sphere();
    let on_sphere = sphere.centre() + sphere.radius() * Vec3::new(0.48, -0.6, 0.64);
    let square = axis_square();
    let tilted_polygon = Polygon::of_parallelogram(&parallelogram);
    let above_tilted =
        (tilted_polygon.centroid + 1e-4 * tilted_polygon.size * tilted_polygon.normal).as_vec3();
    let mesh = TriangleSet::new(vec![
        triangle,
        Triangle::new(p0, p1, p2).expect("a triangle"),
    ])
    .expect("a mesh");
    let cases = [
        (
            "inside the parallelogram",
            AreaShape::Parallelogram(parallelogram),
            SphereSampling::Cone,
            parallelogram.point_at(Vec2::new(0.3, 0.6)),
        ),
        (
            "at the parallelogram's corner",
            AreaShape::Parallelogram(parallelogram),
            SphereSampling::Cone,
            p0,
        ),
        (
            "on the parallelogram's edge",
            AreaShape::Parallelogram(parallelogram),
            SphereSampling::Cone,
            parallelogram.point_at(Vec2::new(0.5, 0.0)),
        ),
        (
            "in the parallelogram's plane, outside it",
            AreaShape::Parallelogram(parallelogram),
            SphereSampling::Cone,
            parallelogram.point_at(Vec2::new(1.7, 0.4)),
        ),
        (
            "1e-4 of its size above the parallelogram",
            AreaShape::Parallelogram(parallelogram),
            SphereSampling::Cone,
            above_tilted,
        ),
        (
            "inside the triangle",
            AreaShape::Triangle(triangle),
            SphereSampling::Cone,
            (t0 + t1 + t2) / 3.0,
        ),
        (
            "in the triangle's plane, outside it",
            AreaShape::Triangle(triangle),
            SphereSampling::Cone,
            t0 + 1.5 * (t1 - t0) + 0.4 * (t2 - t0),
        ),
        (
            "inside the disc",
            AreaShape::Disc(disc),
            SphereSampling::Cone,
            disc.centre() + 0.3 * disc.radius() * s,
        ),
        (
            "at the disc's centre",
            AreaShape::Disc(disc),
            SphereSampling::Cone,
            disc.centre(),
        ),
        (
            "in the disc's plane, outside it",
            AreaShape::Disc(disc),
            SphereSampling::Cone,
            disc.centre() + 2.0 * disc.radius() * s,
        ),
        (
            "on the sphere (area sampling)",
            AreaShape::Sphere(sphere),
            SphereSampling::Area,
            on_sphere,
        ),
        (
            "on the sphere (cone sampling)",
            AreaShape::Sphere(sphere),
            SphereSampling::Cone,
            on_sphere,
        ),
        (
            "at the sphere's centre",
            AreaShape::Sphere(sphere),
            SphereSampling::Cone,
            sphere.centre(),
        ),
        (
            "on a mesh's triangle",
            AreaShape::Mesh(mesh),
            SphereSampling::Cone,
            (t0 + t1 + t2) / 3.0,
        ),
        (
            "inside the axis-aligned square",
            AreaShape::Parallelogram(square),
            SphereSampling::Cone,
            Vec3::new(1.2, 2.1, 0.0),
        ),
    ];
    let receivers = [
        DVec3::new(0.3, 0.4, 0.866).normalize(),
        DVec3::new(-0.3, -0.4, -0.866).normalize(),
    ];
    for (i, (name, shape, sampling, x)) in cases.into_iter().enumerate() {
        for two_sided in [false, true] {
            let light = light(shape.clone(), two_sided, sampling);
            let mut some = 0;
            // `draw` checks every sample: a positive finite density, finite point, unit
            // direction.
            for sample in draw(&light, x, 20_000, [7, i as u64, u64::from(two_sided)]) {
                some += usize::from(sample.is_some());
                for n in receivers {
                    let value = irradiance_value(sample, n);
                    assert!(
                        value.is_finite(),
                        "{name}: expected a finite irradiance, got {value} from {sample:?}"
                    );
                }
            }
            println!("{name} (two-sided: {two_sided}): {some} of 20000 samples");
        }
    }
    // In the plane of the axis-aligned square, outside it, every direction to the light has a
    // cosine of exactly 0 there: no sample, from either face.
    for two_sided in [false, true] {
        let light = light(
            AreaShape::Parallelogram(square),
            two_sided,
            SphereSampling::Cone,
        );
        for (j, x) in [Vec3::new(2.0, 1.75, 0.0), Vec3::new(0.25, 3.0, 0.0)]
            .into_iter()
            .enumerate()
        {
            assert!(
                draw(&light, x, 5_000, [7, 100 + j as u64, u64::from(two_sided)])
                    .all(|s| s.is_none()),
                "from {x}, two-sided {two_sided}: expected no sample of the square seen edge-on, \
                 got one"
            );
        }
    }
}

/// Very close to a light, uniform area sampling cannot show the whole irradiance: from a height
/// `h` above a large light, 90 % of it comes from within `3h` of the foot point, which a sample
/// hits with probability `π(3h)²/A`, 2.8·10⁻⁷ at `h = 10⁻⁴` of the light's size, so that 200 000
/// samples see it with probability 6 %: the sample mean is then below a tenth of the closed form
/// and its sample standard error, blind to the peak, far too small. (The estimator is unbiased,
/// but its variance, `πA/(3h²)·L²`, needs some 10⁹ samples to be seen.) What can be checked is
/// the rest: the samples beyond a radius `R = 0.05` of the foot point must average to Lambert's
/// formula less the on-axis disc of radius `R`, `π·L·R²/(R² + h²)`. The light is the square of
/// the plane z = 0, whose points and normal are exact in f32, so that a height of 10⁻⁴ is not
/// lost to the placement of its points (u·|y| ≈ 10⁻⁷ would be 10⁻³ of it): the cosines are
/// then accurate to a few u relative, and the allowance is 32u of the closed form.
#[test]
fn very_close_to_a_light_the_samples_away_from_the_foot_point_match_lambert_less_the_disc() {
    let square = axis_square();
    let polygon = Polygon::of_parallelogram(&square);
    let light = one_sided(AreaShape::Parallelogram(square));
    let x = Vec3::new(1.1, 1.95, 1e-4);
    let xd = x.as_dvec3();
    let h = xd.z;
    let n = -DVec3::Z;
    let radius = 0.05;
    let radiance = f64::from(L);
    let whole = polygon.lambert(xd, n);
    let exact = whole - PI * radiance * radius * radius / (radius * radius + h * h);
    let mut inside = 0;
    let mut all = Vec::new();
    let values: Vec<f64> = draw(&light, x, 200_000, [7, 200, 0])
        .map(|s| {
            let s = s.expect("a point in front gets a sample");
            let value = irradiance_value(Some(s), n);
            all.push(value);
            let foot = (s.point.as_dvec3() - xd).truncate().length();
            if foot > radius {
                value
            } else {
                inside += 1;
                0.0
            }
        })
        .collect();
    let whole_estimate = estimate(&all);
    println!(
        "at h = 1e-4: all samples {:.4e} ± {:.1e} against Lambert {whole:.6e}; {inside} samples \
         within R",
        whole_estimate.mean, whole_estimate.se
    );
    assert_estimate(
        "samples beyond R of the foot point at h = 1e-4",
        &estimate(&values),
        exact,
        4.0,
        32.0 * U * exact,
        0.1,
    );
}

#[test]
fn a_light_below_the_receivers_horizon_contributes_nothing() {
    let parallelogram = tilted_parallelogram();
    let polygon = Polygon::of_parallelogram(&parallelogram);
    let light = one_sided(AreaShape::Parallelogram(parallelogram));
    let mut rng = stream_rng(SEED, &[8]);
    for (j, (x, n, kind)) in points_in_front(&polygon, &mut rng, [4, 4, 4])
        .into_iter()
        .enumerate()
    {
        // The receiver turned over: every direction to the light is below its horizon (by as
        // little as 0.2° for a grazing one).
        let below = -n;
        let mut values = Vec::new();
        for s in draw(&light, x, 5_000, [8, 0, j as u64]) {
            let s = s.expect("the light faces the point: it sends a sample");
            assert!(
                below.dot(s.direction.as_dvec3()) < 0.0,
                "{kind:?} point {j}: expected every direction below the turned receiver's \
                 horizon, got cos {} for {s:?}",
                below.dot(s.direction.as_dvec3())
            );
            values.push(irradiance_value(Some(s), below));
        }
        assert!(
            values.iter().all(|&v| v == 0.0),
            "{kind:?} point {j}: expected the light behind the surface to add nothing, got {}",
            values.iter().sum::<f64>()
        );
    }
}

#[test]
fn area_lights_refuse_a_bad_radiance_no_samples_and_no_area() {
    let shape = AreaShape::Parallelogram(tilted_parallelogram());
    let new = |shape: AreaShape, radiance: Vec3, samples: u32| {
        AreaLight::new(shape, radiance, false, samples, SphereSampling::Cone)
    };
    for radiance in [
        Vec3::new(1.0, -0.1, 1.0),
        Vec3::new(1.0, f32::NAN, 1.0),
        Vec3::splat(f32::INFINITY),
        Vec3::splat(-0.0) - Vec3::new(0.0, 0.0, 1e-30),
    ] {
        assert!(
            matches!(
                new(shape.clone(), radiance, 1),
                Err(AreaLightError::Radiance(_))
            ),
            "radiance {radiance}: expected a radiance error, got {:?}",
            new(shape.clone(), radiance, 1)
        );
    }
    assert!(
        new(shape.clone(), Vec3::ZERO, 1).is_ok(),
        "a black light is a light: expected it accepted, got {:?}",
        new(shape.clone(), Vec3::ZERO, 1)
    );
    let light = new(shape.clone(), Vec3::ONE, 7).expect("a valid light");
    assert_eq!(
        light.sample_count(),
        7,
        "the light's samples per shading point"
    );
    assert_eq!(
        new(shape.clone(), Vec3::ONE, 0),
        Err(AreaLightError::NoSamples)
    );
    // Shapes whose f32 area is 0: a disc and a sphere of radius 1e-30 (r² underflows).
    let disc = Disc::new(Vec3::ZERO, Vec3::Z, 1e-30).expect("a disc its constructor accepts");
    let sphere = Sphere::new(Vec3::ZERO, 1e-30).expect("a sphere its constructor accepts");
    for shape in [AreaShape::Disc(disc), AreaShape::Sphere(sphere)] {
        assert!(
            matches!(new(shape.clone(), Vec3::ONE, 1), Err(AreaLightError::NoArea(a)) if a == 0.0),
            "{shape:?}: expected an error of no area (0), got {:?}",
            new(shape.clone(), Vec3::ONE, 1)
        );
    }
    // A degenerate triangle or parallelogram is refused before it can be a light.
    assert!(
        Triangle::new(Vec3::ZERO, Vec3::X, 2.0 * Vec3::X).is_err(),
        "a triangle of collinear corners: expected refused, got {:?}",
        Triangle::new(Vec3::ZERO, Vec3::X, 2.0 * Vec3::X)
    );
    assert!(
        Triangle::new(Vec3::ZERO, Vec3::ZERO, Vec3::Y).is_err(),
        "a triangle with two corners alike: expected refused, got {:?}",
        Triangle::new(Vec3::ZERO, Vec3::ZERO, Vec3::Y)
    );
    assert!(
        Parallelogram::new(Vec3::ZERO, Vec3::X, -3.0 * Vec3::X).is_err(),
        "a parallelogram of collinear corners: expected refused, got {:?}",
        Parallelogram::new(Vec3::ZERO, Vec3::X, -3.0 * Vec3::X)
    );
    assert_eq!(TriangleSet::new(vec![]), Err(NoTriangles));
}

// ---------------------------------------------------------------------------------------------
// 8. Light sampling against hemisphere sampling.

#[test]
fn light_sampling_and_cosine_hemisphere_sampling_agree_with_each_other_and_with_lambert() {
    let parallelogram = tilted_parallelogram();
    let polygon = Polygon::of_parallelogram(&parallelogram);
    let light = one_sided(AreaShape::Parallelogram(parallelogram));
    let mut rng = stream_rng(SEED, &[9]);
    let points = points_in_front(&polygon, &mut rng, [3, 1, 0]);
    let k = sigmas(3 * points.len());
    let radiance = f64::from(L);
    for (j, (x, n, kind)) in points.into_iter().enumerate() {
        let xd = x.as_dvec3();
        let exact = polygon.lambert(xd, n);
        let by_light = irradiance(&light, x, n, 100_000, [9, 0, j as u64]);
        let light_allowance = exact * f32_allowance(polygon.cos_min(xd, n));
        // π·L·[the ray hits the light's front], for directions of density cos θ/π.
        let (s, t) = n.any_orthonormal_pair();
        let mut hemisphere_rng = stream_rng(SEED, &[9, 1, j as u64]);
        let values: Vec<f64> = (0..400_000)
            .map(|_| {
                let local = sample_cosine_hemisphere(hemisphere_rng.unit_pair()).as_dvec3();
                let direction = (local.x * s + local.y * t + local.z * n).as_vec3();
                let ray = Ray::new(x, direction);
                let front = direction.as_dvec3().dot(polygon.normal) < 0.0;
                if front && parallelogram.intersect(&ray).is_some() {
                    PI * radiance
                } else {
                    0.0
                }
            })
            .collect();
        let by_hemisphere = estimate(&values);
        // A ray is misjudged only within a few ulps (~10⁻⁶ of the size) of an edge: a share of
        // the solid angle of about perimeter·10⁻⁶/area < 10⁻⁵.
        let hemisphere_allowance = 1e-5 * exact;
        assert_estimate(
            &format!("{kind:?} point {j} by light sampling"),
            &by_light,
            exact,
            k,
            light_allowance,
            0.05,
        );
        assert_estimate(
            &format!("{kind:?} point {j} by hemisphere sampling"),
            &by_hemisphere,
            exact,
            k,
            hemisphere_allowance,
            0.1,
        );
        let bound =
            k * by_light.se.hypot(by_hemisphere.se) + light_allowance + hemisphere_allowance;
        assert!(
            (by_light.mean - by_hemisphere.mean).abs() <= bound,
            "{kind:?} point {j}: expected light sampling's {:.6e} within ± {bound:.2e} of \
             hemisphere sampling's {:.6e}, got a difference of {:.2e}",
            by_light.mean,
            by_hemisphere.mean,
            by_light.mean - by_hemisphere.mean
        );
    }
}

// ---------------------------------------------------------------------------------------------
// 9. Mesh lights.

/// A triangle about `centre` facing `toward`, its sides `1.3 k` and `k`: area `0.65 k²`.
fn facing_triangle(centre: Vec3, toward: Vec3, k: f32) -> Triangle {
    let m = (toward - centre).normalize();
    let (a, b) = m.any_orthonormal_pair();
    let (a, b) = if a.cross(b).dot(m) > 0.0 {
        (a, b)
    } else {
        (b, a)
    };
    let p0 = centre - 0.5 * k * (a + b);
    Triangle::new(p0, p0 + 1.3 * k * a, p0 + k * b).expect("a valid triangle")
}

#[test]
fn a_mesh_lights_points_fall_in_its_triangles_in_proportion_to_their_areas() {
    let x = Vec3::new(0.1, -0.2, 0.3);
    let placements = [
        (Vec3::new(2.0, 0.0, 0.0), 1.0),
        (Vec3::new(-2.0, 0.3, 0.0), 0.5),
        (Vec3::new(0.0, 2.0, 0.2), 0.2),
        (Vec3::new(0.2, -2.0, 0.0), 0.07),
        (Vec3::new(0.0, 0.0, 2.5), 0.03),
    ];
    let triangles: Vec<Triangle> = placements
        .iter()
        .map(|&(c, k)| facing_triangle(x + c, x, k))
        .collect();
    let polygons: Vec<Polygon> = triangles.iter().map(Polygon::of_triangle).collect();
    let light = one_sided(AreaShape::Mesh(
        TriangleSet::new(triangles).expect("a mesh"),
    ));
    let count = 200_000;
    let areas: Vec<f64> = polygons.iter().map(Polygon::area).collect();
    let total: f64 = areas.iter().sum();
    let mut counts = vec![0u64; polygons.len()];
    for s in draw(&light, x, count, [10, 0, 0]) {
        let s = s.expect("every triangle faces the point");
        let y = s.point.as_dvec3();
        // The triangles are 2.8 or more apart, their sizes at most 1.6: the nearest centroid
        // is the triangle the point is in.
        let (index, polygon) = polygons
            .iter()
            .enumerate()
            .min_by(|a, b| {
                let da = (a.1.centroid - y).length();
                let db = (b.1.centroid - y).length();
                da.total_cmp(&db)
            })
            .expect("triangles");
        // And the point is on it: in its plane, with barycentrics in [0, 1] (to f32 placement).
        let [v0, v1, v2] = [0, 1, 2].map(|i| polygon.vertices[i]);
        assert!(
            polygon.normal.dot(y - v0).abs() < 1e-5,
            "expected the point in the plane of triangle {index} (± 1e-5), got {y} at {:.1e} \
             from it",
            polygon.normal.dot(y - v0)
        );
        let (e1, e2, q) = (v1 - v0, v2 - v0, y - v0);
        let (d11, d12, d22) = (e1.dot(e1), e1.dot(e2), e2.dot(e2));
        let det = d11 * d22 - d12 * d12;
        let b1 = (d22 * q.dot(e1) - d12 * q.dot(e2)) / det;
        let b2 = (d11 * q.dot(e2) - d12 * q.dot(e1)) / det;
        let tolerance = 1e-5 / polygon.size;
        assert!(
            b1 >= -tolerance && b2 >= -tolerance && b1 + b2 <= 1.0 + tolerance,
            "expected the point inside triangle {index} (barycentrics ± {tolerance:.1e}), got \
             {y} at ({b1}, {b2})"
        );
        counts[index] += 1;
    }
    let expected: Vec<f64> = areas.iter().map(|a| count as f64 * a / total).collect();
    println!("mesh counts {counts:?} against {expected:.1?}");
    let test = chi_square_test(&counts, &expected).expect("a χ² test");
    println!(
        "χ² = {:.2} with {} degrees of freedom, p = {:.3}",
        test.statistic, test.degrees_of_freedom, test.p_value
    );
    assert!(
        test.accepts(1e-3),
        "points per triangle against their areas: {}",
        chi_square_message(&test, 1e-3)
    );
}

#[test]
fn a_planar_mesh_light_matches_lamberts_formula_summed_over_its_triangles() {
    // An irregular convex hexagon in a tilted plane, fanned into four triangles from its first
    // corner.
    let normal = DVec3::new(-0.2, 0.9, 0.4).normalize();
    let (a, b) = normal.any_orthonormal_pair();
    let (a, b) = if a.cross(b).dot(normal) > 0.0 {
        (a, b)
    } else {
        (b, a)
    };
    let origin = DVec3::new(0.3, 0.2, -0.4);
    let corners: Vec<Vec3> = [
        (0.0, 0.0),
        (1.2, -0.1),
        (1.5, 0.6),
        (1.0, 1.1),
        (0.1, 1.0),
        (-0.2, 0.5),
    ]
    .iter()
    .map(|&(u, v)| (origin + u * a + v * b).as_vec3())
    .collect();
    let triangles: Vec<Triangle> = (1..corners.len() - 1)
        .map(|i| Triangle::new(corners[0], corners[i], corners[i + 1]).expect("a triangle"))
        .collect();
    let pieces: Vec<Polygon> = triangles.iter().map(Polygon::of_triangle).collect();
    let hexagon = Polygon::new(corners.iter().map(|c| c.as_dvec3()).collect());
    let light = one_sided(AreaShape::Mesh(
        TriangleSet::new(triangles).expect("a mesh"),
    ));
    let mut rng = stream_rng(SEED, &[11]);
    let points = points_in_front(&hexagon, &mut rng, [6, 2, 4]);
    let k = sigmas(points.len());
    for (j, (x, n, kind)) in points.into_iter().enumerate() {
        let xd = x.as_dvec3();
        let exact: f64 = pieces.iter().map(|p| p.lambert(xd, n)).sum();
        // The inner edges cancel: the sum is the hexagon's, to the f32 flatness of the corners
        // (u·|v| ≈ 10⁻⁷ of their plane, 10⁻⁶ of the irradiance at the distances here).
        let whole = hexagon.lambert(xd, n);
        assert!(
            (exact - whole).abs() <= 1e-5 * whole,
            "point {j}: expected the hexagon's {whole} ± {:.1e} (relative 1e-5), got the \
             triangles' sum {exact}",
            1e-5 * whole
        );
        let cos_min = pieces
            .iter()
            .map(|p| p.cos_min(xd, n))
            .fold(f64::INFINITY, f64::min);
        assert_estimate(
            &format!("planar mesh, {kind:?} point {j}"),
            &irradiance(&light, x, n, SAMPLES, [11, 0, j as u64]),
            exact,
            k,
            exact * f32_allowance(cos_min),
            0.1,
        );
    }
}
