//! Whether renders of one scene share an expectation, compared block by block: the mean of
//! their differences against its standard error (a t statistic), and, block by block against a
//! reference, the variance of the disagreement against that of the noise (an F statistic).

use statrs::distribution::{ContinuousCDF, FisherSnedecor};

use crate::output::LinearImage;

/// The mean of each `side × side` block of `image`'s pixels, all three channels together, row
/// of blocks by row; the blocks that do not fit whole at the right and bottom are left out.
#[must_use]
pub fn block_means(image: &LinearImage, side: u32) -> Vec<f64> {
    let mut means = Vec::new();
    let count = f64::from(side * side * 3);
    for by in 0..image.height() / side {
        for bx in 0..image.width() / side {
            let mut sum = 0.0;
            for y in by * side..(by + 1) * side {
                for x in bx * side..(bx + 1) * side {
                    sum += f64::from(image.get(x, y).element_sum());
                }
            }
            means.push(sum / count);
        }
    }
    means
}

/// The t statistic of the mean of the blocks' differences `a − b`: near normal for many nearly
/// independent blocks when `a` and `b` share an expectation.
#[must_use]
pub fn mean_difference_t(a: &[f64], b: &[f64]) -> f64 {
    let differences: Vec<f64> = a.iter().zip(b).map(|(a, b)| a - b).collect();
    let n = differences.len() as f64;
    let mean = differences.iter().sum::<f64>() / n;
    let variance = differences.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (n - 1.0);
    mean / (variance / n).sqrt()
}

/// Where two independent renders' blocks `a` and `b` disagree with a `reference`'s, over the
/// blocks `kept` chooses: the statistic `S` and the bound it stays under with probability
/// `1 − alpha` when the renders' expectation is the reference's.
///
/// Per block, `D = (a + b)/2 − reference` and `N = (a − b)/2`. When the renders render the
/// reference's image, both are zero-mean with the same variance (the reference's own error
/// neglected: it must have many times the renders' samples) and independent, so
/// `S = ΣD² / ΣN²` is close to F-distributed with ν degrees of freedom each side, ν the
/// Satterthwaite count of the blocks' variances. A change of the expectation in some blocks adds
/// to `ΣD²` alone. The bound is F's upper quantile at `alpha`.
#[must_use]
pub fn block_disagreement(
    a: &[f64],
    b: &[f64],
    reference: &[f64],
    kept: impl Fn(usize) -> bool,
    alpha: f64,
) -> (f64, f64) {
    let (mut signal, mut noise, mut variances) = (0.0, 0.0, Vec::new());
    for index in (0..reference.len()).filter(|&i| kept(i)) {
        let d = (a[index] + b[index]) / 2.0 - reference[index];
        let n = (a[index] - b[index]) / 2.0;
        signal += d * d;
        noise += n * n;
        variances.push((d * d + n * n) / 2.0);
    }
    // Each block's variance estimate has 2 degrees of freedom: E[v²] = 2σ⁴.
    let total: f64 = variances.iter().sum();
    let squares: f64 = variances.iter().map(|v| v * v).sum();
    let nu = 2.0 * total * total / squares;
    let f = FisherSnedecor::new(nu, nu).expect("positive degrees of freedom");
    (signal / noise, f.inverse_cdf(1.0 - alpha))
}
