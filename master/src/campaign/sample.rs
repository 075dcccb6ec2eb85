//! Random samples of a campaign: distributions with bounds, and the three ways of filling
//! the unit cube (independent draws, Latin hypercube, shifted Sobol' points). Deterministic: ChaCha8 seeded with the
//! campaign seed, so the same file gives the same samples on every machine.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;

/// How sample points fill the unit cube.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// Independent uniform draws per parameter.
    Random,
    /// Latin hypercube (McKay, Beckman and Conover 1979): each parameter's range cut into
    /// `count` strata of equal probability, one sample in each, strata paired at random.
    #[default]
    LatinHypercube,
    /// Sobol' points with a random digital shift ([`super::sobol`]): low discrepancy in
    /// every dimension and pair; counts of 2^m keep each parameter's strata exactly filled.
    Sobol,
}

/// A parameter's distribution; `low`/`high` truncate it (samples are drawn within them).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "distribution", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Distribution {
    /// Uniform on [low, high].
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Normal with `mean` and standard deviation `sd`, optionally truncated.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (> 0).
        sd: f64,
        /// Lower bound.
        low: Option<f64>,
        /// Upper bound.
        high: Option<f64>,
    },
    /// Log-normal: `median` × exp(`sigma` z), z standard normal; optionally truncated.
    LogNormal {
        /// Median (> 0).
        median: f64,
        /// Standard deviation of the logarithm (> 0).
        sigma: f64,
        /// Lower bound.
        low: Option<f64>,
        /// Upper bound.
        high: Option<f64>,
    },
}

impl Distribution {
    /// Why the distribution cannot be sampled, if it cannot.
    pub fn check(&self) -> Result<(), String> {
        let finite = |name: &str, x: f64| {
            if x.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} = {x} is not finite"))
            }
        };
        let (low, high) = match *self {
            Self::Uniform { low, high } => (Some(low), Some(high)),
            Self::Normal {
                mean,
                sd,
                low,
                high,
            } => {
                finite("mean", mean)?;
                if !(sd > 0.0 && sd.is_finite()) {
                    return Err(format!("sd = {sd} must be positive"));
                }
                (low, high)
            }
            Self::LogNormal {
                median,
                sigma,
                low,
                high,
            } => {
                if !(median > 0.0 && median.is_finite()) {
                    return Err(format!("median = {median} must be positive"));
                }
                if !(sigma > 0.0 && sigma.is_finite()) {
                    return Err(format!("sigma = {sigma} must be positive"));
                }
                (low, high)
            }
        };
        if let Some(l) = low {
            finite("low", l)?;
        }
        if let Some(h) = high {
            finite("high", h)?;
        }
        if let (Some(l), Some(h)) = (low, high)
            && l >= h
        {
            return Err(format!("low = {l} must be below high = {h}"));
        }
        if matches!(self, Self::Uniform { .. }) || self.mass() > 1e-12 {
            Ok(())
        } else {
            Err("the bounds leave no probability to draw from".into())
        }
    }

    /// The probability within the bounds (1 untruncated).
    fn mass(&self) -> f64 {
        let (a, b) = self.unit_bounds();
        b - a
    }

    /// The bounds mapped through the cumulative distribution.
    fn unit_bounds(&self) -> (f64, f64) {
        let (low, high) = match *self {
            Self::Uniform { .. } => return (0.0, 1.0),
            Self::Normal { low, high, .. } | Self::LogNormal { low, high, .. } => (low, high),
        };
        (
            low.map_or(0.0, |l| normal_cdf(self.standard(l))),
            high.map_or(1.0, |h| normal_cdf(self.standard(h))),
        )
    }

    /// A value of a normal or log-normal distribution as a standard normal deviate.
    fn standard(&self, x: f64) -> f64 {
        match *self {
            Self::Uniform { low, high } => (x - low) / (high - low),
            Self::Normal { mean, sd, .. } => (x - mean) / sd,
            Self::LogNormal { median, sigma, .. } if x > 0.0 => (x / median).ln() / sigma,
            Self::LogNormal { .. } => f64::NEG_INFINITY,
        }
    }

    /// The value at probability `u` in (0, 1) of the (truncated) distribution.
    pub fn quantile(&self, u: f64) -> f64 {
        let (a, b) = self.unit_bounds();
        let p = a + (b - a) * u;
        match *self {
            Self::Uniform { low, high } => low + (high - low) * u,
            Self::Normal { mean, sd, .. } => mean + sd * normal_quantile(p),
            Self::LogNormal { median, sigma, .. } => median * (sigma * normal_quantile(p)).exp(),
        }
    }
}

