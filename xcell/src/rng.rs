//! Seeded, portable Gaussian noise whose full state serializes (for bit-exact FMU states).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// A standard-normal generator: ChaCha8 (value-stable across platforms and crate versions)
/// and the Box-Muller transform, one normal per two uniforms.
#[derive(Debug, Clone, PartialEq)]
pub struct Gaussian {
    rng: ChaCha8Rng,
}

/// The serialized form: seed, stream and position in the key stream.
#[derive(Serialize, Deserialize)]
struct GaussianState {
    seed: [u8; 32],
    stream: u64,
    word_pos: u128,
}

impl Serialize for Gaussian {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        GaussianState {
            seed: self.rng.get_seed(),
            stream: self.rng.get_stream(),
            word_pos: self.rng.get_word_pos(),
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for Gaussian {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let st = GaussianState::deserialize(d)?;
        let mut rng = ChaCha8Rng::from_seed(st.seed);
        rng.set_stream(st.stream);
        rng.set_word_pos(st.word_pos);
        Ok(Self { rng })
    }
}

impl Gaussian {
    /// A generator for `seed` on an independent `stream` (one stream per noise source).
    pub fn new(seed: u64, stream: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        Self { rng }
    }

    fn uniform_open(&mut self) -> f64 {
        // 53 random bits, shifted into (0, 1) so the logarithm is finite.
        ((self.rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }

    /// One standard-normal sample.
    pub fn sample(&mut self) -> f64 {
        let u1 = self.uniform_open();
        let u2 = self.uniform_open();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_stream_same_numbers_and_state_round_trips() {
        let mut a = Gaussian::new(7, 1);
        let mut b = Gaussian::new(7, 1);
        for _ in 0..10 {
            assert_eq!(a.sample().to_bits(), b.sample().to_bits());
        }
        let json = serde_json::to_string(&a).expect("serialize");
        let mut c: Gaussian = serde_json::from_str(&json).expect("deserialize");
        assert_eq!(a.sample().to_bits(), c.sample().to_bits());
        assert_ne!(Gaussian::new(7, 2).sample(), Gaussian::new(7, 1).sample());
    }

    #[test]
    fn samples_have_unit_variance() {
        let mut g = Gaussian::new(42, 0);
        let n = 200_000;
        let (mut s, mut s2) = (0.0, 0.0);
        for _ in 0..n {
            let x = g.sample();
            s += x;
            s2 += x * x;
        }
        let mean = s / n as f64;
        let var = s2 / n as f64 - mean * mean;
        // Standard errors: 1/sqrt(n) = 0.0022 for the mean, sqrt(2/n) = 0.0032 for the variance.
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((var - 1.0).abs() < 0.015, "variance {var}");
    }
}
