//! Parameter statistics of thesis appendix B as appendix C applies them: values beyond one
//! standard deviation from the mean removed, twice; the mean as the estimate; its 95%
//! confidence half-width 1.96 σ / sqrt(n). σ is the sample standard deviation (MATLAB's
//! `std`, normalized by n − 1; zero for one value).

/// A statistic of a set of per-sample derivative values.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Estimate {
    /// Mean of the values kept.
    pub value: f64,
    /// 95% confidence half-width of the mean.
    pub ci95: f64,
    /// Values kept.
    pub kept: usize,
    /// Values removed as outliers.
    pub removed: usize,
}

/// Mean and sample standard deviation.
pub fn mean_std(values: &[f64]) -> (f64, f64) {
    let n = values.len();
    if n == 0 {
        return (0.0, 0.0);
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    if n == 1 {
        return (mean, 0.0);
    }
    let var = values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1) as f64;
    (mean, var.sqrt())
}

/// Removes outliers `passes` times and returns the estimate, or `None` for no values.
/// `values` is reordered and truncated to the values kept.
pub fn robust_mean(values: &mut Vec<f64>, passes: usize) -> Option<Estimate> {
    let total = values.len();
    if total == 0 {
        return None;
    }
    for _ in 0..passes {
        let (mean, std) = mean_std(values);
        values.retain(|v| (v - mean).abs() <= std);
        if values.is_empty() {
            return None;
        }
    }
    let (mean, std) = mean_std(values);
    Some(Estimate {
        value: mean,
        ci95: 1.96 * std / (values.len() as f64).sqrt(),
        kept: values.len(),
        removed: total - values.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matlab_std_and_a_far_outlier_removed() {
        let (m, s) = mean_std(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(m, 2.5);
        assert!((s - 1.290_994_448_735_805_6).abs() < 1e-15);
        let mut v = vec![1.0, 1.1, 0.9, 1.05, 0.95, 50.0];
        let e = robust_mean(&mut v, 1).expect("values");
        assert!(!v.contains(&50.0));
        assert_eq!(e.removed, 1);
        assert!((e.value - 1.0).abs() < 1e-12);
    }

    #[test]
    fn one_value_has_no_spread_and_none_gives_none() {
        let e = robust_mean(&mut vec![3.0], 2).expect("one value");
        assert_eq!((e.value, e.ci95, e.kept), (3.0, 0.0, 1));
        assert_eq!(robust_mean(&mut Vec::new(), 2), None);
    }
}
