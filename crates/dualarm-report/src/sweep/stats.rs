//! Statistics of one metric over the runs of one grid cell: count, mean,
//! median, 5th and 95th percentiles (linear interpolation between order
//! statistics, as numpy's default), the worst run, and a bootstrap 95 %
//! confidence interval of the mean (percentile method, a fixed number of
//! resamples drawn from the sweep's counter-based generator with a fixed
//! seed, so the report is the same bytes every time).

use dualarm::random::uniform01;

/// Bootstrap resamples.
pub const BOOTSTRAP_RESAMPLES: usize = 1000;
/// Seed of the bootstrap draws.
pub const BOOTSTRAP_SEED: u64 = 0x5EED_B007;

/// The statistics of one metric in one cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Stats {
    /// Runs with a finite value.
    pub count: usize,
    /// Mean.
    pub mean: f64,
    /// Median.
    pub median: f64,
    /// 5th percentile.
    pub p5: f64,
    /// 95th percentile.
    pub p95: f64,
    /// The worst value and its run index.
    pub worst: (f64, usize),
    /// Bootstrap 95 % confidence interval of the mean.
    pub mean_ci: (f64, f64),
}

/// The `q`-quantile (0 ≤ q ≤ 1) of sorted values: linear interpolation at rank q (n − 1).
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// The statistics of `values` (value, run index); `higher_is_worse` picks
/// the worst as the largest (errors, torques) or the smallest (normal forces).
/// None when no value is finite.
pub fn stats(values: &[(f64, usize)], higher_is_worse: bool) -> Option<Stats> {
    let v: Vec<(f64, usize)> = values.iter().copied().filter(|(x, _)| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    let n = v.len();
    let xs: Vec<f64> = v.iter().map(|(x, _)| *x).collect();
    let mean = xs.iter().sum::<f64>() / n as f64;
    let mut sorted = xs.clone();
    sorted.sort_by(f64::total_cmp);
    let worst = v.iter().copied().reduce(|a, b| if (higher_is_worse && b.0 > a.0) || (!higher_is_worse && b.0 < a.0) { b } else { a }).unwrap_or((f64::NAN, 0));
    let mut means: Vec<f64> = (0..BOOTSTRAP_RESAMPLES)
        .map(|b| {
            let s: f64 = (0..n).map(|k| xs[((uniform01(BOOTSTRAP_SEED, (b * n + k) as u64) * n as f64) as usize).min(n - 1)]).sum();
            s / n as f64
        })
        .collect();
    means.sort_by(f64::total_cmp);
    Some(Stats {
        count: n,
        mean,
        median: quantile(&sorted, 0.5),
        p5: quantile(&sorted, 0.05),
        p95: quantile(&sorted, 0.95),
        worst,
        mean_ci: (quantile(&means, 0.025), quantile(&means, 0.975)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_interpolate_between_order_statistics() {
        let s = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(quantile(&s, 0.5), 3.0);
        assert_eq!(quantile(&s, 0.0), 1.0);
        assert_eq!(quantile(&s, 1.0), 5.0);
        assert!((quantile(&s, 0.05) - 1.2).abs() < 1e-12);
        assert!((quantile(&s, 0.95) - 4.8).abs() < 1e-12);
    }

    #[test]
    fn the_bootstrap_interval_holds_the_mean_and_shrinks_with_n() {
        let draw = |n: usize| -> Vec<(f64, usize)> { (0..n).map(|i| (uniform01(3, i as u64), i)).collect() };
        let small = stats(&draw(20), true).unwrap();
        let large = stats(&draw(2000), true).unwrap();
        for s in [&small, &large] {
            assert!(s.mean_ci.0 <= s.mean && s.mean <= s.mean_ci.1, "{s:?}");
        }
        let w = |s: &Stats| s.mean_ci.1 - s.mean_ci.0;
        // the width falls as 1/sqrt(n): 10× fewer samples, about 10× wider
        assert!(w(&small) > 4.0 * w(&large), "{} vs {}", w(&small), w(&large));
        // uniform(0,1): mean 1/2, standard error 0.289/sqrt(2000)
        assert!((large.mean - 0.5).abs() < 0.03 && (w(&large) - 2.0 * 1.96 * 0.2887 / 2000f64.sqrt()).abs() < 0.005, "{large:?}");
        assert_eq!(stats(&[(1.0, 4), (3.0, 7), (f64::NAN, 9)], false).unwrap().worst, (1.0, 4));
        assert_eq!(stats(&[(1.0, 4), (3.0, 7)], true).unwrap().worst, (3.0, 7));
        assert!(stats(&[(f64::NAN, 1)], true).is_none());
    }
}
