//! Speed against error: the lecture's estimate `(|D|/n)·Σ f(x_i)` of `∫_D (x² + y²) dA` over
//! each shape, its RMSE over independent seeds and its time, at growing n.
//!
//! The exact integrals: 6 over the parallelogram on (0,0), (2,0), (1,1); 4/3 over the triangle on
//! the same corners; π/2 over the unit disc. The naive disc's samples are not uniform, so its
//! estimate converges to `π·E[r²] = π·∫₀¹ r² dr = π/3` instead: a bias of −π/6 that shows as an
//! error floor.

use std::f64::consts::PI;
use std::ops::RangeInclusive;

use drt_common::cli::Progress;
use drt_common::experiment::{Measurement, time_estimates};
use drt_common::rng::{StreamRng, UnitInterval, stream_rng};
use glam::Vec2;

use crate::ShapeName;
use crate::demo::DemoShapes;

/// How the experiment is run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plan {
    /// The seed of every stream, `stream_rng(seed, [strategy, n, repetition])`.
    pub seed: u64,
    /// Independent estimates per (strategy, n), over which the RMSE is taken.
    pub repetitions: u64,
    /// The sample counts `n = 2^k` for `k` in this range.
    pub exponents: RangeInclusive<u32>,
}

impl Default for Plan {
    /// 64 repetitions at n = 2⁴ … 2¹⁶.
    fn default() -> Self {
        Self {
            seed: 2,
            repetitions: 64,
            exponents: 4..=16,
        }
    }
}

/// A competing strategy: a sampler of a plane shape and the integral it estimates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// The parallelogram on (0,0), (2,0), (1,1).
    Parallelogram,
    /// The triangle on (0,0), (2,0), (1,1).
    Triangle,
    /// The unit disc, radius ξ2: biased.
    DiscNaive,
    /// The unit disc, radius √ξ2.
    DiscUniform,
    /// The unit disc, concentric map.
    DiscConcentric,
}

impl Strategy {
    /// Every strategy, in the order of the lecture.
    pub const ALL: [Self; 5] = [
        Self::Parallelogram,
        Self::Triangle,
        Self::DiscNaive,
        Self::DiscUniform,
        Self::DiscConcentric,
    ];

    /// The sampler, whose command-line name names the strategy.
    #[must_use]
    pub fn shape(self) -> ShapeName {
        match self {
            Self::Parallelogram => ShapeName::Parallelogram,
            Self::Triangle => ShapeName::Triangle,
            Self::DiscNaive => ShapeName::DiscNaive,
            Self::DiscUniform => ShapeName::DiscUniform,
            Self::DiscConcentric => ShapeName::DiscConcentric,
        }
    }

    /// The area `|D|` of the strategy's shape, exactly: 2, 1 or π.
    #[must_use]
    pub fn area(self) -> f64 {
        match self {
            Self::Parallelogram => 2.0,
            Self::Triangle => 1.0,
            Self::DiscNaive | Self::DiscUniform | Self::DiscConcentric => PI,
        }
    }

    /// The exact `∫_D (x² + y²) dA` over the strategy's shape: 6, 4/3 or π/2.
    #[must_use]
    pub fn exact(self) -> f64 {
        match self {
            // Two triangles: ∫x² + ∫y² = 7/6 + 1/6 on (0,0),(2,0),(1,1); 25/6 + 3/6 on the other.
            Self::Parallelogram => 6.0,
            Self::Triangle => 4.0 / 3.0,
            // ∫₀^2π ∫₀¹ r²·r dr dφ.
            Self::DiscNaive | Self::DiscUniform | Self::DiscConcentric => PI / 2.0,
        }
    }

    /// One estimate `(|D|/n)·Σ f(x_i)` of `∫_D f` from `n` samples.
    #[must_use]
    pub fn estimate(self, shapes: &DemoShapes, n: u64, rng: &mut StreamRng) -> f64 {
        let sum = match self {
            Self::Parallelogram => sum_f(n, rng, |u| shapes.parallelogram.sample(u)),
            Self::Triangle => sum_f(n, rng, |u| shapes.triangle.sample(u)),
            Self::DiscNaive => sum_f(n, rng, |u| shapes.disc.sample_naive(u)),
            Self::DiscUniform => sum_f(n, rng, |u| shapes.disc.sample_uniform(u)),
            Self::DiscConcentric => sum_f(n, rng, |u| shapes.disc.sample_concentric(u)),
        };
        self.area() * sum / n as f64
    }
}

/// The integrand `f(x, y) = x² + y²`.
#[must_use]
pub fn integrand(p: Vec2) -> f64 {
    let (x, y) = (f64::from(p.x), f64::from(p.y));
    x * x + y * y
}

/// What the naive disc's estimate converges to: `π·E[ξ2²] = π/3`.
pub const NAIVE_DISC_EXPECTATION: f64 = PI / 3.0;

/// `Σ f(sample(u_i))` over `n` uniforms; generic so that each sampler's loop is compiled alone.
fn sum_f(n: u64, rng: &mut StreamRng, sample: impl Fn(Vec2) -> Vec2) -> f64 {
    (0..n).map(|_| integrand(sample(rng.unit_pair()))).sum()
}

/// Every strategy at every n of the plan: seconds per estimate and RMSE against the exact
/// integral, one [`Measurement`] per (strategy, n), one progress step each.
#[must_use]
pub fn measure(plan: &Plan, progress: &Progress) -> Vec<Measurement> {
    let shapes = DemoShapes::new();
    progress.extend((Strategy::ALL.len() * plan.exponents.clone().count()) as u64);
    let mut rows = Vec::new();
    for (index, strategy) in Strategy::ALL.into_iter().enumerate() {
        for k in plan.exponents.clone() {
            let n = 1u64 << k;
            let timed = time_estimates(plan.repetitions, strategy.exact(), |rep| {
                let mut rng = stream_rng(plan.seed, &[index as u64, n, rep]);
                strategy.estimate(&shapes, n, &mut rng)
            });
            rows.push(Measurement {
                strategy: strategy.shape().name().to_owned(),
                n,
                seconds: timed.seconds,
                rmse: timed.rmse,
            });
            progress.step();
        }
    }
    rows
}

/// What the experiment estimates, for the report.
#[must_use]
pub fn description(plan: &Plan) -> String {
    format!(
        "The estimate (|D|/n)·Σ f(x_i) of ∫_D (x² + y²) dA with x_i from each sampler: exactly 6 \
         over the parallelogram and 4/3 over the triangle on (0,0), (2,0), (1,1), and π/2 over \
         the unit disc. RMSE over {} independent seeds against the exact value, at n = 2^{} … \
         2^{}. The naive disc converges to π/3, not π/2: its bias π/6 ≈ 0.524 is an error floor \
         that no n removes.",
        plan.repetitions,
        plan.exponents.start(),
        plan.exponents.end()
    )
}