/// Φ(z), the standard normal cumulative distribution.
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z / std::f64::consts::SQRT_2)
}

/// Φ⁻¹(p): P. J. Acklam's rational approximation (2003; relative error 1.15e-9), refined
/// by one Halley step on Φ, which brings it to about machine precision.
pub fn normal_quantile(p: f64) -> f64 {
    if p <= 0.0 {
        return f64::NEG_INFINITY;
    }
    if p >= 1.0 {
        return f64::INFINITY;
    }
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    let x = if p < 0.02425 {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - 0.02425 {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    };
    let e = normal_cdf(x) - p;
    let u = e * (2.0 * std::f64::consts::PI).sqrt() * (x * x / 2.0).exp();
    x - u / (1.0 + x * u / 2.0)
}

/// `count` points of the unit cube in `dims` dimensions (`points[i][d]` in (0, 1)).
pub fn unit_points(method: Method, count: usize, dims: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // 53 random bits, strictly inside (0, 1): a quantile at 0 or 1 of an unbounded
    // distribution is infinite.
    let open = |rng: &mut ChaCha8Rng| ((rng.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
    match method {
        Method::Random => (0..count)
            .map(|_| (0..dims).map(|_| open(&mut rng)).collect())
            .collect(),
        Method::LatinHypercube => {
            let mut points = vec![vec![0.0; dims]; count];
            for d in 0..dims {
                let mut strata: Vec<usize> = (0..count).collect();
                // Fisher-Yates.
                for i in (1..count).rev() {
                    let j = ((open(&mut rng) * (i + 1) as f64) as usize).min(i);
                    strata.swap(i, j);
                }
                for (point, stratum) in points.iter_mut().zip(strata) {
                    point[d] = (stratum as f64 + open(&mut rng)) / count as f64;
                }
            }
            points
        }
        Method::Sobol => {
            let shifts: Vec<u32> = (0..dims).map(|_| rng.next_u32()).collect();
            super::sobol::points(count, dims, &shifts)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_normal_quantile_inverts_the_cdf() {
        for p in [1e-10, 0.001, 0.02425, 0.1, 0.5, 0.8, 0.975, 0.999_999] {
            let z = normal_quantile(p);
            assert!((normal_cdf(z) - p).abs() <= 1e-14 * p.max(1e-3), "{p}: {z}");
        }
        assert!((normal_quantile(0.975) - 1.959_963_984_540_054).abs() < 1e-12);
    }

    #[test]
    fn truncated_samples_stay_within_bounds_and_strata_are_filled_once() {
        let d = Distribution::Normal {
            mean: 1.0,
            sd: 0.5,
            low: Some(0.8),
            high: Some(1.2),
        };
        let points = unit_points(Method::LatinHypercube, 50, 2, 3);
        let mut strata: Vec<usize> = points.iter().map(|p| (p[0] * 50.0) as usize).collect();
        strata.sort_unstable();
        assert_eq!(strata, (0..50).collect::<Vec<_>>());
        for p in &points {
            let x = d.quantile(p[1]);
            assert!((0.8..=1.2).contains(&x), "{x}");
        }
        assert_eq!(points, unit_points(Method::LatinHypercube, 50, 2, 3));
        let ln = Distribution::LogNormal {
            median: 2.0,
            sigma: 0.3,
            low: None,
            high: None,
        };
        assert!((ln.quantile(0.5) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn sobol_samples_fill_every_stratum_and_move_with_the_seed() {
        let points = unit_points(Method::Sobol, 64, 7, 3);
        for d in 0..7 {
            let mut strata: Vec<usize> = points.iter().map(|p| (p[d] * 64.0) as usize).collect();
            strata.sort_unstable();
            assert_eq!(strata, (0..64).collect::<Vec<_>>(), "dimension {d}");
        }
        assert!(points.iter().flatten().all(|u| *u > 0.0 && *u < 1.0));
        assert_eq!(points, unit_points(Method::Sobol, 64, 7, 3));
        assert_ne!(points, unit_points(Method::Sobol, 64, 7, 4));
    }
}
